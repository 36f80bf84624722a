//! Tangential force: spring with history S re-oriented with the contact frame, dashpot, and the
//! Coulomb cap with a slip rule (S12 §2.2–2.4, Eqs. 7, 17–19; spec §4).

use super::lanes::{L, M, V3};
use super::{ContactOptions, LawLanes, SlipRule};

/// Re-orients S with the contact frame (two stages of spec §4.1), then adds u_t h and stores n̂.
///
/// Stage 1 turns S about the mean normal n̂_m = normalize(n̂_old + n̂) by (h/2)(ω_p + ω_n)·n̂_m;
/// stage 2 applies the rotation carrying n̂_old onto n̂. Both are skipped on a contact's first step.
#[inline(always)]
pub fn advance_spring<const N: usize>(
    s: &mut V3<N>,
    n_old: &mut V3<N>,
    age: &[u32; N],
    n: V3<N>,
    spin_sum: V3<N>,
    u_t: V3<N>,
    h: f64,
) {
    let zero = L::splat(0.0);
    let old = M(age.map(|a| a > 0));
    let mut v = *s;
    if old.any() {
        // Stage 1: about n̂_m = m/|m|, m = n̂_old + n̂, by θ = (h/2)(ω_p + ω_n)·n̂_m.
        let m = *n_old + n;
        let l2 = m.length_squared();
        let ok1 = l2.gt(zero);
        let inv_l = L::splat(1.0) / ok1.select(l2, L::splat(1.0)).sqrt();
        let nm = m.scale(inv_l);
        let angle = spin_sum.dot(nm) * L::splat(0.5 * h);
        let (sin, cos) = small_sin_cos(angle);
        let rotated = v.scale(cos) + nm.cross(v).scale(sin) + nm.scale(nm.dot(v) * (L::splat(1.0) - cos));
        v = ok1.and(angle.ne(zero)).select3(rotated, v);
        // Stage 2: the rotation carrying n̂_old onto n̂, axis c/|c| with c = n̂_old × n̂,
        // sin θ = |c|, cos θ = n̂·n̂_old. Written without normalising c:
        // v' = v cos θ + c × v + c (c·v)/(1 + cos θ).
        // That form loses all precision as the normal flips (cos θ → −1, e.g. a grain crossing a
        // zero-thickness wall), so such lanes use the normalised axis instead.
        let c = n_old.cross(n);
        let cos2 = n.dot(*n_old);
        let mut turned = v.scale(cos2) + c.cross(v) + c.scale(c.dot(v) / (L::splat(1.0) + cos2));
        for k in 0..N {
            if cos2.0[k] < 0.5 {
                let (vk, ck) = (v.lane(k), c.lane(k));
                let sin = ck.length();
                let r = if sin > 0.0 {
                    let a = ck / sin;
                    vk * cos2.0[k] + a.cross(vk) * sin + a * (a.dot(vk) * (1.0 - cos2.0[k]))
                } else {
                    vk
                };
                turned.x.0[k] = r.x;
                turned.y.0[k] = r.y;
                turned.z.0[k] = r.z;
            }
        }
        v = c.is_zero().select3(v, turned);
    }
    *s = old.select3(v, V3::ZERO) + u_t.scale(L::splat(h));
    *n_old = n;
}

/// sin and cos of each lane (rad); a Taylor series for |a| < 1e-3 (error below 1e-17, which is
/// what per-step contact rotations almost always are), libm otherwise.
#[inline(always)]
fn small_sin_cos<const N: usize>(a: L<N>) -> (L<N>, L<N>) {
    let a2 = a * a;
    let sin = a * (L::splat(1.0) - a2 / L::splat(6.0) * (L::splat(1.0) - a2 / L::splat(20.0)));
    let cos = L::splat(1.0) - a2 / L::splat(2.0) * (L::splat(1.0) - a2 / L::splat(12.0));
    let (mut sin, mut cos) = (sin, cos);
    for k in 0..N {
        if a.0[k].abs() >= 1e-3 {
            let (s, c) = a.0[k].sin_cos();
            sin.0[k] = s;
            cos.0[k] = c;
        }
    }
    (sin, cos)
}

