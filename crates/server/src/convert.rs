//! A plan request's JSON body → the engine's inputs (validated, every error naming its field),
//! and the engine's answer → the response body.
//!
//! Frames: objects and points arrive in the robot's root frame (WAIST) and are rasterized in the
//! TABLE frame of the voxel space; voxels are TABLE-frame indices. Voxels and points become
//! one-voxel boxes for the exact check of mode `verified`; the table is always an obstacle.

use nalgebra::Point3;
use retrieval::{Failure, Mode, Plan, PlanDiagnostics};
use robot::{Environment, Iso, Obstacle, Pose, Robot, SolidPrimitive, SolidPrimitiveType};
use scene::{Scenario, Solid, VoxelMap};
use wire::rest::{self, PlanRequest, PlanResponse};
use wire::{ApiError, outcome};

/// Most objects a scene may list.
pub const MAX_OBJECTS: usize = 1_000;

/// Most points a point cloud may hold.
pub const MAX_POINTS: usize = 1_000_000;

/// A validated plan request.
#[derive(Debug)]
pub struct Prepared {
    /// The arrangement map (goal object excluded).
    pub map: VoxelMap,
    /// The exact obstacles: table, scene, goal object.
    pub environment: Environment,
    /// The grasp pose.
    pub goal: Iso,
    /// The start state.
    pub start: Option<Vec<f64>>,
    /// The mode.
    pub mode: Mode,
    /// The seed.
    pub seed: u64,
    /// Points of a point cloud outside the voxel space (ignored).
    pub points_outside: usize,
    /// Whether a start value a hair outside its joint's limits was moved onto the limit.
    pub start_clamped: bool,
    /// Whether a start inside the margin (or in slight penetration) may be escaped.
    pub fix_start_state: bool,
    /// Values of joints outside the planning group (`robot_state`): index in the request,
    /// name, value.
    pub other_joints: Vec<(usize, String, f64)>,
    /// The goal tolerances (`goal_tolerance`), validated.
    pub tolerance: Option<planner::GoalTolerance>,
    /// The approach (`pre_grasp_approach`), validated, its direction normalised.
    pub approach: Option<planner::Approach>,
    /// `max_velocity_scaling_factor` and `max_acceleration_scaling_factor` (default 1).
    pub scaling: (f64, f64),
    /// The goals in the order to try them (`goal` alone, or `possible_grasps` by quality),
    /// each with its index in `possible_grasps` and its id.
    pub grasps: Vec<(retrieval::GraspChoice, usize, Option<String>)>,
    /// Whether the request gave `possible_grasps`.
    pub grasp_set: bool,
    /// A joint-space goal (`joint_constraints`): the group's target configuration.
    pub joint_goal: Option<Vec<f64>>,
}

/// The names of the group joints without a value.
fn unnamed<'a>(values: &[Option<f64>], names: &'a [String]) -> Vec<&'a str> {
    values
        .iter()
        .zip(names)
        .filter(|(v, _)| v.is_none())
        .map(|(_, n)| n.as_str())
        .collect()
}

/// The target configuration of `joint_constraints` (group order), validated: every group joint
/// once, finite values and tolerances; a target outside its joint's limits but within its
/// tolerance of them is moved onto the limit.
fn joint_goal(robot: &Robot, list: &[rest::JointConstraint]) -> Result<Vec<f64>, ApiError> {
    let group = robot.group();
    let mut target: Vec<Option<f64>> = vec![None; group.joint_names.len()];
    for (i, c) in list.iter().enumerate() {
        let field = format!("joint_constraints[{i}]");
        let Some(k) = group.joint_names.iter().position(|n| *n == c.joint_name) else {
            return Err(ApiError::invalid(
                format!("{field}.joint_name"),
                format!(
                    "`{}` is not a joint of the planning group {:?}",
                    c.joint_name, group.joint_names
                ),
            ));
        };
        if target[k].is_some() {
            return Err(ApiError::invalid(
                format!("{field}.joint_name"),
                format!("`{}` is given twice", c.joint_name),
            ));
        }
        finite(&format!("{field}.position"), c.position)?;
        for (f, v) in [
            ("tolerance_above", c.tolerance_above),
            ("tolerance_below", c.tolerance_below),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ApiError::invalid(
                    format!("{field}.{f}"),
                    format!("must be finite and >= 0, got {v}"),
                ));
            }
        }
        let l = &group.limits[k];
        let v = c.position;
        if v + c.tolerance_above < l.lower || v - c.tolerance_below > l.upper {
            return Err(ApiError::invalid(
                format!("{field}.position"),
                format!(
                    "{v} is outside {}'s limits [{}, {}] by more than its tolerance",
                    c.joint_name, l.lower, l.upper
                ),
            ));
        }
        target[k] = Some(v.clamp(l.lower, l.upper));
    }
    let missing = unnamed(&target, &group.joint_names);
    if !missing.is_empty() {
        return Err(ApiError::invalid(
            "joint_constraints",
            format!("every planning-group joint needs a target; missing {missing:?}"),
        ));
    }
    Ok(target.into_iter().flatten().collect())
}

