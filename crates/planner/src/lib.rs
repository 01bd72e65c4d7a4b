//! Joint-space motion planning for a planning group: RRT-Connect (Kuffner & LaValle 2000) over the
//! robot crate's collision checks, path shortcutting, time parameterization, and grasp planning
//! (IK of a grasp pose, a straight pre-grasp approach, the transit to it, the timed trajectory).
//!
//! Synchronous, no global state: every call takes its own seed, an iteration bound and a deadline.
//! Every edge of a returned path has been validated with `check_motion` at the configured
//! Cartesian resolution, and the final path is validated again after shortcutting.
//!
//! **Architecture Invariant:** nothing here knows about scenes, voxels or storage: inputs are a
//! robot, an [`robot::Environment`] and poses; outputs are paths and [`robot::Trajectory`]s.

pub mod escape;
pub mod goal;
pub mod grasp;
pub mod rrt;
pub mod shortcut;
pub mod timing;

pub use escape::{Escape, EscapeOptions, StartFix, fix_start};
pub use goal::{Approach, GoalTolerance, GraspGoal, PoseError};
pub use grasp::{
    GraspAttempt, GraspFailure, GraspOptions, GraspPlan, GraspPlanner, GraspPlannerError,
    GraspStats, SELF_RESOLUTION,
};
pub use rrt::{PlanError, PlanOptions, PlanStats, Planned, rrt_connect, rrt_connect_any};
pub use shortcut::{Shortened, shortcut};
pub use timing::{TimingError, TimingOptions, time_parameterize};
