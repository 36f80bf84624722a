//! `ejecta validate [SUITE] [--engines native,...] [--report DIR] [--junit FILE] [--json]`: runs a
//! suite (or reuses run directories whose case, bed and code match), compares every run against
//! the references under the tolerances, writes the HTML report and JUnit XML, and exits 0 when
//! every gate passes, 1 when one fails, 2 on an input or usage error.

use super::{InputError, Outcome};
use anyhow::{Context, anyhow};
use ejecta::case::Engine;
use ejecta::compare::reference::ReferenceSet;
use ejecta::compare::tolerance::read_tolerances;
use ejecta::compare::{self, Outcome as VOutcome};
use ejecta::orchestrate::{self, SuiteProgress};
use ejecta::progress::Progress;
use ejecta::report::{self, ReportInput};
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Suite: `ci` (default), `paper`, a suite file, a case file, or a directory of them.
    #[arg(value_name = "SUITE")]
    suite: Option<String>,
    /// Same as the positional SUITE.
    #[arg(long = "suite", value_name = "SUITE", conflicts_with = "suite")]
    suite_flag: Option<String>,
    /// Engines to run or collect, comma-separated.
    #[arg(long, default_value = "native", value_delimiter = ',')]
    engines: Vec<String>,
    /// Report directory (default reports/<suite>).
    #[arg(long)]
    report: Option<PathBuf>,
    /// Also write the JUnit XML here (it is always written as DIR/junit.xml).
    #[arg(long)]
    junit: Option<PathBuf>,
    /// Print the verdicts as JSON on stdout instead of the table.
    #[arg(long)]
    json: bool,
    /// Root of the run directories (runs/<case>/<engine>/).
    #[arg(long, default_value = "runs")]
    runs: PathBuf,
    #[command(flatten)]
    comparison: ComparisonArgs,
    /// Write the results of the non-native engines of this validation as a cross-code reference
    /// file (e.g. reference/cross-code/ci.toml) for later validations to compare with.
    #[arg(long, value_name = "FILE")]
    record_cross_code: Option<PathBuf>,
    /// Run every case again even if a run directory with the same case and bed hashes exists.
    #[arg(long)]
    rerun: bool,
    /// Threads per native run (0 = all cores).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Bed cache directory (default: $EJECTA_BED_DIR or ./beds).
    #[arg(long)]
    beds: Option<PathBuf>,
    /// No progress output.
    #[arg(long)]
    quiet: bool,
}

/// Progress across cases (an overall bar) and within the current case.
struct SuiteBar {
    multi: Option<MultiProgress>,
    overall: Option<ProgressBar>,
    current: Option<ProgressBar>,
    last_line: Instant,
    quiet: bool,
    label: String,
}

impl SuiteBar {
    fn new(n: usize, quiet: bool) -> Self {
        let tty = std::io::stderr().is_terminal() && !quiet;
        let (multi, overall) = if tty {
            let m = MultiProgress::new();
            let o = m.add(ProgressBar::new(n as u64));
            o.set_style(
                ProgressStyle::with_template("validate [{bar:30}] {pos}/{len} cases  {wide_msg} ({elapsed})")
                    .expect("template")
                    .progress_chars("=> "),
            );
            (Some(m), Some(o))
        } else {
            (None, None)
        };
        Self {
            multi,
            overall,
            current: None,
            last_line: Instant::now() - Duration::from_secs(60),
            quiet,
            label: String::new(),
        }
    }
}

impl SuiteProgress for SuiteBar {
    fn start_case(&mut self, k: usize, n: usize, label: &str) {
        self.label = label.to_string();
        if let Some(o) = &self.overall {
            o.set_position(k as u64);
            o.set_message(label.to_string());
        } else if !self.quiet {
            eprintln!("[validate] case {}/{n}: {label}", k + 1);
        }
    }
    fn end_case(&mut self, k: usize, summary: &str) {
        if let Some(c) = self.current.take() {
            c.finish_and_clear();
        }
        if let Some(o) = &self.overall {
            o.set_position(k as u64 + 1);
            o.println(format!("  {}: {summary}", self.label));
        } else if !self.quiet {
            eprintln!("[validate] {}: {summary}", self.label);
        }
    }
    fn finish_suite(&mut self) {
        if let Some(o) = self.overall.take() {
            o.finish_and_clear();
        }
    }
}

