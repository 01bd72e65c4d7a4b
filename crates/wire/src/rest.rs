//! The REST API's JSON bodies (`/v1/...`). Field names and meanings are those of the gRPC
//! messages in `proto/aad/v1/planner.proto`; [`crate::convert`] maps one to the other, so the
//! server implements each operation once.
//!
//! Conventions: metres, radians, seconds; poses are position + quaternion `{x, y, z, w}` in the
//! robot's root frame (WAIST); joint vectors in the order of `joint_names`.

use serde::{Deserialize, Serialize};

/// A point or a vector.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// A unit quaternion `x, y, z, w`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

impl Default for Quaternion {
    fn default() -> Self {
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }
    }
}

/// A pose (geometry_msgs/Pose).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// Position, metres.
    pub position: Vector3,
    /// Orientation.
    pub orientation: Quaternion,
}

/// The kind of a [`SolidPrimitive`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PrimitiveType {
    /// `dimensions = [x, y, z]`, full side lengths.
    Box,
    /// `dimensions = [radius]`.
    Sphere,
    /// `dimensions = [height, radius]`, along the shape's z.
    Cylinder,
}

/// shape_msgs/SolidPrimitive.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolidPrimitive {
    /// The kind.
    #[serde(rename = "type")]
    pub kind: PrimitiveType,
    /// Its dimensions (see [`PrimitiveType`]).
    pub dimensions: Vec<f64>,
}

/// One object of a scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneObject {
    /// A name for reports.
    #[serde(default)]
    pub name: String,
    /// Its shape.
    pub shape: SolidPrimitive,
    /// The pose of the shape's centre (robot root frame).
    pub pose: Pose,
}

/// The current scene without the goal object: exactly one of primitives, occupied voxels (flat
/// indices `ix + nx * (iy + ny * iz)` of the server's voxel space, TABLE frame), or points (robot
/// root frame; each marks its voxel occupied). Voxels and points are checked as boxes of one voxel
/// in mode `verified`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Scene {
    /// Primitives.
    Objects(Vec<SceneObject>),
    /// Occupied voxel indices.
    Voxels(Vec<u32>),
    /// A point cloud.
    Points(Vec<Vector3>),
}

/// How the server answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The paper's pipeline: the most similar stored scene's trajectory, unchecked.
    Paper,
    /// Trajectory-aware ranking: a stored trajectory whose swept volume is free first; unchecked.
    Swept,
    /// The default: stored candidates checked exactly against the scene, refined, repaired or
    /// planned.
    Verified,
}

/// `POST /v1/plan`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanRequest {
    /// The scene.
    pub scene: Scene,
    /// The grasp hand pose; exactly one of it and `possible_grasps`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<Pose>,
    /// Several grasp goals (MoveIt's pick: `possible_grasps`): the answer is the best one the
    /// server can serve — stored trajectories first, in the order of `grasp_quality` (higher
    /// first; then as given) — and says which (`grasp_index`, `grasp_id`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub possible_grasps: Option<Vec<Grasp>>,
    /// A joint-space goal instead (moveit_msgs/Constraints' `joint_constraints`): a target for
    /// every planning-group joint; mode `verified` plans the motion to it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_constraints: Option<Vec<JointConstraint>>,
    /// The goal object, an obstacle for the approach in mode `verified` (default: none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_object: Option<Vec<SceneObject>>,
    /// Default `verified`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mode: Option<Mode>,
    /// The robot's current joint state (default `home`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Vec<f64>>,
    /// Seed of IK restarts and RRT sampling.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Deadline of the request, seconds (default: the server's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deadline: Option<f64>,
    /// Mode `verified`: a start inside the planner's margin, or in slight penetration (at most
    /// 2 mm into an obstacle), is moved out first by a checked escape motion (default true, as
    /// MoveIt's start-state fixing); false refuses it with the pairs and depths named.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fix_start_state: Option<bool>,
    /// The whole robot's joint state (moveit_msgs/RobotState): values for joints outside the
    /// planning group (the other arm, the head, the fingers) — the rest keep the robot's fixed
    /// pose —, and, when `start` is absent, the group's joints as the start state.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot_state: Option<RobotState>,
    /// How close to `goal` the trajectory must end (MoveIt's goal constraints); default exact.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_tolerance: Option<GoalTolerance>,
    /// The straight approach into the grasp (moveit_msgs/Grasp's `pre_grasp_approach`);
    /// default along the grasp frame's +z by 5 cm, as every stored trajectory.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pre_grasp_approach: Option<GripperTranslation>,
    /// Fraction of every joint's velocity limit the trajectory may use, in (0, 1] (MoveIt's
    /// MotionPlanRequest); default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_velocity_scaling_factor: Option<f64>,
    /// Fraction of every joint's acceleration limit, in (0, 1]; default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_acceleration_scaling_factor: Option<f64>,
}

