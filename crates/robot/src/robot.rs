//! [`Robot`]: a model, its planning group, fixed pose, named poses, allowed-collision matrix and
//! collision geometry, loaded from a `robot.toml` side file (the role MoveIt's SRDF plays).
//!
//! A `Robot` is immutable and `Send + Sync`; share it with `Arc<Robot>`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::Deserialize;

use crate::acm::Acm;
use crate::collision::CollisionModel;
use crate::error::{Result, RobotError};
use crate::kinematics::GroupChain;
use crate::math::{Iso, check_finite, check_finite_lazy};
use crate::model::{JointLimits, RobotModel};

/// The contents of `robot.toml`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    /// URDF path, relative to the config file.
    pub urdf: PathBuf,
    /// Allowed-collision matrix path, relative to the config file.
    pub acm: PathBuf,
    /// Acceleration limits by joint name (rad/s² or m/s²).
    #[serde(default)]
    pub acceleration_limits: BTreeMap<String, f64>,
    /// The planning group.
    pub group: GroupConfig,
    /// Values of joints outside the group; unlisted joints are held at 0.
    #[serde(default)]
    pub fixed_pose: BTreeMap<String, f64>,
    /// Named group configurations.
    #[serde(default)]
    pub named_poses: BTreeMap<String, Vec<f64>>,
}

/// The planning group section of `robot.toml`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroupConfig {
    /// Group name, e.g. `left_arm_waist`.
    pub name: String,
    /// Joint names in group order.
    pub joints: Vec<String>,
    /// The link whose pose IK solves for (the grasp frame).
    pub tip_link: String,
}

