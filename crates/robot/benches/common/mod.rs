//! The benchmark scene and configurations, shared by the criterion benches and the
//! instruction-counting example (`examples/checkcount.rs`), so both measure the same work.

use std::sync::Arc;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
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

/// A table 0.1 m below the waist with five tabletop objects (bottle, bowl, beaker, dish, mug sizes).
pub fn scene() -> Environment {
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

/// What [`setup`] returns: the robot, the world, all configurations and the free ones.
pub type Setup = (Arc<Robot>, CollisionWorld, Vec<Vec<f64>>, Vec<Vec<f64>>);

/// The HIRO robot in [`scene`], 4,000 seeded random configurations, and the first 256 of them
/// that are free.
pub fn setup() -> Setup {
    let robot = Arc::new(
        Robot::hiro(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets"
        )))
        .expect("robot"),
    );
    let world = CollisionWorld::new(robot.clone(), &scene()).expect("world");
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    let all: Vec<Vec<f64>> = (0..4000)
        .map(|_| robot.random_configuration(&mut rng))
        .collect();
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
    (robot, world, all, free)
}
