//! The golden regression test of the physics: a short native run of the CI cone case on the
//! committed CI bed whose penetration-depth and ejected-mass series must stay within per-sample
//! tolerances of a committed golden series (`reference/golden/ci-cone90.toml`), so that kernel
//! rewrites which only reorder floating-point sums pass while a change of the physics fails.
//!
//! * [`check`] reruns the golden file's case and compares it sample by sample ([`compare`]).
//! * [`bless`] reruns the case, measures how far harmless numerical noise ([`noise_variants`]:
//!   2 threads, unsorted grains, 1e-12 m bed jitter, ±1e-9 m impact point) and a ±1 % change of
//!   k_n ([`stiffness_variants`]) move the series, derives the tolerances from the noise
//!   ([`Rule`]), refuses unless both k_n runs fail and every noise run passes, and writes the file
//!   with the reason, the UTC date, ejecta's version and git revision and the final-state hash.
//!
//! The final-state hash is informational only: reordered sums change it without changing the
//! physics. The depth is the tip's depth below the bed's initial mean surface and the ejected mass
//! the paper's criterion, both computed as the native runner's series.csv computes them.

use crate::bed::rng::SplitMix64;
use crate::bed::{Bed, BedError};
use crate::case::{Case, CaseError};
use crate::engine::World;
use crate::metrics;
use crate::progress::Progress;
use crate::runner::native;
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::path::{Component, Path, PathBuf};
use std::time::Instant;

/// The golden file of the CI cone case, relative to the repository root.
pub const DEFAULT_FILE: &str = "reference/golden/ci-cone90.toml";
/// The case the golden file is blessed from by default, relative to the repository root.
pub const DEFAULT_CASE: &str = "cases/ci/cone90-ps2.toml";
/// Simulated time of the golden run (s): the first 3 ms of the impact (the first contact falls
/// between 0.15 and 0.20 ms), long enough for ≈ 19 g of ejecta; ≈ 6 s of CPU time on one core.
pub const MAX_TIME_S: f64 = 3e-3;
/// Interval between compared samples (s); rounded to whole time steps as series.csv is.
pub const SAMPLE_INTERVAL_S: f64 = 5e-5;
/// Relative change of k_n of the stiffness runs (dimensionless): the regression that must fail.
pub const STIFFNESS_CHANGE: f64 = 0.01;
/// Format version of the golden file.
pub const FORMAT: u32 = 1;

/// Errors of the golden test (a failed comparison is a [`Comparison`], not an error).
#[derive(Debug, thiserror::Error)]
pub enum GoldenError {
    /// A file could not be read or written.
    #[error("{path}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// The golden file is not valid.
    #[error("golden file {path}: {message}")]
    Format {
        /// File.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The golden case is invalid.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The bed could not be read.
    #[error(transparent)]
    Bed(#[from] BedError),
    /// The case's bed is not in the bed directory.
    #[error("the bed of {case} (recipe {recipe}) is not in {dir}: the golden test runs on a committed bed")]
    MissingBed {
        /// Case file.
        case: PathBuf,
        /// Recipe hash.
        recipe: String,
        /// Bed directory searched.
        dir: PathBuf,
    },
    /// The native engine diverged.
    #[error("golden run ({variant}) diverged: {message}")]
    Diverged {
        /// Which run.
        variant: String,
        /// The engine's message.
        message: String,
    },
    /// `bless` was called without a reason.
    #[error("a golden series is re-blessed only with a reason: give --reason \"why the physics changed\"")]
    NoReason,
    /// The tolerances derived at blessing would not catch a ±1 % k_n change, or a noise run
    /// would fail them: the golden file is not written.
    #[error("not blessed: {0}")]
    NotDiscriminating(String),
}

/// A change applied to the golden case before running it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Perturbation {
    /// The case as it is.
    None,
    /// k_n of every pair (grain–grain, –wall, –projectile) multiplied by this factor; k_t, the
    /// time step and the bed stay as they are (dimensionless).
    Stiffness(f64),
    /// Every coordinate of every grain moved by a SplitMix64 amount uniform in ±`amplitude` (m):
    /// chaos seeded far above the round-off of a reordered sum.
    BedJitter {
        /// Largest displacement per coordinate (m).
        amplitude: f64,
        /// Seed (dimensionless).
        seed: u64,
    },
    /// Impact point moved along x by this distance (m).
    ImpactShift(f64),
    /// Grains kept in id order instead of being sorted into cell order at each neighbour-list
    /// rebuild: every force sum runs in another order, as after a kernel rewrite.
    Unsorted,
}

/// One run of the golden case: a label, a thread count and a perturbation.
#[derive(Clone, Debug, PartialEq)]
pub struct Variant {
    /// Short label for messages and the golden file.
    pub label: String,
    /// Threads (0 = all cores); results are bit-identical for any count.
    pub threads: usize,
    /// The change applied.
    pub perturbation: Perturbation,
}

impl Variant {
    /// The unperturbed run on `threads` threads.
    pub fn plain(threads: usize) -> Variant {
        Variant { label: "unperturbed".into(), threads, perturbation: Perturbation::None }
    }
    /// The run with k_n multiplied by `factor` (1 thread).
    pub fn stiffness(factor: f64) -> Variant {
        Variant { label: format!("k_n x {factor}"), threads: 1, perturbation: Perturbation::Stiffness(factor) }
    }
}

/// The runs whose spread defines the numerical noise: results that must count as unchanged.
pub fn noise_variants() -> Vec<Variant> {
    let v = |label: &str, threads, perturbation| Variant { label: label.into(), threads, perturbation };
    let mut out = vec![v("2 threads", 2, Perturbation::None)];
    for seed in 1..=3 {
        out.push(v(
            &format!("bed jitter 1e-12 m (seed {seed})"),
            1,
            Perturbation::BedJitter { amplitude: 1e-12, seed },
        ));
    }
    out.push(v("impact point +1e-9 m", 1, Perturbation::ImpactShift(1e-9)));
    out.push(v("impact point -1e-9 m", 1, Perturbation::ImpactShift(-1e-9)));
    out
}

/// The run that reorders every force sum (grains kept in id order): it must pass tolerances
/// derived without it, as a kernel rewrite must.
pub fn reordering_variant() -> Variant {
    Variant { label: "unsorted grains (reordered sums)".into(), threads: 1, perturbation: Perturbation::Unsorted }
}

/// The runs that must fail: k_n × (1 ± [`STIFFNESS_CHANGE`]).
pub fn stiffness_variants() -> Vec<Variant> {
    vec![Variant::stiffness(1.0 + STIFFNESS_CHANGE), Variant::stiffness(1.0 - STIFFNESS_CHANGE)]
}

/// `case` with k_n of every pair multiplied by `factor` (dimensionless). The time step, k_t and the
/// bed recipe (so the committed bed) are unchanged: the change a normal-force kernel that
/// applied the wrong stiffness would make.
pub fn scale_normal_stiffness(case: &Case, factor: f64) -> Case {
    let mut c = case.clone();
    c.kn *= factor;
    for m in [&mut c.materials.grain, &mut c.materials.wall, &mut c.materials.projectile] {
        m.kn *= factor;
    }
    c
}

/// One sample of a golden run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Simulated time (s).
    pub t_s: f64,
    /// Depth of the projectile's tip below the bed's initial mean surface (mm).
    pub depth_mm: f64,
    /// Ejected mass so far, paper criterion (g).
    pub ejected_g: f64,
}

