//! The run directory every engine leaves behind, and the one way its result is built from
//! the final state (so native and external runs report the same numbers computed the same way):
//!
//! ```text
//! runs/<case>/<engine>/
//!   result.json   metrics + provenance + status (ok | failed | diverged | interrupted)
//!   series.csv    t, tip height, v_z, F_z, depth, ejected mass, kinetic energy
//!   snapshots/    grain states (CSV, exact) and VTK files for ParaView
//!   case.json     the resolved case (used by --resume)
//!   checkpoint.bin  the complete state at the last checkpoint (native engine)
//! ```
//! Every file is written atomically.

pub mod vtk;

use crate::bed::Packing;
use crate::case::Case;
use crate::engine::Particles;
use crate::metrics::{self, Crossing};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Errors while writing or reading a run directory, or running a case.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Writing or reading the run directory failed.
    #[error("{path}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// A checkpoint or case file in the run directory is unreadable.
    #[error("{path}: {message}")]
    Format {
        /// File.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The bed could not be loaded.
    #[error(transparent)]
    Bed(#[from] crate::bed::BedError),
}

/// Outcome of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Finished; the metrics are valid.
    Ok,
    /// The engine failed (crash, error in its log, missing output).
    Failed,
    /// The native engine stopped on a NaN or a fatal overlap.
    Diverged,
    /// Stopped by a stop request (a signal) before the end: an interim result of the state at the
    /// checkpoint; `ejecta run --resume` continues the run. Not a finished result.
    Interrupted,
}

/// Provenance of a run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// Engine: native, liggghts or yade.
    pub engine: String,
    /// Engine version string.
    pub engine_version: String,
    /// ejecta version.
    pub ejecta_version: String,
    /// git revision of ejecta's source.
    pub git_rev: String,
    /// Hash of the resolved case.
    pub case_hash: String,
    /// Hash of the bed recipe.
    pub bed_recipe_hash: String,
    /// Content hash of the bed file.
    pub bed_content_hash: String,
    /// Threads (native) or MPI ranks / OpenMP threads (external).
    pub threads: usize,
    /// When the run started (UTC).
    pub started_utc: String,
    /// Command line.
    pub command: String,
    /// True if the run was resumed from a checkpoint at least once.
    pub resumed: bool,
}

/// One row of series.csv.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeriesRow {
    /// Simulated time (s).
    pub t_s: f64,
    /// Height of the projectile tip (m).
    pub tip_z_m: f64,
    /// Projectile velocity along z (m/s).
    pub vz_m_s: f64,
    /// Contact force on the projectile along z (N).
    pub fz_n: f64,
    /// Penetration depth of the tip below the initial surface (mm).
    pub depth_mm: f64,
    /// Ejected mass so far, paper criterion (g).
    pub ejected_g: f64,
    /// Kinetic energy of the grains (J).
    pub kinetic_j: f64,
}

/// Distribution of ejecta as they rise through the rim plane.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EjectaStats {
    /// Grains seen crossing the rim plane upward inside the container.
    pub n_crossings: usize,
    /// Median launch speed (m/s); NaN (`null`) without crossings.
    #[serde(with = "crate::nan_null")]
    pub median_speed_m_s: f64,
    /// Median launch angle above the horizontal (degrees); NaN (`null`) without crossings.
    #[serde(with = "crate::nan_null")]
    pub median_angle_deg: f64,
    /// Every crossing.
    pub crossings: Vec<Crossing>,
}