/// Tangential force on p (N) after the Coulomb test; may reset or truncate the springs `s`.
/// `ct` is the tangential dashpot (kg/s), `fn_mag` = |F_N| (N).
#[inline(always)]
pub fn force<const N: usize>(
    law: &LawLanes<N>,
    opts: &ContactOptions,
    s: &mut V3<N>,
    u_t: V3<N>,
    ct: L<N>,
    fn_mag: L<N>,
) -> V3<N> {
    let cap = law.mu_s * fn_mag;
    let zero = L::splat(0.0);
    match opts.slip_rule {
        SlipRule::Pkdgrav => {
            let trial = s.scale(law.kt) + u_t.scale(ct);
            let slip = trial.length_squared().gt(cap * cap);
            if !slip.any() {
                return trial;
            }
            let ut = u_t.length_squared().sqrt();
            let moving = ut.gt(zero);
            let safe = moving.select(ut, L::splat(1.0));
            let ratio = moving.select(cap.min(ct * ut) / safe, zero);
            *s = slip.select3(V3::ZERO, *s);
            slip.select3(u_t.scale(ratio), trial)
        }
        SlipRule::Truncate => {
            let spring = s.scale(law.kt);
            let s2 = spring.length_squared();
            let slip = s2.gt(cap * cap);
            let stick = spring + u_t.scale(ct);
            if !slip.any() {
                return stick;
            }
            let scale = cap / slip.select(s2, L::splat(1.0)).sqrt();
            *s = slip.select3(s.scale(scale), *s);
            slip.select3(spring.scale(scale), stick)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::contact::{History, PairLaw};
    use glam::DVec3;

    fn law(mu_s: f64) -> LawLanes<1> {
        LawLanes::gather(|_| PairLaw {
            kn: 1e7,
            kt: 1e7 * 2.0 / 7.0,
            cn_factor: 0.0,
            ct_factor: 0.0,
            mu_s,
            mu_r: 0.0,
            mu_t: 0.0,
        })
    }

    fn v(x: DVec3) -> V3<1> {
        V3::from_fn(|_| x)
    }

    /// The tangential force of one contact through the one-lane kernel.
    fn force1(l: &LawLanes<1>, opts: &ContactOptions, h: &mut History, u_t: DVec3, ct: f64, fn_mag: f64) -> DVec3 {
        let mut s = v(h.s);
        let f = force(l, opts, &mut s, v(u_t), L([ct]), L([fn_mag]));
        h.s = s.lane(0);
        f.lane(0)
    }

    #[test]
    fn zero_friction_gives_no_tangential_force() {
        let mut h = History { s: DVec3::new(1e-6, 0.0, 0.0), n_old: DVec3::Z, age: 3 };
        let f = force1(&law(0.0), &ContactOptions::default(), &mut h, DVec3::X, 0.5, 10.0);
        assert_eq!(f, DVec3::ZERO);
        assert_eq!(h.s, DVec3::ZERO, "pkdgrav resets the spring on slip");
    }

    #[test]
    fn pkdgrav_slip_caps_dashpot() {
        let mut h = History { s: DVec3::new(1e-3, 0.0, 0.0), n_old: DVec3::Z, age: 3 };
        // dashpot alone 0.5 N < cap 1 N: F_T = C_t |u_t| t̂
        let f = force1(&law(0.1), &ContactOptions::default(), &mut h, DVec3::X, 0.5, 10.0);
        assert!((f - DVec3::new(0.5, 0.0, 0.0)).length() < 1e-15);
    }

    #[test]
    fn truncate_keeps_spring_on_the_cone() {
        let mut h = History { s: DVec3::new(1e-3, 0.0, 0.0), n_old: DVec3::Z, age: 3 };
        let opts = ContactOptions { slip_rule: SlipRule::Truncate, ..Default::default() };
        let l = law(0.1);
        let f = force1(&l, &opts, &mut h, DVec3::ZERO, 0.0, 10.0);
        assert!((f.length() - 1.0).abs() < 1e-12);
        assert!((l.kt.0[0] * h.s.length() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn small_angle_series_matches_libm() {
        for a in [1e-9, 1e-6, 3e-4, 9.99e-4, -7e-4, 0.3] {
            let (s, c) = small_sin_cos(L([a]));
            assert!((s.0[0] - a.sin()).abs() <= 1e-18 + 1e-16 * a.abs(), "{a}");
            assert!((c.0[0] - a.cos()).abs() <= 2e-16, "{a}");
        }
    }

    #[test]
    fn spring_follows_a_rigid_rotation_of_the_normal() {
        let (mut s, mut n_old) = (v(DVec3::new(1e-6, 0.0, 0.0)), v(DVec3::Z));
        let a = 0.01_f64;
        let n = DVec3::new(a.sin(), 0.0, a.cos());
        advance_spring(&mut s, &mut n_old, &[1], v(n), V3::ZERO, V3::ZERO, 1e-6);
        let s = s.lane(0);
        assert!((s.length() - 1e-6).abs() < 1e-18);
        assert!(s.dot(n).abs() < 1e-18, "S stays tangent");
    }

    /// Regression: a grain crossing a zero-thickness wall flips its contact normal; the spring
    /// must stay finite (the cancellation-free form divided by 1 + cos θ ≈ 0 and gave NaN).
    #[test]
    fn flipped_normal_keeps_the_spring_finite() {
        let n_old = DVec3::new(1e-17, 0.0, 1.0).normalize();
        for n in [DVec3::NEG_Z, DVec3::new(1e-9, 0.0, -1.0).normalize(), DVec3::new(0.3, 0.0, -0.95).normalize()] {
            let (mut s, mut o) = (v(DVec3::new(1e-6, 2e-6, 0.0)), v(n_old));
            advance_spring(&mut s, &mut o, &[5], v(n), V3::ZERO, V3::ZERO, 1e-6);
            let s = s.lane(0);
            assert!(s.is_finite(), "{n}: {s}");
            assert!((s.length() - 5f64.sqrt() * 1e-6).abs() < 1e-12, "{n}: length {}", s.length());
        }
    }

    #[test]
    fn lanes_agree_bit_for_bit_with_one_lane() {
        // Four different contacts evaluated together give exactly what each gives alone.
        let ns = [DVec3::Z, DVec3::new(0.6, 0.0, 0.8), DVec3::new(0.0, -0.28, 0.96), DVec3::X];
        let olds = [
            DVec3::new(0.01, 0.0, 1.0).normalize(),
            DVec3::new(0.6, 0.01, 0.8).normalize(),
            DVec3::new(0.0, -0.3, 0.95).normalize(),
            DVec3::X,
        ];
        let spins = [DVec3::new(1.0, 2.0, 3.0), DVec3::new(-40.0, 0.5, 9.0), DVec3::ZERO, DVec3::new(0.0, 0.0, 5e4)];
        let ss = [DVec3::new(1e-6, 2e-6, 0.0), DVec3::new(0.0, 3e-6, -1e-6), DVec3::ZERO, DVec3::new(0.0, 1e-6, 1e-6)];
        let ages = [3, 1, 0, 7];
        let ut = [
            DVec3::new(0.1, 0.0, 0.0),
            DVec3::new(0.0, 0.2, 0.0),
            DVec3::new(0.3, 0.0, 0.1),
            DVec3::new(0.0, 0.5, 0.5),
        ];
        let (mut s4, mut o4) = (V3::<4>::from_fn(|k| ss[k]), V3::<4>::from_fn(|k| olds[k]));
        advance_spring(
            &mut s4,
            &mut o4,
            &ages,
            V3::from_fn(|k| ns[k]),
            V3::from_fn(|k| spins[k]),
            V3::from_fn(|k| ut[k]),
            1e-5,
        );
        for k in 0..4 {
            let (mut s1, mut o1) = (v(ss[k]), v(olds[k]));
            advance_spring(&mut s1, &mut o1, &[ages[k]], v(ns[k]), v(spins[k]), v(ut[k]), 1e-5);
            assert_eq!(s1.lane(0).to_array().map(f64::to_bits), s4.lane(k).to_array().map(f64::to_bits), "lane {k}");
        }
    }
}
