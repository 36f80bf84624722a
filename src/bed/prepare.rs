//! Bed preparation (S14 §2.2; spec §10.2): grains suspended in arrays above a funnel fall under
//! gravity through the funnel (a tapered finite cylinder) into the container; the container is
//! shaken by a vertical oscillation; grains above the rim or outside the container are deleted;
//! the bed settles until its mean kinetic energy per grain is below the recipe's threshold; then it
//! re-settles at the impact case's stiffness and time step.
//!
//! Preparation uses softer springs than the impact (`prep_kn`), which the issue allows and the
//! bed's provenance records. Shaking amplitude and frequency, funnel geometry and the preparation
//! friction are not given in the paper; they are recipe parameters.

use super::rng::SplitMix64;
use super::{
    Bed, BedError, BedMeta, GRAIN_MATERIAL, PROJECTILE_MATERIAL, StageLog, WALL_MATERIAL, container_body, packing,
};
use crate::case::BedRecipe;
use crate::engine::body::{Body, BodyPart, Prescribed};
use crate::engine::walls::{Cylinder, Shape};
use crate::engine::{MaterialTable, PairLaw, PairMaterial, Particles, World, WorldConfig};
use crate::model::Oscillator;
use crate::progress::Progress;
use glam::DVec3;
use std::time::Instant;

/// Version of this procedure, recorded in every recipe: 3 = pour, remove spill, shake, remove spill,
/// settle, trim, settle, re-settle.
pub const PROCEDURE_VERSION: u32 = 6;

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

struct Stage<'a> {
    rc: f64,
    world: &'a mut World,
    progress: &'a mut dyn Progress,
    logs: Vec<StageLog>,
}

impl Stage<'_> {
    /// Runs until `done` says why it should stop (checked every `check` seconds) or `max_time`.
    fn run(
        &mut self,
        name: &str,
        max_time: f64,
        check: f64,
        done: &dyn Fn(&World, f64) -> Option<String>,
    ) -> Result<(), BedError> {
        let w = &mut *self.world;
        let t0 = w.time;
        let s0 = w.step;
        let start = Instant::now();
        let every = ((check / w.cfg.h).round() as u64).max(1);
        let ended_by;
        loop {
            w.run_steps(every).map_err(|e| BedError::Diverged { stage: name.to_string(), source: e })?;
            let elapsed = w.time - t0;
            let ke = inside_ke(w, self.rc);
            self.progress.update(
                name,
                elapsed,
                max_time,
                &format!("{} grains, translational KE/grain {ke:.2e} J", w.particles.len()),
            );
            if let Some(why) = done(w, elapsed) {
                ended_by = why;
                break;
            }
            if elapsed >= max_time {
                ended_by = format!("max_stage_time {max_time} s reached");
                break;
            }
        }
        let log = StageLog {
            name: name.to_string(),
            sim_time: w.time - t0,
            steps: w.step - s0,
            h: w.cfg.h,
            kn: w.materials.laws[0].kn,
            wall_s: start.elapsed().as_secs_f64(),
            n_grains: w.particles.len(),
            ke_per_grain: inside_ke(w, self.rc),
            ended_by,
        };
        self.progress
            .finish(name, &format!("{:.3} s simulated in {:.0} s wall; {}", log.sim_time, log.wall_s, log.ended_by));
        self.logs.push(log);
        Ok(())
    }
}

