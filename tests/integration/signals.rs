//! Interrupt-safe runs and checkpoint integrity: `ejecta run` and `ejecta bed` stopped by SIGINT,
//! SIGTERM or the `--checkpoint-signal` warning signal finish the step, write a checkpoint (and an
//! interim result.json with status `interrupted`) and exit 3; `run --resume` then ends in the
//! same final state as the uninterrupted run. A second signal exits at once. A checkpoint with
//! flipped bits or cut short is refused with exit 2 and a message naming the file.

use super::common::{assert_resumed_like, ci_bed, ejecta, result, root, short_case};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// Exit code of an interrupted run or preparation (`ejecta --help`).
const INTERRUPTED: i32 = 3;

/// Simulated time of the signal tests' case (s): about 7000 steps, several seconds of wall time.
const SIGNAL_CASE_TIME: f64 = 0.004;

/// The signal tests' case, run once without interruption (in the target's scratch directory, as
/// the test binary's tests share it): its run directory.
fn reference() -> &'static Path {
    static REF: OnceLock<PathBuf> = OnceLock::new();
    REF.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("signals-reference");
        let _ = std::fs::remove_dir_all(&dir);
        let case = short_case(&dir, SIGNAL_CASE_TIME);
        let out = dir.join("straight");
        ejecta()
            .arg("run")
            .arg(&case)
            .arg("--quiet")
            .arg("--bed")
            .arg(ci_bed())
            .arg("--out")
            .arg(&out)
            .assert()
            .success();
        out
    })
}

fn ejecta_process(args: &[&std::ffi::OsStr], envs: &[(&str, &str)]) -> Child {
    let mut c = Command::new(assert_cmd::cargo::cargo_bin("ejecta"));
    c.current_dir(root()).args(args).stdout(Stdio::null()).stderr(Stdio::piped());
    for (k, v) in envs {
        c.env(k, v);
    }
    c.spawn().unwrap()
}

fn signal(child: &Child, sig: libc::c_int) {
    // SAFETY: kill(2) on our own child's pid has no memory effects.
    let rc = unsafe { libc::kill(child.id() as libc::pid_t, sig) };
    assert_eq!(rc, 0, "kill({}, {sig})", child.id());
}

