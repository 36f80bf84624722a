//! Triangle wall: two-sided, zero thickness, given by its three vertices A, B, C. It is the facet
//! of the triangle meshes that LIGGGHTS (`fix mesh/surface`) and YADE (`Facet`) use, so the native
//! engine can run a projectile or container as the same mesh (`contact.wall_mesh = "facets"`).
//!
//! Seven regions (Ericson, *Real-Time Collision Detection*, §5.1.5): the face (all barycentric
//! coordinates positive) gives the projection of p onto the plane; otherwise Q is on an edge or is
//! a vertex. A sphere touching a mesh along an edge or at a vertex therefore touches every facet
//! that shares it, each with its own contact: that is the mesh codes' convention (LIGGGHTS with
//! its default `curvature` of 0.256° treats every edge of a curved mesh as sharp).

use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// A triangle with vertices A, B, C (metres).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Triangle {
    /// The vertices A, B, C (metres).
    pub vertices: [DVec3; 3],
}

impl Triangle {
    /// Unit normal (B − A) × (C − A) / |…| (dimensionless).
    pub fn normal(&self) -> DVec3 {
        let [a, b, c] = self.vertices;
        (b - a).cross(c - a).normalize()
    }

    /// Closest point Q (metres) of the triangle to `p` (metres) if |p − Q| < `reach` (metres).
    pub fn closest_point(&self, p: DVec3, reach: f64) -> Option<DVec3> {
        let [a, b, c] = self.vertices;
        let (ab, ac, ap) = (b - a, c - a, p - a);
        // Cheap rejection: the plane is farther than `reach` (no square root).
        let nu = ab.cross(ac);
        let hn = nu.dot(ap);
        if hn * hn >= reach * reach * nu.length_squared() {
            return None;
        }
        let q = self.closest(p, ab, ac, ap);
        super::within(p, q, reach)
    }

    /// Ericson's region tests in his order, each quantity computed only when a test needs it.
    #[inline]
    fn closest(&self, p: DVec3, ab: DVec3, ac: DVec3, ap: DVec3) -> DVec3 {
        let [a, b, c] = self.vertices;
        let (d1, d2) = (ab.dot(ap), ac.dot(ap));
        if d1 <= 0.0 && d2 <= 0.0 {
            return a;
        }
        let bp = p - b;
        let (d3, d4) = (ab.dot(bp), ac.dot(bp));
        if d3 >= 0.0 && d4 <= d3 {
            return b;
        }
        let vc = d1 * d4 - d3 * d2;
        if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
            return a + (d1 / (d1 - d3)) * ab;
        }
        let cp = p - c;
        let (d5, d6) = (ab.dot(cp), ac.dot(cp));
        if d6 >= 0.0 && d5 <= d6 {
            return c;
        }
        let vb = d5 * d2 - d1 * d6;
        if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
            return a + (d2 / (d2 - d6)) * ac;
        }
        let va = d3 * d6 - d5 * d4;
        if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
            return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
        }
        let inv = 1.0 / (va + vb + vc);
        a + ab * (vb * inv) + ac * (vc * inv)
    }

    /// Largest x·`dir` (metres) over the triangle (`dir` unit): attained at a vertex.
    pub fn support(&self, dir: DVec3) -> f64 {
        self.vertices.iter().map(|v| v.dot(dir)).fold(f64::NEG_INFINITY, f64::max)
    }

    /// Enclosing sphere (centre, radius in metres): the centroid and its largest distance to a
    /// vertex (not the smallest enclosing sphere, but a bound).
    pub fn bounding_sphere(&self) -> (DVec3, f64) {
        let [a, b, c] = self.vertices;
        let g = (a + b + c) / 3.0;
        (g, g.distance(a).max(g.distance(b)).max(g.distance(c)))
    }

    /// Err unless the vertices are finite and span a non-zero area.
    pub fn validate(&self) -> Result<(), String> {
        for (v, name) in self.vertices.iter().zip(["vertices[0]", "vertices[1]", "vertices[2]"]) {
            super::check_finite("triangle", name, *v)?;
        }
        let [a, b, c] = self.vertices;
        if (b - a).cross(c - a).length_squared() > 0.0 {
            Ok(())
        } else {
            Err(format!("triangle vertices must span a non-zero area, got {a}, {b}, {c}"))
        }
    }

    /// The triangle moved by x → `rotation` * x + `translation` (metres).
    pub fn transformed(&self, rotation: DQuat, translation: DVec3) -> Triangle {
        Triangle { vertices: self.vertices.map(|v| rotation * v + translation) }
    }
}

#[cfg(test)]
mod tests {
    //! Tests of the triangle: hand-computed closest points on the face (both sides), on each edge
    //! and at each vertex, validation; (property tests) Q lies on the triangle, no densely sampled
    //! triangle point is closer, support and bounding sphere bound the samples, the plane
    //! rejection never drops a point within reach, and `transformed` commutes with the query.

    use super::super::Shape;
    use super::super::test_support::{SLACK, check_samples, close, point, rigid, unit};
    use super::*;
    use proptest::prelude::*;

