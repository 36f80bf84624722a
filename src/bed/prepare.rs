//! Bed preparation (S14 §2.2; docs/model.md §10.2): grains suspended in arrays above a funnel fall under
//! gravity through the funnel (a tapered finite cylinder) into the container; the container is
//! shaken by a vertical oscillation; grains above the rim or outside the container are deleted;
//! the bed settles until its mean kinetic energy per grain is below the recipe's threshold; then it
//! re-settles at the impact case's stiffness and time step.
//!
//! Preparation uses softer springs than the impact (`prep_kn`); the
//! bed's provenance records it. Shaking amplitude and frequency, funnel geometry and the preparation
//! friction are not given in the paper; they are recipe parameters.

use super::BedRecipe;
use super::rng::SplitMix64;
use super::{Bed, BedError, BedMeta, GRAIN_MATERIAL, StageLog, WALL_MATERIAL, container_body, packing};
use crate::engine::body::{Body, BodyPart, Prescribed};
use crate::engine::walls::{Cylinder, Shape};
use crate::engine::{MaterialTable, PairLaw, PairMaterial, Particles, World, WorldConfig};
use crate::model::Oscillator;
use crate::progress::Progress;
use crate::stop::StopRequest;
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Version of this procedure, recorded in every recipe: pour, remove spill, shake, remove spill,
/// settle ("unshake"), trim, settle, re-settle. Version 7 fixed the shaking motion of version 6,
/// which displaced the container by A sin(ω t_start) in one step when the shaking started and
/// again when it ended (grains were thrown out of the container).
pub const PROCEDURE_VERSION: u32 = 7;

/// Steps per contact duration while pouring and shaking (S12 Eq. 39 allows 10–20 as a minimum).
const PREP_STEPS_PER_CONTACT: f64 = 20.0;

fn prep_materials(r: &BedRecipe, kn: f64) -> MaterialTable {
    let m = PairMaterial {
        kn,
        kt: 2.0 / 7.0 * kn,
        eps_n: r.prep_eps_n,
        eps_t: 1.0,
        mu_s: r.prep_mu_s,
        mu_r: r.prep_mu_r,
        mu_t: 0.0,
    };
    MaterialTable::uniform(3, PairLaw::from(&m))
}

/// Time step of the soft preparation stages (s): the grain–grain contact duration / 20.
pub fn prep_time_step(r: &BedRecipe) -> f64 {
    Oscillator::from_restitution(r.prep_kn, r.grain_mass / 2.0, r.prep_eps_n).duration() / PREP_STEPS_PER_CONTACT
}

/// Time step of the final re-settle at the impact stiffness (s): grain–grain contact duration at
/// `final_kn` with the preparation restitution / 50. It depends on the recipe only, so one bed
/// serves every parameter set, as in the paper.
pub fn final_time_step(r: &BedRecipe) -> f64 {
    Oscillator::from_restitution(r.final_kn, r.grain_mass / 2.0, r.prep_eps_n).duration() / 50.0
}

/// The lattice of grains above the funnel, with seeded jitter.
pub fn initial_lattice(r: &BedRecipe, z0: f64) -> Particles {
    let d = r.grain_diameter;
    let a = r.lattice_spacing * d;
    let r_lat = r.container_radius - d;
    let n_side = (r_lat / a).floor() as i64;
    let mut layer = Vec::new();
    for i in -n_side..=n_side {
        for j in -n_side..=n_side {
            let (x, y) = (i as f64 * a, j as f64 * a);
            if x * x + y * y <= r_lat * r_lat {
                layer.push((x, y));
            }
        }
    }
    let mut rng = SplitMix64::new(r.seed);
    let mut p = Particles::default();
    let mut k = 0usize;
    'outer: loop {
        let z = z0 + k as f64 * a;
        for &(x, y) in &layer {
            if p.len() >= r.n_poured {
                break 'outer;
            }
            let j = r.jitter * d;
            let pos = DVec3::new(x + rng.symmetric(j), y + rng.symmetric(j), z + rng.symmetric(j));
            p.push(pos, DVec3::ZERO, d / 2.0, r.grain_mass, GRAIN_MATERIAL);
        }
        k += 1;
    }
    p
}

