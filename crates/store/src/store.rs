//! [`Store`]: one SQLite database file holding the Accumulated Action Data, the ingest job queue
//! and execution feedback.
//!
//! Blocking by design: every call does file I/O. Async callers run it on a blocking thread pool
//! (`tokio::task::spawn_blocking`); one `Store` per thread (SQLite connections are not shared
//! between threads here), any number of them on one file (WAL lets readers run beside a writer).

use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use rusqlite::{Connection, OptionalExtension, TransactionBehavior, params};

use crate::codec::{decode_waypoints, encode_waypoints};
use crate::error::{Result, StoreError, invalid};
use crate::migrate;
use crate::types::{
    GoalPose, Inserted, Job, JobState, NewEntry, Outcome, Source, SourceKind, Stats, StoredEntry,
    TrajectoryRecord,
};

/// How long a connection waits for another writer before giving up.
pub const BUSY_TIMEOUT: Duration = Duration::from_secs(10);

/// Milliseconds since the Unix epoch.
pub fn now_ms() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}

/// A connection to one Action Data database file.
#[derive(Debug)]
pub struct Store {
    conn: Connection,
    path: PathBuf,
}

/// Switches the file to WAL. On a fresh file another process may be switching it at the same
/// moment, and SQLite answers `SQLITE_BUSY` to that without calling the busy handler: retry for
/// the busy timeout.
fn set_wal(conn: &Connection) -> Result<()> {
    let t0 = std::time::Instant::now();
    loop {
        match conn.pragma_update(None, "journal_mode", "WAL") {
            Err(rusqlite::Error::SqliteFailure(e, _))
                if e.code == rusqlite::ErrorCode::DatabaseBusy && t0.elapsed() < BUSY_TIMEOUT =>
            {
                std::thread::sleep(std::time::Duration::from_millis(2));
            }
            r => return Ok(r?),
        }
    }
}

impl Store {
    /// Opens (creating if needed) the database at `path`: WAL journal, `foreign_keys=ON`, a busy
    /// timeout, `synchronous=FULL` (a commit that returned is on disk: writes are acknowledged to
    /// clients only after it), a `quick_check`, then every pending migration.
    pub fn open(path: &Path) -> Result<Store> {
        let conn = Connection::open(path)?;
        conn.busy_timeout(BUSY_TIMEOUT)?;
        set_wal(&conn)?;
        conn.pragma_update(None, "synchronous", "FULL")?;
        conn.pragma_update(None, "foreign_keys", "ON")?;
        let check: String = conn.query_row("PRAGMA quick_check", [], |r| r.get(0))?;
        if check != "ok" {
            return Err(StoreError::Damaged(check));
        }
        let mut store = Store {
            conn,
            path: path.to_path_buf(),
        };
        migrate::apply(&mut store.conn)?;
        Ok(store)
    }

    /// The database file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// `PRAGMA user_version`: the number of the last migration applied.
    pub fn schema_version(&self) -> Result<u32> {
        Ok(self
            .conn
            .query_row("PRAGMA user_version", [], |r| r.get(0))?)
    }

    /// `PRAGMA integrity_check` (the full check; `open` runs the quick one).
    pub fn integrity_check(&self) -> Result<()> {
        let check: String = self
            .conn
            .query_row("PRAGMA integrity_check", [], |r| r.get(0))?;
        if check == "ok" {
            Ok(())
        } else {
            Err(StoreError::Damaged(check))
        }
    }

