//! `ejecta status DIR [--json]`: one row per member of the campaign in DIR: id, state, simulated
//! time reached (the last row of its series.csv), ejected mass so far (g), wall time (s), job id;
//! from the manifest and the run directories (a run writes series.csv at its checkpoints, so a
//! running member's time is that of its last checkpoint). Members submitted to Slurm also show
//! their job's state as `squeue` reports it (a running job makes its member running; a job Slurm
//! no longer lists shows none).

use super::{InputError, Outcome};
use anyhow::anyhow;
use ejecta::campaign::{self, State, slurm};
use std::collections::HashMap;
use std::path::PathBuf;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Campaign directory (as given to `ejecta sweep --campaign`).
    #[arg(value_name = "DIR")]
    dir: PathBuf,
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
    /// The squeue program (asked for the state of the members' Slurm jobs).
    #[arg(long, default_value = "squeue", hide = true)]
    squeue: PathBuf,
}

fn cell(v: Option<f64>, digits: usize) -> String {
    v.filter(|x| x.is_finite()).map(|x| format!("{x:.digits$}")).unwrap_or_else(|| "-".into())
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let m = campaign::read_manifest(&a.dir).map_err(|e| anyhow!(e))?;
    // Slurm jobs: ask squeue for their states; without an answer the run directories still tell.
    let slurm_jobs = m.members.iter().any(|x| x.job_id.as_deref().is_some_and(|j| !j.starts_with("local:")));
    let jobs = if slurm_jobs {
        slurm::job_states(&a.squeue).unwrap_or_else(|e| {
            eprintln!("note: {e}; the states below are the run directories' alone");
            HashMap::new()
        })
    } else {
        HashMap::new()
    };
    let (m, rows) = campaign::status_with_jobs(&a.dir, &jobs).map_err(|e| anyhow!(e))?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(Outcome::Ok);
    }
    let w = rows.iter().map(|r| r.id.len()).max().unwrap_or(6).max(6);
    println!("{:<w$}  {:<11}  {:>9}  {:>11}  {:>10}  job", "member", "state", "t (s)", "ejected (g)", "wall (s)");
    for r in &rows {
        println!(
            "{:<w$}  {:<11}  {:>9}  {:>11}  {:>10}  {}",
            r.id,
            r.state.name(),
            cell(r.t_s, 4),
            cell(r.ejected_g, 3),
            cell(r.wall_s, 1),
            match (&r.job_id, &r.job_state) {
                (Some(j), Some(s)) => format!("{j} ({s})"),
                (Some(j), None) => j.clone(),
                (None, _) => "-".into(),
            }
        );
    }
    let counts: Vec<String> = State::ALL
        .iter()
        .map(|s| (s, rows.iter().filter(|r| r.state == *s).count()))
        .filter(|(_, n)| *n > 0)
        .map(|(s, n)| format!("{n} {s}"))
        .collect();
    println!("{} members of {} ({}): {}", rows.len(), m.suite, m.engine, counts.join(", "));
    Ok(Outcome::Ok)
}