/// Waits at most `limit` for `child` to exit; its status, stderr and the time it took.
fn wait_for(mut child: Child, limit: Duration) -> (ExitStatus, String, Duration) {
    let t0 = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            return (status, err, t0.elapsed());
        }
        if t0.elapsed() > limit {
            child.kill().unwrap();
            panic!("ejecta did not exit within {limit:?} of the signal");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Waits until `path` exists (at most a minute), then `extra` more.
fn wait_until_exists(path: &Path, extra: Duration) {
    let t0 = Instant::now();
    while !path.exists() {
        assert!(t0.elapsed() < Duration::from_secs(60), "{} did not appear", path.display());
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(extra);
}

/// Sends `sig` to the run (a fresh one from `args`, or a resume) once it is stepping, and checks
/// the interruption: exit 3 within a few seconds, a checkpoint, an interim result.json with status
/// `interrupted` naming the signal, before the end of the case. Returns the time to exit.
fn interrupt(args: &[&std::ffi::OsStr], envs: &[(&str, &str)], dir: &Path, sig: libc::c_int, name: &str) -> Duration {
    let child = ejecta_process(args, envs);
    // The initial snapshot is written just before the first step.
    wait_until_exists(&dir.join("snapshots/initial.vtk"), Duration::from_millis(1500));
    signal(&child, sig);
    let (status, err, took) = wait_for(child, Duration::from_secs(20));
    assert_eq!(status.code(), Some(INTERRUPTED), "{name}: {status:?}, stderr {err}");
    assert!(took < Duration::from_secs(5), "{name}: {took:?} from the signal to the exit");
    assert!(dir.join("checkpoint.bin").exists(), "{name}: no checkpoint; stderr {err}");
    let r = result(dir);
    assert_eq!(r["status"], "interrupted", "{name}");
    assert_eq!(r["stop_reason"], format!("interrupted ({name})"));
    let t = r["sim_time_s"].as_f64().unwrap();
    assert!(t > 0.0 && t < SIGNAL_CASE_TIME, "{name}: interrupted at t = {t} s; make the case longer");
    assert!(err.contains(&format!("continue with `ejecta run --resume {}`", dir.display())), "{err}");
    took
}

/// Resumes the run in `dir` to its end and checks it ends as the uninterrupted run did.
fn resume_to_the_end(dir: &Path) {
    ejecta().args(["run", "--quiet", "--resume"]).arg(dir).assert().success();
    let straight = reference();
    assert_eq!(result(dir)["status"], "ok");
    assert_resumed_like(dir, straight);
    assert!(!dir.join("checkpoint.bin").exists(), "the checkpoint is removed at the end");
}

fn fresh_run_args(case: &Path, out: &Path) -> Vec<std::ffi::OsString> {
    let mut v: Vec<std::ffi::OsString> = ["run"].iter().map(Into::into).collect();
    v.push(case.into());
    v.extend(["--quiet", "--bed"].iter().map(Into::into));
    v.push(ci_bed().into());
    v.push("--out".into());
    v.push(out.into());
    v
}

fn os(v: &[std::ffi::OsString]) -> Vec<&std::ffi::OsStr> {
    v.iter().map(|s| s.as_os_str()).collect()
}

#[test]
fn sigint_mid_run_leaves_a_checkpoint_and_the_resumed_run_ends_bit_identically() {
    let _ = reference();
    let tmp = tempfile::tempdir().unwrap();
    let case = short_case(tmp.path(), SIGNAL_CASE_TIME);
    let out = tmp.path().join("run");
    let took = interrupt(&os(&fresh_run_args(&case, &out)), &[], &out, libc::SIGINT, "SIGINT");
    eprintln!("SIGINT: exited {took:?} after the signal");
    resume_to_the_end(&out);
}

/// SIGTERM (Slurm at the time limit) on a fresh run, then the warning signal set through
/// `EJECTA_CHECKPOINT_SIGNAL` on its resumed segment: each stops with a checkpoint, and the run
/// resumed twice ends bit-identically.
#[test]
fn sigterm_mid_run_and_the_warning_signal_mid_resume_both_resume_bit_identically() {
    let _ = reference();
    let tmp = tempfile::tempdir().unwrap();
    let case = short_case(tmp.path(), SIGNAL_CASE_TIME);
    let out = tmp.path().join("run");
    let took = interrupt(&os(&fresh_run_args(&case, &out)), &[], &out, libc::SIGTERM, "SIGTERM");
    eprintln!("SIGTERM: exited {took:?} after the signal");
    let t_first = result(&out)["sim_time_s"].as_f64().unwrap();
    // The resumed segment: its initial snapshot exists already, so `interrupt` waits its 1.5 s.
    let resume: Vec<std::ffi::OsString> = vec!["run".into(), "--quiet".into(), "--resume".into(), out.clone().into()];
    let took = interrupt(&os(&resume), &[("EJECTA_CHECKPOINT_SIGNAL", "USR1")], &out, libc::SIGUSR1, "SIGUSR1");
    eprintln!("SIGUSR1: exited {took:?} after the signal");
    let r = result(&out);
    assert!(r["sim_time_s"].as_f64().unwrap() > t_first, "the resumed segment advanced");
    assert_eq!(r["provenance"]["resumed"], true);
    resume_to_the_end(&out);
}

/// A signal while the first one is being handled exits at once: the process is stopped while
/// SIGINT and SIGTERM are sent, so both are pending when it continues.
#[test]
fn a_second_signal_exits_at_once() {
    let tmp = tempfile::tempdir().unwrap();
    let case = short_case(tmp.path(), SIGNAL_CASE_TIME);
    let out = tmp.path().join("run");
    let child = ejecta_process(&os(&fresh_run_args(&case, &out)), &[]);
    wait_until_exists(&out.join("snapshots/initial.vtk"), Duration::from_millis(200));
    signal(&child, libc::SIGSTOP);
    signal(&child, libc::SIGINT);
    signal(&child, libc::SIGTERM);
    signal(&child, libc::SIGCONT);
    let (status, err, took) = wait_for(child, Duration::from_secs(20));
    assert!(matches!(status.code(), Some(130) | Some(143)), "{status:?}, stderr {err}");
    assert!(err.contains("again: exiting at once"), "{err}");
    assert!(took < Duration::from_secs(2), "{took:?}");
    assert!(!out.join("result.json").exists());
}

/// A run of the CI cone stopped after its first series sample (`--wall-limit 0`) with a
/// checkpoint and an interim result (exit 3): its directory and the checkpoint's bytes.
fn checkpointed_run(tmp: &Path) -> (PathBuf, Vec<u8>) {
    let case = short_case(tmp, 0.0005);
    let out = tmp.join("run");
    ejecta()
        .arg("run")
        .arg(&case)
        .args(["--quiet", "--wall-limit", "0", "--bed"])
        .arg(ci_bed())
        .arg("--out")
        .arg(&out)
        .assert()
        .code(3);
    let interim = result(&out);
    assert_eq!(interim["status"], "interrupted");
    assert_eq!(interim["stop_reason"], "interrupted (the wall-time limit)");
    let bytes = std::fs::read(out.join("checkpoint.bin")).expect("a checkpoint");
    (out, bytes)
}

/// Resumes `dir` with `checkpoint.bin` replaced by `bytes`: refused with exit 2 and `why`,
/// naming the file, and nothing is written (the interim result.json stays as it was).
fn refused(dir: &Path, bytes: &[u8], why: &str) {
    let cp = dir.join("checkpoint.bin");
    std::fs::write(&cp, bytes).unwrap();
    let interim = std::fs::read(dir.join("result.json")).unwrap();
    let o = ejecta().args(["run", "--quiet", "--resume"]).arg(dir).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let head = format!("error: {}: cannot resume this run: {why}", cp.display());
    assert!(err.starts_with(&head), "{head:?} not at the start of {err}");
    assert_eq!(
        std::fs::read(dir.join("result.json")).unwrap(),
        interim,
        "a refused checkpoint must not write a result"
    );
    assert_eq!(std::fs::read(&cp).unwrap(), bytes, "the refused checkpoint is left as it was");
}

/// Eight flipped bits in checkpoint.bin of a CI-cone run used to resume silently to another
/// result; now they, and a truncated checkpoint, are refused; the intact one still resumes.
#[test]
fn a_run_checkpoint_with_flipped_bits_or_truncated_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let (dir, good) = checkpointed_run(tmp.path());
    let header = ejecta::checkpoint::HEADER_LEN;
    let mut flipped = good.clone();
    for k in 0..8 {
        let i = header + (k * 104_729 + 7) % (good.len() - header);
        flipped[i] ^= 1 << k;
    }
    refused(&dir, &flipped, "damaged EJ-RUN checkpoint: the SHA-256");
    refused(&dir, &good[..good.len() - 1000], "truncated EJ-RUN checkpoint");
    refused(&dir, &good[..30], "truncated EJ-RUN checkpoint");
    refused(&dir, &[], "truncated EJ-RUN checkpoint");
    std::fs::write(dir.join("checkpoint.bin"), &good).unwrap();
    ejecta().args(["run", "--quiet", "--resume"]).arg(&dir).assert().success();
    assert_eq!(result(&dir)["status"], "ok");
}

const TINY_BED: &str = "tests/cases/bed-tiny.toml";

/// `ejecta bed` refuses a damaged or truncated preparation checkpoint with exit 2, naming it.
#[test]
fn a_bed_preparation_checkpoint_with_flipped_bits_or_truncated_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let beds = tmp.path().to_str().unwrap();
    let o = ejecta().args(["bed", TINY_BED, "--beds", beds, "--threads", "1", "--wall-limit", "0"]).output().unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", String::from_utf8_lossy(&o.stderr));
    let recipe = ejecta::case::Case::from_file(&root().join(TINY_BED)).unwrap().bed;
    let ckpt = ejecta::bed::prepare::checkpoint_path(tmp.path(), &recipe);
    let good = std::fs::read(&ckpt).unwrap();
    let mut flipped = good.clone();
    let n = good.len() - ejecta::checkpoint::HEADER_LEN;
    for k in 0..8 {
        flipped[ejecta::checkpoint::HEADER_LEN + (k * 7919) % n] ^= 1 << k;
    }
    for (bytes, why) in [(flipped, "damaged EJ-BED checkpoint"), (good[..good.len() / 3].to_vec(), "truncated EJ-BED")]
    {
        std::fs::write(&ckpt, &bytes).unwrap();
        let o = ejecta().args(["bed", TINY_BED, "--beds", beds, "--threads", "1"]).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(&format!("{}: cannot continue this bed preparation: {why}", ckpt.display())), "{err}");
        assert!(!ejecta::bed::cache_paths(tmp.path(), &recipe).0.exists(), "no bed was written");
    }
}

