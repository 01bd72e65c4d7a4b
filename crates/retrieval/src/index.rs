//! [`Index`]: the Action Data in memory, and the paper's query pipeline over it.
//!
//! Layout: entries are numbered densely as they are inserted; each keeps its arrangement map in
//! one [`MapArena`] (runs of occupied voxels). Trajectories are grouped by the goal tile of their
//! goal hand position (map frame); per tile the *distinct* goal positions sit in a kiddo k-d tree
//! (identical positions — every entry of the paper's condition 1 — share one point, which also
//! keeps kiddo's buckets from overflowing), each point listing its trajectories.
//!
//! # Performance
//! A `paper` query costs one smoothing (~7 µs), one k-NN in one tile, `k` pose tests and one Eq. 5
//! per surviving candidate (runs and prefix sums). See `docs/PERFORMANCE.md`.

use std::collections::HashMap;
use std::time::{Duration, Instant};

use kiddo::{KdTree, SquaredEuclidean};
use robot::Iso;
use scene::{GridSpec, Kernel, MapArena, TileId, Tiling, VoxelMap, smooth};
use serde::Serialize;

use crate::pose::{PoseFilter, pose_filter_accepts};

/// Why the index refused something.
#[derive(Debug, thiserror::Error)]
pub enum RetrievalError {
    /// An entry or a query does not fit the index (grid, joint count, non-finite pose...).
    #[error("{field}: {message}")]
    Invalid {
        /// The field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// Bad robot-side input: a joint state, an obstacle (the robot's error names the field).
    #[error(transparent)]
    Robot(#[from] robot::RobotError),
    /// The engine's own output failed its check (a bug); nothing was returned.
    #[error("internal error: {0}")]
    Internal(String),
}

fn invalid(field: impl Into<String>, message: impl Into<String>) -> RetrievalError {
    RetrievalError::Invalid {
        field: field.into(),
        message: message.into(),
    }
}

/// One trajectory as the index receives it.
#[derive(Clone, Debug)]
pub struct IndexTrajectory {
    /// The goal hand pose (robot root frame).
    pub goal: Iso,
    /// The path's waypoints.
    pub waypoints: Vec<Vec<f64>>,
    /// The voxels the robot sweeps along the path (for the `swept` mode).
    pub swept: VoxelMap,
}

struct StoredTrajectory {
    goal: Iso,
    /// The waypoints' values: `waypoint_values[start..start + count * joints]`.
    waypoints: (u32, u16),
    /// The swept map's nonzero words: `swept_words[start..start + len]`.
    swept: (u32, u16),
}

/// One entry as the index receives it (decoded from the store by the caller).
#[derive(Clone, Debug)]
pub struct IndexEntry {
    /// The store's sequence number.
    pub id: i64,
    /// The arrangement map (goal excluded).
    pub map: VoxelMap,
    /// Its trajectories (index = ordinal).
    pub trajectories: Vec<IndexTrajectory>,
}

struct Stored {
    id: i64,
    map: usize,
    trajectories: Vec<StoredTrajectory>,
}

#[derive(Default)]
struct Tile {
    tree: KdTree<f64, 3>,
    /// Per k-d tree point: the trajectories `(entry, ordinal)` whose goal is there.
    points: Vec<Vec<(u32, u16)>>,
    by_position: HashMap<[u64; 3], u64>,
}

/// How candidates that passed the pose filter are ranked.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The paper: highest S (Eq. 5).
    Paper,
    /// Trajectory-aware (the paper's own proposed fix, Section VI-C): fewest swept voxels that
    /// meet the current scene's occupied voxels (dilated by `swept_margin`) first — a free swept
    /// volume beats any other — then highest S.
    Swept,
    #[default]
    /// The default. Ranked like `swept`; then the best candidates are checked exactly against the current
    /// scene, and repaired or planned when none is free (see [`crate::verify`]; the index alone
    /// only ranks).
    Verified,
}

impl Mode {
    /// The mode's name on the wire.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Paper => "paper",
            Mode::Swept => "swept",
            Mode::Verified => "verified",
        }
    }
}

impl std::str::FromStr for Mode {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "paper" => Ok(Mode::Paper),
            "swept" => Ok(Mode::Swept),
            "verified" => Ok(Mode::Verified),
            other => Err(format!(
                "unknown mode `{other}` (expected paper, swept or verified)"
            )),
        }
    }
}

