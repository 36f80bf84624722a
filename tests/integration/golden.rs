//! The golden regression test of the physics (src/golden.rs; docs/validation.md, "Golden
//! regression test"): the first 3 ms of the CI cone impact (`cases/ci/cone90-ps2.toml`, one
//! thread) on the committed CI bed, whose depth and ejected-mass series must stay within
//! per-sample tolerances of `reference/golden/ci-cone90.toml`.
//!
//! Measured when blessing (2026-12-21; the file's `[measured]` table, and per sample its rows):
//!
//! * a 1 % change of k_n (every pair, same bed and time step) moves the depth by 1.5e-5 mm at
//!   0.20 ms (the first contact falls between 0.15 and 0.20 ms), 1.6e-3 mm at 0.40 ms and 1.5e-3–5.5e-3 mm up to 1.15 ms;
//! * harmless numerical noise (2 threads: bit-identical; every grain coordinate moved by up to
//!   1e-12 m, three seeds; the impact point moved by ±1e-9 m) moves it by 4e-9 mm at 0.20 ms,
//!   3e-7 mm at 0.40 ms and at most 5.5e-4 mm up to 1.15 ms; a genuine reordering of every force
//!   sum (grains left unsorted, not used to set the tolerances) by 0 up to 0.5 ms and at most
//!   2.1e-5 mm up to 1.15 ms.
//!
//! Chaos amplifies the noise (2–8× per 50 µs at first) until it overtakes the k_n effect after
//! ≈ 1.2 ms (at 3 ms: noise 0.066 mm, k_n 0.059 mm, reordering 0.025 mm of 9.2 mm). The depth
//! tolerance, 5 × the noise envelope (at least 1 nm), thus catches k_n × 1.01 at 20 of the 62
//! samples (0.20–1.15 ms, by 1.1–1233 × the tolerance) and k_n × 0.99 at 22, while the
//! reordered run stays within about 0.1 of it. The ejected mass is counted in whole grains (0.163 g):
//! noise and k_n ±1 % both shift it by up to 4 grains, so its tolerance (3 × the noise, at least
//! 2 grains; the reordered run reaches 0.25 of it) guards only against gross changes.

use super::common::{ci_bed, ejecta, root};
use ejecta::bed::Bed;
use ejecta::case::Case;
use ejecta::golden::{self, Comparison, Golden, Variant};
use predicates::prelude::*;
use std::path::PathBuf;

fn golden_file() -> PathBuf {
    root().join(golden::DEFAULT_FILE)
}

/// The committed golden file, its case and the CI bed (found as the other CI tests find it).
fn inputs() -> (Golden, Case, Bed) {
    let bed = ci_bed();
    golden::load(&golden_file(), bed.parent()).expect("the golden file, its case and the CI bed load")
}

fn summary(c: &Comparison) -> String {
    let failed: Vec<String> = c
        .failures()
        .take(8)
        .map(|r| format!("{} at {:.3} ms: {:+.3e} (tol {:.3e})", r.quantity, r.t_s * 1e3, r.difference, r.tolerance))
        .collect();
    format!("{} of {} rows failed: {}", c.failures().count(), c.rows.len(), failed.join("; "))
}

/// The current code reproduces the golden series; the state hash is printed (informational).
#[test]
fn golden_check_passes_on_the_current_code() {
    let bed = ci_bed();
    let c = golden::check(&golden_file(), bed.parent(), &Variant::plain(1)).unwrap();
    println!("golden state hash {}, measured {} ({:.1} s)", c.golden_hash, c.measured_hash, c.wall_time_s);
    for n in &c.notes {
        println!("note: {n}");
    }
    assert!(c.rows.iter().any(|r| r.quantity == "depth_mm") && c.rows.iter().any(|r| r.quantity == "ejected_g"));
    assert!(c.passed(), "{}", summary(&c));
}

/// k_n × 1.01 (every pair; same bed and time step) fails the check on the depth, within the
/// window the golden file states.
#[test]
fn golden_check_fails_on_a_one_percent_stiffness_change() {
    let (g, case, bed) = inputs();
    let c = golden::check_case(&g, &case, &bed, &Variant::stiffness(1.01)).unwrap();
    assert!(!c.passed(), "a 1 % stiffer k_n passed the golden check");
    let [a, b] = g.measured.window_ms;
    let depth: Vec<_> = c.failures().filter(|r| r.quantity == "depth_mm").collect();
    assert!(depth.len() >= 3, "{}", summary(&c));
    assert!(depth.iter().all(|r| r.t_s * 1e3 >= a - 1e-9), "{}", summary(&c));
    assert!(depth.iter().any(|r| r.t_s * 1e3 <= b + 1e-9), "{}", summary(&c));
    assert!(c.failures().all(|r| r.quantity != "time_s"), "same time grid: {}", summary(&c));
}

/// Every force sum in another order (grains not sorted into cell order, as after a kernel
/// rewrite) passes: that run is not used to set the tolerances.
#[test]
fn golden_check_passes_with_reordered_sums() {
    let (g, case, bed) = inputs();
    let c = golden::check_case(&g, &case, &bed, &golden::reordering_variant()).unwrap();
    assert_ne!(c.measured_hash, c.golden_hash, "reordered sums change the bits");
    assert!(c.passed(), "{}", summary(&c));
}

/// `golden bless` refuses to run without a reason, or with a blank one, and writes nothing.
#[test]
fn golden_bless_refuses_without_a_reason() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("golden.toml");
    ejecta()
        .args(["golden", "bless", "--golden"])
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--reason"));
    ejecta()
        .args(["golden", "bless", "--reason", "  ", "--golden"])
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("re-blessed only with a reason"));
    assert!(!out.exists(), "nothing written");
}

/// `golden check` prints every compared quantity and exits 0 on a pass and 1 on a failure: on a
/// copy of the golden file cut to its first 0.15 ms (4 samples, a fraction of a second), then
/// with one golden depth moved by twice its tolerance.
#[test]
fn golden_check_command_prints_each_quantity_and_sets_the_exit_code() {
    let tmp = tempfile::tempdir().unwrap();
    let mut g = Golden::read(&golden_file()).unwrap();
    g.series.rows.truncate(4);
    g.max_time_s = g.series.rows[3].t_s;
    g.case = root().join("cases/ci/cone90-ps2.toml").display().to_string();
    g.beds = ci_bed().parent().unwrap().display().to_string();
    let path = tmp.path().join("short.toml");
    std::fs::write(&path, g.to_toml()).unwrap();
    let out = ejecta().args(["golden", "check", "--golden"]).arg(&path).assert().success().get_output().stdout.clone();
    let text = String::from_utf8(out).unwrap();
    assert!(text.contains("difference") && text.contains("tolerance"), "{text}");
    assert_eq!(text.lines().filter(|l| l.starts_with("depth_mm") && l.ends_with("pass")).count(), 4, "{text}");
    assert_eq!(text.lines().filter(|l| l.starts_with("ejected_g") && l.ends_with("pass")).count(), 4, "{text}");
    assert!(text.contains("PASS"), "{text}");

    g.series.rows[2].depth_mm += 2.0 * g.series.rows[2].depth_tol_mm;
    std::fs::write(&path, g.to_toml()).unwrap();
    let out = ejecta().args(["golden", "check", "--golden"]).arg(&path).assert().code(1).get_output().stdout.clone();
    let text = String::from_utf8(out).unwrap();
    assert_eq!(text.lines().filter(|l| l.starts_with("depth_mm") && l.ends_with("FAIL")).count(), 1, "{text}");
    assert!(text.lines().last().is_some_and(|l| l.ends_with("FAIL")), "{text}");
}
