//! The immutable robot model: links, joints and collision primitives loaded from a URDF.
//!
//! A [`RobotModel`] is built once and then only read, so one instance can be shared by any number of
//! threads (`Arc<RobotModel>`). Joints are stored in topological order (a joint's parent link is
//! placed by an earlier joint or is the root), which makes forward kinematics a single pass.
//!
//! **Architecture Invariant:** this is the only module that sees `urdf_rs` types.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Unit, Vector3};

use crate::error::{Result, RobotError};
use crate::math::{Iso, iso_from_xyz_rpy};

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis, within limits.
    Revolute,
    /// Rotation about the axis, unlimited.
    Continuous,
    /// Translation along the axis, within limits.
    Prismatic,
    /// No motion.
    Fixed,
}

/// Position, velocity and acceleration limits of one joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Lower position limit (rad or m); `-inf` for continuous joints.
    pub lower: f64,
    /// Upper position limit (rad or m); `+inf` for continuous joints.
    pub upper: f64,
    /// Maximum speed (rad/s or m/s).
    pub velocity: f64,
    /// Maximum acceleration (rad/s² or m/s²), if known (URDF 1.2 or the side file).
    pub acceleration: Option<f64>,
}

/// One joint of the model.
#[derive(Clone, Debug)]
pub struct Joint {
    /// The URDF name.
    pub name: String,
    /// How it moves.
    pub kind: JointKind,
    /// Index of the parent link.
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// Transform from the parent link frame to the child link frame at zero position.
    pub origin: Iso,
    /// Unit axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// Limits; for a fixed joint all zero.
    pub limits: JointLimits,
    /// Index of this joint's value in a full configuration, `None` for a fixed joint.
    pub variable: Option<usize>,
}

/// A collision primitive, in its own frame. Dimensions follow URDF: full box side lengths, cylinder
/// and capsule along +z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Primitive {
    /// Box with full side lengths.
    Box {
        /// Full side lengths `[x, y, z]`.
        size: [f64; 3],
    },
    /// Sphere.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// Cylinder along +z, centred on its frame.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Full length.
        length: f64,
    },
    /// Capsule along +z, centred on its frame; `length` is the distance between the hemisphere centres.
    Capsule {
        /// Radius.
        radius: f64,
        /// Distance between the two hemisphere centres.
        length: f64,
    },
}

impl Primitive {
    /// Radius of the smallest sphere about the primitive's own origin that contains it.
    pub fn bounding_radius(&self) -> f64 {
        match *self {
            Primitive::Box { size } => {
                0.5 * (size[0].powi(2) + size[1].powi(2) + size[2].powi(2)).sqrt()
            }
            Primitive::Sphere { radius } => radius,
            Primitive::Cylinder { radius, length } => {
                (radius.powi(2) + (0.5 * length).powi(2)).sqrt()
            }
            Primitive::Capsule { radius, length } => 0.5 * length + radius,
        }
    }

    /// Whether `p` (in the primitive's frame) lies inside or on the primitive, with `tolerance`.
    pub fn contains(&self, p: &Vector3<f64>, tolerance: f64) -> bool {
        match *self {
            Primitive::Box { size } => (0..3).all(|i| p[i].abs() <= 0.5 * size[i] + tolerance),
            Primitive::Sphere { radius } => p.norm() <= radius + tolerance,
            Primitive::Cylinder { radius, length } => {
                p.xy().norm() <= radius + tolerance && p.z.abs() <= 0.5 * length + tolerance
            }
            Primitive::Capsule { radius, length } => {
                let z = p.z.clamp(-0.5 * length, 0.5 * length);
                (p - Vector3::new(0.0, 0.0, z)).norm() <= radius + tolerance
            }
        }
    }
}

/// Collision geometry attached to a link.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// A primitive at an offset from the link frame.
    Primitive {
        /// The URDF `<collision name>`, if any (the allowed-collision matrix may refer to it).
        name: Option<String>,
        /// Transform from the link frame to the primitive frame.
        origin: Iso,
        /// The shape.
        shape: Primitive,
    },
    /// A mesh file: checked as its convex parts once loaded ([`RobotModel::load_meshes`]); a
    /// model loaded without its meshes serves kinematics only, and the checker refuses it.
    Mesh {
        /// Transform from the link frame to the mesh frame.
        origin: Iso,
        /// The URDF filename attribute.
        filename: String,
        /// The URDF scale (1 when absent).
        scale: [f64; 3],
        /// The convex parts, in the mesh frame (empty until loaded).
        parts: Vec<crate::mesh::ConvexPart>,
    },
}

