//! Campaigns: a suite expanded into members, each run once in its own run directory under one
//! campaign directory and tracked by a manifest, so that a sweep of tens of runs can be started,
//! stopped, resumed and collected (`ejecta sweep`, `ejecta status`, `ejecta collect`).
//!
//! ```text
//! DIR/
//!   manifest.json          members: id, axis values, hashes, engine, state, job id
//!   cases/<id>.toml        each member's case file, what `ejecta run` is given
//!   runs/<id>/<engine>/    each member's run directory (result.json, series.csv, checkpoint.bin)
//!   logs/<id>.log          the output of each member's `ejecta run` processes
//!   slurm/                 the batch scripts of `--executor slurm`
//!   results.csv, report/   written by `ejecta collect`
//! ```
//!
//! A member's id is its case name (unique within a suite). The run directories, not the
//! manifest, are the truth about a run: a member is done when its result.json has status ok and
//! the member's case hash; the manifest records what the sweep did (state, job id, attempts).
//! Opening a campaign again with a suite whose case under an existing id changed is refused
//! ([`CampaignError::Changed`]).

pub mod local;
pub mod results;
pub mod slurm;

use crate::bed::Bed;
use crate::case::{Case, Engine};
use crate::orchestrate::{ResolvedSuite, SuiteError};
use crate::rundir::{self, RunError, RunResult, Status};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::fs::File;
use std::path::{Path, PathBuf};

/// Format of manifest.json.
pub const FORMAT: u32 = 1;

/// File name of the manifest in a campaign directory.
pub const MANIFEST: &str = "manifest.json";

