//! External DEM codes on the same case and the same bed: LIGGGHTS 3.8.0 ([`liggghts`]) and YADE
//! 2023.02a ([`yade`]).
//!
//! Rust computes every constant (per-pair k_n, k_t, damping from ε and the pair's reduced mass
//! under each code's own convention, the time step) and writes plain numbers into the deck, with
//! STL meshes ([`stl`]) and the bed in the code's format. A deck only dumps particle states at
//! fixed steps and the projectile trajectory; [`finish_run`] turns those into the same
//! result.json / series.csv as the native engine through the one metrics layer.
//!
//! Run directory of an external run:
//! ```text
//! runs/<case>/<engine>/
//!   deck/          the generated input (cwd of the code); deck/out/ holds its raw outputs
//!   log            the code's stdout and stderr
//!   case.json, result.json, series.csv, snapshots/
//! ```

pub mod calibration;
pub mod dump;
pub mod liggghts;
pub mod process;
pub mod stl;
pub mod yade;

use crate::bed::Bed;
use crate::case::Case;
use crate::engine::Particles;
use crate::metrics::CrossingTracker;
use crate::rundir::{self, Provenance, RunRecord, RunResult, SeriesRow, Status};
pub use dump::{Trajectory, grain_overlaps, kinetic_energy, parse_frame, parse_trajectory};
pub use process::{ProcessEnd, find_binary, group_peak_rss, log_tail, run_process};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Errors of deck generation and external runs. A code that runs but fails is not an error: it
/// gives a result with status `failed` (see [`run`]).
#[derive(Debug, thiserror::Error)]
pub enum ExternalError {
    /// The code's executable is not on PATH.
    #[error("{engine}: `{binary}` was not found on PATH (install it, e.g. `apt-get install -y {package}`)")]
    MissingBinary {
        /// Engine name.
        engine: String,
        /// Executable looked for.
        binary: String,
        /// Debian package that provides it.
        package: String,
    },
    /// The native engine was asked for what only an external code has (an executable, a deck).
    #[error("the native engine is built into ejecta: it has no executable and no deck")]
    NotExternal,
    /// The case uses something this deck generator cannot express in that code.
    #[error("{engine} cannot run case {case}: {what}")]
    Unsupported {
        /// Engine name.
        engine: String,
        /// Case name.
        case: String,
        /// What is unsupported and why.
        what: String,
    },
    /// The run was asked to stop (a signal to ejecta): the code was stopped and left no result,
    /// having written no restart to resume from; run the case again.
    #[error("{engine} stopped by {cause} before it wrote a restart: run the case again")]
    Stopped {
        /// Engine name.
        engine: String,
        /// What asked, e.g. `SIGINT`.
        cause: String,
        /// The stop request's cause ([`crate::stop::StopRequest::requested`]): the signal number.
        signal: usize,
    },
    /// A file could not be written or read.
    #[error("{path}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// An output file of the code is malformed.
    #[error("{path}: {message}")]
    Parse {
        /// File.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

pub(crate) fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> ExternalError + '_ {
    move |e| ExternalError::Io { path: path.to_path_buf(), source: e }
}

pub use crate::case::Engine;

/// Finds the executable of an external `engine` on PATH, or [`ExternalError::MissingBinary`]
/// ([`ExternalError::NotExternal`] for the native engine).
pub fn locate(engine: Engine) -> Result<PathBuf, ExternalError> {
    let binary = engine.binary().ok_or(ExternalError::NotExternal)?;
    find_binary(binary).ok_or_else(|| ExternalError::MissingBinary {
        engine: engine.name().into(),
        binary: binary.into(),
        package: engine.name().into(),
    })
}

fn unsupported(engine: Engine, case: &Case, what: impl Into<String>) -> ExternalError {
    ExternalError::Unsupported { engine: engine.name().into(), case: case.name.clone(), what: what.into() }
}

pub use crate::model::{Pair, PairConstants};

/// A number as a deck writes it: the shortest decimal that reads back to the same f64.
pub fn num(x: f64) -> String {
    debug_assert!(x.is_finite(), "non-finite constant {x} in a deck");
    format!("{x:?}")
}

/// Options of deck generation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DeckOptions {
    /// Evenly spaced particle dumps during the run, besides the case's snapshot times and the end.
    pub frames: usize,
    /// Flat sides of the container's cylindrical wall.
    pub container_segments: usize,
    /// Segments around the projectile's curved edges.
    pub projectile_segments: usize,
    /// Horizontal margin of the simulation box (and of the lab floor mesh) beyond the container
    /// radius (m); LIGGGHTS deletes grains that leave the box, and they count as ejected.
    pub box_margin: f64,
    /// Height of the box above the rim (m).
    pub box_headroom: f64,
    /// MPI ranks (LIGGGHTS) or OpenMP threads (YADE); 1 = serial.
    pub threads: usize,
    /// Steps between the restart files a deck writes (a multiple of the series stride), so that
    /// a stopped run can be resumed; `None` writes none. See [`restart_every`].
    #[serde(default)]
    pub restart_every: Option<u64>,
}

/// Restart files in a run of `case`: one per hundredth of its steps, rounded up to the series
/// stride (`every_sample` = one per series sample, as `--checkpoint-every 0` asks of a native
/// run). A run stopped by a signal or its wall-time limit loses at most that much.
pub fn restart_every(case: &Case, every_sample: bool) -> u64 {
    let s = Schedule::of(case, 0);
    if every_sample { s.every } else { s.max_steps.div_ceil(100).div_ceil(s.every) * s.every }
}

