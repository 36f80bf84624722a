//! Energy conservation of an elastic, frictionless granular gas in a closed box (docs/model.md §11 item 8).
//!
//! Set-up: 343 paper grains (R = 2.5 mm, 0.163 g) on a jittered 7×7×7 lattice at packing fraction
//! 0.3 in a cube of six planes, velocities uniform in [−1, 1]³ m/s, no gravity, ε_n = 1 (no
//! dashpot), μ_s = 0 (no tangential force: every step "slips" with a zero cap), μ_r = μ_t = 0.
//! k_n from the stiffness utility (v_max = 3 m/s, 3 % overlap), h = its step τ/20, then h/2, h/4.
//! The run lasts ten mean free times (λ/1 m/s, λ = 1/(√2 n π d²)), ≈ 1700 grain–grain and wall
//! collisions, split into K = 400 windows; the total energy (World::energy) is sampled at the
//! window ends.
//!
//! What is expected, and why the drift itself cannot be fitted from one run per h:
//! * KDK leapfrog conserves a shadow energy, so E(t) − E(0) carries an O(h²) offset while contacts
//!   are active (for a head-on linear contact exactly +(hω)²/8·k x²).
//! * Each completed collision leaves an energy error of random sign (it depends on where the first
//!   touch and the separation fall within a step): O(h³) for head-on contacts, but for oblique ones
//!   the kink of the linear law at x = 0 leaves an error that, in two-body tests (also with a plain
//!   20-line leapfrog outside the engine, which reproduces the engine's numbers), converges like
//!   h² for 20–40 steps per contact and only like h¹·¹–h¹·³ from ≈ 100 steps on (a C¹ law,
//!   F ∝ x², restores O(h²)). The drift over T is a random walk of these errors, so its value at
//!   one T has a random sign and size and the order fitted from three single runs scatters by ±1.
//! * The RMS of the K window increments averages K realisations and is dominated, at these
//!   resolutions, by the O(h²) offset and the O(h²) part of the collision errors: its fitted order
//!   is the gate, 2 ± 0.4 (measured 2.08 here; 1.98–2.08 over six lattice seeds, and 1.9–2.1 per
//!   halving down to h/32; with K = 100 windows the seed-to-seed scatter is ±0.2, hence K = 400).
//!   A first-order integrator, or a force depending on the predicted velocities, gives order ≈ 1.
//! * A secular (systematic) drift D gives increments ≈ D/K, i.e. |D| = √K · (√K rms): the gate
//!   |drift| ≤ 3 √K rms at h/4 holds for a random walk and fails for a systematic leak.
//! * Bound on the drift at h/4: |ΔE|/E < 1e-4 over the ten free times (measured ≈ 9e-6).
//!
//! The drift values, their fitted order (for information) and the RMS increments are reported.

use super::harness::{Rng, Scenario};
use super::{Check, Row, Tolerance};
use crate::engine::{PairMaterial, World};
use crate::model::{StiffnessInput, stiffness_utility};
use glam::DVec3;
use std::f64::consts::PI;

const SOURCE: &str = "docs/model.md §11 item 8: elastic gas conserves energy to O(h^2) (header)";
const RADIUS: f64 = 2.5e-3;
const MASS: f64 = 0.163e-3;
/// Grains per lattice edge (SIDE³ grains).
const SIDE: usize = 7;
/// Packing fraction of the gas.
const PACKING: f64 = 0.3;
/// Run length in mean free times, and number of sampling windows K.
const FREE_TIMES: f64 = 10.0;
const WINDOWS: u64 = 400;

pub(super) const CHECK: Check = Check {
    name: "energy",
    summary: "elastic frictionless gas in a box of planes: O(h^2) energy error, no secular drift",
    run,
};