/// Errors of the campaign commands.
#[derive(Debug, thiserror::Error)]
pub enum CampaignError {
    /// The suite could not be resolved.
    #[error(transparent)]
    Suite(#[from] SuiteError),
    /// A file or directory could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// File or directory.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// A campaign file is not what it should be.
    #[error("{}: {message}", path.display())]
    Format {
        /// File.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The directory holds no campaign.
    #[error("{} is not a campaign directory: it has no {MANIFEST} (start one with `ejecta sweep SUITE --campaign DIR`)", dir.display())]
    NoManifest {
        /// The directory.
        dir: PathBuf,
    },
    /// Members whose case changed since the campaign recorded them.
    #[error("the case of {} changed since the campaign recorded it, so its results would no longer be its own: {}; give the changed cases new names (ids) or use another campaign directory", plural(.0.len()), .0.iter().map(|c| format!("member {} (manifest case hash {}, now {})", c.id, c.recorded, c.now)).collect::<Vec<_>>().join("; "))]
    Changed(Vec<Changed>),
    /// Two cases of the suite have the same name.
    #[error("two cases of the suite are both named {0:?}: member ids must be unique")]
    DuplicateId(String),
    /// The campaign was started with another engine.
    #[error("campaign {} runs engine {recorded}, not {requested}; use another campaign directory", dir.display())]
    Engine {
        /// Campaign directory.
        dir: PathBuf,
        /// Engine in the manifest.
        recorded: String,
        /// Engine asked for.
        requested: String,
    },
    /// Another sweep holds the campaign's lock.
    #[error("another `ejecta sweep` is working on {} (it holds {}); wait for it or stop it first", dir.display(), lock.display())]
    Locked {
        /// Campaign directory.
        dir: PathBuf,
        /// Lock file.
        lock: PathBuf,
    },
    /// A child process could not be started.
    #[error("cannot start {}: {source}", program.display())]
    Spawn {
        /// Program.
        program: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// The batch system refused or failed.
    #[error("slurm: {0}")]
    Slurm(String),
    /// A run directory could not be read.
    #[error(transparent)]
    Run(#[from] RunError),
    /// A case file could not be read.
    #[error(transparent)]
    Case(#[from] crate::case::CaseError),
    /// A run cannot be taken as a member's result.
    #[error("cannot adopt {} as member {id}: {message}", from.display())]
    Adopt {
        /// Member id.
        id: String,
        /// The run directory offered.
        from: PathBuf,
        /// Why not.
        message: String,
    },
}

fn plural(n: usize) -> String {
    if n == 1 { "1 member".into() } else { format!("{n} members") }
}

/// A member whose case hash differs from the one recorded in the manifest.
#[derive(Clone, Debug, PartialEq)]
pub struct Changed {
    /// Member id.
    pub id: String,
    /// Case hash in the manifest.
    pub recorded: String,
    /// Case hash of the suite's case now.
    pub now: String,
}

/// State of a member.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum State {
    /// Not run yet (or submitted and waiting: see the job id).
    Pending,
    /// An `ejecta run` process is working on it.
    Running,
    /// Finished with status ok and the member's case hash.
    Done,
    /// The run failed or diverged (run again with `--retry-failed`).
    Failed,
    /// Stopped with a checkpoint; the next sweep resumes it.
    Interrupted,
}

impl State {
    /// Every state, in the order summaries list them.
    pub const ALL: [State; 5] = [State::Done, State::Running, State::Interrupted, State::Failed, State::Pending];

    /// Lower-case name, as in the manifest.
    pub fn name(self) -> &'static str {
        match self {
            State::Pending => "pending",
            State::Running => "running",
            State::Done => "done",
            State::Failed => "failed",
            State::Interrupted => "interrupted",
        }
    }
}

impl std::fmt::Display for State {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One value the suite set on its base for a member (an axis value or an extra case's override).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxisValue {
    /// Dotted key into the case file, e.g. `impact.scatter_point`.
    pub key: String,
    /// Its value, in the case file's units.
    pub value: serde_json::Value,
}

/// One member of a campaign.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Member {
    /// Stable id: the case name.
    pub id: String,
    /// The suite's overrides of the base for this member, in order (`description` left out).
    pub axes: Vec<AxisValue>,
    /// Hash of the resolved case ([`Case::hash`]).
    pub case_hash: String,
    /// Hash of its bed recipe.
    pub bed_recipe_hash: String,
    /// Content hash of its bed, once the bed was prepared or found in the cache.
    #[serde(default)]
    pub bed_content_hash: Option<String>,
    /// Engine.
    pub engine: String,
    /// State as of the last sweep (the run directory may be newer: see [`observe`]).
    pub state: State,
    /// Job of the last attempt: `local:<pid>` for the local executor, `<array job>_<task>` for
    /// Slurm.
    #[serde(default)]
    pub job_id: Option<String>,
    /// Case file, relative to the campaign directory.
    pub case_file: PathBuf,
    /// Run directory, relative to the campaign directory.
    pub run_dir: PathBuf,
    /// `ejecta run` processes started for it.
    #[serde(default)]
    pub attempts: u32,
    /// When the last attempt started (UTC).
    #[serde(default)]
    pub started_utc: Option<String>,
    /// When the last attempt started (s since the Unix epoch), for the wall time of a running member.
    #[serde(default)]
    pub started_unix_s: Option<f64>,
    /// When the last attempt ended (UTC).
    #[serde(default)]
    pub ended_utc: Option<String>,
    /// Why the last attempt failed or stopped, if it did.
    #[serde(default)]
    pub message: Option<String>,
    /// The finished run made outside the campaign that was taken as this member's result
    /// ([`Campaign::adopt`]), if one was.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub adopted: Option<Adopted>,
}

/// A run made outside a campaign and taken as a member's result: the same case but for its name
/// and description, run to its end with status ok.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Adopted {
    /// The run directory it was copied from, as given.
    pub from: String,
    /// Name of the run's case.
    pub case: String,
    /// Hash of the run's case (its result.json's `provenance.case_hash`).
    pub case_hash: String,
    /// When it was adopted (UTC).
    pub utc: String,
}

/// A distinct bed of the campaign.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BedEntry {
    /// Recipe hash (keys the bed cache).
    pub recipe_hash: String,
    /// Content hash, once prepared.
    #[serde(default)]
    pub content_hash: Option<String>,
    /// Member whose case file prepares it (`ejecta bed`).
    pub member: String,
    /// Job that prepares it (Slurm).
    #[serde(default)]
    pub job_id: Option<String>,
}

/// manifest.json.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// [`FORMAT`].
    pub format: u32,
    /// Suite name.
    pub suite: String,
    /// Suite description.
    pub description: String,
    /// The SUITE argument the campaign was started with.
    pub source: String,
    /// Engine of every member.
    pub engine: String,
    /// Executor of the last sweep (`local`, `slurm`).
    pub executor: String,
    /// When the campaign was started (UTC).
    pub created_utc: String,
    /// When the manifest was last written (UTC).
    pub updated_utc: String,
    /// Members, in suite order (members no longer in the suite last).
    pub members: Vec<Member>,
    /// Distinct beds.
    #[serde(default)]
    pub beds: Vec<BedEntry>,
}

/// Path of the manifest of a campaign directory.
pub fn manifest_path(dir: &Path) -> PathBuf {
    dir.join(MANIFEST)
}

