//! Every committed case and suite resolves, and the paper's suites expand to the matrices of S14.

use super::common::root;
use ejecta::case::Case;
use ejecta::case::suite::Suite;

#[test]
fn every_ci_and_bench_case_resolves() {
    let mut n = 0;
    let files = ["cases/ci", "cases/bench", "cases/diagnostics/friction-split", "cases/stopcheck"]
        .into_iter()
        .flat_map(|d| std::fs::read_dir(root().join(d)).unwrap());
    for e in files {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "toml") {
            // cases/ci/suite.toml (the `ejecta validate` default) is a suite: it must expand.
            let text = std::fs::read_to_string(&p).unwrap();
            if text.lines().any(|l| l.trim_start().starts_with("base =")) {
                let s = Suite::from_file(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
                assert!(!s.cases.is_empty(), "{}: no cases", p.display());
            } else {
                Case::from_file(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            }
            n += 1;
        }
    }
    assert!(n >= 7, "{n} case and suite files");
}

/// The committed stop-rule check (docs/validation.md) is of the committed case as it now
/// resolves, and it held: the rule fired before 1 s and no grain's fate changed after it.
#[test]
fn the_committed_stop_rule_check_is_of_the_committed_case_and_held() {
    let case = Case::from_file(&root().join("cases/stopcheck/ci-cone90-reach.toml")).unwrap();
    let dir = root().join("runs").join(&case.name).join("native");
    let r: ejecta::rundir::RunResult =
        serde_json::from_str(&std::fs::read_to_string(dir.join("result.json")).unwrap()).unwrap();
    assert_eq!(r.provenance.case_hash, case.hash(), "the case changed since its check was recorded; rerun it");
    let chk = r.stop_check.expect("a run with --check-stop");
    assert!(chk.held(), "{chk:?}");
    assert_eq!(chk.ejected_mass_at_fire_g, Some(r.ejected_mass_g));
    assert!(r.sim_time_s >= case.run.max_time - case.h);
}

/// The friction split (docs/diagnostics.md) switches friction per pair and changes
/// nothing else: μ_s per (grain–grain, grain–wall, grain–projectile) pair as its names say.
#[test]
fn friction_split_switches_only_friction() {
    let s = Suite::from_file(&root().join("cases/diagnostics/friction-split/suite.toml")).unwrap();
    assert_eq!(s.cases.len(), 8);
    let get = |n: &str| {
        s.cases.iter().find(|c| c.name == format!("diag-friction-{n}")).unwrap_or_else(|| panic!("{n} missing"))
    };
    let all = get("all");
    let mu = |c: &Case| [c.materials.grain.mu_s, c.materials.wall.mu_s, c.materials.projectile.mu_s];
    assert_eq!(mu(all), [0.09; 3]);
    for (name, want) in [
        ("none", [0.0, 0.0, 0.0]),
        ("grains", [0.09, 0.0, 0.0]),
        ("surfaces", [0.0, 0.09, 0.09]),
        ("projectile", [0.0, 0.0, 0.09]),
        ("all-et1", [0.09; 3]),
    ] {
        let c = get(name);
        assert_eq!(mu(c), want, "{name}");
        let eps_t = if name == "all-et1" { 1.0 } else { all.materials.grain.eps_t };
        assert_eq!(c.materials.grain.eps_t, eps_t, "{name}");
        // Everything but the friction (and ε_t) is the base's.
        let mut same = c.clone();
        same.name = all.name.clone();
        same.description = all.description.clone();
        same.materials = all.materials;
        assert_eq!(&same, all, "{name}");
    }
    for (name, want) in [("sphere-all", [0.09; 3]), ("sphere-none", [0.0; 3])] {
        let c = get(name);
        assert_eq!(mu(c), want, "{name}");
        assert!(c.projectile.is_sphere() && c.run.max_time == 0.08, "{name}");
        assert_eq!(
            (c.options, c.kt_convention, c.bed.hash()),
            (all.options, all.kt_convention, all.bed.hash()),
            "{name}"
        );
    }
}

/// The accelerated paper baseline differs from the baseline only in the two result-changing
/// speed-ups (sleeping and the reach stop rule): same bed, constants and impact.
#[test]
fn fast_paper_baseline_differs_only_in_the_speed_ups() {
    let dir = root().join("cases/paper");
    let base = Case::from_file(&dir.join("baseline-5mm-ps2-cone90.toml")).unwrap();
    let fast = Case::from_file(&dir.join("baseline-5mm-ps2-cone90-fast.toml")).unwrap();
    assert_eq!(base.run.sleep_speed, 0.0);
    assert_eq!((fast.run.sleep_speed, fast.run.sleep_time), (1e-4, 1e-3));
    assert_eq!(fast.run.stop_rule, ejecta::case::StopRule::Reach);
    let mut same = fast.clone();
    same.name = base.name.clone();
    same.description = base.description.clone();
    same.run = base.run.clone();
    assert_eq!(same, base);
}

#[test]
fn paper_suites_expand_to_the_papers_matrices() {
    let expect = [
        ("matrix-70.toml", 70),
        ("table2-rolling.toml", 7),
        ("scatter-5mm.toml", 9),
        ("scatter-3mm.toml", 9),
        ("projectiles-5mm-ps2.toml", 7),
        ("microgravity.toml", 1),
        ("penetrate-sphere.toml", 2),
    ];
    for (file, n) in expect {
        let s = Suite::from_file(&root().join("cases/paper").join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(s.cases.len(), n, "{file}");
        let mut names: Vec<&str> = s.cases.iter().map(|c| c.name.as_str()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), n, "{file}: case names are not unique");
    }
    let m = Suite::from_file(&root().join("cases/paper/matrix-70.toml")).unwrap();
    // The paper used one k_n for both bead sizes and one bed per size for every impact.
    assert!(m.cases.iter().all(|c| c.kn == 1.37e7));
    let beds: std::collections::BTreeSet<String> = m.cases.iter().map(|c| c.bed.hash()).collect();
    assert_eq!(beds.len(), 2, "the 70 runs use exactly the two paper beds");
    let t2 = Suite::from_file(&root().join("cases/paper/table2-rolling.toml")).unwrap();
    assert!(t2.cases.iter().all(|c| c.materials.grain.mu_s == 0.1 && c.materials.grain.eps_n == 0.2));
    let s5 = Suite::from_file(&root().join("cases/paper/scatter-5mm.toml")).unwrap();
    for c in &s5.cases {
        let d = ((c.impact_point[0] - 1.14e-3).powi(2) + c.impact_point[1].powi(2)).sqrt();
        let circle = if c.name.ends_with("-p0") { 0.0 } else { 2e-3 };
        assert!((d - circle).abs() < 1e-12, "{}: {d}", c.name);
    }
    assert_eq!(s5.cases.iter().filter(|c| c.name.ends_with("-p0")).count(), 1, "one primary point");
    // The projectile row: every projectile once, at the primary point, on the scatter's bed and
    // material; its 90° cone member is the scatter's primary point (the same case but the name).
    let row = Suite::from_file(&root().join("cases/paper/projectiles-5mm-ps2.toml")).unwrap();
    let mut shapes: Vec<&str> = row.cases.iter().map(|c| c.projectile.name.as_str()).collect();
    shapes.sort();
    let mut all = ejecta::case::presets::PROJECTILES.to_vec();
    all.sort();
    assert_eq!(shapes, all);
    let p0 = s5.cases.iter().find(|c| c.name.ends_with("-p0")).unwrap();
    for c in &row.cases {
        assert_eq!(
            (c.impact_point, c.bed.hash(), &c.materials),
            (p0.impact_point, p0.bed.hash(), &p0.materials),
            "{}",
            c.name
        );
    }
    let mut cone = row.cases.iter().find(|c| c.projectile.name == "cone90").unwrap().clone();
    cone.name = p0.name.clone();
    cone.description = p0.description.clone();
    assert_eq!(&cone, p0);
    // Table 2's rows run as the fast baseline too.
    assert!(t2.cases.iter().all(|c| c.run == p0.run), "Table 2 members stop and sleep as the scatter's");
}