/// SIGINT stops `ejecta bed` mid-stage with its checkpoint (exit 3); the same command continues
/// it to the bed an uninterrupted preparation gives, bit for bit.
#[test]
fn sigint_mid_preparation_checkpoints_and_the_bed_continues_bit_identically() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("straight"), tmp.path().join("interrupted"));
    let bed_args = |dir: &Path| -> Vec<std::ffi::OsString> {
        ["bed", TINY_BED, "--threads", "1", "--json", "--beds"].iter().map(Into::into).chain([dir.into()]).collect()
    };
    // The uninterrupted preparation runs alongside (one thread each).
    let mut straight = Command::new(assert_cmd::cargo::cargo_bin("ejecta"));
    let straight = straight
        .current_dir(root())
        .args(bed_args(&a))
        .arg("--no-checkpoint")
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let child = ejecta_process(&os(&bed_args(&b)), &[]);
    std::thread::sleep(Duration::from_millis(1500));
    signal(&child, libc::SIGINT);
    let (status, err, took) = wait_for(child, Duration::from_secs(20));
    assert_eq!(status.code(), Some(INTERRUPTED), "{err}");
    assert!(took < Duration::from_secs(5), "{took:?}");
    eprintln!("bed SIGINT: exited {took:?} after the signal");
    assert!(err.contains("stopped by SIGINT in stage ") && err.contains("run the same command again"), "{err}");
    let recipe = ejecta::case::Case::from_file(&root().join(TINY_BED)).unwrap().bed;
    assert!(ejecta::bed::prepare::checkpoint_path(&b, &recipe).exists(), "{err}");

    let cont = ejecta().args(bed_args(&b)).output().unwrap();
    assert!(cont.status.success(), "{}", String::from_utf8_lossy(&cont.stderr));
    let straight = straight.wait_with_output().unwrap();
    assert!(straight.status.success());
    let meta = |out: &[u8]| serde_json::from_slice::<ejecta::bed::BedMeta>(out).unwrap();
    let (x, y) = (meta(&straight.stdout), meta(&cont.stdout));
    assert_eq!(x.content_hash, y.content_hash, "the continued preparation differs from the uninterrupted one");
    assert!(y.notes.iter().any(|n| n.contains("prepared in 2 invocations")), "{:?}", y.notes);
}

