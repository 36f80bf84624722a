//! Statistical tests of a set of runs against a published mean ± σ over n samples (statrs).
//!
//! * Means: Welch's unequal-variance t-test, t = (x̄ − μ)/√(s²/n + σ²/m) with the
//!   Welch–Satterthwaite degrees of freedom; two-sided p-value.
//! * Spreads: the F-test of s²/σ² with (n − 1, m − 1) degrees of freedom; two-sided p-value.
//! * A single run: the t prediction test, t = (x − μ)/(σ √(1 + 1/m)) with m − 1 degrees of
//!   freedom — is the run a plausible further draw from the published sample?

use statrs::distribution::{ContinuousCDF, FisherSnedecor, StudentsT};

/// Mean, sample standard deviation (n − 1) and count of a sample.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Sample {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (Bessel-corrected; NaN for n < 2).
    pub sd: f64,
    /// Count.
    pub n: usize,
}

impl Sample {
    /// Summary of `xs`.
    pub fn of(xs: &[f64]) -> Sample {
        let n = xs.len();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let sd =
            if n > 1 { (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt() } else { f64::NAN };
        Sample { mean, sd, n }
    }
}

/// Result of one test.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TestResult {
    /// Name of the test.
    pub test: &'static str,
    /// The statistic (t or F).
    pub statistic: f64,
    /// Degrees of freedom (second one for F).
    pub df: (f64, f64),
    /// Two-sided p-value.
    pub p: f64,
}

impl TestResult {
    /// `Welch t = 1.23 (df 12.3), p = 0.24`.
    pub fn display(&self) -> String {
        match self.test {
            "F-test" => format!(
                "F-test F = s²/σ² = {:.3} (df {:.0}, {:.0}), p = {:.3}",
                self.statistic, self.df.0, self.df.1, self.p
            ),
            t => format!("{t} t = {:.3} (df {:.1}), p = {:.3}", self.statistic, self.df.0, self.p),
        }
    }
}

fn t_two_sided(t: f64, df: f64) -> f64 {
    match StudentsT::new(0.0, 1.0, df) {
        Ok(d) => (2.0 * (1.0 - d.cdf(t.abs()))).clamp(0.0, 1.0),
        Err(_) => f64::NAN,
    }
}

/// Welch's t-test of the sample mean against a published mean μ ± σ over m samples.
pub fn welch(s: &Sample, mu: f64, sigma: f64, m: u32) -> TestResult {
    let m = m as f64;
    let n = s.n as f64;
    let (a, b) = (s.sd * s.sd / n, sigma * sigma / m);
    let t = (s.mean - mu) / (a + b).sqrt();
    let df = (a + b).powi(2) / (a * a / (n - 1.0) + b * b / (m - 1.0));
    TestResult { test: "Welch", statistic: t, df: (df, f64::NAN), p: t_two_sided(t, df) }
}

/// t prediction test of one value against a published mean μ ± σ over m samples.
pub fn prediction(x: f64, mu: f64, sigma: f64, m: u32) -> TestResult {
    let mf = m as f64;
    let t = (x - mu) / (sigma * (1.0 + 1.0 / mf).sqrt());
    let df = mf - 1.0;
    TestResult { test: "t prediction", statistic: t, df: (df, f64::NAN), p: t_two_sided(t, df) }
}

/// Two-sided F-test of the sample variance against σ² from m samples.
pub fn f_test(s: &Sample, sigma: f64, m: u32) -> TestResult {
    let f = (s.sd / sigma).powi(2);
    let (d1, d2) = ((s.n - 1) as f64, (m - 1) as f64);
    let p = match FisherSnedecor::new(d1, d2) {
        Ok(d) => {
            let c = d.cdf(f);
            (2.0 * c.min(1.0 - c)).clamp(0.0, 1.0)
        }
        Err(_) => f64::NAN,
    };
    TestResult { test: "F-test", statistic: f, df: (d1, d2), p }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sample_equal_to_the_reference_has_p_one() {
        let s = Sample { mean: 28.0343, sd: 1.9422, n: 9 };
        let w = welch(&s, 28.0343, 1.9422, 9);
        assert!((w.p - 1.0).abs() < 1e-12 && w.statistic == 0.0);
        assert!((w.df.0 - 16.0).abs() < 1e-9, "equal variances and sizes give df = 2(n−1)");
        let f = f_test(&s, 1.9422, 9);
        assert!((f.statistic - 1.0).abs() < 1e-12 && (f.p - 1.0).abs() < 1e-9, "{f:?}");
    }

    #[test]
    fn p_values_match_tabulated_quantiles() {
        // t = 2.306 with 8 df is the two-sided 5 % point; F(8, 8) upper 2.5 % point is 4.433.
        let p = prediction(28.0343 + 2.306 * 1.9422 * (1.0 + 1.0 / 9.0f64).sqrt(), 28.0343, 1.9422, 9).p;
        assert!((p - 0.05).abs() < 1e-3, "{p}");
        let s = Sample { mean: 0.0, sd: 1.9422 * 4.433f64.sqrt(), n: 9 };
        let p = f_test(&s, 1.9422, 9).p;
        assert!((p - 0.05).abs() < 1e-3, "{p}");
    }

    #[test]
    fn a_shifted_sample_is_rejected() {
        let s = Sample { mean: 20.0, sd: 1.9, n: 9 };
        assert!(welch(&s, 28.0343, 1.9422, 9).p < 1e-6);
    }
}