/// Marker a deck prints after each restart file is complete: `EJECTA_RESTART <step> <file>`.
pub const RESTART_MARK: &str = "EJECTA_RESTART";

/// The two restart files of `engine`'s decks, written in turn (relative to the deck
/// directory): the one the last [`RESTART_MARK`] names is always complete.
pub fn restart_files(engine: Engine) -> [&'static str; 2] {
    match engine {
        Engine::Yade => yade::deck::RESTART_FILES,
        _ => liggghts::deck::RESTART_FILES,
    }
}

/// The last restart a run's log announces complete: (step, file), from its last
/// [`RESTART_MARK`].
pub fn last_restart(log: &str) -> Option<(u64, String)> {
    log.lines().rev().find_map(|l| {
        let mut w = l.trim().strip_prefix(RESTART_MARK)?.split_whitespace();
        let step = w.next()?.parse().ok()?;
        Some((step, w.next()?.to_string()))
    })
}

/// Where a deck's input starts: from the bed at step 0, or from a restart file written at `step`.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    /// The bed, step 0.
    Bed,
    /// The code's restart `file` (relative to the deck directory), continuing at `step`.
    Restart {
        /// Step the restart was written at.
        step: u64,
        /// The restart file.
        file: String,
    },
}

impl Default for DeckOptions {
    fn default() -> Self {
        Self {
            frames: 10,
            container_segments: crate::engine::walls::mesh::CONTAINER_SEGMENTS,
            projectile_segments: crate::engine::walls::mesh::PROJECTILE_SEGMENTS,
            box_margin: 0.25,
            box_headroom: 0.4,
            threads: 1,
            restart_every: None,
        }
    }
}

/// One particle dump of a run: the step it is written at and the snapshot labels it stands for.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// Step at which the grains are dumped (a multiple of the series stride, or the last step).
    pub step: u64,
    /// Snapshot labels (`t0.010000`, `final`, or `f<step>` for the evenly spaced frames).
    pub labels: Vec<String>,
}

/// When a run samples: the series stride, the last step and the particle dumps, chosen as the
/// native runner does (series every round(interval/h) steps; a snapshot at the first sample at or
/// after its time).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Schedule {
    /// Steps between series rows.
    pub every: u64,
    /// Last step (round(max_time/h)).
    pub max_steps: u64,
    /// Dumps in step order; the last is at `max_steps` and labelled `final`.
    pub frames: Vec<Frame>,
}

impl Schedule {
    /// The schedule of `case` with `n_even` evenly spaced frames.
    pub fn of(case: &Case, n_even: usize) -> Schedule {
        let h = case.h;
        let every = ((case.run.series_interval / h).round() as u64).max(1);
        let max_steps = ((case.run.max_time / h).round() as u64).max(1);
        let on_stride = |s: u64| (s.div_ceil(every) * every).min(max_steps);
        let mut frames: Vec<Frame> = Vec::new();
        let mut add = |step: u64, label: String| match frames.iter_mut().find(|f| f.step == step) {
            Some(f) => f.labels.push(label),
            None => frames.push(Frame { step, labels: vec![label] }),
        };
        for t in &case.run.snapshot_times {
            let s = ((t / h) - 0.5).ceil().max(0.0) as u64;
            add(on_stride(s.max(1)), format!("t{t:.6}"));
        }
        for k in 1..n_even {
            let s = on_stride(max_steps * k as u64 / n_even as u64);
            add(s, format!("f{s}"));
        }
        add(max_steps, "final".into());
        frames.sort_by_key(|f| f.step);
        Schedule { every, max_steps, frames }
    }
}

/// How the projectile is represented in an external code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ProjectileForm {
    /// STL mesh (LIGGGHTS `mesh/surface/stress` driven by a dummy atom; YADE clump of facets),
    /// 1 DOF along z.
    Mesh,
    /// One large particle; 1 DOF along z for `reactive1d`, free for `free_sphere`.
    Sphere,
}

/// What a generated deck contains and expects, written as deck.json next to it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Engine.
    pub engine: Engine,
    /// Case name.
    pub case: String,
    /// Hash of the resolved case.
    pub case_hash: String,
    /// Recipe hash of the bed.
    pub bed_recipe_hash: String,
    /// Content hash of the bed.
    pub bed_content_hash: String,
    /// Input file to run (relative to the deck directory).
    pub input: String,
    /// Time step (s).
    pub h: f64,
    /// Sampling.
    pub schedule: Schedule,
    /// Projectile form.
    pub projectile: ProjectileForm,
    /// Initial tip height (m).
    pub tip0: f64,
    /// Initial surface height of the bed (m).
    pub surface_height: f64,
    /// Grains in the bed.
    pub n_grains: usize,
    /// The case's pair constants (native convention).
    pub pairs: Vec<PairConstants>,
    /// What each pair becomes in this code, and every convention difference, in words.
    pub notes: Vec<String>,
}

/// A generated deck: file names (relative to the deck directory) with their contents, and the
/// manifest.
#[derive(Clone, Debug)]
pub struct Deck {
    /// Files of the deck.
    pub files: Vec<(String, String)>,
    /// The manifest (also in `files` as deck.json).
    pub manifest: Manifest,
}

impl Deck {
    /// Writes every file into `dir` (created), plus the empty output directory `out/`.
    pub fn write(&self, dir: &Path) -> Result<(), ExternalError> {
        std::fs::create_dir_all(dir.join("out")).map_err(io_err(dir))?;
        for (name, text) in &self.files {
            let p = dir.join(name);
            crate::atomic::write(&p, text.as_bytes()).map_err(io_err(&p))?;
        }
        Ok(())
    }
}

