//! Campaigns end to end (`ejecta sweep`, `ejecta status`, `ejecta collect`) on a tiny suite: four
//! impact speeds into a lattice bed of a 50-mm cup for a few milliseconds, so a campaign runs in
//! seconds.

use super::common::{ejecta, lattice_bed};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

/// The tiny base case: the tiny cross-code case (`tests/cases/cross-tiny.toml`) named `tiny`,
/// on a lattice bed, for `max_time` seconds.
pub(super) fn base_case(max_time: f64) -> String {
    let path = super::common::root().join("tests/cases/cross-tiny.toml");
    let mut case: toml::Table = std::fs::read_to_string(&path).unwrap().parse().unwrap();
    case.insert("name".into(), "tiny".into());
    case.insert("description".into(), "90° cone into a 50 mm cup of 5-mm beads (lattice), PS2, k_n = 1e6 N/m".into());
    case["run"].as_table_mut().unwrap().insert("max_time".into(), max_time.into());
    toml::to_string(&case).unwrap()
}

/// The suite: the impact speeds, labelled `v1`, `v2`, … so that an edited value keeps its member
/// id (`tiny-v1`, …).
pub(super) fn suite_text(speeds: &[f64]) -> String {
    format!(
        "version = 1\nname = \"tiny\"\ndescription = \"impact speeds\"\nbase = \"base.toml\"\n\n[[axis]]\n\
         key = \"impact.speed\"\nvalues = [{}]\nlabels = [{}]\n",
        speeds.iter().map(|s| format!("{s:?}")).collect::<Vec<_>>().join(", "),
        (1..=speeds.len()).map(|k| format!("\"v{k}\"")).collect::<Vec<_>>().join(", ")
    )
}

const SPEEDS: [f64; 4] = [9.0, 10.0, 11.0, 12.0];
const IDS: [&str; 4] = ["tiny-v1", "tiny-v2", "tiny-v3", "tiny-v4"];

/// A suite and a bed cache holding its lattice bed, in `dir`; returns (suite file, bed cache).
fn fixture(dir: &Path, max_time: f64) -> (PathBuf, PathBuf) {
    fixture_with(dir, max_time, &SPEEDS)
}

/// A suite of the tiny case at `speeds` (m/s) and a bed cache holding its lattice bed, in `dir`;
/// returns (suite file, bed cache).
pub(super) fn fixture_with(dir: &Path, max_time: f64, speeds: &[f64]) -> (PathBuf, PathBuf) {
    std::fs::write(dir.join("base.toml"), base_case(max_time)).unwrap();
    let suite = dir.join("suite.toml");
    std::fs::write(&suite, suite_text(speeds)).unwrap();
    let case = ejecta::case::Case::from_toml(&base_case(max_time), Path::new("base.toml")).unwrap();
    let beds = dir.join("beds");
    let mut bed = lattice_bed(&case, 4);
    let (csv, json) = ejecta::bed::cache_paths(&beds, &case.bed);
    bed.write(&csv, &json).unwrap();
    (suite, beds)
}

pub(super) fn sweep(suite: &Path, camp: &Path, beds: &Path, extra: &[&str]) -> (std::process::Output, f64) {
    let t0 = Instant::now();
    let out = ejecta()
        .arg("sweep")
        .arg(suite)
        .arg("--campaign")
        .arg(camp)
        .arg("--beds")
        .arg(beds)
        .args(extra)
        .output()
        .unwrap();
    (out, t0.elapsed().as_secs_f64())
}

pub(super) fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

pub(super) fn result(camp: &Path, id: &str) -> serde_json::Value {
    let p = camp.join("runs").join(id).join("native/result.json");
    serde_json::from_str(&std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))).unwrap()
}

pub(super) fn manifest(camp: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(camp.join("manifest.json")).unwrap()).unwrap()
}

fn mtime(p: &Path) -> SystemTime {
    std::fs::metadata(p).and_then(|m| m.modified()).unwrap()
}

