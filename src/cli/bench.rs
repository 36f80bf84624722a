//! `ejecta bench [--case CASE ...] [--threads 1,2] [--static-steps N] [--impact-ms T]
//! [--vs liggghts|yade] [--json]` and `ejecta bench --from-run RUNDIR [--run-steps N]`.

use super::{InputError, Outcome};
use anyhow::anyhow;
use ejecta::bed::{self, Bed};
use ejecta::bench::{self, PhaseResult};
use ejecta::case::Case;
use ejecta::external::Engine;
use std::path::PathBuf;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Case files whose beds are measured (default: the CI cone case and, if their beds are cached,
    /// the paper's 5-mm and 3-mm baselines).
    #[arg(long = "case")]
    cases: Vec<PathBuf>,
    /// Thread counts to measure, comma separated.
    #[arg(long, default_value = "1,2", value_delimiter = ',')]
    threads: Vec<usize>,
    /// Timed steps of the static phase.
    #[arg(long, default_value_t = 2000)]
    static_steps: u64,
    /// Simulated milliseconds of the impact phase (default: the first 20 ms).
    #[arg(long, default_value_t = 20.0)]
    impact_ms: f64,
    /// Skip the impact phase.
    #[arg(long)]
    no_impact: bool,
    /// Bed cache directory.
    #[arg(long)]
    beds: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Also run LIGGGHTS or YADE on the identical bed, constants and step count (one core),
    /// alternating with the native engine on one thread, and print the ratio of particle-steps/s.
    #[arg(long, value_parser = ["liggghts", "yade"])]
    vs: Option<String>,
    /// Rounds of the native/external alternation.
    #[arg(long, default_value_t = 2)]
    rounds: usize,
    /// Override the case's normal stiffness (N/m); k_t stays 2/7 k_n (e.g. 1e7, the paper's
    /// impact stiffness).
    #[arg(long)]
    kn: Option<f64>,
    /// Override the case's time step (s) (e.g. 3e-7 with --kn 1e7).
    #[arg(long)]
    h: Option<f64>,
    /// Measure a run's own state instead of a case's bed: the run directory's checkpoint (a run
    /// stopped with `--wall-limit` or a signal, or one still running with `--checkpoint-every`),
    /// `--run-steps` steps at each thread count. Repeatable; replaces `--case`.
    #[arg(long = "from-run", conflicts_with_all = ["cases", "vs", "tiles"])]
    from_run: Vec<PathBuf>,
    /// Timed steps of each `--from-run` phase.
    #[arg(long, default_value_t = 2000)]
    run_steps: u64,
    /// Also measure the static phase of this many side-by-side copies of each bed (e.g. 40 copies
    /// of the 5,233-grain bed = 209,320 grains, for the cost-per-grain scaling to the 3-mm bed's
    /// ≈210k before that bed is prepared).
    #[arg(long)]
    tiles: Option<usize>,
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    let dir = a.beds.clone().unwrap_or_else(bed::cache_dir);
    let explicit = !a.cases.is_empty();
    let cases = if explicit {
        a.cases.clone()
    } else {
        vec![
            PathBuf::from("cases/ci/cone90-ps2.toml"),
            PathBuf::from("cases/paper/baseline-5mm-ps2-cone90.toml"),
            PathBuf::from("cases/paper/baseline-3mm-ps2-cone90.toml"),
        ]
    };
    if a.threads.is_empty() || a.threads.contains(&0) {
        return Err(anyhow!("--threads takes positive thread counts, e.g. 1,2").into());
    }
    if a.tiles == Some(0) {
        return Err(anyhow!("--tiles takes a positive number of copies, e.g. 40").into());
    }
    let mut results: Vec<PhaseResult> = Vec::new();
    let mut ratios: Vec<Ratio> = Vec::new();
    for dir in &a.from_run {
        for &t in &a.threads {
            let (case, world) = ejecta::runner::native::checkpoint_world(dir)?;
            eprintln!(
                "bench {}: its checkpoint at t = {:.4} s, {t} thread(s), {} steps",
                case.name, world.time, a.run_steps
            );
            let r = bench::checkpoint_phase(&case.name, world, t, 0, a.run_steps)
                .map_err(|e| anyhow!("the run's state diverged: {e}"))?;
            print_row(&r, a.json);
            results.push(r);
        }
    }
    let cases = if a.from_run.is_empty() { cases } else { Vec::new() };
    for path in &cases {
        if !path.exists() && !explicit {
            continue;
        }
        let mut case = Case::from_file(path)?;
        if let Some(kn) = a.kn {
            if !(kn.is_finite() && kn > 0.0) {
                return Err(anyhow!("--kn must be positive, got {kn}").into());
            }
            case.kn = kn;
            case.kt = kn * 2.0 / 7.0;
            for m in [&mut case.materials.grain, &mut case.materials.wall, &mut case.materials.projectile] {
                m.kn = kn;
                m.kt = kn * 2.0 / 7.0;
            }
        }
        if let Some(h) = a.h {
            if !(h.is_finite() && h > 0.0) {
                return Err(anyhow!("--h must be positive, got {h}").into());
            }
            case.h = h;
        }
        let bed = match Bed::load_cached(&dir, &case.bed)? {
            Some(b) => b,
            None if explicit => {
                return Err(anyhow!(
                    "the bed of {} is not prepared; run `ejecta bed {}` first",
                    path.display(),
                    path.display()
                )
                .into());
            }
            None => {
                eprintln!("skipping {}: its bed is not prepared (`ejecta bed {}`)", case.name, path.display());
                continue;
            }
        };
        let label = case.bed.preset.clone().unwrap_or_else(|| case.name.clone());
        if let Some(vs) = &a.vs {
            let engine = Engine::from_name(vs).expect("clap admits only known engines");
            vs_external(engine, &label, &case, &bed, &a, &mut results, &mut ratios)?;
            continue;
        }
        for &t in &a.threads {
            eprintln!("bench {label}: static, {t} thread(s), {} steps", a.static_steps);
            let r = bench::static_phase(&label, &case, &bed, t, 200, a.static_steps)
                .map_err(|e| anyhow!("static phase diverged: {e}"))?;
            print_row(&r, a.json);
            results.push(r);
            if !a.no_impact {
                let steps = (a.impact_ms * 1e-3 / case.h).round() as u64;
                eprintln!("bench {label}: impact, {t} thread(s), {steps} steps ({} ms)", a.impact_ms);
                let r = bench::impact_phase(&label, &case, &bed, t, steps)
                    .map_err(|e| anyhow!("impact phase diverged: {e}"))?;
                print_row(&r, a.json);
                results.push(r);
            }
            if let Some(n) = a.tiles {
                eprintln!("bench {label}: static, {n} copies ({} grains), {t} thread(s)", n * bed.particles.len());
                let r = bench::tiled_static_phase(&label, &case, &bed, n, t, 200, a.static_steps)
                    .map_err(|e| anyhow!("tiled static phase diverged: {e}"))?;
                print_row(&r, a.json);
                results.push(r);
            }
        }
    }
    if results.is_empty() {
        return Err(anyhow!("no bed to measure: prepare one with `ejecta bed cases/ci/cone90-ps2.toml`").into());
    }
    // Thread counts must agree bit for bit.
    let mut ok = true;
    for r in &results {
        for q in &results {
            if r.bed == q.bed && r.phase == q.phase && r.state_hash != q.state_hash {
                eprintln!("MISMATCH: {} {} differs between {} and {} threads", r.bed, r.phase, r.threads, q.threads);
                ok = false;
            }
        }
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "results": results,
                "ratios": ratios,
                "peak_rss_bytes": bench::peak_rss_bytes(),
                "ejecta": ejecta::provenance::GIT_REV,
            }))?
        );
    } else if let Some(rss) = bench::peak_rss_bytes() {
        println!("peak resident memory {:.1} MB", rss as f64 / 1e6);
    }
    Ok(if ok { Outcome::Ok } else { Outcome::Failed })
}

