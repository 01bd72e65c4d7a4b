-- 0001: the Accumulated Action Data, the ingest job queue and execution feedback.
-- Applied once, in a transaction, then PRAGMA user_version = 1. Never edit: add 0002_*.sql.

-- One scene's arrangement map and where it came from. `id` is the monotonic sequence number:
-- AUTOINCREMENT never reuses a value, so "everything with id > n" is what changed since n.
CREATE TABLE entries (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    content_hash  BLOB    NOT NULL UNIQUE CHECK (length(content_hash) = 32),
    tile_ix       INTEGER NOT NULL,
    tile_iy       INTEGER NOT NULL,
    -- The arrangement map (goal excluded) in the versioned voxel codec of crates/scene.
    map           BLOB    NOT NULL,
    -- Who made it: 'generator' (the ingest service) or 'robot' (an upload), and which one.
    source_kind   TEXT    NOT NULL CHECK (source_kind IN ('generator', 'robot')),
    source_id     TEXT    NOT NULL,
    condition     TEXT,
    seed          INTEGER,
    -- The scene itself (JSON), when known.
    scene         TEXT,
    created_at_ms INTEGER NOT NULL
);
CREATE INDEX entries_by_tile ON entries (tile_ix, tile_iy);

-- The trajectories of an entry, each to one goal hand pose (WAIST frame).
CREATE TABLE trajectories (
    entry_id      INTEGER NOT NULL REFERENCES entries (id) ON DELETE CASCADE,
    ordinal       INTEGER NOT NULL CHECK (ordinal >= 0),
    goal_x REAL NOT NULL, goal_y REAL NOT NULL, goal_z REAL NOT NULL,
    goal_qx REAL NOT NULL, goal_qy REAL NOT NULL, goal_qz REAL NOT NULL, goal_qw REAL NOT NULL,
    -- JSON array of joint names, in the order of the waypoint values.
    joint_names   TEXT    NOT NULL,
    -- The path's waypoints (start, ..., grasp), compressed (see crates/store/src/codec.rs).
    waypoints     BLOB    NOT NULL,
    -- Voxels swept by the robot along the path (voxel codec), precomputed for retrieval.
    swept         BLOB    NOT NULL,
    -- Duration of the timed trajectory at full speed, seconds.
    duration_s    REAL    NOT NULL CHECK (duration_s >= 0),
    PRIMARY KEY (entry_id, ordinal)
) WITHOUT ROWID;

-- Which seeds a `generate` run has tried (with or without an entry), so a restart resumes.
CREATE TABLE generated_scenes (
    run      TEXT    NOT NULL,
    seed     INTEGER NOT NULL,
    entry_id INTEGER REFERENCES entries (id),
    PRIMARY KEY (run, seed)
) WITHOUT ROWID;

-- Scenes uploaded by robots, waiting to be planned by the ingest worker.
CREATE TABLE jobs (
    id              INTEGER PRIMARY KEY AUTOINCREMENT,
    scene           TEXT    NOT NULL,
    submitted_by    TEXT    NOT NULL,
    idempotency_key TEXT    UNIQUE,
    state           TEXT    NOT NULL DEFAULT 'queued'
                    CHECK (state IN ('queued', 'running', 'done', 'failed')),
    worker          TEXT,
    reason          TEXT,
    entry_id        INTEGER REFERENCES entries (id),
    created_at_ms   INTEGER NOT NULL,
    updated_at_ms   INTEGER NOT NULL
);
CREATE INDEX jobs_by_state ON jobs (state, id);

-- How executing a served trajectory went, reported by robots.
CREATE TABLE feedback (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    entry_id      INTEGER NOT NULL REFERENCES entries (id) ON DELETE CASCADE,
    ordinal       INTEGER NOT NULL,
    robot         TEXT    NOT NULL,
    outcome       TEXT    NOT NULL CHECK (outcome IN ('success', 'collision', 'grasp_failed', 'aborted')),
    message       TEXT,
    created_at_ms INTEGER NOT NULL
);
CREATE INDEX feedback_by_entry ON feedback (entry_id);
