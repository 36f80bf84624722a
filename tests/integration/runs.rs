//! End-to-end native runs of the CI cases on the committed CI bed, and the resume guarantee: a run
//! killed with SIGKILL and resumed from its checkpoint ends in a bit-identical final state.

use super::common::{assert_resumed_like, ci_bed, ejecta, lattice_bed, result, root, short_case};
use std::path::Path;
use std::time::{Duration, Instant};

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
    assert_resumed_like(&killed, &straight);
    reference
}

#[test]
fn a_killed_run_resumes_to_a_bit_identical_end() {
    let tmp = tempfile::tempdir().unwrap();
    let case = short_case(tmp.path(), 0.01);
    straight_and_resumed(&case, tmp.path());
}

/// A killed run whose checkpoint is stored gzip-compressed (`checkpoint.bin.gz`, as a run under
/// way is committed) is measured by `bench --from-run` with the directory left as it is, and
/// resumed by `run --resume`, which decompresses it, to the end of the run never killed; the
/// finished run holds neither form of the checkpoint.
#[test]
fn a_compressed_checkpoint_is_benched_and_resumed() {
    use std::io::Write;
    let tmp = tempfile::tempdir().unwrap();
    let case = short_case(tmp.path(), 0.01);
    let bed = ci_bed();
    let straight = tmp.path().join("straight");
    ejecta().arg("run").arg(&case).arg("--quiet").arg("--bed").arg(&bed).arg("--out").arg(&straight).assert().success();
    let killed = tmp.path().join("killed");
    run_and_kill(&case, &bed, &killed);
    let (plain, gz) = (killed.join("checkpoint.bin"), killed.join("checkpoint.bin.gz"));
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    enc.write_all(&std::fs::read(&plain).unwrap()).unwrap();
    std::fs::write(&gz, enc.finish().unwrap()).unwrap();
    std::fs::remove_file(&plain).unwrap();

    let out =
        ejecta().args(["bench", "--threads", "1", "--run-steps", "5", "--from-run"]).arg(&killed).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("5 steps"), "{}", String::from_utf8_lossy(&out.stdout));
    assert!(gz.exists() && !plain.exists(), "bench leaves the run directory as it is");

    let out = ejecta().args(["run", "--quiet", "--resume"]).arg(&killed).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("checkpoint.bin.gz decompressed"));
    assert_resumed_like(&killed, &straight);
    assert!(!gz.exists() && !plain.exists(), "a finished run keeps no checkpoint");
}

/// A fresh run into a directory that holds an earlier run's files removes its result.json,
/// series.csv and checkpoints as it starts, before it writes its own: until then they would be
/// taken for its own (by `status`, or by a resume after a kill).
#[test]
fn a_fresh_run_removes_an_earlier_runs_files_as_it_starts() {
    let tmp = tempfile::tempdir().unwrap();
    let case = short_case(tmp.path(), 0.05);
    let out = tmp.path().join("run");
    std::fs::create_dir_all(&out).unwrap();
    let stale = ["result.json", "series.csv", "checkpoint.bin", "checkpoint.bin.gz"];
    for name in stale {
        std::fs::write(out.join(name), "an earlier run").unwrap();
    }
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("ejecta"))
        .current_dir(root())
        .arg("run")
        .arg(&case)
        .args(["--quiet", "--threads", "1", "--bed"])
        .arg(ci_bed())
        .arg("--out")
        .arg(&out)
        .spawn()
        .unwrap();
    let earlier = |name: &str| std::fs::read_to_string(out.join(name)).is_ok_and(|t| t == "an earlier run");
    let t0 = Instant::now();
    let gone = loop {
        if stale.iter().all(|n| !earlier(n)) {
            break true;
        }
        if child.try_wait().unwrap().is_some() || t0.elapsed() > Duration::from_secs(120) {
            break false;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let running = child.try_wait().unwrap().is_none();
    let _ = child.kill();
    let _ = child.wait();
    assert!(
        gone,
        "the earlier run's files were still there: {:?}",
        stale.iter().filter(|n| earlier(n)).collect::<Vec<_>>()
    );
    assert!(running, "the run ended before it was seen to remove them; make the case longer");
}

/// Runs the short CI cone with `common` added to its `[contact]` table, with and without
/// `key = "value"` on top: the run with the option, killed and resumed, ends as the same run
/// straight, and differs from the run without it; case.json records the option.
fn an_option_survives_resume(common: &str, key: &str, value: &str) {
    let tmp = tempfile::tempdir().unwrap();
    let base_dir = tmp.path().join("base");
    let opt_dir = tmp.path().join("option");
    std::fs::create_dir_all(&base_dir).unwrap();
    std::fs::create_dir_all(&opt_dir).unwrap();
    let short = short_case(&base_dir, 0.004);
    let text = std::fs::read_to_string(&short).unwrap();
    assert!(text.contains("[contact]\n"), "the CI case has no [contact] table; update this test");
    let base = text.replacen("[contact]\n", &format!("[contact]\n{common}"), 1);
    let with = base.replacen("[contact]\n", &format!("[contact]\n{key} = \"{value}\"\n"), 1);
    let (base_case, opt_case) = (base_dir.join("case.toml"), opt_dir.join("case.toml"));
    std::fs::write(&base_case, base).unwrap();
    std::fs::write(&opt_case, with).unwrap();
    let bed = ci_bed();
    let plain = base_dir.join("run");
    ejecta()
        .arg("run")
        .arg(&base_case)
        .arg("--quiet")
        .arg("--bed")
        .arg(&bed)
        .arg("--out")
        .arg(&plain)
        .assert()
        .success();
    let plain_hash = result(&plain)["final_state_hash"].as_str().unwrap().to_string();
    let opt_hash = straight_and_resumed(&opt_case, &opt_dir);
    assert_ne!(opt_hash, plain_hash, "{key} = {value:?} changes the run");
    let case_json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(opt_dir.join("killed/case.json")).unwrap()).unwrap();
    assert_eq!(case_json[key], value, "case.json records {key}");
}

