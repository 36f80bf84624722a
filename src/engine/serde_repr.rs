//! Serde representations of the internally tagged enums [`Shape`] and [`Dynamics`].
//!
//! Case files (TOML, JSON) write them internally tagged: `{ type = "plane", origin = …, … }`,
//! `{ model = "six_dof" }`. Binary formats such as postcard, which the checkpoints of
//! [`World::to_bytes`](super::World::to_bytes) use, cannot read internally tagged enums (they need
//! a self-describing format), so there the same enums are written externally tagged. The choice is
//! made by `is_human_readable()`.

use super::body::{Dynamics, Prescribed};
use super::walls::{Cylinder, Disk, Plane, Rectangle, Shape, Shell, Triangle};
use glam::DVec3;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

#[derive(Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
enum ShapeTaggedRef<'a> {
    Plane(&'a Plane),
    Disk(&'a Disk),
    Rectangle(&'a Rectangle),
    Cylinder(&'a Cylinder),
    Shell(&'a Shell),
    Triangle(&'a Triangle),
}

#[derive(Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
enum ShapeTagged {
    Plane(Plane),
    Disk(Disk),
    Rectangle(Rectangle),
    Cylinder(Cylinder),
    Shell(Shell),
    Triangle(Triangle),
}

#[derive(Serialize)]
enum ShapeBinRef<'a> {
    Plane(&'a Plane),
    Disk(&'a Disk),
    Rectangle(&'a Rectangle),
    Cylinder(&'a Cylinder),
    Shell(&'a Shell),
    Triangle(&'a Triangle),
}

#[derive(Deserialize)]
enum ShapeBin {
    Plane(Plane),
    Disk(Disk),
    Rectangle(Rectangle),
    Cylinder(Cylinder),
    Shell(Shell),
    Triangle(Triangle),
}

impl Serialize for Shape {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if s.is_human_readable() {
            match self {
                Shape::Plane(x) => ShapeTaggedRef::Plane(x),
                Shape::Disk(x) => ShapeTaggedRef::Disk(x),
                Shape::Rectangle(x) => ShapeTaggedRef::Rectangle(x),
                Shape::Cylinder(x) => ShapeTaggedRef::Cylinder(x),
                Shape::Shell(x) => ShapeTaggedRef::Shell(x),
                Shape::Triangle(x) => ShapeTaggedRef::Triangle(x),
            }
            .serialize(s)
        } else {
            match self {
                Shape::Plane(x) => ShapeBinRef::Plane(x),
                Shape::Disk(x) => ShapeBinRef::Disk(x),
                Shape::Rectangle(x) => ShapeBinRef::Rectangle(x),
                Shape::Cylinder(x) => ShapeBinRef::Cylinder(x),
                Shape::Shell(x) => ShapeBinRef::Shell(x),
                Shape::Triangle(x) => ShapeBinRef::Triangle(x),
            }
            .serialize(s)
        }
    }
}

impl<'de> Deserialize<'de> for Shape {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(if d.is_human_readable() {
            match ShapeTagged::deserialize(d)? {
                ShapeTagged::Plane(x) => Shape::Plane(x),
                ShapeTagged::Disk(x) => Shape::Disk(x),
                ShapeTagged::Rectangle(x) => Shape::Rectangle(x),
                ShapeTagged::Cylinder(x) => Shape::Cylinder(x),
                ShapeTagged::Shell(x) => Shape::Shell(x),
                ShapeTagged::Triangle(x) => Shape::Triangle(x),
            }
        } else {
            match ShapeBin::deserialize(d)? {
                ShapeBin::Plane(x) => Shape::Plane(x),
                ShapeBin::Disk(x) => Shape::Disk(x),
                ShapeBin::Rectangle(x) => Shape::Rectangle(x),
                ShapeBin::Cylinder(x) => Shape::Cylinder(x),
                ShapeBin::Shell(x) => Shape::Shell(x),
                ShapeBin::Triangle(x) => Shape::Triangle(x),
            }
        })
    }
}

#[derive(Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
enum DynamicsTagged {
    Prescribed(Prescribed),
    Reactive1D { axis: DVec3 },
    SixDof,
}

#[derive(Serialize, Deserialize)]
enum DynamicsBin {
    Prescribed(Prescribed),
    Reactive1D { axis: DVec3 },
    SixDof,
}

impl Serialize for Dynamics {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if s.is_human_readable() {
            match *self {
                Dynamics::Prescribed(p) => DynamicsTagged::Prescribed(p),
                Dynamics::Reactive1D { axis } => DynamicsTagged::Reactive1D { axis },
                Dynamics::SixDof => DynamicsTagged::SixDof,
            }
            .serialize(s)
        } else {
            match *self {
                Dynamics::Prescribed(p) => DynamicsBin::Prescribed(p),
                Dynamics::Reactive1D { axis } => DynamicsBin::Reactive1D { axis },
                Dynamics::SixDof => DynamicsBin::SixDof,
            }
            .serialize(s)
        }
    }
}

impl<'de> Deserialize<'de> for Dynamics {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(if d.is_human_readable() {
            match DynamicsTagged::deserialize(d)? {
                DynamicsTagged::Prescribed(p) => Dynamics::Prescribed(p),
                DynamicsTagged::Reactive1D { axis } => Dynamics::Reactive1D { axis },
                DynamicsTagged::SixDof => Dynamics::SixDof,
            }
        } else {
            match DynamicsBin::deserialize(d)? {
                DynamicsBin::Prescribed(p) => Dynamics::Prescribed(p),
                DynamicsBin::Reactive1D { axis } => Dynamics::Reactive1D { axis },
                DynamicsBin::SixDof => Dynamics::SixDof,
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn human_readable_forms_stay_internally_tagged() {
        let shape = Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z });
        let json = serde_json::to_string(&shape).unwrap();
        assert!(json.starts_with(r#"{"type":"plane","#), "{json}");
        assert_eq!(serde_json::from_str::<Shape>(&json).unwrap(), shape);
        let toml_text =
            "type = \"shell\"\ncentre = [0.0, 0.0, 1.0]\naxis = [0.0, 0.0, 1.0]\nradius = 0.5\nopening_angle = 0.0\n";
        let shell: Shape = toml::from_str(toml_text).unwrap();
        assert!(matches!(shell, Shape::Shell(Shell { radius, .. }) if radius == 0.5));
        let dynamics = Dynamics::Reactive1D { axis: -DVec3::Z };
        let json = serde_json::to_string(&dynamics).unwrap();
        assert!(json.contains(r#""model":"#), "{json}");
        assert_eq!(serde_json::from_str::<Dynamics>(&json).unwrap(), dynamics);
        assert_eq!(serde_json::from_str::<Dynamics>(r#"{"model":"six_dof"}"#).unwrap(), Dynamics::SixDof);
    }

    /// Regression: postcard cannot read internally tagged enums (`WontImplement`), which made
    /// `World::from_bytes` fail for every world with a wall or a body.
    #[test]
    fn binary_forms_round_trip_through_postcard() {
        let shapes = vec![
            Shape::Plane(Plane { origin: DVec3::X, normal: DVec3::Z }),
            Shape::Disk(Disk { origin: DVec3::ZERO, normal: DVec3::Y, radius: 1.0, hole_radius: 0.2 }),
            Shape::Rectangle(Rectangle { corner: DVec3::ZERO, edge1: DVec3::X, edge2: DVec3::Y }),
            Shape::Cylinder(Cylinder { origin: DVec3::ZERO, axis: DVec3::Z, radius: 1.0, length: 2.0, taper: 1.0 }),
            Shape::Shell(Shell { centre: DVec3::ZERO, axis: DVec3::Z, radius: 0.5, opening_angle: 0.3 }),
        ];
        let bytes = postcard::to_stdvec(&shapes).unwrap();
        assert_eq!(postcard::from_bytes::<Vec<Shape>>(&bytes).unwrap(), shapes);
        let dynamics = vec![
            Dynamics::Prescribed(Prescribed::default()),
            Dynamics::Reactive1D { axis: -DVec3::Z },
            Dynamics::SixDof,
        ];
        let bytes = postcard::to_stdvec(&dynamics).unwrap();
        assert_eq!(postcard::from_bytes::<Vec<Dynamics>>(&bytes).unwrap(), dynamics);
    }
}
