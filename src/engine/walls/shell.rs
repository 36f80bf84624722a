//! Spherical shell wall with an optional circular opening (docs/model.md §8.2 item 7):
//! two-sided, zero thickness.
//!
//! The shell is the sphere of radius R about the centre C, less the cap of
//! polar half-angle θ_open about +N̂ (0 = closed sphere, π/2 = a hemisphere
//! open towards +N̂, π = only the pole C − R N̂ is left). With ρ = p − C:
//! * polar angle of ρ from N̂ ≥ θ_open: Q = C + R ρ/|ρ| (radial projection);
//! * otherwise the closest point is on the rim circle on p's meridian,
//!   Q = C + R cos θ_open N̂ + R sin θ_open T̂ (T̂ = ρ_T/|ρ_T|);
//! * on the axis inside the opening (ρ ∥ +N̂) the whole rim is equidistant:
//!   the axial phantom point at the rim distance is returned, on the rim's
//!   side of p, or `None` if p is level with the rim (pulls cancel);
//! * at the centre (ρ = 0) every shell point is at distance R. For an open
//!   shell the pulls of the remaining surface add up to −N̂ (away from the
//!   opening), so Q = p − R N̂ (the pole opposite the opening; the particle is
//!   pushed out through the opening); contact iff R < reach. A closed shell
//!   pulls equally in all directions and returns `None`. (C + R N̂ would not
//!   do: it lies inside the opening when θ_open > 0, and the force from it
//!   would push the particle away from the opening.)

use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// A spherical shell about `centre`, with an opening about +`axis`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shell {
    /// Centre C of the sphere (metres).
    pub centre: DVec3,
    /// Direction N̂ of the opening's centre from C (dimensionless; unit after
    /// `normalized`).
    pub axis: DVec3,
    /// Sphere radius R (metres), >= 0.
    pub radius: f64,
    /// Half-angle θ_open of the circular opening about +axis (radians), in
    /// [0, π]; 0 is a closed sphere, π/2 a hemisphere.
    pub opening_angle: f64,
}

impl Shell {
    /// Closest point Q (metres) of the shell to `p` (metres) if |p − Q| <
    /// `reach` (metres); phantom points and `None` on the axis and at the
    /// centre as described in the module docs.
    pub fn closest_point(&self, p: DVec3, reach: f64) -> Option<DVec3> {
        let n = self.axis;
        let big_r = self.radius;
        let rho = p - self.centre;
        let r = rho.length();
        if r <= super::AXIS_REL_TOL * big_r {
            if self.opening_angle > 0.0 {
                return super::within(p, p - big_r * n, reach);
            }
            return None;
        }
        let z = rho.dot(n);
        let rho_t = rho - z * n;
        let t = rho_t.length();
        if t.atan2(z) >= self.opening_angle {
            return super::within(p, self.centre + (big_r / r) * rho, reach);
        }
        let (sin_o, cos_o) = self.opening_angle.sin_cos();
        let scale = r + big_r;
        if t > super::AXIS_REL_TOL * scale {
            let q = self.centre + big_r * cos_o * n + (big_r * sin_o / t) * rho_t;
            return super::within(p, q, reach);
        }
        super::axial_query(p, n, big_r * cos_o - z, big_r * sin_o, scale, reach)
    }

    /// Largest x·`dir` (metres) over the shell (`dir` unit): C·dir + R when
    /// the polar angle of `dir` is >= θ_open, else the rim circle's support
    /// C·dir + R (cos θ_open dir_N + sin θ_open |dir_T|).
    pub fn support(&self, dir: DVec3) -> f64 {
        let dn = dir.dot(self.axis);
        let dt = super::perpendicular(dir, self.axis).length();
        let base = self.centre.dot(dir);
        if dt.atan2(dn) >= self.opening_angle {
            base + self.radius
        } else {
            let (sin_o, cos_o) = self.opening_angle.sin_cos();
            base + self.radius * (cos_o * dn + sin_o * dt)
        }
    }

    /// Enclosing sphere (centre, radius in metres): (C, R).
    pub fn bounding_sphere(&self) -> (DVec3, f64) {
        (self.centre, self.radius)
    }

    /// Err unless the vectors are finite, the axis non-zero, the radius finite
    /// and >= 0, and the opening angle in [0, π].
    pub fn validate(&self) -> Result<(), String> {
        super::check_finite("shell", "centre", self.centre)?;
        super::check_direction("shell", "axis", self.axis)?;
        super::check_non_negative("shell", "radius", self.radius)?;
        if !(0.0..=std::f64::consts::PI).contains(&self.opening_angle) {
            return Err(format!("shell opening_angle must be in [0, pi], got {}", self.opening_angle));
        }
        Ok(())
    }