/// results.csv as rows of cells.
pub(super) fn csv_rows(camp: &Path) -> Vec<Vec<String>> {
    let mut r = csv::ReaderBuilder::new().has_headers(false).from_path(camp.join("results.csv")).unwrap();
    r.records().map(|x| x.unwrap().iter().map(str::to_string).collect()).collect()
}

/// results.csv without the columns that depend on the machine's pace and threads.
pub(super) fn csv_without_timing(camp: &Path) -> Vec<Vec<String>> {
    let rows = csv_rows(camp);
    let drop: Vec<usize> = rows[0]
        .iter()
        .enumerate()
        .filter(|(_, h)| ["wall_time_s", "particle_steps_per_s", "threads"].contains(&h.as_str()))
        .map(|(i, _)| i)
        .collect();
    assert_eq!(drop.len(), 3, "{:?}", rows[0]);
    rows.into_iter()
        .map(|r| r.into_iter().enumerate().filter(|(i, _)| !drop.contains(i)).map(|(_, c)| c).collect())
        .collect()
}

/// `ejecta collect` (exit 0, or 1 when a gate fails: the tiny case matches the paper's setups
/// loosely and fails some of its gates).
pub(super) fn collect(camp: &Path) -> std::process::Output {
    let out = ejecta().arg("collect").arg(camp).args(["--quiet", "--no-restitution"]).output().unwrap();
    assert!(matches!(out.status.code(), Some(0 | 1)), "{}\n{}", text(&out.stdout), text(&out.stderr));
    assert!(text(&out.stdout).contains("results: "), "{}", text(&out.stdout));
    out
}