/// Most grasps one request may carry.
pub const MAX_GRASPS: usize = 64;

/// The smallest scaling factor: a trajectory at most 100 times slower than at full speed.
pub const MIN_SCALING_FACTOR: f64 = 0.01;

/// A scaling factor: in [`MIN_SCALING_FACTOR`], 1], 1 when absent.
fn scaling_factor(field: &str, v: Option<f64>) -> Result<f64, ApiError> {
    match v {
        None => Ok(1.0),
        Some(x) if (MIN_SCALING_FACTOR..=1.0).contains(&x) => Ok(x),
        Some(x) => Err(ApiError::invalid(
            field,
            format!("must be in [{MIN_SCALING_FACTOR}, 1], got {x}"),
        )),
    }
}

/// Goal tolerances and an approach, validated; `prefix` names their fields.
#[allow(clippy::type_complexity)]
fn goal_options(
    tolerance: Option<&rest::GoalTolerance>,
    approach: Option<&rest::GripperTranslation>,
    prefix: &str,
) -> Result<(Option<planner::GoalTolerance>, Option<planner::Approach>), ApiError> {
    let tolerance = tolerance
        .map(|t| {
            let o = &t.orientation;
            let g = planner::GoalTolerance {
                position: t.position,
                orientation: [
                    o.absolute_x_axis_tolerance,
                    o.absolute_y_axis_tolerance,
                    o.absolute_z_axis_tolerance,
                ],
            };
            g.validate(&format!("{prefix}goal_tolerance"))
                .map(|()| g)
                .map_err(|(f, m)| ApiError::invalid(f, m))
        })
        .transpose()?;
    let approach = approach
        .map(|a| {
            planner::Approach {
                direction: nalgebra::Vector3::new(a.direction.x, a.direction.y, a.direction.z),
                desired_distance: a.desired_distance,
                min_distance: a.min_distance,
            }
            .validated(
                &format!("{prefix}pre_grasp_approach"),
                planner::goal::MAX_APPROACH_DISTANCE,
            )
            .map_err(|(f, m)| ApiError::invalid(f, m))
        })
        .transpose()?;
    Ok((tolerance, approach))
}

/// How far outside its joint's limits a start value may be and still be moved onto the limit
/// (MoveIt's bounds fixing), radians.
pub const START_LIMIT_TOLERANCE: f64 = 1e-3;

fn finite(field: &str, v: f64) -> Result<f64, ApiError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ApiError::invalid(field, format!("must be finite, got {v}")))
    }
}

/// A robot input error as an API error naming its field (`fallback` when it names none), the
/// message without the field.
pub fn robot_error(e: &robot::RobotError, fallback: &str) -> ApiError {
    let text = e.to_string();
    match e.field() {
        Some(f) => ApiError::invalid(f, text.strip_prefix(&format!("{f}: ")).unwrap_or(&text)),
        None => ApiError::invalid(fallback, text),
    }
}

/// A REST pose as the robot's, validated (finite; a unit quaternion within
/// `robot::math::QUATERNION_NORM_TOLERANCE`, 1e-3, then normalised).
pub fn pose(p: &rest::Pose, field: &str) -> Result<Iso, ApiError> {
    let (t, q) = (p.position, p.orientation);
    for (name, v) in [("x", t.x), ("y", t.y), ("z", t.z)] {
        finite(&format!("{field}.position.{name}"), v)?;
    }
    for (name, v) in [("x", q.x), ("y", q.y), ("z", q.z), ("w", q.w)] {
        finite(&format!("{field}.orientation.{name}"), v)?;
    }
    Pose {
        position: [t.x, t.y, t.z],
        orientation: [q.x, q.y, q.z, q.w],
    }
    .to_iso(field)
    .map_err(|e| robot_error(&e, &format!("{field}.orientation")))
}

