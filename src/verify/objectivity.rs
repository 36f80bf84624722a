//! Frame objectivity of the tangential spring S (docs/model.md §11 item 7; S12 §2.2, docs/model.md §4.1).
//!
//! A stuck pair (μ_s = 10⁶) is carried through a rigid rotation about an axis through its centre:
//! positions orbit the centre, velocities are Ω × (r − c), both spins equal Ω. Then the relative
//! contact velocity u vanishes identically and the only change of S is the engine's two-stage
//! re-orientation (turn about the mean normal n̂_m by (h/2)(ω_p + ω_n)·n̂_m, then the rotation
//! carrying n̂_old onto n̂). Objectivity demands that S turns with the pair: S(t) = R(Ωt) S₀,
//! |S| = |S₀|.
//!
//! The motion is imposed kinematically: a free pair is not a rigid body (its contact force pushes
//! the spheres apart, the spring's own couple spins them), so before each step the state is set to
//! the exact rigid motion at the end of the step, pulled back by one drift (r = r(t+h) − h v(t+h)),
//! with the contact forces of the previous step cleared; the step's drift then lands exactly on the
//! rigid configuration and its predicted velocities are the rigid ones. What is tested is the
//! history update, which depends on the kinematics only.
//!
//! Cases: rotation about the normal (pure twist, stage 1 only), about the tangent ⟂ S₀ (the normal
//! turns in the plane of S₀: stage 2 only), about S₀ itself (S must not change), and about an
//! oblique axis (both stages); each by Θ = 2 rad in 1000 steps of h = τ/50 (hΩ = 2 mrad per step).
//! Expected: |S|/|S₀| = 1 within 1e-9 (both stages are exact rotations). For the three single-axis
//! cases each stage is exact, so the angle between S and R(Θ)S₀ and S's tilt out of the tangent
//! plane, |S·n̂|/|S|, must be at rounding level (gate 1e-6 rad).
//!
//! The oblique case is *not* objective to first order, by the construction of the model's (and
//! pkdgrav's) two stages: turning S (⟂ n̂_old) about n̂_m instead of n̂_old tips it out of the old
//! tangent plane by ½ ρ_∥ (Ŝ·ρ_⊥) per step (ρ = hΩ, ∥/⊥ relative to n̂, since n̂_m × n̂_old = −ρ_⊥/2),
//! and stage 2 carries that normal component along. In the co-rotating frame ρ, n̂ and S are fixed,
//! so the tilt grows linearly: after N steps it is ½ N h² (Ω·n̂)(Ω·Ŝ₀), here 5.5e-4 rad; the angle to
//! R(Θ)S₀ is the same tilt. The rows gate this derived drift (1 %), so a change of the stage order
//! or of the rotation axes shows up. (A twist about n̂_old before the swing, or about n̂ after it,
//! would be exact to O(h³) per step; see the report.)
use super::harness::Scenario;
use super::{Check, Row, Tolerance};
use crate::engine::{PairMaterial, World};
use crate::model::Oscillator;
use glam::{DQuat, DVec3};

const SOURCE: &str = "docs/model.md §11 item 7: S turns with a rigidly rotated stuck pair";
const RADIUS: f64 = 2.5e-3;
const MASS: f64 = 0.163e-3;
const KN: f64 = 1.37e7;
/// Initial overlap (m), 1 % of the radius.
const OVERLAP: f64 = 0.01 * RADIUS;
/// Total rotation angle (rad) and number of steps.
const ANGLE: f64 = 2.0;
const STEPS: usize = 1000;

pub(super) const CHECK: Check = Check {
    name: "objectivity",
    summary: "tangential spring of a rigidly rotated stuck pair keeps its length and turns with the pair",
    run,
};

fn material() -> PairMaterial {
    PairMaterial { kn: KN, kt: 2.0 / 7.0 * KN, eps_n: 0.5, eps_t: 1.0, mu_s: 1e6, mu_r: 0.0, mu_t: 0.0 }
}

