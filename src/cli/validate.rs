//! `ejecta validate [SUITE] [--engines native,...] [--report DIR] [--junit FILE] [--json]`: runs a
//! suite (or reuses run directories whose case, bed and code match), compares every run against
//! the references under the tolerances, writes the HTML report and JUnit XML, and exits 0 when
//! every gate passes, 1 when one fails, 2 on an input or usage error.

use super::{InputError, Outcome};
use anyhow::{Context, anyhow, bail};
use ejecta::bed::Bed;
use ejecta::case::Case;
use ejecta::case::suite::Suite;
use ejecta::compare::reference::ReferenceSet;
use ejecta::compare::tolerance::read_tolerances;
use ejecta::compare::{self, Outcome as VOutcome, RunData};
use ejecta::external::{self, Engine, calibration};
use ejecta::progress::Progress;
use ejecta::report::{self, ReportInput, RestitutionRow};
use ejecta::rundir;
use ejecta::runner::native;
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Engines ejecta drives (LIGGGHTS and YADE when their binaries are installed).
const KNOWN_ENGINES: [&str; 3] = ["native", "liggghts", "yade"];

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
    /// Tolerance file.
    #[arg(long, default_value = "reference/tolerances.toml")]
    tolerances: PathBuf,
    /// Directory with the paper's reference file and cross-code/ records.
    #[arg(long, default_value = "reference")]
    references: PathBuf,
    /// Extra reference files (e.g. your own lab measurements); repeatable.
    #[arg(long = "reference", value_name = "FILE")]
    extra_references: Vec<PathBuf>,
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

/// A suite resolved into cases.
struct Resolved {
    name: String,
    description: String,
    cases: Vec<Case>,
    notes: Vec<String>,
}

fn is_suite_file(path: &Path) -> anyhow::Result<bool> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let t: toml::Table = toml::from_str(&text).map_err(|e| anyhow!("{}: {}", path.display(), e.message().trim()))?;
    Ok(t.contains_key("base"))
}

fn load_one(path: &Path) -> anyhow::Result<(String, String, Vec<Case>)> {
    if is_suite_file(path)? {
        let s = Suite::from_file(path)?;
        Ok((s.name, s.description, s.cases))
    } else {
        let c = Case::from_file(path)?;
        Ok((c.name.clone(), c.description.clone(), vec![c]))
    }
}

/// Hash of a case without its name and description: two names for the same physics.
fn physics_hash(c: &Case) -> String {
    let mut c = c.clone();
    c.name.clear();
    c.description.clear();
    c.hash()
}

