//! Resolution of a parsed [`CaseFile`] into a [`Case`]: one step per section of the file, in the
//! order the checks run (a file with several errors reports the first), each returning the
//! message of the first bad value.

use super::schema::{BedSpec, ContactSpec, ImpactSpec, MaterialSpec, ProjectileSpec, RunSpec, SurfaceSpec};
use super::{
    BedRecipe, Case, CaseFile, KtConvention, Materials, ProjectileModel, ProjectileSetup, RunControl, StopRule,
    WallMesh, presets,
};
use crate::engine::{ContactOptions, PairMaterial, ReducedMass};
use crate::model::{Oscillator, StiffnessInput, stiffness_utility};
use glam::DVec3;
use std::f64::consts::PI;

impl Case {
    /// Resolves presets and defaults and validates every value.
    pub fn resolve(f: CaseFile) -> Result<Case, String> {
        // Version, name, gravity and the impact speed first: the stiffness utility needs the speed.
        let speed = header(&f)?;
        let grains = bed(&f.bed)?;
        let surfaces = materials(&f.material)?;
        let st = stiffness(&f.contact, speed, f.gravity, &grains, &surfaces)?;
        let projectile = projectile(&f.projectile, grains.container_radius)?;
        let wall_mesh = wall_mesh(&f.contact, &projectile)?;
        let imp = impact(&f.impact, projectile.radius, grains.container_radius)?;
        let run = run(&f.run, st.h)?;
        let recipe = bed_recipe(&f.bed, &grains, st.kn, f.gravity)?;

        let case = Case {
            name: f.name,
            description: f.description,
            bed: recipe,
            materials: st.materials,
            kn: st.kn,
            kt: st.kt,
            kn_origin: st.kn_origin,
            h: st.h,
            tau_min: st.tau_min,
            skin: st.skin,
            options: st.options,
            wall_mesh,
            kt_convention: f.contact.kt_convention.unwrap_or_default(),
            spring_frame: f.contact.spring_frame.unwrap_or_default(),
            facet_point: f.contact.facet_point.unwrap_or_default(),
            projectile,
            impact_speed: speed,
            impact_point: imp.point,
            start_gap: imp.start_gap,
            tip_height: imp.tip_height,
            gravity: f.gravity,
            run,
        };
        if case.kt_convention == KtConvention::Yade {
            case.yade_kt().map_err(|e| format!("contact.kt_convention = \"yade\": {e}"))?;
        }
        Ok(case)
    }
}

/// The grain and the container of `[bed]`, from its keys or its preset.
struct Bed {
    /// The named preset, if any (its defaults also feed the recipe).
    preset: Option<BedPreset>,
    /// Grain diameter (m).
    grain_diameter: f64,
    /// Grain volume (m³).
    grain_volume: f64,
    /// Grain mass (kg).
    grain_mass: f64,
    /// Container radius (m).
    container_radius: f64,
    /// Container height (m).
    container_height: f64,
}

/// Restitutions and friction coefficients of one surface, `[eps_n, eps_t, mu_s, mu_r, mu_t]`.
type Surface = [f64; 5];

/// The contact surfaces of `[material]`, before the stiffness is known.
struct Surfaces {
    /// Grain–grain.
    grain: Surface,
    /// Grain–container.
    wall: Surface,
    /// Grain–projectile.
    projectile: Surface,
}

/// What `[contact]` resolves to: stiffness, pair materials, time step and switches.
struct Stiffness {
    /// Normal stiffness (N/m).
    kn: f64,
    /// Tangential stiffness (N/m).
    kt: f64,
    /// How k_n was chosen.
    kn_origin: String,
    /// Pair materials with k_n and k_t filled in.
    materials: Materials,
    /// Shortest contact duration (s).
    tau_min: f64,
    /// Time step (s).
    h: f64,
    /// Verlet skin (m).
    skin: f64,
    /// Contact-model switches.
    options: ContactOptions,
}

/// Where and from how high the projectile starts.
struct Impact {
    /// Impact point (x, y) (m).
    point: [f64; 2],
    /// Initial gap between tip and bed (m).
    start_gap: f64,
    /// Initial tip height above the floor (m), if given.
    tip_height: Option<f64>,
}

