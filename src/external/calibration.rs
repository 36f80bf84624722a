//! Binary-collision calibration: the restitution each engine actually realises for each material
//! pair of a case, at the case's impact speed, next to the nominal ε_n.
//!
//! Setups (no gravity, no friction effects: head-on, so only the normal law acts):
//! * grain–grain: two grains approaching each other at a relative speed v;
//! * grain–wall: a grain hitting a fixed flat wall of the container material at v;
//! * grain–projectile: with the paper's reduced mass (μ = m) a grain hitting a fixed flat wall of
//!   the projectile material; with `reduced_mass = "true"` a grain hitting a free body of the
//!   projectile's mass (native: a body of the projectile mass; LIGGGHTS: an atom; YADE: a clump
//!   of two facets for a mesh projectile, a sphere for the sphere projectile — the same YADE
//!   reduced-mass convention as the impact deck).
//!
//! Realised ε = −(relative normal velocity after)/(relative normal velocity before). Differences
//! from nominal come from tensile clipping (LIGGGHTS `limitForce on`, YADE always; native
//! `clip_tensile`) and time discretisation.

use super::{Engine, ExternalError, Pair, PairConstants, ProjectileForm, check_case_form, num, run_process};
use crate::bed::{GRAIN_MATERIAL, PROJECTILE_MATERIAL, WALL_MATERIAL};
use crate::case::Case;
use crate::engine::body::{Body, BodyGeometry, BodyPart, Dynamics, Prescribed};
use crate::engine::walls::{Plane, Shape};
use crate::engine::{Particles, ReducedMass, World, WorldConfig};
use crate::model::Oscillator;
use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};
use std::fmt::Write;
use std::path::Path;
use std::time::Duration;

/// One calibration measurement.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CalibrationRow {
    /// Engine (native, liggghts, yade).
    pub engine: String,
    /// Material pair.
    pub pair: Pair,
    /// Approach speed (m/s).
    pub speed: f64,
    /// Nominal ε_n of the pair (dimensionless).
    pub nominal: f64,
    /// Realised ε_n (dimensionless).
    pub realised: f64,
    /// (realised − nominal)/nominal, percent.
    pub gap_percent: f64,
}

impl CalibrationRow {
    fn new(engine: &str, c: &PairConstants, speed: f64, realised: f64) -> Self {
        Self {
            engine: engine.into(),
            pair: c.pair,
            speed,
            nominal: c.eps_n,
            realised,
            gap_percent: (realised / c.eps_n - 1.0) * 100.0,
        }
    }
}

/// Approach speed and the time to first touch of a calibration collision.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Setup {
    /// Relative approach speed (m/s).
    pub speed: f64,
    /// Steps from the start to first touch (dimensionless; its fractional part is the phase of the
    /// touch within a step, which shifts the realised ε by up to a few tenths of a percent at ~30
    /// steps per contact and more with tensile clipping).
    pub lead_steps: f64,
}

impl Setup {
    /// The case's impact speed, first touch half a step after a sample (as in the native
    /// verification suite).
    pub fn for_case(case: &Case) -> Setup {
        Setup { speed: case.impact_speed, lead_steps: 20.5 }
    }
}

/// Steps of a collision run for pair constants `c`: lead-in, three contact durations, margin.
fn steps_for(case: &Case, c: &PairConstants, setup: &Setup) -> u64 {
    let tau = Oscillator { k: c.kn, mu: c.mu, c: c.gamma_n }.duration();
    (setup.lead_steps + 3.0 * tau / case.h).ceil() as u64 + 20
}

/// True if the grain–projectile calibration uses a free body of the projectile's mass.
fn free_projectile(case: &Case) -> bool {
    case.projectile.reduced_mass == ReducedMass::True
}

