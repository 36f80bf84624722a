//! The step pipeline (docs/model.md §6.1) as explicit stages, and the `World` facade that owns them.
//!
//! One step of length h, KDK leapfrog (S12 Eq. 1):
//! 1. opening kick v ← v + (h/2) a, ω ← ω + (h/2) ω̇ (bodies likewise);
//! 2. drift r ← r + h v; prescribed bodies placed at X(t + h), dynamic bodies drifted;
//! 3. neighbour check: rebuild if a grain moved > skin/2, or a grain plus a wall > skin;
//! 4. predicted velocities v_pred = v + (h/2) a_n used by every dashpot (docs/model.md §2);
//! 5. contacts: pairs in parallel (each once, history in place), and in the same work items each
//!    grain's wall candidates after its rows, added in candidate order; the partner side gathered
//!    per particle in a fixed order; the bodies' sums serial in candidate order;
//! 6. closing kick with the new accelerations; NaN and overlap guards.
//!
//! Every reduction uses fixed chunks, so results are bit-identical for any number of threads.

use super::body::{Body, BodyGeometry, Dynamics, ReducedMass};
use super::contact::{self, ContactOptions, FacetPoint, Geometry, History, Kinematics, Output, PairLaw, RollingLever};
use super::neighbors::{CHUNK, NeighborList};
use super::particles::Particles;
use super::walls::Shape;
use glam::{DQuat, DVec3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use std::time::{Duration, Instant};

fn min_index(a: Option<usize>, b: Option<usize>) -> Option<usize> {
    match (a, b) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, y) => x.or(y),
    }
}

/// Contact laws for every pair of materials, symmetric, indexed `a * n + b`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MaterialTable {
    /// Number of materials.
    pub n: usize,
    /// Laws, row-major.
    pub laws: Vec<PairLaw>,
}

impl MaterialTable {
    /// A table where every pair uses `law`.
    pub fn uniform(n: usize, law: PairLaw) -> Self {
        Self { n, laws: vec![law; n * n] }
    }
    /// Sets the law of the pair (a, b) and (b, a).
    pub fn set(&mut self, a: u16, b: u16, law: PairLaw) {
        let (a, b) = (a as usize, b as usize);
        self.laws[a * self.n + b] = law;
        self.laws[b * self.n + a] = law;
    }
    /// The law between materials `a` and `b`.
    #[inline]
    pub fn get(&self, a: u16, b: u16) -> &PairLaw {
        &self.laws[a as usize * self.n + b as usize]
    }
}

/// Sleeping of resting grains (a speed-up, off by default; it changes results: measure
/// its effect before relying on it).
///
/// A grain whose centre stays within `speed` × `steps` × h of where it was `steps` steps ago
/// (its anchor) falls asleep: its mean speed over those steps is below `speed`, whatever it
/// vibrates about. Its velocity and spin are set to zero and it is no longer integrated. (An
/// instantaneous speed test never fires in a bed that rings: elastic waves keep every grain
/// above any useful speed while it stays in place.)
/// Contacts between two sleeping grains and between a sleeping grain and a static wall are not
/// evaluated (their histories are kept as they are, and the grains do not move, so the overlaps
/// do not change either). A contact with an awake grain faster than the wake speed (`wake`, at
/// least `speed`), or with a body faster than `speed`, wakes the grain at the end of the step;
/// its stored force is then set to −m g (it was at rest), so its first half-kick is neutral, and its contacts are evaluated from the
/// next step on. Every decision is per grain and per step, so results stay bit-identical for any
/// number of threads and across checkpoints.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Sleep {
    /// Sleep speed (m/s); 0 turns sleeping off.
    pub speed: f64,
    /// Consecutive quiet steps before a grain sleeps (dimensionless).
    pub steps: u32,
    /// Wake speed (m/s): a contact's grain faster than this wakes a sleeping grain (a body wakes
    /// it above `speed`); values below `speed` (0 included) mean `speed`.
    #[serde(default)]
    pub wake: f64,
}

impl Sleep {
    /// True when sleeping is on.
    pub fn on(&self) -> bool {
        self.speed > 0.0 && self.steps > 0
    }

    /// True when a grain quiet for `quiet` steps sleeps.
    #[inline]
    pub fn asleep(&self, quiet: u32) -> bool {
        self.on() && quiet >= self.steps
    }

    /// The sleep speed squared (m²/s²).
    #[inline]
    fn speed2(&self) -> f64 {
        self.speed * self.speed
    }

    /// The wake speed squared (m²/s²).
    #[inline]
    fn wake2(&self) -> f64 {
        let w = self.wake.max(self.speed);
        w * w
    }
}

/// Run-wide numerical settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldConfig {
    /// Time step h (s).
    pub h: f64,
    /// Uniform gravitational acceleration (m/s²).
    pub gravity: DVec3,
    /// Verlet skin (m).
    pub skin: f64,
    /// Contact-model switches.
    pub options: ContactOptions,
    /// Re-order particles into cell order at each rebuild (faster; results stay deterministic).
    pub sort_particles: bool,
    /// Overlaps above this fraction of the smaller radius are counted (docs/model.md §1: 3 %).
    pub overlap_warn: f64,
    /// Overlap fraction at which the run stops as diverged (docs/model.md §1: 50 %).
    pub overlap_fatal: f64,
    /// Sleeping of resting grains (off by default).
    pub sleep: Sleep,
}

impl Default for WorldConfig {
    fn default() -> Self {
        Self {
            h: 1e-7,
            gravity: DVec3::new(0.0, 0.0, -9.81),
            skin: 0.0,
            options: ContactOptions::default(),
            sort_particles: true,
            overlap_warn: 0.03,
            overlap_fatal: 0.5,
            sleep: Sleep::default(),
        }
    }
}

/// Overlap bookkeeping over the whole run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OverlapStats {
    /// Largest overlap seen, as a fraction of the smaller radius.
    pub max_ratio: f64,
    /// Number of contact-steps with overlap above the warning fraction.
    pub above_warn: u64,
}

/// Wall-clock time spent in each stage (for `ejecta bench`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageTimes {
    /// Neighbour checks and rebuilds.
    pub neighbors: Duration,
    /// Particle–particle contacts and the force gather.
    pub pairs: Duration,
    /// Grain–wall and grain–projectile contacts.
    pub walls: Duration,
    /// Kicks, drift and predicted velocities.
    pub integrate: Duration,
}

/// Heap memory of a [`World`] by component (bytes), as `ejecta bench` reports it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct HeapBreakdown {
    /// Particle state: id, position, velocity, spin, force, torque, radius, mass, material,
    /// sleep counter.
    pub particles: usize,
    /// Per-grain step scratch: predicted velocity and spin, wake flags (and with sleeping, the
    /// flags of the rows evaluated).
    pub predicted: usize,
    /// Positions at the last neighbour rebuild (the skin test) and its cell grid (for partial
    /// rebuilds).
    pub rebuild_ref: usize,
    /// Pair list: row offsets, partners and the transposed index of the gather.
    pub pair_index: usize,
    /// Contact history of the candidate pairs (tangential spring, previous normal, age).
    pub pair_history: usize,
    /// Partner-side force and torque of each pair, and its contact flag (the deterministic
    /// two-phase gather).
    pub pair_buffer: usize,
    /// Wall candidates with their contact history and per-candidate force buffer.
    pub walls: usize,
}

impl HeapBreakdown {
    /// Sum of every component (bytes).
    pub fn total(&self) -> usize {
        self.particles
            + self.predicted
            + self.rebuild_ref
            + self.pair_index
            + self.pair_history
            + self.pair_buffer
            + self.walls
    }
}

/// Why a run stopped early: a NaN or an overlap beyond the fatal limit.
#[derive(Clone, Debug, PartialEq, thiserror::Error, Serialize, Deserialize)]
#[error("diverged at step {step} (t = {time:.6e} s), particle {particle}: {reason}")]
pub struct Diverged {
    /// Step number at which it happened.
    pub step: u64,
    /// Simulated time (s).
    pub time: f64,
    /// Permanent id of the offending particle.
    pub particle: u32,
    /// What was detected.
    pub reason: String,
}

