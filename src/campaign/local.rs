//! The local executor: runs up to `jobs` members at once as child processes of the `ejecta`
//! binary (`ejecta run CASE --out DIR`, or `ejecta run --resume DIR` for a member stopped with a
//! checkpoint), each with `threads_per_job` threads, and records each member's state in the
//! manifest as it starts and ends. Children run in process groups of their own, so a Ctrl-C at
//! the terminal reaches only the sweep; on a stop request the sweep forwards the signal to every
//! child once (each finishes its step, writes a checkpoint and exits 3; a LIGGGHTS run stops the
//! code and keeps its last restart as the checkpoint) and waits for them.

use super::{Action, Campaign, CampaignError, State, observe};
use crate::case::Engine;
use crate::stop::StopRequest;
use std::io::{Read, Seek, SeekFrom, Write};
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// How the local executor runs members.
#[derive(Clone, Debug)]
pub struct LocalOptions {
    /// The `ejecta` binary (normally `std::env::current_exe()`).
    pub exe: PathBuf,
    /// Members run at once (at least 1).
    pub jobs: usize,
    /// Threads of each member's run (`ejecta run --threads`, at least 1).
    pub threads_per_job: usize,
    /// Wall-clock seconds between a native run's checkpoints (`ejecta run --checkpoint-every`); a
    /// LIGGGHTS run writes a restart per hundredth of its steps instead (per series sample with 0).
    pub checkpoint_every_s: f64,
    /// Bed cache directory passed to the runs (`--beds`); `None`: their default.
    pub beds: Option<PathBuf>,
    /// Made by the caller's signal handlers: forwarded to the children, no new member starts.
    pub stop: StopRequest,
    /// How often children are polled.
    pub poll: Duration,
}

impl Default for LocalOptions {
    fn default() -> Self {
        Self {
            exe: PathBuf::from("ejecta"),
            jobs: 1,
            threads_per_job: 1,
            checkpoint_every_s: 60.0,
            beds: None,
            stop: StopRequest::new(),
            poll: Duration::from_millis(50),
        }
    }
}

/// Something the executor did, for the caller's progress output.
#[derive(Clone, Debug, PartialEq)]
pub enum Event {
    /// A member was left as it is.
    Skipped {
        /// Member id.
        id: String,
        /// Its state.
        state: State,
    },
    /// A member's process started.
    Started {
        /// Member id.
        id: String,
        /// True if it resumes from a checkpoint.
        resume: bool,
        /// Process id.
        pid: u32,
    },
    /// A member's process ended.
    Ended {
        /// Member id.
        id: String,
        /// Its state now.
        state: State,
        /// One line: the result's summary or why it failed.
        summary: String,
    },
    /// The stop request was forwarded to the running children.
    Forwarded {
        /// Signal number sent.
        signal: i32,
        /// Children it was sent to.
        children: usize,
    },
}

/// What a sweep left.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    /// Members whose process was started.
    pub started: usize,
    /// Members by state at the end, in [`State::ALL`] order, with counts.
    pub states: Vec<(State, usize)>,
    /// The stop request's cause if one was made (a signal number).
    pub stopped_by: Option<usize>,
}

impl Summary {
    /// Members in `state` at the end.
    pub fn count(&self, state: State) -> usize {
        self.states.iter().find(|(s, _)| *s == state).map_or(0, |(_, n)| *n)
    }
}

/// The command line of a member's run.
pub fn command_args(c: &Campaign, i: usize, action: Action, opts: &LocalOptions) -> Vec<std::ffi::OsString> {
    let m = &c.manifest.members[i];
    let run = c.run_dir(m);
    let mut a: Vec<std::ffi::OsString> = vec!["run".into()];
    let native = m.engine == Engine::Native.name();
    if action == Action::Resume {
        a.push("--resume".into());
        a.push(run.into_os_string());
    } else {
        a.push(c.dir.join(&m.case_file).into_os_string());
        a.extend(["--engine".into(), m.engine.clone().into(), "--out".into(), run.into_os_string()]);
    }
    // A native checkpoint holds its bed; an external code's resume reads it from the cache again.
    if let Some(b) = opts.beds.as_ref().filter(|_| action != Action::Resume || !native) {
        a.push("--beds".into());
        a.push(b.clone().into_os_string());
    }
    a.extend(["--threads".into(), opts.threads_per_job.max(1).to_string().into(), "--quiet".into()]);
    a.extend(["--checkpoint-every".into(), opts.checkpoint_every_s.to_string().into()]);
    a
}

fn unix_now() -> f64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs_f64()).unwrap_or(0.0)
}

/// The last line of a log that says `error:`, or its last non-empty line.
fn log_tail(path: &Path, from: u64) -> Option<String> {
    let mut f = std::fs::File::open(path).ok()?;
    f.seek(SeekFrom::Start(from)).ok()?;
    let mut text = String::new();
    f.read_to_string(&mut text).ok()?;
    let lines: Vec<&str> = text.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    lines.iter().rev().find(|l| l.starts_with("error:")).or(lines.last()).map(|l| l.to_string())
}

