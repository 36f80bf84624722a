//! Regression tests of the step pipeline that need a whole [`World`].

use super::body::{Body, BodyPart, Prescribed};
use super::neighbors::CHUNK;
use super::walls::{Plane, Shape};
use super::{MaterialTable, PairLaw, PairMaterial, Particles, World, WorldConfig};
use glam::DVec3;

/// A 10 mm sphere rolling slowly on the plane z = 0 with rolling friction, started at its static
/// overlap. Returns the world and its time step (s).
fn rolling_sphere(v0: f64) -> (World, f64) {
    let (r, m, g) = (0.01, 1.047e-2, 9.81);
    let kn = m * g / (1e-3 * r);
    let mat = PairMaterial { kn, kt: 2.0 / 7.0 * kn, eps_n: 0.5, eps_t: 0.5, mu_s: 1.0, mu_r: 0.2, mu_t: 0.0 };
    let h = contact_duration(kn, m, 0.5) / 50.0;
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

/// A world restored from a checkpoint holds no more heap than the world saved: the decoder grows
/// an array of more than 1 MiB by doubling (up to twice its length) unless the restored world
/// releases the spare capacity. 50,000 grains in a touching lattice, so that the particle arrays
/// and the pair history are above that size; the restored world continues bit for bit.
#[test]
fn a_restored_world_holds_no_more_heap_than_the_world_saved() {
    let (r, m) = (1e-3, 1e-5);
    let mat = PairMaterial { kn: 1e4, kt: 2.0 / 7.0 * 1e4, eps_n: 0.5, eps_t: 0.5, mu_s: 0.5, mu_r: 0.0, mu_t: 0.0 };
    let mut p = Particles::default();
    for k in 0..20 {
        for j in 0..50 {
            for i in 0..50 {
                let x = DVec3::new(i as f64, j as f64, k as f64) * 1.999 * r + DVec3::splat(r);
                p.push(x, DVec3::ZERO, r, m, 0);
            }
        }
    }
    let plane =
        BodyPart { shape: Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z }), material: 1, spin: 0.0 };
    let bodies = vec![Body::walls("floor", vec![plane], Prescribed::default())];
    let cfg = WorldConfig { h: 1e-6, gravity: DVec3::new(0.0, 0.0, -9.81), skin: 2e-4, ..WorldConfig::default() };
    let mut w = World::new(p, bodies, MaterialTable::uniform(2, PairLaw::from(&mat)), cfg);
    w.run_steps(2).unwrap();
    assert!(w.nl.history.len() > 100_000, "{} pairs", w.nl.history.len());
    let mut restored = World::from_bytes(&w.to_bytes()).unwrap();
    let (saved, back) = (w.heap_breakdown(), restored.heap_breakdown());
    assert!(back.particles <= saved.particles, "particles {} B restored, {} B saved", back.particles, saved.particles);
    assert!(
        back.pair_history <= saved.pair_history,
        "pair history {} B restored, {} B saved",
        back.pair_history,
        saved.pair_history
    );
    assert!(back.total() <= saved.total(), "{back:?} restored, {saved:?} saved");
    w.run_steps(3).unwrap();
    restored.run_steps(3).unwrap();
    assert_eq!(w.state_hash(), restored.state_hash());
}

/// Sleeping: a grain at rest on a plane falls asleep after the quiet steps and
/// stays frozen bit for bit; a grain falling onto it wakes it, and both then move.
#[test]
fn a_resting_grain_sleeps_and_a_falling_grain_wakes_it() {
    let (mut w, h) = rolling_sphere(0.0);
    w.cfg.sleep = super::world::Sleep { speed: 1e-3, steps: 50, wake: 0.0 };
    w.run_steps(60).unwrap();
    assert!(w.particles.quiet[0] >= 50, "quiet for {} steps", w.particles.quiet[0]);
    assert_eq!(w.particles.vel[0], DVec3::ZERO);
    let x0 = w.particles.pos[0];
    w.run_steps(500).unwrap();
    assert_eq!(w.particles.pos[0], x0, "a sleeping grain must not move");

    // A second grain 0.1 mm above it, falling at 0.2 m/s.
    let (r, m) = (w.particles.radius[0], w.particles.mass[0]);
    w.particles.push(x0 + DVec3::new(0.0, 0.0, 2.0 * r + 1e-4), DVec3::new(0.0, 0.0, -0.2), r, m, 0);
    w.invalidate();
    let steps_to_touch = (1e-4 / 0.2 / h).ceil() as u64;
    w.run_steps(steps_to_touch + 5).unwrap();
    assert!(w.particles.quiet[0] < 50, "the falling grain did not wake the sleeping one");
    w.run_steps(20).unwrap();
    assert_ne!(w.particles.pos[0], x0, "the woken grain must respond to the impact");
}

