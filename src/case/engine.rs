//! The engines ejecta drives, and the contact conventions each applies to a case: the one place
//! that says what LIGGGHTS and YADE do differently from the native engine.

use super::{Case, KtConvention, WallMesh};
use crate::engine::{SlipRule, SpringFrame};
use serde::{Deserialize, Serialize};

/// An engine that runs an impact case.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Engine {
    /// ejecta's own soft-sphere DEM engine.
    Native,
    /// LIGGGHTS-PUBLIC 3.8.0 (`liggghts`).
    Liggghts,
    /// YADE 2023.02a (`yade`).
    Yade,
}

/// The contact conventions an engine applies to a case.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Conventions {
    /// What happens to the tangential spring when the Coulomb limit is exceeded.
    pub slip: SlipRule,
    /// How the stored tangential spring follows the contact frame.
    pub frame: SpringFrame,
    /// Whether tensile normal forces are clipped to zero.
    pub clip: bool,
    /// Exact wall primitives or the decks' triangle meshes.
    pub walls: WallMesh,
    /// How the tangential stiffness is set.
    pub kt: KtConvention,
}

impl Engine {
    /// Every engine, native first.
    pub const ALL: [Engine; 3] = [Engine::Native, Engine::Liggghts, Engine::Yade];
    /// The external codes.
    pub const EXTERNAL: [Engine; 2] = [Engine::Liggghts, Engine::Yade];

    /// Engine name as used on the command line and in run directories.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Native => "native",
            Engine::Liggghts => "liggghts",
            Engine::Yade => "yade",
        }
    }
    /// Parses "native", "liggghts" or "yade".
    pub fn from_name(s: &str) -> Option<Engine> {
        Engine::ALL.into_iter().find(|e| e.name() == s)
    }
    /// Whether the engine is an external code (run from a generated deck).
    pub fn is_external(self) -> bool {
        self != Engine::Native
    }
    /// The executable looked for on PATH (`None` for the native engine).
    pub fn binary(self) -> Option<&'static str> {
        self.is_external().then(|| self.name())
    }
    /// The conventions this engine applies to `case`: native follows the case; LIGGGHTS truncates
    /// the tangential spring and projects it onto the new tangent plane, clips when the case does
    /// (`limitForce on`), sets k_t as the case does and runs the decks' triangle meshes; YADE
    /// truncates, turns the spring with the spin and the normal as pkdgrav does
    /// (`ScGeom::rotate`, to first order), always clips, ties k_s to t_c and e_t and runs the
    /// same meshes.
    pub fn conventions(self, case: &Case) -> Conventions {
        let o = &case.options;
        match self {
            Engine::Native => Conventions {
                slip: o.slip_rule,
                frame: case.spring_frame,
                clip: o.clip_tensile,
                walls: case.wall_mesh,
                kt: case.kt_convention,
            },
            Engine::Liggghts => Conventions {
                slip: SlipRule::Truncate,
                frame: SpringFrame::Project,
                clip: o.clip_tensile,
                walls: WallMesh::Facets,
                kt: KtConvention::Ratio,
            },
            Engine::Yade => Conventions {
                slip: SlipRule::Truncate,
                frame: SpringFrame::Pkdgrav,
                clip: true,
                walls: WallMesh::Facets,
                kt: KtConvention::Yade,
            },
        }
    }
}

impl std::fmt::Display for Engine {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
