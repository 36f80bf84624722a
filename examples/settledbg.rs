use ejecta::bed::{container_body, rng::SplitMix64};
use ejecta::case::Case;
use ejecta::engine::*;
use glam::DVec3;
use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mu_s: f64 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(0.1);
    let mu_r: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0.0);
    let case = Case::from_file(Path::new("cases/ci/cone90-ps2.toml")).unwrap();
    let r = &case.bed;
    let d = r.grain_diameter;
    let mut p = Particles::default();
    let mut rng = SplitMix64::new(3);
    let a = 1.1 * d;
    for k in 0..8 {
        for i in -6..=6 {
            for j in -6..=6 {
                let (x, y) = (i as f64 * a, j as f64 * a);
                if x * x + y * y > (r.container_radius - d).powi(2) {
                    continue;
                }
                p.push(
                    DVec3::new(x + rng.symmetric(0.04 * d), y + rng.symmetric(0.04 * d), d + k as f64 * a),
                    DVec3::ZERO,
                    d / 2.0,
                    r.grain_mass,
                    0,
                );
            }
        }
    }
    let m = PairMaterial { kn: 1e5, kt: 2e5 / 7.0, eps_n: 0.5, eps_t: 1.0, mu_s, mu_r, mu_t: 0.0 };
    let h = ejecta::bed::prepare::prep_time_step(r);
    let cfg = WorldConfig { h, gravity: DVec3::new(0.0, 0.0, -9.81), skin: 0.1 * d, ..Default::default() };
    let mut w = World::new(
        p,
        vec![container_body(r, Prescribed::default())],
        MaterialTable::uniform(3, PairLaw::from(&m)),
        cfg,
    );
    for _ in 0..60 {
        w.run_steps((0.01 / h) as u64).unwrap();
        let p = &w.particles;
        let n = p.len();
        let ke_t: f64 = (0..n).map(|i| 0.5 * p.mass[i] * p.vel[i].length_squared()).sum::<f64>() / n as f64;
        let ke_r: f64 = (0..n).map(|i| 0.5 * p.inertia(i) * p.omega[i].length_squared()).sum::<f64>() / n as f64;
        let mut idx: Vec<usize> = (0..n).collect();
        idx.sort_by(|&a, &b| p.vel[b].length().total_cmp(&p.vel[a].length()));
        let i = idx[0];
        let fast = idx.iter().filter(|&&i| p.vel[i].length() > 0.01).count();
        println!(
            "t {:.2} KEt {:.2e} KEr {:.2e} fast {} top v {:.3} w {:.1} at r={:.4} z={:.4} E {:.6e}",
            w.time,
            ke_t,
            ke_r,
            fast,
            p.vel[i].length(),
            p.omega[i].length(),
            (p.pos[i].x.powi(2) + p.pos[i].y.powi(2)).sqrt(),
            p.pos[i].z,
            w.energy().total()
        );
    }
}
