//! The robot's surroundings: the table and scene objects as solid primitives in the robot's root
//! frame (WAIST for HIRO).
//!
//! Shapes follow MoveIt's `shape_msgs/SolidPrimitive`: a `type` and a `dimensions` array —
//! `box`: `[x, y, z]` full side lengths; `sphere`: `[radius]`; `cylinder`: `[height, radius]`, the
//! height along the object's +z, centred on its pose.

use serde::{Deserialize, Serialize};

use crate::error::{Result, RobotError};
use crate::math::{Iso, Pose, parry_aabb, parry_shape};
use crate::model::Primitive;

/// The kind of a solid primitive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolidPrimitiveType {
    /// `dimensions = [x, y, z]`.
    Box,
    /// `dimensions = [radius]`.
    Sphere,
    /// `dimensions = [height, radius]`.
    Cylinder,
}

/// A MoveIt-style solid primitive.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolidPrimitive {
    /// Which shape.
    #[serde(rename = "type")]
    pub kind: SolidPrimitiveType,
    /// Its dimensions, in the order MoveIt uses.
    pub dimensions: Vec<f64>,
}

impl SolidPrimitive {
    /// A box with full side lengths.
    pub fn cuboid(x: f64, y: f64, z: f64) -> Self {
        SolidPrimitive {
            kind: SolidPrimitiveType::Box,
            dimensions: vec![x, y, z],
        }
    }

    /// A sphere.
    pub fn sphere(radius: f64) -> Self {
        SolidPrimitive {
            kind: SolidPrimitiveType::Sphere,
            dimensions: vec![radius],
        }
    }

    /// A cylinder along +z: height first, then radius.
    pub fn cylinder(height: f64, radius: f64) -> Self {
        SolidPrimitive {
            kind: SolidPrimitiveType::Cylinder,
            dimensions: vec![height, radius],
        }
    }

    /// The solid primitive of a box, sphere or cylinder [`Primitive`] (`None` for a capsule, which
    /// MoveIt's `SolidPrimitive` set has no room for here).
    pub fn from_primitive(p: &Primitive) -> Option<Self> {
        match *p {
            Primitive::Box { size } => Some(Self::cuboid(size[0], size[1], size[2])),
            Primitive::Sphere { radius } => Some(Self::sphere(radius)),
            Primitive::Cylinder { radius, length } => Some(Self::cylinder(length, radius)),
            Primitive::Capsule { .. } => None,
        }
    }

    /// Validates the dimensions and converts to a [`Primitive`]. `field` names the shape in errors.
    pub fn to_primitive(&self, field: &str) -> Result<Primitive> {
        let names: &[&str] = match self.kind {
            SolidPrimitiveType::Box => &["x", "y", "z"],
            SolidPrimitiveType::Sphere => &["radius"],
            SolidPrimitiveType::Cylinder => &["height", "radius"],
        };
        if self.dimensions.len() != names.len() {
            return Err(RobotError::InvalidShape {
                field: format!("{field}.dimensions"),
                message: format!(
                    "a {:?} takes {} dimensions ({}), got {}",
                    self.kind,
                    names.len(),
                    names.join(", "),
                    self.dimensions.len()
                )
                .to_lowercase(),
            });
        }
        for (i, (&v, name)) in self.dimensions.iter().zip(names).enumerate() {
            if !(v.is_finite() && v > 0.0) {
                return Err(RobotError::InvalidShape {
                    field: format!("{field}.dimensions[{i}]"),
                    message: format!("{name} must be positive and finite, got {v}"),
                });
            }
        }
        let d = &self.dimensions;
        Ok(match self.kind {
            SolidPrimitiveType::Box => Primitive::Box {
                size: [d[0], d[1], d[2]],
            },
            SolidPrimitiveType::Sphere => Primitive::Sphere { radius: d[0] },
            SolidPrimitiveType::Cylinder => Primitive::Cylinder {
                radius: d[1],
                length: d[0],
            },
        })
    }
}

/// One named obstacle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Obstacle {
    /// A name for reports (`table`, `mug`, `bowl`, ...).
    pub name: String,
    /// Its shape.
    pub shape: SolidPrimitive,
    /// The pose of the shape's centre in the robot's root frame.
    pub pose: Pose,
}

/// Everything around the robot.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Environment {
    /// The obstacles.
    pub obstacles: Vec<Obstacle>,
}

/// An obstacle validated and converted for collision queries.
#[derive(Clone)]
pub struct PreparedObstacle {
    /// Its name.
    pub name: String,
    /// Its primitive.
    pub primitive: Primitive,
    /// The parry shape.
    pub shape: parry3d::shape::SharedShape,
    /// The shape collision checks use: `shape` grown by `margin` in every direction.
    pub check_shape: parry3d::shape::SharedShape,
    /// How much `check_shape` is grown (metres).
    pub margin: f64,
    /// Pose of the parry shape in the root frame.
    pub pose: Iso,
    /// World bounding box of `check_shape`, minimum corner.
    pub aabb_min: nalgebra::Vector3<f64>,
    /// World bounding box of `check_shape`, maximum corner.
    pub aabb_max: nalgebra::Vector3<f64>,
}

impl std::fmt::Debug for PreparedObstacle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PreparedObstacle")
            .field("name", &self.name)
            .field("primitive", &self.primitive)
            .finish()
    }
}

impl Environment {
    /// Validates every obstacle (finite pose, unit quaternion, positive dimensions) and prepares it.
    pub fn prepare(&self) -> Result<Vec<PreparedObstacle>> {
        self.prepare_with_margin(0.0, &|_| false)
    }

    /// Like [`Environment::prepare`], with the obstacles for which `grow(name)` holds grown by
    /// `margin` metres for collision checks (a box gets rounded edges, a cylinder a rounded rim, a
    /// sphere a larger radius).
    pub fn prepare_with_margin(
        &self,
        margin: f64,
        grow: &dyn Fn(&str) -> bool,
    ) -> Result<Vec<PreparedObstacle>> {
        check_margin("margin", margin)?;
        self.prepare_with_margins(&|name| if grow(name) { margin } else { 0.0 })
    }

    /// Like [`Environment::prepare_with_margin`], each obstacle grown by `margin_of(name)` metres
    /// (finite and ≥ 0, else an error naming the obstacle).
    pub fn prepare_with_margins(
        &self,
        margin_of: &dyn Fn(&str) -> f64,
    ) -> Result<Vec<PreparedObstacle>> {
        self.obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| {
                let field = format!("obstacles[{i}]");
                let primitive = o.shape.to_primitive(&format!("{field}.shape"))?;
                let pose = o.pose.to_iso(&format!("{field}.pose"))?;
                let (shape, correction) = parry_shape(&primitive);
                let margin = margin_of(&o.name);
                check_margin(&format!("{field}.margin"), margin)?;
                let check_shape =
                    crate::math::grown_shape(&primitive, margin).unwrap_or_else(|| shape.clone());
                let pose = pose * correction;
                let (aabb_min, aabb_max) = parry_aabb(&check_shape, &pose);
                Ok(PreparedObstacle {
                    name: o.name.clone(),
                    primitive,
                    shape,
                    check_shape,
                    margin,
                    pose,
                    aabb_min,
                    aabb_max,
                })
            })
            .collect()
    }
}

/// A margin must be finite and not negative.
pub(crate) fn check_margin(field: &str, margin: f64) -> Result<()> {
    if margin.is_finite() && margin >= 0.0 {
        Ok(())
    } else {
        Err(RobotError::NonFinite {
            field: field.into(),
            value: margin,
        })
    }
}
