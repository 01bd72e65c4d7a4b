//! The error type of the scene crate.

/// What can go wrong with scenes and voxel maps; messages name the field or item.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// A number is NaN or infinite.
    #[error("{field}: value must be finite, got {value}")]
    NonFinite {
        /// The field.
        field: String,
        /// The value.
        value: f64,
    },
    /// A grid description is unusable.
    #[error("invalid voxel grid: {0}")]
    Grid(String),
    /// A voxel index lies outside the grid.
    #[error("{field}: voxel index {index:?} is outside the grid {dims:?}")]
    OutOfGrid {
        /// The field.
        field: String,
        /// The index.
        index: [i64; 3],
        /// The grid dimensions.
        dims: [u16; 3],
    },
    /// A stored map blob cannot be decoded.
    #[error("invalid map blob: {0}")]
    Codec(String),
    /// Two maps or a map and a kernel do not share a grid.
    #[error("grid mismatch: {0}")]
    GridMismatch(String),
    /// The scenario file is unusable.
    #[error("invalid scenario: {0}")]
    Scenario(String),
    /// A scene does not fit the scenario (unknown object, off the table, overlapping...).
    #[error("invalid scene: {0}")]
    Scene(String),
    /// An argument is out of range.
    #[error("{field}: {message}")]
    OutOfRange {
        /// The argument.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// An error from the robot model (shapes, poses).
    #[error(transparent)]
    Robot(#[from] robot::RobotError),
}

/// Shorthand for results of this crate.
pub type Result<T, E = SceneError> = std::result::Result<T, E>;
