//! # ejecta
//!
//! A validation harness for low-speed impacts into granular beds: a native soft-sphere DEM engine
//! with pkdgrav's contact physics (Schwartz, Richardson & Michel 2012), the impact cases of
//! Schwartz, Michel, Richardson & Yano (2014), and one metrics and comparison layer shared with
//! LIGGGHTS and YADE runs of the same bed.
//!
//! Data flow: case file → [`case::Case`] (every constant resolved) → bed (prepared once, cached) →
//! engine ([`engine::World`], or an external code) → one metrics layer → comparison → report.
//!
//! All quantities are SI (m, kg, s, N, rad) unless a name says otherwise (`_mm`, `_g`).

#![warn(missing_docs)]

pub mod atomic;
pub mod bed;
pub mod bench;
pub mod campaign;
pub mod case;
pub mod checkpoint;
pub mod compare;
pub mod engine;
pub mod external;
pub mod golden;
pub mod metrics;
pub mod model;
pub mod nan_null;
pub mod orchestrate;
pub mod progress;
pub mod provenance;
pub mod report;
pub mod rundir;
pub mod runner;
pub mod stop;
pub mod verify;
