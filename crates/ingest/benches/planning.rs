//! Criterion benchmarks of grasp planning on the scenario's condition-2 scenes, one thread:
//! a whole grasp target (IK, approach, RRT-Connect, shortcut, timing), and RRT-Connect,
//! shortcutting and time parameterization alone. Each benchmark cycles through the reachable
//! targets of 40 seeded scenes, so its time is the mean over those targets; the per-target
//! distribution (median, p90, max) comes from `aad-ingest report`. Results: `docs/PERFORMANCE.md`.

#![allow(missing_docs)] // criterion's macros generate undocumented functions

use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use ingest::plan_scene;
use planner::{
    GraspOptions, GraspPlanner, PlanOptions, TimingOptions, rrt_connect, shortcut,
    time_parameterize,
};
use robot::Robot;
use scene::{Scenario, random_scene};

struct Case {
    planner: GraspPlanner,
    target: robot::Iso,
    seed: u64,
    pregrasp: Vec<f64>,
    raw_path: Vec<Vec<f64>>,
    path: Vec<Vec<f64>>,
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
    let opts = GraspOptions {
        pregrasp_distance: sc.grasp.pregrasp_distance,
        ..GraspOptions::default()
    };
    let mut cases = Vec::new();
    for s in 0..40 {
        let scene = random_scene(&sc, &robot, "2", s).expect("scene");
        let env = scene.environment(&sc).expect("env");
        let plan = plan_scene(&sc, &robot, &scene, &home, &opts, s).expect("plan");
        for g in plan.grasps {
            let Ok(p) = g.attempt.result else { continue };
            let planner = GraspPlanner::new(robot.clone(), &env, &home, opts.clone()).expect("p");
            let raw = rrt_connect(planner.transit_world(), &home, &p.pregrasp, &opts.plan)
                .expect("rrt")
                .path;
            cases.push(Case {
                planner,
                target: g.candidate.pose,
                seed: g.seed,
                pregrasp: p.pregrasp,
                raw_path: raw,
                path: p.path,
            });
        }
    }
    assert!(cases.len() >= 20, "{} reachable targets", cases.len());
    let mut i = 0;
    c.bench_function("grasp/plan_reachable_target", |b| {
        b.iter(|| {
            i = (i + 1) % cases.len();
            let k = &cases[i];
            black_box(k.planner.plan(black_box(&k.target), k.seed).expect("plan"))
        })
    });
    c.bench_function("rrt_connect/home_to_pregrasp", |b| {
        b.iter(|| {
            i = (i + 1) % cases.len();
            let k = &cases[i];
            let w = k.planner.transit_world();
            black_box(rrt_connect(
                w,
                &home,
                black_box(&k.pregrasp),
                &PlanOptions::default(),
            ))
        })
    });
    c.bench_function("shortcut/100_iterations", |b| {
        b.iter(|| {
            i = (i + 1) % cases.len();
            let k = &cases[i];
            let w = k.planner.transit_world();
            black_box(shortcut(w, black_box(&k.raw_path), 100, 0.01, k.seed))
        })
    });
    c.bench_function("timing/time_parameterize", |b| {
        b.iter(|| {
            i = (i + 1) % cases.len();
            black_box(time_parameterize(
                &robot,
                black_box(&cases[i].path),
                &TimingOptions::default(),
            ))
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30);
    targets = bench
}
criterion_main!(benches);
