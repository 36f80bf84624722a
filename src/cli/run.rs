//! `ejecta run CASE [--engine native|liggghts|yade] [--out DIR] [--threads N] [--json]` and
//! `ejecta run --resume DIR`. External engines: `--threads` is the MPI ranks (LIGGGHTS)
//! or OpenMP threads (YADE), `--wall-limit` the hard wall-clock limit (default 6 h), `--launcher
//! srun` starts LIGGGHTS' ranks as a Slurm job step.
//!
//! A native run stopped by SIGINT, SIGTERM or `--checkpoint-signal` ([`super::signals`]) writes
//! a checkpoint and an interim result.json (status `interrupted`) and exits 3; `--resume`
//! continues it bit for bit. A LIGGGHTS or YADE run given `--checkpoint-every` writes restart
//! files as it goes (one per hundredth of its steps, or per series sample with 0); stopped, it
//! keeps the last complete one in a checkpoint, and `--resume` continues from it (`--bed`/`--beds`
//! as for the first part).

use super::progress::Bar;
use super::signals::{self, SignalArgs};
use super::{InputError, Outcome};
use anyhow::{Context, anyhow};
use ejecta::bed::{self, Bed};
use ejecta::case::Case;
use ejecta::external::{self, Engine};
use ejecta::rundir::{self, RunResult, Status};
use ejecta::runner::native;
use ejecta::stop::StopRequest;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Case file (TOML).
    #[arg(required_unless_present = "resume")]
    case: Option<PathBuf>,
    /// Engine.
    #[arg(long, default_value = "native", value_parser = ["native", "liggghts", "yade"])]
    engine: String,
    /// Run directory (default runs/<case>/<engine>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Threads (0 = all cores; external engines: MPI ranks or OpenMP threads, 0 = serial).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Print result.json to stdout.
    #[arg(long)]
    json: bool,
    /// Write a checkpoint every this many wall-clock seconds (0 = at every series sample;
    /// LIGGGHTS and YADE: given at all, a restart file at every hundredth of the run's steps, or
    /// at every series sample with 0).
    #[arg(long)]
    checkpoint_every: Option<f64>,
    /// Continue the run in this directory from its checkpoint.
    #[arg(long, conflicts_with = "case")]
    resume: Option<PathBuf>,
    /// Stop after this many wall-clock seconds, leaving a checkpoint to resume from (external
    /// engines: kill the code; with --checkpoint-every its last restart becomes the checkpoint,
    /// otherwise the run fails).
    #[arg(long)]
    wall_limit: Option<f64>,
    /// Bed cache directory (default: $EJECTA_BED_DIR or ./beds).
    #[arg(long)]
    beds: Option<PathBuf>,
    /// Use this bed file (CSV with its .json sidecar) instead of the cache.
    #[arg(long)]
    bed: Option<PathBuf>,
    /// No progress output.
    #[arg(long)]
    quiet: bool,
    /// Check the stop rule (native): run on to `run.max_time` past the moment the rule fires and
    /// report every grain whose fate changed afterwards (result.json `stop_check`); exits 1 if one
    /// did or if the rule never fired.
    #[arg(long)]
    check_stop: bool,
    /// How LIGGGHTS' ranks are started: `mpirun -np N`, or `srun --ntasks N` as a job step of the
    /// Slurm allocation this run is in (the Slurm executor's choice for LIGGGHTS members).
    #[arg(long, default_value = "mpirun", value_parser = ["mpirun", "srun"])]
    launcher: String,
    #[command(flatten)]
    signals: SignalArgs,
}

/// The tag of the checkpoint in `dir` (native `EJ-RUN  `, external `EJ-EXT  `).
fn checkpoint_tag(dir: &Path) -> Result<[u8; 8], InputError> {
    use std::io::Read;
    let path = dir.join("checkpoint.bin");
    let mut tag = [0u8; 8];
    let mut f = std::fs::File::open(&path)
        .map_err(|_| anyhow!("{} has no checkpoint.bin (or checkpoint.bin.gz) to resume from", dir.display()))?;
    // A shorter file is left to the checkpoint's own checks (truncated).
    let _ = f.read(&mut tag);
    Ok(tag)
}

pub(crate) fn secs(name: &str, v: Option<f64>) -> Result<Option<Duration>, InputError> {
    match v {
        None => Ok(None),
        Some(s) if s.is_finite() && s >= 0.0 => Ok(Some(Duration::from_secs_f64(s))),
        Some(s) => Err(anyhow!("{name} must be a non-negative number of seconds, got {s}").into()),
    }
}

