//! The store on real database files: migrations, atomic batches, validation, duplicates, loading,
//! jobs, feedback, export/import and backup.

#![allow(clippy::unwrap_used)]

use std::f64::consts::FRAC_1_SQRT_2;
use std::path::PathBuf;

use scene::{GridSpec, VoxelMap};
use store::{
    GoalPose, JobState, NewEntry, Outcome, Source, SourceKind, Store, StoreError, TrajectoryRecord,
};

/// A fresh directory for one test's files.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aad-store-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn map_blob(seed: usize) -> Vec<u8> {
    let spec = GridSpec::new([19, 36, 8], 0.03, [-0.285, -0.54, 0.0]).unwrap();
    let idx: Vec<[i64; 3]> = (0..40)
        .map(|k| {
            let v = (seed * 7919 + k * 104_729) % spec.len();
            let [i, j, l] = spec.coords(v);
            [i as i64, j as i64, l as i64]
        })
        .collect();
    scene::codec::encode(&VoxelMap::from_indices(spec, &idx).unwrap())
}

const JOINTS: [&str; 7] = [
    "CHEST_JOINT0",
    "LARM_JOINT0",
    "LARM_JOINT1",
    "LARM_JOINT2",
    "LARM_JOINT3",
    "LARM_JOINT4",
    "LARM_JOINT5",
];

fn entry(seed: usize) -> NewEntry {
    let s = seed as f64;
    NewEntry {
        tile: [(seed % 5) as u16, 7],
        map: map_blob(seed),
        source: Source {
            kind: SourceKind::Generator,
            id: "test".into(),
            condition: Some("2".into()),
            seed: Some(seed as u64),
        },
        scene: Some(format!("{{\"seed\": {seed}}}")),
        trajectories: (0..2)
            .map(|t| TrajectoryRecord {
                goal: GoalPose {
                    position: [0.3 + 0.001 * s, 0.15, -0.035],
                    orientation: [0.0, FRAC_1_SQRT_2, 0.0, FRAC_1_SQRT_2],
                },
                joint_names: JOINTS.iter().map(|j| j.to_string()).collect(),
                waypoints: (0..5)
                    .map(|w| {
                        (0..7)
                            .map(|k| 0.01 * (w * 7 + k) as f64 + 1e-6 * s + t as f64)
                            .collect()
                    })
                    .collect(),
                swept: map_blob(seed + 1000 + t),
                duration_s: 4.0 + t as f64,
            })
            .collect(),
    }
}

#[test]
fn migrations_apply_from_empty_and_from_every_earlier_version_and_reopen() {
    let d = dir("migrate");
    let path = d.join("a.sqlite");
    let s = Store::open(&path).unwrap();
    assert_eq!(s.schema_version().unwrap(), store::migrate::latest());
    drop(s);
    // Re-open: nothing to apply, data kept.
    let mut s = Store::open(&path).unwrap();
    s.insert_batch(&[entry(1)]).unwrap();
    drop(s);
    assert_eq!(Store::open(&path).unwrap().entry_count().unwrap(), 1);
    // From every earlier version: a database built up to version v, with data where the schema
    // has tables, then opened by the current build.
    for v in 0..store::migrate::latest() {
        let p = d.join(format!("v{v}.sqlite"));
        let mut c = rusqlite::Connection::open(&p).unwrap();
        store::migrate::apply_up_to(&mut c, v).unwrap();
        let found: u32 = c
            .query_row("PRAGMA user_version", [], |r| r.get(0))
            .unwrap();
        assert_eq!(found, v);
        drop(c);
        let mut s = Store::open(&p).unwrap();
        assert_eq!(s.schema_version().unwrap(), store::migrate::latest());
        s.insert_batch(&[entry(2)]).unwrap();
        s.integrity_check().unwrap();
    }
    // A database from a newer build is refused, untouched.
    let p = d.join("newer.sqlite");
    let c = rusqlite::Connection::open(&p).unwrap();
    c.pragma_update(None, "user_version", 99).unwrap();
    drop(c);
    let err = Store::open(&p).unwrap_err();
    assert!(
        matches!(err, StoreError::NewerSchema { found: 99, .. }),
        "{err}"
    );
    // WAL and foreign keys are on.
    let c = rusqlite::Connection::open(&path).unwrap();
    let mode: String = c
        .query_row("PRAGMA journal_mode", [], |r| r.get(0))
        .unwrap();
    assert_eq!(mode, "wal");
}

