//! A table scene: the goal mug and the obstacles, placed upright on the table top (TABLE frame);
//! seeded random scenes for the paper's conditions; and what a scene becomes: solids and a voxel
//! map (TABLE frame), the robot's collision environment (WAIST frame) and grasp candidates.

use std::sync::Arc;

use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::ik::{IkOptions, solve};
use robot::{CollisionWorld, Environment, Iso, Obstacle, Pose, Robot, SolidPrimitive};
use serde::{Deserialize, Serialize};

use crate::error::{Result, SceneError};
use crate::grid::VoxelMap;
use crate::rasterize::{Solid, rasterize};
use crate::scenario::Scenario;

/// The prefix of the goal object's obstacle names (`goal/mug/0`): the object to be grasped, as
/// the grasp planner's `grasped_prefixes` and the simulator's goal checks know it.
pub const GOAL_PREFIX: &str = "goal/";

/// One object standing on the table top.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Placed {
    /// Catalog name.
    pub object: String,
    /// Position of the object's origin on the table top, TABLE frame.
    pub x: f64,
    /// Position, TABLE frame.
    pub y: f64,
    /// Rotation about the vertical, radians.
    pub yaw: f64,
}

/// A table scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// The condition it was drawn for, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub condition: Option<String>,
    /// The seed it was drawn with, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The goal object (the mug).
    pub goal: Placed,
    /// The obstacles.
    pub obstacles: Vec<Placed>,
}

/// A candidate grasp of the goal.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspCandidate {
    /// The approach angle from the scenario's list.
    pub angle: f64,
    /// The grasp frame's pose in WAIST.
    pub pose: Iso,
}

fn object_pose(p: &Placed) -> Iso {
    Iso::from_parts(
        Translation3::new(p.x, p.y, 0.0),
        UnitQuaternion::from_euler_angles(0.0, 0.0, p.yaw),
    )
}

impl Scene {
    /// Every object: the goal first.
    pub fn objects(&self) -> impl Iterator<Item = &Placed> {
        std::iter::once(&self.goal).chain(&self.obstacles)
    }

    /// Checks the scene against the scenario: known objects of the right role, finite numbers,
    /// every footprint inside the voxel space. Errors name the object (`goal`, `obstacles[2]`).
    pub fn validate(&self, sc: &Scenario) -> Result<()> {
        let grid = sc.grid()?;
        let max = grid.max_corner();
        for (field, p) in std::iter::once(("goal".to_string(), &self.goal)).chain(
            self.obstacles
                .iter()
                .enumerate()
                .map(|(i, p)| (format!("obstacles[{i}]"), p)),
        ) {
            for (f, v) in [("x", p.x), ("y", p.y), ("yaw", p.yaw)] {
                if !v.is_finite() {
                    return Err(SceneError::NonFinite {
                        field: format!("{field}.{f}"),
                        value: v,
                    });
                }
            }
            let spec = sc.objects.get(&p.object).ok_or_else(|| {
                SceneError::Scene(format!("{field}: unknown object `{}`", p.object))
            })?;
            let want_goal = field == "goal";
            if (spec.role == crate::scenario::Role::Goal) != want_goal {
                return Err(SceneError::Scene(format!(
                    "{field}: `{}` has role {:?}",
                    p.object, spec.role
                )));
            }
            let r = sc.footprint_radius(&p.object)?;
            if p.x - r < grid.origin[0]
                || p.x + r > max[0]
                || p.y - r < grid.origin[1]
                || p.y + r > max[1]
            {
                return Err(SceneError::Scene(format!(
                    "{field}: `{}` at ({:.3}, {:.3}) leaves the table's voxel space",
                    p.object, p.x, p.y
                )));
            }
        }
        Ok(())
    }

    /// The solids of the scene in the TABLE frame (the goal included when `with_goal`).
    pub fn solids(&self, sc: &Scenario, with_goal: bool) -> Result<Vec<Solid>> {
        let mut out = Vec::new();
        for (n, p) in self.objects().enumerate() {
            if n == 0 && !with_goal {
                continue;
            }
            let pose = object_pose(p);
            for (primitive, at) in sc.parts(&p.object)? {
                out.push(Solid {
                    primitive,
                    pose: pose * Iso::translation(at[0], at[1], at[2]),
                });
            }
        }
        Ok(out)
    }

