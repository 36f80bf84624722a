//! Reference values with provenance: the file format of `reference/*.toml` (the paper's numbers,
//! recorded cross-code results, a user's own lab measurements).
//!
//! A reference file holds entries; each entry says *what* was measured (a [`Quantity`] in its
//! unit), *where it comes from* (`source`, [`Kind`]), *for which set-up* ([`Setup`]) and *what the
//! source says*: a value with an optional uncertainty, a range, an ordering or trend, or only a
//! statement. Nothing is implied: an entry without an uncertainty has none.
//!
//! ```toml
//! version = 1
//! name = "my-lab"
//! title = "Drop tests, 2025 campaign"
//! [setup]                      # defaults merged into every entry's setup
//! gravity = 9.81
//! [[reference]]
//! id = "lab.cone90.mass"
//! quantity = "ejected_mass"    # see Quantity
//! unit = "g"                   # must be the quantity's unit
//! kind = "experiment"          # experiment | published_simulation | cross_code
//! source = "lab book 3, p. 12, five shots"
//! value = 27.1
//! uncertainty = { sigma = 1.2, n = 5, meaning = "1σ over 5 shots" }
//! setup = { bed = "paper-5mm", projectile = "cone90" }
//! ```

use crate::case::Case;
use crate::case::presets;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Errors reading reference and tolerance files.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    /// A file could not be read.
    #[error("cannot read {path}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// TOML syntax, unknown key, missing key or wrong type.
    #[error("{path}: {message}")]
    Parse {
        /// File.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// A value is inconsistent (wrong unit, two value forms, duplicate id, ...).
    #[error("{path}: {message}")]
    Invalid {
        /// File.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// Where a reference value comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// A laboratory measurement.
    Experiment,
    /// A number from a published simulation.
    PublishedSimulation,
    /// A result of another DEM code (LIGGGHTS, YADE) on the same case and bed, recorded by ejecta.
    CrossCode,
}

impl Kind {
    /// Short label for tables.
    pub fn label(self) -> &'static str {
        match self {
            Kind::Experiment => "experiment",
            Kind::PublishedSimulation => "published simulation",
            Kind::CrossCode => "cross-code",
        }
    }
}

/// A measured quantity of a run, with its fixed unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Ejected mass by the paper's criterion (g).
    EjectedMass,
    /// Final penetration depth of the projectile tip below the initial surface (mm).
    PenetrationDepthFinal,
    /// Largest penetration depth (mm).
    PenetrationDepthMax,
    /// Global packing fraction N V_grain / V_container of the bed before impact (dimensionless, "1").
    PackingFraction,
    /// Penetration depth at the time `at_time_s` of the entry (mm).
    DepthAtTime,
    /// Realised normal restitution of a head-on contact of the material pair `pair` (default
    /// grain–grain) at the nominal ε_n `nominal` with the constants of the case `setup.case`, from
    /// the binary-collision calibration (dimensionless, "1"). Compared with the native engine's
    /// calibration by [`crate::compare::restitution`], not with a run.
    RealisedRestitution,
}

impl Quantity {
    /// The unit every entry of this quantity must use.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::EjectedMass => "g",
            Quantity::PenetrationDepthFinal | Quantity::PenetrationDepthMax | Quantity::DepthAtTime => "mm",
            Quantity::PackingFraction | Quantity::RealisedRestitution => "1",
        }
    }
    /// Human name.
    pub fn label(self) -> &'static str {
        match self {
            Quantity::EjectedMass => "ejected mass",
            Quantity::PenetrationDepthFinal => "final penetration depth",
            Quantity::PenetrationDepthMax => "maximum penetration depth",
            Quantity::PackingFraction => "packing fraction",
            Quantity::DepthAtTime => "penetration depth at time",
            Quantity::RealisedRestitution => "realised restitution",
        }
    }
    /// Snake-case name as in the files.
    pub fn key(self) -> &'static str {
        match self {
            Quantity::EjectedMass => "ejected_mass",
            Quantity::PenetrationDepthFinal => "penetration_depth_final",
            Quantity::PenetrationDepthMax => "penetration_depth_max",
            Quantity::PackingFraction => "packing_fraction",
            Quantity::DepthAtTime => "depth_at_time",
            Quantity::RealisedRestitution => "realised_restitution",
        }
    }
}

