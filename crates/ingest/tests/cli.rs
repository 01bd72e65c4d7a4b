//! End-to-end tests of the `aad-ingest` binary: plan a random scene and a scene file, report over
//! a few scenes, clear errors.

#![allow(clippy::unwrap_used)]

use std::process::Command;

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_aad-ingest"))
        .env(
            "AAD_ASSETS_DIR",
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"),
        )
        .args(args)
        .output()
        .expect("run aad-ingest");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("utf-8"),
    )
}

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not json ({e}): {s}"))
}

#[test]
fn plan_prints_timed_trajectories_with_their_statistics() {
    let (code, out) = run(&["plan", "--condition", "2", "--seed", "4"]);
    assert_eq!(code, 0, "{out}");
    let v = json(&out);
    let grasps = v["grasps"].as_array().unwrap();
    assert!(!grasps.is_empty());
    assert!(v["planned"].as_u64().unwrap() >= 1, "{out}");
    assert!(v["collision_checks"].as_u64().unwrap() > 0);
    assert!(v["total_ms"].as_f64().unwrap() > 0.0);
    let planned = grasps.iter().find(|g| g["outcome"] == "planned").unwrap();
    let t = &planned["trajectory"];
    assert_eq!(t["joint_names"][0], "CHEST_JOINT0");
    let points = t["points"].as_array().unwrap();
    assert!(points.len() >= 3);
    assert_eq!(points[0]["time_from_start"], 0.0);
    assert_eq!(points[0]["positions"], v["start"]);
    for key in ["rrt_ms", "collision_checks", "path_length_before_shortcut"] {
        assert!(planned["stats"][key].is_number(), "{key}");
    }
    assert!(
        planned["goal_pose"]["orientation"]
            .as_array()
            .unwrap()
            .len()
            == 4
    );
    // Failed candidates say why.
    for g in grasps.iter().filter(|g| g["outcome"] != "planned") {
        assert!(g["message"].is_string(), "{g}");
    }
    // The same scene from a file gives the same trajectories.
    let path = std::env::temp_dir().join(format!("aad-ingest-{}.json", std::process::id()));
    std::fs::write(&path, v["scene"].to_string()).unwrap();
    let (code, again) = run(&["plan", "--scene", path.to_str().unwrap(), "--seed", "4"]);
    assert_eq!(code, 0, "{again}");
    assert_eq!(
        json(&again)["grasps"][0]["trajectory"],
        v["grasps"][0]["trajectory"]
    );
}

#[test]
fn report_counts_every_target_once() {
    let (code, out) = run(&["report", "--scenes", "3", "--seed", "10", "--json"]);
    assert_eq!(code, 0, "{out}");
    let v = json(&out);
    let total: u64 = v["outcomes"]
        .as_object()
        .unwrap()
        .values()
        .map(|c| c.as_u64().unwrap())
        .sum();
    assert_eq!(total, v["targets"].as_u64().unwrap());
    let planned = v["outcomes"]["planned"].as_u64().unwrap_or(0);
    assert_eq!(
        v["per_planned_target"]["total_ms"]["n"].as_u64().unwrap(),
        planned
    );
    // The table form prints the same figures.
    let (code, table) = run(&["report", "--scenes", "3", "--seed", "10"]);
    assert_eq!(code, 0);
    assert!(
        table.contains("rrt_ms") && table.contains("failures"),
        "{table}"
    );
}