/// The gas with time step `h` (s) and stiffness `kn` (N/m).
fn gas(h: f64, kn: f64, spacing: f64) -> World {
    let mat = PairMaterial { kn, kt: 2.0 / 7.0 * kn, eps_n: 1.0, eps_t: 1.0, mu_s: 0.0, mu_r: 0.0, mu_t: 0.0 };
    let l = SIDE as f64 * spacing;
    let mut sc = Scenario::new(mat, h);
    for n in [DVec3::X, DVec3::Y, DVec3::Z] {
        sc = sc.plane(DVec3::ZERO, n).plane(DVec3::splat(l), n);
    }
    let mut rng = Rng::new(1);
    let jitter = 0.45 * (spacing - 2.0 * RADIUS);
    for i in 0..SIDE {
        for j in 0..SIDE {
            for k in 0..SIDE {
                let c = (DVec3::new(i as f64, j as f64, k as f64) + 0.5) * spacing + rng.vec(jitter);
                sc = sc.sphere(c, rng.vec(1.0), RADIUS, MASS);
            }
        }
    }
    sc.skin = 0.2 * RADIUS;
    let mut w = sc.build();
    w.set_threads(1);
    w
}

/// Least-squares slope of ln y against ln x.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let n = lx.len() as f64;
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = lx.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}

fn run() -> Vec<Row> {
    let volume = 4.0 / 3.0 * PI * RADIUS.powi(3);
    let spacing = (volume / PACKING).cbrt();
    let st = stiffness_utility(&StiffnessInput {
        mass: MASS,
        radius: RADIUS,
        v_max: 3.0,
        overlap: 0.03,
        steps_per_contact: 20.0,
        gravity: 0.0,
        height: 0.0,
        packing: 0.0,
    });
    let density = PACKING / volume;
    let free_path = 1.0 / (2f64.sqrt() * density * PI * (2.0 * RADIUS).powi(2));
    let t_end = FREE_TIMES * free_path / 1.0;
    let mut rows = Vec::new();
    let (mut hs, mut drifts, mut rmss) = (Vec::new(), Vec::new(), Vec::new());
    for div in [1.0, 2.0, 4.0] {
        let h = st.time_step / div;
        let mut w = gas(h, st.kn, spacing);
        let e0 = w.energy().total();
        let per = ((t_end / h) / WINDOWS as f64).round() as u64;
        let (mut last, mut sum_sq) = (e0, 0.0);
        for _ in 0..WINDOWS {
            w.run_steps(per).expect("elastic gas does not diverge");
            let e = w.energy().total();
            sum_sq += ((e - last) / e0).powi(2);
            last = e;
        }
        let drift = (last - e0) / e0;
        let rms = (sum_sq / WINDOWS as f64).sqrt();
        let tag = format!("energy/h_div{div:.0}");
        rows.push(Row::new(format!("{tag}/drift"), "1", 0.0, drift, Tolerance::Info, SOURCE));
        rows.push(Row::new(format!("{tag}/rms_window_increment"), "1", 0.0, rms, Tolerance::Info, SOURCE));
        hs.push(h);
        drifts.push(drift.abs());
        rmss.push(rms);
    }
    rows.push(Row::new("energy/order_rms_increment", "1", 2.0, slope(&hs, &rmss), Tolerance::Absolute(0.4), SOURCE));
    rows.push(Row::new("energy/order_drift", "1", 2.0, slope(&hs, &drifts), Tolerance::Info, SOURCE));
    rows.push(Row::new("energy/drift_finest_h", "1", 0.0, drifts[2], Tolerance::Absolute(1e-4), SOURCE));
    let walk = drifts[2] / ((WINDOWS as f64).sqrt() * rmss[2]);
    rows.push(Row::new("energy/drift_over_random_walk_finest_h", "1", 0.0, walk, Tolerance::Absolute(3.0), SOURCE));
    rows
}

#[cfg(test)]
mod tests {
    #[test]
    fn energy_check_passes() {
        super::super::assert_check(&super::CHECK);
    }
}
