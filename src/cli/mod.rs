//! Subcommands. Each file holds one; this module parses and dispatches.
//!
//! Exit codes ([`EXIT_CODES`]): 0 success; 1 a check, gate or run failed (and a failed
//! `run --check-stop`); 2 bad input or usage (including a damaged, truncated or foreign checkpoint); 3
//! interrupted by SIGINT, SIGTERM, the `--checkpoint-signal` warning signal or `--wall-limit`, with a checkpoint
//! written to continue from (`sweep`: forwarded to its runs); 128 + N killed at once by a second SIGINT (130) or SIGTERM (143),
//! or an external run or a validation stopped by one, with nothing to resume.

mod bed;
mod bench;
mod calibrate;
mod collect;
mod deck;
mod golden;
mod progress;
mod run;
mod signals;
mod status;
mod stiffness;
mod sweep;
mod validate;
mod verify;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Low-speed impacts into granular beds: a native SSDEM engine with pkdgrav's contact physics,
/// the cases of Schwartz et al. (2014), and cross-code validation against LIGGGHTS and YADE.
#[derive(Parser)]
#[command(name = "ejecta", version, about, long_about = None, after_help = EXIT_CODES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the analytic verification suite; exits 1 if any check fails.
    Verify(verify::Args),
    /// pkdgrav's stiffness utility: k_n, k_t, contact duration and time step.
    Stiffness(stiffness::Args),
    /// Prepare (or fetch from the cache) the bed of a case and print its packing fraction.
    #[command(after_help = EXIT_CODES)]
    Bed(bed::Args),
    /// Run one impact case and write its run directory (result.json, series.csv, snapshots).
    #[command(after_help = EXIT_CODES)]
    Run(run::Args),
    /// Throughput of the native engine on the standard beds (static and impact phases).
    Bench(bench::Args),
    /// Write the LIGGGHTS or YADE input deck of a case (constants, meshes, bed).
    Deck(deck::Args),
    /// Binary-collision calibration: realised restitution per pair and engine.
    Calibrate(calibrate::Args),
    /// Run a suite, compare it with the paper and the recorded cross-code values, write the
    /// report and JUnit XML; exits 1 if a gate fails.
    Validate(validate::Args),
    /// Run a suite as a campaign (`ejecta sweep SUITE --campaign DIR`): every member (case) in
    /// its own run directory under DIR, tracked in DIR/manifest.json; run again, it skips
    /// finished members and resumes interrupted ones. Exits 1 if a member failed, 2 if a
    /// member's case changed since the campaign recorded it, 3 if interrupted (SIGINT and
    /// SIGTERM are forwarded to the runs, which stop with checkpoints).
    #[command(after_help = EXIT_CODES)]
    Sweep(sweep::Args),
    /// One row per member of a campaign (`ejecta status DIR`): state, simulated time reached,
    /// ejected mass so far, wall time, job id.
    Status(status::Args),
    /// Gather a campaign's results into DIR/results.csv and compare the finished members with
    /// the references as validate does (report in DIR/report); exits 1 if a gate fails.
    Collect(collect::Args),
    /// The golden regression test of the physics: `check` reruns a short CI impact and compares
    /// its depth and ejected-mass series with the committed golden file (exits 1 on a
    /// difference beyond tolerance); `bless --reason` rewrites that file.
    Golden(golden::Args),
}

/// The exit codes, as `ejecta --help` prints them.
pub const EXIT_CODES: &str = "\
Exit codes:
  0    success
  1    a check, gate or run failed (`run --check-stop`: a grain's fate changed after the stop
       rule fired, or it never fired)
  2    bad input or usage, including a damaged, truncated or foreign checkpoint
  3    interrupted (`run`, `bed`) by SIGINT, SIGTERM, the --checkpoint-signal warning signal or
       --wall-limit: the current step finished, a checkpoint and (`run`) a result.json with status
       \"interrupted\" were written; continue with `ejecta run --resume DIR` or the same
       `ejecta bed` command. `sweep`: SIGINT or SIGTERM was forwarded to its runs, which
       stopped so; the same `ejecta sweep` resumes them
  130  a second SIGINT while stopping: exited at once (143 for a second SIGTERM); also `run`
       of an external engine and `validate` stopped by SIGINT (143: SIGTERM): the code was
       stopped, and there is nothing to resume (run the case again)";

/// Outcome of a subcommand, mapped to the exit code.
pub enum Outcome {
    /// Everything passed (exit 0).
    Ok,
    /// A check, gate or run failed (exit 1).
    Failed,
    /// Stopped by a signal with a checkpoint to continue from (exit 3).
    Interrupted,
    /// Stopped by a signal with nothing to continue from (an external code, a validation): exit
    /// with this code, 128 + the signal's number.
    Stopped(u8),
}

/// Exit code of [`Outcome::Interrupted`].
pub const EXIT_INTERRUPTED: u8 = 3;

/// An input or usage error (exit 2).
pub struct InputError(pub anyhow::Error);

impl<E: Into<anyhow::Error>> From<E> for InputError {
    fn from(e: E) -> Self {
        InputError(e.into())
    }
}

/// Entry point.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let _ = tracing_subscriber::fmt().with_writer(std::io::stderr).with_target(false).try_init();
    let res = match cli.command {
        Command::Verify(a) => verify::run(a),
        Command::Stiffness(a) => stiffness::run(a),
        Command::Bed(a) => bed::run(a),
        Command::Run(a) => run::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Deck(a) => deck::run(a),
        Command::Calibrate(a) => calibrate::run(a),
        Command::Validate(a) => validate::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Status(a) => status::run(a),
        Command::Collect(a) => collect::run(a),
        Command::Golden(a) => golden::run(a),
    };
    match res {
        Ok(Outcome::Ok) => ExitCode::SUCCESS,
        Ok(Outcome::Failed) => ExitCode::from(1),
        Ok(Outcome::Interrupted) => ExitCode::from(EXIT_INTERRUPTED),
        Ok(Outcome::Stopped(code)) => ExitCode::from(code),
        Err(InputError(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
