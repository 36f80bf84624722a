//! The YADE deck of an impact case: `impact.py` (every constant written as a number), the bed as
//! `bed.txt` (`x y z r` as `ymport.text` reads it, followed by the velocity, spin and mass
//! columns the script uses to start from the bed's exact state), the STL meshes, and deck.json.
//!
//! Contact law: `ViscElMat` + `Law2_ScGeom_ViscElPhys_Basic` with per-pair `MatchMaker`s for
//! (tc, en, et) solved so that k_n and c_n are exactly the case's (docs/cross-code.md, YADE): YADE sets
//! k_n = M/tc² (π² + ln² en), c_n = −2 M ln(en)/tc with its own reduced mass M, which for a
//! zero-mass facet (and for the clumped projectile facets, given the grain mass) is m/2 and for
//! two spheres m₁m₂/(m₁ + m₂). The tangential pair (k_s, c_s) is then tied to tc and et:
//! et is chosen so that c_s equals the case's C_t, and k_s = 2/7 M/tc² (π² + ln² et) follows —
//! the deck's notes give the resulting k_s against the case's k_t. YADE always clips tensile
//! normal forces, and truncates the tangential spring at the Coulomb limit.

use crate::bed::Bed;
use crate::case::{Case, ProjectileModel};
use crate::external::{
    Deck, DeckOptions, Engine, ExternalError, Manifest, Pair, PairConstants, ProjectileForm, RESTART_MARK, Schedule,
    Start, check_case, meshes, native_only_notes, num,
};
pub use crate::model::yade::{ViscElPair, viscel_pair};

use std::f64::consts::PI;
use std::fmt::Write;

/// Name of the input script.
pub const INPUT: &str = "impact.py";
/// Trajectory file (relative to the deck directory).
pub const TRAJ: &str = "out/traj.txt";
/// Marker file written when the script has finished.
pub const DONE: &str = "out/done.txt";
/// Line printed with the YADE version.
pub const VERSION_TAG: &str = "EJECTA_ENGINE_VERSION";

/// The two restart files (`O.save`, YADE's binary format), written in turn: the one the last
/// [`RESTART_MARK`] names is always complete.
pub const RESTART_FILES: [&str; 2] = ["out/restart.a.yade", "out/restart.b.yade"];

/// Name of the script that continues a run from the restart written at `step`.
pub fn resume_input(step: u64) -> String {
    format!("impact_resume_{step:09}.py")
}

/// Frame file at `step`.
pub fn frame_file(step: u64) -> String {
    format!("out/frame_{step:09}.txt")
}

/// YADE's reduced mass for `pair` in the deck of `case` with projectile `form` (kg): grains are
/// equal, facets have zero mass (→ partner's mass) or the grain mass (clumped projectile facets),
/// both giving m/2; a sphere projectile gives m M/(m + M).
pub fn yade_reduced_mass(case: &Case, pair: Pair, form: ProjectileForm) -> f64 {
    crate::model::yade::yade_reduced_mass(
        pair,
        case.bed.grain_mass,
        case.projectile.mass,
        form == ProjectileForm::Sphere,
    )
}

/// The (tc, en, et) of the three pairs of `case`.
pub fn viscel_pairs(case: &Case, form: ProjectileForm) -> Result<Vec<(PairConstants, ViscElPair)>, ExternalError> {
    Pair::ALL
        .iter()
        .map(|&p| {
            let c = case.pair_constants(p);
            viscel_pair(&c, yade_reduced_mass(case, p, form)).map(|v| (c, v)).map_err(|e| ExternalError::Unsupported {
                engine: "yade".into(),
                case: case.name.clone(),
                what: e,
            })
        })
        .collect()
}