/// One link of the model.
#[derive(Clone, Debug)]
pub struct Link {
    /// The URDF name.
    pub name: String,
    /// The joint whose child this link is, `None` for the root.
    pub parent_joint: Option<usize>,
    /// Collision geometry.
    pub collision: Vec<Geometry>,
    /// The refined level of the link's collision geometry: the `<collision>` elements whose
    /// name starts with [`REFINED_PREFIX`] (see [`RobotModel::refined_view`]); empty for most
    /// links and robots.
    pub refined: Vec<Geometry>,
}

/// Name prefix of a `<collision>` element that belongs to a link's refined level: tighter
/// geometry the collision check consults only where the link's other primitives report a
/// contact (`crate::collision`, "Two levels"). Any other URDF reader sees both levels, a union at
/// least as large as the first, so the file stays a conservative description of the robot.
pub const REFINED_PREFIX: &str = "fine/";

/// A kinematic tree loaded from a URDF. Immutable after construction.
#[derive(Clone, Debug)]
pub struct RobotModel {
    name: String,
    links: Vec<Link>,
    joints: Vec<Joint>,
    variables: Vec<usize>,
    link_index: HashMap<String, usize>,
    joint_index: HashMap<String, usize>,
}

impl RobotModel {
    /// Loads a URDF file.
    pub fn from_urdf_file(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| RobotError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_urdf_str(&text)
    }

    /// Loads a URDF file and the collision meshes it names ([`RobotModel::load_meshes`]).
    pub fn from_urdf_file_with_meshes(
        path: &Path,
        opts: &crate::mesh::MeshOptions,
    ) -> Result<(Self, Vec<crate::mesh::MeshGeometry>)> {
        let mut model = Self::from_urdf_file(path)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let report = model.load_meshes(dir, opts)?;
        Ok((model, report))
    }

    /// Loads every collision mesh (filenames relative to `urdf_dir`, `package://` through the
    /// options' package path) as convex parts; what each one gave, in link order.
    pub fn load_meshes(
        &mut self,
        urdf_dir: &Path,
        opts: &crate::mesh::MeshOptions,
    ) -> Result<Vec<crate::mesh::MeshGeometry>> {
        let mut report = Vec::new();
        for link in &mut self.links {
            for g in &mut link.collision {
                if let Geometry::Mesh {
                    filename,
                    scale,
                    parts,
                    ..
                } = g
                {
                    let file = opts.package_path.resolve(filename, urdf_dir)?;
                    let m = crate::mesh::load_mesh(&file, *scale, opts).map_err(|e| match e {
                        RobotError::Mesh { message, .. } => RobotError::Mesh {
                            file: format!("{filename} (link `{}`)", link.name),
                            message,
                        },
                        e => e,
                    })?;
                    *parts = m.parts.clone();
                    report.push(m);
                }
            }
        }
        Ok(report)
    }

    /// The triangles of link `link`'s collision meshes as the files have them (not their convex
    /// parts), in the link frame: each after its `<origin>` and `scale`, found as
    /// [`RobotModel::load_meshes`] finds them. `None` when the link has no mesh geometry. For
    /// comparisons with the meshes themselves (tests, development aids).
    pub fn mesh_triangles(
        &self,
        link: usize,
        urdf_dir: &Path,
        packages: &crate::mesh::PackagePath,
    ) -> Result<Option<Vec<[[f64; 3]; 3]>>> {
        let mut out: Option<Vec<[[f64; 3]; 3]>> = None;
        for g in &self.links[link].collision {
            if let Geometry::Mesh {
                origin,
                filename,
                scale,
                ..
            } = g
            {
                let file = packages.resolve(filename, urdf_dir)?;
                let (points, triangles) = crate::mesh::load_triangles(&file, *scale)?;
                let at = |i: u32| {
                    let p = origin * nalgebra::Point3::from(points[i as usize]);
                    [p.x, p.y, p.z]
                };
                out.get_or_insert_with(Vec::new)
                    .extend(triangles.iter().map(|t| [at(t[0]), at(t[1]), at(t[2])]));
            }
        }
        Ok(out)
    }

