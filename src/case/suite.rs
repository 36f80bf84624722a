//! Suites: a base case and axes of values for dotted keys, expanded as a Cartesian product, plus
//! explicit extra cases. Used for the paper's 70-run matrix, Table 2, the impact scatter and the
//! microgravity run.
//!
//! ```toml
//! version = 1
//! name = "paper-matrix"
//! base = "base-5mm.toml"          # a case file, relative to the suite file
//! [[axis]]
//! key = "material.preset"
//! values = ["PS1", "PS2", "PS3", "PS4", "PS5"]
//! [[axis]]
//! key = "projectile.preset"
//! values = ["sphere15", "cone90"]
//! [[case]]                        # extra single cases: overrides of the base
//! name = "microgravity"
//! set = { gravity = 9.81e-6, "run.max_time" = 15.0 }
//! ```

use super::{Case, CaseError};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A suite file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuiteFile {
    /// Must be 1.
    pub version: u32,
    /// Suite name.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Base case file, relative to the suite file.
    pub base: PathBuf,
    /// Axes of the product.
    #[serde(default)]
    pub axis: Vec<Axis>,
    /// Extra cases.
    #[serde(default)]
    pub case: Vec<Extra>,
    /// Expand the product (default true); false keeps only the extra cases.
    #[serde(default = "yes")]
    pub product: bool,
}

fn yes() -> bool {
    true
}

/// One axis: a dotted key and its values.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// Dotted key into the case file, e.g. `material.preset`.
    pub key: String,
    /// Values taken by the key.
    pub values: Vec<toml::Value>,
    /// Short labels for case names (default: the values).
    #[serde(default)]
    pub labels: Vec<String>,
}

/// One explicit case of the suite.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Extra {
    /// Case name.
    pub name: String,
    /// Dotted keys and their values.
    #[serde(default)]
    pub set: toml::Table,
}

/// A suite expanded into resolved cases.
#[derive(Clone, Debug)]
pub struct Suite {
    /// Suite name.
    pub name: String,
    /// Description.
    pub description: String,
    /// Cases in expansion order.
    pub cases: Vec<Case>,
    /// Where each case came from, parallel to `cases`.
    pub sources: Vec<CaseSource>,
}

/// Where a resolved case came from: the values the suite set on its base, and a case file that
/// resolves to exactly this case (so a child process given the file computes the same hash).
#[derive(Clone, Debug, PartialEq)]
pub struct CaseSource {
    /// Dotted keys the suite set on its base and their values, in order: the axis values of a
    /// product case (in axis order), or the `set` table of an extra case; empty for a case file.
    pub set: Vec<(String, toml::Value)>,
    /// TOML text of a case file (name included) that [`Case::from_toml`] resolves to the case.
    pub text: String,
}

/// Dotted keys set on a base case and their values.
type Settings = Vec<(String, toml::Value)>;

fn set_dotted(root: &mut toml::Table, key: &str, value: toml::Value) -> Result<(), String> {
    let mut parts: Vec<&str> = key.split('.').collect();
    let last = parts.pop().ok_or_else(|| "empty key".to_string())?;
    let mut t = root;
    for p in parts {
        let entry = t.entry(p.to_string()).or_insert_with(|| toml::Value::Table(toml::Table::new()));
        t = entry.as_table_mut().ok_or_else(|| format!("key {key}: {p} is not a table"))?;
    }
    t.insert(last.to_string(), value);
    Ok(())
}