/// The samples of one run and its final state.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// Samples at t = 0 and every sample interval (the last one at the end of the run).
    pub samples: Vec<Sample>,
    /// [`World::state_hash`] at the end.
    pub state_hash: String,
    /// Time step (s).
    pub h: f64,
    /// Steps taken.
    pub steps: u64,
    /// Wall time of the run (s).
    pub wall_time_s: f64,
}

/// `case` with the golden window: [`MAX_TIME_S`] and [`SAMPLE_INTERVAL_S`].
pub fn windowed(mut case: Case) -> Case {
    case.run.max_time = MAX_TIME_S;
    case.run.series_interval = SAMPLE_INTERVAL_S;
    case
}

/// Runs `case` (as given: apply [`windowed`] first) on `bed` with `variant`'s perturbation and
/// threads, sampling depth and ejected mass as the native runner's series.csv does: at t = 0,
/// then every `round(series_interval / h)` steps up to `round(max_time / h)` steps.
pub fn run_trace(case: &Case, bed: &Bed, variant: &Variant) -> Result<Trace, GoldenError> {
    let start = Instant::now();
    let mut case = case.clone();
    let mut bed = bed.clone();
    match variant.perturbation {
        Perturbation::None | Perturbation::Unsorted => {}
        Perturbation::Stiffness(f) => case = scale_normal_stiffness(&case, f),
        Perturbation::BedJitter { amplitude, seed } => {
            let mut rng = SplitMix64::new(seed);
            for x in &mut bed.particles.pos {
                *x += DVec3::new(rng.symmetric(amplitude), rng.symmetric(amplitude), rng.symmetric(amplitude));
            }
        }
        Perturbation::ImpactShift(dx) => case.impact_point[0] += dx,
    }
    let (mut w, packing, _) = native::build_world(&case, &bed);
    if variant.perturbation == Perturbation::Unsorted {
        let cfg = crate::engine::WorldConfig { sort_particles: false, ..w.cfg.clone() };
        w = World::new(w.particles, w.bodies, w.materials, cfg);
    }
    w.set_threads(variant.threads);
    let mut initial = vec![None; w.particles.id.iter().map(|&i| i as usize + 1).max().unwrap_or(0)];
    for (i, &id) in w.particles.id.iter().enumerate() {
        initial[id as usize] = Some(w.particles.pos[i]);
    }
    let lookup = |id: u32| initial.get(id as usize).copied().flatten();
    let container = case.container();
    let sample = |w: &World| Sample {
        t_s: w.time,
        depth_mm: (packing.surface_height - native::tip_z(&w.bodies[1])) * 1e3,
        ejected_g: metrics::ejected(&w.particles, &container, &lookup).mass * 1e3,
    };
    let every = ((case.run.series_interval / case.h).round() as u64).max(1);
    let max_steps = (case.run.max_time / case.h).round() as u64;
    let mut samples = vec![sample(&w)];
    while w.step < max_steps {
        w.run_steps(every.min(max_steps - w.step))
            .map_err(|d| GoldenError::Diverged { variant: variant.label.clone(), message: d.to_string() })?;
        samples.push(sample(&w));
    }
    Ok(Trace {
        samples,
        state_hash: w.state_hash(),
        h: case.h,
        steps: w.step,
        wall_time_s: start.elapsed().as_secs_f64(),
    })
}

