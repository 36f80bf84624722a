//! The one metrics layer, used for every engine: it works on particle states only ([`Particles`]
//! snapshots, whichever code produced them) and the projectile's tip height.
//!
//! * Ejected mass by the paper's criterion (S14 §2.4; docs/model.md §10.5): grains below the rim outside the
//!   container radius, plus grains above the rim whose collisionless parabola lands outside.
//! * Surface height, penetration depth, crater profile.
//! * Speeds and angles of ejecta as they cross the rim plane upward.
//! * The `reach` stop rule's judgement of what each grain can still do ([`reach`]).

pub mod reach;

use crate::engine::Particles;
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};

/// The container as the metrics see it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Container {
    /// Inner radius R (m).
    pub radius: f64,
    /// Rim height H (m).
    pub height: f64,
    /// Gravity magnitude (m/s²), for ballistic predictions.
    pub gravity: f64,
}

/// Fate of one grain under the paper's criterion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fate {
    /// Inside the container (or predicted to land inside).
    Inside,
    /// Outside the container below the rim (on the floor).
    Out,
    /// Above the rim, predicted to land outside the container.
    Flying,
}

impl Container {
    /// Where a grain at `x` with velocity `v` ends up (paper criterion).
    pub fn fate(&self, x: DVec3, v: DVec3) -> Fate {
        let r2 = self.radius * self.radius;
        if x.z < self.height {
            return if x.x * x.x + x.y * x.y > r2 { Fate::Out } else { Fate::Inside };
        }
        match self.landing(x, v) {
            Some(p) if p.x * p.x + p.y * p.y <= r2 => Fate::Inside,
            Some(_) => Fate::Flying,
            None => Fate::Flying, // never comes back down (g = 0 and moving up)
        }
    }

    /// Where the collisionless parabola from (x, v) crosses the rim plane downward, or None if it
    /// never does.
    pub fn landing(&self, x: DVec3, v: DVec3) -> Option<DVec3> {
        let dz = x.z - self.height;
        let g = self.gravity;
        let t = if g > 0.0 {
            (v.z + (v.z * v.z + 2.0 * g * dz.max(0.0)).sqrt()) / g
        } else if v.z < 0.0 {
            dz.max(0.0) / -v.z
        } else {
            return None;
        };
        Some(DVec3::new(x.x + v.x * t, x.y + v.y * t, self.height))
    }

    /// Whether a grain that started at `x0` (m) belongs to the bed: inside the container radius.
    /// A grain the bed preparation left outside (one bounced onto the floor while the bed
    /// re-settled) is never counted as ejecta.
    pub fn holds(&self, x0: DVec3) -> bool {
        x0.x * x0.x + x0.y * x0.y <= self.radius * self.radius
    }

    /// Time (s) until the grain at (x, v), above the rim, reaches the rim plane on its parabola.
    pub fn time_to_rim(&self, x: DVec3, v: DVec3) -> f64 {
        let dz = (x.z - self.height).max(0.0);
        let g = self.gravity;
        if g > 0.0 {
            (v.z + (v.z * v.z + 2.0 * g * dz).sqrt()) / g
        } else if v.z < 0.0 {
            dz / -v.z
        } else {
            f64::INFINITY
        }
    }
}

/// Ejected mass and counts at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EjectaTally {
    /// Total ejected mass (kg): grains out plus grains flying outside.
    pub mass: f64,
    /// Grains outside below the rim.
    pub n_out: usize,
    /// Grains above the rim predicted to land outside.
    pub n_flying: usize,
}

/// Ejected mass of a state (paper criterion) over the grains that started in the container:
/// `initial` gives a grain's starting position (m) by id, and a grain that started outside
/// ([`Container::holds`]) is left out; grains it does not know count.
pub fn ejected(p: &Particles, c: &Container, initial: &dyn Fn(u32) -> Option<DVec3>) -> EjectaTally {
    let mut t = EjectaTally::default();
    for i in 0..p.len() {
        match bed_grain_fate(p, c, initial, i) {
            None | Some(Fate::Inside) => {}
            Some(Fate::Out) => {
                t.n_out += 1;
                t.mass += p.mass[i];
            }
            Some(Fate::Flying) => {
                t.n_flying += 1;
                t.mass += p.mass[i];
            }
        }
    }
    t
}

