//! From stored entries to the retrieval index: decode the map blob, the goal poses and the swept
//! voxels; and catch an index up with the store.

use retrieval::{IndexEntry, IndexTrajectory};
use robot::Pose;
use store::StoredEntry;

/// An empty index for `sc`'s grid, tiling, smoothing kernel and table, and `robot`'s group.
pub fn new_index(
    sc: &scene::Scenario,
    robot: &robot::Robot,
) -> Result<retrieval::Index, scene::SceneError> {
    Ok(retrieval::Index::new(
        sc.grid()?,
        sc.tiling()?,
        sc.kernel()?,
        sc.table_pose(),
        robot.dof(),
    ))
}

/// The index form of a stored entry; `Err` names what does not decode.
pub fn index_entry(e: &StoredEntry) -> Result<IndexEntry, String> {
    let map = scene::codec::decode(&e.map).map_err(|err| format!("entry {}: map: {err}", e.id))?;
    let trajectories = e
        .trajectories
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let goal = Pose {
                position: t.goal.position,
                orientation: t.goal.orientation,
            }
            .to_iso(&format!("entry {} trajectory {k} goal", e.id))
            .map_err(|err| err.to_string())?;
            let swept = scene::codec::decode(&t.swept)
                .map_err(|err| format!("entry {} trajectory {k}: swept: {err}", e.id))?;
            Ok(IndexTrajectory {
                goal,
                waypoints: t.waypoints.clone(),
                swept,
            })
        })
        .collect::<Result<_, String>>()?;
    Ok(IndexEntry {
        id: e.id,
        map,
        trajectories,
    })
}

/// Brings `index` up to date with `store`: loads the entries with a sequence number above the
/// index's last one and inserts them. Returns how many were added. An entry that does not decode
/// stops the catch-up with its reason (nothing after it is added, so nothing is skipped silently).
pub fn catch_up(index: &mut retrieval::Index, store: &store::Store) -> Result<usize, String> {
    let fresh = store
        .load_since(index.last_id())
        .map_err(|e| e.to_string())?;
    let n = fresh.len();
    for e in &fresh {
        index
            .insert(index_entry(e)?)
            .map_err(|err| format!("entry {}: {err}", e.id))?;
    }
    Ok(n)
}

/// A trajectory with at least this many failure reports, and more failures than successes, is
/// withdrawn from serving.
pub const WITHDRAW_AFTER_FAILURES: u64 = 3;

/// At most this many entries are inserted per hold of the write lock, so a large catch-up (a
/// bulk upload) delays queries by one chunk at a time, not by the whole batch.
pub const CHUNK: usize = 64;

/// What the follower thread of a [`LiveIndex`] has done.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct FollowStatus {
    /// Entries in the index.
    pub entries: usize,
    /// The highest store sequence number indexed.
    pub last_id: i64,
    /// Catch-ups that found something.
    pub refreshes: u64,
    /// The longest the write lock was held (insertion of one chunk; waiting for it excluded),
    /// seconds on the wire.
    #[serde(serialize_with = "retrieval::seconds")]
    pub max_write_hold: std::time::Duration,
    /// The last error (the store unreadable, an entry that does not decode); the follower
    /// retries at every poll and stays at the entry before it.
    pub error: Option<String>,
}

/// An index kept up to date with a database file by a background thread: every `poll` it loads
/// the entries stored after the index's last one (outside any lock), decodes them (outside any
/// lock), and inserts them [`CHUNK`] at a time under the write lock. Queries take the read lock.
///
/// **Architecture Invariant:** the follower never holds the lock while it reads SQLite or
/// decodes; queries wait at most one chunk's insertion.
pub struct LiveIndex {
    index: std::sync::Arc<std::sync::RwLock<retrieval::Index>>,
    status: std::sync::Arc<std::sync::Mutex<FollowStatus>>,
    /// Signalled with `status` whenever the follower changed it.
    changed: std::sync::Arc<std::sync::Condvar>,
    stop: std::sync::Arc<std::sync::atomic::AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl std::fmt::Debug for LiveIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LiveIndex")
            .field("status", &self.status())
            .finish()
    }
}

