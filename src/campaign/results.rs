//! Collecting a campaign: every member's result.json as one row of results.csv (the member's
//! axis values first, then its state and every metric, each column's unit in its name), and the
//! finished members as runs for the comparison layer. A member that is not done appears with its
//! state and empty metrics, never with zeros.

use super::{CampaignError, Manifest, State, observe, read_manifest};
use crate::case::Case;
use crate::compare::RunData;
use crate::rundir::{self, RunResult};
use std::path::Path;

fn num(x: f64) -> String {
    if x.is_finite() { format!("{x}") } else { String::new() }
}

/// How a results.csv column's value is read from a member's result (empty for a non-finite number).
pub type Metric = fn(&RunResult) -> String;

/// The metric columns of results.csv after the axis values and the state, each with how its
/// value is read from a result; units in the names: `_g` grams, `_mm` millimetres, `_m` metres,
/// `_s` seconds, `_m_s` metres per second, `_deg` degrees, `_percent`, `_per_s` per second,
/// `_bytes`; the others are counts, fractions or text.
pub const METRICS: [(&str, Metric); 24] = [
    ("stop_reason", |r| r.stop_reason.clone()),
    ("ejected_mass_g", |r| num(r.ejected_mass_g)),
    ("ejected_grains", |r| r.ejected_grains.to_string()),
    ("lost_grains", |r| r.lost_grains.to_string()),
    ("penetration_depth_mm_final", |r| num(r.penetration_depth_mm_final)),
    ("penetration_depth_mm_max", |r| num(r.penetration_depth_mm_max)),
    ("packing_fraction_global", |r| num(r.packing_fraction_global)),
    ("packing_fraction_core", |r| num(r.packing_fraction_core)),
    ("surface_height_m", |r| num(r.surface_height_m)),
    ("n_grains", |r| r.n_grains.to_string()),
    ("steps", |r| r.steps.to_string()),
    ("sim_time_s", |r| num(r.sim_time_s)),
    ("wall_time_s", |r| num(r.wall_time_s)),
    ("particle_steps_per_s", |r| num(r.particle_steps_per_s)),
    ("max_overlap_percent", |r| num(r.max_overlap_percent)),
    ("overlaps_above_3_percent", |r| r.overlaps_above_3_percent.to_string()),
    ("ejecta_crossings", |r| r.ejecta.n_crossings.to_string()),
    ("ejecta_median_speed_m_s", |r| num(r.ejecta.median_speed_m_s)),
    ("ejecta_median_angle_deg", |r| num(r.ejecta.median_angle_deg)),
    ("peak_rss_bytes", |r| r.peak_rss_bytes.map(|b| b.to_string()).unwrap_or_default()),
    ("threads", |r| r.provenance.threads.to_string()),
    ("case_hash", |r| r.provenance.case_hash.clone()),
    ("bed_content_hash", |r| r.provenance.bed_content_hash.clone()),
    ("final_state_hash", |r| r.final_state_hash.clone()),
];

fn axis_text(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Null => String::new(),
        other => other.to_string(),
    }
}

/// A collected campaign.
#[derive(Clone, Debug)]
pub struct Collected {
    /// The manifest.
    pub manifest: Manifest,
    /// results.csv's text.
    pub csv: String,
    /// Every member's state, in manifest order.
    pub states: Vec<(String, State)>,
    /// The finished members (state done), as runs for [`crate::compare::evaluate`].
    pub runs: Vec<RunData>,
    /// The members not done whose case file still resolves to the member's hash, with their
    /// state, for the report to show as such.
    pub pending: Vec<Unfinished>,
}

/// A member that is not done, with its resolved case.
#[derive(Clone, Debug)]
pub struct Unfinished {
    /// The member's case.
    pub case: Case,
    /// Engine name.
    pub engine: String,
    /// Its state (never [`State::Done`]).
    pub state: State,
}

/// The axis keys of the members, in order of first appearance.
pub fn axis_keys(m: &Manifest) -> Vec<String> {
    let mut keys: Vec<String> = Vec::new();
    for mem in &m.members {
        for a in &mem.axes {
            if !keys.contains(&a.key) {
                keys.push(a.key.clone());
            }
        }
    }
    keys
}