/// Checks the version, the name and the gravity (m/s²) and resolves the impact speed (m/s).
fn header(f: &CaseFile) -> Result<f64, String> {
    if f.version != 1 {
        return Err(format!("version must be 1, got {}", f.version));
    }
    if f.name.is_empty() || !f.name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)) {
        return Err(format!("name must be non-empty and use only letters, digits, '-', '_' or '.', got {:?}", f.name));
    }
    positive("gravity", f.gravity, "m/s²", true)?;
    let speed = f.impact.speed.unwrap_or(11.0);
    positive("impact.speed", speed, "m/s", false)?;
    Ok(speed)
}

/// Resolves `[bed]`: grain diameter (m) and mass (kg), container radius and height (m).
fn bed(b: &BedSpec) -> Result<Bed, String> {
    let bed_preset = match b.preset.as_deref() {
        None => None,
        Some(name) => Some(bed_preset(name).ok_or_else(|| {
            format!("bed.preset: unknown preset {name:?}; known presets: paper-5mm, paper-3mm, ci-5mm")
        })?),
    };
    let pick = |v: Option<f64>, p: Option<f64>, key: &str| -> Result<f64, String> {
        v.or(p).ok_or_else(|| format!("bed.{key} is missing (and no bed.preset gives it)"))
    };
    let d = pick(b.grain_diameter, bed_preset.as_ref().map(|b| b.grain_diameter), "grain_diameter")?;
    positive("bed.grain_diameter", d, "m", false)?;
    let vol = PI / 6.0 * d.powi(3);
    let mass = match (b.grain_mass, b.grain_density) {
        (Some(_), Some(_)) => return Err("bed: give grain_mass or grain_density, not both".into()),
        (Some(m), None) => m,
        (None, Some(rho)) => {
            positive("bed.grain_density", rho, "kg/m³", false)?;
            rho * vol
        }
        (None, None) => bed_preset
            .as_ref()
            .map(|b| b.grain_mass)
            .ok_or("bed.grain_mass is missing (give grain_mass or grain_density, or a bed.preset)".to_string())?,
    };
    positive("bed.grain_mass", mass, "kg", false)?;
    let rc = pick(b.container_radius, bed_preset.as_ref().map(|b| b.container_radius), "container_radius")?;
    positive("bed.container_radius", rc, "m", false)?;
    let hc = pick(b.container_height, bed_preset.as_ref().map(|b| b.container_height), "container_height")?;
    positive("bed.container_height", hc, "m", false)?;
    if rc < 2.0 * d || hc < 2.0 * d {
        return Err(format!(
            "bed: the container ({rc} m radius, {hc} m high) must be at least two grain diameters ({d} m) in each dimension"
        ));
    }
    Ok(Bed {
        preset: bed_preset,
        grain_diameter: d,
        grain_volume: vol,
        grain_mass: mass,
        container_radius: rc,
        container_height: hc,
    })
}

/// Resolves `[material]`: restitutions and friction coefficients (dimensionless) of the grain,
/// wall and projectile surfaces, from the keys, the parameter set and the surface defaults.
fn materials(mm: &MaterialSpec) -> Result<Surfaces, String> {
    let ps =
        match mm.preset.as_deref() {
            None => None,
            Some(n) => Some(presets::parameter_set(n).ok_or_else(|| {
                format!("material.preset: unknown parameter set {n:?}; known: PS1, PS2, PS3, PS4, PS5")
            })?),
        };
    let mu_s = mm.mu_s.or(ps.map(|p| p.mu_s)).ok_or("material.mu_s is missing (and no material.preset)")?;
    let eps_n = mm.eps_n.or(ps.map(|p| p.eps_n)).ok_or("material.eps_n is missing (and no material.preset)")?;
    let eps_t = mm.eps_t.or(ps.map(|p| p.eps_t)).ok_or("material.eps_t is missing (and no material.preset)")?;
    let mu_r = mm.mu_r.unwrap_or(0.0);
    let mu_t = mm.mu_t.unwrap_or(0.0);
    restitution("material.eps_n", eps_n)?;
    restitution("material.eps_t", eps_t)?;
    friction("material.mu_s", mu_s)?;
    friction("material.mu_r", mu_r)?;
    friction("material.mu_t", mu_t)?;
    let surface = |s: &SurfaceSpec, key: &str| -> Result<Surface, String> {
        let v = [
            s.eps_n.unwrap_or(0.5),
            s.eps_t.unwrap_or(1.0),
            s.mu_s.unwrap_or(mu_s),
            s.mu_r.unwrap_or(mu_r),
            s.mu_t.unwrap_or(mu_t),
        ];
        restitution(&format!("material.{key}.eps_n"), v[0])?;
        restitution(&format!("material.{key}.eps_t"), v[1])?;
        friction(&format!("material.{key}.mu_s"), v[2])?;
        friction(&format!("material.{key}.mu_r"), v[3])?;
        friction(&format!("material.{key}.mu_t"), v[4])?;
        Ok(v)
    };
    let wall = surface(&mm.wall, "wall")?;
    let projectile = surface(&mm.projectile, "projectile")?;
    Ok(Surfaces { grain: [eps_n, eps_t, mu_s, mu_r, mu_t], wall, projectile })
}

