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
        let goal = s
            .grasp_candidates(&sc, &robot)
            .unwrap()
            .iter()
            .find_map(|c| {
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
        // Half the scenes with uniform samples only, half with a third of them growing the goal
        // tree about itself (a request's transit, `retrieval::VerifyOptions`).
        let opts = PlanOptions {
            seed,
            local_fraction: if seed % 2 == 0 { 0.0 } else { 0.3 },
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
        // Same seed, same path (the deadline only cuts a search short: the rerun gets one a
        // loaded machine cannot reach, so that it does the same iterations).
        let again = PlanOptions {
            timeout: std::time::Duration::from_secs(600),
            ..opts.clone()
        };
        assert_eq!(
            rrt_connect(&world, &home, &goal.joints, &again)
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
    // The same problem with a real deadline is solved; planned against the obstacles grown by
    // half the edge resolution, every edge is free of the exact ones at every state (an edge
    // checked at 1 cm against the exact post may clip it between two checked states).
    let grown = CollisionWorld::with_margin(
        robot.clone(),
        &aad_tests::env(vec![
            aad_tests::table(-0.1),
            cuboid("post", [0.02, 0.02, 0.3], [hand.x, hand.y, hand.z]),
        ]),
        robot::collision::DEFAULT_MOTION_RESOLUTION / 2.0,
        |_| true,
    )
    .unwrap();
    let p = rrt_connect(&grown, &a, &b, &PlanOptions::default()).unwrap();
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

/// A goal whose collision-free IK solutions the first, narrow search (32 restarts, the first
/// from `home`) misses is not answered `NO_IK_SOLUTION`: the server searches wider first and
/// says so (`diagnostics.ik_retried`). The goal is the grasp frame of a random configuration
/// free by 5 mm in a condition-2 scene, drawn until the narrow search fails for it.
#[test]
fn a_goal_the_first_ik_search_misses_is_found_by_the_wider_one() {
    use rand::SeedableRng;
    let assets = aad_tests::assets();
    let sc = Scenario::from_assets(&assets).unwrap();
    let robot = Arc::new(Robot::hiro(&assets).unwrap());
    let s = random_scene(&sc, &robot, "2", 15_001).unwrap();
    let env = s.environment(&sc).unwrap();
    let world = CollisionWorld::new(robot.clone(), &env).unwrap();
    // The planner's approach world: obstacles grown by half its 2 mm resolution.
    let approach = CollisionWorld::with_margin(robot.clone(), &env, 0.001, |_| true).unwrap();
    // As the server's first search for a request with seed 1 (the same restarts).
    let narrow = IkOptions {
        max_solutions: 1,
        seed: 1,
        initial: Some(robot.named_pose("home").unwrap().to_vec()),
        ..planner::GraspOptions::default().ik
    };
    let tip = robot.model().link_id("LARM_GRASP_Link").unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15_002);
    let mut drawn = 0;
    let goal = loop {
        drawn += 1;
        assert!(drawn < 5_000, "no goal the narrow search misses");
        let q = robot.random_configuration(&mut rng);
        if !world.is_clear_by(&q, 0.005).unwrap() {
            continue;
        }
        let pose = robot.fk(&q).unwrap()[tip];
        if solve(&robot, &pose, &narrow, Some(&approach))
            .unwrap()
            .is_empty()
        {
            break pose;
        }
    };
    println!("a goal the narrow IK search misses after {drawn} draws");
    let (objects, goal_object) = crate::server::request_parts(&sc, &s);
    let mut objects = objects;
    objects.extend(goal_object.into_iter().map(|o| wire::rest::SceneObject {
        name: o.name.trim_start_matches("goal/").to_string(),
        ..o
    }));
    let req = wire::rest::PlanRequest {
        seed: Some(1),
        deadline: Some(10.0),
        ..wire::rest::PlanRequest::new(
            wire::rest::Scene::Objects(objects),
            server::convert::rest_pose(&robot::Pose::from_iso(&goal)),
        )
    };
    let rt = tokio::runtime::Runtime::new().unwrap();
    let r = rt.block_on(async {
        let config = server::Config {
            seed_entries: 0,
            deadline: Duration::from_secs(10),
            ..server::Config::default()
        };
        let s = crate::server::start(&crate::server::fresh_dir("ik-retry"), config).await;
        let r = client::Client::http(&s.http).plan(&req).await.unwrap();
        s.stop().await;
        r
    });
    println!("{}: {}", r.outcome.name, r.diagnostics);
    // IK found: planned, or at worst no free approach or path (never NO_IK, never the deadline).
    assert!(
        ["SUCCESS", "PLANNING_FAILED"].contains(&r.outcome.name.as_str()),
        "{}: {}",
        r.outcome.name,
        r.outcome.message
    );
    assert_eq!(r.diagnostics["ik_retried"], true, "{}", r.diagnostics);
    if let Some(t) = &r.trajectory {
        assert!(crate::server::free_at_1mm(&robot, &req, t));
    }
}