/// The deck of `engine` for `case` on `bed`.
pub fn deck(engine: Engine, case: &Case, bed: &Bed, opts: &DeckOptions) -> Result<Deck, ExternalError> {
    match engine {
        Engine::Liggghts => liggghts::deck::generate(case, bed, opts),
        Engine::Yade => yade::deck::generate(case, bed, opts),
        Engine::Native => Err(ExternalError::NotExternal),
    }
}

/// Checks shared by both deck generators; returns the projectile form.
fn check_case(engine: Engine, case: &Case, bed: &Bed) -> Result<ProjectileForm, ExternalError> {
    if bed.particles.is_empty() {
        return Err(unsupported(engine, case, "the bed has no grains"));
    }
    check_case_form(engine, case)
}

/// The projectile form of `case` in `engine`, or why the case cannot be expressed there.
fn check_case_form(engine: Engine, case: &Case) -> Result<ProjectileForm, ExternalError> {
    use crate::case::ProjectileModel;
    if case.materials.grain.mu_t > 0.0 || case.materials.wall.mu_t > 0.0 || case.materials.projectile.mu_t > 0.0 {
        return Err(unsupported(engine, case, "twisting friction (mu_t > 0) has no counterpart in this code"));
    }
    match case.projectile.model {
        ProjectileModel::SixDof => {
            Err(unsupported(engine, case, "the 6-DOF projectile model is not generated yet (use reactive1d)"))
        }
        ProjectileModel::FreeSphere => Ok(ProjectileForm::Sphere),
        ProjectileModel::Reactive1d if case.projectile.is_sphere() => Ok(ProjectileForm::Sphere),
        ProjectileModel::Reactive1d => Ok(ProjectileForm::Mesh),
    }
}

/// Deck notes for the options of `case` that only the native engine has: each code runs every
/// grain to `run.max_time` (the native stop rule, sleeping and the native-only contact switches
/// have no counterpart in the deck), so a user comparing run lengths or costs sees why.
fn native_only_notes(engine: Engine, case: &Case) -> Vec<String> {
    use crate::case::KtConvention;
    let mut notes = vec![format!(
        "run length: always run.max_time = {} s; the native stop rule ({}) has no counterpart in this deck",
        num(case.run.max_time),
        case.run.stop_rule.name()
    )];
    if case.run.sleep_speed > 0.0 {
        notes.push(format!(
            "run.sleep_speed = {} m/s is a native speed-up: this deck integrates every grain at every step",
            num(case.run.sleep_speed)
        ));
    }
    if engine == Engine::Liggghts && case.kt_convention == KtConvention::Yade {
        notes.push(format!(
            "contact.kt_convention = \"yade\" is native-only: this deck uses the case's k_t = {} N/m",
            num(case.kt)
        ));
    }
    notes
}

/// Meshes: container side (circumscribed prism of radius R, 0..H), for LIGGGHTS the lab floor
/// (square of half-width R + margin − 1 mm at z = 0; YADE uses an infinite `utils.wall`) and, for
/// a mesh projectile, its parts in the body frame (tip at the origin).
fn meshes(
    case: &Case,
    opts: &DeckOptions,
    form: ProjectileForm,
    engine: Engine,
) -> Result<Vec<(String, String)>, ExternalError> {
    let (r, h) = (case.bed.container_radius, case.bed.container_height);
    let mut files = vec![(
        "container_side.stl".to_string(),
        stl::ascii("container_side", &stl::open_cylinder(r, 0.0, h, opts.container_segments)),
    )];
    if engine == Engine::Liggghts {
        files.push(("floor.stl".to_string(), stl::ascii("floor", &stl::square(r + opts.box_margin - 1e-3, 0.0))));
    }
    if form == ProjectileForm::Mesh {
        let tris = case.projectile.facets(opts.projectile_segments).map_err(|e| unsupported(engine, case, e))?;
        files.push(("projectile.stl".to_string(), stl::ascii("projectile", &tris)));
    }
    Ok(files)
}

/// Options of an external run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Deck options (threads = MPI ranks / OpenMP threads).
    pub deck: DeckOptions,
    /// Hard wall-clock limit; the code is killed and the run fails when it is exceeded.
    pub wall_limit: Duration,
    /// Command line, for the provenance.
    pub command: String,
    /// Stops the code (SIGTERM to its process group, SIGKILL after
    /// [`process::STOP_GRACE_S`]) when requested; the run then ends with
    /// [`ExternalError::Stopped`].
    pub stop: crate::stop::StopRequest,
    /// How LIGGGHTS' MPI ranks are started (YADE ignores it).
    pub launcher: Launcher,
}

/// How the MPI ranks of a LIGGGHTS run are started.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Launcher {
    /// `mpirun -np N` for N > 1 ranks, the binary itself for one: on any machine.
    #[default]
    Mpirun,
    /// `srun --ntasks N`: a job step of the Slurm allocation the run is in, its ranks placed and
    /// accounted by Slurm.
    Srun,
}

impl Launcher {
    /// The launcher named `mpirun` or `srun`.
    pub fn from_name(name: &str) -> Option<Launcher> {
        match name {
            "mpirun" => Some(Launcher::Mpirun),
            "srun" => Some(Launcher::Srun),
            _ => None,
        }
    }
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            deck: DeckOptions::default(),
            wall_limit: Duration::from_secs(6 * 3600),
            command: String::new(),
            stop: crate::stop::StopRequest::new(),
            launcher: Launcher::default(),
        }
    }
}