/// How the tolerances follow from the noise measured at blessing: at each sample, the
/// tolerance is `max(floor, factor × envelope)`, where the envelope is the largest deviation of
/// any noise run from the golden run at this sample or any earlier one (chaos only grows).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rule {
    /// Smallest depth tolerance (mm): 1 nm, far above the round-off of a reordered sum before the
    /// chaos of the grain contacts has amplified it.
    pub depth_floor_mm: f64,
    /// Depth tolerance over the depth noise envelope (dimensionless).
    pub depth_noise_factor: f64,
    /// Smallest ejected-mass tolerance (g): two grains (grains are counted whole).
    pub ejected_floor_g: f64,
    /// Ejected-mass tolerance over its noise envelope (dimensionless).
    pub ejected_noise_factor: f64,
}

impl Rule {
    /// The rule of [`bless`] for a bed of grains of mass `grain_mass` (kg): depth 5 × the
    /// noise (floor 1 nm), ejected mass 3 × the noise (floor two grains).
    pub fn standard(grain_mass: f64) -> Rule {
        Rule {
            depth_floor_mm: 1e-6,
            depth_noise_factor: 5.0,
            ejected_floor_g: 2.0 * grain_mass * 1e3,
            ejected_noise_factor: 3.0,
        }
    }
}

/// One row of the golden series.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoldenRow {
    /// Simulated time (s).
    pub t_s: f64,
    /// Golden depth (mm).
    pub depth_mm: f64,
    /// Allowed |measured − golden| depth (mm).
    pub depth_tol_mm: f64,
    /// Golden ejected mass (g).
    pub ejected_g: f64,
    /// Allowed |measured − golden| ejected mass (g).
    pub ejected_tol_g: f64,
    /// Measured at blessing: largest |Δ depth| of the noise runs at this sample (mm).
    pub depth_noise_mm: f64,
    /// Measured at blessing: smaller |Δ depth| of the k_n ±1 % runs at this sample (mm).
    pub depth_kn_mm: f64,
    /// Measured at blessing: |Δ depth| of the reordering run at this sample (mm).
    pub depth_reordering_mm: f64,
    /// Measured at blessing: largest |Δ ejected mass| of the noise runs (g).
    pub ejected_noise_g: f64,
    /// Measured at blessing: smaller |Δ ejected mass| of the k_n ±1 % runs (g).
    pub ejected_kn_g: f64,
}

/// What blessing measured, in brief (the per-sample sizes are in the rows). "k_n effect" is the
/// smaller |measured − golden| of the two stiffness runs, "noise" the largest of the noise runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Measured {
    /// The noise runs (they set the tolerances).
    pub noise_runs: Vec<String>,
    /// The reordering run: a genuine reordering of every force sum, not used for the tolerances;
    /// it must pass them.
    pub reordering_run: String,
    /// The stiffness runs (they must fail).
    pub stiffness_runs: Vec<String>,
    /// Whether the 2-thread run was bit-identical to the golden run (same state hash).
    pub threads_bit_identical: bool,
    /// First and last sample (ms) at which both stiffness runs fail on the depth.
    pub window_ms: [f64; 2],
    /// Smallest and largest depth effect of k_n ±1 % at the samples in the window (mm).
    pub depth_kn_in_window_mm: [f64; 2],
    /// Largest depth noise in the window (mm).
    pub depth_noise_in_window_mm: f64,
    /// Largest depth deviation of the reordering run in the window (mm).
    pub depth_reordering_in_window_mm: f64,
    /// Largest depth effect of k_n ±1 % over the run (mm).
    pub depth_kn_max_mm: f64,
    /// Largest depth noise over the run (mm).
    pub depth_noise_max_mm: f64,
    /// Largest depth deviation of the reordering run over the run (mm).
    pub depth_reordering_max_mm: f64,
    /// Largest ejected-mass effect of k_n ±1 % over the run (g).
    pub ejected_kn_max_g: f64,
    /// Largest ejected-mass noise over the run (g).
    pub ejected_noise_max_g: f64,
    /// Largest ejected-mass deviation of the reordering run (g).
    pub ejected_reordering_max_g: f64,
    /// Per stiffness run: at how many samples and when its depth fails, and by how much.
    pub stiffness_failures: Vec<String>,
    /// Largest |measured − golden| / tolerance of the reordering run, any quantity (dimensionless).
    pub reordering_worst_ratio: f64,
}

/// The golden file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Golden {
    /// Format version ([`FORMAT`]).
    pub format: u32,
    /// Case file, relative to the golden file's directory.
    pub case: String,
    /// Bed directory, relative to the golden file's directory.
    pub beds: String,
    /// Simulated time of the run (s).
    pub max_time_s: f64,
    /// Sample interval (s).
    pub sample_interval_s: f64,
    /// Threads of the blessed run.
    pub threads: usize,
    /// Why the series was (re-)blessed.
    pub reason: String,
    /// When (UTC, RFC 3339).
    pub blessed_utc: String,
    /// ejecta's version.
    pub ejecta_version: String,
    /// `git describe --always --dirty` of the blessing build.
    pub git_rev: String,
    /// Hash of the resolved, windowed case.
    pub case_hash: String,
    /// Content hash of the bed.
    pub bed_content_hash: String,
    /// Time step (s).
    pub time_step_s: f64,
    /// Steps of the run.
    pub steps: u64,
    /// Final-state hash of the blessed run (informational).
    pub state_hash: String,
    /// The tolerance rule.
    pub rule: Rule,
    /// What blessing measured.
    pub measured: Measured,
    /// The series.
    pub series: Series,
}

/// The golden series.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Series {
    /// One row per sample.
    pub rows: Vec<GoldenRow>,
}