fn resolve_suite(arg: &str) -> anyhow::Result<Resolved> {
    let path = match arg {
        "ci" => PathBuf::from("cases/ci/suite.toml"),
        "paper" => PathBuf::from("cases/paper"),
        p => PathBuf::from(p),
    };
    if !path.exists() {
        bail!(
            "suite {arg:?}: {} does not exist (give ci, paper, a suite or case file, or a directory)",
            path.display()
        );
    }
    if path.is_dir() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(&path)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        files.sort();
        let mut cases: Vec<Case> = Vec::new();
        let mut seen: Vec<(String, String)> = Vec::new();
        let mut notes = Vec::new();
        for f in &files {
            let (_, _, cs) = load_one(f)?;
            for c in cs {
                let h = physics_hash(&c);
                if let Some((_, first)) = seen.iter().find(|(x, _)| *x == h) {
                    notes.push(format!("{} is the same set-up as {first}: run once", c.name));
                    continue;
                }
                seen.push((h, c.name.clone()));
                cases.push(c);
            }
        }
        let name = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| "suite".into());
        return Ok(Resolved {
            description: format!("every case and suite file in {} ({} files)", path.display(), files.len()),
            name,
            cases,
            notes,
        });
    }
    let (name, description, cases) = load_one(&path)?;
    Ok(Resolved { name, description, cases, notes: Vec::new() })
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
    fn finish(&mut self) {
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

/// A reusable run: result.json of a finished run with the same case hash and bed content hash.
/// A run recorded by another ejecta revision is reused too (paper-scale runs take days), and the
/// report says so; `--rerun` runs everything again.
fn reusable(dir: &Path, case: &Case, bed_hash: &str) -> Option<RunData> {
    let result = rundir::read_result(dir).ok()?;
    let p = &result.provenance;
    if p.case_hash != case.hash() || p.bed_content_hash != bed_hash {
        return None;
    }
    if result.stop_reason.starts_with("interrupted") {
        return None;
    }
    let series = rundir::read_series(&dir.join("series.csv")).ok()?;
    Some(RunData { case: case.clone(), engine: p.engine.clone(), result, series, dir: dir.to_path_buf(), reused: true })
}

/// Seeds the deck-fingerprint map of [`run_all`] with the external runs that will be reused (same
/// case hash and bed, finished): a case whose deck differs from such a run's only in comments
/// (a native-only option such as `contact.spring_frame` changed, or another name) then reuses it
/// instead of running the code again, whatever the order of the cases. Beds that are not cached
/// are skipped here (never prepared).
fn seed_reusable_external(
    a: &Args,
    suite: &Resolved,
    engines: &[String],
    ran: &mut std::collections::HashMap<(String, String), (String, PathBuf)>,
) {
    let beds = a.beds.clone().unwrap_or_else(ejecta::bed::cache_dir);
    for case in &suite.cases {
        for engine in engines.iter().filter(|e| e.as_str() != "native") {
            let dir = a.runs.join(&case.name).join(engine);
            let Ok(result) = rundir::read_result(&dir) else { continue };
            if result.status != ejecta::rundir::Status::Ok
                || result.provenance.case_hash != case.hash()
                || result.stop_reason.starts_with("interrupted")
            {
                continue;
            }
            let (Some(e), Ok(Some(bed))) = (Engine::from_name(engine), Bed::load_cached(&beds, &case.bed)) else {
                continue;
            };
            if bed.meta.content_hash != result.provenance.bed_content_hash {
                continue;
            }
            let opts = external::DeckOptions { threads: a.threads.max(1), ..Default::default() };
            if let Ok(deck) = external::deck(e, case, &bed, &opts) {
                ran.entry((engine.clone(), external::deck_fingerprint(&deck))).or_insert((case.name.clone(), dir));
            }
        }
    }
}

/// Runs every case with every engine (or reuses a matching run directory).
fn run_all(
    a: &Args,
    suite: &Resolved,
    engines: &[String],
    notes: &mut Vec<String>,
) -> Result<Vec<RunData>, InputError> {
    let mut runs = Vec::new();
    // External runs of this invocation by engine and deck fingerprint: a case whose deck differs
    // from an earlier one only in comments (native-only options, names) reuses that run.
    let mut ran: std::collections::HashMap<(String, String), (String, PathBuf)> = Default::default();
    if !a.rerun {
        seed_reusable_external(a, suite, engines, &mut ran);
    }
    let n = suite.cases.len() * engines.len();
    let mut bar = SuiteBar::new(n, a.quiet);
    let mut k = 0;
    for case in &suite.cases {
        let bed = match super::run::load_bed(case, None, a.beds.as_deref(), a.threads, a.quiet, &Default::default())? {
            Ok(b) => b,
            Err(_) => unreachable!("validate sets neither a wall limit nor a stop request"),
        };
        for engine in engines {
            let dir = a.runs.join(&case.name).join(engine);
            bar.start_case(k, n, &format!("{} [{engine}]", case.name));
            let reused = if a.rerun { None } else { reusable(&dir, case, &bed.meta.content_hash) };
            if let Some(r) = reused {
                bar.end_case(k, &format!("reused {} (same case and bed)", dir.display()));
                if r.result.provenance.git_rev != ejecta::provenance::GIT_REV {
                    notes.push(format!(
                        "{} [{engine}] reused from {} recorded by ejecta {} (this build: {}); pass --rerun to run it again",
                        case.name,
                        dir.display(),
                        r.result.provenance.git_rev,
                        ejecta::provenance::GIT_REV
                    ));
                }
                runs.push(r);
            } else {
                let command = std::env::args().collect::<Vec<_>>().join(" ");
                let result = if engine == "native" {
                    let opts = native::Options { threads: a.threads, command, ..Default::default() };
                    Ok(native::run(case, &bed, &dir, &opts, &mut bar)?)
                } else {
                    let e = Engine::from_name(engine).expect("validated engine name");
                    let ropts = external::RunOptions {
                        deck: external::DeckOptions { threads: a.threads.max(1), ..Default::default() },
                        wall_limit: external::RunOptions::default().wall_limit,
                        command,
                    };
                    external::locate(e).and_then(|_| external::deck(e, case, &bed, &ropts.deck)).and_then(|deck| {
                        let key = (engine.clone(), external::deck_fingerprint(&deck));
                        if let Some((first, from)) = ran.get(&key).filter(|(_, from)| *from != dir) {
                            notes.push(format!(
                                "{} [{engine}]: its deck differs from {first}'s only in comments, so {engine} ran \
                                 once for both ({} reused)",
                                case.name,
                                from.display()
                            ));
                            return external::execute_from(e, case, &bed, &deck, &dir, &ropts, from);
                        }
                        let r = external::execute(e, case, &bed, &deck, &dir, &ropts)?;
                        if r.status == ejecta::rundir::Status::Ok {
                            ran.insert(key, (case.name.clone(), dir.clone()));
                        }
                        Ok(r)
                    })
                };
                match result {
                    Ok(result) => {
                        let series = rundir::read_series(&dir.join("series.csv")).unwrap_or_default();
                        bar.end_case(
                            k,
                            &format!(
                                "{:?}, {}: ejected {:.3} g, final depth {:.2} mm, {:.0} s",
                                result.status,
                                result.stop_reason,
                                result.ejected_mass_g,
                                result.penetration_depth_mm_final,
                                result.wall_time_s
                            ),
                        );
                        runs.push(RunData {
                            case: case.clone(),
                            engine: engine.clone(),
                            result,
                            series,
                            dir,
                            reused: false,
                        });
                    }
                    Err(e) => {
                        // A missing binary or a case the code cannot express: said, not fatal.
                        bar.end_case(k, &format!("skipped: {e}"));
                        notes.push(format!("{} [{engine}] not run: {e}", case.name));
                    }
                }
            }
            k += 1;
        }
    }
    bar.finish();
    Ok(runs)
}

/// Realised head-on restitution per engine and material pair (binary-collision calibration at the
/// impact speed) for each distinct material table of the suite.
fn restitution(suite: &Resolved, engines: &[String], runs_dir: &Path, notes: &mut Vec<String>) -> Vec<RestitutionRow> {
    let mut rows = Vec::new();
    let mut seen: Vec<String> = Vec::new();
    for case in &suite.cases {
        // Tensile clipping changes the realised ε_n of every engine that follows the case's
        // convention, so cases that differ only in it are calibrated apart.
        let key = format!("{:?}|{}|{}|{}", case.materials, case.kn, case.h, case.options.clip_tensile);
        if seen.contains(&key) {
            continue;
        }
        seen.push(key);
        for e in engines {
            let dir = runs_dir.join("calibration").join(&case.name);
            match calibration::calibrate(case, &[e.as_str()], &dir, Duration::from_secs(300)) {
                Ok(cal) => rows.extend(cal.into_iter().map(|r| RestitutionRow {
                    engine: r.engine.clone(),
                    case: case.name.clone(),
                    pair: r.pair.label().to_string(),
                    nominal: r.nominal,
                    realised: r.realised,
                    source: format!("binary collision at {} m/s with the constants of {}", r.speed, case.name),
                })),
                Err(err) => notes.push(format!("realised restitution of {e} not measured: {err}")),
            }
        }
    }
    rows
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let t0 = Instant::now();
    let suite_arg = a.suite.clone().or(a.suite_flag.clone()).unwrap_or_else(|| "ci".into());
    for e in &a.engines {
        if !KNOWN_ENGINES.contains(&e.as_str()) {
            return Err(anyhow!("--engines: unknown engine {e:?}; known: {}", KNOWN_ENGINES.join(", ")).into());
        }
    }
    let mut engines: Vec<String> = Vec::new();
    for e in &a.engines {
        if !engines.contains(e) {
            engines.push(e.clone());
        }
    }
    // Inputs first, so a bad file fails before anything runs.
    let suite = resolve_suite(&suite_arg)?;
    if suite.cases.is_empty() {
        return Err(anyhow!("suite {suite_arg:?} has no cases").into());
    }
    let tolerances = read_tolerances(&a.tolerances)?;
    let mut refs = ReferenceSet::default();
    let paper = a.references.join("schwartz2014.toml");
    if paper.exists() {
        refs.add_file(&paper)?;
    } else {
        refs.notes.push(format!("{} not found: no paper references", paper.display()));
    }
    let n_cross = refs.add_dir(&a.references.join("cross-code"), "cross-code values")?;
    for f in &a.extra_references {
        refs.add_file(f)?;
    }
    let mut notes: Vec<String> = suite.notes.clone();
    notes.extend(refs.notes.iter().cloned());
    let report_dir = a.report.clone().unwrap_or_else(|| PathBuf::from("reports").join(&suite.name));

    let runs = run_all(&a, &suite, &engines, &mut notes)?;
    let mut restitution = restitution(&suite, &engines, &a.runs, &mut notes);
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
    if !evaluation.verdicts.iter().any(|v| v.category == compare::Category::CrossCode) {
        notes.push(if n_cross == 0 {
            "cross-code gates were not evaluated: there are no recorded LIGGGHTS/YADE results (reference/cross-code/ is empty; record them with --engines native,liggghts,yade --record-cross-code FILE)".into()
        } else {
            format!("cross-code gates were not evaluated: none of the {n_cross} files in reference/cross-code/ records a case of this suite")
        });
    }
    let mut seen_notes = std::collections::HashSet::new();
    notes.retain(|n| seen_notes.insert(n.clone()));
    let wall = t0.elapsed().as_secs_f64();
    let input = ReportInput {
        suite: suite.name.clone(),
        description: suite.description.clone(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        engines: engines.clone(),
        runs: &runs,
        evaluation: &evaluation,
        references: &refs,
        tolerances_path: a.tolerances.display().to_string(),
        notes: notes.clone(),
        restitution,
        wall_time_s: wall,
        generated_utc: ejecta::provenance::utc_now(),
    };
    report::write(&report_dir, &input)?;
    if let Some(j) = &a.junit {
        std::fs::write(j, report::junit::xml(&input)?).with_context(|| format!("cannot write {}", j.display()))?;
    }

    let (pass, fail, info) = evaluation.counts();
    if a.json {
        println!("{}", serde_json::to_string_pretty(&evaluation)?);
    } else {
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
        for n in &notes {
            println!("note: {n}");
        }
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
