//! Table scenes and the paper's voxel vocabulary (Sections IV-A, V-A, V-B, V-D): binary
//! objects-arrangement maps on a voxel grid above the table ([`grid`]), exact voxelization of
//! primitives, point clouds and index lists ([`rasterize`], [`grid::VoxelMap`]), the Gaussian
//! smoothing of Eq. 1 and the similarity of Eq. 5 ([`smooth`]), compact versioned storage
//! ([`codec`]) and the tiles that define classes ([`tiles`]).
//!
//! The experiment's numbers come from one scenario file ([`scenario`]); [`scene`] holds a table
//! scene (the goal mug and the obstacles on the table top), seeded random scenes for the paper's
//! two conditions, and the conversions to solids, voxel maps, the robot's collision environment and
//! grasp poses.
//!
//! [`swept`] computes the voxels a robot sweeps along a path (precomputed per stored trajectory).
//!
//! **Architecture Invariant:** synchronous; the only I/O is reading the scenario file. Arrangement
//! maps never depend on the robot's pose.

pub mod codec;
pub mod error;
pub mod grid;
pub mod hand;
pub mod rasterize;
pub mod scenario;
pub mod scene;
pub mod smooth;
pub mod swept;
pub mod tiles;

pub use error::{Result, SceneError};
pub use grid::{GridSpec, VoxelMap};
pub use hand::Hand;
pub use rasterize::{Solid, rasterize};
pub use scenario::Scenario;
pub use scene::{GOAL_PREFIX, GraspCandidate, Placed, Scene, random_scene};
pub use smooth::{Kernel, MapArena, SmoothedMap, SparseMap, similarity, smooth};
pub use swept::swept_map;
pub use tiles::{TileId, Tiling};