/// Sleeping goes by a grain's mean speed over the sleep length, not its speed at each step: a
/// free grain drifting at half the sleep speed falls asleep after the sleep length, one drifting
/// at twice the sleep speed never does, and one shaken at 20 times the sleep speed about a fixed
/// point (a ringing bed) sleeps too.
#[test]
fn a_grain_sleeps_by_its_mean_speed_over_the_sleep_length() {
    let (r, m) = (2.5e-3, 1.63e-4);
    let mat = PairMaterial { kn: 1e6, kt: 2.0 / 7.0 * 1e6, eps_n: 0.5, eps_t: 1.0, mu_s: 0.5, mu_r: 0.0, mu_t: 0.0 };
    let (speed, steps, h) = (1e-3, 100, 1e-6);
    let world = |v: DVec3| {
        let mut p = Particles::default();
        p.push(DVec3::ZERO, v, r, m, 0);
        let cfg = WorldConfig { h, gravity: DVec3::ZERO, skin: 1e-4, ..WorldConfig::default() };
        let mut w = World::new(p, Vec::new(), MaterialTable::uniform(1, PairLaw::from(&mat)), cfg);
        w.cfg.sleep = super::world::Sleep { speed, steps, wake: 0.0 };
        w
    };
    let mut slow = world(DVec3::new(0.5 * speed, 0.0, 0.0));
    slow.run_steps(steps as u64 + 1).unwrap();
    assert!(slow.particles.quiet[0] >= steps && slow.particles.vel[0] == DVec3::ZERO, "the slow drift sleeps");
    let mut fast = world(DVec3::new(2.0 * speed, 0.0, 0.0));
    fast.run_steps(10 * steps as u64).unwrap();
    assert!(fast.particles.quiet[0] < steps, "the fast drift never sleeps ({} quiet steps)", fast.particles.quiet[0]);
    let mut shaken = world(DVec3::ZERO);
    let mut asleep_at = None;
    for k in 0..3 * steps as u64 {
        // ±20 × the sleep speed, alternating every 2 steps: it stays within 2 h × 20 × speed.
        if shaken.particles.quiet[0] < steps {
            let sign = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
            shaken.particles.vel[0] = DVec3::new(sign * 20.0 * speed, 0.0, 0.0);
        } else {
            asleep_at.get_or_insert(k);
        }
        shaken.run_steps(1).unwrap();
    }
    assert!(asleep_at.is_some(), "the shaken grain never slept ({} quiet steps)", shaken.particles.quiet[0]);
}

/// The wake speed: a grain hitting a sleeping one at 0.2 m/s wakes it when the wake speed is
/// below 0.2 m/s and leaves it asleep, frozen in place, when the wake speed is above.
#[test]
fn only_a_grain_faster_than_the_wake_speed_wakes_a_sleeping_one() {
    let hit = |wake: f64| {
        let (mut w, h) = rolling_sphere(0.0);
        w.cfg.sleep = super::world::Sleep { speed: 1e-3, steps: 50, wake };
        w.run_steps(60).unwrap();
        let x0 = w.particles.pos[0];
        let (r, m) = (w.particles.radius[0], w.particles.mass[0]);
        w.particles.push(x0 + DVec3::new(0.0, 0.0, 2.0 * r + 1e-4), DVec3::new(0.0, 0.0, -0.2), r, m, 0);
        w.invalidate();
        let mut woken = false;
        for _ in 0..(1e-4 / 0.2 / h).ceil() as u64 + 200 {
            w.run_steps(1).unwrap();
            woken |= w.particles.quiet[0] < 50;
        }
        (woken, w.particles.pos[0] == x0, w.particles.vel[1].z)
    };
    let (woken, still, _) = hit(0.1);
    assert!(woken && !still, "a grain at 0.2 m/s must wake a sleeper when the wake speed is 0.1 m/s");
    let (woken, still, v_up) = hit(0.5);
    assert!(!woken && still, "a grain at 0.2 m/s must not wake a sleeper when the wake speed is 0.5 m/s");
    assert!(v_up > 0.0, "the falling grain rebounds from the frozen one ({v_up} m/s)");
}

