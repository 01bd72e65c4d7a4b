//! The evaluation's parts (issue 8): the simulator's classification, the test set, the sizes.
//! The whole quick sweep runs through the binary in `crates/eval/tests/quick.rs`.

use std::sync::Arc;

use eval::simulate::execute;
use eval::testset::GraspFilter;
use eval::{Outcome, paper_sizes, parse_sizes, testset};
use robot::{CollisionWorld, Robot};
use scene::Scenario;

fn robot() -> Arc<Robot> {
    Arc::new(Robot::hiro(&aad_tests::assets()).unwrap())
}

#[test]
fn the_simulator_names_what_a_trajectory_touches_first() {
    let robot = robot();
    let home = robot.named_pose("home").unwrap().to_vec();
    // The waist swings the arm through an arc; a box sits on the hand's path at mid-swing.
    let turned = |a: f64| {
        let mut q = home.clone();
        q[0] += a;
        q
    };
    let (qa, qm, qb) = (turned(-0.8), turned(0.0), turned(0.8));
    let hand = robot.grasp_pose(&qm).unwrap().translation.vector;
    let at = [hand.x, hand.y, hand.z];
    let boxed = |names: &[&str]| {
        aad_tests::env(
            names
                .iter()
                .map(|n| aad_tests::cuboid(n, [0.10, 0.10, 0.10], at))
                .collect(),
        )
    };
    let run = |names: &[&str], path: &[&[f64]]| {
        let world = CollisionWorld::new(robot.clone(), &boxed(names)).unwrap();
        // The ends are free: only the motion between them can touch the box.
        assert!(world.is_valid(&qa).unwrap() && world.is_valid(&qb).unwrap());
        execute(&world, path).unwrap()
    };
    let swing: [&[f64]; 2] = [&qa, &qb];
    let e = run(&["goal/mug/0"], &swing);
    assert_eq!(e.outcome, Outcome::BumpGoal, "{e:?}");
    assert!(e.contacts.contains("goal/mug/0"), "{e:?}");
    let (segment, t) = e.at.unwrap();
    // Where the box is: mid-swing (the motion check visits the middle first).
    assert!(segment == 0 && (t - 0.5).abs() < 0.1, "{e:?}");
    let e = run(&["bottle/0"], &swing);
    assert_eq!(e.outcome, Outcome::BumpObstacle, "{e:?}");
    assert!(e.contacts.contains("bottle/0"));
    // Touching both at the first contact: an obstacle.
    assert_eq!(
        run(&["goal/mug/0", "bottle/0"], &swing).outcome,
        Outcome::BumpObstacle
    );
    // Nothing in the way, or a path that stops short of the box: success.
    assert_eq!(run(&[], &swing).outcome, Outcome::Success);
    let e = run(&["bottle/0"], &[&qa, &turned(-0.7), &qa]);
    assert_eq!(e.outcome, Outcome::Success, "{e:?}");
    assert!(e.contacts.is_empty() && e.at.is_none());
    // A trajectory's later segment is found too, and a one-point trajectory is a state.
    let e = run(&["bottle/0"], &[&qa, &turned(-0.7), &qb]);
    assert_eq!((e.outcome, e.at.unwrap().0), (Outcome::BumpObstacle, 1));
    let one: [&[f64]; 1] = [&qm];
    assert_eq!(run(&["bottle/0"], &one).outcome, Outcome::BumpObstacle);
}