/// The bed for a case: an explicit file, or the cache (prepared on first use; `Err(outcome)`
/// if `stop` stopped the preparation, which continues from its checkpoint next time).
pub fn load_bed(
    case: &Case,
    bed_file: Option<&Path>,
    beds: Option<&Path>,
    threads: usize,
    quiet: bool,
    stop: &StopRequest,
) -> Result<Result<Bed, Outcome>, InputError> {
    if let Some(f) = bed_file {
        let json = f.with_extension("json");
        return Ok(Ok(Bed::read(f, &json, Some(&case.bed.hash()))?));
    }
    let dir = beds.map(Path::to_path_buf).unwrap_or_else(bed::cache_dir);
    if let Some(b) = Bed::load_cached(&dir, &case.bed)? {
        return Ok(Ok(b));
    }
    eprintln!("bed not cached; preparing it once (later runs reuse it)");
    let opts = bed::prepare::PrepOptions {
        threads,
        checkpoint: Some(bed::prepare::checkpoint_path(&dir, &case.bed)),
        stop: stop.clone(),
        ..Default::default()
    };
    super::bed::prepare_into_cache(case, &dir, &opts, quiet)
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    // Native runs (and the bed preparation of any run) stop with a checkpoint on a signal; an
    // external code is stopped (its process group: it never outlives ejecta) and the run exits
    // with 128 + the signal's number, leaving no result.
    let external_engine = Engine::from_name(&a.engine).filter(|e| e.is_external());
    if let Some(dir) = &a.resume
        && ejecta::rundir::unpack_checkpoint(dir)?
    {
        eprintln!("{}: checkpoint.bin.gz decompressed into checkpoint.bin", dir.display());
    }
    let resume_external = match &a.resume {
        Some(dir) => checkpoint_tag(dir)? == *external::EXT_TAG,
        None => false,
    };
    let restarts = external_engine.is_some() && a.checkpoint_every.is_some();
    let what = match external_engine {
        Some(e) if a.resume.is_none() && !restarts => format!(
            "stopping {e} (its bed preparation: with a checkpoint); without --checkpoint-every it cannot be resumed (again to exit at once)"
        ),
        Some(e) if a.resume.is_none() => {
            format!("stopping {e}; its last restart becomes the checkpoint (again to exit at once)")
        }
        _ => signals::CHECKPOINT.to_string(),
    };
    let stop = signals::install(a.signals.checkpoint_signal, &what)?;
    let opts = native::Options {
        threads: a.threads,
        checkpoint_every: secs("--checkpoint-every", a.checkpoint_every)?,
        command: std::env::args().collect::<Vec<_>>().join(" "),
        wall_limit: secs("--wall-limit", a.wall_limit)?,
        stop: stop.clone(),
        check_stop: a.check_stop,
    };
    let mut bar = Bar::new(a.quiet);
    let launcher = external::Launcher::from_name(&a.launcher).expect("clap checked the launcher");
    let external_opts = |restart_every: Option<u64>| external::RunOptions {
        deck: external::DeckOptions { threads: a.threads.max(1), restart_every, ..Default::default() },
        wall_limit: opts.wall_limit.unwrap_or(external::RunOptions::default().wall_limit),
        command: opts.command.clone(),
        stop: stop.clone(),
        launcher,
    };
    let (result, dir): (RunResult, PathBuf) = if let Some(dir) = &a.resume {
        if resume_external {
            let case_path = dir.join("case.json");
            let case: Case = serde_json::from_str(
                &std::fs::read_to_string(&case_path).with_context(|| format!("reading {}", case_path.display()))?,
            )
            .with_context(|| format!("{} is not a resolved case", case_path.display()))?;
            let bed = match load_bed(&case, a.bed.as_deref(), a.beds.as_deref(), a.threads, a.quiet, &stop)? {
                Ok(b) => b,
                Err(stopped) => return Ok(stopped),
            };
            let result = match external::resume(dir, &bed, &external_opts(None)) {
                Err(external::ExternalError::Stopped { signal, .. }) => {
                    return Ok(Outcome::Stopped(signals::exit_code(signal)));
                }
                r => r?,
            };
            (result, dir.clone())
        } else {
            (native::resume(dir, &opts, &mut bar)?, dir.clone())
        }
    } else {
        let path = a.case.as_ref().context("a case file is required")?;
        let case = Case::from_file(path)?;
        let bed = match load_bed(&case, a.bed.as_deref(), a.beds.as_deref(), a.threads, a.quiet, &stop)? {
            Ok(b) => b,
            Err(stopped) => return Ok(stopped),
        };
        let dir = a.out.clone().unwrap_or_else(|| PathBuf::from("runs").join(&case.name).join(&a.engine));
        let result = match external_engine {
            None => native::run(&case, &bed, &dir, &opts, &mut bar)?,
            Some(engine) => {
                // A missing binary or an unsupported case is a usage error (exit 2); a failed run
                // is a result with status failed (exit 1).
                external::locate(engine)?;
                let every = a.checkpoint_every.filter(|_| restarts).map(|s| external::restart_every(&case, s == 0.0));
                let ropts = external_opts(every);
                if !a.quiet {
                    eprintln!("running {} in {}", engine.name(), dir.display());
                }
                match external::run(engine, &case, &bed, &dir, &ropts) {
                    Err(external::ExternalError::Stopped { signal, .. }) => {
                        eprintln!(
                            "{engine} stopped by {} before a restart; {} holds no result (run it again)",
                            ejecta::stop::describe_cause(signal),
                            dir.display()
                        );
                        return Ok(Outcome::Stopped(signals::exit_code(signal)));
                    }
                    r => r?,
                }
            }
        };
        (result, dir)
    };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&result)?);
    } else {
        print_summary(&result);
    }
    Ok(match result.status {
        Status::Ok if result.stop_check.as_ref().is_some_and(|c| !c.held()) => Outcome::Failed,
        Status::Ok => Outcome::Ok,
        Status::Interrupted => {
            eprintln!(
                "{}: checkpoint written at t = {:.4} s; continue with `ejecta run --resume {}`",
                result.stop_reason,
                result.sim_time_s,
                dir.display()
            );
            Outcome::Interrupted
        }
        _ => Outcome::Failed,
    })
}

