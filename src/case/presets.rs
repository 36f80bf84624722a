//! Named presets of Schwartz et al. (2014) (docs/model.md §10): the seven projectiles, the parameter sets
//! PS1–PS5 (Table 1), the two paper beds and the small CI bed.

use crate::engine::walls::{Cylinder, Disk, Shape, Shell};
use glam::DVec3;

/// Grain–grain parameter set (S14 Table 1; μ_r = μ_t = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterSet {
    /// Static friction μ_s (dimensionless).
    pub mu_s: f64,
    /// Tangential restitution parameter ε_t (dimensionless).
    pub eps_t: f64,
    /// Normal restitution ε_n (dimensionless).
    pub eps_n: f64,
}

/// PS1–PS5 of S14 Table 1, by name ("PS1" … "PS5", case-insensitive).
pub fn parameter_set(name: &str) -> Option<ParameterSet> {
    let (mu_s, eps_t, eps_n) = match name.to_ascii_uppercase().as_str() {
        "PS1" => (0.0, 1.0, 0.73),
        "PS2" => (0.09, 0.65, 0.95),
        "PS3" => (0.10, 1.0, 0.80),
        "PS4" => (0.18, 0.95, 0.95),
        "PS5" => (0.265, 1.0, 0.95),
        _ => return None,
    };
    Some(ParameterSet { mu_s, eps_t, eps_n })
}

/// Names of the parameter-set presets.
pub const PARAMETER_SETS: [&str; 5] = ["PS1", "PS2", "PS3", "PS4", "PS5"];

/// A projectile preset: its face geometry in the body frame (tip at the origin, pointing −z) and
/// mass, with an estimate of its centre of mass and inertia for the 6-DOF model.
#[derive(Clone, Debug, PartialEq)]
pub struct ProjectilePreset {
    /// Preset name.
    pub name: &'static str,
    /// Wall parts, body frame with the tip at the origin (m).
    pub parts: Vec<Shape>,
    /// Mass (kg), S14 §2.3.
    pub mass: f64,
    /// Outer radius of the face (m).
    pub radius: f64,
    /// Radius if the projectile is a sphere (m).
    pub sphere_radius: Option<f64>,
    /// Centre of mass above the tip (m), for the 6-DOF model.
    pub com_height: f64,
    /// Principal moments (Ixx, Iyy, Izz) about the centre of mass (kg m²), for the 6-DOF model.
    pub inertia: DVec3,
}

/// Density of SUS304 steel (kg/m³), used only for 6-DOF inertia estimates (S14 §2.1: 8.00 g/cm³).
pub const STEEL_DENSITY: f64 = 8000.0;

/// Names of the projectile presets.
pub const PROJECTILES: [&str; 7] = ["sphere15", "disk10", "disk15", "disk20", "cone60", "cone90", "cone150"];

/// The preset called `name` (S14 §2.1 and §2.3; docs/model.md §10.3).
///
/// * sphere15: closed shell, diameter 15 mm, 4.7 g; inertia of a solid sphere.
/// * diskD: flat disk of diameter D mm (10, 15, 20; 4.5, 4.7, 4.7 g), infinitesimal thickness, normal
///   vertical; 6-DOF inertia of a solid steel cylinder of that diameter and mass.
/// * coneA: finite cylinder with taper 1, apex down, base diameters 10/15/20 mm for full apex
///   angles 60°/90°/150° (heights R/tan(α/2) = 8.66, 7.50, 2.68 mm), closed by a base disk, 4.7 g;
///   6-DOF inertia of a solid cone of that mass (an estimate: the real projectile has a body behind
///   the cone).
pub fn projectile(name: &str) -> Option<ProjectilePreset> {
    let lower = name.to_ascii_lowercase();
    let cone = |name: &'static str, angle_deg: f64, diameter: f64| {
        let r = diameter / 2.0;
        let l = r / (angle_deg.to_radians() / 2.0).tan();
        let m = 4.7e-3;
        ProjectilePreset {
            name,
            parts: vec![
                Shape::Cylinder(Cylinder {
                    origin: DVec3::new(0.0, 0.0, l / 2.0),
                    axis: DVec3::NEG_Z,
                    radius: r,
                    length: l,
                    taper: 1.0,
                }),
                Shape::Disk(Disk { origin: DVec3::new(0.0, 0.0, l), normal: DVec3::Z, radius: r, hole_radius: 0.0 }),
            ],
            mass: m,
            radius: r,
            sphere_radius: None,
            com_height: 0.75 * l,
            inertia: DVec3::new(
                m * (3.0 / 20.0 * r * r + 3.0 / 80.0 * l * l),
                m * (3.0 / 20.0 * r * r + 3.0 / 80.0 * l * l),
                0.3 * m * r * r,
            ),
        }
    };
    let disk = |name: &'static str, diameter: f64, m: f64| {
        let r = diameter / 2.0;
        let t = m / (STEEL_DENSITY * std::f64::consts::PI * r * r);
        ProjectilePreset {
            name,
            parts: vec![Shape::Disk(Disk { origin: DVec3::ZERO, normal: DVec3::Z, radius: r, hole_radius: 0.0 })],
            mass: m,
            radius: r,
            sphere_radius: None,
            com_height: t / 2.0,
            inertia: DVec3::new(m * (r * r / 4.0 + t * t / 12.0), m * (r * r / 4.0 + t * t / 12.0), 0.5 * m * r * r),
        }
    };
    Some(match lower.as_str() {
        "sphere15" => {
            let r = 7.5e-3;
            let m = 4.7e-3;
            ProjectilePreset {
                name: "sphere15",
                parts: vec![Shape::Shell(Shell {
                    centre: DVec3::new(0.0, 0.0, r),
                    axis: DVec3::Z,
                    radius: r,
                    opening_angle: 0.0,
                })],
                mass: m,
                radius: r,
                sphere_radius: Some(r),
                com_height: r,
                inertia: DVec3::splat(0.4 * m * r * r),
            }
        }
        "disk10" => disk("disk10", 0.010, 4.5e-3),
        "disk15" => disk("disk15", 0.015, 4.7e-3),
        "disk20" => disk("disk20", 0.020, 4.7e-3),
        "cone60" => cone("cone60", 60.0, 0.010),
        "cone90" => cone("cone90", 90.0, 0.015),
        "cone150" => cone("cone150", 150.0, 0.020),
        _ => return None,
    })
}

