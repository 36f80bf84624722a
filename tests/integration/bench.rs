//! `ejecta bench`: both phases at every thread count with agreeing results, and the
//! side-by-side runs of LIGGGHTS and YADE on the identical bed and step count. The bed is the
//! tiny cross-code case's lattice in a temporary bed cache, so nothing needs preparing; the
//! measurements are a few hundred steps, and no test asserts a speed.

use super::common::{ejecta, lattice_bed, root};
use ejecta::case::Case;
use ejecta::external::Engine;
use serde_json::Value;
use std::path::Path;

const CASE: &str = "tests/cases/cross-tiny.toml";

/// Writes the tiny case's lattice bed into a bed cache in `dir`; returns the case.
fn tiny_bed_cache(dir: &Path) -> Case {
    let c = Case::from_file(&root().join(CASE)).unwrap();
    let mut bed = lattice_bed(&c, 8);
    let (csv, json) = ejecta::bed::cache_paths(dir, &c.bed);
    bed.write(&csv, &json).unwrap();
    c
}

/// `ejecta bench ARGS --case CASE --beds DIR --json`, which must succeed; its JSON document.
fn bench_json(beds: &Path, args: &[&str]) -> Value {
    let out = ejecta()
        .args(["bench", "--case", CASE, "--beds"])
        .arg(beds)
        .args(args)
        .arg("--json")
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).unwrap_or_else(|e| panic!("stdout is one JSON document: {e}"))
}

fn rows<'a>(v: &'a Value, phase: &str) -> Vec<&'a Value> {
    v["results"].as_array().unwrap().iter().filter(|r| r["phase"] == phase).collect()
}

fn f(r: &Value, key: &str) -> f64 {
    r[key].as_f64().unwrap_or_else(|| panic!("{key} is a number in {r}"))
}

#[test]
fn bench_measures_both_phases_and_the_thread_counts_agree() {
    let tmp = tempfile::tempdir().unwrap();
    let c = tiny_bed_cache(tmp.path());
    let n = lattice_bed(&c, 8).particles.len();
    let v = bench_json(tmp.path(), &["--threads", "1,2", "--static-steps", "40", "--impact-ms", "0.1"]);
    let impact_steps = (1e-4 / c.h).round() as u64;
    for (phase, steps) in [("static", 40), ("impact", impact_steps)] {
        let r = rows(&v, phase);
        assert_eq!(r.len(), 2, "{phase}: one row per thread count");
        assert_eq!(r.iter().map(|r| r["threads"].as_u64().unwrap()).collect::<Vec<_>>(), [1, 2]);
        let hash = r[0]["state_hash"].as_str().unwrap();
        assert_eq!(hash.len(), 64, "{phase}: a SHA-256 of the final state");
        assert_eq!(r[1]["state_hash"].as_str().unwrap(), hash, "{phase}: 1 and 2 threads agree bit for bit");
        for r in r {
            assert_eq!(r["steps"].as_u64(), Some(steps), "{phase}");
            assert_eq!(r["n_grains"].as_u64(), Some(n as u64), "{phase}");
            let (wall, pps, ns) = (f(r, "wall_s"), f(r, "particle_steps_per_s"), f(r, "ns_per_particle_step"));
            assert!(wall > 0.0 && pps.is_finite() && pps > 0.0, "{phase}: {r}");
            assert!((pps * wall / (n as f64 * steps as f64) - 1.0).abs() < 1e-9, "{phase}: p-steps/s = N steps / wall");
            assert!((pps * ns * 1e-9 - 1.0).abs() < 1e-9, "{phase}: ns per p-step = 1e9 / p-steps/s");
            let stages = f(r, "neighbors_s") + f(r, "pairs_s") + f(r, "walls_s") + f(r, "integrate_s");
            assert!(stages > 0.0 && stages <= wall * 1.01, "{phase}: the stages lie inside the timed steps: {r}");
            // The heap by component adds up to the per-grain figure.
            let total: f64 = r["heap"].as_object().unwrap().values().map(|b| b.as_f64().unwrap()).sum();
            assert!((total / n as f64 - f(r, "heap_bytes_per_grain")).abs() < 1e-9, "{phase}: {r}");
            assert!(f(r, "heap_bytes_per_grain") > 100.0, "{phase}: at least the particle state");
        }
    }
    assert_ne!(
        rows(&v, "static")[0]["state_hash"],
        rows(&v, "impact")[0]["state_hash"],
        "the two phases integrate different worlds"
    );
    assert_eq!(v["ratios"].as_array().map(Vec::len), Some(0), "no external code without --vs");
}

#[test]
fn bench_refuses_an_unknown_code_and_a_zero_thread_count() {
    let tmp = tempfile::tempdir().unwrap();
    tiny_bed_cache(tmp.path());
    ejecta()
        .args(["bench", "--case", CASE, "--vs", "lammps"])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("possible values: liggghts, yade"));
    ejecta()
        .args(["bench", "--case", CASE, "--beds"])
        .arg(tmp.path())
        .args(["--threads", "0"])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("--threads takes positive thread counts"));
}

