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

/// The log of the last part of a run continued from restarts (each part appends to the log):
/// from its last version line on.
pub fn last_part(log: &str) -> &str {
    log.rfind(VERSION_TAG).map_or(log, |k| &log[k..])
}

/// Cuts the trajectory of the run in `deck_dir` after the row of `step` (time step `h`, s), for
/// a continuation from the restart written at `step`: the part that wrote the restart may have
/// run on, and its last line may be cut off.
pub fn keep_trajectory_to(deck_dir: &Path, step: u64, h: f64) -> Result<(), ExternalError> {
    let p = deck_dir.join(TRAJ);
    let text = read(&p)?;
    let mut kept = String::new();
    for l in text.split_inclusive('\n') {
        let w: Vec<&str> = l.split_whitespace().collect();
        let t = w.first().and_then(|t| t.parse::<f64>().ok());
        let keep = l.trim_start().starts_with('#')
            || (l.ends_with('\n') && w.len() == 4 && t.is_some_and(|t| (t / h).round() as u64 <= step));
        if !keep {
            break;
        }
        kept.push_str(l);
    }
    crate::atomic::write(&p, kept.as_bytes()).map_err(|e| ExternalError::Io { path: p.clone(), source: e })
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

    /// A continuation keeps the rows up to its restart's step; a later row, a cut-off line and
    /// what follows them go.
    #[test]
    fn the_trajectory_is_cut_after_the_restart_s_row() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join("out")).unwrap();
        let h = 0.5e-6;
        let rows = "# t_s tip_z_m vz_m_s fz_n\n5e-05 0.1 -11 0\n0.0001 0.09 -10 3\n0.00015 0.08 -9 4\n0.0002 0.07";
        std::fs::write(dir.path().join(TRAJ), rows).unwrap();
        keep_trajectory_to(dir.path(), 200, h).unwrap();
        let kept = std::fs::read_to_string(dir.path().join(TRAJ)).unwrap();
        assert_eq!(kept, "# t_s tip_z_m vz_m_s fz_n\n5e-05 0.1 -11 0\n0.0001 0.09 -10 3\n");
        std::fs::write(dir.path().join(TRAJ), rows).unwrap();
        keep_trajectory_to(dir.path(), 400, h).unwrap();
        let kept = std::fs::read_to_string(dir.path().join(TRAJ)).unwrap();
        assert!(kept.ends_with("-9 4\n"), "the cut-off last line goes: {kept:?}");
        assert_eq!(
            last_part("EJECTA_ENGINE_VERSION YADE\nx\nEJECTA_ENGINE_VERSION YADE\ny\n"),
            "EJECTA_ENGINE_VERSION YADE\ny\n"
        );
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
