use ejecta::verify;
fn main() {
    let rows = verify::run(std::env::args().nth(1).as_deref());
    for r in &rows {
        println!(
            "{:50} {:>14.6e} {:>14.6e} {:>9.3e} {:?} {}",
            r.name,
            r.expected,
            r.measured,
            r.rel_error,
            r.tolerance,
            if r.passed { "ok" } else { "FAIL" }
        );
    }
}
