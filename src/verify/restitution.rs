//! Head-on restitution, contact duration and peak overlap of the linear spring–dashpot.
//!
//! Source: S12 §2.6 Eq. 15 and the closed forms of docs/model.md §3 (damped oscillator without tensile
//! clipping): ε = exp(−α π/ω₁), τ = sqrt(μ/k_n) sqrt(π² + ln² ε), peak overlap
//! x_max = (v/ω₁) e^{−α t*} sin(ω₁ t*). Time step h = τ/50 (S12 Eq. 39).
//!
//! Tolerances: ε_n within 0.5 %, τ within 1 %, x_max within 1 %. The contact begins
//! half a step after a sample, so the measurement is not at a phase where the jump of the dashpot
//! force at separation lands on a sample (with h = τ/50 and ε = 0.2 such phases give errors of up
//! to 6 %; see the phase scan row).

use super::harness::{ContactTrace, Scenario};
use super::{Check, Row, Tolerance};
use crate::engine::PairMaterial;
use crate::model::Oscillator;
use glam::DVec3;

const SOURCE: &str = "S12 Eq. 15 / docs/model.md §3 closed forms";
/// Paper grain: 5 mm glass bead, 0.163 g, k_n = 1.37e7 N/m (S14; docs/model.md §7.1).
const RADIUS: f64 = 2.5e-3;
const MASS: f64 = 0.163e-3;
const KN: f64 = 1.37e7;
const EPS: [f64; 5] = [0.2, 0.5, 0.8, 0.95, 1.0];

pub(super) const CHECK_PP: Check = Check {
    name: "restitution/pp",
    summary: "head-on particle–particle: ε_n, duration, peak overlap",
    run: || EPS.iter().flat_map(|&e| measure(e, false, 0.5)).collect(),
};

pub(super) const CHECK_PLANE: Check = Check {
    name: "restitution/plane",
    summary: "head-on particle–plane: ε_n, duration, peak overlap",
    run: || EPS.iter().flat_map(|&e| measure(e, true, 0.5)).collect(),
};

fn material(eps: f64) -> PairMaterial {
    PairMaterial { kn: KN, kt: 2.0 / 7.0 * KN, eps_n: eps, eps_t: 1.0, mu_s: 0.0, mu_r: 0.0, mu_t: 0.0 }
}

/// Measured (ε, τ, x_max) for a head-on impact at 1 m/s; `phase` ∈ (0, 1] is the fraction of a
/// step between the last sample before contact and the contact instant.
pub fn measured(eps: f64, plane: bool, phase: f64) -> (f64, f64, f64, Oscillator) {
    let mu = if plane { MASS } else { MASS / 2.0 };
    let osc = Oscillator::from_restitution(KN, mu, eps);
    let h = osc.duration() / 50.0;
    let v = 1.0;
    let steps_to_contact = 10.0 + (1.0 - phase);
    let gap = v * h * steps_to_contact;
    let mut w = if plane {
        Scenario::new(material(eps), h)
            .plane(DVec3::ZERO, DVec3::Z)
            .sphere(DVec3::new(0.0, 0.0, RADIUS + gap), DVec3::new(0.0, 0.0, -v), RADIUS, MASS)
            .build()
    } else {
        Scenario::new(material(eps), h)
            .sphere(DVec3::new(-RADIUS - gap / 2.0, 0.0, 0.0), DVec3::new(v / 2.0, 0.0, 0.0), RADIUS, MASS)
            .sphere(DVec3::new(RADIUS + gap / 2.0, 0.0, 0.0), DVec3::new(-v / 2.0, 0.0, 0.0), RADIUS, MASS)
            .build()
    };
    let overlap = |w: &crate::engine::World| {
        let p = &w.particles;
        if plane { RADIUS - p.pos[0].z } else { 2.0 * RADIUS - p.pos[0].distance(p.pos[1]) }
    };
    let mut trace = ContactTrace::default();
    trace.push(0.0, overlap(&w));
    for _ in 0..200 {
        w.step().expect("two-body contact does not diverge");
        trace.push(w.time, overlap(&w));
    }
    let p = &w.particles;
    let v_out = if plane {
        p.vel[0].z
    } else {
        let (a, b) = if p.pos[0].x < p.pos[1].x { (0, 1) } else { (1, 0) };
        p.vel[b].x - p.vel[a].x
    };
    let (t0, t1) = trace.start_end().unwrap_or((0.0, 0.0));
    (v_out / v, t1 - t0, trace.peak(), osc)
}

fn measure(eps: f64, plane: bool, phase: f64) -> Vec<Row> {
    let kind = if plane { "plane" } else { "pp" };
    let (e, tau, xmax, osc) = measured(eps, plane, phase);
    let base = format!("restitution/{kind}/eps={eps:.2}");
    let mut rows = vec![
        Row::new(format!("{base}/eps_n"), "1", eps, e, Tolerance::Relative(0.005), SOURCE),
        Row::new(format!("{base}/duration"), "s", osc.duration(), tau, Tolerance::Relative(0.01), SOURCE),
        Row::new(format!("{base}/peak_overlap"), "m", osc.peak_overlap(1.0), xmax, Tolerance::Relative(0.01), SOURCE),
    ];
    if eps == 0.2 {
        // Worst phase over a scan of 40 contact phases: reported, not gated.
        let worst = (1..=40)
            .map(|k| measured(eps, plane, k as f64 / 40.0).0)
            .max_by(|a, b| (a - eps).abs().total_cmp(&(b - eps).abs()))
            .unwrap_or(eps);
        rows.push(Row::new(format!("{base}/eps_n_worst_phase"), "1", eps, worst, Tolerance::Info, SOURCE));
    }
    rows
}

#[cfg(test)]
mod tests {
    #[test]
    fn restitution_pp_passes() {
        super::super::assert_check(&super::CHECK_PP);
    }
    #[test]
    fn restitution_plane_passes() {
        super::super::assert_check(&super::CHECK_PLANE);
    }
}
