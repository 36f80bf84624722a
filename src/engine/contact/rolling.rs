//! Rolling and twisting friction, S12's directional constant-torque model (S12 §2.5, Eqs. 20–21;
//! spec §5.1), each with a one-step overshoot limiter.
//!
//! Rolling: M_roll,p = μ_r|F_N| L_p (v̂_rot × n̂), M_roll,n = −μ_r|F_N| L_n (v̂_rot × n̂). If that torque
//! would reverse v_rot within one step, |v_rot| < μ_r|F_N| h Σ l²/I, its magnitude is reduced to
//! |v_rot| / (h Σ l²/I), which brings v_rot to rest in one step. (pkdgrav writes the numerator as
//! |ω_p| l_p + |ω_n| l_n, equal to |v_rot| for spins perpendicular to n̂ acting against each
//! other; we use |v_rot| so the limiter never adds energy.)
//!
//! Twisting: M_tw,p = μ_t|F_N| r_c sign((ω_n − ω_p)·n̂) n̂ (the code form of S12 Eq. 21), the
//! partner receives −M_tw, limited the same way with compliance 1/I_p + 1/I_n.
//!
//! Both act on the half-step spins ω_{n+1/2} (the spins between the kicks), not on the predicted
//! spins ω_n + h ω̇_n used by the dashpots. The new torque changes the spin by h ω̇_{n+1} between
//! ω_{n+1/2} and ω_{n+3/2}, so the limited torque −ω_{n+1/2}/(h·compliance) stops the rotation
//! (deadbeat, in two steps). The predicted spin already contains the previous step's whole
//! torque, and the same limiter then answers a limited torque with an equal and opposite one:
//! h ω̇_{n+1} = −ω_n − h ω̇_n, a period-2 chatter whose mean torque is zero, so that a slowly
//! rolling sphere held by its tangential spring never stops (it crept at a constant speed).

use super::Batch;
use super::lanes::{L, M, V3};

/// Rolling plus twisting torques (on p, on the partner) in N m for each lane; lanes whose contact
/// is not older than `delay` steps (S12 §2.5 option) get none.
#[inline(always)]
pub fn torques<const N: usize>(b: &Batch<N>, fn_mag: L<N>, h: f64, delay: u32) -> (V3<N>, V3<N>) {
    let zero = L::splat(0.0);
    let on = M(b.age.map(|a| a > delay));
    // Rolling.
    let vr = b.v_rot.length_squared().sqrt();
    let roll = on.and(b.law.mu_r.gt(zero)).and(vr.gt(zero));
    let vr_safe = roll.select(vr, L::splat(1.0));
    let dir = b.v_rot.scale(L::splat(1.0) / vr_safe).cross(b.n);
    let m = b.law.mu_r * fn_mag;
    let response = b.roll_compliance * L::splat(h);
    let limit = response.gt(zero).and(vr.lt(m * response));
    let m = limit.select(vr / limit.select(response, L::splat(1.0)), m);
    let m = roll.select(m, zero);
    let mut tp = dir.scale(m * b.roll_lp);
    let mut tn = -dir.scale(m * b.roll_ln);
    // Twisting.
    let rate = b.twist_rate.abs();
    let twist = on.and(b.law.mu_t.gt(zero)).and(rate.gt(zero)).and(b.rc.gt(zero));
    let mt = b.law.mu_t * fn_mag * b.rc;
    let response = b.twist_compliance * L::splat(h);
    let limit = response.gt(zero).and(rate.lt(mt * response));
    let mt = limit.select(rate / limit.select(response, L::splat(1.0)), mt);
    let sign = b.twist_rate.gt(zero).select(L::splat(1.0), L::splat(-1.0));
    let mt = twist.select(mt * sign, zero);
    let tw = b.n.scale(mt);
    tp += tw;
    tn = tn - tw;
    (tp, tn)
}
