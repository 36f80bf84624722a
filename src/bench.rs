//! Throughput measurement for `ejecta bench`: particle-steps per second of the native
//! engine on the standard beds, in two phases — the settled bed at rest, and the first milliseconds
//! of the 90° cone's impact — with the time per stage and the memory per particle.

use crate::bed::Bed;
use crate::case::Case;
use crate::engine::World;
use crate::engine::world::{HeapBreakdown, StageTimes};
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
    /// The native engine's heap by component (bytes, whole world; absent for LIGGGHTS).
    pub heap: Option<HeapBreakdown>,
    /// Final-state hash (for checking that thread counts agree).
    pub state_hash: String,
    /// Peak resident memory of an external code's processes (bytes; interpreter, libraries and
    /// all), from [`crate::external::ProcessEnd::peak_rss_bytes`]; `None` for native rows (the
    /// bench's own process peak is `peak_rss_bytes` of the JSON document).
    pub peak_rss_bytes: Option<u64>,
    /// Share of the grains asleep at the start of a phase from a run's checkpoint
    /// ([`checkpoint_phase`]); `None` for the other phases.
    pub asleep_fraction: Option<f64>,
    /// With sleeping on: the share of work item-steps (work items of 512 grains × timed steps)
    /// that were frozen (all grains and partners asleep, rows skipped); `None` with sleeping off
    /// and for external codes.
    pub items_frozen_fraction: Option<f64>,
    /// With sleeping on: the share of work item-steps that were dormant (frozen, with the contact
    /// phase and gather skipped whole); at most `items_frozen_fraction`.
    pub items_dormant_fraction: Option<f64>,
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
    let (f0, d0) = (w.frozen_item_steps(), w.dormant_item_steps());
    let t = Instant::now();
    w.run_steps(steps)?;
    let wall = t.elapsed().as_secs_f64();
    let n = w.particles.len();
    let item_steps = (n.div_ceil(crate::engine::neighbors::CHUNK) as u64 * steps).max(1) as f64;
    let share = |steps: u64| w.cfg.sleep.on().then_some(steps as f64 / item_steps);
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
        heap: Some(w.heap_breakdown()),
        state_hash: w.state_hash(),
        peak_rss_bytes: None,
        asleep_fraction: None,
        items_frozen_fraction: share(w.frozen_item_steps() - f0),
        items_dormant_fraction: share(w.dormant_item_steps() - d0),
    })
}

/// `steps` timed steps of a run's state at its checkpoint (`world`, as
/// [`native::checkpoint_world`] loads it), after `warmup`; the phase is named by its simulated
/// time, `t=0.4200s`, and its share of sleeping grains is in the row's `asleep_fraction`.
pub fn checkpoint_phase(
    label: &str,
    world: World,
    threads: usize,
    warmup: u64,
    steps: u64,
) -> Result<PhaseResult, crate::engine::Diverged> {
    let phase = format!("t={:.4}s", world.time);
    let asleep = world.asleep_fraction();
    let r = measure(label, &phase, world, threads, warmup, steps)?;
    Ok(PhaseResult { asleep_fraction: Some(asleep), ..r })
}

/// The static variant of an impact case: the same bed, constants and projectile, but the
/// projectile parked 0.2 m above the surface and nearly at rest, so every engine integrates the
/// settled bed for `steps` steps.
pub fn static_case(case: &Case, steps: u64) -> Case {
    let mut c = case.clone();
    c.start_gap = 0.2;
    c.impact_speed = 1e-3;
    c.run.max_time = steps as f64 * c.h;
    c.run.snapshot_times.clear();
    c
}

/// The impact case cut to its first `steps` steps.
pub fn impact_case(case: &Case, steps: u64) -> Case {
    let mut c = case.clone();
    c.run.max_time = steps as f64 * c.h;
    c.run.snapshot_times.clear();
    c
}