/// With sleeping on, a checkpoint taken mid-run continues bit-identically, on another number of
/// threads.
#[test]
fn sleeping_is_deterministic_across_checkpoints_and_threads() {
    let build = || {
        let (mut w, _) = rolling_sphere(0.0);
        w.cfg.sleep = super::world::Sleep { speed: 1e-3, steps: 50, wake: 0.0 };
        let (x0, r, m) = (w.particles.pos[0], w.particles.radius[0], w.particles.mass[0]);
        w.particles.push(x0 + DVec3::new(0.3 * r, 0.0, 2.0 * r + 3e-3), DVec3::new(0.0, 0.0, -0.2), r, m, 0);
        w.invalidate();
        w
    };
    let mut a = build();
    a.set_threads(1);
    a.run_steps(60).unwrap();
    assert!(a.particles.quiet[0] >= 50, "the resting grain should be asleep before the hit");
    a.run_steps(2940).unwrap();
    assert!(a.particles.quiet[0] < 50 || a.particles.pos[0] != build().particles.pos[0], "never woken");
    let mut b = build();
    b.set_threads(1);
    b.run_steps(1300).unwrap();
    let mut b = World::from_bytes(&b.to_bytes()).unwrap();
    b.set_threads(2);
    b.run_steps(1700).unwrap();
    assert_eq!(a.state_hash(), b.state_hash());
    assert_eq!(a.particles.quiet, b.particles.quiet);
}

/// The mesh codes' convention that `contact.wall_mesh = "facets"` reproduces: a grain touching
/// the shared edge of two coplanar facets has one contact with each, so it feels twice the normal
/// force of the same overlap on the face of one facet (or on the exact plane).
#[test]
fn a_grain_on_a_shared_facet_edge_has_one_contact_per_facet() {
    use super::walls::Triangle;
    let (r, m) = (2.5e-3, 1.63e-4);
    let mat = PairMaterial { kn: 1e6, kt: 2.0 / 7.0 * 1e6, eps_n: 0.5, eps_t: 1.0, mu_s: 0.5, mu_r: 0.0, mu_t: 0.0 };
    let x = 1e-5;
    let force_z = |walls: Vec<Shape>, at: DVec3| {
        let mut p = Particles::default();
        p.push(at + DVec3::new(0.0, 0.0, r - x), DVec3::ZERO, r, m, 0);
        let parts = walls.into_iter().map(|shape| BodyPart { shape, material: 1, spin: 0.0 }).collect();
        let bodies = vec![Body::walls("floor", parts, Prescribed::default())];
        let cfg = WorldConfig { h: 1e-7, gravity: DVec3::ZERO, skin: 1e-4, ..WorldConfig::default() };
        let mut w = World::new(p, bodies, MaterialTable::uniform(2, PairLaw::from(&mat)), cfg);
        w.prime().unwrap();
        w.particles.force[0].z
    };
    let plane = vec![Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z })];
    let l = 0.02;
    let (a, b, c, d) = (DVec3::new(-l, -l, 0.0), DVec3::new(l, -l, 0.0), DVec3::new(l, l, 0.0), DVec3::new(-l, l, 0.0));
    let square =
        || vec![Shape::Triangle(Triangle { vertices: [a, b, c] }), Shape::Triangle(Triangle { vertices: [a, c, d] })];
    let exact = force_z(plane, DVec3::ZERO);
    assert!((exact - 1e6 * x).abs() < 1e-9, "plane: {exact} N");
    let face = force_z(square(), DVec3::new(0.01, -0.005, 0.0));
    assert!((face - exact).abs() < 1e-12, "face of one facet: {face} N vs plane {exact} N");
    let edge = force_z(square(), DVec3::ZERO);
    assert!((edge - 2.0 * exact).abs() < 1e-12, "shared edge: {edge} N, expected 2 × {exact} N");
}