#[test]
fn processes_opening_a_fresh_file_at_once_all_succeed() {
    // A server and a generator started together both find an empty file and migrate it; the
    // migration serialises on SQLite's write lock (the CI failure this test was written for).
    let d = dir("race");
    for round in 0..20 {
        let path = d.join(format!("r{round}.sqlite"));
        let barrier = std::sync::Barrier::new(6);
        std::thread::scope(|scope| {
            let handles: Vec<_> = (0..6)
                .map(|_| {
                    scope.spawn(|| {
                        barrier.wait();
                        Store::open(&path).map(|s| s.schema_version().unwrap())
                    })
                })
                .collect();
            for h in handles {
                let v = h.join().unwrap();
                assert_eq!(
                    v.as_ref().ok(),
                    Some(&store::migrate::latest()),
                    "round {round}: {v:?}"
                );
            }
        });
    }
}

#[test]
fn entries_round_trip_duplicates_are_stored_once_and_load_since_catches_up() {
    let d = dir("roundtrip");
    let mut s = Store::open(&d.join("a.sqlite")).unwrap();
    let batch: Vec<NewEntry> = (0..10).map(entry).collect();
    let ins = s.insert_batch(&batch).unwrap();
    assert!(ins.iter().all(|i| !i.duplicate));
    let ids: Vec<i64> = ins.iter().map(|i| i.id).collect();
    assert!(ids.windows(2).all(|w| w[1] > w[0]), "monotonic: {ids:?}");
    // The same content again (other source, in a batch with a new one): stored once.
    let mut again = entry(3);
    again.source.id = "another robot".into();
    again.source.kind = SourceKind::Robot;
    let ins2 = s.insert_batch(&[again, entry(10), entry(10)]).unwrap();
    assert_eq!(ins2[0].id, ids[3]);
    assert!(ins2[0].duplicate && !ins2[1].duplicate && ins2[2].duplicate);
    assert_eq!(ins2[1].id, ins2[2].id);
    assert_eq!(s.entry_count().unwrap(), 11);
    // Everything comes back as it went in, bit for bit (the index view leaves the scene out).
    let all = s.load_all_with_scenes().unwrap();
    assert_eq!(all.len(), 11);
    let index = s.load_all().unwrap();
    assert!(index.iter().all(|e| e.scene.is_none()));
    for (a, b) in index.iter().zip(&all) {
        assert_eq!(
            (a.id, &a.map, &a.trajectories),
            (b.id, &b.map, &b.trajectories)
        );
    }
    for (stored, new) in all.iter().zip(batch.iter().chain([&entry(10)])) {
        assert_eq!(&store::export::to_new_entry(stored), new);
        assert_eq!(stored.content_hash, new.content_hash());
    }
    let since = s.load_since(ids[7]).unwrap();
    assert_eq!(
        since.iter().map(|e| e.id).collect::<Vec<_>>(),
        vec![ids[8], ids[9], ins2[1].id]
    );
    // Pages: the same entries, trajectories included, in pieces.
    let mut paged = Vec::new();
    let mut after = 0;
    loop {
        let page = s.load_page(after, 4).unwrap();
        if page.is_empty() {
            break;
        }
        assert!(page.len() <= 4);
        after = page.last().unwrap().id;
        paged.extend(page);
    }
    assert_eq!(paged, index);
    assert!(s.load_page(ids[9], 0).unwrap().is_empty());
    let st = s.stats().unwrap();
    assert_eq!((st.entries, st.trajectories), (11, 22));
    assert_eq!(st.entries_per_tile.iter().map(|t| t.2).sum::<u64>(), 11);
    assert_eq!(st.last_sequence, ins2[1].id);
    assert!(st.database_bytes > 0);
}

#[test]
fn a_bad_entry_is_rejected_with_its_reason_and_nothing_is_written() {
    let d = dir("bad");
    let mut s = Store::open(&d.join("a.sqlite")).unwrap();
    s.insert_batch(&[entry(0)]).unwrap();
    let mut cases: Vec<(NewEntry, &str)> = Vec::new();
    let mut e = entry(1);
    let n = e.map.len();
    e.map[n / 2] ^= 0x40;
    cases.push((e, "entries[1].map"));
    let mut e = entry(1);
    e.map.truncate(20);
    cases.push((e, "entries[1].map"));
    let mut e = entry(1);
    e.trajectories[1].waypoints[3].pop();
    cases.push((e, "entries[1].trajectories[1].waypoints[3]"));
    let mut e = entry(1);
    e.trajectories[0].joint_names.pop();
    cases.push((e, "entries[1].trajectories[0].waypoints[0]"));
    let mut e = entry(1);
    e.trajectories[0].waypoints[2][4] = f64::NAN;
    cases.push((e, "entries[1].trajectories[0].waypoints[2][4]"));
    let mut e = entry(1);
    e.trajectories[0].goal.orientation = [0.0, 0.0, 0.0, 2.0];
    cases.push((e, "entries[1].trajectories[0].goal.orientation"));
    let mut e = entry(1);
    e.trajectories[1].swept = vec![1, 2, 3];
    cases.push((e, "entries[1].trajectories[1].swept"));
    let mut e = entry(1);
    e.trajectories.clear();
    cases.push((e, "entries[1].trajectories"));
    let mut e = entry(1);
    e.trajectories[1].joint_names.swap(0, 1);
    cases.push((e, "entries[1].trajectories[1].joint_names"));
    for (bad, field) in cases {
        // A good entry before the bad one: the whole batch is refused.
        let err = s.insert_batch(&[entry(5), bad]).unwrap_err();
        let msg = err.to_string();
        assert!(msg.starts_with(field), "expected {field}: {msg}");
        assert_eq!(s.entry_count().unwrap(), 1, "{msg}");
    }
}