/// `--vs ENGINE`: the external code runs the same steps on the same grains, its rows and the
/// ratio are in the JSON, and the ratio is the rows' mean native over mean external rate.
fn check_vs(engine: Engine, test: &str) {
    if let Err(e) = ejecta::external::locate(engine) {
        super::common::skip(test, &e.to_string());
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let c = tiny_bed_cache(tmp.path());
    let n = lattice_bed(&c, 8).particles.len() as u64;
    let name = engine.name();
    let v = bench_json(tmp.path(), &["--vs", name, "--rounds", "1", "--static-steps", "200", "--impact-ms", "0.2"]);
    let ratios = v["ratios"].as_array().unwrap();
    assert_eq!(ratios.len(), 2, "static and impact: {v}");
    for (phase, ratio) in ["static", "impact"].into_iter().zip(ratios) {
        let native = rows(&v, phase);
        let ext = rows(&v, &format!("{phase}-{name}"));
        assert_eq!((native.len(), ext.len()), (1, 1), "{phase}: one round of each");
        let (nr, er) = (native[0], ext[0]);
        assert_eq!(nr["threads"].as_u64(), Some(1), "native on one thread");
        assert_eq!(er["steps"], nr["steps"], "{phase}: {name} ran the same steps (from its own loop time)");
        assert_eq!(er["n_grains"].as_u64(), Some(n), "{phase}: {name} had every grain");
        assert!(f(er, "wall_s") > 0.0 && f(er, "particle_steps_per_s") > 0.0, "{phase}: {er}");
        // Both codes take more than a megabyte: the sampled peak of their process group.
        assert!(er["peak_rss_bytes"].as_u64().is_some_and(|b| b > 1 << 20), "{phase}: {name}'s peak memory: {er}");
        assert!(nr["peak_rss_bytes"].is_null(), "native rows carry the heap breakdown instead");
        assert_eq!(ratio["engine"], name);
        assert_eq!(ratio["phase"], phase);
        let expect = f(nr, "particle_steps_per_s") / f(er, "particle_steps_per_s");
        assert!((f(ratio, "ratio") / expect - 1.0).abs() < 1e-12, "{phase}: {ratio}");
    }
    let mem = &rows(&v, &format!("static-{name}"))[0]["heap_bytes_per_grain"];
    match engine {
        Engine::Liggghts => assert!(mem.as_f64().is_some_and(|b| b > 0.0), "LIGGGHTS reports its memory: {mem}"),
        Engine::Yade => assert!(mem.is_null(), "YADE reports none (NaN, written as null): {mem}"),
        Engine::Native => unreachable!("bench --vs takes an external code"),
    }
}

#[test]
fn bench_vs_liggghts_runs_it_on_the_same_bed_and_steps() {
    check_vs(Engine::Liggghts, "bench_vs_liggghts_runs_it_on_the_same_bed_and_steps");
}

#[test]
fn bench_vs_yade_runs_it_on_the_same_bed_and_steps() {
    check_vs(Engine::Yade, "bench_vs_yade_runs_it_on_the_same_bed_and_steps");
}

/// `--from-run` measures a run's state at its checkpoint: one row per thread count, named by the
/// checkpoint's simulated time, with the share asleep and the shares of work items frozen and
/// dormant, and the thread counts agree bit for bit.
#[test]
fn bench_from_a_run_measures_its_checkpoint_state() {
    let tmp = tempfile::tempdir().unwrap();
    tiny_bed_cache(tmp.path());
    let run = tmp.path().join("run");
    let text = std::fs::read_to_string(root().join(CASE)).unwrap().replace("[run]\n", "[run]\nsleep_speed = 1e-4\n");
    let case = tmp.path().join("sleepy.toml");
    std::fs::write(&case, text).unwrap();
    // Stopped early by its wall-time limit, it leaves a checkpoint (exit 3).
    let o = ejecta()
        .arg("run")
        .arg(&case)
        .args(["--threads", "1", "--quiet", "--wall-limit", "0.3", "--beds"])
        .arg(tmp.path())
        .arg("--out")
        .arg(&run)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", String::from_utf8_lossy(&o.stderr));
    let out = ejecta()
        .args(["bench", "--threads", "1,2", "--run-steps", "30", "--json", "--from-run"])
        .arg(&run)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: Value = serde_json::from_slice(&out).unwrap();
    let r = v["results"].as_array().unwrap();
    assert_eq!(r.len(), 2, "one row per thread count: {v}");
    let t = super::common::result(&run)["sim_time_s"].as_f64().unwrap();
    for row in r {
        assert_eq!(row["phase"].as_str(), Some(format!("t={t:.4}s").as_str()), "{row}");
        assert_eq!(row["steps"].as_u64(), Some(30));
        let asleep = f(row, "asleep_fraction");
        assert!((0.0..=1.0).contains(&asleep), "{row}");
        let (frozen, dormant) = (f(row, "items_frozen_fraction"), f(row, "items_dormant_fraction"));
        assert!((0.0..=1.0).contains(&frozen) && (0.0..=frozen).contains(&dormant), "{row}");
    }
    assert_eq!(r[0]["state_hash"], r[1]["state_hash"], "1 and 2 threads agree bit for bit");
    assert_ne!(r[0]["state_hash"].as_str().unwrap().len(), 0);
}
