//! Wall primitives of the soft-sphere DEM engine (`docs/model.md` §8).
//!
//! Every wall is a zero-thickness, two-sided surface: a particle of radius `s`
//! whose centre `p` is closer than `s` to the wall touches it, from either side.
//! The contact geometry needs only the point `Q` of the wall closest to `p`
//! (§8.1): `d = |Q − p|`, `n̂ = (Q − p)/d`, overlap `x = s − d`.
//!
//! All lengths are in metres, all angles in radians. Direction vectors
//! (normals, axes) must be unit vectors when a query runs; deserialised shapes
//! are brought to that state by [`Shape::validate`] followed by
//! [`Shape::normalized`].
//!
//! ## Points equidistant from a whole circle ("phantom" points)
//! A centre lying exactly on the symmetry axis of a disk hole, a cylinder,
//! a cone or a shell opening can be equidistant from a whole circle of wall
//! points. Following docs/model.md (§8.2, disk case), such a query returns an
//! *axial phantom point*: the point on the axis at the same distance from `p`,
//! on the side of the circle, so that the force computed from it is axial, as
//! the sum over the circle would be. When the circle lies in the plane through
//! `p` perpendicular to the axis, its pulls cancel exactly and the query returns
//! `None` (no net normal force). A centre whose distance from the axis is below
//! [`AXIS_REL_TOL`] times the problem's size counts as on the axis, so that a
//! rigidly transformed on-axis configuration (rounding noise of order 1e-16)
//! still gives an axial force.
//!
//! Each primitive lives in its own file with its own tests: closest points for
//! face, rim/edge and on-axis positions against hand-computed answers, and
//! property tests that `Q` lies on the surface, that no densely sampled surface
//! point is closer to `p` than `Q`, that `support` and `bounding_sphere` bound
//! the sampled surface, and that `transformed` commutes with the query.

use glam::{DQuat, DVec3};

mod cylinder;
mod disk;
pub mod mesh;
mod plane;
mod rectangle;
mod shell;
mod triangle;

pub use self::cylinder::Cylinder;
pub use self::disk::Disk;
pub use self::plane::Plane;
pub use self::rectangle::Rectangle;
pub use self::shell::Shell;
pub use self::triangle::Triangle;

/// Relative distance from a symmetry axis (dimensionless, as a fraction of
/// `|p − origin|` plus the wall's size in metres) below which a particle
/// centre is treated as lying exactly on the axis (see the module docs).
pub const AXIS_REL_TOL: f64 = 1e-12;

/// Relative tolerance (dimensionless cosine of the angle between the edges)
/// within which the two edges of a [`Rectangle`] count as perpendicular.
pub const PERPENDICULAR_TOL: f64 = 1e-9;

/// One wall primitive's geometry, expressed in its owner's frame (world frame
/// for fixed walls, body frame for a projectile part). Lengths in metres,
/// angles in radians.
///
/// Serialised internally tagged (`type = "plane"`, …) in human-readable formats
/// (case files) and externally tagged in binary ones (checkpoints), see
/// `engine::serde_repr`.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Infinite plane (docs/model.md §8.2 item 1).
    Plane(Plane),
    /// Disk, optionally with a central circular hole (annulus) (§8.2 item 2).
    Disk(Disk),
    /// Rectangle given by one corner and two perpendicular edges (§8.2 item 3).
    Rectangle(Rectangle),
    /// Open-ended finite cylinder, frustum or cone (§8.2 item 6).
    Cylinder(Cylinder),
    /// Spherical shell with an optional circular opening (§8.2 item 7).
    Shell(Shell),
    /// Triangle, the facet of the external codes' meshes.
    Triangle(Triangle),
}

impl Shape {
    /// Closest point Q (metres, same frame as `p`) of the wall to the point `p`
    /// (a sphere centre, metres), returned only if |p − Q| < `reach` (metres;
    /// strict). For the on-axis special cases return the axial "phantom"
    /// point of docs/model.md §8.2 so the resulting normal is axial; `None` where the
    /// closest points form a circle whose pulls on `p` cancel (see module docs).
    /// Q equals `p` when `p` lies on the wall; the caller must handle d = 0.
    pub fn closest_point(&self, p: DVec3, reach: f64) -> Option<DVec3> {
        match self {
            Shape::Plane(s) => s.closest_point(p, reach),
            Shape::Disk(s) => s.closest_point(p, reach),
            Shape::Rectangle(s) => s.closest_point(p, reach),
            Shape::Cylinder(s) => s.closest_point(p, reach),
            Shape::Shell(s) => s.closest_point(p, reach),
            Shape::Triangle(s) => s.closest_point(p, reach),
        }
    }