#[test]
fn bad_input_is_a_json_error_naming_the_field() {
    for (args, needle) in [
        (
            vec!["plan", "--condition", "2", "--start", "[0, 1]"],
            "start: expected 7",
        ),
        (
            vec!["plan", "--condition", "2", "--start", "sideways"],
            "--start",
        ),
        (vec!["plan", "--condition", "9"], "condition"),
        (
            vec!["plan", "--scene", "/nonexistent/scene.json"],
            "cannot read",
        ),
    ] {
        let (code, out) = run(&args);
        assert_eq!(code, 2, "{args:?}: {out}");
        let err = json(&out)["error"].as_str().unwrap().to_string();
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn query_answers_a_stored_scene_from_the_database_in_every_mode() {
    let dir = std::env::temp_dir().join(format!("aad-cli-query-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let db = dir.join("a.sqlite");
    let db = db.to_str().unwrap();
    let (code, out) = run(&[
        "generate",
        "--condition",
        "2",
        "--count",
        "6",
        "--seed",
        "20",
        "--db",
        db,
    ]);
    assert_eq!(code, 0, "{out}");
    // The first scene of that run that has an entry is a seed the generator kept.
    let seed = (20..40)
        .find(|s| {
            let (_, out) = run(&["plan", "--condition", "2", "--seed", &s.to_string()]);
            json(&out)["planned"].as_u64().unwrap_or(0) > 0
        })
        .unwrap()
        .to_string();
    for mode in ["paper", "swept", "verified"] {
        let (code, out) = run(&[
            "query",
            "--db",
            db,
            "--condition",
            "2",
            "--seed",
            &seed,
            "--mode",
            mode,
        ]);
        assert_eq!(code, 0, "{out}");
        let v = json(&out);
        assert_eq!(v["entries"], 6);
        let answers = v["answers"].as_array().unwrap();
        let hit = answers
            .iter()
            .find(|a| a["outcome"] == "retrieved")
            .unwrap_or_else(|| panic!("{mode}: {out}"));
        assert_eq!(hit["diagnostics"]["mode"], mode);
        assert!(hit["answer"]["entry"].as_i64().unwrap() >= 1);
        assert_eq!(hit["answer"]["checked"], mode == "verified");
        let points = hit["answer"]["trajectory"]["points"].as_array().unwrap();
        assert!(points.len() >= 2);
        assert!(hit["diagnostics"]["total_time"].as_f64().unwrap() > 0.0);
        assert!(
            hit["diagnostics"]["retrieval"]["after_pose_filter"]
                .as_u64()
                .unwrap()
                >= 1
        );
    }
    for (args, field) in [
        (vec!["--mode", "fast"], "mode"),
        (vec!["--candidate", "99"], "--candidate"),
        (vec!["--start", "[0,0]"], "start"),
    ] {
        let mut all = vec!["query", "--db", db, "--condition", "2", "--seed", &seed];
        all.extend(args);
        let out = Command::new(env!("CARGO_BIN_EXE_aad-ingest"))
            .env(
                "AAD_ASSETS_DIR",
                concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"),
            )
            .args(&all)
            .output()
            .unwrap();
        assert!(!out.status.success());
        let text = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(text.contains(field), "{all:?}: {text}");
    }
}

#[test]
fn plans_on_the_reference_urdf_with_its_meshes() {
    // `aad-ingest --urdf HiroNX.urdf --package-path …`: the reference description with its own
    // COLLADA meshes plans a scene (skipped with a reason when ../shared is absent).
    let shared = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared"));
    let hiro = shared.join("reference/hiro/rtmros_hironx");
    if !hiro.is_dir() {
        println!(
            "skipping plans_on_the_reference_urdf_with_its_meshes: {} not found",
            hiro.display()
        );
        return;
    }
    let urdf = hiro.join("hironx_moveit_config/models/HiroNX.urdf");
    let cache = std::env::temp_dir().join(format!("aad-ingest-mesh-cache-{}", std::process::id()));
    let (code, out) = run(&[
        "--urdf",
        urdf.to_str().unwrap(),
        "--package-path",
        hiro.to_str().unwrap(),
        "--mesh-cache",
        cache.to_str().unwrap(),
        "--acm-samples",
        "20000",
        "plan",
        "--condition",
        "2",
        "--seed",
        "4",
    ]);
    assert_eq!(code, 0, "{out}");
    let v = json(&out);
    assert!(v["planned"].as_u64().unwrap() >= 1, "{out}");
}
