//! `ejecta golden check [--golden FILE] [--kn-factor F] [--json]` and
//! `ejecta golden bless --reason "…" [--golden FILE] [--case CASE]`: the golden regression test
//! of the physics ([`ejecta::golden`]).

use super::progress::Bar;
use super::{InputError, Outcome};
use anyhow::anyhow;
use ejecta::golden::{self, BlessOptions, Comparison, Golden, Perturbation, Variant};
use std::path::PathBuf;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Sub,
}

#[derive(clap::Subcommand)]
enum Sub {
    /// Rerun the golden case and compare its depth and ejected-mass series with the golden file;
    /// exits 1 if any sample is outside its tolerance.
    Check(CheckArgs),
    /// Rerun the golden case with its noise and ±1 % k_n runs, derive the tolerances and write the
    /// golden file, recording why (--reason is required).
    Bless(BlessArgs),
}

#[derive(clap::Args)]
struct CheckArgs {
    /// Golden file.
    #[arg(long, default_value = golden::DEFAULT_FILE)]
    golden: PathBuf,
    /// Bed directory (default: the one the golden file names).
    #[arg(long)]
    beds: Option<PathBuf>,
    /// Threads (0 = all cores; results are the same for any count).
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// Multiply k_n of every pair by this factor first, to see what a stiffness regression does
    /// (1.01 must fail).
    #[arg(long)]
    kn_factor: Option<f64>,
    /// Print the comparison as JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
struct BlessArgs {
    /// Why the golden series changes (recorded in the file).
    #[arg(long, required = true)]
    reason: String,
    /// Golden file to write.
    #[arg(long, default_value = golden::DEFAULT_FILE)]
    golden: PathBuf,
    /// Case file.
    #[arg(long, default_value = golden::DEFAULT_CASE)]
    case: PathBuf,
    /// Bed directory (default: $EJECTA_BED_DIR or ./beds).
    #[arg(long)]
    beds: Option<PathBuf>,
    /// Threads of the golden run.
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// No progress output.
    #[arg(long)]
    quiet: bool,
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    match a.command {
        Sub::Check(c) => check(c),
        Sub::Bless(b) => bless(b),
    }
}

fn check(a: CheckArgs) -> Result<Outcome, InputError> {
    let mut variant = Variant::plain(a.threads);
    if let Some(f) = a.kn_factor {
        if !(f.is_finite() && f > 0.0) {
            return Err(anyhow!("--kn-factor must be a positive number, got {f}").into());
        }
        variant = Variant { label: format!("k_n x {f}"), threads: a.threads, perturbation: Perturbation::Stiffness(f) };
    }
    let g = Golden::read(&a.golden)?;
    let c = golden::check(&a.golden, a.beds.as_deref(), &variant)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&c)?);
    } else {
        print(&a.golden, &g, &variant, &c);
    }
    Ok(if c.passed() { Outcome::Ok } else { Outcome::Failed })
}

fn print(path: &std::path::Path, g: &Golden, v: &Variant, c: &Comparison) {
    println!("golden   {} ({}, {:.1} ms of the case {})", path.display(), v.label, g.max_time_s * 1e3, g.case);
    println!("blessed  {} by ejecta {} ({}): {}", g.blessed_utc, g.ejecta_version, g.git_rev, g.reason);
    println!(
        "{:<10} {:>8} {:>16} {:>16} {:>11} {:>10}  verdict",
        "quantity", "t (ms)", "golden", "measured", "difference", "tolerance"
    );
    for r in &c.rows {
        println!(
            "{:<10} {:>8.3} {:>16.9} {:>16.9} {:>11.3e} {:>10.3e}  {}",
            r.quantity,
            r.t_s * 1e3,
            r.golden,
            r.measured,
            r.difference,
            r.tolerance,
            if r.passed { "pass" } else { "FAIL" }
        );
    }
    println!(
        "state hash {} golden, {} measured{}",
        &c.golden_hash[..c.golden_hash.len().min(16)],
        &c.measured_hash[..c.measured_hash.len().min(16)],
        if c.golden_hash == c.measured_hash { " (identical)" } else { " (differs: informational)" }
    );
    for n in &c.notes {
        println!("note: {n}");
    }
    let failed = c.failures().count();
    println!(
        "{} comparisons, {failed} failed in {:.1} s: {}",
        c.rows.len(),
        c.wall_time_s,
        if failed == 0 { "PASS" } else { "FAIL" }
    );
}

fn bless(a: BlessArgs) -> Result<Outcome, InputError> {
    let opts = BlessOptions {
        out: a.golden,
        case: a.case,
        beds: a.beds.unwrap_or_else(ejecta::bed::cache_dir),
        reason: a.reason,
        threads: a.threads,
    };
    let mut bar = Bar::new(a.quiet);
    let g = golden::bless(&opts, &mut bar)?;
    let m = &g.measured;
    println!("wrote {} ({} samples, state hash {})", opts.out.display(), g.series.rows.len(), &g.state_hash[..16]);
    println!(
        "depth: k_n ±1 % moves it by {:.2e}-{:.2e} mm where both fail ({:.2}-{:.2} ms); noise there ≤ {:.2e} mm, reordering ≤ {:.2e} mm",
        m.depth_kn_in_window_mm[0],
        m.depth_kn_in_window_mm[1],
        m.window_ms[0],
        m.window_ms[1],
        m.depth_noise_in_window_mm,
        m.depth_reordering_in_window_mm
    );
    for s in &m.stiffness_failures {
        println!("  {s}");
    }
    println!(
        "reordered sums: worst |difference| / tolerance {:.3}; ejected mass: noise up to {:.3} g, k_n ±1 % up to {:.3} g",
        m.reordering_worst_ratio, m.ejected_noise_max_g, m.ejected_kn_max_g
    );
    Ok(Outcome::Ok)
}
