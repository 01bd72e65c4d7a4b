//! End-to-end tests of the `aad-robot` binary: JSON in, JSON out, clear errors, exit codes.

#![allow(clippy::unwrap_used)]

use std::process::Command;

fn run(args: &[&str]) -> (i32, serde_json::Value) {
    let out = Command::new(env!("CARGO_BIN_EXE_aad-robot"))
        .env(
            "AAD_ASSETS_DIR",
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"),
        )
        .args(args)
        .output()
        .expect("run aad-robot");
    let stdout = String::from_utf8(out.stdout).expect("utf-8");
    let json = serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("not json ({e}): {stdout}"));
    (out.status.code().unwrap_or(-1), json)
}

fn scene_file(name: &str, json: &str) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("aad-robot-{}-{name}.json", std::process::id()));
    std::fs::write(&path, json).expect("write scene");
    path
}

#[test]
fn fk_then_ik_round_trips_through_json() {
    let (code, fk) = run(&["fk", "--joints", "init", "--all-links"]);
    assert_eq!(code, 0, "{fk}");
    assert_eq!(fk["grasp_link"], "LARM_GRASP_Link");
    assert!(fk["links"]["LARM_JOINT5_Link"]["position"].is_array());
    let pose = fk["grasp_pose"].to_string();
    let (code, ik) = run(&["ik", "--pose", &pose, "--max-solutions", "3", "--seed", "1"]);
    assert_eq!(code, 0, "{ik}");
    assert_eq!(ik["found"], true);
    let sols = ik["solutions"].as_array().expect("solutions");
    assert!(!sols.is_empty());
    for s in sols {
        assert!(s["position_error"].as_f64().expect("number") <= 1e-4);
        // Each solution's FK lands on the same pose.
        let q = s["joints"].to_string();
        let (_, back) = run(&["fk", "--joints", &q]);
        let a = back["grasp_pose"]["position"].as_array().expect("position");
        let b = fk["grasp_pose"]["position"].as_array().expect("position");
        for (x, y) in a.iter().zip(b) {
            assert!((x.as_f64().expect("x") - y.as_f64().expect("y")).abs() < 2e-4);
        }
    }
}

#[test]
fn check_names_the_colliding_pairs() {
    // The README's example scene: a table at waist height.
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/hiro/examples/table-at-waist.json"
    );
    let (code, out) = run(&["check", "--joints", "init", "--scene", scene]);
    assert_eq!(code, 0, "{out}");
    assert_eq!(out["valid"], false);
    let contacts = out["contacts"].as_array().expect("contacts");
    assert!(
        contacts
            .iter()
            .all(|c| c["b"] == "table" && c["environment"] == true),
        "{out}"
    );
    assert!(
        contacts
            .iter()
            .any(|c| c["a"].as_str().expect("a").starts_with("LHAND_JOINT")),
        "{out}"
    );
    let (code, out) = run(&["check", "--joints", "home"]);
    assert_eq!(code, 0);
    assert_eq!(out["valid"], true);
    assert!(out["closest"]["distance"].as_f64().expect("distance") > 0.0);
}

#[test]
fn bad_input_is_a_json_error_naming_the_field() {
    for (args, needle) in [
        (
            vec!["fk", "--joints", "[0, 0, 0]"],
            "expected 7 joint values, got 3",
        ),
        (
            vec!["fk", "--joints", "[0, 0, 0, 0, 0, 0, \"x\"]"],
            "joints",
        ),
        (
            vec!["fk", "--joints", "[0, 0, 0, 0.5, 0, 0, 0]"],
            "LARM_JOINT2",
        ),
        (
            vec![
                "ik",
                "--pose",
                r#"{"position": [0.3, 0.1, 0.0], "orientation": [0, 0, 0, 3]}"#,
            ],
            "pose.orientation",
        ),
        (vec!["ik", "--pose", r#"{"position": [0.3, 0.1]}"#], "pose"),
        (vec!["acm", "--samples", "0"], "samples"),
    ] {
        let (code, out) = run(&args);
        assert_eq!(code, 2, "{args:?}: {out}");
        let msg = out["error"]
            .as_str()
            .unwrap_or_else(|| panic!("{args:?}: {out}"));
        assert!(msg.contains(needle), "{args:?}: {msg}");
    }
    let bad = scene_file(
        "bad",
        r#"{"obstacles": [{"name": "b", "shape": {"type": "cylinder", "dimensions": [0.1, -1]},
            "pose": {"position": [0.4, 0, 0], "orientation": [0, 0, 0, 1]}}]}"#,
    );
    let (code, out) = run(&[
        "check",
        "--joints",
        "init",
        "--scene",
        bad.to_str().expect("path"),
    ]);
    assert_eq!(code, 2);
    assert!(
        out["error"]
            .as_str()
            .expect("error")
            .contains("obstacles[0].shape.dimensions[1]"),
        "{out}"
    );
}

#[test]
fn an_unreachable_pose_exits_1_with_no_solutions() {
    let (code, out) = run(&[
        "ik",
        "--pose",
        r#"{"position": [1.5, 0, 0], "orientation": [0, 0, 0, 1]}"#,
        "--attempts",
        "4",
    ]);
    assert_eq!(code, 1, "{out}");
    assert_eq!(out["found"], false);
}

#[test]
fn the_reference_urdf_with_its_meshes_is_checked() {
    // `aad-robot --urdf HiroNX.urdf --package-path …`: the reference description with its own
    // COLLADA meshes (skipped with a reason when ../shared is absent).
    let shared = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared"));
    let hiro = shared.join("reference/hiro/rtmros_hironx");
    if !hiro.is_dir() {
        println!(
            "skipping the_reference_urdf_with_its_meshes_is_checked: {} not found",
            hiro.display()
        );
        return;
    }
    let urdf = hiro.join("hironx_moveit_config/models/HiroNX.urdf");
    let cache = std::env::temp_dir().join(format!("aad-robot-mesh-cache-{}", std::process::id()));
    let flags = [
        "--urdf",
        urdf.to_str().unwrap(),
        "--package-path",
        hiro.to_str().unwrap(),
        "--mesh-cache",
        cache.to_str().unwrap(),
    ];
    let mut args: Vec<&str> = flags.to_vec();
    args.extend(["check", "--joints", "home"]);
    let (code, out) = run(&args);
    assert_eq!(code, 0, "{out}");
    assert_eq!(out["valid"], true, "{out}");
    let mut args: Vec<&str> = flags.to_vec();
    args.extend(["fk", "--joints", "home"]);
    let (code, fk) = run(&args);
    assert_eq!(
        (code, fk["grasp_link"].as_str()),
        (0, Some("LARM_GRASP_Link")),
        "{fk}"
    );
    // Without the package path the mesh is not found, and the error says where to look.
    let (code, out) = run(&[
        "--urdf",
        urdf.to_str().unwrap(),
        "check",
        "--joints",
        "home",
    ]);
    assert_eq!(code, 2);
    assert!(
        out["error"].as_str().unwrap().contains("package path"),
        "{out}"
    );
}
