//! The native engine on an impact case: builds the world from the case and its bed, places the
//! projectile just above the surface at the impact point, runs until the fate of every grain is
//! decided (or the maximum time), samples the metrics, writes the run directory, and checkpoints
//! so a killed run resumes to a bit-identical end state.
//!
//! Stop rule (S14 §2.4, made explicit): after `run.min_time`, the run ends when the projectile
//! and every grain that could still cross the rim are at rest (speed < `run.rest_speed`). Grains
//! that could still cross the rim are those inside or near the container (r ≤ R + b d) with
//! H − b d ≤ z ≤ H + b d, b = `run.ballistic_height`; grains higher than H + b d fly on their
//! collisionless parabola (their landing decides their fate), grains outside below the rim are
//! ejected, grains deeper than H − b d cannot leave. `run.stop_rule = "energy"` also decides
//! grains below the rim that cannot rise to it; `run.stop_rule = "reach"` judges every grain on
//! what it can still do ([`crate::metrics::reach`]). With [`Options::check_stop`] the run goes on
//! to `run.max_time` past the moment its rule fires and records every grain whose fate changed
//! afterwards.

use crate::bed::{Bed, PROJECTILE_MATERIAL, Packing, WALL_MATERIAL, container_body};
use crate::case::{Case, ProjectileModel, WallMesh};
use crate::engine::body::{Body, BodyGeometry, BodyPart, Dynamics, Prescribed};
use crate::engine::walls::{Shape, mesh};
use crate::engine::{World, WorldConfig};
use crate::metrics::reach::ReachTracker;
use crate::metrics::{self, Container, CrossingTracker};
use crate::progress::Progress;
use crate::rundir::{
    Provenance, RunError, RunRecord, RunResult, SeriesRow, Status, StopCheck, build_result, write_file, write_result,
    write_series, write_snapshot,
};
use crate::stop::StopRequest;
use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::{Duration, Instant};

/// Options of a native run.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Threads (0 = all cores).
    pub threads: usize,
    /// Write a checkpoint when this much wall time has passed since the last one
    /// (`Some(0)` = at every series sample).
    pub checkpoint_every: Option<Duration>,
    /// Command line, for the provenance.
    pub command: String,
    /// Stop after this much wall time in this process, as on a stop request (a checkpoint and an
    /// interim result.json with status `interrupted`).
    pub wall_limit: Option<Duration>,
    /// Checked before every step: once made, the run finishes the step it is in, writes a
    /// checkpoint and an interim result.json with status `interrupted`, and returns that result
    /// (the CLI makes the request from SIGINT, SIGTERM and its warning signal).
    pub stop: StopRequest,
    /// Continue past the moment the stop rule fires, to `run.max_time`, and record in the
    /// result's `stop_check` every grain whose fate changed afterwards. Kept across a resume.
    pub check_stop: bool,
}

/// The container of an impact run: [`container_body`], or with `contact.wall_mesh = "facets"` its
/// side wall as the decks' circumscribed 128-sided prism (256 triangles) (the floor is flat either way).
pub fn impact_container(case: &Case) -> Body {
    let exact = container_body(&case.bed, Prescribed::default());
    match case.wall_mesh {
        WallMesh::Exact => exact,
        WallMesh::Facets => {
            let (r, h) = (case.bed.container_radius, case.bed.container_height);
            let side = mesh::open_cylinder(r, 0.0, h, mesh::CONTAINER_SEGMENTS);
            let BodyGeometry::Walls(parts) = &exact.geometry else { unreachable!("the container is walls") };
            let floor = parts.iter().filter(|b| matches!(b.shape, Shape::Plane(_))).cloned();
            let facets = mesh::as_triangles(&side).into_iter().map(|shape| BodyPart {
                shape,
                material: WALL_MATERIAL,
                spin: 0.0,
            });
            Body::walls("container", facets.chain(floor).collect(), Prescribed::default())
        }
    }
}