/// The native engine's particle-steps/s over an external code's, one core each, for one bed
/// and phase.
#[derive(serde::Serialize)]
struct Ratio {
    bed: String,
    phase: String,
    /// `liggghts` or `yade`.
    engine: &'static str,
    /// Mean native particle-steps/s over the rounds.
    native_particle_steps_per_s: f64,
    /// Mean particle-steps/s of the external code over the rounds.
    external_particle_steps_per_s: f64,
    /// native / external.
    ratio: f64,
    rounds: usize,
}

/// Native on one thread and `engine` on one core, alternating, for both phases.
fn vs_external(
    engine: Engine,
    label: &str,
    case: &Case,
    bed: &Bed,
    a: &Args,
    results: &mut Vec<PhaseResult>,
    ratios: &mut Vec<Ratio>,
) -> Result<(), InputError> {
    ejecta::external::locate(engine)?;
    let who = match engine {
        Engine::Liggghts => "LIGGGHTS",
        Engine::Yade => "YADE",
        Engine::Native => unreachable!("locate refuses the native engine"),
    };
    let tmp = tempfile::tempdir()?;
    let mut phases = vec![("static", bench::static_case(case, a.static_steps))];
    if !a.no_impact {
        let steps = (a.impact_ms * 1e-3 / case.h).round() as u64;
        phases.push(("impact", bench::impact_case(case, steps)));
    }
    for (phase, c) in &phases {
        let steps = (c.run.max_time / c.h).round() as u64;
        let (mut nat, mut ext) = (Vec::new(), Vec::new());
        for round in 0..a.rounds.max(1) {
            eprintln!("bench {label}: {phase}, round {}: native, 1 thread, {steps} steps", round + 1);
            let r = if *phase == "static" {
                bench::static_phase(label, case, bed, 1, 0, steps)
            } else {
                bench::impact_phase(label, c, bed, 1, steps)
            }
            .map_err(|e| anyhow!("{phase} phase diverged: {e}"))?;
            print_row(&r, a.json);
            nat.push(r);
            eprintln!("bench {label}: {phase}, round {}: {who}, 1 core, {steps} steps", round + 1);
            let dir = tmp.path().join(format!("{phase}-{round}"));
            let r = bench::external_phase(engine, label, phase, c, bed, 1, &dir)?;
            print_row(&r, a.json);
            ext.push(r);
        }
        let mean = |v: &[PhaseResult]| v.iter().map(|r| r.particle_steps_per_s).sum::<f64>() / v.len() as f64;
        let ratio = Ratio {
            bed: label.to_string(),
            phase: phase.to_string(),
            engine: engine.name(),
            native_particle_steps_per_s: mean(&nat),
            external_particle_steps_per_s: mean(&ext),
            ratio: mean(&nat) / mean(&ext),
            rounds: nat.len(),
        };
        let line = format!(
            "{label:10} {phase:7} native/{who} = {:.2} ({:.3e} vs {:.3e} particle-steps/s, mean of {} alternating rounds, one core each)",
            ratio.ratio, ratio.native_particle_steps_per_s, ratio.external_particle_steps_per_s, ratio.rounds
        );
        // With --json, stdout is the JSON document alone; the ratio is in its "ratios".
        if a.json {
            eprintln!("{line}");
        } else {
            println!("{line}");
        }
        ratios.push(ratio);
        results.extend(nat);
        results.extend(ext);
    }
    Ok(())
}

