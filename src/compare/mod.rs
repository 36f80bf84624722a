//! The comparison layer: reference values with provenance ([`mod@reference`]), tolerances and
//! invariants ([`tolerance`]), statistics ([`stats`]) and verdicts ([`verdict`]). [`evaluate`]
//! turns a set of finished runs into verdicts.
//!
//! Matching: an entry's [`reference::Setup`] selects the runs it describes. A run that matches
//! every key is compared like for like (and may gate); a run that differs only in the scale keys
//! (bed, k_n) is an *analogue*, compared for information only — the CI bed is smaller and softer
//! than the paper's, so its ejected mass is not a measurement of the paper's 28 g.

pub mod reference;
pub mod restitution;
pub mod stats;
pub mod tolerance;
pub mod verdict;

use crate::case::Case;
use crate::rundir::{RunResult, SeriesRow, Status};
use reference::{Fit, Kind, Ordering, Quantity, Reference, ReferenceSet};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;
use tolerance::{Analogues, Check, Invariant, InvariantKind, Tolerance, ToleranceFile};
pub use verdict::{Category, Outcome, Verdict};

/// A finished run as the comparison layer sees it.
#[derive(Clone, Debug)]
pub struct RunData {
    /// The resolved case.
    pub case: Case,
    /// Engine name (`native`, `liggghts`, `yade`).
    pub engine: String,
    /// result.json.
    pub result: RunResult,
    /// series.csv.
    pub series: Vec<SeriesRow>,
    /// The run directory.
    pub dir: PathBuf,
    /// True if an existing run directory was reused (hashes matched) instead of running again.
    pub reused: bool,
}

/// What a reference entry got from this evaluation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Coverage {
    /// Reference id.
    pub reference: String,
    /// Its kind.
    pub kind: Kind,
    /// Verdicts produced (exact, analogue).
    pub verdicts: (usize, usize),
    /// In words: compared, only analogues, not covered by the suite, no tolerance defined.
    pub status: String,
}

/// Verdicts and coverage of one evaluation.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Evaluation {
    /// Every verdict, invariants first.
    pub verdicts: Vec<Verdict>,
    /// One row per reference entry.
    pub coverage: Vec<Coverage>,
}

impl Evaluation {
    /// Verdicts that failed a gate.
    pub fn failures(&self) -> impl Iterator<Item = &Verdict> {
        self.verdicts.iter().filter(|v| v.outcome() == Outcome::Fail)
    }
    /// (passed, failed, informational) counts.
    pub fn counts(&self) -> (usize, usize, usize) {
        let c = |o: Outcome| self.verdicts.iter().filter(|v| v.outcome() == o).count();
        (c(Outcome::Pass), c(Outcome::Fail), c(Outcome::Info))
    }
}

/// A number with a precision suited to its size.
pub fn fmt_num(v: f64) -> String {
    let a = v.abs();
    if !v.is_finite() {
        format!("{v}")
    } else if a >= 1000.0 {
        format!("{v:.0}")
    } else if a >= 100.0 {
        format!("{v:.1}")
    } else if a >= 1.0 {
        format!("{v:.3}")
    } else if a >= 1e-3 || a == 0.0 {
        format!("{v:.4}")
    } else {
        format!("{v:.3e}")
    }
}

fn with_unit(v: f64, unit: &str) -> String {
    if unit == "1" { fmt_num(v) } else { format!("{} {unit}", fmt_num(v)) }
}

/// Linear interpolation of a series column at time t (None outside the series).
pub fn interpolate(t_s: &[f64], v: &[f64], t: f64) -> Option<f64> {
    if t_s.is_empty() || t < t_s[0] || t > *t_s.last()? {
        return None;
    }
    let k = t_s.partition_point(|&x| x < t);
    if k == 0 {
        return Some(v[0]);
    }
    let (t0, t1) = (t_s[k - 1], t_s[k]);
    let w = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
    Some(v[k - 1] + w * (v[k] - v[k - 1]))
}

/// The value of `q` in a run (None when the run cannot give it, with the reason).
pub fn measure(run: &RunData, q: Quantity, at: Option<f64>) -> Result<f64, String> {
    let r = &run.result;
    if r.status != Status::Ok {
        return Err(format!("run status {:?}: {}", r.status, r.failure.clone().unwrap_or_default()));
    }
    Ok(match q {
        Quantity::EjectedMass => r.ejected_mass_g,
        Quantity::PenetrationDepthFinal => r.penetration_depth_mm_final,
        Quantity::PenetrationDepthMax => r.penetration_depth_mm_max,
        Quantity::PackingFraction => r.packing_fraction_global,
        Quantity::DepthAtTime => {
            let t = at.unwrap_or(f64::NAN);
            let ts: Vec<f64> = run.series.iter().map(|s| s.t_s).collect();
            let d: Vec<f64> = run.series.iter().map(|s| s.depth_mm).collect();
            return interpolate(&ts, &d, t)
                .ok_or_else(|| format!("the run ended at {:.4} s, before t = {t} s", r.sim_time_s));
        }
        Quantity::RealisedRestitution => return Err("realised restitution is not a run metric".into()),
    })
}

fn case_list(runs: &[&RunData]) -> Vec<String> {
    runs.iter().map(|r| r.case.name.clone()).collect()
}