/// `contact.facet_point`: YADE's grain–facet contact point in the middle of the overlap lengthens
/// the grain's lever from s − x to s − x/2 on facets only. A grain spinning on the face of a facet
/// feels, on its first step (spring u_t h, no dashpot at ε_t = 1), a friction torque ∝ lever²;
/// on the exact plane the option changes nothing.
#[test]
fn the_mid_overlap_facet_point_lengthens_the_lever_on_facets_only() {
    use super::contact::FacetPoint;
    use super::walls::Triangle;
    let (r, m, x, spin) = (2.5e-3, 1.63e-4, 2.5e-4, 100.0);
    let mat = PairMaterial { kn: 1e6, kt: 2.0 / 7.0 * 1e6, eps_n: 0.5, eps_t: 1.0, mu_s: 10.0, mu_r: 0.0, mu_t: 0.0 };
    let torque_x = |walls: Vec<Shape>, point: FacetPoint| {
        let mut p = Particles::default();
        p.push(DVec3::new(0.01, -0.005, r - x), DVec3::ZERO, r, m, 0);
        p.omega[0] = DVec3::new(spin, 0.0, 0.0);
        let parts = walls.into_iter().map(|shape| BodyPart { shape, material: 1, spin: 0.0 }).collect();
        let bodies = vec![Body::walls("floor", parts, Prescribed::default())];
        let mut cfg = WorldConfig { h: 1e-7, gravity: DVec3::ZERO, skin: 1e-4, ..WorldConfig::default() };
        cfg.options.facet_point = point;
        let mut w = World::new(p, bodies, MaterialTable::uniform(2, PairLaw::from(&mat)), cfg);
        w.prime().unwrap();
        w.particles.torque[0].x
    };
    let plane = || vec![Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z })];
    let l = 0.02;
    let (a, b, c, d) = (DVec3::new(-l, -l, 0.0), DVec3::new(l, -l, 0.0), DVec3::new(l, l, 0.0), DVec3::new(-l, l, 0.0));
    let square =
        || vec![Shape::Triangle(Triangle { vertices: [a, b, c] }), Shape::Triangle(Triangle { vertices: [a, c, d] })];
    let surface = torque_x(square(), FacetPoint::Surface);
    assert!(surface < 0.0, "friction opposes the spin: {surface} N m");
    let expected = -mat.kt * 1e-7 * spin * (r - x).powi(2);
    assert!((surface / expected - 1.0).abs() < 1e-9, "surface point: {surface} N m against {expected}");
    let mid = torque_x(square(), FacetPoint::MidOverlap);
    let ratio = ((r - 0.5 * x) / (r - x)).powi(2);
    assert!((mid / surface / ratio - 1.0).abs() < 1e-9, "mid-overlap: {mid} N m, {} × the surface one", mid / surface);
    assert_eq!(
        torque_x(plane(), FacetPoint::MidOverlap),
        torque_x(plane(), FacetPoint::Surface),
        "planes keep the surface point"
    );
}

/// 216 grains on a loose 6×6×6 lattice above a floor, falling into columns (many rebuilds).
fn falling_lattice(side: usize) -> World {
    let (r, m) = (0.0025, 1.63e-4);
    let kn = 1e5;
    let mat = PairMaterial { kn, kt: 2.0 / 7.0 * kn, eps_n: 0.5, eps_t: 0.5, mu_s: 0.3, mu_r: 0.0, mu_t: 0.0 };
    let h = contact_duration(kn, m, 0.5) / 50.0;
    let mut p = Particles::default();
    for ix in 0..side {
        for iy in 0..side {
            for iz in 0..side {
                let x = DVec3::new(ix as f64, iy as f64, iz as f64) * 2.3 * r + DVec3::new(0.0, 0.0, r);
                p.push(x, DVec3::ZERO, r, m, 0);
            }
        }
    }
    let plane =
        BodyPart { shape: Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z }), material: 1, spin: 0.0 };
    let bodies = vec![Body::walls("floor", vec![plane], Prescribed::default())];
    let mats = MaterialTable::uniform(2, PairLaw::from(&mat));
    let cfg = WorldConfig { h, gravity: DVec3::new(0.0, 0.0, -9.81), skin: 0.05 * r, ..WorldConfig::default() };
    World::new(p, bodies, mats, cfg)
}

