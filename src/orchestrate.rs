//! Running a suite: resolving it into cases, reusing finished run directories, running every
//! case with every engine (an external code once per distinct deck), and measuring the realised
//! restitution of each distinct material table. `ejecta validate` and the campaign commands use
//! it; progress and bed preparation are the caller's.

use crate::bed::Bed;
use crate::case::suite::{CaseSource, Suite};
use crate::case::{Case, CaseError, Engine};
use crate::compare::RunData;
use crate::compare::restitution::RestitutionRow;
use crate::external::{self, calibration};
use crate::progress::Progress;
use crate::rundir::{self, RunError, Status};
use crate::runner::native;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Errors while resolving a suite.
#[derive(Debug, thiserror::Error)]
pub enum SuiteError {
    /// The suite argument names nothing that exists.
    #[error("suite {arg:?}: {} does not exist (give ci, paper, a suite or case file, or a directory)", path.display())]
    Missing {
        /// The argument as given.
        arg: String,
        /// The path it resolved to.
        path: PathBuf,
    },
    /// A file or directory could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// File or directory.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// A file is not valid TOML.
    #[error("{}: {message}", path.display())]
    Toml {
        /// File.
        path: PathBuf,
        /// Parser message.
        message: String,
    },
    /// A case or suite file is invalid.
    #[error(transparent)]
    Case(#[from] CaseError),
}

/// A suite resolved into cases.
#[derive(Clone, Debug)]
pub struct ResolvedSuite {
    /// Suite name (the report directory's default name).
    pub name: String,
    /// What the suite is.
    pub description: String,
    /// Its cases, each once.
    pub cases: Vec<Case>,
    /// Where each case came from (the values its suite set, a case file resolving to it),
    /// parallel to `cases`.
    pub sources: Vec<CaseSource>,
    /// What resolving it decided (cases with the same set-up run once).
    pub notes: Vec<String>,
}

/// Whether a TOML file is a suite (it has a `base`) rather than a case.
pub fn is_suite_file(path: &Path) -> Result<bool, SuiteError> {
    let text = std::fs::read_to_string(path).map_err(|e| SuiteError::Io { path: path.to_path_buf(), source: e })?;
    let t: toml::Table = toml::from_str(&text)
        .map_err(|e| SuiteError::Toml { path: path.to_path_buf(), message: e.message().trim().into() })?;
    Ok(t.contains_key("base"))
}

/// A suite file expanded, or a case file as a suite of one case (its text as the source).
pub fn load_one(path: &Path) -> Result<Suite, SuiteError> {
    if is_suite_file(path)? {
        Ok(Suite::from_file(path)?)
    } else {
        let text = std::fs::read_to_string(path).map_err(|e| SuiteError::Io { path: path.to_path_buf(), source: e })?;
        let c = Case::from_toml(&text, path)?;
        Ok(Suite {
            name: c.name.clone(),
            description: c.description.clone(),
            cases: vec![c],
            sources: vec![CaseSource { set: Vec::new(), text }],
        })
    }
}

/// Hash of a case without its name and description: two names for the same physics.
pub fn physics_hash(c: &Case) -> String {
    let mut c = c.clone();
    c.name.clear();
    c.description.clear();
    c.hash()
}

/// Resolves `arg`: `ci` (`cases/ci/suite.toml`), `paper` (every file in `cases/paper/`), a suite or
/// case file, or a directory of them (cases with the same physics run once).
pub fn resolve_suite(arg: &str) -> Result<ResolvedSuite, SuiteError> {
    let path = match arg {
        "ci" => PathBuf::from("cases/ci/suite.toml"),
        "paper" => PathBuf::from("cases/paper"),
        p => PathBuf::from(p),
    };
    if !path.exists() {
        return Err(SuiteError::Missing { arg: arg.into(), path });
    }
    if path.is_dir() {
        let io = |e| SuiteError::Io { path: path.clone(), source: e };
        let mut files: Vec<PathBuf> = std::fs::read_dir(&path)
            .map_err(io)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        files.sort();
        let mut cases: Vec<Case> = Vec::new();
        let mut sources: Vec<CaseSource> = Vec::new();
        let mut seen: Vec<(String, String)> = Vec::new();
        let mut notes = Vec::new();
        for f in &files {
            let one = load_one(f)?;
            for (c, src) in one.cases.into_iter().zip(one.sources) {
                let h = physics_hash(&c);
                if let Some((_, first)) = seen.iter().find(|(x, _)| *x == h) {
                    notes.push(format!("{} is the same set-up as {first}: run once", c.name));
                    continue;
                }
                seen.push((h, c.name.clone()));
                cases.push(c);
                sources.push(src);
            }
        }
        let name = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| "suite".into());
        return Ok(ResolvedSuite {
            description: format!("every case and suite file in {} ({} files)", path.display(), files.len()),
            name,
            cases,
            sources,
            notes,
        });
    }
    let s = load_one(&path)?;
    Ok(ResolvedSuite {
        name: s.name,
        description: s.description,
        cases: s.cases,
        sources: s.sources,
        notes: Vec::new(),
    })
}