/// The materials (ids 0 grain, 1 wall, 2 projectile) and the `ip2` functor with the per-pair
/// MatchMakers of `vp` (grain-grain, grain-wall, grain-projectile), as Python lines.
pub fn materials_section(case: &Case, vp: &[(PairConstants, ViscElPair)]) -> String {
    let mm = |f: &dyn Fn(&ViscElPair, &PairConstants) -> f64| -> String {
        let (a, b, c) = (f(&vp[0].1, &vp[0].0), f(&vp[1].1, &vp[1].0), f(&vp[2].1, &vp[2].0));
        format!(
            "MatchMaker(matches=((0, 0, {}), (0, 1, {}), (0, 2, {}), (1, 1, {}), (1, 2, {}), (2, 2, {})))",
            num(a),
            num(b),
            num(c),
            num(b),
            num(c),
            num(c)
        )
    };
    // Densities only matter for bodies whose mass the script does not set (none): grains and the
    // projectile get their masses explicitly.
    let rho = case.bed.grain_mass / (PI / 6.0 * case.bed.grain_diameter.powi(3));
    let mut s = String::new();
    let _ = writeln!(s, "grain = O.materials.append(ViscElMat(density={}, label='grain'))   # id 0", num(rho));
    let _ = writeln!(s, "wall = O.materials.append(ViscElMat(density={}, label='wall'))     # id 1", num(rho));
    let _ = writeln!(s, "projm = O.materials.append(ViscElMat(density={}, label='proj'))   # id 2", num(rho));
    let _ = writeln!(s, "ip2 = Ip2_ViscElMat_ViscElMat_ViscElPhys(");
    let _ = writeln!(s, "    tc={},", mm(&|v, _| v.tc));
    let _ = writeln!(s, "    en={},", mm(&|v, _| v.en));
    let _ = writeln!(s, "    et={},", mm(&|v, _| v.et));
    let _ = writeln!(s, "    frictAngle={})", mm(&|_, c| c.mu_s.atan()));
    s
}

/// Generates the deck (see the module docs).
pub fn generate(case: &Case, bed: &Bed, opts: &DeckOptions) -> Result<Deck, ExternalError> {
    generate_from(case, bed, opts, &Start::Bed)
}