/// Resolves `[contact]`: k_n and k_t (N/m), the pair materials, the shortest contact and the
/// time step (s), the Verlet skin (m) and the contact switches; `speed` is the impact speed
/// (m/s) and `gravity` the case's (m/s²), both for the stiffness utility.
fn stiffness(c: &ContactSpec, speed: f64, gravity: f64, bed: &Bed, s: &Surfaces) -> Result<Stiffness, String> {
    let (d, mass, hc) = (bed.grain_diameter, bed.grain_mass, bed.container_height);
    let (kn, kn_origin) = match c.kn {
        Some(k) => {
            positive("contact.kn", k, "N/m", false)?;
            (k, "given in the case file".to_string())
        }
        None => {
            let v_max = c.v_max.unwrap_or(speed);
            let f_ov = c.max_overlap.unwrap_or(0.0152);
            positive("contact.v_max", v_max, "m/s", false)?;
            positive("contact.max_overlap", f_ov, "", false)?;
            let r = stiffness_utility(&StiffnessInput {
                mass,
                radius: d / 2.0,
                v_max,
                overlap: f_ov,
                steps_per_contact: 30.0,
                gravity,
                height: hc,
                packing: 0.62,
            });
            (
                r.kn,
                format!(
                    "stiffness utility: m = {mass:e} kg, R = {} m, v_max = {v_max} m/s, max overlap {f_ov}",
                    d / 2.0
                ),
            )
        }
    };
    let kt_ratio = c.kt_over_kn.unwrap_or(2.0 / 7.0);
    positive("contact.kt_over_kn", kt_ratio, "", true)?;
    let kt = kt_ratio * kn;
    let mat = |v: Surface| PairMaterial { kn, kt, eps_n: v[0], eps_t: v[1], mu_s: v[2], mu_r: v[3], mu_t: v[4] };
    let materials = Materials { grain: mat(s.grain), wall: mat(s.wall), projectile: mat(s.projectile) };
    // Shortest contact: grain–grain with μ = m/2 (grain–wall has μ = m, longer).
    let tau_min = [
        Oscillator::from_restitution(kn, mass / 2.0, s.grain[0]).duration(),
        Oscillator::from_restitution(kn, mass, s.wall[0]).duration(),
        Oscillator::from_restitution(kn, mass, s.projectile[0]).duration(),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min);
    let steps = c.steps_per_contact.unwrap_or(50.0);
    if !(steps.is_finite() && steps >= 10.0) {
        return Err(format!("contact.steps_per_contact must be at least 10 (S12 §2.6), got {steps}"));
    }
    let h = c.time_step.unwrap_or(tau_min / steps);
    positive("contact.time_step", h, "s", false)?;
    if h > tau_min / 10.0 {
        return Err(format!(
            "contact.time_step {h:e} s is too large for the stiffness: the shortest contact lasts {tau_min:.4e} s (k_n = {kn:e} N/m, grain mass {mass:e} kg), so the time step must be at most {:.4e} s (10 steps per contact)",
            tau_min / 10.0
        ));
    }
    let skin = c.skin.unwrap_or(0.05 * d);
    positive("contact.skin", skin, "m", false)?;
    let options = ContactOptions {
        slip_rule: c.slip_rule.unwrap_or_default(),
        spring_frame: Default::default(),
        facet_point: Default::default(),
        clip_tensile: c.clip_tensile.unwrap_or(false),
        rolling_lever: c.rolling_lever.unwrap_or_default(),
        roll_delay_steps: if c.roll_delay.unwrap_or(false) { (tau_min / h).ceil() as u32 } else { 0 },
    };
    Ok(Stiffness { kn, kt, kn_origin, materials, tau_min, h, skin, options })
}

