//! Disk wall, optionally with a central hole (docs/model.md §8.2 item 2): two-sided,
//! zero thickness.
//!
//! With ρ = p − O, ρ_N = ρ·N̂, ρ_T = ρ − ρ_N N̂, T̂ = ρ_T/|ρ_T|:
//! * face, R_in ≤ |ρ_T| ≤ R_out: Q = O + ρ_T (projection);
//! * outer rim, |ρ_T| > R_out: Q = O + R_out T̂;
//! * inner rim, 0 < |ρ_T| < R_in: Q = O + R_in T̂;
//! * on the axis inside the hole (ρ_T = 0, R_in > 0): every point of the
//!   inner rim is at distance √(R_in² + ρ_N²). The phantom point of docs/model.md §8.2
//!   Q = O + (ρ_N − sign(ρ_N)·√(R_in² + ρ_N²)) N̂ is checked here and is
//!   geometrically right: it equals p − sign(ρ_N)·√(R_in² + ρ_N²) N̂, on the
//!   axis at the rim distance from p, on the side of the disk plane, so the
//!   force is axial as the sum over the rim would be. At ρ_N = 0 too (centre
//!   of the hole, in the disk plane) the rim's pulls cancel and no contact is
//!   returned (the formula's sign(0) would pick an arbitrary side).
//!
//! docs/model.md §8.2 writes the rim tests with ≤; here every contact test is strict
//! (|p − Q| < reach), as in §8.1.

use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// A flat disk (or annulus) centred on `origin`, perpendicular to `normal`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Disk {
    /// Centre of the disk (metres).
    pub origin: DVec3,
    /// Normal of the disk plane (dimensionless; unit after `normalized`). Its
    /// sign does not matter: the disk is two-sided.
    pub normal: DVec3,
    /// Outer radius R_out (metres), >= 0; 0 makes the disk a point.
    pub radius: f64,
    /// Radius R_in of the central hole (metres), 0 <= R_in <= R_out; 0 (the
    /// default) for a full disk.
    #[serde(default)]
    pub hole_radius: f64,
}

impl Disk {
    /// Closest point Q (metres) of the disk to `p` (metres) if |p − Q| <
    /// `reach` (metres); the axial phantom point for p on the axis inside the
    /// hole; `None` at the centre of the hole (see the module docs).
    pub fn closest_point(&self, p: DVec3, reach: f64) -> Option<DVec3> {
        let n = self.normal;
        let rho = p - self.origin;
        let rho_n = rho.dot(n);
        let rho_t = rho - rho_n * n;
        let t = rho_t.length();
        if t > self.radius {
            return super::within(p, self.origin + self.radius / t * rho_t, reach);
        }
        if t >= self.hole_radius {
            return super::within(p, p - rho_n * n, reach);
        }
        let scale = rho.length() + self.radius;
        if t > super::AXIS_REL_TOL * scale {
            return super::within(p, self.origin + self.hole_radius / t * rho_t, reach);
        }
        // On the axis inside the hole: the rim circle lies at axial offset
        // −ρ_N from p, with radius R_in.
        super::axial_query(p, n, -rho_n, self.hole_radius, scale, reach)
    }

    /// Largest x·`dir` (metres) over the disk (`dir` unit): attained on the
    /// outer rim, O·dir + R_out |dir_T|.
    pub fn support(&self, dir: DVec3) -> f64 {
        self.origin.dot(dir) + self.radius * super::perpendicular(dir, self.normal).length()
    }

    /// Enclosing sphere (centre, radius in metres): (O, R_out).
    pub fn bounding_sphere(&self) -> (DVec3, f64) {
        (self.origin, self.radius)
    }

    /// Err unless the vectors are finite, the normal non-zero, the radii
    /// finite and >= 0, and hole_radius <= radius.
    pub fn validate(&self) -> Result<(), String> {
        super::check_finite("disk", "origin", self.origin)?;
        super::check_direction("disk", "normal", self.normal)?;
        super::check_non_negative("disk", "radius", self.radius)?;
        super::check_non_negative("disk", "hole_radius", self.hole_radius)?;
        if self.hole_radius > self.radius {
            return Err(format!("disk hole_radius must be <= radius ({}), got {}", self.radius, self.hole_radius));
        }
        Ok(())
    }

