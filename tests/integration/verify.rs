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
}
