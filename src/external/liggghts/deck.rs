//! The LIGGGHTS deck of an impact case: `in.liggghts`, the bed as `bed.data` (`read_data`,
//! `id type diameter density x y z` plus velocities), the STL meshes, and deck.json.
//!
//! Atom and mesh types: 1 grain, 2 container side and floor, 3 projectile (mesh or one large
//! atom), 4 the dummy atom that integrates a mesh projectile's 1-D motion (docs/cross-code.md, LIGGGHTS mesh projectile:
//! it carries the projectile mass, receives gravity plus the summed contact reaction
//! `f_proj[3]`, and drives the mesh with `move/mesh linear/variable`).
//!
//! Contact law: `hooke/stiffness` + `tangential history` + `absolute_damping on`, so the deck
//! gives the dashpots themselves (`gamman_abs`, `gammat_abs`), computed in Rust from ε and the
//! pair's reduced mass under the case's convention; `limitForce on` when the case clips tensile
//! forces. Only grains touch meshes (the projectile does not touch the container, as in the
//! native engine).

use crate::bed::Bed;
use crate::case::{Case, ProjectileModel};
use crate::external::{
    DeckOptions, Engine, ExternalError, Manifest, Pair, PairConstants, ProjectileForm, RESTART_MARK, Schedule, Start,
    check_case, meshes, native_only_notes, num,
};
use std::f64::consts::PI;
use std::fmt::Write;

/// Name of the input script.
pub const INPUT: &str = "in.liggghts";
/// Trajectory file written by `fix print` from step `start` on (the first step of the run, or
/// the step of the restart it continues from), relative to the deck directory.
pub fn traj_file(start: u64) -> String {
    format!("out/traj_{start:09}.txt")
}

/// The two restart files, written in turn: the one the last marker names is always complete.
pub const RESTART_FILES: [&str; 2] = ["out/restart.a", "out/restart.b"];
/// The last trajectory row when the last step is not on the series stride.
pub const TRAJ_LAST: &str = "out/traj_last.txt";
/// Marker printed when the deck has finished.
pub const DONE: &str = "EJECTA_DONE";

/// Dump file of the frame at `step` (relative to the deck directory).
pub fn frame_file(step: u64) -> String {
    format!("out/frame_{step:09}.txt")
}

/// Diameter of the dummy integrator atom (m); it never touches anything.
const DUMMY_DIAMETER: f64 = 1e-3;

/// The `rolling_friction` and `limitForce` keywords of the case (each with a leading space, or
/// empty): rolling friction `cdt` when any μ_r > 0, `limitForce on` when the case clips tensile
/// forces.
pub fn model_keywords(case: &Case) -> (&'static str, &'static str) {
    let m = &case.materials;
    let rolling = [m.grain.mu_r, m.wall.mu_r, m.projectile.mu_r].iter().any(|&x| x > 0.0);
    (if rolling { " rolling_friction cdt" } else { "" }, if case.options.clip_tensile { " limitForce on" } else { "" })
}

/// The contact section of a deck with `nt` atom types (1 grain, 2 container, 3 projectile, more
/// never in contact): the per-type-pair `property/global` fixes (kn, kt, gamman_abs, gammat_abs,
/// coefficientFriction[, coefficientRollingFriction]), `pair_style`, `pair_coeff`.
pub fn contact_section(case: &Case, nt: usize) -> String {
    let pairs: Vec<PairConstants> = Pair::ALL.iter().map(|&p| case.pair_constants(p)).collect();
    let (gg, gw, gp) = (pairs[0], pairs[1], pairs[2]);
    let table = |f: &dyn Fn(&PairConstants) -> f64, idle: f64| -> String {
        let mut v = Vec::new();
        for i in 1..=nt {
            for j in 1..=nt {
                let x = match (i.min(j), i.max(j)) {
                    (1, 1) => f(&gg),
                    (1, 2) => f(&gw),
                    (1, 3) => f(&gp),
                    _ => idle,
                };
                v.push(num(x));
            }
        }
        v.join(" ")
    };
    let (roll_kw, limit_kw) = model_keywords(case);
    let mut s = String::from("# contact constants per atom-type pair (1 grain, 2 container, 3 projectile, 4 dummy)\n");
    let _ = writeln!(s, "fix pkn all property/global kn peratomtypepair {nt} {}", table(&|c| c.kn, gg.kn));
    let _ = writeln!(s, "fix pkt all property/global kt peratomtypepair {nt} {}", table(&|c| c.kt, gg.kt));
    let _ = writeln!(s, "fix pgn all property/global gamman_abs peratomtypepair {nt} {}", table(&|c| c.gamma_n, 0.0));
    let _ = writeln!(s, "fix pgt all property/global gammat_abs peratomtypepair {nt} {}", table(&|c| c.gamma_t, 0.0));
    let _ =
        writeln!(s, "fix pcf all property/global coefficientFriction peratomtypepair {nt} {}", table(&|c| c.mu_s, 0.0));
    if !roll_kw.is_empty() {
        let _ = writeln!(
            s,
            "fix prf all property/global coefficientRollingFriction peratomtypepair {nt} {}",
            table(&|c| c.mu_r, 0.0)
        );
    }
    let _ =
        writeln!(s, "pair_style gran model hooke/stiffness tangential history{roll_kw} absolute_damping on{limit_kw}");
    s.push_str("pair_coeff * *\n");
    s
}