/// Resolves `[projectile]`: wall parts and footprint radius (m), mass (kg), centre of mass (m),
/// inertia (kg m²) and reduced-mass convention, checked to fit a container of radius `rc` (m).
fn projectile(p: &ProjectileSpec, rc: f64) -> Result<ProjectileSetup, String> {
    let preset = match p.preset.as_deref() {
        None => None,
        Some(n) => Some(presets::projectile(n).ok_or_else(|| {
            format!("projectile.preset: unknown projectile {n:?}; known: {}", presets::PROJECTILES.join(", "))
        })?),
    };
    if preset.is_none() && p.parts.is_none() {
        return Err("projectile: give a preset or parts".into());
    }
    let parts: Vec<crate::engine::Shape> = match &p.parts {
        Some(parts) => {
            if parts.is_empty() {
                return Err("projectile.parts must not be empty".into());
            }
            let mut out = Vec::new();
            for (k, s) in parts.iter().enumerate() {
                s.validate().map_err(|e| format!("projectile.parts[{k}]: {e}"))?;
                out.push(s.normalized());
            }
            out
        }
        None => preset.as_ref().map(|x| x.parts.clone()).unwrap_or_default(),
    };
    let pmass = p.mass.or(preset.as_ref().map(|x| x.mass)).ok_or("projectile.mass is missing (custom projectile)")?;
    positive("projectile.mass", pmass, "kg", false)?;
    // Horizontal extent of the projectile about its track (m).
    let footprint = parts
        .iter()
        .flat_map(|s| [DVec3::X, DVec3::NEG_X, DVec3::Y, DVec3::NEG_Y].map(|d| s.support(d)))
        .fold(0.0, f64::max);
    let sphere_radius = if p.parts.is_some() { None } else { preset.as_ref().and_then(|x| x.sphere_radius) };
    if p.model == ProjectileModel::FreeSphere && sphere_radius.is_none() {
        return Err("projectile.model = \"free_sphere\" needs a sphere preset (sphere15)".into());
    }
    let com_height = p.com_height.or(preset.as_ref().map(|x| x.com_height)).unwrap_or(0.0);
    let inertia = match p.inertia {
        Some(i) => {
            for (k, v) in i.iter().enumerate() {
                positive(&format!("projectile.inertia[{k}]"), *v, "kg m²", false)?;
            }
            DVec3::from_array(i)
        }
        None => match (&preset, p.model) {
            (Some(x), _) if p.parts.is_none() => x.inertia * (pmass / x.mass),
            (_, ProjectileModel::SixDof) => {
                return Err("projectile.inertia is required for a custom 6-DOF projectile".into());
            }
            _ => DVec3::ONE,
        },
    };
    let reduced_mass = p.reduced_mass.unwrap_or(match p.model {
        ProjectileModel::FreeSphere => ReducedMass::True,
        _ => ReducedMass::Grain,
    });
    if footprint >= rc {
        return Err(format!(
            "projectile ({}, radius {:.4} m) is wider than the container (radius {rc} m)",
            p.preset.as_deref().unwrap_or("custom"),
            footprint
        ));
    }
    Ok(ProjectileSetup {
        name: if p.parts.is_some() {
            "custom".into()
        } else {
            preset.as_ref().map(|x| x.name.to_string()).unwrap_or_default()
        },
        model: p.model,
        parts,
        sphere_radius,
        radius: footprint,
        mass: pmass,
        com_height,
        inertia,
        reduced_mass,
    })
}

