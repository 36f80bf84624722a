//! pkdgrav's stiffness utility (`demparams.c`, "DCR 6/27/12"; S12 Eqs. 4–5; docs/model.md §7).
//!
//! Given the most energetic particle's mass and radius, the largest expected speed and the
//! largest tolerated fractional overlap, it picks the normal stiffness
//! `k_n = max(k_kinetic, k_static)` with `k_kinetic = m (v_max/(f R))²` and
//! `k_static = a_g φ ρ H R / f`, the tangential stiffness `k_t = (2/7) k_n`, the undamped
//! equal-mass contact duration `τ = π sqrt(0.5 m / k_n)` and the time step `h = τ / N`.

use serde::Serialize;
use std::f64::consts::PI;

/// Inputs of the stiffness utility (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StiffnessInput {
    /// Mass of the most energetic particle (kg).
    pub mass: f64,
    /// Radius of that particle (m).
    pub radius: f64,
    /// Largest expected relative speed (m/s).
    pub v_max: f64,
    /// Largest tolerated overlap as a fraction of the radius (dimensionless, e.g. 0.015).
    pub overlap: f64,
    /// Steps per contact duration N (dimensionless; pkdgrav's default is 30).
    pub steps_per_contact: f64,
    /// Gravitational acceleration for the static criterion (m/s²; 0 to ignore it).
    pub gravity: f64,
    /// Height of the granular column for the static criterion (m).
    pub height: f64,
    /// Packing fraction of the column for the static criterion (dimensionless).
    pub packing: f64,
}

/// What the stiffness utility prints.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StiffnessReport {
    /// Kinetic criterion m (v_max/(f R))² (N/m).
    pub kn_kinetic: f64,
    /// Static (weight of the column) criterion a_g φ ρ H R / f (N/m).
    pub kn_static: f64,
    /// Chosen normal stiffness, the larger of the two (N/m).
    pub kn: f64,
    /// Tangential stiffness (2/7) k_n (N/m).
    pub kt: f64,
    /// Undamped equal-mass contact duration π sqrt(0.5 m / k_n) (s).
    pub contact_duration: f64,
    /// Time step τ / N (s).
    pub time_step: f64,
    /// Propagation speed through a dense packing ≈ 2R/τ (m/s).
    pub sound_speed: f64,
}

/// Runs the stiffness utility. Inputs are assumed validated (positive).
pub fn stiffness_utility(inp: &StiffnessInput) -> StiffnessReport {
    let x_max = inp.overlap * inp.radius;
    let kn_kinetic = inp.mass * (inp.v_max / x_max).powi(2);
    let density = inp.mass / (4.0 / 3.0 * PI * inp.radius.powi(3));
    let kn_static = inp.gravity * inp.packing * density * inp.height * inp.radius / inp.overlap;
    let kn = kn_kinetic.max(kn_static);
    let contact_duration = PI * (0.5 * inp.mass / kn).sqrt();
    StiffnessReport {
        kn_kinetic,
        kn_static,
        kn,
        kt: 2.0 / 7.0 * kn,
        contact_duration,
        time_step: contact_duration / inp.steps_per_contact,
        sound_speed: 2.0 * inp.radius / contact_duration,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/model.md §7.1: m = 0.163 g, R = 2.5 mm, v = 11 m/s, f = 1.52 % gives the paper's 1.37e7 N/m.
    #[test]
    fn paper_stiffness_from_utility() {
        let r = stiffness_utility(&StiffnessInput {
            mass: 0.163e-3,
            radius: 2.5e-3,
            v_max: 11.0,
            overlap: 0.0152,
            steps_per_contact: 30.0,
            gravity: 9.81,
            height: 0.15,
            packing: 0.62,
        });
        assert!((r.kn / 1.37e7 - 1.0).abs() < 0.01, "kn = {}", r.kn);
        assert!(r.kn_static < 1e3, "static criterion {}", r.kn_static);
        assert!((r.kt / r.kn - 2.0 / 7.0).abs() < 1e-15);
        // τ = π sqrt(0.5 m / k): 7.7 µs for the paper's grains
        assert!((r.contact_duration * 1e6 - 7.65).abs() < 0.1, "{}", r.contact_duration);
    }
}