/// A scalar in a set-up selector.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Scalar {
    /// A number, compared with a relative tolerance of 1e-9.
    Number(f64),
    /// A name (preset, model), compared exactly (case-insensitively).
    Text(String),
}

/// A selector of one set-up parameter: a value, a list of allowed values, or a numeric range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Match {
    /// Exactly this value.
    One(Scalar),
    /// Any of these values.
    AnyOf(Vec<Scalar>),
    /// min ≤ x ≤ max (either bound optional).
    Range {
        /// Lower bound.
        #[serde(default)]
        min: Option<f64>,
        /// Upper bound.
        #[serde(default)]
        max: Option<f64>,
    },
}

fn num_eq(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

impl Match {
    fn number(&self, x: f64) -> bool {
        match self {
            Match::One(Scalar::Number(v)) => num_eq(*v, x),
            Match::AnyOf(vs) => vs.iter().any(|v| matches!(v, Scalar::Number(v) if num_eq(*v, x))),
            Match::Range { min, max } => min.is_none_or(|m| x >= m - 1e-12) && max.is_none_or(|m| x <= m + 1e-12),
            Match::One(Scalar::Text(_)) => false,
        }
    }
    fn text(&self, s: &str, eq: &dyn Fn(&str, &str) -> bool) -> bool {
        match self {
            Match::One(Scalar::Text(v)) => eq(v, s),
            Match::AnyOf(vs) => vs.iter().any(|v| matches!(v, Scalar::Text(v) if eq(v, s))),
            _ => false,
        }
    }
    /// Display form (`PS2`, `PS2|PS4`, `≤ 0.1`).
    pub fn display(&self) -> String {
        let sc = |s: &Scalar| match s {
            Scalar::Number(v) => format!("{v}"),
            Scalar::Text(t) => t.clone(),
        };
        match self {
            Match::One(s) => sc(s),
            Match::AnyOf(v) => v.iter().map(sc).collect::<Vec<_>>().join("|"),
            Match::Range { min: Some(a), max: Some(b) } => format!("{a}–{b}"),
            Match::Range { min: Some(a), max: None } => format!("≥ {a}"),
            Match::Range { min: None, max: Some(b) } => format!("≤ {b}"),
            Match::Range { .. } => "any".into(),
        }
    }
}

/// Which cases an entry describes. Every key given must match; keys not given match anything.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Setup {
    /// Bed preset (`paper-5mm`, `paper-3mm`, `ci-5mm`). A scale key (see [`Setup::fit`]).
    pub bed: Option<Match>,
    /// Parameter set of S14 Table 1 (`PS1`–`PS5`): grain μ_s, ε_t, ε_n as in the table, μ_r = μ_t = 0.
    pub material: Option<Match>,
    /// Projectile preset (`sphere15`, …, `cone150`).
    pub projectile: Option<Match>,
    /// Projectile model (`reactive1d`, `six_dof`, `free_sphere`).
    pub model: Option<Match>,
    /// Grain–grain static friction μ_s (dimensionless).
    pub mu_s: Option<Match>,
    /// Grain–grain normal restitution ε_n (dimensionless).
    pub eps_n: Option<Match>,
    /// Grain–grain tangential restitution parameter ε_t (dimensionless).
    pub eps_t: Option<Match>,
    /// Grain–grain rolling friction μ_r (dimensionless).
    pub mu_r: Option<Match>,
    /// Grain–grain twisting friction μ_t (dimensionless).
    pub mu_t: Option<Match>,
    /// Gravity (m/s²).
    pub gravity: Option<Match>,
    /// Normal stiffness k_n (N/m). A scale key.
    pub kn: Option<Match>,
    /// Case name; `*` matches any run of characters.
    pub case: Option<Match>,
}