    /// Inserts entries in one transaction. Every entry is validated first; one invalid entry
    /// rejects the batch with its reason and nothing is written. An entry whose content is already
    /// stored is not stored again: its existing id comes back with `duplicate: true`.
    pub fn insert_batch(&mut self, entries: &[NewEntry]) -> Result<Vec<Inserted>> {
        for (i, e) in entries.iter().enumerate() {
            e.validate(&format!("entries[{i}]"))?;
        }
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)?;
        let mut out = Vec::with_capacity(entries.len());
        for e in entries {
            out.push(insert_entry(&tx, e)?);
        }
        tx.commit()?;
        Ok(out)
    }

    /// Stores an upload of finished entries in one transaction (validated first, duplicates by
    /// content stored once). With an idempotency key already used, stores nothing and returns
    /// the first upload's result; the flag says whether this was such a replay.
    pub fn insert_upload(
        &mut self,
        idempotency_key: Option<&str>,
        submitted_by: &str,
        entries: &[NewEntry],
    ) -> Result<(Vec<Inserted>, bool)> {
        for (i, e) in entries.iter().enumerate() {
            e.validate(&format!("entries[{i}]"))?;
        }
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)?;
        if let Some(key) = idempotency_key {
            let found: Option<(String, String)> = tx
                .query_row(
                    "SELECT ids, duplicates FROM uploads WHERE idempotency_key = ?1",
                    params![key],
                    |r| Ok((r.get(0)?, r.get(1)?)),
                )
                .optional()?;
            if let Some((ids, dups)) = found {
                let ids: Vec<i64> = serde_json::from_str(&ids)
                    .map_err(|e| StoreError::Damaged(format!("upload {key}: {e}")))?;
                let dups: Vec<bool> = serde_json::from_str(&dups)
                    .map_err(|e| StoreError::Damaged(format!("upload {key}: {e}")))?;
                return Ok((
                    ids.into_iter()
                        .zip(dups)
                        .map(|(id, duplicate)| Inserted { id, duplicate })
                        .collect(),
                    true,
                ));
            }
        }
        let mut out = Vec::with_capacity(entries.len());
        for e in entries {
            out.push(insert_entry(&tx, e)?);
        }
        if let Some(key) = idempotency_key {
            let ids: Vec<i64> = out.iter().map(|i| i.id).collect();
            let dups: Vec<bool> = out.iter().map(|i| i.duplicate).collect();
            tx.execute(
                "INSERT INTO uploads (idempotency_key, submitted_by, ids, duplicates, created_at_ms) \
                 VALUES (?1, ?2, ?3, ?4, ?5)",
                params![
                    key,
                    submitted_by,
                    serde_json::to_string(&ids).unwrap_or_default(),
                    serde_json::to_string(&dups).unwrap_or_default(),
                    now_ms()
                ],
            )?;
        }
        tx.commit()?;
        Ok((out, false))
    }

    /// Records the outcome of a `generate` run's scenes in one transaction: for each `(seed,
    /// entry)`, the entry (if the scene gave one) and the fact that the seed was tried, so a
    /// restarted run skips it. Validation as in [`Store::insert_batch`].
    pub fn insert_generated(
        &mut self,
        run: &str,
        scenes: &[(u64, Option<NewEntry>)],
    ) -> Result<Vec<Option<Inserted>>> {
        for (seed, e) in scenes {
            if let Some(e) = e {
                e.validate(&format!("seed {seed}"))?;
            }
        }
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)?;
        let mut out = Vec::with_capacity(scenes.len());
        for (seed, e) in scenes {
            let ins = e.as_ref().map(|e| insert_entry(&tx, e)).transpose()?;
            tx.execute(
                "INSERT INTO generated_scenes (run, seed, entry_id) VALUES (?1, ?2, ?3)",
                params![run, *seed as i64, ins.map(|i| i.id)],
            )?;
            out.push(ins);
        }
        tx.commit()?;
        Ok(out)
    }

    /// The seeds a `generate` run has tried, with the entry each produced.
    pub fn generated_seeds(&self, run: &str) -> Result<Vec<(u64, Option<i64>)>> {
        let mut st = self
            .conn
            .prepare("SELECT seed, entry_id FROM generated_scenes WHERE run = ?1 ORDER BY seed")?;
        let rows = st.query_map([run], |r| Ok((r.get::<_, i64>(0)? as u64, r.get(1)?)))?;
        Ok(rows.collect::<rusqlite::Result<_>>()?)
    }

    /// Number of entries.
    pub fn entry_count(&self) -> Result<u64> {
        Ok(self
            .conn
            .query_row("SELECT count(*) FROM entries", [], |r| r.get::<_, i64>(0))?
            as u64)
    }

    /// Every entry, in sequence order, without the scene JSON (what the retrieval index loads at
    /// start-up).
    ///
    /// # Performance
    /// See `docs/PERFORMANCE.md` (`load_all/100k_entries`).
    pub fn load_all(&self) -> Result<Vec<StoredEntry>> {
        self.load(0, None, false)
    }

    /// The entries with a sequence number above `sequence`, in order, without the scene JSON
    /// (what an index that has seen everything up to `sequence` needs to catch up).
    pub fn load_since(&self, sequence: i64) -> Result<Vec<StoredEntry>> {
        self.load(sequence, None, false)
    }

    /// At most `limit` entries with a sequence number above `sequence`, in order, without the
    /// scene JSON: a large database read in pages (the evaluation grows its index to each size).
    pub fn load_page(&self, sequence: i64, limit: usize) -> Result<Vec<StoredEntry>> {
        self.load(sequence, Some(limit), false)
    }

    /// Every entry with its scene JSON (for export).
    pub fn load_all_with_scenes(&self) -> Result<Vec<StoredEntry>> {
        self.load(0, None, true)
    }

    fn load(
        &self,
        sequence: i64,
        limit: Option<usize>,
        with_scene: bool,
    ) -> Result<Vec<StoredEntry>> {
        // One read transaction: entries and trajectories from the same snapshot.
        let tx = self.conn.unchecked_transaction()?;
        let mut entries: Vec<StoredEntry> = Vec::new();
        let sql = if with_scene {
            "SELECT id, content_hash, tile_ix, tile_iy, map, source_kind, source_id, condition, \
             seed, scene, created_at_ms FROM entries WHERE id > ?1 ORDER BY id LIMIT ?2"
        } else {
            "SELECT id, content_hash, tile_ix, tile_iy, map, source_kind, source_id, condition, \
             seed, NULL, created_at_ms FROM entries WHERE id > ?1 ORDER BY id LIMIT ?2"
        };
        // SQLite reads a negative LIMIT as "no limit".
        let limit = limit.map_or(-1, |l| i64::try_from(l).unwrap_or(i64::MAX));
        let mut st = tx.prepare_cached(sql)?;
        let mut rows = st.query([sequence, limit])?;
        while let Some(r) = rows.next()? {
            let id: i64 = r.get(0)?;
            let hash: Vec<u8> = r.get(1)?;
            let kind: String = r.get(5)?;
            entries.push(StoredEntry {
                id,
                content_hash: hash.try_into().map_err(|_| StoreError::Unreadable {
                    what: "content hash",
                    entry: id,
                    message: "not 32 bytes".into(),
                })?,
                tile: [r.get(2)?, r.get(3)?],
                map: r.get(4)?,
                source: Source {
                    kind: SourceKind::parse(&kind).ok_or_else(|| StoreError::Unreadable {
                        what: "source kind",
                        entry: id,
                        message: kind.clone(),
                    })?,
                    id: r.get(6)?,
                    condition: r.get(7)?,
                    seed: r.get::<_, Option<i64>>(8)?.map(|s| s as u64),
                },
                scene: r.get(9)?,
                created_at_ms: r.get(10)?,
                trajectories: Vec::new(),
            });
        }
        drop(rows);
        drop(st);
        // Every trajectory of a database usually has the same joint names: parse each text once.
        let mut names_cache: Vec<(String, Vec<String>)> = Vec::new();
        let mut st = tx.prepare_cached(
            "SELECT entry_id, ordinal, goal_x, goal_y, goal_z, goal_qx, goal_qy, goal_qz, goal_qw, \
             joint_names, waypoints, swept, duration_s FROM trajectories \
             WHERE entry_id > ?1 AND entry_id <= ?2 ORDER BY entry_id, ordinal",
        )?;
        let last = entries.last().map_or(sequence, |e| e.id);
        let mut rows = st.query([sequence, last])?;
        let mut k = 0;
        while let Some(r) = rows.next()? {
            let entry: i64 = r.get(0)?;
            while k < entries.len() && entries[k].id < entry {
                k += 1;
            }
            if k == entries.len() || entries[k].id != entry {
                // Cannot happen in one snapshot (an entry commits with its trajectories).
                continue;
            }
            let names_text = r.get_ref(9)?.as_str().map_err(rusqlite::Error::from)?;
            let joint_names = match names_cache.iter().find(|(t, _)| t == names_text) {
                Some((_, n)) => n.clone(),
                None => {
                    let parsed: Vec<String> =
                        serde_json::from_str(names_text).map_err(|e| StoreError::Unreadable {
                            what: "joint names",
                            entry,
                            message: e.to_string(),
                        })?;
                    names_cache.push((names_text.to_string(), parsed.clone()));
                    parsed
                }
            };
            let blob = r.get_ref(10)?.as_blob().map_err(rusqlite::Error::from)?;
            let unreadable = |what, message: String| StoreError::Unreadable {
                what,
                entry,
                message,
            };
            let ordinal: usize = r.get(1)?;
            if ordinal != entries[k].trajectories.len() {
                return Err(unreadable(
                    "trajectory ordinals",
                    format!("{ordinal} out of sequence"),
                ));
            }
            entries[k].trajectories.push(TrajectoryRecord {
                goal: GoalPose {
                    position: [r.get(2)?, r.get(3)?, r.get(4)?],
                    orientation: [r.get(5)?, r.get(6)?, r.get(7)?, r.get(8)?],
                },
                joint_names,
                waypoints: decode_waypoints(blob, "waypoints")
                    .map_err(|e| unreadable("waypoints", e.to_string()))?,
                swept: r.get(11)?,
                duration_s: r.get(12)?,
            });
        }
        drop(rows);
        drop(st);
        tx.finish()?;
        // (An entry always commits with its trajectories, so in one snapshot none is empty.)
        Ok(entries)
    }

    /// Operator statistics.
    pub fn stats(&self) -> Result<Stats> {
        let c = &self.conn;
        let count =
            |sql: &str| -> Result<u64> { Ok(c.query_row(sql, [], |r| r.get::<_, i64>(0))? as u64) };
        let mut per_tile = Vec::new();
        let mut st = c.prepare(
            "SELECT tile_ix, tile_iy, count(*) FROM entries GROUP BY tile_ix, tile_iy \
             ORDER BY tile_ix, tile_iy",
        )?;
        for row in st.query_map([], |r| {
            Ok((r.get(0)?, r.get(1)?, r.get::<_, i64>(2)? as u64))
        })? {
            per_tile.push(row?);
        }
        let mut feedback = Vec::new();
        let mut st =
            c.prepare("SELECT outcome, count(*) FROM feedback GROUP BY outcome ORDER BY outcome")?;
        for row in st.query_map([], |r| Ok((r.get(0)?, r.get::<_, i64>(1)? as u64)))? {
            feedback.push(row?);
        }
        let jobs = |state: &str| -> Result<u64> {
            Ok(
                c.query_row("SELECT count(*) FROM jobs WHERE state = ?1", [state], |r| {
                    r.get::<_, i64>(0)
                })? as u64,
            )
        };
        Ok(Stats {
            entries: count("SELECT count(*) FROM entries")?,
            trajectories: count("SELECT count(*) FROM trajectories")?,
            entries_per_tile: per_tile,
            last_sequence: c
                .query_row("SELECT coalesce(max(id), 0) FROM entries", [], |r| r.get(0))?,
            jobs_queued: jobs("queued")?,
            jobs_running: jobs("running")?,
            jobs_done: jobs("done")?,
            jobs_failed: jobs("failed")?,
            feedback,
            database_bytes: count(
                "SELECT page_count * page_size FROM pragma_page_count(), pragma_page_size()",
            )?,
        })
    }

    /// Queues a scene (JSON) for the ingest worker. With an idempotency key already used, returns
    /// the existing job and `true` instead of queueing again.
    pub fn submit_job(
        &mut self,
        scene: &str,
        submitted_by: &str,
        idempotency_key: Option<&str>,
    ) -> Result<(Job, bool)> {
        if scene.is_empty() {
            return Err(invalid("scene", "must not be empty"));
        }
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)?;
        if let Some(key) = idempotency_key {
            let existing: Option<i64> = tx
                .query_row(
                    "SELECT id FROM jobs WHERE idempotency_key = ?1",
                    [key],
                    |r| r.get(0),
                )
                .optional()?;
            if let Some(id) = existing {
                let job = read_job(&tx, id)?.ok_or_else(|| invalid("job", "vanished"))?;
                return Ok((job, true));
            }
        }
        let now = now_ms();
        tx.execute(
            "INSERT INTO jobs (scene, submitted_by, idempotency_key, created_at_ms, updated_at_ms) \
             VALUES (?1, ?2, ?3, ?4, ?4)",
            params![scene, submitted_by, idempotency_key, now],
        )?;
        let id = tx.last_insert_rowid();
        let job = read_job(&tx, id)?.ok_or_else(|| invalid("job", "vanished"))?;
        tx.commit()?;
        Ok((job, false))
    }

    /// Takes the oldest queued job for `worker` (atomically: two workers never get the same job).
    pub fn claim_job(&mut self, worker: &str) -> Result<Option<Job>> {
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)?;
        let id: Option<i64> = tx
            .query_row(
                "SELECT id FROM jobs WHERE state = 'queued' ORDER BY id LIMIT 1",
                [],
                |r| r.get(0),
            )
            .optional()?;
        let Some(id) = id else {
            return Ok(None);
        };
        tx.execute(
            "UPDATE jobs SET state = 'running', worker = ?2, updated_at_ms = ?3 WHERE id = ?1",
            params![id, worker, now_ms()],
        )?;
        let job = read_job(&tx, id)?;
        tx.commit()?;
        Ok(job)
    }

    /// Puts the jobs `worker` left running (it was killed) back in the queue; returns how many.
    pub fn requeue_running(&mut self, worker: &str) -> Result<usize> {
        Ok(self.conn.execute(
            "UPDATE jobs SET state = 'queued', worker = NULL, updated_at_ms = ?2 \
             WHERE state = 'running' AND worker = ?1",
            params![worker, now_ms()],
        )?)
    }

    /// Marks a running job done, with the entry it produced (`None`: planned, nothing reachable,
    /// `reason` says so).
    pub fn finish_job(&mut self, id: i64, entry: Option<i64>, reason: Option<&str>) -> Result<()> {
        self.set_job(id, "done", entry, reason)
    }

    /// Marks a job failed with its reason.
    pub fn fail_job(&mut self, id: i64, reason: &str) -> Result<()> {
        self.set_job(id, "failed", None, Some(reason))
    }

    fn set_job(
        &mut self,
        id: i64,
        state: &str,
        entry: Option<i64>,
        reason: Option<&str>,
    ) -> Result<()> {
        let n = self.conn.execute(
            "UPDATE jobs SET state = ?2, entry_id = ?3, reason = ?4, updated_at_ms = ?5 WHERE id = ?1",
            params![id, state, entry, reason, now_ms()],
        )?;
        if n == 0 {
            return Err(invalid("job", format!("no job with id {id}")));
        }
        Ok(())
    }

    /// One job by id.
    pub fn job(&self, id: i64) -> Result<Option<Job>> {
        read_job(&self.conn, id)
    }

    /// Records a robot's report of how executing trajectory `ordinal` of entry `entry` went.
    pub fn add_feedback(
        &mut self,
        entry: i64,
        ordinal: u32,
        robot: &str,
        outcome: Outcome,
        message: Option<&str>,
    ) -> Result<i64> {
        let exists: Option<i64> = self
            .conn
            .query_row(
                "SELECT 1 FROM trajectories WHERE entry_id = ?1 AND ordinal = ?2",
                params![entry, ordinal],
                |r| r.get(0),
            )
            .optional()?;
        if exists.is_none() {
            return Err(invalid(
                "entry_id",
                format!("no trajectory {ordinal} of entry {entry}"),
            ));
        }
        self.conn.execute(
            "INSERT INTO feedback (entry_id, ordinal, robot, outcome, message, created_at_ms) \
             VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
            params![entry, ordinal, robot, outcome.as_str(), message, now_ms()],
        )?;
        Ok(self.conn.last_insert_rowid())
    }

    /// Feedback counts of one trajectory: `(successes, failures)` (collisions, failed grasps,
    /// aborts).
    pub fn feedback_counts(&self, entry: i64, ordinal: u32) -> Result<(u64, u64)> {
        Ok(self.conn.query_row(
            "SELECT coalesce(sum(outcome = 'success'), 0), coalesce(sum(outcome != 'success'), 0) \
             FROM feedback WHERE entry_id = ?1 AND ordinal = ?2",
            params![entry, ordinal],
            |r| Ok((r.get::<_, i64>(0)? as u64, r.get::<_, i64>(1)? as u64)),
        )?)
    }

    /// The trajectories that keep failing: at least `min_failures` reports other than success,
    /// and more of those than successes. `(entry_id, ordinal)`.
    pub fn failing(&self, min_failures: u64) -> Result<Vec<(i64, u32)>> {
        let mut stmt = self.conn.prepare(
            "SELECT entry_id, ordinal FROM feedback GROUP BY entry_id, ordinal \
             HAVING sum(outcome != 'success') >= ?1 \
                AND sum(outcome != 'success') > sum(outcome = 'success') \
             ORDER BY entry_id, ordinal",
        )?;
        let rows = stmt
            .query_map(params![min_failures as i64], |r| {
                Ok((r.get::<_, i64>(0)?, r.get::<_, i64>(1)? as u32))
            })?
            .collect::<std::result::Result<Vec<_>, _>>()?;
        Ok(rows)
    }

    /// A consistent copy of the whole database in a new file (`VACUUM INTO`), safe while other
    /// connections read and write.
    pub fn backup(&self, to: &Path) -> Result<()> {
        if to.exists() {
            return Err(invalid(
                "backup",
                format!("{} already exists", to.display()),
            ));
        }
        let to = to
            .to_str()
            .ok_or_else(|| invalid("backup", "path is not valid utf-8"))?;
        self.conn.execute("VACUUM INTO ?1", [to])?;
        Ok(())
    }
}