/// result.json.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// Case name.
    pub case: String,
    /// ok | failed | diverged.
    pub status: Status,
    /// Failure or divergence detail.
    pub failure: Option<String>,
    /// Why the run stopped: `fate_decided`, `max_time`, or the failure.
    pub stop_reason: String,
    /// Ejected mass, paper criterion (g).
    pub ejected_mass_g: f64,
    /// Ejected grains.
    pub ejected_grains: usize,
    /// Final penetration depth of the tip below the initial surface (mm); NaN (`null`) if no
    /// sample was taken.
    #[serde(with = "crate::nan_null")]
    pub penetration_depth_mm_final: f64,
    /// Largest penetration depth (mm).
    pub penetration_depth_mm_max: f64,
    /// Global packing fraction of the bed before impact.
    pub packing_fraction_global: f64,
    /// Core packing fraction before impact; NaN (`null`) for a bed too small to have a core.
    #[serde(with = "crate::nan_null")]
    pub packing_fraction_core: f64,
    /// Initial surface height (m).
    pub surface_height_m: f64,
    /// Grains in the bed.
    pub n_grains: usize,
    /// Steps taken.
    pub steps: u64,
    /// Simulated time (s).
    pub sim_time_s: f64,
    /// Wall-clock time (s), summed over resumed segments.
    pub wall_time_s: f64,
    /// Grains × steps / wall time.
    pub particle_steps_per_s: f64,
    /// Largest overlap seen, percent of the smaller radius.
    pub max_overlap_percent: f64,
    /// Contact-steps with overlap above 3 % of the smaller radius (external engines: grain–grain
    /// contacts above 3 %, counted over the dumped frames only).
    pub overlaps_above_3_percent: u64,
    /// Grains the engine deleted because they left its simulation box (LIGGGHTS); they are counted
    /// as ejected (they can only leave the box far outside the container).
    #[serde(default)]
    pub lost_grains: usize,
    /// Crater profile after impact: (r mm, surface height change mm).
    pub crater_profile_mm: Vec<[f64; 2]>,
    /// Ejecta launch statistics.
    pub ejecta: EjectaStats,
    /// SHA-256 of the complete final state (positions, velocities, spins, forces, bodies), for
    /// determinism and resume checks; empty for external engines.
    pub final_state_hash: String,
    /// Peak resident memory (bytes) of an external code's processes during the run
    /// ([`crate::external::ProcessEnd::peak_rss_bytes`]); `None` for native runs, whose memory
    /// `ejecta bench` reports by component, for LIGGGHTS ranks started by `srun` (processes of
    /// Slurm's step daemon), and for results written before the field existed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub peak_rss_bytes: Option<u64>,
    /// The stop-rule check of a run continued past the moment its stop rule fired
    /// (`ejecta run --check-stop`); `None` otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_check: Option<StopCheck>,
    /// Provenance.
    pub provenance: Provenance,
}

/// A run continued past the moment its stop rule fired, to `run.max_time`: what the rule would
/// have reported, and every grain whose fate changed afterwards.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StopCheck {
    /// The stop rule checked (`rest`, `energy`, `reach`).
    pub rule: String,
    /// When the rule fired (s); `None` if it never did before `run.max_time`.
    pub fired_at_s: Option<f64>,
    /// Step at which it fired.
    pub fired_at_step: Option<u64>,
    /// Ejected mass when it fired (g).
    pub ejected_mass_at_fire_g: Option<f64>,
    /// Penetration depth when it fired (mm).
    pub penetration_depth_at_fire_mm: Option<f64>,
    /// Ids of the grains counted as ejected when it fired.
    pub ejected_at_fire: Vec<u32>,
    /// Grains counted as ejected at the end that were not when the rule fired.
    pub left_after: Vec<u32>,
    /// Grains counted as ejected when the rule fired that were not at the end.
    pub returned_after: Vec<u32>,
}

impl StopCheck {
    /// True if the rule fired and no grain's fate changed after it.
    pub fn held(&self) -> bool {
        self.fired_at_s.is_some() && self.left_after.is_empty() && self.returned_after.is_empty()
    }
}

/// Writes series.csv.
pub fn write_series(path: &Path, rows: &[SeriesRow]) -> Result<(), RunError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(|e| RunError::Format { path: path.to_path_buf(), message: e.to_string() })?;
    }
    let bytes = w.into_inner().map_err(|e| RunError::Format { path: path.to_path_buf(), message: e.to_string() })?;
    write_file(path, &bytes)
}

/// Reads series.csv.
pub fn read_series(path: &Path) -> Result<Vec<SeriesRow>, RunError> {
    let mut r = csv::Reader::from_path(path)
        .map_err(|e| RunError::Format { path: path.to_path_buf(), message: e.to_string() })?;
    r.deserialize()
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| RunError::Format { path: path.to_path_buf(), message: e.to_string() })
}

/// Writes a file atomically, mapping errors.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    crate::atomic::write(path, bytes).map_err(|e| RunError::Io { path: path.to_path_buf(), source: e })
}

/// The name of a run's checkpoint in its directory.
pub const CHECKPOINT: &str = "checkpoint.bin";

/// The name of a run's checkpoint stored gzip-compressed (as committed with a run under way).
pub const CHECKPOINT_GZ: &str = "checkpoint.bin.gz";

/// Whether `dir` holds a checkpoint, plain or gzip-compressed ([`CHECKPOINT_GZ`]).
pub fn has_checkpoint(dir: &Path) -> bool {
    dir.join(CHECKPOINT).exists() || dir.join(CHECKPOINT_GZ).exists()
}

/// The bytes of the checkpoint in `dir`: `checkpoint.bin`, or else `checkpoint.bin.gz`
/// decompressed in memory (the directory is left as it is).
pub fn read_checkpoint(dir: &Path) -> Result<Vec<u8>, RunError> {
    use std::io::Read;
    let (plain, gz) = (dir.join(CHECKPOINT), dir.join(CHECKPOINT_GZ));
    if plain.exists() || !gz.exists() {
        return std::fs::read(&plain).map_err(|e| RunError::Io { path: plain, source: e });
    }
    let io = |e| RunError::Io { path: gz.clone(), source: e };
    let mut bytes = Vec::new();
    flate2::read::GzDecoder::new(std::fs::File::open(&gz).map_err(io)?).read_to_end(&mut bytes).map_err(io)?;
    Ok(bytes)
}

