use ejecta::bed::{container_body, parse_grains_csv};
use ejecta::engine::*;
use glam::DVec3;
use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = Path::new(&args[1]);
    let threads: usize = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(1);
    let steps: u64 = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(3000);
    let p = parse_grains_csv(&std::fs::read_to_string(path).unwrap(), path).unwrap();
    let meta: ejecta::bed::BedMeta =
        serde_json::from_str(&std::fs::read_to_string(path.with_extension("json")).unwrap()).unwrap();
    let m = PairMaterial { kn: 1e7, kt: 2e7 / 7.0, eps_n: 0.8, eps_t: 1.0, mu_s: 0.1, mu_r: 0.0, mu_t: 0.0 };
    let mut mm = m;
    mm.eps_n = 0.5;
    let mut mats = MaterialTable::uniform(3, PairLaw::from(&m));
    mats.set(0, 1, PairLaw::from(&mm));
    let cfg = WorldConfig { h: 3e-7, gravity: DVec3::new(0.0, 0.0, -9.81), skin: 0.05 * 0.005, ..Default::default() };
    let n = p.len();
    let mut w = World::new(p, vec![container_body(&meta.recipe, Prescribed::default())], mats, cfg);
    w.set_threads(threads);
    w.run_steps(200).unwrap();
    w.times = Default::default();
    let t = std::time::Instant::now();
    w.run_steps(steps).unwrap();
    let el = t.elapsed().as_secs_f64();
    println!(
        "n {n} threads {threads} steps {steps}: {:.3} s, {:.3e} p-steps/s, {:.1} ns/p-step, pairs {} ({:.2}/particle), wall cands {}, rebuilds {}",
        el,
        n as f64 * steps as f64 / el,
        el * 1e9 / (n as f64 * steps as f64),
        w.nl.n_pairs(),
        w.nl.n_pairs() as f64 / n as f64,
        w.nl.wall_particle.len(),
        w.nl.rebuilds
    );
    println!("stages: {:?}", w.times);
    println!("heap bytes/particle {:.0}", w.heap_bytes() as f64 / n as f64);
}
