//! Rectangle wall (docs/model.md §8.2 item 3): two-sided, zero thickness, given by one
//! corner O and two perpendicular edge vectors Υ1, Υ2 (N̂ = Υ1×Υ2/|Υ1×Υ2|).
//!
//! The in-plane projection of p is written ρ_T = aΥ1 + bΥ2. Nine regions:
//! the face (0 ≤ a, b ≤ 1) gives the projection; otherwise Q is the closest
//! point of the boundary (an edge when one of a, b is out of [0, 1], a corner
//! when both are). The coordinates are solved from the 2×2 Gram system and
//! the boundary is searched edge by edge, so the answer stays exact even if
//! the edges are only nearly perpendicular (within the validation tolerance).

use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// A rectangle with corners O, O + Υ1, O + Υ1 + Υ2, O + Υ2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rectangle {
    /// One corner O (metres).
    pub corner: DVec3,
    /// First edge vector Υ1 from the corner (metres; its length is the edge's).
    pub edge1: DVec3,
    /// Second edge vector Υ2 from the corner (metres), perpendicular to Υ1.
    pub edge2: DVec3,
}

impl Rectangle {
    /// Unit normal N̂ = Υ1×Υ2/|Υ1×Υ2| (dimensionless).
    pub fn normal(&self) -> DVec3 {
        self.edge1.cross(self.edge2).normalize()
    }

    /// Closest point Q (metres) of the rectangle to `p` (metres) if |p − Q| <
    /// `reach` (metres).
    pub fn closest_point(&self, p: DVec3, reach: f64) -> Option<DVec3> {
        let (e1, e2) = (self.edge1, self.edge2);
        let rho = p - self.corner;
        let (g11, g12, g22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
        let (b1, b2) = (rho.dot(e1), rho.dot(e2));
        let det = g11 * g22 - g12 * g12;
        let a = (g22 * b1 - g12 * b2) / det;
        let b = (g11 * b2 - g12 * b1) / det;
        let q = if (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b) {
            self.corner + a * e1 + b * e2
        } else {
            let o = self.corner;
            let far = o + e1 + e2;
            [(o, o + e1), (o, o + e2), (o + e1, far), (o + e2, far)]
                .into_iter()
                .map(|(s, e)| super::closest_on_segment(p, s, e))
                .min_by(|x, y| p.distance_squared(*x).total_cmp(&p.distance_squared(*y)))
                .expect("four edges")
        };
        super::within(p, q, reach)
    }

    /// Largest x·`dir` (metres) over the rectangle (`dir` unit): attained at a
    /// corner, O·dir + max(0, Υ1·dir) + max(0, Υ2·dir).
    pub fn support(&self, dir: DVec3) -> f64 {
        self.corner.dot(dir) + self.edge1.dot(dir).max(0.0) + self.edge2.dot(dir).max(0.0)
    }

    /// Enclosing sphere (centre, radius in metres): the centre of the
    /// rectangle and its half-diagonal.
    pub fn bounding_sphere(&self) -> (DVec3, f64) {
        let (e1, e2) = (self.edge1, self.edge2);
        let half_diagonal = 0.5 * (e1 + e2).length().max((e1 - e2).length());
        (self.corner + 0.5 * (e1 + e2), half_diagonal)
    }

    /// Err unless the vectors are finite, both edges non-zero and the edges
    /// perpendicular (|cos| <= [`super::PERPENDICULAR_TOL`]).
    pub fn validate(&self) -> Result<(), String> {
        super::check_finite("rectangle", "corner", self.corner)?;
        super::check_direction("rectangle", "edge1", self.edge1)?;
        super::check_direction("rectangle", "edge2", self.edge2)?;
        let cos = self.edge1.dot(self.edge2) / (self.edge1.length() * self.edge2.length());
        if cos.abs() > super::PERPENDICULAR_TOL {
            return Err(format!(
                "rectangle edge1 and edge2 must be perpendicular, got edge1 = {}, edge2 = {} \
                 (cosine {cos})",
                self.edge1, self.edge2
            ));
        }
        Ok(())
    }

    /// The rectangle moved by x → `rotation` * x + `translation` (metres).
    pub fn transformed(&self, rotation: DQuat, translation: DVec3) -> Rectangle {
        Rectangle {
            corner: rotation * self.corner + translation,
            edge1: rotation * self.edge1,
            edge2: rotation * self.edge2,
        }
    }
}

#[cfg(test)]
mod tests {
    //! Tests of the rectangle: hand-computed closest points on the face (both
    //! sides), on each kind of edge and at corners, validation of the edges;
    //! (property tests) Q lies on the rectangle, no densely sampled rectangle
    //! point is closer, support and bounding sphere bound the samples, and
    //! `transformed` commutes with the query.

    use super::super::Shape;
    use super::super::test_support::{SLACK, check_samples, close, point, rigid, unit};
    use super::*;
    use proptest::prelude::*;

    /// 2 m × 1 m in the plane z = 0 with a corner at the origin.
    fn rect() -> Rectangle {
        Rectangle { corner: DVec3::ZERO, edge1: DVec3::new(2.0, 0.0, 0.0), edge2: DVec3::new(0.0, 1.0, 0.0) }
    }