/// The hopper: a vertical tube of the container's radius over a 45° funnel whose outlet (radius
/// `funnel_outlet_radius`) sits at `z_bottom`.
fn hopper(r: &BedRecipe, z_bottom: f64, z_top: f64) -> Body {
    let rc = r.container_radius;
    let lf = rc - r.funnel_outlet_radius;
    let funnel = Shape::Cylinder(Cylinder {
        origin: DVec3::new(0.0, 0.0, z_bottom + lf / 2.0),
        axis: DVec3::NEG_Z,
        radius: rc,
        length: lf,
        taper: 1.0 - r.funnel_outlet_radius / rc,
    });
    let tube_len = (z_top - (z_bottom + lf)).max(0.0);
    let tube = Shape::Cylinder(Cylinder {
        origin: DVec3::new(0.0, 0.0, z_bottom + lf + tube_len / 2.0),
        axis: DVec3::Z,
        radius: rc,
        length: tube_len,
        taper: 0.0,
    });
    let part = |shape| BodyPart { shape, material: WALL_MATERIAL, spin: 0.0 };
    Body::walls("hopper", vec![part(funnel), part(tube)], Prescribed::default())
}

/// Mean translational kinetic energy per grain (J) of the grains inside the container radius `rc`
/// (m): grains spilled onto the lab floor roll without dissipation (μ_r = 0) and are ignored.
fn inside_ke(w: &World, rc: f64) -> f64 {
    let p = &w.particles;
    let (mut ke, mut n) = (0.0, 0usize);
    for i in 0..p.len() {
        let x = p.pos[i];
        if x.x * x.x + x.y * x.y <= rc * rc {
            ke += 0.5 * p.mass[i] * p.vel[i].length_squared();
            n += 1;
        }
    }
    ke / n.max(1) as f64
}

/// How a preparation is run: threads, checkpoints and a wall-clock budget.
#[derive(Clone, Debug, Default)]
pub struct PrepOptions {
    /// Threads (0 = all cores).
    pub threads: usize,
    /// Checkpoint file. Written at every stage boundary, every `checkpoint_every` of wall time
    /// within a stage and when the wall limit stops the preparation; if it exists when a
    /// preparation of the same recipe starts, the preparation continues from it, bit for bit as
    /// if it had not stopped. Removed when the bed is complete.
    pub checkpoint: Option<PathBuf>,
    /// Wall time between checkpoints within a stage (default 10 min).
    pub checkpoint_every: Option<Duration>,
    /// Stop with a checkpoint once this much wall time has passed (checked every stage check
    /// interval, i.e. every 2–10 ms of simulated time). Needs `checkpoint`; ignored without one.
    pub wall_limit: Option<Duration>,
    /// Checked before every step: once made, the preparation finishes the step it is in, writes
    /// its checkpoint (if it has one) and returns [`Prepared::Interrupted`] (the CLI makes the
    /// request from SIGINT, SIGTERM and its warning signal).
    pub stop: StopRequest,
}

/// What stopped a preparation before the bed was complete.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StopCause {
    /// [`PrepOptions::wall_limit`].
    WallLimit,
    /// [`PrepOptions::stop`]; the words for its cause (e.g. `SIGTERM`).
    Requested(String),
}

/// The result of [`prepare_with`].
#[derive(Debug)]
pub enum Prepared {
    /// The bed is complete.
    Done(Box<Bed>),
    /// The wall limit or a stop request stopped the preparation; it continues from `checkpoint`.
    Interrupted {
        /// Stage that was running.
        stage: String,
        /// Simulated time of the preparation so far (s).
        sim_time: f64,
        /// The checkpoint written (`None`: the preparation had no checkpoint file, so a stop
        /// request lost it).
        checkpoint: Option<PathBuf>,
        /// What stopped it.
        cause: StopCause,
    },
}

/// The default checkpoint file of a recipe's preparation in the bed cache `dir`:
/// `<stem>.prep.ckpt`.
pub fn checkpoint_path(dir: &Path, recipe: &BedRecipe) -> PathBuf {
    dir.join(format!("{}.prep.ckpt", super::cache_stem(recipe)))
}

/// Stages of the procedure, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Phase {
    Pour,
    Shake,
    Unshake,
    Settle,
    Resettle,
    Done,
}

impl Phase {
    fn name(self) -> &'static str {
        match self {
            Phase::Pour => "pour",
            Phase::Shake => "shake",
            Phase::Unshake => "unshake",
            Phase::Settle => "settle",
            Phase::Resettle => "resettle",
            Phase::Done => "done",
        }
    }
}