    /// The same disk with a unit normal.
    pub fn normalized(&self) -> Disk {
        Disk { normal: self.normal.normalize(), ..self.clone() }
    }

    /// The disk moved by x → `rotation` * x + `translation` (metres).
    pub fn transformed(&self, rotation: DQuat, translation: DVec3) -> Disk {
        Disk { origin: rotation * self.origin + translation, normal: rotation * self.normal, ..self.clone() }
    }
}

#[cfg(test)]
mod tests {
    //! Tests of the disk: hand-computed closest points on the face, the outer
    //! rim, the inner rim, the on-axis phantom point inside the hole and the
    //! cancelling centre of the hole; (property tests) Q lies on the annulus,
    //! no densely sampled annulus point is closer, support and bounding sphere
    //! bound the samples, and `transformed` commutes with the query.

    use super::super::Shape;
    use super::super::test_support::{SLACK, basis, check_samples, close, point, rigid, unit};
    use super::*;
    use proptest::prelude::*;

    fn annulus() -> Disk {
        Disk { origin: DVec3::new(0.0, 0.0, 1.0), normal: DVec3::Z, radius: 2.0, hole_radius: 1.0 }
    }

    fn assert_near(a: Option<DVec3>, b: DVec3) {
        let a = a.expect("expected a contact");
        assert!(a.distance(b) < 1e-14, "{a} != {b}");
    }

    #[test]
    fn face_point_projects_onto_disk() {
        let q = annulus().closest_point(DVec3::new(1.5, 0.0, 1.3), 0.5);
        assert_near(q, DVec3::new(1.5, 0.0, 1.0));
    }

    #[test]
    fn face_point_from_below_projects_two_sided() {
        let q = annulus().closest_point(DVec3::new(0.0, -1.2, 0.8), 0.5);
        assert_near(q, DVec3::new(0.0, -1.2, 1.0));
    }

    #[test]
    fn beyond_outer_rim_gives_rim_point() {
        // p = (3, 4, 1) + 0.5 ẑ: T̂ = (0.6, 0.8, 0), Q = O + 2 T̂.
        let q = annulus().closest_point(DVec3::new(3.0, 4.0, 1.5), 10.0);
        assert_near(q, DVec3::new(1.2, 1.6, 1.0));
    }

    #[test]
    fn outer_rim_contact_uses_full_distance_not_plane_distance() {
        // Distance to the rim is √(1² + 0.5²) ≈ 1.118 > reach 1.1 although the
        // plane distance is 0.5.
        let p = DVec3::new(3.0, 0.0, 1.5);
        assert_eq!(annulus().closest_point(p, 1.1), None);
        assert_near(annulus().closest_point(p, 1.2), DVec3::new(2.0, 0.0, 1.0));
    }

    #[test]
    fn inside_hole_gives_inner_rim_point() {
        let q = annulus().closest_point(DVec3::new(0.0, 0.5, 1.2), 1.0);
        assert_near(q, DVec3::new(0.0, 1.0, 1.0));
    }

    #[test]
    fn on_axis_in_hole_gives_axial_phantom_point_at_rim_distance() {
        // ρ_N = 0.5, R_in = 1: distance √1.25, Q = p − √1.25 ẑ.
        let p = DVec3::new(0.0, 0.0, 1.5);
        let d = 1.25_f64.sqrt();
        assert_near(annulus().closest_point(p, 1.2), DVec3::new(0.0, 0.0, 1.5 - d));
        assert_eq!(annulus().closest_point(p, 1.1), None);
        let below = DVec3::new(0.0, 0.0, 0.5);
        assert_near(annulus().closest_point(below, 1.2), DVec3::new(0.0, 0.0, 0.5 + d));
    }

    #[test]
    fn phantom_point_matches_spec_formula() {
        // Spec: Q = O + (ρ_N − sign(ρ_N) √(R_in² + ρ_N²)) N̂.
        let rho_n: f64 = -0.7;
        let spec = DVec3::new(0.0, 0.0, 1.0) + (rho_n - rho_n.signum() * (1.0 + rho_n * rho_n).sqrt()) * DVec3::Z;
        let q = annulus().closest_point(DVec3::new(0.0, 0.0, 1.0 + rho_n), 2.0);
        assert_near(q, spec);
    }

