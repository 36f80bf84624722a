//! ASCII STL meshes (metres) for the external codes: the container's open side wall, the lab
//! floor, and the projectile's wall parts. LIGGGHTS (`fix mesh/surface`) and YADE (`ymport.stl`)
//! read the same files, so both codes see the same facets.

pub use crate::engine::walls::mesh::{Facet, open_cylinder, square};
use glam::DVec3;
use std::fmt::Write;

/// ASCII STL text of `tris` as solid `name`, vertices written in shortest round-trip form.
pub fn ascii(name: &str, tris: &[Facet]) -> String {
    let mut s = String::with_capacity(tris.len() * 260 + 64);
    let _ = writeln!(s, "solid {name}");
    for t in tris {
        let n = (t[1] - t[0]).cross(t[2] - t[0]);
        let n = if n.length() > 0.0 { n.normalize() } else { DVec3::Z };
        let _ = writeln!(s, " facet normal {:e} {:e} {:e}", n.x, n.y, n.z);
        s.push_str("  outer loop\n");
        for v in t {
            let _ = writeln!(s, "   vertex {:e} {:e} {:e}", v.x, v.y, v.z);
        }
        s.push_str("  endloop\n endfacet\n");
    }
    let _ = writeln!(s, "endsolid {name}");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_stl_lists_every_facet() {
        let s = ascii("floor", &square(0.2, 0.0));
        assert_eq!(s.matches("facet normal").count(), 2);
        assert!(s.starts_with("solid floor\n") && s.ends_with("endsolid floor\n"));
    }
}
