//! `ejecta validate` end to end on a short CI case (first 10 ms of the CI cone impact on the
//! committed CI bed): the exit codes (0 all gates pass, 1 a gate fails, 2 bad input), a
//! deliberately broken tolerance failing with a clear verdict, the JUnit XML (one test case per
//! verdict), cross-code records (matched by case hash, stale ones not gated), and the report
//! opened in headless Chromium with every figure loading.
//!
//! The run directory is made once and reused by every test (validate reuses a run whose case,
//! bed and code hashes match), so the binary simulates the 10 ms only once.

use super::common::{ejecta, root};
use predicates::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

const SUITE: &str = "tests/validate/suite.toml";
const SHORT: &str = "tests/validate/tolerances-short.toml";
const BROKEN: &str = "tests/validate/tolerances-broken.toml";

/// A temporary directory that lives for the whole test binary.
fn shared() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| tempfile::tempdir().expect("tempdir")).path()
}

/// Runs the test suite once (passing tolerances) and returns (runs dir, report dir, stdout).
fn first_run() -> &'static (PathBuf, PathBuf, String) {
    static RUN: OnceLock<(PathBuf, PathBuf, String)> = OnceLock::new();
    RUN.get_or_init(|| {
        let runs = shared().join("runs");
        let report = shared().join("report");
        let junit = shared().join("extra-junit.xml");
        let out = ejecta()
            .args(["validate", SUITE, "--quiet", "--tolerances", SHORT, "--runs"])
            .arg(&runs)
            .arg("--report")
            .arg(&report)
            .arg("--junit")
            .arg(&junit)
            .output()
            .expect("ejecta runs");
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        assert_eq!(out.status.code(), Some(0), "validate failed:\n{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
        (runs, report, stdout)
    })
}

#[test]
fn validate_passes_and_writes_the_report() {
    let (_, report, stdout) = first_run();
    assert!(stdout.contains("0 failed"), "{stdout}");
    assert!(stdout.contains("cross-code gates were not evaluated"), "absence of cross-code values is said: {stdout}");
    for f in ["index.html", "junit.xml", "verdicts.json", "fig-ejected-mass.png", "fig-depth.svg", "fig-parity.png"] {
        assert!(report.join(f).exists(), "{f} missing");
    }
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert!(html.contains("ALL GATES PASS"));
    assert!(!html.contains("<script"), "the report is static");
    assert!(!html.contains("http://") && !html.contains("https://"), "the report loads nothing from outside");
    // Each check's reason is given once, under its heading; every measured value is shown.
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("verdicts.json")).unwrap()).unwrap();
    let all = v["verdicts"].as_array().unwrap();
    for x in all {
        // (once per check: two checks may give the same reason)
        let mut sharing: Vec<&str> =
            all.iter().filter(|y| y["reason"] == x["reason"]).map(|y| y["check"].as_str().unwrap()).collect();
        sharing.sort_unstable();
        sharing.dedup();
        let reason = ejecta::report::html::esc(x["reason"].as_str().unwrap());
        assert_eq!(html.matches(&reason).count(), sharing.len(), "{}: reason once: {reason}", x["check"]);
        let measured = ejecta::report::html::esc(x["measured_text"].as_str().unwrap());
        assert!(html.contains(&measured), "{}: measured {measured}", x["name"]);
    }
    // Every figure referenced exists as PNG and SVG.
    for stem in html.split("src=\"").skip(1).map(|s| s.split('"').next().unwrap()) {
        assert!(report.join(stem).exists(), "{stem} referenced but missing");
        assert!(report.join(stem.replace(".png", ".svg")).exists(), "{stem}: no SVG twin");
    }
    // The CI-scale run is compared with the paper only as an analogue (informational).
    let paper: Vec<&serde_json::Value> =
        v["verdicts"].as_array().unwrap().iter().filter(|x| x["category"] == "paper").collect();
    assert!(!paper.is_empty(), "the paper scatter is shown against the CI run");
    assert!(paper.iter().all(|x| x["fit"] == "analogue" && x["gated"] == false), "{paper:?}");
}