/// Where a stage that was stopped mid-way stood.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct InStage {
    /// Simulated time at the start of the stage (s).
    t0: f64,
    /// Step at the start of the stage.
    s0: u64,
    /// Wall time spent in the stage before the checkpoint (s).
    wall_before: f64,
}

/// Everything needed to continue a preparation: the checkpoint file's content.
#[derive(Serialize, Deserialize)]
struct PrepState {
    recipe_hash: String,
    ejecta_version: String,
    phase: Phase,
    in_stage: Option<InStage>,
    logs: Vec<StageLog>,
    spilled: usize,
    removed: usize,
    /// Invocations of [`prepare_with`] that worked on this preparation.
    invocations: u32,
    world: World,
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> BedError + '_ {
    move |e| BedError::Io { path: path.to_path_buf(), source: e }
}

/// Tag of bed-preparation checkpoints ([`crate::checkpoint`]).
const PREP_TAG: &[u8; 8] = b"EJ-BED  ";

impl PrepState {
    fn save(&self, path: &Path) -> Result<(), BedError> {
        let bytes = postcard::to_stdvec(self)
            .map_err(|e| BedError::Format { path: path.to_path_buf(), message: e.to_string() })?;
        crate::atomic::write(path, &crate::checkpoint::frame(PREP_TAG, &bytes)).map_err(io_err(path))
    }

    fn load(path: &Path, recipe: &BedRecipe) -> Result<PrepState, BedError> {
        let bytes = std::fs::read(path).map_err(io_err(path))?;
        let mut st: PrepState = crate::checkpoint::decode(PREP_TAG, &bytes).map_err(|e| BedError::Format {
            path: path.to_path_buf(),
            message: format!("cannot continue this bed preparation: {e}; or delete it to start over"),
        })?;
        if st.recipe_hash != recipe.hash() {
            return Err(BedError::RecipeMismatch {
                path: path.to_path_buf(),
                found: st.recipe_hash,
                expected: recipe.hash(),
            });
        }
        st.world.refresh_shapes();
        st.world.shrink_to_fit();
        Ok(st)
    }
}

/// Why [`Runner::run_stage`] returned.
enum StageEnd {
    Finished,
    Interrupted(StopCause),
}

struct Runner<'a> {
    opts: &'a PrepOptions,
    progress: &'a mut dyn Progress,
    started: Instant,
    last_checkpoint: Instant,
}

impl Runner<'_> {
    /// Runs the current stage of `st` until `done` says why it should stop (checked every `check`
    /// seconds of simulated time) or `max_time`, checkpointing on the way.
    fn run_stage(
        &mut self,
        st: &mut PrepState,
        (rc, hc): (f64, f64),
        max_time: f64,
        check: f64,
        done: &dyn Fn(&World, f64) -> Option<String>,
    ) -> Result<StageEnd, BedError> {
        let name = st.phase.name();
        let pos = *st.in_stage.get_or_insert(InStage { t0: st.world.time, s0: st.world.step, wall_before: 0.0 });
        let start = Instant::now();
        let every = ((check / st.world.cfg.h).round() as u64).max(1);
        let opts = self.opts;
        let stop = || opts.stop.is_requested();
        let ended_by;
        loop {
            let w = &mut st.world;
            // To the next stage check (a stage stopped between two continues to the next one, so
            // the checks fall on the same steps as in a preparation that was never stopped).
            let n = every - (w.step - pos.s0) % every;
            let taken =
                w.run_steps_until(n, &stop).map_err(|e| BedError::Diverged { stage: name.to_string(), source: e })?;
            if taken < n {
                let cause = StopCause::Requested(opts.stop.describe().unwrap_or_default());
                if let Some(path) = &opts.checkpoint {
                    st.in_stage = Some(InStage { wall_before: pos.wall_before + start.elapsed().as_secs_f64(), ..pos });
                    st.save(path)?;
                    self.last_checkpoint = Instant::now();
                }
                return Ok(StageEnd::Interrupted(cause));
            }
            let elapsed = w.time - pos.t0;
            let ke = inside_ke(w, rc);
            let (mut inside, mut above, mut outside) = (0usize, 0usize, 0usize);
            for x in &w.particles.pos {
                match (x.x * x.x + x.y * x.y <= rc * rc, x.z <= hc) {
                    (true, true) => inside += 1,
                    (_, false) => above += 1,
                    (false, true) => outside += 1,
                }
            }
            self.progress.update(
                name,
                elapsed,
                max_time,
                &format!(
                    "{inside} grains in the container, {above} above the rim, {outside} on the floor outside; translational KE/grain inside {ke:.2e} J"
                ),
            );
            if let Some(why) = done(w, elapsed) {
                ended_by = why;
                break;
            }
            if elapsed >= max_time {
                ended_by = format!("max_stage_time {max_time} s reached");
                break;
            }
            let out_of_time = self.opts.wall_limit.is_some_and(|l| self.started.elapsed() >= l);
            let due = self.last_checkpoint.elapsed() >= self.opts.checkpoint_every.unwrap_or(Duration::from_secs(600));
            if let Some(path) = &self.opts.checkpoint
                && (due || out_of_time)
            {
                st.in_stage = Some(InStage { wall_before: pos.wall_before + start.elapsed().as_secs_f64(), ..pos });
                st.save(path)?;
                self.last_checkpoint = Instant::now();
                if out_of_time {
                    return Ok(StageEnd::Interrupted(StopCause::WallLimit));
                }
            }
        }
        let w = &st.world;
        let log = StageLog {
            name: name.to_string(),
            sim_time: w.time - pos.t0,
            steps: w.step - pos.s0,
            h: w.cfg.h,
            kn: w.materials.laws[0].kn,
            wall_s: pos.wall_before + start.elapsed().as_secs_f64(),
            n_grains: w.particles.len(),
            ke_per_grain: inside_ke(w, rc),
            ended_by,
        };
        self.progress
            .finish(name, &format!("{:.3} s simulated in {:.0} s wall; {}", log.sim_time, log.wall_s, log.ended_by));
        st.logs.push(log);
        st.in_stage = None;
        Ok(StageEnd::Finished)
    }
}