/// Energy budget (J).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Energy {
    /// Translational kinetic energy of the grains (J).
    pub kinetic: f64,
    /// Rotational kinetic energy of the grains (J).
    pub rotational: f64,
    /// Energy stored in contact springs, ½k_n x² + ½k_t|S|² (J).
    pub spring: f64,
    /// Gravitational potential energy −Σ m g·r (J).
    pub gravitational: f64,
    /// Kinetic energy of dynamic bodies (J).
    pub bodies: f64,
}

impl Energy {
    /// Sum of all terms (J).
    pub fn total(&self) -> f64 {
        self.kinetic + self.rotational + self.spring + self.gravitational + self.bodies
    }
}

/// Partner-side (force, torque) of one pair contact, gathered per particle in pair order.
type PairOut = (DVec3, DVec3);

/// `v.resize(n, x)` without the amortised doubling of `Vec`'s growth: a per-pair buffer that
/// grows by a few pairs at a rebuild would otherwise hold up to twice the memory it uses.
fn resize_exact<T: Clone>(v: &mut Vec<T>, n: usize, x: T) {
    if n > v.capacity() {
        v.reserve_exact(n - v.len());
    }
    v.resize(n, x);
}

#[derive(Clone, Copy, Default)]
struct WallOut {
    f: DVec3,
    tp: DVec3,
    body_torque: DVec3,
    /// The grain sleeps and touches a moving body: wake it.
    wake: bool,
}

#[derive(Clone, Copy)]
struct ChunkDiag {
    max_ratio: f64,
    above: u64,
    fatal: Option<(usize, f64)>,
}

impl ChunkDiag {
    const NONE: ChunkDiag = ChunkDiag { max_ratio: 0.0, above: 0, fatal: None };
    fn merge(self, o: ChunkDiag) -> ChunkDiag {
        ChunkDiag {
            max_ratio: self.max_ratio.max(o.max_ratio),
            above: self.above + o.above,
            fatal: match (self.fatal, o.fatal) {
                (Some(a), Some(b)) => Some(if a.0 <= b.0 { a } else { b }),
                (a, b) => a.or(b),
            },
        }
    }
}

#[derive(Default)]
struct Scratch {
    vpred: Vec<DVec3>,
    wpred: Vec<DVec3>,
    pair_buf: Vec<PairOut>,
    /// Per pair: 0 not in contact, 1 in contact, 2 in contact and the partner must wake.
    pair_active: Vec<u8>,
    /// Per grain: 1 if a contact this step wakes it.
    wake: Vec<u8>,
    wall_buf: Vec<WallOut>,
    shapes: Vec<Shape>,
    owners: Vec<(u16, u16)>,
    body_vpred: Vec<DVec3>,
    body_wpred: Vec<DVec3>,
    body_radius: Vec<f64>,
    /// Evaluate the pairs of frozen work items too (to check that skipping them changes nothing).
    no_frozen_skip: bool,
    /// Work items whose pairs were skipped as frozen, summed over steps.
    frozen_items: u64,
    /// Per grain, with sleeping: 1 if it or a partner is awake (its row and its gather are
    /// evaluated), 0 if it and all its partners sleep.
    live: Vec<u8>,
    /// Per work item, with sleeping: some grain of it is awake. Kept up to date from step to
    /// step by the gather (wakes) and `update_sleep` (grains falling asleep) within one call of
    /// `run_steps_until`; recomputed when `awake_valid` is false (at each call, and after a
    /// rebuild that re-sorted the grains).
    awake: Vec<bool>,
    awake_valid: bool,
    /// Per work item: it was frozen at the last step, with a gather that woke nothing and no
    /// cross pair into it from a live work item, so its forces, torques, wake flags, cross-pair
    /// flags and wall outputs are all zero and stay so while it stays frozen: its contact phase
    /// and its gather are skipped whole. Cleared at each call of `run_steps_until` and by every
    /// rebuild.
    dormant: Vec<bool>,
    /// Work items skipped as dormant, summed over steps.
    dormant_items: u64,
    /// Per work item: a wall candidate of it is on a moving body (such a candidate is evaluated
    /// even when its grain sleeps). Valid while `wall_moving_valid`; recomputed after a rebuild.
    wall_moving: Vec<bool>,
    wall_moving_valid: bool,
}

/// Read-only inputs of the contact phase (phase A of [`World::compute_forces`]): grains, pairs
/// and wall candidates.
struct PairInputs<'a> {
    pos: &'a [DVec3],
    radius: &'a [f64],
    mass: &'a [f64],
    material: &'a [u16],
    vpred: &'a [DVec3],
    wpred: &'a [DVec3],
    omega: &'a [DVec3],
    quiet: &'a [u32],
    live: &'a [u8],
    row_slot: &'a [u32],
    row_start: &'a [u32],
    partner: &'a [u32],
    mats: &'a MaterialTable,
    opts: ContactOptions,
    h: f64,
    warn: f64,
    fatal: f64,
    sleep: Sleep,
    wall_particle: &'a [u32],
    wall_index: &'a [u32],
    bodies: &'a [Body],
    shapes: &'a [Shape],
    owners: &'a [(u16, u16)],
    body_vpred: &'a [DVec3],
    body_wpred: &'a [DVec3],
}