/// Resolves `contact.wall_mesh`, checking that `"facets"` can mesh the projectile's parts.
fn wall_mesh(c: &ContactSpec, projectile: &ProjectileSetup) -> Result<WallMesh, String> {
    let wall_mesh = c.wall_mesh.unwrap_or_default();
    // The sphere presets stay one sphere, as in the mesh codes (one large particle).
    if wall_mesh == WallMesh::Facets && !projectile.is_sphere() {
        projectile
            .facets(crate::engine::walls::mesh::PROJECTILE_SEGMENTS)
            .map_err(|e| format!("contact.wall_mesh = \"facets\": {e}"))?;
    }
    Ok(wall_mesh)
}

/// Resolves `[impact]` (all but the speed): impact point (m), start gap (m) and tip height (m),
/// checked so a projectile of `footprint` radius (m) lands inside the container radius `rc` (m).
fn impact(i: &ImpactSpec, footprint: f64, rc: f64) -> Result<Impact, String> {
    let point = match (i.point, i.scatter_point) {
        (Some(_), Some(_)) => return Err("impact: give point or scatter_point, not both".into()),
        (Some(pt), None) => pt,
        (None, Some(k)) => {
            if k > 8 {
                return Err(format!("impact.scatter_point must be 0–8, got {k}"));
            }
            presets::scatter_point(k)
        }
        (None, None) => presets::PRIMARY_POINT,
    };
    let r_pt = (point[0] * point[0] + point[1] * point[1]).sqrt();
    if !(r_pt.is_finite() && r_pt + footprint < rc) {
        return Err(format!(
            "impact.point ({}, {}) m is outside the container: the projectile (radius {:.4} m) must land inside radius {rc} m",
            point[0], point[1], footprint
        ));
    }
    let start_gap = i.start_gap.unwrap_or(5e-4);
    positive("impact.start_gap", start_gap, "m", true)?;
    let tip_height = i.tip_height;
    if let Some(z) = tip_height {
        if i.start_gap.is_some() {
            return Err("impact.tip_height and impact.start_gap both set: give one".to_string());
        }
        positive("impact.tip_height", z, "m", false)?;
    }
    Ok(Impact { point, start_gap, tip_height })
}

/// Default wake speed over sleep speed (dimensionless). On the CI cone, sleeping at 1e-4 m/s
/// gained 1.35× with 10 times the sleep speed and 1.7–1.9× with 100 times, about half the bed
/// then asleep (docs/performance.md, "Levers tried").
pub const WAKE_FACTOR: f64 = 100.0;

/// Resolves `[run]`: times (s), rest and sleep speeds (m/s), ballistic height (grain diameters)
/// and stop rule, with the intervals checked against the time step `h` (s).
fn run(r: &RunSpec, h: f64) -> Result<RunControl, String> {
    let max_time = r.max_time.unwrap_or(1.0);
    positive("run.max_time", max_time, "s", false)?;
    let series_interval = r.series_interval.unwrap_or(1e-4);
    positive("run.series_interval", series_interval, "s", false)?;
    if series_interval < h {
        return Err(format!("run.series_interval {series_interval:e} s is shorter than the time step {h:e} s"));
    }
    let snapshot_times = r.snapshot_times.clone().unwrap_or_default();
    for t in &snapshot_times {
        if !(t.is_finite() && *t >= 0.0 && *t <= max_time) {
            return Err(format!("run.snapshot_times: {t} s is outside [0, run.max_time = {max_time} s]"));
        }
    }
    let rest_speed = r.rest_speed.unwrap_or(1e-5);
    positive("run.rest_speed", rest_speed, "m/s", false)?;
    let ballistic_height = r.ballistic_height.unwrap_or(3.0);
    positive("run.ballistic_height", ballistic_height, "", true)?;
    let min_time = r.min_time.unwrap_or(0.02);
    positive("run.min_time", min_time, "s", true)?;
    let sleep_speed = r.sleep_speed.unwrap_or(0.0);
    positive("run.sleep_speed", sleep_speed, "m/s", true)?;
    let sleep_time = if sleep_speed > 0.0 { r.sleep_time.unwrap_or(1e-3) } else { 0.0 };
    if sleep_speed > 0.0 {
        positive("run.sleep_time", sleep_time, "s", false)?;
        if sleep_time < h {
            return Err(format!("run.sleep_time {sleep_time:e} s is shorter than the time step {h:e} s"));
        }
    } else if r.sleep_time.is_some() {
        return Err("run.sleep_time is set but run.sleep_speed is not (sleeping is off)".into());
    }
    let wake_speed = match r.wake_speed {
        None if sleep_speed > 0.0 => WAKE_FACTOR * sleep_speed,
        None => 0.0,
        Some(_) if sleep_speed == 0.0 => {
            return Err("run.wake_speed is set but run.sleep_speed is not (sleeping is off)".into());
        }
        Some(w) if !(w.is_finite() && w >= sleep_speed) => {
            return Err(format!("run.wake_speed {w:e} m/s must be at least run.sleep_speed {sleep_speed:e} m/s"));
        }
        Some(w) => w,
    };
    let stop_rule = r.stop_rule.unwrap_or_default();
    let reach_window = match (stop_rule, r.reach_window) {
        (StopRule::Reach, w) => {
            let w = w.unwrap_or(0.01);
            positive("run.reach_window", w, "s", false)?;
            if w < series_interval {
                return Err(format!(
                    "run.reach_window {w:e} s is shorter than run.series_interval {series_interval:e} s (the envelopes are taken over series samples)"
                ));
            }
            Some(w)
        }
        (_, Some(_)) => return Err("run.reach_window is set but run.stop_rule is not \"reach\"".into()),
        (_, None) => None,
    };
    Ok(RunControl {
        max_time,
        series_interval,
        snapshot_times,
        rest_speed,
        ballistic_height,
        min_time,
        sleep_speed,
        sleep_time,
        wake_speed,
        stop_rule,
        reach_window,
    })
}