fn objects(
    list: &[rest::SceneObject],
    field: &str,
    goal: bool,
) -> Result<Vec<(Obstacle, Solid)>, ApiError> {
    if list.len() > MAX_OBJECTS {
        return Err(ApiError::invalid(
            field,
            format!("at most {MAX_OBJECTS} objects, got {}", list.len()),
        ));
    }
    list.iter()
        .enumerate()
        .map(|(i, o)| {
            let f = format!("{field}[{i}]");
            let (kind, n) = match o.shape.kind {
                rest::PrimitiveType::Box => (SolidPrimitiveType::Box, 3),
                rest::PrimitiveType::Sphere => (SolidPrimitiveType::Sphere, 1),
                rest::PrimitiveType::Cylinder => (SolidPrimitiveType::Cylinder, 2),
            };
            let d = &o.shape.dimensions;
            if d.len() != n {
                return Err(ApiError::invalid(
                    format!("{f}.shape.dimensions"),
                    format!("a {:?} needs {n} dimensions, got {}", kind, d.len()).to_lowercase(),
                ));
            }
            for (k, v) in d.iter().enumerate() {
                if !(v.is_finite() && *v > 0.0) {
                    return Err(ApiError::invalid(
                        format!("{f}.shape.dimensions[{k}]"),
                        format!("must be positive and finite, got {v}"),
                    ));
                }
            }
            let iso = pose(&o.pose, &format!("{f}.pose"))?;
            let shape = SolidPrimitive {
                kind,
                dimensions: d.clone(),
            };
            let primitive = shape
                .to_primitive(&format!("{f}.shape"))
                .map_err(|e| ApiError::invalid(format!("{f}.shape"), e.to_string()))?;
            let name = if o.name.is_empty() {
                format!("object{i}")
            } else {
                o.name.clone()
            };
            Ok((
                Obstacle {
                    name: if goal {
                        format!("{}{name}", scene::GOAL_PREFIX)
                    } else {
                        name
                    },
                    shape,
                    pose: Pose::from_iso(&iso),
                },
                Solid {
                    primitive,
                    pose: iso,
                },
            ))
        })
        .collect()
}

/// The obstacle of one voxel (robot root frame).
fn voxel_box(sc: &Scenario, grid: &scene::GridSpec, index: usize) -> Obstacle {
    let min = grid.voxel_min(grid.coords(index));
    let h = grid.voxel / 2.0;
    let centre = sc.table_pose() * Point3::new(min[0] + h, min[1] + h, min[2] + h);
    Obstacle {
        name: format!("voxel/{index}"),
        shape: SolidPrimitive::cuboid(grid.voxel, grid.voxel, grid.voxel),
        pose: Pose::from_iso(&Iso::from_parts(
            centre.coords.into(),
            sc.table_pose().rotation,
        )),
    }
}

