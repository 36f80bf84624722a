//! Invocation: `stdbuf -o0 -e0 liggghts -in in.liggghts -log log.liggghts` in the deck directory
//! (unbuffered, so an ERROR before an MPI_Abort reaches the log), or under
//! `mpirun [--allow-run-as-root] -np N` for N > 1 ranks.

use crate::external::Manifest;
use std::path::Path;
use std::process::Command;

/// Name of LIGGGHTS' own log file in the deck directory.
pub const LOG: &str = "log.liggghts";

/// The command that runs the deck of `manifest` with `binary` on `ranks` MPI ranks.
pub fn command(binary: &Path, manifest: &Manifest, ranks: usize) -> Command {
    let mut c;
    if ranks > 1 {
        c = Command::new("mpirun");
        if super::super::process::running_as_root() {
            c.arg("--allow-run-as-root");
        }
        c.args(["-np", &ranks.to_string(), "stdbuf", "-o0", "-e0"]);
    } else {
        c = Command::new("stdbuf");
        c.args(["-o0", "-e0"]);
    }
    c.arg(binary).args(["-in", &manifest.input, "-log", LOG]);
    c
}
