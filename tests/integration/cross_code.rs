//! Cross-code runs: the generated LIGGGHTS and YADE decks (golden snapshots, so a deck change is a
//! reviewed diff; `EJECTA_BLESS=1` rewrites them), real runs of both codes on a tiny case, failure
//! detection, and the binary-collision calibration.
//!
//! The codes run only where they are installed (CI installs both); otherwise each test prints
//! `SKIPPED <test>: <reason>` and returns. Beds are built here as a deterministic hexagonal
//! close-packed lattice inside the container, so no preparation is needed and the golden files
//! do not depend on the bed procedure.

use super::common::{ejecta, lattice_bed, root};
use ejecta::bed::{Bed, GRAIN_MATERIAL, packing};
use ejecta::case::Case;
use ejecta::external::calibration;
use ejecta::external::{self, DeckOptions, Engine, Pair, RunOptions};
use ejecta::rundir::Status;
use glam::DVec3;
use predicates::prelude::*;
use std::path::Path;
use std::time::Duration;

fn case(rel: &str) -> Case {
    Case::from_file(&root().join(rel)).unwrap()
}

fn available(engine: Engine, test: &str) -> bool {
    match ejecta::external::locate(engine) {
        Ok(_) => true,
        Err(e) => {
            super::common::skip(test, &e.to_string());
            false
        }
    }
}

// ---------------------------------------------------------------- golden decks

/// Files compared verbatim; every other deck file is compared by its SHA-256 in `files.sha256`.
const VERBATIM: [&str; 3] = ["in.liggghts", "impact.py", "deck.json"];

fn check_golden(engine: Engine) {
    let c = case("cases/ci/cone90-ps2.toml");
    let bed = lattice_bed(&c, 2);
    let deck = external::deck(engine, &c, &bed, &DeckOptions::default()).unwrap();
    let dir = root().join("tests/golden").join(engine.name());
    let mut expected: Vec<(String, String)> = Vec::new();
    let mut sums = String::new();
    for (name, text) in &deck.files {
        if VERBATIM.contains(&name.as_str()) {
            // The crate version appears in the header; keep goldens stable across version bumps.
            expected.push((name.clone(), text.replace(ejecta::provenance::VERSION, "VERSION")));
        } else {
            sums.push_str(&format!("{}  {name}\n", ejecta::provenance::sha256_hex(text)));
        }
    }
    expected.push(("files.sha256".into(), sums));
    if std::env::var_os("EJECTA_BLESS").is_some() {
        std::fs::create_dir_all(&dir).unwrap();
        for (name, text) in &expected {
            std::fs::write(dir.join(name), text).unwrap();
        }
        println!("blessed {}", dir.display());
        return;
    }
    for (name, text) in &expected {
        let path = dir.join(name);
        let golden = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e}; run with EJECTA_BLESS=1 to create it", path.display()));
        if &golden != text {
            let line = golden.lines().zip(text.lines()).position(|(a, b)| a != b).map_or(0, |k| k + 1);
            panic!(
                "{} differs from the generated deck (first differing line {line}); review the change and rerun with EJECTA_BLESS=1",
                path.display()
            );
        }
    }
}

#[test]
fn liggghts_deck_of_the_ci_case_matches_its_golden_file() {
    check_golden(Engine::Liggghts);
}

#[test]
fn yade_deck_of_the_ci_case_matches_its_golden_file() {
    check_golden(Engine::Yade);
}

/// One external run serves cases whose decks differ only in comments (`validate` reuses it): the
/// native-only k_s convention and spring frame and the name leave both decks' fingerprints
/// unchanged; friction changes them.
#[test]
fn deck_fingerprint_ignores_native_only_options_but_not_physics() {
    let c = case("cases/ci/cone90-ps2.toml");
    let bed = lattice_bed(&c, 2);
    let mut yk = c.clone();
    yk.name = "other-name".into();
    yk.kt_convention = ejecta::case::KtConvention::Yade;
    yk.spring_frame = ejecta::engine::SpringFrame::Project;
    let mut mu = c.clone();
    mu.materials.grain.mu_s += 0.05;
    for engine in [Engine::Liggghts, Engine::Yade] {
        let fp =
            |c: &Case| external::deck_fingerprint(&external::deck(engine, c, &bed, &DeckOptions::default()).unwrap());
        let d0 = external::deck(engine, &c, &bed, &DeckOptions::default()).unwrap();
        let d1 = external::deck(engine, &yk, &bed, &DeckOptions::default()).unwrap();
        assert_ne!(d0.files, d1.files, "{engine:?}: the decks differ in their notes");
        assert_eq!(fp(&c), fp(&yk), "{engine:?}: same run");
        assert_ne!(fp(&c), fp(&mu), "{engine:?}: friction changes the deck");
    }
}