/// How a case relates to an entry's set-up.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fit {
    /// Every key matches: a like-for-like comparison.
    Exact,
    /// Every key but the scale keys (`bed`, `kn`) matches: the same physics set-up at another scale
    /// (e.g. the small CI bed with softer springs). Compared for information only.
    Analogue,
    /// Some physical key differs.
    None,
}

/// Glob with `*` only.
pub fn glob(pattern: &str, s: &str) -> bool {
    let parts: Vec<&str> = pattern.split('*').collect();
    if parts.len() == 1 {
        return pattern == s;
    }
    let mut rest = s;
    for (k, p) in parts.iter().enumerate() {
        if k == 0 {
            match rest.strip_prefix(p) {
                Some(r) => rest = r,
                None => return false,
            }
        } else if k == parts.len() - 1 {
            return rest.ends_with(p);
        } else {
            match rest.find(p) {
                Some(i) => rest = &rest[i + p.len()..],
                None => return false,
            }
        }
    }
    true
}

fn ci_eq(a: &str, b: &str) -> bool {
    a.eq_ignore_ascii_case(b)
}

fn material_is(case: &Case, name: &str) -> bool {
    let g = &case.materials.grain;
    presets::parameter_set(name).is_some_and(|p| {
        num_eq(g.mu_s, p.mu_s) && num_eq(g.eps_t, p.eps_t) && num_eq(g.eps_n, p.eps_n) && g.mu_r == 0.0 && g.mu_t == 0.0
    })
}

/// The model name of a case as used in files.
pub fn model_name(case: &Case) -> &'static str {
    match case.projectile.model {
        crate::case::ProjectileModel::Reactive1d => "reactive1d",
        crate::case::ProjectileModel::SixDof => "six_dof",
        crate::case::ProjectileModel::FreeSphere => "free_sphere",
    }
}

/// The PS name of a case's grain material, if it is one of S14 Table 1.
pub fn material_name(case: &Case) -> Option<&'static str> {
    presets::PARAMETER_SETS.into_iter().find(|n| material_is(case, n))
}

impl Setup {
    /// `self` with every key not given taken from `defaults`.
    pub fn merged(&self, defaults: &Setup) -> Setup {
        let pick = |a: &Option<Match>, b: &Option<Match>| a.clone().or_else(|| b.clone());
        Setup {
            bed: pick(&self.bed, &defaults.bed),
            material: pick(&self.material, &defaults.material),
            projectile: pick(&self.projectile, &defaults.projectile),
            model: pick(&self.model, &defaults.model),
            mu_s: pick(&self.mu_s, &defaults.mu_s),
            eps_n: pick(&self.eps_n, &defaults.eps_n),
            eps_t: pick(&self.eps_t, &defaults.eps_t),
            mu_r: pick(&self.mu_r, &defaults.mu_r),
            mu_t: pick(&self.mu_t, &defaults.mu_t),
            gravity: pick(&self.gravity, &defaults.gravity),
            kn: pick(&self.kn, &defaults.kn),
            case: pick(&self.case, &defaults.case),
        }
    }

