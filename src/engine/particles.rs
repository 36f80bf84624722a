//! Struct-of-arrays particle state (f64, SI units). Solid spheres: I = (2/5) m s².

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// All grains of a simulation, one entry per particle in each array.
///
/// The array order changes when the neighbour list re-sorts particles for locality; `id` is the
/// permanent identity of each particle (its index in the bed file).
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Particles {
    /// Permanent particle identifier.
    pub id: Vec<u32>,
    /// Centre position r (m).
    pub pos: Vec<DVec3>,
    /// Velocity v (m/s): v_n between steps, v_{n+1/2} inside a step.
    pub vel: Vec<DVec3>,
    /// Spin ω (rad/s).
    pub omega: Vec<DVec3>,
    /// Contact force of the last force evaluation (N), gravity excluded.
    pub force: Vec<DVec3>,
    /// Contact torque of the last force evaluation (N m).
    pub torque: Vec<DVec3>,
    /// Radius s (m).
    pub radius: Vec<f64>,
    /// Mass m (kg).
    pub mass: Vec<f64>,
    /// Material index of the grain (into the run's material table).
    pub material: Vec<u16>,
    /// Consecutive steps the grain has stayed within the sleep distance of its anchor; it sleeps
    /// once this reaches the sleep length (see [`super::world::Sleep`]). Always 0 with sleeping
    /// off.
    pub quiet: Vec<u32>,
    /// Sleep anchor (m): where the grain's current quiet stretch began. Empty with sleeping off,
    /// one per grain with it on (filled with the positions when sleeping starts).
    pub anchor: Vec<DVec3>,
    /// Identifier the next pushed particle receives.
    pub next_id: u32,
}

impl Particles {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Appends one particle at rest-free state with given position (m), velocity (m/s), radius (m),
    /// mass (kg) and material index; its id is the next integer.
    pub fn push(&mut self, pos: DVec3, vel: DVec3, radius: f64, mass: f64, material: u16) {
        self.id.push(self.next_id);
        self.next_id += 1;
        self.pos.push(pos);
        self.vel.push(vel);
        self.omega.push(DVec3::ZERO);
        self.force.push(DVec3::ZERO);
        self.torque.push(DVec3::ZERO);
        self.radius.push(radius);
        self.mass.push(mass);
        self.material.push(material);
        self.quiet.push(0);
        if !self.anchor.is_empty() {
            self.anchor.push(pos);
        }
    }

    /// Moment of inertia of particle `i`, (2/5) m s² (kg m²).
    #[inline]
    pub fn inertia(&self, i: usize) -> f64 {
        0.4 * self.mass[i] * self.radius[i] * self.radius[i]
    }

    /// Reorders every array so that new index `k` holds old particle `perm[k]`.
    pub fn permute(&mut self, perm: &[u32]) {
        fn apply<T: Copy>(v: &mut Vec<T>, perm: &[u32]) {
            let out: Vec<T> = perm.iter().map(|&p| v[p as usize]).collect();
            *v = out;
        }
        apply(&mut self.id, perm);
        apply(&mut self.pos, perm);
        apply(&mut self.vel, perm);
        apply(&mut self.omega, perm);
        apply(&mut self.force, perm);
        apply(&mut self.torque, perm);
        apply(&mut self.radius, perm);
        apply(&mut self.mass, perm);
        apply(&mut self.material, perm);
        apply(&mut self.quiet, perm);
        if !self.anchor.is_empty() {
            apply(&mut self.anchor, perm);
        }
    }

    /// Keeps only the particles for which `keep(index)` is true (order preserved).
    pub fn retain(&mut self, keep: &[bool]) {
        let perm: Vec<u32> = (0..self.len() as u32).filter(|&i| keep[i as usize]).collect();
        self.permute(&perm);
    }

    /// Largest radius (m), 0 if empty.
    pub fn max_radius(&self) -> f64 {
        self.radius.iter().copied().fold(0.0, f64::max)
    }

    /// Smallest radius (m), +∞ if empty.
    pub fn min_radius(&self) -> f64 {
        self.radius.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// Indices sorted by permanent id (for output in bed-file order).
    pub fn order_by_id(&self) -> Vec<usize> {
        let mut idx: Vec<usize> = (0..self.len()).collect();
        idx.sort_by_key(|&i| self.id[i]);
        idx
    }

    /// Releases the arrays' spare capacity (arrays decoded from a checkpoint are allocated by
    /// doubling and hold up to twice their length); their contents are unchanged.
    pub fn shrink_to_fit(&mut self) {
        self.id.shrink_to_fit();
        for v in [&mut self.pos, &mut self.vel, &mut self.omega, &mut self.force, &mut self.torque, &mut self.anchor] {
            v.shrink_to_fit();
        }
        self.radius.shrink_to_fit();
        self.mass.shrink_to_fit();
        self.material.shrink_to_fit();
        self.quiet.shrink_to_fit();
    }

    /// Approximate heap memory of the particle arrays (bytes).
    pub fn heap_bytes(&self) -> usize {
        self.id.capacity() * 4
            + (self.pos.capacity()
                + self.vel.capacity()
                + self.omega.capacity()
                + self.force.capacity()
                + self.torque.capacity())
                * 24
            + (self.radius.capacity() + self.mass.capacity()) * 8
            + self.material.capacity() * 2
            + self.quiet.capacity() * 4
            + self.anchor.capacity() * 24
    }
}