/// The projectile body with its tip at `tip`, moving down at the impact speed (its wall parts as
/// facets with `contact.wall_mesh = "facets"`).
pub fn projectile_body(case: &Case, tip: DVec3) -> Body {
    let p = &case.projectile;
    let vel = DVec3::new(0.0, 0.0, -case.impact_speed);
    // A sphere preset stays a sphere, as in the mesh codes (one large particle).
    let shapes: Vec<Shape> = if case.wall_mesh == WallMesh::Facets && !p.is_sphere() {
        mesh::as_triangles(&p.facets(mesh::PROJECTILE_SEGMENTS).expect("checked when the case was resolved"))
    } else {
        p.parts.clone()
    };
    let parts = |shift: DVec3| -> Vec<BodyPart> {
        shapes
            .iter()
            .map(|s| BodyPart {
                shape: s.transformed(DQuat::IDENTITY, shift),
                material: PROJECTILE_MATERIAL,
                spin: 0.0,
            })
            .collect()
    };
    let (geometry, dynamics, pos) = match p.model {
        ProjectileModel::Reactive1d => {
            (BodyGeometry::Walls(parts(DVec3::ZERO)), Dynamics::Reactive1D { axis: DVec3::NEG_Z }, tip)
        }
        ProjectileModel::SixDof => {
            let com = DVec3::new(0.0, 0.0, p.com_height);
            (BodyGeometry::Walls(parts(-com)), Dynamics::SixDof, tip + com)
        }
        ProjectileModel::FreeSphere => {
            let r = p.sphere_radius.expect("validated: free sphere has a radius");
            (
                BodyGeometry::Sphere { radius: r, material: PROJECTILE_MATERIAL },
                Dynamics::SixDof,
                tip + DVec3::new(0.0, 0.0, r),
            )
        }
    };
    Body {
        name: "projectile".into(),
        geometry,
        dynamics,
        mass: p.mass,
        inertia: p.inertia,
        reduced_mass: p.reduced_mass,
        pos,
        pos0: pos,
        orient: DQuat::IDENTITY,
        vel,
        ang_mom: DVec3::ZERO,
        force: DVec3::ZERO,
        torque: DVec3::ZERO,
    }
}

/// Height of the projectile's lowest point (m).
pub fn tip_z(b: &Body) -> f64 {
    -b.support(DVec3::NEG_Z)
}

/// The impact world: the bed's grains, the container, and the projectile placed `start_gap` above
/// the highest grain under its footprint. Returns the world, the bed's packing (with the
/// initial surface height) and the tip's initial height (m).
pub fn build_world(case: &Case, bed: &Bed) -> (World, Packing, f64) {
    let (pk, tip0) = case.initial_tip(&bed.particles);
    let tip = DVec3::new(case.impact_point[0], case.impact_point[1], tip0);
    let cfg = WorldConfig {
        h: case.h,
        gravity: DVec3::new(0.0, 0.0, -case.gravity),
        skin: case.skin,
        options: case.contact_options(),
        sleep: crate::engine::world::Sleep {
            speed: case.run.sleep_speed,
            steps: if case.run.sleep_speed > 0.0 { (case.run.sleep_time / case.h).round() as u32 } else { 0 },
            wake: case.run.wake_speed,
        },
        ..WorldConfig::default()
    };
    let world = World::new(
        bed.particles.clone(),
        vec![impact_container(case), projectile_body(case, tip)],
        case.material_table(),
        cfg,
    );
    (world, pk, tip0)
}

/// Everything needed to continue a run: saved in checkpoint.bin.
#[derive(Serialize, Deserialize)]
struct RunState {
    world: World,
    series: Vec<SeriesRow>,
    tracker: CrossingTracker,
    next_snapshot: usize,
    packing: Packing,
    tip0: f64,
    depth_max: f64,
    wall_time: f64,
    started_utc: String,
    bed_recipe_hash: String,
    bed_content_hash: String,
    resumed: bool,
    n_grains: usize,
    initial: Vec<(u32, DVec3)>,
    /// The `reach` rule's envelopes, and its last count of undecided grains.
    reach: ReachTracker,
    reach_verdict: Option<crate::metrics::reach::ReachVerdict>,
    /// Continue past the stop rule (`Options::check_stop`), and what it saw when it fired.
    check_stop: bool,
    fired: Option<StopCheck>,
}