    /// Keys that do not match `case`: (key, wanted, found). The first flag of each says whether it
    /// is a scale key.
    pub fn mismatches(&self, case: &Case) -> Vec<(bool, &'static str, String, String)> {
        let g = &case.materials.grain;
        let mut out = Vec::new();
        let mut num = |scale: bool, key: &'static str, m: &Option<Match>, x: f64| {
            if let Some(m) = m
                && !m.number(x)
            {
                out.push((scale, key, m.display(), format!("{x}")));
            }
        };
        num(false, "mu_s", &self.mu_s, g.mu_s);
        num(false, "eps_n", &self.eps_n, g.eps_n);
        num(false, "eps_t", &self.eps_t, g.eps_t);
        num(false, "mu_r", &self.mu_r, g.mu_r);
        num(false, "mu_t", &self.mu_t, g.mu_t);
        num(false, "gravity", &self.gravity, case.gravity);
        num(true, "kn", &self.kn, case.kn);
        let mut text = |scale: bool, key: &'static str, m: &Option<Match>, s: &str, eq: &dyn Fn(&str, &str) -> bool| {
            if let Some(m) = m
                && !m.text(s, eq)
            {
                out.push((scale, key, m.display(), s.to_string()));
            }
        };
        text(true, "bed", &self.bed, case.bed.preset.as_deref().unwrap_or("custom"), &ci_eq);
        text(false, "projectile", &self.projectile, &case.projectile.name, &ci_eq);
        text(false, "model", &self.model, model_name(case), &ci_eq);
        text(false, "case", &self.case, &case.name, &glob);
        if let Some(m) = &self.material {
            let ok = m.text("", &|want, _| material_is(case, want));
            if !ok {
                out.push((false, "material", m.display(), material_name(case).unwrap_or("custom").to_string()));
            }
        }
        out
    }

    /// Exact, analogue (only scale keys differ) or no match.
    pub fn fit(&self, case: &Case) -> Fit {
        let mm = self.mismatches(case);
        if mm.is_empty() {
            Fit::Exact
        } else if mm.iter().all(|m| m.0) {
            Fit::Analogue
        } else {
            Fit::None
        }
    }

    /// Compact display of the keys given (`bed=paper-5mm, material=PS2`).
    pub fn display(&self) -> String {
        let mut v = Vec::new();
        let mut add = |k: &str, m: &Option<Match>| {
            if let Some(m) = m {
                v.push(format!("{k}={}", m.display()));
            }
        };
        add("bed", &self.bed);
        add("material", &self.material);
        add("projectile", &self.projectile);
        add("model", &self.model);
        add("mu_s", &self.mu_s);
        add("eps_n", &self.eps_n);
        add("eps_t", &self.eps_t);
        add("mu_r", &self.mu_r);
        add("mu_t", &self.mu_t);
        add("g", &self.gravity);
        add("kn", &self.kn);
        add("case", &self.case);
        v.join(", ")
    }
}

/// Uncertainty of a value as the source states it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Uncertainty {
    /// One standard deviation, in the entry's unit.
    pub sigma: f64,
    /// Sample size, when `value` is the mean and `sigma` the standard deviation of n runs or shots.
    #[serde(default)]
    pub n: Option<u32>,
    /// What the source says the uncertainty is.
    #[serde(default)]
    pub meaning: String,
}

/// The parameter an ordering or trend runs over.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Over {
    /// The projectile preset.
    Projectile,
    /// Grain–grain μ_s.
    MuS,
    /// Grain–grain ε_n.
    EpsN,
    /// Grain–grain ε_t.
    EpsT,
    /// Grain–grain μ_r.
    MuR,
    /// Grain–grain μ_t.
    MuT,
}

impl Over {
    /// Name as in the files.
    pub fn key(self) -> &'static str {
        match self {
            Over::Projectile => "projectile",
            Over::MuS => "mu_s",
            Over::EpsN => "eps_n",
            Over::EpsT => "eps_t",
            Over::MuR => "mu_r",
            Over::MuT => "mu_t",
        }
    }
    /// The value of this parameter in a case (projectile name, or the number as text).
    pub fn value(self, case: &Case) -> (String, f64) {
        let g = &case.materials.grain;
        match self {
            Over::Projectile => (case.projectile.name.clone(), f64::NAN),
            Over::MuS => (format!("{}", g.mu_s), g.mu_s),
            Over::EpsN => (format!("{}", g.eps_n), g.eps_n),
            Over::EpsT => (format!("{}", g.eps_t), g.eps_t),
            Over::MuR => (format!("{}", g.mu_r), g.mu_r),
            Over::MuT => (format!("{}", g.mu_t), g.mu_t),
        }
    }
}

