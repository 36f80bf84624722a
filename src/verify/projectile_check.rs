//! The paper's projectile check (S14 §3, Fig. "penetrate"; docs/model.md §9, §10.6): the 15 mm, 4.7 g
//! sphere at 11 m/s into a settled bed, once as a free soft sphere ([`BodyGeometry::Sphere`],
//! [`Dynamics::SixDof`], I = 0.4 M R²) and once as a closed shell wall (a [`Shell`] part,
//! [`Dynamics::Reactive1D`] along −z, the paper's quasi-reactive wall). Both use μ = m_grain in
//! their dashpots (S14) and the same grain–projectile law. S14 found final depths of 66.22 and
//! 65.31 mm in 3 mm beads; the criterion here is the brief's: the two penetrations end within one
//! grain radius of each other.
//!
//! Bed (this suite's own, small and fast; not the S14 bed): 700 grains of 5 mm (0.163 g) in a
//! container of radius 25 mm (a cylinder wall on a disk floor), laid by [`BedSpec`] on a
//! body-centred lattice (in-plane spacing 1.15 diameters, jitter 5 % of the gap, each grain
//! lowered onto those below), settled under 1 g for 50 ms (the lattice spreads and collapses into
//! a ≈ 43 mm deep packing), then quenched (velocities × 0.5 every 250 steps) until the kinetic
//! energy is below 1e-9 J per grain and left to relax freely for 2000 steps. Softer springs than
//! S14's so that it runs in a few seconds: k_n = 2e5 N/m, k_t = (2/7)k_n, ε_n = ε_t = 0.5,
//! μ_s = 0.5, μ_r = μ_t = 0, walls and projectile with the same law; h = τ/25 of the grain–grain
//! contact (τ = 68 µs). The grain–projectile overlap at first impact is ≈ 13 % of R (the run stops
//! as diverged above 50 %).
//!
//! The projectile starts 1 mm above the highest grain on the container axis. In this soft, shallow
//! bed the penetration ends within ≈ 1.3 ms at ≈ 6 mm (the whole bed takes up the momentum); the
//! bed's elastic recovery then lifts the projectile with a few tenths of m/s (≈ 0.2 % of its
//! energy), after which the free sphere rolls off the crater's rim while the one-dimensional shell
//! cannot. The depth at the end of a short run therefore compares two rebound trajectories, not the
//! projectile models; the gated quantity is the depth at which the penetration ends (the deepest
//! point of the projectile's tip below the bed's top), |d_sphere − d_shell| ≤ R_grain = 2.5 mm.
//! The end-of-run depths (20 ms after release), the free sphere's lateral drift and the bed's
//! residual kinetic energy are reported.

use super::harness::{BedSpec, settle};
use super::{Check, Row, Tolerance};
use crate::engine::body::{Body, BodyGeometry, BodyPart, Dynamics, Prescribed, ReducedMass};
use crate::engine::walls::{Shape, Shell};
use crate::engine::{PairMaterial, World};
use crate::model::Oscillator;
use glam::{DQuat, DVec3};

const SOURCE: &str = "S14 §3 (free sphere vs shell wall end at the same depth)";
/// Projectile radius (m), mass (kg), impact speed (m/s).
const RP: f64 = 7.5e-3;
const MP: f64 = 4.7e-3;
const SPEED: f64 = 11.0;
/// Grain radius (m) and mass (kg).
const RG: f64 = 2.5e-3;
const MG: f64 = 0.163e-3;
const KN: f64 = 2e5;
/// Simulated time after release (s).
const IMPACT_TIME: f64 = 0.02;
/// Threads of the bed's worlds.
const THREADS: usize = 1;

pub(super) const CHECK: Check = Check {
    name: "projectile_check",
    summary: "S14 projectile check: free soft sphere and reactive shell wall penetrate a bed to the same depth",
    run,
};

/// A projectile body of `geometry`, parked far above the bed with prescribed (no) motion until it
/// is released.
fn parked(geometry: BodyGeometry) -> Body {
    let park = DVec3::new(0.0, 0.0, 10.0);
    Body {
        name: "projectile".into(),
        geometry,
        dynamics: Dynamics::Prescribed(Prescribed::default()),
        mass: MP,
        inertia: DVec3::splat(0.4 * MP * RP * RP),
        reduced_mass: ReducedMass::Grain,
        pos: park,
        pos0: park,
        orient: DQuat::IDENTITY,
        vel: DVec3::ZERO,
        ang_mom: DVec3::ZERO,
        force: DVec3::ZERO,
        torque: DVec3::ZERO,
    }
}

/// Height of the bed's top (m): the highest grain's top.
fn bed_top(w: &World) -> f64 {
    w.particles.pos.iter().zip(&w.particles.radius).map(|(p, r)| p.z + r).fold(0.0, f64::max)
}