fn category(r: &Reference) -> Category {
    if r.kind == Kind::CrossCode { Category::CrossCode } else { Category::Paper }
}

struct Ctx<'a> {
    r: &'a Reference,
    c: &'a Check,
    fit: Fit,
    engine: &'a str,
}

impl Ctx<'_> {
    fn verdict(&self, cases: Vec<String>, measured: Option<f64>, measured_text: String) -> Verdict {
        let unit = self.r.quantity.unit().to_string();
        let label = match cases.len() {
            0 => String::new(),
            1 => cases[0].clone(),
            n => format!("{} runs", n),
        };
        let analogue = self.fit == Fit::Analogue;
        Verdict {
            name: format!(
                "{} / {} / {label} [{}]{}",
                self.c.id,
                self.r.id,
                self.engine,
                if analogue { " (analogue)" } else { "" }
            ),
            check: self.c.id.clone(),
            category: category(self.r),
            engine: self.engine.to_string(),
            cases,
            quantity: self.r.quantity.label().to_string(),
            unit,
            measured,
            measured_text,
            reference: self.r.value,
            reference_text: self.r.display(),
            reference_id: self.r.id.clone(),
            source: self.r.source.clone(),
            gap: None,
            tolerance: self.c.tolerance.display(self.r.quantity.unit()),
            statistical: matches!(self.c.tolerance, Tolerance::Statistical { .. }),
            within: true,
            gated: self.c.gate && !analogue,
            fit: self.fit,
            excess: None,
            detail: if analogue {
                "analogue: the run matches the reference's physics set-up but not its scale (bed or k_n), so the comparison is informational".into()
            } else {
                String::new()
            },
            reason: self.c.reason.clone(),
        }
    }
}

fn add_detail(v: &mut Verdict, s: &str) {
    if !v.detail.is_empty() {
        v.detail.push_str("; ");
    }
    v.detail.push_str(s);
}

/// Compare one run's value with a numeric reference under an absolute, relative, σ or range rule.
fn scalar(ctx: &Ctx, run: &RunData, tol: &Tolerance) -> Verdict {
    let r = ctx.r;
    let unit = r.quantity.unit();
    let mut v = ctx.verdict(vec![run.case.name.clone()], None, String::new());
    let x = match measure(run, r.quantity, r.at_time_s) {
        Ok(x) => x,
        Err(why) => {
            v.measured_text = format!("no value ({why})");
            v.within = false;
            return v;
        }
    };
    v.measured = Some(x);
    v.measured_text = with_unit(x, unit);
    if r.approximate {
        add_detail(&mut v, "the source gives this value only approximately");
    }
    if let Some([lo, hi]) = r.range {
        let slack = match tol {
            Tolerance::Range { slack } => *slack,
            _ => 0.0,
        };
        let gap = gap_outside(x, lo - slack, hi + slack);
        v.gap = Some(gap);
        v.within = gap == 0.0;
        if !v.within {
            v.excess = Some(gap.abs());
        }
        return v;
    }
    let Some(rv) = r.value else {
        v.within = false;
        add_detail(&mut v, "the reference has no value to compare with");
        return v;
    };
    let gap = x - rv;
    v.gap = Some(gap);
    let allowed = match tol {
        Tolerance::Absolute { tol } => *tol,
        Tolerance::Relative { tol } => tol * rv.abs(),
        Tolerance::Sigma { k } => match &r.uncertainty {
            Some(u) => {
                add_detail(&mut v, &format!("{:.2}σ from the reference", gap.abs() / u.sigma));
                k * u.sigma
            }
            None => {
                v.within = false;
                add_detail(&mut v, "σ rule on a reference without uncertainty");
                return v;
            }
        },
        _ => f64::NAN,
    };
    v.within = gap.abs() <= allowed;
    if !v.within {
        v.excess = Some(gap.abs() - allowed);
    }
    v
}

/// The statistical test of a set of runs against a published mean ± σ (n).
fn statistical(ctx: &Ctx, runs: &[&RunData], alpha: f64) -> Verdict {
    let r = ctx.r;
    let unit = r.quantity.unit();
    let mut v = ctx.verdict(case_list(runs), None, String::new());
    let xs: Vec<f64> = runs.iter().filter_map(|x| measure(x, r.quantity, r.at_time_s).ok()).collect();
    let (Some(mu), Some(u)) = (r.value, r.uncertainty.as_ref()) else {
        v.within = false;
        add_detail(&mut v, "statistical test needs a value with an uncertainty");
        return v;
    };
    let m = u.n.unwrap_or(0);
    if m < 2 || xs.is_empty() {
        v.within = false;
        v.measured_text = format!("{} usable runs", xs.len());
        add_detail(&mut v, "statistical test needs the reference's sample size n ≥ 2 and at least one run");
        return v;
    }
    let s = stats::Sample::of(&xs);
    v.measured = Some(s.mean);
    v.gap = Some(s.mean - mu);
    let tests = if s.n >= 2 {
        v.measured_text = format!("{} ± {}{} (1σ, n = {})", fmt_num(s.mean), fmt_num(s.sd), unit_sp(unit), s.n);
        vec![stats::welch(&s, mu, u.sigma, m), stats::f_test(&s, u.sigma, m)]
    } else {
        v.measured_text = format!("{} (n = 1)", with_unit(s.mean, unit));
        vec![stats::prediction(s.mean, mu, u.sigma, m)]
    };
    let pmin = tests.iter().map(|t| t.p).fold(f64::INFINITY, f64::min);
    v.within = pmin >= alpha;
    if !v.within {
        v.excess = Some(alpha - pmin);
    }
    let text: Vec<String> = tests.iter().map(|t| t.display()).collect();
    add_detail(&mut v, &format!("{}; α = {alpha}", text.join("; ")));
    v
}