/// moveit_msgs/JointConstraint: a joint's target position and how far above and below it the
/// motion may end (radians or metres).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointConstraint {
    /// The joint.
    pub joint_name: String,
    /// Its target.
    pub position: f64,
    /// Default 0.
    #[serde(default)]
    pub tolerance_above: f64,
    /// Default 0.
    #[serde(default)]
    pub tolerance_below: f64,
}

/// One grasp of `possible_grasps` (after moveit_msgs/Grasp).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grasp {
    /// The caller's name for it, returned as `grasp_id`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub id: Option<String>,
    /// The grasp hand pose.
    pub grasp_pose: Pose,
    /// Higher is tried first (default 0; equal ones in the order given).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grasp_quality: Option<f64>,
    /// Its approach (default: the request's `pre_grasp_approach`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pre_grasp_approach: Option<GripperTranslation>,
    /// Its tolerances (default: the request's `goal_tolerance`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_tolerance: Option<GoalTolerance>,
}

/// Goal tolerances: a sphere about the goal position and, like moveit_msgs/OrientationConstraint
/// with parameterization ROTATION_VECTOR, the largest rotation-vector component about each axis
/// of the goal frame (a grasp that may turn freely about its approach axis: z = π).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalTolerance {
    /// Metres (default 0).
    #[serde(default)]
    pub position: f64,
    /// Radians per axis (default 0).
    #[serde(default)]
    pub orientation: OrientationTolerance,
}

/// The axis tolerances of moveit_msgs/OrientationConstraint (radians, each in [0, π]).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrientationTolerance {
    /// About the goal frame's x axis.
    #[serde(default)]
    pub absolute_x_axis_tolerance: f64,
    /// About its y axis.
    #[serde(default)]
    pub absolute_y_axis_tolerance: f64,
    /// About its z axis.
    #[serde(default)]
    pub absolute_z_axis_tolerance: f64,
}

/// moveit_msgs/GripperTranslation: the hand moves along `direction` (in the grasp frame) by
/// `desired_distance`, or by less when that is blocked, but not by less than `min_distance`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GripperTranslation {
    /// Direction of the motion in the grasp frame (normalised by the server).
    pub direction: Vector3,
    /// Metres.
    pub desired_distance: f64,
    /// Metres, at most `desired_distance`.
    pub min_distance: f64,
}

/// How far the reached pose is from the goal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalError {
    /// Distance between the positions (metres).
    pub position: f64,
    /// The rotation vector from the goal orientation to the reached one, in the goal frame
    /// (radians; compare each component with its axis tolerance).
    pub orientation: Vector3,
}

impl PlanRequest {
    /// A request for `goal` in `scene` with every optional field absent (server defaults).
    pub fn new(scene: Scene, goal: Pose) -> PlanRequest {
        PlanRequest {
            scene,
            goal: Some(goal),
            possible_grasps: None,
            joint_constraints: None,
            goal_object: None,
            mode: None,
            start: None,
            seed: None,
            deadline: None,
            fix_start_state: None,
            robot_state: None,
            goal_tolerance: None,
            pre_grasp_approach: None,
            max_velocity_scaling_factor: None,
            max_acceleration_scaling_factor: None,
        }
    }
}

/// sensor_msgs/JointState: joint names and positions (radians or metres), in the same order.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointState {
    /// Joint names.
    pub name: Vec<String>,
    /// Their positions.
    pub position: Vec<f64>,
}

/// moveit_msgs/RobotState: the state of the whole robot.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotState {
    /// Its joints.
    pub joint_state: JointState,
}

/// trajectory_msgs/JointTrajectoryPoint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointTrajectoryPoint {
    /// Radians.
    pub positions: Vec<f64>,
    /// Radians per second.
    pub velocities: Vec<f64>,
    /// Radians per second squared.
    pub accelerations: Vec<f64>,
    /// Seconds from the start.
    pub time_from_start: f64,
}

/// trajectory_msgs/JointTrajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointTrajectory {
    /// The joints, in the order of every point's vectors.
    pub joint_names: Vec<String>,
    /// The points.
    pub points: Vec<JointTrajectoryPoint>,
}

