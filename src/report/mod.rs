//! The validation report: `DIR/index.html` (self-contained: inline CSS, no scripts, no external
//! resources), every figure as PNG and SVG next to it ([`plots`]), `verdicts.json`, and the JUnit
//! XML with one test case per verdict ([`junit`]).

pub mod html;
pub mod junit;
pub mod plots;

use crate::compare::reference::ReferenceSet;
use crate::compare::{Evaluation, RunData};
use std::path::{Path, PathBuf};

/// Errors writing a report.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A file could not be written.
    #[error("cannot write {path}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// A figure could not be drawn.
    #[error("figure {figure}: {message}")]
    Plot {
        /// Figure stem.
        figure: String,
        /// What failed.
        message: String,
    },
    /// The JUnit XML could not be serialised.
    #[error("JUnit XML: {0}")]
    Junit(String),
}

pub use crate::compare::restitution::RestitutionRow;

/// Everything a report shows.
pub struct ReportInput<'a> {
    /// Suite name.
    pub suite: String,
    /// Suite description.
    pub description: String,
    /// Command line that produced it.
    pub command: String,
    /// Engines requested.
    pub engines: Vec<String>,
    /// The runs.
    pub runs: &'a [RunData],
    /// Verdicts and coverage.
    pub evaluation: &'a Evaluation,
    /// The references loaded.
    pub references: &'a ReferenceSet,
    /// Path of the tolerance file.
    pub tolerances_path: String,
    /// Notes (missing engines, missing cross-code records, merged duplicates).
    pub notes: Vec<String>,
    /// Realised restitution measured by the native engine (other engines' rows are references).
    pub restitution: Vec<RestitutionRow>,
    /// Wall time of the whole validation (s).
    pub wall_time_s: f64,
    /// When it was generated (UTC).
    pub generated_utc: String,
    /// Campaign members without a result (not done), drawn as such in the ejected-mass figure.
    pub pending: Vec<Pending>,
}

/// A campaign member that has no result yet or failed: drawn in its bar's place with its state,
/// never as a zero.
#[derive(Clone, Debug)]
pub struct Pending {
    /// The member's resolved case.
    pub case: crate::case::Case,
    /// Engine name.
    pub engine: String,
    /// Its state (`pending`, `running`, `interrupted`, `failed`).
    pub state: String,
}

/// The native rows plus every other engine's realised restitution among the references (recorded
/// in `reference/cross-code/` or measured by this validation).
pub fn restitution_rows(inp: &ReportInput) -> Vec<RestitutionRow> {
    let mut rows = inp.restitution.clone();
    rows.extend(crate::compare::restitution::recorded_rows(inp.references));
    rows
}

fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    crate::atomic::write(path, bytes).map_err(|e| ReportError::Io { path: path.to_path_buf(), source: e })
}

/// Writes the report into `dir`: figures, index.html, verdicts.json and junit.xml. Returns the
/// figures drawn.
pub fn write(dir: &Path, inp: &ReportInput) -> Result<Vec<plots::Figure>, ReportError> {
    std::fs::create_dir_all(dir).map_err(|e| ReportError::Io { path: dir.to_path_buf(), source: e })?;
    // Old figures of runs no longer in the suite would linger: remove generated files first.
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let n = e.file_name().to_string_lossy().to_string();
            if n.starts_with("fig-") && (n.ends_with(".png") || n.ends_with(".svg")) {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }
    plots::register_font();
    let plot = |name: &str, r: Result<plots::Figure, String>| {
        r.map_err(|m| ReportError::Plot { figure: name.to_string(), message: m })
    };
    let mut figs = vec![
        plot("ejected-mass", plots::ejected_mass(dir, inp))?,
        plot("depth", plots::depth(dir, inp))?,
        plot("sweeps", plots::sweeps(dir, inp))?,
        plot("parity", plots::parity(dir, inp))?,
    ];
    if let Some(f) = plots::scatter(dir, inp).transpose() {
        figs.push(plot("scatter", f)?);
    }
    for (k, run) in inp.runs.iter().enumerate() {
        let stem = format!("fig-bed-{k:02}-{}-{}", run.case.name, run.engine);
        figs.push(plot(&stem, plots::bed_section(dir, run, &stem))?);
    }
    figs.push(plot("restitution", plots::restitution(dir, inp))?);
    let page = html::page(inp, &figs);
    write_bytes(&dir.join("index.html"), page.as_bytes())?;
    let json = serde_json::to_string_pretty(inp.evaluation).expect("verdicts serialise");
    write_bytes(&dir.join("verdicts.json"), json.as_bytes())?;
    write_bytes(&dir.join("junit.xml"), junit::xml(inp)?.as_bytes())?;
    Ok(figs)
}
