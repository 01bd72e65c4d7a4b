//! Forward kinematics, the Jacobian and inverse kinematics of the planning group.

use std::sync::Arc;

use aad_tests::random_q;
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::ik::{IkOptions, solve};
use robot::{CollisionWorld, Environment, Robot};

#[test]
fn group_fk_equals_full_model_fk() {
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..500 {
        let q = random_q(&robot, &mut rng);
        let fast = robot.fk(&q).unwrap();
        let full = robot.model().link_poses(&robot.full_configuration(&q));
        for (l, (a, b)) in fast.iter().zip(&full).enumerate() {
            let dp = (a.translation.vector - b.translation.vector).norm();
            assert!(
                dp < 1e-12 && a.rotation.angle_to(&b.rotation) < 1e-9,
                "link {l}"
            );
        }
    }
}

#[test]
fn grasp_frame_sits_between_the_fingers_and_approaches_along_minus_x_of_j5() {
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    let q = robot.named_pose("init").unwrap();
    let poses = robot.fk(q).unwrap();
    let m = robot.model();
    let j5 = poses[m.link_id("LARM_JOINT5_Link").unwrap()];
    let grasp = robot.grasp_pose(q).unwrap();
    let approach = grasp.rotation * Vector3::z();
    let j5_minus_x = j5.rotation * -Vector3::x();
    assert!((approach - j5_minus_x).norm() < 1e-12);
    // At HIRO's initial pose the hand points straight down (NOTES.md §3).
    assert!(
        (approach - Vector3::new(0.0, 0.0, -1.0)).norm() < 0.02,
        "{approach}"
    );
    // Halfway between the two distal finger links.
    let f1 = poses[m.link_id("LHAND_JOINT1_Link").unwrap()]
        .translation
        .vector;
    let f3 = poses[m.link_id("LHAND_JOINT3_Link").unwrap()]
        .translation
        .vector;
    let mid_offset = grasp.inverse() * nalgebra::Point3::from((f1 + f3) / 2.0);
    assert!(
        mid_offset.x.abs() < 1e-9 && mid_offset.y.abs() < 1e-9,
        "{mid_offset}"
    );
}

#[test]
fn jacobian_matches_finite_differences() {
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let h = 1e-6;
    for _ in 0..100 {
        let mut q = random_q(&robot, &mut rng);
        for (v, l) in q.iter_mut().zip(&robot.group().limits) {
            *v = v.clamp(l.lower + 2.0 * h, l.upper - 2.0 * h);
        }
        let jac = robot.jacobian(&q).unwrap();
        let t0 = robot.grasp_pose(&q).unwrap();
        for k in 0..robot.dof() {
            let mut qk = q.clone();
            qk[k] += h;
            let t1 = robot.grasp_pose(&qk).unwrap();
            let dv = (t1.translation.vector - t0.translation.vector) / h;
            let dw = (t1.rotation * t0.rotation.inverse()).scaled_axis() / h;
            for r in 0..3 {
                assert!((jac[(r, k)] - dv[r]).abs() < 1e-5, "linear {r},{k}");
                assert!((jac[(r + 3, k)] - dw[r]).abs() < 1e-5, "angular {r},{k}");
            }
        }
    }
}

#[test]
fn ik_round_trip_on_1000_random_collision_free_configurations() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let world = CollisionWorld::new(robot.clone(), &Environment::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (mut tried, mut solved) = (0, 0);
    let opts = IkOptions::default();
    while tried < 1000 {
        let q = random_q(&robot, &mut rng);
        if !world.is_valid(&q).unwrap() {
            continue;
        }
        tried += 1;
        let target = robot.grasp_pose(&q).unwrap();
        let sols = solve(
            &robot,
            &target,
            &IkOptions {
                seed: tried,
                ..opts.clone()
            },
            None,
        )
        .unwrap();
        if let Some(s) = sols.first() {
            // Independently re-check the returned solution.
            let got = robot.grasp_pose(&s.joints).unwrap();
            assert!((got.translation.vector - target.translation.vector).norm() <= 1e-4);
            assert!(got.rotation.angle_to(&target.rotation) <= 0.1f64.to_radians());
            robot.validate("solution", &s.joints).unwrap();
            solved += 1;
        }
    }
    println!("ik round trip: {solved}/{tried}");
    assert!(solved >= 990, "solved {solved} of {tried}");
}

#[test]
fn ik_returns_distinct_collision_free_solutions_and_is_reproducible() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let world =
        CollisionWorld::new(robot.clone(), &aad_tests::env(vec![aad_tests::table(-0.1)])).unwrap();
    let target = robot.grasp_pose(robot.named_pose("init").unwrap()).unwrap();
    let opts = IkOptions {
        max_solutions: 4,
        seed: 9,
        ..IkOptions::default()
    };
    let a = solve(&robot, &target, &opts, Some(&world)).unwrap();
    let b = solve(&robot, &target, &opts, Some(&world)).unwrap();
    assert_eq!(a, b, "same seed, same answer");
    assert!(
        a.len() >= 2,
        "a 7-joint arm has many solutions, got {}",
        a.len()
    );
    for (i, s) in a.iter().enumerate() {
        assert!(world.is_valid(&s.joints).unwrap());
        for t in &a[..i] {
            let far = s
                .joints
                .iter()
                .zip(&t.joints)
                .any(|(x, y)| (x - y).abs() > opts.distinct_threshold);
            assert!(far, "solutions {i} and an earlier one are not distinct");
        }
    }
}

#[test]
fn ik_out_of_reach_finds_nothing() {
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    let target = robot::Pose {
        position: [2.0, 0.0, 0.0],
        orientation: [0.0, 0.0, 0.0, 1.0],
    }
    .to_iso("target")
    .unwrap();
    let sols = solve(
        &robot,
        &target,
        &IkOptions {
            attempts: 8,
            ..IkOptions::default()
        },
        None,
    )
    .unwrap();
    assert!(sols.is_empty());
}

#[test]
fn the_model_and_worlds_are_shareable_between_threads() {
    fn shareable<T: Send + Sync>() {}
    shareable::<Robot>();
    shareable::<CollisionWorld>();
    shareable::<robot::RobotModel>();
    // And used concurrently: four threads check the same configurations against one world.
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let world = Arc::new(
        CollisionWorld::new(robot.clone(), &aad_tests::env(vec![aad_tests::table(-0.1)])).unwrap(),
    );
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let qs: Arc<Vec<Vec<f64>>> = Arc::new((0..500).map(|_| random_q(&robot, &mut rng)).collect());
    let expected: Vec<bool> = qs.iter().map(|q| world.is_valid(q).unwrap()).collect();
    let handles: Vec<_> = (0..4)
        .map(|_| {
            let (world, qs) = (world.clone(), qs.clone());
            std::thread::spawn(move || {
                qs.iter()
                    .map(|q| world.is_valid(q).unwrap())
                    .collect::<Vec<bool>>()
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), expected);
    }
}