/// A parsed external run: trajectory and the dumped frames (step, labels, grains).
pub struct Outputs {
    /// Trajectory rows after t = 0.
    pub trajectory: Trajectory,
    /// Frames in step order.
    pub frames: Vec<(Frame, Particles)>,
    /// The code's version string.
    pub version: String,
}

/// Builds and writes result.json, series.csv and snapshots/ from a parsed external run, through
/// the same metrics functions as the native engine ([`rundir::build_result`]).
///
/// Series rows come from the trajectory (every `schedule.every` steps); the grain metrics of a row
/// (ejected mass, kinetic energy) are computed from the frame dumped at that step and are NaN in
/// rows without a frame. Rim crossings are tracked over the frames only, so external runs see far
/// fewer of them than the native engine, which tracks every row.
pub fn finish_run(
    case: &Case,
    bed: &Bed,
    manifest: &Manifest,
    out: Outputs,
    dir: &Path,
    provenance: Provenance,
    end: &ProcessEnd,
) -> Result<RunResult, ExternalError> {
    let c = case.container();
    let h = manifest.h;
    let surface = manifest.surface_height;
    let initial = &bed.particles;
    let run_err = |e: rundir::RunError| ExternalError::Parse { path: dir.to_path_buf(), message: e.to_string() };
    let lookup = |id: u32| {
        initial
            .id
            .get(id as usize)
            .filter(|&&k| k == id)
            .map(|_| initial.pos[id as usize])
            .or_else(|| initial.id.iter().position(|&k| k == id).map(|i| initial.pos[i]))
    };
    let mut tracker = CrossingTracker::default();
    tracker.update(initial, &c, 0.0, case.impact_point);
    let (mut max_ov, mut n_ov) = grain_overlaps(initial, 0.03);
    let mut series = vec![SeriesRow {
        t_s: 0.0,
        tip_z_m: manifest.tip0,
        vz_m_s: -case.impact_speed,
        fz_n: 0.0,
        depth_mm: (surface - manifest.tip0) * 1e3,
        ejected_g: crate::metrics::ejected(initial, &c, &lookup).mass * 1e3,
        kinetic_j: kinetic_energy(initial),
    }];
    rundir::write_snapshot(dir, "initial", initial, &lookup).map_err(run_err)?;
    let mut frame_metrics = std::collections::HashMap::new();
    for (f, p) in &out.frames {
        let t = f.step as f64 * h;
        tracker.update(p, &c, t, case.impact_point);
        let (m, n) = grain_overlaps(p, 0.03);
        max_ov = max_ov.max(m);
        n_ov += n;
        let lost_mass: f64 = lost(initial, p, &c).1;
        frame_metrics
            .insert(f.step, ((crate::metrics::ejected(p, &c, &lookup).mass + lost_mass) * 1e3, kinetic_energy(p)));
        for label in &f.labels {
            rundir::write_snapshot(dir, label, p, &lookup).map_err(run_err)?;
        }
    }
    for row in &out.trajectory {
        let step = (row[0] / h).round() as u64;
        let (ej, ke) = frame_metrics.get(&step).copied().unwrap_or((f64::NAN, f64::NAN));
        series.push(SeriesRow {
            t_s: row[0],
            tip_z_m: row[1],
            vz_m_s: row[2],
            fz_n: row[3],
            depth_mm: (surface - row[1]) * 1e3,
            ejected_g: ej,
            kinetic_j: ke,
        });
    }
    let (_, final_p) = out
        .frames
        .iter()
        .find(|(f, _)| f.labels.iter().any(|l| l == "final"))
        .ok_or_else(|| ExternalError::Parse { path: dir.to_path_buf(), message: "no final frame".into() })?;
    let depth_max = series.iter().map(|r| r.depth_mm * 1e-3).fold(f64::NEG_INFINITY, f64::max);
    let last_t = series.last().map_or(0.0, |r| r.t_s);
    let packing = crate::bed::packing(initial, &case.bed);
    let result = rundir::build_result(&RunRecord {
        case,
        initial: &lookup,
        final_state: final_p,
        series: &series,
        crossings: &tracker.crossings,
        packing,
        depth_max,
        n_grains: initial.len(),
        steps: manifest.schedule.max_steps,
        sim_time: last_t,
        wall_time: end.wall_s,
        max_overlap_ratio: max_ov,
        overlaps_above_warn: n_ov,
        lost: lost(initial, final_p, &c),
        final_state_hash: String::new(),
        status: Status::Ok,
        failure: None,
        stop_reason: "max_time".into(),
        provenance,
    });
    let result = RunResult { peak_rss_bytes: end.peak_rss_bytes, ..result };
    rundir::write_series(&dir.join("series.csv"), &series).map_err(run_err)?;
    rundir::write_result(dir, &result).map_err(run_err)?;
    Ok(result)
}

/// Grains of `initial` that started in the container `c` and are missing from `now` (the code
/// deleted them on leaving its box): count and mass (kg).
fn lost(initial: &Particles, now: &Particles, c: &crate::metrics::Container) -> (usize, f64) {
    let present: std::collections::HashSet<u32> = now.id.iter().copied().collect();
    (0..initial.len())
        .filter(|&i| !present.contains(&initial.id[i]) && c.holds(initial.pos[i]))
        .fold((0, 0.0), |a, i| (a.0 + 1, a.1 + initial.mass[i]))
}