    /// Adds the frames of `other` that this model lacks: links without collision geometry,
    /// fixed to a link both models have (tool and grasp frames, which a planning description
    /// adds to a robot's URDF the way an SRDF names an end effector). Their names, in order.
    pub fn adopt_frames(&mut self, other: &RobotModel) -> Vec<String> {
        let mut added = Vec::new();
        for j in &other.joints {
            let child = &other.links[j.child];
            let parent = &other.links[j.parent].name;
            if j.kind != JointKind::Fixed
                || !child.collision.is_empty()
                || self.link_index.contains_key(&child.name)
                || self.joint_index.contains_key(&j.name)
            {
                continue;
            }
            let Some(&p) = self.link_index.get(parent) else {
                continue;
            };
            let c = self.links.len();
            self.links.push(Link {
                name: child.name.clone(),
                parent_joint: Some(self.joints.len()),
                collision: Vec::new(),
                refined: Vec::new(),
            });
            self.link_index.insert(child.name.clone(), c);
            self.joint_index.insert(j.name.clone(), self.joints.len());
            self.joints.push(Joint {
                parent: p,
                child: c,
                variable: None,
                ..j.clone()
            });
            added.push(child.name.clone());
        }
        added
    }

    /// The model with each link's collision geometry replaced by its refined level where it has
    /// one (links without keep theirs); `None` when no link has a refined level.
    pub fn refined_view(&self) -> Option<RobotModel> {
        if self.links.iter().all(|l| l.refined.is_empty()) {
            return None;
        }
        let mut view = self.clone();
        for l in &mut view.links {
            if !l.refined.is_empty() {
                l.collision = std::mem::take(&mut l.refined);
            }
        }
        Some(view)
    }

    /// Whether any link has a refined level of collision geometry.
    pub fn has_refined(&self) -> bool {
        self.links.iter().any(|l| !l.refined.is_empty())
    }

    /// Parses URDF text.
    pub fn from_urdf_str(text: &str) -> Result<Self> {
        let urdf = urdf_rs::read_from_string(text).map_err(|e| RobotError::Urdf(e.to_string()))?;
        Self::from_urdf(&urdf)
    }

