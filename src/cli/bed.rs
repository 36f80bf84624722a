//! `ejecta bed CASE`: prepare or fetch the cached bed, print its packing fraction. SIGINT,
//! SIGTERM and `--checkpoint-signal` stop a preparation with its checkpoint (exit 3).

use super::progress::Bar;
use super::run::secs;
use super::signals::{self, SignalArgs};
use super::{InputError, Outcome};
use ejecta::bed::{self, Bed, prepare};
use ejecta::case::Case;
use std::path::PathBuf;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Case file whose bed recipe is prepared.
    case: PathBuf,
    /// Bed cache directory (default: $EJECTA_BED_DIR or ./beds).
    #[arg(long)]
    beds: Option<PathBuf>,
    /// Threads (0 = all cores).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Prepare again even if a cached bed exists.
    #[arg(long)]
    force: bool,
    /// Print the bed's metadata as JSON.
    #[arg(long)]
    json: bool,
    /// No progress output.
    #[arg(long)]
    quiet: bool,
    /// Write a preparation checkpoint every this many wall-clock seconds (default 600). A
    /// preparation that stops (wall limit, crash, killed) continues from its checkpoint,
    /// `<cache>/<stem>.prep.ckpt`, when the same command runs again.
    #[arg(long)]
    checkpoint_every: Option<f64>,
    /// Stop after this many wall-clock seconds with a checkpoint (exit code 1); run the same
    /// command again to continue.
    #[arg(long, conflicts_with = "no_checkpoint")]
    wall_limit: Option<f64>,
    /// Neither read nor write a preparation checkpoint (a signal then stops the preparation
    /// without one: it starts over next time).
    #[arg(long)]
    no_checkpoint: bool,
    #[command(flatten)]
    signals: SignalArgs,
}

/// Prepares the bed of `case` into the cache `dir`, continuing from and writing the
/// preparation checkpoint unless `opts.checkpoint` is `None`. `Ok(Err(outcome))`: stopped by the
/// wall limit ([`Outcome::Failed`]) or the stop request ([`Outcome::Interrupted`]).
pub fn prepare_into_cache(
    case: &Case,
    dir: &std::path::Path,
    opts: &prepare::PrepOptions,
    quiet: bool,
) -> Result<Result<Bed, Outcome>, InputError> {
    let (csv, json) = bed::cache_paths(dir, &case.bed);
    std::fs::create_dir_all(dir).map_err(|e| anyhow::anyhow!("cannot create bed cache {}: {e}", dir.display()))?;
    match &opts.checkpoint {
        Some(c) if c.exists() => eprintln!("continuing the preparation of {} from {}", csv.display(), c.display()),
        _ => eprintln!("preparing bed {} ({} grains poured)", csv.display(), case.bed.n_poured),
    }
    let mut bar = Bar::new(quiet);
    match prepare::prepare_with(&case.bed, opts, &mut bar).map_err(|e| anyhow::anyhow!(e))? {
        prepare::Prepared::Done(mut b) => {
            b.write(&csv, &json)?;
            Ok(Ok(*b))
        }
        prepare::Prepared::Interrupted { stage, sim_time, checkpoint, cause } => {
            let (by, outcome) = match cause {
                prepare::StopCause::WallLimit => ("the wall limit".to_string(), Outcome::Interrupted),
                prepare::StopCause::Requested(why) => (why, Outcome::Interrupted),
            };
            match checkpoint {
                Some(c) => eprintln!(
                    "stopped by {by} in stage {stage} at {sim_time:.4} s simulated; checkpoint {}; run the same command again to continue",
                    c.display()
                ),
                None => eprintln!(
                    "stopped by {by} in stage {stage} at {sim_time:.4} s simulated; no checkpoint (--no-checkpoint), so the preparation starts over next time"
                ),
            }
            Ok(Err(outcome))
        }
    }
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let stop = signals::install(a.signals.checkpoint_signal, signals::CHECKPOINT)?;
    let case = Case::from_file(&a.case)?;
    let dir = a.beds.unwrap_or_else(bed::cache_dir);
    let (plain, _) = bed::cache_paths(&dir, &case.bed);
    let gz = bed::compressed_path(&plain);
    let csv = if !plain.exists() && gz.exists() { gz } else { plain };
    let cached = if a.force { None } else { Bed::load_cached(&dir, &case.bed)? };
    let b = match cached {
        Some(b) => {
            eprintln!("using cached bed {}", csv.display());
            b
        }
        None => {
            let opts = prepare::PrepOptions {
                threads: a.threads,
                checkpoint: (!a.no_checkpoint).then(|| prepare::checkpoint_path(&dir, &case.bed)),
                checkpoint_every: secs("--checkpoint-every", a.checkpoint_every)?,
                wall_limit: secs("--wall-limit", a.wall_limit)?,
                stop,
            };
            if a.force
                && let Some(c) = &opts.checkpoint
                && c.exists()
            {
                std::fs::remove_file(c).map_err(|e| anyhow::anyhow!("cannot remove {}: {e}", c.display()))?;
            }
            match prepare_into_cache(&case, &dir, &opts, a.quiet)? {
                Ok(b) => b,
                Err(stopped) => return Ok(stopped),
            }
        }
    };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&b.meta)?);
    } else {
        let p = &b.meta.packing;
        println!("bed              {}", csv.display());
        println!("recipe hash      {}", b.meta.recipe_hash);
        println!("grains           {}", b.meta.n_grains);
        println!("packing global   {:.4} (N V_grain / V_container)", p.global);
        println!(
            "packing core     {:.4} (r <= {:.4} m, {:.4} m <= z <= {:.4} m)",
            p.core, p.core_radius, p.core_z[0], p.core_z[1]
        );
        println!("surface height   {:.5} m (rim at {} m)", p.surface_height, b.meta.recipe.container_height);
        for s in &b.meta.stages {
            println!(
                "stage {:9} {:.4} s simulated, {} steps of {:.3e} s, k_n {:.3e} N/m, {:.0} s wall, {} grains, {}",
                s.name, s.sim_time, s.steps, s.h, s.kn, s.wall_s, s.n_grains, s.ended_by
            );
        }
    }
    Ok(Outcome::Ok)
}
