//! Chung & Ooi (2011) DEM benchmark tests 1–4 and 6–8 (Granular Matter 13:643; docs/model.md §12), with
//! expectations for the linear spring–dashpot of S12 instead of the Hertz–Mindlin curves of the
//! paper.
//!
//! Stiffness: k_n from the project's stiffness utility ([`stiffness_utility`], pkdgrav's
//! `demparams`) for the sphere's mass and radius, the test's relative normal speed (test 4: the
//! impact speed 3.9 m/s) and a largest overlap of f = 1 % of the radius; k_t = (2/7) k_n; h = the
//! utility's time step π sqrt(0.5 m/k_n)/50. With k_n ∝ m every normalised result of the linear
//! model is independent of density, so the second C&O material of tests 4 and 6–8 (Al alloy,
//! nylon, copper) would repeat the same numbers; tests 1–3 still run both materials. Every impact
//! starts 10.5 steps of free flight before contact, so contact begins half-way through a step.
//!
//! **Tests 1, 2** (elastic, ε_n = 1): contact duration π sqrt(m*/k_n), peak force v sqrt(m* k_n),
//! rebound speed = impact speed; m* = m/2 (two spheres, ±10 m/s, R = 10 mm) or m (plane, 0.2 m/s,
//! R = 0.1 m). Tolerances 1 %, 1 %, 0.5 %.
//!
//! **Test 3**: sphere on a plane at 3.9 m/s, R = 2.5 mm, input COR 0.2…1.0 (0 is not allowed for
//! grains): output COR = input (S12 Eq. 15, exact without tensile clipping) within 0.5 %. Here
//! h = τ_c/50 of the damped contact (S12 Eq. 39) so that the contact, which begins half-way
//! through a step, also ends half-way through one: with an arbitrary end phase the dashpot force
//! jumping to zero at separation costs an O(h) error of up to 2αh (6 % at ε = 0.2, h = τ/50; see
//! the phase scan of restitution.rs).
//!
//! **Test 4**: |v| = 3.9 m/s at θ = 5°…85° from the normal, R = 2.5 mm, μ_s = 0.092, ε_n = 0.98,
//! ε_t = 1, Al oxide.
//! * `truncate` (true Coulomb sliding, [`SlipRule::Truncate`]): rigid-body impulse theory in the
//!   gross-sliding regime tan θ > (7/2) μ (1 + ε_n): the friction impulse is μ times the normal
//!   one, v'_t = v_t − μ(1+ε_n)v_n, ω' = (5/(2R)) μ(1+ε_n)v_n. Two soft-contact terms are added
//!   exactly by quadrature of the closed-form damped normal oscillator: the cap is μ|F_N|, so the
//!   friction impulse is μ∫|F_N|dt (pkdgrav does not clip the tensile dashpot force at the end of
//!   the contact; for ε_n = 0.98 this adds 1e-4), and the torque lever is the centre–contact
//!   distance R − x, so ω' = (5/(2 m R²)) μ∫(R − x)|F_N|dt (−(π/4) x_max/R ≈ −0.6 % at 35°).
//!   Tolerance 0.5 % on Δv_t = v_t − v'_t and on ω' (measured ≲ 1e-4). Below the threshold the
//!   rows are informative: rigid theory predicts rolling at exit (Δv_t = (2/7)v_t, ω' = v'_t/R), but
//!   the tangential spring's compliance changes the outcome (as in C&O's Fig. for Hertz–Mindlin).
//! * `pkdgrav` (the default [`SlipRule::Pkdgrav`], ε_t = 1): the spring is reset on slip and the
//!   slip step has zero force, so the friction force is a sawtooth: Δ, 2Δ, … nΔ, 0 with
//!   Δ = k_t |u_t| h and n = ⌊μ|F_N|/Δ⌋, of mean (Δ/2)⌊μ|F_N|/Δ⌋ (≈ half the Coulomb force for
//!   n ≫ 1, zero when Δ > μ|F_N|, i.e. at grazing incidence every step slips and the impact is
//!   frictionless). Expected Δv_t = ∫(Δ/2)⌊μ|F_N|/Δ⌋dt/m along the closed-form normal contact,
//!   with the slip speed integrated alongside. The model ignores the change of the cap within one
//!   tooth, which the measurements show costs ≈ 3 %; gated at 5 %. The ratio to the Coulomb
//!   impulse is reported (Info; 0.47 at 35°, 0.27 at 75°, 0 at 85°).
//! * `stick` (μ_s = 10⁶): S12 Eq. 35 — with k_t = (2/7)k_n the tangential and normal frequencies
//!   are equal and the contact-point velocity reverses, v'_c = −v_c. Two first-order terms are
//!   derived and included: (i) the contact point moves as the overlap grows, u_c = v − (R − x)ω,
//!   so u̇_c gains ẋω; first-order perturbation of the tangential oscillator S̈ + ω²S = ẋΩ +
//!   (10/7)(x/R)ω²S over the half period gives v'_c = −v_c (1 + (5π/14) x_max/R); (ii) the engine
//!   increments S with the predicted velocity v_n + h a_n (S12 §2, docs/model.md §2), which makes the
//!   tangential spring's update non-symplectic: the one-step matrix has determinant
//!   1 − (ωh)²/2 + (ωh)⁴/4, i.e. the amplitude decays by exp(−π ω h/4) over the contact (3.4 % at
//!   the utility's h). Expected v'_c/v_c = −(1 + (5π/14) x_max/R) exp(−π ω h/4), tolerance 0.25 %.
//!
//! **Tests 6–8** (constant normal velocity 0.2 m/s, R = 0.1 m, μ = 0.4, ε_n = 0.5, ε_t = 1,
//! varying spin; Truncate rule). Rigid-body algebra for bodies 1, 2 (2 = ∞ for the plane), unit
//! normal n̂ from 1 to 2, relative approach speed v = (v₁ − v₂)·n̂, slip of 1's contact point over
//! 2's s = [v₁ + ω₁×R₁n̂ − v₂ − ω₂×(−R₂n̂)]_t with direction ŝ: the normal impulse on 1 is
//! −J_n n̂, J_n = (1+e) m* v, m* = m₁m₂/(m₁+m₂); in gross slip the friction impulse on 1 is
//! −μJ_n ŝ and on 2 +μJ_n ŝ, so Δv₁ = −μJ_n ŝ/m₁, Δω₁ = R₁n̂×(−μJ_n ŝ)/I₁, Δω₂ = (−R₂n̂)×(μJ_n ŝ)/I₂,
//! and the slip changes by −μJ_n(1/m₁ + 1/m₂ + R₁²/I₁ + R₂²/I₂) = −(7/2)μJ_n/m* (I = (2/5)mR²).
//! Gross slip throughout iff χ = (7/2)μ(1+e)v/|s| < 1, and then β = −s'/s = −1 + χ (C&O's
//! diagnostic; reported as Info). For ε_n = 0.5 the soft contact departs from this by up to 6.7 %:
//! the cap μ|F_N| includes the tensile dashpot phase (∫|F_N|dt = 1.067 J_n), the spring needs time
//! to catch up with the cap's jump μC_n v at first touch and after the cap passes through zero.
//! The gated expectation is therefore the same impulse algebra with the friction impulse and the
//! levers (engine's l_p, l_n of S12 Eqs. 9–10) of the continuous-time contact: the closed-form
//! normal oscillator and the Truncate spring Ṡ = u, |k_t S| ≤ μ|F_N|, integrated along ŝ with
//! 20 000 steps. Tolerance 1 % on Δv₁·ŝ, Δω₁ and Δω₂, with h = the utility's step / 4 (200 steps
//! per π sqrt(0.5 m/k_n)): the cap at separation is the tensile dashpot's μC_n|ẋ|, so resolving
//! the contact's end to a step costs an O(h) friction-impulse error of up to
//! 2ξω₀h·e/((1+e)κ), κ = ∫|F_N|dt/J_n (0.85 % for two spheres at the utility's step; measured up
//! to 1.2 % there, ≤ 0.5 % at h/4). About 0.2 % of the remainder for two spheres is physical: the
//! line of centres turns during the contact as the spheres slide past each other, which the
//! fixed-normal reference leaves out. Test 6: sphere on a plane with v_t = 0 and spin −v_c/R; test 7: two identical spheres
//! at ±0.2 m/s with equal spins ω ẑ (the surfaces rub at 2Rω; by symmetry Δv₂ = −Δv₁); test 8:
//! R₁ = 0.1 m at 0.2 m/s with spin ω ẑ onto a resting sphere R₂ = 2R₁ of the same density
//! (pysph's version uses 5R₁ and a quasi-rigid partner; 2R₁ keeps the partner's response visible).

