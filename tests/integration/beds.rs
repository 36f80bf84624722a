//! Bed preparation: every stage of the procedure on a tiny cup, the bed it leaves, and
//! checkpoints — a preparation stopped by its wall limit and continued, any number of times and on
//! another thread count, gives the same bed bit for bit as one uninterrupted preparation.

use super::common::{ejecta, root};
use ejecta::bed::prepare::{self, PrepOptions, Prepared};
use ejecta::bed::{Bed, BedMeta};
use ejecta::case::Case;
use ejecta::progress::Silent;
use std::time::Duration;

const TINY: &str = "tests/cases/bed-tiny.toml";

fn tiny() -> Case {
    Case::from_file(&root().join(TINY)).expect("tiny bed case")
}

/// The bed a preparation left: all grains at rest inside the container and below the rim.
fn check_bed(b: &Bed) {
    let r = &b.meta.recipe;
    let names: Vec<&str> = b.meta.stages.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["pour", "shake", "unshake", "settle", "resettle"]);
    for s in &b.meta.stages {
        assert!(
            !s.ended_by.contains("max_stage_time"),
            "stage {} did not reach its end criterion: {}",
            s.name,
            s.ended_by
        );
    }
    let last = b.meta.stages.last().unwrap();
    assert!(last.ke_per_grain < r.settle_ke_per_grain, "{last:?}");
    assert_eq!(last.kn, r.final_kn);
    for (i, x) in b.particles.pos.iter().enumerate() {
        assert!(x.z <= r.container_height && x.z >= 0.99 * r.grain_diameter / 2.0, "grain {i} at z = {} m", x.z);
        assert!(x.x.hypot(x.y) <= r.container_radius, "grain {i} outside the container: {x:?}");
    }
    // A full cup: the surface at the rim, packed like a poured and shaken bed of a cup only eight
    // grains wide (wall-dominated, so below the paper's 0.62).
    let p = &b.meta.packing;
    assert!(p.global > 0.50 && p.global < 0.66, "global packing {}", p.global);
    assert!((p.surface_height - r.container_height).abs() < r.grain_diameter, "surface at {} m", p.surface_height);
}

#[test]
fn preparation_continued_from_checkpoints_gives_the_same_bed_bit_for_bit() {
    let case = tiny();
    let one = prepare::prepare(&case.bed, 1, &mut Silent).unwrap();
    check_bed(&one);
    let tmp = tempfile::tempdir().unwrap();
    let ckpt = prepare::checkpoint_path(tmp.path(), &case.bed);
    // A zero wall limit stops every invocation at its first stage check, so the preparation is
    // continued from a checkpoint a hundred times or more, across every stage boundary.
    let opts = PrepOptions {
        threads: 2,
        checkpoint: Some(ckpt.clone()),
        checkpoint_every: None,
        wall_limit: Some(Duration::ZERO),
        ..PrepOptions::default()
    };
    let mut invocations = 0;
    let resumed = loop {
        invocations += 1;
        assert!(invocations < 10_000, "the preparation does not progress");
        match prepare::prepare_with(&case.bed, &opts, &mut Silent).unwrap() {
            Prepared::Done(b) => break *b,
            Prepared::Interrupted { checkpoint, cause, .. } => {
                assert_eq!(checkpoint.as_ref(), Some(&ckpt));
                assert_eq!(cause, prepare::StopCause::WallLimit);
            }
        }
    };
    assert!(invocations > 100, "{invocations} invocations");
    assert!(!ckpt.exists(), "the checkpoint is removed once the bed is complete");
    let (mut a, mut b) = (one.clone(), resumed.clone());
    let (csv_a, csv_b) = (tmp.path().join("a.csv"), tmp.path().join("b.csv"));
    a.write(&csv_a, &csv_a.with_extension("json")).unwrap();
    b.write(&csv_b, &csv_b.with_extension("json")).unwrap();
    assert_eq!(a.meta.content_hash, b.meta.content_hash, "resumed bed differs from the uninterrupted one");
    assert_eq!(std::fs::read(&csv_a).unwrap(), std::fs::read(&csv_b).unwrap());
    let steps = |m: &BedMeta| m.stages.iter().map(|s| (s.name.clone(), s.steps)).collect::<Vec<_>>();
    assert_eq!(steps(&a.meta), steps(&b.meta));
    assert!(
        b.meta.notes.iter().any(|n| n.contains(&format!("prepared in {invocations} invocations"))),
        "{:?}",
        b.meta.notes
    );
}