/// An ordering or trend statement in checkable form.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Ordering {
    /// Among runs that differ only in `over`, the one with `over = expect` has the largest value.
    Maximum {
        /// Parameter varied.
        over: Over,
        /// Value of the parameter expected to give the maximum.
        expect: String,
    },
    /// Among runs that differ only in `over`, the quantity increases with it.
    Increasing {
        /// Parameter varied.
        over: Over,
    },
    /// Among runs that differ only in `over`, the quantity decreases with it.
    Decreasing {
        /// Parameter varied.
        over: Over,
    },
    /// Among runs that differ only in `over`, the quantity does not change discernibly.
    NoEffect {
        /// Parameter varied.
        over: Over,
    },
}

impl Ordering {
    /// The parameter varied.
    pub fn over(&self) -> Over {
        match self {
            Ordering::Maximum { over, .. }
            | Ordering::Increasing { over }
            | Ordering::Decreasing { over }
            | Ordering::NoEffect { over } => *over,
        }
    }
}

/// A recorded time series (for band checks): time (s) and value (the entry's unit).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Series {
    /// Which column of series.csv it is: `depth_mm` or `ejected_g`.
    pub column: String,
    /// Times (s), increasing.
    pub t_s: Vec<f64>,
    /// Values.
    pub value: Vec<f64>,
}

/// One reference entry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    /// Unique id (across all loaded files), e.g. `s14.scatter-5mm.ejected-mass`.
    pub id: String,
    /// What is measured.
    pub quantity: Quantity,
    /// Unit; must equal [`Quantity::unit`] (may be omitted for statements and orderings).
    #[serde(default)]
    pub unit: Option<String>,
    /// Experiment, published simulation or cross-code.
    pub kind: Kind,
    /// Where the number or statement is (section, table, figure; for cross-code, the command).
    pub source: String,
    /// The set-up it describes (merged with the file's `[setup]`).
    #[serde(default)]
    pub setup: Setup,
    /// A value (in `unit`).
    #[serde(default)]
    pub value: Option<f64>,
    /// Its uncertainty, only if the source gives one.
    #[serde(default)]
    pub uncertainty: Option<Uncertainty>,
    /// A range [lo, hi] (in `unit`) when the source gives only a range.
    #[serde(default)]
    pub range: Option<[f64; 2]>,
    /// True when the source says "about", "~", "around".
    #[serde(default)]
    pub approximate: bool,
    /// Time (s) of a `depth_at_time` value.
    #[serde(default)]
    pub at_time_s: Option<f64>,
    /// An ordering or trend, checkable.
    #[serde(default)]
    pub ordering: Option<Ordering>,
    /// The finding in words (required with `ordering`; alone, a statement that is not checked).
    #[serde(default)]
    pub statement: Option<String>,
    /// A time series (cross-code records), for band checks.
    #[serde(default)]
    pub series: Option<Series>,
    /// Cross-code provenance: engine name (`liggghts`, `yade`).
    #[serde(default)]
    pub engine: Option<String>,
    /// Cross-code provenance: engine version string.
    #[serde(default)]
    pub engine_version: Option<String>,
    /// Cross-code provenance: hash of the resolved case the value was recorded for.
    #[serde(default)]
    pub case_hash: Option<String>,
    /// Cross-code provenance: content hash of the bed file both engines started from.
    #[serde(default)]
    pub bed_content_hash: Option<String>,
    /// Material pair of a realised-restitution record (`grain-grain`, `grain-wall`,
    /// `grain-projectile`); absent means grain-grain.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pair: Option<String>,
    /// Nominal ε_n of a realised-restitution record (dimensionless).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nominal: Option<f64>,
    /// Free remarks.
    #[serde(default)]
    pub note: String,
    /// File the entry was read from (filled in when loading).
    #[serde(skip)]
    pub file: String,
}