#[test]
fn junit_has_one_test_case_per_verdict_and_parses() {
    let (_, report, _) = first_run();
    let xml = std::fs::read_to_string(report.join("junit.xml")).unwrap();
    let parsed = quick_junit::Report::deserialize_from_str(&xml).expect("JUnit XML parses");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("verdicts.json")).unwrap()).unwrap();
    let n_verdicts = v["verdicts"].as_array().unwrap().len();
    let cases: usize = parsed.test_suites.iter().map(|s| s.test_cases.len()).sum();
    // + the one skipped placeholder saying that no cross-code values are recorded
    assert_eq!(cases, n_verdicts + 1, "one JUnit test case per verdict");
    assert_eq!(parsed.failures, 0);
    assert!(shared().join("extra-junit.xml").exists(), "--junit FILE is written too");
}

#[test]
fn a_broken_tolerance_fails_with_a_clear_verdict() {
    let (runs, _, _) = first_run();
    let report = shared().join("report-broken");
    let out = ejecta()
        .args(["validate", SUITE, "--quiet", "--tolerances", BROKEN, "--runs"])
        .arg(runs)
        .arg("--report")
        .arg(&report)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("FAILED contact.overlap-impossible / test-cone90-short [native]"), "{stdout}");
    assert!(stdout.contains("tolerance ≤ 0.000001 %") || stdout.contains("tolerance ≤ 1e-6 %"), "{stdout}");
    assert!(stdout.contains("outside by"), "says by how much: {stdout}");
    assert!(stdout.contains("0 run, 1 reused"), "the matching run directory is reused: {stdout}");
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert!(html.contains("GATES FAILED") && html.contains("contact.overlap-impossible"));
    let xml = std::fs::read_to_string(report.join("junit.xml")).unwrap();
    let parsed = quick_junit::Report::deserialize_from_str(&xml).unwrap();
    assert_eq!(parsed.failures, 1, "exactly the broken gate fails");
}

/// A cross-code record of this case, built from the native result with the given ejected mass.
fn cross_code_file(dir: &Path, runs: &Path, mass: f64, hash_override: Option<&str>) {
    cross_code_file_of(dir, runs, mass, hash_override, "liggghts")
}

fn cross_code_file_of(dir: &Path, runs: &Path, mass: f64, hash_override: Option<&str>, engine: &str) {
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(runs.join("test-cone90-short/native/result.json")).unwrap())
            .unwrap();
    let hash =
        hash_override.map(str::to_string).unwrap_or_else(|| r["provenance"]["case_hash"].as_str().unwrap().into());
    let bed = r["provenance"]["bed_content_hash"].as_str().unwrap();
    let depth = r["penetration_depth_mm_final"].as_f64().unwrap();
    std::fs::create_dir_all(dir.join("cross-code")).unwrap();
    std::fs::copy(root().join("reference/schwartz2014.toml"), dir.join("schwartz2014.toml")).unwrap();
    let text = format!(
        r#"version = 1
name = "test-liggghts"
title = "test record"
[[reference]]
id = "xcode.test.mass"
quantity = "ejected_mass"
unit = "g"
kind = "cross_code"
source = "test"
engine = "{engine}"
engine_version = "{engine} (test)"
case_hash = "{hash}"
bed_content_hash = "{bed}"
value = {mass}
setup = {{ case = "test-cone90-short" }}
[[reference]]
id = "xcode.test.depth"
quantity = "penetration_depth_final"
unit = "mm"
kind = "cross_code"
source = "test"
engine = "{engine}"
case_hash = "{hash}"
value = {depth}
setup = {{ case = "test-cone90-short" }}
"#
    );
    std::fs::write(dir.join("cross-code/liggghts-test.toml"), text).unwrap();
}