/// The paper's primary impact point (x, y) in metres: 1.14 mm from the axis (S14 §2.3). The
/// direction is not given in the paper; ejecta places it on the +x axis.
pub const PRIMARY_POINT: [f64; 2] = [1.14e-3, 0.0];

/// Impact point `k` of the paper's 9-point robustness set: k = 0 is the primary point, k = 1..8 lie
/// uniformly on a circle of radius 2 mm around it (S14 §2.3), starting on +x.
pub fn scatter_point(k: usize) -> [f64; 2] {
    if k == 0 {
        return PRIMARY_POINT;
    }
    let a = 2.0 * std::f64::consts::PI * (k - 1) as f64 / 8.0;
    [PRIMARY_POINT[0] + 2e-3 * a.cos(), PRIMARY_POINT[1] + 2e-3 * a.sin()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cone_heights_match_the_spec() {
        // docs/model.md §10.3: 8.66, 7.50, 2.68 mm
        for (n, h) in [("cone60", 8.66e-3), ("cone90", 7.50e-3), ("cone150", 2.68e-3)] {
            let p = projectile(n).unwrap();
            let top = p.parts.iter().map(|s| s.support(DVec3::Z)).fold(f64::MIN, f64::max);
            assert!((top - h).abs() < 0.01e-3, "{n}: {top}");
            let tip = -p.parts.iter().map(|s| s.support(DVec3::NEG_Z)).fold(f64::MIN, f64::max);
            assert!(tip.abs() < 1e-12, "{n} tip at {tip}");
        }
    }

    #[test]
    fn every_preset_resolves() {
        for n in PROJECTILES {
            assert!(projectile(n).is_some(), "{n}");
        }
        for n in PARAMETER_SETS {
            assert!(parameter_set(n).is_some(), "{n}");
        }
    }

    #[test]
    fn scatter_points_lie_on_the_two_millimetre_circle() {
        for k in 1..=8 {
            let p = scatter_point(k);
            let d = ((p[0] - PRIMARY_POINT[0]).powi(2) + (p[1] - PRIMARY_POINT[1]).powi(2)).sqrt();
            assert!((d - 2e-3).abs() < 1e-15);
        }
    }

    #[test]
    fn cone_has_its_apex_at_the_tip() {
        let p = projectile("cone90").unwrap();
        let tris: Vec<crate::engine::walls::mesh::Facet> =
            p.parts.iter().flat_map(|s| crate::engine::walls::mesh::shape_triangles(s, 64).unwrap()).collect();
        let zmin = tris.iter().flatten().map(|v| v.z).fold(f64::INFINITY, f64::min);
        let zmax = tris.iter().flatten().map(|v| v.z).fold(f64::NEG_INFINITY, f64::max);
        assert!(zmin.abs() < 1e-15 && (zmax - 7.5e-3).abs() < 1e-12, "{zmin} {zmax}");
        let rmax = tris.iter().flatten().map(|v| v.x.hypot(v.y)).fold(0.0, f64::max);
        assert!((rmax - 7.5e-3).abs() < 1e-12);
    }
}