/// The cross-pair buffers grow to the largest cross-pair count seen and no further: `Vec`'s
/// amortised doubling would hold up to twice the buffer's memory after a rebuild that adds a few
/// pairs (measured: 865 instead of 672 B/grain in the impact phase of the 5k bench bed). 729
/// grains make two work items, so some pairs cross.
#[test]
fn pair_buffers_hold_no_growth_slack() {
    let mut w = falling_lattice(9);
    assert!(w.particles.len() > CHUNK);
    let (mut most, first) = (0, w.nl.rebuilds);
    for _ in 0..20_000 {
        w.step().unwrap();
        most = most.max(w.nl.n_cross());
        let b = w.heap_breakdown();
        assert_eq!(b.pair_buffer, most * (48 + 1), "pair buffer holds {} B for {most} cross pairs", b.pair_buffer);
    }
    assert!(w.nl.rebuilds > first + 10, "the lattice must collapse through many rebuilds");
    // The work items' boundary cuts the settled lattice: at least one row of its 9 columns
    // touches across it.
    assert!(most >= 9, "the settled columns must close up across the work items' boundary: {most} cross pairs");
    assert!(most < w.nl.n_pairs() / 2, "most pairs lie within one work item: {most} of {}", w.nl.n_pairs());
}

/// Duration (s) of a linear spring–dashpot contact of stiffness `kn` (N/m) on mass `m` (kg) with
/// restitution `eps`: π/ω₁, ω₁² = k/m − (C/2m)².
fn contact_duration(kn: f64, m: f64, eps: f64) -> f64 {
    let c = crate::engine::contact::damping_prefactor(eps) * (kn * m).sqrt();
    let a = c / (2.0 * m);
    std::f64::consts::PI / (kn / m - a * a).sqrt()
}

/// A 16×10×10 block of grains 1 µm apart on a floor, sleeping (speed 0.02 m/s over 100 steps),
/// rested until each of its four work items is frozen.
fn sleeping_block() -> World {
    let mut w = falling_lattice(1);
    let r = w.particles.radius[0];
    let m = w.particles.mass[0];
    w.particles = Particles::default();
    for ix in 0..16 {
        for iy in 0..10 {
            for iz in 0..10 {
                let x = DVec3::new(ix as f64, iy as f64, iz as f64) * (2.0 * r + 1e-6) + DVec3::new(0.0, 0.0, r);
                w.particles.push(x, DVec3::ZERO, r, m, 0);
            }
        }
    }
    w.invalidate();
    let items = w.particles.len().div_ceil(CHUNK) as u64;
    assert_eq!(items, 4);
    w.cfg.sleep = super::world::Sleep { speed: 0.02, steps: 100, wake: 0.0 };
    for _ in 0..400 {
        let before = w.frozen_item_steps();
        w.run_steps(100).unwrap();
        if w.frozen_item_steps() - before == 100 * items {
            return w;
        }
    }
    panic!("the block never slept whole ({} frozen item-steps)", w.frozen_item_steps());
}

/// Skipping the rows and gathers of sleeping grains whose partners all sleep, and of frozen work
/// items (their grains and every partner asleep), leaves the state bit for bit as evaluating
/// their pairs one by one does, while part of the bed is woken and the rest sleeps.
#[test]
fn skipping_sleeping_rows_and_frozen_work_items_changes_nothing() {
    // Its work items touch.
    let mut w = sleeping_block();
    let items = w.particles.len().div_ceil(CHUNK) as u64;
    // Grains of the second work item are sent into neighbours in the first and in the third:
    // the first sleeps without being frozen (its pairs reach the second), and the third is
    // frozen while the second, whose cross pairs reach it, is not.
    let mut kicked = [0, 0];
    for (c, count) in kicked.iter_mut().enumerate() {
        for i in c * CHUNK..(c + 1) * CHUNK {
            for k in w.nl.row(i) {
                let j = w.nl.partner[k] as usize;
                if j >= (c + 1) * CHUNK && j < (c + 2) * CHUNK && *count < 10 {
                    let (from, to) = if c == 0 { (j, i) } else { (i, j) };
                    if w.particles.quiet[from] != 0 {
                        w.particles.vel[from] = 0.3 * (w.particles.pos[to] - w.particles.pos[from]).normalize();
                        w.particles.quiet[from] = 0;
                        *count += 1;
                    }
                }
            }
        }
    }
    assert!(kicked == [10, 10], "the work items must neighbour each other: {kicked:?}");
    let state = w.to_bytes();
    let (mut skip, mut each) = (World::from_bytes(&state).unwrap(), World::from_bytes(&state).unwrap());
    each.set_frozen_skip(false);
    let mut mixed = 0;
    for _ in 0..2000 {
        let before = skip.frozen_item_steps();
        skip.step().unwrap();
        each.step().unwrap();
        let f = skip.frozen_item_steps() - before;
        mixed += u32::from(f > 0 && f < items);
    }
    // A checkpoint in the middle continues bit for bit: partial rebuilds go on after the load
    // as they would have without it (a loaded list has no cell grid yet).
    // Stepped many steps to a call, frozen work items go dormant (skipped whole) until the
    // kicked grains wake them.
    let mut resumed = World::from_bytes(&state).unwrap();
    resumed.run_steps(700).unwrap();
    assert!(resumed.dormant_item_steps() > 0, "no work item went dormant");
    let mut resumed = World::from_bytes(&resumed.to_bytes()).unwrap();
    resumed.run_steps(1300).unwrap();
    assert!(resumed.nl.partial_rebuilds > 0, "the kicked grains must set off partial rebuilds");
    assert_eq!(skip.dormant_item_steps(), 0, "one step to a call never goes dormant");
    assert!(resumed.to_bytes() == skip.to_bytes(), "a checkpoint changed the run with partial rebuilds");
    assert_eq!(each.frozen_item_steps(), 0);
    assert!(skip.particles.quiet.iter().any(|&q| q < 100), "grains are awake at the end");
    assert!(skip.to_bytes() == each.to_bytes(), "skipping frozen work items changed the state");
    assert!(mixed > 0, "some work items must stay frozen while others are awake");
}

