//! The one contact law of pkdgrav's SSDEM (S12 §2; docs/model.md §1–5), used for particle–particle,
//! particle–wall and particle–projectile contacts alike.
//!
//! The caller supplies the contact geometry (normal n̂ from p toward its partner, overlap x,
//! lever arms) and kinematics (relative contact velocity u, spins); [`evaluate`] returns the force
//! on p and the torques on both partners, and updates the contact's tangential history.
//! The pieces live in [`normal`], [`tangential`] and [`rolling`].

pub mod normal;
pub mod rolling;
pub mod tangential;

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// What happens to the tangential spring when the Coulomb limit is exceeded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SlipRule {
    /// pkdgrav (S12 §2.4, b = 0): the spring is reset to zero and, for this step,
    /// F_T = min(μ_s|F_N|, C_t|u_t|) t̂.
    #[default]
    Pkdgrav,
    /// LIGGGHTS `tangential history` / YADE: the spring is truncated so that k_t|S| = μ_s|F_N|,
    /// and F_T = μ_s|F_N| along the trial force.
    Truncate,
}

/// How the tangential spring S follows the contact frame from one step to the next.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SpringFrame {
    /// pkdgrav (S12 §2.2, docs/model.md §4.1): S turns with the pair's mean spin about the mean normal,
    /// then by the rotation carrying the old normal onto the new one; then u_t h is added.
    /// YADE's `ScGeom::rotate` does the same to first order (twist by the mean spin, then the
    /// rotation n̂_old → n̂).
    #[default]
    Pkdgrav,
    /// LIGGGHTS 3.x `tangential_model history`: u_t h is added, then S is projected onto the new
    /// tangent plane (S − (S·n̂)n̂): no turn with the spin, and the length shrinks by the
    /// projection.
    Project,
}

impl SpringFrame {
    /// True for the default (pkdgrav) frame, which is left out of the case hash.
    pub fn is_pkdgrav(&self) -> bool {
        *self == SpringFrame::Pkdgrav
    }
}

/// Where a grain–facet contact's contact point sits, which sets the grain's lever arm l (the
/// tangential velocity ω × l n̂, the torque l n̂ × F_T, and with it the legacy rolling lever and
/// the contact radius of the twisting torque). Facets only (`Shape::Triangle`, the decks'
/// meshes); every other wall keeps pkdgrav's point on the wall's surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum FacetPoint {
    /// pkdgrav (docs/model.md §8.1): on the wall's surface, lever d = s_p − x (x the overlap).
    #[default]
    Surface,
    /// YADE's `Ig2_Facet_Sphere_ScGeom`: the middle of the overlap, lever s_p − x/2.
    MidOverlap,
}

impl FacetPoint {
    /// True for the default (pkdgrav's surface point), which is left out of the case hash.
    pub fn is_surface(&self) -> bool {
        *self == FacetPoint::Surface
    }
}

/// Which lever arms multiply the rolling-friction torque.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum RollingLever {
    /// S12 / pkdgrav legacy: L_p = l_p, L_n = l_n (the contact-point lever arms).
    #[default]
    Legacy,
    /// Later pkdgrav default: both levers are the reduced radius s_p s_n/(s_p + s_n) (wall: s_p).
    ReducedRadius,
}

/// The factor `−2 ln ε / sqrt(π² + ln² ε)` (dimensionless) such that the dashpot is
/// `C = factor · sqrt(k μ)`. Zero for ε = 1. Panics in debug builds if ε ∉ (0, 1].
pub fn damping_prefactor(eps: f64) -> f64 {
    debug_assert!(eps > 0.0 && eps <= 1.0, "restitution {eps} outside (0, 1]");
    let l = eps.ln();
    -2.0 * l / (std::f64::consts::PI.powi(2) + l * l).sqrt()
}

/// Contact-model switches shared by every contact of a run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactOptions {
    /// Slip rule at the Coulomb limit.
    pub slip_rule: SlipRule,
    /// How the tangential spring follows the contact frame. Not serialised (checkpoints keep
    /// the layout they had before the option existed, so older runs still resume): a run takes it
    /// from the case (`Case::spring_frame`, via `Case::contact_options`), also on resume.
    #[serde(skip)]
    pub spring_frame: SpringFrame,
    /// Where a grain–facet contact's point sits. Not serialised, for the same reason as
    /// `spring_frame`: a run takes it from the case (`Case::facet_point`), also on resume.
    #[serde(skip)]
    pub facet_point: FacetPoint,
    /// Clip an attractive (tensile) normal force to zero (LIGGGHTS `limitForce on`, YADE's
    /// ViscElMat). Off in pkdgrav, which keeps ε_n exact for the linear model.
    pub clip_tensile: bool,
    /// Rolling-torque lever convention.
    pub rolling_lever: RollingLever,
    /// S12 §2.5 option: no rolling or twisting friction while the contact is younger than this
    /// many steps (0 = always on, the default). The case layer sets it from τ_overlap/h.
    pub roll_delay_steps: u32,
}

