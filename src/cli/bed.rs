//! `ejecta bed CASE`: prepare or fetch the cached bed, print its packing fraction.

use super::progress::Bar;
use super::{InputError, Outcome};
use ejecta::bed::{self, Bed};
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
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let case = Case::from_file(&a.case)?;
    let dir = a.beds.unwrap_or_else(bed::cache_dir);
    let (csv, json) = bed::cache_paths(&dir, &case.bed);
    let cached = if a.force { None } else { Bed::load_cached(&dir, &case.bed)? };
    let b = match cached {
        Some(b) => {
            eprintln!("using cached bed {}", csv.display());
            b
        }
        None => {
            eprintln!("preparing bed {} ({} grains poured)", csv.display(), case.bed.n_poured);
            let mut bar = Bar::new(a.quiet);
            let mut b = bed::prepare::prepare(&case.bed, a.threads, &mut bar).map_err(|e| anyhow::anyhow!(e))?;
            b.write(&csv, &json)?;
            b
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