#[test]
fn test_scenes_are_seeded_solvable_and_ask_for_one_of_their_grasps() {
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = robot();
    let a = testset::draw(&sc, &robot, "2", 5_000_000, 24, GraspFilter::Approach).unwrap();
    let b = testset::draw(&sc, &robot, "2", 5_000_000, 24, GraspFilter::Approach).unwrap();
    assert_eq!(a.cases.len(), 24);
    let seeds: Vec<u64> = a.cases.iter().map(|c| c.seed).collect();
    assert_eq!(seeds, b.cases.iter().map(|c| c.seed).collect::<Vec<_>>());
    assert_eq!(a.skipped, b.skipped);
    // Seeds in order from the first, each tried once: used or skipped.
    let mut all: Vec<u64> = seeds.iter().chain(&a.skipped).copied().collect();
    all.sort_unstable();
    assert_eq!(
        all,
        (5_000_000..5_000_000 + all.len() as u64).collect::<Vec<_>>()
    );
    for (x, y) in a.cases.iter().zip(&b.cases) {
        assert_eq!(x.scene, y.scene);
        assert_eq!(x.goal, y.goal);
        // The goal is the chosen candidate of the scene, reachable without collision.
        let cands = x.scene.grasp_candidates(&sc, &robot).unwrap();
        assert_eq!(cands[x.candidate].pose, x.goal);
        let world = CollisionWorld::new(robot.clone(), &x.environment).unwrap();
        let ik = robot::ik::IkOptions {
            seed: x.seed,
            attempts: 32,
            max_solutions: 1,
            ..Default::default()
        };
        assert!(
            !robot::ik::solve(&robot, &x.goal, &ik, Some(&world))
                .unwrap()
                .is_empty()
        );
        assert_eq!(x.map, x.scene.map(&sc, false).unwrap());
    }
    // A skipped seed has no grasp candidate that passes.
    for &s in a.skipped.iter().take(3) {
        assert!(
            testset::case(&sc, &robot, "2", s, GraspFilter::Approach)
                .unwrap()
                .is_none()
        );
    }
    // Without the approach condition fewer seeds are skipped: a seed without any collision-free
    // grasp IK is skipped by both filters.
    let ik = testset::draw(&sc, &robot, "2", 5_000_000, 24, GraspFilter::Ik).unwrap();
    assert!(ik.skipped.len() <= a.skipped.len());
    assert!(
        ik.skipped.iter().all(|s| a.skipped.contains(s)),
        "{:?} {:?}",
        ik.skipped,
        a.skipped
    );
}

#[test]
fn database_sizes_parse_as_the_paper_lists_them() {
    let c1 = parse_sizes(paper_sizes("1").unwrap()).unwrap();
    assert_eq!(c1.len(), 10 + 12);
    assert_eq!((c1[0], c1[9], c1[10], c1[21]), (100, 1000, 1500, 7000));
    let c2 = parse_sizes(paper_sizes("2").unwrap()).unwrap();
    assert_eq!(
        (c2[0], c2[4], c2[5], *c2.last().unwrap()),
        (1000, 5000, 10_000, 100_000)
    );
    assert_eq!(c2.len(), 5 + 19);
    assert_eq!(
        parse_sizes("5, 7,10:30:10").unwrap(),
        vec![5, 7, 10, 20, 30]
    );
    assert_eq!(parse_sizes("1_000").unwrap(), vec![1000]);
    for bad in ["", "0", "10,5", "10,10", "5:1:1", "1:5:0", "1:2", "x"] {
        let e = parse_sizes(bad).unwrap_err().to_string();
        assert!(e.starts_with("sizes:"), "{bad}: {e}");
    }
}