    /// The same shell with a unit axis.
    pub fn normalized(&self) -> Shell {
        Shell { axis: self.axis.normalize(), ..self.clone() }
    }

    /// The shell moved by x → `rotation` * x + `translation` (metres).
    pub fn transformed(&self, rotation: DQuat, translation: DVec3) -> Shell {
        Shell { centre: rotation * self.centre + translation, axis: rotation * self.axis, ..self.clone() }
    }
}

#[cfg(test)]
mod tests {
    //! Tests of the shell: hand-computed closest points on the sphere from
    //! outside and inside, on the rim from inside the opening's cone, at the
    //! polar boundary, the on-axis phantom point inside the opening, the
    //! cancelling level-with-rim and closed-centre cases, the open-shell
    //! centre, and the θ_open = π point limit; (property tests) |Q − C| = R
    //! with Q outside the opening, no densely sampled shell point is closer,
    //! support and bounding sphere bound the samples, and `transformed`
    //! commutes with the query.

    use super::super::Shape;
    use super::super::test_support::{SLACK, basis, check_samples, close, point, rigid, unit};
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, PI};

    /// Unit sphere at the origin, open towards +z with half-angle `opening`.
    fn shell(opening: f64) -> Shell {
        Shell { centre: DVec3::ZERO, axis: DVec3::Z, radius: 1.0, opening_angle: opening }
    }

    fn q(s: &Shell, p: DVec3) -> Option<DVec3> {
        s.closest_point(p, f64::INFINITY)
    }

    fn assert_near(a: Option<DVec3>, b: DVec3) {
        let a = a.expect("expected a contact");
        assert!(a.distance(b) < 1e-14, "{a} != {b}");
    }

    #[test]
    fn sphere_point_from_outside_and_inside_is_radial() {
        let h = shell(FRAC_PI_2);
        assert_near(q(&h, DVec3::new(0.0, 0.0, -2.0)), DVec3::new(0.0, 0.0, -1.0));
        assert_near(q(&h, DVec3::new(0.3, 0.0, -0.4)), DVec3::new(0.6, 0.0, -0.8));
    }

    #[test]
    fn polar_angle_equal_to_opening_projects_onto_sphere() {
        assert_near(q(&shell(FRAC_PI_2), DVec3::new(2.0, 0.0, 0.0)), DVec3::X);
    }

    #[test]
    fn inside_opening_cone_gives_rim_point() {
        assert_near(q(&shell(FRAC_PI_2), DVec3::new(1.0, 0.0, 1.0)), DVec3::X);
        // θ_open = π/3: rim at z = 1/2, radius √3/2.
        let rim = DVec3::new(0.0, 3.0_f64.sqrt() / 2.0, 0.5);
        assert_near(q(&shell(FRAC_PI_3), DVec3::new(0.0, 0.1, 0.9)), rim);
        assert_near(q(&shell(FRAC_PI_3), DVec3::new(0.0, 0.1, 3.0)), rim);
    }

    #[test]
    fn on_axis_inside_opening_gives_axial_phantom_point_at_rim_distance() {
        // Hemisphere rim at z = 0, radius 1, from (0, 0, 0.5): √1.25, towards −z.
        let d = 1.25_f64.sqrt();
        let p = DVec3::new(0.0, 0.0, 0.5);
        assert_near(shell(FRAC_PI_2).closest_point(p, 1.2), DVec3::new(0.0, 0.0, 0.5 - d));
        assert_eq!(shell(FRAC_PI_2).closest_point(p, 1.1), None);
        // θ_open = π/3 from (0, 0, 2): rim at z = 1/2, radius √3/2 → √3.
        let d = 3.0_f64.sqrt();
        assert_near(q(&shell(FRAC_PI_3), DVec3::new(0.0, 0.0, 2.0)), DVec3::new(0.0, 0.0, 2.0 - d));
        // From (0, 0, 0.2), below the rim: phantom towards +z.
        let d = (0.09_f64 + 0.75).sqrt();
        assert_near(q(&shell(FRAC_PI_3), DVec3::new(0.0, 0.0, 0.2)), DVec3::new(0.0, 0.0, 0.2 + d));
    }

    #[test]
    fn on_axis_level_with_rim_has_no_contact() {
        assert_eq!(q(&shell(FRAC_PI_3), DVec3::new(0.0, 0.0, 0.5)), None);
    }

    #[test]
    fn on_axis_opposite_opening_gives_pole() {
        assert_near(q(&shell(FRAC_PI_3), DVec3::new(0.0, 0.0, -0.25)), DVec3::new(0.0, 0.0, -1.0));
    }

    #[test]
    fn centre_of_open_shell_gives_pole_opposite_opening() {
        let h = shell(FRAC_PI_2);
        assert_near(h.closest_point(DVec3::ZERO, 1.5), DVec3::new(0.0, 0.0, -1.0));
        assert_eq!(h.closest_point(DVec3::ZERO, 1.0), None);
    }

    #[test]
    fn centre_of_closed_shell_has_no_net_contact() {
        assert_eq!(q(&shell(0.0), DVec3::ZERO), None);
    }

    #[test]
    fn closed_shell_on_axis_is_radial() {
        assert_near(q(&shell(0.0), DVec3::new(0.0, 0.0, 3.0)), DVec3::Z);
        assert_near(q(&shell(0.0), DVec3::new(0.0, 0.5, 0.0)), DVec3::Y);
    }

    #[test]
    fn opening_pi_leaves_only_the_pole() {
        let pole = DVec3::new(0.0, 0.0, -1.0);
        let s = shell(PI);
        assert!(q(&s, DVec3::new(1.0, 1.0, 1.0)).unwrap().distance(pole) < 1e-12);
        assert!(q(&s, DVec3::new(0.0, 0.0, 0.7)).unwrap().distance(pole) < 1e-12);
        assert_near(q(&s, DVec3::new(0.0, 0.0, -3.0)), pole);
    }

    #[test]
    fn rotated_on_axis_phantom_point_stays_axial() {
        let rot = DQuat::from_rotation_x(-1.2) * DQuat::from_rotation_y(0.5);
        let t = DVec3::new(-0.5, 0.25, 2.0);
        let shape = Shape::Shell(shell(FRAC_PI_2)).transformed(rot, t);
        let p = rot * DVec3::new(0.0, 0.0, 0.5) + t;
        let qq = shape.closest_point(p, 2.0).unwrap();
        let dir = (qq - p).normalize();
        assert!(dir.dot(-(rot * DVec3::Z)) > 1.0 - 1e-12);
        assert!((qq.distance(p) - 1.25_f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn support_of_hemisphere_towards_opening_is_rim() {
        let h = shell(FRAC_PI_2);
        assert!(h.support(DVec3::Z).abs() < 1e-15);
        assert_eq!(h.support(-DVec3::Z), 1.0);
        assert_eq!(h.support(DVec3::X), 1.0);
    }

    #[test]
    fn validate_rejects_opening_beyond_pi() {
        assert_eq!(shell(4.0).validate(), Err("shell opening_angle must be in [0, pi], got 4".to_string()));
        assert_eq!(shell(PI).validate(), Ok(()));
    }

    fn shell_strategy() -> impl Strategy<Value = Shell> {
        (point(1.0), unit(), 0.0..2.0f64, 0.0..PI, 0..5u8).prop_map(|(centre, axis, radius, opening, kind)| Shell {
            centre,
            axis,
            radius,
            opening_angle: match kind {
                0 => 0.0,
                1 => FRAC_PI_2,
                2 => PI,
                _ => opening,
            },
        })
    }

    fn samples(s: &Shell) -> Vec<DVec3> {
        let (u, v) = basis(s.axis);
        let mut out = Vec::new();
        for i in 0..=100 {
            let theta = s.opening_angle + (PI - s.opening_angle) * i as f64 / 100.0;
            let (st, ct) = theta.sin_cos();
            for j in 0..200 {
                let phi = std::f64::consts::TAU * j as f64 / 200.0;
                let w = phi.cos() * u + phi.sin() * v;
                out.push(s.centre + s.radius * (ct * s.axis + st * w));
            }
        }
        out
    }

    proptest! {
        #[test]
        fn q_lies_on_shell_outside_opening_and_no_sampled_point_is_closer(
            s in shell_strategy(), p in point(4.0), dir in unit()
        ) {
            let q = s.closest_point(p, f64::INFINITY).unwrap();
            let scale = 1.0 + p.length();
            let rel = q - s.centre;
            prop_assert!((rel.length() - s.radius).abs() <= SLACK * scale);
            // Outside the cap: axial coordinate at most R cos θ_open.
            prop_assert!(rel.dot(s.axis) <= s.radius * s.opening_angle.cos() + SLACK * scale);
            // Polar step π/100 and azimuthal step 2π/200 on R ≤ 2 → resolution < 2e-3.
            check_samples(&Shape::Shell(s.clone()), p, q, &samples(&s), dir, 2e-3)?;
        }

        #[test]
        fn transformed_shell_query_equals_transformed_answer(
            s in shell_strategy(), p in point(4.0), (rot, t) in rigid()
        ) {
            let shape = Shape::Shell(s);
            let q = shape.closest_point(p, f64::INFINITY).unwrap();
            let moved = shape.transformed(rot, t);
            let q2 = moved.closest_point(rot * p + t, f64::INFINITY).unwrap();
            prop_assert!(close(q2, rot * q + t, 10.0), "{q2} vs {}", rot * q + t);
        }
    }
}