    fn from_urdf(urdf: &urdf_rs::Robot) -> Result<Self> {
        let mut link_index = HashMap::new();
        let mut links = Vec::with_capacity(urdf.links.len());
        for l in &urdf.links {
            if link_index.insert(l.name.clone(), links.len()).is_some() {
                return Err(RobotError::Model(format!(
                    "link `{}` is defined twice",
                    l.name
                )));
            }
            let (mut collision, mut refined) = (Vec::new(), Vec::new());
            for (i, c) in l.collision.iter().enumerate() {
                let origin = iso_from_xyz_rpy(c.origin.xyz.0, c.origin.rpy.0);
                let field = format!("link `{}` collision[{i}]", l.name);
                let g = convert_geometry(&field, c.name.clone(), origin, &c.geometry)?;
                if c.name
                    .as_deref()
                    .is_some_and(|n| n.starts_with(REFINED_PREFIX))
                {
                    if matches!(g, Geometry::Mesh { .. }) {
                        return Err(RobotError::InvalidShape {
                            field,
                            message: "a refined level (`fine/…`) is made of primitives; a mesh \
                                      is exact already"
                                .into(),
                        });
                    }
                    refined.push(g);
                } else {
                    collision.push(g);
                }
            }
            if !refined.is_empty() && collision.is_empty() {
                return Err(RobotError::Model(format!(
                    "link `{}` has refined collision geometry (`{REFINED_PREFIX}…`) but no other: \
                     the refined level only confirms the first level's contacts",
                    l.name
                )));
            }
            links.push(Link {
                name: l.name.clone(),
                parent_joint: None,
                collision,
                refined,
            });
        }

        // Resolve parent/child and order joints topologically (parents first).
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
        for (ji, j) in urdf.joints.iter().enumerate() {
            let parent = *link_index
                .get(&j.parent.link)
                .ok_or_else(|| RobotError::UnknownLink(j.parent.link.clone()))?;
            let child = *link_index
                .get(&j.child.link)
                .ok_or_else(|| RobotError::UnknownLink(j.child.link.clone()))?;
            if links[child].parent_joint.is_some() {
                return Err(RobotError::Model(format!(
                    "link `{}` has two parent joints",
                    j.child.link
                )));
            }
            links[child].parent_joint = Some(ji);
            children[parent].push(ji);
        }
        let roots: Vec<usize> = (0..links.len())
            .filter(|&i| links[i].parent_joint.is_none())
            .collect();
        if roots.len() != 1 {
            let names: Vec<&str> = roots.iter().map(|&i| links[i].name.as_str()).collect();
            return Err(RobotError::Model(format!(
                "expected exactly one root link, found {}: {names:?}",
                roots.len()
            )));
        }
        let mut order = Vec::with_capacity(urdf.joints.len());
        let mut stack = vec![roots[0]];
        while let Some(link) = stack.pop() {
            for &ji in children[link].iter().rev() {
                order.push(ji);
                stack.push(*link_index.get(&urdf.joints[ji].child.link).unwrap_or(&0));
            }
        }
        if order.len() != urdf.joints.len() {
            return Err(RobotError::Model("the joints do not form a tree".into()));
        }

        let mut joints = Vec::with_capacity(order.len());
        let mut joint_index = HashMap::new();
        let mut variables = Vec::new();
        for &ji in &order {
            let j = &urdf.joints[ji];
            let kind = match j.joint_type {
                urdf_rs::JointType::Revolute => JointKind::Revolute,
                urdf_rs::JointType::Continuous => JointKind::Continuous,
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                urdf_rs::JointType::Fixed => JointKind::Fixed,
                ref other => {
                    return Err(RobotError::UnsupportedJoint {
                        joint: j.name.clone(),
                        kind: format!("{other:?}").to_lowercase(),
                    });
                }
            };
            let axis_v = Vector3::from(j.axis.xyz.0);
            let axis = if kind == JointKind::Fixed {
                Vector3::z_axis()
            } else {
                if !axis_v.iter().all(|v| v.is_finite()) || axis_v.norm() < 1e-9 {
                    return Err(RobotError::Model(format!(
                        "joint `{}` has a zero axis",
                        j.name
                    )));
                }
                Unit::new_normalize(axis_v)
            };
            let limits = match kind {
                JointKind::Fixed => JointLimits {
                    lower: 0.0,
                    upper: 0.0,
                    velocity: 0.0,
                    acceleration: None,
                },
                JointKind::Continuous => JointLimits {
                    lower: f64::NEG_INFINITY,
                    upper: f64::INFINITY,
                    velocity: j.limit.velocity,
                    acceleration: j
                        .limit
                        .acceleration
                        .is_finite()
                        .then_some(j.limit.acceleration),
                },
                _ => {
                    let l = &j.limit;
                    if !(l.lower.is_finite() && l.upper.is_finite() && l.lower <= l.upper) {
                        return Err(RobotError::Model(format!(
                            "joint `{}` has invalid position limits [{}, {}]",
                            j.name, l.lower, l.upper
                        )));
                    }
                    JointLimits {
                        lower: l.lower,
                        upper: l.upper,
                        velocity: l.velocity,
                        acceleration: l.acceleration.is_finite().then_some(l.acceleration),
                    }
                }
            };
            let variable = (kind != JointKind::Fixed).then(|| {
                variables.push(joints.len());
                variables.len() - 1
            });
            let parent = link_index[&j.parent.link];
            let child = link_index[&j.child.link];
            joint_index.insert(j.name.clone(), joints.len());
            links[child].parent_joint = Some(joints.len());
            joints.push(Joint {
                name: j.name.clone(),
                kind,
                parent,
                child,
                origin: iso_from_xyz_rpy(j.origin.xyz.0, j.origin.rpy.0),
                axis,
                limits,
                variable,
            });
        }

        Ok(RobotModel {
            name: urdf.name.clone(),
            links,
            joints,
            variables,
            link_index,
            joint_index,
        })
    }

