//! Grasp planning end to end (issue 4): 200 seeded condition-2 scenes through `ingest::plan_scene`
//! (the path the ingest service takes), every returned trajectory checked independently; time
//! parameterization against analytic profiles; impossible goals.

use std::sync::Arc;
use std::time::{Duration, Instant};

use aad_tests::assert_trajectory_ok;
use ingest::plan_scene;
use nalgebra::{Translation3, UnitQuaternion, Vector3};
use planner::{GraspFailure, GraspOptions, GraspPlanner, TimingOptions, time_parameterize};
use robot::{CollisionWorld, Iso, Robot};
use scene::{Scenario, random_scene};

fn setup() -> (Scenario, Arc<Robot>) {
    (
        Scenario::from_assets(&aad_tests::assets()).unwrap(),
        Arc::new(Robot::hiro(&aad_tests::assets()).unwrap()),
    )
}

#[test]
fn two_hundred_condition_2_scenes_give_checked_trajectories_from_home_to_the_grasp() {
    let (sc, robot) = setup();
    let home = robot.named_pose("home").unwrap().to_vec();
    let opts = GraspOptions::default();
    let scenes: Vec<u64> = (0..200).collect();
    // Two threads (the CI machine has two cores); each scene is independent and seeded.
    let results: Vec<(u64, usize, usize, usize)> = std::thread::scope(|s| {
        let chunks: Vec<_> = scenes
            .chunks(100)
            .map(|chunk| {
                let (sc, robot, home, opts) = (&sc, &robot, &home, &opts);
                s.spawn(move || {
                    let mut out = Vec::new();
                    for &seed in chunk {
                        let scene = random_scene(sc, robot, "2", seed).unwrap();
                        let env = scene.environment(sc).unwrap();
                        let exact = CollisionWorld::new(robot.clone(), &env).unwrap();
                        let plan = plan_scene(sc, robot, &scene, home, opts, seed).unwrap();
                        let (mut planned, mut reachable) = (0, 0);
                        for g in &plan.grasps {
                            if !matches!(g.attempt.result, Err(GraspFailure::NoIk)) {
                                reachable += 1;
                            }
                            let Ok(p) = &g.attempt.result else { continue };
                            planned += 1;
                            let what = format!("scene {seed} candidate {}", g.index);
                            let t = &p.trajectory;
                            assert_eq!(t.start().unwrap(), home.as_slice(), "{what}");
                            let end = robot.grasp_pose(t.end().unwrap()).unwrap();
                            let dp = (end.translation.vector - g.candidate.pose.translation.vector)
                                .norm();
                            let da = end.rotation.angle_to(&g.candidate.pose.rotation);
                            assert!(dp <= 1e-4, "{what}: ends {dp} m from the grasp");
                            assert!(da <= 0.1f64.to_radians(), "{what}: ends {da} rad off");
                            assert_trajectory_ok(robot, &exact, t, &what);
                            // The pre-grasp approach: the hand ends its last segment moving along
                            // the grasp frame's +z, from `pregrasp_distance` back.
                            let pre = robot.grasp_pose(&p.pregrasp).unwrap();
                            let back = g.candidate.pose.inverse() * pre;
                            let off = back.translation.vector;
                            assert!(
                                (off - Vector3::new(0.0, 0.0, -sc.grasp.pregrasp_distance)).norm()
                                    <= 1e-4,
                                "{what}: pre-grasp at {off:?} in the grasp frame"
                            );
                        }
                        let failed = plan
                            .grasps
                            .iter()
                            .filter(|g| g.is_planner_failure())
                            .count();
                        assert!(
                            plan.grasps.iter().all(|g| !matches!(
                                g.attempt.result,
                                Err(GraspFailure::Internal(_))
                            )),
                            "scene {seed}: internal error"
                        );
                        // Reproducible: the same seed plans the same trajectories.
                        if seed % 25 == 0 {
                            let again = plan_scene(sc, robot, &scene, home, opts, seed).unwrap();
                            for (a, b) in plan.grasps.iter().zip(&again.grasps) {
                                assert_eq!(
                                    a.attempt.result.as_ref().ok().map(|p| &p.trajectory),
                                    b.attempt.result.as_ref().ok().map(|p| &p.trajectory),
                                    "scene {seed}"
                                );
                            }
                        }
                        out.push((seed, planned, reachable, failed));
                    }
                    out
                })
            })
            .collect();
        chunks.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    let planned: usize = results.iter().map(|r| r.1).sum();
    let reachable: usize = results.iter().map(|r| r.2).sum();
    let failed: usize = results.iter().map(|r| r.3).sum();
    let scenes_with_one = results.iter().filter(|r| r.1 > 0).count();
    println!(
        "200 scenes: {planned} trajectories checked, {reachable} reachable targets, \
         {failed} without a path, {scenes_with_one} scenes with at least one trajectory"
    );
    // Most scenes yield a trajectory (every scene has a reachable candidate by construction, but
    // its approach or pre-grasp may be blocked by an obstacle).
    assert!(
        scenes_with_one >= 140,
        "{scenes_with_one} of 200 scenes planned"
    );
    assert!(
        failed * 50 <= reachable,
        "{failed} of {reachable} reachable targets failed"
    );
}

#[test]
fn impossible_goals_fail_clearly_within_the_deadline() {
    let (sc, robot) = setup();
    let home = robot.named_pose("home").unwrap().to_vec();
    let scene = random_scene(&sc, &robot, "2", 3).unwrap();
    let env = scene.environment(&sc).unwrap();
    let timeout = Duration::from_millis(300);
    let mut opts = GraspOptions::default();
    opts.plan.timeout = timeout;
    let planner = GraspPlanner::new(robot.clone(), &env, &home, opts).unwrap();
    let down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    // Out of reach: two metres in front of the robot.
    let far = Iso::from_parts(Translation3::new(2.0, 0.0, 0.0), down);
    // Inside an obstacle: the grasp frame in the middle of the table top slab.
    let inside = Iso::from_parts(Translation3::new(0.4, 0.0, -0.115), down);
    for (what, target) in [("out of reach", far), ("inside the table", inside)] {
        let t0 = Instant::now();
        let a = planner.plan(&target, 1).unwrap();
        let took = t0.elapsed();
        assert!(
            matches!(
                a.result,
                Err(GraspFailure::NoIk | GraspFailure::Deadline(_))
            ),
            "{what}: {:?}",
            a.result.as_ref().map(|p| p.path.len())
        );
        let msg = a.result.unwrap_err().to_string();
        assert!(
            msg.contains("ik") || msg.contains("deadline"),
            "{what}: {msg}"
        );
        // (That it keeps to the deadline is measured by the planning benchmark, not asserted
        // here: a loaded machine must not fail the suite.)
        println!("{what}: answered in {took:?} with a deadline of {timeout:?}");
    }
    // A reachable target with a deadline too short for any search: a `Deadline` failure.
    let mut opts = GraspOptions::default();
    opts.plan.timeout = Duration::from_micros(1);
    let hurried = GraspPlanner::new(robot.clone(), &env, &home, opts).unwrap();
    let target = scene
        .grasp_candidates(&sc, &robot)
        .unwrap()
        .last()
        .unwrap()
        .pose;
    let a = hurried.plan(&target, 1).unwrap();
    assert!(
        matches!(a.result, Err(GraspFailure::Deadline(_))),
        "{:?}",
        a.result.map(|p| p.path.len())
    );
    // Bad input is an error naming the field, not a failure outcome.
    let mut nan = target;
    nan.translation.vector.x = f64::NAN;
    let err = planner.plan(&nan, 1).unwrap_err().to_string();
    assert!(err.contains("target.position[0]"), "{err}");
    // A start in collision is refused up front.
    let mut blocked = env.clone();
    blocked.obstacles.push(aad_tests::cuboid(
        "block at home",
        [0.3, 0.3, 0.3],
        robot.grasp_pose(&home).unwrap().translation.vector.into(),
    ));
    assert!(
        GraspPlanner::new(robot.clone(), &blocked, &home, GraspOptions::default())
            .unwrap_err()
            .to_string()
            .contains("start configuration is in collision")
    );
}

#[test]
fn time_parameterization_matches_the_analytic_profiles_and_checks_its_input() {
    let (_, robot) = setup();
    let home = robot.named_pose("home").unwrap().to_vec();
    let limits = &robot.group().limits;
    // The waist alone by 1 rad: v = 2.268 rad/s, a = 1 rad/s² → triangular (v²/a > 1), 2 s.
    let mut b = home.clone();
    b[0] += 1.0;
    let t = time_parameterize(
        &robot,
        &[home.clone(), b.clone()],
        &TimingOptions::default(),
    )
    .unwrap();
    assert!((t.duration() - 2.0).abs() < 1e-9, "{}", t.duration());
    let peak = t
        .points
        .iter()
        .map(|p| p.velocities[0].abs())
        .fold(0.0, f64::max);
    assert!((peak - 1.0).abs() < 1e-9, "{peak}");
    // A quarter of the acceleration limit: still triangular, T = 2 / √0.25 = 4 s.
    let slow = TimingOptions {
        acceleration_scale: 0.25,
        ..TimingOptions::default()
    };
    let t = time_parameterize(&robot, &[home.clone(), b.clone()], &slow).unwrap();
    assert!((t.duration() - 4.0).abs() < 1e-9, "{}", t.duration());
    // Trapezoid: a velocity scale of 0.2 caps the waist at 0.4536 rad/s; with a = 1:
    // accelerate 0.4536 s over 0.1029 rad, cruise (1 − 0.2057) / 0.4536 s, decelerate 0.4536 s.
    let capped = TimingOptions {
        velocity_scale: 0.2,
        ..TimingOptions::default()
    };
    let t = time_parameterize(&robot, &[home.clone(), b.clone()], &capped).unwrap();
    let v = 0.2 * limits[0].velocity;
    let expected = 2.0 * v + (1.0 - v * v) / v;
    assert!(
        (t.duration() - expected).abs() < 1e-9,
        "{} {expected}",
        t.duration()
    );
    let peak = t
        .points
        .iter()
        .map(|p| p.velocities[0].abs())
        .fold(0.0, f64::max);
    assert!((peak - v).abs() < 1e-12);
    // Points at most `sample_period` apart, the path's corners hit exactly and at rest.
    let mut c = b.clone();
    c[4] -= 0.5;
    let t = time_parameterize(
        &robot,
        &[home.clone(), b.clone(), c.clone()],
        &TimingOptions::default(),
    )
    .unwrap();
    assert!(
        t.points
            .windows(2)
            .all(|w| w[1].time_from_start - w[0].time_from_start <= 0.1 + 1e-12)
    );
    let corner = t.points.iter().find(|p| p.positions == b).unwrap();
    assert!(corner.velocities.iter().all(|v| *v == 0.0));
    assert_eq!(t.end().unwrap(), c.as_slice());
    // A single waypoint is a trajectory of one point; a repeated waypoint adds nothing.
    let one = time_parameterize(
        &robot,
        std::slice::from_ref(&home),
        &TimingOptions::default(),
    )
    .unwrap();
    assert_eq!(one.points.len(), 1);
    let rep = time_parameterize(
        &robot,
        &[home.clone(), home.clone(), b.clone()],
        &TimingOptions::default(),
    )
    .unwrap();
    assert!((rep.duration() - 2.0).abs() < 1e-9);
    // Bad input names the field.
    let err = |path: &[Vec<f64>], o: &TimingOptions| {
        time_parameterize(&robot, path, o).unwrap_err().to_string()
    };
    let mut out = home.clone();
    out[1] = 10.0;
    assert!(err(&[home.clone(), out], &TimingOptions::default()).contains("path[1][1]"));
    assert!(err(&[], &TimingOptions::default()).contains("path"));
    let bad = TimingOptions {
        velocity_scale: 0.0,
        ..TimingOptions::default()
    };
    assert!(err(std::slice::from_ref(&home), &bad).contains("velocity_scale"));
    let bad = TimingOptions {
        sample_period: f64::NAN,
        ..TimingOptions::default()
    };
    assert!(err(&[home], &bad).contains("sample_period"));
}

/// A goal whose pre-grasp configuration sits inside the transit margin (a sphere placed 3 mm
/// beside the hand there; free in the exact model): the transit ends at an exit state and the
/// rest is checked with the approach's margin, instead of "the pre-grasp configuration is within
/// 5 mm of an obstacle". The answer is checked at 1 mm on the exact scene.
#[test]
fn a_pre_grasp_inside_the_transit_margin_is_reached_through_an_exit() {
    let (sc, robot) = setup();
    let home = robot.named_pose("home").unwrap().to_vec();
    let opts = GraspOptions::default();
    let hand = robot.model().link_id("LARM_JOINT5_Link").unwrap();
    let mut exercised = 0;
    for seed in 300..340u64 {
        let Some((env, target, p)) = first_planned(&sc, &robot, &home, &opts, seed) else {
            continue;
        };
        // A 2 cm sphere on the hand's +y side at the pre-grasp, its surface 3 mm away.
        let Some(env2) = sphere_beside(&robot, &env, &p.pregrasp, hand, "sphere", 0.003) else {
            continue;
        };
        let exact = CollisionWorld::new(robot.clone(), &env2).unwrap();
        // The sphere must leave the stored approach itself free (else this is another case).
        let approach_free = p.path[p.pregrasp_index..]
            .windows(2)
            .all(|w| exact.check_motion_with(&w[0], &w[1], 0.001).unwrap().valid);
        if !approach_free {
            continue;
        }
        let planner = GraspPlanner::new(robot.clone(), &env2, &home, opts.clone()).unwrap();
        assert!(
            !planner.transit_world().is_valid(&p.pregrasp).unwrap(),
            "the pre-grasp is inside the margin"
        );
        let a = planner.plan(&target, seed).unwrap();
        let Ok(q) = &a.result else {
            println!("scene {seed}: {:?}", a.result.err());
            continue;
        };
        exercised += 1;
        let what = format!("scene {seed} with the sphere");
        assert!(a.stats.margin_exit, "{what}: {:?}", a.stats);
        assert_trajectory_ok(&robot, &exact, &q.trajectory, &what);
        // The exit precedes the pre-grasp configuration, which is still 5 cm back on the line.
        let exit = &q.path[q.pregrasp_index - 1];
        assert!(planner.transit_world().is_valid(exit).unwrap(), "{what}");
        let pre = robot.grasp_pose(&q.pregrasp).unwrap();
        let off = (target.inverse() * pre).translation.vector;
        assert!(
            (off - Vector3::new(0.0, 0.0, -sc.grasp.pregrasp_distance)).norm() <= 1e-4,
            "{what}: pre-grasp at {off:?}"
        );
        assert_eq!(q.path[q.pregrasp_index], q.pregrasp, "{what}");
        if exercised == 3 {
            break;
        }
    }
    println!("{exercised} goals reached through an exit");
    assert!(
        exercised >= 3,
        "only {exercised} goals reached through an exit"
    );
}

#[test]
fn fingers_a_fraction_of_a_millimetre_from_the_grasped_object_are_planned_with_its_close_margin() {
    let (sc, robot) = setup();
    let home = robot.named_pose("home").unwrap().to_vec();
    let opts = GraspOptions::default();
    let close = GraspOptions {
        grasped_prefixes: vec![scene::GOAL_PREFIX.to_string()],
        ..opts.clone()
    };
    let hand = robot.model().link_id("LARM_JOINT5_Link").unwrap();
    let mut exercised = 0;
    for seed in 400..440u64 {
        let Some((env, target, p)) = first_planned(&sc, &robot, &home, &opts, seed) else {
            continue;
        };
        let grasp = p.path.last().unwrap().clone();
        // A 2 cm sphere, part of the goal object, on the hand's +y side at the grasp, its
        // surface 0.3 mm from the robot.
        let name = format!("{}probe", scene::GOAL_PREFIX);
        let Some(e) = sphere_beside(&robot, &env, &grasp, hand, &name, 0.0003) else {
            continue;
        };
        let exact = CollisionWorld::new(robot.clone(), &e).unwrap();
        // Without the close margin the grasp configuration is inside the grown probe, and the
        // goal is not planned (no other IK solution, or none with a free approach).
        let grown = GraspPlanner::new(robot.clone(), &e, &home, opts.clone()).unwrap();
        assert!(!grown.approach_world().is_valid(&grasp).unwrap());
        let a = grown.plan(&target, seed).unwrap();
        assert!(
            matches!(
                a.result,
                Err(GraspFailure::NoIk | GraspFailure::Approach(_))
            ),
            "scene {seed}: {:?}",
            a.result.as_ref().err()
        );
        let planner = GraspPlanner::new(robot.clone(), &e, &home, close.clone()).unwrap();
        assert!(planner.approach_world().is_valid(&grasp).unwrap());
        let a = planner.plan(&target, seed).unwrap();
        let Ok(q) = &a.result else {
            println!("scene {seed}: {:?}", a.result.err());
            continue;
        };
        exercised += 1;
        assert_trajectory_ok(&robot, &exact, &q.trajectory, &format!("scene {seed}"));
        // Every approach segment is free of the probe's exact shape at a tenth of a millimetre.
        for w in q.path[q.pregrasp_index..].windows(2) {
            assert!(
                exact.check_motion_with(&w[0], &w[1], 0.0001).unwrap().valid,
                "scene {seed}"
            );
        }
        if exercised == 2 {
            break;
        }
    }
    println!("{exercised} goals planned with the fingers 0.3 mm from the object");
    assert!(exercised >= 2, "only {exercised} goals exercised");
}

/// `env` with a 2 cm sphere named `name` on the +y side of link `link` at `q`, its surface `gap`
/// from the robot there (to a tenth of it; `None` when no placement gets that close).
fn sphere_beside(
    robot: &Arc<Robot>,
    env: &robot::Environment,
    q: &[f64],
    link: usize,
    name: &str,
    gap: f64,
) -> Option<robot::Environment> {
    let centre = robot.fk(q).unwrap()[link].translation.vector;
    let with = |y: f64| {
        let mut e = env.clone();
        e.obstacles.push(robot::Obstacle {
            name: name.into(),
            shape: robot::SolidPrimitive {
                kind: robot::SolidPrimitiveType::Sphere,
                dimensions: vec![0.02],
            },
            pose: robot::Pose::from_iso(&Iso::from_parts(
                Translation3::new(centre.x, y, centre.z),
                UnitQuaternion::identity(),
            )),
        });
        e
    };
    let distance = |y: f64| {
        let w = CollisionWorld::new(robot.clone(), &with(y)).unwrap();
        if w.is_valid(q).unwrap() {
            w.obstacle_distance(q).unwrap().distance
        } else {
            -1.0
        }
    };
    let y = aad_tests::bisect(centre.y, centre.y + 0.3, |y| distance(y) < gap);
    ((distance(y) - gap).abs() <= 0.1 * gap).then(|| with(y))
}

/// The scene of `seed` (condition 2), the first of its grasp targets `plan_scene` plans from
/// `start`, and that plan.
fn first_planned(
    sc: &Scenario,
    robot: &Arc<Robot>,
    start: &[f64],
    opts: &GraspOptions,
    seed: u64,
) -> Option<(robot::Environment, Iso, planner::GraspPlan)> {
    let scene = random_scene(sc, robot, "2", seed).unwrap();
    let env = scene.environment(sc).unwrap();
    let plan = plan_scene(sc, robot, &scene, start, opts, seed).unwrap();
    let (target, p) = plan.grasps.iter().find_map(|g| {
        g.attempt
            .result
            .as_ref()
            .ok()
            .map(|p| (g.candidate.pose, p.clone()))
    })?;
    Some((env, target, p))
}

/// A shortened approach whose plain walk back is blocked is walked again: along the arm's
/// self-motion (the elbow swings, the hand stays on the line) or with the hand half a millimetre
/// beside the line (a finger sliding along the goal object). Cases of the reach benchmark's
/// generator (qualified on our own model) that the planner is known to need each for: the
/// answers are free at 1 mm on our exact model, the approach keeps the hand within the line's
/// tolerance, and a side-stepped one never brings the robot nearer the goal object than the
/// grasp configuration is.
#[test]
fn a_blocked_approach_is_walked_with_the_self_motion_or_beside_the_line() {
    use eval::goalgen::ReachSet;
    let (sc, robot) = setup();
    let grasp = retrieval::VerifyOptions::default().grasp;
    let line = grasp.approach_tolerance;
    // (set, seed, drifted, side-stepped)
    let cases = [
        (ReachSet::Condition2, 15_039, true, false),
        (ReachSet::Anywhere, 15_055, true, false),
        (ReachSet::Anywhere, 15_076, false, true),
    ];
    for (set, seed, drifted, sidestepped) in cases {
        let c = eval::goalgen::draw(&sc, &robot, set, seed, 1, 0.005)
            .unwrap()
            .remove(0);
        assert_eq!(c.seed, seed);
        let (_, env) = eval::reach::inputs(&sc, &c).unwrap();
        let planner = GraspPlanner::new(robot.clone(), &env, &c.start, grasp.clone()).unwrap();
        let goal = planner::GraspGoal {
            pose: c.goal,
            tolerance: planner::GoalTolerance::default(),
            approach: planner::Approach {
                min_distance: 0.01,
                ..planner::Approach::straight(0.05)
            },
        };
        // A deadline a loaded machine does not reach: the outcome is the seed's.
        let a = planner
            .plan_goal_within(&goal, c.seed, Duration::from_secs(600))
            .unwrap();
        let what = format!("{set:?} {seed}");
        let p = a.result.unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(a.stats.approach_drift, drifted, "{what}: {:?}", a.stats);
        assert_eq!(
            a.stats.approach_sidestep, sidestepped,
            "{what}: {:?}",
            a.stats
        );
        assert!(p.approach_distance >= 0.01 - 1e-9, "{what}");
        let exact = CollisionWorld::new(robot.clone(), &env).unwrap();
        assert_trajectory_ok(&robot, &exact, &p.trajectory, &what);
        // From the pre-grasp on: within the tolerance of the line through the goal along its
        // approach (+z of the grasp frame), every 0.2 mm of the hand's travel.
        let axis = c.goal.rotation * Vector3::z();
        let end = c.goal.translation.vector;
        let goal_object = CollisionWorld::new(
            robot.clone(),
            &robot::Environment {
                obstacles: env
                    .obstacles
                    .iter()
                    .filter(|o| o.name.starts_with(scene::GOAL_PREFIX))
                    .cloned()
                    .collect(),
            },
        )
        .unwrap();
        // The pre-grasp is as far back along the line as the answer says.
        let r = robot.grasp_pose(&p.pregrasp).unwrap().translation.vector - end;
        assert!(
            (-r.dot(&axis) - p.approach_distance).abs() <= 1e-3,
            "{what}: the pre-grasp is {} m back, the answer says {}",
            -r.dot(&axis),
            p.approach_distance
        );
        assert_eq!(p.path[p.pregrasp_index], p.pregrasp, "{what}");
        let grasped = p.path.last().unwrap();
        let floor = goal_object.obstacle_distance(grasped).unwrap().distance;
        for w in p.path[p.pregrasp_index..].windows(2) {
            for i in 0..=50 {
                let t = i as f64 / 50.0;
                let q: Vec<f64> = w[0]
                    .iter()
                    .zip(&w[1])
                    .map(|(a, b)| a + t * (b - a))
                    .collect();
                let r = robot.grasp_pose(&q).unwrap().translation.vector - end;
                let off = (r - axis * r.dot(&axis)).norm();
                assert!(off <= line + 1e-9, "{what}: {off} m off the line");
                if sidestepped {
                    let d = goal_object.obstacle_distance(&q).unwrap().distance;
                    assert!(
                        d >= floor - 1e-9,
                        "{what}: {d} m from the object, grasp {floor}"
                    );
                }
            }
        }
    }
}
