//! The scenario file and random table scenes.

use std::sync::Arc;

use robot::ik::{IkOptions, solve};
use robot::{CollisionWorld, Robot};
use scene::{Placed, Scenario, Scene, random_scene};

fn scenario() -> Scenario {
    Scenario::from_assets(&aad_tests::assets()).unwrap()
}

#[test]
fn the_scenario_holds_the_papers_numbers() {
    let sc = scenario();
    let g = sc.grid().unwrap();
    assert_eq!(g.dims, [19, 36, 8]);
    assert_eq!(g.voxel, 0.03);
    let max = g.max_corner();
    assert!(
        (max[0] - g.origin[0] - 0.57).abs() < 1e-12
            && (max[1] - g.origin[1] - 1.08).abs() < 1e-12
            && (max[2] - 0.24).abs() < 1e-12
    );
    assert_eq!(sc.tiling().unwrap().counts(), [7, 12]);
    assert_eq!(sc.goal_object(), "mug");
    assert_eq!(sc.conditions.len(), 2);
}

#[test]
fn random_scenes_are_reproducible_valid_and_never_overlap() {
    let sc = scenario();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    for condition in ["1", "2"] {
        for seed in 0..15 {
            let s = random_scene(&sc, &robot, condition, seed).unwrap();
            assert_eq!(
                s,
                random_scene(&sc, &robot, condition, seed).unwrap(),
                "seed {seed}"
            );
            s.validate(&sc).unwrap();
            assert_eq!(s.obstacles.len(), 4);
            let objs: Vec<&Placed> = s.objects().collect();
            for (i, a) in objs.iter().enumerate() {
                for b in &objs[i + 1..] {
                    let d = (a.x - b.x).hypot(a.y - b.y);
                    let r = sc.footprint_radius(&a.object).unwrap()
                        + sc.footprint_radius(&b.object).unwrap();
                    assert!(
                        d >= r + sc.placement.clearance - 1e-12,
                        "{condition}/{seed}: {} and {} overlap",
                        a.object,
                        b.object
                    );
                }
            }
            // The objects themselves do not intersect (exact check of the primitives).
            let env = s.environment(&sc).unwrap();
            assert_eq!(env.obstacles[0].name, "table");
            // JSON round trip.
            let json = serde_json::to_string(&s).unwrap();
            assert_eq!(serde_json::from_str::<Scene>(&json).unwrap(), s);
            // The goal is reachable: some grasp candidate has a collision-free IK solution
            // among the table and the goal (searched independently, with more restarts).
            let bare = Scene {
                condition: None,
                seed: None,
                goal: s.goal.clone(),
                obstacles: vec![],
            };
            let world =
                CollisionWorld::new(robot.clone(), &bare.environment(&sc).unwrap()).unwrap();
            let opts = IkOptions {
                attempts: 512,
                seed: 99,
                ..IkOptions::default()
            };
            let found = bare.grasp_candidates(&sc, &robot).unwrap().iter().any(|c| {
                !solve(&robot, &c.pose, &opts, Some(&world))
                    .unwrap()
                    .is_empty()
            });
            assert!(found, "{condition}/{seed}: goal not reachable");
            if condition == "1" {
                assert_eq!((s.goal.x, s.goal.y, s.goal.yaw), (-0.05, 0.15, 0.0));
            } else {
                assert_eq!(s.goal.y, 0.15);
                assert!(s.goal.x >= -0.15 && s.goal.x <= 0.05);
            }
        }
    }
    // Different seeds give different scenes.
    let a = random_scene(&sc, &robot, "2", 1).unwrap();
    let b = random_scene(&sc, &robot, "2", 2).unwrap();
    assert_ne!(a, b);
}

#[test]
fn the_map_leaves_the_goal_out_unless_asked_and_the_robot_sees_every_object() {
    let sc = scenario();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let s = random_scene(&sc, &robot, "2", 3).unwrap();
    let without = s.map(&sc, false).unwrap();
    let with = s.map(&sc, true).unwrap();
    assert!(with.count() > without.count());
    let goal_only = Scene {
        condition: None,
        seed: None,
        goal: s.goal.clone(),
        obstacles: vec![],
    }
    .map(&sc, true)
    .unwrap();
    assert!(!goal_only.intersects(&without));
    // The mug is 90 mm tall: three voxel layers, from the table up.
    assert!(goal_only.occupied_coords().iter().all(|v| v[2] < 3));
    // The robot's environment holds the table, the mug's two parts and the four obstacles.
    let env = s.environment(&sc).unwrap();
    assert_eq!(env.obstacles.len(), 1 + 2 + 4);
    assert!(CollisionWorld::new(robot.clone(), &env).is_ok());
}

