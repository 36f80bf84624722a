//! Tangential force: spring with history S re-oriented with the contact frame, dashpot, and the
//! Coulomb cap with a slip rule (S12 §2.2–2.4, Eqs. 7, 17–19; docs/model.md §4).

use super::{ContactOptions, History, PairLaw, SlipRule, rotate};
use glam::DVec3;

/// Re-orients S with the contact frame (two stages of docs/model.md §4.1), then adds u_t h and stores n̂.
///
/// Stage 1 turns S about the mean normal n̂_m = normalize(n̂_old + n̂) by (h/2)(ω_p + ω_n)·n̂_m;
/// stage 2 applies the rotation carrying n̂_old onto n̂. Both are skipped on a contact's first step.
#[inline(always)]
pub fn advance_spring(hist: &mut History, n: DVec3, spin_sum: DVec3, u_t: DVec3, h: f64) {
    if hist.age > 0 {
        // Stage 1: about n̂_m = m/|m|, m = n̂_old + n̂, by θ = (h/2)(ω_p + ω_n)·n̂_m.
        let m = hist.n_old + n;
        let l2 = m.length_squared();
        if l2 > 0.0 {
            let inv_l = 1.0 / l2.sqrt();
            let nm = m * inv_l;
            let angle = 0.5 * h * spin_sum.dot(nm);
            if angle != 0.0 {
                let (sin, cos) = small_sin_cos(angle);
                hist.s = rotate(hist.s, nm, cos, sin);
            }
        }
        // Stage 2: the rotation carrying n̂_old onto n̂, axis c/|c| with c = n̂_old × n̂,
        // sin θ = |c|, cos θ = n̂·n̂_old. Written without normalising c:
        // v' = v cos θ + c × v + c (c·v)/(1 + cos θ).
        let c = hist.n_old.cross(n);
        if c != DVec3::ZERO {
            let cos = n.dot(hist.n_old);
            let v = hist.s;
            hist.s = if cos >= 0.5 {
                v * cos + c.cross(v) + c * (c.dot(v) / (1.0 + cos))
            } else {
                // The form above loses all precision as the normal flips (cos θ → −1, e.g. a
                // grain crossing a zero-thickness wall): use the normalised axis.
                let sin = c.length();
                let a = c / sin;
                v * cos + a.cross(v) * sin + a * (a.dot(v) * (1.0 - cos))
            };
        }
    } else {
        hist.s = DVec3::ZERO;
    }
    hist.s += u_t * h;
    hist.n_old = n;
}

/// LIGGGHTS 3.x's frame ([`super::SpringFrame::Project`]): adds u_t h, then projects S onto the
/// tangent plane of `n` (LIGGGHTS `tangential_model_history.h`: `shear += vtr dt`, then
/// `shear -= (shear·en) en`). Nothing happens to S on a contact's first step but the increment.
#[inline(always)]
pub fn advance_spring_projected(hist: &mut History, n: DVec3, u_t: DVec3, h: f64) {
    if hist.age == 0 {
        hist.s = DVec3::ZERO;
    }
    let s = hist.s + u_t * h;
    hist.s = s - s.dot(n) * n;
    hist.n_old = n;
}

/// sin and cos of `a` (rad); a Taylor series for |a| < 1e-3 (error below 1e-17, which is what
/// per-step contact rotations almost always are), libm otherwise.
#[inline]
fn small_sin_cos(a: f64) -> (f64, f64) {
    if a.abs() < 1e-3 {
        let a2 = a * a;
        (a * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0)), 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0))
    } else {
        a.sin_cos()
    }
}

