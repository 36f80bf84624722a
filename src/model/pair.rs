//! The three kinds of contact of an impact (grain–grain, grain–wall, grain–projectile) and the
//! contact constants of each, as every engine receives them.

use serde::{Deserialize, Serialize};

/// Which surfaces a contact joins.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Pair {
    /// Grain–grain.
    GrainGrain,
    /// Grain–container (side wall and floor).
    GrainWall,
    /// Grain–projectile.
    GrainProjectile,
}

impl Pair {
    /// All three pairs.
    pub const ALL: [Pair; 3] = [Pair::GrainGrain, Pair::GrainWall, Pair::GrainProjectile];
    /// Short label ("grain-grain", ...).
    pub fn label(self) -> &'static str {
        match self {
            Pair::GrainGrain => "grain-grain",
            Pair::GrainWall => "grain-wall",
            Pair::GrainProjectile => "grain-projectile",
        }
    }
}

/// Contact constants of one pair under the case's (native) convention: the dashpots are the ones
/// that give ε_n and ε_t for the pair's physical reduced mass as the native engine defines it
/// (grain–grain m/2, grain–wall m, grain–projectile m or mM/(m + M) per the case's
/// `reduced_mass`). Each deck maps these onto its code's own parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairConstants {
    /// Which pair.
    pub pair: Pair,
    /// Normal stiffness (N/m).
    pub kn: f64,
    /// Tangential stiffness (N/m).
    pub kt: f64,
    /// Reduced mass used for the dashpots (kg).
    pub mu: f64,
    /// Normal dashpot C_n (kg/s): ε_n exact for the unclipped linear oscillator on μ.
    pub gamma_n: f64,
    /// Tangential dashpot C_t (kg/s) from ε_t, k_t and μ (S12 Eq. 15 with k_t).
    pub gamma_t: f64,
    /// Normal restitution ε_n (dimensionless).
    pub eps_n: f64,
    /// Tangential restitution parameter ε_t (dimensionless).
    pub eps_t: f64,
    /// Static friction μ_s (dimensionless).
    pub mu_s: f64,
    /// Rolling friction μ_r (dimensionless).
    pub mu_r: f64,
    /// Twisting friction μ_t (dimensionless).
    pub mu_t: f64,
}