/// Options of a query.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct QueryOptions {
    /// How to rank the candidates.
    pub mode: Mode,
    /// `k` of the k-NN step (the paper's first extraction step).
    pub k: usize,
    /// The pose filter (Eq. 2–4).
    pub pose: PoseFilter,
    /// The request's goal tolerances: a stored goal within them passes the pose filter too
    /// (default exact: the paper's filter alone).
    #[serde(skip)]
    pub tolerance: planner::GoalTolerance,
    /// `swept` mode: dilate the current map by this many voxels before meeting swept volumes.
    pub swept_margin: usize,
    /// `swept` mode: answer "no usable sample" ([`Stage::Swept`]) rather than a trajectory
    /// whose swept voxels meet more than this many of the map's occupied voxels. `None` (the
    /// default): the candidate with the fewest, however many (a trajectory is always returned
    /// when one passed the pose filter). Measured trade-off: `docs/EVALUATION.md`, "The held-out
    /// test of `paper` and `swept`".
    pub max_swept_overlap: Option<usize>,
}

impl Default for QueryOptions {
    fn default() -> Self {
        QueryOptions {
            mode: Mode::default(),
            k: 64,
            pose: PoseFilter::default(),
            tolerance: planner::GoalTolerance::default(),
            swept_margin: 0,
            max_swept_overlap: None,
        }
    }
}

/// The stages of the pipeline, for counts, times and "which stage emptied the set".
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// The goal hand position's tile (class).
    Tile,
    /// k-NN on goal hand positions within the tile.
    Knn,
    /// The pose filter.
    PoseFilter,
    /// `swept` mode's bound on the swept overlap ([`QueryOptions::max_swept_overlap`]).
    Swept,
}

/// Per-stage candidate counts and times of one query.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Diagnostics {
    /// The tile of the goal, `[ix, iy]`, if it is on the tiled table.
    pub tile: Option<[u16; 2]>,
    /// Trajectories in that tile.
    pub in_tile: usize,
    /// Trajectories after k-NN.
    pub after_knn: usize,
    /// Trajectories after the pose filter (the paper's Reconstructed Action Data); withdrawn
    /// trajectories are not counted.
    pub after_pose_filter: usize,
    /// Smoothing the current map (Eq. 1).
    #[serde(serialize_with = "crate::seconds")]
    pub smooth_time: Duration,
    /// Tile, k-NN and pose filter.
    #[serde(serialize_with = "crate::seconds")]
    pub select_time: Duration,
    /// Eq. 5 (and swept overlaps) over the candidates and the choice of the best.
    #[serde(serialize_with = "crate::seconds")]
    pub score_time: Duration,
    /// `swept` mode: candidates whose swept volume is free of the (dilated) current map.
    pub swept_free: Option<usize>,
    /// `swept` mode: the fewest occupied voxels any candidate's swept volume meets (before a
    /// bound on it, [`QueryOptions::max_swept_overlap`], drops any).
    pub swept_fewest: Option<usize>,
}

/// A retrieved trajectory.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Answer {
    /// The store's entry id.
    pub entry: i64,
    /// The trajectory's ordinal in the entry.
    pub ordinal: u16,
    /// Its similarity S (Eq. 5).
    pub similarity: f64,
    /// `swept` mode: its swept voxels that meet the (dilated) current map (0: free).
    pub swept_overlap: Option<usize>,
    /// Its stored goal hand pose.
    pub goal: robot::Pose,
    /// Its waypoints.
    pub waypoints: Vec<Vec<f64>>,
}

/// "No usable sample" (the paper's failure class), and which stage emptied the candidate set.
#[derive(Clone, Debug, PartialEq, Serialize, thiserror::Error)]
#[error("no usable sample: no candidate left after the {stage:?} stage")]
pub struct NoUsableSample {
    /// The stage after which nothing was left.
    pub stage: Stage,
}

/// The in-memory index.
pub struct Index {
    grid: GridSpec,
    tiling: Tiling,
    kernel: Kernel,
    /// Robot root (WAIST) → map (TABLE) frame.
    to_map: Iso,
    joints: usize,
    arena: MapArena,
    swept_index: Vec<u16>,
    swept_words: Vec<u64>,
    waypoint_values: Vec<f64>,
    entries: Vec<Stored>,
    tiles: HashMap<TileId, Tile>,
    trajectories: usize,
    last_id: i64,
    /// Trajectories withdrawn from serving (feedback says they keep failing): `(entry, ordinal)`.
    withdrawn: std::collections::HashSet<(u32, u16)>,
}

impl std::fmt::Debug for Index {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Index")
            .field("entries", &self.entries.len())
            .field("trajectories", &self.trajectories)
            .field("tiles", &self.tiles.len())
            .finish()
    }
}