/// Processes whose working directory is `dir` (an external code runs in its deck directory).
fn processes_in(dir: &Path) -> Vec<u32> {
    let dir = dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf());
    std::fs::read_dir("/proc")
        .unwrap()
        .flatten()
        .filter_map(|e| e.file_name().to_str().and_then(|s| s.parse::<u32>().ok()))
        .filter(|pid| std::fs::read_link(format!("/proc/{pid}/cwd")).is_ok_and(|c| c == dir))
        .collect()
}

/// The tiny cross-code cup run to `max_time` (s) on a lattice bed, written into `dir`: the case
/// file and the bed file.
fn tiny_external_case(dir: &Path, max_time: f64) -> (PathBuf, PathBuf) {
    let text = std::fs::read_to_string(root().join("tests/cases/cross-tiny.toml"))
        .unwrap()
        .replace("max_time = 0.004", &format!("max_time = {max_time}"));
    let case_file = dir.join("tiny.toml");
    std::fs::write(&case_file, &text).unwrap();
    let case = ejecta::case::Case::from_file(&case_file).unwrap();
    let mut bed = super::common::lattice_bed(&case, 4);
    let (bed_csv, bed_json) = (dir.join("bed.csv"), dir.join("bed.json"));
    bed.write(&bed_csv, &bed_json).unwrap();
    (case_file, bed_csv)
}