/// Removes the grains for which `keep` is false; returns how many.
fn remove(w: &mut World, keep: impl Fn(DVec3) -> bool) -> usize {
    let before = w.particles.len();
    let k: Vec<bool> = w.particles.pos.iter().map(|&x| keep(x)).collect();
    w.particles.retain(&k);
    w.invalidate();
    before - w.particles.len()
}

/// The shaking motion of the container: z(t) = A sin(ω (t − t_start)), at rest in its placement
/// at `t_start` (s) and again after every whole cycle.
pub fn shake_motion(recipe: &BedRecipe, t_start: f64) -> Prescribed {
    Prescribed {
        amplitude: recipe.shake_amplitude,
        angular_frequency: 2.0 * std::f64::consts::PI * recipe.shake_frequency,
        direction: DVec3::Z,
        start_time: t_start,
        ..Prescribed::default()
    }
}

/// Prepares the bed of `recipe` on `threads` threads (0 = all), without checkpoints.
pub fn prepare(recipe: &BedRecipe, threads: usize, progress: &mut dyn Progress) -> Result<Bed, BedError> {
    match prepare_with(recipe, &PrepOptions { threads, ..PrepOptions::default() }, progress)? {
        Prepared::Done(b) => Ok(*b),
        Prepared::Interrupted { .. } => unreachable!("no wall limit was set"),
    }
}

/// Heights of the funnel outlet and of the lowest lattice layer above it (m).
fn hopper_heights(recipe: &BedRecipe) -> (f64, f64) {
    let d = recipe.grain_diameter;
    let z_funnel = 1.6 * recipe.container_height + d;
    (z_funnel, z_funnel + (recipe.container_radius - recipe.funnel_outlet_radius) + d)
}

/// The world at the start of the preparation: the lattice `particles` (whose top is `z_top`, m)
/// above the hopper, in the container.
fn initial_world(recipe: &BedRecipe, particles: Particles, z_top: f64) -> World {
    let d = recipe.grain_diameter;
    let g = DVec3::new(0.0, 0.0, -recipe.gravity);
    let cfg = WorldConfig { h: prep_time_step(recipe), gravity: g, skin: 0.1 * d, ..WorldConfig::default() };
    World::new(
        particles,
        vec![container_body(recipe, Prescribed::default()), hopper(recipe, hopper_heights(recipe).0, z_top)],
        prep_materials(recipe, recipe.prep_kn),
        cfg,
    )
}

