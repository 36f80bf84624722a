//! The Slurm executor against a real Slurm: `ejecta sweep --executor slurm` submits to the
//! controller that `sinfo` answers for (`.ci/slurm-up` starts a single-node one on this host;
//! `.ci/run` does so before the tests), the members run as array tasks under slurmd, and
//! `ejecta status` / `ejecta collect` read what they left. Each test skips (a failure with
//! `EJECTA_NO_SKIP=1`) when `sinfo` does not answer.
//!
//! The campaigns are the tiny lattice-bed cases of `sweep.rs`: a few milliseconds of impact
//! (about a second of wall time per member) for the submission test, 300 ms (10–20 seconds) for
//! the members that are signalled or cancelled while they run, 1.5 s for the one that Slurm's
//! own time limit cuts into segments.

use super::common::{assert_external_resumed_like, assert_resumed_like, ejecta, last_external_restart, skip};
use super::sweep::{collect, csv_rows, fixture_with, manifest, result, sweep, text};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// Simulated time of the members that are signalled or cancelled while they run (s): long enough
/// (about 10 s of wall time on one fast core) that a resumed segment is still running when the
/// test signals it; a signal after a run's last step finds it finished, not interrupted.
const LONG: f64 = 0.3;

/// Longest wait for a member or job to reach a state: the node has 2 CPUs, shared with the rest
/// of the test suite (the time-limit test's member alone runs for some 2 minutes).
const PATIENCE: Duration = Duration::from_secs(420);

/// True if a Slurm controller answers `sinfo` with a node that can run jobs (at most 20 s);
/// otherwise the test is skipped with the reason.
fn slurm_available(test: &str) -> bool {
    let child = Command::new("sinfo").args(["-h", "-o", "%T"]).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn();
    let mut child = match child {
        Ok(c) => c,
        Err(e) => {
            skip(test, &format!("sinfo cannot be started ({e}): no Slurm here (.ci/slurm-up starts one)"));
            return false;
        }
    };
    let t0 = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t0.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            skip(test, "sinfo did not answer within 20 s: no Slurm controller (.ci/slurm-up starts one)");
            return false;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let out = child.wait_with_output().unwrap();
    let states = text(&out.stdout);
    let usable =
        states.lines().any(|s| ["idle", "mixed", "allocated", "completing"].contains(&s.trim().trim_end_matches('*')));
    if !out.status.success() || !usable {
        skip(
            test,
            &format!(
                "sinfo shows no node that can run jobs (exit {:?}, states {:?}, {}): .ci/slurm-up starts a Slurm",
                out.status.code(),
                states.trim(),
                text(&out.stderr).lines().last().unwrap_or("").trim()
            ),
        );
        return false;
    }
    true
}

/// True if both Slurm and LIGGGHTS are here; otherwise the test is skipped with the reason.
fn slurm_and_liggghts(test: &str) -> bool {
    slurm_and(ejecta::case::Engine::Liggghts, test)
}

/// Slurm (as [`slurm_available`]) and the external `code` installed, or the test is skipped.
fn slurm_and(code: ejecta::case::Engine, test: &str) -> bool {
    if !slurm_available(test) {
        return false;
    }
    match ejecta::external::locate(code) {
        Ok(_) => true,
        Err(e) => {
            skip(test, &e.to_string());
            false
        }
    }
}

/// The rows of `ejecta status DIR --json`.
fn status(camp: &Path) -> Vec<serde_json::Value> {
    let out = ejecta().arg("status").arg(camp).arg("--json").output().unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap().as_array().unwrap().clone()
}

/// The status row of member `id`.
fn row<'a>(rows: &'a [serde_json::Value], id: &str) -> &'a serde_json::Value {
    rows.iter().find(|r| r["id"] == id).unwrap_or_else(|| panic!("no status row for {id}: {rows:?}"))
}