/// The arrangement map and the exact obstacles (the table included) of a scene; `field` names it
/// in errors. Also the number of points outside the voxel space (ignored).
pub fn scene_inputs(
    sc: &Scenario,
    scene: &rest::Scene,
    field: &str,
) -> Result<(VoxelMap, Environment, usize), ApiError> {
    let grid = sc
        .grid()
        .map_err(|e| ApiError::new(wire::ErrorCode::Internal, e.to_string()))?;
    let to_map = sc.table_pose().inverse();
    let mut environment = Environment {
        obstacles: vec![sc.table_obstacle()],
    };
    let mut map = VoxelMap::new(grid);
    let mut points_outside = 0;
    match scene {
        rest::Scene::Objects(list) => {
            let placed = objects(list, &format!("{field}.objects"), false)?;
            let solids: Vec<Solid> = placed
                .iter()
                .map(|(_, s)| Solid {
                    primitive: s.primitive,
                    pose: to_map * s.pose,
                })
                .collect();
            scene::rasterize::rasterize_into(&mut map, &solids);
            environment
                .obstacles
                .extend(placed.into_iter().map(|(o, _)| o));
        }
        rest::Scene::Voxels(indices) => {
            for (i, &v) in indices.iter().enumerate() {
                if v as usize >= grid.len() {
                    return Err(ApiError::invalid(
                        format!("{field}.voxels[{i}]"),
                        format!("voxel index {v} outside the {} voxels", grid.len()),
                    ));
                }
                map.set(v as usize);
            }
        }
        rest::Scene::Points(points) => {
            if points.len() > MAX_POINTS {
                return Err(ApiError::invalid(
                    format!("{field}.points"),
                    format!("at most {MAX_POINTS} points, got {}", points.len()),
                ));
            }
            for (i, p) in points.iter().enumerate() {
                for (name, v) in [("x", p.x), ("y", p.y), ("z", p.z)] {
                    finite(&format!("{field}.points[{i}].{name}"), v)?;
                }
                let q = to_map * Point3::new(p.x, p.y, p.z);
                let cell = |a: f64, o: f64, n: u16| {
                    let c = ((a - o) / grid.voxel).floor();
                    (c >= 0.0 && c < f64::from(n)).then_some(c as usize)
                };
                match (
                    cell(q.x, grid.origin[0], grid.dims[0]),
                    cell(q.y, grid.origin[1], grid.dims[1]),
                    cell(q.z, grid.origin[2], grid.dims[2]),
                ) {
                    (Some(a), Some(b), Some(c)) => map.set(grid.index(a, b, c)),
                    _ => points_outside += 1,
                }
            }
        }
    }
    if !matches!(scene, rest::Scene::Objects(_)) {
        let occupied: Vec<usize> = map.occupied().collect();
        environment
            .obstacles
            .extend(occupied.into_iter().map(|i| voxel_box(sc, &grid, i)));
    }
    Ok((map, environment, points_outside))
}