fn insert_entry(tx: &rusqlite::Transaction<'_>, e: &NewEntry) -> Result<Inserted> {
    let hash = e.content_hash();
    let existing: Option<i64> = tx
        .prepare_cached("SELECT id FROM entries WHERE content_hash = ?1")?
        .query_row([&hash[..]], |r| r.get(0))
        .optional()?;
    if let Some(id) = existing {
        return Ok(Inserted {
            id,
            duplicate: true,
        });
    }
    tx.prepare_cached(
        "INSERT INTO entries (content_hash, tile_ix, tile_iy, map, source_kind, source_id, \
         condition, seed, scene, created_at_ms) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)",
    )?
    .execute(params![
        &hash[..],
        e.tile[0],
        e.tile[1],
        &e.map,
        e.source.kind.as_str(),
        &e.source.id,
        &e.source.condition,
        e.source.seed.map(|s| s as i64),
        &e.scene,
        now_ms(),
    ])?;
    let id = tx.last_insert_rowid();
    let mut st = tx.prepare_cached(
        "INSERT INTO trajectories (entry_id, ordinal, goal_x, goal_y, goal_z, goal_qx, goal_qy, \
         goal_qz, goal_qw, joint_names, waypoints, swept, duration_s) \
         VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)",
    )?;
    for (k, t) in e.trajectories.iter().enumerate() {
        let (p, q) = (t.goal.position, t.goal.orientation);
        st.execute(params![
            id,
            k as i64,
            p[0],
            p[1],
            p[2],
            q[0],
            q[1],
            q[2],
            q[3],
            serde_json::to_string(&t.joint_names).expect("strings serialize"),
            encode_waypoints(&t.waypoints, t.joint_names.len()),
            &t.swept,
            t.duration_s,
        ])?;
    }
    Ok(Inserted {
        id,
        duplicate: false,
    })
}

fn read_job(c: &Connection, id: i64) -> Result<Option<Job>> {
    c.query_row(
        "SELECT id, scene, submitted_by, state, reason, entry_id, created_at_ms, updated_at_ms \
         FROM jobs WHERE id = ?1",
        [id],
        |r| {
            let state: String = r.get(3)?;
            Ok(Job {
                id: r.get(0)?,
                scene: r.get(1)?,
                submitted_by: r.get(2)?,
                state: JobState::parse(&state).unwrap_or(JobState::Failed),
                reason: r.get(4)?,
                entry_id: r.get(5)?,
                created_at_ms: r.get(6)?,
                updated_at_ms: r.get(7)?,
            })
        },
    )
    .optional()
    .map_err(Into::into)
}