use super::harness::{ContactTrace, Scenario, index_of};
use super::{Check, Row, Tolerance};
use crate::engine::{PairMaterial, SlipRule, World};
use crate::model::{Oscillator, StiffnessInput, StiffnessReport, stiffness_utility};
use glam::DVec3;
use std::f64::consts::PI;

const SOURCE_NORMAL: &str = "C&O 2011 tests 1-2; linear spring t = pi sqrt(m*/k), F = v sqrt(m* k)";
const SOURCE_COR: &str = "C&O 2011 test 3; S12 Eq. 15";
const SOURCE_RIGID: &str = "rigid-body impulse theory, gross slip, soft normal impulse (header)";
const SOURCE_SAW: &str = "pkdgrav slip rule sawtooth model (header)";
const SOURCE_STICK: &str = "S12 Eq. 35 with lever and integrator terms (header)";
const SOURCE_SOFT: &str = "rigid-body algebra with continuous-time soft-contact impulse (header)";
const SOURCE_BETA: &str = "rigid-body theory beta = -1 + chi (C&O 2011 tests 6-8)";

/// Largest overlap the stiffness utility is asked for (fraction of the radius).
const OVERLAP: f64 = 0.01;
/// Steps per utility contact duration π sqrt(0.5 m / k_n).
const STEPS: f64 = 50.0;
/// Quadrature / integration steps along one continuous-time contact.
const QUAD: usize = 20_000;