/// Validates a plan request and builds the engine's inputs.
pub fn prepare(sc: &Scenario, robot: &Robot, r: &PlanRequest) -> Result<Prepared, ApiError> {
    let (tolerance, approach) =
        goal_options(r.goal_tolerance.as_ref(), r.pre_grasp_approach.as_ref(), "")?;
    let joint_target = match (&r.joint_constraints, &r.goal, &r.possible_grasps) {
        (None, _, _) => None,
        (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
            return Err(ApiError::invalid(
                "joint_constraints",
                "give one of `goal`, `possible_grasps` and `joint_constraints`",
            ));
        }
        (Some(list), None, None) => {
            // A motion to a configuration has neither a pose to be near nor an approach.
            for (given, field) in [
                (r.goal_tolerance.is_some(), "goal_tolerance"),
                (r.pre_grasp_approach.is_some(), "pre_grasp_approach"),
            ] {
                if given {
                    return Err(ApiError::invalid(
                        field,
                        "applies to a goal pose, not to `joint_constraints` (their tolerances \
                         are tolerance_above and tolerance_below)",
                    ));
                }
            }
            Some(joint_goal(robot, list)?)
        }
    };
    let joint_pose = joint_target
        .as_ref()
        .map(|t| robot.grasp_pose(t))
        .transpose()
        .map_err(|e| robot_error(&e, "joint_constraints"))?;
    let grasps: Vec<(retrieval::GraspChoice, usize, Option<String>)> =
        match (&r.goal, &r.possible_grasps) {
            (None, None) if joint_pose.is_some() => vec![(
                retrieval::GraspChoice {
                    pose: joint_pose.unwrap_or_else(Iso::identity),
                    tolerance: planner::GoalTolerance::default(),
                    approach: None,
                },
                0,
                None,
            )],
            (Some(g), None) => vec![(
                retrieval::GraspChoice {
                    pose: pose(g, "goal")?,
                    tolerance: tolerance.unwrap_or_default(),
                    approach,
                },
                0,
                None,
            )],
            (None, Some(list)) => {
                if list.is_empty() || list.len() > MAX_GRASPS {
                    return Err(ApiError::invalid(
                        "possible_grasps",
                        format!("1 to {MAX_GRASPS} grasps, got {}", list.len()),
                    ));
                }
                let mut out = Vec::new();
                for (i, g) in list.iter().enumerate() {
                    let field = format!("possible_grasps[{i}].");
                    let (t, a) = goal_options(
                        g.goal_tolerance.as_ref(),
                        g.pre_grasp_approach.as_ref(),
                        &field,
                    )?;
                    if let Some(q) = g.grasp_quality {
                        finite(&format!("{field}grasp_quality"), q)?;
                    }
                    if g.id.as_ref().is_some_and(|id| id.len() > 200) {
                        return Err(ApiError::invalid(format!("{field}id"), "at most 200 bytes"));
                    }
                    out.push((
                        g.grasp_quality.unwrap_or(0.0),
                        retrieval::GraspChoice {
                            pose: pose(&g.grasp_pose, &format!("{field}grasp_pose"))?,
                            tolerance: t.or(tolerance).unwrap_or_default(),
                            approach: a.or(approach),
                        },
                        i,
                        g.id.clone(),
                    ));
                }
                // Higher quality first; equal ones as given (a stable sort).
                out.sort_by(|a, b| b.0.total_cmp(&a.0));
                out.into_iter().map(|(_, c, i, id)| (c, i, id)).collect()
            }
            (Some(_), Some(_)) => {
                return Err(ApiError::invalid(
                    "possible_grasps",
                    "give either `goal` or `possible_grasps`, not both",
                ));
            }
            (None, None) => return Err(ApiError::invalid("goal", "required")),
        };
    let goal = grasps[0].0.pose;
    let scaling = (
        scaling_factor("max_velocity_scaling_factor", r.max_velocity_scaling_factor)?,
        scaling_factor(
            "max_acceleration_scaling_factor",
            r.max_acceleration_scaling_factor,
        )?,
    );
    // The robot state: the group's joints are the start (when `start` is absent), the others
    // the robot's pose for this request.
    let mut other_joints = Vec::new();
    let mut state_start = None;
    if let Some(rs) = &r.robot_state {
        let js = &rs.joint_state;
        if js.name.len() != js.position.len() {
            return Err(ApiError::invalid(
                "robot_state.joint_state.position",
                format!(
                    "one position per name: {} names, {} positions",
                    js.name.len(),
                    js.position.len()
                ),
            ));
        }
        let group = robot.group();
        let mut in_group = vec![None; group.joint_names.len()];
        for (i, (name, v)) in js.name.iter().zip(&js.position).enumerate() {
            if js.name[..i].contains(name) {
                return Err(ApiError::invalid(
                    format!("robot_state.joint_state.name[{i}]"),
                    format!("`{name}` is given twice"),
                ));
            }
            match group.joint_names.iter().position(|g| g == name) {
                Some(k) if r.start.is_some() => {
                    return Err(ApiError::invalid(
                        format!("robot_state.joint_state.name[{i}]"),
                        format!(
                            "`{}` is a planning-group joint and `start` is given too",
                            group.joint_names[k]
                        ),
                    ));
                }
                Some(k) => in_group[k] = Some(*v),
                None => other_joints.push((i, name.clone(), *v)),
            }
        }
        if in_group.iter().any(Option::is_some) {
            let missing = unnamed(&in_group, &group.joint_names);
            if !missing.is_empty() {
                return Err(ApiError::invalid(
                    "robot_state.joint_state.name",
                    format!(
                        "names some planning-group joints but not {missing:?}: give all of them \
                         (the start state) or none"
                    ),
                ));
            }
            state_start = Some(in_group.into_iter().flatten().collect::<Vec<f64>>());
        }
    }
    let start_field = if state_start.is_some() {
        "robot_state.joint_state.position"
    } else {
        "start"
    };
    let (start, start_clamped) = match r.start.as_ref().or(state_start.as_ref()) {
        Some(s) => {
            let (q, clamped) = robot
                .clamp_to_limits(start_field, s, START_LIMIT_TOLERANCE)
                .map_err(|e| robot_error(&e, start_field))?;
            (Some(q), clamped)
        }
        None => (None, false),
    };
    let (map, mut environment, points_outside) = scene_inputs(sc, &r.scene, "scene")?;
    if let Some(g) = &r.goal_object {
        environment
            .obstacles
            .extend(objects(g, "goal_object", true)?.into_iter().map(|(o, _)| o));
    }
    let mode = match r.mode.unwrap_or(rest::Mode::Verified) {
        rest::Mode::Paper => Mode::Paper,
        rest::Mode::Swept => Mode::Swept,
        rest::Mode::Verified => Mode::Verified,
    };
    if mode != Mode::Verified && joint_target.is_some() {
        return Err(ApiError::invalid(
            "joint_constraints",
            "modes paper and swept return stored grasp trajectories: a joint-space goal is \
             planned in mode verified",
        ));
    }
    // Modes paper and swept return stored trajectories as they are: their approach is the stored
    // one (+z by the pre-grasp distance) or none.
    if mode != Mode::Verified {
        let stored = sc.grasp.pregrasp_distance;
        let asks_other =
            |a: &Option<planner::Approach>| a.is_some_and(|a| !a.admits_straight(stored));
        let field = if asks_other(&approach) {
            Some("pre_grasp_approach".to_string())
        } else {
            grasps
                .iter()
                .find(|g| asks_other(&g.0.approach))
                .map(|g| format!("possible_grasps[{}].pre_grasp_approach", g.1))
        };
        if let Some(field) = field {
            return Err(ApiError::invalid(
                field,
                format!(
                    "modes paper and swept return stored trajectories as they are (approach +z, \
                     {stored} m): ask mode verified for another approach"
                ),
            ));
        }
    }
    Ok(Prepared {
        map,
        environment,
        goal,
        start,
        mode,
        seed: r.seed.unwrap_or(0),
        points_outside,
        start_clamped,
        fix_start_state: r.fix_start_state.unwrap_or(true),
        other_joints,
        tolerance,
        approach,
        scaling,
        grasps,
        grasp_set: r.possible_grasps.is_some(),
        joint_goal: joint_target,
    })
}

