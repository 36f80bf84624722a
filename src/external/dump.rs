//! Reading an external code's dumps: the projectile trajectory, particle frames, and what the
//! metrics need from them (kinetic energy, grain–grain overlaps).

use super::ExternalError;
use crate::engine::Particles;
use std::path::Path;

/// The projectile trajectory as an external code reports it: rows of (t s, tip z m, v_z m/s,
/// contact force F_z N).
pub type Trajectory = Vec<[f64; 4]>;

/// Parses whitespace-separated rows of four numbers; `#` lines are comments.
pub fn parse_trajectory(text: &str, path: &Path) -> Result<Trajectory, ExternalError> {
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let v: Result<Vec<f64>, _> = line.split_whitespace().map(str::parse::<f64>).collect();
        match v {
            Ok(v) if v.len() == 4 && v.iter().all(|x| x.is_finite()) => out.push([v[0], v[1], v[2], v[3]]),
            _ => {
                return Err(ExternalError::Parse {
                    path: path.to_path_buf(),
                    message: format!("line {}: expected four finite numbers, got {line:?}", k + 1),
                });
            }
        }
    }
    Ok(out)
}

/// Parses a particle dump with a header naming its columns (LIGGGHTS `ITEM: ATOMS id type x ...`
/// or the YADE deck's `# columns: id x ...`); rows whose `type` column is present and not 1 are
/// skipped (walls, projectile, dummy). Ids are converted with `id_offset` subtracted (LIGGGHTS
/// ids start at 1, bed ids at 0).
pub fn parse_frame(text: &str, path: &Path, id_offset: u32) -> Result<Particles, ExternalError> {
    let err = |m: String| ExternalError::Parse { path: path.to_path_buf(), message: m };
    let mut lines = text.lines().enumerate();
    let cols: Vec<String> = loop {
        match lines.next() {
            Some((_, l)) if l.starts_with("ITEM: ATOMS") => {
                break l["ITEM: ATOMS".len()..].split_whitespace().map(String::from).collect();
            }
            Some((_, l)) if l.starts_with("# columns:") => {
                break l["# columns:".len()..].split_whitespace().map(String::from).collect();
            }
            Some(_) => continue,
            None => return Err(err("no column header (ITEM: ATOMS or # columns:)".into())),
        }
    };
    let col = |name: &str| cols.iter().position(|c| c == name);
    let need = |name: &str| col(name).ok_or_else(|| err(format!("column {name} missing")));
    let (ci, cx, cv, cr, cm) = (need("id")?, need("x")?, need("vx")?, need("radius")?, need("mass")?);
    let cw = col("omegax").or(col("wx"));
    let ct = col("type");
    let mut p = Particles::default();
    for (k, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < cols.len() {
            return Err(err(format!("line {}: {} columns, expected {}", k + 1, f.len(), cols.len())));
        }
        if let Some(t) = ct
            && f[t] != "1"
        {
            continue;
        }
        let x = |j: usize| -> Result<f64, ExternalError> {
            let v: f64 = f[j].parse().map_err(|e| err(format!("line {}, column {}: {e}", k + 1, j + 1)))?;
            if v.is_finite() { Ok(v) } else { Err(err(format!("line {}: non-finite value {v}", k + 1))) }
        };
        let v3 = |j: usize| -> Result<glam::DVec3, ExternalError> { Ok(glam::DVec3::new(x(j)?, x(j + 1)?, x(j + 2)?)) };
        let id: u32 = f[ci].parse().map_err(|e| err(format!("line {}: bad id: {e}", k + 1)))?;
        let id = id.checked_sub(id_offset).ok_or_else(|| err(format!("line {}: id {id} below {id_offset}", k + 1)))?;
        p.push(v3(cx)?, v3(cv)?, x(cr)?, x(cm)?, crate::bed::GRAIN_MATERIAL);
        if let Some(w) = cw {
            *p.omega.last_mut().expect("pushed") = v3(w)?;
        }
        *p.id.last_mut().expect("pushed") = id;
        p.next_id = p.next_id.max(id + 1);
    }
    Ok(p)
}

/// Kinetic energy of grains, translational plus rotational with I = (2/5) m s² (J), as the
/// native engine reports it.
pub fn kinetic_energy(p: &Particles) -> f64 {
    (0..p.len())
        .map(|i| {
            0.5 * p.mass[i] * (p.vel[i].length_squared() + 0.4 * p.radius[i].powi(2) * p.omega[i].length_squared())
        })
        .sum()
}

/// Largest grain–grain overlap as a fraction of the smaller radius, and the number of grain–grain
/// contacts above `warn` (fraction), in one state.
pub fn grain_overlaps(p: &Particles, warn: f64) -> (f64, u64) {
    use std::collections::HashMap;
    let cell = 2.0 * p.max_radius();
    if p.is_empty() || cell <= 0.0 {
        return (0.0, 0);
    }
    let key = |x: glam::DVec3| ((x.x / cell).floor() as i64, (x.y / cell).floor() as i64, (x.z / cell).floor() as i64);
    let mut grid: HashMap<(i64, i64, i64), Vec<usize>> = HashMap::new();
    for i in 0..p.len() {
        grid.entry(key(p.pos[i])).or_default().push(i);
    }
    let (mut max, mut n) = (0.0f64, 0u64);
    for i in 0..p.len() {
        let (a, b, c) = key(p.pos[i]);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    for &j in grid.get(&(a + dx, b + dy, c + dz)).map(Vec::as_slice).unwrap_or(&[]) {
                        if j <= i {
                            continue;
                        }
                        let ov = p.radius[i] + p.radius[j] - p.pos[i].distance(p.pos[j]);
                        if ov > 0.0 {
                            let r = ov / p.radius[i].min(p.radius[j]);
                            max = max.max(r);
                            if r > warn {
                                n += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    (max, n)
}
