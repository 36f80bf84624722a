//! Determinism of the engine (design: fixed-chunk reductions, pair-ordered gathers; world.rs
//! header): the same run gives the bit-identical [`World::state_hash`] on any number of threads,
//! and a checkpoint taken mid-run ([`World::to_bytes`] / [`World::from_bytes`]) continues exactly
//! like the uninterrupted run.
//!
//! Set-up: 1200 grains of 5 mm (three chunks of 512, so the parallel paths really split) laid by
//! [`BedSpec`] in a 25 mm container (cylinder + disk), with random velocities up to 1 m/s and
//! spins up to 300 rad/s, full friction (μ_s = 0.5, ε_t = 0.5, μ_r = μ_t = 0.1), gravity, and a
//! free six-degree-of-freedom sphere (15 mm, 4.7 g) dropped into them at 2 m/s; particle sorting
//! on (the neighbour list re-orders the grains at every rebuild; the rebuild count is reported).
//! 1000 steps of h = τ/25 (τ the grain–grain contact duration).
//!
//! Rows (1 = equal hashes, 0 = different; tolerance 0): 1 thread vs 2 threads, 1 thread vs
//! rayon's global pool, and checkpoint after 500 steps then 500 more steps vs 1000 steps straight
//! (1 thread and 2 threads on the two sides). A control row checks that the hash notices a one-ulp
//! change of one grain's initial velocity.

use super::harness::{BedSpec, Rng};
use super::{Check, Row, Tolerance};
use crate::engine::body::{Body, BodyGeometry, Dynamics, Prescribed, ReducedMass};
use crate::engine::{PairMaterial, World};
use crate::model::Oscillator;
use glam::{DQuat, DVec3};

const SOURCE: &str = "engine design: deterministic reductions and exact checkpoints";
const RG: f64 = 2.5e-3;
const MG: f64 = 0.163e-3;
const KN: f64 = 2e5;
const STEPS: u64 = 1000;

pub(super) const CHECK: Check = Check {
    name: "determinism",
    summary: "same state hash for 1 and 2 threads, and across a mid-run checkpoint round trip",
    run,
};

/// The dynamic test world, on `threads` threads (0 = rayon's global pool).
fn world(threads: usize) -> World {
    let mat = PairMaterial { kn: KN, kt: 2.0 / 7.0 * KN, eps_n: 0.5, eps_t: 0.5, mu_s: 0.5, mu_r: 0.1, mu_t: 0.1 };
    let h = Oscillator::from_restitution(KN, 0.5 * MG, 0.5).duration() / 25.0;
    let spec = BedSpec {
        grain_radius: RG,
        grain_mass: MG,
        container_radius: 0.025,
        n_grains: 1200,
        spacing: 1.15,
        jitter: 0.5,
        seed: 3,
        grain: mat,
        wall: mat,
        container: mat,
        h,
        gravity: 9.81,
    };
    let (r, m) = (7.5e-3, 4.7e-3);
    let mut ball = Body::walls("ball", Vec::new(), Prescribed::default());
    ball.geometry = BodyGeometry::Sphere { radius: r, material: 1 };
    ball.dynamics = Dynamics::SixDof;
    ball.mass = m;
    ball.inertia = DVec3::splat(0.4 * m * r * r);
    ball.reduced_mass = ReducedMass::True;
    ball.pos = DVec3::new(0.004, -0.003, 0.09);
    ball.pos0 = ball.pos;
    ball.orient = DQuat::IDENTITY;
    ball.vel = DVec3::new(0.1, 0.0, -2.0);
    let mut sc = spec.scenario().body(ball);
    sc.skin = 0.2 * RG;
    let mut w = sc.build();
    let mut rng = Rng::new(11);
    for i in 0..w.particles.len() {
        w.particles.vel[i] = rng.vec(1.0);
        w.particles.omega[i] = rng.vec(300.0);
    }
    w.set_threads(threads);
    w
}

fn same(a: &str, b: &str) -> f64 {
    if a == b { 1.0 } else { 0.0 }
}

fn run() -> Vec<Row> {
    let mut one = world(1);
    one.run_steps(STEPS).expect("determinism run does not diverge");
    let reference = one.state_hash();
    let rebuilds = one.nl.rebuilds as f64;

    let mut two = world(2);
    two.run_steps(STEPS).expect("determinism run does not diverge");
    let mut global = world(0);
    global.run_steps(STEPS).expect("determinism run does not diverge");

    let mut nudged = world(1);
    nudged.particles.vel[600].x = f64::from_bits(nudged.particles.vel[600].x.to_bits() + 1);
    nudged.run_steps(STEPS).expect("determinism run does not diverge");

    let mut first = world(1);
    first.run_steps(STEPS / 2).expect("determinism run does not diverge");
    let bytes = first.to_bytes();
    let mut resumed = World::from_bytes(&bytes).expect("checkpoint restores");
    resumed.set_threads(2);
    resumed.run_steps(STEPS - STEPS / 2).expect("determinism run does not diverge");

    vec![
        Row::new(
            "determinism/threads_1_vs_2",
            "1",
            1.0,
            same(&reference, &two.state_hash()),
            Tolerance::Absolute(0.0),
            SOURCE,
        ),
        Row::new(
            "determinism/threads_1_vs_global_pool",
            "1",
            1.0,
            same(&reference, &global.state_hash()),
            Tolerance::Absolute(0.0),
            SOURCE,
        ),
        Row::new(
            "determinism/checkpoint_round_trip",
            "1",
            1.0,
            same(&reference, &resumed.state_hash()),
            Tolerance::Absolute(0.0),
            SOURCE,
        ),
        Row::new(
            "determinism/one_ulp_nudge_changes_hash",
            "1",
            1.0,
            1.0 - same(&reference, &nudged.state_hash()),
            Tolerance::Absolute(0.0),
            SOURCE,
        ),
        Row::new("determinism/neighbour_rebuilds", "1", 0.0, rebuilds, Tolerance::Info, SOURCE),
        Row::new("determinism/max_overlap_ratio", "1", 0.0, one.overlaps.max_ratio, Tolerance::Info, SOURCE),
    ]
}

#[cfg(test)]
mod tests {
    #[test]
    fn determinism_check_passes() {
        super::super::assert_check(&super::CHECK);
    }
}
