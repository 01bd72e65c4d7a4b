//! gRPC messages ⇄ REST bodies. The server turns every gRPC request into its REST body and
//! answers it with the same code; the client turns answers back. Missing required messages are
//! errors naming the field.

use crate::error::ApiError;
use crate::pb;
use crate::rest;

fn required<T>(v: Option<T>, field: &str) -> Result<T, ApiError> {
    v.ok_or_else(|| ApiError::invalid(field, "required"))
}

impl From<pb::Vector3> for rest::Vector3 {
    fn from(v: pb::Vector3) -> Self {
        rest::Vector3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<rest::Vector3> for pb::Vector3 {
    fn from(v: rest::Vector3) -> Self {
        pb::Vector3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

/// A pose; `field` names it in errors.
pub fn pose(p: Option<pb::Pose>, field: &str) -> Result<rest::Pose, ApiError> {
    let p = required(p, field)?;
    let q = required(p.orientation, &format!("{field}.orientation"))?;
    Ok(rest::Pose {
        position: required(p.position, &format!("{field}.position"))?.into(),
        orientation: rest::Quaternion {
            x: q.x,
            y: q.y,
            z: q.z,
            w: q.w,
        },
    })
}

impl From<rest::Pose> for pb::Pose {
    fn from(p: rest::Pose) -> Self {
        pb::Pose {
            position: Some(p.position.into()),
            orientation: Some(pb::Quaternion {
                x: p.orientation.x,
                y: p.orientation.y,
                z: p.orientation.z,
                w: p.orientation.w,
            }),
        }
    }
}

fn objects(o: pb::Objects, field: &str) -> Result<Vec<rest::SceneObject>, ApiError> {
    o.objects
        .into_iter()
        .enumerate()
        .map(|(i, o)| {
            let f = format!("{field}[{i}]");
            let shape = required(o.shape, &format!("{f}.shape"))?;
            let kind = match pb::solid_primitive::Type::try_from(shape.r#type) {
                Ok(pb::solid_primitive::Type::Box) => rest::PrimitiveType::Box,
                Ok(pb::solid_primitive::Type::Sphere) => rest::PrimitiveType::Sphere,
                Ok(pb::solid_primitive::Type::Cylinder) => rest::PrimitiveType::Cylinder,
                _ => {
                    return Err(ApiError::invalid(
                        format!("{f}.shape.type"),
                        "expected box, sphere or cylinder",
                    ));
                }
            };
            Ok(rest::SceneObject {
                name: o.name,
                shape: rest::SolidPrimitive {
                    kind,
                    dimensions: shape.dimensions,
                },
                pose: pose(o.pose, &format!("{f}.pose"))?,
            })
        })
        .collect()
}

fn pb_objects(o: Vec<rest::SceneObject>) -> pb::Objects {
    pb::Objects {
        objects: o
            .into_iter()
            .map(|o| pb::SceneObject {
                name: o.name,
                shape: Some(pb::SolidPrimitive {
                    r#type: match o.shape.kind {
                        rest::PrimitiveType::Box => pb::solid_primitive::Type::Box,
                        rest::PrimitiveType::Sphere => pb::solid_primitive::Type::Sphere,
                        rest::PrimitiveType::Cylinder => pb::solid_primitive::Type::Cylinder,
                    } as i32,
                    dimensions: o.shape.dimensions,
                }),
                pose: Some(o.pose.into()),
            })
            .collect(),
    }
}

/// A scene; `field` names it in errors.
pub fn scene(s: Option<pb::Scene>, field: &str) -> Result<rest::Scene, ApiError> {
    let s = required(s, field)?;
    Ok(match required(s.kind, field)? {
        pb::scene::Kind::Objects(o) => {
            rest::Scene::Objects(objects(o, &format!("{field}.objects"))?)
        }
        pb::scene::Kind::Voxels(v) => rest::Scene::Voxels(v.indices),
        pb::scene::Kind::Points(p) => {
            rest::Scene::Points(p.points.into_iter().map(Into::into).collect())
        }
    })
}

/// The gRPC form of a scene.
pub fn pb_scene(s: rest::Scene) -> pb::Scene {
    pb::Scene {
        kind: Some(match s {
            rest::Scene::Objects(o) => pb::scene::Kind::Objects(pb_objects(o)),
            rest::Scene::Voxels(v) => pb::scene::Kind::Voxels(pb::Voxels { indices: v }),
            rest::Scene::Points(p) => pb::scene::Kind::Points(pb::PointCloud {
                points: p.into_iter().map(Into::into).collect(),
            }),
        }),
    }
}

fn goal_tolerance(t: pb::GoalTolerance) -> rest::GoalTolerance {
    let o = t.orientation.unwrap_or_default();
    rest::GoalTolerance {
        position: t.position,
        orientation: rest::OrientationTolerance {
            absolute_x_axis_tolerance: o.absolute_x_axis_tolerance,
            absolute_y_axis_tolerance: o.absolute_y_axis_tolerance,
            absolute_z_axis_tolerance: o.absolute_z_axis_tolerance,
        },
    }
}

fn pb_goal_tolerance(t: rest::GoalTolerance) -> pb::GoalTolerance {
    pb::GoalTolerance {
        position: t.position,
        orientation: Some(pb::OrientationTolerance {
            absolute_x_axis_tolerance: t.orientation.absolute_x_axis_tolerance,
            absolute_y_axis_tolerance: t.orientation.absolute_y_axis_tolerance,
            absolute_z_axis_tolerance: t.orientation.absolute_z_axis_tolerance,
        }),
    }
}

fn gripper_translation(
    a: pb::GripperTranslation,
    field: &str,
) -> Result<rest::GripperTranslation, ApiError> {
    Ok(rest::GripperTranslation {
        direction: required(a.direction, &format!("{field}.direction"))?.into(),
        desired_distance: a.desired_distance,
        min_distance: a.min_distance,
    })
}

fn pb_gripper_translation(a: rest::GripperTranslation) -> pb::GripperTranslation {
    pb::GripperTranslation {
        direction: Some(a.direction.into()),
        desired_distance: a.desired_distance,
        min_distance: a.min_distance,
    }
}

fn grasp(g: pb::Grasp, field: &str) -> Result<rest::Grasp, ApiError> {
    Ok(rest::Grasp {
        id: (!g.id.is_empty()).then_some(g.id),
        grasp_pose: pose(g.grasp_pose, &format!("{field}.grasp_pose"))?,
        grasp_quality: g.grasp_quality,
        pre_grasp_approach: g
            .pre_grasp_approach
            .map(|a| gripper_translation(a, &format!("{field}.pre_grasp_approach")))
            .transpose()?,
        goal_tolerance: g.goal_tolerance.map(goal_tolerance),
    })
}

impl TryFrom<pb::PlanRequest> for rest::PlanRequest {
    type Error = ApiError;
    fn try_from(r: pb::PlanRequest) -> Result<Self, ApiError> {
        let mode = match pb::Mode::try_from(r.mode) {
            Ok(pb::Mode::Unspecified) => None,
            Ok(pb::Mode::Paper) => Some(rest::Mode::Paper),
            Ok(pb::Mode::Swept) => Some(rest::Mode::Swept),
            Ok(pb::Mode::Verified) => Some(rest::Mode::Verified),
            Err(_) => return Err(ApiError::invalid("mode", "unknown mode")),
        };
        Ok(rest::PlanRequest {
            scene: scene(r.scene, "scene")?,
            goal: r.goal.map(|g| pose(Some(g), "goal")).transpose()?,
            possible_grasps: (!r.possible_grasps.is_empty())
                .then(|| {
                    r.possible_grasps
                        .into_iter()
                        .enumerate()
                        .map(|(i, g)| grasp(g, &format!("possible_grasps[{i}]")))
                        .collect::<Result<Vec<_>, _>>()
                })
                .transpose()?,
            joint_constraints: (!r.joint_constraints.is_empty()).then(|| {
                r.joint_constraints
                    .into_iter()
                    .map(|j| rest::JointConstraint {
                        joint_name: j.joint_name,
                        position: j.position,
                        tolerance_above: j.tolerance_above,
                        tolerance_below: j.tolerance_below,
                    })
                    .collect()
            }),
            goal_object: r
                .goal_object
                .map(|o| objects(o, "goal_object.objects"))
                .transpose()?,
            mode,
            start: (!r.start.is_empty()).then_some(r.start),
            seed: Some(r.seed),
            deadline: (r.deadline != 0.0).then_some(r.deadline),
            fix_start_state: r.fix_start_state,
            robot_state: r.robot_state.map(|s| {
                let j = s.joint_state.unwrap_or_default();
                rest::RobotState {
                    joint_state: rest::JointState {
                        name: j.name,
                        position: j.position,
                    },
                }
            }),
            goal_tolerance: r.goal_tolerance.map(goal_tolerance),
            pre_grasp_approach: r
                .pre_grasp_approach
                .map(|a| gripper_translation(a, "pre_grasp_approach"))
                .transpose()?,
            max_velocity_scaling_factor: r.max_velocity_scaling_factor,
            max_acceleration_scaling_factor: r.max_acceleration_scaling_factor,
        })
    }
}

impl From<rest::PlanRequest> for pb::PlanRequest {
    fn from(r: rest::PlanRequest) -> Self {
        pb::PlanRequest {
            scene: Some(pb_scene(r.scene)),
            goal: r.goal.map(Into::into),
            possible_grasps: r
                .possible_grasps
                .unwrap_or_default()
                .into_iter()
                .map(|g| pb::Grasp {
                    id: g.id.unwrap_or_default(),
                    grasp_pose: Some(g.grasp_pose.into()),
                    grasp_quality: g.grasp_quality,
                    pre_grasp_approach: g.pre_grasp_approach.map(pb_gripper_translation),
                    goal_tolerance: g.goal_tolerance.map(pb_goal_tolerance),
                })
                .collect(),
            joint_constraints: r
                .joint_constraints
                .unwrap_or_default()
                .into_iter()
                .map(|j| pb::JointConstraint {
                    joint_name: j.joint_name,
                    position: j.position,
                    tolerance_above: j.tolerance_above,
                    tolerance_below: j.tolerance_below,
                })
                .collect(),
            goal_object: r.goal_object.map(pb_objects),
            mode: match r.mode {
                None => pb::Mode::Unspecified,
                Some(rest::Mode::Paper) => pb::Mode::Paper,
                Some(rest::Mode::Swept) => pb::Mode::Swept,
                Some(rest::Mode::Verified) => pb::Mode::Verified,
            } as i32,
            start: r.start.unwrap_or_default(),
            seed: r.seed.unwrap_or(0),
            deadline: r.deadline.unwrap_or(0.0),
            fix_start_state: r.fix_start_state,
            robot_state: r.robot_state.map(|s| pb::RobotState {
                joint_state: Some(pb::JointState {
                    name: s.joint_state.name,
                    position: s.joint_state.position,
                }),
            }),
            goal_tolerance: r.goal_tolerance.map(pb_goal_tolerance),
            pre_grasp_approach: r.pre_grasp_approach.map(pb_gripper_translation),
            max_velocity_scaling_factor: r.max_velocity_scaling_factor,
            max_acceleration_scaling_factor: r.max_acceleration_scaling_factor,
        }
    }
}

impl From<rest::JointTrajectory> for pb::JointTrajectory {
    fn from(t: rest::JointTrajectory) -> Self {
        pb::JointTrajectory {
            joint_names: t.joint_names,
            points: t
                .points
                .into_iter()
                .map(|p| pb::JointTrajectoryPoint {
                    positions: p.positions,
                    velocities: p.velocities,
                    accelerations: p.accelerations,
                    time_from_start: p.time_from_start,
                })
                .collect(),
        }
    }
}

impl From<pb::JointTrajectory> for rest::JointTrajectory {
    fn from(t: pb::JointTrajectory) -> Self {
        rest::JointTrajectory {
            joint_names: t.joint_names,
            points: t
                .points
                .into_iter()
                .map(|p| rest::JointTrajectoryPoint {
                    positions: p.positions,
                    velocities: p.velocities,
                    accelerations: p.accelerations,
                    time_from_start: p.time_from_start,
                })
                .collect(),
        }
    }
}

impl From<rest::PlanResponse> for pb::PlanResponse {
    fn from(r: rest::PlanResponse) -> Self {
        pb::PlanResponse {
            outcome: Some(pb::Outcome {
                code: r.outcome.code,
                name: r.outcome.name,
                message: r.outcome.message,
            }),
            trajectory: r.trajectory.map(Into::into),
            provenance: r.provenance.unwrap_or_default(),
            entry: r.entry.unwrap_or(0),
            ordinal: r.ordinal.unwrap_or(0),
            similarity: r.similarity.unwrap_or(0.0),
            checked: r.checked,
            diagnostics_json: r.diagnostics.to_string(),
            reached_pose: r.reached_pose.map(Into::into),
            goal_error: r.goal_error.map(|e| pb::GoalError {
                position: e.position,
                orientation: Some(e.orientation.into()),
            }),
            approach_distance: r.approach_distance,
            grasp_index: r.grasp_index,
            grasp_id: r.grasp_id.unwrap_or_default(),
            swept_overlap: r.swept_overlap,
        }
    }
}

impl From<pb::PlanResponse> for rest::PlanResponse {
    fn from(r: pb::PlanResponse) -> Self {
        let o = r.outcome.unwrap_or_default();
        let ok = r.trajectory.is_some();
        rest::PlanResponse {
            outcome: rest::Outcome {
                code: o.code,
                name: o.name,
                message: o.message,
            },
            trajectory: r.trajectory.map(Into::into),
            provenance: (!r.provenance.is_empty()).then_some(r.provenance),
            entry: (ok && r.entry != 0).then_some(r.entry),
            ordinal: (ok && r.entry != 0).then_some(r.ordinal),
            similarity: (ok && r.entry != 0).then_some(r.similarity),
            checked: r.checked,
            reached_pose: r
                .reached_pose
                .and_then(|p| pose(Some(p), "reached_pose").ok()),
            goal_error: r.goal_error.map(|e| rest::GoalError {
                position: e.position,
                orientation: e.orientation.unwrap_or_default().into(),
            }),
            approach_distance: r.approach_distance,
            grasp_index: r.grasp_index,
            grasp_id: (!r.grasp_id.is_empty()).then_some(r.grasp_id),
            swept_overlap: r.swept_overlap,
            diagnostics: serde_json::from_str(&r.diagnostics_json)
                .unwrap_or(serde_json::Value::Null),
        }
    }
}

impl TryFrom<pb::UploadRequest> for rest::UploadRequest {
    type Error = ApiError;
    fn try_from(r: pb::UploadRequest) -> Result<Self, ApiError> {
        let entries = r
            .entries
            .into_iter()
            .enumerate()
            .map(|(i, e)| {
                let f = format!("entries[{i}]");
                Ok(rest::EntryUpload {
                    scene: scene(e.scene, &format!("{f}.scene"))?,
                    trajectories: e
                        .trajectories
                        .into_iter()
                        .enumerate()
                        .map(|(k, t)| {
                            let g = format!("{f}.trajectories[{k}]");
                            Ok(rest::TrajectoryUpload {
                                goal: pose(t.goal, &format!("{g}.goal"))?,
                                trajectory: required(t.trajectory, &format!("{g}.trajectory"))?
                                    .into(),
                            })
                        })
                        .collect::<Result<_, ApiError>>()?,
                })
            })
            .collect::<Result<_, ApiError>>()?;
        Ok(rest::UploadRequest {
            entries,
            idempotency_key: (!r.idempotency_key.is_empty()).then_some(r.idempotency_key),
        })
    }
}

impl From<rest::UploadRequest> for pb::UploadRequest {
    fn from(r: rest::UploadRequest) -> Self {
        pb::UploadRequest {
            entries: r
                .entries
                .into_iter()
                .map(|e| pb::EntryUpload {
                    scene: Some(pb_scene(e.scene)),
                    trajectories: e
                        .trajectories
                        .into_iter()
                        .map(|t| pb::TrajectoryUpload {
                            goal: Some(t.goal.into()),
                            trajectory: Some(t.trajectory.into()),
                        })
                        .collect(),
                })
                .collect(),
            idempotency_key: r.idempotency_key.unwrap_or_default(),
        }
    }
}

impl From<rest::UploadResponse> for pb::UploadResponse {
    fn from(r: rest::UploadResponse) -> Self {
        pb::UploadResponse {
            ids: r.ids,
            new_entries: r.new_entries,
            duplicates: r.duplicates,
            replayed: r.replayed,
        }
    }
}

impl From<pb::UploadResponse> for rest::UploadResponse {
    fn from(r: pb::UploadResponse) -> Self {
        rest::UploadResponse {
            ids: r.ids,
            new_entries: r.new_entries,
            duplicates: r.duplicates,
            replayed: r.replayed,
        }
    }
}

impl From<rest::Job> for pb::Job {
    fn from(j: rest::Job) -> Self {
        pb::Job {
            id: j.id,
            state: j.state,
            entry: j.entry.unwrap_or(0),
            error: j.error.unwrap_or_default(),
        }
    }
}

impl From<pb::Job> for rest::Job {
    fn from(j: pb::Job) -> Self {
        rest::Job {
            id: j.id,
            state: j.state,
            entry: (j.entry != 0).then_some(j.entry),
            error: (!j.error.is_empty()).then_some(j.error),
        }
    }
}

impl TryFrom<pb::SubmitSceneRequest> for rest::SubmitSceneRequest {
    type Error = ApiError;
    fn try_from(r: pb::SubmitSceneRequest) -> Result<Self, ApiError> {
        Ok(rest::SubmitSceneRequest {
            scene: serde_json::from_str(&r.scene_json)
                .map_err(|e| ApiError::invalid("scene_json", format!("not json: {e}")))?,
            idempotency_key: (!r.idempotency_key.is_empty()).then_some(r.idempotency_key),
        })
    }
}

impl From<rest::SubmitSceneRequest> for pb::SubmitSceneRequest {
    fn from(r: rest::SubmitSceneRequest) -> Self {
        pb::SubmitSceneRequest {
            scene_json: r.scene.to_string(),
            idempotency_key: r.idempotency_key.unwrap_or_default(),
        }
    }
}

impl From<pb::FeedbackRequest> for rest::FeedbackRequest {
    fn from(r: pb::FeedbackRequest) -> Self {
        rest::FeedbackRequest {
            entry: r.entry,
            ordinal: r.ordinal,
            outcome: r.outcome,
            message: (!r.message.is_empty()).then_some(r.message),
        }
    }
}

impl From<rest::FeedbackRequest> for pb::FeedbackRequest {
    fn from(r: rest::FeedbackRequest) -> Self {
        pb::FeedbackRequest {
            entry: r.entry,
            ordinal: r.ordinal,
            outcome: r.outcome,
            message: r.message.unwrap_or_default(),
        }
    }
}

impl From<rest::FeedbackResponse> for pb::FeedbackResponse {
    fn from(r: rest::FeedbackResponse) -> Self {
        pb::FeedbackResponse {
            successes: r.successes,
            failures: r.failures,
            served: r.served,
        }
    }
}

impl From<pb::FeedbackResponse> for rest::FeedbackResponse {
    fn from(r: pb::FeedbackResponse) -> Self {
        rest::FeedbackResponse {
            successes: r.successes,
            failures: r.failures,
            served: r.served,
        }
    }
}
