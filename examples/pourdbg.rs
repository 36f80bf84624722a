use ejecta::bed::prepare;
use ejecta::case::Case;
use std::path::Path;
fn main() {
    let case = Case::from_file(Path::new("cases/ci/cone90-ps2.toml")).unwrap();
    let r = &case.bed;
    let d = r.grain_diameter;
    let hc = r.container_height;
    let rc = r.container_radius;
    let z_funnel = 1.35 * hc + d;
    let z_lattice = z_funnel + (rc - r.funnel_outlet_radius) + d;
    let p = prepare::initial_lattice(r, z_lattice);
    println!("n {} zfun {} zlat {} h {}", p.len(), z_funnel, z_lattice, prepare::prep_time_step(r));
    let mut w = prepare::debug_world(r, p, z_funnel);
    w.set_threads(2);
    let t0 = std::time::Instant::now();
    for k in 0..200 {
        w.run_steps(((0.01 / w.cfg.h) as u64).max(1)).unwrap();
        let p = &w.particles;
        let n = p.len();
        let mut zs: Vec<f64> = p.pos.iter().map(|x| x.z).collect();
        zs.sort_by(f64::total_cmp);
        let mut vs: Vec<(f64, usize)> = (0..n).map(|i| (p.vel[i].length(), i)).collect();
        vs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let fast = vs[n - 1];
        let xf = p.pos[fast.1];
        let above = zs.iter().filter(|&&z| z > z_funnel).count();
        let outside = p.pos.iter().filter(|x| (x.x * x.x + x.y * x.y).sqrt() > rc).count();
        println!(
            "t {:.2} wall {:.0}s KE/g {:.2e} z[min,med,max] {:.3} {:.3} {:.3} above_funnel {} outside {} vmax {:.3} at ({:.4},{:.4},{:.4}) v50 {:.3} v99 {:.3} rebuilds {} maxov {:.3}",
            w.time,
            t0.elapsed().as_secs_f64(),
            w.kinetic_energy() / n as f64,
            zs[0],
            zs[n / 2],
            zs[n - 1],
            above,
            outside,
            fast.0,
            xf.x,
            xf.y,
            xf.z,
            vs[n / 2].0,
            vs[n * 99 / 100].0,
            w.nl.rebuilds,
            w.overlaps.max_ratio
        );
        if k > 150 {
            break;
        }
    }
}