/// Mass (kg) of a sphere of density `rho` (kg/m³) and radius `r` (m).
fn sphere_mass(rho: f64, r: f64) -> f64 {
    rho * 4.0 / 3.0 * PI * r.powi(3)
}

/// The stiffness utility for mass `m` (kg), radius `r` (m), speed `v` (m/s), 1 % overlap.
fn stiffness(m: f64, r: f64, v: f64) -> StiffnessReport {
    stiffness_utility(&StiffnessInput {
        mass: m,
        radius: r,
        v_max: v,
        overlap: OVERLAP,
        steps_per_contact: STEPS,
        gravity: 0.0,
        height: 0.0,
        packing: 0.0,
    })
}

fn material(kn: f64, eps_n: f64, mu_s: f64) -> PairMaterial {
    PairMaterial { kn, kt: 2.0 / 7.0 * kn, eps_n, eps_t: 1.0, mu_s, mu_r: 0.0, mu_t: 0.0 }
}

/// A grain of an impact: centre (m) at the instant of first contact, velocity (m/s), spin (rad/s),
/// radius (m) and mass (kg).
#[derive(Clone, Copy, Debug)]
struct Grain {
    at_contact: DVec3,
    v: DVec3,
    w: DVec3,
    r: f64,
    m: f64,
}

impl Grain {
    fn inertia(&self) -> f64 {
        0.4 * self.m * self.r * self.r
    }
}

/// Velocities (m/s) and spins (rad/s) after the impact, contact duration (s) and peak |force|
/// on grain 0 (N).
#[derive(Clone, Debug)]
struct Outcome {
    v: Vec<DVec3>,
    w: Vec<DVec3>,
    duration: f64,
    peak_force: f64,
}

