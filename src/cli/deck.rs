//! `ejecta deck liggghts|yade CASE --out DIR`: writes the external code's input deck for a case
//! and its bed (prepared or fetched from the cache like `ejecta run`).

use super::run::load_bed;
use super::{InputError, Outcome};
use anyhow::anyhow;
use ejecta::case::Case;
use ejecta::external::{self, DeckOptions, Engine};
use std::path::PathBuf;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Engine whose deck to write.
    #[arg(value_parser = ["liggghts", "yade"])]
    engine: String,
    /// Case file (TOML).
    case: PathBuf,
    /// Directory to write the deck into (created).
    #[arg(long)]
    out: PathBuf,
    /// Evenly spaced particle dumps besides the snapshot times and the end.
    #[arg(long, default_value_t = DeckOptions::default().frames)]
    frames: usize,
    /// Bed cache directory (default: $EJECTA_BED_DIR or ./beds).
    #[arg(long)]
    beds: Option<PathBuf>,
    /// Use this bed file (CSV with its .json sidecar) instead of the cache.
    #[arg(long)]
    bed: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let engine = Engine::from_name(&a.engine).ok_or_else(|| anyhow!("unknown engine {}", a.engine))?;
    let case = Case::from_file(&a.case)?;
    let bed = match load_bed(&case, a.bed.as_deref(), a.beds.as_deref(), 0, true, &Default::default())? {
        Ok(b) => b,
        Err(stopped) => return Ok(stopped),
    };
    let opts = DeckOptions { frames: a.frames, ..DeckOptions::default() };
    let deck = external::deck(engine, &case, &bed, &opts)?;
    deck.write(&a.out)?;
    println!("wrote the {} deck of {} to {}", engine.name(), case.name, a.out.display());
    for (name, _) in &deck.files {
        println!("  {name}");
    }
    for n in &deck.manifest.notes {
        println!("note: {n}");
    }
    Ok(Outcome::Ok)
}
