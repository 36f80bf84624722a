//! `ejecta collect DIR [--report DIR2]`: gathers every member's result.json of the campaign in
//! DIR into `DIR/results.csv` (axis values first, then the state and every metric, units in the
//! column names; members not done have their state and empty metrics), compares the finished
//! members with the references under the tolerances as `ejecta validate` does, and writes the
//! validate-style report (default `DIR/report`, with its junit.xml). Exits 1 if a gate fails.

use super::validate::{cross_code_note, print_verdicts, references};
use super::{InputError, Outcome};
use anyhow::anyhow;
use ejecta::campaign::{State, results};
use ejecta::case::Engine;
use ejecta::compare;
use ejecta::compare::tolerance::read_tolerances;
use ejecta::orchestrate::{self, ResolvedSuite};
use ejecta::report::{self, ReportInput};
use std::path::PathBuf;
use std::time::Instant;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Campaign directory (as given to `ejecta sweep --campaign`).
    #[arg(value_name = "DIR")]
    dir: PathBuf,
    /// Report directory (default DIR/report).
    #[arg(long)]
    report: Option<PathBuf>,
    #[command(flatten)]
    comparison: super::validate::ComparisonArgs,
    /// Leave out the binary-collision calibration of the realised restitution (runs under
    /// DIR/calibration/).
    #[arg(long)]
    no_restitution: bool,
    /// Print only results.csv's path and the counts, not the verdicts.
    #[arg(long)]
    quiet: bool,
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let t0 = Instant::now();
    let tolerances = read_tolerances(&a.comparison.tolerances)?;
    let (refs, n_cross) = references(&a.comparison.references, &a.comparison.extra_references)?;
    let collected = results::collect(&a.dir).map_err(|e| anyhow!(e))?;
    let csv = results::write_csv(&a.dir, &collected).map_err(|e| anyhow!(e))?;
    let m = &collected.manifest;
    let mut notes: Vec<String> = refs.notes.clone();
    let unfinished: Vec<String> =
        collected.states.iter().filter(|(_, s)| *s != State::Done).map(|(id, s)| format!("{id} ({s})")).collect();
    if !unfinished.is_empty() {
        notes.push(format!(
            "{} of {} members are not done and are not compared: {}",
            unfinished.len(),
            collected.states.len(),
            unfinished.join(", ")
        ));
    }
    let runs = collected.runs;
    let pending: Vec<report::Pending> = collected
        .pending
        .into_iter()
        .map(|u| report::Pending { case: u.case, engine: u.engine, state: u.state.name().to_string() })
        .collect();
    let cases: Vec<_> = runs.iter().map(|r| r.case.clone()).collect();
    let mut evaluation = compare::evaluate(&runs, &refs, &tolerances);
    let mut restitution = Vec::new();
    if !a.no_restitution && m.engine == Engine::Native.name() && !cases.is_empty() {
        let suite = ResolvedSuite {
            name: m.suite.clone(),
            description: m.description.clone(),
            cases: cases.clone(),
            sources: Vec::new(),
            notes: Vec::new(),
        };
        restitution = orchestrate::restitution(&suite, &[Engine::Native], &a.dir, &mut notes);
        restitution.retain(|r| r.engine == "native");
        let rv = compare::restitution::verdicts(&restitution, &refs, &cases, &tolerances);
        compare::restitution::cover(&mut evaluation, &refs, &rv);
        evaluation.verdicts.extend(rv);
    }
    notes.extend(cross_code_note(&evaluation, n_cross));
    let mut seen = std::collections::HashSet::new();
    notes.retain(|n| seen.insert(n.clone()));
    let report_dir = a.report.clone().unwrap_or_else(|| a.dir.join("report"));
    let input = ReportInput {
        suite: m.suite.clone(),
        description: format!("campaign {} of {}: {}", a.dir.display(), m.source, m.description),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        engines: vec![m.engine.clone()],
        runs: &runs,
        evaluation: &evaluation,
        references: &refs,
        tolerances_path: a.comparison.tolerances.display().to_string(),
        notes: notes.clone(),
        restitution,
        wall_time_s: t0.elapsed().as_secs_f64(),
        generated_utc: ejecta::provenance::utc_now(),
        pending,
    };
    report::write(&report_dir, &input)?;
    let (pass, fail, info) = evaluation.counts();
    if !a.quiet {
        print_verdicts(&evaluation, &notes);
    }
    println!("results: {} ({} members, {} done)", csv.display(), collected.states.len(), runs.len());
    println!("report: {}", report_dir.join("index.html").display());
    println!("{pass} gates passed, {fail} failed, {info} informational");
    Ok(if fail == 0 { Outcome::Ok } else { Outcome::Failed })
}