impl RobotConfig {
    /// Reads and parses a config file.
    pub fn from_file(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| RobotError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        toml::from_str(&text).map_err(|e| RobotError::Config {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
    }
}

/// Where a robot comes from (the binaries' `--urdf`, `--package-path`): its `robot.toml`
/// (planning group, fixed pose, named poses, acceleration limits), optionally another URDF with
/// the same joints — such as the reference HiroNX.urdf with its meshes; the frames our URDF adds
/// and it lacks (the grasp frames) are adopted from ours — and how meshes are found and cached. With another URDF the config's allowed-collision matrix does not apply
/// (it names our primitives): one is generated from `acm_samples` random configurations and
/// cached beside the mesh parts, keyed by the URDF's text and the sample count.
#[derive(Clone, Debug)]
pub struct RobotSpec {
    /// The `robot.toml`.
    pub config: PathBuf,
    /// Another URDF instead of the config's.
    pub urdf: Option<PathBuf>,
    /// How meshes are found and cached.
    pub meshes: crate::mesh::MeshOptions,
    /// Samples of a generated allowed-collision matrix (the shipped one used 100,000).
    pub acm_samples: usize,
}

impl RobotSpec {
    /// What the binaries' flags say: `hiro/robot.toml` of `assets_dir`, another URDF, a
    /// `:`-separated package path, a cache directory, the matrix's samples.
    pub fn from_flags(
        assets_dir: &Path,
        urdf: Option<PathBuf>,
        package_path: &str,
        cache_dir: Option<PathBuf>,
        acm_samples: usize,
    ) -> RobotSpec {
        RobotSpec {
            config: assets_dir.join("hiro/robot.toml"),
            urdf,
            meshes: crate::mesh::MeshOptions {
                package_path: crate::mesh::PackagePath::parse(package_path),
                cache_dir,
                ..crate::mesh::MeshOptions::default()
            },
            acm_samples,
        }
    }

    /// The robot of `config` as it is.
    pub fn new(config: PathBuf) -> RobotSpec {
        RobotSpec {
            config,
            urdf: None,
            meshes: crate::mesh::MeshOptions::default(),
            acm_samples: 100_000,
        }
    }
}

/// Fewest samples of a generated allowed-collision matrix.
pub const MIN_ACM_SAMPLES: usize = 1_000;

/// Seed of a generated allowed-collision matrix (the shipped one's).
const ACM_SEED: u64 = 7;

/// The allowed-collision matrix of a URDF given instead of the config's: from the cache, or
/// generated and cached.
fn generated_acm(model: &RobotModel, urdf: &Path, spec: &RobotSpec) -> Result<Acm> {
    let text = std::fs::read(urdf).map_err(|source| RobotError::Io {
        path: urdf.to_path_buf(),
        source,
    })?;
    if spec.acm_samples < MIN_ACM_SAMPLES {
        return Err(RobotError::Config {
            path: spec.config.clone(),
            message: format!(
                "acm_samples: at least {MIN_ACM_SAMPLES} samples (a pair never seen colliding is \
                 not checked; too few samples disable real ones), got {}",
                spec.acm_samples
            ),
        });
    }
    // The key covers everything the matrix depends on: the URDF, the geometry its meshes gave
    // (every part's vertices), the sample count, the seed and this rule's version.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    eat(&text);
    for link in model.links() {
        for g in &link.collision {
            if let crate::model::Geometry::Mesh { parts, .. } = g {
                for p in parts {
                    for v in p.points.iter().flatten() {
                        eat(&v.to_le_bytes());
                    }
                }
            }
        }
    }
    eat(&(spec.acm_samples as u64).to_le_bytes());
    eat(&ACM_SEED.to_le_bytes());
    eat(&1u32.to_le_bytes());
    let cached = spec
        .meshes
        .cache_dir
        .as_ref()
        .map(|d| d.join(format!("acm-{h:016x}.toml")));
    if let Some(f) = &cached
        && f.is_file()
        && let Ok(acm) = Acm::from_file(f)
    {
        return Ok(acm);
    }
    let (acm, _) = Acm::generate(model, spec.acm_samples, ACM_SEED)?;
    if let Some(f) = &cached {
        if let Some(d) = f.parent() {
            let _ = std::fs::create_dir_all(d);
        }
        let tmp = crate::mesh::temporary_beside(f);
        if std::fs::write(&tmp, acm.to_toml(model.name())).is_ok() {
            let _ = std::fs::rename(&tmp, f);
        }
    }
    Ok(acm)
}

/// A planning group resolved against a model.
#[derive(Clone, Debug)]
pub struct PlanningGroup {
    /// Group name.
    pub name: String,
    /// Joint names in group order.
    pub joint_names: Vec<String>,
    /// Joint indices in group order.
    pub joints: Vec<usize>,
    /// Model variable index of each group joint.
    pub variables: Vec<usize>,
    /// Limits of each group joint (acceleration always present).
    pub limits: Vec<JointLimits>,
    /// The tip (grasp frame) link index.
    pub tip_link: usize,
    /// The tip link's name.
    pub tip_link_name: String,
}

/// The HIRO robot (or any robot described the same way), ready for kinematics and collision checks.
#[derive(Debug)]
pub struct Robot {
    model: RobotModel,
    group: PlanningGroup,
    fixed: Vec<f64>,
    named_poses: BTreeMap<String, Vec<f64>>,
    chain: GroupChain,
    acm: Acm,
    collision: CollisionModel,
    /// The same robot with the refined level of collision geometry (see
    /// [`Robot::refined`]), `None` without one.
    refined: Option<Arc<Robot>>,
}

impl Robot {
    /// Loads the HIRO robot from `hiro/robot.toml` of an assets directory (the repository's
    /// `assets/`; binaries take it from `--assets-dir` / `AAD_ASSETS_DIR`). The crate reads no
    /// environment and knows no path of its own.
    pub fn hiro(assets_dir: &Path) -> Result<Self> {
        Self::load(&assets_dir.join("hiro/robot.toml"))
    }

    /// Loads a robot from a `robot.toml` file (URDF and ACM paths relative to it).
    pub fn load(config_path: &Path) -> Result<Self> {
        let config = RobotConfig::from_file(config_path)?;
        let dir = config_path.parent().unwrap_or(Path::new("."));
        let model = RobotModel::from_urdf_file(&dir.join(&config.urdf))?;
        let acm = Acm::from_file(&dir.join(&config.acm))?;
        Self::from_parts(model, &config, acm)
    }

    /// Loads a robot whose URDF may use mesh collision geometry: the meshes become convex parts
    /// ([`crate::mesh`]); what each mesh gave comes back beside the robot. (The config's own
    /// URDF and allowed-collision matrix: [`Robot::from_spec`] without another URDF.)
    pub fn load_with_meshes(
        config_path: &Path,
        opts: &crate::mesh::MeshOptions,
    ) -> Result<(Self, Vec<crate::mesh::MeshGeometry>)> {
        Self::from_spec(&RobotSpec {
            meshes: opts.clone(),
            ..RobotSpec::new(config_path.to_path_buf())
        })
    }

    /// Loads the robot a [`RobotSpec`] describes (see there); what each mesh gave comes back
    /// beside it.
    pub fn from_spec(spec: &RobotSpec) -> Result<(Self, Vec<crate::mesh::MeshGeometry>)> {
        let mut config = RobotConfig::from_file(&spec.config)?;
        let dir = spec.config.parent().unwrap_or(Path::new("."));
        let urdf = match &spec.urdf {
            Some(u) => u.clone(),
            None => dir.join(&config.urdf),
        };
        let ours = dir.join(&config.urdf);
        config.urdf = urdf.clone();
        let (mut model, report) = RobotModel::from_urdf_file_with_meshes(&urdf, &spec.meshes)?;
        if spec.urdf.is_some() {
            // The grasp frames our URDF adds (the other one need not have them).
            model.adopt_frames(&RobotModel::from_urdf_file(&ours)?);
        }
        if spec.urdf.is_none() {
            let acm = Acm::from_file(&dir.join(&config.acm))?;
            return Ok((Self::from_parts(model, &config, acm)?, report));
        }
        let mut acm = generated_acm(&model, &urdf, spec)?;
        // Links of the other geometry that touch at the fixed pose and that no group joint can
        // move apart (the convex parts of a link fill a socket another sits in) are allowed:
        // the contact never changes, so checking it decides nothing.
        let probe = Self::assemble(model.clone(), &config, acm.clone())?;
        for (a, b) in probe.collision.rigid_contacts() {
            let links = probe.model.links();
            acm.allow(
                &links[a].name,
                &links[b].name,
                crate::acm::Reason::FixedPose,
            );
        }
        Ok((Self::from_parts(model, &config, acm)?, report))
    }

    /// Builds a robot from its parts; validates that every named joint and link exists.
    pub fn from_parts(model: RobotModel, config: &RobotConfig, acm: Acm) -> Result<Self> {
        let robot = Self::assemble(model, config, acm)?;
        robot.check_rigid_pairs()?;
        Ok(robot)
    }

    /// [`Robot::from_parts`] without the check of the fixed pose.
    fn assemble(model: RobotModel, config: &RobotConfig, acm: Acm) -> Result<Self> {
        acm.validate(&model)?;
        let (group, fixed) = resolve_group(&model, config)?;
        let mut named_poses = BTreeMap::new();
        for (name, q) in &config.named_poses {
            check_group_values(&group, &format!("named_poses.{name}"), q)?;
            named_poses.insert(name.clone(), q.clone());
        }
        let chain = GroupChain::new(&model, &group.joints, &fixed);
        Self::with_levels(model, group, fixed, named_poses, chain, acm)
    }

    /// The robot of these parts with its collision model, and its refined twin when the model has
    /// a refined level: the same kinematics, matrix and state with the refined geometry. The
    /// first level's link bounds and joint reaches are grown to cover the refined primitives, so
    /// that one motion bound ([`crate::collision::motion_steps`]) holds for both levels.
    fn with_levels(
        model: RobotModel,
        group: PlanningGroup,
        fixed: Vec<f64>,
        named_poses: BTreeMap<String, Vec<f64>>,
        chain: GroupChain,
        acm: Acm,
    ) -> Result<Self> {
        let mut collision = CollisionModel::new(&model, &chain, &acm)?;
        let refined = match model.refined_view() {
            Some(view) => {
                let fine = CollisionModel::with_bound_size(
                    &view,
                    &chain,
                    &acm,
                    crate::collision::REFINED_BOUND_SIZE,
                )?;
                collision.cover(&fine)?;
                let twin = Robot {
                    model: view,
                    group: group.clone(),
                    fixed: fixed.clone(),
                    named_poses: named_poses.clone(),
                    chain: chain.clone(),
                    acm: acm.clone(),
                    collision: fine,
                    refined: None,
                };
                Some(Arc::new(twin))
            }
            None => None,
        };
        Ok(Robot {
            model,
            group,
            fixed,
            named_poses,
            chain,
            acm,
            collision,
            refined,
        })
    }

    /// This robot with joints outside the planning group at other values (a request's robot
    /// state, as MoveIt's `RobotState`): `(index, joint name, value)`, the index naming the value
    /// in errors (`field[index]`); the others keep the fixed pose. A value at most `tolerance` outside its joint's limits is moved onto the limit.
    /// Unknown or fixed joints, group joints (they are the start state's), non-finite values,
    /// values further out, and states that put two links which no group joint can separate in
    /// collision are errors naming `field[i]` (or the pair).
    pub fn with_joint_values(
        &self,
        field: &str,
        values: &[(usize, String, f64)],
        tolerance: f64,
    ) -> Result<Robot> {
        let mut fixed = self.fixed.clone();
        for (i, name, v) in values {
            let f = format!("{field}[{i}]");
            let invalid = |message: String| RobotError::InvalidValue {
                field: f.clone(),
                message,
            };
            let j = self.model.joint_id(name).map_err(|_| {
                invalid(format!("`{name}` is not a joint of {}", self.model.name()))
            })?;
            let joint = &self.model.joints()[j];
            let Some(var) = joint.variable else {
                return Err(invalid(format!("`{name}` is a fixed joint")));
            };
            if self.group.joints.contains(&j) {
                return Err(invalid(format!(
                    "`{name}` is a joint of the planning group `{}`: it is the start state's",
                    self.group.name
                )));
            }
            check_finite(&f, *v)?;
            let l = joint.limits;
            let v = if *v < l.lower && *v >= l.lower - tolerance {
                l.lower
            } else if *v > l.upper && *v <= l.upper + tolerance {
                l.upper
            } else {
                *v
            };
            if v < l.lower || v > l.upper {
                return Err(RobotError::OutOfLimits {
                    field: f,
                    joint: name.clone(),
                    value: v,
                    lower: l.lower,
                    upper: l.upper,
                });
            }
            fixed[var] = v;
        }
        let chain = GroupChain::new(&self.model, &self.group.joints, &fixed);
        let robot = Self::with_levels(
            self.model.clone(),
            self.group.clone(),
            fixed,
            self.named_poses.clone(),
            chain,
            self.acm.clone(),
        )?;
        robot.check_rigid_pairs()?;
        Ok(robot)
    }

    /// Fails if two primitives that can never move apart collide at the fixed pose, on either
    /// level.
    fn check_rigid_pairs(&self) -> Result<()> {
        self.collision.check_rigid_pairs(self)?;
        match &self.refined {
            Some(r) => r.collision.check_rigid_pairs(r),
            None => Ok(()),
        }
    }

    /// The same robot with its refined level of collision geometry as its collision model
    /// (links without a refined level keep theirs), `None` when the URDF has none
    /// ([`crate::model::REFINED_PREFIX`]). A [`crate::CollisionWorld`] reports a contact only
    /// where both levels have one.
    pub fn refined(&self) -> Option<&Arc<Robot>> {
        self.refined.as_ref()
    }

    /// The kinematic model.
    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    /// The planning group.
    pub fn group(&self) -> &PlanningGroup {
        &self.group
    }

    /// Number of joints in the planning group.
    pub fn dof(&self) -> usize {
        self.group.joints.len()
    }

    /// The full variable vector with the group joints at 0 and the rest at the fixed pose.
    pub fn fixed_pose(&self) -> &[f64] {
        &self.fixed
    }

    /// A named group configuration (`home`, `zero`, ...).
    pub fn named_pose(&self, name: &str) -> Option<&[f64]> {
        self.named_poses.get(name).map(Vec::as_slice)
    }

    /// All named poses.
    pub fn named_poses(&self) -> &BTreeMap<String, Vec<f64>> {
        &self.named_poses
    }

    /// The reduced kinematic chain of the group.
    pub fn chain(&self) -> &GroupChain {
        &self.chain
    }

    /// The allowed-collision matrix.
    pub fn acm(&self) -> &Acm {
        &self.acm
    }

    /// The robot's collision geometry.
    pub fn collision_model(&self) -> &CollisionModel {
        &self.collision
    }

    /// Checks a group configuration: right length, finite, within limits. `field` names it in errors.
    pub fn validate(&self, field: &str, q: &[f64]) -> Result<()> {
        check_group_values(&self.group, field, q)
    }

    /// `q` with every value that is outside its joint's limits by at most `tolerance` moved onto
    /// the limit (MoveIt's bounds fixing: encoders report a hair beyond a limit), and whether any
    /// was. A value further out, a wrong count or a non-finite value is an error naming `field`.
    pub fn clamp_to_limits(
        &self,
        field: &str,
        q: &[f64],
        tolerance: f64,
    ) -> Result<(Vec<f64>, bool)> {
        let limits = &self.group.limits;
        let mut out = q.to_vec();
        let mut clamped = false;
        if q.len() == limits.len() {
            for (v, l) in out.iter_mut().zip(limits) {
                if v.is_finite() && *v < l.lower && *v >= l.lower - tolerance {
                    *v = l.lower;
                    clamped = true;
                } else if v.is_finite() && *v > l.upper && *v <= l.upper + tolerance {
                    *v = l.upper;
                    clamped = true;
                }
            }
        }
        self.validate(field, &out)?;
        Ok((out, clamped))
    }

    /// A configuration drawn uniformly within the group's joint limits.
    pub fn random_configuration(&self, rng: &mut impl rand::Rng) -> Vec<f64> {
        self.group
            .limits
            .iter()
            .map(|l| rng.random_range(l.lower..=l.upper))
            .collect()
    }

    /// Expands group values into a full variable vector (the rest at the fixed pose).
    pub fn full_configuration(&self, q: &[f64]) -> Vec<f64> {
        let mut full = self.fixed.clone();
        for (k, &v) in self.group.variables.iter().enumerate() {
            full[v] = q[k];
        }
        full
    }

    /// Forward kinematics: pose of every link in the root frame (indexed like `model().links()`).
    pub fn fk(&self, q: &[f64]) -> Result<Vec<Iso>> {
        self.validate("joints", q)?;
        let mut frames = vec![Iso::identity(); self.chain.frame_count()];
        self.chain.frames_into(q, &mut frames);
        let mut out = vec![Iso::identity(); self.model.links().len()];
        self.chain.link_poses_into(&frames, &mut out);
        Ok(out)
    }

    /// Forward kinematics of the grasp frame (the group's tip link).
    pub fn grasp_pose(&self, q: &[f64]) -> Result<Iso> {
        self.validate("joints", q)?;
        Ok(self.grasp_pose_unchecked(q))
    }

    /// Grasp frame pose without validating `q` (caller guarantees length and finiteness).
    pub fn grasp_pose_unchecked(&self, q: &[f64]) -> Iso {
        let mut frames = [Iso::identity(); 16];
        let n = self.chain.frame_count();
        if n <= frames.len() {
            self.chain.frames_into(q, &mut frames[..n]);
            self.chain.link_pose(&frames[..n], self.group.tip_link)
        } else {
            let mut frames = vec![Iso::identity(); n];
            self.chain.frames_into(q, &mut frames);
            self.chain.link_pose(&frames, self.group.tip_link)
        }
    }

    /// The geometric Jacobian of the grasp frame (6 × dof; linear rows first) in the root frame.
    pub fn jacobian(&self, q: &[f64]) -> Result<nalgebra::Matrix6xX<f64>> {
        self.validate("joints", q)?;
        let mut frames = vec![Iso::identity(); self.chain.frame_count()];
        self.chain.frames_into(q, &mut frames);
        Ok(self.chain.jacobian(&frames, self.group.tip_link))
    }
}

fn resolve_group(model: &RobotModel, config: &RobotConfig) -> Result<(PlanningGroup, Vec<f64>)> {
    let gc = &config.group;
    if gc.joints.is_empty() {
        return Err(RobotError::Model(format!(
            "group `{}` has no joints",
            gc.name
        )));
    }
    let mut joints = Vec::new();
    let mut variables = Vec::new();
    let mut limits = Vec::new();
    for name in &gc.joints {
        let j = model.joint_id(name)?;
        let joint = &model.joints()[j];
        let Some(v) = joint.variable else {
            return Err(RobotError::Model(format!("group joint `{name}` is fixed")));
        };
        if joints.contains(&j) {
            return Err(RobotError::Model(format!(
                "group joint `{name}` is listed twice"
            )));
        }
        let mut l = joint.limits;
        if let Some(a) = config.acceleration_limits.get(name) {
            l.acceleration = Some(*a);
        }
        match l.acceleration {
            Some(a) if a.is_finite() && a > 0.0 => {}
            _ => {
                return Err(RobotError::Model(format!(
                    "group joint `{name}` needs a positive acceleration limit (urdf or acceleration_limits)"
                )));
            }
        }
        if !(l.velocity.is_finite() && l.velocity > 0.0) {
            return Err(RobotError::Model(format!(
                "group joint `{name}` needs a positive velocity limit"
            )));
        }
        joints.push(j);
        variables.push(v);
        limits.push(l);
    }
    let tip_link = model.link_id(&gc.tip_link)?;
    let mut fixed = vec![0.0; model.variables().len()];
    for (name, value) in &config.fixed_pose {
        let j = model.joint_id(name)?;
        let joint = &model.joints()[j];
        let field = format!("fixed_pose.{name}");
        check_finite(&field, *value)?;
        let Some(v) = joint.variable else {
            return Err(RobotError::Model(format!("{field}: joint is fixed")));
        };
        if joints.contains(&j) {
            return Err(RobotError::Model(format!(
                "{field}: joint belongs to the planning group"
            )));
        }
        if *value < joint.limits.lower || *value > joint.limits.upper {
            return Err(RobotError::OutOfLimits {
                field,
                joint: name.clone(),
                value: *value,
                lower: joint.limits.lower,
                upper: joint.limits.upper,
            });
        }
        fixed[v] = *value;
    }
    for (name, a) in &config.acceleration_limits {
        model.joint_id(name)?;
        check_finite(&format!("acceleration_limits.{name}"), *a)?;
    }
    let group = PlanningGroup {
        name: gc.name.clone(),
        joint_names: gc.joints.clone(),
        joints,
        variables,
        limits,
        tip_link,
        tip_link_name: gc.tip_link.clone(),
    };
    Ok((group, fixed))
}

fn check_group_values(group: &PlanningGroup, field: &str, q: &[f64]) -> Result<()> {
    if q.len() != group.joints.len() {
        return Err(RobotError::WrongJointCount {
            field: field.to_string(),
            expected: group.joints.len(),
            got: q.len(),
        });
    }
    for (k, &v) in q.iter().enumerate() {
        // Field names are formatted only on the error path: this runs for every state checked.
        check_finite_lazy(|| format!("{field}[{k}]"), v)?;
        let l = &group.limits[k];
        if v < l.lower || v > l.upper {
            return Err(RobotError::OutOfLimits {
                field: format!("{field}[{k}]"),
                joint: group.joint_names[k].clone(),
                value: v,
                lower: l.lower,
                upper: l.upper,
            });
        }
    }
    Ok(())
}