fn label(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

impl Suite {
    /// Reads and expands a suite file.
    pub fn from_file(path: &Path) -> Result<Suite, CaseError> {
        let text = std::fs::read_to_string(path).map_err(|e| CaseError::Io { path: path.to_path_buf(), source: e })?;
        let sf: SuiteFile = toml::from_str(&text)
            .map_err(|e| CaseError::Parse { path: path.to_path_buf(), message: super::toml_message(&text, &e) })?;
        let invalid = |m: String| CaseError::Invalid { path: path.to_path_buf(), message: m };
        if sf.version != 1 {
            return Err(invalid(format!("version must be 1, got {}", sf.version)));
        }
        let base_path = path.parent().unwrap_or(Path::new(".")).join(&sf.base);
        let base_text =
            std::fs::read_to_string(&base_path).map_err(|e| CaseError::Io { path: base_path.clone(), source: e })?;
        let base: toml::Table = toml::from_str(&base_text)
            .map_err(|e| CaseError::Parse { path: base_path.clone(), message: super::toml_message(&base_text, &e) })?;

        // (name, case table, the keys set on the base)
        let mut tables: Vec<(String, toml::Table, Settings)> = Vec::new();
        if sf.product && !sf.axis.is_empty() {
            let mut combos: Vec<(Vec<String>, toml::Table, Settings)> = vec![(vec![], base.clone(), vec![])];
            for ax in &sf.axis {
                if !ax.labels.is_empty() && ax.labels.len() != ax.values.len() {
                    return Err(invalid(format!(
                        "axis {}: {} labels for {} values",
                        ax.key,
                        ax.labels.len(),
                        ax.values.len()
                    )));
                }
                let mut next = Vec::new();
                for (names, t, set) in &combos {
                    for (k, v) in ax.values.iter().enumerate() {
                        let mut t2 = t.clone();
                        set_dotted(&mut t2, &ax.key, v.clone()).map_err(invalid)?;
                        let mut n2 = names.clone();
                        n2.push(ax.labels.get(k).cloned().unwrap_or_else(|| label(v)));
                        let mut s2 = set.clone();
                        s2.push((ax.key.clone(), v.clone()));
                        next.push((n2, t2, s2));
                    }
                }
                combos = next;
            }
            for (names, t, set) in combos {
                tables.push((format!("{}-{}", sf.name, names.join("-")), t, set));
            }
        }
        for e in &sf.case {
            let mut t = base.clone();
            for (k, v) in &e.set {
                set_dotted(&mut t, k, v.clone()).map_err(invalid)?;
            }
            tables.push((e.name.clone(), t, e.set.iter().map(|(k, v)| (k.clone(), v.clone())).collect()));
        }
        let mut cases = Vec::new();
        let mut sources = Vec::new();
        for (name, mut t, set) in tables {
            let name = name.replace(['/', ' '], "_");
            t.insert("name".into(), toml::Value::String(name.clone()));
            let text = toml::to_string(&t).map_err(|e| invalid(e.to_string()))?;
            let case_path =
                path.with_file_name(format!("{}#{}", path.file_name().unwrap_or_default().to_string_lossy(), name));
            cases.push(Case::from_toml(&text, &case_path)?);
            sources.push(CaseSource { set, text });
        }
        Ok(Suite { name: sf.name, description: sf.description, cases, sources })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every case of the paper's suites and case files: its JSON (a run directory's case.json)
    /// reads back to the same case hash (serde_json parses floats exactly with its
    /// `float_roundtrip` feature), so a resumed run reports the hash of the case it was started
    /// with; and each suite case's source text resolves to the case itself.
    #[test]
    fn case_json_and_sources_resolve_to_the_same_hash() {
        let mut n = 0;
        for entry in std::fs::read_dir("cases/paper").unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "toml") {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let cases = if text.lines().any(|l| l.starts_with("base = ")) {
                let s = Suite::from_file(&path).unwrap();
                assert_eq!(s.sources.len(), s.cases.len());
                for (c, src) in s.cases.iter().zip(&s.sources) {
                    assert_eq!(Case::from_toml(&src.text, &path).unwrap().hash(), c.hash(), "{}", c.name);
                }
                s.cases
            } else {
                vec![Case::from_file(&path).unwrap()]
            };
            for c in cases {
                let back: Case = serde_json::from_str(&serde_json::to_string_pretty(&c).unwrap()).unwrap();
                assert_eq!(back.hash(), c.hash(), "{}", c.name);
                n += 1;
            }
        }
        assert!(n > 70, "{n} cases");
    }
}
