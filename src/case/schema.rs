//! The case file as written by users: TOML, `version = 1`, unknown keys rejected, SI units
//! stated on every field. [`super::Case::from_file`] resolves it into a [`super::Case`].

use crate::engine::walls::Shape;
use crate::engine::{FacetPoint, ReducedMass, RollingLever, SlipRule, SpringFrame};
use serde::{Deserialize, Serialize};

/// Top level of a case file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// Schema version; must be 1.
    pub version: u32,
    /// Case identifier (letters, digits, `-`, `_`, `.`), used for run directories.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Container and grains, and how the bed is prepared.
    pub bed: BedSpec,
    /// Grain–grain, grain–wall and grain–projectile friction and restitution.
    pub material: MaterialSpec,
    /// Spring constants, time step and contact-model switches.
    #[serde(default)]
    pub contact: ContactSpec,
    /// The projectile.
    pub projectile: ProjectileSpec,
    /// Impact conditions.
    #[serde(default)]
    pub impact: ImpactSpec,
    /// Gravitational acceleration, magnitude, pointing −z (m/s²). Default 9.81.
    #[serde(default = "default_gravity")]
    pub gravity: f64,
    /// Run control.
    #[serde(default)]
    pub run: RunSpec,
}

fn default_gravity() -> f64 {
    9.81
}

/// Bed: a preset (`paper-5mm`, `paper-3mm`, `ci-5mm`) and/or explicit values.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BedSpec {
    /// Preset name; explicit fields below override it.
    pub preset: Option<String>,
    /// Grain diameter (m).
    pub grain_diameter: Option<f64>,
    /// Grain mass (kg). Give this or `grain_density`.
    pub grain_mass: Option<f64>,
    /// Grain density (kg/m³). Give this or `grain_mass`.
    pub grain_density: Option<f64>,
    /// Inner radius of the cylindrical container (m).
    pub container_radius: Option<f64>,
    /// Height of the container rim above its floor at z = 0 (m).
    pub container_height: Option<f64>,
    /// Preparation recipe; fields not given come from the preset or the defaults.
    #[serde(default)]
    pub preparation: PreparationSpec,
}

/// How a bed is prepared (pour through a funnel → shake → trim at the rim → settle →
/// re-settle at the case's stiffness). Every field is part of the bed's recipe hash.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PreparationSpec {
    /// Number of grains poured (dimensionless). Default: 1.15 × the container volume at 62 %.
    pub n_poured: Option<usize>,
    /// Normal stiffness during pouring and shaking (N/m); softer than the impact's.
    pub kn: Option<f64>,
    /// Grain–grain and grain–wall static friction during preparation (dimensionless).
    pub mu_s: Option<f64>,
    /// Normal restitution during preparation, all pairs (dimensionless).
    pub eps_n: Option<f64>,
    /// Rolling friction during preparation (dimensionless).
    pub mu_r: Option<f64>,
    /// Lattice spacing of the initial arrays, in grain diameters (dimensionless, > 1).
    pub lattice_spacing: Option<f64>,
    /// Random jitter of lattice positions, in grain diameters (dimensionless).
    pub jitter: Option<f64>,
    /// Seed of the jitter (dimensionless).
    pub seed: Option<u64>,
    /// Radius of the funnel's outlet (m).
    pub funnel_outlet_radius: Option<f64>,
    /// Amplitude of the vertical shaking of the container (m); 0 disables shaking.
    pub shake_amplitude: Option<f64>,
    /// Frequency of the shaking (Hz).
    pub shake_frequency: Option<f64>,
    /// Number of shaking cycles (dimensionless).
    pub shake_cycles: Option<u32>,
    /// Settling ends when the mean translational kinetic energy per grain falls below this (J).
    pub settle_ke_per_grain: Option<f64>,
    /// Longest simulated time allowed for any one preparation stage (s).
    pub max_stage_time: Option<f64>,
}

