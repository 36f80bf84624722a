//! Supervising an external code's process: finding its executable, running it in its own
//! process group with a wall-clock limit and its output in a log, and sampling its peak memory.

use super::{ExternalError, io_err};
use crate::stop::StopRequest;
use rustix::process::{Pid, Signal};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// The first executable file called `name` in a directory of `$PATH`.
pub fn find_binary(name: &str) -> Option<PathBuf> {
    use std::os::unix::fs::PermissionsExt;
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.metadata().map(|m| m.is_file() && m.permissions().mode() & 0o111 != 0).unwrap_or(false))
}

/// How a child process ended.
#[derive(Clone, Debug)]
pub struct ProcessEnd {
    /// Exit code (None if killed by a signal).
    pub code: Option<i32>,
    /// True if the wall-clock limit killed it.
    pub timed_out: bool,
    /// The cause of the stop request that ended it ([`StopRequest::requested`]), if one did.
    pub stopped_by: Option<usize>,
    /// Wall-clock time (s).
    pub wall_s: f64,
    /// Peak resident memory of the run's processes (bytes): the largest sum, over the processes
    /// of the child's process group, of their high-water marks (`VmHWM` in `/proc/PID/status`),
    /// sampled every 50 ms while it runs; growth in the last 50 ms is missed. `None` when no
    /// sample could be read (no `/proc`, or a process shorter than one sample).
    pub peak_rss_bytes: Option<u64>,
}

/// Sum of `VmHWM` (bytes) over the processes whose process group is `pgid`, or `None` when none
/// is found in `/proc`.
pub fn group_peak_rss(pgid: u32) -> Option<u64> {
    let mut total = None;
    for entry in std::fs::read_dir("/proc").ok()?.flatten() {
        let Some(pid) = entry.file_name().to_str().and_then(|s| s.parse::<u32>().ok()) else { continue };
        // /proc/PID/stat: "pid (comm) state ppid pgrp ..."; comm may hold spaces and parentheses.
        let Ok(stat) = std::fs::read_to_string(format!("/proc/{pid}/stat")) else { continue };
        let Some(after) = stat.rfind(')').map(|k| &stat[k + 1..]) else { continue };
        if after.split_whitespace().nth(2).and_then(|g| g.parse::<u32>().ok()) != Some(pgid) {
            continue;
        }
        let Ok(status) = std::fs::read_to_string(format!("/proc/{pid}/status")) else { continue };
        let kb = status
            .lines()
            .find_map(|l| l.strip_prefix("VmHWM:"))
            .and_then(|v| v.split_whitespace().next())
            .and_then(|v| v.parse::<u64>().ok());
        if let Some(kb) = kb {
            total = Some(total.unwrap_or(0) + kb * 1024);
        }
    }
    total
}

/// Seconds a stopped code gets between SIGTERM to its process group and SIGKILL.
pub const STOP_GRACE_S: f64 = 5.0;

/// Sends `signal` to the process group `pgid`. Errors are ignored: the group may be gone
/// already (ESRCH).
fn signal_group(pgid: u32, signal: Signal) {
    if let Some(pid) = i32::try_from(pgid).ok().and_then(Pid::from_raw) {
        let _ = rustix::process::kill_process_group(pid, signal);
    }
}

/// Runs `cmd` in its own process group with stdout and stderr appended to `log` (created if
/// missing: a continued run adds to the log of its first part), killing the whole group when
/// `limit` passes. When `stop` is requested the group gets SIGTERM, and SIGKILL
/// [`STOP_GRACE_S`] later if it is still there: the code never outlives the run that started it.
pub fn run_process(
    cmd: &mut Command,
    log: &Path,
    limit: Duration,
    stop: &StopRequest,
) -> Result<ProcessEnd, ExternalError> {
    use std::os::unix::process::CommandExt;
    let f = std::fs::OpenOptions::new().create(true).append(true).open(log).map_err(io_err(log))?;
    let f2 = f.try_clone().map_err(io_err(log))?;
    cmd.stdout(f).stderr(f2).stdin(std::process::Stdio::null()).process_group(0);
    let t0 = Instant::now();
    let mut child = cmd.spawn().map_err(io_err(log))?;
    let mut peak: Option<u64> = None;
    loop {
        // The group's id is the child's pid (process_group(0)).
        if let Some(b) = group_peak_rss(child.id()) {
            peak = Some(peak.map_or(b, |p| p.max(b)));
        }
        if let Some(st) = child.try_wait().map_err(io_err(log))? {
            let wall_s = t0.elapsed().as_secs_f64();
            return Ok(ProcessEnd {
                code: st.code(),
                timed_out: false,
                stopped_by: None,
                wall_s,
                peak_rss_bytes: peak,
            });
        }
        if let Some(cause) = stop.requested() {
            let pgid = child.id();
            signal_group(pgid, Signal::TERM);
            let t1 = Instant::now();
            while child.try_wait().map_err(io_err(log))?.is_none() && t1.elapsed().as_secs_f64() < STOP_GRACE_S {
                std::thread::sleep(Duration::from_millis(20));
            }
            // Whatever else of the group is left (mpirun's ranks) goes too.
            signal_group(pgid, Signal::KILL);
            let _ = child.kill();
            let st = child.wait().map_err(io_err(log))?;
            let wall_s = t0.elapsed().as_secs_f64();
            return Ok(ProcessEnd {
                code: st.code(),
                timed_out: false,
                stopped_by: Some(cause),
                wall_s,
                peak_rss_bytes: peak,
            });
        }
        if t0.elapsed() >= limit {
            signal_group(child.id(), Signal::KILL);
            let _ = child.kill();
            let _ = child.wait();
            let wall_s = t0.elapsed().as_secs_f64();
            return Ok(ProcessEnd { code: None, timed_out: true, stopped_by: None, wall_s, peak_rss_bytes: peak });
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The last `n` lines of a text file (empty if unreadable).
pub fn log_tail(path: &Path, n: usize) -> String {
    let text = std::fs::read(path).map(|b| String::from_utf8_lossy(&b).into_owned()).unwrap_or_default();
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

/// True if the process runs as root (mpirun then needs `--allow-run-as-root`).
/// Whether this process runs as root (MPI codes then need to be told that is allowed).
pub(crate) fn running_as_root() -> bool {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("Uid:")).map(|l| l.split_whitespace().nth(1) == Some("0")))
        .unwrap_or(false)
}

#[cfg(test)]
mod process_tests {
    use super::*;

    /// The sampled peak covers the child's process group, and a finished child still reports the
    /// peak sampled while it ran.
    #[test]
    fn a_child_process_reports_its_peak_memory() {
        let tmp = tempfile::tempdir().unwrap();
        let mut cmd = Command::new("sleep");
        cmd.arg("0.3");
        let end = run_process(&mut cmd, &tmp.path().join("log"), Duration::from_secs(10), &StopRequest::new()).unwrap();
        assert_eq!(end.code, Some(0));
        let b = end.peak_rss_bytes.expect("sampled while sleeping");
        assert!(b > 100 << 10 && b < 1 << 30, "sleep's resident memory: {b} B");
        assert_eq!(group_peak_rss(u32::MAX), None, "no such process group");
    }
}