/// Phase A for the rows of work item `c`: each pair once, history in place. Both sides of a pair
/// within the work item are summed into `fo`/`to` (the partner side as its row's pairs come, before
/// the partner's own row); the partner side of a cross pair goes to its slot in `buf` (flagged in
/// `act`). Generic over sleeping so that the default path carries none of its tests.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn pair_rows<const SLEEP: bool>(
    inp: &PairInputs,
    c: usize,
    fo: &mut [DVec3],
    to: &mut [DVec3],
    hist: &mut [History],
    buf: &mut [PairOut],
    act: &mut [u8],
    wk: &mut [u8],
) -> ChunkDiag {
    let PairInputs {
        pos,
        radius,
        mass,
        material,
        vpred,
        wpred,
        omega,
        quiet,
        live,
        row_slot,
        row_start,
        partner,
        mats,
        opts,
        h,
        warn,
        fatal,
        sleep,
        ..
    } = *inp;
    let vw2 = sleep.wake2();
    let asleep = |i: usize| SLEEP && sleep.asleep(quiet[i]);
    let base = c * CHUNK;
    let end = base + fo.len();
    let k0 = row_start[base] as usize;
    let mut d = ChunkDiag::NONE;
    let mut mu_cache = (f64::NAN, f64::NAN, f64::NAN);
    fo.fill(DVec3::ZERO);
    to.fill(DVec3::ZERO);
    if SLEEP {
        wk.fill(0);
        // The slots of skipped rows stay inactive.
        act.fill(0);
    }
    // Next cross-pair slot of this work item.
    let mut next = 0usize;
    for a in 0..fo.len() {
        let i = base + a;
        if SLEEP {
            if live[i] == 0 {
                // It and its partners sleep: no pair of the row is evaluated, none reached it.
                continue;
            }
            next = row_slot[i] as usize;
        }
        let mut fsum = fo[a];
        let mut tsum = to[a];
        let ai = asleep(i);
        let mut wake_i = false;
        for k in row_start[i] as usize..row_start[i + 1] as usize {
            let j = partner[k] as usize;
            // The cross-pair slot, or None for a partner in this work item.
            let slot = (j >= end).then(|| {
                next += 1;
                next - 1
            });
            let aj = asleep(j);
            if ai && aj {
                // Both asleep: frozen, history kept.
                if let Some(e) = slot {
                    act[e] = 0;
                }
                continue;
            }
            let hk = &mut hist[k - k0];
            let rho = pos[j] - pos[i];
            let (si, sj) = (radius[i], radius[j]);
            let rsum = si + sj;
            let d2 = rho.length_squared();
            if d2 >= rsum * rsum {
                if hk.age != 0 {
                    hk.reset();
                }
                if let Some(e) = slot {
                    act[e] = 0;
                }
                continue;
            }
            let dist = d2.sqrt();
            let overlap = rsum - dist;
            // Overlap bookkeeping without a division on the common path.
            let smin = si.min(sj);
            if overlap > d.max_ratio * smin {
                d.max_ratio = overlap / smin;
            }
            if overlap > warn * smin {
                d.above += 1;
            }
            if overlap > fatal * smin || dist == 0.0 {
                d.fatal.get_or_insert((i, overlap / smin));
                if let Some(e) = slot {
                    act[e] = 0;
                }
                continue;
            }
            let inv_d = 1.0 / dist;
            let nrm = rho * inv_d;
            let lp = (si * si - sj * sj + d2) * (0.5 * inv_d);
            let ln = dist - lp;
            let (mi, mj) = (mass[i], mass[j]);
            // sqrt of the reduced mass, cached across equal-mass pairs.
            if mi != mu_cache.0 || mj != mu_cache.1 {
                mu_cache = (mi, mj, (mi * mj / (mi + mj)).sqrt());
            }
            let law = mats.get(material[i], material[j]);
            let (wi, wj) = (wpred[i], wpred[j]);
            // Rolling and twisting act on the half-step spins, for which the one-step
            // limiter is exact (see contact::rolling); computed only when used.
            let (hi, hj) = (omega[i], omega[j]);
            let mut geom =
                Geometry { n: nrm, overlap, lp, ln, roll_lp: 0.0, roll_ln: 0.0, rc: 0.0, sqrt_mu: mu_cache.2 };
            let mut kin = Kinematics {
                u: vpred[j] - vpred[i] + ln * nrm.cross(wj) + lp * nrm.cross(wi),
                spin_sum: hi + hj,
                v_rot: DVec3::ZERO,
                roll_compliance: 0.0,
                twist_rate: 0.0,
                twist_compliance: 0.0,
            };
            if law.mu_r > 0.0 || law.mu_t > 0.0 {
                let (rl_p, rl_n) = match opts.rolling_lever {
                    RollingLever::Legacy => (lp, ln),
                    RollingLever::ReducedRadius => {
                        let r = si * sj / rsum;
                        (r, r)
                    }
                };
                let (ii, ij) = (0.4 * mi * si * si, 0.4 * mj * sj * sj);
                geom.roll_lp = rl_p;
                geom.roll_ln = rl_n;
                geom.rc = (si * si - lp * lp).max(0.0).sqrt();
                kin.v_rot = lp * hi.cross(nrm) - ln * hj.cross(nrm);
                kin.roll_compliance = lp * rl_p / ii + ln * rl_n / ij;
                kin.twist_rate = (hj - hi).dot(nrm);
                kin.twist_compliance = 1.0 / ii + 1.0 / ij;
            }
            let out = contact::evaluate(law, &opts, &geom, &kin, hk, h);
            fsum += out.f;
            tsum += out.tp;
            let wakes_j = aj && vpred[i].length_squared() > vw2;
            match slot {
                Some(e) => {
                    buf[e] = (-out.f, out.tn);
                    act[e] = 1 + wakes_j as u8;
                }
                None => {
                    fo[j - base] -= out.f;
                    to[j - base] += out.tn;
                    if wakes_j {
                        wk[j - base] = 1;
                    }
                }
            }
            if ai && vpred[j].length_squared() > vw2 {
                wake_i = true;
            }
        }
        fo[a] = fsum;
        to[a] = tsum;
        if SLEEP && wake_i {
            wk[a] = 1;
        }
    }
    debug_assert!(SLEEP || next == act.len(), "every cross pair of the work item has its slot");
    d
}

/// Phase A for the wall candidates of work item `c` (its grains' candidates, from `e0` on):
/// history in place, the grain side added to `fo`/`to` after the rows, the body side into
/// `out` for the serial body sums.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn wall_rows(
    inp: &PairInputs,
    c: usize,
    e0: usize,
    fo: &mut [DVec3],
    to: &mut [DVec3],
    hist: &mut [History],
    out: &mut [WallOut],
    wk: &mut [u8],
) -> ChunkDiag {
    let PairInputs {
        pos,
        radius,
        mass,
        material,
        vpred,
        wpred,
        omega,
        quiet,
        mats,
        opts,
        h,
        warn,
        fatal,
        sleep,
        wall_particle: wpart,
        wall_index: widx,
        bodies,
        shapes,
        owners,
        body_vpred: bv,
        body_wpred: bw,
        ..
    } = *inp;
    let base = c * CHUNK;
    let mut d = ChunkDiag::NONE;
    for k in 0..hist.len() {
        'eval: {
            let e = e0 + k;
            let i = wpart[e] as usize;
            let w = widx[e] as usize;
            let (b, part) = owners[w];
            let body = &bodies[b as usize];
            let grain_asleep = sleep.asleep(quiet[i]);
            if grain_asleep && !body.moves() {
                // A sleeping grain on a static wall: frozen, history kept.
                out[k] = WallOut::default();
                break 'eval;
            }
            let si = radius[i];
            let mi = mass[i];
            let ii = 0.4 * mi * si * si;
            let hk = &mut hist[k];
            let mu = match (body.is_dynamic(), body.reduced_mass) {
                (true, ReducedMass::True) => mi * body.mass / (mi + body.mass),
                _ => mi,
            };
            let (vb, wb) = (bv[b as usize], bw[b as usize]);
            let res: Option<(Geometry, Kinematics, DVec3, u16)> = match &body.geometry {
                BodyGeometry::Walls(parts) => {
                    let bp = &parts[part as usize];
                    shapes[w].closest_point(pos[i], si).map(|q| {
                        let rel = q - pos[i];
                        let dist = rel.length();
                        let nrm = if dist > 0.0 { rel / dist } else { DVec3::Z };
                        let axis_spin = if bp.spin != 0.0 {
                            let (o, ax) = super::body::spin_axis(&shapes[w]);
                            (bp.spin * ax, o)
                        } else {
                            (DVec3::ZERO, DVec3::ZERO)
                        };
                        let wall_w = wb + axis_spin.0;
                        let vq = vb + wb.cross(q - body.pos) + axis_spin.0.cross(q - axis_spin.1);
                        // pkdgrav's lever is the distance to the wall's surface; YADE's facets put
                        // the contact point in the middle of the overlap (`contact.facet_point`).
                        let lp = match (opts.facet_point, &shapes[w]) {
                            (FacetPoint::MidOverlap, Shape::Triangle(_)) => 0.5 * (si + dist),
                            _ => dist,
                        };
                        let rl = match opts.rolling_lever {
                            RollingLever::Legacy => lp,
                            RollingLever::ReducedRadius => si,
                        };
                        let wi = wpred[i];
                        (
                            Geometry {
                                n: nrm,
                                overlap: si - dist,
                                lp,
                                ln: 0.0,
                                roll_lp: rl,
                                roll_ln: 0.0,
                                rc: (si * si - lp * lp).max(0.0).sqrt(),
                                sqrt_mu: mu.sqrt(),
                            },
                            Kinematics {
                                u: vq - vpred[i] + lp * nrm.cross(wi),
                                spin_sum: omega[i] + wall_w,
                                v_rot: lp * omega[i].cross(nrm),
                                roll_compliance: lp * rl / ii,
                                twist_rate: (body.omega() + axis_spin.0 - omega[i]).dot(nrm),
                                twist_compliance: 1.0 / ii,
                            },
                            q,
                            bp.material,
                        )
                    })
                }
                BodyGeometry::Sphere { radius: rb, material: mb } => {
                    let rho = body.pos - pos[i];
                    let d2 = rho.length_squared();
                    let rsum = si + rb;
                    if d2 < rsum * rsum && d2 > 0.0 {
                        let dist = d2.sqrt();
                        let nrm = rho / dist;
                        let lp = (si * si - rb * rb + d2) / (2.0 * dist);
                        let ln = dist - lp;
                        let (rl_p, rl_n) = match opts.rolling_lever {
                            RollingLever::Legacy => (lp, ln),
                            RollingLever::ReducedRadius => {
                                let r = si * rb / rsum;
                                (r, r)
                            }
                        };
                        let ib_inv = nrm.dot(body.inv_inertia_world() * nrm);
                        let wi = wpred[i];
                        Some((
                            Geometry {
                                n: nrm,
                                overlap: rsum - dist,
                                lp,
                                ln,
                                roll_lp: rl_p,
                                roll_ln: rl_n,
                                rc: (si * si - lp * lp).max(0.0).sqrt(),
                                sqrt_mu: mu.sqrt(),
                            },
                            Kinematics {
                                u: vb - vpred[i] + ln * nrm.cross(wb) + lp * nrm.cross(wi),
                                spin_sum: omega[i] + body.omega(),
                                v_rot: lp * omega[i].cross(nrm) - ln * body.omega().cross(nrm),
                                roll_compliance: lp * rl_p / ii + ln * rl_n * ib_inv,
                                twist_rate: (body.omega() - omega[i]).dot(nrm),
                                twist_compliance: 1.0 / ii + ib_inv,
                            },
                            pos[i] + lp * nrm,
                            *mb,
                        ))
                    } else {
                        None
                    }
                }
            };
            match res {
                None => {
                    if hk.age != 0 {
                        hk.reset();
                    }
                    out[k] = WallOut::default();
                }
                Some((geom, kin, q, mat)) => {
                    let ratio = geom.overlap / si;
                    d.max_ratio = d.max_ratio.max(ratio);
                    if ratio > warn {
                        d.above += 1;
                    }
                    if ratio > fatal {
                        d.fatal.get_or_insert((i, ratio));
                        out[k] = WallOut::default();
                        break 'eval;
                    }
                    let law = mats.get(material[i], mat);
                    let o: Output = contact::evaluate(law, &opts, &geom, &kin, hk, h);
                    let body_torque = match body.geometry {
                        BodyGeometry::Walls(_) => (q - body.pos).cross(-o.f) + o.tn,
                        BodyGeometry::Sphere { .. } => o.tn,
                    };
                    // A moving body wakes a sleeping grain it touches (a body at rest
                    // still feels the grain's reaction).
                    let wake = grain_asleep && bv[b as usize].length_squared() > sleep.speed2();
                    out[k] = WallOut { f: o.f, tp: o.tp, body_torque, wake };
                }
            }
        }
        // Added to the own-row sums in candidate order, zeros included (the order of a serial
        // apply, so the sums are bit-identical to it).
        let o = &out[k];
        let a = wpart[e0 + k] as usize - base;
        fo[a] += o.f;
        to[a] += o.tp;
        if o.wake {
            wk[a] = 1;
        }
    }
    d
}

