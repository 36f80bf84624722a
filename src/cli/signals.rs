//! Signals of the long subcommands (`run`, `bed`, `validate`). SIGINT (Ctrl-C), SIGTERM (what
//! Slurm sends at a job's time limit, SIGKILL following after its KillWait) and the warning signal
//! of `--checkpoint-signal` (Slurm's `--signal`) make a stop request: a native run or preparation
//! finishes the step it is in, writes its checkpoint (and, for a run, an interim result.json with
//! status `interrupted`) and the command exits with code 3. An external code (LIGGGHTS, YADE) is
//! stopped instead (SIGTERM to its process group, SIGKILL 5 s later). A LIGGGHTS run given
//! `--checkpoint-every` keeps its last restart as the checkpoint and exits 3 too; any other
//! external run exits with 128 + the signal's number (130, 143) and leaves no result; so does
//! `validate`, without a report, whatever it was running. A SIGINT or SIGTERM after the first signal exits at
//! once (130, 143): checkpoint files are written atomically, so the previous one survives.

use anyhow::{Context, anyhow};
use ejecta::stop::StopRequest;
use signal_hook::consts::{FORBIDDEN, SIGINT, SIGTERM};
use signal_hook::iterator::Signals;

/// The warning-signal option shared by `run` and `bed`.
#[derive(clap::Args, Clone, Debug)]
pub struct SignalArgs {
    /// Also stop with a checkpoint (exit 3) on this signal, a name (USR1, SIGUSR1) or a number:
    /// the warning signal a batch system sends before the time limit, e.g. Slurm's
    /// `--signal=B:USR1@120` (sent to the batch shell; run ejecta with `exec` there, or use
    /// `--signal=USR1@120` for job steps started with srun). SIGINT and SIGTERM always do so.
    #[arg(long, value_name = "SIGNAL", env = "EJECTA_CHECKPOINT_SIGNAL", value_parser = parse_signal)]
    pub checkpoint_signal: Option<i32>,
}

/// A signal given as a name (`USR1`, `SIGUSR1`, any case) or a number; signals that cannot be
/// caught (KILL, STOP) or that mean a crash (SEGV, ILL, FPE) are refused.
pub fn parse_signal(s: &str) -> Result<i32, String> {
    let t = s.trim();
    let sig = match t.parse::<i32>() {
        Ok(n) => n,
        Err(_) => {
            let up = t.to_ascii_uppercase();
            let name = if up.starts_with("SIG") { up } else { format!("SIG{up}") };
            (1..=64)
                .find(|&n| signal_hook::low_level::signal_name(n) == Some(name.as_str()))
                .ok_or_else(|| format!("unknown signal {s:?} (a name such as USR1 or SIGUSR1, or a number)"))?
        }
    };
    if !(1..=64).contains(&sig) {
        return Err(format!("signal number {sig} out of range 1–64"));
    }
    if FORBIDDEN.contains(&sig) {
        return Err(format!("{} cannot be caught, so it cannot ask for a checkpoint", describe(sig)));
    }
    Ok(sig)
}

fn describe(sig: i32) -> String {
    ejecta::stop::describe_cause(sig as usize)
}

/// What the first signal does, in the message it prints: a native run's or preparation's.
pub const CHECKPOINT: &str = "stopping after the current step with a checkpoint (again to exit at once)";

/// Installs the handlers (SIGINT, SIGTERM and `warning`) and returns the stop request they make.
/// A thread of its own takes the signals one at a time: the first makes the request and prints
/// `what` it does (e.g. [`CHECKPOINT`]); a SIGINT or SIGTERM after that exits at once with 128 +
/// its number.
pub fn install(warning: Option<i32>, what: &str) -> anyhow::Result<StopRequest> {
    let what = what.to_string();
    let mut sigs = vec![SIGINT, SIGTERM];
    sigs.extend(warning.filter(|w| !sigs.contains(w)));
    let mut signals = Signals::new(&sigs).map_err(|e| {
        anyhow!(
            "cannot install the handlers of {}: {e}",
            sigs.iter().map(|&s| describe(s)).collect::<Vec<_>>().join(", ")
        )
    })?;
    let stop = StopRequest::new();
    let request = stop.clone();
    std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            for sig in signals.forever() {
                if request.is_requested() && (sig == SIGINT || sig == SIGTERM) {
                    eprintln!("{} again: exiting at once", describe(sig));
                    std::process::exit(128 + sig);
                }
                if !request.is_requested() {
                    eprintln!("{}: {what}", describe(sig));
                }
                request.request(sig as usize);
            }
        })
        .context("cannot start the signal thread")?;
    Ok(stop)
}

/// The exit code of a command that a stop request ended without a checkpoint to continue from:
/// 128 + the signal's number (130 for SIGINT, 143 for SIGTERM), 1 for another cause.
pub fn exit_code(cause: usize) -> u8 {
    u8::try_from(cause).ok().filter(|&s| s < 128).map_or(1, |s| 128 + s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signals_by_name_or_number() {
        assert_eq!(parse_signal("USR1"), Ok(signal_hook::consts::SIGUSR1));
        assert_eq!(parse_signal("sigusr2"), Ok(signal_hook::consts::SIGUSR2));
        assert_eq!(parse_signal("10"), Ok(10));
        assert!(parse_signal("KILL").unwrap_err().contains("cannot be caught"));
        assert!(parse_signal("9").is_err());
        assert!(parse_signal("USR3").unwrap_err().contains("unknown signal"));
        assert!(parse_signal("0").is_err() && parse_signal("65").is_err());
    }
}