/// Prepares the bed of `recipe` with checkpoints and a wall-clock budget (see [`PrepOptions`]).
pub fn prepare_with(recipe: &BedRecipe, opts: &PrepOptions, progress: &mut dyn Progress) -> Result<Prepared, BedError> {
    let d = recipe.grain_diameter;
    let hc = recipe.container_height;
    let rc = recipe.container_radius;
    let (z_funnel, z_lattice) = hopper_heights(recipe);
    // The lattice is rebuilt on resume too (it is cheap): its top sets the pour's minimum time.
    let lattice = initial_lattice(recipe, z_lattice);
    let z_top = lattice.pos.iter().map(|x| x.z).fold(0.0, f64::max) + d;
    let mut st = match &opts.checkpoint {
        Some(p) if p.exists() => {
            let st = PrepState::load(p, recipe)?;
            progress.finish(
                "resume",
                &format!(
                    "continuing from {} (written by ejecta {}) at stage {}, {:.4} s simulated",
                    p.display(),
                    st.ejecta_version,
                    st.phase.name(),
                    st.world.time
                ),
            );
            st
        }
        _ => PrepState {
            recipe_hash: recipe.hash(),
            ejecta_version: crate::provenance::VERSION.to_string(),
            phase: Phase::Pour,
            in_stage: None,
            logs: Vec::new(),
            spilled: 0,
            removed: 0,
            invocations: 0,
            world: initial_world(recipe, lattice, z_top),
        },
    };
    st.invocations += 1;
    st.world.set_threads(opts.threads);
    let now = Instant::now();
    let mut runner = Runner { opts, progress, started: now, last_checkpoint: now };
    let settle = recipe.settle_ke_per_grain;
    let max_t = recipe.max_stage_time;
    let settled = move |w: &World, _: f64| {
        let ke = inside_ke(w, rc);
        (ke < settle).then(|| format!("translational KE/grain below {settle:.1e} J"))
    };
    let in_container = move |x: DVec3| x.x * x.x + x.y * x.y <= rc * rc || x.z > hc;
    let shaking = recipe.shake_amplitude > 0.0 && recipe.shake_cycles > 0;
    let resettle = recipe.final_kn != recipe.prep_kn;
    while st.phase != Phase::Done {
        let entering = st.in_stage.is_none();
        let end = match st.phase {
            // 1. Pour through the funnel. Grains that spill over the rim roll on the lab floor
            //    without dissipation (μ_r = 0), so only grains inside the container count for the
            //    end test. The pour ends when the grains inside the container radius (the bed and
            //    whatever still sits in the funnel: once the heap reaches the outlet the funnel
            //    stands full on it) are nearly at rest, after at least the free-fall time from the
            //    top of the lattice to the floor.
            Phase::Pour => {
                let pour_done = 1000.0 * settle;
                let fall = (2.0 * z_top / recipe.gravity).sqrt();
                runner.run_stage(&mut st, (rc, hc), max_t, 0.01, &|w, t| {
                    let in_funnel = w.particles.pos.iter().filter(|x| x.z >= z_funnel).count();
                    (t > fall && inside_ke(w, rc) < pour_done).then(|| {
                        format!("translational KE/grain inside the container below {pour_done:.1e} J ({in_funnel} grains left in the funnel)")
                    })
                })?
            }
            // 2. Shake the container vertically.
            Phase::Shake => {
                if entering {
                    let t = st.world.time;
                    st.world.bodies[0] = container_body(recipe, shake_motion(recipe, t));
                    st.world.invalidate();
                }
                let duration = recipe.shake_cycles as f64 / recipe.shake_frequency;
                let cycles = recipe.shake_cycles;
                runner.run_stage(&mut st, (rc, hc), 2.0 * duration, duration / (20.0 * cycles as f64), &|_, t| {
                    (t >= duration * (1.0 - 1e-9)).then(|| format!("{cycles} cycles completed"))
                })?
            }
            // Let the dilated bed come down before trimming, or it keeps compacting below the rim.
            Phase::Unshake => runner.run_stage(&mut st, (rc, hc), max_t, 0.005, &settled)?,
            // 4. Settle at the preparation stiffness.
            Phase::Settle => {
                if entering {
                    // 3. Trim at the rim and remove grains spilled outside.
                    st.removed += remove(&mut st.world, |x| x.z <= hc && x.x * x.x + x.y * x.y <= rc * rc);
                }
                runner.run_stage(&mut st, (rc, hc), max_t, 0.005, &settled)?
            }
            // 5. Re-settle at the impact stiffness.
            Phase::Resettle => {
                if entering {
                    st.world.materials = prep_materials(recipe, recipe.final_kn);
                    st.world.cfg.h = final_time_step(recipe);
                    st.world.cfg.skin = 0.05 * d;
                    st.world.nl.skin = 0.05 * d;
                    st.world.invalidate();
                }
                runner.run_stage(&mut st, (rc, hc), max_t.min(0.5), 0.002, &settled)?
            }
            Phase::Done => unreachable!(),
        };
        if let StageEnd::Interrupted(cause) = end {
            return Ok(Prepared::Interrupted {
                stage: st.phase.name().to_string(),
                sim_time: st.world.time,
                checkpoint: opts.checkpoint.clone(),
                cause,
            });
        }
        // Leave the stage.
        st.phase = match st.phase {
            Phase::Pour => {
                st.world.bodies.truncate(1); // remove the hopper
                st.spilled += remove(&mut st.world, in_container);
                if shaking { Phase::Shake } else { Phase::Settle }
            }
            Phase::Shake => {
                st.world.bodies[0] = container_body(recipe, Prescribed::default());
                // Grains thrown over the rim roll on the lab floor for ever (μ_r = 0): remove them.
                st.spilled += remove(&mut st.world, in_container);
                Phase::Unshake
            }
            Phase::Unshake => Phase::Settle,
            Phase::Settle if resettle => {
                // The grain count is final here, so the global packing is the bed's; the re-settle
                // at the final k_n only relaxes the overlaps (a long stage for stiff springs).
                let pk = packing(&st.world.particles, recipe);
                runner.progress.finish(
                    "settle",
                    &format!(
                        "packing at the soft k_n = {:e} N/m: {:.4} global, {:.4} core ({} grains); re-settling at the final k_n next",
                        recipe.prep_kn,
                        pk.global,
                        pk.core,
                        st.world.particles.len()
                    ),
                );
                Phase::Resettle
            }
            _ => Phase::Done,
        };
        if let Some(p) = &opts.checkpoint
            && st.phase != Phase::Done
        {
            st.save(p)?;
            runner.last_checkpoint = Instant::now();
        }
    }

    let mut notes = vec![format!(
        "poured {} grains from a lattice (spacing {} d, jitter {} d, seed {}) through a 45° funnel with outlet radius {} m; removed {} grains spilled over the rim while pouring and shaking, and trimmed {} grains above the rim or outside the container after shaking",
        recipe.n_poured,
        recipe.lattice_spacing,
        recipe.jitter,
        recipe.seed,
        recipe.funnel_outlet_radius,
        st.spilled,
        st.removed
    )];
    if resettle {
        notes.push(format!(
            "prepared at softer springs (k_n = {:e} N/m, h = {:e} s) and re-settled at the final k_n = {:e} N/m, h = {:e} s",
            recipe.prep_kn,
            prep_time_step(recipe),
            recipe.final_kn,
            final_time_step(recipe)
        ));
    }
    if st.invocations > 1 {
        notes.push(format!(
            "prepared in {} invocations continued from checkpoints (bit-identical to one invocation; stage wall times are summed)",
            st.invocations
        ));
    }
    let world = &st.world;

    // Output in id order, renumbered 0..N so bed files are compact and stable.
    let order = world.particles.order_by_id();
    let mut p = Particles::default();
    for &i in &order {
        let wp = &world.particles;
        p.push(wp.pos[i], wp.vel[i], wp.radius[i], wp.mass[i], GRAIN_MATERIAL);
        *p.omega.last_mut().expect("pushed") = wp.omega[i];
    }
    let packing = packing(&p, recipe);
    if let Some(path) = &opts.checkpoint
        && path.exists()
    {
        std::fs::remove_file(path).map_err(io_err(path))?;
    }
    Ok(Prepared::Done(Box::new(Bed {
        meta: BedMeta {
            format: 1,
            recipe: recipe.clone(),
            recipe_hash: recipe.hash(),
            content_hash: String::new(),
            n_grains: p.len(),
            packing,
            stages: std::mem::take(&mut st.logs),
            ejecta_version: crate::provenance::VERSION.to_string(),
            threads: if opts.threads == 0 { rayon::current_num_threads() } else { opts.threads },
            notes,
        },
        particles: p,
    })))
}
