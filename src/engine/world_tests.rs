//! Regression tests of the step pipeline that need a whole [`World`].

use super::body::{Body, BodyPart, Prescribed};
use super::walls::{Plane, Shape};
use super::{MaterialTable, PairLaw, PairMaterial, Particles, World, WorldConfig};
use glam::DVec3;

/// A 10 mm sphere rolling slowly on the plane z = 0 with rolling friction, started at its static
/// overlap. Returns the world and its time step (s).
fn rolling_sphere(v0: f64) -> (World, f64) {
    let (r, m, g) = (0.01, 1.047e-2, 9.81);
    let kn = m * g / (1e-3 * r);
    let mat = PairMaterial { kn, kt: 2.0 / 7.0 * kn, eps_n: 0.5, eps_t: 0.5, mu_s: 1.0, mu_r: 0.2, mu_t: 0.0 };
    let h = crate::model::Oscillator::from_restitution(kn, m, 0.5).duration() / 50.0;
    let x = m * g / kn;
    let mut p = Particles::default();
    p.push(DVec3::new(0.0, 0.0, r - x), DVec3::new(v0, 0.0, 0.0), r, m, 0);
    p.omega[0] = DVec3::new(0.0, v0 / (r - x), 0.0);
    let plane =
        BodyPart { shape: Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z }), material: 1, spin: 0.0 };
    let bodies = vec![Body::walls("plane", vec![plane], Prescribed::default())];
    let mats = MaterialTable::uniform(2, PairLaw::from(&mat));
    let cfg = WorldConfig { h, gravity: DVec3::new(0.0, 0.0, -g), skin: 1e-3, ..WorldConfig::default() };
    (World::new(p, bodies, mats, cfg), h)
}

/// Regression: with the predicted spins the rolling limiter chattered (the torque flipped sign
/// at full magnitude every step after the stop) and the sphere crept on at a constant speed.
#[test]
fn rolling_friction_stops_a_sphere_without_chatter() {
    let v0 = 0.1;
    let (mut w, h) = rolling_sphere(v0);
    let t_stop = v0 / (5.0 / 7.0 * 0.2 * 9.81);
    w.run_steps((2.5 * t_stop / h) as u64).unwrap();
    let cap = 0.2 * 1.047e-2 * 9.81 * 0.01;
    let mut torque = 0.0;
    for _ in 0..100 {
        w.step().unwrap();
        torque += w.particles.torque[0].y.abs() / 100.0;
    }
    assert!(torque < 1e-3 * cap, "mean |torque| {torque:e} after the stop (cap {cap:e}): limiter chatter");
    let v = w.particles.vel[0].x;
    assert!(v.abs() < 1e-5 * v0, "sphere still moving at {v:e} m/s after the stop");
}

/// Regression: `World::from_bytes` failed (postcard `WontImplement`) for any world with a wall or
/// a body, because `Shape` and `Dynamics` were internally tagged in every format. A checkpoint
/// taken mid-run must restore and continue bit-identically.
#[test]
fn checkpoint_with_walls_and_a_dynamic_body_continues_identically() {
    let (mut w, _) = rolling_sphere(0.1);
    let mut ball = w.bodies[0].clone();
    ball.name = "ball".into();
    ball.geometry = super::BodyGeometry::Sphere { radius: 0.01, material: 1 };
    ball.dynamics = super::Dynamics::SixDof;
    ball.mass = 0.05;
    ball.inertia = DVec3::splat(0.4 * 0.05 * 1e-4);
    ball.pos = DVec3::new(0.05, 0.0, 0.03);
    ball.pos0 = ball.pos;
    ball.vel = DVec3::new(-0.5, 0.0, 0.0);
    w.bodies.push(ball);
    w.refresh_shapes();
    w.run_steps(200).unwrap();
    let bytes = w.to_bytes();
    let mut restored = World::from_bytes(&bytes).expect("checkpoint with walls and bodies restores");
    w.run_steps(300).unwrap();
    restored.run_steps(300).unwrap();
    assert_eq!(w.state_hash(), restored.state_hash());
}