impl Golden {
    /// Reads a golden file.
    pub fn read(path: &Path) -> Result<Golden, GoldenError> {
        let text =
            std::fs::read_to_string(path).map_err(|e| GoldenError::Io { path: path.to_path_buf(), source: e })?;
        let g: Golden = toml::from_str(&text)
            .map_err(|e| GoldenError::Format { path: path.to_path_buf(), message: e.to_string() })?;
        if g.format != FORMAT {
            return Err(GoldenError::Format {
                path: path.to_path_buf(),
                message: format!("format {} is not the supported {FORMAT}", g.format),
            });
        }
        if g.series.rows.is_empty() {
            return Err(GoldenError::Format { path: path.to_path_buf(), message: "no rows".into() });
        }
        Ok(g)
    }

    /// The file's text: the header with comments, the rule, what was measured, and one line per
    /// sample.
    pub fn to_toml(&self) -> String {
        let s = |x: &str| toml::Value::String(x.to_string()).to_string();
        let f = |x: f64| format!("{x:?}");
        let m = &self.measured;
        let list = |v: &[String]| format!("[{}]", v.iter().map(|x| s(x)).collect::<Vec<_>>().join(", "));
        let mut t = String::new();
        t.push_str(
            "# Golden regression series of the native engine (docs/validation.md, \"Golden regression test\").\n\
             # Written by `ejecta golden bless --reason \"...\"`, checked by `ejecta golden check` and by\n\
             # tests/integration/golden.rs. Do not edit by hand: re-bless, giving the reason.\n\n",
        );
        t.push_str(&format!("format = {}\n", self.format));
        t.push_str(&format!("case = {}    # relative to this file\n", s(&self.case)));
        t.push_str(&format!("beds = {}\n", s(&self.beds)));
        t.push_str(&format!("max_time_s = {}\n", f(self.max_time_s)));
        t.push_str(&format!("sample_interval_s = {}\n", f(self.sample_interval_s)));
        t.push_str(&format!("threads = {}\n\n", self.threads));
        t.push_str(&format!("reason = {}\n", s(&self.reason)));
        t.push_str(&format!("blessed_utc = {}\n", s(&self.blessed_utc)));
        t.push_str(&format!("ejecta_version = {}\n", s(&self.ejecta_version)));
        t.push_str(&format!("git_rev = {}\n", s(&self.git_rev)));
        t.push_str(&format!("case_hash = {}    # the resolved case with the window above\n", s(&self.case_hash)));
        t.push_str(&format!("bed_content_hash = {}\n", s(&self.bed_content_hash)));
        t.push_str(&format!("time_step_s = {}\n", f(self.time_step_s)));
        t.push_str(&format!("steps = {}\n", self.steps));
        t.push_str(&format!(
            "state_hash = {}    # informational: a different final state alone is no failure\n\n",
            s(&self.state_hash)
        ));
        let r = &self.rule;
        t.push_str(
            "# Tolerance at each sample: max(floor, factor x envelope), the envelope being the largest deviation\n\
             # of any noise run from the golden run at this sample or an earlier one.\n[rule]\n",
        );
        t.push_str(&format!("depth_floor_mm = {}\n", f(r.depth_floor_mm)));
        t.push_str(&format!("depth_noise_factor = {}\n", f(r.depth_noise_factor)));
        t.push_str(&format!("ejected_floor_g = {}\n", f(r.ejected_floor_g)));
        t.push_str(&format!("ejected_noise_factor = {}\n\n", f(r.ejected_noise_factor)));
        t.push_str(
            "# Measured when blessing. Noise: the largest |measured - golden| over the noise runs; k_n: the\n\
             # smaller |measured - golden| of the k_n x 1.01 and x 0.99 runs (per sample in the rows).\n[measured]\n",
        );
        t.push_str(&format!("noise_runs = {}\n", list(&m.noise_runs)));
        t.push_str(&format!("reordering_run = {}\n", s(&m.reordering_run)));
        t.push_str(&format!("stiffness_runs = {}\n", list(&m.stiffness_runs)));
        t.push_str(&format!("threads_bit_identical = {}\n", m.threads_bit_identical));
        t.push_str("# the window: the samples at which both k_n runs fail on the depth\n");
        t.push_str(&format!("window_ms = [{}, {}]\n", f(m.window_ms[0]), f(m.window_ms[1])));
        t.push_str(&format!(
            "depth_kn_in_window_mm = [{}, {}]    # smallest, largest\n",
            f(m.depth_kn_in_window_mm[0]),
            f(m.depth_kn_in_window_mm[1])
        ));
        t.push_str(&format!("depth_noise_in_window_mm = {}\n", f(m.depth_noise_in_window_mm)));
        t.push_str(&format!("depth_reordering_in_window_mm = {}\n", f(m.depth_reordering_in_window_mm)));
        t.push_str("# over the whole run\n");
        t.push_str(&format!("depth_kn_max_mm = {}\n", f(m.depth_kn_max_mm)));
        t.push_str(&format!("depth_noise_max_mm = {}\n", f(m.depth_noise_max_mm)));
        t.push_str(&format!("depth_reordering_max_mm = {}\n", f(m.depth_reordering_max_mm)));
        t.push_str(&format!("ejected_kn_max_g = {}\n", f(m.ejected_kn_max_g)));
        t.push_str(&format!("ejected_noise_max_g = {}\n", f(m.ejected_noise_max_g)));
        t.push_str(&format!("ejected_reordering_max_g = {}\n", f(m.ejected_reordering_max_g)));
        t.push_str(&format!("stiffness_failures = {}\n", list(&m.stiffness_failures)));
        t.push_str(&format!("reordering_worst_ratio = {}\n\n", f(m.reordering_worst_ratio)));
        t.push_str("[series]\nrows = [\n");
        for r in &self.series.rows {
            t.push_str(&format!(
                "  {{ t_s = {}, depth_mm = {}, depth_tol_mm = {}, ejected_g = {}, ejected_tol_g = {}, depth_noise_mm = {}, depth_kn_mm = {}, depth_reordering_mm = {}, ejected_noise_g = {}, ejected_kn_g = {} }},\n",
                f(r.t_s),
                f(r.depth_mm),
                f(r.depth_tol_mm),
                f(r.ejected_g),
                f(r.ejected_tol_g),
                f(r.depth_noise_mm),
                f(r.depth_kn_mm),
                f(r.depth_reordering_mm),
                f(r.ejected_noise_g),
                f(r.ejected_kn_g)
            ));
        }
        t.push_str("]\n");
        t
    }
}

