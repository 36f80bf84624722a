//! Invocation: `stdbuf -o0 -e0 liggghts -in in.liggghts -log log.liggghts` in the deck directory
//! (unbuffered, so an ERROR before an MPI_Abort reaches the log; an isolated MPI singleton), under
//! `mpirun [--allow-run-as-root] -np N` for N > 1 ranks, or inside a Slurm allocation as a job
//! step, `srun --ntasks N --cpus-per-task 1 --kill-on-bad-exit=1 --input none` (any N), which
//! needs a Slurm whose MPI plugin matches the Open MPI build (`MpiDefault=pmix` for Debian's).

use crate::external::{Launcher, Manifest};
use std::path::Path;
use std::process::Command;

/// Name of LIGGGHTS' own log file in the deck directory.
pub const LOG: &str = "log.liggghts";

/// The command that runs the deck of `manifest` with `binary` on `ranks` MPI ranks started by
/// `launcher`.
pub fn command(binary: &Path, manifest: &Manifest, ranks: usize, launcher: Launcher) -> Command {
    let mut c;
    if launcher == Launcher::Srun {
        c = Command::new("srun");
        c.args([
            "--ntasks",
            &ranks.max(1).to_string(),
            "--cpus-per-task",
            "1",
            "--kill-on-bad-exit=1",
            "--input",
            "none",
        ]);
        c.args(["stdbuf", "-o0", "-e0"]);
    } else if ranks > 1 {
        c = Command::new("mpirun");
        if super::super::process::running_as_root() {
            c.arg("--allow-run-as-root");
        }
        c.args(["-np", &ranks.to_string(), "stdbuf", "-o0", "-e0"]);
    } else {
        c = Command::new("stdbuf");
        c.args(["-o0", "-e0"]);
        // A singleton without its own runtime daemon: otherwise Open MPI starts `orted`, which
        // calls setsid, leaves the run's process group and outlives a stop.
        c.env("OMPI_MCA_ess_singleton_isolated", "1");
    }
    c.arg(binary).args(["-in", &manifest.input, "-log", LOG]);
    c
}
