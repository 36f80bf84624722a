//! Every check of the analytic verification suite as its own test (the same code `ejecta verify`
//! runs). A failing row is printed with its expected and measured values.

use ejecta::verify;

fn check(name: &str) {
    let reg = verify::registry();
    let c = reg.iter().find(|c| c.name == name).unwrap_or_else(|| panic!("no check named {name}"));
    let rows = (c.run)();
    assert!(!rows.is_empty(), "{name} produced no rows");
    let failed: Vec<String> = rows
        .iter()
        .filter(|r| !r.passed)
        .map(|r| {
            format!(
                "{}: expected {:e} {}, measured {:e} (rel. error {:.3e}, tolerance {:?})",
                r.name, r.expected, r.unit, r.measured, r.rel_error, r.tolerance
            )
        })
        .collect();
    assert!(failed.is_empty(), "{} of {} rows failed:\n{}", failed.len(), rows.len(), failed.join("\n"));
}

macro_rules! checks {
    ($($test:ident => $name:expr),* $(,)?) => {
        $(#[test] fn $test() { check($name); })*
        /// Every check in the registry has a test here.
        #[test]
        fn every_registered_check_has_a_test() {
            let listed = [$($name),*];
            for c in verify::registry() {
                assert!(listed.contains(&c.name), "check {} has no integration test", c.name);
            }
        }
    };
}

checks! {
    restitution_particle_particle => "restitution/pp",
    restitution_particle_plane => "restitution/plane",
    sphere_at_rest_on_a_plane => "rest",
    chung_ooi_1_elastic_sphere_sphere => "chung_ooi/1",
    chung_ooi_2_elastic_sphere_plane => "chung_ooi/2",
    chung_ooi_3_restitution => "chung_ooi/3",
    chung_ooi_4_oblique_impact => "chung_ooi/4",
    chung_ooi_6_spin_on_plane => "chung_ooi/6",
    chung_ooi_7_identical_spheres_with_spin => "chung_ooi/7",
    chung_ooi_8_different_spheres_with_spin => "chung_ooi/8",
    frame_objectivity_of_the_spring => "objectivity",
    energy_of_an_elastic_gas => "energy",
    rolling_and_twisting_friction => "rolling",
    wall_plane => "walls/plane",
    wall_disk => "walls/disk",
    wall_rectangle => "walls/rectangle",
    wall_cylinder => "walls/cylinder",
    wall_cone => "walls/cone",
    wall_shell => "walls/shell",
    projectile_sphere_versus_shell => "projectile_check",
    determinism_across_threads_and_checkpoints => "determinism",
}
