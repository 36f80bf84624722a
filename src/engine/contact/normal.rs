//! Normal force: linear spring–dashpot F_N = −k_n x n̂ + C_n u_n (S12 Eq. 16; spec §3).

use super::{ContactOptions, Geometry, PairLaw};
use glam::DVec3;

/// Normal force on p (N). `un` = u·n̂ (m/s, negative while approaching), `sqrt_mu` = sqrt of the
/// contact's reduced mass (sqrt(kg)). With `clip_tensile` an attractive result is set to zero.
#[inline]
pub fn force(law: &PairLaw, opts: &ContactOptions, g: &Geometry, un: f64, sqrt_mu: f64) -> DVec3 {
    // Component along n̂ of the force on p: repulsion is negative.
    let mut along = -law.kn * g.overlap + law.cn_factor * sqrt_mu * un;
    if opts.clip_tensile && along > 0.0 {
        along = 0.0;
    }
    along * g.n
}
