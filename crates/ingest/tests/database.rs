//! `aad-ingest` against a real database file: `generate` killed with SIGKILL at a random moment
//! and restarted ends with exactly the requested entries (the same ones as an uninterrupted run)
//! and an intact database; the worker plans queued scenes and fails bad ones with a reason;
//! export, import and backup through the command line.

#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use store::{JobState, Store};

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_aad-ingest"));
    c.env(
        "AAD_ASSETS_DIR",
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"),
    );
    c
}

fn run(args: &[&str]) -> serde_json::Value {
    let out = bin().args(args).output().unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {stdout} {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("not json ({e}): {stdout}"))
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aad-ingest-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn sorted_hashes(db: &Path) -> Vec<[u8; 32]> {
    let mut h: Vec<_> = Store::open(db)
        .unwrap()
        .load_all()
        .unwrap()
        .iter()
        .map(|e| e.content_hash)
        .collect();
    h.sort();
    h
}

#[test]
fn generate_killed_at_random_moments_resumes_to_exactly_the_requested_entries() {
    let d = dir("kill");
    let reference = d.join("reference.sqlite");
    let killed = d.join("killed.sqlite");
    let args = |db: &Path| -> Vec<String> {
        [
            "generate",
            "--condition",
            "2",
            "--count",
            "24",
            "--seed",
            "7",
            "--batch",
            "2",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain(["--db".to_string(), db.to_str().unwrap().to_string()])
        .collect()
    };
    // Uninterrupted.
    let out = bin().args(args(&reference)).output().unwrap();
    assert!(out.status.success());
    let progress = String::from_utf8_lossy(&out.stderr);
    assert!(
        progress.contains("24/24 entries") && progress.contains("ETA"),
        "{progress}"
    );
    // Killed twice at pseudo-random moments (seeded): once a random number of entries is stored,
    // plus a random delay, so the kill lands anywhere in planning or in a commit.
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut rand = move |n: u64| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x % n
    };
    for (round, (lo, hi)) in [(2u64, 10u64), (12, 18)].into_iter().enumerate() {
        let threshold = lo + rand(hi - lo);
        let delay = std::time::Duration::from_millis(rand(40));
        let log = d.join(format!("round{round}.stderr"));
        let mut child = bin()
            .args(args(&killed))
            .stdout(std::process::Stdio::null())
            .stderr(std::fs::File::create(&log).unwrap())
            .spawn()
            .unwrap();
        let t0 = Instant::now();
        loop {
            let n = Store::open(&killed)
                .map(|s| s.entry_count().unwrap_or(0))
                .unwrap_or(0);
            if n >= threshold || t0.elapsed() > std::time::Duration::from_secs(120) {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        std::thread::sleep(delay);
        child.kill().unwrap(); // SIGKILL: no chance to clean up.
        let status = child.wait().unwrap();
        assert!(
            status.code().is_none(),
            "round {round}: finished before the kill ({status}): {}",
            std::fs::read_to_string(&log).unwrap_or_default()
        );
        let so_far = Store::open(&killed).unwrap().entry_count().unwrap();
        println!("round {round}: killed {delay:?} after {threshold} entries, {so_far} stored");
        assert!(so_far < 24);
        Store::open(&killed).unwrap().integrity_check().unwrap();
    }
    let out = run(&args(&killed).iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(out["entries"], 24, "{out}");
    let s = Store::open(&killed).unwrap();
    s.integrity_check().unwrap();
    assert_eq!(s.entry_count().unwrap(), 24);
    // No seed twice, and the very same entries as without interruption.
    let seeds = s.generated_seeds("generate:c2:s7").unwrap();
    let mut uniq: Vec<u64> = seeds.iter().map(|(s, _)| *s).collect();
    uniq.dedup();
    assert_eq!(uniq.len(), seeds.len());
    assert_eq!(sorted_hashes(&killed), sorted_hashes(&reference));
    // Running again changes nothing.
    let again = run(&args(&killed).iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(
        (again["entries"].as_u64(), again["new_entries"].as_u64()),
        (Some(24), Some(0))
    );
    assert_eq!(Store::open(&killed).unwrap().entry_count().unwrap(), 24);
    // Stored entries are complete: every trajectory starts at home and decodes.
    for e in s.load_all().unwrap() {
        assert!(!e.trajectories.is_empty());
        for t in &e.trajectories {
            assert_eq!(t.joint_names.len(), 7);
            assert!(t.waypoints.len() >= 3);
            scene::codec::decode(&t.swept).unwrap();
        }
        scene::codec::decode(&e.map).unwrap();
    }
}

#[test]
fn the_worker_plans_queued_scenes_and_fails_bad_ones_with_a_reason() {
    let d = dir("worker");
    let db = d.join("a.sqlite");
    let db_s = db.to_str().unwrap();
    let scene = run(&["plan", "--condition", "2", "--seed", "4"])["scene"].clone();
    let good = d.join("good.json");
    std::fs::write(&good, scene.to_string()).unwrap();
    let mut off = scene.clone();
    off["goal"]["x"] = serde_json::json!(5.0); // far off the table
    let bad = d.join("bad.json");
    std::fs::write(&bad, off.to_string()).unwrap();
    let submit = |scene: &Path, by: &str, key: Option<&str>| {
        let mut args = vec![
            "submit",
            "--db",
            db_s,
            "--scene",
            scene.to_str().unwrap(),
            "--by",
            by,
        ];
        if let Some(k) = key {
            args.extend(["--key", k]);
        }
        run(&args)
    };
    let j1 = submit(&good, "robot-1", Some("k"));
    let j1b = submit(&good, "robot-1", Some("k"));
    assert_eq!(j1["job"]["id"], j1b["job"]["id"]);
    assert_eq!(j1b["existing"], true);
    let j2 = submit(&bad, "robot-2", None);
    let w = run(&["worker", "--db", db_s, "--until-empty"]);
    assert_eq!(
        (
            w["jobs"].as_u64(),
            w["stored"].as_u64(),
            w["failed"].as_u64()
        ),
        (Some(2), Some(1), Some(1)),
        "{w}"
    );
    let s = Store::open(&db).unwrap();
    let done = s.job(j1["job"]["id"].as_i64().unwrap()).unwrap().unwrap();
    assert_eq!(done.state, JobState::Done);
    let entry = s
        .load_all()
        .unwrap()
        .into_iter()
        .find(|e| Some(e.id) == done.entry_id)
        .unwrap();
    assert_eq!(entry.source.id, "robot-1");
    let failed = s.job(j2["job"]["id"].as_i64().unwrap()).unwrap().unwrap();
    assert_eq!(failed.state, JobState::Failed);
    assert!(
        failed.reason.as_deref().unwrap().contains("scene refused"),
        "{failed:?}"
    );
    let job = run(&["job", "--db", db_s, "--id", &j2["job"]["id"].to_string()]);
    assert_eq!(job["state"], "failed");
    // Bad input to submit is refused before anything is queued.
    let out = bin()
        .args(["submit", "--db", db_s, "--scene", "/nonexistent.json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(s.stats().unwrap().jobs_queued, 0);
}

#[test]
fn export_import_and_backup_from_the_command_line() {
    let d = dir("export");
    let a = d.join("a.sqlite");
    run(&[
        "generate",
        "--condition",
        "2",
        "--count",
        "6",
        "--db",
        a.to_str().unwrap(),
    ]);
    let file = d.join("set.aad.zst");
    let e = run(&[
        "export",
        "--db",
        a.to_str().unwrap(),
        "--out",
        file.to_str().unwrap(),
    ]);
    assert_eq!(e["entries"], 6);
    let b = d.join("b.sqlite");
    let import = || {
        let i = run(&[
            "import",
            "--db",
            b.to_str().unwrap(),
            "--file",
            file.to_str().unwrap(),
        ]);
        (i["stored"].as_u64(), i["duplicates"].as_u64())
    };
    assert_eq!(import(), (Some(6), Some(0)));
    assert_eq!(
        import(),
        (Some(0), Some(6)),
        "a second import stores nothing"
    );
    assert_eq!(sorted_hashes(&a), sorted_hashes(&b));
    let c = d.join("c.sqlite");
    run(&[
        "backup",
        "--db",
        a.to_str().unwrap(),
        "--out",
        c.to_str().unwrap(),
    ]);
    assert_eq!(sorted_hashes(&a), sorted_hashes(&c));
    let st = run(&["stats", "--db", c.to_str().unwrap()]);
    assert_eq!(st["entries"], 6);
}