    /// The binary objects-arrangement map (the goal is not an obstacle unless `with_goal`).
    pub fn map(&self, sc: &Scenario, with_goal: bool) -> Result<VoxelMap> {
        self.validate(sc)?;
        Ok(rasterize(sc.grid()?, &self.solids(sc, with_goal)?))
    }

    /// The robot's collision environment in WAIST: the table top, the obstacles and the goal.
    pub fn environment(&self, sc: &Scenario) -> Result<Environment> {
        self.validate(sc)?;
        let table = sc.table_pose();
        let mut obstacles = vec![sc.table_obstacle()];
        for (n, p) in self.objects().enumerate() {
            let pose = object_pose(p);
            for (k, (primitive, at)) in sc.parts(&p.object)?.into_iter().enumerate() {
                let world = table * pose * Iso::translation(at[0], at[1], at[2]);
                let shape = SolidPrimitive::from_primitive(&primitive).ok_or_else(|| {
                    SceneError::Scenario("capsules are not scene primitives".into())
                })?;
                let name = if n == 0 {
                    format!("{GOAL_PREFIX}{}/{k}", p.object)
                } else {
                    format!("{}/{k}", p.object)
                };
                obstacles.push(Obstacle {
                    name,
                    shape,
                    pose: Pose::from_iso(&world),
                });
            }
        }
        Ok(Environment { obstacles })
    }

    /// The grasp candidates of the goal (WAIST frame): one per approach angle of the scenario,
    /// kept when `robot`'s hand stays [`crate::scenario::GraspSpec::finger_clearance`] away from
    /// every part of the goal object but the grasped one, at the grasp and along its approach.
    pub fn grasp_candidates(&self, sc: &Scenario, robot: &Robot) -> Result<Vec<GraspCandidate>> {
        let hand = crate::hand::Hand::of(robot);
        self.grasp_candidates_with(sc, &hand)
    }

    /// [`Scene::grasp_candidates`] with the hand of the robot already taken out.
    pub fn grasp_candidates_with(
        &self,
        sc: &Scenario,
        hand: &crate::hand::Hand,
    ) -> Result<Vec<GraspCandidate>> {
        let g = &self.goal;
        let table = sc.table_pose();
        let goal_pose = table * object_pose(g);
        // The goal object's parts the hand must keep clear of: all but the grasped one.
        let mut others = Vec::new();
        for (k, (primitive, at)) in sc.parts(&g.object)?.into_iter().enumerate() {
            if k == sc.grasp.grasped_part {
                continue;
            }
            let shape = SolidPrimitive::from_primitive(&primitive)
                .ok_or_else(|| SceneError::Scenario("capsules are not scene primitives".into()))?;
            others.push(Obstacle {
                name: format!("{GOAL_PREFIX}{}/{k}", g.object),
                shape,
                pose: Pose::from_iso(&(goal_pose * Iso::translation(at[0], at[1], at[2]))),
            });
        }
        let others = Environment { obstacles: others }.prepare()?;
        let mut out = Vec::new();
        for &angle in &sc.grasp.approach_angles {
            let a = Vector3::new(angle.cos(), angle.sin(), 0.0); // approach direction
            let y = Vector3::new(-angle.sin(), angle.cos(), 0.0); // closing direction
            let x = y.cross(&a);
            let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                Matrix3::from_columns(&[x, y, a]),
            ));
            let local = Iso::from_parts(Translation3::new(g.x, g.y, sc.grasp.height), rot);
            let pose = table * local;
            if hand.is_clear_by(
                &pose,
                sc.grasp.pregrasp_distance,
                HAND_STEP,
                &others,
                sc.grasp.finger_clearance,
            ) {
                out.push(GraspCandidate { angle, pose });
            }
        }
        Ok(out)
    }
}