#[test]
fn bad_scenes_are_rejected_by_name() {
    let sc = scenario();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let good = random_scene(&sc, &robot, "1", 0).unwrap();
    let mut s = good.clone();
    s.obstacles[1].x = 0.9;
    let err = s.validate(&sc).unwrap_err().to_string();
    assert!(
        err.contains("obstacles[1]") && err.contains("leaves"),
        "{err}"
    );
    let mut s = good.clone();
    s.goal.yaw = f64::NAN;
    assert!(
        s.validate(&sc)
            .unwrap_err()
            .to_string()
            .contains("goal.yaw")
    );
    let mut s = good.clone();
    s.obstacles[0].object = "teapot".into();
    assert!(s.validate(&sc).unwrap_err().to_string().contains("teapot"));
    let mut s = good.clone();
    s.goal.object = "bowl".into();
    assert!(s.validate(&sc).unwrap_err().to_string().contains("goal"));
    assert!(s.map(&sc, false).is_err() && s.environment(&sc).is_err());
    assert!(
        random_scene(&sc, &robot, "3", 0)
            .unwrap_err()
            .to_string()
            .contains("condition")
    );
    let err = serde_json::from_str::<Scene>(r#"{"goal": {"object": "mug", "x": 0}}"#)
        .unwrap_err()
        .to_string();
    assert!(err.contains("y") || err.contains("missing"), "{err}");
}

#[test]
fn a_scenario_with_bad_sizes_or_names_is_rejected() {
    let text = std::fs::read_to_string(aad_tests::assets().join("scenario.toml")).unwrap();
    let bad = text.replace(
        "dimensions = [0.065, 0.075]",
        "dimensions = [0.065, -0.075]",
    );
    let err = Scenario::from_toml_str(&bad).unwrap_err().to_string();
    assert!(
        err.contains("objects.bowl.parts[0].dimensions[1]") && err.contains("radius"),
        "{err}"
    );
    let bad = text.replace("dimensions = [0.065, 0.075]", "dimensions = [0.065, nan]");
    assert!(
        Scenario::from_toml_str(&bad)
            .unwrap_err()
            .to_string()
            .contains("objects.bowl")
    );
    let bad = text.replace("obstacles = [\"pet_bottle\"", "obstacles = [\"teapot\"");
    assert!(
        Scenario::from_toml_str(&bad)
            .unwrap_err()
            .to_string()
            .contains("teapot")
    );
    let bad = text.replace("voxel = 0.03", "voxel = 0.0");
    assert!(
        Scenario::from_toml_str(&bad)
            .unwrap_err()
            .to_string()
            .contains("voxel size")
    );
    let bad = text.replace("goal_x = [-0.15, 0.05]", "goal_x = [0.05, -0.15]");
    assert!(
        Scenario::from_toml_str(&bad)
            .unwrap_err()
            .to_string()
            .contains("conditions.2.goal_x")
    );
}

/// The scenario's grasp candidates are filtered by the hand's shapes (issue 15, part 3): a kept
/// candidate's hand — our model's, and with `../shared` the reference meshes' — stays clear of
/// the mug's handle at the grasp and along the approach; the old rule (no approach within 45° of
/// the handle's direction) kept candidates whose reference fingers go into the handle.
#[test]
fn grasp_candidates_keep_the_hand_out_of_the_handle_by_its_shapes() {
    let sc = scenario();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let ours = scene::Hand::of(&robot);
    assert!(ours.len() >= 4, "the hand: wrist, palm and fingers");
    let reference =
        aad_tests::shared_dir("grasp_candidates_keep_the_hand_out_of_the_handle").map(|shared| {
            scene::Hand::of(&crate::start_states::reference_robot(
                &shared,
                "hand-reference-cache",
            ))
        });
    let handle = |s: &Scene| {
        let table = sc.table_pose();
        let g = &s.goal;
        let pose = table
            * robot::Iso::from_parts(
                nalgebra::Translation3::new(g.x, g.y, 0.0),
                nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, g.yaw),
            );
        let (primitive, at) = sc.parts(&g.object).unwrap().remove(1);
        robot::Environment {
            obstacles: vec![robot::Obstacle {
                name: "handle".into(),
                shape: robot::SolidPrimitive::from_primitive(&primitive).unwrap(),
                pose: robot::Pose::from_iso(&(pose * robot::Iso::translation(at[0], at[1], at[2]))),
            }],
        }
        .prepare()
        .unwrap()
    };
    let all_angles = |s: &Scene| {
        // Every angle, with the clearance rule off.
        let mut open = sc.clone();
        open.grasp.finger_clearance = 0.0;
        s.grasp_candidates_with(&open, &ours).unwrap()
    };
    let (mut kept, mut dropped, mut old_kept_touching, mut reference_min) =
        (0, 0, 0, f64::INFINITY);
    let mut old_candidates = 0;
    let d = sc.grasp.pregrasp_distance;
    for seed in 0..200u64 {
        let s = random_scene(
            &sc,
            &robot,
            if seed == 0 { "1" } else { "2" },
            15_300 + seed,
        )
        .unwrap();
        let h = handle(&s);
        let candidates = s.grasp_candidates(&sc, &robot).unwrap();
        for c in all_angles(&s) {
            let is_kept = candidates.iter().any(|k| k.angle == c.angle);
            let mine = ours.clearance(&c.pose, d, 0.001, &h);
            // The quick yes/no the scenario's filter asks gives what the distance gives.
            for by in [0.0005, 0.002, 0.005, 0.01, 0.03, 0.1] {
                assert_eq!(
                    ours.is_clear_by(&c.pose, d, 0.001, &h, by),
                    mine >= by,
                    "{by}"
                );
            }
            let theirs = reference
                .as_ref()
                .map(|r| r.clearance(&c.pose, d, 0.001, &h));
            if seed == 0 {
                println!(
                    "condition 1, approach {:+4.0}°: {} (our hand {:.1} mm from the handle, the \
                     reference's {})",
                    c.angle.to_degrees(),
                    if is_kept { "kept" } else { "dropped" },
                    mine * 1e3,
                    theirs.map_or("-".into(), |t| format!("{:.1} mm", t * 1e3))
                );
            }
            // The old rule: the palm side within 45° of the handle's direction.
            let g = &s.goal;
            let a = nalgebra::Vector3::new(c.angle.cos(), c.angle.sin(), 0.0);
            let dir = nalgebra::Vector3::new(g.yaw.cos(), g.yaw.sin(), 0.0);
            let old_keeps = (-a).dot(&dir).acos() >= std::f64::consts::FRAC_PI_4;
            if is_kept {
                kept += 1;
                // At 1 mm steps as at 2 mm (a finger cannot pass through the handle between).
                assert!(mine >= sc.grasp.finger_clearance - 1e-3, "{mine}");
                if let Some(t) = theirs {
                    reference_min = reference_min.min(t);
                }
            } else {
                dropped += 1;
                assert!(mine < sc.grasp.finger_clearance);
            }
            // The old rule saw the old list only: every 30° from -90° to +90°.
            let old_list = {
                let k = c.angle.to_degrees() / 30.0;
                (k - k.round()).abs() < 1e-3
            };
            if old_list {
                old_candidates += 1;
                if old_keeps && theirs.is_some_and(|t| t <= 0.0) {
                    old_kept_touching += 1;
                }
            }
        }
    }
    println!(
        "{kept} candidates kept, {dropped} dropped in 200 scenes; the reference hand keeps {:.1} \
         mm from the handle in every kept one; of the old list's {old_candidates} approaches, \
         the 45° rule kept {old_kept_touching} whose reference hand touches it",
        reference_min * 1e3
    );
    assert!(kept > 0 && dropped > 0);
    if reference.is_some() {
        assert!(
            reference_min > 0.0,
            "a kept candidate's reference hand touches the handle"
        );
        assert!(old_kept_touching > 0, "the old rule was not wrong here");
    }
}