impl Progress for SuiteBar {
    fn update(&mut self, stage: &str, done: f64, total: f64, msg: &str) {
        if self.quiet {
            return;
        }
        if let Some(m) = &self.multi {
            let c = self.current.get_or_insert_with(|| {
                let b = m.add(ProgressBar::new(1_000_000));
                b.set_style(
                    ProgressStyle::with_template("{prefix:>9} [{bar:30}] {wide_msg}")
                        .expect("template")
                        .progress_chars("=> "),
                );
                b
            });
            c.set_prefix(stage.to_string());
            c.set_position(((done / total).clamp(0.0, 1.0) * 1e6) as u64);
            c.set_message(format!("t = {done:.4} / {total} s  {msg}"));
        } else if self.last_line.elapsed() > Duration::from_secs(15) {
            eprintln!("[{stage}] {}: t = {done:.4} / {total} s  {msg}", self.label);
            self.last_line = Instant::now();
        }
    }
    fn finish(&mut self, _stage: &str, _summary: &str) {}
}

/// What the runs are compared with: the tolerances and the reference files (`validate`, `collect`).
#[derive(clap::Args)]
pub struct ComparisonArgs {
    /// Tolerance file.
    #[arg(long, default_value = "reference/tolerances.toml")]
    pub tolerances: PathBuf,
    /// Directory with the paper's reference file and cross-code/ records.
    #[arg(long, default_value = "reference")]
    pub references: PathBuf,
    /// Extra reference files (e.g. your own lab measurements); repeatable.
    #[arg(long = "reference", value_name = "FILE")]
    pub extra_references: Vec<PathBuf>,
}

/// The references of a comparison: the paper's (`DIR/schwartz2014.toml`), the recorded
/// cross-code values (`DIR/cross-code/`, their count returned) and `extra` files.
pub(super) fn references(dir: &Path, extra: &[PathBuf]) -> Result<(ReferenceSet, usize), InputError> {
    let mut refs = ReferenceSet::default();
    let paper = dir.join("schwartz2014.toml");
    if paper.exists() {
        refs.add_file(&paper)?;
    } else {
        refs.notes.push(format!("{} not found: no paper references", paper.display()));
    }
    let n_cross = refs.add_dir(&dir.join("cross-code"), "cross-code values")?;
    for f in extra {
        refs.add_file(f)?;
    }
    Ok((refs, n_cross))
}

/// The note saying why no cross-code gate was evaluated, if none was.
pub(super) fn cross_code_note(evaluation: &compare::Evaluation, n_cross: usize) -> Option<String> {
    if evaluation.verdicts.iter().any(|v| v.category == compare::Category::CrossCode) {
        return None;
    }
    Some(if n_cross == 0 {
        "cross-code gates were not evaluated: there are no recorded LIGGGHTS/YADE results (reference/cross-code/ is empty; record them with --engines native,liggghts,yade --record-cross-code FILE)".into()
    } else {
        format!(
            "cross-code gates were not evaluated: none of the {n_cross} files in reference/cross-code/ records a case of this suite"
        )
    })
}