/// Materials: a parameter set of S14 Table 1 and/or explicit values.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// `PS1` … `PS5`.
    pub preset: Option<String>,
    /// Grain–grain static friction μ_s ≥ 0 (dimensionless).
    pub mu_s: Option<f64>,
    /// Grain–grain normal restitution ε_n ∈ (0, 1] (dimensionless).
    pub eps_n: Option<f64>,
    /// Grain–grain tangential restitution parameter ε_t ∈ (0, 1] (dimensionless).
    pub eps_t: Option<f64>,
    /// Grain–grain rolling friction μ_r ≥ 0 (dimensionless). Default 0.
    pub mu_r: Option<f64>,
    /// Grain–grain twisting friction μ_t ≥ 0 (dimensionless). Default 0.
    pub mu_t: Option<f64>,
    /// Grain–container overrides (default ε_n = 0.5, ε_t = 1, frictions as grain–grain).
    #[serde(default)]
    pub wall: SurfaceSpec,
    /// Grain–projectile overrides (default ε_n = 0.5, ε_t = 1, frictions as grain–grain).
    #[serde(default)]
    pub projectile: SurfaceSpec,
}

/// Per-surface overrides of the grain material.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SurfaceSpec {
    /// Normal restitution ε_n ∈ (0, 1] (dimensionless).
    pub eps_n: Option<f64>,
    /// Tangential restitution parameter ε_t ∈ (0, 1] (dimensionless).
    pub eps_t: Option<f64>,
    /// Static friction μ_s ≥ 0 (dimensionless).
    pub mu_s: Option<f64>,
    /// Rolling friction μ_r ≥ 0 (dimensionless).
    pub mu_r: Option<f64>,
    /// Twisting friction μ_t ≥ 0 (dimensionless).
    pub mu_t: Option<f64>,
}

/// Contact constants and switches.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// Normal stiffness k_n (N/m). Default: the stiffness utility with `v_max` and `max_overlap`.
    pub kn: Option<f64>,
    /// Largest expected speed for the stiffness utility (m/s). Default: the impact speed.
    pub v_max: Option<f64>,
    /// Largest tolerated overlap for the stiffness utility, fraction of the grain radius
    /// (dimensionless). Default 0.0152, which reproduces the paper's 1.37e7 N/m (docs/model.md §7.1).
    pub max_overlap: Option<f64>,
    /// k_t / k_n (dimensionless). Default 2/7.
    pub kt_over_kn: Option<f64>,
    /// Time step (s). Default: the shortest contact duration / `steps_per_contact`.
    pub time_step: Option<f64>,
    /// Steps per shortest contact duration (dimensionless). Default 50 (S12 Eq. 39).
    pub steps_per_contact: Option<f64>,
    /// Verlet skin (m). Default 0.05 grain diameters.
    pub skin: Option<f64>,
    /// Slip rule: `pkdgrav` (default) or `truncate` (LIGGGHTS).
    pub slip_rule: Option<SlipRule>,
    /// How the tangential spring follows the contact frame: `pkdgrav` (default: turned with the
    /// mean spin and the normal, as YADE does) or `project` (LIGGGHTS 3.x: projected onto the
    /// new tangent plane).
    pub spring_frame: Option<SpringFrame>,
    /// Contact point of a grain–facet contact (native engine, `wall_mesh = "facets"` walls):
    /// `surface` (default, pkdgrav: on the facet, lever s − x for overlap x) or `mid_overlap`
    /// (YADE's `Ig2_Facet_Sphere_ScGeom`: lever s − x/2).
    pub facet_point: Option<FacetPoint>,
    /// Clip tensile normal forces (LIGGGHTS `limitForce on`, YADE). Default false.
    pub clip_tensile: Option<bool>,
    /// Rolling lever: `legacy` (S12, default) or `reduced_radius`.
    pub rolling_lever: Option<RollingLever>,
    /// Disable rolling/twisting friction while a contact is younger than τ_overlap (S12 §2.5).
    pub roll_delay: Option<bool>,
    /// Walls of the native engine: `exact` primitives (default) or the decks' triangle `facets`
    /// (LIGGGHTS' and YADE's convention: one contact per facet).
    pub wall_mesh: Option<super::WallMesh>,
    /// Tangential stiffness of the native engine: `ratio` (default, k_t = `kt_over_kn` k_n) or
    /// `yade` (YADE's k_s tied to t_c and e_t, per pair).
    pub kt_convention: Option<super::KtConvention>,
}

/// Projectile model.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ProjectileModel {
    /// The paper's quasi-reactive wall assembly, 1 DOF along the track.
    #[default]
    Reactive1d,
    /// Wall assembly as a full 6-DOF rigid body.
    SixDof,
    /// A free soft-sphere particle (sphere presets only).
    FreeSphere,
}

