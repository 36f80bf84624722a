//! Tolerances: which comparisons gate, how wide they are and why (`reference/tolerances.toml`).
//!
//! A `[[check]]` applies one [`Tolerance`] to every reference entry it selects (by id glob, kind and
//! quantity). An `[[invariant]]` is a physics or sanity bound that needs no reference (status,
//! overlap, energy budget, packing range). Every check and invariant states its `reason`; a
//! tolerance without a reason is rejected.

use super::reference::{CompareError, Kind, Quantity, glob};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// How a measured value is compared with its reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Tolerance {
    /// |measured − reference| ≤ tol, in the quantity's unit.
    Absolute {
        /// Tolerance (quantity unit).
        tol: f64,
    },
    /// |measured − reference| ≤ tol · |reference|.
    Relative {
        /// Tolerance (dimensionless fraction).
        tol: f64,
    },
    /// |measured − reference| ≤ k σ, σ the reference's stated 1σ uncertainty.
    Sigma {
        /// Number of standard deviations (dimensionless).
        k: f64,
    },
    /// The runs matching the reference (e.g. the 9 impact points) against its mean ± σ (n):
    /// Welch's t-test on the means and an F-test on the variances (one run: a t prediction test);
    /// fails when a p-value is below `alpha`.
    Statistical {
        /// Significance level (dimensionless).
        alpha: f64,
    },
    /// The value lies inside the reference range, widened by `slack` on both sides (quantity unit).
    Range {
        /// Widening (quantity unit).
        #[serde(default)]
        slack: f64,
    },
    /// The ordering or trend holds; violations up to `margin` (quantity unit) are forgiven, and for
    /// `no_effect` the spread may be at most `margin`.
    Ordering {
        /// Margin (quantity unit).
        margin: f64,
    },
    /// The run's time series stays within ±(abs + rel·|reference|) of the reference series over the
    /// reference's time span.
    Band {
        /// Absolute half-width (quantity unit).
        abs: f64,
        /// Relative half-width (dimensionless).
        #[serde(default)]
        rel: f64,
    },
}

impl Tolerance {
    /// Short display, e.g. `±2.5 mm`, `≤ 2σ`, `p ≥ 0.05`.
    pub fn display(&self, unit: &str) -> String {
        let u = if unit == "1" { String::new() } else { format!(" {unit}") };
        match self {
            Tolerance::Absolute { tol } => format!("±{tol}{u}"),
            Tolerance::Relative { tol } => format!("±{}%", tol * 100.0),
            Tolerance::Sigma { k } => format!("≤ {k}σ"),
            Tolerance::Statistical { alpha } => format!("p ≥ {alpha}"),
            Tolerance::Range { slack } if *slack == 0.0 => "inside range".into(),
            Tolerance::Range { slack } => format!("inside range ±{slack}{u}"),
            Tolerance::Ordering { margin } => format!("margin {margin}{u}"),
            Tolerance::Band { abs, rel } if *rel == 0.0 => format!("band ±{abs}{u}"),
            Tolerance::Band { abs, rel } => format!("band ±({abs}{u} + {}%)", rel * 100.0),
        }
    }
    fn validate(&self) -> Result<(), String> {
        let pos = |name: &str, v: f64, zero: bool| {
            if v.is_finite() && (v > 0.0 || (zero && v == 0.0)) {
                Ok(())
            } else {
                Err(format!("{name} must be {}, got {v}", if zero { "zero or positive" } else { "positive" }))
            }
        };
        match self {
            Tolerance::Absolute { tol } | Tolerance::Relative { tol } => pos("tol", *tol, true),
            Tolerance::Sigma { k } => pos("k", *k, true),
            Tolerance::Statistical { alpha } => {
                if *alpha > 0.0 && *alpha < 1.0 {
                    Ok(())
                } else {
                    Err(format!("alpha must be in (0, 1), got {alpha}"))
                }
            }
            Tolerance::Range { slack } => pos("slack", *slack, true),
            Tolerance::Ordering { margin } => pos("margin", *margin, true),
            Tolerance::Band { abs, rel } => pos("abs", *abs, true).and(pos("rel", *rel, true)),
        }
    }
}

/// What to do with runs that match an entry only as an analogue (another bed or k_n).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Analogues {
    /// Compare and report, never gate (default).
    #[default]
    Info,
    /// Do not compare.
    Skip,
}

/// One comparison rule.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Check {
    /// Identifier, used in verdict names and JUnit test names.
    pub id: String,
    /// Reference ids it applies to (globs with `*`). Default: all.
    #[serde(default = "all")]
    pub references: Vec<String>,
    /// Only entries of these kinds. Default: any.
    #[serde(default)]
    pub kinds: Vec<Kind>,
    /// Only entries of these quantities. Default: any.
    #[serde(default)]
    pub quantities: Vec<Quantity>,
    /// The tolerance.
    pub tolerance: Tolerance,
    /// A failure of an exact (like-for-like) comparison fails validation.
    pub gate: bool,
    /// Analogue runs: `info` (default) or `skip`.
    #[serde(default)]
    pub analogues: Analogues,
    /// Why this tolerance (required).
    pub reason: String,
}

