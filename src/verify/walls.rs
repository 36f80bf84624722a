//! Restitution of every wall primitive (docs/model.md §8): a grain dropped head-on onto a wall's face, and
//! onto its rims, edges, corners or apex, rebounds with the input ε_n, and the contact lasts
//! τ = sqrt(m/k_n) sqrt(π² + ln² ε_n): the contact uses the reduced mass μ = m of the grain
//! (docs/model.md §8.1, walls have infinite mass) and the overlap x = s − |p − Q| from the closest point Q.
//! The closest-point geometry itself is unit-tested inside `engine::walls`.
//!
//! Set-up: the paper's grain (R = 2.5 mm, 0.163 g) with k_n = 1.37e7 N/m (docs/model.md §7.1), ε_n = 0.5,
//! μ_s = 0, impact speed 1 m/s along the contact normal d̂ (from Q towards the grain centre), so
//! the centre moves on the line through Q and Q stays the closest point. Every wall is placed
//! with an arbitrary rotation and translation, so the primitives' frames are exercised too.
//! h = τ/50 and the contact begins half-way through a step (as in restitution.rs), so it also ends
//! half-way through one.
//!
//! Sites: plane face; disk face, outer rim (45° outwards), hole rim; rectangle face, edge (45°),
//! corner (along the outward diagonal); cylinder outer and inner face, end rim (45°); cone
//! (cylinder with taper 1) outer and inner face (along the slant normal), wide rim, apex (along the
//! axis); shell (60° opening) outer and inner face, rim (tangent to the sphere, into the opening).
//! Tolerances as restitution.rs: ε_n within 0.5 %, duration within 1 %.

use super::harness::{ContactTrace, Scenario};
use super::{Check, Row, Tolerance};
use crate::engine::PairMaterial;
use crate::engine::walls::{Cylinder, Disk, Plane, Rectangle, Shape, Shell};
use crate::model::Oscillator;
use glam::{DQuat, DVec3};

const SOURCE: &str = "S12 Eq. 15 with mu = m_grain (docs/model.md §8.1)";
const RADIUS: f64 = 2.5e-3;
const MASS: f64 = 0.163e-3;
const KN: f64 = 1.37e7;
const EPS: f64 = 0.5;

pub(super) const CHECK_PLANE: Check = Check {
    name: "walls/plane",
    summary: "grain bouncing on a plane: eps_n and duration with mu = m",
    run: || run(plane()),
};
pub(super) const CHECK_DISK: Check =
    Check { name: "walls/disk", summary: "grain bouncing on a disk's face, rim and hole rim", run: || run(disk()) };
pub(super) const CHECK_RECTANGLE: Check = Check {
    name: "walls/rectangle",
    summary: "grain bouncing on a rectangle's face, edge and corner",
    run: || run(rectangle()),
};
pub(super) const CHECK_CYLINDER: Check = Check {
    name: "walls/cylinder",
    summary: "grain bouncing on a cylinder's outer and inner face and end rim",
    run: || run(cylinder()),
};
pub(super) const CHECK_CONE: Check = Check {
    name: "walls/cone",
    summary: "grain bouncing on a cone's outer and inner face, wide rim and apex",
    run: || run(cone()),
};
pub(super) const CHECK_SHELL: Check = Check {
    name: "walls/shell",
    summary: "grain bouncing on an open shell's outer and inner face and rim",
    run: || run(shell()),
};

/// One impact site: the wall in its own frame, the contact point Q (m) and the unit contact
/// normal d̂ (from Q towards the grain) in that frame.
struct Site {
    name: String,
    shape: Shape,
    q: DVec3,
    d: DVec3,
}

fn site(prim: &str, where_: &str, shape: &Shape, q: DVec3, d: DVec3) -> Site {
    Site { name: format!("walls/{prim}/{where_}"), shape: shape.clone(), q, d: d.normalize() }
}

/// The rigid placement applied to every wall and site (rotation, translation in m).
fn placement() -> (DQuat, DVec3) {
    (DQuat::from_axis_angle(DVec3::new(0.3, -0.5, 0.8).normalize(), 0.7), DVec3::new(0.01, -0.02, 0.005))
}

fn plane() -> Vec<Site> {
    let s = Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z });
    vec![site("plane", "face", &s, DVec3::new(0.003, -0.001, 0.0), DVec3::Z)]
}

fn disk() -> Vec<Site> {
    let (r, r_in) = (0.01, 0.004);
    let s = Shape::Disk(Disk { origin: DVec3::ZERO, normal: DVec3::Z, radius: r, hole_radius: r_in });
    vec![
        site("disk", "face", &s, DVec3::new(0.007, 0.0, 0.0), DVec3::Z),
        site("disk", "rim", &s, DVec3::new(0.0, r, 0.0), DVec3::new(0.0, 1.0, 1.0)),
        site("disk", "hole_rim", &s, DVec3::new(r_in, 0.0, 0.0), DVec3::new(-1.0, 0.0, -1.0)),
    ]
}

fn rectangle() -> Vec<Site> {
    let (a, b) = (0.01, 0.006);
    let s = Shape::Rectangle(Rectangle {
        corner: DVec3::ZERO,
        edge1: DVec3::new(a, 0.0, 0.0),
        edge2: DVec3::new(0.0, b, 0.0),
    });
    vec![
        site("rectangle", "face", &s, DVec3::new(0.4 * a, 0.7 * b, 0.0), DVec3::Z),
        site("rectangle", "edge", &s, DVec3::new(0.5 * a, b, 0.0), DVec3::new(0.0, 1.0, 1.0)),
        site("rectangle", "corner", &s, DVec3::new(a, 0.0, 0.0), DVec3::new(1.0, -1.0, -1.0)),
    ]
}