/// SIGINT to `ejecta run --engine liggghts` stops the code (its whole process group, which a
/// terminal's Ctrl-C does not reach) within seconds; the run, given no `--checkpoint-every`, exits
/// 130 and leaves no result.json.
#[test]
fn sigint_stops_an_external_code_and_its_run_leaves_no_result() {
    let test = "sigint_stops_an_external_code_and_its_run_leaves_no_result";
    if let Err(e) = ejecta::external::locate(ejecta::case::Engine::Liggghts) {
        super::common::skip(test, &e.to_string());
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (case_file, bed_csv) = tiny_external_case(tmp.path(), 0.5);
    let out = tmp.path().join("run");
    let child = ejecta_process(
        &[
            "run".as_ref(),
            case_file.as_os_str(),
            "--engine".as_ref(),
            "liggghts".as_ref(),
            "--threads".as_ref(),
            "1".as_ref(),
            "--quiet".as_ref(),
            "--bed".as_ref(),
            bed_csv.as_os_str(),
            "--out".as_ref(),
            out.as_os_str(),
        ],
        &[],
    );
    let deck = out.join("deck");
    let t0 = Instant::now();
    while processes_in(&deck).is_empty() {
        assert!(t0.elapsed() < Duration::from_secs(60), "LIGGGHTS did not start in {}", deck.display());
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(500));
    signal(&child, libc::SIGINT);
    let (status, err, took) = wait_for(child, Duration::from_secs(20));
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("liggghts stopped by SIGINT"), "{err}");
    assert!(took < Duration::from_secs(8), "stopped in {took:?}");
    assert!(processes_in(&deck).is_empty(), "LIGGGHTS outlived its run: {:?}", processes_in(&deck));
    assert!(!out.join("result.json").exists(), "a stopped external run has no result");
}

/// SIGINT to `ejecta validate` stops the native run in progress with its checkpoint (status
/// interrupted) and the validation without a report, exit 130.
#[test]
fn sigint_stops_a_validation_without_a_report() {
    let tmp = tempfile::tempdir().unwrap();
    let case = short_case(tmp.path(), 0.02);
    let (runs, report) = (tmp.path().join("runs"), tmp.path().join("report"));
    let beds = ci_bed().parent().unwrap().to_path_buf();
    let child = ejecta_process(
        &[
            "validate".as_ref(),
            case.as_os_str(),
            "--threads".as_ref(),
            "1".as_ref(),
            "--quiet".as_ref(),
            "--runs".as_ref(),
            runs.as_os_str(),
            "--report".as_ref(),
            report.as_os_str(),
            "--beds".as_ref(),
            beds.as_os_str(),
        ],
        &[],
    );
    let run = runs.join("ci-cone90-ps2").join("native");
    wait_until_exists(&run.join("snapshots/initial.vtk"), Duration::from_millis(500));
    signal(&child, libc::SIGINT);
    let (status, err, _) = wait_for(child, Duration::from_secs(30));
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("validate stopped by SIGINT: no report written"), "{err}");
    assert!(!report.join("index.html").exists());
    assert_eq!(result(&run)["status"], "interrupted");
}

/// A LIGGGHTS run with `--checkpoint-every` stopped by SIGTERM keeps its last complete restart
/// as a checkpoint (exit 3, status interrupted); a damaged restart file is refused (exit 2); the
/// resumed run ends with the uninterrupted run's series and result, and leaves no checkpoint or
/// restart file behind.
#[test]
fn a_killed_liggghts_run_resumes_to_the_uninterrupted_result() {
    // Stopped in the second half, after the projectile's strike: a restart written while it
    // still strikes the bed does not continue bit for bit (docs/cross-code.md).
    killed_external_run_resumes("a_killed_liggghts_run_resumes_to_the_uninterrupted_result", "liggghts", 0.012, 0.0);
}