/// Generates the deck with its script starting at `start`. For a restart the script is named
/// [`resume_input`]: it builds the same scene from the bed (so that every body id and the
/// projectile's initial height are the first run's), then `O.load`s the restart (bodies,
/// contacts with their history, engines, step and time) and runs the steps left, appending to the
/// trajectory. With `opts.restart_every` the script `O.save`s a restart after every such step
/// (after the step's trajectory row and frame), to the next of [`RESTART_FILES`], and prints its
/// [`RESTART_MARK`].
pub fn generate_from(case: &Case, bed: &Bed, opts: &DeckOptions, start: &Start) -> Result<Deck, ExternalError> {
    let engine = Engine::Yade;
    let form = check_case(engine, case, bed)?;
    if [case.materials.grain, case.materials.wall, case.materials.projectile].iter().any(|m| m.mu_r > 0.0) {
        return Err(ExternalError::Unsupported {
            engine: "yade".into(),
            case: case.name.clone(),
            what: "rolling friction: ViscElMat's mR is a viscous rolling damping, not mu_r (docs/cross-code.md, YADE)"
                .into(),
        });
    }
    let (pk, tip0) = case.initial_tip(&bed.particles);
    let sched = Schedule::of(case, opts.frames);
    let vp = viscel_pairs(case, form)?;
    let p = &case.projectile;
    let [ix, iy] = case.impact_point;
    let m_g = case.bed.grain_mass;

    let mut notes = vec![
        format!("time step {} s = the case's h; series every {} steps; {} steps in all", num(case.h), sched.every, sched.max_steps),
        "tensile normal forces are always clipped in ViscElMat (native option clip_tensile = true)".into(),
        "slip rule: YADE truncates the tangential spring at the Coulomb limit (native option slip_rule = \"truncate\")".into(),
        "spring frame: YADE turns the spring with the pair's mean spin about the normal and with the normal (ScGeom::rotate, first order), as pkdgrav does (native default spring_frame = \"pkdgrav\")".into(),
        "velocities in the trajectory and frames are YADE's leapfrog mid-step velocities (half a step behind the positions)".into(),
        "facet contact point: Ig2_Facet_Sphere_ScGeom puts it in the middle of the overlap, a grain lever of R - x/2 (native option facet_point = \"mid_overlap\"); pkdgrav and the floor wall use the wall's surface, R - x".into(),
    ];
    for (c, v) in &vp {
        notes.push(format!(
            "{}: YADE M = {} kg (physical mu = {} kg); tc = {} s, en = {}, et = {} give kn = {} N/m (case {}), cn = {} kg/s (case {}), ks = {} N/m (case kt {}, {:+.2} %), cs = {} kg/s (case {})",
            c.pair.label(),
            num(v.m_yade),
            num(c.mu),
            num(v.tc),
            num(v.en),
            num(v.et),
            num(v.kn),
            num(c.kn),
            num(v.cn),
            num(c.gamma_n),
            num(v.ks),
            num(c.kt),
            (v.ks / c.kt - 1.0) * 100.0,
            num(v.cs),
            num(c.gamma_t)
        ));
    }
    notes.push(format!(
        "container side: a circumscribed {}-sided prism of facets (faces tangent to R = {} m); floor: utils.wall at z = 0 (infinite, as the native plane). YADE facets do not merge contacts at shared edges: a grain touching an edge (or the cone's apex) of k facets feels k contact forces",
        opts.container_segments,
        num(case.bed.container_radius)
    ));
    match form {
        ProjectileForm::Mesh => notes.push(format!(
            "projectile: clump of STL facets ({} segments), each facet given the grain mass so that appendClumped works and YADE's M = m/2; clump mass {} kg, blockedDOFs xyXYZ",
            opts.projectile_segments,
            num(p.mass)
        )),
        ProjectileForm::Sphere => notes.push(format!(
            "projectile: utils.sphere of radius {} m and mass {} kg{}",
            num(p.sphere_radius.expect("sphere")),
            num(p.mass),
            if p.model == ProjectileModel::FreeSphere { ", free" } else { ", blockedDOFs xyXYZ" }
        )),
    }

    notes.extend(native_only_notes(engine, case));

    // ---- bed.txt
    let mut bedtxt = String::from("# x y z r vx vy vz wx wy wz mass   (ymport.text reads the first four columns)\n");
    for i in bed.particles.order_by_id() {
        let g = &bed.particles;
        let (x, v, w) = (g.pos[i], g.vel[i], g.omega[i]);
        let _ = writeln!(
            bedtxt,
            "{} {} {} {} {} {} {} {} {} {} {}",
            num(x.x),
            num(x.y),
            num(x.z),
            num(g.radius[i]),
            num(v.x),
            num(v.y),
            num(v.z),
            num(w.x),
            num(w.y),
            num(w.z),
            num(g.mass[i])
        );
    }
    let bed_ids: Vec<u32> = bed.particles.order_by_id().iter().map(|&i| bed.particles.id[i]).collect();
    let contiguous = bed_ids.iter().enumerate().all(|(k, &id)| id as usize == k);

    // ---- impact.py
    let mut s = String::new();
    let _ =
        writeln!(s, "# YADE 2023.02a deck generated by ejecta {} for case {}", crate::provenance::VERSION, case.name);
    let _ = writeln!(s, "# case hash {}, bed content hash {}", case.hash(), bed.meta.content_hash);
    let _ = writeln!(s, "# Every number below was computed by ejecta (see deck.json). Run: yade -n -x {INPUT}");
    for nline in &notes {
        let _ = writeln!(s, "# - {nline}");
    }
    s.push_str("import sys, time\nimport yade, yade.config\nfrom yade import ymport, utils\n");
    let _ = writeln!(s, "RESTART_MARK = '{RESTART_MARK}'");
    let _ = writeln!(s, "print('{VERSION_TAG}', 'YADE ' + yade.config.version, flush=True)");
    let _ = writeln!(s, "H_STEP = {}", num(case.h));
    let _ = writeln!(s, "EVERY = {}", sched.every);
    let _ = writeln!(s, "MAX_STEPS = {}", sched.max_steps);
    let _ =
        writeln!(s, "FRAMES = [{}]", sched.frames.iter().map(|f| f.step.to_string()).collect::<Vec<_>>().join(", "));
    let _ = writeln!(s, "TIP0 = {}", num(tip0));
    let _ = writeln!(s, "V0 = {}", num(case.impact_speed));
    let _ = writeln!(s, "M_PROJ = {}", num(p.mass));
    s.push_str(&materials_section(case, &vp));
    s.push_str("O.bodies.append(ymport.stl('container_side.stl', material=wall))\n");
    // The floor is an infinite utils.wall (the native floor is a plane too): a grain resting on the
    // shared edge of two floor facets would feel twice the force.
    s.push_str("O.bodies.append(utils.wall(0, axis=2, material=wall))\n");
    s.push_str("grains = []\nfor line in open('bed.txt'):\n    if line.startswith('#') or not line.strip():\n        continue\n");
    s.push_str("    x, y, z, r, vx, vy, vz, wx, wy, wz, m = map(float, line.split())\n");
    s.push_str("    b = utils.sphere((x, y, z), r, material=grain)\n");
    s.push_str("    b.state.mass = m\n    b.state.inertia = Vector3(1, 1, 1)*0.4*m*r*r\n");
    s.push_str("    b.state.vel = Vector3(vx, vy, vz)\n    b.state.angVel = Vector3(wx, wy, wz)\n");
    s.push_str("    grains.append(O.bodies.append(b))\n");
    if contiguous {
        s.push_str("BED_IDS = list(range(len(grains)))\n");
    } else {
        let _ = writeln!(s, "BED_IDS = [{}]", bed_ids.iter().map(u32::to_string).collect::<Vec<_>>().join(", "));
    }
    match form {
        ProjectileForm::Mesh => {
            let _ = writeln!(
                s,
                "fac = ymport.stl('projectile.stl', material=projm, shift=Vector3({}, {}, TIP0))",
                num(ix),
                num(iy)
            );
            let _ = writeln!(
                s,
                "for f in fac:   # a clump of zero-mass facets aborts (Clump.cpp 'M > 0'); the grain mass also makes YADE's M = m/2\n    f.state.mass = {}\n    f.state.inertia = Vector3(1e-12, 1e-12, 1e-12)",
                num(m_g)
            );
            s.push_str("cid, mids = O.bodies.appendClumped(fac)\npb = O.bodies[cid]\n");
            s.push_str("pb.state.mass = M_PROJ\n");
            let i = p.inertia;
            let _ = writeln!(s, "pb.state.inertia = Vector3({}, {}, {})", num(i.x), num(i.y), num(i.z));
        }
        ProjectileForm::Sphere => {
            let rs = p.sphere_radius.expect("sphere");
            let _ = writeln!(
                s,
                "pid = O.bodies.append(utils.sphere(({}, {}, TIP0 + {}), {}, material=projm))",
                num(ix),
                num(iy),
                num(rs),
                num(rs)
            );
            s.push_str("pb = O.bodies[pid]\nmids = [pid]\npb.state.mass = M_PROJ\n");
            let _ = writeln!(s, "pb.state.inertia = Vector3(1, 1, 1)*{}", num(0.4 * p.mass * rs * rs));
        }
    }
    s.push_str("pb.state.vel = Vector3(0, 0, -V0)\n");
    // `Body.dynamic = True` resets `state.blockedDOFs` to none (YADE's Body::setDynamic), so the
    // DOFs are blocked after it; until 2026-12-17 they were blocked before, and YADE's projectile
    // moved sideways and turned freely (a 6-DOF body, not the paper's 1-DOF one).
    s.push_str("pb.dynamic = True   # first: setting Body.dynamic clears state.blockedDOFs\n");
    let blocked = p.model != ProjectileModel::FreeSphere; // the free sphere is the only unblocked model
    if blocked {
        s.push_str("pb.state.blockedDOFs = 'xyXYZ'\n");
    }
    let _ = writeln!(s, "BLOCKED = {}", if blocked { "True" } else { "False" });
    s.push_str("ZC0 = pb.state.pos[2]\nXY0 = (pb.state.pos[0], pb.state.pos[1])\n");
    let verlet = 0.2 * case.bed.grain_diameter / 2.0;
    let _ = writeln!(
        s,
        "O.engines = [\n    ForceResetter(),\n    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Wall_Aabb()], verletDist={}),\n    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [ip2], [Law2_ScGeom_ViscElPhys_Basic()]),\n    NewtonIntegrator(damping=0.0, gravity=(0, 0, {})),\n]",
        num(verlet),
        num(-case.gravity)
    );
    s.push_str("O.dt = H_STEP\n");
    let pid = if form == ProjectileForm::Mesh { "cid" } else { "pid" };
    match start {
        Start::Bed => {
            let _ = writeln!(s, "traj = open('{TRAJ}', 'w')\ntraj.write('# t_s tip_z_m vz_m_s fz_n\\n')");
        }
        Start::Restart { step, file } => {
            let _ = writeln!(
                s,
                "# Continue from the restart of step {step}: the scene built above gives the body ids and ZC0.\nO.load('{file}')\nif O.iter != {step}:\n    raise SystemExit('EJECTA_ERROR the restart {file} is of step %d, not {step}' % O.iter)\npb = O.bodies[{pid}]\ntraj = open('{TRAJ}', 'a')"
            );
        }
    }
    // The frames up to the start are written (a restart's step after its frame).
    let _ = match start {
        Start::Bed => writeln!(s, "nf = 0"),
        Start::Restart { step, .. } => writeln!(s, "nf = len([f for f in FRAMES if f <= {step}])"),
    };
    let _ = writeln!(s, "RESTART_EVERY = {}", opts.restart_every.unwrap_or(0));
    let _ = writeln!(s, "RESTARTS = ['{}', '{}']", RESTART_FILES[0], RESTART_FILES[1]);
    s.push_str(
        "def record():
    if BLOCKED and (abs(pb.state.pos[0] - XY0[0]) > 1e-12 or abs(pb.state.pos[1] - XY0[1]) > 1e-12 or pb.state.angVel.norm() > 1e-9):
        raise SystemExit('EJECTA_ERROR the 1-DOF projectile moved sideways or turned: pos %s, angVel %s' % (pb.state.pos, pb.state.angVel))
    fz = sum(O.forces.f(i)[2] for i in mids)
    traj.write('%.17g %.17g %.17g %.17g\\n' % (O.iter*H_STEP, TIP0 + pb.state.pos[2] - ZC0, pb.state.vel[2], fz))
def frame(step):
    with open('out/frame_%09d.txt' % step, 'w') as f:
        f.write('# step %d\\n# columns: id x y z vx vy vz wx wy wz radius mass\\n' % step)
        for k, i in zip(BED_IDS, grains):
            b = O.bodies[i]
            if b is None:
                continue
            x, v, w = b.state.pos, b.state.vel, b.state.angVel
            f.write('%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\\n' % (k, x[0], x[1], x[2], v[0], v[1], v[2], w[0], w[1], w[2], b.shape.radius, b.state.mass))
t0 = time.time()
while O.iter < MAX_STEPS:
    n = min(EVERY - O.iter % EVERY, MAX_STEPS - O.iter, (FRAMES[nf] if nf < len(FRAMES) else MAX_STEPS) - O.iter)
    O.run(n, True)
    if O.iter % EVERY == 0 or O.iter == MAX_STEPS:
        record()
    while nf < len(FRAMES) and FRAMES[nf] == O.iter:
        frame(O.iter)
        nf += 1
    if RESTART_EVERY and O.iter % RESTART_EVERY == 0 and O.iter < MAX_STEPS:
        traj.flush()   # every row up to the restart is on disk before its marker
        f = RESTARTS[(O.iter // RESTART_EVERY - 1) % 2]
        O.save(f)
        print('%s %d %s' % (RESTART_MARK, O.iter, f), flush=True)
    if O.iter % (EVERY*50) == 0:
        print('step %d of %d, %.1f s' % (O.iter, MAX_STEPS, time.time() - t0), flush=True)
traj.close()
",
    );
    let _ = writeln!(
        s,
        "open('{DONE}', 'w').write('%d steps in %.3f s\\n' % (O.iter, time.time() - t0))\nprint('EJECTA_DONE', flush=True)"
    );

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
        n_grains: bed.particles.len(),
        pairs: vp.iter().map(|(c, _)| *c).collect(),
        notes,
    };
    let input = match start {
        Start::Bed => INPUT.to_string(),
        Start::Restart { step, .. } => resume_input(*step),
    };
    let manifest = Manifest { input: input.clone(), ..manifest };
    let mut files = vec![(input, s), ("bed.txt".to_string(), bedtxt)];
    files.extend(meshes(case, opts, form, engine)?);
    files.push(("deck.json".into(), serde_json::to_string_pretty(&manifest).expect("manifest serialises") + "\n"));
    Ok(Deck { files, manifest })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::damping_coefficient;

    /// The script of `preset` (with `model`, if given) into the CI bed.
    fn script(preset: &str, model: Option<&str>) -> String {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(root.join("cases/ci/cone90-ps2.toml"))
            .unwrap()
            .replace("\"cone90\"", &format!("\"{preset}\""));
        let text = match model {
            Some(m) => text.replace("[projectile]\n", &format!("[projectile]\nmodel = \"{m}\"\n")),
            None => text,
        };
        let case = Case::from_toml(&text, std::path::Path::new("t")).unwrap();
        let bed = Bed::load_cached(&root.join("beds"), &case.bed).unwrap().expect("CI bed committed");
        let deck = generate(&case, &bed, &DeckOptions::default()).unwrap();
        deck.files.iter().find(|(n, _)| n.ends_with(".py")).expect("a script").1.clone()
    }

    /// YADE's `Body.dynamic = True` clears `state.blockedDOFs` (Body::setDynamic), so the 1-DOF
    /// projectile's DOFs must be blocked after it, and the script checks every sample that the
    /// projectile has not moved sideways or turned. Before 2026-12-17 the order was the other way
    /// round and YADE's cone and sphere moved as free 6-DOF bodies.
    #[test]
    fn the_projectile_dofs_are_blocked_after_dynamic_is_set() {
        for preset in ["cone90", "sphere15"] {
            let py = script(preset, None);
            let dynamic = py.find("pb.dynamic = True").expect("dynamic set");
            let blocked = py.rfind("pb.state.blockedDOFs = 'xyXYZ'").expect("DOFs blocked");
            assert!(blocked > dynamic, "{preset}: blockedDOFs set before `dynamic`, which clears it");
            assert!(py.contains("BLOCKED = True") && py.contains("EJECTA_ERROR the 1-DOF projectile moved"));
        }
        let free = script("sphere15", Some("free_sphere"));
        assert!(!free.contains("blockedDOFs = 'xyXYZ'") && free.contains("BLOCKED = False"));
    }

    /// With restarts the script saves one after every `restart_every` steps (but the last), to
    /// the two files in turn, after the step's row and frame; the continuation builds the same
    /// scene, loads the restart, checks its step, appends to the trajectory and skips the frames
    /// already written.
    #[test]
    fn restarts_alternate_and_a_continuation_loads_the_restart() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let case = Case::from_file(&root.join("cases/ci/cone90-ps2.toml")).unwrap();
        let bed = Bed::load_cached(&root.join("beds"), &case.bed).unwrap().expect("CI bed committed");
        let every = crate::external::restart_every(&case, false);
        let opts = DeckOptions { restart_every: Some(every), ..DeckOptions::default() };
        let fresh = generate(&case, &bed, &opts).unwrap();
        let py = &fresh.files.iter().find(|(n, _)| n == INPUT).expect("impact.py").1;
        assert!(py.contains(&format!("RESTART_EVERY = {every}\n")), "restart stride");
        let (row, frame, save) = (
            py.find("        record()").unwrap(),
            py.find("        frame(O.iter)").unwrap(),
            py.find("O.save(f)").unwrap(),
        );
        assert!(row < save && frame < save, "a restart comes after its step's row and frame");
        assert!(py.contains("traj.flush()"), "the rows are on disk before the marker");
        assert!(py.contains("traj = open('out/traj.txt', 'w')") && py.contains("nf = 0\n") && !py.contains("O.load"));
        let plain = generate(&case, &bed, &DeckOptions::default()).unwrap();
        assert!(plain.files[0].1.contains("RESTART_EVERY = 0\n"), "no restarts without restart_every");

        let start = Start::Restart { step: 4 * every, file: RESTART_FILES[1].into() };
        let cont = generate_from(&case, &bed, &opts, &start).unwrap();
        assert_eq!(cont.manifest.input, resume_input(4 * every));
        let py2 = &cont.files.iter().find(|(n, _)| *n == cont.manifest.input).expect("the continuation").1;
        let load = py2.find("O.load('out/restart.b.yade')").expect("loads the restart");
        assert!(py2.find("grains.append(O.bodies.append(b))").unwrap() < load, "the scene is built first");
        assert!(py2.contains(&format!("if O.iter != {}:", 4 * every)) && py2.contains("pb = O.bodies[cid]"));
        assert!(py2.contains("traj = open('out/traj.txt', 'a')") && !py2.contains("traj.write('# t_s"));
        assert!(py2.contains(&format!("nf = len([f for f in FRAMES if f <= {}])", 4 * every)));
        // Everything else is the first script's.
        let strip = |s: &str| s.lines().filter(|l| !l.contains("traj") && !l.starts_with("nf =")).count();
        assert_eq!(strip(py2), strip(py) + 5, "a comment, the load, its check and the projectile's handle");
    }

    #[test]
    fn spec_recipe_value_for_the_wall_dashpot() {
        // YADE ViscElMat, docs/cross-code.md: K = 1e7, e_gw = 0.5, m = 1.6297e-4 kg (mu = m), YADE M = m/2 -> cn = 17.3955
        let m = std::f64::consts::PI / 6.0 * 0.005f64.powi(3) * 2490.0;
        let k = 1e7;
        let c = PairConstants {
            pair: Pair::GrainWall,
            kn: k,
            kt: 2.0 / 7.0 * k,
            mu: m,
            gamma_n: damping_coefficient(0.5, k, m),
            gamma_t: 0.0,
            eps_n: 0.5,
            eps_t: 1.0,
            mu_s: 0.1,
            mu_r: 0.0,
            mu_t: 0.0,
        };
        let v = viscel_pair(&c, m / 2.0).unwrap();
        assert!((v.kn / k - 1.0).abs() < 1e-12);
        assert!((v.cn - 17.3955).abs() < 1e-3, "{}", v.cn);
        assert_eq!(v.et, 1.0);
        assert!(v.cs == 0.0);
        // ks is about 9 % low for e = 0.5 (docs/cross-code.md, YADE)
        assert!((v.ks / c.kt - 0.92).abs() < 0.02, "{}", v.ks / c.kt);
    }
}