fn cylinder() -> Vec<Site> {
    let (r, l) = (0.01, 0.02);
    let s = Shape::Cylinder(Cylinder { origin: DVec3::ZERO, axis: DVec3::Z, radius: r, length: l, taper: 0.0 });
    let t = DVec3::new(0.6, 0.8, 0.0);
    vec![
        site("cylinder", "outer_face", &s, r * t + DVec3::new(0.0, 0.0, 0.003), t),
        site("cylinder", "inner_face", &s, r * t - DVec3::new(0.0, 0.0, 0.004), -t),
        site("cylinder", "end_rim", &s, r * t + DVec3::new(0.0, 0.0, 0.5 * l), t + DVec3::Z),
    ]
}

fn cone() -> Vec<Site> {
    let (r, l) = (0.01, 0.01);
    let s = Shape::Cylinder(Cylinder { origin: DVec3::ZERO, axis: DVec3::Z, radius: r, length: l, taper: 1.0 });
    let t = DVec3::new(-0.8, 0.6, 0.0);
    // Slant from the wide rim (z = −L/2, t = R) to the apex (z = L/2, t = 0); outward normal
    // (R N̂ + L T̂)/sqrt(R² + L²) in the meridional plane.
    let mid = 0.5 * r * t;
    let normal = r * DVec3::Z + l * t;
    vec![
        site("cone", "outer_face", &s, mid, normal),
        site("cone", "inner_face", &s, mid, -normal),
        site("cone", "wide_rim", &s, r * t - 0.5 * l * DVec3::Z, t - DVec3::Z),
        site("cone", "apex", &s, 0.5 * l * DVec3::Z, DVec3::Z),
    ]
}

fn shell() -> Vec<Site> {
    let (r, open) = (0.0075, 60f64.to_radians());
    let s = Shape::Shell(Shell { centre: DVec3::ZERO, axis: DVec3::Z, radius: r, opening_angle: open });
    let t = DVec3::new(0.0, -1.0, 0.0);
    let polar = 120f64.to_radians();
    let radial = polar.cos() * DVec3::Z + polar.sin() * t;
    let rim = r * (open.cos() * DVec3::Z + open.sin() * t);
    // Tangent to the sphere at the rim, pointing into the opening (towards smaller polar angle).
    let into_opening = open.sin() * DVec3::Z - open.cos() * t;
    vec![
        site("shell", "outer_face", &s, r * radial, radial),
        site("shell", "inner_face", &s, r * radial, -radial),
        site("shell", "rim", &s, rim, into_opening),
    ]
}

fn material() -> PairMaterial {
    PairMaterial { kn: KN, kt: 2.0 / 7.0 * KN, eps_n: EPS, eps_t: 1.0, mu_s: 0.0, mu_r: 0.0, mu_t: 0.0 }
}

/// Bounces the grain on `s` and returns (ε, duration (s)).
fn bounce(s: &Site) -> (f64, f64) {
    let (rot, shift) = placement();
    let shape = s.shape.transformed(rot, shift);
    let (q, d) = (rot * s.q + shift, rot * s.d);
    let osc = Oscillator::from_restitution(KN, MASS, EPS);
    let h = osc.duration() / 50.0;
    let v = 1.0;
    let start = q + (RADIUS + 10.5 * v * h) * d;
    let mut w = Scenario::new(material(), h).wall(shape).sphere(start, -v * d, RADIUS, MASS).build();
    w.set_threads(1);
    let overlap = |w: &crate::engine::World| RADIUS - w.particles.pos[0].distance(q);
    let mut trace = ContactTrace::default();
    trace.push(0.0, overlap(&w));
    for _ in 0..120 {
        w.step().expect("single bounce does not diverge");
        trace.push(w.time, overlap(&w));
    }
    let (t0, t1) = trace.start_end().unwrap_or((0.0, 0.0));
    (w.particles.vel[0].dot(d) / v, t1 - t0)
}

fn run(sites: Vec<Site>) -> Vec<Row> {
    let tau = Oscillator::from_restitution(KN, MASS, EPS).duration();
    let mut rows = Vec::new();
    for s in &sites {
        let (eps, dur) = bounce(s);
        rows.push(Row::new(format!("{}/eps_n", s.name), "1", EPS, eps, Tolerance::Relative(0.005), SOURCE));
        rows.push(Row::new(format!("{}/duration", s.name), "s", tau, dur, Tolerance::Relative(0.01), SOURCE));
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::super::assert_check;

    #[test]
    fn walls_plane() {
        assert_check(&super::CHECK_PLANE);
    }
    #[test]
    fn walls_disk() {
        assert_check(&super::CHECK_DISK);
    }
    #[test]
    fn walls_rectangle() {
        assert_check(&super::CHECK_RECTANGLE);
    }
    #[test]
    fn walls_cylinder() {
        assert_check(&super::CHECK_CYLINDER);
    }
    #[test]
    fn walls_cone() {
        assert_check(&super::CHECK_CONE);
    }
    #[test]
    fn walls_shell() {
        assert_check(&super::CHECK_SHELL);
    }
}
