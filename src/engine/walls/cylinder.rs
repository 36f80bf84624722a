//! Finite open-ended cylinder, frustum or cone wall (docs/model.md §8.2 item 6):
//! two-sided, zero thickness, no end caps.
//!
//! O is the midpoint of the axis, N̂ points from the wide end to the narrow
//! end, R is the wide-end radius, L the length and τ the taper; the narrow
//! radius is R_τ = R(1 − τ) (docs/model.md §8.2 and §14 item 3: τ = 0 is a plain
//! cylinder, τ = 1 a cone with its apex at O + (L/2) N̂).
//!
//! The surface is the revolution of the meridional segment from
//! P_wide = (z = −L/2, t = R) to P_narrow = (z = L/2, t = R_τ) in the
//! half-plane (z = ρ·N̂, t = |ρ_T|) containing p. For t > 0 the closest point
//! is the closest point of that segment (S12 Eqs. A.2–A.5), since any other
//! azimuth is farther. L = 0 gives a ring (τ = 0) or a flat annulus (τ > 0);
//! R = 0 gives a segment along the axis.
//!
//! On the axis (t = 0) the distance to a surface point no longer depends on
//! its azimuth: the closest points form the circle of radius t_c at height
//! z_c, where (z_c, t_c) is the closest point of the segment to (z, 0). Then:
//! * t_c = 0 (a cone's apex, or R = 0): that single axial point is returned;
//! * z_c = z (the circle lies in p's own plane, e.g. a plain cylinder with
//!   |z| ≤ L/2, or a frustum with p level with its narrow rim): the radial
//!   pulls cancel and `None` is returned;
//! * otherwise the axial phantom point p + sign(z_c − z)·√((z_c − z)² + t_c²) N̂.
//!
//! Inside a cone the circle is always nearer the apex than p (z_c > z), so an
//! on-axis particle is pushed towards the wide end, as the real ring of
//! contacts would push it. docs/model.md §8.2 says "only tapered cylinders push an
//! on-axis particle", but a plain cylinder's end rim, seen from the axis beyond
//! that end, is the same ring of equidistant points as a disk's hole rim, for
//! which docs/model.md §8.2 prescribes the phantom point; its own formula for the
//! narrow end (contact iff R_τ² + (ρ_N − L/2)² ≤ s²) covers τ = 0 too. This
//! module therefore treats both ends of a plain cylinder like the disk hole,
//! and returns `None` only where the net pull really vanishes.

use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// An open finite cylinder / frustum / cone about the axis through `origin`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cylinder {
    /// Midpoint of the axis (metres).
    pub origin: DVec3,
    /// Axis direction from the wide end to the narrow end (dimensionless;
    /// unit after `normalized`).
    pub axis: DVec3,
    /// Wide-end radius R (metres), >= 0.
    pub radius: f64,
    /// Length L along the axis (metres), >= 0.
    pub length: f64,
    /// Taper τ in [0, 1] (dimensionless): narrow-end radius R(1 − τ); 0 is a
    /// plain cylinder, 1 a cone.
    pub taper: f64,
}

impl Cylinder {
    /// Narrow-end radius R_τ = R(1 − τ) (metres).
    pub fn narrow_radius(&self) -> f64 {
        self.radius * (1.0 - self.taper)
    }

    /// Meridional end points (z, t) of the wide and narrow rims (metres).
    fn meridian(&self) -> ((f64, f64), (f64, f64)) {
        let half = 0.5 * self.length;
        ((-half, self.radius), (half, self.narrow_radius()))
    }

    /// Closest point Q (metres) of the surface to `p` (metres) if |p − Q| <
    /// `reach` (metres); for p on the axis the axial point, the axial phantom
    /// point or `None` as described in the module docs.
    pub fn closest_point(&self, p: DVec3, reach: f64) -> Option<DVec3> {
        let n = self.axis;
        let rho = p - self.origin;
        let z = rho.dot(n);
        let rho_t = rho - z * n;
        let t = rho_t.length();
        let (wide, narrow) = self.meridian();
        let (zc, tc) = super::closest_on_segment_2d((z, t), wide, narrow);
        let scale = rho.length() + self.radius + self.length;
        if t > super::AXIS_REL_TOL * scale {
            return super::within(p, self.origin + zc * n + (tc / t) * rho_t, reach);
        }
        super::axial_query(p, n, zc - z, tc, scale, reach)
    }