/// Removes the checkpoint of the run in `dir`, plain and compressed (a finished run keeps
/// neither).
pub fn remove_checkpoint(dir: &Path) {
    for name in [CHECKPOINT, CHECKPOINT_GZ] {
        let _ = std::fs::remove_file(dir.join(name));
    }
}

/// Removes the files an earlier run left in `dir` that a run starting there afresh would
/// otherwise have taken for its own until it writes them (by `status`, or by a resume after a
/// kill): result.json, series.csv and the checkpoint.
pub fn remove_earlier_run(dir: &Path) {
    for name in ["result.json", "series.csv"] {
        let _ = std::fs::remove_file(dir.join(name));
    }
    remove_checkpoint(dir);
}

/// Makes a compressed checkpoint usable: when `dir` has `checkpoint.bin.gz` but no
/// `checkpoint.bin`, decompresses it into `checkpoint.bin` (written atomically) and removes the
/// compressed file, which the run's next checkpoint would leave stale. Returns whether it did.
/// The checkpoint's own checks (tag, length, checksum) apply when it is read.
pub fn unpack_checkpoint(dir: &Path) -> Result<bool, RunError> {
    let (plain, gz) = (dir.join(CHECKPOINT), dir.join(CHECKPOINT_GZ));
    if plain.exists() || !gz.exists() {
        return Ok(false);
    }
    write_file(&plain, &read_checkpoint(dir)?)?;
    std::fs::remove_file(&gz).map_err(|e| RunError::Io { path: gz.clone(), source: e })?;
    Ok(true)
}

/// Writes result.json.
pub fn write_result(dir: &Path, r: &RunResult) -> Result<(), RunError> {
    let json = serde_json::to_string_pretty(r).expect("result serialises");
    write_file(&dir.join("result.json"), json.as_bytes())
}

/// Reads result.json.
pub fn read_result(dir: &Path) -> Result<RunResult, RunError> {
    let path = dir.join("result.json");
    let text = std::fs::read_to_string(&path).map_err(|e| RunError::Io { path: path.clone(), source: e })?;
    serde_json::from_str(&text).map_err(|e| RunError::Format { path, message: e.to_string() })
}

/// Writes a grain snapshot as exact CSV and as VTK.
pub fn write_snapshot(
    dir: &Path,
    label: &str,
    p: &Particles,
    initial: &dyn Fn(u32) -> Option<glam::DVec3>,
) -> Result<(), RunError> {
    let snap = dir.join("snapshots");
    write_file(&snap.join(format!("{label}.csv")), crate::bed::grains_csv(p).as_bytes())?;
    write_file(&snap.join(format!("{label}.vtk")), vtk::grains_vtk(p, label, initial).as_bytes())
}

/// Median of a list (NaN if empty).
pub fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) }
}

/// What any engine hands to the metrics layer at the end of a run; [`build_result`] turns it into
/// result.json, so native and external runs report the same numbers computed the same way.
pub struct RunRecord<'a> {
    /// The case.
    pub case: &'a Case,
    /// Initial position (m) of a grain by id, for the crater profile.
    pub initial: &'a dyn Fn(u32) -> Option<DVec3>,
    /// Grain states at the end of the run.
    pub final_state: &'a Particles,
    /// The series, in time order.
    pub series: &'a [SeriesRow],
    /// Rim crossings seen (by the tracker, at every state the engine exposed).
    pub crossings: &'a [Crossing],
    /// Packing and initial surface of the bed.
    pub packing: Packing,
    /// Largest penetration depth (m).
    pub depth_max: f64,
    /// Grains in the bed at t = 0.
    pub n_grains: usize,
    /// Steps taken.
    pub steps: u64,
    /// Simulated time (s).
    pub sim_time: f64,
    /// Wall-clock time (s).
    pub wall_time: f64,
    /// Largest overlap seen, fraction of the smaller radius.
    pub max_overlap_ratio: f64,
    /// Overlaps above 3 % (see [`RunResult::overlaps_above_3_percent`]).
    pub overlaps_above_warn: u64,
    /// Grains that left the engine's box: count and total mass (kg); counted as ejected.
    pub lost: (usize, f64),
    /// Final-state hash (empty for external engines).
    pub final_state_hash: String,
    /// ok | failed | diverged.
    pub status: Status,
    /// Failure detail.
    pub failure: Option<String>,
    /// Why the run stopped.
    pub stop_reason: String,
    /// Provenance.
    pub provenance: Provenance,
}