/// Reads the manifest of a campaign directory.
pub fn read_manifest(dir: &Path) -> Result<Manifest, CampaignError> {
    let path = manifest_path(dir);
    if !path.exists() {
        return Err(CampaignError::NoManifest { dir: dir.to_path_buf() });
    }
    let text = std::fs::read_to_string(&path).map_err(|e| CampaignError::Io { path: path.clone(), source: e })?;
    let m: Manifest = serde_json::from_str(&text)
        .map_err(|e| CampaignError::Format { path: path.clone(), message: e.to_string() })?;
    if m.format != FORMAT {
        return Err(CampaignError::Format {
            path,
            message: format!("manifest format {} (this ejecta reads format {FORMAT})", m.format),
        });
    }
    Ok(m)
}

/// Writes the manifest atomically (a killed sweep leaves the previous one), stamping `updated_utc`.
pub fn write_manifest(dir: &Path, m: &mut Manifest) -> Result<(), CampaignError> {
    m.updated_utc = crate::provenance::utc_now();
    let path = manifest_path(dir);
    let json = serde_json::to_string_pretty(m).expect("manifest serialises");
    crate::atomic::write(&path, json.as_bytes()).map_err(|e| CampaignError::Io { path, source: e })
}

/// A member as the suite defines it now: its resolved case and a case file resolving to it.
#[derive(Clone, Debug)]
pub struct Planned {
    /// The resolved case.
    pub case: Case,
    /// TOML text of its case file ([`Case::from_toml`] of it is `case`).
    pub text: String,
    /// The member, state pending.
    pub member: Member,
}

/// Expands a resolved suite into members run by `engine`: ids are the case names (checked
/// unique), run directories `runs/<id>/<engine>`, case files `cases/<id>.toml`.
pub fn plan(suite: &ResolvedSuite, engine: Engine) -> Result<Vec<Planned>, CampaignError> {
    let mut out: Vec<Planned> = Vec::new();
    for (k, case) in suite.cases.iter().enumerate() {
        let id = case.name.clone();
        if id.is_empty() || id == "." || id == ".." {
            return Err(CampaignError::DuplicateId(id));
        }
        if out.iter().any(|p| p.member.id == id) {
            return Err(CampaignError::DuplicateId(id));
        }
        let source = suite.sources.get(k);
        let text = match source {
            Some(s) => s.text.clone(),
            None => toml::to_string(case).unwrap_or_default(),
        };
        let axes = source
            .map(|s| {
                s.set
                    .iter()
                    .filter(|(k, _)| k != "description" && k != "name")
                    .map(|(k, v)| AxisValue {
                        key: k.clone(),
                        value: serde_json::to_value(v).unwrap_or(serde_json::Value::Null),
                    })
                    .collect()
            })
            .unwrap_or_default();
        out.push(Planned {
            member: Member {
                axes,
                case_hash: case.hash(),
                bed_recipe_hash: case.bed.hash(),
                bed_content_hash: None,
                engine: engine.name().to_string(),
                state: State::Pending,
                job_id: None,
                case_file: PathBuf::from("cases").join(format!("{id}.toml")),
                run_dir: PathBuf::from("runs").join(&id).join(engine.name()),
                attempts: 0,
                started_utc: None,
                started_unix_s: None,
                ended_utc: None,
                message: None,
                adopted: None,
                id,
            },
            case: case.clone(),
            text,
        });
    }
    Ok(out)
}

/// An open campaign: its directory, manifest, the members the suite defines now, and the lock
/// that keeps a second sweep out while this one works.
pub struct Campaign {
    /// Campaign directory.
    pub dir: PathBuf,
    /// The manifest (written by [`Campaign::save`]).
    pub manifest: Manifest,
    /// The suite's members now, by index into `manifest.members`.
    pub planned: Vec<(usize, Planned)>,
    /// What opening it noted (members no longer in the suite, another suite name).
    pub notes: Vec<String>,
    _lock: File,
}