    fn q(p: DVec3) -> DVec3 {
        rect().closest_point(p, f64::INFINITY).unwrap()
    }

    #[test]
    fn face_points_project_from_both_sides() {
        assert_eq!(q(DVec3::new(1.0, 0.5, 0.3)), DVec3::new(1.0, 0.5, 0.0));
        assert_eq!(q(DVec3::new(0.2, 0.9, -0.3)), DVec3::new(0.2, 0.9, 0.0));
    }

    #[test]
    fn beyond_each_edge_clamps_one_coordinate() {
        assert_eq!(q(DVec3::new(3.0, 0.5, 1.0)), DVec3::new(2.0, 0.5, 0.0));
        assert_eq!(q(DVec3::new(-1.0, 0.5, 1.0)), DVec3::new(0.0, 0.5, 0.0));
        assert_eq!(q(DVec3::new(1.5, 2.0, -1.0)), DVec3::new(1.5, 1.0, 0.0));
        assert_eq!(q(DVec3::new(1.5, -2.0, -1.0)), DVec3::new(1.5, 0.0, 0.0));
    }

    #[test]
    fn beyond_corners_gives_vertex() {
        assert_eq!(q(DVec3::new(-1.0, -1.0, -1.0)), DVec3::ZERO);
        assert_eq!(q(DVec3::new(3.0, 2.0, 0.0)), DVec3::new(2.0, 1.0, 0.0));
        assert_eq!(q(DVec3::new(2.5, -0.5, 4.0)), DVec3::new(2.0, 0.0, 0.0));
        assert_eq!(q(DVec3::new(-0.5, 1.5, 4.0)), DVec3::new(0.0, 1.0, 0.0));
    }

    #[test]
    fn edge_contact_uses_full_distance() {
        // Distance to the edge x = 2 is √(1² + 0.5²) ≈ 1.118.
        let p = DVec3::new(3.0, 0.5, 0.5);
        assert_eq!(rect().closest_point(p, 1.1), None);
        assert!(rect().closest_point(p, 1.2).is_some());
    }

    #[test]
    fn normal_follows_right_hand_rule() {
        assert_eq!(rect().normal(), DVec3::Z);
    }

    #[test]
    fn validate_rejects_oblique_and_zero_edges() {
        let oblique = Rectangle { edge2: DVec3::new(1.0, 1.0, 0.0), ..rect() };
        assert!(oblique.validate().unwrap_err().starts_with("rectangle edge1 and edge2 must be perpendicular"));
        let zero = Rectangle { edge1: DVec3::ZERO, ..rect() };
        assert_eq!(zero.validate(), Err("rectangle edge1 must be non-zero, got [0, 0, 0]".to_string()));
        assert_eq!(rect().validate(), Ok(()));
    }

    fn rect_strategy() -> impl Strategy<Value = Rectangle> {
        (point(1.0), unit(), unit(), 0.01..2.0f64, 0.01..2.0f64)
            .prop_filter("edge direction not along the normal", |(_, n, u, _, _)| n.cross(*u).length() > 0.1)
            .prop_map(|(corner, n, u, l1, l2)| {
                let e1 = n.cross(u).normalize();
                let e2 = n.cross(e1);
                Rectangle { corner, edge1: l1 * e1, edge2: l2 * e2 }
            })
    }

    fn samples(r: &Rectangle) -> Vec<DVec3> {
        let mut out = Vec::new();
        for i in 0..=100 {
            for j in 0..=100 {
                out.push(r.corner + (i as f64 / 100.0) * r.edge1 + (j as f64 / 100.0) * r.edge2);
            }
        }
        out
    }

    proptest! {
        #[test]
        fn q_lies_on_rectangle_and_no_sampled_point_is_closer(
            r in rect_strategy(), p in point(4.0), dir in unit()
        ) {
            prop_assert!(r.validate().is_ok());
            let q = r.closest_point(p, f64::INFINITY).unwrap();
            let scale = 1.0 + p.length();
            let rel = q - r.corner;
            prop_assert!(rel.dot(r.normal()).abs() <= SLACK * scale);
            let a = rel.dot(r.edge1) / r.edge1.length_squared();
            let b = rel.dot(r.edge2) / r.edge2.length_squared();
            prop_assert!((-SLACK..=1.0 + SLACK).contains(&a), "a = {a}");
            prop_assert!((-SLACK..=1.0 + SLACK).contains(&b), "b = {b}");
            // Corners are sampled exactly, so the support is attained exactly.
            check_samples(&Shape::Rectangle(r.clone()), p, q, &samples(&r), dir, 1e-12)?;
        }

        #[test]
        fn transformed_rectangle_query_equals_transformed_answer(
            r in rect_strategy(), p in point(4.0), (rot, t) in rigid()
        ) {
            let shape = Shape::Rectangle(r);
            let q = shape.closest_point(p, f64::INFINITY).unwrap();
            let moved = shape.transformed(rot, t);
            let q2 = moved.closest_point(rot * p + t, f64::INFINITY).unwrap();
            prop_assert!(close(q2, rot * q + t, 10.0), "{q2} vs {}", rot * q + t);
        }
    }
}