/// Runs `case` on `bed` in `engine`, writing the run directory `dir`. A missing binary or an
/// unsupported case is an error; a code that crashes, times out, logs an error or leaves an
/// output missing or malformed gives a result with status `failed` and the log's tail.
pub fn run(engine: Engine, case: &Case, bed: &Bed, dir: &Path, opts: &RunOptions) -> Result<RunResult, ExternalError> {
    locate(engine)?;
    let deck = deck(engine, case, bed, &opts.deck)?;
    execute(engine, case, bed, &deck, dir, opts)
}

/// Fingerprint of what an external code runs (hex SHA-256): every deck file except the manifest
/// `deck.json`, with whole-line `#` comments removed (both codes' comment syntax). Two cases whose
/// decks share it differ only in native-only options, names and descriptions, so one run of the
/// code serves both (see [`execute_from`]).
pub fn deck_fingerprint(deck: &Deck) -> String {
    let mut text = String::new();
    for (name, body) in deck.files.iter().filter(|(n, _)| n != "deck.json") {
        text.push_str(name);
        text.push('\n');
        for line in body.lines().filter(|l| !l.trim_start().starts_with('#')) {
            text.push_str(line);
            text.push('\n');
        }
    }
    crate::provenance::sha256_hex(text)
}

/// Writes `deck` into `dir/deck`, runs it and builds the result (see [`run`]).
pub fn execute(
    engine: Engine,
    case: &Case,
    bed: &Bed,
    deck: &Deck,
    dir: &Path,
    opts: &RunOptions,
) -> Result<RunResult, ExternalError> {
    let binary = locate(engine)?;
    let deck_dir = prepare_dir(case, deck, dir)?;
    let log = dir.join("log");
    let started = crate::provenance::utc_now();
    let mut cmd = match engine {
        Engine::Liggghts => liggghts::run::command(&binary, &deck.manifest, opts.deck.threads, opts.launcher),
        Engine::Yade => yade::run::command(&binary, &deck.manifest, opts.deck.threads),
        Engine::Native => unreachable!("locate refuses the native engine"),
    };
    cmd.current_dir(&deck_dir);
    let end = supervise(engine, &mut cmd, &log, opts)?;
    finish_part(&Part { engine, case, bed, deck, dir, opts }, end, None, started)
}

/// What every stage of an external run refers to: the code, the case on its bed, the deck that
/// started the run, the run directory and the options.
struct Part<'a> {
    engine: Engine,
    case: &'a Case,
    bed: &'a Bed,
    deck: &'a Deck,
    dir: &'a Path,
    opts: &'a RunOptions,
}

/// Runs one part of an external run (the whole run, or its continuation from a restart).
fn supervise(
    engine: Engine,
    cmd: &mut std::process::Command,
    log: &Path,
    opts: &RunOptions,
) -> Result<ProcessEnd, ExternalError> {
    let mut end = run_process(cmd, log, opts.wall_limit, &opts.stop)?;
    if engine == Engine::Liggghts && opts.launcher == Launcher::Srun {
        // Ranks started by srun are processes of Slurm's step daemon, not of the run's process
        // group: their memory is not measured (what was sampled is srun's own).
        end.peak_rss_bytes = None;
    }
    Ok(end)
}

/// Ends a part of an external run: a stop request or the wall-time limit leaves a checkpoint
/// when the code has written a restart ([`ExternalError::Stopped`] when it has not, or writes
/// none); a finished code is collected into the result. `prior` is the checkpoint the part
/// continued from.
fn finish_part(
    part: &Part,
    mut end: ProcessEnd,
    prior: Option<&ExternalCheckpoint>,
    started: String,
) -> Result<RunResult, ExternalError> {
    let Part { engine, dir, opts, .. } = *part;
    let cause = match (end.stopped_by, end.timed_out) {
        (Some(signal), _) => Some(crate::stop::describe_cause(signal)),
        (None, true) => Some(format!("wall-time limit of {:.0} s", opts.wall_limit.as_secs_f64())),
        _ => None,
    };
    if let Some(cause) = cause
        && opts.deck.restart_every.is_some()
        && let Some(r) = checkpoint_external(part, &end, prior, &started, &cause)?
    {
        return Ok(r);
    }
    if let Some(signal) = end.stopped_by {
        return Err(ExternalError::Stopped {
            engine: engine.name().to_string(),
            cause: crate::stop::describe_cause(signal),
            signal,
        });
    }
    let part_wall = end.wall_s;
    end.wall_s += prior.map_or(0.0, |p| p.wall_s);
    let r = collect(part, &end, started.clone(), prior.is_some())?;
    if r.status == Status::Ok {
        // Done: the checkpoint and the restart files are of no further use.
        rundir::remove_checkpoint(dir);
        for f in restart_files(engine) {
            let _ = std::fs::remove_file(dir.join("deck").join(f));
        }
    } else if opts.deck.restart_every.is_some() {
        // A failed part may have written restarts over the one the checkpoint names: the
        // checkpoint names its last one instead, so the run can still be continued.
        write_checkpoint(part, part_wall, prior, &started)?;
    }
    Ok(r)
}