    /// Largest x·`dir` (metres) over the surface (`dir` unit): the larger of
    /// the two rim circles' supports, C·dir + r |dir_T|.
    pub fn support(&self, dir: DVec3) -> f64 {
        let half = 0.5 * self.length;
        let dt = super::perpendicular(dir, self.axis).length();
        let along = self.origin.dot(dir);
        let na = self.axis.dot(dir);
        let wide = along - half * na + self.radius * dt;
        let narrow = along + half * na + self.narrow_radius() * dt;
        wide.max(narrow)
    }

    /// Enclosing sphere (centre, radius in metres): centred on O with radius
    /// √((L/2)² + R²), which holds both rims.
    pub fn bounding_sphere(&self) -> (DVec3, f64) {
        (self.origin, (0.5 * self.length).hypot(self.radius))
    }

    /// Err unless the vectors are finite, the axis non-zero, radius and
    /// length finite and >= 0, and taper in [0, 1].
    pub fn validate(&self) -> Result<(), String> {
        super::check_finite("cylinder", "origin", self.origin)?;
        super::check_direction("cylinder", "axis", self.axis)?;
        super::check_non_negative("cylinder", "radius", self.radius)?;
        super::check_non_negative("cylinder", "length", self.length)?;
        if !(0.0..=1.0).contains(&self.taper) {
            return Err(format!("cylinder taper must be in [0, 1], got {}", self.taper));
        }
        Ok(())
    }

    /// The same cylinder with a unit axis.
    pub fn normalized(&self) -> Cylinder {
        Cylinder { axis: self.axis.normalize(), ..self.clone() }
    }

    /// The cylinder moved by x → `rotation` * x + `translation` (metres).
    pub fn transformed(&self, rotation: DQuat, translation: DVec3) -> Cylinder {
        Cylinder { origin: rotation * self.origin + translation, axis: rotation * self.axis, ..self.clone() }
    }
}

#[cfg(test)]
mod tests {
    //! Tests of the cylinder / frustum / cone: hand-computed closest points on
    //! the lateral face from inside and outside, at the rims, on a cone's
    //! slant, for the ring (L = 0) and segment (R = 0) limits, and all on-axis
    //! cases (plain cylinder inside: none; beyond an end: phantom; cone apex;
    //! inside a cone: phantom towards the apex side; frustum level with its
    //! narrow rim: none); (property tests) Q lies on the meridional segment,
    //! no densely sampled surface point is closer, support and bounding sphere
    //! bound the samples, and `transformed` commutes with the query.

    use super::super::Shape;
    use super::super::test_support::{SLACK, basis, check_samples, close, point, rigid, unit};
    use super::*;
    use proptest::prelude::*;

    /// Axis along +z through the origin, R = 1, L = 2.
    fn cyl(taper: f64) -> Cylinder {
        Cylinder { origin: DVec3::ZERO, axis: DVec3::Z, radius: 1.0, length: 2.0, taper }
    }

    fn q(c: &Cylinder, p: DVec3) -> Option<DVec3> {
        c.closest_point(p, f64::INFINITY)
    }

    fn assert_near(a: Option<DVec3>, b: DVec3) {
        let a = a.expect("expected a contact");
        assert!(a.distance(b) < 1e-14, "{a} != {b}");
    }

    #[test]
    fn plain_cylinder_face_from_inside_and_outside() {
        assert_near(q(&cyl(0.0), DVec3::new(0.5, 0.0, 0.3)), DVec3::new(1.0, 0.0, 0.3));
        assert_near(q(&cyl(0.0), DVec3::new(0.0, -3.0, -0.4)), DVec3::new(0.0, -1.0, -0.4));
    }

    #[test]
    fn plain_cylinder_beyond_end_gives_rim_point() {
        assert_near(q(&cyl(0.0), DVec3::new(2.0, 0.0, 3.0)), DVec3::new(1.0, 0.0, 1.0));
        assert_near(q(&cyl(0.0), DVec3::new(0.0, 0.5, -1.5)), DVec3::new(0.0, 1.0, -1.0));
    }

    #[test]
    fn cone_slant_point_is_foot_of_perpendicular() {
        // Meridian (−1, 1)–(1, 0); from (z, t) = (1, 1): c = 0.8, foot (0.6, 0.2).
        assert_near(q(&cyl(1.0), DVec3::new(1.0, 0.0, 1.0)), DVec3::new(0.2, 0.0, 0.6));
    }

    #[test]
    fn frustum_narrow_radius_is_one_minus_taper() {
        let c = cyl(0.25);
        assert_eq!(c.narrow_radius(), 0.75);
        // Beyond the narrow end, off axis: the narrow rim point.
        assert_near(q(&c, DVec3::new(0.0, 2.0, 5.0)), DVec3::new(0.0, 0.75, 1.0));
    }