impl Campaign {
    /// Opens (creating if needed) the campaign in `dir` for `suite` run by `engine`: takes its
    /// lock, checks every member already recorded has the same case hash (else
    /// [`CampaignError::Changed`], naming each member and both hashes), adds new members as
    /// pending, writes the case files and the manifest.
    pub fn open(
        dir: &Path,
        suite: &ResolvedSuite,
        source: &str,
        engine: Engine,
        executor: &str,
    ) -> Result<Campaign, CampaignError> {
        let io = |path: &Path| {
            let path = path.to_path_buf();
            move |e| CampaignError::Io { path, source: e }
        };
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        let lock_path = dir.join(".lock");
        let lock = File::options().create(true).truncate(false).write(true).open(&lock_path).map_err(io(&lock_path))?;
        // A process being started by another thread holds a copy of every descriptor until its
        // exec closes them, so a lock just released may still be held for a moment: try for a
        // second before concluding another sweep holds it.
        let t0 = std::time::Instant::now();
        loop {
            match lock.try_lock() {
                Ok(()) => break,
                Err(std::fs::TryLockError::WouldBlock) if t0.elapsed() < std::time::Duration::from_secs(1) => {
                    std::thread::sleep(std::time::Duration::from_millis(20));
                }
                Err(std::fs::TryLockError::WouldBlock) => {
                    return Err(CampaignError::Locked { dir: dir.to_path_buf(), lock: lock_path });
                }
                Err(std::fs::TryLockError::Error(e)) => return Err(CampaignError::Io { path: lock_path, source: e }),
            }
        }
        let planned = plan(suite, engine)?;
        let mut notes = Vec::new();
        let now = crate::provenance::utc_now();
        let mut manifest = if manifest_path(dir).exists() {
            let m = read_manifest(dir)?;
            if m.engine != engine.name() {
                return Err(CampaignError::Engine {
                    dir: dir.to_path_buf(),
                    recorded: m.engine,
                    requested: engine.name().into(),
                });
            }
            if m.suite != suite.name {
                notes.push(format!(
                    "the campaign was started with suite {}; adding the members of {}",
                    m.suite, suite.name
                ));
            }
            m
        } else {
            Manifest {
                format: FORMAT,
                suite: suite.name.clone(),
                description: suite.description.clone(),
                source: source.to_string(),
                engine: engine.name().into(),
                executor: executor.into(),
                created_utc: now.clone(),
                updated_utc: now,
                members: Vec::new(),
                beds: Vec::new(),
            }
        };
        let changed: Vec<Changed> = planned
            .iter()
            .filter_map(|p| {
                manifest.members.iter().find(|m| m.id == p.member.id).filter(|m| m.case_hash != p.member.case_hash).map(
                    |m| Changed { id: m.id.clone(), recorded: m.case_hash.clone(), now: p.member.case_hash.clone() },
                )
            })
            .collect();
        if !changed.is_empty() {
            return Err(CampaignError::Changed(changed));
        }
        manifest.executor = executor.into();
        // Suite order first, then members the suite no longer defines.
        let mut old: Vec<Member> = std::mem::take(&mut manifest.members);
        let mut indexed = Vec::new();
        for p in planned {
            let m = match old.iter().position(|m| m.id == p.member.id) {
                Some(i) => {
                    let mut m = old.remove(i);
                    m.axes = p.member.axes.clone();
                    m
                }
                None => p.member.clone(),
            };
            indexed.push((manifest.members.len(), p));
            manifest.members.push(m);
        }
        for m in old {
            notes.push(format!("member {} is in the manifest but no longer in the suite: left as it is", m.id));
            manifest.members.push(m);
        }
        for (_, p) in &indexed {
            let path = dir.join(&p.member.case_file);
            if std::fs::read_to_string(&path).ok().as_deref() != Some(p.text.as_str()) {
                crate::atomic::write(&path, p.text.as_bytes()).map_err(io(&path))?;
            }
            if !manifest.beds.iter().any(|b| b.recipe_hash == p.member.bed_recipe_hash) {
                manifest.beds.push(BedEntry {
                    recipe_hash: p.member.bed_recipe_hash.clone(),
                    content_hash: None,
                    member: p.member.id.clone(),
                    job_id: None,
                });
            }
        }
        let mut c = Campaign { dir: dir.to_path_buf(), manifest, planned: indexed, notes, _lock: lock };
        c.save()?;
        Ok(c)
    }

    /// Writes the manifest.
    pub fn save(&mut self) -> Result<(), CampaignError> {
        write_manifest(&self.dir, &mut self.manifest)
    }

    /// Absolute-or-relative path (as the campaign directory was given) of a member's run directory.
    pub fn run_dir(&self, m: &Member) -> PathBuf {
        self.dir.join(&m.run_dir)
    }

    /// What the next sweep does with each member the suite defines (by index into
    /// `manifest.members`), refreshing each member's state from its run directory.
    pub fn actions(&mut self, retry_failed: bool) -> Vec<(usize, Action)> {
        let mut out = Vec::new();
        for (i, _) in &self.planned {
            let m = &self.manifest.members[*i];
            let obs = observe(&self.dir, m);
            let a = action(&obs, retry_failed);
            let m = &mut self.manifest.members[*i];
            m.state = obs.state;
            out.push((*i, a));
        }
        out
    }

