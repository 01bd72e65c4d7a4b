//! Development aid: runs many validity checks of free configurations in the benchmark scene, for
//! instruction counting under `valgrind --tool=callgrind` (stable where wall time is noisy).
use std::sync::Arc;

use rand::{Rng, SeedableRng};
use robot::{CollisionWorld, Environment, Obstacle, Pose, Robot, SolidPrimitive};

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

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(20_000);
    let robot = Arc::new(Robot::hiro().expect("robot"));
    let env = Environment {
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
    };
    let world = CollisionWorld::new(robot.clone(), &env).expect("world");
    let mut s = world.scratch();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(42);
    let free: Vec<Vec<f64>> = (0..4000)
        .map(|_| {
            robot
                .group()
                .limits
                .iter()
                .map(|l| rng.random_range(l.lower..=l.upper))
                .collect::<Vec<f64>>()
        })
        .filter(|q| world.is_valid_unchecked(q, &mut s))
        .take(256)
        .collect();
    let t = std::time::Instant::now();
    let mut ok = 0;
    for i in 0..n {
        ok += world.is_valid_unchecked(&free[i % free.len()], &mut s) as usize;
    }
    println!(
        "{ok}/{n} free, {:.0} ns per check",
        t.elapsed().as_nanos() as f64 / n as f64
    );
}