/// Runs one impact of one grain on the plane z = 0 (one grain) or of two grains, with time step
/// `h` (s) and slip rule `rule`, until the contact has ended. The grains start 10.5 steps of free
/// flight before the contact instant, so the contact begins half-way through a step.
fn collide(mat: PairMaterial, h: f64, rule: SlipRule, grains: &[Grain]) -> Outcome {
    let mut sc = Scenario::new(mat, h);
    sc.cfg.options.slip_rule = rule;
    if grains.len() == 1 {
        sc = sc.plane(DVec3::ZERO, DVec3::Z);
    }
    for g in grains {
        sc = sc.sphere(g.at_contact - 10.5 * h * g.v, g.v, g.r, g.m).spin(g.w);
    }
    let mut w = sc.build();
    w.set_threads(1);
    let overlap = |w: &World| {
        let p = &w.particles;
        if grains.len() == 1 {
            grains[0].r - p.pos[0].z
        } else {
            grains[0].r + grains[1].r - p.pos[index_of(w, 0)].distance(p.pos[index_of(w, 1)])
        }
    };
    let mut trace = ContactTrace::default();
    let mut force = ContactTrace::default();
    trace.push(0.0, overlap(&w));
    force.push(0.0, 0.0);
    let mut started = false;
    for _ in 0..100_000 {
        w.step().expect("two-body contact does not diverge");
        let x = overlap(&w);
        trace.push(w.time, x);
        force.push(w.time, w.particles.force[index_of(&w, 0)].length());
        if x > 0.0 {
            started = true;
        } else if started {
            break;
        }
    }
    let (t0, t1) = trace.start_end().unwrap_or((0.0, 0.0));
    let ids: Vec<usize> = (0..grains.len() as u32).map(|id| index_of(&w, id)).collect();
    Outcome {
        v: ids.iter().map(|&i| w.particles.vel[i]).collect(),
        w: ids.iter().map(|&i| w.particles.omega[i]).collect(),
        duration: t1 - t0,
        peak_force: force.peak(),
    }
}

// ---------------------------------------------------------------------------------------------
// Tests 1 and 2: elastic normal impacts.

pub(super) const CHECK_1: Check = Check {
    name: "chung_ooi/1",
    summary: "C&O test 1: elastic head-on impact of two identical spheres (linear spring)",
    run: || [("glass", 2800.0), ("limestone", 2500.0)].iter().flat_map(|&(n, rho)| elastic(n, rho, false)).collect(),
};

pub(super) const CHECK_2: Check = Check {
    name: "chung_ooi/2",
    summary: "C&O test 2: elastic normal impact of a sphere on a rigid plane (linear spring)",
    run: || [("al_alloy", 2699.0), ("mg_alloy", 1800.0)].iter().flat_map(|&(n, rho)| elastic(n, rho, true)).collect(),
};

fn elastic(name: &str, rho: f64, plane: bool) -> Vec<Row> {
    let (r, v, test) = if plane { (0.10, 0.2, 2) } else { (0.010, 10.0, 1) };
    let m = sphere_mass(rho, r);
    let (m_star, v_rel) = if plane { (m, v) } else { (0.5 * m, 2.0 * v) };
    let st = stiffness(m, r, v_rel);
    let mat = material(st.kn, 1.0, if plane { 0.0 } else { 0.35 });
    let grains: Vec<Grain> = if plane {
        vec![Grain { at_contact: DVec3::new(0.0, 0.0, r), v: DVec3::new(0.0, 0.0, -v), w: DVec3::ZERO, r, m }]
    } else {
        vec![
            Grain { at_contact: DVec3::new(-r, 0.0, 0.0), v: DVec3::new(v, 0.0, 0.0), w: DVec3::ZERO, r, m },
            Grain { at_contact: DVec3::new(r, 0.0, 0.0), v: DVec3::new(-v, 0.0, 0.0), w: DVec3::ZERO, r, m },
        ]
    };
    let out = collide(mat, st.time_step, SlipRule::Pkdgrav, &grains);
    let rebound = if plane { out.v[0].z } else { out.v[1].x - out.v[0].x };
    let base = format!("chung_ooi/{test}/{name}");
    vec![
        Row::new(
            format!("{base}/duration"),
            "s",
            PI * (m_star / st.kn).sqrt(),
            out.duration,
            Tolerance::Relative(0.01),
            SOURCE_NORMAL,
        ),
        Row::new(
            format!("{base}/peak_force"),
            "N",
            v_rel * (m_star * st.kn).sqrt(),
            out.peak_force,
            Tolerance::Relative(0.01),
            SOURCE_NORMAL,
        ),
        Row::new(format!("{base}/rebound_speed"), "m/s", v_rel, rebound, Tolerance::Relative(0.005), SOURCE_NORMAL),
    ]
}

// ---------------------------------------------------------------------------------------------
// Test 3: restitution in = out.