#[test]
fn cross_code_records_gate_and_stale_ones_do_not() {
    let (runs, _, _) = first_run();
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(runs.join("test-cone90-short/native/result.json")).unwrap())
            .unwrap();
    let mass = r["ejected_mass_g"].as_f64().unwrap();
    let run = |refs: &Path| {
        let out = ejecta()
            .args(["validate", SUITE, "--quiet", "--tolerances", SHORT, "--runs"])
            .arg(runs)
            .arg("--references")
            .arg(refs)
            .arg("--report")
            .arg(refs.join("report"))
            .output()
            .unwrap();
        (out.status.code(), String::from_utf8_lossy(&out.stdout).to_string())
    };
    // Agreeing record: gates pass.
    let ok = shared().join("xcode-ok");
    cross_code_file(&ok, runs, mass * 1.05, None);
    let (code, stdout) = run(&ok);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(stdout.contains("pass     xcode.ejected-mass / xcode.test.mass"), "{stdout}");
    assert!(!stdout.contains("cross-code gates were not evaluated"), "{stdout}");
    // Disagreeing record: the gate fails and says by how much.
    let bad = shared().join("xcode-bad");
    cross_code_file(&bad, runs, mass.max(1.0) * 2.0 + 10.0, None);
    let (code, stdout) = run(&bad);
    assert_eq!(code, Some(1), "{stdout}");
    assert!(stdout.contains("FAILED xcode.ejected-mass / xcode.test.mass"), "{stdout}");
    // A record for another case hash is stale: reported, never gated.
    let stale = shared().join("xcode-stale");
    cross_code_file(&stale, runs, mass * 3.0 + 10.0, Some("0123456789abcdef"));
    let (code, stdout) = run(&stale);
    assert_eq!(code, Some(0), "{stdout}");
    let v = std::fs::read_to_string(stale.join("report/verdicts.json")).unwrap();
    assert!(v.contains("stale record"), "{v}");
    // A YADE record of this case: YADE turns the spring as pkdgrav does, always clips tensile
    // forces and ties k_s to t_c and e_t, the case (LIGGGHTS' conventions) does none of these,
    // so the disagreement is a model difference: reported with the conventions, never gated.
    let yade = shared().join("xcode-yade");
    cross_code_file_of(&yade, runs, mass * 3.0 + 10.0, None, "yade");
    let (code, stdout) = run(&yade);
    assert_eq!(code, Some(0), "{stdout}");
    let v = std::fs::read_to_string(yade.join("report/verdicts.json")).unwrap();
    assert!(
        v.contains(
            "conventions differ (spring frame: native project, yade pkdgrav; tensile clipping: native off, yade on; tangential stiffness: native ratio, yade yade)"
        ),
        "{v}"
    );
}

