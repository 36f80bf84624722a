//! The native SSDEM engine (docs/model.md §1–9): particles, neighbour search, the contact law, wall
//! primitives, rigid bodies (container and projectile), and the step pipeline.

pub mod body;
pub mod contact;
pub mod neighbors;
pub mod particles;
mod serde_repr;
pub mod walls;
pub mod world;

#[cfg(test)]
mod world_tests;

pub use body::{Body, BodyGeometry, BodyPart, Dynamics, Prescribed, ReducedMass};
pub use contact::{ContactOptions, FacetPoint, PairLaw, PairMaterial, RollingLever, SlipRule, SpringFrame};
pub use particles::Particles;
pub use walls::Shape;
pub use world::{Diverged, Energy, MaterialTable, World, WorldConfig};
