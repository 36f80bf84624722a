//! Rigid bodies made of wall primitives: the container and funnel (prescribed motion) and the
//! projectile (docs/model.md §8–9). Three projectile models:
//!
//! * [`Dynamics::Reactive1D`] — the paper's quasi-reactive wall (S14 §2.3): only the motion along
//!   the initial track is integrated, from the summed reaction of all grain contacts plus gravity;
//!   lateral forces and torques are ignored.
//! * [`Dynamics::SixDof`] — a full rigid body: mass, inertia tensor, torques from every contact.
//! * a [`BodyGeometry::Sphere`] with six degrees of freedom — the free soft-sphere projectile
//!   particle, whose contacts use the particle–particle geometry.

use super::walls::{Shape, Shell};
use glam::{DMat3, DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// Prescribed kinematics of a wall body: X(t) = X₀ + v τ + A [sin(ω τ + 2π φ) − sin(2π φ)] ô with
/// τ = t − t₀, t the simulation time and t₀ the start time, so that the body sits at its
/// placement X₀ at t₀ (S12 Appendix; pkdgrav walls doc).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Prescribed {
    /// Constant translational velocity v (m/s).
    pub velocity: DVec3,
    /// Oscillation amplitude A (m).
    pub amplitude: f64,
    /// Oscillation angular frequency ω (rad/s).
    pub angular_frequency: f64,
    /// Oscillation phase φ (cycles, dimensionless).
    pub phase: f64,
    /// Oscillation direction ô (unit vector; normalised on use).
    pub direction: DVec3,
    /// Start time t₀ (s): the simulation time at which the body is at its placement X₀.
    pub start_time: f64,
}

impl Prescribed {
    /// Displacement from the initial placement at time `t` (m).
    pub fn displacement(&self, t: f64) -> DVec3 {
        let t = t - self.start_time;
        let mut d = self.velocity * t;
        if self.amplitude != 0.0 {
            let arg = self.angular_frequency * t + 2.0 * std::f64::consts::PI * self.phase;
            d += self.amplitude
                * (arg.sin() - (2.0 * std::f64::consts::PI * self.phase).sin())
                * self.direction.normalize_or_zero();
        }
        d
    }
    /// Velocity at time `t` (m/s).
    pub fn velocity_at(&self, t: f64) -> DVec3 {
        let t = t - self.start_time;
        let mut v = self.velocity;
        if self.amplitude != 0.0 {
            let arg = self.angular_frequency * t + 2.0 * std::f64::consts::PI * self.phase;
            v += self.amplitude * self.angular_frequency * arg.cos() * self.direction.normalize_or_zero();
        }
        v
    }
}

/// How a body moves.
///
/// Serialised internally tagged (`model = "six_dof"`, …) in human-readable formats and externally
/// tagged in binary ones (checkpoints), see `engine::serde_repr`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Dynamics {
    /// Moves as prescribed; feels no reaction (infinite mass).
    Prescribed(Prescribed),
    /// The paper's quasi-reactive projectile: 1 DOF along `axis` (unit), driven by the summed
    /// contact reaction and gravity.
    Reactive1D {
        /// Direction of the track (unit vector).
        axis: DVec3,
    },
    /// Full rigid body, six degrees of freedom, gravity included.
    SixDof,
}

/// Which reduced mass a grain–body contact uses in its dashpots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ReducedMass {
    /// μ = m_grain, as pkdgrav and S14 use for walls and the projectile.
    #[default]
    Grain,
    /// μ = m M/(m + M), the physical reduced mass.
    True,
}

/// One wall primitive of a body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BodyPart {
    /// Shape in the body frame (m). For a body at rest at the origin this is the world frame.
    pub shape: Shape,
    /// Material index of the part.
    pub material: u16,
    /// Spin of the surface about the part's own axis (rad/s): adds Ω N̂ × (Q − O) to the surface
    /// velocity without moving the geometry (plane, disk, cylinder, shell).
    pub spin: f64,
}

/// What a body is made of.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum BodyGeometry {
    /// An assembly of zero-thickness wall primitives.
    Walls(Vec<BodyPart>),
    /// A solid soft sphere centred on the body's reference point.
    Sphere {
        /// Radius (m).
        radius: f64,
        /// Material index.
        material: u16,
    },
}

/// A rigid body and its state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Name used in outputs (e.g. "container", "projectile").
    pub name: String,
    /// Geometry.
    pub geometry: BodyGeometry,
    /// Motion model.
    pub dynamics: Dynamics,
    /// Mass M (kg); unused for prescribed bodies.
    pub mass: f64,
    /// Principal moments of inertia in the body frame (kg m²); unused unless six-DOF.
    pub inertia: DVec3,
    /// Reduced-mass convention for grain contacts (dynamic bodies only).
    pub reduced_mass: ReducedMass,
    /// Reference point (centre of mass for dynamic bodies) in the world frame (m).
    pub pos: DVec3,
    /// Reference point at t = 0 (m), for prescribed motion.
    pub pos0: DVec3,
    /// Orientation body → world.
    pub orient: DQuat,
    /// Velocity of the reference point (m/s).
    pub vel: DVec3,
    /// Angular momentum about the reference point, world frame (kg m²/s).
    pub ang_mom: DVec3,
    /// Summed contact reaction force on the body (N) of the last evaluation.
    pub force: DVec3,
    /// Summed contact reaction torque about the reference point (N m).
    pub torque: DVec3,
}

