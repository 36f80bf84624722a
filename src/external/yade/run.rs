//! Invocation: `yade -n -x impact.py` (headless, exit at the end) in the deck directory, with
//! `-j N` OpenMP threads for N > 1.

use crate::external::Manifest;
use std::path::Path;
use std::process::Command;

/// The command that runs the deck of `manifest` with `binary` on `threads` OpenMP threads.
pub fn command(binary: &Path, manifest: &Manifest, threads: usize) -> Command {
    let mut c = Command::new(binary);
    if threads > 1 {
        c.args(["-j", &threads.to_string()]);
    }
    c.args(["-n", "-x", &manifest.input]);
    c
}
