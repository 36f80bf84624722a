//! `ejecta sweep SUITE --campaign DIR [--executor local|slurm] [--jobs N] [--threads-per-job T]
//! [--retry-failed] [--adopt ID=RUN_DIR]… [--no-run]`: expands the suite into members (id = case name) with run directories
//! `DIR/runs/<id>/<engine>/`, records them in `DIR/manifest.json`, prepares each distinct bed once,
//! and runs the members that are not done: fresh, or resumed from their checkpoints. Run again, it
//! skips finished members and resumes interrupted ones; failed ones run again only with
//! `--retry-failed`. A member whose case changed since the manifest recorded it is refused
//! (exit 2). `--adopt` takes a finished run made outside the campaign as a member's result
//! ([`Campaign::adopt`]); `--no-run` records the manifest and starts nothing.
//!
//! Local executor: `--jobs` members at once as child `ejecta run` processes with
//! `--threads-per-job` threads each; SIGINT or SIGTERM of the sweep is forwarded to them (each
//! stops with a checkpoint) and the sweep exits 3. Slurm executor: a job array (one task per
//! member, after one job per bed still to prepare), submitted with `sbatch --parsable`.

use super::signals;
use super::{InputError, Outcome};
use anyhow::anyhow;
use ejecta::bed::{self, Bed};
use ejecta::campaign::local::{self, Event, LocalOptions};
use ejecta::campaign::slurm::{self, SlurmOptions};
use ejecta::campaign::{Action, Campaign, CampaignError, State};
use ejecta::case::Engine;
use ejecta::orchestrate;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Suite: `ci`, `paper`, a suite file, a case file, or a directory of them.
    #[arg(value_name = "SUITE")]
    suite: String,
    /// Campaign directory: manifest.json, cases/, runs/<id>/<engine>/, logs/ (created if needed).
    #[arg(long, value_name = "DIR")]
    campaign: PathBuf,
    /// Engine of every member.
    #[arg(long, default_value = "native", value_parser = ["native", "liggghts", "yade"])]
    engine: String,
    /// Where members run: child processes here, or a Slurm job array.
    #[arg(long, default_value = "local", value_parser = ["local", "slurm"])]
    executor: String,
    /// Members running at once (local: default 1; slurm: the array's `%N` limit, default none).
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
    /// Threads of each member's run: native threads, LIGGGHTS MPI ranks (`mpirun -np T`; slurm:
    /// `--ntasks`, started with `srun`), YADE OpenMP threads (slurm: also `--cpus-per-task`).
    #[arg(long, visible_alias = "ranks", value_name = "T", default_value_t = 1)]
    threads_per_job: usize,
    /// Wall-clock seconds between each native run's checkpoints (LIGGGHTS members: a restart every
    /// hundredth of their steps, every series sample with 0).
    #[arg(long, value_name = "S", default_value_t = 60.0)]
    checkpoint_every: f64,
    /// Run failed members again (fresh).
    #[arg(long)]
    retry_failed: bool,
    /// Take the finished run in RUN_DIR (e.g. made by `ejecta run`) as member ID's result instead
    /// of running it: its case must be the member's but for name and description, its result
    /// final with status ok, on the member's bed. Repeatable.
    #[arg(long, value_name = "ID=RUN_DIR")]
    adopt: Vec<String>,
    /// Record the members (and any --adopt) in the manifest, but start nothing.
    #[arg(long)]
    no_run: bool,
    /// Bed cache directory (default: $EJECTA_BED_DIR or ./beds), also given to every run.
    #[arg(long)]
    beds: Option<PathBuf>,
    /// No progress output (the members' start and end lines are still printed).
    #[arg(long)]
    quiet: bool,
    /// Slurm: time limit of each task (`--time`).
    #[arg(long, default_value = "1-00:00:00", help_heading = "Slurm executor")]
    time: String,
    /// Slurm: time limit of each bed job (default: --time).
    #[arg(long, help_heading = "Slurm executor")]
    bed_time: Option<String>,
    /// Slurm: partition (`--partition`).
    #[arg(long, help_heading = "Slurm executor")]
    partition: Option<String>,
    /// Slurm: account (`--account`).
    #[arg(long, help_heading = "Slurm executor")]
    account: Option<String>,
    /// Slurm: seconds before the time limit at which SIGUSR1 asks each run for a checkpoint
    /// (`--signal=USR1@S`); the task then requeues itself and resumes.
    #[arg(long, value_name = "S", default_value_t = 60, help_heading = "Slurm executor")]
    signal_lead: u32,
    /// Slurm: write DIR/slurm/*.sh but do not submit them.
    #[arg(long, help_heading = "Slurm executor")]
    no_submit: bool,
    /// Slurm: the sbatch program.
    #[arg(long, default_value = "sbatch", hide = true)]
    sbatch: PathBuf,
    /// Slurm: the squeue program.
    #[arg(long, default_value = "squeue", hide = true)]
    squeue: PathBuf,
}

