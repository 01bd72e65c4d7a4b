//! The error type of the robot crate.
//!
//! Every message names the field or item that is wrong, in lowercase, so that a server can pass it
//! to a client unchanged.

use std::path::PathBuf;

/// Everything that can go wrong while loading a robot or answering a query about it.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    /// A file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The URDF text is not a valid URDF document.
    #[error("invalid urdf: {0}")]
    Urdf(String),
    /// The robot configuration file (robot.toml) or allowed-collision file is malformed.
    #[error("invalid robot configuration {path}: {message}")]
    Config {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The model is structurally unusable (a cycle, two roots, an unknown parent...).
    #[error("invalid robot model: {0}")]
    Model(String),
    /// A joint that a group or pose names does not exist in the URDF.
    #[error("unknown joint `{0}`")]
    UnknownJoint(String),
    /// A link that a group or file names does not exist in the URDF.
    #[error("unknown link `{0}`")]
    UnknownLink(String),
    /// A joint type the kinematics does not support (floating, planar).
    #[error("joint `{joint}` has unsupported type {kind}")]
    UnsupportedJoint {
        /// The joint.
        joint: String,
        /// Its URDF type.
        kind: String,
    },
    /// A joint vector has the wrong number of values.
    #[error("{field}: expected {expected} joint values, got {got}")]
    WrongJointCount {
        /// The field that carried the vector.
        field: String,
        /// How many the group has.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// A number is NaN or infinite.
    #[error("{field}: value must be finite, got {value}")]
    NonFinite {
        /// The field.
        field: String,
        /// The value.
        value: f64,
    },
    /// A joint value is outside the joint's position limits.
    #[error("{field}: joint `{joint}` value {value} is outside its limits [{lower}, {upper}]")]
    OutOfLimits {
        /// The field.
        field: String,
        /// The joint.
        joint: String,
        /// The value.
        value: f64,
        /// The lower limit.
        lower: f64,
        /// The upper limit.
        upper: f64,
    },
    /// A quaternion is not of unit length.
    #[error("{field}: quaternion must have unit norm (within 1e-3), norm is {norm}")]
    NonUnitQuaternion {
        /// The field.
        field: String,
        /// Its norm.
        norm: f64,
    },
    /// A shape has a dimension that is not positive or not finite, or the wrong number of them.
    #[error("{field}: {message}")]
    InvalidShape {
        /// The field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A link uses mesh collision geometry that was not loaded (load the model with
    /// `RobotModel::load_meshes` / `Robot::load_with_meshes`).
    #[error(
        "link `{0}` has mesh collision geometry that was not loaded (load the robot with its meshes)"
    )]
    MeshCollision(String),
    /// A mesh file cannot be found, read or used.
    #[error("mesh {file}: {message}")]
    Mesh {
        /// The file (or URDF filename).
        file: String,
        /// What is wrong.
        message: String,
    },
    /// An input value is not acceptable (an unknown joint, a group joint where none may be).
    #[error("{field}: {message}")]
    InvalidValue {
        /// The field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A trajectory breaks a rule of [`crate::trajectory`] (order, timing, limits).
    #[error("{field}: {message}")]
    InvalidTrajectory {
        /// The field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The fixed pose puts two links in collision that can never move apart.
    #[error(
        "the fixed pose is in self-collision between `{0}` and `{1}`, and no group joint can separate them"
    )]
    FixedPoseInCollision(String, String),
}

impl RobotError {
    /// The input field an error names (`joints[2]`, `trajectory.points[3].positions`), if it is
    /// about one.
    pub fn field(&self) -> Option<&str> {
        match self {
            RobotError::WrongJointCount { field, .. }
            | RobotError::NonFinite { field, .. }
            | RobotError::OutOfLimits { field, .. }
            | RobotError::NonUnitQuaternion { field, .. }
            | RobotError::InvalidShape { field, .. }
            | RobotError::InvalidValue { field, .. }
            | RobotError::InvalidTrajectory { field, .. } => Some(field),
            _ => None,
        }
    }
}

/// Shorthand for results of this crate.
pub type Result<T, E = RobotError> = std::result::Result<T, E>;
