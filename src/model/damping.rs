//! Linear spring–dashpot closed forms (S12 §2.6; docs/model.md §3).
//!
//! With overlap x, spring k and dashpot C acting on reduced mass μ the contact is the damped
//! oscillator x(t) = x_max e^{−α t} cos(ω₁ t + φ), α = C/(2μ), ω₀² = k/μ, ω₁² = ω₀² − α².
//! The contact lasts τ = π/ω₁ and the normal coefficient of restitution is ε = exp(−α π/ω₁).

use std::f64::consts::PI;

pub use crate::engine::contact::damping_prefactor;

/// Dashpot coefficient C (kg/s) that gives restitution `eps` for stiffness `k` (N/m) and reduced
/// mass `mu` (kg): `C = −2 ln ε sqrt(k μ / (π² + ln² ε))` (S12 Eq. 15).
pub fn damping_coefficient(eps: f64, k: f64, mu: f64) -> f64 {
    damping_prefactor(eps) * (k * mu).sqrt()
}

/// Damping ratio ξ = α/ω₀ = −ln ε / sqrt(π² + ln² ε) (dimensionless).
pub fn damping_ratio(eps: f64) -> f64 {
    let l = eps.ln();
    -l / (PI * PI + l * l).sqrt()
}

/// The damped linear oscillator of one contact, with its exact closed forms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillator {
    /// Spring stiffness k (N/m).
    pub k: f64,
    /// Reduced mass μ (kg).
    pub mu: f64,
    /// Dashpot coefficient C (kg/s).
    pub c: f64,
}

impl Oscillator {
    /// The oscillator of stiffness `k` (N/m), reduced mass `mu` (kg) and restitution `eps` ∈ (0, 1].
    pub fn from_restitution(k: f64, mu: f64, eps: f64) -> Self {
        Self { k, mu, c: damping_coefficient(eps, k, mu) }
    }
    /// Decay rate α = C/(2μ) (1/s).
    pub fn alpha(&self) -> f64 {
        self.c / (2.0 * self.mu)
    }
    /// Undamped angular frequency ω₀ = sqrt(k/μ) (rad/s).
    pub fn omega0(&self) -> f64 {
        (self.k / self.mu).sqrt()
    }
    /// Damped angular frequency ω₁ = sqrt(ω₀² − α²) (rad/s).
    pub fn omega1(&self) -> f64 {
        let a = self.alpha();
        (self.k / self.mu - a * a).sqrt()
    }
    /// Contact duration τ = π/ω₁ (s), without tensile clipping.
    pub fn duration(&self) -> f64 {
        PI / self.omega1()
    }
    /// Restitution ε = exp(−α π/ω₁) (dimensionless).
    pub fn restitution(&self) -> f64 {
        (-self.alpha() * PI / self.omega1()).exp()
    }
    /// Peak overlap (m) for an approach speed `v` (m/s), starting from zero overlap:
    /// x_max = (v/ω₁) e^{−α t*} sin(ω₁ t*), t* = atan(ω₁/α)/ω₁ (t* = π/(2ω₁) when α = 0).
    pub fn peak_overlap(&self, v: f64) -> f64 {
        let (a, w1) = (self.alpha(), self.omega1());
        let t_star = if a > 0.0 { (w1 / a).atan() / w1 } else { PI / (2.0 * w1) };
        v / w1 * (-a * t_star).exp() * (w1 * t_star).sin()
    }
    /// Peak force (N) for approach speed `v` (m/s) of the undamped oscillator, v·sqrt(k μ).
    pub fn peak_force_undamped(&self, v: f64) -> f64 {
        v * (self.k * self.mu).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn restitution_round_trips_through_damping() {
        for eps in [0.05, 0.2, 0.5, 0.73, 0.95, 1.0] {
            let o = Oscillator::from_restitution(1.37e7, 8.15e-5, eps);
            assert!((o.restitution() - eps).abs() < 1e-12, "eps {eps} -> {}", o.restitution());
        }
    }

    #[test]
    fn spec_table_values_for_paper_grains() {
        // docs/model.md §7.1 table: 5 mm grain–grain, ε = 0.95: C_n = 1.09 kg/s, τ = 7.66 µs.
        let o = Oscillator::from_restitution(1.37e7, 0.163e-3 / 2.0, 0.95);
        assert!((o.c - 1.09).abs() < 0.01, "C_n = {}", o.c);
        assert!((o.duration() * 1e6 - 7.66).abs() < 0.01, "tau = {}", o.duration());
        // grain–wall ε = 0.5, μ = m: C_n = 20.4 kg/s, τ = 11.1 µs.
        let w = Oscillator::from_restitution(1.37e7, 0.163e-3, 0.5);
        assert!((w.c - 20.4).abs() < 0.1, "C_n = {}", w.c);
        assert!((w.duration() * 1e6 - 11.1).abs() < 0.05);
    }

    #[test]
    fn peak_overlap_tends_to_undamped_limit() {
        let o = Oscillator::from_restitution(1.0e7, 1.0e-4, 1.0);
        let v = 2.0;
        let exact = v * (1.0e-4f64 / 1.0e7).sqrt();
        assert!((o.peak_overlap(v) - exact).abs() < 1e-15);
    }
}
