//! Reading a finished YADE run: the version line the script prints, failures (a Python
//! traceback, a failed assertion, or a missing end marker — YADE can exit 0 after a failure),
//! the trajectory and the frames.

use super::deck::{DONE, TRAJ, VERSION_TAG, frame_file};
use crate::external::{ExternalError, Manifest, Outputs, parse_frame, parse_trajectory};
use std::path::Path;

/// The version the script printed (`EJECTA_ENGINE_VERSION YADE 2023.02a`).
pub fn version(log: &str) -> Option<String> {
    let l = log.lines().find(|l| l.starts_with(VERSION_TAG))?;
    Some(l[VERSION_TAG.len()..].trim().to_string())
}

/// A failure visible in the log: a Python traceback, an assertion, or no end marker.
pub fn log_error(log: &str) -> Option<String> {
    if let Some(l) = log.lines().find(|l| l.starts_with("EJECTA_ERROR")) {
        return Some(format!("the YADE script stopped: {}", l["EJECTA_ERROR".len()..].trim()));
    }
    if let Some(l) = log.lines().find(|l| l.starts_with("Traceback") || l.contains("Assertion") || l.contains("Error:"))
    {
        return Some(format!("YADE reported: {}", l.trim()));
    }
    if !log.lines().any(|l| l.trim() == "EJECTA_DONE") {
        return Some("the log does not end with EJECTA_DONE: the script did not finish".into());
    }
    None
}

fn read(path: &Path) -> Result<String, ExternalError> {
    std::fs::read_to_string(path).map_err(|e| ExternalError::Io { path: path.to_path_buf(), source: e })
}

/// Wall time (s) and steps of the script's timed loop, from the end-marker file `out/done.txt`
/// (`"N steps in T s"`, written by the generated script after its last step), or `None` when the
/// text is not of that form. The loop time covers every `O.run` call and the script's own
/// recording between them (trajectory rows, the final particle dump); setup and bed loading are
/// outside it.
pub fn loop_time(done: &str) -> Option<(f64, u64)> {
    let w: Vec<&str> = done.split_whitespace().collect();
    match w.as_slice() {
        [steps, "steps", "in", t, "s", ..] => Some((t.parse().ok()?, steps.parse().ok()?)),
        _ => None,
    }
}

/// Trajectory and frames of the run in `deck_dir`; the end-marker file must exist.
pub fn outputs(deck_dir: &Path, m: &Manifest) -> Result<Outputs, ExternalError> {
    read(&deck_dir.join(DONE))?;
    let tp = deck_dir.join(TRAJ);
    let trajectory = parse_trajectory(&read(&tp)?, &tp)?;
    let mut frames = Vec::new();
    for f in &m.schedule.frames {
        let p = deck_dir.join(frame_file(f.step));
        frames.push((f.clone(), parse_frame(&read(&p)?, &p, 0)?));
    }
    Ok(Outputs { trajectory, frames, version: String::new() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loop_time_reads_the_end_marker() {
        assert_eq!(loop_time("2000 steps in 3.417 s\n"), Some((3.417, 2000)));
        assert_eq!(loop_time("2000 steps in 3.417"), None, "no unit");
        assert_eq!(loop_time("steps in 3.417 s"), None);
        assert_eq!(loop_time("2000 steps in fast s"), None);
        assert_eq!(loop_time(""), None);
    }

    #[test]
    fn the_scripts_own_check_is_a_failure() {
        let log =
            "Running script impact.py\nEJECTA_ERROR the 1-DOF projectile moved sideways or turned: pos (1, 0, 0)\n";
        let e = log_error(log).expect("an error");
        assert!(e.contains("moved sideways"), "{e}");
    }

    #[test]
    fn exit_zero_with_a_traceback_is_a_failure() {
        let log = "Running script impact.py\nTraceback (most recent call last):\n  File ...\nNameError: x\n";
        assert!(log_error(log).is_some());
        assert!(log_error("EJECTA_ENGINE_VERSION YADE 2023.02a\nEJECTA_DONE\n").is_none());
        assert_eq!(version("EJECTA_ENGINE_VERSION YADE 2023.02a\n").as_deref(), Some("YADE 2023.02a"));
    }
}
