//! Rolling and twisting friction, S12's directional constant-torque model (S12 §2.5, Eqs. 20–21;
//! docs/model.md §5.1), each with a one-step overshoot limiter.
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

use super::{Geometry, Kinematics, PairLaw};
use glam::DVec3;

/// Rolling plus twisting torques (on p, on the partner) in N m.
#[inline(always)]
pub fn torques(law: &PairLaw, g: &Geometry, k: &Kinematics, fn_mag: f64, h: f64) -> (DVec3, DVec3) {
    let mut tp = DVec3::ZERO;
    let mut tn = DVec3::ZERO;
    if law.mu_r > 0.0 {
        let vr = k.v_rot.length();
        if vr > 0.0 {
            let dir = (k.v_rot / vr).cross(g.n);
            // Torque per unit lever; v_rot changes by m·h·Σ l L/I.
            let mut m = law.mu_r * fn_mag;
            let response = h * k.roll_compliance;
            if response > 0.0 && vr < m * response {
                m = vr / response;
            }
            tp += m * g.roll_lp * dir;
            tn -= m * g.roll_ln * dir;
        }
    }
    if law.mu_t > 0.0 && k.twist_rate != 0.0 && g.rc > 0.0 {
        let mut m = law.mu_t * fn_mag * g.rc;
        let response = h * k.twist_compliance;
        let rate = k.twist_rate.abs();
        if response > 0.0 && rate < m * response {
            m = rate / response;
        }
        let tw = m * k.twist_rate.signum() * g.n;
        tp += tw;
        tn -= tw;
    }
    (tp, tn)
}
