//! End-to-end native runs of the CI cases on the committed CI bed, and the resume guarantee: a run
//! killed with SIGKILL and resumed from its checkpoint ends in a bit-identical final state.

use super::common::{ci_bed, ejecta, root};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn result(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("result.json")).expect("result.json")).unwrap()
}

/// A copy of the CI cone case that stops after `max_time` seconds.
fn short_case(dir: &Path, max_time: f64) -> PathBuf {
    let base = std::fs::read_to_string(root().join("cases/ci/cone90-ps2.toml")).unwrap();
    let text = base.replace("max_time = 0.08", &format!("max_time = {max_time}"));
    assert_ne!(text, base, "the CI case's max_time line changed; update this test");
    let p = dir.join("short.toml");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn ci_cone_case_runs_end_to_end() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("run");
    ejecta()
        .args(["run", "cases/ci/cone90-ps2.toml", "--quiet", "--bed"])
        .arg(ci_bed())
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    let r = result(&out);
    assert_eq!(r["status"], "ok");
    assert!(["fate_decided", "max_time"].contains(&r["stop_reason"].as_str().unwrap()));
    let depth = r["penetration_depth_mm_final"].as_f64().unwrap();
    assert!(depth > 5.0 && depth < 100.0, "a 4.7 g cone at 11 m/s penetrates centimetres, got {depth} mm");
    assert!(r["penetration_depth_mm_max"].as_f64().unwrap() >= depth - 1e-9);
    assert!(r["ejected_mass_g"].as_f64().unwrap() >= 0.0);
    assert!(r["n_grains"].as_u64().unwrap() > 3000);
    let series = std::fs::read_to_string(out.join("series.csv")).unwrap();
    assert!(series.lines().count() > 100, "series.csv has {} lines", series.lines().count());
    assert!(out.join("snapshots/initial.vtk").exists() && out.join("snapshots/final.csv").exists());
}

/// Runs `case` with a checkpoint every step and kills it (SIGKILL) after five checkpoints.
fn run_and_kill(case: &Path, bed: &Path, out: &Path) {
    let exe = assert_cmd::cargo::cargo_bin("ejecta");
    let mut child = std::process::Command::new(&exe)
        .current_dir(root())
        .arg("run")
        .arg(case)
        .args(["--quiet", "--checkpoint-every", "0", "--bed"])
        .arg(bed)
        .arg("--out")
        .arg(out)
        .spawn()
        .unwrap();
    // Wait for a few checkpoints, then kill without warning.
    let t0 = Instant::now();
    let cp = out.join("checkpoint.bin");
    let mut seen = 0;
    let mut last = None;
    while seen < 5 && t0.elapsed() < Duration::from_secs(120) {
        if let Ok(m) = std::fs::metadata(&cp).and_then(|m| m.modified())
            && last != Some(m)
        {
            last = Some(m);
            seen += 1;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap(); // SIGKILL
    let status = child.wait().unwrap();
    assert!(seen >= 5, "no checkpoints appeared");
    assert!(!status.success(), "the run finished before it could be killed; make the case longer");
    assert!(!out.join("result.json").exists(), "a killed run must not leave a result");
}

/// Runs `case` straight and killed-then-resumed; asserts both end alike and returns the final
/// state hash.
fn straight_and_resumed(case: &Path, dir: &Path) -> String {
    let bed = ci_bed();
    let straight = dir.join("straight");
    ejecta().arg("run").arg(case).arg("--quiet").arg("--bed").arg(&bed).arg("--out").arg(&straight).assert().success();
    let reference = result(&straight)["final_state_hash"].as_str().unwrap().to_string();

    let killed = dir.join("killed");
    run_and_kill(case, &bed, &killed);
    ejecta().args(["run", "--quiet", "--resume"]).arg(&killed).assert().success();
    let r = result(&killed);
    assert_eq!(r["provenance"]["resumed"], true);
    assert_eq!(r["final_state_hash"].as_str().unwrap(), reference, "resumed run differs from the uninterrupted one");
    assert_eq!(
        std::fs::read_to_string(killed.join("series.csv")).unwrap(),
        std::fs::read_to_string(straight.join("series.csv")).unwrap(),
        "series differ"
    );
    reference
}

#[test]
fn a_killed_run_resumes_to_a_bit_identical_end() {
    let tmp = tempfile::tempdir().unwrap();
    let case = short_case(tmp.path(), 0.01);
    straight_and_resumed(&case, tmp.path());
}

/// The spring frame is not in the checkpoint (its layout predates the option): a resumed run
/// takes it from case.json, so a `project` run resumes in LIGGGHTS' frame, not pkdgrav's.
#[test]
fn a_killed_run_in_liggghts_spring_frame_resumes_in_it() {
    let tmp = tempfile::tempdir().unwrap();
    let pk_dir = tmp.path().join("pkdgrav");
    let pr_dir = tmp.path().join("project");
    std::fs::create_dir_all(&pk_dir).unwrap();
    std::fs::create_dir_all(&pr_dir).unwrap();
    let pk_case = short_case(&pk_dir, 0.004);
    let text = std::fs::read_to_string(&pk_case).unwrap();
    let projected = text.replacen("[contact]\n", "[contact]\nspring_frame = \"project\"\n", 1);
    assert_ne!(projected, text, "the CI case has no [contact] table; update this test");
    let pr_case = pr_dir.join("short.toml");
    std::fs::write(&pr_case, projected).unwrap();
    let bed = ci_bed();
    let pk = pk_dir.join("run");
    ejecta().arg("run").arg(&pk_case).arg("--quiet").arg("--bed").arg(&bed).arg("--out").arg(&pk).assert().success();
    let pk_hash = result(&pk)["final_state_hash"].as_str().unwrap().to_string();
    let pr_hash = straight_and_resumed(&pr_case, &pr_dir);
    assert_ne!(pr_hash, pk_hash, "the spring frame changes the run");
    let case_json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(pr_dir.join("killed/case.json")).unwrap()).unwrap();
    assert_eq!(case_json["spring_frame"], "project", "case.json records the frame");
}