/// Polls `ejecta status` until `done` holds for its rows (at most [`PATIENCE`]), calling `seen`
/// on every poll; the last rows.
fn wait_status(
    camp: &Path,
    what: &str,
    mut seen: impl FnMut(&[serde_json::Value]),
    done: impl Fn(&[serde_json::Value]) -> bool,
) -> Vec<serde_json::Value> {
    let t0 = Instant::now();
    loop {
        let rows = status(camp);
        seen(&rows);
        if done(&rows) {
            return rows;
        }
        assert!(t0.elapsed() < PATIENCE, "{what}: not within {PATIENCE:?}; status {rows:#?}\n{}", logs(camp));
        std::thread::sleep(Duration::from_millis(250));
    }
}

/// Every Slurm log of the campaign, for a failure message.
fn logs(camp: &Path) -> String {
    let mut out = String::new();
    if let Ok(dir) = std::fs::read_dir(camp.join("logs")) {
        for e in dir.flatten() {
            out += &format!("--- {}\n{}\n", e.path().display(), std::fs::read_to_string(e.path()).unwrap_or_default());
        }
    }
    out
}

/// The Slurm job id the manifest records for member `id`.
fn job_id(camp: &Path, id: &str) -> String {
    let m = manifest(camp);
    let member = m["members"].as_array().unwrap().iter().find(|x| x["id"] == id).unwrap().clone();
    member["job_id"].as_str().unwrap_or_else(|| panic!("{id} has no job id: {member}")).to_string()
}

/// `ejecta sweep SUITE --campaign DIR --executor slurm` with a 10-minute time limit; asserts it
/// submitted an array of `tasks` tasks, and returns the array job's id.
fn submit(suite: &Path, camp: &Path, beds: &Path, tasks: usize, extra: &[&str]) -> (String, String) {
    let args = [&["--executor", "slurm", "--time", "00:10:00", "--quiet"], extra].concat();
    let (out, _) = sweep(suite, camp, beds, &args);
    let (so, se) = (text(&out.stdout), text(&out.stderr));
    assert!(out.status.success(), "{so}\n{se}");
    let line = so.lines().find(|l| l.starts_with("array job ")).unwrap_or_else(|| panic!("no array job in {so}"));
    assert!(line.contains(&format!("with {tasks} tasks")), "{line}");
    (line.split_whitespace().nth(2).unwrap().to_string(), se)
}

/// `scancel ARGS`, which must succeed.
fn scancel(args: &[&str]) {
    let out = Command::new("scancel").args(args).output().unwrap();
    assert!(out.status.success(), "scancel {args:?}: {}", text(&out.stderr));
}

/// `scontrol show job JOB` as `key=value` words.
fn scontrol_job(job: &str) -> String {
    text(&Command::new("scontrol").args(["show", "job", job]).output().unwrap().stdout)
}

/// Waits until member `id` is running under Slurm and stepping (its initial snapshot written a
/// moment ago, or for a resumed segment, its job running again for a moment).
fn wait_running(camp: &Path, id: &str, resumed: bool) {
    let run = camp.join("runs").join(id).join("native");
    wait_status(
        camp,
        &format!("{id} running"),
        |_| {},
        |rows| row(rows, id)["job_state"] == "RUNNING" && (resumed || run.join("snapshots/initial.vtk").exists()),
    );
    // Past the start of ejecta (its signal handlers) and into the steps.
    std::thread::sleep(Duration::from_millis(if resumed { 2000 } else { 1500 }));
}

/// The members of the [`LONG`] suite (speeds 9 and 10 m/s) run once by the local executor,
/// uninterrupted (in the target's scratch directory, shared by the tests): the campaign directory.
fn reference() -> &'static Path {
    static REF: OnceLock<PathBuf> = OnceLock::new();
    REF.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("slurm-reference");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let (suite, beds) = fixture_with(&dir, LONG, &[9.0, 10.0]);
        let camp = dir.join("camp");
        let (out, _) = sweep(&suite, &camp, &beds, &["--jobs", "2", "--quiet"]);
        assert!(out.status.success(), "{}", text(&out.stderr));
        camp
    })
}