/// A 4-member campaign with 2 jobs × 1 thread and with 1 job × 2 threads gives bit-identical
/// members and the same results.csv (timing columns aside); a second sweep runs nothing; status
/// prints a row per member; a member whose case was edited afterwards is refused (exit 2) with
/// both hashes. Prints both campaigns' wall times.
#[test]
fn sweep_jobs_and_threads_agree_reruns_skip_and_edits_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let (suite, beds) = fixture(tmp.path(), 0.004);
    let a = tmp.path().join("jobs2x1");
    let b = tmp.path().join("jobs1x2");
    let (out_a, wall_a) = sweep(&suite, &a, &beds, &["--jobs", "2", "--threads-per-job", "1"]);
    assert!(out_a.status.success(), "{}\n{}", text(&out_a.stdout), text(&out_a.stderr));
    let (out_b, wall_b) = sweep(&suite, &b, &beds, &["--jobs", "1", "--threads-per-job", "2"]);
    assert!(out_b.status.success(), "{}\n{}", text(&out_b.stdout), text(&out_b.stderr));
    eprintln!(
        "campaign wall time, 4 members: --jobs 2 --threads-per-job 1: {wall_a:.2} s; --jobs 1 --threads-per-job 2: {wall_b:.2} s"
    );

    let m = manifest(&a);
    let members = m["members"].as_array().unwrap();
    assert_eq!(members.iter().map(|x| x["id"].as_str().unwrap()).collect::<Vec<_>>(), IDS);
    for (x, s) in members.iter().zip(SPEEDS) {
        assert_eq!(x["state"], "done");
        assert_eq!(x["axes"][0]["key"], "impact.speed");
        assert_eq!(x["axes"][0]["value"].as_f64(), Some(s));
        assert!(x["job_id"].as_str().unwrap().starts_with("local:"));
        assert!(x["bed_content_hash"].as_str().is_some_and(|h| h.len() == 64));
        assert_eq!(x["engine"], "native");
        assert!(a.join("cases").join(format!("{}.toml", x["id"].as_str().unwrap())).exists());
    }
    let mut hashes = Vec::new();
    for id in IDS {
        let (ra, rb) = (result(&a, id), result(&b, id));
        assert_eq!(ra["status"], "ok");
        assert_eq!(ra["provenance"]["threads"], 1);
        assert_eq!(rb["provenance"]["threads"], 2);
        assert_eq!(ra["provenance"]["case_hash"], members.iter().find(|x| x["id"] == id).unwrap()["case_hash"]);
        let h = ra["final_state_hash"].as_str().unwrap().to_string();
        assert_eq!(h, rb["final_state_hash"].as_str().unwrap(), "{id}: 2 jobs × 1 thread vs 1 job × 2 threads");
        hashes.push(h);
    }
    hashes.dedup();
    assert_eq!(hashes.len(), 4, "four speeds, four different runs");

    // status: one row per member.
    let st = ejecta().arg("status").arg(&a).output().unwrap();
    assert!(st.status.success());
    let st = text(&st.stdout);
    for id in IDS {
        let row = st.lines().find(|l| l.starts_with(id)).unwrap_or_else(|| panic!("no row for {id}:\n{st}"));
        let cells: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(cells[1], "done", "{row}");
        let t: f64 = cells[2].parse().unwrap();
        assert!((t - 0.004).abs() < 1e-9, "{row}");
        assert!(cells[3].parse::<f64>().is_ok() && cells[4].parse::<f64>().is_ok(), "{row}");
    }

    // collect: the same results.csv for both campaigns, units in the header.
    for camp in [&a, &b] {
        collect(camp);
        assert!(camp.join("report/index.html").exists() && camp.join("report/junit.xml").exists());
    }
    let rows = csv_rows(&a);
    assert_eq!(rows.len(), 5);
    let head = &rows[0];
    assert_eq!(head[..4], ["member", "impact.speed", "engine", "state"]);
    for col in ["ejected_mass_g", "penetration_depth_mm_final", "penetration_depth_mm_max", "wall_time_s", "sim_time_s"]
    {
        assert!(head.iter().any(|h| h == col), "{col} missing from {head:?}");
    }
    assert_eq!(rows[1][..4], ["tiny-v1", "9.0", "native", "done"]);
    assert_eq!(csv_without_timing(&a), csv_without_timing(&b), "results.csv differ beyond timing");

    // A second sweep runs nothing.
    let before: Vec<SystemTime> =
        IDS.iter().map(|id| mtime(&a.join("runs").join(id).join("native/result.json"))).collect();
    let walls: Vec<f64> = IDS.iter().map(|id| result(&a, id)["wall_time_s"].as_f64().unwrap()).collect();
    let (again, _) = sweep(&suite, &a, &beds, &["--jobs", "2"]);
    assert!(again.status.success(), "{}", text(&again.stderr));
    let (so, se) = (text(&again.stdout), text(&again.stderr));
    assert!(so.contains("0 to run, 0 to resume, 4 left as they are"), "{so}");
    assert!(!se.contains("started"), "{se}");
    assert!(so.contains("4 done") && so.contains("0 started"), "{so}");
    let after: Vec<SystemTime> =
        IDS.iter().map(|id| mtime(&a.join("runs").join(id).join("native/result.json"))).collect();
    assert_eq!(before, after, "no result was rewritten");
    assert_eq!(walls, IDS.iter().map(|id| result(&a, id)["wall_time_s"].as_f64().unwrap()).collect::<Vec<_>>());

    // One member's case edited (same label, so the same id): refused, nothing runs.
    std::fs::write(&suite, suite_text(&[9.0, 10.0, 11.0, 12.5])).unwrap();
    let recorded = manifest(&a)["members"][3]["case_hash"].as_str().unwrap().to_string();
    let now = ejecta::orchestrate::resolve_suite(suite.to_str().unwrap()).unwrap().cases[3].hash();
    assert_ne!(recorded, now);
    let (edited, _) = sweep(&suite, &a, &beds, &[]);
    assert_eq!(edited.status.code(), Some(2), "{}", text(&edited.stderr));
    let err = text(&edited.stderr);
    assert!(err.contains("member tiny-v4") && err.contains(&recorded) && err.contains(&now), "{err}");
    assert!(!err.contains("tiny-v1"), "only the edited member is named: {err}");
    assert_eq!(after[3], mtime(&a.join("runs/tiny-v4/native/result.json")));
    assert_eq!(manifest(&a)["members"][3]["case_hash"].as_str().unwrap(), recorded, "the manifest is unchanged");
}

