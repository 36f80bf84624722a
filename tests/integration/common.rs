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

/// The committed bed of the CI cases (`cases/ci/cone90-ps2.toml`'s recipe), found by its recipe
/// hash: `beds/` also holds other `ci-5mm` beds (the bench bed of `cases/bench/floor-5k.toml`).
pub fn ci_bed() -> PathBuf {
    let case = root().join("cases/ci/cone90-ps2.toml");
    let text = std::fs::read_to_string(&case).expect("the CI case");
    let c = ejecta::case::Case::from_toml(&text, &case).expect("the CI case resolves");
    let (csv, json) = ejecta::bed::cache_paths(&root().join("beds"), &c.bed);
    assert!(csv.exists() && json.exists(), "the committed CI bed {} and its sidecar", csv.display());
    csv
}