    /// The robot's name from the URDF.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// All links, by index.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// All joints in topological order.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The joint index of every variable (non-fixed joint), in variable order.
    pub fn variables(&self) -> &[usize] {
        &self.variables
    }

    /// Index of the link called `name`.
    pub fn link_id(&self, name: &str) -> Result<usize> {
        self.link_index
            .get(name)
            .copied()
            .ok_or_else(|| RobotError::UnknownLink(name.to_string()))
    }

    /// Index of the joint called `name`.
    pub fn joint_id(&self, name: &str) -> Result<usize> {
        self.joint_index
            .get(name)
            .copied()
            .ok_or_else(|| RobotError::UnknownJoint(name.to_string()))
    }

    /// The root link's index.
    pub fn root(&self) -> usize {
        self.links
            .iter()
            .position(|l| l.parent_joint.is_none())
            .unwrap_or(0)
    }

    /// Poses of all links in the root frame for a full configuration (one value per variable).
    ///
    /// `out` must have one slot per link. Panics if the slices have the wrong length; public callers
    /// validate first (see [`crate::Robot`]).
    pub fn link_poses_into(&self, variables: &[f64], out: &mut [Iso]) {
        assert_eq!(
            variables.len(),
            self.variables.len(),
            "one value per variable"
        );
        assert_eq!(out.len(), self.links.len(), "one slot per link");
        out[self.root()] = Iso::identity();
        for j in &self.joints {
            let motion = match (j.kind, j.variable) {
                (JointKind::Revolute | JointKind::Continuous, Some(v)) => Iso::from_parts(
                    Default::default(),
                    nalgebra::UnitQuaternion::from_axis_angle(&j.axis, variables[v]),
                ),
                (JointKind::Prismatic, Some(v)) => Iso::translation(
                    j.axis.x * variables[v],
                    j.axis.y * variables[v],
                    j.axis.z * variables[v],
                ),
                _ => Iso::identity(),
            };
            out[j.child] = out[j.parent] * j.origin * motion;
        }
    }

    /// Poses of all links (allocating variant of [`RobotModel::link_poses_into`]).
    pub fn link_poses(&self, variables: &[f64]) -> Vec<Iso> {
        let mut out = vec![Iso::identity(); self.links.len()];
        self.link_poses_into(variables, &mut out);
        out
    }
}

fn convert_geometry(
    field: &str,
    name: Option<String>,
    origin: Iso,
    g: &urdf_rs::Geometry,
) -> Result<Geometry> {
    let positive = |name: &str, v: f64| -> Result<()> {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(RobotError::InvalidShape {
                field: field.to_string(),
                message: format!("{name} must be positive and finite, got {v}"),
            })
        }
    };
    let shape = match g {
        urdf_rs::Geometry::Box { size } => {
            for (i, v) in size.0.iter().enumerate() {
                positive(&format!("box size[{i}]"), *v)?;
            }
            Primitive::Box { size: size.0 }
        }
        urdf_rs::Geometry::Sphere { radius } => {
            positive("sphere radius", *radius)?;
            Primitive::Sphere { radius: *radius }
        }
        urdf_rs::Geometry::Cylinder { radius, length } => {
            positive("cylinder radius", *radius)?;
            positive("cylinder length", *length)?;
            Primitive::Cylinder {
                radius: *radius,
                length: *length,
            }
        }
        urdf_rs::Geometry::Capsule { radius, length } => {
            positive("capsule radius", *radius)?;
            if !(length.is_finite() && *length >= 0.0) {
                return Err(RobotError::InvalidShape {
                    field: field.to_string(),
                    message: format!(
                        "capsule length must be finite and non-negative, got {length}"
                    ),
                });
            }
            Primitive::Capsule {
                radius: *radius,
                length: *length,
            }
        }
        urdf_rs::Geometry::Mesh { filename, scale } => {
            return Ok(Geometry::Mesh {
                origin,
                filename: filename.clone(),
                scale: scale.map(|s| s.0).unwrap_or([1.0; 3]),
                parts: Vec::new(),
            });
        }
    };
    Ok(Geometry::Primitive {
        name,
        origin,
        shape,
    })
}
