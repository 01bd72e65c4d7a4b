//! Criterion benchmarks of the robot model: forward kinematics, one full validity check (self,
//! table and 5 objects), motion checks and IK. Results and commands: `docs/PERFORMANCE.md`.

#![allow(missing_docs)] // criterion's macros generate undocumented functions

mod common;

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use robot::Iso;
use robot::ik::{IkOptions, solve};

fn bench(c: &mut Criterion) {
    let (robot, world, all, free) = common::setup();
    let mut scratch = world.scratch();
    let chain = robot.chain();
    let mut frames = vec![Iso::identity(); chain.frame_count()];
    let mut links = vec![Iso::identity(); robot.model().links().len()];
    let mut i = 0;
    c.bench_function("fk/all_links", |b| {
        b.iter(|| {
            i = (i + 1) % all.len();
            chain.frames_into(black_box(&all[i]), &mut frames);
            chain.link_poses_into(&frames, &mut links);
            black_box(&links);
        })
    });
    c.bench_function("fk/grasp_frame", |b| {
        b.iter(|| {
            i = (i + 1) % all.len();
            black_box(robot.grasp_pose_unchecked(black_box(&all[i])))
        })
    });
    c.bench_function("check/free_configuration", |b| {
        b.iter(|| {
            i = (i + 1) % free.len();
            black_box(world.is_valid_unchecked(black_box(&free[i]), &mut scratch))
        })
    });
    let grown =
        robot::CollisionWorld::with_margin(robot.clone(), &common::scene(), 0.005, |_| true)
            .expect("world");
    let free_grown: Vec<Vec<f64>> = free
        .iter()
        .filter(|q| grown.is_valid(q).expect("valid"))
        .cloned()
        .collect();
    c.bench_function("check/free_configuration_5mm_margin", |b| {
        b.iter(|| {
            i = (i + 1) % free_grown.len();
            black_box(grown.is_valid_unchecked(black_box(&free_grown[i]), &mut scratch))
        })
    });
    c.bench_function("check/random_configuration", |b| {
        b.iter(|| {
            i = (i + 1) % all.len();
            black_box(world.is_valid_unchecked(black_box(&all[i]), &mut scratch))
        })
    });
    let init = robot.named_pose("init").expect("init").to_vec();
    c.bench_function("check_motion/init_to_free_10mm", |b| {
        b.iter(|| {
            i = (i + 1) % free.len();
            black_box(world.check_motion_unchecked(&init, black_box(&free[i]), 0.01, &mut scratch))
        })
    });
    let targets: Vec<Iso> = free.iter().map(|q| robot.grasp_pose_unchecked(q)).collect();
    let mut seed = 0;
    let mut g = c.benchmark_group("ik");
    g.sample_size(30);
    g.bench_function("solve/one_solution", |b| {
        b.iter(|| {
            seed += 1;
            let t = &targets[seed as usize % targets.len()];
            black_box(
                solve(
                    &robot,
                    t,
                    &IkOptions {
                        seed,
                        ..IkOptions::default()
                    },
                    None,
                )
                .expect("ik"),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