impl Reference {
    /// A cross-code record: `engine`'s `value` of `quantity` for the case named `case`, with
    /// every optional field empty (the caller fills in what it knows).
    pub fn cross_code(id: String, quantity: Quantity, source: String, case: &str, value: f64, engine: &str) -> Self {
        Reference {
            id,
            quantity,
            unit: Some(quantity.unit().to_string()),
            kind: Kind::CrossCode,
            source,
            setup: Setup { case: Some(Match::One(Scalar::Text(case.to_string()))), ..Default::default() },
            value: Some(value),
            uncertainty: None,
            range: None,
            approximate: false,
            at_time_s: None,
            ordering: None,
            statement: None,
            series: None,
            engine: Some(engine.to_string()),
            engine_version: None,
            case_hash: None,
            bed_content_hash: None,
            pair: None,
            nominal: None,
            note: String::new(),
            file: String::new(),
        }
    }
}

/// `v` rounded to 7 significant digits, printed without trailing noise (28.0343, 52.812).
pub fn sig7(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let e = v.abs().log10().floor() as i32;
    let scale = 10f64.powi(6 - e);
    format!("{}", (v * scale).round() / scale)
}

impl Reference {
    /// The value in words: `28.0343 ± 1.9422 g (1σ, n = 9)`, `25–30 g (approx.)`, a statement.
    pub fn display(&self) -> String {
        let unit = self.quantity.unit();
        let u = if unit == "1" { String::new() } else { format!(" {unit}") };
        let approx = if self.approximate { "≈ " } else { "" };
        if let Some(v) = self.value {
            let v = sig7(v);
            match &self.uncertainty {
                Some(s) => format!(
                    "{approx}{v} ± {}{u} (1σ{})",
                    sig7(s.sigma),
                    s.n.map(|n| format!(", n = {n}")).unwrap_or_default()
                ),
                None => format!("{approx}{v}{u}"),
            }
        } else if let Some([a, b]) = self.range {
            format!("{approx}{a}–{b}{u}")
        } else {
            self.statement.clone().unwrap_or_default()
        }
    }
}

/// One reference file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceFile {
    /// Format version; must be 1.
    pub version: u32,
    /// Short name.
    pub name: String,
    /// Citation or description.
    pub title: String,
    /// Free notes (what is missing, conventions).
    #[serde(default)]
    pub notes: String,
    /// Defaults merged into every entry's set-up.
    #[serde(default)]
    pub setup: Setup,
    /// Entries.
    #[serde(default, rename = "reference")]
    pub references: Vec<Reference>,
}

/// Every reference loaded, with the files they came from.
#[derive(Clone, Debug, Default)]
pub struct ReferenceSet {
    /// Files, in load order.
    pub files: Vec<ReferenceFile>,
    /// Paths of the files.
    pub paths: Vec<PathBuf>,
    /// Notes about what was looked for and not found (e.g. an empty cross-code directory).
    pub notes: Vec<String>,
}