impl Index {
    /// An empty index for maps on `grid`, classes from `tiling`, smoothing with `kernel`,
    /// trajectories of `joints` joints, and the table (map frame) at `table_pose` in the robot's
    /// root frame.
    pub fn new(
        grid: GridSpec,
        tiling: Tiling,
        kernel: Kernel,
        table_pose: Iso,
        joints: usize,
    ) -> Self {
        Index {
            grid,
            tiling,
            kernel,
            to_map: table_pose.inverse(),
            joints,
            arena: MapArena::new(),
            swept_index: Vec::new(),
            swept_words: Vec::new(),
            waypoint_values: Vec::new(),
            entries: Vec::new(),
            tiles: HashMap::new(),
            trajectories: 0,
            last_id: 0,
            withdrawn: std::collections::HashSet::new(),
        }
    }

    /// Stops serving trajectory `ordinal` of entry `id` (robots report that it keeps failing).
    /// Returns whether it is indexed.
    pub fn withdraw(&mut self, id: i64, ordinal: u16) -> bool {
        let Ok(e) = self.entries.binary_search_by_key(&id, |s| s.id) else {
            return false;
        };
        if usize::from(ordinal) >= self.entries[e].trajectories.len() {
            return false;
        }
        self.withdrawn.insert((e as u32, ordinal));
        true
    }

    /// Whether trajectory `ordinal` of entry `id` is withdrawn.
    pub fn is_withdrawn(&self, id: i64, ordinal: u16) -> bool {
        self.entries
            .binary_search_by_key(&id, |s| s.id)
            .is_ok_and(|e| self.withdrawn.contains(&(e as u32, ordinal)))
    }

    /// Entries indexed.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether the index is empty.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Trajectories indexed.
    pub fn trajectory_count(&self) -> usize {
        self.trajectories
    }

    /// Bytes of the index's own data — maps (runs), swept words, waypoints, per-entry and
    /// per-trajectory records, k-d tree points and their trajectory lists — counted from lengths,
    /// not capacities; the k-d trees' internal nodes are counted as 40 bytes per point (an
    /// estimate: kiddo does not report its size).
    pub fn content_bytes(&self) -> usize {
        let tiles: usize = self
            .tiles
            .values()
            .map(|t| {
                t.points.len() * (40 + std::mem::size_of::<Vec<(u32, u16)>>() + 32)
                    + t.points.iter().map(|p| p.len() * 8).sum::<usize>()
            })
            .sum();
        self.arena.content_bytes()
            + self.swept_index.len() * 2
            + self.swept_words.len() * 8
            + self.waypoint_values.len() * 8
            + self.entries.len() * std::mem::size_of::<Stored>()
            + self.trajectories * std::mem::size_of::<StoredTrajectory>()
            + tiles
    }

    /// The highest store sequence number indexed (what to catch up from).
    pub fn last_id(&self) -> i64 {
        self.last_id
    }

    /// The tile of a goal hand position given in the robot's root frame.
    pub fn tile_of(&self, goal: &Iso) -> Option<TileId> {
        let p = self.to_map * nalgebra::Point3::from(goal.translation.vector);
        self.tiling.tile_of([p.x, p.y])
    }