    /// Fetches or prepares each distinct bed the members in `todo` need, once, with `load` (the
    /// bed cache: [`Bed::load_cached`], preparing on a miss), and records the content hashes.
    /// `Ok(false)`: `load` returned `None` (a stop request ended a preparation).
    pub fn prepare_beds<E: From<CampaignError>>(
        &mut self,
        todo: &[(usize, Action)],
        mut load: impl FnMut(&Case) -> Result<Option<Bed>, E>,
    ) -> Result<bool, E> {
        let mut done: HashMap<String, String> = HashMap::new();
        for (i, a) in todo {
            if *a == Action::Skip {
                continue;
            }
            let recipe = self.manifest.members[*i].bed_recipe_hash.clone();
            if done.contains_key(&recipe) {
                continue;
            }
            let Some((_, p)) = self.planned.iter().find(|(j, _)| j == i) else { continue };
            let Some(bed) = load(&p.case)? else { return Ok(false) };
            done.insert(recipe, bed.meta.content_hash.clone());
        }
        for (recipe, content) in &done {
            self.record_bed(recipe, content);
        }
        self.save()?;
        Ok(true)
    }

    /// Takes the finished run in `run` (a run directory made outside the campaign, e.g. by
    /// `ejecta run`) as the result of member `id`, so that the member is done without running
    /// it again. The run's case must be the member's but for its name and description, its
    /// result final with status ok, its bed the member's (content hash, when the campaign knows
    /// it). result.json, series.csv, case.json and snapshots/ are copied into the member's run
    /// directory, and the manifest records where they came from. A member that is done already
    /// is refused.
    pub fn adopt(&mut self, id: &str, run: &Path) -> Result<(), CampaignError> {
        let fail = |message: String| CampaignError::Adopt { id: id.to_string(), from: run.to_path_buf(), message };
        let Some((i, p)) = self.planned.iter().find(|(_, p)| p.member.id == id) else {
            let ids: Vec<&str> = self.planned.iter().map(|(_, p)| p.member.id.as_str()).collect();
            return Err(fail(format!("the suite has no such member (its members: {})", ids.join(", "))));
        };
        let (i, member_case) = (*i, p.case.clone());
        let obs = observe(&self.dir, &self.manifest.members[i]);
        if obs.state == State::Done {
            return Err(fail("the member is done already".into()));
        }
        if obs.state == State::Running {
            return Err(fail("the member is running".into()));
        }
        let case_path = run.join("case.json");
        let text = std::fs::read_to_string(&case_path)
            .map_err(|e| fail(format!("{}: {e} (is it a run directory?)", case_path.display())))?;
        let run_case: Case = serde_json::from_str(&text).map_err(|e| fail(format!("{}: {e}", case_path.display())))?;
        let mut renamed = run_case.clone();
        renamed.name = member_case.name.clone();
        renamed.description = member_case.description.clone();
        if renamed.hash() != self.manifest.members[i].case_hash {
            let (a, b) = (
                serde_json::to_value(&renamed).unwrap_or_default(),
                serde_json::to_value(&member_case).unwrap_or_default(),
            );
            let differ: Vec<String> = match (a.as_object(), b.as_object()) {
                (Some(a), Some(b)) => {
                    let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
                    keys.sort();
                    keys.dedup();
                    keys.into_iter().filter(|k| a.get(*k) != b.get(*k)).cloned().collect()
                }
                _ => Vec::new(),
            };
            return Err(fail(format!(
                "its case {} is not the member's case but for the name and description (they differ in: {})",
                run_case.name,
                if differ.is_empty() { "their serialised form".to_string() } else { differ.join(", ") }
            )));
        }
        let result = rundir::read_result(run).map_err(|e| fail(e.to_string()))?;
        if result.provenance.case_hash != run_case.hash() {
            return Err(fail("its result.json is not of its case.json (the case hashes differ)".into()));
        }
        if !is_final(&result) || result.status != Status::Ok {
            return Err(fail(format!(
                "its run did not finish with status ok (status {:?}, stop reason {})",
                result.status, result.stop_reason
            )));
        }
        let member = &self.manifest.members[i];
        if let Some(bed) = &member.bed_content_hash
            && *bed != result.provenance.bed_content_hash
        {
            return Err(fail(format!(
                "it ran on bed {}, the campaign's bed for this member is {bed}",
                result.provenance.bed_content_hash
            )));
        }
        let dest = self.dir.join(&member.run_dir);
        let io = |path: &Path| {
            let path = path.to_path_buf();
            move |e| CampaignError::Io { path, source: e }
        };
        if dest.exists() {
            std::fs::remove_dir_all(&dest).map_err(io(&dest))?;
        }
        std::fs::create_dir_all(&dest).map_err(io(&dest))?;
        // result.json last, so that a copy cut short leaves no member that looks done.
        for name in ["case.json", "series.csv", "snapshots", "result.json"] {
            let from = run.join(name);
            if from.is_dir() {
                copy_dir(&from, &dest.join(name))?;
            } else if from.exists() {
                let bytes = std::fs::read(&from).map_err(io(&from))?;
                crate::atomic::write(&dest.join(name), &bytes).map_err(io(&dest.join(name)))?;
            }
        }
        let bed = result.provenance.bed_content_hash.clone();
        let recipe = self.manifest.members[i].bed_recipe_hash.clone();
        let m = &mut self.manifest.members[i];
        m.adopted = Some(Adopted {
            from: run.display().to_string(),
            case: run_case.name.clone(),
            case_hash: result.provenance.case_hash.clone(),
            utc: crate::provenance::utc_now(),
        });
        m.state = State::Done;
        m.job_id = None;
        m.message = Some(format!("adopted from {}", run.display()));
        self.record_bed(&recipe, &bed);
        self.save()
    }

