//! Terminal progress: an indicatif bar on a TTY, otherwise a log line every ~10 s on stderr.

use ejecta::progress::Progress;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Progress bar (TTY) or periodic stderr lines.
pub struct Bar {
    bar: Option<ProgressBar>,
    stage: String,
    last_line: Instant,
    quiet: bool,
}

impl Bar {
    /// A bar when stderr is a terminal and `quiet` is false.
    pub fn new(quiet: bool) -> Self {
        Self { bar: None, stage: String::new(), last_line: Instant::now() - Duration::from_secs(60), quiet }
    }
}

impl Progress for Bar {
    fn update(&mut self, stage: &str, done: f64, total: f64, msg: &str) {
        if self.quiet {
            return;
        }
        if std::io::stderr().is_terminal() {
            if self.stage != stage || self.bar.is_none() {
                if let Some(b) = self.bar.take() {
                    b.finish_and_clear();
                }
                let b = ProgressBar::new(1_000_000);
                b.set_style(
                    ProgressStyle::with_template("{prefix:>9} [{bar:30}] {wide_msg} (eta {eta})")
                        .expect("template")
                        .progress_chars("=> "),
                );
                b.set_prefix(stage.to_string());
                self.bar = Some(b);
                self.stage = stage.to_string();
            }
            if let Some(b) = &self.bar {
                b.set_position(((done / total).clamp(0.0, 1.0) * 1e6) as u64);
                b.set_message(format!("t = {done:.4} / {total} s  {msg}"));
            }
        } else if self.last_line.elapsed() > Duration::from_secs(10) || self.stage != stage {
            eprintln!("[{stage}] t = {done:.4} / {total} s  {msg}");
            self.last_line = Instant::now();
            self.stage = stage.to_string();
        }
    }

    fn finish(&mut self, stage: &str, summary: &str) {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
        if !self.quiet {
            eprintln!("[{stage}] {summary}");
        }
    }
}