/// Dormant work items (frozen at two steps in a row, nothing written to them) skip their contact
/// phase and gather; a block nudged grain by grain between calls, so that work items fall asleep,
/// go dormant and are woken again many times, ends bit for bit as when stepped one step to a
/// call (never dormant) and as when every pair is evaluated.
#[test]
fn dormant_work_items_change_nothing() {
    let mut rested = sleeping_block();
    // Grains slower than 1 m/s wake no one: a nudged grain pushes on sleeping neighbours, in its
    // own work item and in others, without waking them.
    rested.cfg.sleep.wake = 1.0;
    let state = rested.to_bytes();
    let mut long = World::from_bytes(&state).unwrap();
    let mut single = World::from_bytes(&state).unwrap();
    let mut each = World::from_bytes(&state).unwrap();
    each.set_frozen_skip(false);
    let n = rested.particles.len();
    for round in 0..24 {
        // Every second round, one top-layer grain, somewhere else each time, is sent sideways.
        if round % 2 == 0 {
            let i = (round * 389 + 97) % n;
            for w in [&mut long, &mut single, &mut each] {
                let top =
                    (0..n).map(|k| (i + k) % n).find(|&k| w.particles.pos[k].z > 8.0 * w.particles.radius[0] * 2.0);
                let k = top.expect("a grain of the top layers");
                w.particles.vel[k] = DVec3::new(0.05, 0.03, 0.0);
                w.particles.quiet[k] = 0;
            }
        }
        // Every other round, a grain next to a sleeping grain of a later work item is woken and
        // sent slowly into it: that work item stays frozen while the cross pair into it carries
        // a force.
        if round % 2 == 1 {
            for w in [&mut long, &mut single, &mut each] {
                let c = (round / 2) % 3;
                let cross = (c * CHUNK..(c + 1) * CHUNK).find_map(|i| {
                    w.nl.row(i)
                        .map(|k| w.nl.partner[k] as usize)
                        .find(|&j| {
                            j >= (c + 1) * CHUNK
                                && w.particles.pos[i].distance(w.particles.pos[j])
                                    < w.particles.radius[i] + w.particles.radius[j] + 2e-6
                        })
                        .map(|j| (i, j))
                });
                let (i, j) = cross.expect("a neighbour across the work items' boundary");
                w.particles.vel[i] = 0.01 * (w.particles.pos[j] - w.particles.pos[i]).normalize();
                w.particles.quiet[i] = 0;
            }
        }
        long.run_steps(150).unwrap();
        for _ in 0..150 {
            single.step().unwrap();
        }
        each.run_steps(150).unwrap();
    }
    assert!(
        long.dormant_item_steps() > 150,
        "work items must go dormant ({} dormant item-steps)",
        long.dormant_item_steps()
    );
    assert!(long.frozen_item_steps() > long.dormant_item_steps(), "and be woken again");
    assert_eq!(single.dormant_item_steps(), 0);
    assert!(long.to_bytes() == single.to_bytes(), "skipping dormant work items changed the state");
    assert!(long.to_bytes() == each.to_bytes(), "skipping frozen work items changed the state");
}
