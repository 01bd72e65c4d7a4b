//! Criterion benchmarks of a plan request through [`retrieval::Engine`] in each mode (`paper`,
//! `swept`, `verified`) at 1,000, 10,000, 50,000 and 100,000 condition-2 entries, one thread, and
//! of the index's query alone (`index/paper`, `index/swept`).
//!
//! Entries are real: 200 seeded condition-2 scenes planned from `home` by the grasp planner (their
//! arrangement maps, goal poses, paths and swept volumes). Entry `i` uses scene `i % T` (`T` the
//! scenes with at least one trajectory); for `paper` and `swept`, past the first `T` its goals
//! are moved along the table's x by a seeded offset within ±10 cm (condition 2 draws the mug's x
//! from a 20 cm range), so goal positions are spread as condition 2 spreads them. `verified`
//! checks the stored paths themselves, and a moved goal is not where its path ends (the engine
//! would find the copies "stored for this goal" and reject their approaches): its index holds
//! exact copies instead. Queries are the planned scenes with their own grasp poses and exact
//! obstacles, so in mode `verified` a free stored candidate exists (the case the 1 ms target is
//! about). Per size it prints the index build
//! time, its memory per entry (content bytes, and RSS growth while building, from /proc), and per
//! mode the single-request latency distribution of 5,000 requests, overall and by where the
//! answers came from. Results: `docs/PERFORMANCE.md`.

#![allow(missing_docs)] // criterion's macros generate undocumented functions

use std::collections::BTreeMap;
use std::hint::black_box;
use std::sync::Arc;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{Translation3, Vector3};
use planner::{GraspOptions, GraspPlanner};
use rand::{Rng, SeedableRng};
use retrieval::{
    Engine, Index, IndexEntry, IndexTrajectory, Mode, QueryOptions, Request, VerifyOptions,
};
use robot::{Environment, Iso, Robot};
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

/// One planned scene.
struct Template {
    map: VoxelMap,
    env: Environment,
    trajectories: Vec<IndexTrajectory>,
}