/// The per-work-item awake flags (`Scratch::awake`), recomputed from `quiet` unless `valid`;
/// `None` when sleeping is off or `skip` is false (every work item is then taken as awake).
fn awake_items<'a>(
    awake: &'a mut Vec<bool>,
    valid: &mut bool,
    skip: bool,
    quiet: &[u32],
    sleep: Sleep,
) -> Option<&'a [bool]> {
    if !sleep.on() || !skip {
        return None;
    }
    if !*valid || awake.len() != quiet.len().div_ceil(CHUNK) {
        *awake = quiet.par_chunks(CHUNK).map(|q| q.iter().any(|&x| !sleep.asleep(x))).collect();
        *valid = true;
    }
    Some(awake)
}

/// The whole simulation state and the step pipeline.
#[derive(Serialize, Deserialize)]
pub struct World {
    /// Grains.
    pub particles: Particles,
    /// Walls, container and projectile.
    pub bodies: Vec<Body>,
    /// Pair laws.
    pub materials: MaterialTable,
    /// Numerical settings.
    pub cfg: WorldConfig,
    /// Simulated time (s).
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// Neighbour and wall-candidate lists with contact histories.
    pub nl: NeighborList,
    /// Overlap statistics over the run.
    pub overlaps: OverlapStats,
    body_ref: Vec<(DVec3, DQuat)>,
    primed: bool,
    #[serde(skip)]
    scratch: Scratch,
    #[serde(skip)]
    pool: Option<Arc<rayon::ThreadPool>>,
    /// Time spent per stage since creation (not saved in checkpoints).
    #[serde(skip)]
    pub times: StageTimes,
}

impl World {
    /// Assembles a world. Forces are evaluated lazily before the first step.
    pub fn new(particles: Particles, bodies: Vec<Body>, materials: MaterialTable, cfg: WorldConfig) -> Self {
        let nl = NeighborList::new(cfg.skin, cfg.sort_particles);
        let mut w = Self {
            particles,
            bodies,
            materials,
            cfg,
            time: 0.0,
            step: 0,
            nl,
            overlaps: OverlapStats::default(),
            body_ref: Vec::new(),
            primed: false,
            scratch: Scratch::default(),
            pool: None,
            times: StageTimes::default(),
        };
        w.refresh_shapes();
        w
    }

    /// Runs the world's parallel stages on `threads` threads (0 = rayon's global pool).
    pub fn set_threads(&mut self, threads: usize) {
        self.pool = if threads == 0 {
            None
        } else {
            Some(Arc::new(rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("thread pool")))
        };
    }

    /// Serialises the complete state (positions, velocities, histories, lists) for a checkpoint.
    pub fn to_bytes(&self) -> Vec<u8> {
        postcard::to_stdvec(self).expect("world state serialises")
    }