/// The response body of an engine answer.
pub fn response(result: Result<Plan, Failure>, d: &PlanDiagnostics) -> PlanResponse {
    let diagnostics = serde_json::to_value(d).unwrap_or(serde_json::Value::Null);
    match result {
        Ok(p) => PlanResponse {
            outcome: outcome::outcome(
                outcome::SUCCESS,
                format!("{:?}", p.provenance).to_lowercase(),
            ),
            trajectory: Some(rest::JointTrajectory {
                joint_names: p.trajectory.joint_names.clone(),
                points: p
                    .trajectory
                    .points
                    .iter()
                    .map(|q| rest::JointTrajectoryPoint {
                        positions: q.positions.clone(),
                        velocities: q.velocities.clone(),
                        accelerations: q.accelerations.clone(),
                        time_from_start: q.time_from_start,
                    })
                    .collect(),
            }),
            provenance: Some(format!("{:?}", p.provenance).to_lowercase()),
            entry: p.entry,
            ordinal: p.ordinal.map(u32::from),
            similarity: p.similarity,
            checked: p.checked,
            reached_pose: Some(rest_pose(&p.reached)),
            goal_error: Some(rest::GoalError {
                position: p.goal_error.position,
                orientation: rest::Vector3 {
                    x: p.goal_error.orientation[0],
                    y: p.goal_error.orientation[1],
                    z: p.goal_error.orientation[2],
                },
            }),
            approach_distance: p.approach_distance,
            grasp_index: None,
            grasp_id: None,
            swept_overlap: p
                .swept_overlap
                .map(|o| u32::try_from(o).unwrap_or(u32::MAX)),
            diagnostics,
        },
        Err(f) => {
            let code = match &f {
                Failure::NoUsableSample(_) => outcome::NO_USABLE_SAMPLE,
                Failure::StartInCollision { .. } => outcome::START_STATE_IN_COLLISION,
                Failure::NoSolution { planner, .. } => match *planner {
                    "no_ik" => outcome::NO_IK_SOLUTION,
                    retrieval::joints::GOAL_IN_COLLISION => outcome::GOAL_IN_COLLISION,
                    "deadline" => outcome::TIMED_OUT,
                    _ => outcome::PLANNING_FAILED,
                },
            };
            PlanResponse {
                outcome: outcome::outcome(code, f.to_string()),
                trajectory: None,
                provenance: None,
                entry: None,
                ordinal: None,
                similarity: None,
                checked: false,
                reached_pose: None,
                goal_error: None,
                approach_distance: None,
                grasp_index: None,
                grasp_id: None,
                swept_overlap: None,
                diagnostics,
            }
        }
    }
}