fn input(e: CampaignError) -> InputError {
    InputError(anyhow!(e))
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    if a.threads_per_job == 0 {
        return Err(anyhow!("--threads-per-job must be at least 1").into());
    }
    if a.jobs == Some(0) {
        return Err(anyhow!("--jobs must be at least 1").into());
    }
    if !(a.checkpoint_every.is_finite() && a.checkpoint_every >= 0.0) {
        return Err(anyhow!("--checkpoint-every must be a non-negative number of seconds").into());
    }
    let engine = Engine::from_name(&a.engine).expect("clap checked the engine");
    let suite = orchestrate::resolve_suite(&a.suite)?;
    if suite.cases.is_empty() {
        return Err(anyhow!("suite {:?} has no cases", a.suite).into());
    }
    let mut c = Campaign::open(&a.campaign, &suite, &a.suite, engine, &a.executor).map_err(input)?;
    for n in &c.notes {
        eprintln!("note: {n}");
    }
    for spec in &a.adopt {
        let Some((id, dir)) = spec.split_once('=').filter(|(id, dir)| !id.is_empty() && !dir.is_empty()) else {
            return Err(anyhow!("--adopt {spec:?}: expected ID=RUN_DIR").into());
        };
        c.adopt(id, Path::new(dir)).map_err(input)?;
        println!("[sweep] {id}: adopted the finished run in {dir}");
    }
    let todo = c.actions(a.retry_failed);
    c.save().map_err(input)?;
    println!(
        "campaign {}: {} members ({} to run, {} to resume, {} left as they are)",
        a.campaign.display(),
        todo.len(),
        todo.iter().filter(|(_, x)| *x == Action::Run).count(),
        todo.iter().filter(|(_, x)| *x == Action::Resume).count(),
        todo.iter().filter(|(_, x)| *x == Action::Skip).count(),
    );
    if a.no_run {
        println!("--no-run: nothing started; status: ejecta status {}", a.campaign.display());
        return Ok(Outcome::Ok);
    }
    if a.executor == "slurm" { sweep_slurm(&a, &mut c, todo) } else { sweep_local(&a, &mut c, &todo) }
}

fn sweep_local(a: &Args, c: &mut Campaign, todo: &[(usize, Action)]) -> Result<Outcome, InputError> {
    let t0 = Instant::now();
    let stop = signals::install(None, signals::CHECKPOINT)?;
    let jobs = a.jobs.unwrap_or(1);
    let threads = jobs * a.threads_per_job;
    // Each distinct bed once, before any member runs (preparation uses every thread of the
    // campaign); a stop request ends a preparation with its checkpoint.
    let prepared = c.prepare_beds(todo, |case| -> Result<Option<Bed>, InputError> {
        Ok(super::run::load_bed(case, None, a.beds.as_deref(), threads, a.quiet, &stop)?.ok())
    })?;
    if !prepared {
        eprintln!("[sweep] stopped while preparing a bed (its checkpoint continues it); no member started");
        return Ok(Outcome::Interrupted);
    }
    let exe = std::env::current_exe().map_err(|e| anyhow!("cannot find the ejecta binary: {e}"))?;
    let opts = LocalOptions {
        exe,
        jobs,
        threads_per_job: a.threads_per_job,
        checkpoint_every_s: a.checkpoint_every,
        beds: a.beds.clone(),
        stop: stop.clone(),
        poll: Duration::from_millis(50),
    };
    let summary = local::run(c, todo, &opts, &mut |e| match e {
        Event::Skipped { id, state } => eprintln!("[sweep] {id}: {state}, left as it is"),
        Event::Started { id, resume, pid } => {
            eprintln!("[sweep] {id}: {} (pid {pid})", if *resume { "resuming from its checkpoint" } else { "started" })
        }
        Event::Ended { id, state, summary } => eprintln!("[sweep] {id}: {state} — {summary}"),
        Event::Forwarded { signal, children } => eprintln!(
            "[sweep] {} forwarded to {children} running member(s); waiting for their checkpoints",
            ejecta::stop::describe_cause(*signal as usize)
        ),
    })
    .map_err(input)?;
    let counts: Vec<String> = summary.states.iter().filter(|(_, n)| *n > 0).map(|(s, n)| format!("{n} {s}")).collect();
    println!(
        "campaign {}: {} ({} started, {:.1} s wall); status: ejecta status {}",
        a.campaign.display(),
        counts.join(", "),
        summary.started,
        t0.elapsed().as_secs_f64(),
        a.campaign.display()
    );
    if let Some(cause) = summary.stopped_by {
        eprintln!("[sweep] interrupted by {}: run the same sweep again to resume", ejecta::stop::describe_cause(cause));
        return Ok(Outcome::Interrupted);
    }
    Ok(if summary.count(State::Failed) > 0 { Outcome::Failed } else { Outcome::Ok })
}