impl Default for ContactOptions {
    fn default() -> Self {
        Self {
            slip_rule: SlipRule::Pkdgrav,
            spring_frame: SpringFrame::Pkdgrav,
            facet_point: FacetPoint::Surface,
            clip_tensile: false,
            rolling_lever: RollingLever::Legacy,
            roll_delay_steps: 0,
        }
    }
}

/// Material constants of one pair of materials (S12 Table 1 / S14 Table 1 parameters).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairMaterial {
    /// Normal spring constant k_n (N/m).
    pub kn: f64,
    /// Tangential spring constant k_t (N/m); pkdgrav's default is (2/7) k_n.
    pub kt: f64,
    /// Normal coefficient of restitution ε_n ∈ (0, 1] (dimensionless).
    pub eps_n: f64,
    /// Tangential "restitution" parameter ε_t ∈ (0, 1] (dimensionless; ε_t = 1 means C_t = 0).
    pub eps_t: f64,
    /// Static (sliding) friction coefficient μ_s ≥ 0 (dimensionless).
    pub mu_s: f64,
    /// Rolling friction coefficient μ_r ≥ 0 (dimensionless).
    pub mu_r: f64,
    /// Twisting friction coefficient μ_t ≥ 0 (dimensionless).
    pub mu_t: f64,
}

/// A pair material with its damping prefactors resolved: C = factor · sqrt(μ) for each contact's
/// reduced mass μ.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairLaw {
    /// Normal spring constant k_n (N/m).
    pub kn: f64,
    /// Tangential spring constant k_t (N/m).
    pub kt: f64,
    /// C_n / sqrt(μ) = −2 ln ε_n sqrt(k_n/(π² + ln² ε_n)) (sqrt(N/m)).
    pub cn_factor: f64,
    /// C_t / sqrt(μ) = −2 ln ε_t sqrt(k_t/(π² + ln² ε_t)) (sqrt(N/m)).
    pub ct_factor: f64,
    /// Static friction coefficient μ_s (dimensionless).
    pub mu_s: f64,
    /// Rolling friction coefficient μ_r (dimensionless).
    pub mu_r: f64,
    /// Twisting friction coefficient μ_t (dimensionless).
    pub mu_t: f64,
}

impl From<&PairMaterial> for PairLaw {
    fn from(m: &PairMaterial) -> Self {
        Self {
            kn: m.kn,
            kt: m.kt,
            cn_factor: damping_prefactor(m.eps_n) * m.kn.sqrt(),
            ct_factor: damping_prefactor(m.eps_t) * m.kt.sqrt(),
            mu_s: m.mu_s,
            mu_r: m.mu_r,
            mu_t: m.mu_t,
        }
    }
}

/// Per-contact memory carried from step to step (S12 §2.2).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct History {
    /// Tangential spring displacement S (m).
    pub s: DVec3,
    /// Contact normal of the previous step (unit).
    pub n_old: DVec3,
    /// Number of consecutive steps this contact has existed; 0 = not in contact last step.
    pub age: u32,
}

impl History {
    /// Forget the contact (called when the pair separates).
    #[inline]
    pub fn reset(&mut self) {
        *self = History::default();
    }
}

/// Geometry of one contact.
#[derive(Clone, Copy, Debug)]
pub struct Geometry {
    /// Unit normal from p toward its partner.
    pub n: DVec3,
    /// Overlap x > 0 (m).
    pub overlap: f64,
    /// Lever arm of p from its centre to the contact point (m).
    pub lp: f64,
    /// Lever arm of the partner (m); 0 for a wall.
    pub ln: f64,
    /// Rolling lever L_p (m).
    pub roll_lp: f64,
    /// Rolling lever L_n (m); 0 for a wall.
    pub roll_ln: f64,
    /// Radius of the contact circle r_c (m), for twisting (may be left 0 when μ_t = 0).
    pub rc: f64,
    /// Square root of the reduced mass μ used for the dashpots (sqrt(kg)).
    pub sqrt_mu: f64,
}