impl ReferenceSet {
    /// Every entry, set-ups merged with their file's defaults.
    pub fn entries(&self) -> impl Iterator<Item = &Reference> {
        self.files.iter().flat_map(|f| f.references.iter())
    }
    /// The entry with this id.
    pub fn get(&self, id: &str) -> Option<&Reference> {
        self.entries().find(|r| r.id == id)
    }
    /// Reads one file and adds it (ids must stay unique).
    pub fn add_file(&mut self, path: &Path) -> Result<(), CompareError> {
        let f = read_reference_file(path)?;
        for r in &f.references {
            if self.get(&r.id).is_some() {
                return Err(CompareError::Invalid {
                    path: path.to_path_buf(),
                    message: format!("reference id {:?} is already defined in another file", r.id),
                });
            }
        }
        self.files.push(f);
        self.paths.push(path.to_path_buf());
        Ok(())
    }
    /// Adds entries made in memory (e.g. cross-code records of this validation's own runs) as a
    /// file named `name`; they replace loaded entries with the same id.
    pub fn add_entries(&mut self, name: &str, title: &str, refs: Vec<Reference>) {
        // Entries made by this validation replace recorded entries with the same id: they come
        // from runs on this validation's own bed and build.
        let ids: std::collections::HashSet<&str> = refs.iter().map(|r| r.id.as_str()).collect();
        for f in &mut self.files {
            f.references.retain(|r| !ids.contains(r.id.as_str()));
        }
        let refs: Vec<Reference> = refs
            .into_iter()
            .map(|mut r| {
                r.file = name.to_string();
                r
            })
            .collect();
        if refs.is_empty() {
            return;
        }
        self.files.push(ReferenceFile {
            version: 1,
            name: name.into(),
            title: title.into(),
            notes: String::new(),
            setup: Setup::default(),
            references: refs,
        });
        self.paths.push(PathBuf::from(format!("({name})")));
    }
    /// Adds every `*.toml` in `dir` (sorted); a missing or empty directory adds a note, not an error.
    pub fn add_dir(&mut self, dir: &Path, what: &str) -> Result<usize, CompareError> {
        let mut files: Vec<PathBuf> = match std::fs::read_dir(dir) {
            Ok(rd) => rd
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "toml"))
                .collect(),
            Err(_) => Vec::new(),
        };
        files.sort();
        if files.is_empty() {
            self.notes.push(format!("no {what} recorded: {} has no *.toml files", dir.display()));
        }
        for f in &files {
            self.add_file(f)?;
        }
        Ok(files.len())
    }
}

/// Reads and validates one reference file.
pub fn read_reference_file(path: &Path) -> Result<ReferenceFile, CompareError> {
    let text = std::fs::read_to_string(path).map_err(|e| CompareError::Io { path: path.to_path_buf(), source: e })?;
    parse_reference_file(&text, path)
}