fn unit_sp(unit: &str) -> String {
    if unit == "1" { String::new() } else { format!(" {unit}") }
}

/// What the runs of one group differ in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Varying {
    /// One parameter: the runs of an ordering or trend over it.
    Parameter(reference::Over),
    /// The impact point: the runs of one statistical sample.
    ImpactPoint,
}

/// The key of a statistical sample: runs share it when their cases differ only in the impact
/// point (and their names), in the same contact conventions; the runs of one engine with one key
/// are tested as one sample against a published mean ± σ.
pub fn sample_key(case: &Case) -> String {
    group_key(case, Varying::ImpactPoint)
}

/// Runs that differ only in `varying` share a key. A sample's key (`ImpactPoint`) also holds the
/// contact conventions (contact options, wall mesh, k_t convention), so that runs in different
/// conventions are tested as separate samples.
fn group_key(case: &Case, varying: Varying) -> String {
    let g = &case.materials.grain;
    let point = if varying == Varying::ImpactPoint { String::new() } else { format!("{:?}", case.impact_point) };
    let mut parts = vec![
        case.bed.hash(),
        format!("{:e}", case.kn),
        format!("{:e}", case.gravity),
        point,
        format!("{:e}", case.impact_speed),
        reference::model_name(case).to_string(),
    ];
    use reference::Over::*;
    for (o, val) in [
        (Projectile, case.projectile.name.clone()),
        (MuS, format!("{}", g.mu_s)),
        (EpsN, format!("{}", g.eps_n)),
        (EpsT, format!("{}", g.eps_t)),
        (MuR, format!("{}", g.mu_r)),
        (MuT, format!("{}", g.mu_t)),
    ] {
        if varying != Varying::Parameter(o) {
            parts.push(val);
        }
    }
    if varying == Varying::ImpactPoint {
        parts.push(format!("{:?} {:?} {:?}", case.contact_options(), case.wall_mesh, case.kt_convention));
    }
    parts.join("|")
}

/// Ordering or trend over the runs of one group (runs that differ only in the ordered parameter).
fn ordering(ctx: &Ctx, runs: &[&RunData], ord: &Ordering, margin: f64) -> Option<Verdict> {
    let r = ctx.r;
    let unit = r.quantity.unit();
    let over = ord.over();
    let mut pts: Vec<(String, f64, f64, String)> = runs
        .iter()
        .filter_map(|x| {
            let (label, key) = over.value(&x.case);
            measure(x, r.quantity, r.at_time_s).ok().map(|m| (label, key, m, x.case.name.clone()))
        })
        .collect();
    let mut distinct: Vec<&String> = pts.iter().map(|p| &p.0).collect();
    distinct.sort();
    distinct.dedup();
    if distinct.len() < 2 {
        return None;
    }
    pts.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
    let mut v = ctx.verdict(pts.iter().map(|p| p.3.clone()).collect(), None, String::new());
    let listing =
        pts.iter().map(|p| format!("{} {}", p.0, fmt_num(p.2))).collect::<Vec<_>>().join(", ") + &unit_sp(unit);
    let over_key = over.key();
    match ord {
        Ordering::Maximum { expect, .. } => {
            let e = pts.iter().find(|p| p.0.eq_ignore_ascii_case(expect))?;
            let best_other = pts
                .iter()
                .filter(|p| !p.0.eq_ignore_ascii_case(expect))
                .max_by(|a, b| a.2.total_cmp(&b.2))
                .expect("two distinct values");
            let lead = e.2 - best_other.2;
            v.measured = Some(lead);
            v.measured_text =
                format!("{expect} {} vs best other {} {}", with_unit(e.2, unit), best_other.0, fmt_num(best_other.2));
            v.gap = Some(lead);
            v.within = lead >= -margin;
            if !v.within {
                v.excess = Some(-lead - margin);
            }
            add_detail(
                &mut v,
                &format!("lead of {expect} over the others: {}; runs: {listing}", with_unit(lead, unit)),
            );
        }
        Ordering::Increasing { .. } | Ordering::Decreasing { .. } => {
            let sign = if matches!(ord, Ordering::Increasing { .. }) { 1.0 } else { -1.0 };
            // Worst step against the trend, between consecutive values of the parameter.
            let worst = pts.windows(2).map(|w| sign * (w[1].2 - w[0].2)).fold(f64::INFINITY, f64::min);
            v.measured = Some(worst);
            v.measured_text = format!("worst step {} along {over_key}", with_unit(sign * worst, unit));
            v.gap = Some(worst);
            v.within = worst >= -margin;
            if !v.within {
                v.excess = Some(-worst - margin);
            }
            add_detail(&mut v, &format!("runs by {over_key}: {listing}"));
        }
        Ordering::NoEffect { .. } => {
            let lo = pts.iter().map(|p| p.2).fold(f64::INFINITY, f64::min);
            let hi = pts.iter().map(|p| p.2).fold(f64::NEG_INFINITY, f64::max);
            v.measured = Some(hi - lo);
            v.measured_text = format!("spread {} over {over_key}", with_unit(hi - lo, unit));
            v.gap = Some(hi - lo);
            v.within = hi - lo <= margin;
            if !v.within {
                v.excess = Some(hi - lo - margin);
            }
            add_detail(&mut v, &format!("runs by {over_key}: {listing}"));
        }
    }
    v.reference = None;
    Some(v)
}