/// Writes the checkpoint naming the code's last complete restart of the log, if there is one.
fn write_checkpoint(
    part: &Part,
    part_wall: f64,
    prior: Option<&ExternalCheckpoint>,
    started: &str,
) -> Result<Option<(ExternalCheckpoint, String)>, ExternalError> {
    let Part { engine, case, bed, deck, dir, opts } = *part;
    let log = dir.join("log");
    let text = std::fs::read(&log).map(|b| String::from_utf8_lossy(&b).into_owned()).unwrap_or_default();
    let Some((step, file)) = last_restart(&text) else { return Ok(None) };
    let path = dir.join("deck").join(&file);
    let bytes = std::fs::read(&path).map_err(io_err(&path))?;
    let cp = ExternalCheckpoint {
        engine,
        case_hash: case.hash(),
        bed_content_hash: bed.meta.content_hash.clone(),
        deck_fingerprint: prior.map_or_else(|| deck_fingerprint(deck), |p| p.deck_fingerprint.clone()),
        deck: opts.deck.clone(),
        step,
        restart_file: file,
        restart_sha256: crate::provenance::sha256_hex(&bytes),
        wall_s: prior.map_or(0.0, |p| p.wall_s) + part_wall,
        started_utc: started.to_string(),
    };
    let body = postcard::to_stdvec(&cp).expect("checkpoint serialises");
    let cpath = dir.join("checkpoint.bin");
    crate::atomic::write(&cpath, &crate::checkpoint::frame(EXT_TAG, &body)).map_err(io_err(&cpath))?;
    Ok(Some((cp, text)))
}

/// Tag of external-run checkpoints ([`crate::checkpoint`]).
pub const EXT_TAG: &[u8; 8] = b"EJ-EXT  ";

/// What a stopped external run needs to continue, saved in its checkpoint.bin; the code's own
/// restart file stays in `deck/out/`, named and hashed here.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExternalCheckpoint {
    /// Engine.
    pub engine: Engine,
    /// Hash of the resolved case.
    pub case_hash: String,
    /// Content hash of the bed.
    pub bed_content_hash: String,
    /// [`deck_fingerprint`] of the deck that started the run: a build that generates another
    /// deck for the case cannot continue it.
    pub deck_fingerprint: String,
    /// Deck options of the run.
    pub deck: DeckOptions,
    /// Step of the restart.
    pub step: u64,
    /// The restart file, relative to the deck directory.
    pub restart_file: String,
    /// SHA-256 of the restart file (hex), checked before it is read.
    pub restart_sha256: String,
    /// Wall-clock time of the parts so far (s).
    pub wall_s: f64,
    /// When the run's first part started (UTC).
    pub started_utc: String,
}

/// After a stopped part: the checkpoint naming the code's last complete restart, and the interim
/// result (status `interrupted`); `None` if the code had written no restart yet.
fn checkpoint_external(
    part: &Part,
    end: &ProcessEnd,
    prior: Option<&ExternalCheckpoint>,
    started: &str,
    cause: &str,
) -> Result<Option<RunResult>, ExternalError> {
    let Part { engine, case, bed, deck, dir, opts } = *part;
    let Some((cp, text)) = write_checkpoint(part, end.wall_s, prior, started)? else {
        return Ok(None);
    };
    let (step, wall_s) = (cp.step, cp.wall_s);
    let prov = provenance(engine, case, bed, opts, &text, started.to_string(), prior.is_some());
    let r = RunResult {
        status: Status::Interrupted,
        failure: None,
        stop_reason: format!("interrupted ({cause})"),
        steps: step,
        sim_time_s: step as f64 * deck.manifest.h,
        n_grains: bed.particles.len(),
        peak_rss_bytes: end.peak_rss_bytes,
        ..rundir::failed_result(case, "", prov, wall_s)
    };
    rundir::write_result(dir, &r)
        .map_err(|e| ExternalError::Parse { path: dir.to_path_buf(), message: e.to_string() })?;
    Ok(Some(r))
}

