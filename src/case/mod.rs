//! Case files: schema ([`schema`]), named presets ([`presets`]), resolution into a [`Case`] with
//! every derived constant computed (k_n from the stiffness utility, k_t, damping per pair, time
//! step), validation with clear messages ([`CaseError`]), and suites that expand a matrix of cases
//! ([`suite`]).

mod engine;
pub mod presets;
mod resolve;
pub mod schema;
mod setup;
pub mod suite;

pub use crate::bed::BedRecipe;
use crate::engine::{ContactOptions, FacetPoint, PairMaterial, ReducedMass, SpringFrame};
use crate::provenance::sha256_hex;
pub use engine::{Conventions, Engine};
use glam::DVec3;
pub use schema::{CaseFile, ProjectileModel};
use serde::{Deserialize, Serialize};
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
    /// Speed of a contact's grain that wakes a sleeping grain (m/s); 0 with sleeping off (then
    /// left out of the case hash).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub wake_speed: f64,
    /// When a grain near the rim counts as decided (left out of the case hash when `rest`).
    #[serde(default, skip_serializing_if = "StopRule::is_rest")]
    pub stop_rule: StopRule,
    /// Window of the `reach` rule's speed envelopes (s); `None` unless the rule is `reach` (then
    /// left out of the case hash).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reach_window: Option<f64>,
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
    /// Every grain that started in the container, near the rim or not, is decided when it cannot
    /// change its fate: flying grains when they land, grains outside when they cannot rise to the
    /// rim, grains inside when twice the path they can still travel (ballistic range plus the
    /// extrapolated trend of their speed envelope over `run.reach_window`) is shorter than their
    /// distance to the rim crest; the projectile when it cannot move by a grain radius
    /// (`metrics::reach`).
    Reach,
}

impl StopRule {
    fn is_rest(&self) -> bool {
        *self == StopRule::Rest
    }

    /// The rule's name in case files (`rest`, `energy`, `reach`).
    pub fn name(self) -> &'static str {
        match self {
            StopRule::Rest => "rest",
            StopRule::Energy => "energy",
            StopRule::Reach => "reach",
        }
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

/// The body frame of a projectile puts the tip at the origin; this is the world position of the
/// tip for a given impact point and tip height (m).
pub fn tip_position(case: &Case, tip_z: f64) -> DVec3 {
    DVec3::new(case.impact_point[0], case.impact_point[1], tip_z)
}
