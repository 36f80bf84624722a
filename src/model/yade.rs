//! YADE's visco-elastic contact parameters (`ViscElMat`, `Ip2_ViscElMat_ViscElMat_ViscElPhys`):
//! YADE derives a pair's stiffnesses and dashpots from (tc, en, et) and its own reduced mass M,
//! k_n = M/tc² (π² + ln² en), c_n = −2 M ln(en)/tc, k_s = 2/7 M/tc² (π² + ln² et),
//! c_s = −4/7 M ln(et)/tc. Solving for (tc, en, et) so that k_n, c_n and c_s are a case's leaves
//! k_s tied to them: the tangential stiffness YADE realises, which the native engine can adopt
//! (`contact.kt_convention = "yade"`).

use super::pair::{Pair, PairConstants};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// YADE's (tc, en, et) for one material pair and what they realise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViscElPair {
    /// YADE's reduced mass for the pair (kg).
    pub m_yade: f64,
    /// Contact time parameter tc (s).
    pub tc: f64,
    /// Normal restitution parameter en (dimensionless).
    pub en: f64,
    /// Tangential restitution parameter et (dimensionless).
    pub et: f64,
    /// Realised k_n (N/m): equals the case's.
    pub kn: f64,
    /// Realised c_n (kg/s): equals the case's C_n.
    pub cn: f64,
    /// Realised k_s (N/m), tied to tc and et.
    pub ks: f64,
    /// Realised c_s (kg/s): equals the case's C_t.
    pub cs: f64,
}

/// Solves YADE's (tc, en, et) for target k_n = `c.kn`, c_n = `c.gamma_n` and c_s = `c.gamma_t`
/// with YADE's reduced mass `m_yade` (kg): a = C π / sqrt(4 M K − C²), tc = 2 M a / C,
/// en = e^(−a) (tc = π sqrt(M/K) for C = 0); et = exp(−7 C_t tc / (4 M)). Err if 4 M K ≤ C²
/// (YADE's M is too small for that dashpot).
pub fn viscel_pair(c: &PairConstants, m_yade: f64) -> Result<ViscElPair, String> {
    let (k, cn, my) = (c.kn, c.gamma_n, m_yade);
    let disc = 4.0 * my * k - cn * cn;
    if disc <= 0.0 {
        return Err(format!(
            "{}: the dashpot {cn:.6e} kg/s cannot be reached with YADE's reduced mass {my:.6e} kg and k_n = {k:.6e} N/m",
            c.pair.label()
        ));
    }
    let a = cn * PI / disc.sqrt();
    let tc = if cn > 0.0 { 2.0 * my * a / cn } else { PI * (my / k).sqrt() };
    let en = (-a).exp();
    let et = (-7.0 * c.gamma_t * tc / (4.0 * my)).exp();
    let l_et = et.ln();
    Ok(ViscElPair {
        m_yade: my,
        tc,
        en,
        et,
        kn: my / (tc * tc) * (PI * PI + a * a),
        cn: -2.0 * my * en.ln() / tc,
        ks: 2.0 / 7.0 * my / (tc * tc) * (PI * PI + l_et * l_et),
        cs: -4.0 / 7.0 * my * l_et / tc,
    })
}

/// YADE's reduced mass for `pair` (kg), for grains of mass `grain_mass` and a projectile of mass
/// `projectile_mass` (kg): grains are equal, facets have zero mass (→ the partner's mass) or the
/// grain mass (clumped projectile facets), both giving m/2; a sphere projectile
/// (`sphere_projectile`) gives m M/(m + M).
pub fn yade_reduced_mass(pair: Pair, grain_mass: f64, projectile_mass: f64, sphere_projectile: bool) -> f64 {
    let m = grain_mass;
    match pair {
        Pair::GrainProjectile if sphere_projectile => m * projectile_mass / (m + projectile_mass),
        _ => m / 2.0,
    }
}