/// The same for YADE (`O.save`/`O.load`). Its continuation is not bit for bit: YADE sums a
/// loaded scene's contact forces in another order (docs/cross-code.md), so the series is
/// compared to 1e-9 of each column's largest value.
#[test]
fn a_killed_yade_run_resumes_to_the_uninterrupted_result() {
    killed_external_run_resumes("a_killed_yade_run_resumes_to_the_uninterrupted_result", "yade", 0.006, 1e-9);
}

/// Runs the tiny cup to `max_time` (s) with `engine` and `--checkpoint-every 0` straight, and
/// again stopped by SIGTERM after a restart in the second half, checks the interim result and
/// that a damaged restart is refused, resumes it and compares it with the straight run (`rel`,
/// as [`super::common::assert_external_resumed_like`]).
fn killed_external_run_resumes(test: &str, engine: &str, max_time: f64, rel: f64) {
    let code = ejecta::case::Engine::from_name(engine).expect("an engine");
    if let Err(e) = ejecta::external::locate(code) {
        super::common::skip(test, &e.to_string());
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (case_file, bed_csv) = tiny_external_case(tmp.path(), max_time);
    let args = |out: &Path| -> Vec<std::ffi::OsString> {
        let mut v: Vec<std::ffi::OsString> =
            ["run", "--engine", engine, "--threads", "1", "--quiet"].iter().map(Into::into).collect();
        v.extend([case_file.as_os_str().into(), "--bed".into(), bed_csv.as_os_str().into()]);
        v.extend(["--checkpoint-every".into(), "0".into(), "--out".into(), out.as_os_str().into()]);
        v
    };
    let straight = tmp.path().join("straight");
    ejecta().args(args(&straight)).assert().success();

    let out = tmp.path().join("stopped");
    let a = args(&out);
    let child = ejecta_process(&a.iter().map(|s| s.as_os_str()).collect::<Vec<_>>(), &[]);
    let total = result(&straight)["steps"].as_u64().unwrap();
    let t0 = Instant::now();
    while super::common::last_external_restart(&out).is_none_or(|s| s < total / 2) {
        assert!(t0.elapsed() < Duration::from_secs(120), "{engine} wrote no restarts in {}", out.display());
        std::thread::sleep(Duration::from_millis(5));
    }
    signal(&child, libc::SIGTERM);
    let (status, err, _) = wait_for(child, Duration::from_secs(20));
    assert_eq!(status.code(), Some(INTERRUPTED), "{err}");
    let interim = result(&out);
    assert_eq!(interim["status"], "interrupted");
    let steps = interim["steps"].as_u64().unwrap();
    assert!(steps >= total / 2 && steps < total, "stopped at step {steps} of {total}");
    assert!(out.join("checkpoint.bin").exists());

    // The restart the checkpoint names is checked before the code reads it.
    let restart = ejecta::external::restart_files(code)
        .iter()
        .map(|f| out.join("deck").join(f))
        .find(|p| {
            let log = std::fs::read_to_string(out.join("log")).unwrap();
            let name = p.strip_prefix(out.join("deck")).unwrap().to_str().unwrap().to_string();
            log.lines().rev().find(|l| l.starts_with("EJECTA_RESTART ")).is_some_and(|l| l.ends_with(&name))
        })
        .expect("the last restart is on disk");
    let good = std::fs::read(&restart).unwrap();
    let mut bad = good.clone();
    let k = bad.len() / 2;
    bad[k] ^= 0x10;
    std::fs::write(&restart, &bad).unwrap();
    let resume =
        |o: &Path| ejecta().args(["run", "--quiet", "--bed"]).arg(&bed_csv).arg("--resume").arg(o).output().unwrap();
    let o = resume(&out);
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("damaged restart file"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::write(&restart, &good).unwrap();

    let o = resume(&out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    super::common::assert_external_resumed_like(&out, &straight, rel);
    assert!(!restart.exists(), "a finished run keeps no restart files");
}
