//! Legacy ASCII VTK (POLYDATA vertices with point data) for ParaView: one file per snapshot,
//! grains as points carrying id, radius (m), velocity (m/s), speed (m/s) and displacement since
//! the start (m). Hand-written: the format is small and the crate landscape for legacy VTK is thin.

use crate::engine::Particles;
use glam::DVec3;
use std::fmt::Write;

/// VTK text of a grain state. `initial` maps grain id → initial position, for displacements.
pub fn grains_vtk(p: &Particles, title: &str, initial: &dyn Fn(u32) -> Option<DVec3>) -> String {
    let n = p.len();
    let order = p.order_by_id();
    let mut s = String::with_capacity(n * 120);
    let _ = writeln!(s, "# vtk DataFile Version 3.0\n{title}\nASCII\nDATASET POLYDATA\nPOINTS {n} double");
    for &i in &order {
        let x = p.pos[i];
        let _ = writeln!(s, "{:e} {:e} {:e}", x.x, x.y, x.z);
    }
    let _ = writeln!(s, "VERTICES {n} {}", 2 * n);
    for k in 0..n {
        let _ = writeln!(s, "1 {k}");
    }
    let _ = writeln!(s, "POINT_DATA {n}\nSCALARS id int 1\nLOOKUP_TABLE default");
    for &i in &order {
        let _ = writeln!(s, "{}", p.id[i]);
    }
    let _ = writeln!(s, "SCALARS radius double 1\nLOOKUP_TABLE default");
    for &i in &order {
        let _ = writeln!(s, "{:e}", p.radius[i]);
    }
    let _ = writeln!(s, "SCALARS speed double 1\nLOOKUP_TABLE default");
    for &i in &order {
        let _ = writeln!(s, "{:e}", p.vel[i].length());
    }
    let _ = writeln!(s, "VECTORS velocity double");
    for &i in &order {
        let v = p.vel[i];
        let _ = writeln!(s, "{:e} {:e} {:e}", v.x, v.y, v.z);
    }
    let _ = writeln!(s, "SCALARS displacement double 1\nLOOKUP_TABLE default");
    for &i in &order {
        let d = initial(p.id[i]).map_or(0.0, |x0| p.pos[i].distance(x0));
        let _ = writeln!(s, "{d:e}");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_counts_match() {
        let mut p = Particles::default();
        p.push(DVec3::ZERO, DVec3::X, 1.0, 1.0, 0);
        p.push(DVec3::ONE, DVec3::Y, 1.0, 1.0, 0);
        let s = grains_vtk(&p, "t", &|_| Some(DVec3::ZERO));
        assert!(s.contains("POINTS 2 double"));
        assert!(s.contains("VERTICES 2 4"));
        assert!(s.contains("POINT_DATA 2"));
        assert_eq!(s.lines().filter(|l| l.starts_with("SCALARS")).count(), 4);
    }
}