pub(super) const CHECK_3: Check = Check {
    name: "chung_ooi/3",
    summary: "C&O test 3: sphere-plane normal impacts, output COR = input COR (linear dashpot)",
    run: test3,
};

fn test3() -> Vec<Row> {
    let (r, v) = (2.5e-3, 3.9);
    let mut rows = Vec::new();
    for (name, rho) in [("al_oxide", 4000.0), ("cast_iron", 7000.0)] {
        let m = sphere_mass(rho, r);
        let kn = stiffness(m, r, v).kn;
        for cor in [0.2, 0.4, 0.6, 0.8, 1.0] {
            let h = Oscillator::from_restitution(kn, m, cor).duration() / 50.0;
            let g = Grain { at_contact: DVec3::new(0.0, 0.0, r), v: DVec3::new(0.0, 0.0, -v), w: DVec3::ZERO, r, m };
            let out = collide(material(kn, cor, 0.0), h, SlipRule::Pkdgrav, &[g]);
            rows.push(Row::new(
                format!("chung_ooi/3/{name}/cor={cor:.1}"),
                "1",
                cor,
                out.v[0].z / v,
                Tolerance::Relative(0.005),
                SOURCE_COR,
            ));
        }
    }
    rows
}

// ---------------------------------------------------------------------------------------------
// Continuous-time references.

/// The damped linear normal contact started at zero overlap with approach speed `v` (m/s):
/// x(t) = (v/ω₁) e^{−αt} sin ω₁t, repulsive force F = k x + C ẋ (N), lasting π/ω₁ (s).
#[derive(Clone, Copy, Debug)]
struct NormalContact {
    osc: Oscillator,
    v: f64,
}

impl NormalContact {
    fn new(k: f64, m_star: f64, eps: f64, v: f64) -> Self {
        Self { osc: Oscillator::from_restitution(k, m_star, eps), v }
    }
    /// Overlap x (m) and repulsive normal force F (N) at time `t` (s) after first touch.
    fn at(&self, t: f64) -> (f64, f64) {
        let (a, w1) = (self.osc.alpha(), self.osc.omega1());
        let amp = self.v / w1 * (-a * t).exp();
        let (s, c) = (w1 * t).sin_cos();
        let x = amp * s;
        let xd = amp * (w1 * c - a * s);
        (x, self.osc.k * x + self.osc.c * xd)
    }
    /// Midpoint-rule integral of `f(x, F)` over the contact (unit: that of f times s).
    fn integrate(&self, f: impl Fn(f64, f64) -> f64) -> f64 {
        let dt = self.osc.duration() / QUAD as f64;
        (0..QUAD)
            .map(|i| {
                let (x, force) = self.at((i as f64 + 0.5) * dt);
                f(x, force) * dt
            })
            .sum()
    }
}

/// Tangential law integrated by [`slide`].
#[derive(Clone, Copy, Debug)]
enum Law {
    /// Truncated spring Ṡ = u, |k_t S| ≤ μ|F_N| (Coulomb sliding).
    Truncate,
    /// pkdgrav's reset-on-slip rule with ε_t = 1, averaged over its sawtooth: mean force
    /// (Δ/2)⌊μ|F_N|/Δ⌋ with Δ = k_t |u| h, for time step `h` (s).
    Sawtooth { h: f64 },
}

/// Results of [`slide`]: friction impulse on body 1 along ŝ (N s), and its moments with the levers
/// of bodies 1 and 2 (N m s).
#[derive(Clone, Copy, Debug)]
struct Slide {
    j: f64,
    jl1: f64,
    jl2: f64,
}

