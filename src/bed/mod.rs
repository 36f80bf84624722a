//! Beds: the container geometry, preparation ([`prepare`]), the bed file (CSV of grain states at
//! full f64 precision plus a JSON sidecar with the recipe, hashes, packing fractions and
//! provenance), and the cache keyed by the recipe hash — prepared once, reused by every impact
//! into it, as the paper did.

pub mod prepare;
pub mod recipe;
pub mod rng;

use crate::engine::Particles;
use crate::engine::body::{Body, BodyPart, Prescribed};
use crate::engine::walls::{Cylinder, Plane, Shape};
use crate::metrics;
use crate::provenance::sha256_hex;
use glam::DVec3;
pub use recipe::BedRecipe;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Material index of grains in every world ejecta builds.
pub const GRAIN_MATERIAL: u16 = 0;
/// Material index of the container (side wall and floor).
pub const WALL_MATERIAL: u16 = 1;
/// Material index of the projectile.
pub const PROJECTILE_MATERIAL: u16 = 2;

/// Errors of bed files and the bed cache.
#[derive(Debug, thiserror::Error)]
pub enum BedError {
    /// A file could not be read or written.
    #[error("bed file {path}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// The file is not a bed file of this format.
    #[error("bed file {path}: {message}")]
    Format {
        /// File.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The bed was prepared from another recipe than the case asks for.
    #[error(
        "bed file {path} was prepared from recipe {found} but the case needs recipe {expected}; prepare it with `ejecta bed CASE`"
    )]
    RecipeMismatch {
        /// File.
        path: PathBuf,
        /// Recipe hash stored in the file.
        found: String,
        /// Recipe hash of the case.
        expected: String,
    },
    /// The grain data does not match the hash recorded when the bed was written.
    #[error(
        "bed file {path} is corrupt or was edited: its content hash {found} does not match the recorded {expected}"
    )]
    ContentMismatch {
        /// File.
        path: PathBuf,
        /// Hash of the data read.
        found: String,
        /// Hash recorded in the sidecar.
        expected: String,
    },
    /// A preparation stage diverged.
    #[error("bed preparation failed in stage {stage}")]
    Diverged {
        /// Stage name.
        stage: String,
        /// The divergence.
        source: crate::engine::Diverged,
    },
}

/// One preparation stage, as recorded in the bed's provenance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StageLog {
    /// Stage name (pour, shake, trim, settle, resettle).
    pub name: String,
    /// Simulated time of the stage (s).
    pub sim_time: f64,
    /// Steps taken.
    pub steps: u64,
    /// Time step (s).
    pub h: f64,
    /// Normal stiffness (N/m).
    pub kn: f64,
    /// Wall-clock time (s).
    pub wall_s: f64,
    /// Grains at the end of the stage.
    pub n_grains: usize,
    /// Mean translational kinetic energy per grain inside the container at the end (J).
    pub ke_per_grain: f64,
    /// Why the stage ended.
    pub ended_by: String,
}

/// Packing fraction and surface of a bed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Packing {
    /// N V_grain / V_container (dimensionless).
    pub global: f64,
    /// Grain-centre count × V_grain / V_core in the core region (dimensionless); NaN (`null` in
    /// JSON) when the bed is too small to have a core.
    #[serde(with = "crate::nan_null")]
    pub core: f64,
    /// Core region: radius (m).
    pub core_radius: f64,
    /// Core region: lower and upper heights (m).
    pub core_z: [f64; 2],
    /// Mean surface height (m), see [`metrics::surface_height`].
    pub surface_height: f64,
}

/// Sidecar of a bed file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BedMeta {
    /// Format version (1).
    pub format: u32,
    /// The recipe.
    pub recipe: BedRecipe,
    /// Hash of the recipe.
    pub recipe_hash: String,
    /// SHA-256 of the CSV file's bytes.
    pub content_hash: String,
    /// Number of grains.
    pub n_grains: usize,
    /// Packing fractions.
    pub packing: Packing,
    /// Preparation stages.
    pub stages: Vec<StageLog>,
    /// ejecta version that prepared it.
    pub ejecta_version: String,
    /// Threads used.
    pub threads: usize,
    /// Notes (e.g. "prepared at softer springs and re-settled at the final k_n").
    pub notes: Vec<String>,
}

/// A bed: its grains (velocities and spins as settled) and metadata.
#[derive(Clone, Debug)]
pub struct Bed {
    /// Grains, in id order.
    pub particles: Particles,
    /// Metadata.
    pub meta: BedMeta,
}