fn all() -> Vec<String> {
    vec!["*".into()]
}

impl Check {
    /// Whether the check applies to an entry.
    pub fn selects(&self, r: &super::reference::Reference) -> bool {
        self.references.iter().any(|g| glob(g, &r.id))
            && (self.kinds.is_empty() || self.kinds.contains(&r.kind))
            && (self.quantities.is_empty() || self.quantities.contains(&r.quantity))
    }
}

/// A physics or sanity bound checked on every run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum InvariantKind {
    /// status = ok (no divergence, no engine failure).
    StatusOk,
    /// The run ended because every grain's fate was decided, not at `run.max_time`.
    FateDecided,
    /// The ejected mass changed by at most `max_change` × its final value over the last `window`
    /// fraction of the simulated time (it is final, or no longer drifting, when the run ends).
    EjectedSettled {
        /// Trailing fraction of the simulated time examined (dimensionless, 0–1).
        window: f64,
        /// Largest allowed change, fraction of the final ejected mass (dimensionless).
        max_change: f64,
    },
    /// 0 < final depth ≤ maximum depth.
    DepthOrder,
    /// min ≤ core packing fraction ≤ max (the core region keeps 3 grain diameters from the wall,
    /// the floor and the surface, so wall layering does not bias it).
    PackingRange {
        /// Lower bound (dimensionless).
        min: f64,
        /// Upper bound (dimensionless).
        max: f64,
    },
    /// Largest overlap ≤ `percent` of the smaller radius.
    MaxOverlap {
        /// Bound (percent).
        percent: f64,
    },
    /// Largest overlap ≤ `factor` × the overlap of a grain struck head-on by the rigid projectile
    /// at the impact speed, v √(m_grain / k_n), as a fraction of the grain radius (the stiffness
    /// utility's design overlap, S14 §4).
    OverlapDesign {
        /// Multiple of the design overlap (dimensionless).
        factor: f64,
    },
    /// Grain kinetic energy never exceeds what the impact and gravity can supply: the projectile's
    /// kinetic energy plus the potential energy it and the ejected grains released, times
    /// (1 + margin).
    EnergyBudget {
        /// Relative margin (dimensionless).
        margin: f64,
    },
    /// Ejected mass ≥ `min_g` and at most the bed's mass.
    EjectedBounds {
        /// Lower bound (g).
        min_g: f64,
    },
}

/// One invariant rule: `id`, `gate`, `reason` and the [`InvariantKind`]'s `type` and fields, in
/// one table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Invariant {
    /// Identifier.
    pub id: String,
    /// What is checked.
    #[serde(flatten)]
    pub kind: InvariantKind,
    /// A failure fails validation.
    pub gate: bool,
    /// Why (required).
    pub reason: String,
}

/// The tolerance file.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ToleranceFile {
    /// Format version; must be 1.
    pub version: u32,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Comparison rules.
    #[serde(default, rename = "check")]
    pub checks: Vec<Check>,
    /// Invariants.
    #[serde(default, rename = "invariant")]
    pub invariants: Vec<Invariant>,
}

/// Reads and validates a tolerance file.
pub fn read_tolerances(path: &Path) -> Result<ToleranceFile, CompareError> {
    let text = std::fs::read_to_string(path).map_err(|e| CompareError::Io { path: path.to_path_buf(), source: e })?;
    parse_tolerances(&text, path)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    version: u32,
    #[serde(default)]
    description: String,
    /// Another tolerance file (path relative to this one) whose rules this file starts from.
    #[serde(default)]
    base: Option<String>,
    /// Ids of the base file's rules to leave out.
    #[serde(default)]
    drop: Vec<String>,
    #[serde(default)]
    check: Vec<Check>,
    #[serde(default)]
    invariant: Vec<toml::Table>,
}

