//! RRT-Connect and shortcutting on the scenario's scenes (issue 4, first part).

use std::sync::Arc;
use std::time::{Duration, Instant};

use aad_tests::cuboid;
use planner::shortcut::length;
use planner::{PlanError, PlanOptions, rrt_connect, shortcut};
use robot::ik::{IkOptions, solve};
use robot::{CollisionWorld, Robot};
use scene::{Scenario, random_scene};

/// Each returned edge is free when re-checked at 1 mm.
fn assert_dense_free(world: &CollisionWorld, path: &[Vec<f64>]) {
    for w in path.windows(2) {
        let m = world.check_motion_with(&w[0], &w[1], 0.001).unwrap();
        if !m.valid {
            let t = m.invalid_at.unwrap();
            let q: Vec<f64> = w[0]
                .iter()
                .zip(&w[1])
                .map(|(a, b)| a + t * (b - a))
                .collect();
            panic!(
                "edge in collision at t = {t}: {:?}",
                world.contacts(&q).unwrap()
            );
        }
    }
}

#[test]
fn rrt_connect_plans_from_the_side_to_grasp_in_random_scenes() {
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    // `home` is clear of every object a scene can hold (the folded arm above the table).
    let home = robot.named_pose("home").unwrap().to_vec();
    let (mut planned, mut failed, mut attempted) = (0, 0, 0);
    for seed in 0..12 {
        let s = random_scene(&sc, &robot, "2", seed).unwrap();
        let env = s.environment(&sc).unwrap();
        // Plan against obstacles grown by half the edge resolution; re-check against the exact ones
        // at 1 mm. The goal object is not grown (the open hand closes around it with 4 mm to
        // spare), so RRT-Connect's last edge into the grasp is only as good as its 10 mm
        // resolution against it: passing the goal object at 2 mm is the grasp planner's straight
        // approach (tests/integration/grasping.rs). The dense re-check leaves it out.
        let exact = CollisionWorld::new(
            robot.clone(),
            &robot::Environment {
                obstacles: env
                    .obstacles
                    .iter()
                    .filter(|o| !o.name.starts_with("goal/"))
                    .cloned()
                    .collect(),
            },
        )
        .unwrap();
        let res = PlanOptions::default().resolution;
        let world = CollisionWorld::with_margin(robot.clone(), &env, res / 2.0, |n| {
            !n.starts_with("goal/")
        })
        .unwrap();
        assert!(world.is_valid(&home).unwrap());
        let goal = s.grasp_candidates(&sc).iter().find_map(|c| {
            solve(
                &robot,
                &c.pose,
                &IkOptions {
                    seed,
                    ..IkOptions::default()
                },
                Some(&world),
            )
            .unwrap()
            .into_iter()
            .next()
        });
        let Some(goal) = goal else { continue };
        attempted += 1;
        let opts = PlanOptions {
            seed,
            ..PlanOptions::default()
        };
        let p = match rrt_connect(&world, &home, &goal.joints, &opts) {
            Ok(p) => p,
            Err(e) => {
                // Grasps between obstacles can be narrow passages; the pre-grasp approach of
                // issue 4 is what makes them easy. Count, do not hide.
                println!("scene {seed}: {e}");
                failed += 1;
                continue;
            }
        };
        assert_eq!(p.path.first().unwrap(), &home);
        assert_eq!(p.path.last().unwrap(), &goal.joints);
        assert_dense_free(&exact, &p.path);
        // Same seed, same path.
        assert_eq!(
            rrt_connect(&world, &home, &goal.joints, &opts)
                .unwrap()
                .path,
            p.path
        );
        let short = shortcut(&world, &p.path, 100, opts.resolution, seed)
            .unwrap()
            .path;
        assert!(length(&short) <= length(&p.path) + 1e-12);
        assert_eq!(short.first(), p.path.first());
        assert_eq!(short.last(), p.path.last());
        assert_dense_free(&exact, &short);
        planned += 1;
    }
    println!(
        "planned {planned}, failed {failed} of {attempted} scenes with a collision-free grasp"
    );
    assert!(
        attempted >= 8 && planned * 4 >= attempted * 3,
        "planned {planned}, failed {failed} of {attempted}"
    );
}

