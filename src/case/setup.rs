//! What every engine derives from a resolved case in the same way: the contact constants of each
//! pair, the material table of an impact world, the container as the metrics see it, and the
//! projectile's starting height over the bed.

use super::{Case, KtConvention};
use crate::bed::{GRAIN_MATERIAL, PROJECTILE_MATERIAL, Packing, WALL_MATERIAL, packing};
use crate::engine::{MaterialTable, PairLaw, Particles, ReducedMass};
use crate::metrics::{self, Container};
use crate::model::yade::{viscel_pair, yade_reduced_mass};
use crate::model::{Pair, PairConstants, damping_coefficient};

impl Case {
    /// The grain–projectile reduced mass (kg): the grain mass under the paper's convention,
    /// mM/(m + M) under `reduced_mass = "true"`.
    pub fn projectile_reduced_mass(&self) -> f64 {
        let m = self.bed.grain_mass;
        match self.projectile.reduced_mass {
            ReducedMass::Grain => m,
            ReducedMass::True => m * self.projectile.mass / (m + self.projectile.mass),
        }
    }

    /// The contact constants of `pair` (see [`PairConstants`]).
    pub fn pair_constants(&self, pair: Pair) -> PairConstants {
        let m = self.bed.grain_mass;
        let (mat, mu) = match pair {
            Pair::GrainGrain => (&self.materials.grain, m / 2.0),
            Pair::GrainWall => (&self.materials.wall, m),
            Pair::GrainProjectile => (&self.materials.projectile, self.projectile_reduced_mass()),
        };
        PairConstants {
            pair,
            kn: mat.kn,
            kt: mat.kt,
            mu,
            gamma_n: damping_coefficient(mat.eps_n, mat.kn, mu),
            gamma_t: damping_coefficient(mat.eps_t, mat.kt, mu),
            eps_n: mat.eps_n,
            eps_t: mat.eps_t,
            mu_s: mat.mu_s,
            mu_r: mat.mu_r,
            mu_t: mat.mu_t,
        }
    }

    /// The tangential stiffness YADE realises for each pair (grain–grain, grain–wall,
    /// grain–projectile; N/m) once its (tc, en, et) give the case's k_n and dashpots: the native
    /// engine's `contact.kt_convention = "yade"` ([`crate::model::yade`]).
    pub fn yade_kt(&self) -> Result<[f64; 3], String> {
        let sphere = self.projectile.is_sphere();
        let mut ks = [0.0; 3];
        for (k, pair) in ks.iter_mut().zip(Pair::ALL) {
            let m = yade_reduced_mass(pair, self.bed.grain_mass, self.projectile.mass, sphere);
            *k = viscel_pair(&self.pair_constants(pair), m)?.ks;
        }
        Ok(ks)
    }

    /// The material table of an impact world: 0 grain, 1 container, 2 projectile. With
    /// `contact.kt_convention = "yade"` each pair's k_t is YADE's k_s (the dashpots stay the case's).
    pub fn material_table(&self) -> MaterialTable {
        let mut laws = [&self.materials.grain, &self.materials.wall, &self.materials.projectile].map(PairLaw::from);
        if self.kt_convention == KtConvention::Yade {
            let ks = self.yade_kt().expect("checked when the case was resolved");
            for (law, k) in laws.iter_mut().zip(ks) {
                law.kt = k;
            }
        }
        let mut t = MaterialTable::uniform(3, laws[0]);
        t.set(GRAIN_MATERIAL, WALL_MATERIAL, laws[1]);
        t.set(GRAIN_MATERIAL, PROJECTILE_MATERIAL, laws[2]);
        t
    }

    /// The container as the metrics see it.
    pub fn container(&self) -> Container {
        Container { radius: self.bed.container_radius, height: self.bed.container_height, gravity: self.gravity }
    }

    /// The bed's packing (with its initial surface height) and the projectile tip's initial height
    /// (m): `start_gap` above the highest grain top under the footprint (within the projectile
    /// radius plus a grain radius of the impact axis), or above the mean surface if no grain is
    /// there; at `tip_height` above the floor if the case sets it. Every engine places the
    /// projectile with this.
    pub fn initial_tip(&self, grains: &Particles) -> (Packing, f64) {
        let pk = packing(grains, &self.bed);
        if let Some(z) = self.tip_height {
            return (pk, z);
        }
        let s = self.bed.grain_diameter / 2.0;
        let top = metrics::local_top(grains, self.impact_point, self.projectile.radius + s);
        let top = if top.is_finite() { top } else { pk.surface_height };
        (pk, top + self.start_gap)
    }
}