    #[test]
    fn plain_cylinder_on_axis_inside_has_no_contact() {
        assert_eq!(q(&cyl(0.0), DVec3::new(0.0, 0.0, 0.5)), None);
        assert_eq!(q(&cyl(0.0), DVec3::ZERO), None);
    }

    #[test]
    fn plain_cylinder_on_axis_beyond_end_gives_rim_phantom_point() {
        // Rim at z = 1, radius 1, from (0, 0, 2): distance √2, on the −z side.
        let d = 2.0_f64.sqrt();
        assert_near(q(&cyl(0.0), DVec3::new(0.0, 0.0, 2.0)), DVec3::new(0.0, 0.0, 2.0 - d));
        assert_near(q(&cyl(0.0), DVec3::new(0.0, 0.0, -2.0)), DVec3::new(0.0, 0.0, -2.0 + d));
        assert_eq!(cyl(0.0).closest_point(DVec3::new(0.0, 0.0, 2.0), 1.4), None);
    }

    #[test]
    fn cone_on_axis_beyond_apex_gives_apex() {
        assert_near(q(&cyl(1.0), DVec3::new(0.0, 0.0, 1.5)), DVec3::new(0.0, 0.0, 1.0));
        assert_eq!(cyl(1.0).closest_point(DVec3::new(0.0, 0.0, 1.5), 0.5), None);
        assert!(cyl(1.0).closest_point(DVec3::new(0.0, 0.0, 1.5), 0.5001).is_some());
    }

    #[test]
    fn cone_on_axis_inside_gives_phantom_point_towards_apex() {
        // From (0, 0): foot (0.2, 0.4), distance √0.2 = 1/√5, the distance from
        // the axis point to the slant line z + 2t = 1.
        let d = 0.2_f64.sqrt();
        assert_near(q(&cyl(1.0), DVec3::ZERO), DVec3::new(0.0, 0.0, d));
        // Just inside the apex: foot still ahead of p.
        let p = DVec3::new(0.0, 0.0, 0.9);
        let qq = q(&cyl(1.0), p).unwrap();
        assert!(qq.z > p.z);
        assert!((qq.distance(p) - 0.1 / 5.0_f64.sqrt()).abs() < 1e-14);
    }

    #[test]
    fn cone_on_axis_below_base_gives_wide_rim_phantom_point() {
        // Wide rim (−1, 1) from (−3, 0): distance √5, on the +z side.
        let d = 5.0_f64.sqrt();
        assert_near(q(&cyl(1.0), DVec3::new(0.0, 0.0, -3.0)), DVec3::new(0.0, 0.0, -3.0 + d));
    }

    #[test]
    fn frustum_on_axis_level_with_narrow_rim_has_no_contact() {
        assert_eq!(q(&cyl(0.5), DVec3::new(0.0, 0.0, 1.0)), None);
    }

    #[test]
    fn frustum_on_axis_beyond_narrow_end_matches_spec_condition() {
        // Spec: contact iff R_τ² + (ρ_N − L/2)² ≤ s² → distance √(0.25 + 1).
        let d = 1.25_f64.sqrt();
        let p = DVec3::new(0.0, 0.0, 2.0);
        assert_near(cyl(0.5).closest_point(p, d + 1e-9), DVec3::new(0.0, 0.0, 2.0 - d));
        assert_eq!(cyl(0.5).closest_point(p, d - 1e-9), None);
    }

    #[test]
    fn zero_length_cylinder_is_a_ring() {
        let ring = Cylinder { length: 0.0, ..cyl(0.0) };
        assert_near(q(&ring, DVec3::new(2.0, 0.0, 1.0)), DVec3::new(1.0, 0.0, 0.0));
        assert_near(q(&ring, DVec3::new(0.3, 0.0, 0.0)), DVec3::new(1.0, 0.0, 0.0));
        let d = 2.0_f64.sqrt();
        assert_near(q(&ring, DVec3::new(0.0, 0.0, 1.0)), DVec3::new(0.0, 0.0, 1.0 - d));
        assert_eq!(q(&ring, DVec3::ZERO), None);
    }

    #[test]
    fn zero_length_tapered_cylinder_is_an_annulus() {
        let annulus = Cylinder { length: 0.0, ..cyl(0.5) };
        assert_near(q(&annulus, DVec3::new(0.7, 0.0, 1.0)), DVec3::new(0.7, 0.0, 0.0));
    }