/// Integrates the tangential motion along the initial slip direction ŝ through the continuous
/// normal contact `nc`. State: velocities a₁ = v₁·ŝ, a₂ = v₂·ŝ and spins b_i = ω_i·(n̂×ŝ) (rad/s),
/// slip u = a₁ + l₁ b₁ − a₂ + l₂ b₂ with the levers of S12 Eqs. 9–10 at the current overlap. Body 2
/// absent = fixed plane (lever d = R₁ − x). Friction on body 1 f ŝ; torques l₁ f, l₂ f along n̂×ŝ.
fn slide(nc: &NormalContact, law: Law, kt: f64, mu: f64, g1: &Grain, g2: Option<&Grain>, a: [f64; 4]) -> Slide {
    let [mut a1, mut b1, mut a2, mut b2] = a;
    let (inv_m2, inv_i2, r2) = match g2 {
        Some(g) => (1.0 / g.m, 1.0 / g.inertia(), g.r),
        None => (0.0, 0.0, 0.0),
    };
    let (m1, i1, r1) = (g1.m, g1.inertia(), g1.r);
    let dt = nc.osc.duration() / QUAD as f64;
    let mut s = 0.0;
    let mut out = Slide { j: 0.0, jl1: 0.0, jl2: 0.0 };
    for i in 0..QUAD {
        let (x, force) = nc.at((i as f64 + 0.5) * dt);
        let cap = mu * force.abs();
        let (l1, l2) = if g2.is_some() {
            let d = r1 + r2 - x;
            let l1 = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
            (l1, d - l1)
        } else {
            (r1 - x, 0.0)
        };
        let u = a1 + l1 * b1 - a2 + l2 * b2;
        let f = match law {
            Law::Truncate => {
                s += u * dt;
                if kt * s.abs() > cap {
                    s = s.signum() * cap / kt;
                }
                -kt * s
            }
            Law::Sawtooth { h } => {
                let delta = kt * u.abs() * h;
                if delta > 0.0 { -u.signum() * 0.5 * delta * (cap / delta).floor() } else { 0.0 }
            }
        };
        a1 += f / m1 * dt;
        b1 += l1 * f / i1 * dt;
        a2 -= f * inv_m2 * dt;
        b2 += l2 * f * inv_i2 * dt;
        out.j += f * dt;
        out.jl1 += l1 * f * dt;
        out.jl2 += l2 * f * dt;
    }
    out
}

// ---------------------------------------------------------------------------------------------
// Test 4: oblique impacts at constant speed.

pub(super) const CHECK_4: Check = Check {
    name: "chung_ooi/4",
    summary: "C&O test 4: oblique sphere-plane impact, 5-85 deg: Coulomb sliding, pkdgrav sawtooth, pure stick",
    run: test4,
};

fn test4() -> Vec<Row> {
    let (r, speed, mu, e) = (2.5e-3, 3.9, 0.092, 0.98);
    let m = sphere_mass(4000.0, r);
    let st = stiffness(m, r, speed);
    let h = st.time_step;
    let omega = (st.kn / m).sqrt();
    let mut rows = Vec::new();
    for deg in [5.0f64, 15.0, 25.0, 35.0, 45.0, 55.0, 65.0, 75.0, 85.0] {
        let th = deg.to_radians();
        let (vt, vn) = (speed * th.sin(), speed * th.cos());
        let g = Grain { at_contact: DVec3::new(0.0, 0.0, r), v: DVec3::new(vt, 0.0, -vn), w: DVec3::ZERO, r, m };
        let nc = NormalContact::new(st.kn, m, e, vn);
        let gross = th.tan() > 3.5 * mu * (1.0 + e);
        let base = format!("chung_ooi/4/theta={deg:02.0}");

        // Coulomb sliding.
        let out = collide(material(st.kn, e, mu), h, SlipRule::Truncate, &[g]);
        let dvt = vt - out.v[0].x;
        if gross {
            let dvt_exp = mu * nc.integrate(|_, f| f.abs()) / m;
            let spin_exp = 2.5 / (m * r * r) * mu * nc.integrate(|x, f| (r - x) * f.abs());
            rows.push(Row::new(
                format!("{base}/truncate/dvt"),
                "m/s",
                dvt_exp,
                dvt,
                Tolerance::Relative(0.005),
                SOURCE_RIGID,
            ));
            rows.push(Row::new(
                format!("{base}/truncate/spin"),
                "rad/s",
                spin_exp,
                out.w[0].y,
                Tolerance::Relative(0.005),
                SOURCE_RIGID,
            ));
        } else {
            let src = "rigid-body theory, rolling at exit (Info)";
            rows.push(Row::new(format!("{base}/truncate/dvt"), "m/s", 2.0 / 7.0 * vt, dvt, Tolerance::Info, src));
            rows.push(Row::new(
                format!("{base}/truncate/spin"),
                "rad/s",
                5.0 / 7.0 * vt / r,
                out.w[0].y,
                Tolerance::Info,
                src,
            ));
        }

        // pkdgrav's reset-on-slip rule.
        if gross {
            let out = collide(material(st.kn, e, mu), h, SlipRule::Pkdgrav, &[g]);
            let dvt_pk = vt - out.v[0].x;
            let saw = slide(&nc, Law::Sawtooth { h }, st.kt, mu, &g, None, [vt, 0.0, 0.0, 0.0]);
            rows.push(Row::new(
                format!("{base}/pkdgrav/dvt"),
                "m/s",
                -saw.j / m,
                dvt_pk,
                Tolerance::Relative(0.05),
                SOURCE_SAW,
            ));
            let coulomb = mu * nc.integrate(|_, f| f.abs()) / m;
            rows.push(Row::new(
                format!("{base}/pkdgrav/ratio_to_coulomb"),
                "1",
                0.5,
                dvt_pk / coulomb,
                Tolerance::Info,
                SOURCE_SAW,
            ));
        }

        // Pure stick: the contact-point velocity reverses.
        let out = collide(material(st.kn, e, 1e6), h, SlipRule::Pkdgrav, &[g]);
        let vc_out = out.v[0].x - r * out.w[0].y;
        let x_max = vn / omega;
        let expected = -(1.0 + 5.0 * PI / 14.0 * x_max / r) * (-PI * omega * h / 4.0).exp();
        rows.push(Row::new(
            format!("{base}/stick/vc_ratio"),
            "1",
            expected,
            vc_out / vt,
            Tolerance::Relative(0.0025),
            SOURCE_STICK,
        ));
    }
    rows
}