/// Band check of a run's series against a recorded series.
fn band(ctx: &Ctx, run: &RunData, abs: f64, rel: f64) -> Option<Verdict> {
    let s = ctx.r.series.as_ref()?;
    let col = |row: &SeriesRow| if s.column == "depth_mm" { row.depth_mm } else { row.ejected_g };
    let ts: Vec<f64> = run.series.iter().map(|r| r.t_s).collect();
    let vs: Vec<f64> = run.series.iter().map(col).collect();
    let mut v = ctx.verdict(vec![run.case.name.clone()], None, String::new());
    let unit = ctx.r.quantity.unit();
    let mut worst = (f64::NEG_INFINITY, f64::NAN, 0.0);
    let mut compared = 0;
    for (t, rv) in s.t_s.iter().zip(&s.value) {
        let Some(x) = interpolate(&ts, &vs, *t) else { continue };
        compared += 1;
        let half = abs + rel * rv.abs();
        let over = (x - rv).abs() - half;
        if over > worst.0 {
            worst = (over, *t, x - rv);
        }
    }
    v.reference_text = format!("{} series, {} points", s.column, s.t_s.len());
    if compared == 0 {
        v.within = false;
        v.measured_text = "no overlap in time with the reference series".into();
        return Some(v);
    }
    v.measured = Some(worst.2);
    v.measured_text = format!("largest deviation {} at t = {:.4} s", with_unit(worst.2, unit), worst.1);
    v.gap = Some(worst.2);
    v.within = worst.0 <= 0.0;
    if !v.within {
        v.excess = Some(worst.0);
    }
    add_detail(&mut v, &format!("{compared} of {} reference points inside the run's time span", s.t_s.len()));
    Some(v)
}

/// Signed distance of `x` outside [`lo`, `hi`]: negative below, positive above, 0 inside.
fn gap_outside(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        x - lo
    } else if x > hi {
        x - hi
    } else {
        0.0
    }
}

/// The conventions `engine` applies to `case`, or `None` for an engine ejecta does not know (a
/// user's lab record).
fn conventions(engine: &str, case: &Case) -> Option<crate::case::Conventions> {
    crate::case::Engine::from_name(engine).map(|e| e.conventions(case))
}

/// How `engine` and `other` differ in tensile clipping on `case`, in words, or `None` if they
/// clip alike or either engine is unknown.
fn clipping_difference(other: &str, engine: &str, case: &Case) -> Option<String> {
    let (a, b) = (conventions(engine, case)?.clip, conventions(other, case)?.clip);
    let on = |c: bool| if c { "on" } else { "off" };
    (a != b).then(|| format!("tensile clipping: {engine} {}, {other} {}", on(a), on(b)))
}

/// How the conventions of `engine`'s run of `case` differ from those `other` applies to the same
/// case, or `None` if they match or either engine is unknown.
fn convention_difference(other: &str, engine: &str, case: &Case) -> Option<String> {
    let (a, b) = (conventions(engine, case)?, conventions(other, case)?);
    let mut d = Vec::new();
    if a.slip != b.slip {
        d.push(format!("slip rule: {engine} {:?}, {other} {:?}", a.slip, b.slip).to_lowercase());
    }
    if a.frame != b.frame {
        d.push(format!("spring frame: {engine} {:?}, {other} {:?}", a.frame, b.frame).to_lowercase());
    }
    d.extend(clipping_difference(other, engine, case));
    if a.walls != b.walls {
        d.push(format!("walls: {engine} {:?}, {other} {:?}", a.walls, b.walls).to_lowercase());
    }
    if a.kt != b.kt {
        d.push(format!("tangential stiffness: {engine} {:?}, {other} {:?}", a.kt, b.kt).to_lowercase());
    }
    (!d.is_empty()).then(|| d.join("; "))
}

/// The note of a comparison between engines whose conventions differ by `diff`.
fn convention_note(diff: &str) -> String {
    format!(
        "conventions differ ({diff}): a model difference, not a code disagreement; switch the native case to the other code's convention to compare the codes"
    )
}

/// The runs an entry describes, with their fit. Cross-code entries compare against runs of other
/// engines; when the entry records a case hash, only runs of that exact case count.
fn candidates<'a>(r: &Reference, runs: &'a [RunData]) -> Vec<(&'a RunData, Fit, Option<String>)> {
    let mut out = Vec::new();
    for run in runs {
        if r.kind == Kind::CrossCode && r.engine.as_deref() == Some(run.engine.as_str()) {
            continue;
        }
        let fit = r.setup.fit(&run.case);
        if fit == Fit::None {
            continue;
        }
        let mut note = None;
        if let Some(h) = &r.case_hash
            && *h != run.result.provenance.case_hash
        {
            note = Some(format!(
                "recorded for case hash {}…, this run's case hashes to {}… (stale record: re-record it)",
                &h[..h.len().min(12)],
                &run.result.provenance.case_hash[..run.result.provenance.case_hash.len().min(12)]
            ));
        }
        if let Some(h) = &r.bed_content_hash
            && *h != run.result.provenance.bed_content_hash
        {
            note = Some("recorded on another bed file than this run's".into());
        }
        if r.kind == Kind::CrossCode
            && note.is_none()
            && let Some(other) = r.engine.as_deref()
            && let Some(diff) = convention_difference(other, &run.engine, &run.case)
        {
            note = Some(convention_note(&diff));
        }
        out.push((run, fit, note));
    }
    out
}

