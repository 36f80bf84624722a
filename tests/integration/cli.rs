//! The command-line contract: subcommands, exit codes (0 ok, 1 a gate failed, 2 bad input).

use super::common::ejecta;
use predicates::prelude::*;

/// The stiffness utility reproduces the paper's k_n = 1.37e7 N/m (docs/model.md §7.1) from the grain mass,
/// radius, 11 m/s and 1.52 % overlap.
#[test]
fn stiffness_utility_gives_the_paper_stiffness() {
    let out = ejecta()
        .args(["stiffness", "--mass", "1.63e-4", "--radius", "2.5e-3", "--vmax", "11", "--overlap", "0.0152", "--json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let kn = v["kn"].as_f64().unwrap();
    assert!((kn / 1.37e7 - 1.0).abs() < 0.01, "k_n = {kn}");
    let kt = v["kt"].as_f64().unwrap();
    assert!((kt / kn - 2.0 / 7.0).abs() < 1e-12);
}

#[test]
fn stiffness_rejects_a_negative_mass() {
    ejecta()
        .args(["stiffness", "--mass=-1", "--radius", "2.5e-3", "--vmax", "11", "--overlap", "0.015"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--mass must be positive, got -1"));
}

#[test]
fn verify_with_an_unknown_filter_is_a_usage_error() {
    ejecta().args(["verify", "no-such-check"]).assert().code(2).stderr(predicate::str::contains("no check matches"));
}

#[test]
fn verify_lists_its_checks() {
    ejecta().args(["verify", "--list"]).assert().success().stdout(predicate::str::contains("restitution/pp"));
}

#[test]
fn unknown_subcommand_exits_2() {
    ejecta().arg("frobnicate").assert().code(2);
}
