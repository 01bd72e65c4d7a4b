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
    let sc = Scenario::from_file(&Scenario::default_path()).unwrap();
    let robot = Arc::new(Robot::hiro().unwrap());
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
    let opts = QueryOptions::default();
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
        .query(
            &current,
            &goal,
            &QueryOptions {
                k: 1000,
                ..QueryOptions::default()
            },
        )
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
    let robot = Arc::new(Robot::hiro().unwrap());
    let (mut paper_hits, mut swept_hits, mut queries) = (0, 0, 0);
    for seed in 1000..1030 {
        let scene = scene::random_scene(&sc, &robot, "1", seed).unwrap();
        let current = scene.map(&sc, false).unwrap();
        let t0 = &stored[0].trajectories[0];
        let goal = goal_of(t0);
        let opts = QueryOptions {
            k: 1000,
            ..QueryOptions::default()
        };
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
        assert_eq!(paper.swept_overlap, None);
        queries += 1;
        paper_hits += usize::from(overlap(paper.entry, paper.ordinal) > 0);
        swept_hits += usize::from(best > 0);
    }
    println!(
        "{queries} condition-1 queries: the paper's choice sweeps through an obstacle voxel in \
         {paper_hits}, the swept mode's in {swept_hits} (where no candidate is free)"
    );
    assert!(swept_hits <= paper_hits);
}

#[test]
fn entries_stored_after_the_index_was_built_are_found_after_a_catch_up() {
    let (sc, mut st, mut index) = build("2", 10, 500, "catchup");
    assert_eq!(index.len(), 10);
    assert_eq!(ingest::index::catch_up(&mut index, &st).unwrap(), 0);
    // More entries arrive (another generate run writing to the same file).
    let robot = Arc::new(Robot::hiro().unwrap());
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
            &QueryOptions::default(),
        )
        .unwrap();
    assert_eq!(a.unwrap().entry, newest.id);
    assert_eq!(ingest::index::catch_up(&mut index, &st).unwrap(), 0);
}