/// A reusable run: result.json of a finished run with the same case hash and bed content hash.
/// A run recorded by another ejecta revision is reused too (paper-scale runs take days); the
/// caller says so.
pub fn reusable(dir: &Path, case: &Case, bed_hash: &str) -> Option<RunData> {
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

/// Progress of a suite: per case, and within a case (the [`Progress`] of its run).
pub trait SuiteProgress: Progress {
    /// Case `k` of `n` (engine included in `label`) starts.
    fn start_case(&mut self, k: usize, n: usize, label: &str);
    /// Case `k` ended, with a one-line summary.
    fn end_case(&mut self, k: usize, summary: &str);
    /// Every case has ended.
    fn finish_suite(&mut self);
}

/// How [`run_all`] runs a suite.
#[derive(Clone, Debug)]
pub struct SuiteOptions {
    /// Root of the run directories (`<runs>/<case>/<engine>/`).
    pub runs: PathBuf,
    /// Bed cache (default: [`crate::bed::cache_dir`]).
    pub beds: Option<PathBuf>,
    /// Threads per native run; ranks/threads per external run (at least 1).
    pub threads: usize,
    /// Run everything again instead of reusing matching run directories.
    pub rerun: bool,
    /// Command line, for the provenance.
    pub command: String,
    /// A request to stop: the native run in progress stops with a checkpoint (status
    /// interrupted), an external code is stopped, and no further case starts.
    pub stop: crate::stop::StopRequest,
}

/// Run key of an external run by engine and deck fingerprint → (case name, run directory).
type DeckRuns = HashMap<(Engine, String), (String, PathBuf)>;

/// Seeds the deck-fingerprint map of [`run_all`] with the external runs that will be reused (same
/// case hash and bed, finished): a case whose deck differs from such a run's only in comments
/// (a native-only option such as `contact.spring_frame` changed, or another name) then reuses it
/// instead of running the code again, whatever the order of the cases. Beds that are not cached
/// are skipped here (never prepared).
fn seed_reusable_external(opts: &SuiteOptions, suite: &ResolvedSuite, engines: &[Engine], ran: &mut DeckRuns) {
    let beds = opts.beds.clone().unwrap_or_else(crate::bed::cache_dir);
    for case in &suite.cases {
        for &engine in engines.iter().filter(|e| e.is_external()) {
            let dir = opts.runs.join(&case.name).join(engine.name());
            let Ok(result) = rundir::read_result(&dir) else { continue };
            if result.status != Status::Ok
                || result.provenance.case_hash != case.hash()
                || result.stop_reason.starts_with("interrupted")
            {
                continue;
            }
            let Ok(Some(bed)) = Bed::load_cached(&beds, &case.bed) else { continue };
            if bed.meta.content_hash != result.provenance.bed_content_hash {
                continue;
            }
            let d = external::DeckOptions { threads: opts.threads.max(1), ..Default::default() };
            if let Ok(deck) = external::deck(engine, case, &bed, &d) {
                ran.entry((engine, external::deck_fingerprint(&deck))).or_insert((case.name.clone(), dir));
            }
        }
    }
}

/// Runs every case of `suite` with every engine, or reuses a matching run directory; `load_bed`
/// fetches or prepares each case's bed. An engine that cannot run a case (missing binary, a case
/// it cannot express) is noted in `notes`, not fatal.
pub fn run_all<E: From<RunError>>(
    opts: &SuiteOptions,
    suite: &ResolvedSuite,
    engines: &[Engine],
    notes: &mut Vec<String>,
    progress: &mut dyn SuiteProgress,
    mut load_bed: impl FnMut(&Case) -> Result<Bed, E>,
) -> Result<Vec<RunData>, E> {
    let mut runs = Vec::new();
    // External runs of this invocation by engine and deck fingerprint: a case whose deck differs
    // from an earlier one only in comments (native-only options, names) reuses that run.
    let mut ran = DeckRuns::default();
    if !opts.rerun {
        seed_reusable_external(opts, suite, engines, &mut ran);
    }
    let n = suite.cases.len() * engines.len();
    let mut k = 0;
    for case in &suite.cases {
        if opts.stop.is_requested() {
            break;
        }
        let bed = load_bed(case)?;
        for &engine in engines {
            if opts.stop.is_requested() {
                break;
            }
            let dir = opts.runs.join(&case.name).join(engine.name());
            progress.start_case(k, n, &format!("{} [{engine}]", case.name));
            let reused = if opts.rerun { None } else { reusable(&dir, case, &bed.meta.content_hash) };
            if let Some(r) = reused {
                progress.end_case(k, &format!("reused {} (same case and bed)", dir.display()));
                if r.result.provenance.git_rev != crate::provenance::GIT_REV {
                    notes.push(format!(
                        "{} [{engine}] reused from {} recorded by ejecta {} (this build: {}); pass --rerun to run it again",
                        case.name,
                        dir.display(),
                        r.result.provenance.git_rev,
                        crate::provenance::GIT_REV
                    ));
                }
                runs.push(r);
            } else {
                let command = opts.command.clone();
                let result = if engine == Engine::Native {
                    let o = native::Options {
                        threads: opts.threads,
                        command,
                        stop: opts.stop.clone(),
                        ..Default::default()
                    };
                    Ok(native::run(case, &bed, &dir, &o, progress)?)
                } else {
                    let ropts = external::RunOptions {
                        deck: external::DeckOptions { threads: opts.threads.max(1), ..Default::default() },
                        wall_limit: external::RunOptions::default().wall_limit,
                        command,
                        stop: opts.stop.clone(),
                        ..Default::default()
                    };
                    external::locate(engine).and_then(|_| external::deck(engine, case, &bed, &ropts.deck)).and_then(
                        |deck| {
                            let key = (engine, external::deck_fingerprint(&deck));
                            if let Some((first, from)) = ran.get(&key).filter(|(_, from)| *from != dir) {
                                notes.push(format!(
                                    "{} [{engine}]: its deck differs from {first}'s only in comments, so {engine} ran \
                                     once for both ({} reused)",
                                    case.name,
                                    from.display()
                                ));
                                return external::execute_from(engine, case, &bed, &deck, &dir, &ropts, from);
                            }
                            let r = external::execute(engine, case, &bed, &deck, &dir, &ropts)?;
                            if r.status == Status::Ok {
                                ran.insert(key, (case.name.clone(), dir.clone()));
                            }
                            Ok(r)
                        },
                    )
                };
                match result {
                    Ok(result) => {
                        let series = rundir::read_series(&dir.join("series.csv")).unwrap_or_default();
                        progress.end_case(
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
                            engine: engine.name().to_string(),
                            result,
                            series,
                            dir,
                            reused: false,
                        });
                    }
                    Err(e) => {
                        // A missing binary or a case the code cannot express: said, not fatal.
                        progress.end_case(k, &format!("skipped: {e}"));
                        notes.push(format!("{} [{engine}] not run: {e}", case.name));
                    }
                }
            }
            k += 1;
        }
    }
    progress.finish_suite();
    Ok(runs)
}