/// The projectile: a preset or a custom assembly of wall primitives.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ProjectileSpec {
    /// `sphere15`, `disk10`, `disk15`, `disk20`, `cone60`, `cone90`, `cone150`.
    pub preset: Option<String>,
    /// Custom parts in the body frame, tip at the origin, track along −z (m). Replaces the
    /// preset's geometry.
    pub parts: Option<Vec<Shape>>,
    /// Motion model. Default `reactive1d`.
    #[serde(default)]
    pub model: ProjectileModel,
    /// Mass (kg). Default: the preset's.
    pub mass: Option<f64>,
    /// Centre of mass above the tip (m), 6-DOF only. Default: the preset's estimate.
    pub com_height: Option<f64>,
    /// Principal moments of inertia about the centre of mass (kg m²), 6-DOF only.
    pub inertia: Option<[f64; 3]>,
    /// Reduced mass of grain–projectile contacts: `grain` (paper, default for walls) or `true`.
    pub reduced_mass: Option<ReducedMass>,
}

/// Where and how fast the projectile arrives.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ImpactSpec {
    /// Impact speed, downward (m/s). Default 11.
    pub speed: Option<f64>,
    /// Impact point (x, y) on the surface (m). Default: the paper's primary point (1.14 mm, 0).
    pub point: Option<[f64; 2]>,
    /// Index 0–8 of the paper's 9-point scatter set instead of `point`.
    pub scatter_point: Option<usize>,
    /// Gap between the tip and the highest grain under the projectile at t = 0 (m). Default 0.5 mm.
    pub start_gap: Option<f64>,
    /// Height of the tip above the container floor at t = 0 (m), instead of `start_gap`: for
    /// restarting an impact from a saved state (a bed file of grains in motion), where the tip may
    /// already be among the grains. Default: unset (the tip is placed by `start_gap`).
    pub tip_height: Option<f64>,
}

/// Run control.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RunSpec {
    /// Longest simulated time (s). Default 1.
    pub max_time: Option<f64>,
    /// Interval between rows of series.csv (s). Default 1e-4.
    pub series_interval: Option<f64>,
    /// Times of VTK snapshots (s). Default: start and end only.
    pub snapshot_times: Option<Vec<f64>>,
    /// A grain counts as at rest below this speed (m/s). Default 1e-5 (the paper's 1e-3 cm/s).
    pub rest_speed: Option<f64>,
    /// Grains higher than this many diameters above the rim fly ballistically (their landing is
    /// predicted); all others must be at rest to end the run (dimensionless). Default 3.
    pub ballistic_height: Option<f64>,
    /// Shortest simulated time before the rest test may end the run (s). Default 0.02.
    pub min_time: Option<f64>,
    /// Sleeping of resting grains, a speed-up that changes results: a grain whose mean speed
    /// over `sleep_time` stays below this (m/s; its centre within `sleep_speed × sleep_time` of
    /// where that time began) is frozen until a contact with a grain faster than `wake_speed`, or
    /// with a moving body, wakes it. Default 0 (off).
    pub sleep_speed: Option<f64>,
    /// How long a grain must stay below `sleep_speed` before it sleeps (s). Default 1e-3.
    pub sleep_time: Option<f64>,
    /// A sleeping grain wakes when a contact's grain moves faster than this (m/s; at least
    /// `sleep_speed`; a moving body wakes it above `sleep_speed`). Default 100 × `sleep_speed`.
    pub wake_speed: Option<f64>,
    /// When a grain near the rim counts as decided: `rest` (default: slower than `rest_speed`)
    /// or `energy` (below the rim and too slow to rise to it, ½|v|² < g (H − z); above the rim
    /// as for `rest`). `energy` ends runs that `rest` cannot, e.g. while grains slide round the
    /// side wall; it changes when a run stops, so measure its effect. `reach`: every grain is
    /// judged on what it can still do (its energy, its speed trend, its distance to the rim crest;
    /// docs/model.md §10.5), which ends runs while ejecta still roll on the floor and creep.
    pub stop_rule: Option<super::StopRule>,
    /// Window of the `reach` rule's speed envelopes (s). Default 0.01; only with `stop_rule = "reach"`.
    pub reach_window: Option<f64>,
}
