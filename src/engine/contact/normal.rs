//! Normal force: linear spring–dashpot F_N = −k_n x n̂ + C_n u_n (S12 Eq. 16; spec §3).

use super::ContactOptions;
use super::LawLanes;
use super::lanes::L;

/// The component along n̂ of the normal force on p (N), negative when repulsive:
/// −k_n x + C_n u·n̂ with C_n = cn_factor · sqrt(μ). `un` = u·n̂ (m/s, negative while approaching).
/// With `clip_tensile` an attractive result is set to zero.
#[inline(always)]
pub fn force_along<const N: usize>(
    law: &LawLanes<N>,
    opts: &ContactOptions,
    overlap: L<N>,
    un: L<N>,
    sqrt_mu: L<N>,
) -> L<N> {
    let along = -(law.kn * overlap) + law.cn_factor * sqrt_mu * un;
    if opts.clip_tensile { along.gt(L::splat(0.0)).select(L::splat(0.0), along) } else { along }
}
