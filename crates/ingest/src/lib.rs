//! The ingest side of the planning server (paper Section IV-B): for a table scene, the goal hand
//! poses that grasp the mug and a collision-free trajectory to each reachable one — the entries of
//! the Accumulated Action Data.
//!
//! [`plan_scene`] glues the scene crate (objects, grasp candidates, the robot's environment) to
//! the planner crate (IK, pre-grasp approach, RRT-Connect, shortcutting, timing). The binary
//! `aad-ingest` plans single scenes, reports planning statistics over many, fills a database
//! ([`generate`]), plans the scenes robots upload ([`worker`]), and exports, imports and backs up
//! databases.

pub mod entry;
pub mod generate;
pub mod index;
pub mod plan;
pub mod stats;
pub mod worker;

pub use entry::entry_from_plan;
pub use generate::{GenerateSpec, Progress, generate};
pub use plan::{GraspResult, IngestError, ScenePlan, plan_scene, target_seed};
