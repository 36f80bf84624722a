//! Case files: schema ([`schema`]), named presets ([`presets`]), resolution into a [`Case`] with
//! every derived constant computed (k_n from the stiffness utility, k_t, damping per pair, time
//! step), validation with clear messages ([`CaseError`]), and suites that expand a matrix of cases
//! ([`suite`]).

mod engine;
pub mod presets;
pub mod schema;
mod setup;
pub mod suite;

pub use crate::bed::BedRecipe;
use crate::engine::{ContactOptions, FacetPoint, PairMaterial, ReducedMass, SpringFrame};
use crate::model::{Oscillator, StiffnessInput, stiffness_utility};
use crate::provenance::sha256_hex;
pub use engine::{Conventions, Engine};
use glam::DVec3;
pub use schema::{CaseFile, ProjectileModel};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// Why a case could not be loaded. Every message names the offending key and value.
#[derive(Debug, thiserror::Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("cannot read case file {path}")]
    Io {
        /// Path given.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
    /// TOML syntax, unknown key, missing key or wrong type.
    #[error("{path}: {message}")]
    Parse {
        /// Path of the file.
        path: PathBuf,
        /// The parser's message (line, column, key).
        message: String,
    },
    /// A value outside its allowed range or an inconsistent combination.
    #[error("{path}: {message}")]
    Invalid {
        /// Path of the file.
        path: PathBuf,
        /// What is wrong, with the value and its unit.
        message: String,
    },
}

/// Contact materials of the three surfaces grains touch.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Materials {
    /// Grain–grain.
    pub grain: PairMaterial,
    /// Grain–container (side and floor).
    pub wall: PairMaterial,
    /// Grain–projectile.
    pub projectile: PairMaterial,
}

/// The resolved projectile.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProjectileSetup {
    /// Preset name, or "custom".
    pub name: String,
    /// Motion model.
    pub model: ProjectileModel,
    /// Wall parts in the body frame with the tip at the origin (m).
    pub parts: Vec<crate::engine::Shape>,
    /// Radius if it is a sphere (m).
    pub sphere_radius: Option<f64>,
    /// Outer radius of its footprint (m).
    pub radius: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass above the tip (m).
    pub com_height: f64,
    /// Principal moments of inertia about the centre of mass (kg m²).
    pub inertia: DVec3,
    /// Reduced mass convention of grain–projectile contacts.
    pub reduced_mass: ReducedMass,
}

impl ProjectileSetup {
    /// True for the sphere presets, which every engine can run as one sphere (the mesh codes as
    /// one large particle).
    pub fn is_sphere(&self) -> bool {
        self.sphere_radius.is_some()
    }

    /// The wall parts as triangles (body frame, m) with `segments` around curved edges: the
    /// decks' STL mesh and the native `contact.wall_mesh = "facets"`. Err names a part without
    /// a mesh (a plane, a custom shell).
    pub fn facets(&self, segments: usize) -> Result<Vec<crate::engine::walls::mesh::Facet>, String> {
        let mut out = Vec::new();
        for (k, s) in self.parts.iter().enumerate() {
            let t = crate::engine::walls::mesh::shape_triangles(s, segments)
                .map_err(|e| format!("projectile part {k}: {e}"))?;
            out.extend(t);
        }
        Ok(out)
    }
}

/// Run control, resolved.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunControl {
    /// Longest simulated time (s).
    pub max_time: f64,
    /// Series interval (s).
    pub series_interval: f64,
    /// Snapshot times (s).
    pub snapshot_times: Vec<f64>,
    /// Rest speed (m/s).
    pub rest_speed: f64,
    /// Ballistic height above the rim (grain diameters).
    pub ballistic_height: f64,
    /// Earliest time the rest test may stop the run (s).
    pub min_time: f64,
    /// Sleep speed (m/s); 0 = sleeping off (then left out of the case hash).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub sleep_speed: f64,
    /// Time below the sleep speed before a grain sleeps (s); only used with sleeping on.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub sleep_time: f64,
    /// When a grain near the rim counts as decided (left out of the case hash when `rest`).
    #[serde(default, skip_serializing_if = "StopRule::is_rest")]
    pub stop_rule: StopRule,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// When a grain within `ballistic_height` diameters of the rim height counts as decided.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopRule {
    /// Slower than `run.rest_speed` (the paper's rest test).
    #[default]
    Rest,
    /// Below the rim and unable to rise to it on its own kinetic energy, ½|v|² < g (H − z), or
    /// else slower than `run.rest_speed`.
    Energy,
}

