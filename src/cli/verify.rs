//! `ejecta verify [FILTER] [--json]`.

use super::{InputError, Outcome};
use ejecta::verify::{self, Tolerance};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Run only checks whose name contains this text.
    filter: Option<String>,
    /// Print the rows as JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// List the checks and exit.
    #[arg(long)]
    list: bool,
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    if a.list {
        for c in verify::registry() {
            println!("{:28} {}", c.name, c.summary);
        }
        return Ok(Outcome::Ok);
    }
    let known = verify::registry();
    if let Some(f) = &a.filter
        && !known.iter().any(|c| c.name.contains(f.as_str()))
    {
        return Err(anyhow::anyhow!("no check matches {f:?}; `ejecta verify --list` shows them").into());
    }
    let rows = verify::run(a.filter.as_deref());
    let failed = rows.iter().filter(|r| !r.passed).count();
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        println!(
            "{:<52} {:>13} {:>13} {:>5} {:>10} {:>12}  verdict",
            "check", "expected", "measured", "unit", "rel.err", "tolerance"
        );
        for r in &rows {
            let tol = match r.tolerance {
                Tolerance::Relative(t) => format!("rel {t:.1e}"),
                Tolerance::Absolute(t) => format!("abs {t:.1e}"),
                Tolerance::Info => "info".into(),
            };
            let verdict = match (r.passed, r.tolerance) {
                (_, Tolerance::Info) => "info",
                (true, _) => "pass",
                (false, _) => "FAIL",
            };
            println!(
                "{:<52} {:>13.6e} {:>13.6e} {:>5} {:>10.3e} {:>12}  {verdict}",
                r.name, r.expected, r.measured, r.unit, r.rel_error, tol
            );
        }
        println!("{} rows, {} failed", rows.len(), failed);
    }
    Ok(if failed == 0 { Outcome::Ok } else { Outcome::Failed })
}
