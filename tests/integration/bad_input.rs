//! Bad input gets a clear error and exit code 2, with nothing half-written.
//!
//! The corpus lives in tests/bad_cases/: each file's first line is `#! <expected message>`, the
//! exact text printed after `error: <path>: `. Further cases cover a missing file, a bed file of
//! another recipe and a corrupted bed file.

use super::common::{ci_bed, ejecta, root};
use std::path::PathBuf;

fn corpus() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("tests/bad_cases"))
        .expect("corpus directory")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_bad_case_fails_with_its_exact_message_and_writes_nothing() {
    let cases = corpus();
    assert!(cases.len() >= 10, "corpus too small: {}", cases.len());
    let tmp = tempfile::tempdir().unwrap();
    for path in cases {
        let text = std::fs::read_to_string(&path).unwrap();
        let expected = text.lines().next().and_then(|l| l.strip_prefix("#! ")).expect("first line `#! message`");
        let rel = path.strip_prefix(root()).unwrap().to_string_lossy().to_string();
        let out = tmp.path().join(path.file_stem().unwrap());
        let o = ejecta()
            .args(["run", &rel, "--out"])
            .arg(&out)
            .arg("--beds")
            .arg(tmp.path().join("beds"))
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{rel}: exit code {:?}, stderr {stderr}", o.status.code());
        assert_eq!(stderr.trim_end(), format!("error: {rel}: {expected}"), "{rel}");
        assert!(!out.exists(), "{rel}: run directory was created");
        assert!(!tmp.path().join("beds").exists(), "{rel}: a bed was prepared");
    }
}

#[test]
fn a_missing_case_file_is_reported() {
    ejecta()
        .args(["run", "cases/no-such-case.toml"])
        .assert()
        .code(2)
        .stderr("error: cannot read case file cases/no-such-case.toml: No such file or directory (os error 2)\n");
}

#[test]
fn a_bed_file_of_another_recipe_is_rejected() {
    let tmp = tempfile::tempdir().unwrap();
    let case = tmp.path().join("other-seed.toml");
    let base = std::fs::read_to_string(root().join("cases/ci/cone90-ps2.toml")).unwrap();
    let other =
        base.replace("[bed]\npreset = \"ci-5mm\"\n", "[bed]\npreset = \"ci-5mm\"\npreparation = { seed = 99 }\n");
    assert_ne!(other, base, "the CI case's [bed] table changed; update this test");
    std::fs::write(&case, other).unwrap();
    let bed = ci_bed();
    let out = tmp.path().join("run");
    let o = ejecta().arg("run").arg(&case).arg("--bed").arg(&bed).arg("--out").arg(&out).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("was prepared from recipe") && stderr.contains("but the case needs recipe"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn a_corrupted_bed_file_is_rejected() {
    let tmp = tempfile::tempdir().unwrap();
    let bed = ci_bed();
    let copy = tmp.path().join("bed.bed.csv");
    let text = std::fs::read_to_string(&bed).unwrap();
    // change one digit of the first grain's x coordinate
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let f: Vec<&str> = lines[1].split(',').collect();
    let x: f64 = f[1].parse().unwrap();
    lines[1] = std::iter::once(f[0].to_string())
        .chain(std::iter::once(format!("{:?}", x + 1e-6)))
        .chain(f[2..].iter().map(|s| s.to_string()))
        .collect::<Vec<_>>()
        .join(",");
    std::fs::write(&copy, lines.join("\n") + "\n").unwrap();
    std::fs::copy(bed.with_extension("json"), copy.with_extension("json")).unwrap();
    let out = tmp.path().join("run");
    let o =
        ejecta().args(["run", "cases/ci/cone90-ps2.toml", "--bed"]).arg(&copy).arg("--out").arg(&out).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("is corrupt or was edited"), "{stderr}");
    assert!(!out.exists());
}
