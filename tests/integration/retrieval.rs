//! The retrieval engine's `paper` mode on small seeded databases built by the ingest pipeline
//! into real SQLite files (issue 6, first part).

use std::sync::Arc;

use ingest::GenerateSpec;
use nalgebra::{Translation3, Vector3};
use planner::GraspOptions;
use retrieval::{Index, Mode, QueryOptions, Stage};
use robot::{Iso, Robot};
use scene::{Scenario, Scene};
use store::Store;

/// A stored trajectory's goal hand pose as an isometry.
fn goal_of(t: &store::TrajectoryRecord) -> Iso {
    robot::Pose {
        position: t.goal.position,
        orientation: t.goal.orientation,
    }
    .to_iso("goal")
    .unwrap()
}

/// The index's options in mode `paper`.
fn paper() -> QueryOptions {
    QueryOptions {
        mode: Mode::Paper,
        ..QueryOptions::default()
    }
}

/// Runs `generate` into `st` (seeded, batches of 8).
fn generate_into(
    st: &mut Store,
    sc: &Scenario,
    robot: &Arc<Robot>,
    condition: &str,
    count: u64,
    seed: u64,
) {
    let spec = GenerateSpec {
        condition: condition.into(),
        count,
        seed,
        batch: 8,
    };
    ingest::generate(st, sc, robot, &GraspOptions::default(), &spec, |_| {}).unwrap();
}

