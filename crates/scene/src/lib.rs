//! Table scenes and the paper's voxel vocabulary (Sections IV-A, V-A, V-B, V-D): binary
//! objects-arrangement maps on a voxel grid above the table ([`grid`]), exact voxelization of
//! primitives, point clouds and index lists ([`rasterize`], [`grid::VoxelMap`]), the Gaussian
//! smoothing of Eq. 1 and the similarity of Eq. 5 ([`smooth`]), compact versioned storage
//! ([`codec`]) and the tiles that define classes ([`tiles`]).
//!
//! **Architecture Invariant:** synchronous and free of I/O; maps never depend on the robot's pose.

pub mod codec;
pub mod error;
pub mod grid;
pub mod rasterize;
pub mod smooth;
pub mod tiles;

pub use error::{Result, SceneError};
pub use grid::{GridSpec, VoxelMap};
pub use rasterize::{Solid, rasterize};
pub use smooth::{Kernel, MapArena, SmoothedMap, SparseMap, similarity, smooth};
pub use tiles::{TileId, Tiling};