fn evaluate_check(r: &Reference, c: &Check, runs: &[RunData], out: &mut Vec<Verdict>) -> (usize, usize) {
    let cands = candidates(r, runs);
    let mut n = (0, 0);
    let mut engines: Vec<&str> = cands.iter().map(|x| x.0.engine.as_str()).collect();
    engines.sort();
    engines.dedup();
    for fit in [Fit::Exact, Fit::Analogue] {
        if fit == Fit::Analogue && c.analogues == Analogues::Skip {
            continue;
        }
        for engine in &engines {
            let sel: Vec<&(&RunData, Fit, Option<String>)> =
                cands.iter().filter(|x| x.1 == fit && x.0.engine == *engine).collect();
            if sel.is_empty() {
                continue;
            }
            let ctx = Ctx { r, c, fit, engine };
            let mut made: Vec<Verdict> = Vec::new();
            match (&c.tolerance, &r.ordering) {
                (Tolerance::Ordering { margin }, Some(ord)) => {
                    let mut groups: BTreeMap<String, Vec<&RunData>> = BTreeMap::new();
                    for x in &sel {
                        groups.entry(group_key(&x.0.case, Varying::Parameter(ord.over()))).or_default().push(x.0);
                    }
                    for g in groups.values() {
                        made.extend(ordering(&ctx, g, ord, *margin));
                    }
                }
                (Tolerance::Ordering { .. }, None) => {}
                (Tolerance::Statistical { alpha }, _) if r.value.is_some() => {
                    // One sample per set-up: runs that differ only in the impact point.
                    let mut samples: BTreeMap<String, Vec<&RunData>> = BTreeMap::new();
                    for x in &sel {
                        samples.entry(sample_key(&x.0.case)).or_default().push(x.0);
                    }
                    for sample in samples.values() {
                        made.push(statistical(&ctx, sample, *alpha));
                    }
                }
                (Tolerance::Band { abs, rel }, _) => {
                    for x in &sel {
                        made.extend(band(&ctx, x.0, *abs, *rel).map(|mut v| {
                            if let Some(note) = &x.2 {
                                v.gated = false;
                                add_detail(&mut v, note);
                            }
                            v
                        }));
                    }
                }
                (t, _) if r.value.is_some() || r.range.is_some() => {
                    for x in &sel {
                        let mut v = scalar(&ctx, x.0, t);
                        if let Some(note) = &x.2 {
                            v.gated = false;
                            add_detail(&mut v, note);
                        }
                        made.push(v);
                    }
                }
                _ => {}
            }
            if fit == Fit::Exact {
                n.0 += made.len();
            } else {
                n.1 += made.len();
            }
            out.extend(made);
        }
    }
    n
}

