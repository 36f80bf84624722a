//! Static load: a sphere resting on a plane, and a column of three spheres on a plane, under
//! gravity.
//!
//! Source: docs/model.md §11 item 3 (x_eq = m g / k_n; a column carries the weight of the grains above each
//! contact, "Janssen-free linear stacking"), from the force balance of the linear spring of S12
//! Eq. 16 (the dashpot vanishes at rest).
//!
//! Set-up: the paper's 5 mm grain (0.163 g) with the paper's k_n = 1.37e7 N/m (docs/model.md §7.1),
//! ε_n = 0.5 so the oscillation started by releasing the grains at zero overlap decays, h = τ/50
//! of the grain–wall contact (S12 Eq. 39). The grains start touching, at rest; the run lasts
//! 10 000 steps ≈ 2.2 ms, more than 30 e-folding times of the slowest column mode, so the residual
//! oscillation is far below the tolerance (the residual speed is reported).
//!
//! Expected: plane contact x = n m g/k_n (n grains above it), pair contacts x = n m g/k_n, the
//! plane's reaction −n m g ẑ. Tolerance: overlaps and reaction within 0.1 %.

use super::harness::{Scenario, body_reaction, index_of};
use super::{Check, Row, Tolerance};
use crate::engine::{PairMaterial, World};
use crate::model::Oscillator;
use glam::DVec3;

const SOURCE: &str = "docs/model.md §11 item 3: x = m g / k_n";
const RADIUS: f64 = 2.5e-3;
const MASS: f64 = 0.163e-3;
const KN: f64 = 1.37e7;
const G: f64 = 9.81;
const STEPS: u64 = 10_000;

pub(super) const CHECK: Check = Check {
    name: "rest",
    summary: "sphere and 3-sphere column resting on a plane: overlap = n m g / k_n, reaction = n m g",
    run,
};

fn material() -> PairMaterial {
    PairMaterial { kn: KN, kt: 2.0 / 7.0 * KN, eps_n: 0.5, eps_t: 1.0, mu_s: 0.5, mu_r: 0.0, mu_t: 0.0 }
}

/// Settles `n` grains stacked on the plane z = 0 and returns the world.
fn settle(n: usize) -> World {
    let h = Oscillator::from_restitution(KN, MASS, 0.5).duration() / 50.0;
    let mut sc = Scenario::new(material(), h).plane(DVec3::ZERO, DVec3::Z);
    sc.gravity = DVec3::new(0.0, 0.0, -G);
    for k in 0..n {
        sc = sc.sphere(DVec3::new(0.0, 0.0, RADIUS * (1.0 + 2.0 * k as f64)), DVec3::ZERO, RADIUS, MASS);
    }
    let mut w = sc.build();
    w.set_threads(1);
    w.run_steps(STEPS).expect("resting grains do not diverge");
    w
}

fn run() -> Vec<Row> {
    let mut rows = Vec::new();
    for n in [1usize, 3] {
        let w = settle(n);
        let base = if n == 1 { "rest/sphere".to_string() } else { format!("rest/column{n}") };
        let z: Vec<f64> = (0..n as u32).map(|id| w.particles.pos[index_of(&w, id)].z).collect();
        let x_eq = MASS * G / KN;
        rows.push(Row::new(
            format!("{base}/plane_overlap"),
            "m",
            n as f64 * x_eq,
            RADIUS - z[0],
            Tolerance::Relative(1e-3),
            SOURCE,
        ));
        for k in 1..n {
            let above = (n - k) as f64;
            rows.push(Row::new(
                format!("{base}/pair{k}_overlap"),
                "m",
                above * x_eq,
                2.0 * RADIUS - (z[k] - z[k - 1]),
                Tolerance::Relative(1e-3),
                SOURCE,
            ));
        }
        let reaction = -body_reaction(&w, 0).z;
        rows.push(Row::new(
            format!("{base}/plane_reaction"),
            "N",
            n as f64 * MASS * G,
            reaction,
            Tolerance::Relative(1e-3),
            SOURCE,
        ));
        let v_max = w.particles.vel.iter().map(|v| v.length()).fold(0.0, f64::max);
        rows.push(Row::new(format!("{base}/residual_speed"), "m/s", 0.0, v_max, Tolerance::Info, SOURCE));
    }
    rows
}

#[cfg(test)]
mod tests {
    #[test]
    fn rest_check_passes() {
        super::super::assert_check(&super::CHECK);
    }
}
