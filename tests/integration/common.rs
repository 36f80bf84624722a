//! Shared helpers: the ejecta binary, the repository root, skips that say why.

use ejecta::bed::{Bed, BedMeta, GRAIN_MATERIAL, packing};
use ejecta::case::Case;
use glam::DVec3;
use std::path::{Path, PathBuf};

/// Repository root (the crate's manifest directory).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `ejecta` as built for this test run, started in the repository root.
pub fn ejecta() -> assert_cmd::Command {
    let mut c = assert_cmd::Command::cargo_bin("ejecta").expect("ejecta binary");
    c.current_dir(root());
    c
}

/// The committed bed of the CI cases (`cases/ci/cone90-ps2.toml`'s recipe), found by its recipe
/// hash: `beds/` also holds other `ci-5mm` beds (the bench bed of `cases/bench/floor-5k.toml`).
pub fn ci_bed() -> PathBuf {
    let case = root().join("cases/ci/cone90-ps2.toml");
    let text = std::fs::read_to_string(&case).expect("the CI case");
    let c = ejecta::case::Case::from_toml(&text, &case).expect("the CI case resolves");
    let (csv, json) = ejecta::bed::cache_paths(&root().join("beds"), &c.bed);
    assert!(csv.exists() && json.exists(), "the committed CI bed {} and its sidecar", csv.display());
    csv
}

/// Hexagonal close-packed layers (spacing d (1 + 1e-4), so no two grains touch) resting on the
/// floor inside the container, at most `layers` layers and no grain above the rim.
pub fn lattice_bed(case: &Case, layers: usize) -> Bed {
    let r = &case.bed;
    let d = r.grain_diameter * (1.0 + 1e-4);
    let s = r.grain_diameter / 2.0;
    let dz = d * (2.0f64 / 3.0).sqrt();
    let mut p = ejecta::engine::Particles::default();
    let n = (r.container_radius / d).ceil() as i64 + 1;
    for k in 0..layers {
        let z = s * (1.0 + 1e-4) + k as f64 * dz;
        if z + s > r.container_height {
            break;
        }
        // ABAB stacking: layer B shifted into the hollows of layer A.
        let (ox, oy) = if k % 2 == 0 { (0.0, 0.0) } else { (d / 2.0, d / (2.0 * 3f64.sqrt())) };
        for j in -n..=n {
            for i in -n..=n {
                let x = ox + (i as f64 + 0.5 * (j.rem_euclid(2)) as f64) * d;
                let y = oy + j as f64 * d * 3f64.sqrt() / 2.0;
                if (x * x + y * y).sqrt() <= r.container_radius - s * (1.0 + 1e-4) {
                    p.push(DVec3::new(x, y, z), DVec3::ZERO, s, r.grain_mass, GRAIN_MATERIAL);
                }
            }
        }
    }
    let meta = BedMeta {
        format: 1,
        recipe: r.clone(),
        recipe_hash: r.hash(),
        content_hash: String::new(),
        n_grains: p.len(),
        packing: packing(&p, r),
        stages: Vec::new(),
        ejecta_version: "test lattice".into(),
        threads: 1,
        notes: vec!["hexagonal close-packed lattice built by tests/integration/common.rs (lattice_bed)".into()],
    };
    let mut bed = Bed { particles: p, meta };
    bed.meta.content_hash = ejecta::provenance::sha256_hex(ejecta::bed::grains_csv(&bed.particles));
    bed
}

/// Reports that `test` cannot run here because `reason` (an external program is missing):
/// prints `SKIPPED <test>: <reason>`, or fails the test when `EJECTA_NO_SKIP` is set (as CI sets
/// it), so a missing install step cannot pass quietly.
pub fn skip(test: &str, reason: &str) {
    if std::env::var_os("EJECTA_NO_SKIP").is_some_and(|v| !v.is_empty() && v != "0") {
        panic!("{test} cannot run: {reason} (EJECTA_NO_SKIP is set, so a skip is a failure)");
    }
    println!("SKIPPED {test}: {reason}");
}

/// The `result.json` of the run directory `dir`, as JSON.
pub fn result(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("result.json")).expect("result.json")).unwrap()
}