    /// The right triangle (0,0,0), (2,0,0), (0,1,0) in the plane z = 0.
    fn tri() -> Triangle {
        Triangle { vertices: [DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0), DVec3::new(0.0, 1.0, 0.0)] }
    }

    fn q(p: DVec3) -> DVec3 {
        tri().closest_point(p, f64::INFINITY).unwrap()
    }

    #[test]
    fn face_points_project_from_both_sides() {
        assert_eq!(q(DVec3::new(0.5, 0.25, 0.3)), DVec3::new(0.5, 0.25, 0.0));
        assert_eq!(q(DVec3::new(0.5, 0.25, -0.3)), DVec3::new(0.5, 0.25, 0.0));
    }

    #[test]
    fn edges_and_vertices() {
        // Edge AB (y < 0), edge AC (x < 0), hypotenuse BC (x/2 + y > 1).
        assert_eq!(q(DVec3::new(1.0, -0.5, 0.2)), DVec3::new(1.0, 0.0, 0.0));
        assert_eq!(q(DVec3::new(-0.5, 0.5, 0.2)), DVec3::new(0.0, 0.5, 0.0));
        // Closest point of BC to (2, 1): BC is (2 − 2t, t); |(−2t, t − 1)|² is least at t = 0.2.
        let h = q(DVec3::new(2.0, 1.0, 0.0));
        assert!(h.distance(DVec3::new(1.6, 0.2, 0.0)) < 1e-15, "{h}");
        assert_eq!(q(DVec3::new(-1.0, -1.0, 0.5)), DVec3::ZERO);
        assert_eq!(q(DVec3::new(3.0, -1.0, 0.5)), DVec3::new(2.0, 0.0, 0.0));
        assert_eq!(q(DVec3::new(-0.5, 2.0, 0.5)), DVec3::new(0.0, 1.0, 0.0));
    }

    #[test]
    fn reach_is_strict_and_the_plane_test_rejects_far_points() {
        let t = tri();
        assert_eq!(t.closest_point(DVec3::new(0.5, 0.25, 0.5), 0.5), None);
        assert!(t.closest_point(DVec3::new(0.5, 0.25, 0.5), 0.5000001).is_some());
        // Close to the plane but far from the triangle: rejected by the distance test.
        assert_eq!(t.closest_point(DVec3::new(5.0, 5.0, 0.0), 1.0), None);
    }

    #[test]
    fn degenerate_and_non_finite_triangles_are_rejected() {
        let line = Triangle { vertices: [DVec3::ZERO, DVec3::X, 2.0 * DVec3::X] };
        assert_eq!(
            line.validate(),
            Err("triangle vertices must span a non-zero area, got [0, 0, 0], [1, 0, 0], [2, 0, 0]".to_string())
        );
        let nan = Triangle { vertices: [DVec3::ZERO, DVec3::X, DVec3::new(0.0, f64::NAN, 0.0)] };
        assert_eq!(nan.validate(), Err("triangle vertices[2] must be finite, got [0, NaN, 0]".to_string()));
        assert_eq!(tri().validate(), Ok(()));
    }

    fn triangle() -> impl Strategy<Value = Triangle> {
        (point(1.0), point(1.0), point(1.0)).prop_map(|(a, b, c)| Triangle { vertices: [a, b, c] }).prop_filter(
            "not too thin",
            |t| {
                let [a, b, c] = t.vertices;
                (b - a).cross(c - a).length() > 0.05
            },
        )
    }

    fn samples(t: &Triangle, n: usize) -> Vec<DVec3> {
        let [a, b, c] = t.vertices;
        let mut out = Vec::new();
        for i in 0..=n {
            for j in 0..=(n - i) {
                let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                out.push(a + u * (b - a) + v * (c - a));
            }
        }
        out
    }

    proptest! {
        #[test]
        fn closest_point_is_on_the_triangle_and_no_sample_is_closer(t in triangle(), p in point(2.0), dir in unit()) {
            let qq = t.closest_point(p, f64::INFINITY).unwrap();
            let [a, b, c] = t.vertices;
            // Q lies in the plane and inside the triangle (barycentric coordinates ≥ 0).
            let n = (b - a).cross(c - a);
            prop_assert!(n.normalize().dot(qq - a).abs() <= SLACK * 10.0);
            let area = |x: DVec3, y: DVec3, z: DVec3| (y - x).cross(z - x).dot(n);
            let tot = area(a, b, c);
            for w in [area(qq, b, c), area(a, qq, c), area(a, b, qq)] {
                prop_assert!(w / tot >= -1e-9, "barycentric {} of {qq}", w / tot);
            }
            let shape = Shape::Triangle(t.clone());
            check_samples(&shape, p, qq, &samples(&t, 60), dir, 1e-9)?;
        }

        #[test]
        fn plane_rejection_keeps_every_point_within_reach(t in triangle(), p in point(2.0), reach in 0.01..3.0f64) {
            let full = t.closest_point(p, f64::INFINITY).unwrap();
            let got = t.closest_point(p, reach);
            prop_assert_eq!(got.is_some(), p.distance(full) < reach);
        }

        #[test]
        fn transformed_commutes_with_the_query(t in triangle(), p in point(2.0), (rot, shift) in rigid()) {
            let q0 = t.closest_point(p, f64::INFINITY).unwrap();
            let q1 = t.transformed(rot, shift).closest_point(rot * p + shift, f64::INFINITY).unwrap();
            prop_assert!(close(rot * q0 + shift, q1, 10.0), "{} vs {q1}", rot * q0 + shift);
        }
    }
}