/// What [`impact`] measures: the deepest tip depth below the bed's top (m) and its time after
/// release (s), the tip depth at the end of the run (m), the lateral drift at the end (m) and the
/// largest overlap during the impact (fraction of the smaller radius).
struct Impact {
    deepest: f64,
    t_deepest: f64,
    end_depth: f64,
    drift: f64,
    max_overlap: f64,
}

/// Releases body `b` with `dynamics` above the bed and runs for [`IMPACT_TIME`].
fn impact(snapshot: &[u8], b: usize, dynamics: Dynamics, h: f64) -> Impact {
    let mut w = World::from_bytes(snapshot).expect("bed checkpoint restores");
    w.set_threads(THREADS);
    w.overlaps = Default::default();
    let top = bed_top(&w);
    let start = DVec3::new(0.0, 0.0, top + RP + 1e-3);
    let t0 = w.time;
    {
        let p = &mut w.bodies[b];
        p.dynamics = dynamics;
        p.pos = start;
        p.pos0 = start;
        p.vel = DVec3::new(0.0, 0.0, -SPEED);
    }
    let steps = (IMPACT_TIME / h).ceil() as u64;
    let (mut deepest, mut t_deepest) = (f64::NEG_INFINITY, 0.0);
    for _ in 0..steps {
        w.step().expect("impact does not diverge");
        let depth = top - (w.bodies[b].pos.z - RP);
        if depth > deepest {
            (deepest, t_deepest) = (depth, w.time - t0);
        }
    }
    let p = &w.bodies[b];
    Impact {
        deepest,
        t_deepest,
        end_depth: top - (p.pos.z - RP),
        drift: p.pos.truncate().length(),
        max_overlap: w.overlaps.max_ratio,
    }
}

fn run() -> Vec<Row> {
    let mat = PairMaterial { kn: KN, kt: 2.0 / 7.0 * KN, eps_n: 0.5, eps_t: 0.5, mu_s: 0.5, mu_r: 0.0, mu_t: 0.0 };
    let h = Oscillator::from_restitution(KN, 0.5 * MG, 0.5).duration() / 25.0;
    let spec = BedSpec {
        grain_radius: RG,
        grain_mass: MG,
        container_radius: 0.025,
        n_grains: 700,
        spacing: 1.15,
        jitter: 0.05,
        seed: 7,
        grain: mat,
        wall: mat,
        container: mat,
        h,
        gravity: 9.81,
    };
    let shell = Shell { centre: DVec3::ZERO, axis: DVec3::Z, radius: RP, opening_angle: 0.0 };
    let sphere_body = parked(BodyGeometry::Sphere { radius: RP, material: 1 });
    let shell_body = parked(BodyGeometry::Walls(vec![BodyPart { shape: Shape::Shell(shell), material: 1, spin: 0.0 }]));
    let mut sc = spec.scenario().body(sphere_body).body(shell_body);
    sc.skin = 0.3 * RG;
    let mut w = sc.build();
    w.set_threads(THREADS);
    let (sphere_idx, shell_idx) = (w.bodies.len() - 2, w.bodies.len() - 1);
    let collapse = (0.05 / h).ceil() as u64;
    settle(&mut w, 1e-9, collapse, 250, collapse + 40_000, 0.5);
    settle(&mut w, 0.0, 2000, 1000, 2000, 1.0);
    let ke_grain = w.kinetic_energy() / w.particles.len() as f64;
    let snapshot = w.to_bytes();

    let sphere = impact(&snapshot, sphere_idx, Dynamics::SixDof, h);
    let shell = impact(&snapshot, shell_idx, Dynamics::Reactive1D { axis: -DVec3::Z }, h);
    vec![
        Row::new(
            "projectile_check/penetration_depth",
            "m",
            shell.deepest,
            sphere.deepest,
            Tolerance::Absolute(RG),
            SOURCE,
        ),
        Row::new("projectile_check/shell/penetration_depth", "m", 0.0, shell.deepest, Tolerance::Info, SOURCE),
        Row::new("projectile_check/time_to_stop", "s", shell.t_deepest, sphere.t_deepest, Tolerance::Info, SOURCE),
        Row::new("projectile_check/end_of_run_depth", "m", shell.end_depth, sphere.end_depth, Tolerance::Info, SOURCE),
        Row::new("projectile_check/sphere/lateral_drift", "m", 0.0, sphere.drift, Tolerance::Info, SOURCE),
        Row::new(
            "projectile_check/max_overlap_ratio",
            "1",
            shell.max_overlap,
            sphere.max_overlap,
            Tolerance::Info,
            SOURCE,
        ),
        Row::new("projectile_check/bed/residual_ke_per_grain", "J", 0.0, ke_grain, Tolerance::Info, SOURCE),
    ]
}

#[cfg(test)]
mod tests {
    #[test]
    fn projectile_check_passes() {
        super::super::assert_check(&super::CHECK);
    }
}