const PROJECTILE: usize = 1;

fn projectile(w: &World) -> &Body {
    &w.bodies[PROJECTILE]
}

/// The stop rule (module docs; `run.stop_rule` chooses the test for grains near the rim), given
/// the count of [`undecided`] grains.
fn decided(w: &World, case: &Case, undecided: usize) -> bool {
    undecided == 0 && w.time >= case.run.min_time && projectile(w).vel.length() < case.run.rest_speed
}

/// Grains whose fate the stop rule still waits for: near the rim height and neither at rest nor
/// (with `stop_rule = "energy"`) unable to rise to the rim.
fn undecided(w: &World, case: &Case) -> usize {
    let rest = case.run.rest_speed;
    let bd = case.run.ballistic_height * case.bed.grain_diameter;
    let (rc, hc) = (case.bed.container_radius, case.bed.container_height);
    let p = &w.particles;
    let energy = case.run.stop_rule == crate::case::StopRule::Energy;
    (0..p.len())
        .filter(|&i| {
            let x = p.pos[i];
            let r2 = x.x * x.x + x.y * x.y;
            let near = x.z >= hc - bd && x.z <= hc + bd && r2 <= (rc + bd) * (rc + bd);
            near && p.vel[i].length() >= rest
                && !(energy && x.z < hc && 0.5 * p.vel[i].length_squared() < case.gravity * (hc - x.z))
        })
        .count()
}

/// The stop rule's verdict after a series sample: the grains it still waits for and whether the
/// run is decided. `rest` and `energy` judge every sample; `reach` samples the speed envelopes at
/// every sample and judges when a window completes, keeping its verdict until the next.
fn judge(st: &mut RunState, case: &Case, c: &Container) -> (usize, bool) {
    if case.run.stop_rule != crate::case::StopRule::Reach {
        let waiting = undecided(&st.world, case);
        return (waiting, decided(&st.world, case, waiting));
    }
    let w = &st.world;
    if st.reach.sample(&w.particles, projectile(w).vel, w.time) {
        let init = initial_lookup(&st.initial);
        let counts = |id: u32| init(id).is_none_or(|x0| c.holds(x0));
        let v = st.reach.judge(&w.particles, c, &counts, w.time, case.run.max_time, 0.5 * case.bed.grain_diameter);
        st.reach_verdict = Some(v);
    }
    match st.reach_verdict {
        Some(v) => (v.waiting(), v.decided() && w.time >= case.run.min_time),
        None => (st.n_grains + 1, false),
    }
}

/// The progress line of an impact run: ejected mass, depth and projectile speed, the grains the
/// stop rule still waits for, and with sleeping on the share of grains asleep.
fn progress_line(w: &World, row: &SeriesRow, undecided: usize) -> String {
    let mut s = format!(
        "ejected {:.2} g, depth {:.1} mm, v {:.3} m/s, {undecided} undecided",
        row.ejected_g, row.depth_mm, row.vz_m_s
    );
    if w.cfg.sleep.on() {
        s.push_str(&format!(", {:.0} % asleep", 100.0 * w.asleep_fraction()));
    }
    s
}

fn sample(st: &mut RunState, case: &Case, c: &Container) -> SeriesRow {
    let w = &st.world;
    let pb = projectile(w);
    let tip = tip_z(pb);
    let depth = st.packing.surface_height - tip;
    st.depth_max = st.depth_max.max(depth);
    st.tracker.update(&w.particles, c, w.time, case.impact_point);
    SeriesRow {
        t_s: w.time,
        tip_z_m: tip,
        vz_m_s: pb.vel.z,
        fz_n: pb.force.z,
        depth_mm: depth * 1e3,
        ejected_g: metrics::ejected(&w.particles, c, &initial_lookup(&st.initial)).mass * 1e3,
        kinetic_j: w.kinetic_energy(),
    }
}

