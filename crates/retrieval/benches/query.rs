//! Criterion benchmarks of the `paper` and `swept` queries at 1,000, 10,000, 50,000 and 100,000 condition-2
//! entries, one thread. Entries are built from 500 seeded condition-2 scenes (their real
//! arrangement maps and grasp poses, 1.7 trajectories of 5 waypoints per entry on average); entry
//! `i` uses scene `i % 500` with its goal moved along the table's x by a seeded offset within
//! ±10 cm (condition 2 draws the mug's x from a 20 cm range), so that goal positions are spread as
//! condition 2 spreads them. Queries are the 500 scenes with their own grasp poses. The index's
//! resident memory (RSS growth while building, from /proc) is printed per size.
//! Results: `docs/PERFORMANCE.md`.

#![allow(missing_docs)] // criterion's macros generate undocumented functions

use std::hint::black_box;
use std::sync::Arc;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{Translation3, Vector3};
use rand::{Rng, SeedableRng};
use retrieval::{Index, IndexEntry, IndexTrajectory, Mode, QueryOptions};
use robot::{Iso, Robot};
use scene::{Scenario, VoxelMap, random_scene};

fn rss_bytes() -> u64 {
    std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| {
            s.split_whitespace()
                .nth(1)
                .and_then(|v| v.parse::<u64>().ok())
        })
        .map_or(0, |pages| pages * 4096)
}

struct Template {
    map: VoxelMap,
    goals: Vec<Iso>,
    swept: VoxelMap,
}

fn bench(c: &mut Criterion) {
    let sc = Scenario::from_file(&Scenario::default_path()).expect("scenario");
    let robot = Arc::new(Robot::hiro().expect("robot"));
    let home = robot.named_pose("home").expect("home").to_vec();
    let templates: Vec<Template> = (0..500)
        .map(|s| {
            let scene = random_scene(&sc, &robot, "2", s).expect("scene");
            // A swept volume of the size real ones have: the arm from `home` to a configuration
            // of the scene's first grasp (or `home` alone when IK has none).
            let goals: Vec<Iso> = scene.grasp_candidates(&sc).iter().map(|g| g.pose).collect();
            let end = robot::ik::solve(&robot, &goals[0], &robot::ik::IkOptions::default(), None)
                .expect("ik")
                .into_iter()
                .next()
                .map_or(home.clone(), |s| s.joints);
            Template {
                map: scene.map(&sc, false).expect("map"),
                swept: scene::swept_map(&sc, &robot, &[home.clone(), end], 0.015).expect("swept"),
                goals,
            }
        })
        .collect();
    let mut group = c.benchmark_group("query");
    for &n in &[1_000usize, 10_000, 50_000, 100_000] {
        let before = rss_bytes();
        let mut index = Index::new(
            sc.grid().expect("grid"),
            sc.tiling().expect("tiling"),
            sc.kernel().expect("kernel"),
            sc.table_pose(),
            robot.dof(),
        );
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(n as u64);
        let t0 = std::time::Instant::now();
        for i in 0..n {
            let t = &templates[i % templates.len()];
            let dx: f64 = if i < templates.len() {
                0.0
            } else {
                rng.random_range(-0.1..0.1)
            };
            let count = if i % 10 < 7 { 2 } else { 1 };
            let trajectories = t
                .goals
                .iter()
                .take(count)
                .map(|g| IndexTrajectory {
                    goal: Iso::from_parts(
                        Translation3::from(g.translation.vector + Vector3::new(dx, 0.0, 0.0)),
                        g.rotation,
                    ),
                    waypoints: vec![home.clone(); 5],
                    swept: t.swept.clone(),
                })
                .filter(|t| index.tile_of(&t.goal).is_some())
                .collect::<Vec<_>>();
            if trajectories.is_empty() {
                continue;
            }
            index
                .insert(IndexEntry {
                    id: i as i64 + 1,
                    map: t.map.clone(),
                    trajectories,
                })
                .expect("insert");
        }
        let build = t0.elapsed();
        let grown = rss_bytes().saturating_sub(before);
        eprintln!(
            "index of {} entries ({} trajectories): built in {:.3} s, content {:.0} bytes per entry, RSS grew by {:.0} bytes per entry",
            index.len(),
            index.trajectory_count(),
            build.as_secs_f64(),
            index.content_bytes() as f64 / index.len() as f64,
            grown as f64 / index.len() as f64
        );
        for mode in [Mode::Paper, Mode::Swept] {
            let opts = QueryOptions {
                mode,
                ..QueryOptions::default()
            };
            // Per-query latency distribution (criterion reports per-sample means): 20,000 single
            // queries, each timed on its own.
            let mut lat: Vec<f64> = (0..20_000)
                .map(|i| {
                    let t = &templates[i % templates.len()];
                    let t0 = std::time::Instant::now();
                    let r = index.query(&t.map, &t.goals[0], &opts).expect("query");
                    let dt = t0.elapsed().as_secs_f64() * 1e6;
                    let _ = black_box(r);
                    dt
                })
                .collect();
            lat.sort_by(f64::total_cmp);
            let pct = |p: f64| {
                lat[((p / 100.0 * lat.len() as f64).ceil() as usize).clamp(1, lat.len()) - 1]
            };
            eprintln!(
                "{mode:?} {n}: single-query latency median {:.1} µs, p99 {:.1} µs, max {:.1} µs",
                pct(50.0),
                pct(99.0),
                lat[lat.len() - 1]
            );
            let mut q = 0usize;
            let (mut answered, mut asked) = (0usize, 0usize);
            let name = format!("{mode:?}").to_lowercase();
            group.bench_with_input(BenchmarkId::new(&name, n), &n, |b, _| {
                b.iter(|| {
                    q = (q + 1) % templates.len();
                    let t = &templates[q];
                    let (r, _) = index
                        .query(black_box(&t.map), black_box(&t.goals[0]), &opts)
                        .expect("query");
                    asked += 1;
                    answered += usize::from(r.is_ok());
                    black_box(r)
                })
            });
            eprintln!("{name} {n}: {answered} of {asked} benchmark queries answered");
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