/// Ids of the grains [`ejected`] counts, ascending.
pub fn ejected_ids(p: &Particles, c: &Container, initial: &dyn Fn(u32) -> Option<DVec3>) -> Vec<u32> {
    let mut ids: Vec<u32> = (0..p.len())
        .filter(|&i| matches!(bed_grain_fate(p, c, initial, i), Some(Fate::Out | Fate::Flying)))
        .map(|i| p.id[i])
        .collect();
    ids.sort_unstable();
    ids
}

/// The fate of grain `i`, or `None` if it did not start in the container.
fn bed_grain_fate(p: &Particles, c: &Container, initial: &dyn Fn(u32) -> Option<DVec3>, i: usize) -> Option<Fate> {
    if initial(p.id[i]).is_some_and(|x0| !c.holds(x0)) {
        return None;
    }
    Some(c.fate(p.pos[i], p.vel[i]))
}

/// Mean surface height (m): the xy plane is cut into square columns of edge `cell` (m); each
/// column's top is the highest grain top (z + s); the mean is over columns whose centre lies within
/// `radius` (m) of `centre` (x, y) and which hold at least one grain.
pub fn surface_height(p: &Particles, radius: f64, cell: f64, centre: [f64; 2]) -> f64 {
    let tops = column_tops(p, cell, centre, radius);
    if tops.is_empty() {
        return f64::NAN;
    }
    tops.values().map(|t| t.1).sum::<f64>() / tops.len() as f64
}

/// Column tops: key (ix, iy) → (column centre distance from `centre` (m), top height (m)), in key
/// order so that sums over columns are reproducible run to run.
fn column_tops(p: &Particles, cell: f64, centre: [f64; 2], radius: f64) -> BTreeMap<(i64, i64), (f64, f64)> {
    let mut tops: BTreeMap<(i64, i64), (f64, f64)> = BTreeMap::new();
    for i in 0..p.len() {
        let x = p.pos[i];
        let ix = ((x.x - centre[0]) / cell).floor() as i64;
        let iy = ((x.y - centre[1]) / cell).floor() as i64;
        let cx = (ix as f64 + 0.5) * cell;
        let cy = (iy as f64 + 0.5) * cell;
        let rc = (cx * cx + cy * cy).sqrt();
        if rc > radius {
            continue;
        }
        let top = x.z + p.radius[i];
        let e = tops.entry((ix, iy)).or_insert((rc, f64::NEG_INFINITY));
        e.1 = e.1.max(top);
    }
    tops
}

/// Highest grain top (m) among grains whose centre is within `radius` (m) of the vertical line
/// through `point` (x, y).
pub fn local_top(p: &Particles, point: [f64; 2], radius: f64) -> f64 {
    (0..p.len())
        .filter(|&i| {
            let dx = p.pos[i].x - point[0];
            let dy = p.pos[i].y - point[1];
            dx * dx + dy * dy <= radius * radius
        })
        .map(|i| p.pos[i].z + p.radius[i])
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Surface height against distance from the impact axis: bins of width `bin` (m) out to `r_max`
/// (m); each entry is (bin centre radius m, mean column top m, columns in the bin). Columns
/// of edge `bin` containing no grain are skipped.
pub fn crater_profile(p: &Particles, axis: [f64; 2], bin: f64, r_max: f64) -> Vec<(f64, f64, usize)> {
    let tops = column_tops(p, bin, axis, r_max);
    let nb = (r_max / bin).ceil() as usize;
    let mut acc = vec![(0.0, 0usize); nb];
    for (rc, top) in tops.values() {
        let k = ((rc / bin) as usize).min(nb.saturating_sub(1));
        acc[k].0 += top;
        acc[k].1 += 1;
    }
    acc.iter()
        .enumerate()
        .filter(|(_, a)| a.1 > 0)
        .map(|(k, a)| ((k as f64 + 0.5) * bin, a.0 / a.1 as f64, a.1))
        .collect()
}

/// One grain's crossing of the rim plane upward.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    /// Grain id.
    pub id: u32,
    /// Time of the sample at which the crossing was seen (s).
    pub t: f64,
    /// Speed (m/s).
    pub speed: f64,
    /// Angle of the velocity above the horizontal (degrees).
    pub angle_deg: f64,
    /// Distance from the impact axis (m).
    pub r: f64,
}

/// Records, once per grain, the velocity with which grains rise through the rim plane inside the
/// container radius (ejecta launch speeds and angles; S14's announced future work).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct CrossingTracker {
    below: HashMap<u32, bool>,
    /// Crossings seen so far, in the order they were seen.
    pub crossings: Vec<Crossing>,
}