/// The settled bed at rest ([`static_case`]): `steps` timed steps after `warmup`.
pub fn static_phase(
    label: &str,
    case: &Case,
    bed: &Bed,
    threads: usize,
    warmup: u64,
    steps: u64,
) -> Result<PhaseResult, crate::engine::Diverged> {
    let (w, _, _) = native::build_world(&static_case(case, steps), bed);
    measure(label, "static", w, threads, warmup, steps)
}

/// The settled bed of `case` copied `tiles` times side by side on one floor, each copy in its own
/// container side wall, the projectile parked above the first ([`static_case`]): a bed of
/// `tiles` × N grains with the local structure of the original, for measuring how the cost per
/// particle-step scales with N before a bed that large is
/// prepared. Copies sit on a square-ish grid with 5 mm between containers.
///
/// Panics if `tiles` is 0.
pub fn tiled_world(case: &Case, bed: &Bed, tiles: usize, steps: u64) -> World {
    assert!(tiles > 0, "at least one tile");
    let (w0, _, _) = native::build_world(&static_case(case, steps), bed);
    let pitch = 2.0 * case.bed.container_radius + 5e-3;
    let cols = (tiles as f64).sqrt().ceil() as usize;
    let mut particles = crate::engine::Particles::default();
    let mut bodies = Vec::new();
    for t in 0..tiles {
        let shift = glam::DVec3::new((t % cols) as f64 * pitch, (t / cols) as f64 * pitch, 0.0);
        let p = &w0.particles;
        for i in 0..p.len() {
            particles.push(p.pos[i] + shift, p.vel[i], p.radius[i], p.mass[i], p.material[i]);
            *particles.omega.last_mut().expect("just pushed") = p.omega[i];
        }
        for b in &w0.bodies {
            if t > 0 && b.is_dynamic() {
                continue; // one projectile
            }
            let mut b = b.clone();
            if t > 0 {
                // The floor (an infinite plane) once; the side wall of every copy.
                if let crate::engine::BodyGeometry::Walls(parts) = &mut b.geometry {
                    parts.retain(|q| !matches!(q.shape, crate::engine::Shape::Plane(_)));
                }
                b.name = format!("{}-{t}", b.name);
            }
            b.pos += shift;
            b.pos0 += shift;
            bodies.push(b);
        }
    }
    World::new(particles, bodies, w0.materials.clone(), w0.cfg.clone())
}

/// The static phase of [`tiled_world`]: `steps` timed steps after `warmup`.
pub fn tiled_static_phase(
    label: &str,
    case: &Case,
    bed: &Bed,
    tiles: usize,
    threads: usize,
    warmup: u64,
    steps: u64,
) -> Result<PhaseResult, crate::engine::Diverged> {
    measure(&format!("{label}x{tiles}"), "static", tiled_world(case, bed, tiles, steps), threads, warmup, steps)
}

