//! Reading a finished LIGGGHTS run: the version from the log header, ERROR lines, the trajectory
//! written by `fix print` and the `write_dump` frames.

use super::deck::{DONE, TRAJ_LAST, frame_file, traj_file};
use crate::external::{ExternalError, Manifest, Outputs, parse_frame, parse_trajectory};
use std::path::Path;

/// The version in the banner, e.g. "LIGGGHTS-PUBLIC 3.8.0" from
/// `LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled ...)`.
pub fn version(log: &str) -> Option<String> {
    let l = log.lines().find(|l| l.starts_with("LIGGGHTS (Version "))?;
    let rest = &l["LIGGGHTS (Version ".len()..];
    Some(rest.split([',', ')']).next()?.trim().to_string())
}

/// The log of the last part of a run continued from restarts (each part appends to the log):
/// from LIGGGHTS' last banner on.
pub fn last_part(log: &str) -> &str {
    log.rfind("LIGGGHTS (Version ").map_or(log, |k| &log[k..])
}

/// The first ERROR line of the log, or a note that the deck did not reach its end marker.
pub fn log_error(log: &str) -> Option<String> {
    if let Some(l) = log.lines().find(|l| l.contains("ERROR")) {
        return Some(format!("LIGGGHTS reported: {}", l.trim()));
    }
    if !log.lines().any(|l| l.trim() == DONE) {
        return Some(format!("the log does not end with {DONE}: the deck did not finish"));
    }
    None
}

fn read(path: &Path) -> Result<String, ExternalError> {
    std::fs::read_to_string(path).map_err(|e| ExternalError::Io { path: path.to_path_buf(), source: e })
}

/// The steps the trajectory files in `deck_dir` start at, ascending: 0 and the step of every
/// restart the run was continued from.
pub fn trajectory_starts(deck_dir: &Path) -> Result<Vec<u64>, ExternalError> {
    let out = deck_dir.join("out");
    let mut starts: Vec<u64> = std::fs::read_dir(&out)
        .map_err(|e| ExternalError::Io { path: out.clone(), source: e })?
        .filter_map(|e| {
            let name = e.ok()?.file_name().into_string().ok()?;
            name.strip_prefix("traj_")?.strip_suffix(".txt")?.parse().ok()
        })
        .collect();
    starts.sort_unstable();
    Ok(starts)
}

/// The trajectory of a run that may have been continued from restarts: the rows of each
/// trajectory file up to the step the next one starts at (a stopped part ran on past the restart
/// it was continued from, and its last line may be cut off), and of each later file after its
/// start.
fn trajectory(deck_dir: &Path, h: f64) -> Result<crate::external::Trajectory, ExternalError> {
    let starts = trajectory_starts(deck_dir)?;
    let mut rows = Vec::new();
    for (k, &start) in starts.iter().enumerate() {
        let p = deck_dir.join(traj_file(start));
        let text = read(&p)?;
        let step = |t: f64| (t / h).round() as u64;
        let part = match starts.get(k + 1) {
            None => parse_trajectory(&text, &p)?,
            Some(&next) => {
                let kept: String = text
                    .lines()
                    .take_while(|l| {
                        let t = l.split_whitespace().next().and_then(|t| t.parse::<f64>().ok());
                        l.trim_start().starts_with('#')
                            || (l.split_whitespace().count() == 4 && t.is_some_and(|t| step(t) <= next))
                    })
                    .map(|l| format!("{l}\n"))
                    .collect();
                parse_trajectory(&kept, &p)?
            }
        };
        rows.extend(part.into_iter().filter(|r| k == 0 || step(r[0]) > start));
    }
    if starts.is_empty() {
        return Err(ExternalError::Parse { path: deck_dir.join("out"), message: "no trajectory file".into() });
    }
    Ok(rows)
}

/// Trajectory and frames of the run in `deck_dir`.
pub fn outputs(deck_dir: &Path, m: &Manifest) -> Result<Outputs, ExternalError> {
    let mut trajectory = trajectory(deck_dir, m.h)?;
    if !m.schedule.max_steps.is_multiple_of(m.schedule.every) {
        let lp = deck_dir.join(TRAJ_LAST);
        trajectory.extend(parse_trajectory(&read(&lp)?, &lp)?);
    }
    let mut frames = Vec::new();
    for f in &m.schedule.frames {
        let p = deck_dir.join(frame_file(f.step));
        frames.push((f.clone(), parse_frame(&read(&p)?, &p, 1)?));
    }
    Ok(Outputs { trajectory, frames, version: String::new() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn version_from_banner() {
        let log =
            "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled 2022-01-26-19:42:32 by buildd, git commit unknown)\n";
        assert_eq!(version(log).as_deref(), Some("LIGGGHTS-PUBLIC 3.8.0"));
    }

    #[test]
    fn error_line_fails_the_run() {
        assert!(log_error("ERROR: Could not locate a fix/property storing value(s) for kn\n").is_some());
        assert!(log_error("Loop time ...\n").is_some(), "no end marker");
        assert!(log_error("Loop time ...\nEJECTA_DONE\n").is_none());
    }
}

/// Total loop time (s) and steps over every `run` of a LIGGGHTS log: the sum of its
/// "Loop time of T on P procs for S steps with N atoms" lines (the time spent integrating, without
/// start-up, reading the data file or writing dumps between runs).
pub fn loop_time(log: &str) -> Option<(f64, u64)> {
    let mut total = (0.0, 0u64);
    let mut any = false;
    for line in log.lines() {
        let Some(rest) = line.trim().strip_prefix("Loop time of ") else { continue };
        let w: Vec<&str> = rest.split_whitespace().collect();
        // T on P procs for S steps with N atoms
        if w.len() >= 6
            && w[1] == "on"
            && w[3] == "procs"
            && w[4] == "for"
            && let (Ok(t), Ok(s)) = (w[0].parse::<f64>(), w[5].parse::<u64>())
        {
            total.0 += t;
            total.1 += s;
            any = true;
        }
    }
    any.then_some(total)
}

/// The largest "Memory usage per processor = X Mbytes" of a LIGGGHTS log, in bytes
/// (LAMMPS' Mbytes are 1024² bytes), or `None` when the log has no such line.
pub fn memory_bytes(log: &str) -> Option<f64> {
    log.lines()
        .filter_map(|l| l.trim().strip_prefix("Memory usage per processor = "))
        .filter_map(|rest| rest.strip_suffix("Mbytes").and_then(|v| v.trim().parse::<f64>().ok()))
        .map(|mb| mb * 1024.0 * 1024.0)
        .reduce(f64::max)
}

#[cfg(test)]
mod loop_time_tests {
    use super::{loop_time, memory_bytes};

    #[test]
    fn sums_every_run() {
        let log = "Loop time of 4.27039 on 1 procs for 10000 steps with 5001 atoms\n\nblah\nLoop time of 1.5 on 1 procs for 2000 steps with 5001 atoms\n";
        let (t, s) = loop_time(log).unwrap();
        assert!((t - 5.77039).abs() < 1e-12);
        assert_eq!(s, 12000);
        assert!(loop_time("no runs").is_none());
    }

    #[test]
    fn memory_is_the_largest_report() {
        let log =
            "Memory usage per processor = 50.4247 Mbytes\nStep Atoms\nMemory usage per processor = 50.425 Mbytes\n";
        assert_eq!(memory_bytes(log), Some(50.425 * 1024.0 * 1024.0));
        assert_eq!(memory_bytes("Loop time of 1 on 1 procs"), None);
    }
}