    #[test]
    fn zero_radius_cylinder_is_a_segment() {
        let seg = Cylinder { radius: 0.0, ..cyl(0.0) };
        assert_near(q(&seg, DVec3::new(1.0, 0.0, 0.5)), DVec3::new(0.0, 0.0, 0.5));
        assert_near(q(&seg, DVec3::new(1.0, 0.0, 3.0)), DVec3::new(0.0, 0.0, 1.0));
        assert_near(q(&seg, DVec3::new(0.0, 0.0, -3.0)), DVec3::new(0.0, 0.0, -1.0));
    }

    #[test]
    fn rotated_cone_on_axis_phantom_point_stays_axial() {
        let rot = DQuat::from_rotation_y(0.7) * DQuat::from_rotation_z(-0.4);
        let t = DVec3::new(1.0, 2.0, -3.0);
        let shape = Shape::Cylinder(cyl(1.0)).transformed(rot, t);
        // On the axis 0.3 m below the midpoint, up to rounding noise: the slant
        // line z + 2t = 1 is 1.3/√5 away, with the circle on the +axis side.
        let p = rot * DVec3::new(0.0, 0.0, -0.3) + t;
        let qq = shape.closest_point(p, 1.0).unwrap();
        let dir = (qq - p).normalize();
        assert!(dir.dot(rot * DVec3::Z) > 1.0 - 1e-12);
        assert!((qq.distance(p) - 1.3 / 5.0_f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn support_finds_cone_apex_and_wide_rim() {
        assert_eq!(cyl(1.0).support(DVec3::Z), 1.0);
        assert_eq!(cyl(1.0).support(-DVec3::Z), 1.0);
        assert_eq!(cyl(1.0).support(DVec3::X), 1.0);
    }

    fn cyl_strategy() -> impl Strategy<Value = Cylinder> {
        (point(1.0), unit(), 0.0..2.0f64, 0.0..3.0f64, 0.0..1.0f64, 0..4u8).prop_map(
            |(origin, axis, radius, length, taper, kind)| Cylinder {
                origin,
                axis,
                radius,
                length,
                // Plain cylinders and cones exactly, as well as general frusta.
                taper: match kind {
                    0 => 0.0,
                    1 => 1.0,
                    _ => taper,
                },
            },
        )
    }

    fn samples(c: &Cylinder) -> Vec<DVec3> {
        let (u, v) = basis(c.axis);
        let ((z0, t0), (z1, t1)) = c.meridian();
        let mut out = Vec::new();
        for i in 0..=100 {
            let f = i as f64 / 100.0;
            let (z, t) = (z0 + f * (z1 - z0), t0 + f * (t1 - t0));
            for j in 0..200 {
                let phi = std::f64::consts::TAU * j as f64 / 200.0;
                out.push(c.origin + z * c.axis + t * (phi.cos() * u + phi.sin() * v));
            }
        }
        out
    }

    proptest! {
        #[test]
        fn q_lies_on_meridian_segment_and_no_sampled_point_is_closer(
            c in cyl_strategy(), p in point(4.0), dir in unit()
        ) {
            let q = c.closest_point(p, f64::INFINITY).unwrap();
            let scale = 1.0 + p.length();
            let rel = q - c.origin;
            let zq = rel.dot(c.axis);
            let tq = (rel - zq * c.axis).length();
            let (wide, narrow) = c.meridian();
            let (zs, ts) = super::super::closest_on_segment_2d((zq, tq), wide, narrow);
            prop_assert!((zq - zs).hypot(tq - ts) <= SLACK * scale, "({zq}, {tq}) off segment");
            // Q lies in p's meridional half-plane.
            let pt = super::super::perpendicular(p - c.origin, c.axis);
            let qt = rel - zq * c.axis;
            prop_assert!(pt.cross(qt).length() <= SLACK * scale * (1.0 + pt.length()));
            // Azimuthal step 2π/200 on radius ≤ 2 → support resolution ≈ 2.5e-4.
            check_samples(&Shape::Cylinder(c.clone()), p, q, &samples(&c), dir, 2e-3)?;
        }

        #[test]
        fn transformed_cylinder_query_equals_transformed_answer(
            c in cyl_strategy(), p in point(4.0), (rot, t) in rigid()
        ) {
            let shape = Shape::Cylinder(c);
            let q = shape.closest_point(p, f64::INFINITY).unwrap();
            let moved = shape.transformed(rot, t);
            let q2 = moved.closest_point(rot * p + t, f64::INFINITY).unwrap();
            prop_assert!(close(q2, rot * q + t, 10.0), "{q2} vs {}", rot * q + t);
        }
    }
}
