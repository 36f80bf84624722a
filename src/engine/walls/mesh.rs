//! Triangle meshes of the wall primitives: the facets that the external codes read as ASCII STL
//! (`external::stl`) and that the native engine uses as [`Triangle`] walls when a case sets
//! `contact.wall_mesh = "facets"`. One function makes both, so both see the same facets.

use super::{Cylinder, Disk, Rectangle, Shape, Triangle};
use glam::DVec3;
use std::f64::consts::PI;

/// One facet: three vertices (m).
pub type Facet = [DVec3; 3];

/// Segments around the container's side wall (the decks' default).
pub const CONTAINER_SEGMENTS: usize = 128;

/// Segments around a projectile's curved edges (the decks' default).
pub const PROJECTILE_SEGMENTS: usize = 64;

/// `facets` as triangle walls.
pub fn as_triangles(facets: &[Facet]) -> Vec<Shape> {
    facets.iter().map(|&vertices| Shape::Triangle(Triangle { vertices })).collect()
}

/// Open vertical cylinder about the z axis from `z0` to `z1` (m) as a prism of `n` flat sides
/// whose faces are tangent to the circle of radius `radius` (m): the polygon is circumscribed, so
/// no grain of a bed settled against the exact cylinder overlaps a facet at the start (an
/// inscribed polygon would push the grains at its flats by up to `radius` (1 − cos π/n)).
pub fn open_cylinder(radius: f64, z0: f64, z1: f64, n: usize) -> Vec<Facet> {
    let rv = radius / (PI / n as f64).cos();
    let p = |k: usize, z: f64| {
        let a = 2.0 * PI * k as f64 / n as f64;
        DVec3::new(rv * a.cos(), rv * a.sin(), z)
    };
    (0..n).flat_map(|k| [[p(k, z0), p(k + 1, z0), p(k + 1, z1)], [p(k, z0), p(k + 1, z1), p(k, z1)]]).collect()
}

/// Square in the plane z = `z` (m) centred on the axis with half-width `half` (m), two triangles.
pub fn square(half: f64, z: f64) -> Vec<Facet> {
    let a = DVec3::new(-half, -half, z);
    let b = DVec3::new(half, -half, z);
    let c = DVec3::new(half, half, z);
    let d = DVec3::new(-half, half, z);
    vec![[a, b, c], [a, c, d]]
}

/// Two unit vectors perpendicular to the unit `axis` and to each other.
fn basis(axis: DVec3) -> (DVec3, DVec3) {
    let helper = if axis.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let u = (helper - axis * helper.dot(axis)).normalize();
    (u, axis.cross(u))
}

fn cylinder(c: &Cylinder, n: usize) -> Vec<Facet> {
    let (u, v) = basis(c.axis.normalize());
    let wide = c.origin - c.axis.normalize() * (0.5 * c.length);
    let narrow = c.origin + c.axis.normalize() * (0.5 * c.length);
    let rn = c.narrow_radius();
    let ring = |centre: DVec3, r: f64, k: usize| {
        let a = 2.0 * PI * k as f64 / n as f64;
        centre + r * (a.cos() * u + a.sin() * v)
    };
    let mut out = Vec::new();
    for k in 0..n {
        let (w0, w1) = (ring(wide, c.radius, k), ring(wide, c.radius, k + 1));
        if rn == 0.0 {
            out.push([narrow, w1, w0]);
        } else {
            let (n0, n1) = (ring(narrow, rn, k), ring(narrow, rn, k + 1));
            out.push([w0, w1, n1]);
            out.push([w0, n1, n0]);
        }
    }
    out
}

fn disk(d: &Disk, n: usize) -> Vec<Facet> {
    let nrm = d.normal.normalize();
    let (u, v) = basis(nrm);
    let ring = |r: f64, k: usize| {
        let a = 2.0 * PI * k as f64 / n as f64;
        d.origin + r * (a.cos() * u + a.sin() * v)
    };
    let mut out = Vec::new();
    for k in 0..n {
        if d.hole_radius > 0.0 {
            let (i0, i1, o0, o1) =
                (ring(d.hole_radius, k), ring(d.hole_radius, k + 1), ring(d.radius, k), ring(d.radius, k + 1));
            out.push([i0, o0, o1]);
            out.push([i0, o1, i1]);
        } else {
            out.push([d.origin, ring(d.radius, k), ring(d.radius, k + 1)]);
        }
    }
    out
}

fn rectangle(r: &Rectangle) -> Vec<Facet> {
    let (a, b, c, d) = (r.corner, r.corner + r.edge1, r.corner + r.edge1 + r.edge2, r.corner + r.edge2);
    vec![[a, b, c], [a, c, d]]
}

/// Triangles of one projectile part (body frame, m) with `n` segments around curved edges, or the
/// reason it has no mesh (planes are unbounded; shells are only supported as the sphere
/// projectile, which both codes model as one large particle).
pub fn shape_triangles(shape: &Shape, n: usize) -> Result<Vec<Facet>, String> {
    match shape {
        Shape::Cylinder(c) => Ok(cylinder(c, n)),
        Shape::Disk(d) => Ok(disk(d, n)),
        Shape::Rectangle(r) => Ok(rectangle(r)),
        Shape::Triangle(t) => Ok(vec![t.vertices]),
        Shape::Plane(_) => Err("an infinite plane cannot be a projectile mesh".into()),
        Shape::Shell(_) => Err("a spherical shell part is only supported as the sphere projectile preset".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circumscribed_cylinder_faces_touch_the_circle() {
        let t = open_cylinder(0.04, 0.0, 0.1, 128);
        assert_eq!(t.len(), 256);
        // midpoint of a bottom edge lies on the circle
        let m = 0.5 * (t[0][0] + t[0][1]);
        assert!(((m.x * m.x + m.y * m.y).sqrt() - 0.04).abs() < 1e-15);
    }
}