/// The container of a recipe as a static body: an open cylinder of the recipe's radius from z = 0
/// to the rim, and the floor plane z = 0 that continues outside as the lab floor (grains that land
/// there count as ejected).
pub fn container_body(recipe: &BedRecipe, motion: Prescribed) -> Body {
    let h = recipe.container_height;
    let parts = vec![
        BodyPart {
            shape: Shape::Cylinder(Cylinder {
                origin: DVec3::new(0.0, 0.0, h / 2.0),
                axis: DVec3::Z,
                radius: recipe.container_radius,
                length: h,
                taper: 0.0,
            }),
            material: WALL_MATERIAL,
            spin: 0.0,
        },
        BodyPart {
            shape: Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z }),
            material: WALL_MATERIAL,
            spin: 0.0,
        },
    ];
    Body::walls("container", parts, motion)
}

/// Packing fraction of `p` in the container of `recipe`: global N V_g / V_c, and in the core region
/// r ≤ R − 3d, 3d ≤ z ≤ surface − 3d (away from the side wall, the floor and the surface).
pub fn packing(p: &Particles, recipe: &BedRecipe) -> Packing {
    let d = recipe.grain_diameter;
    let vg = recipe.grain_volume();
    let (r, hc) = (recipe.container_radius, recipe.container_height);
    let inside: Vec<usize> = (0..p.len())
        .filter(|&i| {
            let x = p.pos[i];
            x.z <= hc && x.x * x.x + x.y * x.y <= r * r
        })
        .collect();
    let vol: f64 = inside.iter().map(|&i| 4.0 / 3.0 * std::f64::consts::PI * p.radius[i].powi(3)).sum();
    let surface = metrics::surface_height(p, r / 2.0, d, [0.0, 0.0]);
    let core_r = r - 3.0 * d;
    let core_z = [3.0 * d, surface - 3.0 * d];
    let n_core = inside
        .iter()
        .filter(|&&i| {
            let x = p.pos[i];
            x.x * x.x + x.y * x.y <= core_r * core_r && x.z >= core_z[0] && x.z <= core_z[1]
        })
        .count();
    let v_core = std::f64::consts::PI * core_r * core_r * (core_z[1] - core_z[0]);
    Packing {
        global: vol / recipe.container_volume(),
        core: if v_core > 0.0 { n_core as f64 * vg / v_core } else { f64::NAN },
        core_radius: core_r,
        core_z,
        surface_height: surface,
    }
}

const HEADER: &str = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,mass";

/// Serialises grains as CSV in id order: id, position (m), velocity (m/s), spin (rad/s),
/// radius (m), mass (kg), each f64 written in its shortest exact (round-trip) form.
pub fn grains_csv(p: &Particles) -> String {
    use std::fmt::Write;
    let mut s = String::with_capacity(p.len() * 220);
    s.push_str(HEADER);
    s.push('\n');
    for i in p.order_by_id() {
        let (x, v, w) = (p.pos[i], p.vel[i], p.omega[i]);
        let _ = writeln!(
            s,
            "{},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?}",
            p.id[i], x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z, p.radius[i], p.mass[i]
        );
    }
    s
}

/// Parses [`grains_csv`] output.
pub fn parse_grains_csv(text: &str, path: &Path) -> Result<Particles, BedError> {
    let fmt = |m: String| BedError::Format { path: path.to_path_buf(), message: m };
    let mut lines = text.lines();
    if lines.next() != Some(HEADER) {
        return Err(fmt(format!("first line must be `{HEADER}`")));
    }
    let mut p = Particles::default();
    for (k, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 12 {
            return Err(fmt(format!("line {}: expected 12 columns, found {}", k + 2, f.len())));
        }
        let num = |j: usize| f[j].parse::<f64>().map_err(|e| fmt(format!("line {}, column {}: {e}", k + 2, j + 1)));
        let id: u32 = f[0].parse().map_err(|e| fmt(format!("line {}: bad id: {e}", k + 2)))?;
        let v3 = |a: usize| -> Result<DVec3, BedError> { Ok(DVec3::new(num(a)?, num(a + 1)?, num(a + 2)?)) };
        p.push(v3(1)?, v3(4)?, num(10)?, num(11)?, GRAIN_MATERIAL);
        *p.omega.last_mut().expect("pushed") = v3(7)?;
        *p.id.last_mut().expect("pushed") = id;
        p.next_id = p.next_id.max(id + 1);
    }
    Ok(p)
}