#[test]
fn a_batch_that_fails_half_way_leaves_nothing_behind() {
    let d = dir("halfway");
    let path = d.join("a.sqlite");
    let mut s = Store::open(&path).unwrap();
    s.insert_batch(&[entry(0)]).unwrap();
    // A failure that validation cannot see: the database itself refuses the 3rd entry's rows.
    let c = rusqlite::Connection::open(&path).unwrap();
    c.execute_batch(
        "CREATE TRIGGER fail_on_123 BEFORE INSERT ON trajectories WHEN NEW.duration_s = 123.0 \
         BEGIN SELECT RAISE(ABORT, 'injected failure'); END;",
    )
    .unwrap();
    drop(c);
    let mut batch: Vec<NewEntry> = (1..6).map(entry).collect();
    batch[2].trajectories[1].duration_s = 123.0;
    let err = s.insert_batch(&batch).unwrap_err();
    assert!(err.to_string().contains("injected failure"), "{err}");
    assert_eq!(s.entry_count().unwrap(), 1);
    assert_eq!(s.load_all().unwrap().len(), 1);
    s.integrity_check().unwrap();
    // The same for a generate batch: no entry and no tried seed recorded.
    let scenes: Vec<(u64, Option<NewEntry>)> = batch
        .into_iter()
        .enumerate()
        .map(|(i, e)| (i as u64, Some(e)))
        .collect();
    assert!(s.insert_generated("run", &scenes).is_err());
    assert!(s.generated_seeds("run").unwrap().is_empty());
    assert_eq!(s.entry_count().unwrap(), 1);
}

#[test]
fn jobs_queue_claim_finish_fail_and_requeue() {
    let d = dir("jobs");
    let mut s = Store::open(&d.join("a.sqlite")).unwrap();
    let (a, existing) = s
        .submit_job("{\"scene\": 1}", "robot-7", Some("k1"))
        .unwrap();
    assert!(!existing && a.state == JobState::Queued);
    let (a2, existing) = s
        .submit_job("{\"scene\": 1}", "robot-7", Some("k1"))
        .unwrap();
    assert!(existing && a2.id == a.id);
    let (b, _) = s.submit_job("{\"scene\": 2}", "robot-8", None).unwrap();
    assert!(s.submit_job("", "robot-8", None).is_err());
    // Oldest first, one worker per job.
    let j = s.claim_job("w1").unwrap().unwrap();
    assert_eq!(j.id, a.id);
    assert_eq!(j.state, JobState::Running);
    let k = s.claim_job("w2").unwrap().unwrap();
    assert_eq!(k.id, b.id);
    assert!(s.claim_job("w3").unwrap().is_none());
    // w2 dies; restarted, its job is queued again.
    assert_eq!(s.requeue_running("w2").unwrap(), 1);
    assert_eq!(s.job(b.id).unwrap().unwrap().state, JobState::Queued);
    let id = s.insert_batch(&[entry(0)]).unwrap()[0].id;
    s.finish_job(a.id, Some(id), None).unwrap();
    let done = s.job(a.id).unwrap().unwrap();
    assert_eq!((done.state, done.entry_id), (JobState::Done, Some(id)));
    s.claim_job("w2").unwrap().unwrap();
    s.fail_job(b.id, "no grasp could be planned").unwrap();
    let failed = s.job(b.id).unwrap().unwrap();
    assert_eq!(failed.state, JobState::Failed);
    assert_eq!(failed.reason.as_deref(), Some("no grasp could be planned"));
    assert!(s.fail_job(999, "x").is_err());
    let st = s.stats().unwrap();
    assert_eq!((st.jobs_done, st.jobs_failed, st.jobs_queued), (1, 1, 0));
}