impl LiveIndex {
    /// Catches `index` up with the database at `db` once (so the first query sees everything
    /// stored), then follows it every `poll` on a thread of its own.
    pub fn start(
        db: &std::path::Path,
        mut index: retrieval::Index,
        poll: std::time::Duration,
    ) -> Result<LiveIndex, String> {
        let store = store::Store::open(db).map_err(|e| format!("{}: {e}", db.display()))?;
        catch_up(&mut index, &store)?;
        for (id, ordinal) in store
            .failing(WITHDRAW_AFTER_FAILURES)
            .map_err(|e| e.to_string())?
        {
            index.withdraw(id, ordinal as u16);
        }
        let status = FollowStatus {
            entries: index.len(),
            last_id: index.last_id(),
            ..FollowStatus::default()
        };
        let index = std::sync::Arc::new(std::sync::RwLock::new(index));
        let status = std::sync::Arc::new(std::sync::Mutex::new(status));
        let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let changed = std::sync::Arc::new(std::sync::Condvar::new());
        let thread = {
            let (index, status, stop, changed) =
                (index.clone(), status.clone(), stop.clone(), changed.clone());
            std::thread::Builder::new()
                .name("index-follower".into())
                .spawn(move || follow(&store, &index, &status, &changed, &stop, poll))
                .map_err(|e| format!("cannot start the index follower: {e}"))?
        };
        Ok(LiveIndex {
            index,
            status,
            changed,
            stop,
            thread: Some(thread),
        })
    }

    /// The index, for queries (a read lock: many at once).
    pub fn read(&self) -> std::sync::RwLockReadGuard<'_, retrieval::Index> {
        // A panic while holding the lock cannot leave the index half-updated: `insert` validates
        // before it changes anything. Use the data.
        self.index
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// Stops serving a trajectory (see [`WITHDRAW_AFTER_FAILURES`]); whether it is indexed.
    pub fn withdraw(&self, id: i64, ordinal: u16) -> bool {
        self.index
            .write()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .withdraw(id, ordinal)
    }

    /// Asks the follower to look at the store now instead of at its next poll.
    pub fn refresh(&self) {
        if let Some(t) = &self.thread {
            t.thread().unpark();
        }
    }

    /// Waits until the index holds every entry up to sequence number `id` (true), or `timeout`
    /// passes (false) — an event to wait on, for callers that must not guess with sleeps.
    /// The wait is only a guard against a hang; the follower is woken at once.
    pub fn wait_for(&self, id: i64, timeout: std::time::Duration) -> bool {
        let end = std::time::Instant::now() + timeout;
        let mut s = self
            .status
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        loop {
            if s.last_id >= id {
                return true;
            }
            let now = std::time::Instant::now();
            if now >= end {
                return false;
            }
            self.refresh();
            // Woken by the follower after every change (and at least every poll).
            s = self
                .changed
                .wait_timeout(s, (end - now).min(std::time::Duration::from_millis(100)))
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .0;
        }
    }

    /// The follower's counters.
    pub fn status(&self) -> FollowStatus {
        self.status
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clone()
    }
}

impl Drop for LiveIndex {
    fn drop(&mut self) {
        self.stop.store(true, std::sync::atomic::Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            t.thread().unpark();
            let _ = t.join();
        }
    }
}

fn follow(
    store: &store::Store,
    index: &std::sync::RwLock<retrieval::Index>,
    status: &std::sync::Mutex<FollowStatus>,
    changed: &std::sync::Condvar,
    stop: &std::sync::atomic::AtomicBool,
    poll: std::time::Duration,
) {
    use std::sync::PoisonError;
    let mut last = index
        .read()
        .unwrap_or_else(PoisonError::into_inner)
        .last_id();
    while !stop.load(std::sync::atomic::Ordering::Relaxed) {
        std::thread::park_timeout(poll);
        let fresh = match store.load_since(last) {
            Ok(f) => f,
            Err(e) => {
                status.lock().unwrap_or_else(PoisonError::into_inner).error = Some(e.to_string());
                changed.notify_all();
                continue;
            }
        };
        if fresh.is_empty() {
            continue;
        }
        // Decode everything up to the first entry that does not decode (outside the lock).
        let mut decoded = Vec::with_capacity(fresh.len());
        let mut error = None;
        for e in &fresh {
            match index_entry(e) {
                Ok(x) => decoded.push(x),
                Err(err) => {
                    error = Some(err);
                    break;
                }
            }
        }
        let mut max_hold = std::time::Duration::ZERO;
        let mut it = decoded.into_iter().peekable();
        while it.peek().is_some() {
            let mut w = index.write().unwrap_or_else(PoisonError::into_inner);
            let t = std::time::Instant::now();
            for x in it.by_ref().take(CHUNK) {
                let id = x.id;
                if let Err(err) = w.insert(x) {
                    error = Some(format!("entry {id}: {err}"));
                    break;
                }
            }
            last = w.last_id();
            let n = w.len();
            drop(w);
            max_hold = max_hold.max(t.elapsed());
            let mut s = status.lock().unwrap_or_else(PoisonError::into_inner);
            s.entries = n;
            s.last_id = last;
            drop(s);
            changed.notify_all();
            if error.is_some() {
                break;
            }
        }
        let mut s = status.lock().unwrap_or_else(PoisonError::into_inner);
        s.refreshes += 1;
        s.max_write_hold = s.max_write_hold.max(max_hold);
        s.error = error;
        drop(s);
        changed.notify_all();
    }
}
