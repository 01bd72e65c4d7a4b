//! Plan outcomes in the style of `moveit_msgs/MoveItErrorCodes`: MoveIt's numeric values, our
//! names where a value covers several causes.

use crate::rest::Outcome;

/// A trajectory was returned.
pub const SUCCESS: (i32, &str) = (1, "SUCCESS");
/// Modes `paper` and `swept`: no stored candidate passed tile, k-NN and the pose filter, or (mode
/// `swept` with a bound on the swept overlap) none was within the bound (MoveIt's PLANNING_FAILED
/// value).
pub const NO_USABLE_SAMPLE: (i32, &str) = (-1, "NO_USABLE_SAMPLE");
/// Nothing stored was usable and planning found no path or approach.
pub const PLANNING_FAILED: (i32, &str) = (-1, "PLANNING_FAILED");
/// The deadline passed before an answer.
pub const TIMED_OUT: (i32, &str) = (-6, "TIMED_OUT");
/// The start state collides.
pub const START_STATE_IN_COLLISION: (i32, &str) = (-10, "START_STATE_IN_COLLISION");
/// The goal pose has no collision-free IK solution.
pub const NO_IK_SOLUTION: (i32, &str) = (-31, "NO_IK_SOLUTION");
/// A joint-space goal collides (or is within the transit margin of an obstacle).
pub const GOAL_IN_COLLISION: (i32, &str) = (-12, "GOAL_IN_COLLISION");

/// An outcome from one of the constants and a message.
pub fn outcome((code, name): (i32, &str), message: impl Into<String>) -> Outcome {
    Outcome {
        code,
        name: name.into(),
        message: message.into(),
    }
}