/// SIGTERM to a sweep is forwarded to its running member, which stops with a checkpoint; the
/// sweep exits 3. Status and collect show the interrupted and pending members (empty metrics);
/// the next sweep resumes the interrupted member to the same end as a run never stopped.
#[test]
fn sweep_interrupted_by_sigterm_resumes_and_unfinished_members_are_marked() {
    let tmp = tempfile::tempdir().unwrap();
    let (suite, beds) = fixture(tmp.path(), 0.03);
    let camp = tmp.path().join("camp");
    let exe = assert_cmd::cargo::cargo_bin("ejecta");
    let child = std::process::Command::new(&exe)
        .current_dir(super::common::root())
        .arg("sweep")
        .arg(&suite)
        .arg("--campaign")
        .arg(&camp)
        .arg("--beds")
        .arg(&beds)
        .args(["--jobs", "1", "--quiet"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the first member runs (its series is written only at its end or checkpoint).
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(60) {
        let running = std::fs::read_to_string(camp.join("manifest.json"))
            .ok()
            .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
            .is_some_and(|m| m["members"][0]["state"] == "running");
        if running {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(700));
    let pid = rustix::process::Pid::from_raw(child.id() as i32).unwrap();
    rustix::process::kill_process(pid, rustix::process::Signal::TERM).unwrap();
    let out = child.wait_with_output().unwrap();
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{}\n{err}", text(&out.stdout));
    assert!(err.contains("SIGTERM forwarded to 1 running member"), "{err}");
    let m = manifest(&camp);
    let states: Vec<&str> = m["members"].as_array().unwrap().iter().map(|x| x["state"].as_str().unwrap()).collect();
    assert_eq!(states, ["interrupted", "pending", "pending", "pending"], "{err}");
    let run = camp.join("runs/tiny-v1/native");
    assert!(run.join("checkpoint.bin").exists());
    assert_eq!(result(&camp, "tiny-v1")["status"], "interrupted");

    let st = text(&ejecta().arg("status").arg(&camp).output().unwrap().stdout);
    let row = |id: &str| st.lines().find(|l| l.starts_with(id)).unwrap_or_else(|| panic!("{id}:\n{st}")).to_string();
    assert!(row("tiny-v1").split_whitespace().nth(1) == Some("interrupted"), "{st}");
    let t: f64 = row("tiny-v1").split_whitespace().nth(2).unwrap().parse().unwrap();
    assert!(t > 0.0 && t < 0.03, "{st}");
    assert!(row("tiny-v2").split_whitespace().collect::<Vec<_>>()[1..5] == ["pending", "-", "-", "-"], "{st}");

    collect(&camp);
    let rows = csv_rows(&camp);
    let state = rows[0].iter().position(|h| h == "state").unwrap();
    let mass = rows[0].iter().position(|h| h == "ejected_mass_g").unwrap();
    assert_eq!(rows.iter().skip(1).map(|r| r[state].as_str()).collect::<Vec<_>>(), states);
    for r in &rows[1..] {
        assert!(r[state + 1..].iter().all(|c| c.is_empty()), "unfinished members have empty metrics: {r:?}");
    }
    assert!(rows[1][mass].is_empty());
    // The report draws the unfinished members as such, never as zero.
    let html = std::fs::read_to_string(camp.join("report/index.html")).unwrap();
    assert!(html.contains("4 campaign members without a result are drawn as empty outlines"), "{html}");
    let svg = std::fs::read_to_string(camp.join("report/fig-ejected-mass.svg")).unwrap();
    let states_drawn: Vec<&str> = svg.lines().filter(|l| ["interrupted", "pending"].contains(&l.trim())).collect();
    assert_eq!(states_drawn.len(), 4, "each member's state is in the figure");
    for id in IDS {
        assert!(svg.contains(&format!("PS2 [native] · {id}")), "{id} has its own bar");
    }

    // The next sweep resumes the interrupted member and runs the others.
    let (again, _) = sweep(&suite, &camp, &beds, &["--jobs", "2", "--quiet"]);
    let se = text(&again.stderr);
    assert!(again.status.success(), "{se}");
    assert!(se.contains("tiny-v1: resuming from its checkpoint"), "{se}");
    let r = result(&camp, "tiny-v1");
    assert_eq!((r["status"].as_str(), r["provenance"]["resumed"].as_bool()), (Some("ok"), Some(true)));
    let straight = tmp.path().join("straight");
    ejecta()
        .arg("run")
        .arg(camp.join("cases/tiny-v1.toml"))
        .arg("--beds")
        .arg(&beds)
        .args(["--quiet", "--threads", "1", "--out"])
        .arg(&straight)
        .assert()
        .success();
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(straight.join("result.json")).unwrap()).unwrap();
    assert_eq!(r["final_state_hash"], s["final_state_hash"], "resumed member vs a run never stopped");
    assert_eq!(r["provenance"]["case_hash"], s["provenance"]["case_hash"], "the case file gives the member's hash");
}

/// `collect` draws a scatter that is tested against a published mean ± σ as its own figure
/// (each run, their mean ± 1σ, the reference, the test), and as one bar of the ejected-mass
/// figure; a campaign without such a test has no scatter figure.
#[test]
fn collect_draws_the_impact_point_scatter_tested_against_a_reference() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let (_, beds) = fixture_with(dir, 0.004, &[11.0]);
    let suite = dir.join("scatter.toml");
    std::fs::write(
        &suite,
        "version = 1\nname = \"tiny-scatter\"\ndescription = \"three impact points\"\nbase = \"base.toml\"\n\n\
         [[axis]]\nkey = \"impact.scatter_point\"\nvalues = [0, 1, 2]\nlabels = [\"p0\", \"p1\", \"p2\"]\n",
    )
    .unwrap();
    let camp = dir.join("camp");
    let (out, _) = sweep(&suite, &camp, &beds, &["--jobs", "2", "--quiet"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    std::fs::write(
        dir.join("lab.toml"),
        "version = 1\nname = \"lab\"\ntitle = \"a laboratory's scatter\"\n\n[[reference]]\n\
         id = \"lab.tiny.depth\"\nquantity = \"penetration_depth_final\"\nunit = \"mm\"\nkind = \"experiment\"\n\
         source = \"test\"\nvalue = 5.0\nuncertainty = { sigma = 0.5, n = 9, meaning = \"1σ over 9 impacts\" }\n\
         setup = { projectile = \"cone90\", material = \"PS2\" }\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("tol.toml"),
        "version = 1\n\n[[check]]\nid = \"lab.scatter\"\nreferences = [\"lab.*\"]\n\
         tolerance = { type = \"statistical\", alpha = 0.05 }\ngate = false\nreason = \"a test\"\n",
    )
    .unwrap();
    let empty = dir.join("no-refs");
    std::fs::create_dir_all(&empty).unwrap();
    // `ejecta collect` on the campaign with the test's tolerances, no stored references and
    // optionally one reference file.
    let collect_with = |reference: Option<&Path>| {
        let mut cmd = ejecta();
        cmd.arg("collect")
            .arg(&camp)
            .args(["--quiet", "--no-restitution", "--tolerances"])
            .arg(dir.join("tol.toml"))
            .arg("--references")
            .arg(&empty);
        if let Some(r) = reference {
            cmd.arg("--reference").arg(r);
        }
        cmd.output().unwrap()
    };
    let out = collect_with(Some(&dir.join("lab.toml")));
    assert!(out.status.success(), "{}\n{}", text(&out.stdout), text(&out.stderr));
    let html = std::fs::read_to_string(camp.join("report/index.html")).unwrap();
    assert!(html.contains("Runs tested as a sample against a published mean"), "{html}");
    let svg = std::fs::read_to_string(camp.join("report/fig-scatter.svg")).unwrap();
    for word in ["3 runs [native] against lab.tiny.depth", "mean", "reference", "Welch", "n = 3"] {
        assert!(svg.contains(word), "{word} not in the scatter figure");
    }
    // The ejected-mass figure draws the three impact points as one bar (their mean ± 1σ).
    let bars = std::fs::read_to_string(camp.join("report/fig-ejected-mass.svg")).unwrap();
    assert!(bars.contains("PS2 [native] · 3 impact points"), "the scatter is one series");
    assert!(!bars.contains("· tiny-scatter-p1"), "no bar of its own for a scatter member");

    // Without the reference there is no statistical test and no scatter figure.
    let out = collect_with(None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(!camp.join("report/fig-scatter.svg").exists());
    assert!(!std::fs::read_to_string(camp.join("report/index.html")).unwrap().contains("Runs tested as a sample"));
}

/// A LIGGGHTS member stopped by SIGTERM to its sweep after a restart in the second half of its
/// run keeps that restart as its checkpoint (the sweep exits 3, the member is interrupted); the
/// next sweep resumes it from there (the bed read again from the cache), and it ends with the
/// series and result of the same member in a campaign never stopped.
#[test]
fn a_liggghts_member_stopped_by_sigterm_is_resumed_by_the_next_sweep() {
    let test = "a_liggghts_member_stopped_by_sigterm_is_resumed_by_the_next_sweep";
    if let Err(e) = ejecta::external::locate(ejecta::case::Engine::Liggghts) {
        super::common::skip(test, &e.to_string());
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (suite, beds) = fixture_with(tmp.path(), 0.012, &[11.0]);
    let opts = ["--engine", "liggghts", "--checkpoint-every", "0", "--quiet"];
    let run_of = |camp: &Path| camp.join("runs/tiny-v1/liggghts");
    let read = |camp: &Path| super::common::result(&run_of(camp));
    let straight = tmp.path().join("straight");
    let (out, _) = sweep(&suite, &straight, &beds, &opts);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let total = read(&straight)["steps"].as_u64().unwrap();

    let camp = tmp.path().join("camp");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("ejecta"))
        .current_dir(super::common::root())
        .arg("sweep")
        .arg(&suite)
        .arg("--campaign")
        .arg(&camp)
        .arg("--beds")
        .arg(&beds)
        .args(opts)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Stopped after the projectile's strike: a restart written while it still strikes the bed
    // does not continue bit for bit (docs/cross-code.md).
    let t0 = Instant::now();
    while super::common::last_external_restart(&run_of(&camp)).is_none_or(|s| s < total / 2) {
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended before its member's second half");
        assert!(t0.elapsed() < Duration::from_secs(180), "no restart in the second half");
        std::thread::sleep(Duration::from_millis(5));
    }
    let pid = rustix::process::Pid::from_raw(child.id() as i32).unwrap();
    rustix::process::kill_process(pid, rustix::process::Signal::TERM).unwrap();
    let status = child.wait().unwrap();
    let mut err = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
    assert_eq!(status.code(), Some(3), "{err}");
    assert_eq!(manifest(&camp)["members"][0]["state"], "interrupted", "{err}");
    assert!(run_of(&camp).join("checkpoint.bin").exists(), "{err}");
    let interim = read(&camp);
    assert_eq!(interim["status"], "interrupted");
    assert!(interim["steps"].as_u64().unwrap() >= total / 2, "{interim}");

    let (again, _) = sweep(&suite, &camp, &beds, &opts);
    let se = text(&again.stderr);
    assert!(again.status.success(), "{se}");
    assert!(se.contains("tiny-v1: resuming from its checkpoint"), "{se}");
    super::common::assert_liggghts_resumed_like(&run_of(&camp), &run_of(&straight));
}

/// A finished run made outside a campaign (`ejecta run`) is taken as a member's result with
/// `--adopt ID=RUN_DIR`: refused for a run of another case (the differing key named), for an
/// unknown member and for a malformed spec; accepted for the member's case under another name;
/// then status shows the member done, a second adoption is refused, the next sweep runs only the
/// other member, and collect reports the adopted run's mass for the member.
#[test]
fn a_finished_outside_run_is_adopted_as_a_member() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let (suite, beds) = fixture_with(dir, 0.004, &[9.0, 11.0]);
    let camp = dir.join("camp");
    // Two runs outside the campaign: the member tiny-v2's case (11 m/s) renamed, and one at 10 m/s.
    let outside = |name: &str, speed: f64| {
        let mut case: toml::Table = base_case(0.004).parse().unwrap();
        case.insert("name".into(), name.into());
        case.insert("description".into(), "the same impact, run on its own".into());
        case["impact"].as_table_mut().unwrap().insert("speed".into(), speed.into());
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, toml::to_string(&case).unwrap()).unwrap();
        let run = dir.join(name);
        let out = ejecta()
            .arg("run")
            .arg(&file)
            .arg("--beds")
            .arg(&beds)
            .arg("--out")
            .arg(&run)
            .args(["--threads", "1", "--quiet"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}\n{}", text(&out.stdout), text(&out.stderr));
        run
    };
    let same = outside("alone-11", 11.0);
    let other = outside("alone-10", 10.0);
    let adopt = |spec: String| sweep(&suite, &camp, &beds, &["--adopt", &spec, "--no-run"]).0;

    let out = adopt(format!("tiny-v2={}", other.display()));
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(err.contains("cannot adopt") && err.contains("tiny-v2") && err.contains("impact"), "{err}");
    let out = adopt(format!("tiny-v9={}", same.display()));
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("no such member"), "{}", text(&out.stderr));
    let out = adopt(same.display().to_string());
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("ID=RUN_DIR"), "{}", text(&out.stderr));
    assert!(!camp.join("runs/tiny-v2/native/result.json").exists(), "nothing adopted yet");

    let out = adopt(format!("tiny-v2={}", same.display()));
    assert!(out.status.success(), "{}\n{}", text(&out.stdout), text(&out.stderr));
    let so = text(&out.stdout);
    assert!(so.contains("tiny-v2: adopted") && so.contains("1 to run, 0 to resume, 1 left as they are"), "{so}");
    assert!(!camp.join("runs/tiny-v1/native/result.json").exists(), "--no-run started nothing");
    let m = manifest(&camp);
    let v2 = &m["members"][1];
    assert_eq!((v2["id"].as_str(), v2["state"].as_str()), (Some("tiny-v2"), Some("done")));
    assert_eq!(v2["adopted"]["case"], "alone-11");
    let adopted = result(&camp, "tiny-v2");
    let original: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(same.join("result.json")).unwrap()).unwrap();
    assert_eq!(adopted, original);
    let st = text(&ejecta().arg("status").arg(&camp).output().unwrap().stdout);
    let row = |id: &str| st.lines().find(|l| l.starts_with(id)).unwrap_or_else(|| panic!("{st}")).to_string();
    assert_eq!(row("tiny-v2").split_whitespace().nth(1), Some("done"), "{st}");
    assert_eq!(row("tiny-v1").split_whitespace().nth(1), Some("pending"), "{st}");

    let out = adopt(format!("tiny-v2={}", same.display()));
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("done already"), "{}", text(&out.stderr));

    let (out, _) = sweep(&suite, &camp, &beds, &["--quiet"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let so = text(&out.stdout);
    assert!(so.contains("1 to run, 0 to resume, 1 left as they are") && so.contains("2 done"), "{so}");
    assert_eq!(result(&camp, "tiny-v2"), original, "the adopted result is left as it is");

    collect(&camp);
    let rows = csv_rows(&camp);
    let col = rows[0].iter().position(|h| h == "ejected_mass_g").unwrap();
    let v2 = rows.iter().find(|r| r[0] == "tiny-v2").unwrap();
    assert_eq!(v2[3], "done");
    let mass: f64 = v2[col].parse().unwrap();
    let want = original["ejected_mass_g"].as_f64().unwrap();
    assert!((mass - want).abs() <= 1e-9 * want.abs().max(1.0), "results.csv {mass} g, the adopted run {want} g");
}

/// Two campaigns collected into one report (`ejecta collect A B --report R`): each gets its
/// results.csv, the report holds the runs of both, a run both campaigns hold (the same impact in
/// each, identical final states) counted once with a note, the time-history, crater and ejecta
/// figures, and the paper table `summary.md`. Without `--report` the command is refused (exit 2).
#[test]
fn several_campaigns_are_collected_into_one_report() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let (suite_a, beds) = fixture_with(dir, 0.004, &[9.0, 11.0]);
    let suite_b = dir.join("suite-b.toml");
    std::fs::write(&suite_b, suite_text(&[11.0, 12.0])).unwrap();
    let (a, b) = (dir.join("camp-a"), dir.join("camp-b"));
    for (suite, camp) in [(&suite_a, &a), (&suite_b, &b)] {
        let (out, _) = sweep(suite, camp, &beds, &["--jobs", "2", "--quiet"]);
        assert!(out.status.success(), "{}\n{}", text(&out.stdout), text(&out.stderr));
    }
    assert_eq!(
        result(&a, "tiny-v2")["final_state_hash"],
        result(&b, "tiny-v1")["final_state_hash"],
        "the 11-m/s member of each campaign is the same run"
    );
    let collect = |extra: &[&str]| {
        ejecta().arg("collect").arg(&a).arg(&b).args(["--no-restitution", "--quiet"]).args(extra).output().unwrap()
    };
    let out = collect(&[]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stdout));
    assert!(text(&out.stderr).contains("--report"), "{}", text(&out.stderr));
    assert!(!a.join("results.csv").exists() && !a.join("report").exists(), "nothing written on a refusal");

    let report = dir.join("report");
    let out = collect(&["--report", report.to_str().unwrap()]);
    assert!(matches!(out.status.code(), Some(0 | 1)), "{}\n{}", text(&out.stdout), text(&out.stderr));
    let so = text(&out.stdout);
    for camp in [&a, &b] {
        assert_eq!(csv_rows(camp).len(), 3, "a header and two members in {}", camp.display());
        assert!(so.contains(&camp.join("results.csv").display().to_string()), "{so}");
    }
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert!(html.contains("3 runs."), "three distinct runs in the report");
    assert!(html.contains("is the same run as tiny-v2"), "the duplicate is named in a note");
    // A few milliseconds of impact may lift no grain through the rim plane yet.
    let crossings: u64 = [(&a, "tiny-v1"), (&a, "tiny-v2"), (&b, "tiny-v2")]
        .iter()
        .map(|(c, id)| result(c, id)["ejecta"]["n_crossings"].as_u64().unwrap())
        .sum();
    for fig in ["fig-history", "fig-crater", "fig-ejecta"] {
        assert!(html.contains(&format!("id=\"{fig}\"")), "{fig} not in the page");
        let svg = std::fs::read_to_string(report.join(format!("{fig}.svg"))).unwrap();
        if fig == "fig-ejecta" && crossings == 0 {
            assert!(svg.contains("no run recorded a grain rising"), "{fig} without crossings");
        } else {
            assert!(svg.contains("(3 runs"), "{fig}: the three runs are one group");
        }
    }
    let summary = std::fs::read_to_string(report.join("summary.md")).unwrap();
    assert!(summary.starts_with("| quantity (check) | reference | native | LIGGGHTS |"), "{summary}");
}