impl StopRule {
    fn is_rest(&self) -> bool {
        *self == StopRule::Rest
    }
}

/// How the native engine represents the container's side wall and the projectile's wall parts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WallMesh {
    /// The exact primitives (cylinder, cone, disk, …), one contact per primitive (pkdgrav).
    #[default]
    Exact,
    /// The triangle meshes the decks give LIGGGHTS and YADE (side wall a 128-sided prism, curved
    /// projectile edges 64 segments), one contact per facet, as those codes do: a grain on an
    /// edge or at a vertex touches every facet that shares it. A sphere preset stays a sphere
    /// (both codes run it as one large particle). For comparison with the mesh codes.
    Facets,
}

impl WallMesh {
    fn is_exact(&self) -> bool {
        *self == WallMesh::Exact
    }
}

/// How the native engine sets each pair's tangential stiffness k_t.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KtConvention {
    /// k_t = `contact.kt_over_kn` · k_n for every pair (pkdgrav; LIGGGHTS' `hooke/stiffness`).
    #[default]
    Ratio,
    /// YADE's ViscElMat: k_s = (2/7) M (π² + ln² e_t) / t_c², tied to the (t_c, e_n, e_t) the deck
    /// solves from the case's k_n, C_n and C_t with YADE's reduced mass M (+6.4 % for PS2
    /// grain–grain, −9.3 % for the ε_n = 0.5 walls). The dashpots stay the case's. For comparison
    /// with YADE.
    Yade,
}

impl KtConvention {
    fn is_ratio(&self) -> bool {
        *self == KtConvention::Ratio
    }
}

/// A fully resolved case: every constant an engine needs, in SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// Case name.
    pub name: String,
    /// Description.
    pub description: String,
    /// Bed recipe (its hash keys the cached bed).
    pub bed: BedRecipe,
    /// Contact materials.
    pub materials: Materials,
    /// Normal stiffness (N/m) for every pair.
    pub kn: f64,
    /// Tangential stiffness (N/m) for every pair.
    pub kt: f64,
    /// How k_n was chosen, for the provenance.
    pub kn_origin: String,
    /// Time step (s).
    pub h: f64,
    /// Shortest contact duration in the system (s), the basis of h.
    pub tau_min: f64,
    /// Verlet skin (m).
    pub skin: f64,
    /// Contact-model switches.
    pub options: ContactOptions,
    /// Exact walls or the mesh codes' facets (native engine; left out of the hash when exact).
    #[serde(default, skip_serializing_if = "WallMesh::is_exact")]
    pub wall_mesh: WallMesh,
    /// Tangential stiffness per pair (native engine; left out of the hash when `ratio`).
    #[serde(default, skip_serializing_if = "KtConvention::is_ratio")]
    pub kt_convention: KtConvention,
    /// How the native engine's tangential spring follows the contact frame (left out of the
    /// hash when `pkdgrav`). Kept here rather than in `options`, whose checkpoint layout is fixed;
    /// [`Case::contact_options`] combines the two.
    #[serde(default, skip_serializing_if = "SpringFrame::is_pkdgrav")]
    pub spring_frame: SpringFrame,
    /// Where the native engine puts a grain–facet contact's point (left out of the hash when
    /// `surface`); combined with `options` by [`Case::contact_options`], as `spring_frame`.
    #[serde(default, skip_serializing_if = "FacetPoint::is_surface")]
    pub facet_point: FacetPoint,
    /// Projectile.
    pub projectile: ProjectileSetup,
    /// Impact speed, downward (m/s).
    pub impact_speed: f64,
    /// Impact point (x, y) (m).
    pub impact_point: [f64; 2],
    /// Initial gap between tip and bed (m).
    pub start_gap: f64,
    /// Initial height of the tip above the floor (m), overriding `start_gap` (restarts from a
    /// saved state). Left out of the hash when unset.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_height: Option<f64>,
    /// Gravity magnitude, pointing −z (m/s²).
    pub gravity: f64,
    /// Run control.
    pub run: RunControl,
}

