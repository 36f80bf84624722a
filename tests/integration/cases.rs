//! Every committed case and suite resolves, and the paper's suites expand to the matrices of S14.

use super::common::root;
use ejecta::case::Case;
use ejecta::case::suite::Suite;

#[test]
fn every_ci_and_bench_case_resolves() {
    let mut n = 0;
    let files = ["cases/ci", "cases/bench"].into_iter().flat_map(|d| std::fs::read_dir(root().join(d)).unwrap());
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
    assert!(n >= 5, "{n} case and suite files");
}

#[test]
fn paper_suites_expand_to_the_papers_matrices() {
    let expect = [
        ("matrix-70.toml", 70),
        ("table2-rolling.toml", 7),
        ("scatter-5mm.toml", 9),
        ("scatter-3mm.toml", 9),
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
    for c in &s5.cases[1..] {
        let d = ((c.impact_point[0] - 1.14e-3).powi(2) + c.impact_point[1].powi(2)).sqrt();
        assert!((d - 2e-3).abs() < 1e-12, "{}: {d}", c.name);
    }
}