/// Continues the stopped external run in `dir` from its checkpoint (case.json, checkpoint.bin
/// and the restart file it names), on `bed`, the bed it started on. The code's deck must be the
/// one that started the run and the restart file must be the one the checkpoint hashed.
pub fn resume(dir: &Path, bed: &Bed, opts: &RunOptions) -> Result<RunResult, ExternalError> {
    let cpath = dir.join("checkpoint.bin");
    let bytes = std::fs::read(&cpath).map_err(io_err(&cpath))?;
    let bad = |message: String| ExternalError::Parse { path: cpath.clone(), message };
    let cp: ExternalCheckpoint = crate::checkpoint::decode(EXT_TAG, &bytes).map_err(bad)?;
    let case_path = dir.join("case.json");
    let text = std::fs::read_to_string(&case_path).map_err(io_err(&case_path))?;
    let case: Case = serde_json::from_str(&text)
        .map_err(|e| ExternalError::Parse { path: case_path.clone(), message: e.to_string() })?;
    if case.hash() != cp.case_hash {
        return Err(bad(format!("case.json hashes to {}, the run started from case {}", case.hash(), cp.case_hash)));
    }
    if bed.meta.content_hash != cp.bed_content_hash {
        return Err(bad(format!(
            "the bed given has content hash {}, the run started on {}",
            bed.meta.content_hash, cp.bed_content_hash
        )));
    }
    let engine = cp.engine;
    let binary = locate(engine)?;
    let deck_opts = DeckOptions { threads: opts.deck.threads, ..cp.deck.clone() };
    let fresh = deck(engine, &case, bed, &deck_opts)?;
    if deck_fingerprint(&fresh) != cp.deck_fingerprint {
        return Err(bad(
            "this build generates another deck for the case than the one that started the run; continue it with the build that started it".into(),
        ));
    }
    let deck_dir = dir.join("deck");
    let rpath = deck_dir.join(&cp.restart_file);
    let restart = std::fs::read(&rpath).map_err(io_err(&rpath))?;
    if crate::provenance::sha256_hex(&restart) != cp.restart_sha256 {
        return Err(ExternalError::Parse {
            path: rpath,
            message: "damaged restart file: its SHA-256 does not match the one recorded in the checkpoint".into(),
        });
    }
    let start = Start::Restart { step: cp.step, file: cp.restart_file.clone() };
    let cont = match engine {
        Engine::Liggghts => liggghts::deck::generate_from(&case, bed, &deck_opts, &start)?,
        Engine::Yade => yade::deck::generate_from(&case, bed, &deck_opts, &start)?,
        Engine::Native => unreachable!("external checkpoints only"),
    };
    let (name, input) = cont.files.iter().find(|(n, _)| *n == cont.manifest.input).expect("the input is in the deck");
    let ipath = deck_dir.join(name);
    crate::atomic::write(&ipath, input.as_bytes()).map_err(io_err(&ipath))?;
    // What parts after this restart wrote (a part continued from it and stopped again before its
    // next restart) is run again.
    let mut cmd = match engine {
        Engine::Liggghts => {
            for s in liggghts::parse::trajectory_starts(&deck_dir)?.into_iter().filter(|&s| s > cp.step) {
                let _ = std::fs::remove_file(deck_dir.join(liggghts::deck::traj_file(s)));
            }
            liggghts::run::command(&binary, &cont.manifest, deck_opts.threads, opts.launcher)
        }
        _ => {
            yade::parse::keep_trajectory_to(&deck_dir, cp.step, case.h)?;
            yade::run::command(&binary, &cont.manifest, deck_opts.threads)
        }
    };
    cmd.current_dir(&deck_dir);
    let end = supervise(engine, &mut cmd, &dir.join("log"), opts)?;
    let opts = RunOptions { deck: deck_opts, ..opts.clone() };
    let part = Part { engine, case: &case, bed, deck: &fresh, dir, opts: &opts };
    finish_part(&part, end, Some(&cp), cp.started_utc.clone())
}

/// The result of `deck` built from the outputs of an earlier, successful run of a deck with the
/// same [`deck_fingerprint`] in run directory `from`: its log and `deck/out/` are copied into
/// `dir` (next to this case's own deck) and parsed for this case, without running the code again.
/// The wall time, peak memory and start time are the earlier run's.
pub fn execute_from(
    engine: Engine,
    case: &Case,
    bed: &Bed,
    deck: &Deck,
    dir: &Path,
    opts: &RunOptions,
    from: &Path,
) -> Result<RunResult, ExternalError> {
    let earlier = rundir::read_result(from)
        .map_err(|e| ExternalError::Parse { path: from.to_path_buf(), message: e.to_string() })?;
    if from == dir || earlier.status != Status::Ok {
        return Err(ExternalError::Parse {
            path: from.to_path_buf(),
            message: "only a successful run in another directory can be reused".into(),
        });
    }
    let deck_dir = prepare_dir(case, deck, dir)?;
    let (src_out, dst_out) = (from.join("deck").join("out"), deck_dir.join("out"));
    for entry in std::fs::read_dir(&src_out).map_err(io_err(&src_out))? {
        let entry = entry.map_err(io_err(&src_out))?;
        let to = dst_out.join(entry.file_name());
        std::fs::copy(entry.path(), &to).map_err(io_err(&to))?;
    }
    std::fs::copy(from.join("log"), dir.join("log")).map_err(io_err(&dir.join("log")))?;
    let end = ProcessEnd {
        code: Some(0),
        timed_out: false,
        stopped_by: None,
        wall_s: earlier.wall_time_s,
        peak_rss_bytes: earlier.peak_rss_bytes,
    };
    collect(&Part { engine, case, bed, deck, dir, opts }, &end, earlier.provenance.started_utc.clone(), false)
}

/// Creates `dir` with the case and a fresh `deck/` (its `out/` empty), without a result, log or
/// checkpoint of an earlier run; returns the deck directory.
fn prepare_dir(case: &Case, deck: &Deck, dir: &Path) -> Result<PathBuf, ExternalError> {
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    rundir::remove_earlier_run(dir);
    let _ = std::fs::remove_file(dir.join("log"));
    let case_json = serde_json::to_string_pretty(case).expect("case serialises");
    crate::atomic::write(&dir.join("case.json"), case_json.as_bytes()).map_err(io_err(dir))?;
    let deck_dir = dir.join("deck");
    if deck_dir.exists() {
        std::fs::remove_dir_all(&deck_dir).map_err(io_err(&deck_dir))?;
    }
    deck.write(&deck_dir)?;
    Ok(deck_dir)
}

/// The code's version as its log states it ("unknown" if it does not).
fn engine_version(engine: Engine, log: &str) -> String {
    match engine {
        Engine::Liggghts => liggghts::parse::version(log),
        Engine::Yade => yade::parse::version(log),
        Engine::Native => unreachable!("external runs only"),
    }
    .unwrap_or_else(|| "unknown".into())
}

/// Provenance of an external run whose log reads `log`.
fn provenance(
    engine: Engine,
    case: &Case,
    bed: &Bed,
    opts: &RunOptions,
    log: &str,
    started: String,
    resumed: bool,
) -> Provenance {
    Provenance {
        engine: engine.name().into(),
        engine_version: engine_version(engine, log),
        ejecta_version: crate::provenance::VERSION.into(),
        git_rev: crate::provenance::GIT_REV.into(),
        case_hash: case.hash(),
        bed_recipe_hash: bed.meta.recipe_hash.clone(),
        bed_content_hash: bed.meta.content_hash.clone(),
        threads: opts.deck.threads.max(1),
        started_utc: started,
        command: opts.command.clone(),
        resumed,
    }
}

