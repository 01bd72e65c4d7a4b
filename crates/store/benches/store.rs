//! Criterion benchmarks of the store on a real database file: inserting ready entries in batches
//! of 1,000 (one transaction each, `synchronous=FULL`), and loading the whole index of 100,000
//! entries as the retrieval engine does at start-up. Entries are realistic: arrangement maps of
//! seeded condition-2 scenes, swept-voxel maps of robot motions, 1 or 2 trajectories of 5
//! waypoints (1.8 on average, as `aad-ingest generate` produces). Results: `docs/PERFORMANCE.md`.

#![allow(missing_docs)] // criterion's macros generate undocumented functions

use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use rand::SeedableRng;
use robot::Robot;
use scene::{Scenario, random_scene};
use store::{GoalPose, NewEntry, Source, SourceKind, Store, TrajectoryRecord};

fn templates() -> Vec<NewEntry> {
    let sc = Scenario::from_assets(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets"
    )))
    .expect("scenario");
    let robot = Arc::new(
        Robot::hiro(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets"
        )))
        .expect("robot"),
    );
    let home = robot.named_pose("home").expect("home").to_vec();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    (0..64)
        .map(|s| {
            let scene = random_scene(&sc, &robot, "2", s).expect("scene");
            let n = if s % 5 == 4 { 1 } else { 2 };
            let trajectories = (0..n)
                .map(|_| {
                    let path: Vec<Vec<f64>> = std::iter::once(home.clone())
                        .chain((0..4).map(|_| robot.random_configuration(&mut rng)))
                        .collect();
                    let swept = scene::swept_map(&sc, &robot, &path[3..], 0.015).expect("swept");
                    TrajectoryRecord {
                        goal: GoalPose {
                            position: [0.35, 0.15, -0.035],
                            orientation: [0.0, 0.0, 0.0, 1.0],
                        },
                        joint_names: robot.group().joint_names.clone(),
                        waypoints: path,
                        swept: scene::codec::encode(&swept),
                        duration_s: 5.0,
                    }
                })
                .collect();
            NewEntry {
                tile: [(s % 4) as u16, 7],
                map: scene::codec::encode(&scene.map(&sc, false).expect("map")),
                source: Source {
                    kind: SourceKind::Generator,
                    id: "bench".into(),
                    condition: Some("2".into()),
                    seed: Some(s),
                },
                scene: Some(serde_json::to_string(&scene).expect("json")),
                trajectories,
            }
        })
        .collect()
}

/// Entry `i`: a template with its first waypoint value nudged, so every content hash differs.
fn variant(t: &[NewEntry], i: usize) -> NewEntry {
    let mut e = t[i % t.len()].clone();
    e.trajectories[0].waypoints[1][0] += 1e-9 * i as f64;
    e
}

fn bench(c: &mut Criterion) {
    let t = templates();
    let dir = std::env::temp_dir().join(format!("aad-store-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    // Insert rate: batches of 1,000 into a growing database.
    let mut s = Store::open(&dir.join("insert.sqlite")).expect("open");
    let mut next = 0usize;
    c.bench_function("insert/batch_of_1000", |b| {
        b.iter_batched(
            || {
                let batch: Vec<NewEntry> = (next..next + 1000).map(|i| variant(&t, i)).collect();
                next += 1000;
                batch
            },
            |batch| black_box(s.insert_batch(&batch).expect("insert")),
            BatchSize::PerIteration,
        )
    });
    // Load time of the whole index at 100,000 entries.
    let path = dir.join("load.sqlite");
    let mut s = Store::open(&path).expect("open");
    for k in 0..100 {
        let batch: Vec<NewEntry> = (k * 1000..(k + 1) * 1000).map(|i| variant(&t, i)).collect();
        s.insert_batch(&batch).expect("insert");
    }
    let bytes = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    eprintln!(
        "load.sqlite: {} entries, {} bytes, {:.0} bytes per entry",
        s.entry_count().expect("count"),
        bytes,
        bytes as f64 / 100_000.0
    );
    c.bench_function("load_all/100k_entries", |b| {
        b.iter(|| black_box(s.load_all().expect("load").len()))
    });
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(Duration::from_secs(20));
    targets = bench
}
criterion_main!(benches);