/// result.json without what depends on the machine's pace and on where and when it ran.
fn metrics(mut r: serde_json::Value) -> serde_json::Value {
    let o = r.as_object_mut().unwrap();
    for k in ["wall_time_s", "particle_steps_per_s", "provenance"] {
        assert!(o.remove(k).is_some(), "result.json has no {k}");
    }
    r
}

/// A 2-member campaign submitted to Slurm runs as one array (job ids `<array>_<task>` in the
/// manifest), the members finish under the scheduler, `ejecta status` shows them done with their
/// jobs COMPLETED, `ejecta collect` writes results.csv, and every member's result.json equals
/// that of the same campaign run by the local executor (timing and provenance aside).
#[test]
fn slurm_sweep_runs_the_members_as_the_local_executor_does() {
    let test = "slurm_sweep_runs_the_members_as_the_local_executor_does";
    if !slurm_available(test) {
        return;
    }
    let t0 = Instant::now();
    let tmp = tempfile::tempdir().unwrap();
    let (suite, beds) = fixture_with(tmp.path(), 0.004, &[9.0, 10.0]);
    let camp = tmp.path().join("slurm");
    let (array, _) = submit(&suite, &camp, &beds, 2, &[]);
    let m = manifest(&camp);
    let members = m["members"].as_array().unwrap();
    assert_eq!(m["executor"], "slurm");
    for (k, x) in members.iter().enumerate() {
        assert_eq!(x["job_id"].as_str(), Some(format!("{array}_{k}").as_str()), "{x}");
        assert_eq!(x["attempts"], 1);
    }
    assert!(
        camp.join("slurm/array.sh").exists()
            && !camp
                .join("slurm")
                .read_dir()
                .unwrap()
                .any(|e| { e.unwrap().file_name().to_string_lossy().starts_with("bed-") }),
        "the cached bed needs no bed job"
    );

    let ids = ["tiny-v1", "tiny-v2"];
    wait_status(
        &camp,
        "both members done, their jobs completed",
        |_| {},
        |rows| ids.iter().all(|id| row(rows, id)["state"] == "done" && row(rows, id)["job_state"] == "COMPLETED"),
    );
    let st = ejecta().arg("status").arg(&camp).output().unwrap();
    let st = text(&st.stdout);
    for (k, id) in ids.iter().enumerate() {
        let line = st.lines().find(|l| l.starts_with(id)).unwrap_or_else(|| panic!("{id}:\n{st}"));
        assert_eq!(line.split_whitespace().nth(1), Some("done"), "{st}");
        assert!(line.ends_with(&format!("{array}_{k} (COMPLETED)")), "{st}");
    }
    collect(&camp);
    let rows = csv_rows(&camp);
    assert_eq!(rows.len(), 3);
    let state = rows[0].iter().position(|h| h == "state").unwrap();
    assert!(rows[1..].iter().all(|r| r[state] == "done"), "{rows:?}");
    let log = std::fs::read_to_string(camp.join(format!("logs/slurm-{array}_0.log"))).unwrap();
    assert!(log.contains("stop reason           max_time"), "the task's output goes to its log: {log}");
    let slurm_wall = t0.elapsed();

    let local = tmp.path().join("local");
    let (out, _) = sweep(&suite, &local, &beds, &["--jobs", "2", "--quiet"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    for id in ids {
        let (s, l) = (result(&camp, id), result(&local, id));
        assert_eq!(s["status"], "ok");
        for k in ["case_hash", "bed_content_hash", "threads"] {
            assert_eq!(s["provenance"][k], l["provenance"][k], "{id}: {k}");
        }
        assert_eq!(metrics(s), metrics(l), "{id}: the Slurm member differs from the local one");
    }
    eprintln!("slurm campaign of 2 members: submitted to collected in {:.1} s", slurm_wall.as_secs_f64());
}

/// Slurm's warning signal (`scancel -s USR1`, as `--signal=USR1@<lead>` sends it to the job steps)
/// stops the running member with a checkpoint (exit 3); the task requeues itself and, started
/// again, resumes; on the resumed segment the signal is sent to the whole job, batch shell included
/// (`scancel --full`, as `--signal=B:USR1` would), and the task requeues again. The member ends as
/// the run never interrupted did (final state and series), its job restarted twice.
#[test]
fn slurm_warning_signal_checkpoints_requeues_and_resumes_bit_identically() {
    let test = "slurm_warning_signal_checkpoints_requeues_and_resumes_bit_identically";
    if !slurm_available(test) {
        return;
    }
    let t0 = Instant::now();
    let straight = reference().join("runs/tiny-v1/native");
    let tmp = tempfile::tempdir().unwrap();
    let (suite, beds) = fixture_with(tmp.path(), LONG, &[9.0]);
    let camp = tmp.path().join("camp");
    let (array, _) = submit(&suite, &camp, &beds, 1, &[]);
    let id = "tiny-v1";
    let job = job_id(&camp, id);
    assert_eq!(job, format!("{array}_0"));
    let run = camp.join("runs").join(id).join("native");
    let mut states: BTreeSet<(String, String)> = BTreeSet::new();
    let mut record = |rows: &[serde_json::Value]| {
        let r = row(rows, id);
        states.insert((r["state"].as_str().unwrap().into(), r["job_state"].as_str().unwrap_or("-").into()));
    };

    for (k, args) in [["-s", "USR1"].as_slice(), ["--full", "-s", "USR1"].as_slice()].into_iter().enumerate() {
        wait_running(&camp, id, k > 0);
        scancel(&[args, &[job.as_str()]].concat());
        let restarts = format!("Restarts={}", k + 1);
        wait_status(&camp, &format!("{id} requeued after signal {}", k + 1), &mut record, |_| {
            scontrol_job(&job).contains(&restarts)
        });
        let r = result(&camp, id);
        assert_eq!(r["status"], "interrupted", "{r}");
        assert_eq!(r["stop_reason"], "interrupted (SIGUSR1)");
        assert!(run.join("checkpoint.bin").exists());
    }
    let rows = wait_status(&camp, &format!("{id} done"), &mut record, |rows| row(rows, id)["state"] == "done");
    assert_eq!(row(&rows, id)["job_id"], job.as_str(), "the same task, requeued");
    assert!(
        states.iter().any(|(s, j)| s == "interrupted" && (j == "PENDING" || j == "REQUEUED")),
        "status shows the member interrupted and its job queued again between the segments: {states:?}"
    );
    assert!(states.contains(&("running".into(), "RUNNING".into())), "{states:?}");
    let log = std::fs::read_to_string(camp.join(format!("logs/slurm-{job}.log"))).unwrap();
    assert_eq!(log.matches("SIGUSR1: stopping after the current step with a checkpoint").count(), 2, "{log}");
    assert_resumed_like(&run, &straight);
    assert!(!run.join("checkpoint.bin").exists(), "the checkpoint is removed at the end");
    eprintln!("slurm warning signal: 2 requeues, submitted to done in {:.1} s", t0.elapsed().as_secs_f64());
}

/// `scancel` of a running member (SIGTERM to its run, which stops with a checkpoint): status
/// shows it interrupted with its job CANCELLED. The next `ejecta sweep` leaves the member whose
/// job is still queued or running alone and submits the cancelled one, which resumes from its
/// checkpoint; both end as the runs never interrupted did.
#[test]
fn slurm_cancelled_member_is_resumed_by_the_next_sweep() {
    let test = "slurm_cancelled_member_is_resumed_by_the_next_sweep";
    if !slurm_available(test) {
        return;
    }
    let t0 = Instant::now();
    let straight = reference();
    let tmp = tempfile::tempdir().unwrap();
    let (suite, beds) = fixture_with(tmp.path(), LONG, &[9.0, 10.0]);
    let camp = tmp.path().join("camp");
    // One task at a time: the second member waits for the first.
    let (array, _) = submit(&suite, &camp, &beds, 2, &["--jobs", "1"]);
    let first = format!("{array}_0");
    wait_running(&camp, "tiny-v1", false);
    scancel(&[first.as_str()]);
    let rows = wait_status(&camp, "tiny-v1 cancelled", |_| {}, |rows| row(rows, "tiny-v1")["job_state"] == "CANCELLED");
    assert_eq!(row(&rows, "tiny-v1")["state"], "interrupted", "{rows:?}\n{}", logs(&camp));
    assert_eq!(result(&camp, "tiny-v1")["stop_reason"], "interrupted (SIGTERM)");
    assert_ne!(row(&rows, "tiny-v2")["state"], "done", "the second member is still to run: {rows:?}");

    let (again, se) = submit(&suite, &camp, &beds, 1, &["--jobs", "1"]);
    assert_ne!(again, array);
    let v2 = row(&status(&camp), "tiny-v2").clone();
    if v2["state"] != "done" {
        assert!(
            se.contains(&format!("tiny-v2: job {array}_1 is still queued or running, not submitted again")),
            "{se}"
        );
    }
    let m = manifest(&camp);
    let v1 = &m["members"][0];
    assert_eq!((v1["job_id"].as_str(), v1["attempts"].as_u64()), (Some(format!("{again}_0").as_str()), Some(2)));
    let array_sh = std::fs::read_to_string(camp.join("slurm/array.sh")).unwrap();
    assert!(array_sh.contains("ids=(\n    tiny-v1\n)"), "{array_sh}");

    wait_status(
        &camp,
        "both members done",
        |_| {},
        |rows| ["tiny-v1", "tiny-v2"].iter().all(|id| row(rows, id)["state"] == "done"),
    );
    assert_resumed_like(&camp.join("runs/tiny-v1/native"), &straight.join("runs/tiny-v1/native"));
    let (s, l) = (result(&camp, "tiny-v2"), result(straight, "tiny-v2"));
    assert_eq!(s["provenance"]["resumed"], false);
    assert_eq!(metrics(s), metrics(l), "tiny-v2 differs from the uninterrupted run");
    eprintln!("slurm cancel and resubmit: submitted to done in {:.1} s", t0.elapsed().as_secs_f64());
}

/// A bed not in the cache is prepared by a bed job that the array waits for (`afterok`). A second
/// sweep while that job is still queued or preparing (the suite gained a member) submits no second
/// preparation of the same bed: the new array waits for the same job. The bed is prepared once and
/// both members finish on it.
#[test]
fn slurm_bed_job_prepares_the_bed_once_for_every_array_that_needs_it() {
    let test = "slurm_bed_job_prepares_the_bed_once_for_every_array_that_needs_it";
    if !slurm_available(test) {
        return;
    }
    let t0 = Instant::now();
    let tmp = tempfile::tempdir().unwrap();
    // The tiny preparation case (every stage in seconds), a few milliseconds of impact.
    let bed_case = std::fs::read_to_string(super::common::root().join("tests/cases/bed-tiny.toml")).unwrap();
    assert!(!bed_case.contains("[run]"), "tests/cases/bed-tiny.toml has a [run] table now; update this test");
    std::fs::write(tmp.path().join("base.toml"), format!("{bed_case}\n[run]\nmax_time = 0.004\n")).unwrap();
    let suite = tmp.path().join("suite.toml");
    std::fs::write(&suite, super::sweep::suite_text(&[9.0])).unwrap();
    let beds = tmp.path().join("beds");
    let camp = tmp.path().join("camp");

    let args = ["--executor", "slurm", "--time", "00:10:00", "--quiet"];
    let (out, _) = sweep(&suite, &camp, &beds, &args);
    let so = text(&out.stdout);
    assert!(out.status.success(), "{so}\n{}", text(&out.stderr));
    let bed_job = manifest(&camp)["beds"][0]["job_id"].as_str().expect("a bed job").to_string();
    assert!(so.contains(&format!("bed job {bed_job} (prepares the bed of tiny-v1)")), "{so}");
    assert!(so.contains("with 1 tasks"), "{so}");

    std::fs::write(&suite, super::sweep::suite_text(&[9.0, 10.0])).unwrap();
    let (out, _) = sweep(&suite, &camp, &beds, &args);
    let (so, se) = (text(&out.stdout), text(&out.stderr));
    assert!(out.status.success(), "{so}\n{se}");
    assert!(!so.contains("bed job"), "no second preparation: {so}");
    assert!(se.contains(&format!("job {bed_job} is still preparing it; the members wait for it")), "{se}");
    assert!(se.contains("tiny-v1: job ") && se.contains("still queued or running, not submitted again"), "{se}");
    let second = job_id(&camp, "tiny-v2");
    let dep = scontrol_job(&second);
    assert!(
        dep.contains(&format!("Dependency=afterok:{bed_job}")) || scontrol_job(&bed_job).contains("JobState=COMPLETED"),
        "the new array waits for the bed job: {dep}"
    );

    wait_status(
        &camp,
        "both members done",
        |_| {},
        |rows| ["tiny-v1", "tiny-v2"].iter().all(|id| row(rows, id)["state"] == "done"),
    );
    let bed_logs: Vec<_> = std::fs::read_dir(camp.join("logs"))
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with("slurm-bed-"))
        .collect();
    assert_eq!(bed_logs.len(), 1, "one preparation");
    let content = result(&camp, "tiny-v1")["provenance"]["bed_content_hash"].clone();
    assert_eq!(result(&camp, "tiny-v2")["provenance"]["bed_content_hash"], content);
    assert!(scontrol_job(&bed_job).contains("JobState=COMPLETED"), "{}", scontrol_job(&bed_job));
    eprintln!("slurm bed job and two arrays: submitted to done in {:.1} s", t0.elapsed().as_secs_f64());
}

/// A task that reaches its time limit: Slurm sends the warning signal `--signal-lead` seconds
/// before the 1-minute limit (up to 30 s later: it checks limits every 30 s), the run stops with a checkpoint, the task requeues itself, and
/// every further segment does the same until the member finishes — as the run never
/// interrupted did (final state and series). About 2 minutes: Slurm's limits are in minutes.
#[test]
fn slurm_task_at_its_time_limit_is_checkpointed_requeued_and_finishes() {
    let test = "slurm_task_at_its_time_limit_is_checkpointed_requeued_and_finishes";
    if !slurm_available(test) {
        return;
    }
    let t0 = Instant::now();
    // Slurm checks time limits every 30 s, so the warning comes 5–35 s into each segment; the run
    // takes longer than that (about a minute of wall time: its minimum time is its maximum, so
    // it runs to the end whatever its stop rule sees), so at least one segment is cut.
    let sim = 1.2;
    let tmp = tempfile::tempdir().unwrap();
    let (_, beds) = fixture_with(tmp.path(), sim, &[9.0]);
    let suite = tmp.path().join("endless.toml");
    let suite_text = format!(
        "version = 1\nname = \"tiny\"\ndescription = \"a run to its maximum time\"\nbase = \"base.toml\"\n\n\
         [[axis]]\nkey = \"run.min_time\"\nvalues = [{sim:?}]\nlabels = [\"endless\"]\n"
    );
    std::fs::write(&suite, &suite_text).unwrap();
    let camp = tmp.path().join("camp");
    let (out, _) =
        sweep(&suite, &camp, &beds, &["--executor", "slurm", "--time", "00:01:00", "--signal-lead", "55", "--quiet"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    // The uninterrupted run, meanwhile, by the local executor.
    let straight_dir = tmp.path().join("straight");
    std::fs::create_dir_all(&straight_dir).unwrap();
    let (_, s_beds) = fixture_with(&straight_dir, sim, &[9.0]);
    std::fs::write(straight_dir.join("endless.toml"), suite_text).unwrap();
    let (out, _) =
        sweep(&straight_dir.join("endless.toml"), &straight_dir.join("camp"), &s_beds, &["--jobs", "1", "--quiet"]);
    assert!(out.status.success(), "{}", text(&out.stderr));

    let id = "tiny-endless";
    let job = job_id(&camp, id);
    let mut states: BTreeSet<String> = BTreeSet::new();
    let rows = wait_status(
        &camp,
        &format!("{id} done after its time-limit requeues"),
        |rows| {
            states.insert(row(rows, id)["job_state"].as_str().unwrap_or("-").to_string());
        },
        |rows| row(rows, id)["state"] == "done",
    );
    assert_eq!(row(&rows, id)["job_id"], job.as_str(), "the same task, requeued");
    assert!(!states.contains("TIMEOUT"), "no segment ran into its limit: {states:?}");
    let log = std::fs::read_to_string(camp.join(format!("logs/slurm-{job}.log"))).unwrap();
    let signals = log.matches("SIGUSR1: stopping after the current step with a checkpoint").count();
    assert!(signals >= 1, "Slurm's warning signal stopped the run: {log}");
    let restarts: u32 = scontrol_job(&job)
        .split_whitespace()
        .find_map(|w| w.strip_prefix("Restarts="))
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no restart count for {job}"));
    assert_eq!(restarts as usize, signals, "each signal requeued the task once: {log}");
    let run = camp.join("runs").join(id).join("native");
    assert_eq!(result(&camp, id)["status"], "ok");
    assert_resumed_like(&run, &straight_dir.join("camp/runs").join(id).join("native"));
    assert!(!run.join("checkpoint.bin").exists(), "the checkpoint is removed at the end");
    eprintln!(
        "slurm time limit: {signals} warning signals and requeues, submitted to done in {:.1} s",
        t0.elapsed().as_secs_f64()
    );
}

/// A LIGGGHTS member submitted with `--threads-per-job 2` is an allocation of two one-CPU tasks,
/// and its run starts the code's two MPI ranks in it as a job step (`run --launcher srun`, under
/// PMIx): LIGGGHTS' log says 2 procs, and the member's result equals that of the same member run
/// by the local executor under `mpirun -np 2` (timing and provenance aside).
#[test]
fn slurm_liggghts_member_runs_its_ranks_as_a_job_step() {
    if !slurm_and_liggghts("slurm_liggghts_member_runs_its_ranks_as_a_job_step") {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (suite, beds) = fixture_with(tmp.path(), 0.004, &[10.0]);
    let run_of = |camp: &Path| camp.join("runs/tiny-v1/liggghts");
    let read = |camp: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(run_of(camp).join("result.json")).unwrap()).unwrap()
    };
    let opts = ["--engine", "liggghts", "--threads-per-job", "2"];
    let camp = tmp.path().join("slurm");
    let (array, _) = submit(&suite, &camp, &beds, 1, &opts);
    let script = std::fs::read_to_string(camp.join("slurm/array.sh")).unwrap();
    assert!(script.contains("#SBATCH --ntasks=2\n") && script.contains("--launcher srun"), "{script}");
    wait_status(&camp, "the LIGGGHTS member done", |_| {}, |rows| row(rows, "tiny-v1")["state"] == "done");
    let log = std::fs::read_to_string(run_of(&camp).join("deck/log.liggghts")).unwrap();
    assert!(log.contains(" on 2 procs for "), "LIGGGHTS ran on 2 ranks: {log}");
    let s = read(&camp);
    assert_eq!(s["status"], "ok", "{s}\n{}", logs(&camp));
    assert!(s["provenance"]["command"].as_str().unwrap().contains("--launcher srun"), "{s}");
    let job = scontrol_job(&format!("{array}_0"));
    assert!(job.is_empty() || job.contains("NumTasks=2"), "the task's allocation has 2 tasks: {job}");

    let local = tmp.path().join("local");
    let (out, _) = sweep(&suite, &local, &beds, &[&opts[..], &["--quiet"]].concat());
    assert!(out.status.success(), "{}", text(&out.stderr));
    let mut l = read(&local);
    assert_eq!(l["provenance"]["threads"], 2);
    // The ranks under srun are not the run's processes: their memory is not measured.
    assert!(s.get("peak_rss_bytes").is_none() && l["peak_rss_bytes"].as_u64().is_some_and(|b| b > 0), "{s}\n{l}");
    l.as_object_mut().unwrap().remove("peak_rss_bytes");
    assert_eq!(metrics(s), metrics(l), "the member under srun differs from the one under mpirun");
}

/// Slurm's warning to a LIGGGHTS member's batch shell (`scancel --batch -s USR1`, as
/// `--signal=B:USR1@<lead>` sends it) reaches its run, which stops the code and keeps its last
/// restart as the checkpoint (exit 3); the task requeues itself, resumes from that restart with
/// its ranks under srun, and ends with the series of the same member run by the local executor,
/// never stopped.
#[test]
fn slurm_warning_to_a_liggghts_member_checkpoints_requeues_and_resumes() {
    warning_to_an_external_member(
        ejecta::case::Engine::Liggghts,
        "slurm_warning_to_a_liggghts_member_checkpoints_requeues_and_resumes",
        0.0,
    );
}

/// The same for a YADE member (its OpenMP threads in the batch step): the warning stops YADE
/// with its last `O.save` restart kept, and the requeued task continues from it to the local
/// executor's series within 1e-9 of each column's largest value (YADE sums a loaded scene's
/// forces in another order: docs/cross-code.md).
#[test]
fn slurm_warning_to_a_yade_member_checkpoints_requeues_and_resumes() {
    warning_to_an_external_member(
        ejecta::case::Engine::Yade,
        "slurm_warning_to_a_yade_member_checkpoints_requeues_and_resumes",
        1e-9,
    );
}

/// The tiny member with `code`, swept locally and under Slurm, warned after a restart in the
/// second half of its steps; the requeued member must end as the local one within `rel`
/// (as `assert_external_resumed_like`).
fn warning_to_an_external_member(code: ejecta::case::Engine, test: &str, rel: f64) {
    if !slurm_and(code, test) {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (suite, beds) = fixture_with(tmp.path(), 0.012, &[11.0]);
    let engine = code.name();
    let opts = ["--engine", engine, "--checkpoint-every", "0"];
    let run_of = |camp: &Path| camp.join("runs/tiny-v1").join(engine);
    let read = |camp: &Path| super::common::result(&run_of(camp));
    let local = tmp.path().join("local");
    let (out, _) = sweep(&suite, &local, &beds, &[&opts[..], &["--quiet"]].concat());
    assert!(out.status.success(), "{}", text(&out.stderr));
    let total = read(&local)["steps"].as_u64().unwrap();

    let camp = tmp.path().join("slurm");
    submit(&suite, &camp, &beds, 1, &opts);
    let job = job_id(&camp, "tiny-v1");
    // Signalled after the projectile's strike: a restart written while it still strikes the bed
    // does not continue bit for bit (docs/cross-code.md).
    let t0 = Instant::now();
    while last_external_restart(&run_of(&camp)).is_none_or(|s| s < total / 2) {
        assert!(!run_of(&camp).join("result.json").exists(), "the member ended before it was signalled");
        assert!(t0.elapsed() < PATIENCE, "no restart in the second half:\n{}", logs(&camp));
        std::thread::sleep(Duration::from_millis(5));
    }
    scancel(&["--batch", "-s", "USR1", &job]);
    wait_status(&camp, "tiny-v1 requeued after the warning", |_| {}, |_| scontrol_job(&job).contains("Restarts=1"));
    let interim = read(&camp);
    assert_eq!(interim["status"], "interrupted", "{interim}\n{}", logs(&camp));
    assert_eq!(interim["stop_reason"], "interrupted (SIGUSR1)");
    wait_status(&camp, "tiny-v1 done", |_| {}, |rows| row(rows, "tiny-v1")["state"] == "done");
    assert_external_resumed_like(&run_of(&camp), &run_of(&local), rel);
}
