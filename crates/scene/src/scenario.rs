//! The scenario file (`assets/scenario.toml`): every number of the experiment — table, voxel
//! space, tiles, the object catalog, the grasp and the sampling ranges of the two conditions.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::{Translation3, UnitQuaternion};
use robot::environment::{SolidPrimitive, SolidPrimitiveType};
use robot::model::Primitive;
use robot::{Iso, Obstacle, Pose};
use serde::Deserialize;

use crate::error::{Result, SceneError};
use crate::grid::GridSpec;
use crate::smooth::Kernel;
use crate::tiles::Tiling;

/// The whole scenario.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The table.
    pub table: TableSpec,
    /// The voxel space, tiles and smoothing.
    pub voxels: VoxelSpec,
    /// The object catalog by name.
    pub objects: BTreeMap<String, ObjectSpec>,
    /// The grasp.
    pub grasp: GraspSpec,
    /// The paper's conditions by name (`"1"`, `"2"`).
    pub conditions: BTreeMap<String, ConditionSpec>,
    /// How obstacles are placed.
    pub placement: PlacementSpec,
}

/// The table top.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableSpec {
    /// Centre of the top surface in WAIST.
    pub position: [f64; 3],
    /// Rotation about WAIST z.
    pub yaw: f64,
    /// Full sizes of the top board `[x, y, z]`.
    pub size: [f64; 3],
}

/// The voxel space.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VoxelSpec {
    /// Voxels along x, y, z.
    pub dims: [u16; 3],
    /// Voxel side.
    pub voxel: f64,
    /// Minimum corner in the TABLE frame.
    pub origin: [f64; 3],
    /// Tile side.
    pub tile: f64,
    /// σ of the smoothing mask, voxels.
    pub sigma: f64,
}

/// Goal or obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// The object to grasp.
    Goal,
    /// Something to avoid.
    Obstacle,
}

/// One catalog object.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    /// Goal or obstacle.
    pub role: Role,
    /// Its primitives.
    pub parts: Vec<PartSpec>,
}

/// One primitive of an object, in the object's frame (origin on the table at the object's centre).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartSpec {
    /// Shape kind (MoveIt names).
    pub shape: SolidPrimitiveType,
    /// MoveIt dimensions.
    pub dimensions: Vec<f64>,
    /// Centre of the primitive.
    pub at: [f64; 3],
}

/// The grasp definition.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspSpec {
    /// Height of the grasp frame above the table.
    pub height: f64,
    /// Approach directions, as rotations of the nominal (+x of TABLE) about the mug's axis.
    pub approach_angles: Vec<f64>,
    /// The goal object's part the fingers close on (index in its `parts`).
    pub grasped_part: usize,
    /// A candidate is kept only when the robot's hand (every collider on the planning group's
    /// last frame) stays at least this far (metres) from every other part of the goal object, at
    /// the grasp and along the straight approach into it ([`crate::hand::Hand`]).
    pub finger_clearance: f64,
    /// Pre-grasp stand-off along the approach axis.
    pub pregrasp_distance: f64,
}

/// The sampling ranges of one condition, `[min, max]` each (TABLE frame).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionSpec {
    /// Goal x.
    pub goal_x: [f64; 2],
    /// Goal y.
    pub goal_y: [f64; 2],
    /// Goal yaw.
    pub goal_yaw: [f64; 2],
}

/// Obstacle placement.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacementSpec {
    /// Catalog names of the obstacles of every scene.
    pub obstacles: Vec<String>,
    /// Minimum gap between footprints.
    pub clearance: f64,
    /// Attempts per object before the obstacles are redrawn.
    pub attempts: usize,
}

impl Scenario {
    /// The scenario of an assets directory (`<assets_dir>/scenario.toml`).
    pub fn from_assets(assets_dir: &Path) -> Result<Self> {
        Self::from_file(&assets_dir.join("scenario.toml"))
    }