    /// Largest value of x·dir (metres) over all points x of the wall (`dir`
    /// unit, dimensionless); `f64::INFINITY` for unbounded walls (a plane,
    /// unless `dir` is along its normal). Used to find a projectile's tip.
    pub fn support(&self, dir: DVec3) -> f64 {
        match self {
            Shape::Plane(s) => s.support(dir),
            Shape::Disk(s) => s.support(dir),
            Shape::Rectangle(s) => s.support(dir),
            Shape::Cylinder(s) => s.support(dir),
            Shape::Shell(s) => s.support(dir),
            Shape::Triangle(s) => s.support(dir),
        }
    }

    /// A sphere (centre in metres, radius in metres) enclosing the wall, or
    /// `None` if the wall is unbounded (plane).
    pub fn bounding_sphere(&self) -> Option<(DVec3, f64)> {
        match self {
            Shape::Plane(s) => s.bounding_sphere(),
            Shape::Disk(s) => Some(s.bounding_sphere()),
            Shape::Rectangle(s) => Some(s.bounding_sphere()),
            Shape::Cylinder(s) => Some(s.bounding_sphere()),
            Shape::Shell(s) => Some(s.bounding_sphere()),
            Shape::Triangle(s) => Some(s.bounding_sphere()),
        }
    }

    /// Check parameters; `Err(message)` naming the field and value, e.g.
    /// "cylinder taper must be in [0, 1], got 1.5". All coordinates must be
    /// finite; normals/axes non-zero (they are normalised by
    /// [`Shape::normalized`]); radii and lengths (metres) >= 0; hole radius <=
    /// outer radius; rectangle edges non-zero and perpendicular (within
    /// [`PERPENDICULAR_TOL`]); opening angle (radians) in [0, π].
    pub fn validate(&self) -> Result<(), String> {
        match self {
            Shape::Plane(s) => s.validate(),
            Shape::Disk(s) => s.validate(),
            Shape::Rectangle(s) => s.validate(),
            Shape::Cylinder(s) => s.validate(),
            Shape::Shell(s) => s.validate(),
            Shape::Triangle(s) => s.validate(),
        }
    }

    /// The same shape with its direction vectors (normals, axes) normalised to
    /// unit length (call after deserialising and validating). Rectangle edges
    /// carry lengths (metres) and are left unchanged.
    pub fn normalized(&self) -> Shape {
        match self {
            Shape::Plane(s) => Shape::Plane(s.normalized()),
            Shape::Disk(s) => Shape::Disk(s.normalized()),
            Shape::Rectangle(s) => Shape::Rectangle(s.clone()),
            Shape::Cylinder(s) => Shape::Cylinder(s.normalized()),
            Shape::Shell(s) => Shape::Shell(s.normalized()),
            Shape::Triangle(s) => Shape::Triangle(s.clone()),
        }
    }

    /// The shape moved by a rigid transform x → `rotation` * x + `translation`
    /// (`rotation` a unit quaternion, `translation` in metres).
    pub fn transformed(&self, rotation: DQuat, translation: DVec3) -> Shape {
        match self {
            Shape::Plane(s) => Shape::Plane(s.transformed(rotation, translation)),
            Shape::Disk(s) => Shape::Disk(s.transformed(rotation, translation)),
            Shape::Rectangle(s) => Shape::Rectangle(s.transformed(rotation, translation)),
            Shape::Cylinder(s) => Shape::Cylinder(s.transformed(rotation, translation)),
            Shape::Shell(s) => Shape::Shell(s.transformed(rotation, translation)),
            Shape::Triangle(s) => Shape::Triangle(s.transformed(rotation, translation)),
        }
    }
}

/// `Some(q)` if |p − q| < reach (strict), else `None`.
fn within(p: DVec3, q: DVec3, reach: f64) -> Option<DVec3> {
    (p.distance_squared(q) < reach * reach && reach > 0.0).then_some(q)
}

