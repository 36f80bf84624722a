//! The recipe of a bed: its container, grains and preparation parameters. Its hash keys the bed
//! cache.

use crate::provenance::sha256_hex;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Container and grains of a bed, and the recipe that prepares it. Its hash keys the bed cache.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedRecipe {
    /// Preset the recipe started from, if any (informational; not part of the hash).
    #[serde(skip)]
    pub preset: Option<String>,
    /// Version of the preparation procedure in `bed::prepare` (part of the hash, so a changed
    /// procedure never reuses an old bed).
    pub procedure: u32,
    /// Grain diameter (m).
    pub grain_diameter: f64,
    /// Grain mass (kg).
    pub grain_mass: f64,
    /// Container inner radius (m).
    pub container_radius: f64,
    /// Container height (m); the floor is the plane z = 0, which extends outside as the lab floor.
    pub container_height: f64,
    /// Grains poured.
    pub n_poured: usize,
    /// Stiffness while pouring and shaking (N/m).
    pub prep_kn: f64,
    /// Friction during preparation (dimensionless).
    pub prep_mu_s: f64,
    /// Restitution during preparation (dimensionless).
    pub prep_eps_n: f64,
    /// Rolling friction during preparation (dimensionless).
    pub prep_mu_r: f64,
    /// Stiffness of the final re-settle, the impact case's k_n (N/m).
    pub final_kn: f64,
    /// Lattice spacing of the initial arrays (grain diameters).
    pub lattice_spacing: f64,
    /// Lattice jitter (grain diameters).
    pub jitter: f64,
    /// Jitter seed.
    pub seed: u64,
    /// Funnel outlet radius (m).
    pub funnel_outlet_radius: f64,
    /// Shaking amplitude (m).
    pub shake_amplitude: f64,
    /// Shaking frequency (Hz).
    pub shake_frequency: f64,
    /// Shaking cycles.
    pub shake_cycles: u32,
    /// Settling threshold, mean kinetic energy per grain (J).
    pub settle_ke_per_grain: f64,
    /// Longest simulated time of one stage (s).
    pub max_stage_time: f64,
    /// Gravity during preparation (m/s², magnitude).
    pub gravity: f64,
}

impl BedRecipe {
    /// SHA-256 of the recipe's canonical JSON (every field but the preset name).
    pub fn hash(&self) -> String {
        sha256_hex(serde_json::to_vec(self).expect("recipe serialises"))
    }
    /// Volume of one grain (m³).
    pub fn grain_volume(&self) -> f64 {
        PI / 6.0 * self.grain_diameter.powi(3)
    }
    /// Volume of the container (m³).
    pub fn container_volume(&self) -> f64 {
        PI * self.container_radius.powi(2) * self.container_height
    }
}