/// Tangential force on p (N) after the Coulomb test; may reset or truncate `hist.s`.
/// `ct` is the tangential dashpot (kg/s), `fn_mag` = |F_N| (N).
#[inline(always)]
pub fn force(law: &PairLaw, opts: &ContactOptions, hist: &mut History, u_t: DVec3, ct: f64, fn_mag: f64) -> DVec3 {
    let cap = law.mu_s * fn_mag;
    match opts.slip_rule {
        SlipRule::Pkdgrav => {
            let trial = law.kt * hist.s + ct * u_t;
            if trial.length_squared() <= cap * cap {
                return trial;
            }
            hist.s = DVec3::ZERO;
            let ut = u_t.length();
            if ut > 0.0 { (cap.min(ct * ut) / ut) * u_t } else { DVec3::ZERO }
        }
        SlipRule::Truncate => {
            let spring = law.kt * hist.s;
            let s2 = spring.length_squared();
            if s2 <= cap * cap {
                return spring + ct * u_t;
            }
            let scale = cap / s2.sqrt();
            hist.s *= scale;
            scale * spring
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law(mu_s: f64) -> PairLaw {
        PairLaw { kn: 1e7, kt: 1e7 * 2.0 / 7.0, cn_factor: 0.0, ct_factor: 0.0, mu_s, mu_r: 0.0, mu_t: 0.0 }
    }

    #[test]
    fn zero_friction_gives_no_tangential_force() {
        let mut h = History { s: DVec3::new(1e-6, 0.0, 0.0), n_old: DVec3::Z, age: 3 };
        let f = force(&law(0.0), &ContactOptions::default(), &mut h, DVec3::X, 0.5, 10.0);
        assert_eq!(f, DVec3::ZERO);
        assert_eq!(h.s, DVec3::ZERO, "pkdgrav resets the spring on slip");
    }

    #[test]
    fn pkdgrav_slip_caps_dashpot() {
        let mut h = History { s: DVec3::new(1e-3, 0.0, 0.0), n_old: DVec3::Z, age: 3 };
        // dashpot alone 0.5 N < cap 1 N: F_T = C_t |u_t| t̂
        let f = force(&law(0.1), &ContactOptions::default(), &mut h, DVec3::X, 0.5, 10.0);
        assert!((f - DVec3::new(0.5, 0.0, 0.0)).length() < 1e-15);
    }

    #[test]
    fn truncate_keeps_spring_on_the_cone() {
        let mut h = History { s: DVec3::new(1e-3, 0.0, 0.0), n_old: DVec3::Z, age: 3 };
        let opts = ContactOptions { slip_rule: SlipRule::Truncate, ..Default::default() };
        let l = law(0.1);
        let f = force(&l, &opts, &mut h, DVec3::ZERO, 0.0, 10.0);
        assert!((f.length() - 1.0).abs() < 1e-12);
        assert!((l.kt * h.s.length() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn small_angle_series_matches_libm() {
        for a in [1e-9, 1e-6, 3e-4, 9.99e-4, -7e-4] {
            let (s, c) = small_sin_cos(a);
            assert!((s - a.sin()).abs() <= 1e-18 + 1e-16 * a.abs(), "{a}");
            assert!((c - a.cos()).abs() <= 2e-16, "{a}");
        }
    }

    /// Regression: a grain crossing a zero-thickness wall flips its contact normal; the spring
    /// must stay finite (the form that divides by 1 + cos θ ≈ 0 gave NaN and the CI run diverged).
    #[test]
    fn flipped_normal_keeps_the_spring_finite() {
        let n_old = DVec3::new(1e-17, 0.0, 1.0).normalize();
        for n in [DVec3::NEG_Z, DVec3::new(1e-9, 0.0, -1.0).normalize(), DVec3::new(0.3, 0.0, -0.95).normalize()] {
            let mut h = History { s: DVec3::new(1e-6, 2e-6, 0.0), n_old, age: 5 };
            advance_spring(&mut h, n, DVec3::ZERO, DVec3::ZERO, 1e-6);
            assert!(h.s.is_finite(), "{n}: {}", h.s);
            assert!((h.s.length() - 5f64.sqrt() * 1e-6).abs() < 1e-12, "{n}: length {}", h.s.length());
        }
    }

    #[test]
    fn spring_follows_a_rigid_rotation_of_the_normal() {
        let mut h = History { s: DVec3::new(1e-6, 0.0, 0.0), n_old: DVec3::Z, age: 1 };
        let a = 0.01_f64;
        let n = DVec3::new(a.sin(), 0.0, a.cos());
        advance_spring(&mut h, n, DVec3::ZERO, DVec3::ZERO, 1e-6);
        assert!((h.s.length() - 1e-6).abs() < 1e-18);
        assert!(h.s.dot(n).abs() < 1e-18, "S stays tangent");
    }

    /// The two frames on one step of a contact whose normal tilts by 0.01 rad while the pair
    /// spins about it: pkdgrav keeps |S| and turns S with the spin; LIGGGHTS' projection keeps
    /// S in the plane of the old S and n̂ and shortens it by cos 0.01.
    #[test]
    fn projected_frame_drops_the_spin_turn_and_shortens_the_spring() {
        let a = 0.01_f64;
        let n = DVec3::new(a.sin(), 0.0, a.cos());
        let spin_sum = DVec3::new(0.0, 0.0, 2e4); // rad/s about the normal: turn (h/2)·2e4 = 0.01 rad
        let (s0, h) = (DVec3::new(1e-6, 0.0, 0.0), 1e-6);
        let mut pk = History { s: s0, n_old: DVec3::Z, age: 1 };
        advance_spring(&mut pk, n, spin_sum, DVec3::ZERO, h);
        let mut pr = pk;
        pr.s = s0;
        pr.n_old = DVec3::Z;
        advance_spring_projected(&mut pr, n, DVec3::ZERO, h);
        assert!((pk.s.length() - 1e-6).abs() < 1e-18, "pkdgrav keeps |S|");
        assert!(pk.s.y > 0.9e-8, "pkdgrav turns S with the spin: {}", pk.s);
        assert!(pr.s.dot(n).abs() < 1e-21, "projection leaves S tangent");
        assert_eq!(pr.s.y, 0.0, "no turn about the normal");
        assert!((pr.s.length() - 1e-6 * a.cos()).abs() < 1e-18, "length shrinks by cos θ: {}", pr.s.length());
        assert_eq!(pr.n_old, n);
    }

    #[test]
    fn projected_frame_starts_a_new_contact_from_the_increment() {
        let mut h = History { s: DVec3::new(5e-6, 0.0, 0.0), n_old: DVec3::X, age: 0 };
        advance_spring_projected(&mut h, DVec3::Z, DVec3::new(0.0, 0.1, 0.0), 1e-6);
        assert_eq!(h.s, DVec3::new(0.0, 1e-7, 0.0));
    }
}