// ---------------------------------------------------------------- real runs

fn tiny() -> (Case, Bed) {
    let c = case("tests/cases/cross-tiny.toml");
    let bed = lattice_bed(&c, 8);
    (c, bed)
}

fn run_tiny(engine: Engine, dir: &Path) -> ejecta::rundir::RunResult {
    let (c, bed) = tiny();
    let opts = RunOptions { wall_limit: Duration::from_secs(300), ..RunOptions::default() };
    external::run(engine, &c, &bed, dir, &opts).unwrap()
}

fn check_tiny_run(engine: Engine, test: &str) {
    if !available(engine, test) {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let r = run_tiny(engine, tmp.path());
    assert_eq!(r.status, Status::Ok, "{}: {:?}", engine.name(), r.failure);
    assert!(r.provenance.engine_version.contains(if engine == Engine::Liggghts { "3.8" } else { "2023" }));
    let series = ejecta::rundir::read_series(&tmp.path().join("series.csv")).unwrap();
    let (c, _) = tiny();
    let sched = external::Schedule::of(&c, DeckOptions::default().frames);
    let expected_rows = sched.max_steps.div_ceil(sched.every) as usize + 1;
    assert_eq!(series.len(), expected_rows, "a row every series stride, the last step and t = 0, as native");
    assert!(series.windows(2).all(|w| w[1].t_s > w[0].t_s));
    let last = series.last().unwrap();
    assert!((last.t_s - c.run.max_time).abs() < c.h);
    // The cone slows down in the bed: it decelerates, and penetrates by millimetres to centimetres.
    assert!(last.vz_m_s > -c.impact_speed && last.vz_m_s < 0.0, "v = {}", last.vz_m_s);
    assert!(r.penetration_depth_mm_final > 1.0 && r.penetration_depth_mm_final < 30.0, "{r:?}");
    assert!(series.iter().skip(1).any(|row| row.fz_n > 0.0), "grains push the cone up");
    assert!(tmp.path().join("snapshots/final.csv").exists() && tmp.path().join("log").exists());
    assert_eq!(r.n_grains, tiny().1.particles.len());
    assert!(
        r.peak_rss_bytes.is_some_and(|b| b > 1 << 20),
        "the code's peak memory is recorded: {:?}",
        r.peak_rss_bytes
    );
}

#[test]
fn liggghts_runs_the_tiny_case() {
    check_tiny_run(Engine::Liggghts, "liggghts_runs_the_tiny_case");
}

#[test]
fn yade_runs_the_tiny_case() {
    check_tiny_run(Engine::Yade, "yade_runs_the_tiny_case");
}

/// Runs the tiny case in `engine` with its deck's `file` rewritten by `edit`, which must change
/// it; returns the result and the run directory.
fn run_tiny_with_edited_deck(
    engine: Engine,
    file: &str,
    edit: impl FnOnce(&str) -> String,
) -> (ejecta::rundir::RunResult, tempfile::TempDir) {
    let (c, bed) = tiny();
    let mut deck = external::deck(engine, &c, &bed, &DeckOptions::default()).unwrap();
    let (_, text) =
        deck.files.iter_mut().find(|(name, _)| name == file).unwrap_or_else(|| panic!("{file} in the deck"));
    let edited = edit(text);
    assert_ne!(&edited, text, "the edit of {file} changed nothing: the deck changed, update the test");
    *text = edited;
    let tmp = tempfile::tempdir().unwrap();
    let r = external::execute(engine, &c, &bed, &deck, tmp.path(), &RunOptions::default()).unwrap();
    (r, tmp)
}

#[test]
fn a_liggghts_error_is_a_failed_run_with_the_log_tail() {
    let test = "a_liggghts_error_is_a_failed_run_with_the_log_tail";
    if !available(Engine::Liggghts, test) {
        return;
    }
    // a LIGGGHTS 3.8.0 pitfall (docs/cross-code.md): the GitHub property name k_n does not exist in 3.8.0
    let (r, tmp) = run_tiny_with_edited_deck(Engine::Liggghts, "in.liggghts", |text| {
        text.replace("property/global kn ", "property/global k_n ")
    });
    assert_eq!(r.status, Status::Failed);
    let f = r.failure.unwrap();
    assert!(f.contains("ERROR") || f.contains("exited"), "{f}");
    assert!(f.contains("last lines of"), "{f}");
    let on_disk = ejecta::rundir::read_result(tmp.path()).unwrap();
    assert_eq!(on_disk.status, Status::Failed);
}

#[test]
fn a_yade_script_that_raises_is_a_failed_run() {
    let test = "a_yade_script_that_raises_is_a_failed_run";
    if !available(Engine::Yade, test) {
        return;
    }
    let (r, _tmp) = run_tiny_with_edited_deck(Engine::Yade, "impact.py", |text| {
        text.replace("O.dt = H_STEP\n", "O.dt = H_STEP\nraise RuntimeError('injected failure')\n")
    });
    assert_eq!(r.status, Status::Failed, "YADE may exit 0 after a Python error; it must still fail");
    assert!(r.failure.unwrap().contains("injected failure"));
}

/// The guard against a free 1-DOF projectile, live: with the old order of the deck
/// (`blockedDOFs` first, then `dynamic = True`, which clears them in YADE), the projectile turns
/// at its first contacts and the script must stop the run as failed, naming the cause.
#[test]
fn a_yade_projectile_freed_by_the_old_deck_order_fails_the_run() {
    let test = "a_yade_projectile_freed_by_the_old_deck_order_fails_the_run";
    if !available(Engine::Yade, test) {
        return;
    }
    let (r, _tmp) = run_tiny_with_edited_deck(Engine::Yade, "impact.py", |text| {
        let block = "pb.state.blockedDOFs = 'xyXYZ'\n";
        let b = text.find(block).expect("DOFs blocked");
        let d = text.find("pb.dynamic = True").expect("dynamic set");
        assert!(d < b, "the deck sets `dynamic` before blocking");
        let dynamic = text[d..].split_inclusive('\n').next().unwrap();
        text.replacen(dynamic, "", 1).replacen(block, &format!("{block}{dynamic}"), 1)
    });
    assert_eq!(r.status, Status::Failed, "a projectile free in 6 DOF must fail the run");
    let f = r.failure.unwrap();
    assert!(f.contains("the 1-DOF projectile moved sideways or turned"), "{f}");
}

#[test]
fn the_wall_clock_limit_kills_a_run_and_fails_it() {
    let test = "the_wall_clock_limit_kills_a_run_and_fails_it";
    if !available(Engine::Yade, test) {
        return;
    }
    let (c, bed) = tiny();
    let tmp = tempfile::tempdir().unwrap();
    let opts = RunOptions { wall_limit: Duration::from_millis(300), ..RunOptions::default() };
    let r = external::run(Engine::Yade, &c, &bed, tmp.path(), &opts).unwrap();
    assert_eq!(r.status, Status::Failed);
    assert!(r.failure.unwrap().contains("wall-clock limit"));
}

/// LIGGGHTS on 2 MPI ranks (`mpirun -np 2`, the domain split in two) and on 1 rank, same deck
/// and bed: the results agree within the cross-code gates (depth 2.5 mm, ejected mass 10 %;
/// `reference/tolerances-xcode.toml`); only the summation order of the forces differs.
#[test]
fn liggghts_on_two_ranks_agrees_with_one_rank() {
    let test = "liggghts_on_two_ranks_agrees_with_one_rank";
    if !available(Engine::Liggghts, test) {
        return;
    }
    if which("mpirun").is_none() {
        super::common::skip(test, "mpirun is not on PATH");
        return;
    }
    let (c, bed) = tiny();
    let tmp = tempfile::tempdir().unwrap();
    let run = |ranks: usize| {
        let opts = RunOptions {
            deck: DeckOptions { threads: ranks, ..DeckOptions::default() },
            wall_limit: Duration::from_secs(300),
            ..RunOptions::default()
        };
        let r = external::run(Engine::Liggghts, &c, &bed, &tmp.path().join(format!("np{ranks}")), &opts).unwrap();
        assert_eq!(r.status, Status::Ok, "{ranks} ranks: {:?}", r.failure);
        r
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(two.provenance.threads, 2);
    let dd = (one.penetration_depth_mm_final - two.penetration_depth_mm_final).abs();
    assert!(
        dd < 2.5,
        "depth {} mm on 1 rank, {} mm on 2",
        one.penetration_depth_mm_final,
        two.penetration_depth_mm_final
    );
    let dm = (one.ejected_mass_g - two.ejected_mass_g).abs();
    assert!(
        dm <= 0.1 * one.ejected_mass_g.max(two.ejected_mass_g) + 1e-9,
        "ejected {} g against {} g",
        one.ejected_mass_g,
        two.ejected_mass_g
    );
    assert_eq!(one.n_grains, two.n_grains);
    println!(
        "liggghts 1 vs 2 ranks: depth {:.4} / {:.4} mm, ejected {:.3} / {:.3} g, wall {:.1} / {:.1} s",
        one.penetration_depth_mm_final,
        two.penetration_depth_mm_final,
        one.ejected_mass_g,
        two.ejected_mass_g,
        one.wall_time_s,
        two.wall_time_s
    );
}

fn which(program: &str) -> Option<std::path::PathBuf> {
    std::env::var_os("PATH").and_then(|p| std::env::split_paths(&p).map(|d| d.join(program)).find(|f| f.is_file()))
}

#[test]
fn a_missing_binary_is_a_usage_error_naming_it() {
    let tmp = tempfile::tempdir().unwrap();
    let (_, bed) = tiny();
    let bed_csv = tmp.path().join("tiny.bed.csv");
    let mut b = bed.clone();
    b.write(&bed_csv, &bed_csv.with_extension("json")).unwrap();
    ejecta()
        .env("PATH", tmp.path())
        .args(["run", "tests/cases/cross-tiny.toml", "--engine", "liggghts", "--quiet", "--bed"])
        .arg(&bed_csv)
        .arg("--out")
        .arg(tmp.path().join("run"))
        .assert()
        .code(2)
        .stderr(predicate::str::contains("`liggghts` was not found on PATH"));
}

#[test]
fn deck_subcommand_writes_a_deck() {
    let tmp = tempfile::tempdir().unwrap();
    let (c, bed) = tiny();
    let bed_csv = tmp.path().join("tiny.bed.csv");
    let mut b = bed.clone();
    b.write(&bed_csv, &bed_csv.with_extension("json")).unwrap();
    for engine in ["liggghts", "yade"] {
        let out = tmp.path().join(engine);
        ejecta()
            .args(["deck", engine, "tests/cases/cross-tiny.toml", "--bed"])
            .arg(&bed_csv)
            .arg("--out")
            .arg(&out)
            .assert()
            .success();
        let manifest: external::Manifest =
            serde_json::from_str(&std::fs::read_to_string(out.join("deck.json")).unwrap()).unwrap();
        assert_eq!(manifest.case, c.name);
        assert!(out.join(&manifest.input).exists() && out.join("container_side.stl").exists());
        assert!(out.join("out").is_dir());
    }
}

// ---------------------------------------------------------------- calibration

fn calib_case(clip: bool, time_step: Option<f64>) -> Case {
    // LIGGGHTS' binary-collision calibration: k = 1e7 N/m, dt = 3e-7 s, 5 mm grains of 2490 kg/m³, e = 0.5
    let dt = time_step.map(|h| format!("time_step = {h:e}")).unwrap_or_default();
    let text = format!(
        r#"version = 1
name = "calib"
[bed]
grain_diameter = 0.005
grain_density = 2490.0
container_radius = 0.04
container_height = 0.1
[material]
mu_s = 0.1
eps_n = 0.5
eps_t = 1.0
wall = {{ eps_n = 0.8 }}
projectile = {{ eps_n = 0.95 }}
[contact]
kn = 1.0e7
{dt}
clip_tensile = {clip}
[projectile]
preset = "cone90"
"#
    );
    Case::from_toml(&text, Path::new("calib.toml")).unwrap()
}

fn realised(rows: &[calibration::CalibrationRow], engine: &str, pair: Pair) -> f64 {
    rows.iter().find(|r| r.engine == engine && r.pair == pair).map(|r| r.realised).unwrap()
}

/// The calibration collision of LIGGGHTS' `binary_collision.in`: ±1 m/s, 0.2 mm gap, so first touch after
/// 333.33 steps of 3e-7 s.
fn spec_setup() -> calibration::Setup {
    calibration::Setup { speed: 2.0, lead_steps: 0.2e-3 / 2.0 / 3e-7 }
}

/// Native: the unclipped linear law realises ε_n to the discretisation error at the case's default
/// 50 steps per contact (S12 Eq. 15), for every pair.
#[test]
fn native_calibration_realises_the_nominal_restitution() {
    let c = calib_case(false, None);
    let rows = calibration::native(&c, &calibration::Setup::for_case(&c));
    assert_eq!(rows.len(), 3);
    for r in &rows {
        assert!(r.gap_percent.abs() < 1.0, "{r:?}");
    }
}

/// LIGGGHTS reproduces its calibration table in its own collision: e = 0.5 gives 0.5021 with
/// limitForce off and 0.5514 with it on (±0.0005: the table's last digit). At the case's impact
/// speed, the native engine with clip_tensile and LIGGGHTS with limitForce on agree within 1 %
/// for every pair.
#[test]
fn liggghts_calibration_reproduces_the_limit_force_table() {
    let test = "liggghts_calibration_reproduces_the_limit_force_table";
    if !available(Engine::Liggghts, test) {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let limit = Duration::from_secs(60);
    let (off_case, on_case) = (calib_case(false, Some(3e-7)), calib_case(true, Some(3e-7)));
    let off = calibration::liggghts(&off_case, &spec_setup(), &tmp.path().join("off"), limit).unwrap();
    let on = calibration::liggghts(&on_case, &spec_setup(), &tmp.path().join("on"), limit).unwrap();
    let e_off = realised(&off, "liggghts", Pair::GrainGrain);
    let e_on = realised(&on, "liggghts", Pair::GrainGrain);
    println!("LIGGGHTS grain-grain e = 0.5: limitForce off {e_off:.5}, on {e_on:.5}");
    assert!((e_off - 0.5021).abs() < 5e-4, "limitForce off: {e_off}");
    assert!((e_on - 0.5514).abs() < 5e-4, "limitForce on: {e_on}");
    let setup = calibration::Setup::for_case(&on_case);
    let lig = calibration::liggghts(&on_case, &setup, &tmp.path().join("case"), limit).unwrap();
    let nat = calibration::native(&on_case, &setup);
    for pair in Pair::ALL {
        let (a, b) = (realised(&lig, "liggghts", pair), realised(&nat, "native", pair));
        println!("{pair:?} at 11 m/s, clipped: LIGGGHTS {a:.5}, native {b:.5}");
        assert!((a - b).abs() / a < 0.01, "{pair:?}: LIGGGHTS {a} vs native {b}");
    }
}

/// YADE always clips: it realises the calibration's clipped value (0.55141 for e = 0.5, ±0.0005) in the
/// calibration collision, and at the case's speed it matches LIGGGHTS with limitForce on within 0.1 %
/// for every pair (the deck's MatchMaker recipe with YADE's zero-mass-facet M = m/2).
#[test]
fn yade_calibration_matches_the_clipped_restitution() {
    let test = "yade_calibration_matches_the_clipped_restitution";
    if !available(Engine::Yade, test) {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let c = calib_case(true, Some(3e-7));
    let spec = calibration::yade(&c, &spec_setup(), &tmp.path().join("spec"), Duration::from_secs(120)).unwrap();
    let e = realised(&spec, "yade", Pair::GrainGrain);
    assert!((e - 0.55141).abs() < 5e-4, "{e}");
    if !available(Engine::Liggghts, test) {
        return;
    }
    let setup = calibration::Setup::for_case(&c);
    let rows = calibration::yade(&c, &setup, &tmp.path().join("y"), Duration::from_secs(120)).unwrap();
    let lig = calibration::liggghts(&c, &setup, &tmp.path().join("l"), Duration::from_secs(60)).unwrap();
    for pair in Pair::ALL {
        let (y, l) = (realised(&rows, "yade", pair), realised(&lig, "liggghts", pair));
        println!("{pair:?}: YADE {y:.5}, LIGGGHTS (limitForce on) {l:.5}");
        assert!((y - l).abs() / l < 1e-3, "{pair:?}: YADE {y} vs LIGGGHTS {l}");
    }
}

/// Not a test of its own: `EJECTA_KEEP=DIR cargo test ... keep_tiny_runs -- --ignored` leaves the
/// tiny bed and the native, LIGGGHTS and YADE run directories of the tiny case in DIR.
#[test]
#[ignore]
fn keep_tiny_runs() {
    let Some(dir) = std::env::var_os("EJECTA_KEEP") else { return };
    let dir = std::path::PathBuf::from(dir);
    let (c, bed) = tiny();
    let mut b = bed.clone();
    b.write(&dir.join("tiny.bed.csv"), &dir.join("tiny.bed.json")).unwrap();
    let opts = ejecta::runner::native::Options::default();
    ejecta::runner::native::run(&c, &bed, &dir.join("native"), &opts, &mut ejecta::progress::Silent).unwrap();
    for e in [Engine::Liggghts, Engine::Yade] {
        if available(e, "keep_tiny_runs") {
            run_tiny(e, &dir.join(e.name()));
        }
    }
}

// ---------------------------------------------------------------- moving-mesh projectile

/// The tiny case's materials and contact conventions (PS2, k_n = 1e6 N/m, `clip_tensile` =
/// LIGGGHTS `limitForce on`, `slip_rule = "truncate"` = LIGGGHTS's tangential truncation) with
/// the projectile given as TOML (`projectile` table body) and the run length `max_time` (s).
fn mesh_case(name: &str, projectile: &str, max_time: f64) -> Case {
    let text = format!(
        r#"version = 1
name = "{name}"
[bed]
grain_diameter = 0.005
grain_mass = 0.163e-3
container_radius = 0.025
container_height = 0.04
[material]
preset = "PS2"
[contact]
kn = 1.0e6
clip_tensile = true
slip_rule = "truncate"
[projectile]
{projectile}
[impact]
speed = 11.0
[run]
max_time = {max_time}
series_interval = 1e-4
"#
    );
    Case::from_toml(&text, Path::new("mesh.toml")).unwrap()
}

/// A bed of the given grains (centres in m, at rest) for the tiny case's container.
fn grains_bed(case: &Case, centres: &[DVec3]) -> Bed {
    let r = &case.bed;
    let mut p = ejecta::engine::Particles::default();
    for &c in centres {
        p.push(c, DVec3::ZERO, r.grain_diameter / 2.0, r.grain_mass, GRAIN_MATERIAL);
    }
    let mut bed = lattice_bed(case, 1);
    bed.meta.n_grains = p.len();
    bed.meta.packing = packing(&p, r);
    bed.particles = p;
    bed.meta.content_hash = ejecta::provenance::sha256_hex(ejecta::bed::grains_csv(&bed.particles));
    bed
}

fn last_velocity(dir: &Path) -> DVec3 {
    let text = std::fs::read_to_string(dir.join("snapshots/final.csv")).unwrap();
    let row = text
        .lines()
        .nth(1)
        .expect("one grain")
        .split(',')
        .map(|x| x.trim().parse::<f64>().unwrap())
        .collect::<Vec<_>>();
    DVec3::new(row[4], row[5], row[6])
}

/// LIGGGHTS's moving-mesh projectile (`mesh/surface/stress` moved by `move/mesh linear/variable`
/// with the velocity of the dummy atom that integrates the reaction) against the native
/// reactive wall, on one grain hit by a flat 45° ramp (two coplanar triangles, so LIGGGHTS sees
/// exactly one contact) at 11 m/s. The mesh velocity enters the normal dashpot and the
/// tangential spring, and the coupling is momentum-conserving, so the grain's exit velocity
/// (clipped ε_n = 0.5 with sliding friction μ = 0.09) matches native to 0.5 %.
///
/// The 64-facet cone does not pass this test near its apex: there a grain overlaps several
/// facets at once and LIGGGHTS (like YADE) sums one contact per facet (it merges only edge,
/// corner and coplanar duplicates), which stiffens and over-damps the contact; see the report of
/// branch `lig`.
#[test]
fn liggghts_moving_mesh_ramp_matches_native_on_one_grain() {
    let test = "liggghts_moving_mesh_ramp_matches_native_on_one_grain";
    if !available(Engine::Liggghts, test) {
        return;
    }
    let ramp = r#"mass = 4.7e-3
parts = [{ type = "rectangle", corner = [0.0, -0.005, 0.0], edge1 = [0.0075, 0.0, 0.0075], edge2 = [0.0, 0.01, 0.0] }]"#;
    let c = mesh_case("ramp", ramp, 0.002);
    let [ix, iy] = c.impact_point;
    let bed = grains_bed(&c, &[DVec3::new(ix + 3e-3, iy, 0.02)]);
    let tmp = tempfile::tempdir().unwrap();
    let opts = ejecta::runner::native::Options { threads: 1, ..Default::default() };
    let nat = ejecta::runner::native::run(&c, &bed, &tmp.path().join("native"), &opts, &mut ejecta::progress::Silent)
        .unwrap();
    assert_eq!(nat.status, Status::Ok);
    let lopts = RunOptions { wall_limit: Duration::from_secs(120), ..RunOptions::default() };
    let lig = external::run(Engine::Liggghts, &c, &bed, &tmp.path().join("liggghts"), &lopts).unwrap();
    assert_eq!(lig.status, Status::Ok, "{:?}", lig.failure);
    let (vn, vl) = (last_velocity(&tmp.path().join("native")), last_velocity(&tmp.path().join("liggghts")));
    println!("grain exit velocity: native {vn:.4}, LIGGGHTS {vl:.4} m/s");
    // Hit along the ramp normal (1, 0, −1)/√2 at 11/√2 m/s relative: about 1.55 × that.
    let normal = DVec3::new(1.0, 0.0, -1.0).normalize();
    assert!(vn.dot(normal) > 10.0, "native {vn}");
    assert!((vl - vn).length() < 5e-3 * vn.length(), "native {vn} vs LIGGGHTS {vl}");
    let (sn, sl) = (
        ejecta::rundir::read_series(&tmp.path().join("native/series.csv")).unwrap(),
        ejecta::rundir::read_series(&tmp.path().join("liggghts/series.csv")).unwrap(),
    );
    let (a, b) = (sn.last().unwrap().vz_m_s, sl.last().unwrap().vz_m_s);
    assert!((a - b).abs() < 2e-3, "projectile: native {a} vs LIGGGHTS {b} m/s");
}

/// A mesh projectile that rises above its start keeps its dummy integrator atom: the 15 mm disk
/// rebounds from the tiny lattice and climbs about 11 mm in 4 ms. The dummy used to start 10 mm
/// below the box top; once it left the box LIGGGHTS deleted it, vz[id] read 0 and the disk froze
/// in mid-air (v_end = 0 m/s against native's 3.5 m/s).
#[test]
fn liggghts_mesh_projectile_keeps_its_dummy_when_it_rebounds() {
    let test = "liggghts_mesh_projectile_keeps_its_dummy_when_it_rebounds";
    let c = mesh_case("disk-rebound", r#"preset = "disk15""#, 0.004);
    let bed = lattice_bed(&c, 8);
    let deck = external::deck(Engine::Liggghts, &c, &bed, &DeckOptions::default()).unwrap();
    let data = &deck.files.iter().find(|(n, _)| n == "bed.data").unwrap().1;
    let dummy_z: f64 = data
        .lines()
        .find(|l| l.split_whitespace().nth(1) == Some("4"))
        .unwrap()
        .split_whitespace()
        .nth(6)
        .unwrap()
        .parse()
        .unwrap();
    assert!((dummy_z - deck.manifest.tip0).abs() < 1e-12, "the dummy starts at the tip's height");
    if !available(Engine::Liggghts, test) {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let opts = RunOptions { wall_limit: Duration::from_secs(300), ..RunOptions::default() };
    let r = external::execute(Engine::Liggghts, &c, &bed, &deck, tmp.path(), &opts).unwrap();
    assert_eq!(r.status, Status::Ok, "{:?}", r.failure);
    let s = ejecta::rundir::read_series(&tmp.path().join("series.csv")).unwrap();
    let last = s.last().unwrap();
    println!("disk after 4 ms: depth {:.3} mm, v {:.4} m/s", last.depth_mm, last.vz_m_s);
    assert!(last.vz_m_s > 2.0, "the disk is still rising: {}", last.vz_m_s);
    assert!(last.depth_mm < -10.0, "{}", last.depth_mm);
}
