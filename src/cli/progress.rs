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
    /// Progress and time of the stage's first update (the pace of the log lines' estimate).
    start: Option<(f64, Instant)>,
}

impl Bar {
    /// A bar when stderr is a terminal and `quiet` is false.
    pub fn new(quiet: bool) -> Self {
        Self {
            bar: None,
            stage: String::new(),
            last_line: Instant::now() - Duration::from_secs(60),
            quiet,
            start: None,
        }
    }
}

/// Wall time left (s) to go from `done` to `total` at the mean pace since (`done0`, `elapsed_s`
/// ago), or `None` before any progress.
fn time_left(done0: f64, done: f64, total: f64, elapsed_s: f64) -> Option<f64> {
    let pace = (done - done0) / elapsed_s;
    (pace > 0.0 && pace.is_finite()).then(|| (total - done).max(0.0) / pace)
}

/// `s` seconds as "42 s", "17 min" or "6.2 h".
fn human(s: f64) -> String {
    if s < 100.0 {
        format!("{s:.0} s")
    } else if s < 6000.0 {
        format!("{:.0} min", s / 60.0)
    } else {
        format!("{:.1} h", s / 3600.0)
    }
}

impl Progress for Bar {
    fn update(&mut self, stage: &str, done: f64, total: f64, msg: &str) {
        if self.quiet {
            return;
        }
        if self.stage != stage || self.start.is_none() {
            self.start = Some((done, Instant::now()));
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
            let (done0, t0) = self.start.expect("set above");
            let eta = time_left(done0, done, total, t0.elapsed().as_secs_f64())
                .map_or(String::new(), |s| format!(", {} to t = {total} s at the pace so far", human(s)));
            eprintln!("[{stage}] t = {done:.4} / {total} s  {msg}{eta}");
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

#[cfg(test)]
mod tests {
    use super::{human, time_left};

    #[test]
    fn time_left_is_the_rest_at_the_mean_pace() {
        // 0.35 → 0.40 s simulated in 40 min: 0.6 s more take 8 h.
        let s = time_left(0.35, 0.40, 1.0, 2400.0).unwrap();
        assert!((s - 28_800.0).abs() < 1e-6, "{s}");
        assert_eq!(time_left(0.35, 0.35, 1.0, 10.0), None, "no progress yet");
        assert_eq!(time_left(0.35, 0.36, 1.0, 0.0), None, "no time yet");
        assert_eq!(time_left(0.2, 1.2, 1.0, 10.0), Some(0.0), "past the end");
        assert_eq!(human(42.4), "42 s");
        assert_eq!(human(1020.0), "17 min");
        assert_eq!(human(22_320.0), "6.2 h");
    }
}