    /// Records the content hash of the bed of recipe `recipe` on its entry and every member
    /// using it (written with the next [`Campaign::save`]).
    pub fn record_bed(&mut self, recipe: &str, content: &str) {
        for m in self.manifest.members.iter_mut().filter(|m| m.bed_recipe_hash == recipe) {
            m.bed_content_hash = Some(content.to_string());
        }
        for b in self.manifest.beds.iter_mut().filter(|b| b.recipe_hash == recipe) {
            b.content_hash = Some(content.to_string());
        }
    }
}

/// Copies the directory `from` to `to`, files and subdirectories.
fn copy_dir(from: &Path, to: &Path) -> Result<(), CampaignError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |e| CampaignError::Io { path, source: e }
    };
    std::fs::create_dir_all(to).map_err(io(to))?;
    for e in std::fs::read_dir(from).map_err(io(from))? {
        let e = e.map_err(io(from))?;
        let (src, dst) = (e.path(), to.join(e.file_name()));
        if src.is_dir() {
            copy_dir(&src, &dst)?;
        } else {
            std::fs::copy(&src, &dst).map_err(io(&src))?;
        }
    }
    Ok(())
}

/// What a sweep does with a member.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Nothing: done, or failed without `--retry-failed`.
    Skip,
    /// A fresh run (`ejecta run CASE --out DIR`).
    Run,
    /// Continue from the checkpoint (`ejecta run --resume DIR`).
    Resume,
}

/// What a member's run directory says, with the manifest's state where it says nothing final.
#[derive(Clone, Debug)]
pub struct Observed {
    /// The member's state.
    pub state: State,
    /// result.json, if it has the member's case hash (final or interim).
    pub result: Option<RunResult>,
    /// Simulated time reached (s): the last row of series.csv.
    pub t_s: Option<f64>,
    /// Ejected mass so far (g): the last row of series.csv, or the result's.
    pub ejected_g: Option<f64>,
    /// Wall time (s): the result's (summed over resumed segments), or for a running member the
    /// time since its process started plus the earlier segments'.
    pub wall_s: Option<f64>,
    /// The run directory holds a checkpoint whose case is the member's.
    pub checkpoint: bool,
}

/// True if the result is a finished run (not an interim result of a stopped one).
pub fn is_final(r: &RunResult) -> bool {
    r.status != Status::Interrupted && !r.stop_reason.starts_with("interrupted")
}

/// The case hash of a run directory's case.json, if readable.
fn run_dir_case_hash(run: &Path) -> Option<String> {
    let text = std::fs::read_to_string(run.join("case.json")).ok()?;
    serde_json::from_str::<Case>(&text).ok().map(|c| c.hash())
}

/// True if the process of a `local:<pid>` job is alive.
fn local_job_alive(job: &str) -> bool {
    job.strip_prefix("local:").and_then(|p| p.parse::<i32>().ok()).and_then(rustix::process::Pid::from_raw).is_some_and(
        |pid| match rustix::process::test_kill_process(pid) {
            Ok(()) => true,
            Err(e) => e == rustix::io::Errno::PERM,
        },
    )
}

