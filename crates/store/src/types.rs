//! The typed rows of the store: what goes in ([`NewEntry`]) and what comes out ([`StoredEntry`]).

use serde::{Deserialize, Serialize};

use crate::error::{Result, invalid};

/// Who produced an entry.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Source {
    /// `generator` (the ingest service) or `robot` (an upload).
    pub kind: SourceKind,
    /// Which generator run or which robot.
    pub id: String,
    /// The paper's condition of a generated scene.
    pub condition: Option<String>,
    /// The seed of a generated scene.
    pub seed: Option<u64>,
}

/// The two kinds of producers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SourceKind {
    /// The ingest service.
    Generator,
    /// A robot of the fleet.
    Robot,
}

impl SourceKind {
    pub(crate) fn as_str(self) -> &'static str {
        match self {
            SourceKind::Generator => "generator",
            SourceKind::Robot => "robot",
        }
    }

    pub(crate) fn parse(s: &str) -> Option<Self> {
        match s {
            "generator" => Some(SourceKind::Generator),
            "robot" => Some(SourceKind::Robot),
            _ => None,
        }
    }
}

/// A goal hand pose: position (m) and unit quaternion `[x, y, z, w]`, robot root frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GoalPose {
    /// Position.
    pub position: [f64; 3],
    /// Orientation.
    pub orientation: [f64; 4],
}

/// One trajectory of an entry, as it is stored and loaded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryRecord {
    /// The goal hand pose the trajectory ends on.
    pub goal: GoalPose,
    /// Joint names, in the order of the waypoint values.
    pub joint_names: Vec<String>,
    /// The path: start, ..., goal configuration. Timing is recomputed from the robot's limits.
    pub waypoints: Vec<Vec<f64>>,
    /// Voxels swept by the robot along the path (voxel codec blob).
    pub swept: Vec<u8>,
    /// Duration of the timed trajectory, seconds.
    pub duration_s: f64,
}

/// A scene's entry, ready to be stored.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NewEntry {
    /// The goal's tile (the paper's class).
    pub tile: [u16; 2],
    /// The arrangement map, goal excluded (voxel codec blob).
    pub map: Vec<u8>,
    /// Who made it.
    pub source: Source,
    /// The scene (JSON), when known.
    pub scene: Option<String>,
    /// At least one trajectory.
    pub trajectories: Vec<TrajectoryRecord>,
}

fn finite(field: impl Fn() -> String, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(field(), format!("value must be finite, got {v}")))
    }
}

impl TrajectoryRecord {
    /// Checks the trajectory's own consistency: joint names present and distinct, every waypoint
    /// of that many finite values, at least two waypoints, a finite unit-quaternion goal, a
    /// decodable swept-voxel map and a finite non-negative duration. (Limits and joint names
    /// against the robot are the caller's check: the store does not know the robot.)
    pub fn validate(&self, field: &str) -> Result<()> {
        let n = self.joint_names.len();
        if n == 0 || n > 255 {
            return Err(invalid(
                format!("{field}.joint_names"),
                format!("expected 1..=255 joint names, got {n}"),
            ));
        }
        for (i, a) in self.joint_names.iter().enumerate() {
            if a.is_empty() || self.joint_names[..i].contains(a) {
                return Err(invalid(
                    format!("{field}.joint_names[{i}]"),
                    format!("empty or repeated joint name `{a}`"),
                ));
            }
        }
        if self.waypoints.len() < 2 {
            return Err(invalid(
                format!("{field}.waypoints"),
                format!(
                    "a path needs at least 2 waypoints, got {}",
                    self.waypoints.len()
                ),
            ));
        }
        for (i, w) in self.waypoints.iter().enumerate() {
            if w.len() != n {
                return Err(invalid(
                    format!("{field}.waypoints[{i}]"),
                    format!(
                        "expected {n} joint values (one per joint name), got {}",
                        w.len()
                    ),
                ));
            }
            for (k, v) in w.iter().enumerate() {
                finite(|| format!("{field}.waypoints[{i}][{k}]"), *v)?;
            }
        }
        for (k, v) in self.goal.position.iter().enumerate() {
            finite(|| format!("{field}.goal.position[{k}]"), *v)?;
        }
        for (k, v) in self.goal.orientation.iter().enumerate() {
            finite(|| format!("{field}.goal.orientation[{k}]"), *v)?;
        }
        let norm = self
            .goal
            .orientation
            .iter()
            .map(|v| v * v)
            .sum::<f64>()
            .sqrt();
        if (norm - 1.0).abs() > 1e-3 {
            return Err(invalid(
                format!("{field}.goal.orientation"),
                format!("quaternion must have unit norm (within 1e-3), norm is {norm}"),
            ));
        }
        finite(|| format!("{field}.duration_s"), self.duration_s)?;
        if self.duration_s < 0.0 {
            return Err(invalid(
                format!("{field}.duration_s"),
                "must not be negative",
            ));
        }
        scene::codec::decode(&self.swept)
            .map_err(|e| invalid(format!("{field}.swept"), e.to_string()))?;
        Ok(())
    }
}

