//! Verdicts: one compared quantity with its measured value, reference, gap, tolerance, outcome and,
//! on failure, by how much it failed.

use super::reference::Fit;
use serde::Serialize;

/// Outcome of a verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// A gate, within tolerance.
    Pass,
    /// A gate, outside tolerance: validation fails.
    Fail,
    /// Compared for information (not gated): an analogue, or a check with `gate = false`.
    Info,
}

/// What a verdict compares against.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Category {
    /// A physics or sanity bound (no reference).
    Invariant,
    /// A number or finding of the paper (or another publication / experiment file).
    Paper,
    /// A recorded result of another engine.
    CrossCode,
}

impl Category {
    /// Label for tables.
    pub fn label(self) -> &'static str {
        match self {
            Category::Invariant => "invariant",
            Category::Paper => "paper / lab",
            Category::CrossCode => "cross-code",
        }
    }
}

/// One compared quantity.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    /// Unique name: `<check> / <cases> [<engine>]` (the JUnit test-case name).
    pub name: String,
    /// The check or invariant id (the JUnit class name).
    pub check: String,
    /// Invariant, paper or cross-code.
    pub category: Category,
    /// Engine of the measured runs.
    pub engine: String,
    /// Cases measured.
    pub cases: Vec<String>,
    /// Quantity (label).
    pub quantity: String,
    /// Unit of measured, reference, gap and excess ("1" dimensionless).
    pub unit: String,
    /// Measured value, if numeric.
    pub measured: Option<f64>,
    /// Measured value in words (always set).
    pub measured_text: String,
    /// Reference value, if numeric.
    pub reference: Option<f64>,
    /// Reference in words (always set), e.g. `28.0343 ± 1.9422 g (1σ, n = 9)`.
    pub reference_text: String,
    /// Reference entry id (empty for invariants).
    pub reference_id: String,
    /// Where the reference comes from.
    pub source: String,
    /// measured − reference (unit), when both are numbers.
    pub gap: Option<f64>,
    /// The tolerance in words.
    pub tolerance: String,
    /// A statistical test of runs against a published mean ± σ (the `statistical` tolerance):
    /// `excess` is then α minus the smallest p-value.
    pub statistical: bool,
    /// Within tolerance.
    pub within: bool,
    /// Gated (a failure fails validation).
    pub gated: bool,
    /// Exact or analogue comparison (`none` for invariants).
    pub fit: Fit,
    /// On failure: how far beyond the tolerance (unit; for statistical tests in p-value units).
    pub excess: Option<f64>,
    /// Test details (statistics, p-values) and notes (why informational).
    pub detail: String,
    /// Why this tolerance (from the tolerance file).
    pub reason: String,
}

impl Verdict {
    /// Pass, fail or info.
    pub fn outcome(&self) -> Outcome {
        match (self.gated, self.within) {
            (true, true) => Outcome::Pass,
            (true, false) => Outcome::Fail,
            (false, _) => Outcome::Info,
        }
    }
    /// `pass`, `FAIL`, `info: within`, `info: outside`.
    pub fn outcome_label(&self) -> &'static str {
        match (self.outcome(), self.within) {
            (Outcome::Pass, _) => "pass",
            (Outcome::Fail, _) => "FAIL",
            (Outcome::Info, true) => "info: within",
            (Outcome::Info, false) => "info: outside",
        }
    }
    /// One line for terminals and JUnit failure messages.
    pub fn summary(&self) -> String {
        let u = if self.unit == "1" { String::new() } else { format!(" {}", self.unit) };
        let gap = self.gap.map(|g| format!(", gap {g:+.4}{u}")).unwrap_or_default();
        let by = match (self.within, self.excess) {
            (false, Some(e)) if self.statistical => format!(", below α by {e:.3}"),
            (false, Some(e)) => format!(", outside by {e:.4}{u}"),
            _ => String::new(),
        };
        format!(
            "{}: measured {} vs reference {}{gap}; tolerance {}{by}",
            self.outcome_label(),
            self.measured_text,
            self.reference_text,
            self.tolerance
        )
    }
}