// ---------------------------------------------------------------------------------------------
// Tests 6–8: constant normal velocity, varying spin.

pub(super) const CHECK_6: Check = Check {
    name: "chung_ooi/6",
    summary: "C&O test 6: sphere-plane, constant normal velocity, varying spin, gross slip",
    run: || spin_test(6),
};

pub(super) const CHECK_7: Check = Check {
    name: "chung_ooi/7",
    summary: "C&O test 7: two identical spheres, constant normal velocity, equal spins, gross slip",
    run: || spin_test(7),
};

pub(super) const CHECK_8: Check = Check {
    name: "chung_ooi/8",
    summary: "C&O test 8: small sphere onto a larger one, constant normal velocity, varying spin",
    run: || spin_test(8),
};

/// The grains of test `test` (6, 7, 8) at gross-slip parameter χ, and the unit normal n̂ (1 → 2).
fn spin_setup(test: u32, chi: f64, r: f64, m: f64, vn: f64, mu: f64, e: f64) -> (Vec<Grain>, DVec3) {
    let g = |at_contact: DVec3, v: DVec3, w: DVec3, r: f64, m: f64| Grain { at_contact, v, w, r, m };
    match test {
        6 => {
            let vc = 3.5 * mu * (1.0 + e) * vn / chi;
            let w = DVec3::new(0.0, -vc / r, 0.0);
            (vec![g(DVec3::new(0.0, 0.0, r), DVec3::new(0.0, 0.0, -vn), w, r, m)], -DVec3::Z)
        }
        7 => {
            let slip = 3.5 * mu * (1.0 + e) * 2.0 * vn / chi;
            let w = DVec3::new(0.0, 0.0, slip / (2.0 * r));
            let a = g(DVec3::new(-r, 0.0, 0.0), DVec3::new(vn, 0.0, 0.0), w, r, m);
            let b = g(DVec3::new(r, 0.0, 0.0), DVec3::new(-vn, 0.0, 0.0), w, r, m);
            (vec![a, b], DVec3::X)
        }
        _ => {
            let (r2, m2) = (2.0 * r, 8.0 * m);
            // χ = (7/2) μ (1+e) v / |s| holds for any masses since R²/I = 5/(2m).
            let slip = 3.5 * mu * (1.0 + e) * vn / chi;
            let w = DVec3::new(0.0, 0.0, slip / r);
            let a = g(DVec3::new(-r, 0.0, 0.0), DVec3::new(vn, 0.0, 0.0), w, r, m);
            let b = g(DVec3::new(r2, 0.0, 0.0), DVec3::ZERO, DVec3::ZERO, r2, m2);
            (vec![a, b], DVec3::X)
        }
    }
}