impl Case {
    /// Reads, parses, resolves and validates a case file.
    pub fn from_file(path: &Path) -> Result<Case, CaseError> {
        let text = std::fs::read_to_string(path).map_err(|e| CaseError::Io { path: path.to_path_buf(), source: e })?;
        Case::from_toml(&text, path)
    }

    /// Parses and resolves case text; `path` is used in messages.
    pub fn from_toml(text: &str, path: &Path) -> Result<Case, CaseError> {
        let file: CaseFile = toml::from_str(text)
            .map_err(|e| CaseError::Parse { path: path.to_path_buf(), message: toml_message(text, &e) })?;
        Case::resolve(file).map_err(|message| CaseError::Invalid { path: path.to_path_buf(), message })
    }

    /// Hash of the resolved case (SHA-256 of its canonical JSON).
    pub fn hash(&self) -> String {
        sha256_hex(serde_json::to_vec(self).expect("case serialises"))
    }

    /// The contact switches the native engine runs this case with: `options` plus the spring
    /// frame and the facet contact point.
    pub fn contact_options(&self) -> ContactOptions {
        ContactOptions { spring_frame: self.spring_frame, facet_point: self.facet_point, ..self.options }
    }

    /// Resolves presets and defaults and validates every value.
    pub fn resolve(f: CaseFile) -> Result<Case, String> {
        if f.version != 1 {
            return Err(format!("version must be 1, got {}", f.version));
        }
        if f.name.is_empty() || !f.name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)) {
            return Err(format!(
                "name must be non-empty and use only letters, digits, '-', '_' or '.', got {:?}",
                f.name
            ));
        }
        positive("gravity", f.gravity, "m/s²", true)?;

        // Impact speed first: the stiffness utility needs it.
        let speed = f.impact.speed.unwrap_or(11.0);
        positive("impact.speed", speed, "m/s", false)?;

        // ---- bed
        let bed_preset = match f.bed.preset.as_deref() {
            None => None,
            Some(name) => Some(bed_preset(name).ok_or_else(|| {
                format!("bed.preset: unknown preset {name:?}; known presets: paper-5mm, paper-3mm, ci-5mm")
            })?),
        };
        let pick = |v: Option<f64>, p: Option<f64>, key: &str| -> Result<f64, String> {
            v.or(p).ok_or_else(|| format!("bed.{key} is missing (and no bed.preset gives it)"))
        };
        let d = pick(f.bed.grain_diameter, bed_preset.as_ref().map(|b| b.grain_diameter), "grain_diameter")?;
        positive("bed.grain_diameter", d, "m", false)?;
        let vol = PI / 6.0 * d.powi(3);
        let mass = match (f.bed.grain_mass, f.bed.grain_density) {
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
        let rc = pick(f.bed.container_radius, bed_preset.as_ref().map(|b| b.container_radius), "container_radius")?;
        positive("bed.container_radius", rc, "m", false)?;
        let hc = pick(f.bed.container_height, bed_preset.as_ref().map(|b| b.container_height), "container_height")?;
        positive("bed.container_height", hc, "m", false)?;
        if rc < 2.0 * d || hc < 2.0 * d {
            return Err(format!(
                "bed: the container ({rc} m radius, {hc} m high) must be at least two grain diameters ({d} m) in each dimension"
            ));
        }

        // ---- materials
        let ps = match f.material.preset.as_deref() {
            None => None,
            Some(n) => Some(presets::parameter_set(n).ok_or_else(|| {
                format!("material.preset: unknown parameter set {n:?}; known: PS1, PS2, PS3, PS4, PS5")
            })?),
        };
        let mm = &f.material;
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
        let surface = |s: &schema::SurfaceSpec, key: &str| -> Result<[f64; 5], String> {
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
        let sw = surface(&mm.wall, "wall")?;
        let sp = surface(&mm.projectile, "projectile")?;

        // ---- stiffness and time step
        let c = &f.contact;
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
                    gravity: f.gravity,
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
        let mat = |v: [f64; 5]| PairMaterial { kn, kt, eps_n: v[0], eps_t: v[1], mu_s: v[2], mu_r: v[3], mu_t: v[4] };
        let materials = Materials {
            grain: PairMaterial { kn, kt, eps_n, eps_t, mu_s, mu_r, mu_t },
            wall: mat(sw),
            projectile: mat(sp),
        };
        // Shortest contact: grain–grain with μ = m/2 (grain–wall has μ = m, longer).
        let tau_min = [
            Oscillator::from_restitution(kn, mass / 2.0, eps_n).duration(),
            Oscillator::from_restitution(kn, mass, sw[0]).duration(),
            Oscillator::from_restitution(kn, mass, sp[0]).duration(),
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

        // ---- projectile
        let p = &f.projectile;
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
        let pmass =
            p.mass.or(preset.as_ref().map(|x| x.mass)).ok_or("projectile.mass is missing (custom projectile)")?;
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
        let projectile = ProjectileSetup {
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
        };
        let wall_mesh = f.contact.wall_mesh.unwrap_or_default();
        // The sphere presets stay one sphere, as in the mesh codes (one large particle).
        if wall_mesh == WallMesh::Facets && !projectile.is_sphere() {
            projectile
                .facets(crate::engine::walls::mesh::PROJECTILE_SEGMENTS)
                .map_err(|e| format!("contact.wall_mesh = \"facets\": {e}"))?;
        }

        // ---- impact
        let point = match (f.impact.point, f.impact.scatter_point) {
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
        let start_gap = f.impact.start_gap.unwrap_or(5e-4);
        positive("impact.start_gap", start_gap, "m", true)?;
        let tip_height = f.impact.tip_height;
        if let Some(z) = tip_height {
            if f.impact.start_gap.is_some() {
                return Err("impact.tip_height and impact.start_gap both set: give one".to_string());
            }
            positive("impact.tip_height", z, "m", false)?;
        }

        // ---- run
        let r = &f.run;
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

        // ---- bed recipe
        let pp = &f.bed.preparation;
        let bp = bed_preset.as_ref();
        let get = |v: Option<f64>, p: Option<f64>, d: f64| v.or(p).unwrap_or(d);
        let n_default = (1.15 * 0.62 * PI * rc * rc * hc / vol).ceil() as usize;
        let recipe = BedRecipe {
            preset: f.bed.preset.clone(),
            procedure: crate::bed::prepare::PROCEDURE_VERSION,
            grain_diameter: d,
            grain_mass: mass,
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
            gravity: f.gravity.max(9.81),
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

        let case = Case {
            name: f.name,
            description: f.description,
            bed: recipe,
            materials,
            kn,
            kt,
            kn_origin,
            h,
            tau_min,
            skin,
            options,
            wall_mesh,
            kt_convention: f.contact.kt_convention.unwrap_or_default(),
            spring_frame: f.contact.spring_frame.unwrap_or_default(),
            facet_point: f.contact.facet_point.unwrap_or_default(),
            projectile,
            impact_speed: speed,
            impact_point: point,
            start_gap,
            tip_height,
            gravity: f.gravity,
            run: RunControl {
                max_time,
                series_interval,
                snapshot_times,
                rest_speed,
                ballistic_height,
                min_time,
                sleep_speed,
                sleep_time,
                stop_rule: r.stop_rule.unwrap_or_default(),
            },
        };
        if case.kt_convention == KtConvention::Yade {
            case.yade_kt().map_err(|e| format!("contact.kt_convention = \"yade\": {e}"))?;
        }
        Ok(case)
    }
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

/// "line L, column C: message" for a TOML error in `text`.
pub(crate) fn toml_message(text: &str, e: &toml::de::Error) -> String {
    let msg = e.message().trim().to_string();
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            format!("line {line}, column {col}: {msg}")
        }
        None => msg,
    }
}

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

fn restitution(key: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v > 0.0 && v <= 1.0 { Ok(()) } else { Err(format!("{key} must be in (0, 1], got {v}")) }
}

fn friction(key: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v >= 0.0 { Ok(()) } else { Err(format!("{key} must be zero or positive, got {v}")) }
}

/// The body frame of a projectile puts the tip at the origin; this is the world position of the
/// tip for a given impact point and tip height (m).
pub fn tip_position(case: &Case, tip_z: f64) -> DVec3 {
    DVec3::new(case.impact_point[0], case.impact_point[1], tip_z)
}