/// A copy of the CI cone case that stops after `max_time` seconds, written into `dir` (created).
pub fn short_case(dir: &Path, max_time: f64) -> PathBuf {
    let base = std::fs::read_to_string(root().join("cases/ci/cone90-ps2.toml")).unwrap();
    let text = base.replace("max_time = 0.08", &format!("max_time = {max_time}"));
    assert_ne!(text, base, "the CI case's max_time line changed; update this test");
    std::fs::create_dir_all(dir).unwrap();
    let p = dir.join("short.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// Asserts that the resumed run in `resumed` ended as the uninterrupted run in `straight` did:
/// marked resumed, the same final-state hash and the same series.csv.
pub fn assert_resumed_like(resumed: &Path, straight: &Path) {
    let (r, s) = (result(resumed), result(straight));
    assert_eq!(r["provenance"]["resumed"], true);
    assert_eq!(r["final_state_hash"], s["final_state_hash"], "resumed run differs from the uninterrupted one");
    assert_eq!(
        std::fs::read_to_string(resumed.join("series.csv")).unwrap(),
        std::fs::read_to_string(straight.join("series.csv")).unwrap(),
        "series differ"
    );
}

/// The step of the last restart an external run with restarts logged in run directory `run`
/// (`EJECTA_RESTART <step> <file>`), if any yet.
pub fn last_external_restart(run: &Path) -> Option<u64> {
    let log = std::fs::read_to_string(run.join("log")).unwrap_or_default();
    log.lines().rev().find_map(|l| l.strip_prefix("EJECTA_RESTART ")?.split(' ').next()?.parse::<u64>().ok())
}

/// Asserts that the resumed LIGGGHTS run in `resumed` ended as the uninterrupted one in
/// `straight` did: status ok and marked resumed, the same metrics and steps, the same
/// series.csv, and no checkpoint left.
pub fn assert_liggghts_resumed_like(resumed: &Path, straight: &Path) {
    assert_external_resumed_like(resumed, straight, 0.0);
}

/// Asserts that the resumed external run in `resumed` ended as the uninterrupted one in
/// `straight` did: status ok and marked resumed, the same steps and ejected grains, every other
/// metric and every series.csv value within `rel` of the uninterrupted one's (relative to the
/// column's largest magnitude; 0 = the same series.csv byte for byte), and no checkpoint left.
pub fn assert_external_resumed_like(resumed: &Path, straight: &Path, rel: f64) {
    let (a, b) = (result(straight), result(resumed));
    assert_eq!((b["status"].as_str(), b["provenance"]["resumed"].as_bool()), (Some("ok"), Some(true)), "{b}");
    for key in ["ejected_grains", "steps"] {
        assert_eq!(a[key], b[key], "{key}");
    }
    for key in ["ejected_mass_g", "penetration_depth_mm_final", "penetration_depth_mm_max"] {
        let (x, y) = (a[key].as_f64().unwrap(), b[key].as_f64().unwrap());
        assert!((x - y).abs() <= rel * x.abs().max(y.abs()), "{key}: {y} resumed, {x} uninterrupted");
    }
    let (sa, sb) = (
        std::fs::read_to_string(straight.join("series.csv")).unwrap(),
        std::fs::read_to_string(resumed.join("series.csv")).unwrap(),
    );
    if rel == 0.0 {
        assert_eq!(sa, sb, "the resumed run's series is the uninterrupted one's");
    } else {
        let rows = |s: &str| -> Vec<Vec<f64>> {
            s.lines().skip(1).map(|l| l.split(',').map(|x| x.parse().unwrap_or(f64::NAN)).collect()).collect()
        };
        let (ra, rb) = (rows(&sa), rows(&sb));
        assert_eq!(ra.len(), rb.len(), "series rows");
        for c in 0..ra[0].len() {
            // Empty cells (no frame at that sample) must be empty in both.
            let scale = ra.iter().map(|r| r[c].abs()).filter(|x| !x.is_nan()).fold(0.0, f64::max);
            for (x, y) in ra.iter().zip(&rb) {
                let same = (x[c].is_nan() && y[c].is_nan()) || (x[c] - y[c]).abs() <= rel * scale;
                assert!(same, "column {c}: {} resumed, {} uninterrupted", y[c], x[c]);
            }
        }
    }
    assert!(!resumed.join("checkpoint.bin").exists(), "a finished run keeps no checkpoint");
}