fn invariant(inv: &Invariant, run: &RunData) -> Verdict {
    let r = &run.result;
    let mut v = Verdict {
        name: format!("{} / {} [{}]", inv.id, run.case.name, run.engine),
        check: inv.id.clone(),
        category: Category::Invariant,
        engine: run.engine.clone(),
        cases: vec![run.case.name.clone()],
        quantity: String::new(),
        unit: "1".into(),
        measured: None,
        measured_text: String::new(),
        reference: None,
        reference_text: String::new(),
        reference_id: String::new(),
        source: "physics / sanity bound (reference/tolerances.toml)".into(),
        gap: None,
        tolerance: String::new(),
        statistical: false,
        within: true,
        gated: inv.gate,
        fit: Fit::None,
        excess: None,
        detail: String::new(),
        reason: inv.reason.clone(),
    };
    let bound = |v: &mut Verdict, x: f64, lo: f64, hi: f64, unit: &str| {
        v.unit = unit.into();
        v.measured = Some(x);
        v.measured_text = with_unit(x, unit);
        let gap = gap_outside(x, lo, hi);
        v.gap = x.is_finite().then_some(gap);
        v.within = gap == 0.0 && x.is_finite();
        if !v.within {
            v.excess = Some(if x.is_finite() { gap.abs() } else { f64::INFINITY });
        }
    };
    match &inv.kind {
        InvariantKind::StatusOk => {
            v.quantity = "run status".into();
            v.measured_text =
                format!("{:?}{}", r.status, r.failure.as_ref().map(|f| format!(" ({f})")).unwrap_or_default());
            v.reference_text = "Ok".into();
            v.tolerance = "exact".into();
            v.within = r.status == Status::Ok;
        }
        InvariantKind::FateDecided => {
            v.quantity = "stop reason".into();
            v.measured_text = format!("{} at t = {:.4} s", r.stop_reason, r.sim_time_s);
            v.reference_text = format!("fate_decided before run.max_time = {} s", run.case.run.max_time);
            v.tolerance = "exact".into();
            v.within = r.stop_reason == "fate_decided";
        }
        InvariantKind::EjectedSettled { window, max_change } => {
            let t_end = run.series.last().map_or(0.0, |s| s.t_s);
            let t0 = t_end * (1.0 - window);
            let tail: Vec<f64> = run.series.iter().filter(|s| s.t_s >= t0).map(|s| s.ejected_g).collect();
            let lo = tail.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = tail.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            let change = if tail.is_empty() { f64::NAN } else { hi - lo };
            let allowed = max_change * r.ejected_mass_g.abs();
            v.quantity = "drift of the ejected mass at the end".into();
            v.reference_text = format!(
                "≤ {}% of {} g over the last {} ms",
                max_change * 100.0,
                fmt_num(r.ejected_mass_g),
                fmt_num((t_end - t0) * 1e3)
            );
            v.tolerance = format!("≤ {} g", fmt_num(allowed));
            bound(&mut v, change, f64::NEG_INFINITY, allowed, "g");
            add_detail(&mut v, &format!("ejected mass between {} and {} g in that window", fmt_num(lo), fmt_num(hi)));
        }
        InvariantKind::DepthOrder => {
            v.quantity = "final depth / maximum depth".into();
            let (f, m) = (r.penetration_depth_mm_final, r.penetration_depth_mm_max);
            v.unit = "mm".into();
            v.measured = Some(f);
            v.measured_text = format!("final {} mm, max {} mm", fmt_num(f), fmt_num(m));
            v.reference_text = "0 < final ≤ max".into();
            v.tolerance = "exact".into();
            v.within = f > 0.0 && f <= m + 1e-9;
            if !v.within {
                v.excess = Some(if f <= 0.0 { -f } else { f - m });
            }
        }
        InvariantKind::PackingRange { min, max } => {
            v.quantity = "packing fraction (core)".into();
            v.reference_text = format!("{min}–{max}");
            v.tolerance = "inside range".into();
            bound(&mut v, r.packing_fraction_core, *min, *max, "1");
            add_detail(&mut v, &format!("global {}", fmt_num(r.packing_fraction_global)));
        }
        InvariantKind::OverlapDesign { factor } => {
            let c = &run.case;
            let design = c.impact_speed * (c.bed.grain_mass / c.kn).sqrt() / (c.bed.grain_diameter / 2.0) * 100.0;
            v.quantity = "largest overlap".into();
            v.reference = Some(design);
            v.reference_text =
                format!("{factor} × v√(m/k_n)/R = {factor} × {} % (k_n = {:e} N/m)", fmt_num(design), c.kn);
            v.tolerance = format!("≤ {} %", fmt_num(factor * design));
            bound(&mut v, r.max_overlap_percent, f64::NEG_INFINITY, factor * design, "%");
            add_detail(&mut v, &format!("{} contact-steps above 3 %", r.overlaps_above_3_percent));
        }
        InvariantKind::MaxOverlap { percent } => {
            v.quantity = "largest overlap".into();
            v.reference_text = format!("≤ {percent} % of the smaller radius");
            v.tolerance = format!("≤ {percent} %");
            bound(&mut v, r.max_overlap_percent, f64::NEG_INFINITY, *percent, "%");
        }
        InvariantKind::EnergyBudget { margin } => {
            let c = &run.case;
            let m = c.projectile.mass;
            let g = c.gravity;
            let e_proj = 0.5 * m * c.impact_speed * c.impact_speed;
            let d_max = r.penetration_depth_mm_max.max(0.0) * 1e-3 + c.start_gap;
            let ej_max = run.series.iter().map(|s| s.ejected_g).fold(r.ejected_mass_g, f64::max) * 1e-3;
            let budget = (e_proj + m * g * d_max + ej_max * g * c.bed.container_height) * (1.0 + margin);
            let ke = run.series.iter().map(|s| s.kinetic_j).fold(0.0, f64::max);
            v.quantity = "largest grain kinetic energy".into();
            v.reference = Some(budget);
            v.reference_text = format!(
                "≤ {} J = (½Mv² {} J + M g d_max + m_ej g H) × {}",
                fmt_num(budget),
                fmt_num(e_proj),
                1.0 + margin
            );
            v.tolerance = format!("margin {}%", margin * 100.0);
            bound(&mut v, ke, f64::NEG_INFINITY, budget, "J");
            add_detail(&mut v, &format!("{:.1} % of the budget", 100.0 * ke / budget));
        }
        InvariantKind::EjectedBounds { min_g } => {
            let bed_g = r.n_grains as f64 * run.case.bed.grain_mass * 1e3;
            v.quantity = "ejected mass".into();
            v.reference_text = format!("{min_g} g ≤ m ≤ bed mass {} g", fmt_num(bed_g));
            v.tolerance = "inside range".into();
            bound(&mut v, r.ejected_mass_g, *min_g, bed_g, "g");
        }
    }
    if !v.within && v.excess.is_none() && v.tolerance == "exact" {
        add_detail(&mut v, "exact condition not met");
    }
    v
}