fn absolute(p: &Path) -> Result<PathBuf, InputError> {
    Ok(std::path::absolute(p).map_err(|e| anyhow!("cannot make {} absolute: {e}", p.display()))?)
}

fn sweep_slurm(a: &Args, c: &mut Campaign, mut todo: Vec<(usize, Action)>) -> Result<Outcome, InputError> {
    // Members and beds already queued or running (from an earlier submission) are not submitted
    // again.
    let slurm_job = |j: &Option<String>| j.as_deref().is_some_and(|j| !j.starts_with("local:"));
    let submitted = todo.iter().any(|(i, x)| *x != Action::Skip && slurm_job(&c.manifest.members[*i].job_id))
        || c.manifest.beds.iter().any(|b| b.content_hash.is_none() && slurm_job(&b.job_id));
    let mut active = std::collections::HashSet::new();
    if submitted && !a.no_submit {
        active = slurm::active_jobs(&a.squeue).map_err(input)?;
        for (i, x) in &mut todo {
            let m = &c.manifest.members[*i];
            if *x != Action::Skip && m.job_id.as_ref().is_some_and(|j| active.contains(j)) {
                eprintln!(
                    "[sweep] {}: job {} is still queued or running, not submitted again",
                    m.id,
                    m.job_id.as_deref().unwrap_or("")
                );
                *x = Action::Skip;
            }
        }
    }
    // Beds: a cached one is recorded now; one whose preparation job is still queued or running
    // is waited for; the others get a preparation job.
    let beds_dir = a.beds.clone().unwrap_or_else(bed::cache_dir);
    let mut to_prepare: Vec<String> = Vec::new();
    let mut after: Vec<String> = Vec::new();
    for (i, x) in &todo {
        if *x == Action::Skip {
            continue;
        }
        let recipe = c.manifest.members[*i].bed_recipe_hash.clone();
        if to_prepare.contains(&recipe)
            || c.manifest.beds.iter().any(|b| b.recipe_hash == recipe && b.content_hash.is_some())
        {
            continue;
        }
        let Some((_, p)) = c.planned.iter().find(|(j, _)| j == i) else { continue };
        let bed_job = c.manifest.beds.iter().find(|b| b.recipe_hash == recipe).and_then(|b| b.job_id.clone());
        match Bed::load_cached(&beds_dir, &p.case.bed)? {
            Some(b) => c.record_bed(&recipe, &b.meta.content_hash),
            None => match bed_job.filter(|j| active.contains(j)) {
                Some(j) if !after.contains(&j) => {
                    eprintln!(
                        "[sweep] the bed of {}: job {j} is still preparing it; the members wait for it",
                        p.member.id
                    );
                    after.push(j);
                }
                Some(_) => {}
                None => to_prepare.push(recipe),
            },
        }
    }
    let opts = SlurmOptions {
        exe: absolute(&std::env::current_exe().map_err(|e| anyhow!("cannot find the ejecta binary: {e}"))?)?,
        workdir: absolute(Path::new("."))?,
        cpus_per_task: a.threads_per_job,
        time: a.time.clone(),
        bed_time: a.bed_time.clone(),
        partition: a.partition.clone(),
        account: a.account.clone(),
        signal_lead_s: a.signal_lead,
        max_running: a.jobs,
        checkpoint_every_s: a.checkpoint_every,
        beds: a.beds.clone(),
    };
    let scripts = slurm::scripts(c, &todo, &to_prepare, &opts);
    if scripts.array.is_none() {
        c.save().map_err(input)?;
        println!("nothing to submit: every member is done, failed (see --retry-failed) or already queued");
        return Ok(Outcome::Ok);
    }
    if a.no_submit {
        slurm::write_scripts(&scripts).map_err(input)?;
        c.save().map_err(input)?;
        for (_, s) in &scripts.beds {
            println!("bed job script: {}", s.path.display());
        }
        let array = scripts.array.as_ref().expect("checked");
        println!("array script ({} tasks): {}", scripts.tasks.len(), array.path.display());
        if !scripts.beds.is_empty() {
            println!("submit the bed jobs first and the array with --dependency=afterok:<their job ids>");
        }
        return Ok(Outcome::Ok);
    }
    let job = slurm::submit(c, &scripts, &after, &a.sbatch).map_err(input)?;
    for b in c.manifest.beds.iter().filter(|b| b.job_id.is_some() && to_prepare.contains(&b.recipe_hash)) {
        println!("bed job {} (prepares the bed of {})", b.job_id.as_deref().unwrap_or(""), b.member);
    }
    println!(
        "array job {} with {} tasks submitted; status: ejecta status {}",
        job.unwrap_or_default(),
        scripts.tasks.len(),
        a.campaign.display()
    );
    Ok(Outcome::Ok)
}
