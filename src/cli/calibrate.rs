//! `ejecta calibrate CASE [--engines native,liggghts,yade]`: binary-collision calibration — the
//! restitution each engine realises per material pair at the case's impact speed, next to the
//! nominal value.

use super::{InputError, Outcome};
use ejecta::case::Case;
use ejecta::external::calibration;
use std::path::PathBuf;
use std::time::Duration;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Case file (TOML).
    case: PathBuf,
    /// Engines, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "native,liggghts,yade")]
    engines: Vec<String>,
    /// Working directory for the external decks (default: a temporary directory).
    #[arg(long)]
    work: Option<PathBuf>,
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let case = Case::from_file(&a.case)?;
    let tmp = tempfile::tempdir()?;
    let dir = a.work.clone().unwrap_or_else(|| tmp.path().to_path_buf());
    let engines: Vec<&str> = a.engines.iter().map(String::as_str).collect();
    let rows = calibration::calibrate(&case, &engines, &dir, Duration::from_secs(600))?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        println!("{:<9} {:<17} {:>8} {:>9} {:>9} {:>8}", "engine", "pair", "v m/s", "nominal", "realised", "gap %");
        for r in &rows {
            println!(
                "{:<9} {:<17} {:>8.3} {:>9.5} {:>9.5} {:>+8.3}",
                r.engine,
                r.pair.label(),
                r.speed,
                r.nominal,
                r.realised,
                r.gap_percent
            );
        }
    }
    Ok(Outcome::Ok)
}