/// Realised restitution of every pair in the native engine.
pub fn native(case: &Case, setup: &Setup) -> Vec<CalibrationRow> {
    let v = setup.speed;
    let m = case.bed.grain_mass;
    let s = case.bed.grain_diameter / 2.0;
    let gap = v * case.h * setup.lead_steps;
    let cfg = WorldConfig {
        h: case.h,
        gravity: DVec3::ZERO,
        skin: 0.1 * s,
        options: case.contact_options(),
        ..WorldConfig::default()
    };
    let mats = case.material_table();
    Pair::ALL
        .iter()
        .map(|&pair| {
            let c = case.pair_constants(pair);
            let mut p = Particles::default();
            let mut bodies = Vec::new();
            match pair {
                Pair::GrainGrain => {
                    p.push(DVec3::new(-s - gap / 2.0, 0.0, 0.0), DVec3::new(v / 2.0, 0.0, 0.0), s, m, GRAIN_MATERIAL);
                    p.push(DVec3::new(s + gap / 2.0, 0.0, 0.0), DVec3::new(-v / 2.0, 0.0, 0.0), s, m, GRAIN_MATERIAL);
                }
                _ => {
                    p.push(DVec3::new(0.0, 0.0, s + gap), DVec3::new(0.0, 0.0, -v), s, m, GRAIN_MATERIAL);
                    let mat = if pair == Pair::GrainWall { WALL_MATERIAL } else { PROJECTILE_MATERIAL };
                    if pair == Pair::GrainProjectile && free_projectile(case) {
                        bodies.push(free_body(case, s));
                    } else {
                        let part = BodyPart {
                            shape: Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z }),
                            material: mat,
                            spin: 0.0,
                        };
                        bodies.push(Body::walls("wall", vec![part], Prescribed::default()));
                    }
                }
            }
            let mut w = World::new(p, bodies, mats.clone(), cfg.clone());
            for _ in 0..steps_for(case, &c, setup) {
                if w.step().is_err() {
                    break;
                }
            }
            let pp = &w.particles;
            let realised = match pair {
                Pair::GrainGrain => {
                    let (a, b) = if pp.pos[0].x < pp.pos[1].x { (0, 1) } else { (1, 0) };
                    (pp.vel[b].x - pp.vel[a].x) / v
                }
                _ => {
                    let vb = w.bodies.first().map_or(0.0, |b| b.vel.z);
                    (pp.vel[0].z - vb) / v
                }
            };
            CalibrationRow::new("native", &c, v, realised)
        })
        .collect()
}

/// A free sphere body of the projectile's mass with radius `s` (m) at the origin, at rest, true
/// reduced mass, projectile material.
fn free_body(case: &Case, s: f64) -> Body {
    let mass = case.projectile.mass;
    Body {
        name: "projectile".into(),
        geometry: BodyGeometry::Sphere { radius: s, material: PROJECTILE_MATERIAL },
        dynamics: Dynamics::SixDof,
        mass,
        inertia: DVec3::splat(0.4 * mass * s * s),
        reduced_mass: ReducedMass::True,
        pos: DVec3::new(0.0, 0.0, -s),
        pos0: DVec3::new(0.0, 0.0, -s),
        orient: DQuat::IDENTITY,
        vel: DVec3::ZERO,
        ang_mom: DVec3::ZERO,
        force: DVec3::ZERO,
        torque: DVec3::ZERO,
    }
}

fn tagged_values(log: &str) -> Vec<f64> {
    log.lines()
        .filter_map(|l| l.trim().strip_prefix("EJECTA_E "))
        .filter_map(|v| v.trim().parse::<f64>().ok())
        .collect()
}

fn run_in(
    dir: &Path,
    engine: Engine,
    mut cmd: std::process::Command,
    limit: Duration,
) -> Result<String, ExternalError> {
    let log = dir.join("log");
    cmd.current_dir(dir);
    let end = run_process(&mut cmd, &log, limit, &crate::stop::StopRequest::new())?;
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    if end.code != Some(0) || end.timed_out {
        return Err(ExternalError::Parse {
            path: log.clone(),
            message: format!(
                "{} calibration run failed ({:?}):\n{}",
                engine.name(),
                end.code,
                super::log_tail(&log, 20)
            ),
        });
    }
    Ok(text)
}