/// Reads a member's run directory (campaign directory `dir`).
pub fn observe(dir: &Path, m: &Member) -> Observed {
    let run = dir.join(&m.run_dir);
    let result = rundir::read_result(&run).ok().filter(|r| {
        r.provenance.case_hash == m.case_hash
            || m.adopted.as_ref().is_some_and(|a| a.case_hash == r.provenance.case_hash)
    });
    let series = rundir::read_series(&run.join("series.csv")).ok().and_then(|s| s.last().copied());
    let checkpoint = rundir::has_checkpoint(&run) && run_dir_case_hash(&run).as_deref() == Some(&m.case_hash);
    let mut state = match &result {
        Some(r) if is_final(r) => match r.status {
            Status::Ok => State::Done,
            _ => State::Failed,
        },
        Some(_) => State::Interrupted,
        None => match m.state {
            // The run directory says otherwise (removed, or another case's).
            State::Done => State::Pending,
            s => s,
        },
    };
    let running = m.state == State::Running && state != State::Done && state != State::Failed;
    if running {
        // A local process that is gone left the member stopped (its sweep was killed).
        let alive = m.job_id.as_deref().is_none_or(|j| !j.starts_with("local:") || local_job_alive(j));
        state = if alive {
            State::Running
        } else if checkpoint {
            State::Interrupted
        } else {
            State::Pending
        };
    }
    let wall_s = match (&result, state) {
        (Some(r), s) if s != State::Running => Some(r.wall_time_s),
        (r, State::Running) => m.started_unix_s.map(|t0| {
            let now = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_secs_f64())
                .unwrap_or(t0);
            (now - t0).max(0.0) + r.as_ref().map_or(0.0, |r| r.wall_time_s)
        }),
        _ => None,
    };
    let ejected_g = match (&result, state) {
        (Some(r), State::Done) => Some(r.ejected_mass_g),
        _ => series.map(|s| s.ejected_g),
    };
    Observed { state, t_s: series.map(|s| s.t_s), ejected_g, wall_s, checkpoint, result }
}

/// What a sweep does with a member given what its run directory says (`obs`).
pub fn action(obs: &Observed, retry_failed: bool) -> Action {
    match obs.state {
        State::Done => Action::Skip,
        State::Failed if !retry_failed => Action::Skip,
        State::Failed => Action::Run,
        // Every engine resumes: native runs from their checkpoint, LIGGGHTS and YADE from the
        // restart it names.
        _ if obs.checkpoint => Action::Resume,
        _ => Action::Run,
    }
}

/// One row of `ejecta status`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StatusRow {
    /// Member id.
    pub id: String,
    /// State.
    pub state: State,
    /// Simulated time reached (s).
    pub t_s: Option<f64>,
    /// Ejected mass so far (g).
    pub ejected_g: Option<f64>,
    /// Wall time (s).
    pub wall_s: Option<f64>,
    /// Job id of the last attempt.
    pub job_id: Option<String>,
    /// The batch system's state of that job (Slurm's `PENDING`, `RUNNING`, `CANCELLED`, ...), if
    /// it was asked and still knows the job.
    pub job_state: Option<String>,
}

/// True if Slurm's job state `s` means the job's processes are running.
fn job_running(s: &str) -> bool {
    matches!(s, "RUNNING" | "COMPLETING")
}

/// The status of every member of the campaign in `dir`, from its manifest and run directories.
pub fn status(dir: &Path) -> Result<(Manifest, Vec<StatusRow>), CampaignError> {
    status_with_jobs(dir, &HashMap::new())
}