fn build(condition: &str, count: u64, seed: u64, name: &str) -> (Scenario, Store, Index) {
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let dir = std::env::temp_dir().join(format!("aad-retrieval-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut st = Store::open(&dir.join("a.sqlite")).unwrap();
    generate_into(&mut st, &sc, &robot, condition, count, seed);
    let mut index = Index::new(
        sc.grid().unwrap(),
        sc.tiling().unwrap(),
        sc.kernel().unwrap(),
        sc.table_pose(),
        robot.dof(),
    );
    for e in st.load_all().unwrap() {
        index
            .insert(ingest::index::index_entry(&e).unwrap())
            .unwrap();
    }
    (sc, st, index)
}

#[test]
fn a_stored_scene_retrieves_its_own_entry_and_the_pose_filter_cuts_at_its_thresholds() {
    let (sc, st, index) = build("2", 30, 100, "c2");
    assert_eq!(index.len(), 30);
    let opts = paper();
    let entries = st.load_all_with_scenes().unwrap();
    for e in &entries {
        let scene: Scene = serde_json::from_str(e.scene.as_deref().unwrap()).unwrap();
        let current = scene.map(&sc, false).unwrap();
        for (k, t) in e.trajectories.iter().enumerate() {
            let goal = goal_of(t);
            let (answer, d) = index.query(&current, &goal, &opts).unwrap();
            let a = answer.unwrap_or_else(|n| panic!("entry {}: {n} ({d:?})", e.id));
            assert_eq!(a.entry, e.id, "{d:?}");
            assert_eq!(a.ordinal as usize, k);
            assert_eq!(a.waypoints, t.waypoints);
            assert!(d.in_tile >= d.after_knn && d.after_knn >= d.after_pose_filter);
            assert!(d.after_pose_filter >= 1 && a.similarity > 0.0);
        }
    }
    // The pose filter at its thresholds: 2.9 mm off passes, 3.1 mm off does not.
    let e = &entries[0];
    let scene: Scene = serde_json::from_str(e.scene.as_deref().unwrap()).unwrap();
    let current = scene.map(&sc, false).unwrap();
    let t = &e.trajectories[0];
    let goal = goal_of(t);
    let shifted = |dz: f64| {
        Iso::from_parts(
            Translation3::from(goal.translation.vector + Vector3::new(0.0, 0.0, dz)),
            goal.rotation,
        )
    };
    let (near, _) = index.query(&current, &shifted(0.0029), &opts).unwrap();
    assert_eq!(near.unwrap().entry, e.id);
    let (far, d) = index.query(&current, &shifted(0.0031), &opts).unwrap();
    let none = far.unwrap_err();
    assert_eq!(none.stage, Stage::PoseFilter, "{d:?}");
    assert!(d.after_knn > 0 && d.after_pose_filter == 0);
    assert!(none.to_string().contains("no usable sample"));
    // Off the table: no class.
    let off = Iso::from_parts(Translation3::new(2.0, 0.0, 0.0), goal.rotation);
    let (r, d) = index.query(&current, &off, &opts).unwrap();
    assert_eq!(r.unwrap_err().stage, Stage::Tile);
    assert_eq!(d.tile, None);
    // Bad input is an error, not an answer.
    assert!(
        index
            .query(&current, &goal, &QueryOptions { k: 0, ..opts })
            .is_err()
    );
    // Entries only go in once, in order.
    let again = ingest::index::index_entry(&st.load_all().unwrap()[0]).unwrap();
    let mut index = index;
    assert!(index.insert(again).is_err());
}

#[test]
fn condition_1_goals_all_at_one_position_share_one_kd_tree_point() {
    // Every condition-1 entry has the same goal pose (the mug is fixed): 40 identical points
    // would overflow a kiddo bucket; the index keeps distinct positions only.
    let (sc, st, index) = build("1", 40, 0, "c1");
    assert_eq!(index.len(), 40);
    let e = st.load_all_with_scenes().unwrap().pop().unwrap();
    let scene: Scene = serde_json::from_str(e.scene.as_deref().unwrap()).unwrap();
    let current = scene.map(&sc, false).unwrap();
    let t = &e.trajectories[0];
    let goal = goal_of(t);
    let (a, d) = index
        .query(&current, &goal, &QueryOptions { k: 1000, ..paper() })
        .unwrap();
    let a = a.unwrap();
    // All entries with this grasp are candidates; Eq. 5 (unnormalised) picks the best overlap,
    // which for the scene's own map is at least its own score.
    assert!(d.after_pose_filter >= 2, "{d:?}");
    let own = scene::similarity(
        &scene::smooth(&current, &sc.kernel().unwrap()),
        &scene::SparseMap::from(&current),
    );
    assert!(a.similarity >= own - 1e-9, "{} < {own}", a.similarity);
}

#[test]
fn swept_mode_prefers_a_free_swept_volume_and_paper_mode_does_not_look() {
    // Condition 1: every entry has the same goal, so every entry with the same grasp is a
    // candidate; the current scenes are other seeded condition-1 scenes.
    let (sc, st, index) = build("1", 40, 0, "swept");
    let stored = st.load_all().unwrap();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let (mut paper_hits, mut swept_hits, mut queries) = (0, 0, 0);
    for seed in 1000..1030 {
        let scene = scene::random_scene(&sc, &robot, "1", seed).unwrap();
        let current = scene.map(&sc, false).unwrap();
        let t0 = &stored[0].trajectories[0];
        let goal = goal_of(t0);
        let opts = QueryOptions { k: 1000, ..paper() };
        let (paper, _) = index.query(&current, &goal, &opts).unwrap();
        let (swept, d) = index
            .query(
                &current,
                &goal,
                &QueryOptions {
                    mode: Mode::Swept,
                    ..opts
                },
            )
            .unwrap();
        let (paper, swept) = (paper.unwrap(), swept.unwrap());
        // Brute force over every stored trajectory to this goal: the fewest swept voxels that
        // meet the current map.
        let overlap = |entry: i64, ordinal: u16| {
            let e = stored.iter().find(|e| e.id == entry).unwrap();
            let m = scene::codec::decode(&e.trajectories[ordinal as usize].swept).unwrap();
            m.words()
                .iter()
                .zip(current.words())
                .map(|(a, b)| (a & b).count_ones() as usize)
                .sum::<usize>()
        };
        let mut best = usize::MAX;
        let mut free = 0;
        for e in &stored {
            for (k, t) in e.trajectories.iter().enumerate() {
                if t.goal == t0.goal {
                    let o = overlap(e.id, k as u16);
                    best = best.min(o);
                    free += usize::from(o == 0);
                }
            }
        }
        assert_eq!(swept.swept_overlap, Some(best), "scene {seed}");
        assert_eq!(overlap(swept.entry, swept.ordinal), best);
        assert_eq!(d.swept_free, Some(free), "scene {seed}");
        assert_eq!(d.swept_fewest, Some(best), "scene {seed}");
        assert_eq!(paper.swept_overlap, None);
        // A bound on the overlap: at the fewest, the same answer; below it, no sample (stage
        // `swept`); paper mode does not look.
        let bounded = |b: usize, mode: Mode| {
            let o = QueryOptions {
                mode,
                max_swept_overlap: Some(b),
                ..opts
            };
            index.query(&current, &goal, &o).unwrap().0
        };
        let at = bounded(best, Mode::Swept).unwrap();
        assert_eq!((at.entry, at.ordinal), (swept.entry, swept.ordinal));
        if best > 0 {
            let below = bounded(best - 1, Mode::Swept).unwrap_err();
            assert_eq!(below.stage, Stage::Swept, "scene {seed}");
            let p = bounded(best - 1, Mode::Paper).unwrap();
            assert_eq!((p.entry, p.ordinal), (paper.entry, paper.ordinal));
            // Mode `verified` ranks its candidates for the exact check: the bound does not drop
            // any.
            let o = QueryOptions {
                mode: Mode::Verified,
                max_swept_overlap: Some(best - 1),
                ..opts
            };
            let ranked = index.ranked(&current, &goal, &o, 4).unwrap().0.unwrap();
            assert_eq!(ranked[0].swept_overlap, Some(best), "scene {seed}");
        }
        queries += 1;
        paper_hits += usize::from(overlap(paper.entry, paper.ordinal) > 0);
        swept_hits += usize::from(best > 0);
    }
    println!(
        "{queries} condition-1 queries: the paper's choice sweeps through an obstacle voxel in \
         {paper_hits}, the swept mode's in {swept_hits} (where no candidate is free)"
    );
    assert!(swept_hits <= paper_hits);
    // The bound's refusal above was exercised.
    assert!(swept_hits > 0);
}

#[test]
fn entries_stored_after_the_index_was_built_are_found_after_a_catch_up() {
    let (sc, mut st, mut index) = build("2", 10, 500, "catchup");
    assert_eq!(index.len(), 10);
    assert_eq!(ingest::index::catch_up(&mut index, &st).unwrap(), 0);
    // More entries arrive (another generate run writing to the same file).
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    generate_into(&mut st, &sc, &robot, "2", 5, 900);
    assert_eq!(ingest::index::catch_up(&mut index, &st).unwrap(), 5);
    assert_eq!(index.len(), 15);
    // The newest entry is served.
    let newest = st.load_all_with_scenes().unwrap().pop().unwrap();
    let scene: Scene = serde_json::from_str(newest.scene.as_deref().unwrap()).unwrap();
    let (a, _) = index
        .query(
            &scene.map(&sc, false).unwrap(),
            &goal_of(&newest.trajectories[0]),
            &paper(),
        )
        .unwrap();
    assert_eq!(a.unwrap().entry, newest.id);
    assert_eq!(ingest::index::catch_up(&mut index, &st).unwrap(), 0);
}

/// Checks a `verified` answer independently: limits, the exact scene at 1 mm between points,
/// the start state exactly, the requested grasp pose at the end.
fn assert_verified(
    robot: &Arc<Robot>,
    env: &robot::Environment,
    plan: &retrieval::Plan,
    start: &[f64],
    goal: &Iso,
    what: &str,
) {
    assert!(plan.checked, "{what}");
    let exact = robot::CollisionWorld::new(robot.clone(), env).unwrap();
    aad_tests::assert_trajectory_ok(robot, &exact, &plan.trajectory, what);
    assert_eq!(plan.trajectory.points[0].positions, start, "{what}");
    let end = robot
        .grasp_pose(&plan.trajectory.points.last().unwrap().positions)
        .unwrap();
    let dp = (end.translation.vector - goal.translation.vector).norm();
    let da = end.rotation.angle_to(&goal.rotation).to_degrees();
    assert!(
        dp < 2e-4 && da < 0.1,
        "{what}: ends {dp} m / {da}° off the goal"
    );
}

#[test]
fn verified_answers_are_never_in_collision_over_random_scenes() {
    // Condition 1 (the mug is fixed, so every stored entry is a candidate for its grasps) and 60
    // other seeded scenes; a third of the goals moved within the pose filter (refinement), a
    // quarter of the starts moved off `home` (start links). Every answer is re-checked at 1 mm
    // against the exact scene; the paper's choice is checked too, to show what verification buys.
    use rand::{Rng, SeedableRng};
    let (sc, st, index) = build("1", 40, 0, "verified");
    // The reachable grasps: the goals stored (the scenario's other approach angles mostly have
    // no collision-free IK).
    let mut grasps: Vec<Iso> = Vec::new();
    for e in st.load_all().unwrap() {
        for t in &e.trajectories {
            let g = goal_of(t);
            if !grasps.iter().any(|h| {
                (h.translation.vector - g.translation.vector).norm() < 1e-9
                    && h.rotation.angle_to(&g.rotation) < 1e-9
            }) {
                grasps.push(g);
            }
        }
    }
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let engine = retrieval::Engine::new(robot.clone()).unwrap();
    let home = robot.named_pose("home").unwrap().to_vec();
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    let mut paper_collides = 0;
    for seed in 3000..3060u64 {
        let scene = scene::random_scene(&sc, &robot, "1", seed).unwrap();
        let env = scene.environment(&sc).unwrap();
        let map = scene.map(&sc, false).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut goal = grasps[rng.random_range(0..grasps.len())];
        if seed % 3 == 0 {
            let shift = Vector3::new(0.0015, -0.001, 0.0005);
            let turn = nalgebra::UnitQuaternion::from_euler_angles(0.02, -0.015, 0.03);
            goal = Iso::from_parts(
                Translation3::from(goal.translation.vector + shift),
                goal.rotation * turn,
            );
        }
        let start: Vec<f64> = if seed % 4 == 0 {
            home.iter()
                .map(|q| q + rng.random_range(-0.05..0.05))
                .collect()
        } else {
            home.clone()
        };
        let req = retrieval::Request {
            map: &map,
            environment: Some(&env),
            goal,
            start: Some(&start),
        };
        let verify = retrieval::VerifyOptions {
            seed,
            ..Default::default()
        };
        let (r, d) = engine
            .plan(&index, &req, &QueryOptions::default(), &verify)
            .unwrap();
        let what = format!("scene {seed}");
        let key = match &r {
            Ok(p) => {
                assert_verified(&robot, &env, p, &start, &goal, &what);
                assert_eq!(Some(p.provenance), d.provenance);
                if p.provenance == retrieval::Provenance::Retrieved && seed % 4 != 0 {
                    assert_eq!(p.start, retrieval::StartHandling::AsStored, "{what}");
                }
                format!("{:?}", p.provenance).to_lowercase()
            }
            Err(f) => {
                assert!(
                    matches!(f, retrieval::Failure::NoSolution { .. }),
                    "{what}: {f}"
                );
                format!("failed ({})", f.code())
            }
        };
        *counts.entry(key).or_default() += 1;
        // The paper's choice for the same request, checked against the same exact scene.
        let (p, _) = engine.plan(&index, &req, &paper(), &verify).unwrap();
        if let Ok(p) = p {
            assert!(!p.checked);
            let exact = robot::CollisionWorld::new(robot.clone(), &env).unwrap();
            let free = p
                .path
                .windows(2)
                .all(|w| exact.check_motion_with(&w[0], &w[1], 0.001).unwrap().valid);
            paper_collides += usize::from(!free);
        }
    }
    println!(
        "60 condition-1 scenes, verified mode: {counts:?}; the paper's choice collides in {paper_collides}"
    );
    // Every way through the engine was taken (the seeds are fixed: this is deterministic).
    for k in ["retrieved", "refined"] {
        assert!(counts.get(k).copied().unwrap_or(0) > 0, "{counts:?}");
    }
}

#[test]
fn verified_repairs_a_blocked_transit_connects_the_start_and_refuses_bad_input() {
    let (sc, st, index) = build("2", 30, 100, "repair");
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let engine = retrieval::Engine::new(robot.clone()).unwrap();
    let home = robot.named_pose("home").unwrap().to_vec();
    // An entry whose hand passes 12 cm or more from the grasp frame in the middle of its transit:
    // a ball put there (below) blocks the transit, not the approach.
    let pick = |e: &store::StoredEntry| {
        let t = &e.trajectories[0];
        let ip = retrieval::verify::pregrasp_index(&robot, &t.waypoints, 0.05);
        if ip < 2 {
            return false;
        }
        let (a, b) = (&t.waypoints[ip / 2 - 1], &t.waypoints[ip / 2]);
        let q: Vec<f64> = a.iter().zip(b).map(|(x, y)| 0.5 * (x + y)).collect();
        let mid = robot.grasp_pose(&q).unwrap().translation.vector;
        let end = robot.grasp_pose(t.waypoints.last().unwrap()).unwrap();
        (mid - end.translation.vector).norm() >= 0.12
    };
    let e = st
        .load_all_with_scenes()
        .unwrap()
        .into_iter()
        .find(|e| pick(e))
        .expect("an entry with a long transit");
    let scene: Scene = serde_json::from_str(e.scene.as_deref().unwrap()).unwrap();
    let map = scene.map(&sc, false).unwrap();
    let t = &e.trajectories[0];
    let goal = goal_of(t);
    let mut env = scene.environment(&sc).unwrap();
    let verify = retrieval::VerifyOptions::default();
    let opts = QueryOptions::default();
    // As stored: retrieved, the stored path itself.
    let req = retrieval::Request {
        map: &map,
        environment: Some(&env),
        goal,
        start: None,
    };
    let (r, d) = engine.plan(&index, &req, &opts, &verify).unwrap();
    let p = r.unwrap();
    assert_eq!(
        (p.provenance, p.entry, p.start),
        (
            retrieval::Provenance::Retrieved,
            Some(e.id),
            retrieval::StartHandling::AsStored
        ),
        "{d:?}"
    );
    assert_eq!(p.path, t.waypoints);
    assert_verified(&robot, &env, &p, &home, &goal, "as stored");
    // A ball where the hand passes in the middle of the transit (not in the map, so the ranking
    // does not see it): the stored transit collides and is repaired around the ball.
    let ip = retrieval::verify::pregrasp_index(&robot, &t.waypoints, 0.05);
    assert!(ip >= 2, "transit of {ip} segments");
    let mid = {
        let (a, b) = (&t.waypoints[ip / 2 - 1], &t.waypoints[ip / 2]);
        let q: Vec<f64> = a.iter().zip(b).map(|(x, y)| 0.5 * (x + y)).collect();
        robot.grasp_pose(&q).unwrap().translation.vector
    };
    env.obstacles.push(robot::Obstacle {
        name: "ball".into(),
        shape: robot::SolidPrimitive::sphere(0.03),
        pose: robot::Pose::from_iso(&Iso::translation(mid.x, mid.y, mid.z)),
    });
    let req = retrieval::Request {
        map: &map,
        environment: Some(&env),
        goal,
        start: None,
    };
    let (paper_answer, _) = engine.plan(&index, &req, &paper(), &verify).unwrap();
    assert_eq!(
        paper_answer.unwrap().path,
        t.waypoints,
        "paper mode does not look"
    );
    let (r, d) = engine.plan(&index, &req, &opts, &verify).unwrap();
    let p = r.unwrap_or_else(|f| panic!("{f}: {d:?}"));
    assert_eq!(p.provenance, retrieval::Provenance::Repaired, "{d:?}");
    assert_eq!(p.entry, Some(e.id));
    assert!(
        d.rejected[0].reason.contains("stored transit collides"),
        "{d:?}"
    );
    assert_verified(&robot, &env, &p, &home, &goal, "repaired");
    // The same ball on the approach: nothing stored is usable; planned or a clear failure.
    let end = robot.grasp_pose(t.waypoints.last().unwrap()).unwrap();
    let near = end * Iso::translation(0.0, 0.0, -0.03);
    env.obstacles.last_mut().unwrap().pose = robot::Pose::from_iso(&Iso::translation(
        near.translation.x,
        near.translation.y,
        near.translation.z,
    ));
    let req = retrieval::Request {
        map: &map,
        environment: Some(&env),
        goal,
        start: None,
    };
    let (r, d) = engine.plan(&index, &req, &opts, &verify).unwrap();
    assert!(d.rejected.iter().all(|x| x.entry == e.id), "{d:?}");
    match r {
        Ok(p) => {
            assert_eq!(p.provenance, retrieval::Provenance::Planned);
            assert_verified(&robot, &env, &p, &home, &goal, "planned");
        }
        Err(f) => assert!(matches!(f, retrieval::Failure::NoSolution { .. }), "{f}"),
    }
    // The start state off home: `paper` says so, `verified` links it.
    env.obstacles.pop();
    let moved: Vec<f64> = home.iter().map(|q| q + 0.1).collect();
    let req = retrieval::Request {
        map: &map,
        environment: Some(&env),
        goal,
        start: Some(&moved),
    };
    let (r, _) = engine.plan(&index, &req, &paper(), &verify).unwrap();
    let p = r.unwrap();
    assert_eq!(p.start, retrieval::StartHandling::Mismatch);
    assert!((p.start_offset - 0.1).abs() < 1e-9);
    assert_eq!(p.path[0], home, "returned as stored");
    let (r, d) = engine.plan(&index, &req, &opts, &verify).unwrap();
    let p = r.unwrap_or_else(|f| panic!("{f}: {d:?}"));
    assert!(
        matches!(
            p.start,
            retrieval::StartHandling::Straight | retrieval::StartHandling::Planned
        ),
        "{:?}",
        p.start
    );
    assert_verified(&robot, &env, &p, &moved, &goal, "start link");
    // Bad input names the field; a start inside an obstacle is an outcome.
    let short = vec![0.0; 6];
    let err = |start: &[f64], env: Option<&robot::Environment>| {
        engine
            .plan(
                &index,
                &retrieval::Request {
                    map: &map,
                    environment: env,
                    goal,
                    start: Some(start),
                },
                &opts,
                &verify,
            )
            .unwrap_err()
            .to_string()
    };
    assert!(
        err(&short, Some(&env)).contains("start"),
        "{}",
        err(&short, Some(&env))
    );
    let mut out = home.clone();
    out[0] = 10.0;
    assert!(err(&out, Some(&env)).contains("start"));
    assert!(err(&home, None).contains("scene"));
    let mut nan = env.clone();
    nan.obstacles[1].pose.position[0] = f64::NAN;
    assert!(
        err(&home, Some(&nan)).contains("obstacles[1]"),
        "{}",
        err(&home, Some(&nan))
    );
    let mut inside = env.clone();
    let hand = robot.grasp_pose(&home).unwrap().translation.vector;
    inside.obstacles.push(robot::Obstacle {
        name: "box".into(),
        shape: robot::SolidPrimitive::sphere(0.05),
        pose: robot::Pose::from_iso(&Iso::translation(hand.x, hand.y, hand.z)),
    });
    let (r, _) = engine
        .plan(
            &index,
            &retrieval::Request {
                map: &map,
                environment: Some(&inside),
                goal,
                start: None,
            },
            &opts,
            &verify,
        )
        .unwrap();
    assert_eq!(r.unwrap_err().code(), "start_in_collision");
}

#[test]
fn a_live_index_finds_a_new_entry_while_queries_keep_running() {
    let (sc, mut st, _) = build("2", 10, 500, "live");
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let empty = Index::new(
        sc.grid().unwrap(),
        sc.tiling().unwrap(),
        sc.kernel().unwrap(),
        sc.table_pose(),
        robot.dof(),
    );
    let live =
        ingest::index::LiveIndex::start(st.path(), empty, std::time::Duration::from_millis(100))
            .unwrap();
    assert_eq!(live.read().len(), 10, "caught up at start");
    // A robot querying all the time, on another thread.
    let first = st.load_all_with_scenes().unwrap().remove(0);
    let scene: Scene = serde_json::from_str(first.scene.as_deref().unwrap()).unwrap();
    let map = scene.map(&sc, false).unwrap();
    let goal = goal_of(&first.trajectories[0]);
    let stop = std::sync::atomic::AtomicBool::new(false);
    let (started_tx, started_rx) = std::sync::mpsc::channel();
    let (queries, slowest) = std::thread::scope(|s| {
        let reader = s.spawn(|| {
            let (mut n, mut slowest) = (0usize, std::time::Duration::ZERO);
            loop {
                let t = std::time::Instant::now();
                let (a, _) = live.read().query(&map, &goal, &paper()).unwrap();
                assert_eq!(a.unwrap().entry, first.id);
                slowest = slowest.max(t.elapsed());
                n += 1;
                if n == 1 {
                    started_tx.send(()).unwrap();
                }
                if stop.load(std::sync::atomic::Ordering::Relaxed) {
                    break;
                }
            }
            (n, slowest)
        });
        // The writer starts once the reader has answered (a loaded machine may schedule the
        // reader late; the test is about queries running while the follower catches up).
        started_rx.recv().unwrap();
        // Another writer (the ingest service) stores five more entries.
        generate_into(&mut st, &sc, &robot, "2", 5, 900);
        let committed = std::time::Instant::now();
        let newest = st.load_all_with_scenes().unwrap().pop().unwrap();
        let scene: Scene = serde_json::from_str(newest.scene.as_deref().unwrap()).unwrap();
        let nmap = scene.map(&sc, false).unwrap();
        let ngoal = goal_of(&newest.trajectories[0]);
        // Waits on the follower's signal (the guard only catches a hang; how soon is the
        // follower-lag benchmark's business).
        assert!(
            live.wait_for(newest.id, std::time::Duration::from_secs(300)),
            "hang guard: entry {} never indexed: {:?}",
            newest.id,
            live.status()
        );
        let (a, _) = live.read().query(&nmap, &ngoal, &paper()).unwrap();
        assert_eq!(a.map(|a| a.entry).ok(), Some(newest.id));
        println!(
            "the newest entry was served {:?} after the commit",
            committed.elapsed()
        );
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        reader.join().unwrap()
    });
    let status = live.status();
    println!("{queries} queries during the catch-up, the slowest {slowest:?}; {status:?}");
    assert_eq!((status.entries, status.error), (15, None));
    assert!(queries > 0, "the reader answered no query");
    assert!(status.refreshes >= 1, "the follower never caught up");
}