fn print_row(r: &PhaseResult, json: bool) {
    if json {
        return;
    }
    let total = r.wall_s.max(1e-12);
    let head = format!(
        "{:10} {:7} {} {}  N {:6}  {:7} steps  {:.3e} p-steps/s  {:6.1} ns/p-step",
        r.bed,
        r.phase,
        r.threads,
        if r.neighbors_s.is_nan() { "core" } else { "thr " },
        r.n_grains,
        r.steps,
        r.particle_steps_per_s,
        r.ns_per_particle_step
    );
    if r.neighbors_s.is_nan() {
        let own = if r.heap_bytes_per_grain.is_nan() {
            "none".to_string()
        } else {
            format!("{:.0} B/grain", r.heap_bytes_per_grain)
        };
        let rss = r.peak_rss_bytes.map_or("not read".to_string(), |b| {
            format!("{:.1} MB = {:.0} B/grain", b as f64 / 1e6, b as f64 / r.n_grains.max(1) as f64)
        });
        println!("{head}  (the code's loop time)  memory: its own report {own}, peak resident {rss}");
        return;
    }
    let mut asleep = r.asleep_fraction.map(|f| format!("  {:.1} % asleep", 100.0 * f)).unwrap_or_default();
    if let (Some(frozen), Some(dormant)) = (r.items_frozen_fraction, r.items_dormant_fraction) {
        asleep += &format!(", work items frozen {:.1} %, dormant {:.1} %", 100.0 * frozen, 100.0 * dormant);
    }
    println!(
        "{head}  [nbr {:4.1}% pairs {:4.1}% walls {:4.1}% integ {:4.1}%]  rebuilds {:5}  pairs/grain {:.2}  heap {:.0} B/grain{asleep}",
        100.0 * r.neighbors_s / total,
        100.0 * r.pairs_s / total,
        100.0 * r.walls_s / total,
        100.0 * r.integrate_s / total,
        r.rebuilds,
        r.pairs_per_grain,
        r.heap_bytes_per_grain
    );
    if let Some(m) = &r.heap {
        let g = |b: usize| b as f64 / r.n_grains.max(1) as f64;
        println!(
            "{:10} {:7} heap B/grain: particles {:.0}, predicted v/ω {:.0}, rebuild ref {:.0}, pair index {:.0}, \
             pair history {:.0}, pair buffer {:.0}, walls {:.0}",
            r.bed,
            r.phase,
            g(m.particles),
            g(m.predicted),
            g(m.rebuild_ref),
            g(m.pair_index),
            g(m.pair_history),
            g(m.pair_buffer),
            g(m.walls)
        );
    }
}