/// The verdict table, failures and closing lines validate and collect print.
pub(super) fn print_verdicts(evaluation: &compare::Evaluation, notes: &[String]) {
    println!("{:<8} {:<64} {:>26} {:>30} {:>18}", "outcome", "verdict", "measured", "reference", "tolerance");
    for v in &evaluation.verdicts {
        println!(
            "{:<8} {:<64} {:>26} {:>30} {:>18}",
            match v.outcome() {
                VOutcome::Pass => "pass",
                VOutcome::Fail => "FAIL",
                VOutcome::Info => "info",
            },
            trunc(&v.name, 64),
            trunc(&v.measured_text, 26),
            trunc(&v.reference_text, 30),
            trunc(&v.tolerance, 18)
        );
    }
    for v in evaluation.failures() {
        println!("FAILED {}\n  {}\n  reason: {}", v.name, v.summary(), v.reason);
    }
    for n in notes {
        println!("note: {n}");
    }
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let t0 = Instant::now();
    let suite_arg = a.suite.clone().or(a.suite_flag.clone()).unwrap_or_else(|| "ci".into());
    let mut engines: Vec<Engine> = Vec::new();
    for name in &a.engines {
        let Some(e) = Engine::from_name(name) else {
            let known: Vec<&str> = Engine::ALL.iter().map(|e| e.name()).collect();
            return Err(anyhow!("--engines: unknown engine {name:?}; known: {}", known.join(", ")).into());
        };
        if !engines.contains(&e) {
            engines.push(e);
        }
    }
    // Inputs first, so a bad file fails before anything runs.
    let suite = orchestrate::resolve_suite(&suite_arg)?;
    if suite.cases.is_empty() {
        return Err(anyhow!("suite {suite_arg:?} has no cases").into());
    }
    let tolerances = read_tolerances(&a.comparison.tolerances)?;
    let (mut refs, n_cross) = references(&a.comparison.references, &a.comparison.extra_references)?;
    let mut notes: Vec<String> = suite.notes.clone();
    notes.extend(refs.notes.iter().cloned());
    let report_dir = a.report.clone().unwrap_or_else(|| PathBuf::from("reports").join(&suite.name));

    // A signal stops the run in progress (a native one with its checkpoint, an external code at
    // once) and the validation, without a report.
    let stop = super::signals::install(
        None,
        "stopping the current run; validate then exits without a report (again to exit at once)",
    )?;
    let opts = orchestrate::SuiteOptions {
        runs: a.runs.clone(),
        beds: a.beds.clone(),
        threads: a.threads,
        rerun: a.rerun,
        command: std::env::args().collect::<Vec<_>>().join(" "),
        stop: stop.clone(),
    };
    let mut bar = SuiteBar::new(suite.cases.len() * engines.len(), a.quiet);
    let runs =
        orchestrate::run_all(&opts, &suite, &engines, &mut notes, &mut bar, |case| {
            match super::run::load_bed(case, None, a.beds.as_deref(), a.threads, a.quiet, &stop)? {
                Ok(bed) => Ok(bed),
                Err(_) => Err(InputError(anyhow!("the preparation of the bed of {} was stopped", case.name))),
            }
        });
    if let Some(cause) = stop.requested() {
        eprintln!("validate stopped by {}: no report written", ejecta::stop::describe_cause(cause));
        return Ok(Outcome::Stopped(super::signals::exit_code(cause)));
    }
    let runs = runs?;
    let mut restitution = orchestrate::restitution(&suite, &engines, &a.runs, &mut notes);
    // Other engines run in this validation are compared with the native runs like recorded values.
    let mut live = compare::records_from_runs(&runs, 400);
    let mut rest_records = compare::restitution::records(
        &restitution,
        &format!("measured {} by ejecta {}", ejecta::provenance::utc_now(), ejecta::provenance::GIT_REV),
    );
    for r in &mut rest_records {
        // The version the engine reported in this validation's runs.
        r.engine_version = runs
            .iter()
            .find(|x| Some(&x.engine) == r.engine.as_ref())
            .map(|x| x.result.provenance.engine_version.clone());
    }
    live.extend(rest_records);
    restitution.retain(|r| r.engine == "native");
    if !live.is_empty() {
        if let Some(f) = &a.record_cross_code {
            let mut engines_run: Vec<String> =
                runs.iter().filter(|r| r.engine != "native").map(|r| r.engine.clone()).collect();
            engines_run.sort();
            engines_run.dedup();
            let text = compare::record_file(
                &format!("cross-code-{}", suite.name),
                &format!("Results of {} on suite {}, recorded by ejecta validate", engines_run.join(", "), suite.name),
                live.clone(),
            );
            std::fs::write(f, text).with_context(|| format!("cannot write {}", f.display()))?;
            notes.push(format!("cross-code records written to {}", f.display()));
        }
        refs.add_entries("this validation", "results of the other engines run by this validation", live);
        notes
            .push("other engines of this validation are compared with the native runs under the xcode.* checks".into());
    } else if a.record_cross_code.is_some() {
        return Err(anyhow!("--record-cross-code: no run of an engine other than native finished ok").into());
    }
    let mut evaluation = compare::evaluate(&runs, &refs, &tolerances);
    let rv = compare::restitution::verdicts(&restitution, &refs, &suite.cases, &tolerances);
    compare::restitution::cover(&mut evaluation, &refs, &rv);
    evaluation.verdicts.extend(rv);
    notes.extend(cross_code_note(&evaluation, n_cross));
    let mut seen_notes = std::collections::HashSet::new();
    notes.retain(|n| seen_notes.insert(n.clone()));
    let wall = t0.elapsed().as_secs_f64();
    let input = ReportInput {
        suite: suite.name.clone(),
        description: suite.description.clone(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        engines: engines.iter().map(|e| e.name().to_string()).collect(),
        runs: &runs,
        evaluation: &evaluation,
        references: &refs,
        tolerances_path: a.comparison.tolerances.display().to_string(),
        notes: notes.clone(),
        restitution,
        wall_time_s: wall,
        generated_utc: ejecta::provenance::utc_now(),
        pending: Vec::new(),
    };
    report::write(&report_dir, &input)?;
    if let Some(j) = &a.junit {
        std::fs::write(j, report::junit::xml(&input)?).with_context(|| format!("cannot write {}", j.display()))?;
    }

    let (pass, fail, info) = evaluation.counts();
    if a.json {
        println!("{}", serde_json::to_string_pretty(&evaluation)?);
    } else {
        print_verdicts(&evaluation, &notes);
        let reused = runs.iter().filter(|r| r.reused).count();
        println!("runs: {} run, {reused} reused (same case and bed)", runs.len() - reused);
        println!("report: {}", report_dir.join("index.html").display());
        println!("{pass} gates passed, {fail} failed, {info} informational ({:.0} s)", wall);
    }
    Ok(if fail == 0 { Outcome::Ok } else { Outcome::Failed })
}

fn trunc(s: &str, n: usize) -> String {
    if s.chars().count() <= n { s.to_string() } else { s.chars().take(n - 1).collect::<String>() + "…" }
}
