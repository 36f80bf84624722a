//! Normal force: linear spring–dashpot F_N = −k_n x n̂ + C_n u_n (S12 Eq. 16; docs/model.md §3).

use super::{ContactOptions, Geometry, PairLaw};
use glam::DVec3;

/// Normal force on p (N). `un` = u·n̂ (m/s, negative while approaching), `sqrt_mu` = sqrt of the
/// contact's reduced mass (sqrt(kg)). With `clip_tensile` an attractive result is set to zero.
#[inline(always)]
pub fn force(law: &PairLaw, opts: &ContactOptions, g: &Geometry, un: f64, sqrt_mu: f64) -> DVec3 {
    force_along(law, opts, g, un, sqrt_mu) * g.n
}

/// The component along n̂ of [`force`] (N): negative when repulsive.
#[inline(always)]
pub fn force_along(law: &PairLaw, opts: &ContactOptions, g: &Geometry, un: f64, sqrt_mu: f64) -> f64 {
    let along = -law.kn * g.overlap + law.cn_factor * sqrt_mu * un;
    if opts.clip_tensile && along > 0.0 { 0.0 } else { along }
}