/// Closest point to `q` on the 2-D segment [a, b] (points as (x, y) pairs).
/// A degenerate segment (a = b) returns a.
fn closest_on_segment_2d(q: (f64, f64), a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let d = (b.0 - a.0, b.1 - a.1);
    let len2 = d.0 * d.0 + d.1 * d.1;
    if len2 <= 0.0 {
        return a;
    }
    let c = ((q.0 - a.0) * d.0 + (q.1 - a.1) * d.1) / len2;
    if c <= 0.0 {
        a
    } else if c >= 1.0 {
        b
    } else {
        (a.0 + c * d.0, a.1 + c * d.1)
    }
}

/// Closest point to `q` on the 3-D segment [a, b]. A degenerate segment
/// returns a.
fn closest_on_segment(q: DVec3, a: DVec3, b: DVec3) -> DVec3 {
    let d = b - a;
    let len2 = d.length_squared();
    if len2 <= 0.0 {
        return a;
    }
    let c = (q - a).dot(d) / len2;
    if c <= 0.0 {
        a
    } else if c >= 1.0 {
        b
    } else {
        a + c * d
    }
}

/// Query for a centre `p` on the symmetry axis `axis` (unit) whose closest wall
/// points form the circle with axial offset `dz` = z_circle − z_p (metres)
/// and radius `radius` (metres). Returns the axial point (if the circle is a
/// point), the axial phantom point at the same distance on the circle's side,
/// or `None` if the circle lies in p's own plane (pulls cancel). `scale`
/// (metres) sets the tolerance [`AXIS_REL_TOL`].
fn axial_query(p: DVec3, axis: DVec3, dz: f64, radius: f64, scale: f64, reach: f64) -> Option<DVec3> {
    let tol = AXIS_REL_TOL * scale;
    if radius <= tol {
        return within(p, p + dz * axis, reach);
    }
    if dz.abs() <= tol {
        return None;
    }
    let dist = dz.hypot(radius);
    within(p, p + dist.copysign(dz) * axis, reach)
}

/// Component of `v` perpendicular to the unit vector `axis`.
fn perpendicular(v: DVec3, axis: DVec3) -> DVec3 {
    v - v.dot(axis) * axis
}

/// Err unless every component of `v` is finite.
fn check_finite(kind: &str, field: &str, v: DVec3) -> Result<(), String> {
    if v.is_finite() { Ok(()) } else { Err(format!("{kind} {field} must be finite, got {v}")) }
}

/// Err unless `v` is finite and non-zero.
fn check_direction(kind: &str, field: &str, v: DVec3) -> Result<(), String> {
    check_finite(kind, field, v)?;
    if v.length_squared() > 0.0 { Ok(()) } else { Err(format!("{kind} {field} must be non-zero, got {v}")) }
}

/// Err unless `x` is finite and >= 0.
fn check_non_negative(kind: &str, field: &str, x: f64) -> Result<(), String> {
    if x.is_finite() && x >= 0.0 { Ok(()) } else { Err(format!("{kind} {field} must be finite and >= 0, got {x}")) }
}

#[cfg(test)]
mod test_support {
    //! Shared strategies and checks for the primitives' property tests.

    use glam::{DQuat, DVec3};
    use proptest::prelude::*;

    /// Relative slack allowed when comparing distances (dimensionless).
    pub const SLACK: f64 = 1e-9;

    /// A point in the cube [-lim, lim]³ (metres).
    pub fn point(lim: f64) -> impl Strategy<Value = DVec3> {
        prop::array::uniform3(-lim..lim).prop_map(DVec3::from_array)
    }

    /// A unit vector, roughly uniform on the sphere.
    pub fn unit() -> impl Strategy<Value = DVec3> {
        point(1.0).prop_filter("not too short", |v| v.length() > 0.1).prop_map(|v| v.normalize())
    }

    /// A rigid transform (unit quaternion, translation in metres).
    pub fn rigid() -> impl Strategy<Value = (DQuat, DVec3)> {
        (unit(), -std::f64::consts::PI..std::f64::consts::PI, point(3.0))
            .prop_map(|(axis, angle, t)| (DQuat::from_axis_angle(axis, angle), t))
    }

