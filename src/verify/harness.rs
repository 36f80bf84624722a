//! Small worlds for the verification checks: a few spheres, optional walls, no gravity unless
//! asked, one grain material (index 0) and one wall material (index 1).

use crate::engine::body::{Body, BodyPart, Prescribed};
use crate::engine::walls::{Plane, Shape};
use crate::engine::{MaterialTable, PairLaw, PairMaterial, Particles, World, WorldConfig};
use glam::DVec3;

/// Builder for a verification world.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Grain–grain material.
    pub grain: PairMaterial,
    /// Grain–wall material (defaults to the grain–grain one).
    pub wall: PairMaterial,
    /// Time step (s).
    pub h: f64,
    /// Gravity (m/s²).
    pub gravity: DVec3,
    /// Skin (m).
    pub skin: f64,
    /// World settings other than the above.
    pub cfg: WorldConfig,
    particles: Particles,
    bodies: Vec<Body>,
}

impl Scenario {
    /// A scenario with one material for every pair.
    pub fn new(mat: PairMaterial, h: f64) -> Self {
        Self {
            grain: mat,
            wall: mat,
            h,
            gravity: DVec3::ZERO,
            skin: 0.0,
            cfg: WorldConfig::default(),
            particles: Particles::default(),
            bodies: Vec::new(),
        }
    }

    /// Adds a grain at `pos` (m) with velocity `vel` (m/s), radius (m) and mass (kg).
    pub fn sphere(mut self, pos: DVec3, vel: DVec3, radius: f64, mass: f64) -> Self {
        self.particles.push(pos, vel, radius, mass, 0);
        self
    }

    /// Adds a fixed infinite plane through `origin` with normal `normal`.
    pub fn plane(mut self, origin: DVec3, normal: DVec3) -> Self {
        let part =
            BodyPart { shape: Shape::Plane(Plane { origin, normal: normal.normalize() }), material: 1, spin: 0.0 };
        self.bodies.push(Body::walls("plane", vec![part], Prescribed::default()));
        self
    }

    /// Adds a fixed wall of any primitive (world frame, lengths in m) with the wall material.
    pub fn wall(mut self, shape: Shape) -> Self {
        let part = BodyPart { shape: shape.normalized(), material: 1, spin: 0.0 };
        self.bodies.push(Body::walls("wall", vec![part], Prescribed::default()));
        self
    }

    /// Adds an arbitrary body.
    pub fn body(mut self, b: Body) -> Self {
        self.bodies.push(b);
        self
    }

    /// Sets a spin (rad/s) on the most recently added grain.
    pub fn spin(mut self, omega: DVec3) -> Self {
        if let Some(w) = self.particles.omega.last_mut() {
            *w = omega;
        }
        self
    }

    /// Builds the world (single-threaded pool not forced; callers may set threads).
    pub fn build(self) -> World {
        let mut mats = MaterialTable::uniform(2, PairLaw::from(&self.grain));
        mats.set(0, 1, PairLaw::from(&self.wall));
        let skin = if self.skin > 0.0 { self.skin } else { 0.1 * self.particles.max_radius().max(1e-9) };
        let cfg = WorldConfig { h: self.h, gravity: self.gravity, skin, ..self.cfg };
        World::new(self.particles, self.bodies, mats, cfg)
    }
}

/// Index (into the particle arrays) of the grain with permanent id `id`; particles may be
/// re-ordered by the neighbour list, ids are the order in which the scenario added them.
pub fn index_of(w: &World, id: u32) -> usize {
    w.particles.id.iter().position(|&i| i == id).expect("particle id present")
}

/// Summed contact reaction on body `b` (N) from the last force evaluation: minus the sum of the
/// forces its contacts exert on the grains.
pub fn body_reaction(w: &World, b: usize) -> DVec3 {
    w.bodies[b].force
}

/// Overlap history of one contact sampled at every step, with sub-step estimates of when the
/// contact began and ended (linear interpolation of the overlap through zero) and of the peak
/// overlap (parabola through the three samples around the maximum).
#[derive(Clone, Debug, Default)]
pub struct ContactTrace {
    /// (time s, overlap m) per step.
    pub samples: Vec<(f64, f64)>,
}

impl ContactTrace {
    /// Records one sample.
    pub fn push(&mut self, t: f64, overlap: f64) {
        self.samples.push((t, overlap));
    }

    /// Interpolated start and end times of the first contact (s).
    pub fn start_end(&self) -> Option<(f64, f64)> {
        let s = &self.samples;
        let first = s.iter().position(|x| x.1 > 0.0)?;
        if first == 0 {
            return None;
        }
        let last = first + s[first..].iter().position(|x| x.1 <= 0.0)? - 1;
        let cross = |a: (f64, f64), b: (f64, f64)| a.0 + (b.0 - a.0) * (-a.1) / (b.1 - a.1);
        Some((cross(s[first - 1], s[first]), cross(s[last], s[last + 1])))
    }

    /// Peak overlap (m), refined by a parabola through the largest sample and its neighbours.
    pub fn peak(&self) -> f64 {
        let s = &self.samples;
        let Some((k, _)) = s.iter().enumerate().max_by(|a, b| a.1.1.total_cmp(&b.1.1)) else {
            return 0.0;
        };
        if k == 0 || k + 1 >= s.len() {
            return s[k].1;
        }
        let (a, b, c) = (s[k - 1].1, s[k].1, s[k + 1].1);
        let denom = a - 2.0 * b + c;
        if denom == 0.0 {
            return b;
        }
        b - (a - c) * (a - c) / (8.0 * denom)
    }
}

/// A small deterministic pseudo-random generator (SplitMix64), so checks need no dependency and
/// give the same numbers on every platform.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    /// A vector with components uniform in [−a, a).
    pub fn vec(&mut self, a: f64) -> DVec3 {
        DVec3::new(self.range(-a, a), self.range(-a, a), self.range(-a, a))
    }
}