/// As [`status`], with the batch system's state of each job (by job id, from
/// [`slurm::job_states`]): a member that is not done or failed and whose job is running is
/// shown running (the run directory alone cannot tell a queued member from a running one).
pub fn status_with_jobs(
    dir: &Path,
    jobs: &HashMap<String, String>,
) -> Result<(Manifest, Vec<StatusRow>), CampaignError> {
    let m = read_manifest(dir)?;
    let rows = m
        .members
        .iter()
        .map(|mem| {
            let o = observe(dir, mem);
            let job_state = mem.job_id.as_ref().and_then(|j| jobs.get(j)).cloned();
            let state = match (&job_state, o.state) {
                (Some(js), State::Pending | State::Interrupted | State::Running) if job_running(js) => State::Running,
                (_, s) => s,
            };
            StatusRow {
                id: mem.id.clone(),
                state,
                t_s: o.t_s,
                ejected_g: o.ejected_g,
                wall_s: o.wall_s,
                job_id: mem.job_id.clone(),
                job_state,
            }
        })
        .collect();
    Ok((m, rows))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orchestrate::resolve_suite;

    fn suite_in(tmp: &Path, speeds: &str) -> ResolvedSuite {
        let base = std::fs::read_to_string("cases/ci/cone90-ps2.toml").unwrap();
        std::fs::write(tmp.join("base.toml"), base).unwrap();
        std::fs::write(
            tmp.join("suite.toml"),
            format!(
                "version = 1\nname = \"t\"\nbase = \"base.toml\"\n[[axis]]\nkey = \"impact.speed\"\nvalues = [{speeds}]\n\
                 [[case]]\nname = \"extra\"\nset = {{ \"run.max_time\" = 0.01, description = \"x\" }}\n"
            ),
        )
        .unwrap();
        resolve_suite(tmp.join("suite.toml").to_str().unwrap()).unwrap()
    }

    /// Members take the case names as ids and the suite's overrides as axis values (without the
    /// description); each case file resolves to the member's case hash.
    #[test]
    fn a_suite_expands_into_members_whose_case_files_resolve_to_their_hash() {
        let tmp = tempfile::tempdir().unwrap();
        let suite = suite_in(tmp.path(), "10.0, 11.0");
        let p = plan(&suite, Engine::Native).unwrap();
        let ids: Vec<&str> = p.iter().map(|p| p.member.id.as_str()).collect();
        assert_eq!(ids, ["t-10.0", "t-11.0", "extra"]);
        assert_eq!(p[0].member.axes, [AxisValue { key: "impact.speed".into(), value: serde_json::json!(10.0) }]);
        assert_eq!(p[2].member.axes, [AxisValue { key: "run.max_time".into(), value: serde_json::json!(0.01) }]);
        assert_eq!(p[1].member.run_dir, Path::new("runs/t-11.0/native"));
        for m in &p {
            let c = Case::from_toml(&m.text, Path::new("x")).unwrap();
            assert_eq!(c.hash(), m.member.case_hash, "{}", m.member.id);
        }
    }

    /// Opening again keeps the members; a changed case under an existing id is refused with both
    /// hashes; a second open while the first holds the lock is refused.
    #[test]
    fn a_changed_member_is_refused_and_the_lock_is_exclusive() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("c");
        let suite = suite_in(tmp.path(), "10.0, 11.0");
        let c = Campaign::open(&dir, &suite, "suite.toml", Engine::Native, "local").unwrap();
        assert_eq!(c.manifest.members.len(), 3);
        assert!(dir.join("cases/t-10.0.toml").exists());
        match Campaign::open(&dir, &suite, "suite.toml", Engine::Native, "local") {
            Err(CampaignError::Locked { .. }) => {}
            other => panic!("expected the lock to be held, got {:?}", other.map(|c| c.manifest.members.len())),
        }
        let recorded = c.manifest.members[2].case_hash.clone();
        drop(c);
        let again = Campaign::open(&dir, &suite, "suite.toml", Engine::Native, "local").unwrap();
        assert_eq!(again.manifest.members.len(), 3);
        drop(again);
        let text = std::fs::read_to_string(tmp.path().join("suite.toml")).unwrap().replace("0.01", "0.02");
        std::fs::write(tmp.path().join("suite.toml"), text).unwrap();
        let changed = resolve_suite(tmp.path().join("suite.toml").to_str().unwrap()).unwrap();
        let err = Campaign::open(&dir, &changed, "suite.toml", Engine::Native, "local").err().expect("refused");
        let msg = err.to_string();
        assert!(msg.contains("member extra") && msg.contains(&recorded), "{msg}");
        assert!(!msg.contains("t-10.0"), "only the changed member is named: {msg}");
        let err = Campaign::open(&dir, &suite, "suite.toml", Engine::Yade, "local").err().expect("refused");
        assert!(err.to_string().contains("runs engine native"), "{err}");
    }

    /// A member whose Slurm job is running is shown running (its run directory has nothing yet);
    /// a cancelled job leaves the member as its run directory says; a job Slurm does not list
    /// has no job state.
    #[test]
    fn status_shows_the_slurm_job_states() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("c");
        let suite = suite_in(tmp.path(), "10.0, 11.0");
        let mut c = Campaign::open(&dir, &suite, "suite.toml", Engine::Native, "slurm").unwrap();
        for (k, m) in c.manifest.members.iter_mut().enumerate() {
            m.job_id = Some(format!("5_{k}"));
        }
        c.save().unwrap();
        drop(c);
        let jobs: HashMap<String, String> =
            [("5_0", "RUNNING"), ("5_1", "CANCELLED")].map(|(j, s)| (j.to_string(), s.to_string())).into();
        let (_, rows) = status_with_jobs(&dir, &jobs).unwrap();
        let got: Vec<(State, Option<&str>)> = rows.iter().map(|r| (r.state, r.job_state.as_deref())).collect();
        assert_eq!(
            got,
            [(State::Running, Some("RUNNING")), (State::Pending, Some("CANCELLED")), (State::Pending, None)]
        );
        let (_, plain) = status(&dir).unwrap();
        assert!(plain.iter().all(|r| r.state == State::Pending && r.job_state.is_none()));
    }
}