/// Writes the rigid state at time `t` (s) for rotation `omega` (rad/s) of the pair whose initial
/// centres are `p0` about the origin, pulled back by one drift of `h` (s), and clears forces.
fn impose(w: &mut World, p0: &[DVec3; 2], omega: DVec3, t: f64, h: f64) {
    let q = DQuat::from_scaled_axis(omega * t);
    for (i, &x0) in p0.iter().enumerate() {
        let x = q * x0;
        let v = omega.cross(x);
        w.particles.pos[i] = x - h * v;
        w.particles.vel[i] = v;
        w.particles.omega[i] = omega;
        w.particles.force[i] = DVec3::ZERO;
        w.particles.torque[i] = DVec3::ZERO;
    }
}

/// Rotates the pair about `axis` (unit) and returns (|S|/|S₀|, angle to R S₀ (rad), |S·n̂|/|S|,
/// the predicted first-order tilt ½ N h² (Ω·n̂)(Ω·Ŝ₀) (rad)).
fn rotate(axis: DVec3) -> (f64, f64, f64, f64) {
    let h = Oscillator::from_restitution(KN, MASS / 2.0, 0.5).duration() / 50.0;
    let omega = axis * (ANGLE / (STEPS as f64 * h));
    let half = RADIUS - 0.5 * OVERLAP;
    let p0 = [DVec3::new(-half, 0.0, 0.0), DVec3::new(half, 0.0, 0.0)];
    let mut sc = Scenario::new(material(), h);
    sc.cfg.sort_particles = false;
    sc.skin = 0.5 * RADIUS;
    for &x in &p0 {
        sc = sc.sphere(x, omega.cross(x), RADIUS, MASS).spin(omega);
    }
    let mut w = sc.build();
    w.set_threads(1);
    w.prime().expect("pair primes");
    assert_eq!(w.nl.history.len(), 1, "one candidate pair");
    let s0 = DVec3::new(0.0, 1e-6, 0.0);
    w.nl.history[0].s = s0;
    for k in 0..STEPS {
        impose(&mut w, &p0, omega, (k + 1) as f64 * h, h);
        w.step().expect("driven pair does not diverge");
    }
    let s = w.nl.history[0].s;
    let expected = DQuat::from_scaled_axis(omega * STEPS as f64 * h) * s0;
    let n = (w.particles.pos[1] - w.particles.pos[0]).normalize();
    let angle = s.cross(expected).length().atan2(s.dot(expected));
    let drift = 0.5 * STEPS as f64 * h * h * omega.dot(DVec3::X).abs() * omega.dot(s0.normalize()).abs();
    (s.length() / s0.length(), angle, s.dot(n).abs() / s.length(), drift)
}

fn run() -> Vec<Row> {
    let cases = [
        ("twist_about_normal", DVec3::X),
        ("tumble_in_plane_of_s", DVec3::Z),
        ("tumble_about_s", DVec3::Y),
        ("oblique", DVec3::new(1.0, 2.0, -1.5).normalize()),
    ];
    let mut rows = Vec::new();
    for (name, axis) in cases {
        let (len, angle, tilt, drift) = rotate(axis);
        let base = format!("objectivity/{name}");
        rows.push(Row::new(format!("{base}/length_ratio"), "1", 1.0, len, Tolerance::Relative(1e-9), SOURCE));
        if name == "oblique" {
            let src = "docs/model.md §4.1 stage order: first-order drift 1/2 N h^2 (W.n)(W.S0) (header)";
            rows.push(Row::new(
                format!("{base}/angle_to_rotated_s0"),
                "rad",
                drift,
                angle,
                Tolerance::Relative(0.01),
                src,
            ));
            rows.push(Row::new(
                format!("{base}/tilt_out_of_tangent_plane"),
                "rad",
                drift,
                tilt,
                Tolerance::Relative(0.01),
                src,
            ));
        } else {
            rows.push(Row::new(
                format!("{base}/angle_to_rotated_s0"),
                "rad",
                0.0,
                angle,
                Tolerance::Absolute(1e-6),
                SOURCE,
            ));
            rows.push(Row::new(
                format!("{base}/tilt_out_of_tangent_plane"),
                "rad",
                0.0,
                tilt,
                Tolerance::Absolute(1e-6),
                SOURCE,
            ));
        }
    }
    rows
}

#[cfg(test)]
mod tests {
    #[test]
    fn objectivity_check_passes() {
        super::super::assert_check(&super::CHECK);
    }
}