    /// Loads and validates a scenario file.
    pub fn from_file(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SceneError::Scenario(format!("cannot read {}: {e}", path.display())))?;
        Self::from_toml_str(&text).map_err(|e| match e {
            SceneError::Scenario(m) => SceneError::Scenario(format!("{}: {m}", path.display())),
            other => other,
        })
    }

    /// Parses and validates scenario text.
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let s: Scenario = toml::from_str(text).map_err(|e| SceneError::Scenario(e.to_string()))?;
        s.validate()?;
        Ok(s)
    }

    /// Checks every number and name.
    pub fn validate(&self) -> Result<()> {
        self.grid()?;
        self.tiling()?;
        Kernel::new(self.voxels.sigma)?;
        for (name, o) in &self.objects {
            if o.parts.is_empty() {
                return Err(SceneError::Scenario(format!("objects.{name}: no parts")));
            }
            self.parts(name)?;
        }
        let goals: Vec<&String> = self
            .objects
            .iter()
            .filter(|(_, o)| o.role == Role::Goal)
            .map(|(n, _)| n)
            .collect();
        if goals.len() != 1 {
            return Err(SceneError::Scenario(format!(
                "exactly one goal object expected, found {goals:?}"
            )));
        }
        let parts = self.objects[goals[0]].parts.len();
        if self.grasp.grasped_part >= parts {
            return Err(SceneError::Scenario(format!(
                "grasp.grasped_part: the goal object has {parts} parts, no part {}",
                self.grasp.grasped_part
            )));
        }
        let g = &self.grasp;
        if !(g.pregrasp_distance > 0.0 && g.pregrasp_distance <= 0.5) {
            return Err(SceneError::Scenario(format!(
                "grasp.pregrasp_distance: need (0, 0.5] m, got {}",
                g.pregrasp_distance
            )));
        }
        if let Some(a) = g.approach_angles.iter().find(|a| !a.is_finite()) {
            return Err(SceneError::Scenario(format!(
                "grasp.approach_angles: need finite angles, got {a}"
            )));
        }
        if !(self.grasp.finger_clearance.is_finite() && self.grasp.finger_clearance >= 0.0) {
            return Err(SceneError::Scenario(format!(
                "grasp.finger_clearance: need a finite distance >= 0, got {}",
                self.grasp.finger_clearance
            )));
        }
        for n in &self.placement.obstacles {
            if !self.objects.contains_key(n) {
                return Err(SceneError::Scenario(format!(
                    "placement.obstacles: unknown object `{n}`"
                )));
            }
        }
        for (c, spec) in &self.conditions {
            for (f, r) in [
                ("goal_x", spec.goal_x),
                ("goal_y", spec.goal_y),
                ("goal_yaw", spec.goal_yaw),
            ] {
                if !(r[0].is_finite() && r[1].is_finite() && r[0] <= r[1]) {
                    return Err(SceneError::Scenario(format!(
                        "conditions.{c}.{f}: need finite min <= max, got {r:?}"
                    )));
                }
            }
        }
        Ok(())
    }

    /// The voxel grid (TABLE frame).
    pub fn grid(&self) -> Result<GridSpec> {
        GridSpec::new(self.voxels.dims, self.voxels.voxel, self.voxels.origin)
    }

    /// The goal tiles over the voxel space's footprint.
    pub fn tiling(&self) -> Result<Tiling> {
        let g = self.grid()?;
        let max = g.max_corner();
        Tiling::new(
            [g.origin[0], g.origin[1]],
            [max[0] - g.origin[0], max[1] - g.origin[1]],
            self.voxels.tile,
        )
    }

    /// The smoothing mask.
    pub fn kernel(&self) -> Result<Kernel> {
        Kernel::new(self.voxels.sigma)
    }

    /// The TABLE frame in WAIST.
    pub fn table_pose(&self) -> Iso {
        let p = self.table.position;
        Iso::from_parts(
            Translation3::new(p[0], p[1], p[2]),
            UnitQuaternion::from_euler_angles(0.0, 0.0, self.table.yaw),
        )
    }

    /// The name of the goal object.
    pub fn goal_object(&self) -> &str {
        self.objects
            .iter()
            .find(|(_, o)| o.role == Role::Goal)
            .map(|(n, _)| n.as_str())
            .unwrap_or("")
    }

    /// The primitives of a catalog object in its own frame.
    pub fn parts(&self, name: &str) -> Result<Vec<(Primitive, [f64; 3])>> {
        let o = self
            .objects
            .get(name)
            .ok_or_else(|| SceneError::Scenario(format!("unknown object `{name}`")))?;
        o.parts
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let field = format!("objects.{name}.parts[{i}]");
                let prim = SolidPrimitive {
                    kind: p.shape,
                    dimensions: p.dimensions.clone(),
                }
                .to_primitive(&field)?;
                Ok((prim, p.at))
            })
            .collect()
    }

    /// Radius of the circle about the object's origin that contains its footprint.
    pub fn footprint_radius(&self, name: &str) -> Result<f64> {
        Ok(self
            .parts(name)?
            .iter()
            .map(|(prim, at)| {
                let r = match *prim {
                    Primitive::Box { size } => 0.5 * size[0].hypot(size[1]),
                    Primitive::Cylinder { radius, .. }
                    | Primitive::Sphere { radius }
                    | Primitive::Capsule { radius, .. } => radius,
                };
                at[0].hypot(at[1]) + r
            })
            .fold(0.0, f64::max))
    }

    /// The table top board as an obstacle in WAIST.
    pub fn table_obstacle(&self) -> Obstacle {
        let centre = self.table_pose() * nalgebra::Point3::new(0.0, 0.0, -0.5 * self.table.size[2]);
        let s = self.table.size;
        Obstacle {
            name: "table".into(),
            shape: SolidPrimitive::cuboid(s[0], s[1], s[2]),
            pose: Pose::from_iso(&Iso::from_parts(
                centre.coords.into(),
                self.table_pose().rotation,
            )),
        }
    }
}