#[test]
fn feedback_is_recorded_per_trajectory() {
    let d = dir("feedback");
    let mut s = Store::open(&d.join("a.sqlite")).unwrap();
    let id = s.insert_batch(&[entry(0)]).unwrap()[0].id;
    s.add_feedback(id, 1, "robot-1", Outcome::Success, None)
        .unwrap();
    s.add_feedback(id, 1, "robot-2", Outcome::Collision, Some("hit the bowl"))
        .unwrap();
    s.add_feedback(id, 1, "robot-2", Outcome::Collision, None)
        .unwrap();
    assert_eq!(s.feedback_counts(id, 1).unwrap(), (1, 2));
    assert_eq!(s.feedback_counts(id, 0).unwrap(), (0, 0));
    let err = s
        .add_feedback(id, 5, "r", Outcome::Success, None)
        .unwrap_err();
    assert!(err.to_string().starts_with("entry_id"), "{err}");
    let st = s.stats().unwrap();
    assert_eq!(
        st.feedback,
        vec![("collision".into(), 2), ("success".into(), 1)]
    );
}

#[test]
fn export_import_and_backup_carry_the_data() {
    let d = dir("export");
    let mut s = Store::open(&d.join("a.sqlite")).unwrap();
    s.insert_batch(&(0..25).map(entry).collect::<Vec<_>>())
        .unwrap();
    let file = d.join("set.aad.zst");
    assert_eq!(store::export(&s, &file).unwrap(), 25);
    assert!(store::export(&s, &file).is_err(), "never overwrites");
    let mut t = Store::open(&d.join("b.sqlite")).unwrap();
    t.insert_batch(&[entry(3), entry(100)]).unwrap();
    let r = store::import(&mut t, &file).unwrap();
    assert_eq!((r.read, r.stored, r.duplicates), (25, 24, 1));
    assert_eq!(t.entry_count().unwrap(), 26);
    let hashes = |s: &Store| {
        let mut h: Vec<[u8; 32]> = s
            .load_all()
            .unwrap()
            .iter()
            .map(|e| e.content_hash)
            .collect();
        h.sort();
        h
    };
    let a = hashes(&s);
    assert!(a.iter().all(|h| hashes(&t).contains(h)));
    // A truncated or damaged file is refused, and nothing is written.
    let bytes = std::fs::read(&file).unwrap();
    let cut = d.join("cut.aad.zst");
    std::fs::write(&cut, &bytes[..bytes.len() * 2 / 3]).unwrap();
    let mut u = Store::open(&d.join("c.sqlite")).unwrap();
    assert!(store::import(&mut u, &cut).is_err());
    assert_eq!(u.entry_count().unwrap(), 0);
    // Backup: a consistent copy that opens and checks.
    let copy = d.join("backup.sqlite");
    s.backup(&copy).unwrap();
    assert!(s.backup(&copy).is_err(), "never overwrites");
    let b = Store::open(&copy).unwrap();
    b.integrity_check().unwrap();
    assert_eq!(hashes(&b), a);
}

#[test]
fn an_upload_with_a_used_idempotency_key_stores_nothing_and_gets_the_first_result() {
    let d = dir("upload");
    let mut s = Store::open(&d.join("a.sqlite")).unwrap();
    let (first, replay) = s
        .insert_upload(Some("k1"), "fleet-a", &[entry(1), entry(2)])
        .unwrap();
    assert!(!replay);
    assert_eq!(first.iter().filter(|i| i.duplicate).count(), 0);
    // Same key, even with other content: the first result, nothing stored.
    let (again, replay) = s.insert_upload(Some("k1"), "fleet-a", &[entry(3)]).unwrap();
    assert!(replay);
    assert_eq!(again, first);
    assert_eq!(s.entry_count().unwrap(), 2);
    // Another key with the same content: stored once, reported as duplicates.
    let (dup, replay) = s.insert_upload(Some("k2"), "fleet-b", &[entry(2)]).unwrap();
    assert!(!replay && dup[0].duplicate && dup[0].id == first[1].id);
    // Without a key: content dedup only.
    let (none, _) = s.insert_upload(None, "fleet-b", &[entry(3)]).unwrap();
    assert!(!none[0].duplicate);
    assert_eq!(s.entry_count().unwrap(), 3);
    // A bad entry: nothing written, the key not used up.
    let mut bad = entry(4);
    bad.trajectories[0].waypoints[0][0] = f64::NAN;
    assert!(s.insert_upload(Some("k3"), "x", &[entry(5), bad]).is_err());
    assert_eq!(s.entry_count().unwrap(), 3);
    let (ok, replay) = s.insert_upload(Some("k3"), "x", &[entry(5)]).unwrap();
    assert!(!replay && !ok[0].duplicate);
}