/// Parses and validates reference-file text; `path` is used in messages and recorded in entries.
pub fn parse_reference_file(text: &str, path: &Path) -> Result<ReferenceFile, CompareError> {
    let mut f: ReferenceFile = toml::from_str(text)
        .map_err(|e| CompareError::Parse { path: path.to_path_buf(), message: crate::case::toml_message(text, &e) })?;
    let invalid = |m: String| CompareError::Invalid { path: path.to_path_buf(), message: m };
    if f.version != 1 {
        return Err(invalid(format!("version must be 1, got {}", f.version)));
    }
    let mut seen = std::collections::HashSet::new();
    let defaults = f.setup.clone();
    for r in &mut f.references {
        let id = r.id.clone();
        if id.is_empty() || !seen.insert(id.clone()) {
            return Err(invalid(format!("reference id {id:?} is empty or repeated")));
        }
        if r.source.trim().is_empty() {
            return Err(invalid(format!("reference {id}: source must say where the value comes from")));
        }
        let want = r.quantity.unit();
        match &r.unit {
            Some(u) if u != want => {
                return Err(invalid(format!(
                    "reference {id}: unit {u:?} is not the unit of {} ({want:?})",
                    r.quantity.key()
                )));
            }
            None if r.value.is_some() || r.range.is_some() => {
                return Err(invalid(format!("reference {id}: a value or range needs unit = {want:?}")));
            }
            _ => {}
        }
        let forms = [r.value.is_some(), r.range.is_some(), r.ordering.is_some()].iter().filter(|x| **x).count();
        if forms > 1 {
            return Err(invalid(format!("reference {id}: give one of value, range or ordering, not several")));
        }
        if forms == 0 && r.statement.is_none() {
            return Err(invalid(format!("reference {id}: give a value, a range, an ordering or a statement")));
        }
        if r.ordering.is_some() && r.statement.is_none() {
            return Err(invalid(format!("reference {id}: an ordering needs its statement in words")));
        }
        if r.uncertainty.is_some() && r.value.is_none() {
            return Err(invalid(format!("reference {id}: uncertainty without a value")));
        }
        if let Some(u) = &r.uncertainty
            && !(u.sigma.is_finite() && u.sigma > 0.0)
        {
            return Err(invalid(format!("reference {id}: uncertainty.sigma must be positive, got {}", u.sigma)));
        }
        if let Some([a, b]) = r.range
            && !(a.is_finite() && b.is_finite() && a <= b)
        {
            return Err(invalid(format!("reference {id}: range [{a}, {b}] must be increasing")));
        }
        if (r.quantity == Quantity::DepthAtTime) != r.at_time_s.is_some() {
            return Err(invalid(format!("reference {id}: at_time_s goes with quantity = \"depth_at_time\" (only)")));
        }
        if let Some(s) = &r.series
            && (s.t_s.len() != s.value.len()
                || s.t_s.len() < 2
                || !["depth_mm", "ejected_g"].contains(&s.column.as_str()))
        {
            return Err(invalid(format!(
                "reference {id}: series needs column = \"depth_mm\" or \"ejected_g\" and t_s, value of equal length ≥ 2"
            )));
        }
        if r.kind == Kind::CrossCode && r.engine.is_none() {
            return Err(invalid(format!("reference {id}: a cross-code entry must name its engine")));
        }
        r.setup = r.setup.merged(&defaults);
        r.file = path.display().to_string();
    }
    Ok(f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glob_matches_stars() {
        assert!(glob("s14-scatter-*", "s14-scatter-5mm-p3"));
        assert!(glob("*p3", "s14-scatter-5mm-p3"));
        assert!(glob("a*b*c", "axxbyyc"));
        assert!(!glob("a*b*c", "axxbyy"));
        assert!(glob("exact", "exact") && !glob("exact", "exact2"));
    }

    #[test]
    fn the_paper_file_parses_and_every_value_has_a_source() {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference/schwartz2014.toml");
        let f = read_reference_file(&p).unwrap();
        assert!(f.references.len() >= 20);
        let get = |id: &str| f.references.iter().find(|r| r.id == id).unwrap();
        assert_eq!(get("s14.scatter-5mm.ejected-mass").value, Some(28.0343));
        assert_eq!(get("s14.scatter-3mm.ejected-mass").uncertainty.as_ref().unwrap().sigma, 0.9353);
        let table2: Vec<f64> =
            f.references.iter().filter(|r| r.id.starts_with("s14.table2.")).filter_map(|r| r.value).collect();
        assert_eq!(table2, [15.05, 15.71, 15.38, 15.87, 15.38, 15.54, 15.54]);
        assert_eq!(get("s14.cone90.ejected-mass-range").range, Some([25.0, 30.0]));
        // Only the scatter values carry an uncertainty: the paper gives no other.
        let with_sigma: Vec<&str> =
            f.references.iter().filter(|r| r.uncertainty.is_some()).map(|r| r.id.as_str()).collect();
        assert_eq!(with_sigma, ["s14.scatter-5mm.ejected-mass", "s14.scatter-3mm.ejected-mass"]);
    }

    #[test]
    fn a_wrong_unit_is_rejected_with_the_expected_unit() {
        let text = r#"
version = 1
name = "x"
title = "x"
[[reference]]
id = "a"
quantity = "ejected_mass"
unit = "kg"
kind = "experiment"
source = "lab"
value = 1.0
"#;
        let e = parse_reference_file(text, Path::new("x.toml")).unwrap_err().to_string();
        assert!(e.contains("unit \"kg\" is not the unit of ejected_mass (\"g\")"), "{e}");
    }

    #[test]
    fn an_unknown_key_is_rejected() {
        let text = "version = 1\nname = \"x\"\ntitle = \"x\"\n[[reference]]\nid = \"a\"\nquantity = \"ejected_mass\"\nunit = \"g\"\nkind = \"experiment\"\nsource = \"s\"\nvalue = 1.0\nsigma = 2.0\n";
        let e = parse_reference_file(text, Path::new("x.toml")).unwrap_err().to_string();
        assert!(e.contains("unknown field `sigma`"), "{e}");
    }
}