#[test]
fn report_figures_load_in_headless_chromium() {
    let chromium = Path::new("/usr/bin/chromium");
    if !chromium.exists() {
        super::common::skip("report_figures_load_in_headless_chromium", "/usr/bin/chromium is not installed");
        return;
    }
    let (_, report, _) = first_run();
    // A copy of the page with a script that records, after load, how many images decoded.
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    let probe = r#"<script>window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var bad = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); }).map(function (i) { return i.getAttribute('src'); });
  var p = document.createElement('pre'); p.id = 'probe';
  var m = document.querySelector('table.matrix');
  var top = function (sel) { var e = document.querySelector(sel); return e ? e.getBoundingClientRect().top : NaN; };
  var seq = [top('.banner'), top('table.matrix'), top('figure'), top('#verdicts'), top('section.check')];
  var ordered = seq.every(function (y, i) { return !isNaN(y) && (i === 0 || seq[i - 1] < y); });
  p.textContent = 'IMAGES ' + imgs.length + ' BROKEN ' + bad.length + ' [' + bad.join(' ') + ']'
    + ' MATRIX ' + (m ? m.tBodies[0].rows.length : -1) + 'x' + (m ? m.tHead.querySelectorAll('th.fam').length : -1)
    + ' SECTIONS ' + document.querySelectorAll('section.check').length + (ordered ? ' ORDERED' : ' DISORDERED ' + seq.join(','));
  document.body.appendChild(p);
});</script></body>"#;
    let check = report.join("chromium-check.html");
    std::fs::write(&check, html.replace("</body>", probe)).unwrap();
    let profile = tempfile::tempdir().unwrap();
    let args = |extra: &[String]| {
        let mut v: Vec<String> = [
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--allow-file-access-from-files",
            "--virtual-time-budget=10000",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        v.push(format!("--user-data-dir={}", profile.path().display()));
        v.extend(extra.iter().cloned());
        v
    };
    let url = format!("file://{}", check.display());
    let out = std::process::Command::new(chromium).args(args(&["--dump-dom".into(), url.clone()])).output().unwrap();
    let dom = String::from_utf8_lossy(&out.stdout);
    let line = dom
        .split("<pre id=\"probe\">")
        .nth(1)
        .and_then(|r| r.split("</pre>").next())
        .unwrap_or_else(|| panic!("the probe did not run: {dom}"));
    let n_img = html.matches("<img ").count();
    assert!(n_img >= 6, "the report has its figures");
    assert!(line.contains(&format!("IMAGES {n_img} BROKEN 0")), "{line}");
    // The summary matrix (one row per case, one column per check family) under the banner, then
    // the figures, then one section per check.
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("verdicts.json")).unwrap()).unwrap();
    let distinct = |f: &dyn Fn(&serde_json::Value) -> Vec<String>| {
        let mut all: Vec<String> = v["verdicts"].as_array().unwrap().iter().flat_map(f).collect();
        all.sort();
        all.dedup();
        all.len()
    };
    let check = |x: &serde_json::Value| x["check"].as_str().unwrap().to_string();
    let cases = distinct(&|x| x["cases"].as_array().unwrap().iter().map(|c| c.as_str().unwrap().to_string()).collect());
    let families = distinct(&|x| vec![ejecta::report::html::family(&check(x)).to_string()]);
    let checks = distinct(&|x| vec![check(x)]);
    assert!(
        line.contains(&format!("MATRIX {cases}x{families} SECTIONS {checks} ORDERED")),
        "{cases} cases × {families} families, {checks} checks: {line}"
    );
    // A screenshot of the report, non-blank (more than a few distinct byte values in the PNG).
    let shot = report.join("screenshot.png");
    let out = std::process::Command::new(chromium)
        .args(args(&[format!("--screenshot={}", shot.display()), "--window-size=1280,2400".into(), url]))
        .output()
        .unwrap();
    assert!(shot.exists(), "no screenshot: {}", String::from_utf8_lossy(&out.stderr));
    assert!(std::fs::metadata(&shot).unwrap().len() > 20_000, "the screenshot is blank");
}

#[test]
fn bad_input_exits_2() {
    ejecta()
        .args(["validate", "no/such/suite.toml"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("does not exist"));
    ejecta()
        .args(["validate", SUITE, "--runs", "/nonexistent/runs", "--engines", "native,frobnicator"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("unknown engine \"frobnicator\""));
    let tmp = tempfile::tempdir().unwrap();
    let tol = tmp.path().join("t.toml");
    let dirs = |c: &mut assert_cmd::Command| {
        c.arg("--runs").arg(tmp.path().join("runs")).arg("--report").arg(tmp.path().join("report"));
    };
    std::fs::write(&tol, "version = 1\n[[invariant]]\nid = \"x\"\ntype = \"status_ok\"\ngate = true\nreason = \"\"\n")
        .unwrap();
    let mut c = ejecta();
    c.args(["validate", SUITE, "--tolerances"]).arg(&tol);
    dirs(&mut c);
    c.assert().code(2).stderr(predicate::str::contains("invariant x: reason must say why this bound"));
    std::fs::write(
        &tol,
        "version = 1\n[[invariant]]\nid = \"x\"\ntype = \"status_ok\"\ngate = true\nreason = \"r\"\nbogus = 1\n",
    )
    .unwrap();
    let mut c = ejecta();
    c.args(["validate", SUITE, "--tolerances"]).arg(&tol);
    dirs(&mut c);
    c.assert().code(2).stderr(predicate::str::contains("unknown field `bogus`"));
    assert!(!tmp.path().join("runs").exists(), "bad input runs nothing");
}