/// Starts a native run of `case` on `bed`, writing into `dir`.
pub fn run(
    case: &Case,
    bed: &Bed,
    dir: &Path,
    opts: &Options,
    progress: &mut dyn Progress,
) -> Result<RunResult, RunError> {
    std::fs::create_dir_all(dir).map_err(|e| RunError::Io { path: dir.to_path_buf(), source: e })?;
    write_file(&dir.join("case.json"), serde_json::to_string_pretty(case).expect("case serialises").as_bytes())?;
    crate::rundir::remove_earlier_run(dir);
    let (world, packing, tip0) = build_world(case, bed);
    let initial: Vec<(u32, DVec3)> =
        (0..world.particles.len()).map(|i| (world.particles.id[i], world.particles.pos[i])).collect();
    let n_grains = world.particles.len();
    let mut st = RunState {
        n_grains,
        world,
        series: Vec::new(),
        tracker: CrossingTracker::default(),
        next_snapshot: 0,
        packing,
        tip0,
        depth_max: f64::NEG_INFINITY,
        wall_time: 0.0,
        started_utc: crate::provenance::utc_now(),
        bed_recipe_hash: bed.meta.recipe_hash.clone(),
        bed_content_hash: bed.meta.content_hash.clone(),
        resumed: false,
        initial,
        reach: ReachTracker::new(case.run.reach_window.unwrap_or(0.01), 0.0),
        reach_verdict: None,
        check_stop: opts.check_stop,
        fired: None,
    };
    let c = case.container();
    let row = sample(&mut st, case, &c);
    st.series.push(row);
    {
        let init = initial_lookup(&st.initial);
        write_snapshot(dir, "initial", &st.world.particles, &init)?;
    }
    drive(case, st, dir, opts, progress)
}

/// Tag of run checkpoints ([`crate::checkpoint`]).
const RUN_TAG: &[u8; 8] = b"EJ-RUN  ";

/// The case and the run state of the run in `dir` at its last checkpoint, ready to step.
fn load_checkpoint(dir: &Path) -> Result<(Case, RunState), RunError> {
    let case_path = dir.join("case.json");
    let text = std::fs::read_to_string(&case_path).map_err(|e| RunError::Io { path: case_path.clone(), source: e })?;
    let case: Case =
        serde_json::from_str(&text).map_err(|e| RunError::Format { path: case_path, message: e.to_string() })?;
    let cp = dir.join(crate::rundir::CHECKPOINT);
    let bytes = crate::rundir::read_checkpoint(dir)?;
    let mut st: RunState = crate::checkpoint::decode(RUN_TAG, &bytes)
        .map_err(|e| RunError::Format { path: cp.clone(), message: format!("cannot resume this run: {e}") })?;
    st.world.refresh_shapes();
    st.world.shrink_to_fit();
    st.initial.shrink_to_fit();
    // The spring frame is not in the checkpoint (its layout predates the option): from the case.
    st.world.cfg.options.spring_frame = case.spring_frame;
    st.world.cfg.options.facet_point = case.facet_point;
    Ok((case, st))
}

/// The case and the world of the run in `dir` at its last checkpoint (for `ejecta bench
/// --from-run`: the speed of a run's own state, e.g. a bed mostly asleep late in a run).
pub fn checkpoint_world(dir: &Path) -> Result<(Case, World), RunError> {
    load_checkpoint(dir).map(|(case, st)| (case, st.world))
}

/// Continues the run in `dir` from its last checkpoint.
pub fn resume(dir: &Path, opts: &Options, progress: &mut dyn Progress) -> Result<RunResult, RunError> {
    let (case, mut st) = load_checkpoint(dir)?;
    st.resumed = true;
    st.check_stop |= opts.check_stop;
    drive(&case, st, dir, opts, progress)
}

fn initial_lookup(initial: &[(u32, DVec3)]) -> impl Fn(u32) -> Option<DVec3> + '_ {
    move |id| {
        initial
            .get(id as usize)
            .filter(|e| e.0 == id)
            .map(|e| e.1)
            .or_else(|| initial.iter().find(|e| e.0 == id).map(|e| e.1))
    }
}