/// One compared quantity at one sample.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// `depth_mm`, `ejected_g`, or `time_s` (the sample grid itself).
    pub quantity: &'static str,
    /// Simulated time of the golden sample (s).
    pub t_s: f64,
    /// Golden value (unit of the quantity).
    pub golden: f64,
    /// Measured value (unit of the quantity; NaN if the run has no such sample).
    pub measured: f64,
    /// Measured − golden (unit of the quantity).
    pub difference: f64,
    /// Allowed |difference| (unit of the quantity).
    pub tolerance: f64,
    /// |difference| ≤ tolerance.
    pub passed: bool,
}

/// The outcome of a comparison.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// Every compared quantity, in time order, depth before ejected mass.
    pub rows: Vec<Row>,
    /// The golden final-state hash.
    pub golden_hash: String,
    /// The measured final-state hash.
    pub measured_hash: String,
    /// Informational notes (changed case or bed hashes, a different state hash).
    pub notes: Vec<String>,
    /// Wall time of the run (s).
    pub wall_time_s: f64,
}

impl Comparison {
    /// True if every row passed.
    pub fn passed(&self) -> bool {
        self.rows.iter().all(|r| r.passed)
    }
    /// The failed rows.
    pub fn failures(&self) -> impl Iterator<Item = &Row> {
        self.rows.iter().filter(|r| !r.passed)
    }
}

/// Compares a run with the golden series: per sample, the time grid (within 1e-12 s), the depth
/// and the ejected mass, each against its tolerance. A missing sample fails.
pub fn compare(golden: &Golden, trace: &Trace) -> Comparison {
    let mut rows = Vec::new();
    let row = |quantity, t_s, golden: f64, measured: f64, tolerance: f64| {
        let difference = measured - golden;
        Row { quantity, t_s, golden, measured, difference, tolerance, passed: difference.abs() <= tolerance }
    };
    for (i, g) in golden.series.rows.iter().enumerate() {
        match trace.samples.get(i) {
            Some(m) => {
                if (m.t_s - g.t_s).abs() > 1e-12 {
                    rows.push(row("time_s", g.t_s, g.t_s, m.t_s, 1e-12));
                }
                rows.push(row("depth_mm", g.t_s, g.depth_mm, m.depth_mm, g.depth_tol_mm));
                rows.push(row("ejected_g", g.t_s, g.ejected_g, m.ejected_g, g.ejected_tol_g));
            }
            None => rows.push(row("time_s", g.t_s, g.t_s, f64::NAN, 1e-12)),
        }
    }
    if trace.samples.len() > golden.series.rows.len() {
        let t = trace.samples[golden.series.rows.len()].t_s;
        rows.push(Row {
            quantity: "time_s",
            t_s: t,
            golden: f64::NAN,
            measured: t,
            difference: f64::NAN,
            tolerance: 1e-12,
            passed: false,
        });
    }
    let mut notes = Vec::new();
    if trace.state_hash != golden.state_hash {
        notes.push("the final-state hash differs from the blessed one (informational: not a failure)".into());
    }
    Comparison {
        rows,
        golden_hash: golden.state_hash.clone(),
        measured_hash: trace.state_hash.clone(),
        notes,
        wall_time_s: trace.wall_time_s,
    }
}

/// Runs `case` (windowed as the golden file says) on `bed` with `variant` and compares it with
/// `golden`. The integration tests call this with a perturbed variant to see it fail.
pub fn check_case(golden: &Golden, case: &Case, bed: &Bed, variant: &Variant) -> Result<Comparison, GoldenError> {
    let mut case = case.clone();
    case.run.max_time = golden.max_time_s;
    case.run.series_interval = golden.sample_interval_s;
    let trace = run_trace(&case, bed, variant)?;
    Ok(compare(golden, &trace))
}

/// The golden file at `path`, its case (windowed) and its bed (from the file's bed directory,
/// or `beds` if given).
pub fn load(path: &Path, beds: Option<&Path>) -> Result<(Golden, Case, Bed), GoldenError> {
    let golden = Golden::read(path)?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let case_path = dir.join(&golden.case);
    let mut case = Case::from_file(&case_path)?;
    case.run.max_time = golden.max_time_s;
    case.run.series_interval = golden.sample_interval_s;
    let beds = beds.map(Path::to_path_buf).unwrap_or_else(|| dir.join(&golden.beds));
    let bed = load_bed(&case, &case_path, &beds)?;
    Ok((golden, case, bed))
}

fn load_bed(case: &Case, case_path: &Path, beds: &Path) -> Result<Bed, GoldenError> {
    Bed::load_cached(beds, &case.bed)?.ok_or_else(|| GoldenError::MissingBed {
        case: case_path.to_path_buf(),
        recipe: case.bed.hash(),
        dir: beds.to_path_buf(),
    })
}