    /// Adds an entry. Entries must come in increasing id order (as the store returns them); an
    /// entry already indexed (id not above [`Index::last_id`]) is refused.
    pub fn insert(&mut self, e: IndexEntry) -> Result<(), RetrievalError> {
        if e.id <= self.last_id {
            return Err(invalid(
                "id",
                format!("entry {} is not after {}", e.id, self.last_id),
            ));
        }
        if e.map.spec() != self.grid {
            return Err(invalid("map", "the map's grid is not the index's grid"));
        }
        if e.trajectories.is_empty() {
            return Err(invalid(
                "trajectories",
                "an entry needs at least one trajectory",
            ));
        }
        let mut placed = Vec::with_capacity(e.trajectories.len());
        for (k, t) in e.trajectories.iter().enumerate() {
            if t.waypoints.is_empty() || t.waypoints.len() > usize::from(u16::MAX) {
                return Err(invalid(
                    format!("trajectories[{k}].waypoints"),
                    format!(
                        "expected 1 to {} waypoints, got {}",
                        u16::MAX,
                        t.waypoints.len()
                    ),
                ));
            }
            if t.waypoints.iter().any(|w| w.len() != self.joints) {
                return Err(invalid(
                    format!("trajectories[{k}].waypoints"),
                    format!("every waypoint needs {} joint values", self.joints),
                ));
            }
            if t.swept.spec() != self.grid {
                return Err(invalid(
                    format!("trajectories[{k}].swept"),
                    "the swept map's grid is not the index's grid",
                ));
            }
            let p = t.goal.translation.vector;
            if !p.iter().all(|v| v.is_finite()) {
                return Err(invalid(format!("trajectories[{k}].goal"), "not finite"));
            }
            let tile = self.tile_of(&t.goal).ok_or_else(|| {
                invalid(
                    format!("trajectories[{k}].goal"),
                    "the goal hand position is outside the tiled table area",
                )
            })?;
            placed.push(tile);
        }
        let n = self.entries.len() as u32;
        for (k, (t, tile)) in e.trajectories.iter().zip(placed).enumerate() {
            let p = t.goal.translation.vector;
            let key = [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
            let slot = self.tiles.entry(tile).or_default();
            let point = match slot.by_position.get(&key) {
                Some(&i) => i,
                None => {
                    let i = slot.points.len() as u64;
                    slot.tree.add(&[p.x, p.y, p.z], i);
                    slot.points.push(Vec::new());
                    slot.by_position.insert(key, i);
                    i
                }
            };
            slot.points[point as usize].push((n, k as u16));
        }
        let map = self.arena.push(&e.map);
        self.trajectories += e.trajectories.len();
        self.last_id = e.id;
        let trajectories = e
            .trajectories
            .into_iter()
            .map(|t| {
                let start = self.swept_words.len() as u32;
                for (w, bits) in t.swept.words().iter().enumerate() {
                    if *bits != 0 {
                        self.swept_index.push(w as u16);
                        self.swept_words.push(*bits);
                    }
                }
                let len = (self.swept_words.len() as u32 - start) as u16;
                let first = self.waypoint_values.len() as u32;
                for w in &t.waypoints {
                    self.waypoint_values.extend_from_slice(w);
                }
                StoredTrajectory {
                    goal: t.goal,
                    waypoints: (first, t.waypoints.len() as u16),
                    swept: (start, len),
                }
            })
            .collect();
        self.entries.push(Stored {
            id: e.id,
            map,
            trajectories,
        });
        Ok(())
    }

    /// Voxels of trajectory `(e, k)`'s swept map that are set in `words`.
    fn swept_overlap(&self, e: u32, k: u16, words: &[u64]) -> usize {
        let (start, len) = self.entries[e as usize].trajectories[k as usize].swept;
        let r = start as usize..start as usize + len as usize;
        self.swept_index[r.clone()]
            .iter()
            .zip(&self.swept_words[r])
            .map(|(&w, &bits)| (bits & words[w as usize]).count_ones() as usize)
            .sum()
    }

    /// Answers a query: smooth `current` (Eq. 1) → tile of `goal` → k-NN on the goal hand
    /// position → pose filter (Eq. 2–4) → rank by `opts.mode` (S of Eq. 5; in `swept` and
    /// `verified` mode free swept volumes first) → the best candidate. `goal` is in the robot's
    /// root frame; `current` is the current arrangement map (goal excluded).
    pub fn query(
        &self,
        current: &VoxelMap,
        goal: &Iso,
        opts: &QueryOptions,
    ) -> Result<(Result<Answer, NoUsableSample>, Diagnostics), RetrievalError> {
        let (ranked, d) = self.ranked(current, goal, opts, 1)?;
        Ok((
            ranked.map(|mut r| r.swap_remove(0)), // `ranked` never returns an empty list
            d,
        ))
    }

    /// Like [`Index::query`], returning the best `n` candidates (at least one), best first.
    pub fn ranked(
        &self,
        current: &VoxelMap,
        goal: &Iso,
        opts: &QueryOptions,
        n: usize,
    ) -> Result<(Result<Vec<Answer>, NoUsableSample>, Diagnostics), RetrievalError> {
        if current.spec() != self.grid {
            return Err(invalid(
                "map",
                "the current map's grid is not the index's grid",
            ));
        }
        let p = goal.translation.vector;
        if !p
            .iter()
            .chain(goal.rotation.coords.iter())
            .all(|v| v.is_finite())
        {
            return Err(invalid("goal", "pose must be finite"));
        }
        if opts.k == 0 {
            return Err(invalid("k", "must be at least 1"));
        }
        let n = n.max(1);
        let mut d = Diagnostics::default();
        let t0 = Instant::now();
        let smoothed = smooth(current, &self.kernel);
        d.smooth_time = t0.elapsed();
        let t1 = Instant::now();
        let tile = self.tile_of(goal);
        d.tile = tile.map(|t| [t.ix, t.iy]);
        let Some(slot) = tile.and_then(|t| self.tiles.get(&t)) else {
            d.select_time = t1.elapsed();
            return Ok((Err(NoUsableSample { stage: Stage::Tile }), d));
        };
        d.in_tile = slot.points.iter().map(Vec::len).sum();
        // k nearest trajectories by goal position: the nearest distinct points until k are
        // covered. A point's trajectories are never split: they tie (the same goal position), and
        // cutting among them would keep the oldest and ignore every later one — a condition-1
        // database, where every goal is the same, would stop improving after k trajectories.
        // `k = usize::MAX` skips the step (every trajectory of the class), as the paper does
        // for small databases.
        let mut knn: Vec<(u32, u16)> = Vec::with_capacity(opts.k.min(d.in_tile));
        let mut want = opts.k.min(slot.points.len());
        loop {
            knn.clear();
            let near = slot
                .tree
                .nearest_n::<SquaredEuclidean>(&[p.x, p.y, p.z], want);
            for nb in &near {
                if knn.len() >= opts.k {
                    break;
                }
                knn.extend_from_slice(&slot.points[nb.item as usize]);
            }
            if knn.len() >= opts.k || want >= slot.points.len() {
                break;
            }
            want = want.saturating_mul(2).min(slot.points.len());
        }
        d.after_knn = knn.len();
        let candidates: Vec<(u32, u16)> = knn
            .into_iter()
            // (No hashing at all in the common case of nothing withdrawn.)
            .filter(|t| self.withdrawn.is_empty() || !self.withdrawn.contains(t))
            .filter(|&(e, k)| {
                let stored = &self.entries[e as usize].trajectories[k as usize].goal;
                pose_filter_accepts(&opts.pose, goal, stored)
                    || opts.tolerance.admits_stored(goal, stored)
            })
            .collect();
        d.after_pose_filter = candidates.len();
        d.select_time = t1.elapsed();
        if candidates.is_empty() {
            let stage = if d.after_knn == 0 {
                Stage::Knn
            } else {
                Stage::PoseFilter
            };
            return Ok((Err(NoUsableSample { stage }), d));
        }
        let t2 = Instant::now();
        let dilated;
        let occupied: Option<&[u64]> = match opts.mode {
            Mode::Paper => None,
            Mode::Swept | Mode::Verified => {
                dilated = current.dilated(opts.swept_margin);
                Some(dilated.words())
            }
        };
        // Fewest swept overlaps (swept mode), then highest S; ties go to the lowest entry id
        // (the oldest), then the lowest ordinal.
        let rank = |a: &(usize, f64, u32, u16), b: &(usize, f64, u32, u16)| {
            a.0.cmp(&b.0)
                .then(b.1.total_cmp(&a.1))
                .then((a.2, a.3).cmp(&(b.2, b.3)))
        };
        let mut best: Vec<(usize, f64, u32, u16)> = Vec::with_capacity(candidates.len());
        let mut free = 0;
        let mut fewest = usize::MAX;
        let bound = match opts.mode {
            Mode::Swept => opts.max_swept_overlap,
            Mode::Paper | Mode::Verified => None,
        };
        for (e, k) in candidates {
            let overlap = occupied.map_or(0, |w| self.swept_overlap(e, k, w));
            free += usize::from(overlap == 0);
            fewest = fewest.min(overlap);
            if bound.is_some_and(|b| overlap > b) {
                continue;
            }
            let s = self
                .arena
                .similarity(&smoothed, self.entries[e as usize].map);
            best.push((overlap, s, e, k));
        }
        // The best n, sorted: a partial selection first when n is smaller than the set.
        if n < best.len() {
            best.select_nth_unstable_by(n - 1, rank);
            best.truncate(n);
        }
        best.sort_unstable_by(rank);
        d.score_time = t2.elapsed();
        d.swept_free = occupied.map(|_| free);
        d.swept_fewest = occupied.map(|_| fewest);
        if best.is_empty() {
            return Ok((
                Err(NoUsableSample {
                    stage: Stage::Swept,
                }),
                d,
            ));
        }
        let answers = best
            .into_iter()
            .map(|(overlap, s, e, k)| {
                let stored = &self.entries[e as usize];
                let t = &stored.trajectories[k as usize];
                let (first, count) = t.waypoints;
                let j = self.joints;
                Answer {
                    entry: stored.id,
                    ordinal: k,
                    similarity: s,
                    swept_overlap: occupied.map(|_| overlap),
                    goal: robot::Pose::from_iso(&t.goal),
                    waypoints: self.waypoint_values
                        [first as usize..first as usize + count as usize * j]
                        .chunks_exact(j)
                        .map(<[f64]>::to_vec)
                        .collect(),
                }
            })
            .collect();
        Ok((Ok(answers), d))
    }
}