/// Most entries one upload may carry.
pub const MAX_UPLOAD_ENTRIES: usize = 1_000;

/// The store form of an upload, every entry and trajectory validated: the trajectory against the
/// robot (joint names and order, counts, finite numbers, position/velocity/acceleration limits,
/// strictly increasing time), ending on its goal pose (1 mm, 0.5°), and free of its own scene —
/// checked at 2 mm against the exact obstacles and at `planner::SELF_RESOLUTION` against the robot
/// itself (the store keeps only
/// self-collision-checked paths: see `retrieval::verify`).
pub fn upload_entries(
    sc: &Scenario,
    robot: &std::sync::Arc<Robot>,
    req: &rest::UploadRequest,
    by: &str,
) -> Result<Vec<store::NewEntry>, ApiError> {
    if req.entries.is_empty() || req.entries.len() > MAX_UPLOAD_ENTRIES {
        return Err(ApiError::invalid(
            "entries",
            format!(
                "expected 1 to {MAX_UPLOAD_ENTRIES} entries, got {}",
                req.entries.len()
            ),
        ));
    }
    let tiling = sc
        .tiling()
        .map_err(|e| ApiError::new(wire::ErrorCode::Internal, e.to_string()))?;
    let to_map = sc.table_pose().inverse();
    let group = robot.group();
    // The robot alone, for the self-collision check of every trajectory.
    let alone = robot::CollisionWorld::new(robot.clone(), &robot::Environment::default())
        .map_err(|e| ApiError::new(wire::ErrorCode::Internal, e.to_string()))?;
    req.entries
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let f = format!("entries[{i}]");
            let (map, env, _) = scene_inputs(sc, &e.scene, &format!("{f}.scene"))?;
            if e.trajectories.is_empty() {
                return Err(ApiError::invalid(
                    format!("{f}.trajectories"),
                    "at least one trajectory",
                ));
            }
            let world = robot::CollisionWorld::new(robot.clone(), &env)
                .map_err(|err| ApiError::invalid(format!("{f}.scene"), err.to_string()))?;
            let mut trajectories = Vec::new();
            let mut tile = None;
            for (k, t) in e.trajectories.iter().enumerate() {
                let g = format!("{f}.trajectories[{k}]");
                let goal = pose(&t.goal, &format!("{g}.goal"))?;
                let traj = robot::Trajectory {
                    joint_names: t.trajectory.joint_names.clone(),
                    points: t
                        .trajectory
                        .points
                        .iter()
                        .map(|p| robot::TrajectoryPoint {
                            positions: p.positions.clone(),
                            velocities: p.velocities.clone(),
                            accelerations: p.accelerations.clone(),
                            time_from_start: p.time_from_start,
                        })
                        .collect(),
                };
                robot
                    .validate_trajectory(&format!("{g}.trajectory"), &traj)
                    .map_err(|err| robot_error(&err, &format!("{g}.trajectory")))?;
                if traj.joint_names != group.joint_names {
                    return Err(ApiError::invalid(
                        format!("{g}.trajectory.joint_names"),
                        format!("expected {:?}", group.joint_names),
                    ));
                }
                let last = traj.points.len() - 1;
                let end = robot.grasp_pose_unchecked(&traj.points[last].positions);
                let (dp, da) = (
                    (end.translation.vector - goal.translation.vector).norm(),
                    end.rotation.angle_to(&goal.rotation),
                );
                if dp > 1e-3 || da > 0.5f64.to_radians() {
                    return Err(ApiError::invalid(
                        format!("{g}.trajectory.points[{last}]"),
                        format!(
                            "the trajectory ends {:.1} mm and {:.2}° from its goal pose",
                            dp * 1e3,
                            da.to_degrees()
                        ),
                    ));
                }
                let mut waypoints: Vec<Vec<f64>> = Vec::new();
                for p in &traj.points {
                    if waypoints.last() != Some(&p.positions) {
                        waypoints.push(p.positions.clone());
                    }
                }
                if waypoints.len() < 2 {
                    return Err(ApiError::invalid(
                        format!("{g}.trajectory.points"),
                        "the trajectory does not move",
                    ));
                }
                // The scene at 2 mm; the robot alone at the planner's self-collision
                // resolution, as planned paths are checked.
                let checks = [
                    (&world, 0.002, "its scene (or itself)"),
                    (&alone, planner::SELF_RESOLUTION, "the robot itself"),
                ];
                for (j, w) in waypoints.windows(2).enumerate() {
                    for (world, resolution, what) in checks {
                        let m =
                            world
                                .check_motion_with(&w[0], &w[1], resolution)
                                .map_err(|err| {
                                    ApiError::invalid(format!("{g}.trajectory"), err.to_string())
                                })?;
                        if !m.valid {
                            return Err(ApiError::invalid(
                                format!("{g}.trajectory"),
                                format!("collides with {what} after waypoint {j}"),
                            ));
                        }
                    }
                }
                let p = to_map * nalgebra::Point3::from(goal.translation.vector);
                let Some((tid, _)) = tiling.classify([p.x, p.y]) else {
                    return Err(ApiError::invalid(
                        format!("{g}.goal.position"),
                        "outside the tiled table area",
                    ));
                };
                tile.get_or_insert([tid.ix, tid.iy]);
                let swept = scene::swept_map(sc, robot, &waypoints, ingest::entry::SWEPT_STEP)
                    .map_err(|err| ApiError::new(wire::ErrorCode::Internal, err.to_string()))?;
                let gp = Pose::from_iso(&goal);
                trajectories.push(store::TrajectoryRecord {
                    goal: store::GoalPose {
                        position: gp.position,
                        orientation: gp.orientation,
                    },
                    joint_names: traj.joint_names.clone(),
                    waypoints,
                    swept: scene::codec::encode(&swept),
                    duration_s: traj.duration(),
                });
            }
            Ok(store::NewEntry {
                tile: tile.unwrap_or([0, 0]),
                map: scene::codec::encode(&map),
                source: store::Source {
                    kind: store::SourceKind::Robot,
                    id: by.to_string(),
                    condition: None,
                    seed: None,
                },
                // (The stored scene column holds `scene::Scene` JSON of generated scenes.)
                scene: None,
                trajectories,
            })
        })
        .collect()
}

