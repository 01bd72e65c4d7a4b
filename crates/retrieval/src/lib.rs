//! The retrieval engine (paper Sections III and V): answer a scene and a goal hand pose with a
//! stored trajectory, without planning.
//!
//! [`Index`] holds the Action Data in memory, grouped by goal tile (the paper's classes): per tile
//! a k-d tree (kiddo) over the distinct goal hand positions, and every arrangement map as runs in
//! one arena so that Eq. 5 costs two lookups per run. [`Index::query`] in mode `paper` is the
//! paper's pipeline exactly: smoothing (Eq. 1), class by goal tile, k-NN on the goal hand
//! position, the pose filter (Eq. 2–4), the similarity S (Eq. 5), the best candidate's trajectory
//! — with the candidate counts and the time of every stage. Mode `swept` ranks candidates whose
//! swept volume is free of the current scene first (the paper's proposed fix).
//!
//! **Architecture Invariant:** synchronous and free of I/O: the index is built from
//! `store::StoredEntry`-shaped data handed in by the caller, never from SQL.

pub mod grasps;
pub mod index;
pub mod joints;
pub mod pose;
pub mod verify;

pub use grasps::{GraspAnswer, GraspChoice, GraspTry};
pub use index::{
    Answer, Diagnostics, Index, IndexEntry, IndexTrajectory, Mode, NoUsableSample, QueryOptions,
    RetrievalError, Stage,
};
pub use pose::{PoseFilter, pose_filter_accepts};
pub use verify::{
    Engine, Failure, Plan, PlanDiagnostics, Provenance, Rejection, Request, StartHandling,
    VerifyOptions,
};

/// Serialises a duration as seconds (a float), as every time on the wire is.
pub fn seconds<S: serde::Serializer>(d: &std::time::Duration, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(d.as_secs_f64())
}