/// Step (metres) along the approach at which the hand's clearance is measured: with the mug's
/// handle 12 mm thick, a finger cannot pass through it between two steps.
const HAND_STEP: f64 = 0.002;

/// Draws a random scene for `condition` with `seed`: the goal from the condition's ranges, redrawn
/// until the left arm has a collision-free IK solution (against the table and the goal) for one of
/// its grasp candidates; then every obstacle of the placement list at a uniform position with its
/// footprint inside the voxel space, at least the clearance away from every placed object.
/// Deterministic: the same scenario, condition and seed give the same scene.
pub fn random_scene(
    sc: &Scenario,
    robot: &Arc<Robot>,
    condition: &str,
    seed: u64,
) -> Result<Scene> {
    let cond = sc
        .conditions
        .get(condition)
        .ok_or_else(|| SceneError::Scene(format!("unknown condition `{condition}`")))?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let draw = |rng: &mut ChaCha8Rng, r: [f64; 2]| {
        if r[1] > r[0] {
            rng.random_range(r[0]..=r[1])
        } else {
            r[0]
        }
    };
    let goal_name = sc.goal_object().to_string();
    let mut goal = None;
    for attempt in 0..100 {
        let g = Placed {
            object: goal_name.clone(),
            x: draw(&mut rng, cond.goal_x),
            y: draw(&mut rng, cond.goal_y),
            yaw: draw(&mut rng, cond.goal_yaw),
        };
        let probe = Scene {
            condition: None,
            seed: None,
            goal: g.clone(),
            obstacles: vec![],
        };
        if probe.validate(sc).is_err() {
            continue;
        }
        if reachable(sc, robot, &probe, seed.wrapping_add(attempt))? {
            goal = Some(g);
            break;
        }
    }
    let goal = goal.ok_or_else(|| {
        SceneError::Scene(format!(
            "condition {condition}: no reachable goal pose in 100 draws"
        ))
    })?;
    let grid = sc.grid()?;
    let max = grid.max_corner();
    'redraw: for _ in 0..100 {
        let mut placed: Vec<(Placed, f64)> =
            vec![(goal.clone(), sc.footprint_radius(&goal.object)?)];
        for name in &sc.placement.obstacles {
            let r = sc.footprint_radius(name)?;
            let mut ok = None;
            for _ in 0..sc.placement.attempts {
                let p = Placed {
                    object: name.clone(),
                    x: rng.random_range(grid.origin[0] + r..=max[0] - r),
                    y: rng.random_range(grid.origin[1] + r..=max[1] - r),
                    yaw: rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
                };
                if placed
                    .iter()
                    .all(|(q, rq)| (p.x - q.x).hypot(p.y - q.y) >= r + rq + sc.placement.clearance)
                {
                    ok = Some(p);
                    break;
                }
            }
            match ok {
                Some(p) => placed.push((p, r)),
                None => continue 'redraw,
            }
        }
        let obstacles = placed.into_iter().skip(1).map(|(p, _)| p).collect();
        return Ok(Scene {
            condition: Some(condition.to_string()),
            seed: Some(seed),
            goal,
            obstacles,
        });
    }
    Err(SceneError::Scene(
        "could not place the obstacles without overlap in 100 redraws".into(),
    ))
}

/// Whether one grasp candidate of the scene's goal has a collision-free IK solution with only the
/// table and the goal around.
pub fn reachable(sc: &Scenario, robot: &Arc<Robot>, scene: &Scene, seed: u64) -> Result<bool> {
    let bare = Scene {
        condition: None,
        seed: None,
        goal: scene.goal.clone(),
        obstacles: vec![],
    };
    let world = CollisionWorld::new(robot.clone(), &bare.environment(sc)?)?;
    for c in bare.grasp_candidates(sc, robot)? {
        let opts = IkOptions {
            seed,
            attempts: 32,
            ..IkOptions::default()
        };
        if !solve(robot, &c.pose, &opts, Some(&world))?.is_empty() {
            return Ok(true);
        }
    }
    Ok(false)
}
