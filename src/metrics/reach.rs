//! The `reach` stop rule (docs/model.md §10.5): a run's ejected mass is decided when no grain can
//! still change its fate under the paper's criterion ([`Container::fate`]).
//!
//! Each grain's speed is sampled at the run's series samples; the largest sample over each window
//! of `run.reach_window` seconds W is its speed envelope for that window. When a window completes,
//! every grain that started in the container is judged on its state at that instant and its last
//! three envelopes E₀, E₁, E₂ (E₂ the latest):
//!
//! * **Flying** (above the rim, parabola landing outside): decided when its collisionless
//!   parabola clears the rim: wherever it passes within one grain radius s of the wall's
//!   cylinder (ρ ≤ R + s) before it reaches the rim plane, it is at least 3 s above the rim
//!   (over any grain lying on the crest) ([`clears_rim`]); with g = 0, also when it never comes
//!   back down. Collisions between ejecta in flight are neglected.
//! * **Out** (outside the container below the rim): decided if it cannot rise to the rim on its
//!   kinetic energy, ½|v|² < g (H − z) (with g = 0: if it is not rising), or if it is more than a
//!   grain radius outside the wall and not moving toward the axis (to come back it would have to
//!   turn, and only a collision with other ejecta could turn it).
//! * **Inside**: decided if `SAFETY` times the path it can still travel is shorter than its
//!   distance to leaving, d = hypot(max(0, H − z), max(0, R − ρ)) (ρ its cylindrical radius):
//!   a grain below the rim must rise to the rim plane and reach the crest circle to leave.
//!   The path bound is a ballistic term |v|²/g (the longest flat range at speed |v|; with g = 0,
//!   |v| times the time left T) plus a creep term ([`creep_bound`]): for an envelope that fell
//!   in both of the last two windows, its decay continued geometrically at the slower of the two
//!   rates, W E₂ r/(1 − r), at most E₂ T; one that rose in both, its growth continued linearly at
//!   its rate over the two windows, E₂ T + ½ (E₂ − E₀)/(2W) T²; any other (a grain that slips
//!   and stops) steady at its largest envelope, max(E₀, E₁, E₂) T.
//!
//! The projectile is decided when `SAFETY` times its own creep bound is below one grain radius.
//! The run is decided when the projectile and every grain are decided after `run.min_time`.
//!
//! Assumptions: a grain gains no energy from others after the rule fires (the rule judges each
//! grain on its own state), and an envelope keeps its last trend. Neither is proven; the rule is
//! checked by continuing runs past the moment it fires (`ejecta run --check-stop`, which records
//! any grain whose fate changes afterwards).

use super::{Container, Fate};
use crate::engine::Particles;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Factor by which a grain's path bound must fall short of its distance to leaving.
pub const SAFETY: f64 = 2.0;

/// Per-grain speed envelopes of the `reach` rule over consecutive windows, by grain id, and the
/// projectile's.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ReachTracker {
    /// Window length W (s).
    window: f64,
    /// End time (s) of the window being filled.
    window_end: f64,
    /// Largest sampled speed (m/s) in the window being filled, by grain id.
    cur: Vec<f64>,
    /// Envelopes (m/s) of the last three complete windows, by grain id: `env[2]` the latest.
    env: [Vec<f64>; 3],
    /// The projectile's envelopes (m/s): `[0..3]` as `env`, `[3]` the window being filled.
    projectile: [f64; 4],
    /// Complete windows so far.
    complete: u32,
}

/// What the rule found at the end of a window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ReachVerdict {
    /// Grains whose fate may still change.
    pub undecided: usize,
    /// Of those: flying above the rim toward the outside.
    pub flying: usize,
    /// Of those: outside below the rim and able to rise to it.
    pub outside: usize,
    /// Whether the projectile may still move by a grain radius.
    pub projectile_undecided: bool,
}

impl ReachVerdict {
    /// True if neither a grain nor the projectile is undecided.
    pub fn decided(&self) -> bool {
        self.undecided == 0 && !self.projectile_undecided
    }

    /// What the run still waits for: the undecided grains, plus one for the projectile.
    pub fn waiting(&self) -> usize {
        self.undecided + usize::from(self.projectile_undecided)
    }