/// The reach benchmark end to end on a small database (issue 15, part 4): independent cases
/// (eval::goalgen, qualified here on our own model; the benchmark qualifies them on the
/// reference HIRO when `../shared` is there), every mode asked, every answer executed at 1 mm;
/// mode `verified` never returns a trajectory that touches anything, and every case is counted
/// once.
#[test]
fn the_reach_benchmark_asks_independent_goals_and_checks_every_answer() {
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = robot();
    let dir = crate::server::fresh_dir("reach-benchmark");
    let db = dir.join("c2.sqlite");
    let mut st = store::Store::open(&db).unwrap();
    let spec = ingest::GenerateSpec {
        condition: "2".into(),
        count: 12,
        seed: 0,
        batch: 4,
    };
    ingest::generate(
        &mut st,
        &sc,
        &robot,
        &planner::GraspOptions::default(),
        &spec,
        |_| {},
    )
    .unwrap();
    drop(st);
    let index = eval::reach::index_of(&sc, &robot, &db, 12).unwrap();
    let engine = retrieval::Engine::new(robot.clone()).unwrap();
    for set in [
        eval::goalgen::ReachSet::Condition2,
        eval::goalgen::ReachSet::Anywhere,
    ] {
        let cases = eval::goalgen::draw(&sc, &robot, set, 15_500, 4, 0.005).unwrap();
        for mode in [retrieval::Mode::Paper, retrieval::Mode::Verified] {
            let runs = eval::reach::ask(
                &sc,
                &engine,
                &robot,
                &index,
                &cases,
                mode,
                std::time::Duration::from_secs(2),
                (set == eval::goalgen::ReachSet::Anywhere).then_some(0.01),
                None,
            )
            .unwrap();
            let row = eval::reach::row(set, mode, 12, &runs);
            println!("{set:?} {}: {row:?}", mode.name());
            let failures: usize = row.failures.values().sum();
            assert_eq!(row.solved + row.collided + failures, cases.len());
            if mode == retrieval::Mode::Verified {
                assert_eq!(row.collided, 0, "{runs:?}");
            }
        }
    }
}

/// The held-out test of `paper` and `swept`: the generator's scenes with a goal from the
/// scenario's grasp list, chosen by the generator's qualification rule. The goal is one of the
/// scene's grasp candidates, the case's reference solution reaches it clear of the obstacles by
/// the clearance, the rest of the case is the drawn one, and the choice is reproducible.
#[test]
fn held_out_cases_take_a_qualified_goal_of_the_grasp_list() {
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = robot();
    let cases = eval::goalgen::draw(
        &sc,
        &robot,
        eval::goalgen::ReachSet::Condition2,
        21_000,
        6,
        0.005,
    )
    .unwrap();
    let mut converted = 0;
    for c in &cases {
        let Some(h) = eval::reach::grasp_list_case(&sc, &robot, &robot, c, 0.005).unwrap() else {
            continue;
        };
        converted += 1;
        let [x, y, yaw] = c.goal_placement;
        let scene = scene::Scene {
            condition: None,
            seed: None,
            goal: scene::Placed {
                object: sc.goal_object().to_string(),
                x,
                y,
                yaw,
            },
            obstacles: Vec::new(),
        };
        let candidates = scene.grasp_candidates(&sc, &robot).unwrap();
        assert!(
            candidates.iter().any(|g| g.pose == h.goal),
            "seed {}",
            c.seed
        );
        assert_eq!(
            (&h.obstacles, &h.goal_object, h.start.as_slice(), h.seed),
            (&c.obstacles, &c.goal_object, c.start.as_slice(), c.seed)
        );
        let reached = robot.grasp_pose(&h.reference_solution).unwrap();
        let err = planner::goal::PoseError::between(&h.goal, &reached);
        let turn = nalgebra::Vector3::from(err.orientation).norm();
        assert!(err.position < 1e-4 && turn < 1e-3, "{err:?}");
        let mut obstacles = h.obstacles.clone();
        obstacles.extend_from_slice(&h.goal_object[1..]);
        let world = CollisionWorld::new(robot.clone(), &robot::Environment { obstacles }).unwrap();
        assert!(world.is_clear_by(&h.reference_solution, 0.005).unwrap());
        assert!(h.clearance >= 0.005);
        let again = eval::reach::grasp_list_case(&sc, &robot, &robot, c, 0.005).unwrap();
        assert_eq!(again.as_ref(), Some(&h));
    }
    println!(
        "{converted} of {} drawn cases have a qualified grasp-list goal",
        cases.len()
    );
    assert!(converted > 0);
}