#[test]
fn impossible_goals_fail_clearly_and_within_the_deadline() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let home = robot.named_pose("init").unwrap().to_vec();
    let hand = robot.grasp_pose(&home).unwrap().translation.vector;
    // A goal inside an obstacle.
    let world = CollisionWorld::new(
        robot.clone(),
        &aad_tests::env(vec![
            aad_tests::table(-0.1),
            cuboid("block", [0.1, 0.1, 0.1], [hand.x, hand.y, hand.z]),
        ]),
    )
    .unwrap();
    let mut q = home.clone();
    q[0] = 0.6;
    let err = rrt_connect(&world, &q, &home, &PlanOptions::default()).unwrap_err();
    assert!(matches!(err, PlanError::GoalInCollision), "{err}");
    // A problem whose straight line is blocked, with a deadline too short to solve it: the
    // planner stops at the deadline with `NoPath`, never hangs.
    let post = cuboid("post", [0.02, 0.02, 0.3], [hand.x, hand.y, hand.z]);
    let world = CollisionWorld::new(
        robot.clone(),
        &aad_tests::env(vec![aad_tests::table(-0.1), post]),
    )
    .unwrap();
    let (mut a, mut b) = (home.clone(), home.clone());
    a[0] = 0.5;
    b[0] = -0.5;
    let t0 = Instant::now();
    let opts = PlanOptions {
        timeout: Duration::from_micros(200),
        max_iterations: usize::MAX,
        ..PlanOptions::default()
    };
    let err = rrt_connect(&world, &a, &b, &opts).unwrap_err();
    assert!(matches!(err, PlanError::NoPath { .. }), "{err}");
    println!(
        "stopped after {:?} with a deadline of 200 µs (kept to: the planning benchmark)",
        t0.elapsed()
    );
    // The same problem with a real deadline is solved.
    let p = rrt_connect(&world, &a, &b, &PlanOptions::default()).unwrap();
    assert_dense_free(&world, &p.path);
    // Bad input is an input error.
    assert!(matches!(
        rrt_connect(&world, &home[..6], &home, &PlanOptions::default()),
        Err(PlanError::Input(_))
    ));
}

#[test]
fn a_margin_grows_the_obstacles_for_checks_only() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let home = robot.named_pose("init").unwrap().to_vec();
    let free_at = |top: f64| {
        CollisionWorld::new(robot.clone(), &aad_tests::env(vec![aad_tests::table(top)]))
            .unwrap()
            .is_valid(&home)
            .unwrap()
    };
    // The table height where the fingers at `home` first touch it (bisection to 0.01 mm).
    let (mut lo, mut hi) = (-0.2, 0.0);
    assert!(free_at(lo) && !free_at(hi));
    while hi - lo > 1e-5 {
        let mid = 0.5 * (lo + hi);
        if free_at(mid) { lo = mid } else { hi = mid }
    }
    // 4 mm below that: free exactly, in collision with a 5 mm margin, free with 3 mm.
    let env = aad_tests::env(vec![aad_tests::table(lo - 0.004)]);
    assert!(
        CollisionWorld::new(robot.clone(), &env)
            .unwrap()
            .is_valid(&home)
            .unwrap()
    );
    let all = |_: &str| true;
    let grown = CollisionWorld::with_margin(robot.clone(), &env, 0.005, all).unwrap();
    assert!(!grown.is_valid(&home).unwrap());
    assert!(
        grown
            .contacts(&home)
            .unwrap()
            .iter()
            .all(|c| c.b == "table")
    );
    assert!(
        CollisionWorld::with_margin(robot.clone(), &env, 0.003, all)
            .unwrap()
            .is_valid(&home)
            .unwrap()
    );
    // An obstacle left out of the growth keeps its exact shape.
    assert!(
        CollisionWorld::with_margin(robot.clone(), &env, 0.005, |n| n != "table")
            .unwrap()
            .is_valid(&home)
            .unwrap()
    );
    assert!(CollisionWorld::with_margin(robot, &env, -1.0, all).is_err());
}