impl CrossingTracker {
    /// Updates with a state at time `t`; the impact axis is at `axis` (x, y).
    pub fn update(&mut self, p: &Particles, c: &Container, t: f64, axis: [f64; 2]) {
        for i in 0..p.len() {
            let x = p.pos[i];
            let id = p.id[i];
            let now_below = x.z < c.height;
            let r_axis = ((x.x - axis[0]).powi(2) + (x.y - axis[1]).powi(2)).sqrt();
            let inside = x.x * x.x + x.y * x.y <= c.radius * c.radius;
            if let Some(was_below) = self.below.insert(id, now_below)
                && was_below
                && !now_below
                && inside
                && p.vel[i].z > 0.0
                && !self.crossings.iter().any(|k| k.id == id)
            {
                let v = p.vel[i];
                let horiz = (v.x * v.x + v.y * v.y).sqrt();
                self.crossings.push(Crossing {
                    id,
                    t,
                    speed: v.length(),
                    angle_deg: v.z.atan2(horiz).to_degrees(),
                    r: r_axis,
                });
            }
        }
    }
}

/// Histogram of values: (bin lower edge, count) for bins of width `w` from `lo`.
pub fn histogram(values: impl Iterator<Item = f64>, lo: f64, w: f64, n: usize) -> Vec<(f64, usize)> {
    let mut h = vec![0usize; n];
    for v in values {
        let k = ((v - lo) / w).floor();
        if k >= 0.0 && (k as usize) < n {
            h[k as usize] += 1;
        }
    }
    h.into_iter().enumerate().map(|(k, c)| (lo + k as f64 * w, c)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c() -> Container {
        Container { radius: 0.1, height: 0.15, gravity: 9.81 }
    }

    #[test]
    fn grain_on_the_floor_outside_is_ejected() {
        assert_eq!(c().fate(DVec3::new(0.2, 0.0, 0.0025), DVec3::ZERO), Fate::Out);
        assert_eq!(c().fate(DVec3::new(0.05, 0.0, 0.0025), DVec3::ZERO), Fate::Inside);
    }

    /// Regression: the paper bed's re-settle left one grain bouncing on the floor outside the
    /// container (r = 144 mm), and every run of that bed counted its 0.163 g as ejecta from t = 0.
    #[test]
    fn a_grain_that_started_outside_is_never_ejecta() {
        let mut p = Particles::default();
        p.push(DVec3::new(0.144, 0.0, 0.0099), DVec3::new(0.8, 0.0, 0.0), 0.0025, 1.63e-4, 0);
        p.push(DVec3::new(0.15, 0.0, 0.0025), DVec3::ZERO, 0.0025, 1.63e-4, 0);
        let start = [DVec3::new(0.144, 0.0, 0.0099), DVec3::new(0.05, 0.0, 0.05)];
        let initial = |id: u32| start.get(id as usize).copied();
        let t = ejected(&p, &c(), &initial);
        assert_eq!((t.n_out, t.mass), (1, 1.63e-4), "only the grain that left the container counts");
        assert_eq!(ejected(&p, &c(), &|_| None).n_out, 2, "grains of unknown start count");
    }

    #[test]
    fn ballistic_landing_matches_the_parabola() {
        // launched from the rim plane at 45° with 2 m/s: range v² sin(2θ)/g = 0.4077 m
        let v = 2.0 / 2f64.sqrt();
        let l = c().landing(DVec3::new(0.0, 0.0, 0.15), DVec3::new(v, 0.0, v)).unwrap();
        assert!((l.x - 4.0 / 9.81).abs() < 1e-12);
        assert_eq!(c().fate(DVec3::new(0.0, 0.0, 0.15 + 1e-9), DVec3::new(v, 0.0, v)), Fate::Flying);
        // a grain resting on top of the heap above the rim stays inside
        assert_eq!(c().fate(DVec3::new(0.0, 0.0, 0.16), DVec3::ZERO), Fate::Inside);
    }

    #[test]
    fn surface_of_a_single_layer() {
        let mut p = Particles::default();
        for i in 0..10 {
            for j in 0..10 {
                p.push(DVec3::new(i as f64 * 0.01 - 0.045, j as f64 * 0.01 - 0.045, 0.1), DVec3::ZERO, 0.0025, 1e-4, 0);
            }
        }
        let s = surface_height(&p, 0.03, 0.01, [0.0, 0.0]);
        assert!((s - 0.1025).abs() < 1e-12);
    }
}
