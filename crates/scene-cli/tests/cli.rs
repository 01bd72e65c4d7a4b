//! End-to-end tests of `aad-scene`.

#![allow(clippy::unwrap_used)]

use std::process::Command;

fn run(args: &[&str]) -> (i32, serde_json::Value) {
    let out = Command::new(env!("CARGO_BIN_EXE_aad-scene"))
        .env(
            "AAD_ASSETS_DIR",
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"),
        )
        .args(args)
        .output()
        .unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    (
        out.status.code().unwrap_or(-1),
        serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{e}: {stdout}")),
    )
}

#[test]
fn a_random_scene_round_trips_into_its_voxels() {
    let (code, scene) = run(&["random", "--condition", "2", "--seed", "5"]);
    assert_eq!(code, 0, "{scene}");
    assert_eq!(scene["obstacles"].as_array().unwrap().len(), 4);
    let (_, again) = run(&["random", "--condition", "2", "--seed", "5"]);
    assert_eq!(scene, again, "same seed, same scene");
    let path = std::env::temp_dir().join(format!("aad-scene-{}.json", std::process::id()));
    std::fs::write(&path, scene.to_string()).unwrap();
    let (code, v) = run(&["voxels", "--scene", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["dims"], serde_json::json!([19, 36, 8]));
    let occupied = v["occupied"].as_array().unwrap();
    assert_eq!(occupied.len() as u64, v["count"].as_u64().unwrap());
    assert!(!occupied.is_empty());
    assert!(v["goal_tile"]["ix"].is_u64());
    let (_, with_goal) = run(&["voxels", "--scene", path.to_str().unwrap(), "--with-goal"]);
    assert!(with_goal["count"].as_u64().unwrap() > v["count"].as_u64().unwrap());
}

#[test]
fn bad_scenes_are_json_errors() {
    let path = std::env::temp_dir().join(format!("aad-scene-bad-{}.json", std::process::id()));
    std::fs::write(
        &path,
        r#"{"goal": {"object": "mug", "x": 0.0, "y": 0.15, "yaw": 0.0},
        "obstacles": [{"object": "bowl", "x": 2.0, "y": 0.0, "yaw": 0.0}]}"#,
    )
    .unwrap();
    let (code, v) = run(&["voxels", "--scene", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(v["error"].as_str().unwrap().contains("obstacles[0]"), "{v}");
    let (code, v) = run(&["random", "--condition", "7", "--seed", "1"]);
    assert_eq!(code, 2);
    assert!(v["error"].as_str().unwrap().contains("condition"), "{v}");
}