impl Body {
    /// A fixed or prescribed-motion body of wall parts placed at the origin.
    pub fn walls(name: &str, parts: Vec<BodyPart>, motion: Prescribed) -> Self {
        Self {
            name: name.to_string(),
            geometry: BodyGeometry::Walls(parts),
            dynamics: Dynamics::Prescribed(motion),
            mass: f64::INFINITY,
            inertia: DVec3::splat(f64::INFINITY),
            reduced_mass: ReducedMass::Grain,
            pos: DVec3::ZERO,
            pos0: DVec3::ZERO,
            orient: DQuat::IDENTITY,
            vel: motion.velocity_at(0.0),
            ang_mom: DVec3::ZERO,
            force: DVec3::ZERO,
            torque: DVec3::ZERO,
        }
    }

    /// True unless the body is prescribed to stay where it is (no velocity, no oscillation).
    pub fn moves(&self) -> bool {
        match self.dynamics {
            Dynamics::Prescribed(m) => m.velocity != DVec3::ZERO || m.amplitude != 0.0,
            _ => true,
        }
    }

    /// True if the body's motion responds to contact forces.
    pub fn is_dynamic(&self) -> bool {
        !matches!(self.dynamics, Dynamics::Prescribed(_))
    }

    /// Inverse inertia tensor in the world frame (1/(kg m²)); zero for non-rotating models.
    pub fn inv_inertia_world(&self) -> DMat3 {
        match self.dynamics {
            Dynamics::SixDof => {
                let r = DMat3::from_quat(self.orient);
                let d = DMat3::from_diagonal(self.inertia.recip());
                r * d * r.transpose()
            }
            _ => DMat3::ZERO,
        }
    }

    /// Angular velocity (rad/s, world frame) for angular momentum `l`.
    pub fn omega_for(&self, l: DVec3) -> DVec3 {
        self.inv_inertia_world() * l
    }

    /// Current angular velocity (rad/s).
    pub fn omega(&self) -> DVec3 {
        self.omega_for(self.ang_mom)
    }

    /// Acceleration (m/s²) from the stored reaction force and gravity `g`.
    pub fn acceleration(&self, g: DVec3) -> DVec3 {
        match self.dynamics {
            Dynamics::Prescribed(_) => DVec3::ZERO,
            Dynamics::Reactive1D { axis } => (self.force.dot(axis) / self.mass + g.dot(axis)) * axis,
            Dynamics::SixDof => self.force / self.mass + g,
        }
    }

    /// The body's parts placed in the world frame, one [`Shape`] per part; a sphere body gives a
    /// closed shell (used for candidate search only).
    pub fn world_shapes(&self) -> Vec<Shape> {
        match &self.geometry {
            BodyGeometry::Walls(parts) => parts.iter().map(|p| p.shape.transformed(self.orient, self.pos)).collect(),
            BodyGeometry::Sphere { radius, .. } => {
                vec![Shape::Shell(Shell { centre: self.pos, axis: DVec3::Z, radius: *radius, opening_angle: 0.0 })]
            }
        }
    }

    /// Number of parts (1 for a sphere).
    pub fn n_parts(&self) -> usize {
        match &self.geometry {
            BodyGeometry::Walls(p) => p.len(),
            BodyGeometry::Sphere { .. } => 1,
        }
    }

    /// Lowest extent of the body along direction `dir` (m): min over its points of x·dir, i.e.
    /// the tip position along a track for dir = track direction is −support(−dir).
    pub fn support(&self, dir: DVec3) -> f64 {
        self.world_shapes().iter().map(|s| s.support(dir)).fold(f64::NEG_INFINITY, f64::max)
    }

    /// Radius of a sphere about the reference point enclosing the body (m).
    pub fn bounding_radius(&self) -> f64 {
        self.world_shapes()
            .iter()
            .map(|s| s.bounding_sphere().map_or(f64::INFINITY, |(c, r)| c.distance(self.pos) + r))
            .fold(0.0, f64::max)
    }

    /// Kinetic energy (J), 0 for prescribed bodies.
    pub fn kinetic_energy(&self) -> f64 {
        if !self.is_dynamic() {
            return 0.0;
        }
        0.5 * self.mass * self.vel.length_squared() + 0.5 * self.ang_mom.dot(self.omega())
    }
}

/// Origin and unit axis about which a part's surface spin is applied (m, unit vector): the
/// normal of planes, disks, rectangles and triangles, the axis of cylinders and shells.
pub fn spin_axis(shape: &Shape) -> (DVec3, DVec3) {
    match shape {
        Shape::Plane(p) => (p.origin, p.normal),
        Shape::Disk(d) => (d.origin, d.normal),
        Shape::Rectangle(r) => (r.corner, r.edge1.cross(r.edge2).normalize_or_zero()),
        Shape::Cylinder(c) => (c.origin, c.axis),
        Shape::Shell(s) => (s.centre, s.axis),
        Shape::Triangle(t) => (t.vertices[0], t.normal()),
    }
}