    #[test]
    fn centre_of_hole_in_plane_has_no_net_contact() {
        assert_eq!(annulus().closest_point(DVec3::new(0.0, 0.0, 1.0), 5.0), None);
    }

    #[test]
    fn on_axis_of_full_disk_projects_onto_centre() {
        let disk = Disk { hole_radius: 0.0, ..annulus() };
        assert_near(disk.closest_point(DVec3::new(0.0, 0.0, 1.5), 1.0), DVec3::new(0.0, 0.0, 1.0));
    }

    #[test]
    fn zero_radius_disk_is_a_point() {
        let disk = Disk { radius: 0.0, hole_radius: 0.0, ..annulus() };
        assert_near(disk.closest_point(DVec3::new(1.0, 1.0, 2.0), 2.0), DVec3::new(0.0, 0.0, 1.0));
    }

    #[test]
    fn rotated_on_axis_phantom_point_stays_axial() {
        let rot = DQuat::from_rotation_x(0.3) * DQuat::from_rotation_z(1.1);
        let t = DVec3::new(0.1, -0.2, 0.3);
        let shape = Shape::Disk(annulus()).transformed(rot, t);
        let p = rot * DVec3::new(0.0, 0.0, 1.5) + t;
        let q = shape.closest_point(p, 2.0).unwrap();
        let axis = rot * DVec3::Z;
        let dir = (q - p).normalize();
        assert!(dir.dot(-axis) > 1.0 - 1e-12, "{dir} not along {}", -axis);
        assert!((q.distance(p) - 1.25_f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn validate_rejects_hole_larger_than_disk() {
        let disk = Disk { hole_radius: 3.0, ..annulus() };
        assert_eq!(disk.validate(), Err("disk hole_radius must be <= radius (2), got 3".to_string()));
        assert_eq!(annulus().validate(), Ok(()));
    }

    fn disk_strategy() -> impl Strategy<Value = Disk> {
        (point(1.0), unit(), 0.0..2.0f64, 0.0..1.0f64).prop_map(|(origin, normal, radius, f)| Disk {
            origin,
            normal,
            radius,
            hole_radius: f * radius,
        })
    }

    /// Dense samples of the annulus, including both rims exactly.
    fn samples(disk: &Disk) -> Vec<DVec3> {
        let (u, v) = basis(disk.normal);
        let mut out = Vec::new();
        for i in 0..=80 {
            let r = disk.hole_radius + (disk.radius - disk.hole_radius) * i as f64 / 80.0;
            for j in 0..240 {
                let phi = std::f64::consts::TAU * j as f64 / 240.0;
                out.push(disk.origin + r * (phi.cos() * u + phi.sin() * v));
            }
        }
        out
    }

    proptest! {
        #[test]
        fn q_lies_on_annulus_and_no_sampled_point_is_closer(
            disk in disk_strategy(), p in point(4.0), dir in unit()
        ) {
            let q = disk.closest_point(p, f64::INFINITY).unwrap();
            let scale = 1.0 + p.length();
            let rel = q - disk.origin;
            prop_assert!(rel.dot(disk.normal).abs() <= SLACK * scale);
            let t = rel.length();
            prop_assert!(t >= disk.hole_radius - SLACK * scale && t <= disk.radius + SLACK * scale);
            let shape = Shape::Disk(disk.clone());
            // Azimuthal step 2π/240 on radius ≤ 2 → support resolution ≤ 2(1 − cos(π/240)).
            check_samples(&shape, p, q, &samples(&disk), dir, 2e-3)?;
        }

        #[test]
        fn transformed_disk_query_equals_transformed_answer(
            disk in disk_strategy(), p in point(4.0), (rot, t) in rigid()
        ) {
            let shape = Shape::Disk(disk);
            let q = shape.closest_point(p, f64::INFINITY).unwrap();
            let moved = shape.transformed(rot, t);
            let q2 = moved.closest_point(rot * p + t, f64::INFINITY).unwrap();
            prop_assert!(close(q2, rot * q + t, 10.0), "{q2} vs {}", rot * q + t);
        }
    }
}