/// Where beds are cached: `$EJECTA_BED_DIR`, else `beds/` under the current directory.
pub fn cache_dir() -> PathBuf {
    std::env::var_os("EJECTA_BED_DIR").map(PathBuf::from).unwrap_or_else(|| PathBuf::from("beds"))
}

/// File stem of the cached bed of a recipe: `<preset>-<first 16 hex digits of the recipe hash>`.
pub fn cache_stem(recipe: &BedRecipe) -> String {
    format!("{}-{}", recipe.preset.as_deref().unwrap_or("bed"), &recipe.hash()[..16])
}

/// Paths of a bed's CSV and JSON sidecar in `dir`. The CSV may also be stored gzip-compressed
/// as `<stem>.bed.csv.gz` (see [`compressed_path`]); [`Bed::load_cached`] reads either.
pub fn cache_paths(dir: &Path, recipe: &BedRecipe) -> (PathBuf, PathBuf) {
    let stem = cache_stem(recipe);
    (dir.join(format!("{stem}.bed.csv")), dir.join(format!("{stem}.bed.json")))
}

/// The gzip-compressed form of a bed CSV path (`….bed.csv` → `….bed.csv.gz`). Its content hash
/// is that of the decompressed CSV, so compressing a bed keeps its identity.
pub fn compressed_path(csv_path: &Path) -> PathBuf {
    let mut s = csv_path.as_os_str().to_owned();
    s.push(".gz");
    PathBuf::from(s)
}

/// Reads a bed CSV as text, decompressing it if its name ends in `.gz`.
fn read_csv_text(path: &Path) -> Result<String, BedError> {
    let io = |e| BedError::Io { path: path.to_path_buf(), source: e };
    if path.extension().is_some_and(|e| e == "gz") {
        use std::io::Read;
        let f = std::fs::File::open(path).map_err(io)?;
        let mut text = String::new();
        flate2::read::GzDecoder::new(f).read_to_string(&mut text).map_err(io)?;
        Ok(text)
    } else {
        std::fs::read_to_string(path).map_err(io)
    }
}

fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), BedError> {
    crate::atomic::write(path, bytes).map_err(|e| BedError::Io { path: path.to_path_buf(), source: e })
}

impl Bed {
    /// Writes the CSV and its sidecar atomically; fills in the content hash.
    pub fn write(&mut self, csv_path: &Path, json_path: &Path) -> Result<(), BedError> {
        let csv = grains_csv(&self.particles);
        self.meta.content_hash = sha256_hex(csv.as_bytes());
        self.meta.n_grains = self.particles.len();
        write_atomic(csv_path, csv.as_bytes())?;
        let json = serde_json::to_string_pretty(&self.meta).expect("meta serialises");
        write_atomic(json_path, json.as_bytes())
    }

    /// Reads a bed (plain or `.gz` CSV) and checks its content hash (of the decompressed CSV)
    /// and, if given, its recipe hash.
    pub fn read(csv_path: &Path, json_path: &Path, expected_recipe: Option<&str>) -> Result<Bed, BedError> {
        let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| BedError::Io { path: p.to_path_buf(), source: e });
        let meta: BedMeta = serde_json::from_str(&read(json_path)?)
            .map_err(|e| BedError::Format { path: json_path.to_path_buf(), message: e.to_string() })?;
        if let Some(exp) = expected_recipe
            && meta.recipe_hash != exp
        {
            return Err(BedError::RecipeMismatch {
                path: csv_path.to_path_buf(),
                found: meta.recipe_hash.clone(),
                expected: exp.to_string(),
            });
        }
        let text = read_csv_text(csv_path)?;
        let found = sha256_hex(text.as_bytes());
        if found != meta.content_hash {
            return Err(BedError::ContentMismatch { path: csv_path.to_path_buf(), found, expected: meta.content_hash });
        }
        let particles = parse_grains_csv(&text, csv_path)?;
        Ok(Bed { particles, meta })
    }

    /// Loads the cached bed of `recipe` from `dir`, if present (checking both hashes).
    pub fn load_cached(dir: &Path, recipe: &BedRecipe) -> Result<Option<Bed>, BedError> {
        let (csv, json) = cache_paths(dir, recipe);
        let gz = compressed_path(&csv);
        let csv = if csv.exists() { csv } else { gz };
        if !csv.exists() || !json.exists() {
            return Ok(None);
        }
        Bed::read(&csv, &json, Some(&recipe.hash())).map(Some)
    }
}
