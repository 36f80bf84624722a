//! The analytic verification suite (`ejecta verify`): single contacts and small systems whose
//! answers are known in closed form. Each check cites its source in its file's header; each is
//! also a `cargo test` (tests/integration/verify.rs).
//!
//! A check returns rows; a row compares one measured quantity with its expected value under a
//! tolerance, or is informational (no tolerance) when it only reports a measured number such as
//! an energy drift or a documented deviation.

mod chung_ooi;
mod determinism;
mod energy;
mod harness;
mod objectivity;
mod projectile_check;
mod rest;
mod restitution;
mod rolling;
mod walls;

pub use harness::Scenario;

use serde::Serialize;

/// How a measured value is compared with its expectation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", content = "value", rename_all = "snake_case")]
pub enum Tolerance {
    /// |measured − expected| ≤ tol · |expected|.
    Relative(f64),
    /// |measured − expected| ≤ tol (in the row's unit).
    Absolute(f64),
    /// Reported only; never fails.
    Info,
}

/// One compared quantity.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// Check name, e.g. `restitution/pp/eps=0.50/eps_n`.
    pub name: String,
    /// Unit of `expected` and `measured` ("1" for dimensionless).
    pub unit: &'static str,
    /// Analytic expectation.
    pub expected: f64,
    /// Measured value.
    pub measured: f64,
    /// |measured − expected| / |expected| (or the absolute error when expected = 0).
    pub rel_error: f64,
    /// Tolerance applied.
    pub tolerance: Tolerance,
    /// Verdict (always true for informational rows).
    pub passed: bool,
    /// Where the expectation comes from.
    pub source: &'static str,
}

impl Row {
    /// Builds a row and its verdict.
    pub fn new(
        name: impl Into<String>,
        unit: &'static str,
        expected: f64,
        measured: f64,
        tolerance: Tolerance,
        source: &'static str,
    ) -> Self {
        let err = (measured - expected).abs();
        let rel_error = if expected != 0.0 { err / expected.abs() } else { err };
        let passed = match tolerance {
            Tolerance::Relative(t) => measured.is_finite() && err <= t * expected.abs(),
            Tolerance::Absolute(t) => measured.is_finite() && err <= t,
            Tolerance::Info => true,
        };
        Self { name: name.into(), unit, expected, measured, rel_error, tolerance, passed, source }
    }
}

/// A named group of rows.
pub struct Check {
    /// Name prefix of every row of the check, used by the filter.
    pub name: &'static str,
    /// What it verifies, one line.
    pub summary: &'static str,
    /// Runs the check.
    pub run: fn() -> Vec<Row>,
}

/// Every check of the suite, in the order `ejecta verify` prints them.
pub fn registry() -> Vec<Check> {
    vec![
        restitution::CHECK_PP,
        restitution::CHECK_PLANE,
        rest::CHECK,
        chung_ooi::CHECK_1,
        chung_ooi::CHECK_2,
        chung_ooi::CHECK_3,
        chung_ooi::CHECK_4,
        chung_ooi::CHECK_6,
        chung_ooi::CHECK_7,
        chung_ooi::CHECK_8,
        objectivity::CHECK,
        energy::CHECK,
        rolling::CHECK,
        walls::CHECK_PLANE,
        walls::CHECK_DISK,
        walls::CHECK_RECTANGLE,
        walls::CHECK_CYLINDER,
        walls::CHECK_CONE,
        walls::CHECK_SHELL,
        projectile_check::CHECK,
        determinism::CHECK,
    ]
}

/// Runs every check whose name contains `filter` (all when `None`).
pub fn run(filter: Option<&str>) -> Vec<Row> {
    registry().into_iter().filter(|c| filter.is_none_or(|f| c.name.contains(f))).flat_map(|c| (c.run)()).collect()
}

impl Row {
    /// One line of the verification table: name, expected, measured, error, tolerance, verdict.
    pub fn line(&self) -> String {
        format!(
            "{:52} {:>14.6e} {:>14.6e} {:>9.3e} {:?} {}",
            self.name,
            self.expected,
            self.measured,
            self.rel_error,
            self.tolerance,
            if self.passed { "ok" } else { "FAIL" }
        )
    }
}

/// Runs `check`, prints its table and panics listing the failed rows, if any (for `cargo test`).
#[cfg(test)]
pub(crate) fn assert_check(check: &Check) {
    let rows = (check.run)();
    assert!(!rows.is_empty(), "check {} produced no rows", check.name);
    for r in &rows {
        println!("{}", r.line());
    }
    let failed: Vec<String> = rows.iter().filter(|r| !r.passed).map(Row::line).collect();
    assert!(
        failed.is_empty(),
        "{} of {} rows of {} failed:\n{}",
        failed.len(),
        rows.len(),
        check.name,
        failed.join("\n")
    );
}
