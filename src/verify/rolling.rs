//! Rolling and twisting friction of a sphere on a plane under gravity (S12 §2.5 Eqs. 20–21, docs/model.md
//! §5.1 and §11 item 6).
//!
//! Set-up: R = 10 mm glass-like sphere (ρ = 2500 kg/m³, m = 10.5 g) on the plane z = 0, g = 9.81
//! m/s²; k_n = m g/(f R) with f = 0.1 % (the stiffness utility's guidance for a particle resting on
//! a wall, docs/model.md §7), so the static overlap is x = m g/k_n = 1e-3 R; k_t = (2/7) k_n; ε_n = ε_t = 0.5
//! (the tangential dashpot damps the spring's oscillation when the rolling torque sets in or
//! stops); h = τ/50 of the grain–wall contact. The sphere starts at the equilibrium overlap.
//!
//! **Rolling** (μ_r = 0.2, μ_s = 1, μ_t = 0): initial v = 0.1 m/s along x and rolling spin
//! ω = v/l, l = R − x the centre–contact distance (the engine's lever, S12 legacy rolling lever
//! L_p = l_p). With the rolling torque M = μ_r |F_N| l opposing the spin, the static friction F
//! at the contact and no slip (v = l ω): m v̇ = F, I ω̇ = −l F − M, so
//! v̇ = −M l/(I + m l²) = −μ_r g l²/((2/5)R² + l²) ≈ −(5/7) μ_r g (1 − (4/7) x/R).
//! The deceleration is the least-squares slope of v(t) between 20 % and 80 % of the stop time
//! t_s = v₀/|v̇| (tolerance 1 %). Then (run to 2.5 t_s) the sphere must stop without reversing.
//! The rolling torque itself must not reverse the motion: its overshoot limiter stops v_rot, and
//! afterwards the torque must vanish (mean |M| over the last 100 steps ≤ 1e-3 μ_r m g l; before
//! the fix of this commit series it flipped sign at full magnitude every step and the sphere crept
//! on at −8.4e-6 m/s); the final |v| ≤ 1e-5 v₀. One backward excursion is physical: at the stop
//! the tangential spring still holds the static friction F = m|v̇|, and releases it. With the spin
//! held by rolling friction the contact point oscillates with ω_t = sqrt(k_t/m), so the COM swings
//! back by at most F/(m ω_t) = |v̇| sqrt(m/k_t) (undamped; any spin freedom raises ω_t, damping
//! lowers the peak): gated as the bound on the largest backward velocity after t_s (measured 0.68
//! of it).
//!
//! **Twisting** (μ_t = 0.2, μ_s = 1, μ_r = 0): spin ω₀ = 2 rad/s about the vertical; the twisting
//! torque μ_t |F_N| r_c with r_c = sqrt(R² − l²) (contact-circle radius, S12 §2.5) gives
//! ω̇ = −μ_t m g r_c / I; same slope fit (1 %); no spring is involved, so the spin must not reverse
//! at all (≤ 1e-6 ω₀), end at rest (≤ 1e-5 ω₀) and the twisting torque must vanish.

use super::harness::Scenario;
use super::{Check, Row, Tolerance};
use crate::engine::{PairMaterial, World};
use crate::model::Oscillator;
use glam::DVec3;
use std::f64::consts::PI;

const SOURCE_ROLL: &str = "S12 Eq. 20: dv/dt = -mu_r g l^2/(0.4 R^2 + l^2) (header)";
const SOURCE_TWIST: &str = "S12 Eq. 21 (code form): dw/dt = -mu_t m g r_c / I";
const RADIUS: f64 = 0.01;
const G: f64 = 9.81;
/// Static overlap as a fraction of the radius.
const F_STATIC: f64 = 1e-3;

pub(super) const CHECK: Check = Check {
    name: "rolling",
    summary: "rolling and twisting friction on a plane: constant deceleration, stop without reversal",
    run,
};

fn mass() -> f64 {
    2500.0 * 4.0 / 3.0 * PI * RADIUS.powi(3)
}

/// The sphere at rest-overlap on the plane z = 0 with velocity `v` and spin `w`.
fn world(mu_r: f64, mu_t: f64, v: DVec3, w: DVec3) -> (World, f64) {
    let m = mass();
    let kn = m * G / (F_STATIC * RADIUS);
    let mat = PairMaterial { kn, kt: 2.0 / 7.0 * kn, eps_n: 0.5, eps_t: 0.5, mu_s: 1.0, mu_r, mu_t };
    let h = Oscillator::from_restitution(kn, m, 0.5).duration() / 50.0;
    let x_eq = m * G / kn;
    let mut sc = Scenario::new(mat, h).plane(DVec3::ZERO, DVec3::Z);
    sc.gravity = DVec3::new(0.0, 0.0, -G);
    let mut w = sc.sphere(DVec3::new(0.0, 0.0, RADIUS - x_eq), v, RADIUS, m).spin(w).build();
    w.set_threads(1);
    (w, h)
}