/// Throughput of an external code on the same bed, constants and steps: the deck of `case` (use
/// [`static_case`] or [`impact_case`]) without intermediate dumps, run in `dir` on `ranks` MPI
/// ranks (LIGGGHTS) or OpenMP threads (YADE); timed by the code's own loop time — LIGGGHTS' "Loop
/// time" line, YADE's timed loop of the generated script ([`crate::external::yade::parse::loop_time`]).
/// The row's phase is `<phase>-<engine>` (`static-yade`); the stage times are NaN (the codes do
/// not report them in this form); `heap_bytes_per_grain` is LIGGGHTS' own memory report, NaN for
/// YADE, which has none; `peak_rss_bytes` is the code's peak resident memory, for both.
pub fn external_phase(
    engine: crate::external::Engine,
    label: &str,
    phase: &str,
    case: &Case,
    bed: &Bed,
    ranks: usize,
    dir: &std::path::Path,
) -> Result<PhaseResult, crate::external::ExternalError> {
    use crate::external::{DeckOptions, Engine, ExternalError, RunOptions, liggghts, yade};
    let opts = RunOptions {
        deck: DeckOptions { frames: 0, threads: ranks, ..DeckOptions::default() },
        ..RunOptions::default()
    };
    let r = crate::external::run(engine, case, bed, dir, &opts)?;
    let (path, timing, memory) = match engine {
        Engine::Liggghts => {
            let path = dir.join("deck").join(liggghts::run::LOG);
            let log = std::fs::read_to_string(&path).unwrap_or_default();
            (path, liggghts::parse::loop_time(&log), liggghts::parse::memory_bytes(&log))
        }
        Engine::Yade => {
            let path = dir.join("deck").join(yade::DONE);
            let done = std::fs::read_to_string(&path).unwrap_or_default();
            (path, yade::parse::loop_time(&done), None)
        }
        Engine::Native => unreachable!("external::run refuses the native engine"),
    };
    let (wall, steps) = timing.ok_or_else(|| ExternalError::Parse {
        path,
        message: format!("no loop time (run status {:?}: {})", r.status, r.failure.clone().unwrap_or_default()),
    })?;
    let n = r.n_grains;
    let ps = n as f64 * steps as f64;
    Ok(PhaseResult {
        bed: label.to_string(),
        phase: format!("{phase}-{}", engine.name()),
        threads: ranks,
        n_grains: n,
        steps,
        h: case.h,
        kn: case.kn,
        wall_s: wall,
        particle_steps_per_s: ps / wall,
        ns_per_particle_step: wall * 1e9 / ps,
        neighbors_s: f64::NAN,
        pairs_s: f64::NAN,
        walls_s: f64::NAN,
        integrate_s: f64::NAN,
        rebuilds: 0,
        pairs_per_grain: f64::NAN,
        // LIGGGHTS' own report of its memory per process (all allocations, meshes included).
        heap_bytes_per_grain: memory.unwrap_or(f64::NAN) / n.max(1) as f64,
        heap: None,
        state_hash: String::new(),
        peak_rss_bytes: r.peak_rss_bytes,
        asleep_fraction: None,
        items_frozen_fraction: None,
        items_dormant_fraction: None,
    })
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    /// The copies of a tiled bed do not touch each other: each keeps the pair count of the
    /// original bed, there is one floor and one projectile, and the copies move as the original.
    #[test]
    fn tiled_bed_copies_are_independent_and_settled() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let case = Case::from_file(&root.join("cases/ci/cone90-ps2.toml")).unwrap();
        let bed = Bed::load_cached(&root.join("beds"), &case.bed).unwrap().expect("CI bed committed");
        let n = bed.particles.len();
        let (mut one, _, _) = native::build_world(&static_case(&case, 50), &bed);
        let mut four = tiled_world(&case, &bed, 4, 50);
        assert_eq!(four.particles.len(), 4 * n);
        assert_eq!(four.bodies.iter().filter(|b| b.is_dynamic()).count(), 1, "one projectile");
        let planes = four
            .bodies
            .iter()
            .flat_map(|b| b.world_shapes())
            .filter(|s| matches!(s, crate::engine::Shape::Plane(_)))
            .count();
        assert_eq!(planes, 1, "one floor");
        one.run_steps(50).unwrap();
        four.run_steps(50).unwrap();
        assert_eq!(four.nl.n_pairs(), 4 * one.nl.n_pairs(), "no pairs between copies");
        let vmax = |w: &World| w.particles.vel.iter().map(|v| v.length()).fold(0.0, f64::max);
        let (v1, v4) = (vmax(&one), vmax(&four));
        // Each copy (spins included) evolves as the original, up to the summation order of its
        // contacts: the fastest grain agrees to round-off (measured: 3.5e-12 relative).
        assert!((v4 - v1).abs() <= 1e-9 * v1, "the copies move as the original: {v4:e} vs {v1:e} m/s");
    }
}
