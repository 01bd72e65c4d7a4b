//! Criterion benchmarks of the robot model: forward kinematics, one full validity check (self,
//! table and 5 objects), motion checks and IK. Results and commands: `docs/PERFORMANCE.md`.

#![allow(missing_docs)] // criterion's macros generate undocumented functions

use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::ik::{IkOptions, solve};
use robot::{CollisionWorld, Environment, Iso, Obstacle, Pose, Robot, SolidPrimitive};

fn obstacle(name: &str, shape: SolidPrimitive, p: [f64; 3]) -> Obstacle {
    Obstacle {
        name: name.into(),
        shape,
        pose: Pose {
            position: p,
            orientation: [0.0, 0.0, 0.0, 1.0],
        },
    }
}

/// A table 0.1 m below the waist with five tabletop objects (bottle, bowl, beaker, dish, mug sizes).
fn scene() -> Environment {
    Environment {
        obstacles: vec![
            obstacle(
                "table",
                SolidPrimitive::cuboid(0.6, 1.2, 0.03),
                [0.45, 0.0, -0.115],
            ),
            obstacle(
                "bottle",
                SolidPrimitive::cylinder(0.22, 0.035),
                [0.45, 0.25, 0.01],
            ),
            obstacle(
                "bowl",
                SolidPrimitive::cylinder(0.07, 0.075),
                [0.55, -0.05, -0.065],
            ),
            obstacle(
                "beaker",
                SolidPrimitive::cylinder(0.12, 0.04),
                [0.35, -0.2, -0.04],
            ),
            obstacle(
                "dish",
                SolidPrimitive::cylinder(0.025, 0.1),
                [0.6, 0.35, -0.0875],
            ),
            obstacle(
                "mug",
                SolidPrimitive::cylinder(0.09, 0.03),
                [0.4, 0.1, -0.055],
            ),
        ],
    }
}

fn random_q(robot: &Robot, rng: &mut impl Rng) -> Vec<f64> {
    robot
        .group()
        .limits
        .iter()
        .map(|l| rng.random_range(l.lower..=l.upper))
        .collect()
}

fn bench(c: &mut Criterion) {
    let robot = Arc::new(Robot::hiro().expect("robot"));
    let world = CollisionWorld::new(robot.clone(), &scene()).expect("world");
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    let all: Vec<Vec<f64>> = (0..4000).map(|_| random_q(&robot, &mut rng)).collect();
    let mut scratch = world.scratch();
    let free: Vec<Vec<f64>> = all
        .iter()
        .filter(|q| world.is_valid_unchecked(q, &mut scratch))
        .take(256)
        .cloned()
        .collect();
    assert!(
        free.len() >= 64,
        "need free configurations, got {}",
        free.len()
    );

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
    c.bench_function("check/random_configuration", |b| {
        b.iter(|| {
            i = (i + 1) % all.len();
            black_box(world.is_valid_unchecked(black_box(&all[i]), &mut scratch))
        })
    });
    let home = robot.named_pose("home").expect("home").to_vec();
    c.bench_function("check_motion/home_to_free_10mm", |b| {
        b.iter(|| {
            i = (i + 1) % free.len();
            black_box(world.check_motion_unchecked(&home, black_box(&free[i]), 0.01, &mut scratch))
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