/// result.json from a run record: ejected mass by the paper criterion (plus lost grains), depths
/// from the series, the crater profile (surface change against distance from the impact axis),
/// ejecta launch statistics and throughput.
pub fn build_result(r: &RunRecord) -> RunResult {
    let case = r.case;
    let c = case.container();
    let w = r.final_state;
    let tally = metrics::ejected(w, &c, r.initial);
    let last = r.series.last().copied();
    let d = case.bed.grain_diameter;
    // Crater: change of the surface height against distance from the impact axis, over the grains
    // present at the end.
    let before = {
        let mut p0 = w.clone();
        for i in 0..p0.len() {
            if let Some(x) = (r.initial)(p0.id[i]) {
                p0.pos[i] = x;
            }
        }
        metrics::crater_profile(&p0, case.impact_point, d, case.bed.container_radius)
    };
    let after = metrics::crater_profile(w, case.impact_point, d, case.bed.container_radius);
    let crater: Vec<[f64; 2]> = before
        .iter()
        .filter_map(|b| after.iter().find(|a| (a.0 - b.0).abs() < 1e-12).map(|a| [b.0 * 1e3, (a.1 - b.1) * 1e3]))
        .collect();
    let cr = r.crossings;
    RunResult {
        case: case.name.clone(),
        status: r.status,
        failure: r.failure.clone(),
        stop_reason: r.stop_reason.clone(),
        ejected_mass_g: (tally.mass + r.lost.1) * 1e3,
        ejected_grains: tally.n_out + tally.n_flying + r.lost.0,
        penetration_depth_mm_final: last.map_or(f64::NAN, |x| x.depth_mm),
        penetration_depth_mm_max: r.depth_max * 1e3,
        packing_fraction_global: r.packing.global,
        packing_fraction_core: r.packing.core,
        surface_height_m: r.packing.surface_height,
        n_grains: r.n_grains,
        steps: r.steps,
        sim_time_s: r.sim_time,
        wall_time_s: r.wall_time,
        particle_steps_per_s: r.n_grains as f64 * r.steps as f64 / r.wall_time.max(1e-9),
        max_overlap_percent: r.max_overlap_ratio * 100.0,
        overlaps_above_3_percent: r.overlaps_above_warn,
        lost_grains: r.lost.0,
        crater_profile_mm: crater,
        final_state_hash: r.final_state_hash.clone(),
        peak_rss_bytes: None,
        stop_check: None,
        ejecta: EjectaStats {
            n_crossings: cr.len(),
            median_speed_m_s: median(cr.iter().map(|k| k.speed).collect()),
            median_angle_deg: median(cr.iter().map(|k| k.angle_deg).collect()),
            crossings: cr.to_vec(),
        },
        provenance: r.provenance.clone(),
    }
}

/// A result with status `failed`: no metrics (NaN/zero), the reason and the log's tail in
/// `failure`. Never a pass.
pub fn failed_result(case: &Case, reason: &str, provenance: Provenance, wall_time: f64) -> RunResult {
    RunResult {
        case: case.name.clone(),
        status: Status::Failed,
        failure: Some(reason.to_string()),
        stop_reason: "failed".into(),
        ejected_mass_g: 0.0,
        ejected_grains: 0,
        penetration_depth_mm_final: 0.0,
        penetration_depth_mm_max: 0.0,
        packing_fraction_global: 0.0,
        packing_fraction_core: 0.0,
        surface_height_m: 0.0,
        n_grains: 0,
        steps: 0,
        sim_time_s: 0.0,
        wall_time_s: wall_time,
        particle_steps_per_s: 0.0,
        max_overlap_percent: 0.0,
        overlaps_above_3_percent: 0,
        lost_grains: 0,
        crater_profile_mm: Vec::new(),
        ejecta: EjectaStats::default(),
        final_state_hash: String::new(),
        peak_rss_bytes: None,
        stop_check: None,
        provenance,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A run without rim crossings (median launch speed and angle NaN) reads back: JSON has no
    /// NaN, so they are written as `null`.
    #[test]
    fn a_result_without_crossings_reads_back() {
        let tmp = tempfile::tempdir().unwrap();
        let case = Case::from_file(Path::new("cases/ci/cone90-ps2.toml")).unwrap();
        let provenance =
            Provenance { engine: "native".into(), case_hash: case.hash(), threads: 1, ..Default::default() };
        let mut r = failed_result(&case, "test", provenance, 0.0);
        r.ejecta.median_speed_m_s = median(Vec::new());
        r.ejecta.median_angle_deg = f64::NAN;
        write_result(tmp.path(), &r).unwrap();
        let back = read_result(tmp.path()).expect("reads back");
        assert!(back.ejecta.median_speed_m_s.is_nan() && back.ejecta.median_angle_deg.is_nan());
        assert_eq!(back.case, r.case);
    }
}
