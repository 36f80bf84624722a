//! Runs one case on one bed file in the native engine, LIGGGHTS and YADE and prints the
//! projectile depth at fixed times, the final depth and the ejected mass side by side.
//!
//! `cargo run --release --example cross_compare -- CASE.toml BED.bed.csv OUTDIR [max_time_s]`
//! (the bed's recipe is not checked against the case, so any bed can be fed to all engines).

use ejecta::bed::Bed;
use ejecta::case::Case;
use ejecta::external::{self, Engine, RunOptions};
use ejecta::rundir;
use ejecta::runner::native;
use std::path::PathBuf;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() < 4 {
        eprintln!("usage: cross_compare CASE BED.bed.csv OUTDIR [max_time_s]");
        std::process::exit(2);
    }
    let mut case = Case::from_file(&PathBuf::from(&a[1])).expect("case");
    if let Some(t) = a.get(4) {
        case.run.max_time = t.parse().expect("max_time");
    }
    let bed_csv = PathBuf::from(&a[2]);
    let bed = Bed::read(&bed_csv, &bed_csv.with_extension("json"), None).expect("bed");
    let out = PathBuf::from(&a[3]);
    let mut results = Vec::new();
    let nopts = native::Options { threads: 1, ..Default::default() };
    let r = native::run(&case, &bed, &out.join("native"), &nopts, &mut ejecta::progress::Silent).expect("native");
    results.push(("native", r, rundir::read_series(&out.join("native/series.csv")).unwrap()));
    for e in [Engine::Liggghts, Engine::Yade] {
        let dir = out.join(e.name());
        let r = external::run(e, &case, &bed, &dir, &RunOptions::default()).expect("external");
        results.push((e.name(), r, rundir::read_series(&dir.join("series.csv")).unwrap()));
    }
    let times: Vec<f64> = (1..=5).map(|k| case.run.max_time * k as f64 / 5.0).collect();
    print!("{:<9} {:>7}", "engine", "status");
    for t in &times {
        print!(" {:>11}", format!("d@{:.1}ms", t * 1e3));
    }
    println!(" {:>10} {:>10} {:>9} {:>8}", "v_end m/s", "ejected g", "wall s", "grains");
    for (name, r, s) in &results {
        print!("{name:<9} {:>7}", format!("{:?}", r.status));
        for t in &times {
            let row = s.iter().min_by(|x, y| (x.t_s - t).abs().total_cmp(&(y.t_s - t).abs())).unwrap();
            print!(" {:>11.3}", row.depth_mm);
        }
        let last = s.last().unwrap();
        println!(" {:>10.4} {:>10.3} {:>9.1} {:>8}", last.vz_m_s, r.ejected_mass_g, r.wall_time_s, r.n_grains);
    }
}