fn checkpoint(dir: &Path, st: &RunState) -> Result<(), RunError> {
    let bytes = postcard::to_stdvec(st)
        .map_err(|e| RunError::Format { path: dir.join("checkpoint.bin"), message: e.to_string() })?;
    write_file(&dir.join("checkpoint.bin"), &crate::checkpoint::frame(RUN_TAG, &bytes))?;
    write_series(&dir.join("series.csv"), &st.series)
}

fn drive(
    case: &Case,
    mut st: RunState,
    dir: &Path,
    opts: &Options,
    progress: &mut dyn Progress,
) -> Result<RunResult, RunError> {
    st.world.set_threads(opts.threads);
    let c = case.container();
    let start = Instant::now();
    let wall0 = st.wall_time;
    let mut last_cp = Instant::now();
    let every = ((case.run.series_interval / case.h).round() as u64).max(1);
    let max_steps = (case.run.max_time / case.h).round() as u64;
    let mut status = Status::Ok;
    let mut failure = None;
    let stop_reason;
    let stop = || opts.stop.is_requested();
    loop {
        if st.world.step >= max_steps {
            stop_reason = "max_time".to_string();
            break;
        }
        // To the next series sample (a run stopped between two continues to the next one, so the
        // samples fall on the same steps as in a run that was never stopped).
        let n = (every - st.world.step % every).min(max_steps - st.world.step);
        match st.world.run_steps_until(n, &stop) {
            Err(d) => {
                status = Status::Diverged;
                failure = Some(d.to_string());
                stop_reason = "diverged".to_string();
                break;
            }
            Ok(taken) if taken < n => {
                let cause = opts.stop.describe().unwrap_or_else(|| "a stop request".into());
                return interrupt(case, &mut st, dir, opts, progress, wall0, start, &cause);
            }
            Ok(_) => {}
        }
        let row = sample(&mut st, case, &c);
        st.series.push(row);
        let snaps = &case.run.snapshot_times;
        while st.next_snapshot < snaps.len() && snaps[st.next_snapshot] <= st.world.time + 0.5 * case.h {
            let label = format!("t{:.6}", snaps[st.next_snapshot]);
            let init = initial_lookup(&st.initial);
            write_snapshot(dir, &label, &st.world.particles, &init)?;
            st.next_snapshot += 1;
        }
        let (waiting, now_decided) = judge(&mut st, case, &c);
        let detail = st.reach_verdict.map(|v| v.detail()).unwrap_or_default();
        let line = progress_line(&st.world, &row, waiting) + &detail;
        progress.update("impact", st.world.time, case.run.max_time, &line);
        if now_decided {
            if !st.check_stop {
                stop_reason = "fate_decided".to_string();
                break;
            }
            if st.fired.is_none() {
                let init = initial_lookup(&st.initial);
                st.fired = Some(StopCheck {
                    rule: case.run.stop_rule.name().into(),
                    fired_at_s: Some(st.world.time),
                    fired_at_step: Some(st.world.step),
                    ejected_mass_at_fire_g: Some(row.ejected_g),
                    penetration_depth_at_fire_mm: Some(row.depth_mm),
                    ejected_at_fire: metrics::ejected_ids(&st.world.particles, &c, &init),
                    ..StopCheck::default()
                });
                progress.finish(
                    "stop rule",
                    &format!(
                    "stop rule `{}` fired at t = {:.4} s (ejected {:.3} g); continuing to run.max_time = {} s to check it",
                    case.run.stop_rule.name(),
                    st.world.time,
                    row.ejected_g,
                    case.run.max_time
                ),
                );
            }
        }
        if let Some(every) = opts.checkpoint_every
            && last_cp.elapsed() >= every
        {
            st.wall_time = wall0 + start.elapsed().as_secs_f64();
            checkpoint(dir, &st)?;
            last_cp = Instant::now();
        }
        if let Some(limit) = opts.wall_limit
            && start.elapsed() >= limit
        {
            return interrupt(case, &mut st, dir, opts, progress, wall0, start, "the wall-time limit");
        }
    }
    st.wall_time = wall0 + start.elapsed().as_secs_f64();
    {
        let init = initial_lookup(&st.initial);
        write_snapshot(dir, "final", &st.world.particles, &init)?;
    }
    let result = finish(case, &st, status, failure, stop_reason, opts);
    write_series(&dir.join("series.csv"), &st.series)?;
    write_result(dir, &result)?;
    crate::rundir::remove_checkpoint(dir);
    progress.finish(
        "impact",
        &format!(
            "{}: ejected {:.3} g, final depth {:.2} mm, {} steps in {:.0} s",
            result.stop_reason,
            result.ejected_mass_g,
            result.penetration_depth_mm_final,
            result.steps,
            result.wall_time_s
        ),
    );
    Ok(result)
}

