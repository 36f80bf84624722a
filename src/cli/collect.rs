//! `ejecta collect DIR... [--report DIR2]`: gathers every member's result.json of each campaign
//! DIR into `DIR/results.csv` (axis values first, then the state and every metric, units in the
//! column names; members not done have their state and empty metrics), compares the finished
//! members of all the campaigns together with the references under the tolerances as `ejecta
//! validate` does, and writes one validate-style report (default `DIR/report` for one campaign;
//! `--report` is required for several), with its junit.xml and the paper table `summary.md`.
//! Exits 1 if a gate fails.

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
    /// Campaign directories (as given to `ejecta sweep --campaign`), collected into one report.
    #[arg(value_name = "DIR", required = true, num_args = 1..)]
    dirs: Vec<PathBuf>,
    /// Report directory (default DIR/report; required with several campaigns).
    #[arg(long)]
    report: Option<PathBuf>,
    #[command(flatten)]
    comparison: super::validate::ComparisonArgs,
    /// Leave out the binary-collision calibration of the realised restitution (runs under the
    /// first DIR's calibration/).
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
    let report_dir = match (&a.report, a.dirs.as_slice()) {
        (Some(r), _) => r.clone(),
        (None, [one]) => one.join("report"),
        (None, _) => {
            return Err(InputError(anyhow!(
                "{} campaign directories are collected into one report: give its directory with --report",
                a.dirs.len()
            )));
        }
    };
    let gathered = results::gather(&a.dirs).map_err(|e| anyhow!(e))?;
    let mut notes: Vec<String> = refs.notes.clone();
    let mut unfinished: Vec<String> = Vec::new();
    let mut members = 0;
    for (dir, c) in &gathered.campaigns {
        let csv = results::write_csv(dir, c).map_err(|e| anyhow!(e))?;
        println!("results: {} ({} members, {} done)", csv.display(), c.states.len(), c.runs.len());
        members += c.states.len();
        unfinished.extend(c.states.iter().filter(|(_, s)| *s != State::Done).map(|(id, s)| format!("{id} ({s})")));
    }
    if !unfinished.is_empty() {
        notes.push(format!(
            "{} of {} members are not done and are not compared: {}",
            unfinished.len(),
            members,
            unfinished.join(", ")
        ));
    }
    notes.extend(gathered.duplicates.iter().cloned());
    let runs = gathered.runs;
    let pending: Vec<report::Pending> = gathered
        .pending
        .into_iter()
        .map(|u| report::Pending { case: u.case, engine: u.engine, state: u.state.name().to_string() })
        .collect();
    let manifests: Vec<&ejecta::campaign::Manifest> = gathered.campaigns.iter().map(|(_, c)| &c.manifest).collect();
    let m = manifests[0];
    let cases: Vec<_> = runs.iter().map(|r| r.case.clone()).collect();
    let mut evaluation = compare::evaluate(&runs, &refs, &tolerances);
    let mut restitution = Vec::new();
    let suite_name = manifests.iter().map(|m| m.suite.as_str()).collect::<Vec<_>>().join(" + ");
    if !a.no_restitution && manifests.iter().any(|m| m.engine == Engine::Native.name()) && !cases.is_empty() {
        let suite = ResolvedSuite {
            name: suite_name.clone(),
            description: m.description.clone(),
            cases: cases.clone(),
            sources: Vec::new(),
            notes: Vec::new(),
        };
        restitution = orchestrate::restitution(&suite, &[Engine::Native], &a.dirs[0], &mut notes);
        restitution.retain(|r| r.engine == "native");
        let rv = compare::restitution::verdicts(&restitution, &refs, &cases, &tolerances);
        compare::restitution::cover(&mut evaluation, &refs, &rv);
        evaluation.verdicts.extend(rv);
    }
    notes.extend(cross_code_note(&evaluation, n_cross));
    let mut seen = std::collections::HashSet::new();
    notes.retain(|n| seen.insert(n.clone()));
    let description = gathered
        .campaigns
        .iter()
        .map(|(dir, c)| format!("campaign {} of {}: {}", dir.display(), c.manifest.source, c.manifest.description))
        .collect::<Vec<_>>()
        .join("; ");
    let mut engines: Vec<String> = Vec::new();
    for m in &manifests {
        if !engines.contains(&m.engine) {
            engines.push(m.engine.clone());
        }
    }
    let input = ReportInput {
        suite: suite_name,
        description,
        command: std::env::args().collect::<Vec<_>>().join(" "),
        engines,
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
    println!("report: {}", report_dir.join("index.html").display());
    println!("{pass} gates passed, {fail} failed, {info} informational");
    Ok(if fail == 0 { Outcome::Ok } else { Outcome::Failed })
}
