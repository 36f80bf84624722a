//! Running a case and leaving the run directory of design.md behind, for every engine:
//!
//! ```text
//! runs/<case>/<engine>/
//!   result.json   metrics + provenance + status (ok | failed | diverged)
//!   series.csv    t, tip height, v_z, F_z, depth, ejected mass, kinetic energy
//!   snapshots/    grain states (CSV, exact) and VTK files for ParaView
//!   case.json     the resolved case (used by --resume)
//!   checkpoint.bin  the complete state at the last checkpoint (native engine)
//! ```
//! Every file is written atomically.

pub mod native;
pub mod vtk;

use crate::engine::Particles;
use crate::metrics::Crossing;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Errors while running a case.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Writing or reading the run directory failed.
    #[error("{path}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// A checkpoint or case file in the run directory is unreadable.
    #[error("{path}: {message}")]
    Format {
        /// File.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The bed could not be loaded.
    #[error(transparent)]
    Bed(#[from] crate::bed::BedError),
}

/// Outcome of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Finished; the metrics are valid.
    Ok,
    /// The engine failed (crash, error in its log, missing output).
    Failed,
    /// The native engine stopped on a NaN or a fatal overlap.
    Diverged,
}

/// Provenance of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// Engine: native, liggghts or yade.
    pub engine: String,
    /// Engine version string.
    pub engine_version: String,
    /// ejecta version.
    pub ejecta_version: String,
    /// git revision of ejecta's source.
    pub git_rev: String,
    /// Hash of the resolved case.
    pub case_hash: String,
    /// Hash of the bed recipe.
    pub bed_recipe_hash: String,
    /// Content hash of the bed file.
    pub bed_content_hash: String,
    /// Threads (native) or MPI ranks / OpenMP threads (external).
    pub threads: usize,
    /// When the run started (UTC).
    pub started_utc: String,
    /// Command line.
    pub command: String,
    /// True if the run was resumed from a checkpoint at least once.
    pub resumed: bool,
}

/// One row of series.csv.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeriesRow {
    /// Simulated time (s).
    pub t_s: f64,
    /// Height of the projectile tip (m).
    pub tip_z_m: f64,
    /// Projectile velocity along z (m/s).
    pub vz_m_s: f64,
    /// Contact force on the projectile along z (N).
    pub fz_n: f64,
    /// Penetration depth of the tip below the initial surface (mm).
    pub depth_mm: f64,
    /// Ejected mass so far, paper criterion (g).
    pub ejected_g: f64,
    /// Kinetic energy of the grains (J).
    pub kinetic_j: f64,
}

/// Distribution of ejecta as they rise through the rim plane.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EjectaStats {
    /// Grains seen crossing the rim plane upward inside the container.
    pub n_crossings: usize,
    /// Median launch speed (m/s).
    pub median_speed_m_s: f64,
    /// Median launch angle above the horizontal (degrees).
    pub median_angle_deg: f64,
    /// Every crossing.
    pub crossings: Vec<Crossing>,
}

/// result.json.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// Case name.
    pub case: String,
    /// ok | failed | diverged.
    pub status: Status,
    /// Failure or divergence detail.
    pub failure: Option<String>,
    /// Why the run stopped: `fate_decided`, `max_time`, or the failure.
    pub stop_reason: String,
    /// Ejected mass, paper criterion (g).
    pub ejected_mass_g: f64,
    /// Ejected grains.
    pub ejected_grains: usize,
    /// Final penetration depth of the tip below the initial surface (mm).
    pub penetration_depth_mm_final: f64,
    /// Largest penetration depth (mm).
    pub penetration_depth_mm_max: f64,
    /// Global packing fraction of the bed before impact.
    pub packing_fraction_global: f64,
    /// Core packing fraction before impact.
    pub packing_fraction_core: f64,
    /// Initial surface height (m).
    pub surface_height_m: f64,
    /// Grains in the bed.
    pub n_grains: usize,
    /// Steps taken.
    pub steps: u64,
    /// Simulated time (s).
    pub sim_time_s: f64,
    /// Wall-clock time (s), summed over resumed segments.
    pub wall_time_s: f64,
    /// Grains × steps / wall time.
    pub particle_steps_per_s: f64,
    /// Largest overlap seen, percent of the smaller radius.
    pub max_overlap_percent: f64,
    /// Contact-steps with overlap above 3 % of the smaller radius.
    pub overlaps_above_3_percent: u64,
    /// Crater profile after impact: (r mm, surface height change mm).
    pub crater_profile_mm: Vec<[f64; 2]>,
    /// Ejecta launch statistics.
    pub ejecta: EjectaStats,
    /// SHA-256 of the complete final state (positions, velocities, spins, forces, bodies), for
    /// determinism and resume checks; empty for external engines.
    pub final_state_hash: String,
    /// Provenance.
    pub provenance: Provenance,
}

/// Writes series.csv.
pub fn write_series(path: &Path, rows: &[SeriesRow]) -> Result<(), RunError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(|e| RunError::Format { path: path.to_path_buf(), message: e.to_string() })?;
    }
    let bytes = w.into_inner().map_err(|e| RunError::Format { path: path.to_path_buf(), message: e.to_string() })?;
    write_file(path, &bytes)
}

/// Reads series.csv.
pub fn read_series(path: &Path) -> Result<Vec<SeriesRow>, RunError> {
    let mut r = csv::Reader::from_path(path)
        .map_err(|e| RunError::Format { path: path.to_path_buf(), message: e.to_string() })?;
    r.deserialize()
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| RunError::Format { path: path.to_path_buf(), message: e.to_string() })
}

/// Writes a file atomically, mapping errors.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    crate::atomic::write(path, bytes).map_err(|e| RunError::Io { path: path.to_path_buf(), source: e })
}

/// Writes result.json.
pub fn write_result(dir: &Path, r: &RunResult) -> Result<(), RunError> {
    let json = serde_json::to_string_pretty(r).expect("result serialises");
    write_file(&dir.join("result.json"), json.as_bytes())
}

/// Reads result.json.
pub fn read_result(dir: &Path) -> Result<RunResult, RunError> {
    let path = dir.join("result.json");
    let text = std::fs::read_to_string(&path).map_err(|e| RunError::Io { path: path.clone(), source: e })?;
    serde_json::from_str(&text).map_err(|e| RunError::Format { path, message: e.to_string() })
}

/// Writes a grain snapshot as exact CSV and as VTK.
pub fn write_snapshot(
    dir: &Path,
    label: &str,
    p: &Particles,
    initial: &dyn Fn(u32) -> Option<glam::DVec3>,
) -> Result<(), RunError> {
    let snap = dir.join("snapshots");
    write_file(&snap.join(format!("{label}.csv")), crate::bed::grains_csv(p).as_bytes())?;
    write_file(&snap.join(format!("{label}.vtk")), vtk::grains_vtk(p, label, initial).as_bytes())
}

/// Median of a list (NaN if empty).
pub fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) }
}
