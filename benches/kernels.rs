//! Kernel-level benchmarks of the native engine, run with `cargo bench`:
//!
//! * `contact/evaluate`: one particle–particle contact of the SSDEM law (normal spring–dashpot,
//!   tangential spring re-oriented in two stages, Coulomb cap), PS2 constants, k_n = 1.37e7 N/m;
//! * `contact/advance_spring`: the two-stage re-orientation of the tangential spring alone;
//! * `neighbors/rebuild`: a full rebuild of the pair and wall-candidate lists of the CI bed
//!   (4,751 5-mm grains, committed under `beds/`);
//! * `world/step`: ten steps of the settled CI bed, one thread, the paper's k_n and time step.
//!
//! Whole-run throughput with stage times and memory is `ejecta bench`; these isolate the kernels
//! so a change to one of them is measured without the rest of the step.

use criterion::{Criterion, criterion_group, criterion_main};
use ejecta::bed::Bed;
use ejecta::case::Case;
use ejecta::engine::contact::{self, ContactOptions, Geometry, History, Kinematics, PairLaw, PairMaterial};
use ejecta::engine::neighbors::NeighborList;
use ejecta::runner::native;
use glam::DVec3;
use std::hint::black_box;
use std::path::Path;

/// The CI cone case and its committed bed, static (projectile parked above the bed).
fn ci_world() -> ejecta::engine::World {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let case = Case::from_file(&root.join("cases/ci/cone90-ps2.toml")).expect("CI case parses");
    let bed = Bed::load_cached(&root.join("beds"), &case.bed)
        .expect("CI bed readable")
        .expect("CI bed committed under beds/");
    let (w, _, _) = native::build_world(&ejecta::bench::static_case(&case, 10), &bed);
    w
}

/// A typical grain–grain contact of a settled 5-mm bed: 1 µm overlap, slow relative motion.
fn contact_inputs() -> (PairLaw, Geometry, Kinematics, History) {
    let kn = 1.37e7;
    let law = PairLaw::from(&PairMaterial {
        kn,
        kt: 2.0 / 7.0 * kn,
        eps_n: 0.95,
        eps_t: 0.65,
        mu_s: 0.09,
        mu_r: 0.0,
        mu_t: 0.0,
    });
    let n = DVec3::new(0.3, -0.2, 0.93).normalize();
    let s = 2.5e-3;
    let geom = Geometry {
        n,
        overlap: 1e-6,
        lp: s - 5e-7,
        ln: s - 5e-7,
        roll_lp: 0.0,
        roll_ln: 0.0,
        rc: 0.0,
        sqrt_mu: (0.5 * 1.63e-4_f64).sqrt(),
    };
    let kin = Kinematics {
        u: DVec3::new(1e-4, 2e-5, -3e-5),
        spin_sum: DVec3::new(0.02, -0.01, 0.005),
        v_rot: DVec3::ZERO,
        roll_compliance: 0.0,
        twist_rate: 0.0,
        twist_compliance: 0.0,
    };
    let hist =
        History { s: DVec3::new(1e-8, -2e-8, 0.0), n_old: (n + DVec3::new(1e-6, 0.0, 0.0)).normalize(), age: 40 };
    (law, geom, kin, hist)
}

fn bench_contact(c: &mut Criterion) {
    let (law, geom, kin, hist0) = contact_inputs();
    let opts = ContactOptions::default();
    let h = 1.53e-7;
    c.bench_function("contact/evaluate", |b| {
        b.iter(|| {
            let mut hist = hist0;
            black_box(contact::evaluate(&law, &opts, black_box(&geom), black_box(&kin), &mut hist, h))
        })
    });
    c.bench_function("contact/advance_spring", |b| {
        b.iter(|| {
            let mut hist = hist0;
            contact::tangential::advance_spring(&mut hist, black_box(geom.n), kin.spin_sum, kin.u, h);
            black_box(hist)
        })
    });
}

fn bench_world(c: &mut Criterion) {
    let w0 = ci_world();
    let mut g = c.benchmark_group("neighbors");
    g.sample_size(20);
    g.bench_function("rebuild", |b| {
        let shapes: Vec<_> = w0.bodies.iter().flat_map(|body| body.world_shapes()).collect();
        let mut particles = w0.particles.clone();
        let mut nl = NeighborList::new(w0.cfg.skin, true);
        nl.rebuild(&mut particles, &shapes);
        b.iter(|| black_box(nl.rebuild(&mut particles, &shapes)))
    });
    g.finish();
    let mut g = c.benchmark_group("world");
    g.sample_size(20);
    g.bench_function("step_x10_ci_bed", |b| {
        let mut w = ejecta::engine::World::from_bytes(&w0.to_bytes()).expect("round trip");
        w.set_threads(1);
        w.step().expect("primes");
        b.iter(|| w.run_steps(10).expect("steps"))
    });
    g.finish();
}

criterion_group!(benches, bench_contact, bench_world);
criterion_main!(benches);