/// Every verdict for `runs` under `tol` against `refs`.
pub fn evaluate(runs: &[RunData], refs: &ReferenceSet, tol: &ToleranceFile) -> Evaluation {
    let mut ev = Evaluation::default();
    for inv in &tol.invariants {
        for run in runs {
            ev.verdicts.push(invariant(inv, run));
        }
    }
    for r in refs.entries() {
        if r.quantity == Quantity::RealisedRestitution {
            // Compared with the native calibration, not with a run: see `restitution::verdicts`.
            continue;
        }
        let checks: Vec<&Check> = tol.checks.iter().filter(|c| c.selects(r)).collect();
        let mut n = (0, 0);
        for c in &checks {
            let k = evaluate_check(r, c, runs, &mut ev.verdicts);
            n = (n.0 + k.0, n.1 + k.1);
        }
        let any_fit = runs.iter().any(|x| r.setup.fit(&x.case) != Fit::None);
        let status = if checks.is_empty() {
            if r.ordering.is_none() && r.value.is_none() && r.range.is_none() {
                "statement only: not machine-checked".to_string()
            } else {
                "no tolerance in the tolerance file: not compared".to_string()
            }
        } else if n.0 > 0 {
            format!("compared like for like ({} verdicts)", n.0)
        } else if n.1 > 0 {
            format!("only analogues in this suite ({} informational verdicts)", n.1)
        } else if any_fit {
            "matching runs in this suite, but not enough for this check (e.g. one value of the ordered parameter)"
                .to_string()
        } else {
            "not covered by this suite (no matching run)".to_string()
        };
        ev.coverage.push(Coverage { reference: r.id.clone(), kind: r.kind, verdicts: n, status });
    }
    ev
}

/// Cross-code reference entries from finished runs of engines other than `native`: ejected mass,
/// final and maximum depth (the final-depth entry carries the depth series, thinned to at most
/// `max_points`, for band checks) and packing fraction, each with the engine, its version, the
/// case hash and the bed content hash. Written with [`record_file`] they become
/// `reference/cross-code/*.toml`.
pub fn records_from_runs(runs: &[RunData], max_points: usize) -> Vec<Reference> {
    let mut out = Vec::new();
    for run in runs.iter().filter(|r| r.engine != "native" && r.result.status == Status::Ok) {
        let p = &run.result.provenance;
        let base = |q: Quantity, v: f64| Reference {
            engine_version: Some(p.engine_version.clone()),
            case_hash: Some(p.case_hash.clone()),
            bed_content_hash: Some(p.bed_content_hash.clone()),
            note: format!("recorded {} by ejecta {} ({})", p.started_utc, p.ejecta_version, p.git_rev),
            ..Reference::cross_code(
                format!("xcode.{}.{}.{}", run.engine, run.case.name, q.key()),
                q,
                format!("ejecta validate: {} run of {} ({})", run.engine, run.case.name, p.command),
                &run.case.name,
                v,
                &run.engine,
            )
        };
        let r = &run.result;
        out.push(base(Quantity::EjectedMass, r.ejected_mass_g));
        let mut d = base(Quantity::PenetrationDepthFinal, r.penetration_depth_mm_final);
        let stride = run.series.len().div_ceil(max_points.max(2)).max(1);
        let rows: Vec<&SeriesRow> = run.series.iter().step_by(stride).collect();
        if rows.len() >= 2 {
            d.series = Some(reference::Series {
                column: "depth_mm".into(),
                t_s: rows.iter().map(|s| s.t_s).collect(),
                value: rows.iter().map(|s| s.depth_mm).collect(),
            });
        }
        out.push(d);
        out.push(base(Quantity::PenetrationDepthMax, r.penetration_depth_mm_max));
        out.push(base(Quantity::PackingFraction, r.packing_fraction_global));
    }
    out
}

/// A reference file holding `refs` (cross-code records), as TOML text.
pub fn record_file(name: &str, title: &str, refs: Vec<Reference>) -> String {
    let f = reference::ReferenceFile {
        version: 1,
        name: name.into(),
        title: title.into(),
        notes: "Written by `ejecta validate --record-cross-code`; regenerate rather than edit.".into(),
        setup: reference::Setup::default(),
        references: refs,
    };
    toml::to_string(&f).expect("reference file serialises")
}

#[cfg(test)]
mod tests {
    use super::{RunData, convention_difference, evaluate};
    use crate::case::{Case, KtConvention, WallMesh};
    use crate::compare::reference::{ReferenceSet, parse_reference_file};
    use crate::compare::tolerance::parse_tolerances;
    use crate::engine::{ContactOptions, SlipRule, SpringFrame};
    use crate::rundir::{Provenance, Status, failed_result};
    use std::path::Path;

    fn case(options: ContactOptions, wall_mesh: WallMesh, kt_convention: KtConvention) -> Case {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let c = Case::from_file(&root.join("cases/ci/cone90-ps2.toml")).unwrap();
        Case { options, wall_mesh, kt_convention, spring_frame: options.spring_frame, ..c }
    }