/// Reads every member of the campaign in `dir`: results.csv's text and the finished runs (the
/// case of each from its case file, checked against the member's hash, or its run directory's
/// case.json).
pub fn collect(dir: &Path) -> Result<Collected, CampaignError> {
    let manifest = read_manifest(dir)?;
    let keys = axis_keys(&manifest);
    let mut w = csv::Writer::from_writer(Vec::new());
    let csv_err = |e: csv::Error| CampaignError::Format { path: dir.join("results.csv"), message: e.to_string() };
    let mut header: Vec<String> = vec!["member".into()];
    header.extend(keys.iter().cloned());
    header.extend(["engine".into(), "state".into()]);
    header.extend(METRICS.iter().map(|(name, _)| name.to_string()));
    w.write_record(&header).map_err(csv_err)?;
    let mut states = Vec::new();
    let mut runs = Vec::new();
    let mut pending = Vec::new();
    for m in &manifest.members {
        let obs = observe(dir, m);
        let mut row: Vec<String> = vec![m.id.clone()];
        for k in &keys {
            row.push(m.axes.iter().find(|a| &a.key == k).map(|a| axis_text(&a.value)).unwrap_or_default());
        }
        row.extend([m.engine.clone(), obs.state.name().to_string()]);
        match (&obs.result, obs.state) {
            (Some(r), State::Done) => row.extend(METRICS.iter().map(|(_, value)| value(r))),
            _ => row.extend(METRICS.iter().map(|_| String::new())),
        }
        w.write_record(&row).map_err(csv_err)?;
        states.push((m.id.clone(), obs.state));
        if let (Some(result), State::Done) = (obs.result, obs.state) {
            let run = dir.join(&m.run_dir);
            let case = member_case(dir, m, &run)?;
            let series = rundir::read_series(&run.join("series.csv")).unwrap_or_default();
            runs.push(RunData { case, engine: m.engine.clone(), result, series, dir: run, reused: false });
        } else if let Ok(case) = Case::from_file(&dir.join(&m.case_file))
            && case.hash() == m.case_hash
        {
            pending.push(Unfinished { case, engine: m.engine.clone(), state: obs.state });
        }
    }
    let bytes =
        w.into_inner().map_err(|e| CampaignError::Format { path: dir.join("results.csv"), message: e.to_string() })?;
    Ok(Collected { manifest, csv: String::from_utf8_lossy(&bytes).into_owned(), states, runs, pending })
}

/// The resolved case of a member: its case file if it still resolves to the member's hash, else
/// its run directory's case.json.
fn member_case(dir: &Path, m: &super::Member, run: &Path) -> Result<Case, CampaignError> {
    if let Ok(c) = Case::from_file(&dir.join(&m.case_file))
        && c.hash() == m.case_hash
    {
        return Ok(c);
    }
    let path = run.join("case.json");
    let text = std::fs::read_to_string(&path).map_err(|e| CampaignError::Io { path: path.clone(), source: e })?;
    serde_json::from_str(&text).map_err(|e| CampaignError::Format { path, message: e.to_string() })
}

/// Writes results.csv into the campaign directory (atomically) and returns its path.
pub fn write_csv(dir: &Path, c: &Collected) -> Result<std::path::PathBuf, CampaignError> {
    let path = dir.join("results.csv");
    crate::atomic::write(&path, c.csv.as_bytes()).map_err(|e| CampaignError::Io { path: path.clone(), source: e })?;
    Ok(path)
}

/// Several campaigns collected for one report: each campaign as [`collect`] reads it, and their
/// finished runs and unfinished members together, a run that two campaigns share counted once.
#[derive(Clone, Debug)]
pub struct Gathered {
    /// Each campaign's directory and collection, in the order given.
    pub campaigns: Vec<(std::path::PathBuf, Collected)>,
    /// The finished runs of all campaigns. A run with the engine and final-state hash of an
    /// earlier one (a member adopted from the same run in two campaigns) is left out.
    pub runs: Vec<RunData>,
    /// The unfinished members of all campaigns.
    pub pending: Vec<Unfinished>,
    /// One line per run left out as a duplicate.
    pub duplicates: Vec<String>,
}

/// Collects every campaign directory of `dirs` ([`collect`]) and merges their runs.
pub fn gather(dirs: &[std::path::PathBuf]) -> Result<Gathered, CampaignError> {
    let mut g = Gathered { campaigns: Vec::new(), runs: Vec::new(), pending: Vec::new(), duplicates: Vec::new() };
    for dir in dirs {
        let c = collect(dir)?;
        for run in &c.runs {
            let hash = &run.result.final_state_hash;
            let same = g
                .runs
                .iter()
                .find(|x| !hash.is_empty() && x.engine == run.engine && &x.result.final_state_hash == hash);
            match same {
                Some(x) => g.duplicates.push(format!(
                    "{} ({}) is the same run as {} ({}): identical final state, counted once",
                    run.case.name,
                    dir.display(),
                    x.case.name,
                    x.dir.display()
                )),
                None => g.runs.push(run.clone()),
            }
        }
        g.pending.extend(c.pending.iter().cloned());
        g.campaigns.push((dir.clone(), c));
    }
    Ok(g)
}