impl NewEntry {
    /// Checks the entry before any write: a decodable map, a source id, at least one valid
    /// trajectory, all with the same joint names.
    pub fn validate(&self, field: &str) -> Result<()> {
        scene::codec::decode(&self.map)
            .map_err(|e| invalid(format!("{field}.map"), e.to_string()))?;
        if self.source.id.is_empty() {
            return Err(invalid(format!("{field}.source.id"), "must not be empty"));
        }
        if self.trajectories.is_empty() {
            return Err(invalid(
                format!("{field}.trajectories"),
                "an entry needs at least one trajectory",
            ));
        }
        for (i, t) in self.trajectories.iter().enumerate() {
            t.validate(&format!("{field}.trajectories[{i}]"))?;
            if t.joint_names != self.trajectories[0].joint_names {
                return Err(invalid(
                    format!("{field}.trajectories[{i}].joint_names"),
                    "every trajectory of an entry has the same joints",
                ));
            }
        }
        Ok(())
    }

    /// The content hash (SHA-256) that makes an entry unique: the map blob, then per trajectory
    /// the goal pose, joint names and waypoint values (raw bits, so compression settings do not
    /// matter). The source and the time are not part of the content.
    pub fn content_hash(&self) -> [u8; 32] {
        use sha2::{Digest, Sha256};
        let mut h = Sha256::new();
        h.update(b"aad-entry-v1");
        h.update((self.map.len() as u64).to_le_bytes());
        h.update(&self.map);
        h.update((self.trajectories.len() as u64).to_le_bytes());
        for t in &self.trajectories {
            for v in t.goal.position.iter().chain(&t.goal.orientation) {
                h.update(v.to_bits().to_le_bytes());
            }
            h.update((t.joint_names.len() as u64).to_le_bytes());
            for n in &t.joint_names {
                h.update((n.len() as u64).to_le_bytes());
                h.update(n.as_bytes());
            }
            h.update((t.waypoints.len() as u64).to_le_bytes());
            for v in t.waypoints.iter().flatten() {
                h.update(v.to_bits().to_le_bytes());
            }
        }
        h.finalize().into()
    }
}

/// A stored entry, as the retrieval index loads it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StoredEntry {
    /// Sequence number (monotonic, never reused).
    pub id: i64,
    /// Content hash.
    pub content_hash: [u8; 32],
    /// Goal tile.
    pub tile: [u16; 2],
    /// Arrangement map (voxel codec blob).
    pub map: Vec<u8>,
    /// Producer.
    pub source: Source,
    /// Scene JSON, when known.
    pub scene: Option<String>,
    /// Creation time, Unix milliseconds.
    pub created_at_ms: i64,
    /// Trajectories; a trajectory's index here is its ordinal (feedback refers to it).
    pub trajectories: Vec<TrajectoryRecord>,
}

/// What an insert did with one entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Inserted {
    /// The entry's id (the existing one for a duplicate).
    pub id: i64,
    /// Whether the same content was already stored.
    pub duplicate: bool,
}

/// State of an ingest job.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JobState {
    /// Waiting for a worker.
    Queued,
    /// Claimed by a worker.
    Running,
    /// Planned and stored (or planned without any trajectory; see `reason`).
    Done,
    /// Could not be planned; `reason` says why.
    Failed,
}

impl JobState {
    pub(crate) fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "queued" => JobState::Queued,
            "running" => JobState::Running,
            "done" => JobState::Done,
            "failed" => JobState::Failed,
            _ => return None,
        })
    }
}

/// An ingest job.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    /// Job id.
    pub id: i64,
    /// The scene to plan (JSON).
    pub scene: String,
    /// Who submitted it.
    pub submitted_by: String,
    /// State.
    pub state: JobState,
    /// Why it failed, if it did.
    pub reason: Option<String>,
    /// The entry it produced.
    pub entry_id: Option<i64>,
    /// Submission time, Unix ms.
    pub created_at_ms: i64,
    /// Last change, Unix ms.
    pub updated_at_ms: i64,
}

/// How executing a served trajectory went.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Reached the grasp.
    Success,
    /// Hit something.
    Collision,
    /// Reached the pose but the grasp failed.
    GraspFailed,
    /// Stopped before the end.
    Aborted,
}

impl Outcome {
    pub(crate) fn as_str(self) -> &'static str {
        match self {
            Outcome::Success => "success",
            Outcome::Collision => "collision",
            Outcome::GraspFailed => "grasp_failed",
            Outcome::Aborted => "aborted",
        }
    }
}

/// Operator statistics.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Stats {
    /// Entries.
    pub entries: u64,
    /// Trajectories.
    pub trajectories: u64,
    /// Entries per goal tile, `(ix, iy, count)`, in tile order.
    pub entries_per_tile: Vec<(u16, u16, u64)>,
    /// Highest sequence number (0 when empty).
    pub last_sequence: i64,
    /// Jobs per state.
    pub jobs_queued: u64,
    /// Jobs being planned.
    pub jobs_running: u64,
    /// Jobs done.
    pub jobs_done: u64,
    /// Jobs failed.
    pub jobs_failed: u64,
    /// Feedback reports per outcome, `(outcome, count)`.
    pub feedback: Vec<(String, u64)>,
    /// Database size in bytes (pages × page size).
    pub database_bytes: u64,
}
