//! The validation report: `DIR/index.html` (self-contained: inline CSS, no scripts, no external
//! resources), every figure as PNG and SVG next to it ([`plots`]), `verdicts.json`, the JUnit
//! XML with one test case per verdict ([`junit`]), and `summary.md`, the table of the published
//! values compared like for like ([`summary_table`]).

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
        plot("history", plots::history(dir, inp))?,
        plot("crater", plots::crater(dir, inp))?,
        plot("ejecta", plots::ejecta(dir, inp))?,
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
    write_bytes(&dir.join("summary.md"), summary_table(inp).as_bytes())?;
    Ok(figs)
}

/// The paper table (`summary.md`): one row per published value the runs are compared with like
/// for like (category paper, exact fit), with the reference, the native engine's value and
/// LIGGGHTS', the gap (native − reference) and the verdicts. Rows that hold several runs (a
/// per-run check over a campaign) give the range of the runs' values and gaps and count the
/// verdicts; a statistical test of a sample is one row. Members not done are listed below it.
pub fn summary_table(inp: &ReportInput) -> String {
    use crate::compare::reference::Fit;
    use crate::compare::{Category, fmt_num};
    use std::fmt::Write;
    let exact: Vec<&crate::compare::Verdict> =
        inp.evaluation.verdicts.iter().filter(|v| v.category == Category::Paper && v.fit == Fit::Exact).collect();
    let mut keys: Vec<(&str, &str)> = Vec::new();
    for v in &exact {
        if !keys.contains(&(v.check.as_str(), v.reference_id.as_str())) {
            keys.push((&v.check, &v.reference_id));
        }
    }
    let unit = |v: &crate::compare::Verdict| if v.unit == "1" { String::new() } else { format!(" {}", v.unit) };
    // The value of one engine's verdicts of a row, in words.
    let values = |vs: &[&&crate::compare::Verdict]| -> String {
        match vs {
            [] => "—".into(),
            [v] => v.measured_text.clone(),
            many => {
                let xs: Vec<f64> = many.iter().filter_map(|v| v.measured).collect();
                if xs.len() < many.len() {
                    return format!("{} runs", many.len());
                }
                let lo = xs.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                let span = if lo == hi { fmt_num(lo) } else { format!("{}–{}", fmt_num(lo), fmt_num(hi)) };
                format!("{span}{} ({} runs)", unit(many[0]), many.len())
            }
        }
    };
    let gaps = |vs: &[&&crate::compare::Verdict]| -> String {
        let g: Vec<f64> = vs.iter().filter_map(|v| v.gap).collect();
        match g.as_slice() {
            [] => "—".into(),
            [x] => format!("{:+.3}{}", x, unit(vs[0])),
            xs => {
                let lo = xs.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                if lo == hi {
                    format!("{:+.3}{}", lo, unit(vs[0]))
                } else {
                    format!("{:+.3} to {:+.3}{}", lo, hi, unit(vs[0]))
                }
            }
        }
    };
    let outcomes = |vs: &[&&crate::compare::Verdict]| -> String {
        let mut counts: Vec<(&str, usize)> = Vec::new();
        for v in vs {
            match counts.iter_mut().find(|(l, _)| *l == v.outcome_label()) {
                Some((_, n)) => *n += 1,
                None => counts.push((v.outcome_label(), 1)),
            }
        }
        match counts.as_slice() {
            [] => "—".into(),
            [(l, _)] if vs.len() == 1 => l.to_string(),
            cs => cs.iter().map(|(l, n)| format!("{n} {l}")).collect::<Vec<_>>().join(", "),
        }
    };
    let mut s = String::new();
    let _ = writeln!(s, "| quantity (check) | reference | native | LIGGGHTS | gap, native − reference | verdict |");
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for (check, id) in keys {
        let of = |engine: &str| -> Vec<&&crate::compare::Verdict> {
            exact.iter().filter(|v| v.check == check && v.reference_id == id && v.engine == engine).collect()
        };
        let (native, lig) = (of("native"), of("liggghts"));
        let first = native.first().or(lig.first()).expect("a row has a verdict");
        let mut verdict = outcomes(&native);
        if !lig.is_empty() {
            verdict = format!("native {verdict}; LIGGGHTS {}", outcomes(&lig));
        }
        let cell = |t: String| t.replace('|', "\\|");
        let _ = writeln!(
            s,
            "| {} (`{}`, `{}`) | {} | {} | {} | {} | {} |",
            cell(first.quantity.clone()),
            check,
            id,
            cell(first.reference_text.clone()),
            cell(values(&native)),
            cell(values(&lig)),
            cell(gaps(&native)),
            cell(verdict)
        );
    }
    if !inp.pending.is_empty() {
        let _ = writeln!(s, "\nNot done, not compared ({}):", inp.pending.len());
        for p in &inp.pending {
            let _ = writeln!(s, "- `{}` [{}]: {}", p.case.name, p.engine, p.state);
        }
    }
    s
}