    #[test]
    fn conventions_of_native_runs_are_compared_with_the_mesh_codes_fixed_ones() {
        let pkdgrav = ContactOptions::default();
        let truncate = ContactOptions { slip_rule: SlipRule::Truncate, ..ContactOptions::default() };
        let projected = ContactOptions { spring_frame: SpringFrame::Project, ..truncate };
        let clipped = ContactOptions { clip_tensile: true, ..truncate };
        let clipped_projected = ContactOptions { clip_tensile: true, ..projected };
        let (facets, exact) = (WallMesh::Facets, WallMesh::Exact);
        let (ratio, yade) = (KtConvention::Ratio, KtConvention::Yade);
        let diff = |other: &str, engine: &str, c: Case| convention_difference(other, engine, &c);
        assert_eq!(
            diff("liggghts", "native", case(pkdgrav, facets, ratio)).unwrap(),
            "slip rule: native pkdgrav, liggghts truncate; spring frame: native pkdgrav, liggghts project"
        );
        assert_eq!(
            diff("liggghts", "native", case(truncate, facets, ratio)).unwrap(),
            "spring frame: native pkdgrav, liggghts project"
        );
        assert_eq!(diff("liggghts", "native", case(projected, facets, ratio)), None, "LIGGGHTS clips as the case says");
        assert_eq!(diff("liggghts", "native", case(clipped_projected, facets, ratio)), None);
        assert_eq!(
            diff("yade", "native", case(truncate, facets, yade)).unwrap(),
            "tensile clipping: native off, yade on"
        );
        assert_eq!(diff("yade", "native", case(clipped, facets, yade)), None, "YADE turns the spring as pkdgrav does");
        assert_eq!(
            diff("yade", "native", case(clipped_projected, facets, yade)).unwrap(),
            "spring frame: native project, yade pkdgrav"
        );
        assert_eq!(
            diff("yade", "native", case(clipped, facets, ratio)).unwrap(),
            "tangential stiffness: native ratio, yade yade"
        );
        assert_eq!(
            diff("liggghts", "native", case(clipped_projected, facets, yade)).unwrap(),
            "tangential stiffness: native yade, liggghts ratio"
        );
        let mesh_codes = diff("yade", "liggghts", case(pkdgrav, facets, ratio)).unwrap();
        assert!(
            mesh_codes.contains("tensile clipping")
                && mesh_codes.contains("tangential stiffness")
                && mesh_codes.contains("spring frame"),
            "{mesh_codes}"
        );
        assert_eq!(
            diff("yade", "liggghts", case(clipped, exact, ratio)).unwrap(),
            "spring frame: liggghts project, yade pkdgrav; tangential stiffness: liggghts ratio, yade yade",
            "both mesh codes use facets; their frames and k_t always differ"
        );
        assert_eq!(diff("my-lab", "native", case(pkdgrav, exact, ratio)), None, "unknown engines are not judged");
        assert_eq!(
            diff("liggghts", "native", case(clipped_projected, exact, ratio)).unwrap(),
            "walls: native exact, liggghts facets"
        );
    }

    /// A finished native run of `case` that ejected `mass` g.
    fn finished(case: Case, mass: f64) -> RunData {
        let provenance =
            Provenance { engine: "native".into(), case_hash: case.hash(), threads: 1, ..Default::default() };
        let mut result = failed_result(&case, "", provenance, 0.0);
        (result.status, result.failure, result.ejected_mass_g) = (Status::Ok, None, mass);
        RunData { case, engine: "native".into(), result, series: Vec::new(), dir: "run".into(), reused: false }
    }

    /// Runs in two contact conventions (tensile clipping off and on), each at two impact points,
    /// against one published mean ± σ: two samples of two runs, not one of four.
    #[test]
    fn a_statistical_sample_holds_only_runs_that_differ_in_the_impact_point() {
        let clipped = ContactOptions { clip_tensile: true, ..ContactOptions::default() };
        let mut runs = Vec::new();
        for (options, label) in [(ContactOptions::default(), "pkdgrav"), (clipped, "clipped")] {
            for k in 0..2 {
                let base = case(options, WallMesh::Exact, KtConvention::Ratio);
                let c = Case { name: format!("{label}-p{k}"), impact_point: [0.001 * k as f64, 0.0], ..base };
                runs.push(finished(c, 50.0 + k as f64));
            }
        }
        let refs = parse_reference_file(
            "version = 1\nname = \"lab\"\ntitle = \"a scatter\"\n\n[[reference]]\nid = \"lab.mass\"\n\
             quantity = \"ejected_mass\"\nunit = \"g\"\nkind = \"experiment\"\nsource = \"test\"\nvalue = 50.0\n\
             uncertainty = { sigma = 2.0, n = 9, meaning = \"1σ over 9 impacts\" }\n\
             setup = { projectile = \"cone90\", material = \"PS2\" }\n",
            Path::new("lab.toml"),
        )
        .unwrap();
        let refs = ReferenceSet { files: vec![refs], ..ReferenceSet::default() };
        let tol = parse_tolerances(
            "version = 1\n\n[[check]]\nid = \"lab.scatter\"\nreferences = [\"lab.*\"]\n\
             tolerance = { type = \"statistical\", alpha = 0.05 }\ngate = false\nreason = \"a test\"\n",
            Path::new("tol.toml"),
        )
        .unwrap();
        let ev = evaluate(&runs, &refs, &tol);
        let mut samples: Vec<Vec<String>> =
            ev.verdicts.iter().filter(|v| v.check == "lab.scatter").map(|v| v.cases.clone()).collect();
        samples.sort();
        assert_eq!(samples, [["clipped-p0", "clipped-p1"], ["pkdgrav-p0", "pkdgrav-p1"]], "one sample per convention");
        assert!(ev.verdicts.iter().filter(|v| v.check == "lab.scatter").all(|v| v.statistical));
    }
}
