//! Throughput measurement for `ejecta bench` (issue #6): particle-steps per second of the native
//! engine on the standard beds, in two phases — the settled bed at rest, and the first milliseconds
//! of the 90° cone's impact — with the time per stage and the memory per particle.

use crate::bed::Bed;
use crate::case::Case;
use crate::engine::World;
use crate::engine::world::StageTimes;
use crate::runner::native;
use serde::Serialize;
use std::time::Instant;

/// One measured phase.
#[derive(Clone, Debug, Serialize)]
pub struct PhaseResult {
    /// Bed label.
    pub bed: String,
    /// `static` or `impact`.
    pub phase: String,
    /// Threads.
    pub threads: usize,
    /// Grains.
    pub n_grains: usize,
    /// Steps timed.
    pub steps: u64,
    /// Time step (s).
    pub h: f64,
    /// Normal stiffness (N/m).
    pub kn: f64,
    /// Wall time of the timed steps (s).
    pub wall_s: f64,
    /// Particle-steps per second.
    pub particle_steps_per_s: f64,
    /// Nanoseconds per particle-step.
    pub ns_per_particle_step: f64,
    /// Seconds in neighbour checks and rebuilds.
    pub neighbors_s: f64,
    /// Seconds in particle–particle contacts and the gather.
    pub pairs_s: f64,
    /// Seconds in grain–wall and grain–projectile contacts.
    pub walls_s: f64,
    /// Seconds in kicks, drift and predicted velocities.
    pub integrate_s: f64,
    /// Neighbour-list rebuilds during the timed steps.
    pub rebuilds: u64,
    /// Candidate pairs per grain at the end.
    pub pairs_per_grain: f64,
    /// Heap bytes per grain held by the engine (particles, lists with contact history, buffers).
    pub heap_bytes_per_grain: f64,
    /// Final-state hash (for checking that thread counts agree).
    pub state_hash: String,
}

fn measure(
    bed_label: &str,
    phase: &str,
    mut w: World,
    threads: usize,
    warmup: u64,
    steps: u64,
) -> Result<PhaseResult, crate::engine::Diverged> {
    w.set_threads(threads);
    w.run_steps(warmup)?;
    w.times = StageTimes::default();
    let r0 = w.nl.rebuilds;
    let t = Instant::now();
    w.run_steps(steps)?;
    let wall = t.elapsed().as_secs_f64();
    let n = w.particles.len();
    let ps = n as f64 * steps as f64;
    Ok(PhaseResult {
        bed: bed_label.to_string(),
        phase: phase.to_string(),
        threads,
        n_grains: n,
        steps,
        h: w.cfg.h,
        kn: w.materials.laws[0].kn,
        wall_s: wall,
        particle_steps_per_s: ps / wall,
        ns_per_particle_step: wall * 1e9 / ps,
        neighbors_s: w.times.neighbors.as_secs_f64(),
        pairs_s: w.times.pairs.as_secs_f64(),
        walls_s: w.times.walls.as_secs_f64(),
        integrate_s: w.times.integrate.as_secs_f64(),
        rebuilds: w.nl.rebuilds - r0,
        pairs_per_grain: w.nl.n_pairs() as f64 / n.max(1) as f64,
        heap_bytes_per_grain: w.heap_bytes() as f64 / n.max(1) as f64,
        state_hash: w.state_hash(),
    })
}

/// The settled bed at rest (container only, no projectile): `steps` timed steps after `warmup`.
pub fn static_phase(
    label: &str,
    case: &Case,
    bed: &Bed,
    threads: usize,
    warmup: u64,
    steps: u64,
) -> Result<PhaseResult, crate::engine::Diverged> {
    let (mut w, _, _) = native::build_world(case, bed);
    w.bodies.truncate(1);
    w.invalidate();
    measure(label, "static", w, threads, warmup, steps)
}

/// The case's projectile from its start above the surface, `steps` timed steps (no warm-up, so
/// the timed window starts at the first contact's approach).
pub fn impact_phase(
    label: &str,
    case: &Case,
    bed: &Bed,
    threads: usize,
    steps: u64,
) -> Result<PhaseResult, crate::engine::Diverged> {
    let (w, _, _) = native::build_world(case, bed);
    measure(label, "impact", w, threads, 0, steps)
}

/// Peak resident memory of this process (bytes), from /proc/self/status (Linux), if available.
pub fn peak_rss_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}