/// Realised head-on restitution per engine and material pair (binary-collision calibration at the
/// impact speed) for each distinct material table of the suite; calibration runs go under
/// `<runs_dir>/calibration/<case>/`.
pub fn restitution(
    suite: &ResolvedSuite,
    engines: &[Engine],
    runs_dir: &Path,
    notes: &mut Vec<String>,
) -> Vec<RestitutionRow> {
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
            match calibration::calibrate(case, &[e.name()], &dir, Duration::from_secs(300)) {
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The default suite resolves from its short name; a missing suite is named in the error; a
    /// directory holding the same case twice under two names runs it once and says so.
    #[test]
    fn suites_resolve_and_duplicates_run_once() {
        let ci = resolve_suite("ci").expect("the CI suite");
        assert!(ci.cases.len() >= 2, "{} cases", ci.cases.len());
        let err = resolve_suite("no/such/suite.toml").unwrap_err().to_string();
        assert!(err.contains("no/such/suite.toml") && err.contains("does not exist"), "{err}");

        let tmp = tempfile::tempdir().unwrap();
        let text = std::fs::read_to_string("cases/ci/cone90-ps2.toml").unwrap();
        std::fs::write(tmp.path().join("a.toml"), &text).unwrap();
        let renamed = text.replacen("name = \"", "name = \"renamed-", 1);
        assert_ne!(renamed, text, "the case file has a name");
        std::fs::write(tmp.path().join("b.toml"), renamed).unwrap();
        let dir = resolve_suite(tmp.path().to_str().unwrap()).unwrap();
        assert_eq!(dir.cases.len(), 1);
        assert!(dir.notes.iter().any(|n| n.contains("same set-up") && n.contains("run once")), "{:?}", dir.notes);
    }

    /// A run directory is reused only for the same case and bed.
    #[test]
    fn a_run_is_reused_only_for_the_same_case_and_bed() {
        let tmp = tempfile::tempdir().unwrap();
        let case = Case::from_file(Path::new("cases/ci/cone90-ps2.toml")).unwrap();
        let provenance = rundir::Provenance {
            engine: "native".into(),
            engine_version: "test".into(),
            ejecta_version: crate::provenance::VERSION.into(),
            git_rev: crate::provenance::GIT_REV.into(),
            case_hash: case.hash(),
            bed_recipe_hash: case.bed.hash(),
            bed_content_hash: "bed-a".into(),
            threads: 1,
            started_utc: String::new(),
            command: String::new(),
            resumed: false,
        };
        let mut r = rundir::failed_result(&case, "test", provenance, 0.0);
        r.status = Status::Ok;
        r.stop_reason = "max_time".into();
        rundir::write_result(tmp.path(), &r).unwrap();
        rundir::write_series(&tmp.path().join("series.csv"), &[]).unwrap();
        assert!(reusable(tmp.path(), &case, "bed-a").is_some());
        assert!(reusable(tmp.path(), &case, "bed-b").is_none(), "another bed");
        let mut other = case.clone();
        other.impact_speed *= 1.01;
        assert!(reusable(tmp.path(), &other, "bed-a").is_none(), "another case");
    }
}