/// Least-squares slope of the samples (t, y).
fn slope(s: &[(f64, f64)]) -> f64 {
    let n = s.len() as f64;
    let (mt, my) = (s.iter().map(|p| p.0).sum::<f64>() / n, s.iter().map(|p| p.1).sum::<f64>() / n);
    let sxy: f64 = s.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
    let sxx: f64 = s.iter().map(|p| (p.0 - mt).powi(2)).sum();
    sxy / sxx
}

/// What [`measure`] returns: the slope between 20 % and 80 % of the stop time (unit/s), the
/// largest backward excursion after it, the final value, and the mean |torque component| over the
/// last 100 steps (N m).
struct Stop {
    slope: f64,
    reversal: f64,
    last: f64,
    torque: f64,
}

/// Runs to 2.5 times the expected stop time `t_stop` (s), sampling `probe` (positive = forward)
/// and `torque`.
fn measure(mut w: World, h: f64, t_stop: f64, probe: impl Fn(&World) -> f64, torque: impl Fn(&World) -> f64) -> Stop {
    let steps = (2.5 * t_stop / h).ceil() as u64;
    let mut fit = Vec::new();
    let (mut reversal, mut tq) = (0.0f64, 0.0);
    for k in 0..steps {
        w.step().expect("sphere on a plane does not diverge");
        let (t, y) = (w.time, probe(&w));
        if t > 0.2 * t_stop && t < 0.8 * t_stop {
            fit.push((t, y));
        }
        if t > t_stop {
            reversal = reversal.max(-y);
        }
        if k + 100 >= steps {
            tq += torque(&w).abs() / 100.0;
        }
    }
    Stop { slope: slope(&fit), reversal, last: probe(&w), torque: tq }
}

fn run() -> Vec<Row> {
    let m = mass();
    let i = 0.4 * m * RADIUS * RADIUS;
    let l = RADIUS * (1.0 - F_STATIC);
    let kt = 2.0 / 7.0 * m * G / (F_STATIC * RADIUS);
    let mut rows = Vec::new();

    let (mu_r, v0) = (0.2, 0.1);
    let (w, h) = world(mu_r, 0.0, DVec3::new(v0, 0.0, 0.0), DVec3::new(0.0, v0 / l, 0.0));
    let decel = mu_r * G * l * l / (0.4 * RADIUS * RADIUS + l * l);
    let s = measure(w, h, v0 / decel, |w| w.particles.vel[0].x, |w| w.particles.torque[0].y);
    let cap = mu_r * m * G * l;
    let bound = decel * (m / kt).sqrt();
    rows.push(Row::new("rolling/roll/deceleration", "m/s^2", -decel, s.slope, Tolerance::Relative(0.01), SOURCE_ROLL));
    rows.push(Row::new("rolling/roll/backward_swing", "m/s", 0.0, s.reversal, Tolerance::Absolute(bound), SOURCE_ROLL));
    rows.push(Row::new("rolling/roll/final_velocity", "m/s", 0.0, s.last, Tolerance::Absolute(1e-5 * v0), SOURCE_ROLL));
    rows.push(Row::new(
        "rolling/roll/residual_torque_fraction",
        "1",
        0.0,
        s.torque / cap,
        Tolerance::Absolute(1e-3),
        SOURCE_ROLL,
    ));

    let (mu_t, w0) = (0.2, 2.0);
    let (w, h) = world(0.0, mu_t, DVec3::ZERO, DVec3::new(0.0, 0.0, w0));
    let rc = (RADIUS * RADIUS - l * l).sqrt();
    let decel = mu_t * m * G * rc / i;
    let s = measure(w, h, w0 / decel, |w| w.particles.omega[0].z, |w| w.particles.torque[0].z);
    let cap = mu_t * m * G * rc;
    rows.push(Row::new(
        "rolling/twist/deceleration",
        "rad/s^2",
        -decel,
        s.slope,
        Tolerance::Relative(0.01),
        SOURCE_TWIST,
    ));
    rows.push(Row::new(
        "rolling/twist/reversal",
        "rad/s",
        0.0,
        s.reversal,
        Tolerance::Absolute(1e-6 * w0),
        SOURCE_TWIST,
    ));
    rows.push(Row::new("rolling/twist/final_spin", "rad/s", 0.0, s.last, Tolerance::Absolute(1e-5 * w0), SOURCE_TWIST));
    rows.push(Row::new(
        "rolling/twist/residual_torque_fraction",
        "1",
        0.0,
        s.torque / cap,
        Tolerance::Absolute(1e-3),
        SOURCE_TWIST,
    ));
    rows
}

#[cfg(test)]
mod tests {
    #[test]
    fn rolling_check_passes() {
        super::super::assert_check(&super::CHECK);
    }
}