/// Prepares the bed of `recipe` on `threads` threads (0 = all).
pub fn prepare(recipe: &BedRecipe, threads: usize, progress: &mut dyn Progress) -> Result<Bed, BedError> {
    let d = recipe.grain_diameter;
    let hc = recipe.container_height;
    let rc = recipe.container_radius;
    let z_funnel = 1.6 * hc + d;
    let z_lattice = z_funnel + (rc - recipe.funnel_outlet_radius) + d;
    let particles = initial_lattice(recipe, z_lattice);
    let z_top = particles.pos.iter().map(|x| x.z).fold(0.0, f64::max) + d;
    let h_prep = prep_time_step(recipe);
    let g = DVec3::new(0.0, 0.0, -recipe.gravity);
    let cfg = WorldConfig { h: h_prep, gravity: g, skin: 0.1 * d, ..WorldConfig::default() };
    let mut world = World::new(
        particles,
        vec![container_body(recipe, Prescribed::default()), hopper(recipe, z_funnel, z_top)],
        prep_materials(recipe, recipe.prep_kn),
        cfg,
    );
    world.set_threads(threads);
    let settle = recipe.settle_ke_per_grain;
    let max_t = recipe.max_stage_time;
    let mut st = Stage { rc, world: &mut world, progress, logs: Vec::new() };

    // 1. Pour through the funnel. Grains that spill over the rim roll on the lab floor without
    //    dissipation (μ_r = 0), so only grains inside the container count for the end test.
    let pour_done = 1000.0 * settle;
    // The pour ends when the grains inside the container radius (the bed and whatever still sits
    // in the funnel: once the heap reaches the outlet the funnel stands full on it) are nearly at
    // rest, after at least the free-fall time from the top of the lattice to the floor.
    let fall = (2.0 * z_top / recipe.gravity).sqrt();
    st.run("pour", max_t, 0.01, &|w, t| {
        let in_funnel = w.particles.pos.iter().filter(|x| x.z >= z_funnel).count();
        (t > fall && inside_ke(w, rc) < pour_done).then(|| {
            format!("translational KE/grain inside the container below {pour_done:.1e} J ({in_funnel} grains left in the funnel)")
        })
    })?;
    st.world.bodies.truncate(1); // remove the hopper
    let spilled_before = st.world.particles.len();
    let keep: Vec<bool> = st.world.particles.pos.iter().map(|x| x.x * x.x + x.y * x.y <= rc * rc || x.z > hc).collect();
    st.world.particles.retain(&keep);
    let mut spilled = spilled_before - st.world.particles.len();
    st.world.invalidate();

    // 2. Shake the container vertically.
    if recipe.shake_amplitude > 0.0 && recipe.shake_cycles > 0 {
        let omega = 2.0 * std::f64::consts::PI * recipe.shake_frequency;
        let t_start = st.world.time;
        let motion = Prescribed {
            amplitude: recipe.shake_amplitude,
            angular_frequency: omega,
            phase: -(omega * t_start) / (2.0 * std::f64::consts::PI),
            direction: DVec3::Z,
            ..Prescribed::default()
        };
        st.world.bodies[0] = container_body(recipe, motion);
        st.world.invalidate();
        let duration = recipe.shake_cycles as f64 / recipe.shake_frequency;
        let cycles = recipe.shake_cycles;
        st.run("shake", 2.0 * duration, duration / (20.0 * cycles as f64), &|_, t| {
            (t >= duration * (1.0 - 1e-9)).then(|| format!("{cycles} cycles completed"))
        })?;
        st.world.bodies[0] = container_body(recipe, Prescribed::default());
        // Grains thrown over the rim roll on the lab floor for ever (μ_r = 0): remove them.
        let before = st.world.particles.len();
        let keep: Vec<bool> =
            st.world.particles.pos.iter().map(|x| x.x * x.x + x.y * x.y <= rc * rc || x.z > hc).collect();
        st.world.particles.retain(&keep);
        spilled += before - st.world.particles.len();
        st.world.invalidate();
        // Let the dilated bed come down before trimming, or it keeps compacting below the rim.
        st.run("unshake", max_t, 0.005, &|w, _| {
            let ke = inside_ke(w, rc);
            (ke < settle).then(|| format!("translational KE/grain below {settle:.1e} J"))
        })?;
    }

    // 3. Trim at the rim and remove grains spilled outside.
    let before = st.world.particles.len();
    let keep: Vec<bool> =
        st.world.particles.pos.iter().map(|x| x.z <= hc && x.x * x.x + x.y * x.y <= rc * rc).collect();
    st.world.particles.retain(&keep);
    st.world.invalidate();
    let removed = before - st.world.particles.len();

    // 4. Settle at the preparation stiffness.
    st.run("settle", max_t, 0.005, &|w, _| {
        let ke = inside_ke(w, rc);
        (ke < settle).then(|| format!("translational KE/grain below {settle:.1e} J"))
    })?;

    // 5. Re-settle at the impact stiffness.
    let mut notes = vec![format!(
        "poured {} grains from a lattice (spacing {} d, jitter {} d, seed {}) through a 45° funnel with outlet radius {} m; removed {} grains spilled over the rim while pouring and shaking, and trimmed {} grains above the rim or outside the container after shaking",
        recipe.n_poured,
        recipe.lattice_spacing,
        recipe.jitter,
        recipe.seed,
        recipe.funnel_outlet_radius,
        spilled,
        removed
    )];
    if recipe.final_kn != recipe.prep_kn {
        st.world.materials = prep_materials(recipe, recipe.final_kn);
        st.world.cfg.h = final_time_step(recipe);
        st.world.cfg.skin = 0.05 * d;
        st.world.nl.skin = 0.05 * d;
        st.world.invalidate();
        st.run("resettle", max_t.min(0.5), 0.002, &|w, _| {
            let ke = inside_ke(w, rc);
            (ke < settle).then(|| format!("translational KE/grain below {settle:.1e} J"))
        })?;
        notes.push(format!(
            "prepared at softer springs (k_n = {:e} N/m, h = {:e} s) and re-settled at the final k_n = {:e} N/m, h = {:e} s",
            recipe.prep_kn, h_prep, recipe.final_kn, final_time_step(recipe)
        ));
    }
    let logs = std::mem::take(&mut st.logs);
    let _ = PROJECTILE_MATERIAL;

    // Output in id order, renumbered 0..N so bed files are compact and stable.
    let order = world.particles.order_by_id();
    let mut p = Particles::default();
    for &i in &order {
        let wp = &world.particles;
        p.push(wp.pos[i], wp.vel[i], wp.radius[i], wp.mass[i], GRAIN_MATERIAL);
        *p.omega.last_mut().expect("pushed") = wp.omega[i];
    }
    let packing = packing(&p, recipe);
    Ok(Bed {
        meta: BedMeta {
            format: 1,
            recipe: recipe.clone(),
            recipe_hash: recipe.hash(),
            content_hash: String::new(),
            n_grains: p.len(),
            packing,
            stages: logs,
            ejecta_version: crate::provenance::VERSION.to_string(),
            threads: if threads == 0 { rayon::current_num_threads() } else { threads },
            notes,
        },
        particles: p,
    })
}