/// `ejecta golden check`: reruns the golden file's case with `variant` (normally
/// [`Variant::plain`]) and compares. A changed case or bed hash is noted, not failed: the
/// numbers decide.
pub fn check(path: &Path, beds: Option<&Path>, variant: &Variant) -> Result<Comparison, GoldenError> {
    let (golden, case, bed) = load(path, beds)?;
    let mut c = check_case(&golden, &case, &bed, variant)?;
    if case.hash() != golden.case_hash {
        c.notes.push(format!(
            "the resolved case differs from the blessed one (hash {} vs {})",
            short(&case.hash()),
            short(&golden.case_hash)
        ));
    }
    if bed.meta.content_hash != golden.bed_content_hash {
        c.notes.push(format!(
            "the bed differs from the blessed one (content hash {} vs {})",
            short(&bed.meta.content_hash),
            short(&golden.bed_content_hash)
        ));
    }
    Ok(c)
}

fn short(h: &str) -> &str {
    &h[..h.len().min(16)]
}

/// Options of [`bless`].
#[derive(Clone, Debug)]
pub struct BlessOptions {
    /// The golden file to write.
    pub out: PathBuf,
    /// The case file.
    pub case: PathBuf,
    /// The bed directory.
    pub beds: PathBuf,
    /// Why the series is (re-)blessed; required, not blank.
    pub reason: String,
    /// Threads of the golden run.
    pub threads: usize,
}

