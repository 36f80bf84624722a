//! Subcommands. Each file holds one; this module parses and dispatches.

mod bed;
mod bench;
mod calibrate;
mod deck;
mod golden;
mod progress;
mod run;
mod stiffness;
mod validate;
mod verify;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Low-speed impacts into granular beds: a native SSDEM engine with pkdgrav's contact physics,
/// the cases of Schwartz et al. (2014), and cross-code validation against LIGGGHTS and YADE.
#[derive(Parser)]
#[command(name = "ejecta", version, about, long_about = None)]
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
    Bed(bed::Args),
    /// Run one impact case and write its run directory (result.json, series.csv, snapshots).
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
    /// The golden regression test of the physics: `check` reruns a short CI impact and compares
    /// its depth and ejected-mass series with the committed golden file (exits 1 on a
    /// difference beyond tolerance); `bless --reason` rewrites that file.
    Golden(golden::Args),
}

/// Outcome of a subcommand, mapped to the exit code.
pub enum Outcome {
    /// Everything passed (exit 0).
    Ok,
    /// A check, gate or run failed (exit 1).
    Failed,
}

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
        Command::Golden(a) => golden::run(a),
    };
    match res {
        Ok(Outcome::Ok) => ExitCode::SUCCESS,
        Ok(Outcome::Failed) => ExitCode::from(1),
        Err(InputError(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