    /// Restores a state written by [`World::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<World, postcard::Error> {
        let mut w: World = postcard::from_bytes(bytes)?;
        w.refresh_shapes();
        w.shrink_to_fit();
        Ok(w)
    }

    /// Releases the spare capacity of the particle arrays and the neighbour lists: call it on a
    /// world decoded from a checkpoint, whose arrays the decoder grew by doubling (up to twice
    /// the heap of the world that was saved). Changes no result.
    pub fn shrink_to_fit(&mut self) {
        self.particles.shrink_to_fit();
        self.nl.shrink_to_fit();
    }

    /// Must be called after bodies are added, removed or re-shaped by hand.
    pub fn refresh_shapes(&mut self) {
        self.scratch.shapes.clear();
        self.scratch.owners.clear();
        self.scratch.body_radius.clear();
        for (b, body) in self.bodies.iter().enumerate() {
            for (k, s) in body.world_shapes().into_iter().enumerate() {
                self.scratch.shapes.push(s);
                self.scratch.owners.push((b as u16, k as u16));
            }
            let r = body.bounding_radius();
            self.scratch.body_radius.push(if r.is_finite() { r } else { 0.0 });
        }
    }

    /// Forces a neighbour-list rebuild at the next step (after adding or deleting particles or
    /// bodies).
    pub fn invalidate(&mut self) {
        self.refresh_shapes();
        self.nl.ref_pos.clear();
        self.nl.wall_particle.clear();
        self.nl.wall_index.clear();
        self.nl.wall_history.clear();
        self.nl.row_start.clear();
        self.primed = false;
    }

    fn in_pool<R: Send>(&mut self, f: impl FnOnce(&mut Self) -> R + Send) -> R {
        match self.pool.clone() {
            Some(p) => p.install(|| f(self)),
            None => f(self),
        }
    }

    /// Advances `n` steps, stopping at the first divergence.
    pub fn run_steps(&mut self, n: u64) -> Result<(), Diverged> {
        self.run_steps_until(n, &|| false).map(|_| ())
    }

    /// Advances up to `n` steps, checking `stop` before each one: returns the steps taken (fewer
    /// than `n` once `stop` says true), stopping at the first divergence. The state after `k`
    /// steps is the same whether or not it stopped there.
    pub fn run_steps_until(&mut self, n: u64, stop: &(dyn Fn() -> bool + Sync)) -> Result<u64, Diverged> {
        self.in_pool(|w| {
            // The particles, bodies or settings may have been changed by hand since the last call.
            w.scratch.awake_valid = false;
            w.scratch.dormant.clear();
            w.scratch.wall_moving_valid = false;
            for k in 0..n {
                if stop() {
                    return Ok(k);
                }
                w.step_inner()?;
            }
            Ok(n)
        })
    }

    /// Advances one step.
    pub fn step(&mut self) -> Result<(), Diverged> {
        self.run_steps(1)
    }

    fn ensure_primed(&mut self) -> Result<(), Diverged> {
        if !self.primed {
            self.refresh_shapes();
            self.rebuild();
            let n = self.particles.len();
            self.scratch.vpred = self.particles.vel.clone();
            self.scratch.wpred = self.particles.omega.clone();
            self.scratch.body_vpred = self.bodies.iter().map(|b| b.vel).collect();
            self.scratch.body_wpred = self.bodies.iter().map(|b| b.omega()).collect();
            debug_assert_eq!(self.scratch.vpred.len(), n);
            self.compute_forces(false)?;
            self.primed = true;
        }
        Ok(())
    }

    fn step_inner(&mut self) -> Result<(), Diverged> {
        self.ensure_primed()?;
        let h = self.cfg.h;
        let g = self.cfg.gravity;
        let t0 = Instant::now();
        // 1–2 and 4 for grains, fused: opening kick, drift, predicted velocity, displacement since
        // the last rebuild, finiteness.
        let (max_d2, bad) = {
            let p = &mut self.particles;
            let s = &mut self.scratch;
            let n = p.len();
            resize_exact(&mut s.vpred, n, DVec3::ZERO);
            resize_exact(&mut s.wpred, n, DVec3::ZERO);
            let refs = (self.nl.ref_pos.len() == n).then_some(&self.nl.ref_pos);
            let (pos, vel, omega) = (&mut p.pos, &mut p.vel, &mut p.omega);
            let (force, torque, mass, radius) = (&p.force, &p.torque, &p.mass, &p.radius);
            let (quiet, sleep) = (&p.quiet, self.cfg.sleep);
            let skip = !s.no_frozen_skip;
            let awake = awake_items(&mut s.awake, &mut s.awake_valid, skip, quiet, sleep);
            pos.par_chunks_mut(CHUNK)
                .zip(vel.par_chunks_mut(CHUNK))
                .zip(omega.par_chunks_mut(CHUNK))
                .zip(s.vpred.par_chunks_mut(CHUNK).zip(s.wpred.par_chunks_mut(CHUNK)))
                .enumerate()
                .map(|(c, (((x, v), w), (vp, wp)))| {
                    let base = c * CHUNK;
                    let mut d2max = 0.0f64;
                    let mut bad = None;
                    if awake.is_some_and(|a| !a[c]) {
                        // Every grain of the work item sleeps.
                        return (if refs.is_some() { 0.0 } else { f64::INFINITY }, None);
                    }
                    for k in 0..x.len() {
                        let i = base + k;
                        if sleep.asleep(quiet[i]) {
                            // At rest: its predicted velocity and spin were set to zero when it
                            // fell asleep (`update_sleep`) and stay so.
                            continue;
                        }
                        let inv_m = 1.0 / mass[i];
                        let dv = 0.5 * h * (force[i] * inv_m + g);
                        let dw = 0.5 * h * torque[i] * (2.5 * inv_m / (radius[i] * radius[i]));
                        v[k] += dv;
                        w[k] += dw;
                        x[k] += h * v[k];
                        vp[k] = v[k] + dv;
                        wp[k] = w[k] + dw;
                        if !x[k].is_finite() {
                            bad.get_or_insert(i);
                        }
                        if let Some(r) = refs {
                            d2max = d2max.max(x[k].distance_squared(r[i]));
                        }
                    }
                    (if refs.is_some() { d2max } else { f64::INFINITY }, bad)
                })
                .reduce(|| (0.0, None), |a, b| (a.0.max(b.0), min_index(a.1, b.1)))
        };
        if let Some(i) = bad {
            return Err(self.diverged(i, "non-finite position".into()));
        }
        let t_next = self.time + h;
        for b in &mut self.bodies {
            match b.dynamics {
                Dynamics::Prescribed(m) => {
                    b.pos = b.pos0 + m.displacement(t_next);
                    b.vel = m.velocity_at(t_next);
                }
                Dynamics::Reactive1D { .. } => {
                    b.vel += 0.5 * h * b.acceleration(g);
                    b.pos += h * b.vel;
                }
                Dynamics::SixDof => {
                    b.vel += 0.5 * h * b.acceleration(g);
                    b.ang_mom += 0.5 * h * b.torque;
                    b.pos += h * b.vel;
                    let w = b.omega();
                    b.orient = (DQuat::from_scaled_axis(h * w) * b.orient).normalize();
                }
            }
        }
        self.time = t_next;
        self.step += 1;
        let t1 = Instant::now();
        self.times.integrate += t1 - t0;

        // 3. neighbour check
        self.refresh_shapes_fast();
        let dp = max_d2.sqrt();
        if 2.0 * dp >= self.cfg.skin || dp + self.max_body_displacement() >= self.cfg.skin {
            self.rebuild();
        }
        {
            let s = &mut self.scratch;
            s.body_vpred.clear();
            s.body_wpred.clear();
            for b in &self.bodies {
                match b.dynamics {
                    Dynamics::Prescribed(_) => {
                        s.body_vpred.push(b.vel);
                        s.body_wpred.push(DVec3::ZERO);
                    }
                    _ => {
                        s.body_vpred.push(b.vel + 0.5 * h * b.acceleration(g));
                        s.body_wpred.push(b.omega_for(b.ang_mom + 0.5 * h * b.torque));
                    }
                }
            }
        }
        self.times.neighbors += t1.elapsed();

        // 5–6. contacts, then the gather fused with the closing kick
        self.compute_forces(true)?;
        for b in &mut self.bodies {
            match b.dynamics {
                Dynamics::Prescribed(_) => {}
                Dynamics::Reactive1D { .. } => b.vel += 0.5 * h * b.acceleration(g),
                Dynamics::SixDof => {
                    b.vel += 0.5 * h * b.acceleration(g);
                    b.ang_mom += 0.5 * h * b.torque;
                }
            }
        }
        Ok(())
    }

    fn diverged(&self, i: usize, reason: String) -> Diverged {
        Diverged { step: self.step, time: self.time, particle: self.particles.id[i], reason }
    }

    /// Update world shapes of moving bodies (prescribed or dynamic) without reallocating.
    fn refresh_shapes_fast(&mut self) {
        let mut w = 0;
        for body in &self.bodies {
            if body.moves() {
                for s in body.world_shapes() {
                    self.scratch.shapes[w] = s;
                    w += 1;
                }
            } else {
                w += body.n_parts();
            }
        }
    }

    fn max_body_displacement(&self) -> f64 {
        self.bodies
            .iter()
            .zip(&self.body_ref)
            .zip(&self.scratch.body_radius)
            .map(|((b, (x0, q0)), r)| {
                let ang = if *r > 0.0 { (b.orient * q0.inverse()).to_axis_angle().1.abs() } else { 0.0 };
                b.pos.distance(*x0) + ang * r
            })
            .fold(0.0, f64::max)
    }

    fn rebuild(&mut self) {
        let perm = self.nl.rebuild(&mut self.particles, &self.scratch.shapes);
        let s = &mut self.scratch;
        // After particles were added or removed (`invalidate`), the predicted velocities are stale
        // and `ensure_primed` recomputes them: only permute ones that belong to these particles.
        // The rows and wall candidates changed; grains re-sorted changed work items.
        s.dormant.clear();
        s.wall_moving_valid = false;
        if perm.is_some() {
            s.awake_valid = false;
        }
        if let Some(perm) = perm.filter(|perm| self.nl.sort_particles && s.vpred.len() == perm.len()) {
            s.vpred = perm.iter().map(|&i| s.vpred[i as usize]).collect();
            s.wpred = perm.iter().map(|&i| s.wpred[i as usize]).collect();
        }
        self.body_ref = self.bodies.iter().map(|b| (b.pos, b.orient)).collect();
    }

    /// Evaluates every contact force at the current positions and predicted velocities; with
    /// `kick`, the closing half-kick of the grains is fused into the final gather.
    fn compute_forces(&mut self, kick: bool) -> Result<(), Diverged> {
        let t0 = Instant::now();
        let h = self.cfg.h;
        let n = self.particles.len();
        let opts = self.cfg.options;
        let (warn, fatal) = (self.cfg.overlap_warn, self.cfg.overlap_fatal);
        let nl = &mut self.nl;
        let p = &mut self.particles;
        let s = &mut self.scratch;
        let mats = &self.materials;
        resize_exact(&mut s.pair_buf, nl.n_cross(), (DVec3::ZERO, DVec3::ZERO));
        resize_exact(&mut s.pair_active, nl.n_cross(), 0);
        resize_exact(&mut s.wake, n, 0);
        let sleep = self.cfg.sleep;
        // A work item is frozen when its grains and every partner of its cross pairs sleep: each
        // of its pairs is then one of two sleeping grains, which contributes nothing (its history
        // is kept), so its rows are skipped whole, with the same result.
        if sleep.on() {
            nl.ensure_sleep_index();
        }
        let skip = !s.no_frozen_skip;
        let item_awake: Vec<bool> = awake_items(&mut s.awake, &mut s.awake_valid, skip, &p.quiet, sleep)
            .map(<[bool]>::to_vec)
            .unwrap_or_default();
        let n_items = n.div_ceil(CHUNK);
        // Likewise per grain: a row whose grain and partners all sleep is skipped, and so is the
        // gather of a grain that sleeps with all its partners (its pairs write nothing).
        if sleep.on() {
            let live = &mut s.live;
            live.clear();
            live.resize(n, u8::from(s.no_frozen_skip));
            if !s.no_frozen_skip {
                let awake_grains = (0..n_items)
                    .filter(|&c| item_awake[c])
                    .flat_map(|c| c * CHUNK..((c + 1) * CHUNK).min(n))
                    .filter(|&i| !sleep.asleep(p.quiet[i]));
                for i in awake_grains {
                    live[i] = 1;
                    for &j in &nl.partner[nl.row(i)] {
                        live[j as usize] = 1;
                    }
                    for &r in &nl.col_row[nl.col_row_start[i] as usize..nl.col_row_start[i + 1] as usize] {
                        live[r as usize] = 1;
                    }
                }
            }
        }
        let frozen: Vec<bool> = (0..n_items)
            .map(|c| {
                !item_awake.is_empty() && !item_awake[c] && nl.item_reach(c).iter().all(|&d| !item_awake[d as usize])
            })
            .collect();
        s.frozen_items += frozen.iter().filter(|&&f| f).count() as u64;
        // The gather of a frozen work item has nothing to add when every work item with a cross
        // pair into it is frozen too: it only wakes the grains its wall contacts woke.
        let mut quiet_gather = frozen.clone();
        if !item_awake.is_empty() {
            for c in (0..frozen.len()).filter(|&c| !frozen[c]) {
                for &d in nl.item_reach(c) {
                    quiet_gather[d as usize] = false;
                }
            }
        }
        // Dormant work items (see `Scratch::dormant`) need neither their contact phase nor
        // their gather: everything either would write is zero already. A wall candidate on a
        // moving body is evaluated whatever its grain does, so its work item is never dormant.
        if !s.wall_moving_valid || s.wall_moving.len() != n_items {
            let owners = &s.owners;
            let moving = |e: usize| self.bodies[owners[nl.wall_index[e] as usize].0 as usize].moves();
            s.wall_moving = vec![false; n_items];
            for (e, &i) in nl.wall_particle.iter().enumerate() {
                if moving(e) {
                    s.wall_moving[i as usize / CHUNK] = true;
                }
            }
            s.wall_moving_valid = true;
        }
        let dormant: Vec<bool> =
            (0..n_items).map(|c| frozen[c] && s.dormant.get(c) == Some(&true) && !s.wall_moving[c]).collect();
        s.dormant_items += dormant.iter().filter(|&&d| d).count() as u64;

        // Phase A: rows in parallel. Split histories and buffers at chunk boundaries. Only cross
        // pairs in contact write their partner-side force into the buffer; `pair_active` flags them.
        let mut hist_parts: Vec<&mut [History]> = Vec::new();
        let mut buf_parts: Vec<(&mut [PairOut], &mut [u8])> = Vec::new();
        {
            let mut hrest: &mut [History] = &mut nl.history;
            let mut brest: &mut [PairOut] = &mut s.pair_buf;
            let mut arest: &mut [u8] = &mut s.pair_active;
            let mut start = 0usize;
            for c in 0..n.div_ceil(CHUNK) {
                let end = nl.row_start[((c + 1) * CHUNK).min(n)] as usize;
                let cross = (nl.cross_start[c + 1] - nl.cross_start[c]) as usize;
                let (h1, h2) = std::mem::take(&mut hrest).split_at_mut(end - start);
                let (b1, b2) = std::mem::take(&mut brest).split_at_mut(cross);
                let (a1, a2) = std::mem::take(&mut arest).split_at_mut(cross);
                hist_parts.push(h1);
                buf_parts.push((b1, a1));
                hrest = h2;
                brest = b2;
                arest = a2;
                start = end;
            }
        }
        // The wall candidates (sorted by grain) of each work item, with their histories and
        // output slots.
        let m = nl.wall_particle.len();
        resize_exact(&mut s.wall_buf, m, WallOut::default());
        let mut wall_parts: Vec<(usize, &mut [History], &mut [WallOut])> = Vec::new();
        {
            let mut hrest: &mut [History] = &mut nl.wall_history;
            let mut orest: &mut [WallOut] = &mut s.wall_buf;
            let mut start = 0usize;
            for c in 0..n.div_ceil(CHUNK) {
                let end = start + nl.wall_particle[start..].partition_point(|&i| (i as usize) < (c + 1) * CHUNK);
                let (h1, h2) = std::mem::take(&mut hrest).split_at_mut(end - start);
                let (o1, o2) = std::mem::take(&mut orest).split_at_mut(end - start);
                wall_parts.push((start, h1, o1));
                hrest = h2;
                orest = o2;
                start = end;
            }
            debug_assert_eq!(start, m, "wall candidates must be sorted by grain");
        }
        let inp = PairInputs {
            pos: &p.pos,
            radius: &p.radius,
            mass: &p.mass,
            material: &p.material,
            vpred: &s.vpred,
            wpred: &s.wpred,
            omega: &p.omega,
            quiet: &p.quiet,
            live: &s.live,
            row_slot: &nl.row_slot,
            row_start: &nl.row_start,
            partner: &nl.partner,
            mats,
            opts,
            h,
            warn,
            fatal,
            sleep,
            wall_particle: &nl.wall_particle,
            wall_index: &nl.wall_index,
            bodies: &self.bodies,
            shapes: &s.shapes,
            owners: &s.owners,
            body_vpred: &s.body_vpred,
            body_wpred: &s.body_wpred,
        };
        // Each work item: its rows, then its grains' wall candidates (added to the own-row sums
        // in candidate order). The thread time of each part apportions the phase's wall time
        // between the pair and wall stages.
        let (diag, rows_t, walls_t) = p
            .force
            .par_chunks_mut(CHUNK)
            .zip(p.torque.par_chunks_mut(CHUNK))
            .zip(hist_parts.into_par_iter().zip(buf_parts.into_par_iter()))
            .zip(s.wake.par_chunks_mut(CHUNK).zip(wall_parts.into_par_iter()))
            .enumerate()
            .map(|(c, (((fo, to), (hist, (buf, act))), (wk, (e0, whist, wout))))| {
                if dormant[c] {
                    return (ChunkDiag::NONE, Duration::ZERO, Duration::ZERO);
                }
                let t = Instant::now();
                let d = if frozen[c] {
                    fo.fill(DVec3::ZERO);
                    to.fill(DVec3::ZERO);
                    act.fill(0);
                    wk.fill(0);
                    ChunkDiag::NONE
                } else if sleep.on() {
                    pair_rows::<true>(&inp, c, fo, to, hist, buf, act, wk)
                } else {
                    pair_rows::<false>(&inp, c, fo, to, hist, buf, act, wk)
                };
                let tw = Instant::now();
                let dw = wall_rows(&inp, c, e0, fo, to, whist, wout, wk);
                (d.merge(dw), tw - t, tw.elapsed())
            })
            .reduce(
                || (ChunkDiag::NONE, Duration::ZERO, Duration::ZERO),
                |a, b| (a.0.merge(b.0), a.1 + b.1, a.2 + b.2),
            );

        let t1 = Instant::now();
        // The body side of the wall contacts, serial in candidate order.
        for b in self.bodies.iter_mut() {
            b.force = DVec3::ZERO;
            b.torque = DVec3::ZERO;
        }
        // Dormant work items' outputs are zero: their candidates are left out.
        let wp = &self.nl.wall_particle;
        let mut e = 0;
        while e < wp.len() {
            let c = wp[e] as usize / CHUNK;
            let end = e + wp[e..].partition_point(|&i| i as usize / CHUNK == c);
            if !dormant[c] {
                for (k, o) in self.scratch.wall_buf[e..end].iter().enumerate() {
                    let (b, _) = self.scratch.owners[self.nl.wall_index[e + k] as usize];
                    let body = &mut self.bodies[b as usize];
                    body.force -= o.f;
                    body.torque += o.body_torque;
                }
            }
            e = end;
        }
        let t2 = Instant::now();
        let phase = (t1 - t0).as_secs_f64();
        let busy = (rows_t + walls_t).as_secs_f64();
        let wall_share = if busy > 0.0 { walls_t.as_secs_f64() / busy } else { 0.0 };
        self.times.walls += Duration::from_secs_f64(phase * wall_share) + (t2 - t1);
        self.times.pairs += Duration::from_secs_f64(phase * (1.0 - wall_share));

        // Phase B: gather the partner side of the cross pairs in pair order, then the closing kick.
        // Per work item: the first grain whose velocity is not finite, and whether a grain woke.
        let gathered: Vec<(Option<usize>, bool)> = {
            let p = &mut self.particles;
            let nl = &self.nl;
            let (col_start, col_slot) = (&nl.col_start, &nl.col_slot);
            let buf = &self.scratch.pair_buf;
            let active = &self.scratch.pair_active;
            let wake = &self.scratch.wake;
            let live = &self.scratch.live;
            let g = self.cfg.gravity;
            let sleep = self.cfg.sleep;
            let (mass, radius) = (&p.mass, &p.radius);
            p.force
                .par_chunks_mut(CHUNK)
                .zip(p.torque.par_chunks_mut(CHUNK))
                .zip(p.vel.par_chunks_mut(CHUNK).zip(p.omega.par_chunks_mut(CHUNK)))
                .zip(p.quiet.par_chunks_mut(CHUNK))
                .enumerate()
                .map(|(c, (((fo, to), (v, w)), q))| {
                    let base = c * CHUNK;
                    let mut bad = None;
                    let mut woke = false;
                    if quiet_gather[c] {
                        if dormant[c] {
                            return (None, false);
                        }
                        for a in (0..fo.len()).filter(|&a| kick && wake[base + a] != 0) {
                            q[a] = 0;
                            fo[a] = -mass[base + a] * g;
                            to[a] = DVec3::ZERO;
                            woke = true;
                        }
                        return (None, woke);
                    }
                    for a in 0..fo.len() {
                        let j = base + a;
                        if sleep.on() && live[j] == 0 {
                            // Asleep with all its partners: only its wall contacts can wake it.
                            if kick && wake[j] != 0 {
                                q[a] = 0;
                                fo[a] = -mass[j] * g;
                                to[a] = DVec3::ZERO;
                                woke = true;
                            }
                            continue;
                        }
                        let mut f = fo[a];
                        let mut t = to[a];
                        let column = &col_slot[col_start[j] as usize..col_start[j + 1] as usize];
                        for &k in column {
                            if active[k as usize] != 0 {
                                let (bf, bt) = buf[k as usize];
                                f += bf;
                                t += bt;
                            }
                        }
                        fo[a] = f;
                        to[a] = t;
                        if kick && sleep.asleep(q[a]) {
                            // Asleep: not integrated. Woken by a contact this step, it starts from
                            // rest in equilibrium (stored force −m g) at the next step.
                            if wake[j] != 0 || column.iter().any(|&k| active[k as usize] == 2) {
                                q[a] = 0;
                                fo[a] = -mass[j] * g;
                                to[a] = DVec3::ZERO;
                                woke = true;
                            }
                            continue;
                        }
                        if kick {
                            let inv_m = 1.0 / mass[j];
                            v[a] += 0.5 * h * (f * inv_m + g);
                            w[a] += 0.5 * h * t * (2.5 * inv_m / (radius[j] * radius[j]));
                            if bad.is_none() && !(v[a].is_finite() && w[a].is_finite()) {
                                bad = Some(j);
                            }
                        }
                    }
                    (bad, woke)
                })
                .collect()
        };
        self.times.pairs += t2.elapsed();
        if let Some(i) = gathered.iter().fold(None, |a, g| min_index(a, g.0)) {
            return Err(self.diverged(i, "non-finite velocity or spin".into()));
        }
        let s = &mut self.scratch;
        s.dormant.clear();
        if !item_awake.is_empty() {
            s.dormant.extend((0..n_items).map(|c| frozen[c] && quiet_gather[c] && !gathered[c].1));
        }
        if kick && self.cfg.sleep.on() {
            let woke: Vec<bool> = gathered.iter().map(|g| g.1).collect();
            self.update_sleep(&woke);
        }

        let total = diag;
        self.overlaps.max_ratio = self.overlaps.max_ratio.max(total.max_ratio);
        self.overlaps.above_warn += total.above;
        if let Some((i, r)) = total.fatal {
            return Err(self.diverged(
                i,
                format!(
                    "overlap {:.1} % of the smaller radius exceeds the fatal limit {:.0} %",
                    r * 100.0,
                    fatal * 100.0
                ),
            ));
        }
        Ok(())
    }

    /// After the closing kick: counts each awake grain's quiet steps (its centre within the sleep
    /// distance of its anchor; otherwise the anchor moves to it and the count restarts) and stops
    /// the grains whose count reaches the sleep length. Per grain, so the same for any threads.
    ///
    /// `woke`: per work item, whether the gather woke one of its grains. A work item with no
    /// grain awake before the gather and none woken by it is skipped; the per-item awake flags
    /// are updated.
    fn update_sleep(&mut self, woke: &[bool]) {
        let sleep = self.cfg.sleep;
        let p = &mut self.particles;
        if p.anchor.len() != p.len() {
            p.anchor = p.pos.clone();
        }
        let d = sleep.speed * sleep.steps as f64 * self.cfg.h;
        let d2 = d * d;
        let s = &mut self.scratch;
        let n_items = p.len().div_ceil(CHUNK);
        let tracked = s.awake_valid && s.awake.len() == n_items && woke.len() == n_items;
        let mut awake = std::mem::take(&mut s.awake);
        awake.resize(n_items, true);
        p.quiet
            .par_chunks_mut(CHUNK)
            .zip(p.anchor.par_chunks_mut(CHUNK))
            .zip(p.vel.par_chunks_mut(CHUNK).zip(p.omega.par_chunks_mut(CHUNK)))
            .zip(p.pos.par_chunks(CHUNK).zip(s.vpred.par_chunks_mut(CHUNK).zip(s.wpred.par_chunks_mut(CHUNK))))
            .zip(awake.par_iter_mut().enumerate())
            .for_each(|((((q, an), (v, w)), (x, (vp, wp))), (c, aw))| {
                if tracked && !*aw && !woke[c] {
                    // Asleep, every grain of it, before and after the gather.
                    return;
                }
                for a in 0..q.len() {
                    if sleep.asleep(q[a]) {
                        continue;
                    }
                    if (x[a] - an[a]).length_squared() <= d2 {
                        q[a] += 1;
                        if q[a] >= sleep.steps {
                            // Asleep from now: at rest, and so seen by its contacts.
                            v[a] = DVec3::ZERO;
                            w[a] = DVec3::ZERO;
                            vp[a] = DVec3::ZERO;
                            wp[a] = DVec3::ZERO;
                        }
                    } else {
                        an[a] = x[a];
                        q[a] = 0;
                    }
                }
                *aw = q.iter().any(|&x| !sleep.asleep(x));
            });
        s.awake = awake;
        s.awake_valid = true;
    }

    /// Energy budget at the current state (J). Spring energy counts contacts active last step.
    pub fn energy(&self) -> Energy {
        let p = &self.particles;
        let g = self.cfg.gravity;
        let mut e = Energy::default();
        for i in 0..p.len() {
            e.kinetic += 0.5 * p.mass[i] * p.vel[i].length_squared();
            e.rotational += 0.5 * p.inertia(i) * p.omega[i].length_squared();
            e.gravitational -= p.mass[i] * g.dot(p.pos[i]);
        }
        for i in 0..self.nl.row_start.len().saturating_sub(1) {
            for k in self.nl.row(i) {
                let j = self.nl.partner[k] as usize;
                let x = p.radius[i] + p.radius[j] - p.pos[i].distance(p.pos[j]);
                if x > 0.0 {
                    let law = self.materials.get(p.material[i], p.material[j]);
                    e.spring += contact::spring_energy(law, x, &self.nl.history[k]);
                }
            }
        }
        for (k, &i) in self.nl.wall_particle.iter().enumerate() {
            let i = i as usize;
            let w = self.nl.wall_index[k] as usize;
            let (b, part) = self.scratch.owners[w];
            let body = &self.bodies[b as usize];
            let (x, mat) = match &body.geometry {
                BodyGeometry::Walls(parts) => match self.scratch.shapes[w].closest_point(p.pos[i], p.radius[i]) {
                    Some(q) => (p.radius[i] - q.distance(p.pos[i]), parts[part as usize].material),
                    None => (0.0, 0),
                },
                BodyGeometry::Sphere { radius, material } => {
                    (p.radius[i] + radius - p.pos[i].distance(body.pos), *material)
                }
            };
            if x > 0.0 {
                let law = self.materials.get(p.material[i], mat);
                e.spring += contact::spring_energy(law, x, &self.nl.wall_history[k]);
            }
        }
        for b in &self.bodies {
            e.bodies += b.kinetic_energy();
            if b.is_dynamic() {
                e.gravitational -= b.mass * g.dot(b.pos);
            }
        }
        e
    }

    /// Translational plus rotational kinetic energy of the grains (J), summed in fixed chunks.
    pub fn kinetic_energy(&self) -> f64 {
        self.chunked_sum(|p, i| {
            0.5 * p.mass[i]
                * (p.vel[i].length_squared() + 0.4 * p.radius[i] * p.radius[i] * p.omega[i].length_squared())
        })
    }

    /// Translational kinetic energy of the grains (J). Spins about contact normals are undamped
    /// when μ_t = 0 and persist in a bed at rest, so "at rest" tests use this one.
    pub fn translational_ke(&self) -> f64 {
        self.chunked_sum(|p, i| 0.5 * p.mass[i] * p.vel[i].length_squared())
    }

    fn chunked_sum(&self, f: impl Fn(&Particles, usize) -> f64 + Sync) -> f64 {
        let p = &self.particles;
        let parts: Vec<f64> = (0..p.len().div_ceil(CHUNK))
            .into_par_iter()
            .map(|c| (c * CHUNK..((c + 1) * CHUNK).min(p.len())).map(|i| f(p, i)).sum::<f64>())
            .collect();
        parts.iter().sum()
    }

    /// A hash of the complete particle and body state (positions, velocities, spins, forces),
    /// in id order, for determinism checks.
    pub fn state_hash(&self) -> String {
        let mut hasher = crate::provenance::Hasher::new();
        let p = &self.particles;
        for i in p.order_by_id() {
            hasher.update(p.id[i].to_le_bytes());
            for v in [p.pos[i], p.vel[i], p.omega[i], p.force[i], p.torque[i]] {
                for c in v.to_array() {
                    hasher.update_f64(c);
                }
            }
        }
        for b in &self.bodies {
            for v in [b.pos, b.vel, b.ang_mom, b.force] {
                for c in v.to_array() {
                    hasher.update_f64(c);
                }
            }
        }
        hasher.update(self.step.to_le_bytes());
        hasher.hex()
    }

    /// Heap memory held by particles, lists and scratch buffers (bytes), by component.
    pub fn heap_breakdown(&self) -> HeapBreakdown {
        let s = &self.scratch;
        let v3 = std::mem::size_of::<DVec3>();
        HeapBreakdown {
            particles: self.particles.heap_bytes(),
            predicted: (s.vpred.capacity() + s.wpred.capacity()) * v3 + s.wake.capacity() + s.live.capacity(),
            rebuild_ref: self.nl.ref_pos_bytes(),
            pair_index: self.nl.pair_index_bytes(),
            pair_history: self.nl.pair_history_bytes(),
            pair_buffer: s.pair_buf.capacity() * std::mem::size_of::<PairOut>() + s.pair_active.capacity(),
            walls: self.nl.wall_bytes() + s.wall_buf.capacity() * std::mem::size_of::<WallOut>(),
        }
    }

    /// Heap memory held by particles, lists and scratch buffers (bytes).
    pub fn heap_bytes(&self) -> usize {
        self.heap_breakdown().total()
    }

    /// Share of the grains asleep now (dimensionless, 0–1; 0 with sleeping off or no grains).
    pub fn asleep_fraction(&self) -> f64 {
        let sleep = self.cfg.sleep;
        let n = self.particles.quiet.iter().filter(|&&q| sleep.asleep(q)).count();
        n as f64 / self.particles.len().max(1) as f64
    }

    /// Work items (of 512 grains) whose pairs were skipped because their grains and all their
    /// partners slept, summed over the steps so far (a sleeping diagnostic; not checkpointed).
    pub fn frozen_item_steps(&self) -> u64 {
        self.scratch.frozen_items
    }

    /// Frozen work items that were also dormant, their contact phase and gather skipped whole
    /// (frozen at the step before too, with nothing woken and nothing written to them), summed
    /// over the steps so far (a sleeping diagnostic; not checkpointed).
    pub fn dormant_item_steps(&self) -> u64 {
        self.scratch.dormant_items
    }

    /// Whether the rows and gathers of sleeping grains whose partners all sleep, and of frozen
    /// work items, are skipped (the default) or evaluated pair by pair; both give the same state,
    /// bit for bit.
    pub fn set_frozen_skip(&mut self, on: bool) {
        self.scratch.no_frozen_skip = !on;
    }

    /// Ensures forces are evaluated for the current state (for inspection before the first step).
    pub fn prime(&mut self) -> Result<(), Diverged> {
        self.in_pool(|w| w.ensure_primed())
    }
}