/// Stops the run on its stop request or wall-time limit (`cause`): a checkpoint and an interim
/// result.json with status `interrupted` (the state at the checkpoint), returned.
#[allow(clippy::too_many_arguments)]
fn interrupt(
    case: &Case,
    st: &mut RunState,
    dir: &Path,
    opts: &Options,
    progress: &mut dyn Progress,
    wall0: f64,
    start: Instant,
    cause: &str,
) -> Result<RunResult, RunError> {
    st.wall_time = wall0 + start.elapsed().as_secs_f64();
    checkpoint(dir, st)?;
    let result = finish(case, st, Status::Interrupted, None, format!("interrupted ({cause})"), opts);
    write_result(dir, &result)?;
    progress.finish(
        "impact",
        &format!(
            "interrupted by {cause} at t = {:.4} s (step {}); checkpoint written, resume with --resume",
            st.world.time, st.world.step
        ),
    );
    Ok(result)
}

fn finish(
    case: &Case,
    st: &RunState,
    status: Status,
    failure: Option<String>,
    stop_reason: String,
    opts: &Options,
) -> RunResult {
    let w = &st.world;
    let init = initial_lookup(&st.initial);
    let stop_check = st.check_stop.then(|| {
        let mut chk = st
            .fired
            .clone()
            .unwrap_or_else(|| StopCheck { rule: case.run.stop_rule.name().into(), ..StopCheck::default() });
        if chk.fired_at_s.is_some() {
            let now = metrics::ejected_ids(&w.particles, &case.container(), &init);
            chk.left_after = now.iter().filter(|i| chk.ejected_at_fire.binary_search(i).is_err()).copied().collect();
            chk.returned_after =
                chk.ejected_at_fire.iter().filter(|i| now.binary_search(i).is_err()).copied().collect();
        }
        chk
    });
    let result = build_result(&RunRecord {
        case,
        initial: &init,
        final_state: &w.particles,
        series: &st.series,
        crossings: &st.tracker.crossings,
        packing: st.packing,
        depth_max: st.depth_max,
        n_grains: st.n_grains,
        steps: w.step,
        sim_time: w.time,
        wall_time: st.wall_time,
        max_overlap_ratio: w.overlaps.max_ratio,
        overlaps_above_warn: w.overlaps.above_warn,
        lost: (0, 0.0),
        final_state_hash: w.state_hash(),
        status,
        failure,
        stop_reason,
        provenance: Provenance {
            engine: "native".into(),
            engine_version: format!("ejecta {}", crate::provenance::VERSION),
            ejecta_version: crate::provenance::VERSION.into(),
            git_rev: crate::provenance::GIT_REV.into(),
            case_hash: case.hash(),
            bed_recipe_hash: st.bed_recipe_hash.clone(),
            bed_content_hash: st.bed_content_hash.clone(),
            threads: if opts.threads == 0 { rayon::current_num_threads() } else { opts.threads },
            started_utc: st.started_utc.clone(),
            command: opts.command.clone(),
            resumed: st.resumed,
        },
    });
    RunResult { stop_check, ..result }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bed::GRAIN_MATERIAL;

    /// `contact.kt_convention = "yade"` gives each pair YADE's k_s (S = (π² + ln² e_t)/(π² + ln² e_n)
    /// times 2/7 k_n: +6.4 % for PS2 grain–grain, −9.3 % for the ε_n = 0.5 walls, as the YADE
    /// deck reports) and keeps every dashpot; `contact.wall_mesh = "facets"` builds the decks'
    /// meshes: a 128-sided prism (256 triangles) plus the floor, and the cone's 64 + 64 facets with the same tip.
    #[test]
    fn yade_tangential_stiffness_and_facet_walls() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(root.join("cases/ci/cone90-ps2.toml")).unwrap();
        let plain = Case::from_toml(&text, Path::new("plain")).unwrap();
        let with = |extra: &str| {
            let t = text.replace("[contact]\n", &format!("[contact]\n{extra}\n"));
            Case::from_toml(&t, Path::new("variant")).unwrap()
        };
        let yade = with("kt_convention = \"yade\"");
        assert_ne!(plain.hash(), yade.hash());
        let (a, b) = (plain.material_table(), yade.material_table());
        let gg = b.get(GRAIN_MATERIAL, GRAIN_MATERIAL).kt / a.get(GRAIN_MATERIAL, GRAIN_MATERIAL).kt;
        let gw = b.get(GRAIN_MATERIAL, WALL_MATERIAL).kt / a.get(GRAIN_MATERIAL, WALL_MATERIAL).kt;
        assert!((gg - 1.0643).abs() < 5e-4 && (gw - 0.9072).abs() < 5e-4, "k_t ratios {gg} {gw}");
        for (m, n) in
            [(GRAIN_MATERIAL, GRAIN_MATERIAL), (GRAIN_MATERIAL, WALL_MATERIAL), (GRAIN_MATERIAL, PROJECTILE_MATERIAL)]
        {
            let (x, y) = (a.get(m, n), b.get(m, n));
            assert_eq!((x.kn, x.cn_factor, x.ct_factor), (y.kn, y.cn_factor, y.ct_factor));
        }

        let facets = with("wall_mesh = \"facets\"");
        let (c, p) = (impact_container(&facets), projectile_body(&facets, DVec3::ZERO));
        assert_eq!(c.n_parts(), 257, "a 128-sided prism of 256 triangles and the floor");
        assert_eq!(p.n_parts(), 128);
        let exact = projectile_body(&plain, DVec3::ZERO);
        assert!((tip_z(&p) - tip_z(&exact)).abs() < 1e-15, "{} vs {}", tip_z(&p), tip_z(&exact));
        assert_eq!(impact_container(&plain).n_parts(), 2);
        let sphere = Case::from_toml(
            &text.replace("[contact]\n", "[contact]\nwall_mesh = \"facets\"\n").replace("\"cone90\"", "\"sphere15\""),
            Path::new("sphere"),
        )
        .unwrap();
        assert_eq!(projectile_body(&sphere, DVec3::ZERO).n_parts(), 1, "the sphere preset stays one shell");
        assert_eq!(impact_container(&sphere).n_parts(), 257);
    }

    /// `impact.tip_height` places the tip at that height whatever the grains (the CI bed would
    /// put it elsewhere by `start_gap`), and a case without it keeps its case.json and hash.
    #[test]
    fn tip_height_overrides_the_start_gap() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(root.join("cases/ci/cone90-ps2.toml")).unwrap();
        let plain = Case::from_toml(&text, Path::new("plain")).unwrap();
        let bed = Bed::load_cached(&root.join("beds"), &plain.bed).unwrap().expect("CI bed committed");
        let (_, gap_tip) = plain.initial_tip(&bed.particles);
        assert!((gap_tip - 0.0321).abs() > 1e-3, "the test height must differ from the start_gap one ({gap_tip} m)");
        let set =
            Case::from_toml(&text.replace("[impact]\n", "[impact]\ntip_height = 0.0321\n"), Path::new("set")).unwrap();
        assert_ne!(set.hash(), plain.hash());
        let (_, tip) = set.initial_tip(&bed.particles);
        assert_eq!(tip, 0.0321);
        let (w, _, tip0) = build_world(&set, &bed);
        assert_eq!(tip0, 0.0321);
        assert!((tip_z(&w.bodies[PROJECTILE]) - 0.0321).abs() < 1e-12);
        let json = serde_json::to_string(&plain).unwrap();
        assert!(!json.contains("tip_height"), "unset, it stays out of case.json and the hash");
    }

    /// `contact.facet_point` reaches the world's contact options (as the spring frame does), and a
    /// case without it keeps its case.json and hash.
    #[test]
    fn the_facet_point_reaches_the_world_and_stays_out_of_default_hashes() {
        use crate::engine::FacetPoint;
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(root.join("cases/ci/cone90-ps2.toml")).unwrap();
        let plain = Case::from_toml(&text, Path::new("plain")).unwrap();
        let mid = text.replacen("[contact]\n", "[contact]\nfacet_point = \"mid_overlap\"\n", 1);
        let set = Case::from_toml(&mid, Path::new("set")).unwrap();
        assert_ne!(set.hash(), plain.hash());
        let bed = Bed::load_cached(&root.join("beds"), &plain.bed).unwrap().expect("CI bed committed");
        assert_eq!(build_world(&set, &bed).0.cfg.options.facet_point, FacetPoint::MidOverlap);
        assert_eq!(build_world(&plain, &bed).0.cfg.options.facet_point, FacetPoint::Surface);
        assert!(!serde_json::to_string(&plain).unwrap().contains("facet_point"));
        let bad = text.replacen("[contact]\n", "[contact]\nfacet_point = \"middle\"\n", 1);
        assert!(Case::from_toml(&bad, Path::new("bad")).is_err(), "an unknown facet point is an error");
    }

    /// The CI case and bed with everything at rest after `min_time`, one grain against the side
    /// wall 10 mm below the rim given velocity `v`. Returns (rest rule, energy rule).
    fn decided_with(v: DVec3) -> (bool, bool) {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut case = Case::from_file(&root.join("cases/ci/cone90-ps2.toml")).unwrap();
        let bed = Bed::load_cached(&root.join("beds"), &case.bed).unwrap().expect("CI bed committed");
        let (mut w, _, _) = build_world(&case, &bed);
        w.time = case.run.min_time + 1e-3;
        w.bodies[PROJECTILE].vel = DVec3::ZERO;
        for u in &mut w.particles.vel {
            *u = DVec3::ZERO;
        }
        let (rc, hc, s) = (case.bed.container_radius, case.bed.container_height, case.bed.grain_diameter / 2.0);
        w.particles.pos[0] = DVec3::new(rc - s, 0.0, hc - 0.01);
        w.particles.vel[0] = v;
        let rest = decided(&w, &case, undecided(&w, &case));
        assert_eq!(undecided(&w, &case), usize::from(!rest), "one grain moves");
        case.run.stop_rule = crate::case::StopRule::Energy;
        let energy = decided(&w, &case, undecided(&w, &case));
        assert_eq!(undecided(&w, &case), usize::from(!energy));
        let row = SeriesRow {
            t_s: w.time,
            tip_z_m: 0.0,
            vz_m_s: 0.0,
            fz_n: 0.0,
            depth_mm: 0.0,
            ejected_g: 0.0,
            kinetic_j: 0.0,
        };
        assert!(
            progress_line(&w, &row, undecided(&w, &case)).ends_with(&format!("{} undecided", usize::from(!energy)))
        );
        w.cfg.sleep = crate::engine::world::Sleep { speed: 1e-4, steps: 10, wake: 0.0 };
        let half = w.particles.len() / 2;
        w.particles.quiet[..half].fill(10);
        let line = progress_line(&w, &row, 0);
        assert!(line.ends_with(", 50 % asleep"), "{line}");
        (rest, energy)
    }

    #[test]
    fn energy_rule_decides_a_grain_circling_the_wall_but_not_one_that_can_reach_the_rim() {
        // Circling the wall at 4.9 mm/s (as measured at 0.5 s in the CI cone): the rest rule
        // waits for it, the energy rule does not (it would need 0.44 m/s to rise 10 mm).
        assert_eq!(decided_with(DVec3::new(0.0, 4.9e-3, 0.0)), (false, true));
        // At 0.5 m/s it could reach the rim: undecided under both rules.
        assert_eq!(decided_with(DVec3::new(0.0, 0.0, 0.5)), (false, false));
        // At rest: decided under both.
        assert_eq!(decided_with(DVec3::ZERO), (true, true));
    }
}
