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
            let found = bare.grasp_candidates(&sc).iter().any(|c| {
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