/// `ejecta golden bless`: runs the golden case, the noise runs ([`noise_variants`]), the
/// reordering run ([`reordering_variant`]) and the stiffness runs ([`stiffness_variants`]);
/// derives the tolerances from the noise with [`Rule::standard`]; refuses
/// ([`GoldenError::NotDiscriminating`]) unless both stiffness runs fail on the depth at a common
/// sample and the reordering run passes; and writes the golden file. Each finished run is
/// reported to `progress` (stage `golden`).
pub fn bless(opts: &BlessOptions, progress: &mut dyn Progress) -> Result<Golden, GoldenError> {
    let reason = opts.reason.trim();
    if reason.is_empty() {
        return Err(GoldenError::NoReason);
    }
    let case = windowed(Case::from_file(&opts.case)?);
    let bed = load_bed(&case, &opts.case, &opts.beds)?;
    let mut run = |v: &Variant| -> Result<Trace, GoldenError> {
        let t = run_trace(&case, &bed, v)?;
        progress.finish("golden", &format!("{}: {} samples in {:.1} s", v.label, t.samples.len(), t.wall_time_s));
        Ok(t)
    };
    let base = run(&Variant::plain(opts.threads))?;
    let (noise_v, reorder_v, stiff_v) = (noise_variants(), reordering_variant(), stiffness_variants());
    let noise = noise_v.iter().map(&mut run).collect::<Result<Vec<_>, _>>()?;
    let reorder = run(&reorder_v)?;
    let stiff = stiff_v.iter().map(&mut run).collect::<Result<Vec<_>, _>>()?;
    let n = base.samples.len();
    if noise.iter().chain(&stiff).chain([&reorder]).any(|t| t.samples.len() != n) {
        return Err(GoldenError::NotDiscriminating("a perturbed run has another number of samples".into()));
    }
    if base.samples.iter().any(|s| !s.depth_mm.is_finite() || !s.ejected_g.is_finite()) {
        return Err(GoldenError::NotDiscriminating("the golden run has non-finite samples".into()));
    }
    type Quantity = fn(&Sample) -> f64;
    let (depth, ejected): (Quantity, Quantity) = (|s| s.depth_mm, |s| s.ejected_g);
    let dev = |t: &Trace, i: usize, q: Quantity| (q(&t.samples[i]) - q(&base.samples[i])).abs();
    let largest = |runs: &[Trace], i, q| runs.iter().map(|t| dev(t, i, q)).fold(0.0, f64::max);
    let smallest = |runs: &[Trace], i, q| runs.iter().map(|t| dev(t, i, q)).fold(f64::INFINITY, f64::min);
    let rule = Rule::standard(case.bed.grain_mass);
    let (mut env_d, mut env_e) = (0.0f64, 0.0f64);
    let rows: Vec<GoldenRow> = (0..n)
        .map(|i| {
            let (nd, ne) = (largest(&noise, i, depth), largest(&noise, i, ejected));
            env_d = env_d.max(nd);
            env_e = env_e.max(ne);
            GoldenRow {
                t_s: base.samples[i].t_s,
                depth_mm: base.samples[i].depth_mm,
                depth_tol_mm: rule.depth_floor_mm.max(rule.depth_noise_factor * env_d),
                ejected_g: base.samples[i].ejected_g,
                ejected_tol_g: rule.ejected_floor_g.max(rule.ejected_noise_factor * env_e),
                depth_noise_mm: nd,
                depth_kn_mm: smallest(&stiff, i, depth),
                depth_reordering_mm: dev(&reorder, i, depth),
                ejected_noise_g: ne,
                ejected_kn_g: smallest(&stiff, i, ejected),
            }
        })
        .collect();
    // The window: samples where both stiffness runs fail on the depth.
    let failing: Vec<usize> = (0..n).filter(|&i| rows[i].depth_kn_mm > rows[i].depth_tol_mm).collect();
    let (Some(&first), Some(&last)) = (failing.first(), failing.last()) else {
        return Err(GoldenError::NotDiscriminating(format!(
            "at no sample do both k_n x (1 ± {STIFFNESS_CHANGE}) runs exceed the depth tolerance; the golden window or rule in src/golden.rs must change first"
        )));
    };
    let over = |range: std::ops::RangeInclusive<usize>, q: fn(&GoldenRow) -> f64| {
        rows[range].iter().map(q).fold(0.0, f64::max)
    };
    let kn_in = failing.iter().map(|&i| rows[i].depth_kn_mm);
    let all = 0..=n - 1;
    let measured = Measured {
        noise_runs: noise_v.iter().map(|v| v.label.clone()).collect(),
        reordering_run: reorder_v.label.clone(),
        stiffness_runs: stiff_v.iter().map(|v| v.label.clone()).collect(),
        threads_bit_identical: noise_v
            .iter()
            .zip(&noise)
            .filter(|(v, _)| v.perturbation == Perturbation::None)
            .all(|(_, t)| t.state_hash == base.state_hash),
        window_ms: [rows[first].t_s * 1e3, rows[last].t_s * 1e3],
        depth_kn_in_window_mm: [kn_in.clone().fold(f64::INFINITY, f64::min), kn_in.fold(0.0, f64::max)],
        depth_noise_in_window_mm: over(first..=last, |r| r.depth_noise_mm),
        depth_reordering_in_window_mm: over(first..=last, |r| r.depth_reordering_mm),
        depth_kn_max_mm: over(all.clone(), |r| r.depth_kn_mm),
        depth_noise_max_mm: over(all.clone(), |r| r.depth_noise_mm),
        depth_reordering_max_mm: over(all.clone(), |r| r.depth_reordering_mm),
        ejected_kn_max_g: over(all.clone(), |r| r.ejected_kn_g),
        ejected_noise_max_g: over(all, |r| r.ejected_noise_g),
        ejected_reordering_max_g: (0..n).map(|i| dev(&reorder, i, ejected)).fold(0.0, f64::max),
        stiffness_failures: Vec::new(),
        reordering_worst_ratio: 0.0,
    };
    let dir = opts.out.parent().unwrap_or(Path::new("."));
    let mut golden = Golden {
        format: FORMAT,
        case: relative(dir, &opts.case)?,
        beds: relative(dir, &opts.beds)?,
        max_time_s: case.run.max_time,
        sample_interval_s: case.run.series_interval,
        threads: opts.threads,
        reason: reason.to_string(),
        blessed_utc: crate::provenance::utc_now(),
        ejecta_version: crate::provenance::VERSION.into(),
        git_rev: crate::provenance::GIT_REV.into(),
        case_hash: case.hash(),
        bed_content_hash: bed.meta.content_hash.clone(),
        time_step_s: base.h,
        steps: base.steps,
        state_hash: base.state_hash.clone(),
        rule,
        measured,
        series: Series { rows },
    };
    for (v, t) in stiff_v.iter().zip(&stiff) {
        let c = compare(&golden, t);
        let failed: Vec<&Row> = c.failures().filter(|r| r.quantity == "depth_mm").collect();
        let ratios = failed.iter().map(|r| r.difference.abs() / r.tolerance);
        let (least, worst) = (ratios.clone().fold(f64::INFINITY, f64::min), ratios.fold(0.0, f64::max));
        golden.measured.stiffness_failures.push(format!(
            "{}: the depth fails at {} of {n} samples between {:.2} and {:.2} ms, by {least:.1} to {worst:.0} x the tolerance",
            v.label,
            failed.len(),
            failed.first().map_or(f64::NAN, |r| r.t_s * 1e3),
            failed.last().map_or(f64::NAN, |r| r.t_s * 1e3),
        ));
    }
    let c = compare(&golden, &reorder);
    golden.measured.reordering_worst_ratio =
        c.rows.iter().map(|r| r.difference.abs() / r.tolerance).fold(0.0, f64::max);
    if !c.passed() {
        return Err(GoldenError::NotDiscriminating(format!(
            "the reordering run ({}) fails the derived tolerances (worst |difference| / tolerance {:.2}); the golden window or rule in src/golden.rs must change first",
            reorder_v.label, golden.measured.reordering_worst_ratio
        )));
    }
    crate::atomic::write(&opts.out, golden.to_toml().as_bytes())
        .map_err(|e| GoldenError::Io { path: opts.out.clone(), source: e })?;
    Ok(golden)
}