/// Name of the input that continues a run from the restart written at `step`.
pub fn resume_input(step: u64) -> String {
    format!("in.resume_{step:09}.liggghts")
}

/// Generates the deck (see the module docs).
pub fn generate(case: &Case, bed: &Bed, opts: &DeckOptions) -> Result<Deck, ExternalError> {
    generate_from(case, bed, opts, &Start::Bed)
}

/// Generates the deck with its input starting at `start`; for a restart, the input is named
/// [`resume_input`] and is the same as the first one but for how it starts (the state, the
/// trajectory file, the steps left).
pub fn generate_from(case: &Case, bed: &Bed, opts: &DeckOptions, start: &Start) -> Result<Deck, ExternalError> {
    let engine = Engine::Liggghts;
    let form = check_case(engine, case, bed)?;
    let (pk, tip0) = case.initial_tip(&bed.particles);
    let sched = Schedule::of(case, opts.frames);
    let pairs: Vec<PairConstants> = Pair::ALL.iter().map(|&p| case.pair_constants(p)).collect();
    let (gg, gw, gp) = (pairs[0], pairs[1], pairs[2]);
    let p = &case.projectile;
    let (r, hc) = (case.bed.container_radius, case.bed.container_height);
    let half = r + opts.box_margin;
    let (zlo, zhi) = (-0.01, hc + opts.box_headroom);
    let n = bed.particles.len();
    let nt = if form == ProjectileForm::Mesh { 4 } else { 3 };
    let [ix, iy] = case.impact_point;

    // ---- bed.data
    let mut data = String::new();
    let extra = 1; // the projectile atom or the dummy atom
    let _ = writeln!(
        data,
        "LIGGGHTS data file written by ejecta {}: {n} grains + 1 {} atom\n",
        crate::provenance::VERSION,
        if form == ProjectileForm::Mesh { "dummy integrator" } else { "projectile" }
    );
    let _ = writeln!(data, "{} atoms\n{nt} atom types\n", n + extra);
    let _ = writeln!(
        data,
        "{} {} xlo xhi\n{} {} ylo yhi\n{} {} zlo zhi\n",
        num(-half),
        num(half),
        num(-half),
        num(half),
        num(zlo),
        num(zhi)
    );
    data.push_str("Atoms\n\n");
    let order = bed.particles.order_by_id();
    let gp_ = &bed.particles;
    for &i in &order {
        let d = 2.0 * gp_.radius[i];
        let rho = gp_.mass[i] / (PI / 6.0 * d * d * d);
        let x = gp_.pos[i];
        let _ = writeln!(data, "{} 1 {} {} {} {} {}", gp_.id[i] + 1, num(d), num(rho), num(x.x), num(x.y), num(x.z));
    }
    let extra_id = gp_.id.iter().copied().max().unwrap_or(0) + 2;
    let (extra_d, extra_pos) = match form {
        // The dummy moves with the projectile, so it starts at the tip's height: its z then equals
        // the tip's for the whole run and it stays in the box as long as the projectile does. (It
        // used to start 10 mm below the box top, so a projectile that rose 10 mm, e.g. a disk
        // rebounding from a stiff bed, lost its dummy: LIGGGHTS deletes atoms that leave an `f`
        // box, vz[id] then reads 0 and the mesh froze in mid-air.)
        ProjectileForm::Mesh => (DUMMY_DIAMETER, [half - 0.01, half - 0.01, tip0]),
        ProjectileForm::Sphere => {
            let rs = p.sphere_radius.expect("sphere form has a radius");
            (2.0 * rs, [ix, iy, tip0 + rs])
        }
    };
    let extra_rho = p.mass / (PI / 6.0 * extra_d.powi(3));
    let extra_type = if form == ProjectileForm::Mesh { 4 } else { 3 };
    let _ = writeln!(
        data,
        "{extra_id} {extra_type} {} {} {} {} {}",
        num(extra_d),
        num(extra_rho),
        num(extra_pos[0]),
        num(extra_pos[1]),
        num(extra_pos[2])
    );
    data.push_str("\nVelocities\n\n");
    for &i in &order {
        let (v, w) = (gp_.vel[i], gp_.omega[i]);
        let _ = writeln!(
            data,
            "{} {} {} {} {} {} {}",
            gp_.id[i] + 1,
            num(v.x),
            num(v.y),
            num(v.z),
            num(w.x),
            num(w.y),
            num(w.z)
        );
    }
    let _ = writeln!(data, "{extra_id} 0.0 0.0 {} 0.0 0.0 0.0", num(-case.impact_speed));

    let rolling = pairs.iter().any(|c| c.mu_r > 0.0);
    let (roll_kw, limit_kw) = model_keywords(case);

    // ---- notes (conventions made visible)
    let mut notes = vec![
        format!(
            "time step {} s = the case's h; series every {} steps; {} steps in all",
            num(case.h),
            sched.every,
            sched.max_steps
        ),
        format!(
            "gamman_abs per pair from eps_n and the pair's reduced mass (grain-grain m/2 = {} kg, grain-wall m = {} kg, grain-projectile {} kg)",
            num(gg.mu),
            num(gw.mu),
            num(gp.mu)
        ),
        "gammat_abs per pair = the case's C_t = -2 ln(eps_t) sqrt(k_t mu/(pi^2 + ln^2 eps_t)); LIGGGHTS damps tangentially only while sticking".into(),
        "slip rule: LIGGGHTS truncates the tangential spring at the Coulomb limit (native option slip_rule = \"truncate\"); pkdgrav resets it".into(),
        "spring frame: LIGGGHTS adds the tangential displacement and projects the spring onto the new tangent plane, with no turn with the spin (native option spring_frame = \"project\"); pkdgrav turns it".into(),
        if case.options.clip_tensile {
            "limitForce on: tensile normal forces are clipped, as in the case (clip_tensile = true)".into()
        } else {
            "limitForce off: the normal force may turn slightly attractive at the end of a damped contact, as in the native default".into()
        },
        format!(
            "container side: a circumscribed {}-sided prism (faces tangent to R = {} m); floor: a {} m square at z = 0; grains leaving the box (|x|,|y| > {} m, z > {} m) are deleted and counted as ejected",
            opts.container_segments,
            num(r),
            num(2.0 * (half - 1e-3)),
            num(half),
            num(zhi)
        ),
    ];
    if rolling {
        notes.push("rolling friction: LIGGGHTS cdt (torque mu_r k_n delta R* along the rolling direction) is not pkdgrav's rolling law".into());
    }
    match form {
        ProjectileForm::Mesh => notes.push(format!(
            "projectile: STL mesh ({} segments) moved with the dummy atom {extra_id} of mass {} kg, 1 DOF along z, full reaction force",
            opts.projectile_segments,
            num(p.mass)
        )),
        ProjectileForm::Sphere => notes.push(format!(
            "projectile: one atom (id {extra_id}) of diameter {} m and mass {} kg{}",
            num(extra_d),
            num(p.mass),
            if p.model == ProjectileModel::FreeSphere { ", free (6 DOF)" } else { ", 1 DOF along z (setforce 0 0 NULL)" }
        )),
    }

    notes.extend(native_only_notes(engine, case));

    // ---- in.liggghts
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# LIGGGHTS-PUBLIC 3.8.0 deck generated by ejecta {} for case {}",
        crate::provenance::VERSION,
        case.name
    );
    let _ = writeln!(s, "# case hash {}, bed content hash {}", case.hash(), bed.meta.content_hash);
    let _ = writeln!(
        s,
        "# Every number below was computed by ejecta (see deck.json). Run: stdbuf -o0 -e0 liggghts -in {INPUT}"
    );
    for nline in &notes {
        let _ = writeln!(s, "# - {nline}");
    }
    let from = match start {
        Start::Bed => {
            s.push_str("units           si\natom_style      granular\natom_modify     map array\nboundary        f f f\nnewton          off\ncommunicate     single vel yes\n");
            s.push_str("read_data       bed.data\n");
            0
        }
        Start::Restart { step, file } => {
            // The restart holds the atoms, their contact histories, the meshes and the step;
            // the atom map, newton and communicate are not in it (docs/cross-code.md).
            s.push_str("atom_modify     map array\n");
            let _ = writeln!(s, "read_restart    {file}");
            s.push_str("newton          off\ncommunicate     single vel yes\n");
            *step
        }
    };
    let _ = writeln!(s, "neighbor        {} bin", num(case.skin.max(0.2 * case.bed.grain_diameter / 2.0)));
    if form == ProjectileForm::Mesh {
        s.push_str("neigh_modify    delay 0 exclude type 4 1 exclude type 4 2 exclude type 4 3 exclude type 4 4\n");
    } else {
        s.push_str("neigh_modify    delay 0\n");
    }
    s.push_str("group           grains type 1\n");
    let _ = writeln!(s, "group           extra id {extra_id}");
    s.push_str(&contact_section(case, nt));
    let _ = writeln!(s, "timestep {}", num(case.h));
    s.push_str("fix side  all mesh/surface file container_side.stl type 2\n");
    s.push_str("fix floor all mesh/surface file floor.stl type 2\n");
    let meshes_list = if form == ProjectileForm::Mesh {
        let _ = writeln!(
            s,
            "fix proj  all mesh/surface/stress file projectile.stl type 3 move {} {} {} reference_point {} {} {}",
            num(ix),
            num(iy),
            num(tip0),
            num(ix),
            num(iy),
            num(tip0)
        );
        "n_meshes 3 meshes side floor proj"
    } else {
        "n_meshes 2 meshes side floor"
    };
    let _ = writeln!(
        s,
        "fix walls grains wall/gran model hooke/stiffness tangential history{roll_kw} mesh {meshes_list} absolute_damping on{limit_kw}"
    );
    let _ = writeln!(s, "fix grav all gravity {} vector 0.0 0.0 -1.0", num(case.gravity));
    s.push_str("fix integ all nve/sphere\n");
    s.push_str("variable t equal step*dt\n");
    match form {
        ProjectileForm::Mesh => {
            let _ = writeln!(s, "variable vzp equal vz[{extra_id}]");
            s.push_str("variable zero equal 0.0\n");
            s.push_str("fix mvp all move/mesh mesh proj linear/variable v_zero v_zero v_vzp\n");
            s.push_str("variable Fz equal f_proj[3]\n");
            s.push_str("fix pf extra addforce 0.0 0.0 v_Fz\n");
            s.push_str("fix pxy extra setforce 0.0 0.0 NULL\n");
            s.push_str("variable tip equal f_proj[9]\n");
        }
        ProjectileForm::Sphere => {
            let rs = p.sphere_radius.expect("sphere");
            let _ = writeln!(s, "variable vzp equal vz[{extra_id}]");
            let _ = writeln!(s, "variable tip equal z[{extra_id}]-{}", num(rs));
            // fz includes gravity (fix gravity acts in post_force); remove it for the contact force.
            let _ = writeln!(s, "variable Fz equal fz[{extra_id}]+{}", num(p.mass * case.gravity));
            if p.model != ProjectileModel::FreeSphere {
                s.push_str("fix pxy extra setforce 0.0 0.0 NULL\n");
            }
        }
    }
    let _ = writeln!(
        s,
        "thermo_style custom step atoms ke cpu\nthermo {}\nthermo_modify lost ignore norm no",
        (sched.max_steps / 20).max(1)
    );
    let _ = writeln!(
        s,
        "fix traj all print {} \"${{t}} ${{tip}} ${{vzp}} ${{Fz}}\" file {} screen no title \"# t_s tip_z_m vz_m_s fz_n\"",
        sched.every,
        traj_file(from)
    );
    if !sched.max_steps.is_multiple_of(sched.every) {
        let _ = writeln!(
            s,
            "fix trajl all print {} \"${{t}} ${{tip}} ${{vzp}} ${{Fz}}\" file {TRAJ_LAST} screen no title \"# t_s tip_z_m vz_m_s fz_n\"",
            sched.max_steps
        );
    }
    s.push_str(&run_section(&sched, opts.restart_every, from));

    let manifest = Manifest {
        engine,
        case: case.name.clone(),
        case_hash: case.hash(),
        bed_recipe_hash: bed.meta.recipe_hash.clone(),
        bed_content_hash: bed.meta.content_hash.clone(),
        input: INPUT.into(),
        h: case.h,
        schedule: sched,
        projectile: form,
        tip0,
        surface_height: pk.surface_height,
        n_grains: n,
        pairs,
        notes,
    };
    let input = match start {
        Start::Bed => INPUT.to_string(),
        Start::Restart { step, .. } => resume_input(*step),
    };
    let manifest = Manifest { input: input.clone(), ..manifest };
    let mut files = vec![(input, s), ("bed.data".to_string(), data)];
    files.extend(meshes(case, opts, form, engine)?);
    files.push(("deck.json".into(), serde_json::to_string_pretty(&manifest).expect("manifest serialises") + "\n"));
    Ok(Deck { files, manifest })
}

