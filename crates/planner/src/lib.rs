//! Joint-space motion planning for a planning group: RRT-Connect (Kuffner & LaValle 2000) over the
//! robot crate's collision checks, then path shortcutting.
//!
//! Synchronous, no global state: every call takes its own seed, an iteration bound and a deadline.
//! Every edge of a returned path has been validated with `check_motion` at the configured
//! Cartesian resolution, and the final path is validated again after shortcutting.

pub mod rrt;
pub mod shortcut;

pub use rrt::{PlanError, PlanOptions, PlanStats, Planned, rrt_connect};
pub use shortcut::shortcut;