/// Realised restitution of every pair in LIGGGHTS (decks and logs under `dir`).
pub fn liggghts(case: &Case, setup: &Setup, dir: &Path, limit: Duration) -> Result<Vec<CalibrationRow>, ExternalError> {
    let engine = Engine::Liggghts;
    let bin = super::locate(engine)?;
    let v = setup.speed;
    let m = case.bed.grain_mass;
    let s = case.bed.grain_diameter / 2.0;
    let d = 2.0 * s;
    let rho = m / (std::f64::consts::PI / 6.0 * d * d * d);
    let gap = v * case.h * setup.lead_steps;
    let mut rows = Vec::new();
    for pair in Pair::ALL {
        let c = case.pair_constants(pair);
        let sub = dir.join(pair.label());
        std::fs::create_dir_all(&sub).map_err(|e| ExternalError::Io { path: sub.clone(), source: e })?;
        let l = 20.0 * d;
        let mut deck = String::new();
        let _ = writeln!(
            deck,
            "# LIGGGHTS binary-collision calibration ({}) generated by ejecta for case {}",
            pair.label(),
            case.name
        );
        deck.push_str("units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\n");
        let _ = writeln!(
            deck,
            "region box block {} {} {} {} {} {} units box",
            num(-l),
            num(l),
            num(-l),
            num(l),
            num(-l),
            num(l)
        );
        deck.push_str("create_box 3 box\n");
        let _ = writeln!(deck, "neighbor {} bin\nneigh_modify delay 0", num(0.2 * s));
        deck.push_str(&super::liggghts::deck::contact_section(case, 3));
        let _ = writeln!(deck, "timestep {}", num(case.h));
        let (roll_kw, limit_kw) = super::liggghts::deck::model_keywords(case);
        let tag = match pair {
            Pair::GrainGrain => {
                let _ = writeln!(deck, "create_atoms 1 single {} 0 0 units box", num(-s - gap / 2.0));
                let _ = writeln!(deck, "create_atoms 1 single {} 0 0 units box", num(s + gap / 2.0));
                let _ = writeln!(deck, "set type 1 diameter {} density {}", num(d), num(rho));
                let _ = writeln!(
                    deck,
                    "group a id 1\ngroup b id 2\nvelocity a set {} 0 0 units box\nvelocity b set {} 0 0 units box",
                    num(v / 2.0),
                    num(-v / 2.0)
                );
                format!("(vx[2]-vx[1])/{}", num(v))
            }
            _ => {
                let _ = writeln!(deck, "create_atoms 1 single 0 0 {} units box", num(s + gap));
                let _ = writeln!(deck, "set type 1 diameter {} density {}", num(d), num(rho));
                let _ = writeln!(deck, "group a id 1\nvelocity a set 0 0 {} units box", num(-v));
                if pair == Pair::GrainProjectile && free_projectile(case) {
                    let rho_p = case.projectile.mass / (std::f64::consts::PI / 6.0 * d * d * d);
                    let _ = writeln!(deck, "create_atoms 3 single 0 0 {} units box", num(-s));
                    let _ = writeln!(deck, "set atom 2 diameter {} density {}", num(d), num(rho_p));
                    format!("(vz[1]-vz[2])/{}", num(v))
                } else {
                    let t = if pair == Pair::GrainWall { 2 } else { 3 };
                    let stl = super::stl::ascii("wall", &super::stl::square(5.0 * d, 0.0));
                    std::fs::write(sub.join("wall.stl"), stl)
                        .map_err(|e| ExternalError::Io { path: sub.clone(), source: e })?;
                    let _ = writeln!(deck, "fix wmesh all mesh/surface file wall.stl type {t}");
                    let _ = writeln!(
                        deck,
                        "fix walls all wall/gran model hooke/stiffness tangential history{roll_kw} mesh n_meshes 1 meshes wmesh absolute_damping on{limit_kw}"
                    );
                    format!("vz[1]/{}", num(v))
                }
            }
        };
        deck.push_str("fix integ all nve/sphere\n");
        let _ = writeln!(deck, "run {}", steps_for(case, &c, setup));
        let _ = writeln!(deck, "variable e equal {tag}\nprint \"EJECTA_E ${{e}}\"");
        std::fs::write(sub.join("in.liggghts"), deck)
            .map_err(|e| ExternalError::Io { path: sub.clone(), source: e })?;
        let mut cmd = std::process::Command::new("stdbuf");
        cmd.args(["-o0", "-e0"]).arg(&bin).args(["-in", "in.liggghts", "-log", "log.liggghts"]);
        let log = run_in(&sub, engine, cmd, limit)?;
        let e = tagged_values(&log)
            .pop()
            .ok_or_else(|| ExternalError::Parse { path: sub.join("log"), message: "no EJECTA_E line".into() })?;
        rows.push(CalibrationRow::new("liggghts", &c, v, e));
    }
    Ok(rows)
}