/// The run section of an input that starts at step `from`: `run` to each frame and restart step
/// after `from`, a `write_dump` at each frame, and after each restart step a `write_restart` to
/// the next of [`RESTART_FILES`] followed by its [`RESTART_MARK`]; then [`DONE`].
fn run_section(sched: &Schedule, restart_every: Option<u64>, from: u64) -> String {
    let fmt = std::iter::once("%d %d").chain(std::iter::repeat_n("%.17g", 11)).collect::<Vec<_>>().join(" ");
    let mut stops: Vec<u64> = sched.frames.iter().map(|f| f.step).collect();
    if let Some(r) = restart_every.filter(|&r| r > 0) {
        stops.extend((1..).map(|k| k * r).take_while(|&t| t < sched.max_steps));
    }
    stops.sort_unstable();
    stops.dedup();
    let mut s = String::new();
    let mut prev = from;
    for step in stops.into_iter().filter(|&t| t > from || (t == from && from == 0)) {
        if step > prev {
            let _ = writeln!(s, "run {}", step - prev);
        }
        prev = step;
        if let Some(f) = sched.frames.iter().find(|f| f.step == step) {
            let _ = writeln!(
                s,
                "write_dump grains custom {} id type x y z vx vy vz omegax omegay omegaz radius mass modify format \"{fmt}\"",
                frame_file(f.step)
            );
        }
        if let Some(r) = restart_every.filter(|&r| r > 0 && step % r == 0 && step < sched.max_steps) {
            let file = RESTART_FILES[((step / r - 1) % 2) as usize];
            let _ = writeln!(s, "write_restart {file}\nprint \"{RESTART_MARK} {step} {file}\"");
        }
    }
    let _ = writeln!(s, "print \"{DONE}\"");
    s
}

