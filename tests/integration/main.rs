//! The single integration-test binary of the workspace (one binary links once; see ripgrep).
//! Each module tests one area end to end on real assets.

#![allow(clippy::unwrap_used)]

mod bad_input;
mod collision;
mod evaluation;
mod fuzz;
mod goals;
mod grasping;
mod hardening;
mod kinematics;
mod meshes;
mod planning;
mod reference;
mod reference_goals;
mod retrieval;
mod robot_state;
mod scenes;
mod server;
mod start_states;
mod voxel;