#[test]
fn bed_command_stops_at_its_wall_limit_and_continues_when_run_again() {
    let tmp = tempfile::tempdir().unwrap();
    let beds = tmp.path().to_str().unwrap();
    let out = ejecta().args(["bed", TINY, "--beds", beds, "--threads", "1", "--wall-limit", "0"]).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{err}");
    assert!(
        err.contains("stopped by the wall limit in stage pour") && err.contains("run the same command again"),
        "{err}"
    );
    let ckpt = prepare::checkpoint_path(tmp.path(), &tiny().bed);
    assert!(ckpt.exists(), "{err}");

    let out = ejecta().args(["bed", TINY, "--beds", beds, "--threads", "1", "--json"]).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("continuing the preparation"), "{err}");
    let meta: BedMeta = serde_json::from_slice(&out.stdout).unwrap();
    assert!(meta.notes.iter().any(|n| n.contains("prepared in 2 invocations")), "{:?}", meta.notes);
    assert!(!ckpt.exists());
    let (csv, json) = ejecta::bed::cache_paths(tmp.path(), &tiny().bed);
    let b = Bed::read(&csv, &json, Some(&tiny().bed.hash())).unwrap();
    check_bed(&b);
    // The soft stages end with the packing printed before the re-settle; the grain count is final
    // there, so its global packing is the bed's.
    assert_ne!(meta.recipe.prep_kn, meta.recipe.final_kn, "the tiny recipe re-settles");
    let line = format!("packing at the soft k_n = 5e4 N/m: {:.4} global", b.meta.packing.global);
    assert!(err.contains(&line), "{line:?} not in {err}");
    // The cup is too small for a core region away from walls, floor and surface: the core
    // packing is undefined (null in JSON) and the bed file still reads back.
    assert!(b.meta.packing.core.is_nan());
}

/// Regression (procedure 6): the container jumped by A sin(ω t_start) in one step when the
/// shaking started at t_start ≠ 0, and back when it ended, throwing grains out.
#[test]
fn shaking_starts_and_ends_at_the_containers_placement() {
    let r = Case::from_file(&root().join("tests/cases/bed-tiny.toml")).expect("tiny bed case").bed;
    for t0 in [0.0, 0.21, 0.47, 1.234_567] {
        let m = ejecta::bed::prepare::shake_motion(&r, t0);
        assert!(m.displacement(t0).length() < 1e-15, "t0 = {t0}: {:?}", m.displacement(t0));
        let period = 1.0 / r.shake_frequency;
        for n in 1..=r.shake_cycles {
            let d = m.displacement(t0 + n as f64 * period).length();
            assert!(d < 1e-12 * r.shake_amplitude.max(1e-3) * 1e3, "after {n} cycles: {d} m");
        }
        let peak = m.displacement(t0 + period / 4.0).z;
        assert!((peak - r.shake_amplitude).abs() < 1e-12, "peak {peak} m vs A = {} m", r.shake_amplitude);
    }
}

/// A bed stored gzip-compressed (`<stem>.bed.csv.gz`) loads from the cache with the same content
/// hash and grains as the plain CSV; a damaged compressed file is refused.
#[test]
fn a_compressed_bed_loads_with_its_content_hash_and_a_damaged_one_is_refused() {
    use std::io::Write;
    let c = tiny();
    let tmp = tempfile::tempdir().unwrap();
    let mut bed = super::common::lattice_bed(&c, 4);
    let (csv, json) = ejecta::bed::cache_paths(tmp.path(), &c.bed);
    bed.write(&csv, &json).unwrap();
    let text = std::fs::read(&csv).unwrap();
    let gz = ejecta::bed::compressed_path(&csv);
    let mut enc = flate2::write::GzEncoder::new(std::fs::File::create(&gz).unwrap(), flate2::Compression::best());
    enc.write_all(&text).unwrap();
    enc.finish().unwrap();
    std::fs::remove_file(&csv).unwrap();
    let loaded = Bed::load_cached(tmp.path(), &c.bed).unwrap().expect("found compressed");
    assert_eq!(loaded.meta.content_hash, bed.meta.content_hash);
    assert_eq!(loaded.particles.pos, bed.particles.pos);
    let mut bytes = std::fs::read(&gz).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0xff;
    std::fs::write(&gz, &bytes).unwrap();
    assert!(Bed::load_cached(tmp.path(), &c.bed).is_err(), "a damaged compressed bed is refused");
}