    /// The undecided grains by kind, for a progress line: ` (F flying, O outside, I inside)`.
    pub fn detail(&self) -> String {
        format!(
            " ({} flying, {} outside, {} inside{})",
            self.flying,
            self.outside,
            self.undecided - self.flying - self.outside,
            if self.projectile_undecided { ", projectile" } else { "" }
        )
    }
}

/// The path bound of the creep term (m) from the envelopes `e` (m/s, oldest first) of the last
/// three windows of `window` seconds, with `left` seconds left to run: an envelope that fell in
/// both windows decays on geometrically at the slower rate r, W e₂ r/(1 − r) (at most e₂ T); one
/// that rose in both grows on linearly at its rate over the two windows, e₂ T + ½ (e₂ − e₀)/(2W) T²;
/// any other stays at its largest envelope, max(e₀, e₁, e₂) T.
pub fn creep_bound(e: [f64; 3], window: f64, left: f64) -> f64 {
    let [e0, e1, e2] = e;
    if e2 <= 0.0 && e1 <= 0.0 && e0 <= 0.0 {
        return 0.0;
    }
    if e0 > e1 && e1 > e2 {
        let r = (e1 / e0).max(e2 / e1);
        return (window * e2 * r / (1.0 - r)).min(e2 * left);
    }
    if e0 < e1 && e1 < e2 {
        let rate = (e2 - e0) / (2.0 * window);
        return e2 * left + 0.5 * rate * left * left;
    }
    e0.max(e1).max(e2) * left
}

/// Whether a grain of radius `s` (m) at `x` (m) with velocity `v` (m/s), above the rim, passes
/// the rim on its collisionless parabola without touching it or a grain lying on it: wherever its
/// centre is within R + s of the axis before it reaches the rim plane, its height is at least
/// H + 3 s.
pub fn clears_rim(c: &Container, x: DVec3, v: DVec3, s: f64) -> bool {
    let t_land = c.time_to_rim(x, v);
    let reach = c.radius + s;
    // |p0 + vh t|² = reach²: a t² + b t + k = 0.
    let (a, b, k) = (v.x * v.x + v.y * v.y, 2.0 * (x.x * v.x + x.y * v.y), x.x * x.x + x.y * x.y - reach * reach);
    let (t1, t2) = if a == 0.0 {
        if k > 0.0 {
            return true;
        }
        (0.0, f64::INFINITY)
    } else {
        let disc = b * b - 4.0 * a * k;
        if disc < 0.0 {
            return true;
        }
        let q = disc.sqrt();
        ((-b - q) / (2.0 * a), (-b + q) / (2.0 * a))
    };
    let (lo, hi) = (t1.max(0.0), t2.min(t_land));
    if lo > hi {
        return true;
    }
    if !hi.is_finite() {
        return false;
    }
    let z = |t: f64| x.z + v.z * t - 0.5 * c.gravity * t * t;
    z(lo).min(z(hi)) >= c.height + 3.0 * s
}

impl ReachTracker {
    /// A tracker with windows of `window` seconds starting at `t0` (s).
    pub fn new(window: f64, t0: f64) -> Self {
        Self { window, window_end: t0 + window, ..Self::default() }
    }

    /// Complete windows so far.
    pub fn complete_windows(&self) -> u32 {
        self.complete
    }

    /// Takes one sample at time `t` (s) of the grains `p` and the projectile's velocity `vp` (m/s).
    /// Returns true when the sample completed a window (the rule can then be judged).
    pub fn sample(&mut self, p: &Particles, vp: DVec3, t: f64) -> bool {
        for i in 0..p.len() {
            let id = p.id[i] as usize;
            if id >= self.cur.len() {
                self.cur.resize(id + 1, 0.0);
                self.env.iter_mut().for_each(|e| e.resize(id + 1, 0.0));
            }
            let e = &mut self.cur[id];
            *e = e.max(p.vel[i].length());
        }
        self.projectile[3] = self.projectile[3].max(vp.length());
        if t + 1e-12 < self.window_end {
            return false;
        }
        self.env.rotate_left(1);
        std::mem::swap(&mut self.env[2], &mut self.cur);
        self.cur.iter_mut().for_each(|e| *e = 0.0);
        self.projectile = [self.projectile[1], self.projectile[2], self.projectile[3], 0.0];
        self.complete += 1;
        while self.window_end <= t + 1e-12 {
            self.window_end += self.window;
        }
        true
    }

