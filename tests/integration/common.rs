//! Shared helpers: the ejecta binary, the repository root, skips that say why.

use std::path::PathBuf;

/// Repository root (the crate's manifest directory).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `ejecta` as built for this test run, started in the repository root.
pub fn ejecta() -> assert_cmd::Command {
    let mut c = assert_cmd::Command::cargo_bin("ejecta").expect("ejecta binary");
    c.current_dir(root());
    c
}