/// Kinematics of one contact (predicted velocities, docs/model.md §2).
#[derive(Clone, Copy, Debug)]
pub struct Kinematics {
    /// Velocity of the partner's surface relative to p's surface at the contact point (m/s).
    pub u: DVec3,
    /// Sum of the two half-step spins ω_p + ω_n, for re-orienting S (rad/s).
    pub spin_sum: DVec3,
    /// Rolling velocity l_p(ω_p × n̂) − l_n(ω_n × n̂) (m/s), from the half-step spins ω_{n+1/2}
    /// (not the predicted ones: see [`rolling`]).
    pub v_rot: DVec3,
    /// Rotational compliance for rolling, l_p²/I_p + l_n²/I_n (1/kg).
    pub roll_compliance: f64,
    /// Relative twisting rate (ω_n − ω_p)·n̂ (rad/s), from the half-step spins.
    pub twist_rate: f64,
    /// Twisting compliance 1/I_p + 1/I_n (1/(kg m²)).
    pub twist_compliance: f64,
}

/// Result of one contact evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Output {
    /// Total force on p, F_N + F_T (N). The partner receives −f.
    pub f: DVec3,
    /// Torque on p about its centre (N m).
    pub tp: DVec3,
    /// Torque on the partner about its centre (N m) from the tangential force and the
    /// rolling/twisting couples (for a wall: only the couples; the caller adds the lever of −f).
    pub tn: DVec3,
    /// Magnitude of the normal force |F_N| (N).
    pub fn_mag: f64,
}

/// Evaluates one contact for a step of length `h` (s), updating `hist`.
#[inline(always)]
pub fn evaluate(
    law: &PairLaw,
    opts: &ContactOptions,
    g: &Geometry,
    k: &Kinematics,
    hist: &mut History,
    h: f64,
) -> Output {
    let sqrt_mu = g.sqrt_mu;
    let un_mag = k.u.dot(g.n);
    let u_n = un_mag * g.n;
    let u_t = k.u - u_n;
    let along = normal::force_along(law, opts, g, un_mag, sqrt_mu);
    let f_n = along * g.n;
    let fn_mag = along.abs();

    match opts.spring_frame {
        SpringFrame::Pkdgrav => tangential::advance_spring(hist, g.n, k.spin_sum, u_t, h),
        SpringFrame::Project => tangential::advance_spring_projected(hist, g.n, u_t, h),
    }
    let ct = law.ct_factor * sqrt_mu;
    let f_t = tangential::force(law, opts, hist, u_t, ct, fn_mag);

    let lever_t = g.n.cross(f_t);
    let mut tp = g.lp * lever_t;
    let mut tn = g.ln * lever_t;
    if (law.mu_r > 0.0 || law.mu_t > 0.0) && hist.age > opts.roll_delay_steps {
        let (rp, rn) = rolling::torques(law, g, k, fn_mag, h);
        tp += rp;
        tn += rn;
    }
    hist.age = hist.age.saturating_add(1);
    Output { f: f_n + f_t, tp, tn, fn_mag }
}

/// Stored potential energy of a contact (J): ½ k_n x² + ½ k_t |S|².
pub fn spring_energy(law: &PairLaw, overlap: f64, hist: &History) -> f64 {
    0.5 * law.kn * overlap * overlap + 0.5 * law.kt * hist.s.length_squared()
}

/// Rotates `v` about the unit `axis` by the angle whose cosine and sine are given (Rodrigues).
#[inline]
pub(crate) fn rotate(v: DVec3, axis: DVec3, cos: f64, sin: f64) -> DVec3 {
    v * cos + axis.cross(v) * sin + axis * (axis.dot(v) * (1.0 - cos))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rodrigues_quarter_turn() {
        let r = rotate(DVec3::X, DVec3::Z, 0.0, 1.0);
        assert!((r - DVec3::Y).length() < 1e-15);
    }

    #[test]
    fn unit_restitution_has_no_damping() {
        let law = PairLaw::from(&PairMaterial {
            kn: 1e7,
            kt: 2e7 / 7.0,
            eps_n: 1.0,
            eps_t: 1.0,
            mu_s: 0.1,
            mu_r: 0.0,
            mu_t: 0.0,
        });
        assert_eq!(law.cn_factor, 0.0);
        assert_eq!(law.ct_factor, 0.0);
    }
}