/// The spring frame is not in the checkpoint (its layout predates the option): a resumed run
/// takes it from case.json, so a `project` run resumes in LIGGGHTS' frame, not pkdgrav's.
#[test]
fn a_killed_run_in_liggghts_spring_frame_resumes_in_it() {
    an_option_survives_resume("", "spring_frame", "project");
}

/// The facet contact point is not in the checkpoint either: a run on facet walls with YADE's
/// mid-overlap point resumes with it, not with the wall's surface.
#[test]
fn a_killed_run_with_the_mid_overlap_facet_point_resumes_with_it() {
    an_option_survives_resume("wall_mesh = \"facets\"\n", "facet_point", "mid_overlap");
}

/// The tiny cup on its lattice bed, struck gently, with the `reach` stop rule: written into
/// `dir` with the bed in `dir/beds`; the case file's path.
fn gentle_reach_case(dir: &Path, max_time: f64) -> std::path::PathBuf {
    let base = std::fs::read_to_string(root().join("tests/cases/cross-tiny.toml")).unwrap();
    let text = base.replace("speed = 11.0      # m/s", "speed = 0.3").replace(
        "max_time = 0.004  # s",
        &format!("max_time = {max_time}\nmin_time = 0.01\nstop_rule = \"reach\"\nreach_window = 0.004"),
    );
    assert!(text.contains("speed = 0.3") && text.contains("reach_window"), "the tiny case changed; update this test");
    std::fs::create_dir_all(dir).unwrap();
    let case_path = dir.join("gentle.toml");
    std::fs::write(&case_path, text).unwrap();
    let c = ejecta::case::Case::from_file(&case_path).unwrap();
    let (csv, json) = ejecta::bed::cache_paths(&dir.join("beds"), &c.bed);
    lattice_bed(&c, 8).write(&csv, &json).unwrap();
    case_path
}

/// `ejecta run --check-stop` goes on past the moment the stop rule fires and records it: the
/// plain run stops at exactly that step with the same mass, and nothing changed after it. A run
/// too short for the rule to fire fails the check (exit 1).
#[test]
fn check_stop_continues_past_the_reach_rule_and_records_what_changed() {
    let tmp = tempfile::tempdir().unwrap();
    let case = gentle_reach_case(tmp.path(), 0.06);
    let run = |out: &str, check: bool| {
        let mut c = ejecta();
        c.arg("run").arg(&case).args(["--quiet", "--threads", "1", "--beds"]).arg(tmp.path().join("beds"));
        if check {
            c.arg("--check-stop");
        }
        c.arg("--out").arg(tmp.path().join(out)).output().unwrap()
    };
    let o = run("checked", true);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("held"));
    let checked = result(&tmp.path().join("checked"));
    let chk = &checked["stop_check"];
    assert_eq!(checked["stop_reason"], "max_time");
    assert_eq!(chk["rule"], "reach");
    let fired = chk["fired_at_s"].as_f64().expect("the rule fired");
    assert!((0.01..0.06).contains(&fired), "fired at {fired} s");
    assert_eq!(chk["left_after"].as_array().unwrap().len(), 0);
    assert_eq!(chk["returned_after"].as_array().unwrap().len(), 0);

    let o = run("plain", false);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let plain = result(&tmp.path().join("plain"));
    assert_eq!(plain["stop_reason"], "fate_decided");
    assert_eq!(plain["steps"], chk["fired_at_step"], "the plain run stops where the check saw the rule fire");
    assert_eq!(plain["ejected_mass_g"], chk["ejected_mass_at_fire_g"]);
    assert_eq!(plain["ejected_grains"].as_u64().unwrap() as usize, chk["ejected_at_fire"].as_array().unwrap().len());
    assert!(plain.get("stop_check").is_none());

    let short = gentle_reach_case(&tmp.path().join("short"), 0.005);
    let o = ejecta()
        .arg("run")
        .arg(&short)
        .args(["--quiet", "--threads", "1", "--check-stop", "--beds"])
        .arg(tmp.path().join("short/beds"))
        .arg("--out")
        .arg(tmp.path().join("short/run"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("never fired before run.max_time"));
    assert!(result(&tmp.path().join("short/run"))["stop_check"]["fired_at_s"].is_null());
}