/// Resolves the bed recipe from `[bed.preparation]` and the resolved bed: preparation stiffness
/// (N/m), friction and restitution, lattice and funnel (grain diameters, m), shaking (m, Hz),
/// settling (J, s), with the impact's k_n (N/m) and the preparation gravity (m/s², at least 9.81).
fn bed_recipe(b: &BedSpec, bed: &Bed, kn: f64, gravity: f64) -> Result<BedRecipe, String> {
    let (d, rc, hc) = (bed.grain_diameter, bed.container_radius, bed.container_height);
    let pp = &b.preparation;
    let bp = bed.preset.as_ref();
    let get = |v: Option<f64>, p: Option<f64>, d: f64| v.or(p).unwrap_or(d);
    let n_default = (1.15 * 0.62 * PI * rc * rc * hc / bed.grain_volume).ceil() as usize;
    let recipe = BedRecipe {
        preset: b.preset.clone(),
        procedure: crate::bed::prepare::PROCEDURE_VERSION,
        grain_diameter: d,
        grain_mass: bed.grain_mass,
        container_radius: rc,
        container_height: hc,
        n_poured: pp.n_poured.or(bp.and_then(|b| b.n_poured)).unwrap_or(n_default),
        prep_kn: get(pp.kn, bp.map(|b| b.prep_kn), 5e4),
        prep_mu_s: get(pp.mu_s, None, 0.1),
        prep_eps_n: get(pp.eps_n, None, 0.5),
        prep_mu_r: get(pp.mu_r, None, 0.0),
        final_kn: kn,
        lattice_spacing: get(pp.lattice_spacing, None, 1.1),
        jitter: get(pp.jitter, None, 0.04),
        seed: pp.seed.unwrap_or(1),
        funnel_outlet_radius: get(pp.funnel_outlet_radius, None, 0.8 * rc),
        shake_amplitude: get(pp.shake_amplitude, None, 0.2 * d),
        shake_frequency: get(pp.shake_frequency, None, 20.0),
        shake_cycles: pp.shake_cycles.unwrap_or(10),
        settle_ke_per_grain: get(pp.settle_ke_per_grain, None, 1e-10),
        max_stage_time: get(pp.max_stage_time, None, 3.0),
        gravity: gravity.max(9.81),
    };
    positive("bed.preparation.kn", recipe.prep_kn, "N/m", false)?;
    restitution("bed.preparation.eps_n", recipe.prep_eps_n)?;
    friction("bed.preparation.mu_s", recipe.prep_mu_s)?;
    friction("bed.preparation.mu_r", recipe.prep_mu_r)?;
    if recipe.lattice_spacing <= 1.0 {
        return Err(format!(
            "bed.preparation.lattice_spacing must exceed 1 grain diameter, got {}",
            recipe.lattice_spacing
        ));
    }
    positive("bed.preparation.jitter", recipe.jitter, "", true)?;
    if 2.0 * recipe.jitter >= recipe.lattice_spacing - 1.0 {
        return Err(format!(
            "bed.preparation.jitter {} is too large for lattice_spacing {}: grains would overlap",
            recipe.jitter, recipe.lattice_spacing
        ));
    }
    if recipe.n_poured == 0 {
        return Err("bed.preparation.n_poured must be positive".into());
    }
    positive("bed.preparation.funnel_outlet_radius", recipe.funnel_outlet_radius, "m", false)?;
    if recipe.funnel_outlet_radius > rc || recipe.funnel_outlet_radius < 1.5 * d {
        return Err(format!(
            "bed.preparation.funnel_outlet_radius {} m must lie between 1.5 grain diameters ({} m) and the container radius ({rc} m)",
            recipe.funnel_outlet_radius,
            1.5 * d
        ));
    }
    positive("bed.preparation.shake_amplitude", recipe.shake_amplitude, "m", true)?;
    positive("bed.preparation.shake_frequency", recipe.shake_frequency, "Hz", false)?;
    positive("bed.preparation.settle_ke_per_grain", recipe.settle_ke_per_grain, "J", false)?;
    positive("bed.preparation.max_stage_time", recipe.max_stage_time, "s", false)?;
    Ok(recipe)
}