/// An outcome in the style of moveit_msgs/MoveItErrorCodes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Outcome {
    /// MoveIt's value (1 SUCCESS, -1 PLANNING_FAILED, ...; see [`crate::outcome`]).
    pub code: i32,
    /// The name.
    pub name: String,
    /// What happened.
    pub message: String,
}

/// The answer to `POST /v1/plan`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanResponse {
    /// SUCCESS or why not.
    pub outcome: Outcome,
    /// The trajectory (on success).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trajectory: Option<JointTrajectory>,
    /// `retrieved`, `refined`, `repaired` or `planned` (on success).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub provenance: Option<String>,
    /// The stored entry used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub entry: Option<i64>,
    /// The trajectory's ordinal in the entry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ordinal: Option<u32>,
    /// Its similarity S (Eq. 5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub similarity: Option<f64>,
    /// Whether the trajectory was checked against the request's scene.
    pub checked: bool,
    /// The grasp pose the trajectory ends at (on success).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reached_pose: Option<Pose>,
    /// How far that is from the requested goal (on success).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_error: Option<GoalError>,
    /// Length of the approach into the grasp (metres; mode `verified`): the desired distance, or
    /// less when that was blocked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub approach_distance: Option<f64>,
    /// With `possible_grasps`: the index of the grasp served, in the request's list.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grasp_index: Option<u32>,
    /// Its `id`, if it had one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grasp_id: Option<String>,
    /// Modes `swept` and `verified`, a stored trajectory: how many of its swept voxels meet the
    /// request's occupied voxels (0: its swept volume is clear of the map).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub swept_overlap: Option<u32>,
    /// The retrieval engine's diagnostics: mode, candidate counts per stage, per-stage times
    /// (seconds), rejected candidates.
    pub diagnostics: serde_json::Value,
}

/// One trajectory of an uploaded entry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryUpload {
    /// The goal hand pose it ends on.
    pub goal: Pose,
    /// The timed trajectory.
    pub trajectory: JointTrajectory,
}

/// One uploaded entry: its scene (the goal object excluded) and its trajectories.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EntryUpload {
    /// The arrangement.
    pub scene: Scene,
    /// At least one trajectory.
    pub trajectories: Vec<TrajectoryUpload>,
}

/// `POST /v1/action-data`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UploadRequest {
    /// The entries.
    pub entries: Vec<EntryUpload>,
    /// The same key again returns the first result and stores nothing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub idempotency_key: Option<String>,
}

/// The answer to an upload, sent after the commit.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UploadResponse {
    /// Store sequence numbers, one per entry (a duplicate gets the existing one).
    pub ids: Vec<i64>,
    /// Entries stored now.
    pub new_entries: u32,
    /// Entries whose content was already stored.
    pub duplicates: u32,
    /// The idempotency key had been used: nothing was stored; this is the first result.
    pub replayed: bool,
}

/// `POST /v1/scenes`: a scene for the ingest service to plan.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SubmitSceneRequest {
    /// The scene as the scenario describes it (what `aad-scene random` writes).
    pub scene: serde_json::Value,
    /// The same key again returns the first job.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub idempotency_key: Option<String>,
}

/// A planning job (`POST /v1/scenes`, `GET /v1/jobs/{id}`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    /// Its id.
    pub id: i64,
    /// `queued`, `running`, `done` or `failed`.
    pub state: String,
    /// The entry it produced.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub entry: Option<i64>,
    /// Why it failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// `POST /v1/feedback`: how executing a returned trajectory went.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeedbackRequest {
    /// The entry of the answer.
    pub entry: i64,
    /// The trajectory's ordinal in it.
    pub ordinal: u32,
    /// `success`, `collision`, `grasp_failed` or `aborted`.
    pub outcome: String,
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
}

/// The trajectory's record after the report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeedbackResponse {
    /// Success reports.
    pub successes: u64,
    /// Other reports.
    pub failures: u64,
    /// Whether it is still served.
    pub served: bool,
}

/// The body of every error response: `{"error": {"code", "field", "message"}}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ErrorBody {
    /// The error.
    pub error: ErrorDetail,
}

/// One error.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ErrorDetail {
    /// The code's name (see [`crate::ErrorCode`]).
    pub code: String,
    /// The offending field (a JSON path such as `goal.orientation`), if one is to blame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
    /// What is wrong, lowercase.
    pub message: String,
    /// The server's id of the request (`x-request-id`), on errors that are the server's fault,
    /// to find it in the server's log.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub request_id: Option<String>,
}