fn exit_words(s: ExitStatus) -> String {
    match (s.code(), s.signal()) {
        (Some(c), _) => format!("exit code {c}"),
        (None, Some(sig)) => format!("killed by {}", crate::stop::describe_cause(sig as usize)),
        _ => "ended".into(),
    }
}

struct Running {
    index: usize,
    child: Child,
    log: PathBuf,
    log_start: u64,
}

/// Runs the members of `todo` (by index into the manifest) that are not [`Action::Skip`], `jobs`
/// at a time, in order; the manifest is written as each one starts and ends. Returns when every
/// member ended, or, after a stop request, when every running child ended (members not started
/// stay pending).
pub fn run(
    c: &mut Campaign,
    todo: &[(usize, Action)],
    opts: &LocalOptions,
    on_event: &mut dyn FnMut(&Event),
) -> Result<Summary, CampaignError> {
    let mut queue: std::collections::VecDeque<(usize, Action)> = todo.iter().copied().collect();
    let mut running: Vec<Running> = Vec::new();
    let mut summary = Summary::default();
    let mut forwarded = false;
    let logs = c.dir.join("logs");
    std::fs::create_dir_all(&logs).map_err(|e| CampaignError::Io { path: logs.clone(), source: e })?;
    let mut last_save = Instant::now();
    loop {
        let stop = opts.stop.requested();
        if let Some(cause) = stop
            && !forwarded
        {
            forwarded = true;
            // The children handle SIGINT and SIGTERM; another cause is sent as SIGTERM.
            let sig = i32::try_from(cause)
                .ok()
                .filter(|s| [rustix::process::Signal::INT.as_raw(), rustix::process::Signal::TERM.as_raw()].contains(s))
                .unwrap_or(rustix::process::Signal::TERM.as_raw());
            let signal = rustix::process::Signal::from_named_raw(sig).unwrap_or(rustix::process::Signal::TERM);
            for r in &running {
                if let Some(pid) = rustix::process::Pid::from_raw(r.child.id() as i32) {
                    let _ = rustix::process::kill_process(pid, signal);
                }
            }
            on_event(&Event::Forwarded { signal: sig, children: running.len() });
        }
        while stop.is_none() && running.len() < opts.jobs.max(1) {
            let Some((i, action)) = queue.pop_front() else { break };
            if action == Action::Skip {
                let m = &c.manifest.members[i];
                on_event(&Event::Skipped { id: m.id.clone(), state: m.state });
                continue;
            }
            let args = command_args(c, i, action, opts);
            let id = c.manifest.members[i].id.clone();
            let log = logs.join(format!("{id}.log"));
            let mut f = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(&log)
                .map_err(|e| CampaignError::Io { path: log.clone(), source: e })?;
            let log_start = f.metadata().map(|m| m.len()).unwrap_or(0);
            let line = format!(
                "== {} {} {}\n",
                crate::provenance::utc_now(),
                opts.exe.display(),
                args.iter().map(|a| a.to_string_lossy()).collect::<Vec<_>>().join(" ")
            );
            f.write_all(line.as_bytes()).map_err(|e| CampaignError::Io { path: log.clone(), source: e })?;
            let err = f.try_clone().map_err(|e| CampaignError::Io { path: log.clone(), source: e })?;
            let child = Command::new(&opts.exe)
                .args(&args)
                .stdin(Stdio::null())
                .stdout(f)
                .stderr(err)
                // Own process group: a terminal's Ctrl-C reaches the sweep only, which forwards
                // it once (a second signal would make the child exit without its checkpoint).
                .process_group(0)
                .spawn()
                .map_err(|e| CampaignError::Spawn { program: opts.exe.clone(), source: e })?;
            let pid = child.id();
            let m = &mut c.manifest.members[i];
            m.state = State::Running;
            m.job_id = Some(format!("local:{pid}"));
            m.attempts += 1;
            m.started_utc = Some(crate::provenance::utc_now());
            m.started_unix_s = Some(unix_now());
            m.ended_utc = None;
            m.message = None;
            c.save()?;
            summary.started += 1;
            on_event(&Event::Started { id, resume: action == Action::Resume, pid });
            running.push(Running { index: i, child, log, log_start });
        }
        let mut k = 0;
        let mut changed = false;
        while k < running.len() {
            let status = running[k]
                .child
                .try_wait()
                .map_err(|e| CampaignError::Io { path: running[k].log.clone(), source: e })?;
            let Some(status) = status else {
                k += 1;
                continue;
            };
            let r = running.swap_remove(k);
            let m = &mut c.manifest.members[r.index];
            // What the run directory says decides; the exit status explains a missing result.
            m.state = State::Pending;
            let obs = observe(&c.dir, m);
            let (state, summary_line) = match (&obs.result, obs.state) {
                (Some(res), State::Done) => (
                    State::Done,
                    format!(
                        "{}: ejected {:.3} g, final depth {:.2} mm, t = {:.4} s, {:.1} s wall",
                        res.stop_reason,
                        res.ejected_mass_g,
                        res.penetration_depth_mm_final,
                        res.sim_time_s,
                        res.wall_time_s
                    ),
                ),
                (Some(res), State::Failed) => (
                    State::Failed,
                    format!("{:?}: {}", res.status, res.failure.clone().unwrap_or_else(|| res.stop_reason.clone()))
                        .to_lowercase(),
                ),
                (_, State::Interrupted) => (
                    State::Interrupted,
                    format!(
                        "interrupted ({}) at t = {:.4} s; the next sweep resumes it",
                        exit_words(status),
                        obs.t_s.unwrap_or(0.0)
                    ),
                ),
                _ if obs.checkpoint => (State::Interrupted, format!("{} with a checkpoint", exit_words(status))),
                // A run stopped by SIGINT or SIGTERM without a checkpoint (an external code run
                // without restarts): it starts again on the next sweep.
                _ if matches!(status.code(), Some(130 | 143)) => (
                    State::Pending,
                    format!("{} without a result: stopped; the next sweep runs it again", exit_words(status)),
                ),
                _ => (
                    State::Failed,
                    format!(
                        "{} without a result{}",
                        exit_words(status),
                        log_tail(&r.log, r.log_start).map(|l| format!(": {l}")).unwrap_or_default()
                    ),
                ),
            };
            m.state = state;
            m.ended_utc = Some(crate::provenance::utc_now());
            m.message = (state != State::Done).then(|| summary_line.clone());
            on_event(&Event::Ended { id: m.id.clone(), state, summary: summary_line });
            changed = true;
        }
        if changed || last_save.elapsed() > Duration::from_secs(30) {
            c.save()?;
            last_save = Instant::now();
        }
        if running.is_empty() && (queue.is_empty() || stop.is_some()) {
            break;
        }
        std::thread::sleep(opts.poll);
    }
    // Members never started after a stop request keep their state.
    for (i, a) in queue {
        if a == Action::Skip {
            let m = &c.manifest.members[i];
            on_event(&Event::Skipped { id: m.id.clone(), state: m.state });
        }
    }
    c.save()?;
    summary.stopped_by = opts.stop.requested();
    summary.states = State::ALL
        .iter()
        .map(|&s| (s, c.planned.iter().filter(|(i, _)| c.manifest.members[*i].state == s).count()))
        .collect();
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh member runs its case file into its run directory with the options; a resumed
    /// native one gives only the run directory (its checkpoint holds the bed), a resumed LIGGGHTS
    /// one also the bed cache.
    #[test]
    fn member_command_lines() {
        let tmp = tempfile::tempdir().unwrap();
        let base = std::fs::read_to_string("cases/ci/cone90-ps2.toml").unwrap();
        std::fs::write(tmp.path().join("case.toml"), base).unwrap();
        let suite = crate::orchestrate::resolve_suite(tmp.path().join("case.toml").to_str().unwrap()).unwrap();
        let dir = tmp.path().join("camp");
        let c = Campaign::open(&dir, &suite, "case.toml", Engine::Native, "local").unwrap();
        let opts = LocalOptions { threads_per_job: 2, beds: Some("B".into()), ..Default::default() };
        let s = |a: Vec<std::ffi::OsString>| a.iter().map(|x| x.to_string_lossy().to_string()).collect::<Vec<_>>();
        let d = dir.display().to_string();
        assert_eq!(
            s(command_args(&c, 0, Action::Run, &opts)),
            [
                "run".to_string(),
                format!("{d}/cases/ci-cone90-ps2.toml"),
                "--engine".into(),
                "native".into(),
                "--out".into(),
                format!("{d}/runs/ci-cone90-ps2/native"),
                "--beds".into(),
                "B".into(),
                "--threads".into(),
                "2".into(),
                "--quiet".into(),
                "--checkpoint-every".into(),
                "60".into()
            ]
        );
        assert_eq!(
            s(command_args(&c, 0, Action::Resume, &opts)),
            [
                "run".to_string(),
                "--resume".into(),
                format!("{d}/runs/ci-cone90-ps2/native"),
                "--threads".into(),
                "2".into(),
                "--quiet".into(),
                "--checkpoint-every".into(),
                "60".into()
            ]
        );
        // A LIGGGHTS member writes restarts, and its resume reads the bed from the cache again.
        let dir = tmp.path().join("camp-liggghts");
        let c = Campaign::open(&dir, &suite, "case.toml", Engine::Liggghts, "local").unwrap();
        let d = dir.display().to_string();
        assert_eq!(
            s(command_args(&c, 0, Action::Resume, &opts)),
            [
                "run".to_string(),
                "--resume".into(),
                format!("{d}/runs/ci-cone90-ps2/liggghts"),
                "--beds".into(),
                "B".into(),
                "--threads".into(),
                "2".into(),
                "--quiet".into(),
                "--checkpoint-every".into(),
                "60".into()
            ]
        );
    }
}
