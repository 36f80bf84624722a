//! Progress reporting from long library operations, without tying the library to a terminal:
//! the CLI implements [`Progress`] with a progress bar; tests use [`Silent`].

/// Receives progress of a long operation.
pub trait Progress {
    /// `stage` is a short label, `done`/`total` are in the stage's unit (simulated seconds for
    /// runs), `msg` is a one-line status (e.g. ejected mass so far).
    fn update(&mut self, stage: &str, done: f64, total: f64, msg: &str);
    /// A stage finished; `summary` is printed once.
    fn finish(&mut self, stage: &str, summary: &str);
}

/// Ignores all progress.
pub struct Silent;

impl Progress for Silent {
    fn update(&mut self, _: &str, _: f64, _: f64, _: &str) {}
    fn finish(&mut self, _: &str, _: &str) {}
}