    /// Two unit vectors perpendicular to the unit vector `n`, forming with it a
    /// right-handed orthonormal basis.
    pub fn basis(n: DVec3) -> (DVec3, DVec3) {
        n.any_orthonormal_pair()
    }

    /// `a` and `b` agree within `SLACK` relative to `scale` (metres).
    pub fn close(a: DVec3, b: DVec3, scale: f64) -> bool {
        a.distance(b) <= SLACK * scale.max(1.0)
    }

    /// Check that no sampled surface point is closer to `p` than `q`, that the
    /// support function bounds the samples and is attained by them to within
    /// `resolution` (metres), and that the bounding sphere holds every sample.
    pub fn check_samples(
        shape: &super::Shape,
        p: DVec3,
        q: DVec3,
        samples: &[DVec3],
        dir: DVec3,
        resolution: f64,
    ) -> Result<(), TestCaseError> {
        let d = p.distance(q);
        let scale = 1.0 + p.length() + d;
        let mut best_support = f64::NEG_INFINITY;
        let support = shape.support(dir);
        let sphere = shape.bounding_sphere();
        for &x in samples {
            let dx = p.distance(x);
            prop_assert!(dx >= d - SLACK * scale, "sample {x} at {dx} is closer to {p} than Q = {q} at {d}");
            best_support = best_support.max(x.dot(dir));
            if let Some((c, r)) = sphere {
                prop_assert!(x.distance(c) <= r + SLACK * scale, "sample {x} outside bounding sphere ({c}, {r})");
            }
        }
        prop_assert!(support >= best_support - SLACK * scale, "support {support} below sampled maximum {best_support}");
        prop_assert!(
            support <= best_support + resolution,
            "support {support} not attained: sampled maximum {best_support}"
        );
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    //! Tests of the `Shape` dispatch: validation messages, normalisation and
    //! the strict reach test, which are shared by all primitives.

    use super::*;

    fn cylinder(taper: f64) -> Shape {
        Shape::Cylinder(Cylinder { origin: DVec3::ZERO, axis: DVec3::Z, radius: 1.0, length: 2.0, taper })
    }

    #[test]
    fn validate_rejects_taper_above_one_with_field_and_value() {
        assert_eq!(cylinder(1.5).validate(), Err("cylinder taper must be in [0, 1], got 1.5".to_string()));
        assert_eq!(cylinder(1.0).validate(), Ok(()));
    }

    #[test]
    fn validate_rejects_zero_normal_and_nan_radius() {
        let plane = Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::ZERO });
        assert_eq!(plane.validate(), Err("plane normal must be non-zero, got [0, 0, 0]".to_string()));
        let shell = Shape::Shell(Shell { centre: DVec3::ZERO, axis: DVec3::Z, radius: f64::NAN, opening_angle: 0.0 });
        assert_eq!(shell.validate(), Err("shell radius must be finite and >= 0, got NaN".to_string()));
    }

    #[test]
    fn normalized_makes_directions_unit_and_keeps_rectangle_edges() {
        let plane = Shape::Plane(Plane { origin: DVec3::ONE, normal: DVec3::new(0.0, 0.0, 5.0) });
        assert_eq!(plane.normalized(), Shape::Plane(Plane { origin: DVec3::ONE, normal: DVec3::Z }));
        let rect = Shape::Rectangle(Rectangle {
            corner: DVec3::ZERO,
            edge1: DVec3::new(2.0, 0.0, 0.0),
            edge2: DVec3::new(0.0, 3.0, 0.0),
        });
        assert_eq!(rect.normalized(), rect);
    }

    #[test]
    fn reach_test_is_strict() {
        let plane = Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z });
        let p = DVec3::new(1.0, 2.0, 0.5);
        assert_eq!(plane.closest_point(p, 0.5), None);
        assert_eq!(plane.closest_point(p, 0.5000001), Some(DVec3::new(1.0, 2.0, 0.0)));
    }

    #[test]
    fn plane_is_unbounded_and_others_have_bounding_spheres() {
        let plane = Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z });
        assert_eq!(plane.bounding_sphere(), None);
        assert_eq!(plane.support(DVec3::X), f64::INFINITY);
        assert_eq!(cylinder(0.0).bounding_sphere(), Some((DVec3::ZERO, 2.0_f64.sqrt())));
    }
}