/// Realised restitution of every pair in YADE (script and log under `dir`), with the per-pair
/// (tc, en, et) of the case's impact deck.
pub fn yade(case: &Case, setup: &Setup, dir: &Path, limit: Duration) -> Result<Vec<CalibrationRow>, ExternalError> {
    let engine = Engine::Yade;
    let bin = super::locate(engine)?;
    let form = check_case_form(engine, case)?;
    let vp = super::yade::deck::viscel_pairs(case, form)?;
    let v = setup.speed;
    let m = case.bed.grain_mass;
    let s = case.bed.grain_diameter / 2.0;
    let gap = v * case.h * setup.lead_steps;
    std::fs::create_dir_all(dir).map_err(|e| ExternalError::Io { path: dir.to_path_buf(), source: e })?;
    let mut py = format!("# YADE binary-collision calibration generated by ejecta for case {}\n", case.name);
    let engines = "O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Wall_Aabb()]), \
InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [ip2], [Law2_ScGeom_ViscElPhys_Basic()]), \
NewtonIntegrator(damping=0.0)]\n";
    let sphere = |x: f64, z: f64, mat: &str, mass: f64, vx: f64, vz: f64| {
        format!(
            "b = utils.sphere(({}, 0, {}), {}, material={mat}); b.state.mass = {}; b.state.inertia = Vector3(1, 1, 1)*{}; b.state.vel = Vector3({}, 0, {}); O.bodies.append(b)\n",
            num(x),
            num(z),
            num(s),
            num(mass),
            num(0.4 * mass * s * s),
            num(vx),
            num(vz)
        )
    };
    // Two facets whose shared edge lies far from the impact point (the origin): a grain on an edge
    // would touch both and feel twice the force.
    let l = 10.0 * s;
    let facets = |mat: &str| {
        format!(
            "fs = [utils.facet([({a}, {a}, 0), ({b}, {a}, 0), ({a}, {b}, 0)], material={mat}), utils.facet([({b}, {a}, 0), ({b}, {b}, 0), ({a}, {b}, 0)], material={mat})]\n",
            a = num(-l),
            b = num(3.0 * l)
        )
    };
    for (c, _) in &vp {
        py.push_str("O.reset()\n");
        py.push_str(&super::yade::deck::materials_section(case, &vp));
        match c.pair {
            Pair::GrainGrain => {
                py.push_str(&sphere(-s - gap / 2.0, 0.0, "grain", m, v / 2.0, 0.0));
                py.push_str(&sphere(s + gap / 2.0, 0.0, "grain", m, -v / 2.0, 0.0));
                py.push_str(engines);
                let _ = writeln!(py, "O.dt = {}\nO.run({}, True)", num(case.h), steps_for(case, c, setup));
                let _ = writeln!(
                    py,
                    "print('EJECTA_E %.17g' % ((O.bodies[1].state.vel[0] - O.bodies[0].state.vel[0])/{}))",
                    num(v)
                );
            }
            pair => {
                let mat = if pair == Pair::GrainWall { "wall" } else { "projm" };
                py.push_str(&sphere(0.0, s + gap, "grain", m, 0.0, -v));
                if pair == Pair::GrainProjectile && free_projectile(case) {
                    if form == ProjectileForm::Sphere {
                        py.push_str(&sphere(0.0, -s, "projm", case.projectile.mass, 0.0, 0.0));
                        py.push_str("pb = O.bodies[1]\n");
                    } else {
                        py.push_str(&facets(mat));
                        let _ = writeln!(
                            py,
                            "for f in fs:\n    f.state.mass = {}\n    f.state.inertia = Vector3(1e-12, 1e-12, 1e-12)",
                            num(m)
                        );
                        py.push_str("cid, mids = O.bodies.appendClumped(fs)\npb = O.bodies[cid]\n");
                        let _ = writeln!(
                            py,
                            "pb.state.mass = {}\npb.state.inertia = Vector3(1, 1, 1)\npb.dynamic = True\npb.state.blockedDOFs = 'xyXYZ'", // after `dynamic`, which clears it
                            num(case.projectile.mass)
                        );
                    }
                    py.push_str(engines);
                    let _ = writeln!(py, "O.dt = {}\nO.run({}, True)", num(case.h), steps_for(case, c, setup));
                    let _ = writeln!(
                        py,
                        "print('EJECTA_E %.17g' % ((O.bodies[0].state.vel[2] - pb.state.vel[2])/{}))",
                        num(v)
                    );
                } else {
                    // A fixed wall is an infinite utils.wall, as the impact deck's floor: a grain on a
                    // facet edge would touch two facets and feel twice the force.
                    let _ = writeln!(py, "O.bodies.append(utils.wall(0, axis=2, material={mat}))");
                    py.push_str(engines);
                    let _ = writeln!(py, "O.dt = {}\nO.run({}, True)", num(case.h), steps_for(case, c, setup));
                    let _ = writeln!(py, "print('EJECTA_E %.17g' % (O.bodies[0].state.vel[2]/{}))", num(v));
                }
            }
        }
    }
    py.push_str("print('EJECTA_DONE', flush=True)\n");
    std::fs::write(dir.join("calibrate.py"), py)
        .map_err(|e| ExternalError::Io { path: dir.to_path_buf(), source: e })?;
    let mut cmd = std::process::Command::new(bin);
    cmd.args(["-n", "-x", "calibrate.py"]);
    let log = run_in(dir, engine, cmd, limit)?;
    let vals = tagged_values(&log);
    if vals.len() != 3 || super::yade::parse::log_error(&log).is_some() {
        return Err(ExternalError::Parse {
            path: dir.join("log"),
            message: format!(
                "expected three EJECTA_E lines and EJECTA_DONE:\n{}",
                super::log_tail(&dir.join("log"), 20)
            ),
        });
    }
    Ok(vp.iter().zip(vals).map(|((c, _), e)| CalibrationRow::new("yade", c, v, e)).collect())
}

/// Calibration at the case's impact speed ([`Setup::for_case`]) in each of `engines` ("native", "liggghts", "yade"), with external decks under
/// `dir/<engine>/`.
pub fn calibrate(
    case: &Case,
    engines: &[&str],
    dir: &Path,
    limit: Duration,
) -> Result<Vec<CalibrationRow>, ExternalError> {
    let setup = Setup::for_case(case);
    let setup = &setup;
    let mut rows = Vec::new();
    for e in engines {
        match *e {
            "native" => rows.extend(native(case, setup)),
            "liggghts" => rows.extend(liggghts(case, setup, &dir.join("liggghts"), limit)?),
            "yade" => rows.extend(yade(case, setup, &dir.join("yade"), limit)?),
            other => {
                return Err(ExternalError::Unsupported {
                    engine: other.into(),
                    case: case.name.clone(),
                    what: "unknown engine (native, liggghts, yade)".into(),
                });
            }
        }
    }
    Ok(rows)
}