fn templates(sc: &Scenario, robot: &Arc<Robot>, home: &[f64]) -> Vec<Template> {
    (0..200u64)
        .filter_map(|s| {
            let scene = random_scene(sc, robot, "2", s).expect("scene");
            let env = scene.environment(sc).expect("environment");
            let planner = GraspPlanner::new(robot.clone(), &env, home, GraspOptions::default())
                .expect("planner");
            let trajectories: Vec<IndexTrajectory> = scene
                .grasp_candidates(sc, robot)
                .expect("candidates")
                .iter()
                .enumerate()
                .filter_map(|(k, g)| {
                    let plan = planner
                        .plan(&g.pose, s * 100 + k as u64)
                        .ok()?
                        .result
                        .ok()?;
                    Some(IndexTrajectory {
                        goal: g.pose,
                        swept: scene::swept_map(sc, robot, &plan.path, 0.015).expect("swept"),
                        waypoints: plan.path,
                    })
                })
                .collect();
            (!trajectories.is_empty()).then(|| Template {
                map: scene.map(sc, false).expect("map"),
                env,
                trajectories,
            })
        })
        .collect()
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((p / 100.0 * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1]
}

/// An index of `n` entries from the templates; `spread`: entries past the first `T` get their
/// goals moved along x (see the module doc), else they are exact copies.
fn build(sc: &Scenario, robot: &Robot, templates: &[Template], n: usize, spread: bool) -> Index {
    let before = rss_bytes();
    let mut index = Index::new(
        sc.grid().expect("grid"),
        sc.tiling().expect("tiling"),
        sc.kernel().expect("kernel"),
        sc.table_pose(),
        robot.dof(),
    );
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(n as u64);
    let entries: Vec<IndexEntry> = (0..n)
        .filter_map(|i| {
            let t = &templates[i % templates.len()];
            let dx: f64 = if i < templates.len() || !spread {
                0.0
            } else {
                rng.random_range(-0.1..0.1)
            };
            let trajectories: Vec<IndexTrajectory> = t
                .trajectories
                .iter()
                .map(|tr| IndexTrajectory {
                    goal: Iso::from_parts(
                        Translation3::from(tr.goal.translation.vector + Vector3::new(dx, 0.0, 0.0)),
                        tr.goal.rotation,
                    ),
                    ..tr.clone()
                })
                .filter(|tr| index.tile_of(&tr.goal).is_some())
                .collect();
            (!trajectories.is_empty()).then(|| IndexEntry {
                id: i as i64 + 1,
                map: t.map.clone(),
                trajectories,
            })
        })
        .collect();
    let t0 = std::time::Instant::now();
    for e in entries {
        index.insert(e).expect("insert");
    }
    let build = t0.elapsed();
    let grown = rss_bytes().saturating_sub(before);
    eprintln!(
        "index of {} entries ({} trajectories, goals {}): inserted in {:.3} s, content {:.0} bytes per entry, RSS grew by {:.0} bytes per entry (decoded inputs included)",
        index.len(),
        index.trajectory_count(),
        if spread { "spread" } else { "copied" },
        build.as_secs_f64(),
        index.content_bytes() as f64 / index.len() as f64,
        grown as f64 / index.len() as f64
    );
    index
}

fn bench(c: &mut Criterion) {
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
    let t0 = std::time::Instant::now();
    let templates = templates(&sc, &robot, &home);
    let per: f64 = templates
        .iter()
        .map(|t| t.trajectories.len() as f64)
        .sum::<f64>()
        / templates.len() as f64;
    eprintln!(
        "{} planned scenes of 200 ({per:.2} trajectories each) in {:.1} s",
        templates.len(),
        t0.elapsed().as_secs_f64()
    );
    let engine = Engine::new(robot.clone()).expect("engine");
    let verify = VerifyOptions::default();
    let mut group = c.benchmark_group("query");
    for &n in &[1_000usize, 10_000, 50_000, 100_000] {
        let spread = build(&sc, &robot, &templates, n, true);
        let mut copied = None;
        // Requests: every planned scene's every stored goal, in turn.
        let requests: Vec<(usize, Iso)> = templates
            .iter()
            .enumerate()
            .flat_map(|(i, t)| t.trajectories.iter().map(move |tr| (i, tr.goal)))
            .collect();
        for mode in [Mode::Paper, Mode::Swept, Mode::Verified] {
            // `verified` checks stored paths against the scene, so a stored goal must be where
            // its path ends: exact copies, not moved goals.
            let index: &Index = if mode == Mode::Verified {
                copied.get_or_insert_with(|| build(&sc, &robot, &templates, n, false))
            } else {
                &spread
            };
            let opts = QueryOptions {
                mode,
                ..QueryOptions::default()
            };
            let request = |i: usize| {
                let (t, goal) = requests[i % requests.len()];
                let t = &templates[t];
                Request {
                    map: &t.map,
                    environment: Some(&t.env),
                    goal,
                    start: None,
                }
            };
            // Per-request latency distribution (criterion reports per-sample means), overall
            // and by where the answer came from.
            let mut by: BTreeMap<String, Vec<f64>> = BTreeMap::new();
            let mut lat: Vec<f64> = (0..5_000)
                .map(|i| {
                    let req = request(i);
                    let t0 = std::time::Instant::now();
                    let (r, _) = engine.plan(index, &req, &opts, &verify).expect("plan");
                    let dt = t0.elapsed().as_secs_f64() * 1e6;
                    let key = match &r {
                        Ok(p) => format!("{:?}", p.provenance).to_lowercase(),
                        Err(f) => f.code().to_string(),
                    };
                    by.entry(key).or_default().push(dt);
                    let _ = black_box(r);
                    dt
                })
                .collect();
            lat.sort_by(f64::total_cmp);
            let split: Vec<String> = by
                .iter_mut()
                .map(|(k, v)| {
                    v.sort_by(f64::total_cmp);
                    format!(
                        "{k} {}: median {:.1} µs, p99 {:.1} µs",
                        v.len(),
                        percentile(v, 50.0),
                        percentile(v, 99.0)
                    )
                })
                .collect();
            eprintln!(
                "{} {n}: single-request latency median {:.1} µs, p99 {:.1} µs, max {:.1} µs; by answer: {}",
                mode.name(),
                percentile(&lat, 50.0),
                percentile(&lat, 99.0),
                lat[lat.len() - 1],
                split.join("; ")
            );
            let mut q = 0usize;
            group.bench_with_input(BenchmarkId::new(mode.name(), n), &n, |b, _| {
                b.iter(|| {
                    q += 1;
                    let req = request(q);
                    black_box(
                        engine
                            .plan(index, black_box(&req), &opts, &verify)
                            .expect("plan"),
                    )
                })
            });
            if mode != Mode::Verified {
                let mut q = 0usize;
                group.bench_with_input(
                    BenchmarkId::new(format!("index/{}", mode.name()), n),
                    &n,
                    |b, _| {
                        b.iter(|| {
                            q += 1;
                            let req = request(q);
                            black_box(
                                index
                                    .query(black_box(req.map), black_box(&req.goal), &opts)
                                    .expect("query"),
                            )
                        })
                    },
                );
            }
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