/// `to` relative to the directory `from` (created if missing; both made absolute), with `/`
/// separators.
fn relative(from: &Path, to: &Path) -> Result<String, GoldenError> {
    let dot = |p: &Path| if p.as_os_str().is_empty() { PathBuf::from(".") } else { p.to_path_buf() };
    let (from, to) = (dot(from), dot(to));
    fn io(p: &Path) -> impl FnOnce(std::io::Error) -> GoldenError + '_ {
        move |e| GoldenError::Io { path: p.to_path_buf(), source: e }
    }
    std::fs::create_dir_all(&from).map_err(io(&from))?;
    let a = std::fs::canonicalize(&from).map_err(io(&from))?;
    let b = std::fs::canonicalize(&to).map_err(io(&to))?;
    let (ac, bc): (Vec<Component>, Vec<Component>) = (a.components().collect(), b.components().collect());
    let common = ac.iter().zip(&bc).take_while(|(x, y)| x == y).count();
    let mut parts: Vec<String> = vec!["..".into(); ac.len() - common];
    parts.extend(bc[common..].iter().map(|c| c.as_os_str().to_string_lossy().into_owned()));
    Ok(if parts.is_empty() { ".".into() } else { parts.join("/") })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn golden(rows: Vec<GoldenRow>) -> Golden {
        Golden {
            format: FORMAT,
            case: "../../cases/ci/cone90-ps2.toml".into(),
            beds: "../../beds".into(),
            max_time_s: 1e-4,
            sample_interval_s: 5e-5,
            threads: 1,
            reason: "a \"quoted\" reason\nover two lines".into(),
            blessed_utc: "2026-01-01T00:00:00Z".into(),
            ejecta_version: "0.1.0".into(),
            git_rev: "abc".into(),
            case_hash: "c".into(),
            bed_content_hash: "b".into(),
            time_step_s: 5.67e-7,
            steps: 176,
            state_hash: "s".into(),
            rule: Rule::standard(0.163e-3),
            measured: Measured {
                noise_runs: vec!["2 threads".into()],
                reordering_run: "unsorted".into(),
                stiffness_runs: vec!["k_n x 1.01".into()],
                threads_bit_identical: true,
                window_ms: [0.2, 0.6],
                depth_kn_in_window_mm: [1e-5, 3e-3],
                depth_noise_in_window_mm: 5e-5,
                depth_reordering_in_window_mm: 2e-7,
                depth_kn_max_mm: 0.1,
                depth_noise_max_mm: 0.07,
                depth_reordering_max_mm: 0.02,
                ejected_kn_max_g: 0.8,
                ejected_noise_max_g: 0.5,
                ejected_reordering_max_g: 0.3,
                stiffness_failures: vec!["k_n x 1.01: ...".into()],
                reordering_worst_ratio: 0.1,
            },
            series: Series { rows },
        }
    }

    fn row(t_s: f64, depth_mm: f64) -> GoldenRow {
        GoldenRow {
            t_s,
            depth_mm,
            depth_tol_mm: 1e-3,
            ejected_g: 0.0,
            ejected_tol_g: 0.326,
            depth_noise_mm: 1e-10,
            depth_kn_mm: 2e-3,
            depth_reordering_mm: 0.0,
            ejected_noise_g: 0.0,
            ejected_kn_g: 0.0,
        }
    }

    /// The written file reads back to the same values, bit for bit, reason and all.
    #[test]
    fn golden_file_round_trips() {
        let g = golden(vec![row(0.0, -2.071_051_127_654_683), row(4.992283311e-5, 0.1 + 0.2)]);
        let text = g.to_toml();
        let back: Golden = toml::from_str(&text).unwrap();
        assert_eq!(back, g);
    }

    /// A deviation beyond the tolerance fails that row only; a missing or shifted sample fails;
    /// a different state hash alone is a note.
    #[test]
    fn comparison_fails_only_beyond_the_tolerance() {
        let g = golden(vec![row(0.0, 1.0), row(5e-5, 2.0)]);
        let trace = |d: [f64; 2], t1: f64| Trace {
            samples: vec![
                Sample { t_s: 0.0, depth_mm: d[0], ejected_g: 0.0 },
                Sample { t_s: t1, depth_mm: d[1], ejected_g: 0.1 },
            ],
            state_hash: "other".into(),
            h: 5.67e-7,
            steps: 176,
            wall_time_s: 0.0,
        };
        let ok = compare(&g, &trace([1.0 + 9e-4, 2.0 - 9e-4], 5e-5));
        assert!(ok.passed(), "{:?}", ok.rows);
        assert_eq!(ok.rows.len(), 4);
        assert_eq!(ok.notes.len(), 1, "the hash differs: noted");
        let bad = compare(&g, &trace([1.0, 2.0 + 1.1e-3], 5e-5));
        assert_eq!(bad.failures().map(|r| (r.quantity, r.t_s)).collect::<Vec<_>>(), vec![("depth_mm", 5e-5)]);
        assert!(!compare(&g, &trace([1.0, 2.0], 6e-5)).passed(), "a shifted time grid fails");
        let mut short = trace([1.0, 2.0], 5e-5);
        short.samples.pop();
        assert!(!compare(&g, &short).passed(), "a missing sample fails");
    }

    #[test]
    fn relative_paths() {
        let tmp = tempfile::tempdir().unwrap();
        let a = tmp.path().join("reference/golden");
        let b = tmp.path().join("cases/ci");
        std::fs::create_dir_all(&a).unwrap();
        std::fs::create_dir_all(&b).unwrap();
        std::fs::write(b.join("x.toml"), "").unwrap();
        assert_eq!(relative(&a, &b.join("x.toml")).unwrap(), "../../cases/ci/x.toml");
        assert_eq!(relative(&a, &a).unwrap(), ".");
    }

    /// The stiffness hook scales k_n of every pair and nothing else.
    #[test]
    fn stiffness_hook_changes_only_kn() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let case = Case::from_file(&root.join(DEFAULT_CASE)).unwrap();
        let s = scale_normal_stiffness(&case, 1.01);
        assert_eq!(s.kn, case.kn * 1.01);
        assert_eq!(s.materials.projectile.kn, case.materials.projectile.kn * 1.01);
        assert_eq!((s.h, s.kt, s.bed.hash()), (case.h, case.kt, case.bed.hash()));
        assert_eq!(s.materials.grain.kt, case.materials.grain.kt);
    }

    #[test]
    fn blessing_needs_a_reason() {
        let opts = BlessOptions {
            out: PathBuf::from("/nonexistent/golden.toml"),
            case: PathBuf::from(DEFAULT_CASE),
            beds: PathBuf::from("beds"),
            reason: "  \n".into(),
            threads: 1,
        };
        assert!(matches!(bless(&opts, &mut crate::progress::Silent), Err(GoldenError::NoReason)));
    }
}