/// The REST form of a robot pose.
pub fn rest_pose(p: &Pose) -> rest::Pose {
    let [x, y, z] = p.position;
    let [qx, qy, qz, qw] = p.orientation;
    rest::Pose {
        position: rest::Vector3 { x, y, z },
        orientation: rest::Quaternion {
            x: qx,
            y: qy,
            z: qz,
            w: qw,
        },
    }
}

/// A plan request for a scenario scene (`scene::Scene`) and one of its grasp poses: the scene's
/// obstacles as objects, its goal object, the pose — what a robot that sees this scene sends.
pub fn plan_request(
    sc: &Scenario,
    scene: &scene::Scene,
    goal: &Iso,
) -> Result<PlanRequest, ApiError> {
    let env = scene
        .environment(sc)
        .map_err(|e| ApiError::invalid("scene", e.to_string()))?;
    let (mut objects, mut goal_object) = (Vec::new(), Vec::new());
    for o in env.obstacles.into_iter().filter(|o| o.name != "table") {
        let kind = match o.shape.kind {
            SolidPrimitiveType::Box => rest::PrimitiveType::Box,
            SolidPrimitiveType::Sphere => rest::PrimitiveType::Sphere,
            SolidPrimitiveType::Cylinder => rest::PrimitiveType::Cylinder,
        };
        let obj = rest::SceneObject {
            shape: rest::SolidPrimitive {
                kind,
                dimensions: o.shape.dimensions.clone(),
            },
            pose: rest_pose(&o.pose),
            name: o.name.clone(),
        };
        if o.name.starts_with(scene::GOAL_PREFIX) {
            goal_object.push(obj);
        } else {
            objects.push(obj);
        }
    }
    Ok(PlanRequest {
        goal_object: Some(goal_object),
        ..PlanRequest::new(
            rest::Scene::Objects(objects),
            rest_pose(&Pose::from_iso(goal)),
        )
    })
}