use crate::external::Deck;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::external::Frame;

    fn sched() -> Schedule {
        let frame = |step: u64, label: &str| Frame { step, labels: vec![label.into()] };
        Schedule { every: 10, max_steps: 100, frames: vec![frame(30, "t0.003000"), frame(100, "final")] }
    }

    /// Sum of the `run N` lines of an input section.
    fn steps(s: &str) -> u64 {
        s.lines().filter_map(|l| l.strip_prefix("run ")).map(|n| n.parse::<u64>().unwrap()).sum()
    }

    /// Restarts go to the two files in turn, each followed by its marker; a continuation from a
    /// restart runs only the steps after it and dumps only the frames after it.
    #[test]
    fn restarts_alternate_and_a_continuation_runs_the_rest() {
        let s = run_section(&sched(), Some(20), 0);
        assert_eq!(steps(&s), 100);
        let marks: Vec<&str> = s.lines().filter(|l| l.contains(RESTART_MARK)).collect();
        assert_eq!(
            marks,
            [20, 40, 60, 80]
                .iter()
                .enumerate()
                .map(|(k, st)| format!("print \"{RESTART_MARK} {st} {}\"", RESTART_FILES[k % 2]))
                .collect::<Vec<_>>()
        );
        for (l, next) in s.lines().zip(s.lines().skip(1)) {
            if let Some(f) = l.strip_prefix("write_restart ") {
                assert!(next.ends_with(&format!(" {f}\"")), "the marker follows its file: {l} / {next}");
            }
        }
        assert_eq!(s.matches("write_dump").count(), 2);
        assert!(s.trim_end().ends_with(&format!("print \"{DONE}\"")));

        let rest = run_section(&sched(), Some(20), 40);
        assert_eq!(steps(&rest), 60, "{rest}");
        assert_eq!(rest.matches("write_dump").count(), 1, "the frame at step 30 was dumped before the restart");
        assert!(rest.contains(&format!("{RESTART_MARK} 60 {}", RESTART_FILES[0])));
        assert!(!rest.contains(&format!("{RESTART_MARK} 40 ")), "no restart at the step it starts from");

        let plain = run_section(&sched(), None, 0);
        assert_eq!(steps(&plain), 100);
        assert!(!plain.contains("write_restart"));
    }
}