    /// Judges the state `p` at time `t` (s) against the last three envelopes: counts the grains whose
    /// fate may still change, over grains that started in the container (`counts(id)`), with
    /// `max_time` (s) the end of the run and `grain_radius` (m) the projectile's tolerance. Before
    /// three windows are complete everything is undecided.
    pub fn judge(
        &self,
        p: &Particles,
        c: &Container,
        counts: &dyn Fn(u32) -> bool,
        t: f64,
        max_time: f64,
        grain_radius: f64,
    ) -> ReachVerdict {
        if self.complete < 3 {
            return ReachVerdict { undecided: p.len(), projectile_undecided: true, ..ReachVerdict::default() };
        }
        let left = (max_time - t).max(0.0);
        let g = c.gravity;
        let (mut undecided, mut flying, mut outside) = (0, 0, 0);
        for i in 0..p.len() {
            let id = p.id[i];
            if !counts(id) {
                continue;
            }
            let (x, v) = (p.pos[i], p.vel[i]);
            let sure = match c.fate(x, v) {
                Fate::Flying => {
                    let sure = (g <= 0.0 && c.landing(x, v).is_none()) || clears_rim(c, x, v, p.radius[i]);
                    flying += usize::from(!sure);
                    sure
                }
                Fate::Out => {
                    let rho = (x.x * x.x + x.y * x.y).sqrt();
                    let receding = rho > c.radius + p.radius[i] && x.x * v.x + x.y * v.y >= 0.0;
                    let low = if g > 0.0 { 0.5 * v.length_squared() < g * (c.height - x.z) } else { v.z <= 0.0 };
                    let sure = low || receding;
                    outside += usize::from(!sure);
                    sure
                }
                Fate::Inside => {
                    let rho = (x.x * x.x + x.y * x.y).sqrt();
                    let d = (c.height - x.z).max(0.0).hypot((c.radius - rho).max(0.0));
                    let ballistic = if g > 0.0 { v.length_squared() / g } else { v.length() * left };
                    let k = id as usize;
                    let creep = creep_bound([self.env[0][k], self.env[1][k], self.env[2][k]], self.window, left);
                    SAFETY * (ballistic + creep) < d
                }
            };
            undecided += usize::from(!sure);
        }
        let [p0, p1, p2, _] = self.projectile;
        let creep = creep_bound([p0, p1, p2], self.window, left);
        ReachVerdict { undecided, flying, outside, projectile_undecided: SAFETY * creep >= grain_radius }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(x: DVec3, v: DVec3) -> Particles {
        let mut p = Particles::default();
        p.push(x, v, 2.5e-3, 1.6e-4, 0);
        p
    }

    const C: Container = Container { radius: 0.05, height: 0.1, gravity: 9.81 };

    /// Samples `p` with speed `v(t)` every 1 ms for `windows` windows of 10 ms, then judges.
    fn judged(x: DVec3, speed: impl Fn(f64) -> f64, windows: u32) -> ReachVerdict {
        let mut tr = ReachTracker::new(0.01, 0.0);
        let mut p = one(x, DVec3::ZERO);
        let mut t = 0.0;
        for _ in 0..windows * 10 {
            t += 1e-3;
            p.vel[0] = DVec3::new(speed(t), 0.0, 0.0);
            tr.sample(&p, DVec3::ZERO, t);
        }
        assert_eq!(tr.complete_windows(), windows);
        tr.judge(&p, &C, &|_| true, t, 1.0, 2.5e-3)
    }

    #[test]
    fn the_creep_bound_extrapolates_the_envelope() {
        // Halving in both windows: W e₂ (½ + ¼ + …) = W e₂.
        assert!((creep_bound([4e-3, 2e-3, 1e-3], 0.01, 0.6) - 1e-5).abs() < 1e-12);
        // Falling at two rates: the slower (0.9) counts: 9 W e₂.
        assert!((creep_bound([2e-3, 1e-3, 0.9e-3], 0.01, 0.6) - 9.0 * 0.01 * 0.9e-3).abs() < 1e-12);
        // ... but never more than e₂ T.
        assert!((creep_bound([1.0, 0.99, 0.98], 0.01, 0.5) - 0.49).abs() < 1e-12);
        // Steady: e₂ T.
        assert!((creep_bound([1e-3, 1e-3, 1e-3], 0.01, 0.5) - 5e-4).abs() < 1e-15);
        // Up in both windows: growth e₂ − e₀ = 1e-3 over 0.02 s, e₂ T + ½ · 0.05 m/s² · T².
        assert!((creep_bound([1e-3, 1.5e-3, 2e-3], 0.01, 0.5) - (1e-3 + 0.5 * 0.05 * 0.25)).abs() < 1e-12);
        // Down then up (a slip that stopped, or jitter): steady at the largest, 2e-3 T.
        assert!((creep_bound([1e-3, 0.5e-3, 2e-3], 0.01, 0.5) - 1e-3).abs() < 1e-15);
        assert!((creep_bound([3e-3, 0.5e-3, 2e-3], 0.01, 0.5) - 1.5e-3).abs() < 1e-15);
        assert_eq!(creep_bound([0.0; 3], 0.01, 0.5), 0.0);
    }

    #[test]
    fn a_decaying_creep_far_from_the_crest_is_decided_and_one_at_the_crest_is_not() {
        let decay = |t: f64| 1e-3 * (-t / 0.01).exp();
        // 10 mm inside the crest on the surface: the creep bound is ~1 µm.
        let far = judged(DVec3::new(0.04, 0.0, 0.1005), decay, 3);
        assert_eq!(far.undecided, 0);
        assert!(far.decided());
        // 0.5 µm from the crest: undecided.
        assert_eq!(judged(DVec3::new(0.0499995, 0.0, 0.1005), decay, 3).undecided, 1);
        // Steady creep at 1 mm/s for the 0.97 s left is ~1 mm: undecided at 1.5 mm, decided at 5 mm.
        assert_eq!(judged(DVec3::new(0.0485, 0.0, 0.1005), |_| 1e-3, 3).undecided, 1);
        assert_eq!(judged(DVec3::new(0.045, 0.0, 0.1005), |_| 1e-3, 3).undecided, 0);
        // A grain that speeds up is undecided even far inside.
        assert_eq!(judged(DVec3::new(0.02, 0.0, 0.09), |t| 1e-4 * (t / 0.01).exp(), 3).undecided, 1);
        // Jitter far inside (±20 % about 1e-5 m/s, no trend) is decided.
        assert_eq!(judged(DVec3::new(0.02, 0.0, 0.09), |t| 1e-5 * (1.0 + 0.2 * (t * 700.0).sin()), 3).undecided, 0);
    }

    #[test]
    fn nothing_is_decided_before_three_windows() {
        let v = judged(DVec3::new(0.0, 0.0, 0.05), |_| 0.0, 2);
        assert_eq!((v.undecided, v.projectile_undecided), (1, true));
        assert!(judged(DVec3::new(0.0, 0.0, 0.05), |_| 0.0, 3).decided());
    }

    #[test]
    fn flying_grains_wait_and_grains_out_wait_until_they_cannot_return() {
        let tr = {
            let mut tr = ReachTracker::new(0.01, 0.0);
            let p = one(DVec3::ZERO, DVec3::ZERO);
            for k in 1..=30 {
                tr.sample(&p, DVec3::ZERO, k as f64 * 1e-3);
            }
            tr
        };
        let judge = |x: DVec3, v: DVec3| tr.judge(&one(x, v), &C, &|_| true, 0.02, 1.0, 2.5e-3).undecided;
        // Above the rim over the wall, 5 mm up, landing outside: it may touch a grain on the crest.
        assert_eq!(judge(DVec3::new(0.049, 0.0, 0.105), DVec3::new(1.0, 0.0, 0.0)), 1);
        // 10 mm up: it clears the crest by more than 3 grain radii.
        assert_eq!(judge(DVec3::new(0.049, 0.0, 0.11), DVec3::new(1.0, 0.0, 0.0)), 0);
        // 50 mm up, past the wall and moving out: it clears the rim.
        assert_eq!(judge(DVec3::new(0.06, 0.0, 0.15), DVec3::new(1.0, 0.0, 0.0)), 0);
        // 50 mm up, outside but falling back toward the wall fast enough to land on it: undecided.
        assert_eq!(judge(DVec3::new(0.06, 0.0, 0.15), DVec3::new(-0.1, 0.0, 0.0)), 1);
        // Outside on the floor, rolling at 1 m/s: cannot rise 0.1 m.
        assert_eq!(judge(DVec3::new(0.08, 0.0, 0.0025), DVec3::new(1.0, 0.0, 0.0)), 0);
        // Outside just below the rim at 2 m/s moving in: could come back over it.
        assert_eq!(judge(DVec3::new(0.06, 0.0, 0.099), DVec3::new(-0.5, 0.0, 2.0)), 1);
        // The same moving out, or straight up: cannot turn back on its own.
        assert_eq!(judge(DVec3::new(0.06, 0.0, 0.099), DVec3::new(0.5, 0.0, 2.0)), 0);
        assert_eq!(judge(DVec3::new(0.06, 0.0, 0.099), DVec3::new(0.0, 0.0, 2.0)), 0);
        // Against the wall outside: undecided while it could rise.
        assert_eq!(judge(DVec3::new(0.051, 0.0, 0.099), DVec3::new(0.0, 0.0, 2.0)), 1);
        // 40 mm below the rim and 5 mm from the wall at 0.5 m/s: twice its 25-mm range exceeds
        // the 40.3 mm to the crest: undecided. On the axis the crest is 64 mm away: decided.
        assert_eq!(judge(DVec3::new(0.045, 0.0, 0.06), DVec3::new(0.0, 0.0, 0.5)), 1);
        assert_eq!(judge(DVec3::new(0.0, 0.0, 0.06), DVec3::new(0.0, 0.0, 0.5)), 0);
        // At 0.1 m/s: range 1 mm, decided.
        assert_eq!(judge(DVec3::new(0.045, 0.0, 0.06), DVec3::new(0.0, 0.0, 0.1)), 0);
        // Grains that did not start in the container are not judged.
        let none = tr.judge(&one(DVec3::new(0.06, 0.0, 0.099), DVec3::Z * 2.0), &C, &|_| false, 0.02, 1.0, 2.5e-3);
        assert_eq!(none.undecided, 0);
    }

    #[test]
    fn a_parabola_clears_the_rim_only_high_enough_above_it() {
        let s = 2.5e-3;
        // From the axis at 1 m/s, 20 mm above the rim, outward: at ρ = R + s after 52.5 ms it has
        // fallen 13.5 mm, 6.5 mm above the rim < 3 s = 7.5 mm.
        assert!(!clears_rim(&C, DVec3::new(0.0, 0.0, 0.12), DVec3::new(1.0, 0.0, 0.0), s));
        // 30 mm above: 16.5 mm above the rim there.
        assert!(clears_rim(&C, DVec3::new(0.0, 0.0, 0.13), DVec3::new(1.0, 0.0, 0.0), s));
        // Straight down outside the wall, away from it: clears.
        assert!(clears_rim(&C, DVec3::new(0.06, 0.0, 0.101), DVec3::new(0.0, 0.0, -1.0), s));
        // Straight down within a radius of the wall: does not.
        assert!(!clears_rim(&C, DVec3::new(0.051, 0.0, 0.2), DVec3::new(0.0, 0.0, -1.0), s));
    }

    #[test]
    fn the_projectile_is_decided_when_it_cannot_move_a_grain_radius() {
        let mut tr = ReachTracker::new(0.01, 0.0);
        let p = one(DVec3::new(0.0, 0.0, 0.05), DVec3::ZERO);
        for k in 1..=30 {
            // Steady 1e-3 m/s for the ~0.97 s left is ~1 mm, twice that is below 2.5 mm.
            tr.sample(&p, DVec3::new(0.0, 0.0, -1e-3), k as f64 * 1e-3);
        }
        assert!(!tr.judge(&p, &C, &|_| true, 0.03, 1.0, 2.5e-3).projectile_undecided);
        assert!(tr.judge(&p, &C, &|_| true, 0.03, 1.0, 0.5e-3).projectile_undecided);
    }
}