/// Defaults of a named bed preset.
struct BedPreset {
    grain_diameter: f64,
    grain_mass: f64,
    container_radius: f64,
    container_height: f64,
    prep_kn: f64,
    n_poured: Option<usize>,
}

/// The defaults (SI) of bed preset `name`, or None for an unknown name.
fn bed_preset(name: &str) -> Option<BedPreset> {
    Some(match name {
        // S14 §2.2: 200 mm × 150 mm container, 5 mm beads of 0.163 g (≈45,000 at 62 %).
        "paper-5mm" => BedPreset {
            grain_diameter: 5e-3,
            grain_mass: 0.163e-3,
            container_radius: 0.1,
            container_height: 0.15,
            prep_kn: 5e4,
            n_poured: None,
        },
        // 3 mm beads of 0.0353 g (≈2.1e5 at 63 %). Prepared with k_n scaled by the grain mass
        // from the 5-mm bed's 5e4 N/m (5e4 × 0.0353/0.163 ≈ 1.1e4), so that both soft
        // preparations run at the same time step and the same overlap per unit speed
        // (v √(m/k_n)); at 5e4 N/m the 237,667-grain preparation would take 2.15× the steps.
        "paper-3mm" => BedPreset {
            grain_diameter: 3e-3,
            grain_mass: 0.0353e-3,
            container_radius: 0.1,
            container_height: 0.15,
            prep_kn: 1.1e4,
            n_poured: None,
        },
        // Small CI bed: 80 mm × 100 mm container, ≈4,700 5-mm beads.
        "ci-5mm" => BedPreset {
            grain_diameter: 5e-3,
            grain_mass: 0.163e-3,
            container_radius: 0.04,
            container_height: 0.1,
            prep_kn: 5e4,
            n_poured: None,
        },
        _ => return None,
    })
}

/// Err naming `key`, the value and its `unit` unless `v` is finite and positive (or zero with
/// `allow_zero`).
fn positive(key: &str, v: f64, unit: &str, allow_zero: bool) -> Result<(), String> {
    let ok = v.is_finite() && if allow_zero { v >= 0.0 } else { v > 0.0 };
    if ok {
        Ok(())
    } else {
        let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        let what = if allow_zero { "must be zero or positive" } else { "must be positive" };
        Err(format!("{key} {what}, got {v}{unit}"))
    }
}

/// Err naming `key` and the value unless the restitution coefficient `v` lies in (0, 1].
fn restitution(key: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v > 0.0 && v <= 1.0 { Ok(()) } else { Err(format!("{key} must be in (0, 1], got {v}")) }
}

/// Err naming `key` and the value unless the friction coefficient `v` is finite and ≥ 0.
fn friction(key: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v >= 0.0 { Ok(()) } else { Err(format!("{key} must be zero or positive, got {v}")) }
}