/// Slip of body 1's contact point over body 2's, tangential part (m/s), with levers R₁, R₂.
fn slip_of(v: &[DVec3], w: &[DVec3], gr: &[Grain], n: DVec3) -> DVec3 {
    let (v2, w2, r2) = if gr.len() == 2 { (v[1], w[1], gr[1].r) } else { (DVec3::ZERO, DVec3::ZERO, 0.0) };
    let rel = v[0] + w[0].cross(gr[0].r * n) - v2 - w2.cross(-r2 * n);
    rel - rel.dot(n) * n
}

fn spin_test(test: u32) -> Vec<Row> {
    let (r, vn, mu, e) = (0.1, 0.2, 0.4, 0.5);
    let m = sphere_mass(2700.0, r);
    let mut rows = Vec::new();
    for chi in [0.2, 0.4, 0.6, 0.8] {
        let (gr, n) = spin_setup(test, chi, r, m, vn, mu, e);
        let v0: Vec<DVec3> = gr.iter().map(|g| g.v).collect();
        let w0: Vec<DVec3> = gr.iter().map(|g| g.w).collect();
        let v_rel = (gr[0].v - gr.get(1).map_or(DVec3::ZERO, |g| g.v)).dot(n);
        let m_star = gr.get(1).map_or(m, |g| m * g.m / (m + g.m));
        let st = stiffness(m, r, v_rel);
        let h = st.time_step / 4.0;
        let out = collide(material(st.kn, e, mu), h, SlipRule::Truncate, &gr);

        let s0 = slip_of(&v0, &w0, &gr, n);
        let s_hat = s0.normalize();
        let axis = n.cross(s_hat);
        let nc = NormalContact::new(st.kn, m_star, e, v_rel);
        let state = [
            v0[0].dot(s_hat),
            w0[0].dot(axis),
            v0.get(1).map_or(0.0, |v| v.dot(s_hat)),
            w0.get(1).map_or(0.0, |w| w.dot(axis)),
        ];
        let soft = slide(&nc, Law::Truncate, st.kt, mu, &gr[0], gr.get(1), state);

        let base = format!("chung_ooi/{test}/chi={chi:.1}");
        let dv1 = (out.v[0] - v0[0]).dot(s_hat);
        let dw1 = (out.w[0] - w0[0]).dot(axis);
        rows.push(Row::new(
            format!("{base}/dvt1"),
            "m/s",
            soft.j / gr[0].m,
            dv1,
            Tolerance::Relative(0.01),
            SOURCE_SOFT,
        ));
        rows.push(Row::new(
            format!("{base}/dw1"),
            "rad/s",
            soft.jl1 / gr[0].inertia(),
            dw1,
            Tolerance::Relative(0.01),
            SOURCE_SOFT,
        ));
        if gr.len() == 2 {
            let dw2 = (out.w[1] - w0[1]).dot(axis);
            rows.push(Row::new(
                format!("{base}/dw2"),
                "rad/s",
                soft.jl2 / gr[1].inertia(),
                dw2,
                Tolerance::Relative(0.01),
                SOURCE_SOFT,
            ));
        }
        let beta = -slip_of(&out.v, &out.w, &gr, n).dot(s_hat) / s0.length();
        rows.push(Row::new(format!("{base}/beta"), "1", -1.0 + chi, beta, Tolerance::Info, SOURCE_BETA));
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::super::assert_check;

    #[test]
    fn chung_ooi_1() {
        assert_check(&super::CHECK_1);
    }
    #[test]
    fn chung_ooi_2() {
        assert_check(&super::CHECK_2);
    }
    #[test]
    fn chung_ooi_3() {
        assert_check(&super::CHECK_3);
    }
    #[test]
    fn chung_ooi_4() {
        assert_check(&super::CHECK_4);
    }
    #[test]
    fn chung_ooi_6() {
        assert_check(&super::CHECK_6);
    }
    #[test]
    fn chung_ooi_7() {
        assert_check(&super::CHECK_7);
    }
    #[test]
    fn chung_ooi_8() {
        assert_check(&super::CHECK_8);
    }
}
