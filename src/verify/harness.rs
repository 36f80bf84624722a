//! Small worlds for the verification checks: a few spheres, optional walls, no gravity unless
//! asked, one grain material (index 0) and one wall material (index 1).

use crate::engine::body::{Body, BodyPart, Prescribed};
use crate::engine::walls::{Cylinder, Disk, Plane, Shape};
use crate::engine::{MaterialTable, PairLaw, PairMaterial, Particles, World, WorldConfig};
use glam::DVec3;

/// Builder for a verification world.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Grain–grain material.
    pub grain: PairMaterial,
    /// Grain–wall material (defaults to the grain–grain one).
    pub wall: PairMaterial,
    /// Grain–wall materials of walls added with [`Scenario::wall_with`] (material indices 2, 3, …).
    pub extra_walls: Vec<PairMaterial>,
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
            extra_walls: Vec::new(),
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

    /// Adds a fixed wall whose grain–wall law is `mat` (a material index of its own).
    pub fn wall_with(mut self, shape: Shape, mat: PairMaterial) -> Self {
        self.extra_walls.push(mat);
        let part = BodyPart { shape: shape.normalized(), material: 1 + self.extra_walls.len() as u16, spin: 0.0 };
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
        let mut mats = MaterialTable::uniform(2 + self.extra_walls.len(), PairLaw::from(&self.grain));
        mats.set(0, 1, PairLaw::from(&self.wall));
        for (k, m) in self.extra_walls.iter().enumerate() {
            mats.set(0, 2 + k as u16, PairLaw::from(m));
        }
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

/// A small granular bed poured into a cylindrical container (a [`Cylinder`] side wall on a
/// [`Disk`] floor at z = 0): layers of grains on a square lattice of spacing a, every other layer
/// shifted by (a/2, a/2) so that each grain sits over a hollow of the layer below (body-centred
/// stacking), with random horizontal jitter; each grain is lowered onto those already placed
/// until it is 1 % clear of them, so the bed needs little settling under gravity by the caller
/// ([`settle`]). The real bed preparation lives elsewhere;
/// this is the verification suite's own small bed.
#[derive(Clone, Debug)]
pub struct BedSpec {
    /// Grain radius (m).
    pub grain_radius: f64,
    /// Grain mass (kg).
    pub grain_mass: f64,
    /// Inner radius of the container (m); its height is twice the initial lattice height.
    pub container_radius: f64,
    /// Number of grains.
    pub n_grains: usize,
    /// In-plane lattice spacing a as a multiple of the grain diameter (1 < a/2s < √2).
    pub spacing: f64,
    /// Random horizontal jitter as a fraction of the free gap between lattice neighbours.
    pub jitter: f64,
    /// Seed of the jitter.
    pub seed: u64,
    /// Grain–grain material; the container uses the wall material of the scenario.
    pub grain: PairMaterial,
    /// Grain–wall material of the scenario's other walls and bodies (material 1).
    pub wall: PairMaterial,
    /// Grain–container material (floor and side wall, materials 2 and 3).
    pub container: PairMaterial,
    /// Time step (s).
    pub h: f64,
    /// Gravity (m/s², along −z).
    pub gravity: f64,
}

impl BedSpec {
    /// The scenario: container and grains at their lattice positions, at rest.
    pub fn scenario(&self) -> Scenario {
        let r = self.grain_radius;
        let a = 2.0 * r * self.spacing;
        let free = (0.5 * (a - 2.0 * r) * self.jitter).max(0.0);
        let dz = (4.0 * r * r - 0.5 * a * a).max(0.0).sqrt();
        let mut rng = Rng::new(self.seed);
        let reach = self.container_radius - 1.01 * r;
        let n_side = (reach / a).ceil() as i64 + 1;
        let sites = |shift: f64| {
            let mut out = Vec::new();
            for i in -n_side..=n_side {
                for j in -n_side..=n_side {
                    let (x, y) = ((i as f64 + shift) * a, (j as f64 + shift) * a);
                    if x.hypot(y) <= reach {
                        out.push((x, y));
                    }
                }
            }
            out
        };
        let (even, odd) = (sites(0.0), sites(0.5));
        let layers = 2 * self.n_grains.div_ceil(even.len() + odd.len()) + 1;
        let height = 2.0 * (layers as f64 * dz + 2.0 * r);
        let mut sc = Scenario::new(self.grain, self.h);
        sc.wall = self.wall;
        sc.gravity = DVec3::new(0.0, 0.0, -self.gravity);
        sc.skin = 0.2 * r;
        let floor = Disk { origin: DVec3::ZERO, normal: DVec3::Z, radius: self.container_radius, hole_radius: 0.0 };
        let side = Cylinder {
            origin: DVec3::new(0.0, 0.0, 0.5 * height),
            axis: DVec3::Z,
            radius: self.container_radius,
            length: height,
            taper: 0.0,
        };
        sc = sc.wall_with(Shape::Disk(floor), self.container).wall_with(Shape::Cylinder(side), self.container);
        // Each grain is lowered onto the grains already placed: the lowest height at which it
        // is 1 % clear of all of them (and of the floor).
        let clear = 2.02 * r;
        let mut placed: Vec<DVec3> = Vec::with_capacity(self.n_grains);
        'fill: for k in 0..layers {
            let layer = if k % 2 == 0 { &even } else { &odd };
            for &(x, y) in layer {
                if placed.len() >= self.n_grains {
                    break 'fill;
                }
                let (x, y) = (x + rng.range(-free, free), y + rng.range(-free, free));
                let z = placed
                    .iter()
                    .filter_map(|q| {
                        let d2 = (q.x - x).powi(2) + (q.y - y).powi(2);
                        (d2 < clear * clear).then(|| q.z + (clear * clear - d2).sqrt())
                    })
                    .fold(1.01 * r, f64::max);
                placed.push(DVec3::new(x, y, z));
            }
        }
        for p in placed {
            sc = sc.sphere(p, DVec3::ZERO, r, self.grain_mass);
        }
        sc
    }
}

/// Runs `w` for at least `min_steps` steps and then until its grains' kinetic energy
/// (translational + rotational) per grain is below `ke_per_grain` (J), checking every `every`
/// steps, for at most `max_steps` steps. After `min_steps`, every check that finds the energy
/// still too high multiplies all grain velocities and spins by `quench` (1 = no quenching; a bed
/// preparation shortcut that removes the slowly decaying residual motion of a packing). Returns
/// the steps taken and the final kinetic energy (J).
pub fn settle(w: &mut World, ke_per_grain: f64, min_steps: u64, every: u64, max_steps: u64, quench: f64) -> (u64, f64) {
    let n = w.particles.len().max(1) as f64;
    let mut steps = 0;
    loop {
        w.run_steps(every).expect("settling bed does not diverge");
        steps += every;
        let ke = w.kinetic_energy();
        if (steps >= min_steps && ke / n < ke_per_grain) || steps >= max_steps {
            return (steps, ke);
        }
        if steps >= min_steps && quench != 1.0 {
            for v in w.particles.vel.iter_mut().chain(w.particles.omega.iter_mut()) {
                *v *= quench;
            }
        }
    }
}
