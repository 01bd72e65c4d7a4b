//! The Accumulated Action Data store: one SQLite file with the entries (goal tile, compressed
//! arrangement map, content hash, source, time, sequence number) and their trajectories (goal hand
//! pose, joint names, compressed waypoints, swept voxels), the ingest job queue and execution
//! feedback. The schema lives in the top-level `migrations/` directory.
//!
//! **Architecture Invariant:** this is the only crate that speaks SQL. It is blocking by design;
//! async callers use a thread pool. It validates what it writes (the rows' own consistency: blobs
//! decode, counts match, numbers are finite) and writes batches atomically; it does not know the
//! robot — joint limits are the caller's check.

pub mod codec;
pub mod error;
pub mod export;
pub mod migrate;
pub mod store;
pub mod types;

pub use error::{Result, StoreError};
pub use export::{ImportReport, export, import};
pub use store::{Store, now_ms};
pub use types::{
    GoalPose, Inserted, Job, JobState, NewEntry, Outcome, Source, SourceKind, Stats, StoredEntry,
    TrajectoryRecord,
};