fn print_summary(r: &RunResult) {
    println!("case                  {}", r.case);
    println!("engine                {} ({})", r.provenance.engine, r.provenance.engine_version);
    println!(
        "status                {:?}{}",
        r.status,
        r.failure.as_deref().map(|f| format!(" ({f})")).unwrap_or_default()
    );
    println!("stop reason           {}", r.stop_reason);
    if let Some(c) = &r.stop_check {
        match (c.fired_at_s, c.ejected_mass_at_fire_g) {
            (Some(t), Some(m)) => println!(
                "stop check            rule `{}` fired at {t:.4} s with {m:.3} g ejected; after it {} grains left and {} returned: {}",
                c.rule,
                c.left_after.len(),
                c.returned_after.len(),
                if c.held() { "held" } else { "FAILED" }
            ),
            _ if r.status == Status::Interrupted => {
                println!("stop check            rule `{}` has not fired yet (the run goes on when resumed)", c.rule)
            }
            _ => println!("stop check            rule `{}` never fired before run.max_time: FAILED", c.rule),
        }
    }
    if r.status == Status::Interrupted && r.provenance.engine != Engine::Native.name() {
        // An external code's interim result holds no metrics: only the restart it stopped at.
        println!("simulated             {:.4} s in {} steps (its last restart)", r.sim_time_s, r.steps);
        println!("wall time             {:.1} s", r.wall_time_s);
        return;
    }
    println!(
        "ejected mass          {:.3} g ({} grains, {} lost from the box)",
        r.ejected_mass_g, r.ejected_grains, r.lost_grains
    );
    println!(
        "penetration depth     {:.2} mm final, {:.2} mm max",
        r.penetration_depth_mm_final, r.penetration_depth_mm_max
    );
    println!("packing fraction      {:.4} global, {:.4} core", r.packing_fraction_global, r.packing_fraction_core);
    println!("grains                {}", r.n_grains);
    println!("simulated             {:.4} s in {} steps", r.sim_time_s, r.steps);
    println!(
        "wall time             {:.1} s ({:.3e} particle-steps/s, {} threads)",
        r.wall_time_s, r.particle_steps_per_s, r.provenance.threads
    );
    println!(
        "max overlap           {:.2} % ({} contact-steps above 3 %)",
        r.max_overlap_percent, r.overlaps_above_3_percent
    );
    println!(
        "ejecta crossings      {} (median {:.3} m/s at {:.1}°)",
        r.ejecta.n_crossings, r.ejecta.median_speed_m_s, r.ejecta.median_angle_deg
    );
}

/// Reads a finished run's result (for other subcommands).
#[allow(dead_code)]
pub fn read(dir: &Path) -> Result<RunResult, InputError> {
    Ok(rundir::read_result(dir)?)
}