/// Checks the finished process and its log, parses the outputs in `dir/deck/out` and writes the
/// run's result (status `failed` with the log's tail on any error).
fn collect(part: &Part, end: &ProcessEnd, started: String, resumed: bool) -> Result<RunResult, ExternalError> {
    let Part { engine, case, bed, deck, dir, opts } = *part;
    let deck_dir = dir.join("deck");
    let log = dir.join("log");
    let log_text = std::fs::read(&log).map(|b| String::from_utf8_lossy(&b).into_owned()).unwrap_or_default();
    let provenance = provenance(engine, case, bed, opts, &log_text, started, resumed);
    let failure = if end.timed_out {
        Some(format!("killed after the wall-clock limit of {:.0} s", opts.wall_limit.as_secs_f64()))
    } else if end.code != Some(0) {
        Some(format!("{} exited with {:?}", engine.name(), end.code))
    } else {
        match engine {
            Engine::Liggghts => liggghts::parse::log_error(liggghts::parse::last_part(&log_text)),
            Engine::Yade => yade::parse::log_error(yade::parse::last_part(&log_text)),
            Engine::Native => unreachable!("external runs only"),
        }
    };
    let parsed = match failure {
        Some(f) => Err(f),
        None => match engine {
            Engine::Liggghts => liggghts::parse::outputs(&deck_dir, &deck.manifest),
            Engine::Yade => yade::parse::outputs(&deck_dir, &deck.manifest),
            Engine::Native => unreachable!("external runs only"),
        }
        .map_err(|e| format!("output unusable: {e}")),
    };
    match parsed {
        Ok(out) => finish_run(
            case,
            bed,
            &deck.manifest,
            Outputs { version: provenance.engine_version.clone(), ..out },
            dir,
            provenance,
            end,
        ),
        Err(reason) => {
            let msg = format!("{reason}\n--- last lines of {} ---\n{}", log.display(), log_tail(&log, 30));
            let r = RunResult {
                peak_rss_bytes: end.peak_rss_bytes,
                ..rundir::failed_result(case, &msg, provenance, end.wall_s)
            };
            rundir::write_result(dir, &r)
                .map_err(|e| ExternalError::Parse { path: dir.to_path_buf(), message: e.to_string() })?;
            Ok(r)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The decks say which case options only the native engine has (they always run to max_time).
    #[test]
    fn decks_name_the_native_only_options() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let fast = Case::from_file(&root.join("cases/paper/baseline-5mm-ps2-cone90-fast.toml")).unwrap();
        let n = native_only_notes(Engine::Yade, &fast);
        assert!(n[0].contains("max_time = 1.0 s") && n[0].contains("(reach)"), "{n:?}");
        assert!(n.iter().any(|l| l.contains("sleep_speed = 0.0001 m/s")), "{n:?}");
        let base = Case::from_file(&root.join("cases/paper/baseline-5mm-ps2-cone90.toml")).unwrap();
        assert_eq!(native_only_notes(Engine::Liggghts, &base).len(), 1, "only the run length");
        let yk = Case::from_file(&root.join("cases/diagnostics/friction-split/base.toml")).unwrap();
        assert!(native_only_notes(Engine::Liggghts, &yk).iter().any(|l| l.contains("kt_convention")));
        assert!(
            !native_only_notes(Engine::Yade, &yk).iter().any(|l| l.contains("kt_convention")),
            "YADE runs its own k_s"
        );
    }

    #[test]
    fn liggghts_dump_parses_grains_only() {
        let text = "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n\
ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz radius mass \n\
1 1 0.1 0.2 0.3 1 2 3 4 5 6 0.0025 0.000163 \n2 4 0 0 0 0 0 0 0 0 0 0.0005 0.0047 \n";
        let p = parse_frame(text, Path::new("x"), 1).unwrap();
        assert_eq!(p.len(), 1);
        assert_eq!(p.id[0], 0);
        assert_eq!(p.omega[0], glam::DVec3::new(4.0, 5.0, 6.0));
    }

    #[test]
    fn schedule_puts_snapshots_on_the_series_stride() {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/cases/ci/cone90-ps2.toml")).unwrap();
        let mut case = Case::from_toml(&text, Path::new("ci.toml")).unwrap();
        case.run.snapshot_times = vec![0.01];
        let s = Schedule::of(&case, 4);
        assert!(s.frames.iter().all(|f| f.step % s.every == 0 || f.step == s.max_steps));
        assert_eq!(s.frames.last().unwrap().labels, vec!["final".to_string()]);
        let snap = s.frames.iter().find(|f| f.labels.contains(&"t0.010000".to_string())).unwrap();
        assert!((snap.step as f64 * case.h - 0.01).abs() <= s.every as f64 * case.h);
    }

    #[test]
    fn overlaps_of_two_touching_grains() {
        let mut p = Particles::default();
        p.push(glam::DVec3::ZERO, glam::DVec3::ZERO, 1.0, 1.0, 0);
        p.push(glam::DVec3::new(1.9, 0.0, 0.0), glam::DVec3::ZERO, 1.0, 1.0, 0);
        let (m, n) = grain_overlaps(&p, 0.03);
        assert!((m - 0.1).abs() < 1e-12 && n == 1);
    }
}