/// Parses and validates tolerance-file text.
pub fn parse_tolerances(text: &str, path: &Path) -> Result<ToleranceFile, CompareError> {
    let raw: RawFile = toml::from_str(text)
        .map_err(|e| CompareError::Parse { path: path.to_path_buf(), message: crate::case::toml_message(text, &e) })?;
    let invalid = |m: String| CompareError::Invalid { path: path.to_path_buf(), message: m };
    let mut invariants = Vec::new();
    for (k, mut t) in raw.invariant.into_iter().enumerate() {
        let mut take = |key: &str| t.remove(key);
        let id = match take("id") {
            Some(toml::Value::String(s)) => s,
            _ => return Err(invalid(format!("invariant #{}: id (a string) is missing", k + 1))),
        };
        let gate = match take("gate") {
            Some(toml::Value::Boolean(b)) => b,
            _ => return Err(invalid(format!("invariant {id}: gate (true or false) is missing"))),
        };
        let reason = match take("reason") {
            Some(toml::Value::String(s)) => s,
            _ => return Err(invalid(format!("invariant {id}: reason (a string) is missing"))),
        };
        let given: Vec<String> = t.keys().cloned().collect();
        let kind: InvariantKind = toml::Value::Table(t)
            .try_into()
            .map_err(|e: toml::de::Error| invalid(format!("invariant {id}: {}", e.message().trim())))?;
        // Unit variants of an internally tagged enum ignore extra keys: check them here.
        let known = toml::Value::try_from(&kind)
            .ok()
            .and_then(|v| v.as_table().map(|t| t.keys().cloned().collect::<Vec<_>>()))
            .unwrap_or_default();
        if let Some(k) = given.iter().find(|k| !known.contains(k)) {
            return Err(invalid(format!("invariant {id}: unknown field `{k}`")));
        }
        invariants.push(Invariant { id, kind, gate, reason });
    }
    let mut f = ToleranceFile { version: raw.version, description: raw.description, checks: raw.check, invariants };
    if f.version != 1 {
        return Err(invalid(format!("version must be 1, got {}", f.version)));
    }
    if let Some(base) = &raw.base {
        let base_path = path.parent().unwrap_or(Path::new(".")).join(base);
        if base_path == path {
            return Err(invalid("base names the file itself".into()));
        }
        let mut b = read_tolerances(&base_path)?;
        for id in &raw.drop {
            let n = b.checks.len() + b.invariants.len();
            b.checks.retain(|c| c.id != *id);
            b.invariants.retain(|i| i.id != *id);
            if b.checks.len() + b.invariants.len() == n {
                return Err(invalid(format!("drop: {id:?} is not a rule of the base file {}", base_path.display())));
            }
        }
        b.checks.append(&mut f.checks);
        b.invariants.append(&mut f.invariants);
        f.checks = b.checks;
        f.invariants = b.invariants;
    } else if !raw.drop.is_empty() {
        return Err(invalid("drop needs a base file".into()));
    }
    let mut ids = std::collections::HashSet::new();
    for c in &f.checks {
        if !ids.insert(c.id.clone()) {
            return Err(invalid(format!("check id {:?} is repeated", c.id)));
        }
        if c.reason.trim().is_empty() {
            return Err(invalid(format!("check {}: reason must say why this tolerance", c.id)));
        }
        c.tolerance.validate().map_err(|m| invalid(format!("check {}: {m}", c.id)))?;
    }
    for i in &f.invariants {
        if !ids.insert(i.id.clone()) {
            return Err(invalid(format!("invariant id {:?} is repeated", i.id)));
        }
        if i.reason.trim().is_empty() {
            return Err(invalid(format!("invariant {}: reason must say why this bound", i.id)));
        }
    }
    Ok(f)
}

#[cfg(test)]
mod base_tests {
    use super::read_tolerances;

    #[test]
    fn a_tolerance_file_can_start_from_a_base_and_drop_rules() {
        let dir = tempfile::tempdir().unwrap();
        let base = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/reference/tolerances.toml")).unwrap();
        std::fs::write(dir.path().join("tolerances.toml"), base).unwrap();
        let full = read_tolerances(&dir.path().join("tolerances.toml")).unwrap();
        let child = dir.path().join("child.toml");
        std::fs::write(&child, "version = 1\nbase = \"tolerances.toml\"\ndrop = [\"ejecta.settled\"]\n").unwrap();
        let t = read_tolerances(&child).unwrap();
        assert_eq!(t.invariants.len() + 1, full.invariants.len());
        assert_eq!(t.checks.len(), full.checks.len());
        assert!(t.invariants.iter().all(|i| i.id != "ejecta.settled"));
        std::fs::write(&child, "version = 1\nbase = \"tolerances.toml\"\ndrop = [\"no.such.rule\"]\n").unwrap();
        let e = read_tolerances(&child).unwrap_err().to_string();
        assert!(e.contains("\"no.such.rule\" is not a rule of the base file"), "{e}");
    }

    /// The committed tolerance files for suites cut before the ejecta settle (the live cross-code
    /// CI suite, the diagnostic suites) load and keep every rule of the default file but the two
    /// that need a finished run.
    #[test]
    fn the_cut_suite_tolerance_files_drop_only_the_settling_rules() {
        let dir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/reference"));
        let full = read_tolerances(&dir.join("tolerances.toml")).unwrap();
        for f in ["tolerances-xcode.toml", "tolerances-diagnostics.toml"] {
            let t = read_tolerances(&dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
            assert_eq!(t.checks.len(), full.checks.len(), "{f}");
            let mut dropped: Vec<&str> = full
                .invariants
                .iter()
                .filter(|i| !t.invariants.iter().any(|k| k.id == i.id))
                .map(|i| i.id.as_str())
                .collect();
            dropped.sort();
            assert_eq!(dropped, ["ejecta.settled", "run.fate-decided"], "{f}");
        }
    }
}
