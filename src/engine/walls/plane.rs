//! Infinite plane wall (docs/model.md §8.2 item 1): two-sided, zero thickness.
//!
//! With ρ = p − O and ρ_N = ρ·N̂, the closest point is the projection
//! Q = p − ρ_N N̂, at distance |ρ_N|; contact iff |ρ_N| < reach.

use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// An infinite plane through `origin` with unit normal `normal`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plane {
    /// Any point of the plane (metres).
    pub origin: DVec3,
    /// Normal of the plane (dimensionless; unit after `normalized`). Its sign
    /// does not matter: the plane is two-sided.
    pub normal: DVec3,
}

impl Plane {
    /// Projection Q (metres) of `p` (metres) onto the plane, if |p − Q| <
    /// `reach` (metres).
    pub fn closest_point(&self, p: DVec3, reach: f64) -> Option<DVec3> {
        let rho_n = (p - self.origin).dot(self.normal);
        super::within(p, p - rho_n * self.normal, reach)
    }

    /// Largest x·`dir` (metres) over the plane: `f64::INFINITY` unless `dir`
    /// (unit) is along the normal (within [`super::AXIS_REL_TOL`]), in which
    /// case it is `origin·dir`.
    pub fn support(&self, dir: DVec3) -> f64 {
        if super::perpendicular(dir, self.normal).length() <= super::AXIS_REL_TOL {
            self.origin.dot(dir)
        } else {
            f64::INFINITY
        }
    }

    /// Always `None`: a plane is unbounded.
    pub fn bounding_sphere(&self) -> Option<(DVec3, f64)> {
        None
    }

    /// Err unless `origin` is finite and `normal` finite and non-zero.
    pub fn validate(&self) -> Result<(), String> {
        super::check_finite("plane", "origin", self.origin)?;
        super::check_direction("plane", "normal", self.normal)
    }

    /// The same plane with a unit normal.
    pub fn normalized(&self) -> Plane {
        Plane { origin: self.origin, normal: self.normal.normalize() }
    }

    /// The plane moved by x → `rotation` * x + `translation` (metres).
    pub fn transformed(&self, rotation: DQuat, translation: DVec3) -> Plane {
        Plane { origin: rotation * self.origin + translation, normal: rotation * self.normal }
    }
}

#[cfg(test)]
mod tests {
    //! Tests of the plane: the closest point is the projection from both sides,
    //! the reach test is strict, support is infinite except along the normal,
    //! and (property tests) Q lies on the plane, no sampled plane point is
    //! closer, and `transformed` commutes with the query.

    use super::super::Shape;
    use super::super::test_support::{SLACK, basis, close, point, rigid, unit};
    use super::*;
    use proptest::prelude::*;

    fn xy_plane() -> Plane {
        Plane { origin: DVec3::new(0.0, 0.0, 1.0), normal: DVec3::Z }
    }

    #[test]
    fn face_point_above_projects_onto_plane() {
        let q = xy_plane().closest_point(DVec3::new(3.0, -2.0, 1.4), 0.5);
        assert_eq!(q, Some(DVec3::new(3.0, -2.0, 1.0)));
    }

    #[test]
    fn face_point_below_projects_onto_plane_two_sided() {
        let q = xy_plane().closest_point(DVec3::new(3.0, -2.0, 0.7), 0.5);
        assert_eq!(q, Some(DVec3::new(3.0, -2.0, 1.0)));
    }

    #[test]
    fn point_beyond_reach_gives_none() {
        assert_eq!(xy_plane().closest_point(DVec3::new(0.0, 0.0, 2.0), 0.9), None);
    }

    #[test]
    fn tilted_plane_projection_is_hand_computed() {
        let plane = Plane { origin: DVec3::ZERO, normal: DVec3::new(1.0, 1.0, 0.0) }.normalized();
        let q = plane.closest_point(DVec3::new(1.0, 1.0, 5.0), 2.0).unwrap();
        assert!(q.distance(DVec3::new(0.0, 0.0, 5.0)) < 1e-15);
    }

    #[test]
    fn support_is_finite_only_along_normal() {
        let plane = xy_plane();
        assert_eq!(plane.support(DVec3::Z), 1.0);
        assert_eq!(plane.support(-DVec3::Z), -1.0);
        assert_eq!(plane.support(DVec3::new(0.0, 0.6, 0.8)), f64::INFINITY);
    }

    fn plane_strategy() -> impl Strategy<Value = Plane> {
        (point(1.0), unit()).prop_map(|(origin, normal)| Plane { origin, normal })
    }

    proptest! {
        #[test]
        fn q_lies_on_plane_and_no_sampled_plane_point_is_closer(
            plane in plane_strategy(), p in point(4.0)
        ) {
            let q = plane.closest_point(p, f64::INFINITY).unwrap();
            let scale = 1.0 + p.length();
            prop_assert!((q - plane.origin).dot(plane.normal).abs() <= SLACK * scale);
            let d = p.distance(q);
            let (u, v) = basis(plane.normal);
            // Dense grid of plane points around Q (the plane is infinite).
            for i in -40..=40 {
                for j in -40..=40 {
                    let x = q + (i as f64 * 0.05) * u + (j as f64 * 0.05) * v;
                    prop_assert!(p.distance(x) >= d - SLACK * scale);
                }
            }
        }

        #[test]
        fn contact_iff_normal_distance_below_reach(
            plane in plane_strategy(), p in point(4.0), reach in 0.0..3.0f64
        ) {
            let rho_n = (p - plane.origin).dot(plane.normal);
            prop_assert_eq!(plane.closest_point(p, reach).is_some(), rho_n.abs() < reach);
        }

        #[test]
        fn transformed_plane_query_equals_transformed_answer(
            plane in plane_strategy(), p in point(4.0), (rot, t) in rigid()
        ) {
            let shape = Shape::Plane(plane);
            let q = shape.closest_point(p, f64::INFINITY).unwrap();
            let moved = shape.transformed(rot, t);
            let q2 = moved.closest_point(rot * p + t, f64::INFINITY).unwrap();
            prop_assert!(close(q2, rot * q + t, 10.0), "{q2} vs {}", rot * q + t);
        }
    }
}
