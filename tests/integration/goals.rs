//! Goals as MoveIt states them (issue 15, part 1): goal tolerances, the approach per request
//! (direction, desired and minimum distance, shortened when blocked), velocity and acceleration
//! scaling factors, the reached pose and its error in the answer, old-format requests, and bad
//! values named by field — over REST and gRPC against the real server.

use std::sync::Arc;

use client::Client;
use robot::ik::{IkBounds, IkOptions, solve};
use robot::{Iso, Robot};
use wire::ErrorCode;
use wire::rest::{self, PlanRequest};

use crate::server::{example_request, start_seeded};

fn iso(p: &rest::Pose) -> Iso {
    server::convert::pose(p, "pose").unwrap()
}

fn rest_iso(p: &Iso) -> rest::Pose {
    server::convert::rest_pose(&robot::Pose::from_iso(p))
}

/// Every point within the scaled limits (1e-9 relative slack for rounding).
fn within_scaled_limits(robot: &Robot, t: &rest::JointTrajectory, v: f64, a: f64) -> bool {
    let limits = &robot.group().limits;
    t.points.iter().all(|p| {
        p.velocities
            .iter()
            .zip(limits)
            .all(|(x, l)| x.abs() <= v * l.velocity * (1.0 + 1e-9))
            && p.accelerations
                .iter()
                .zip(limits)
                .all(|(x, l)| x.abs() <= a * l.acceleration.unwrap() * (1.0 + 1e-9))
    })
}

fn duration(t: &rest::JointTrajectory) -> f64 {
    t.points.last().unwrap().time_from_start
}

/// The answer's reached pose is the FK of its last point, and its error is measured from the
/// goal: position and rotation vector.
fn check_reached(robot: &Robot, goal: &Iso, r: &rest::PlanResponse) -> planner::PoseError {
    let t = r.trajectory.as_ref().unwrap();
    let fk = robot
        .grasp_pose(&t.points.last().unwrap().positions)
        .unwrap();
    let reached = iso(r.reached_pose.as_ref().expect("reached_pose on success"));
    assert!((fk.translation.vector - reached.translation.vector).norm() < 1e-6);
    assert!(fk.rotation.angle_to(&reached.rotation) < 1e-6);
    let e = planner::PoseError::between(goal, &fk);
    let said = r.goal_error.as_ref().expect("goal_error on success");
    assert!((said.position - e.position).abs() < 1e-6, "{said:?} {e:?}");
    let o = [said.orientation.x, said.orientation.y, said.orientation.z];
    assert!((0..3).all(|i| (o[i] - e.orientation[i]).abs() < 1e-6));
    e
}

/// The hand's last stretch: from the point where it is `distance` from the end (within 1 mm),
/// the displacement to the end in the reached grasp frame, and the largest distance of the hand
/// from that straight line over the stretch's points.
fn last_stretch(
    robot: &Robot,
    t: &rest::JointTrajectory,
    distance: f64,
) -> (nalgebra::Vector3<f64>, f64) {
    let poses: Vec<Iso> = t
        .points
        .iter()
        .map(|p| robot.grasp_pose(&p.positions).unwrap())
        .collect();
    let end = *poses.last().unwrap();
    let i = poses
        .iter()
        .rposition(|p| (p.translation.vector - end.translation.vector).norm() >= distance - 1e-3)
        .expect("a point the approach distance away");
    let d = end.translation.vector - poses[i].translation.vector;
    let axis = d.normalize();
    let off = poses[i..]
        .iter()
        .map(|p| {
            let r = p.translation.vector - poses[i].translation.vector;
            (r - axis * r.dot(&axis)).norm()
        })
        .fold(0.0, f64::max);
    (end.rotation.inverse() * d, off)
}

/// `goal` pushed out horizontally from the left shoulder until this test's own IK (no
/// collisions, 256 restarts) finds nothing, then `beyond` further.
fn beyond_reach(robot: &Robot, goal: &Iso, beyond: f64) -> Iso {
    let shoulder = robot.fk(robot.named_pose("home").unwrap()).unwrap()
        [robot.model().link_id("LARM_JOINT0_Link").unwrap()]
    .translation
    .vector;
    // Horizontally: the goal is just above the table.
    let mut out = goal.translation.vector - shoulder;
    out.z = 0.0;
    let out = out.normalize();
    let at = |t: f64| {
        Iso::from_parts(
            nalgebra::Translation3::from(goal.translation.vector + out * t),
            goal.rotation,
        )
    };
    let unreachable = |t: f64| {
        let opts = IkOptions {
            attempts: 256,
            ..IkOptions::default()
        };
        solve(robot, &at(t), &opts, None).unwrap().is_empty()
    };
    let t = (1..60)
        .map(|k| f64::from(k) * 0.005)
        .find(|&t| unreachable(t))
        .expect("the reach ends within 30 cm");
    at(t + beyond)
}

/// Every request of `cases` is refused over both transports as bad input naming its field
/// (REST's first, gRPC's second).
async fn assert_refused(clients: [&Client; 2], cases: Vec<(PlanRequest, [&str; 2])>) {
    for (b, fields) in cases {
        for (c, field) in clients.into_iter().zip(fields) {
            let e = c.plan(&b).await.unwrap_err();
            let e = e.api().unwrap();
            assert_eq!(e.code, ErrorCode::InvalidArgument, "{field}: {e}");
            assert_eq!(e.field.as_deref(), Some(field), "{e}");
        }
    }
}

#[test]
fn bounded_ik_ends_anywhere_within_the_tolerances() {
    use rand::SeedableRng;
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15_001);
    let bounds = IkBounds {
        position: 0.03,
        orientation: [0.02, 0.02, 0.3],
    };
    let mut found = 0;
    for _ in 0..20 {
        let q = robot.random_configuration(&mut rng);
        let p = robot.grasp_pose(&q).unwrap();
        // 2.5 cm away and turned 0.5 rad about the grasp axis: the arm's own pose `q` is outside
        // the z bound (0.3), so the solver must move into the tolerances from random starts.
        let dir = nalgebra::Vector3::new(0.3, -0.5, 0.8).normalize();
        let target = Iso::from_parts(
            nalgebra::Translation3::from(p.translation.vector + dir * 0.025),
            p.rotation * nalgebra::UnitQuaternion::from_scaled_axis(nalgebra::Vector3::z() * 0.5),
        );
        let opts = IkOptions {
            bounds: Some(bounds),
            seed: found,
            ..IkOptions::default()
        };
        let sols = solve(&robot, &target, &opts, None).unwrap();
        let Some(s) = sols.first() else { continue };
        found += 1;
        let e = planner::PoseError::between(&target, &robot.grasp_pose(&s.joints).unwrap());
        assert!(e.position <= 0.03 + 1e-4, "{e:?}");
        for i in 0..3 {
            assert!(
                e.orientation[i].abs() <= bounds.orientation[i] + 0.1f64.to_radians(),
                "{e:?}"
            );
        }
    }
    // Most poses of random configurations are reachable this way (a wrong sign in the bounded
    // error would leave the solver with nothing).
    assert!(found >= 15, "{found} of 20");
}

#[test]
fn moveit_style_goals_tolerances_approaches_and_scaling_over_rest_and_grpc() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let req = example_request();
    let goal = iso(req.goal.as_ref().unwrap());
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = start_seeded("goals").await;
        let http = Client::http(&s.http);
        let grpc = Client::grpc(&s.grpc).unwrap();

        // An old-format request: as before, now with the reached pose and its error.
        let plain = http.plan(&req).await.unwrap();
        assert_eq!(plain.outcome.name, "SUCCESS", "{:?}", plain.outcome);
        let e = check_reached(&robot, &goal, &plain);
        assert!(e.position < 1e-3, "{e:?}");
        assert_eq!(plain.approach_distance, Some(0.05));
        let unscaled = plain.trajectory.clone().unwrap();
        assert!(within_scaled_limits(&robot, &unscaled, 1.0, 1.0));

        // Scaling factors: every point within the scaled limits, in every mode.
        for mode in [rest::Mode::Verified, rest::Mode::Paper] {
            let r = http
                .plan(&PlanRequest {
                    mode: Some(mode),
                    max_velocity_scaling_factor: Some(0.25),
                    max_acceleration_scaling_factor: Some(0.5),
                    ..req.clone()
                })
                .await
                .unwrap();
            assert_eq!(r.outcome.name, "SUCCESS", "{mode:?}: {:?}", r.outcome);
            let t = r.trajectory.unwrap();
            assert!(within_scaled_limits(&robot, &t, 0.25, 0.5), "{mode:?}");
            assert!(
                duration(&t) > 1.3 * duration(&unscaled),
                "{mode:?}: {} s against {} s unscaled",
                duration(&t),
                duration(&unscaled)
            );
        }

        // A goal beyond the arm's reach: refused exactly, reached within a position tolerance.
        let far = beyond_reach(&robot, &goal, 0.01);
        let far_req = PlanRequest {
            goal: Some(rest_iso(&far)),
            // The goal object stays where the original goal is; this goal is elsewhere.
            goal_object: None,
            ..req.clone()
        };
        let exact = http.plan(&far_req).await.unwrap();
        assert_eq!(exact.outcome.name, "NO_IK_SOLUTION", "{:?}", exact.outcome);
        let tolerant = PlanRequest {
            goal_tolerance: Some(rest::GoalTolerance {
                position: 0.03,
                orientation: rest::OrientationTolerance::default(),
            }),
            ..far_req.clone()
        };
        for c in [&http, &grpc] {
            let r = c.plan(&tolerant).await.unwrap();
            assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
            let e = check_reached(&robot, &far, &r);
            assert!(
                e.position <= 0.03 + 1e-4 && e.position > 0.005,
                "reached {e:?} of a goal {:.0} mm beyond the reach",
                10.0 + 0.0
            );
            assert!(e.orientation.iter().all(|a| a.abs() < 0.1f64.to_radians()));
            assert!(crate::server::free_at_1mm(
                &robot,
                &far_req,
                r.trajectory.as_ref().unwrap()
            ));
        }

        // The approach: a tilted direction, followed in a straight line.
        let dir = nalgebra::Vector3::new(0.2, 0.0, 1.0).normalize();
        let tilted = PlanRequest {
            pre_grasp_approach: Some(rest::GripperTranslation {
                direction: rest::Vector3 {
                    x: 0.2,
                    y: 0.0,
                    z: 1.0,
                },
                desired_distance: 0.06,
                min_distance: 0.04,
            }),
            ..req.clone()
        };
        for c in [&http, &grpc] {
            let r = c.plan(&tilted).await.unwrap();
            assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
            assert_ne!(
                r.provenance.as_deref(),
                Some("retrieved"),
                "no stored approach has this direction"
            );
            // Nothing blocks it: the whole desired distance.
            let d = r.approach_distance.unwrap();
            assert!((d - 0.06).abs() < 1e-9, "{d}");
            let (moved, off) = last_stretch(&robot, r.trajectory.as_ref().unwrap(), d);
            assert!(
                moved.normalize().angle(&dir) < 2f64.to_radians(),
                "the hand came in along {moved:?}, not {dir:?}"
            );
            assert!(off < 1.5e-3, "{off} m off the line");
            assert!(crate::server::free_at_1mm(
                &robot,
                &tilted,
                r.trajectory.as_ref().unwrap()
            ));
        }

        // A symmetric grasp: turned 1 rad about its approach axis from the stored goal, with a
        // z tolerance of π, the stored trajectory is served as it is.
        let turned = Iso::from_parts(
            goal.translation,
            goal.rotation
                * nalgebra::UnitQuaternion::from_scaled_axis(nalgebra::Vector3::z() * 1.0),
        );
        let symmetric = PlanRequest {
            goal: Some(rest_iso(&turned)),
            goal_tolerance: Some(rest::GoalTolerance {
                position: 0.0,
                orientation: rest::OrientationTolerance {
                    absolute_z_axis_tolerance: std::f64::consts::PI,
                    ..Default::default()
                },
            }),
            ..req.clone()
        };
        let r = http.plan(&symmetric).await.unwrap();
        assert_eq!(
            r.provenance.as_deref(),
            Some("retrieved"),
            "{:?} {}",
            r.outcome,
            r.diagnostics
        );
        let e = check_reached(&robot, &turned, &r);
        assert!(
            (e.orientation[2] + 1.0).abs() < 1e-3 && e.position < 1e-4,
            "{e:?}"
        );

        // Mode paper: a goal 5 mm from the stored one is beyond the paper's 3 mm filter, within a
        // 1 cm tolerance; another approach than the stored one is refused there.
        let moved = Iso::from_parts(
            nalgebra::Translation3::from(goal.translation.vector + nalgebra::Vector3::x() * 0.005),
            goal.rotation,
        );
        let paper = PlanRequest {
            goal: Some(rest_iso(&moved)),
            mode: Some(rest::Mode::Paper),
            ..req.clone()
        };
        let r = http.plan(&paper).await.unwrap();
        assert_eq!(r.outcome.name, "NO_USABLE_SAMPLE", "{:?}", r.outcome);
        let r = http
            .plan(&PlanRequest {
                goal_tolerance: Some(rest::GoalTolerance {
                    position: 0.01,
                    orientation: rest::OrientationTolerance::default(),
                }),
                ..paper.clone()
            })
            .await
            .unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        let e = check_reached(&robot, &moved, &r);
        assert!((e.position - 0.005).abs() < 1e-3, "{e:?}");
        let e = http
            .plan(&PlanRequest {
                pre_grasp_approach: tilted.pre_grasp_approach.clone(),
                ..paper.clone()
            })
            .await
            .unwrap_err();
        assert_eq!(
            e.api().unwrap().field.as_deref(),
            Some("pre_grasp_approach")
        );

        // A long approach: blocked at its desired distance (the arm folds into the body or IK
        // loses the line), planned shortened when a minimum allows it.
        let approach = |desired: f64, min: f64| PlanRequest {
            pre_grasp_approach: Some(rest::GripperTranslation {
                direction: rest::Vector3 {
                    x: 0.0,
                    y: 0.0,
                    z: 1.0,
                },
                desired_distance: desired,
                min_distance: min,
            }),
            ..req.clone()
        };
        let mut blocked = None;
        for desired in [0.2, 0.3, 0.4, 0.5] {
            let r = http.plan(&approach(desired, desired)).await.unwrap();
            if r.outcome.name != "SUCCESS" {
                println!(
                    "{desired} m approach required: {} ({})",
                    r.outcome.name, r.outcome.message
                );
                blocked = Some(desired);
                break;
            }
        }
        let desired = blocked.expect("an approach of up to 50 cm that is blocked");
        let r = http.plan(&approach(desired, 0.02)).await.unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        let d = r.approach_distance.unwrap();
        assert!(d >= 0.02 - 1e-9 && d < desired, "{d}");
        println!("{desired} m desired, 2 cm minimum: {d:.3} m");
        let (moved, off) = last_stretch(&robot, r.trajectory.as_ref().unwrap(), d);
        assert!(moved.normalize().angle(&nalgebra::Vector3::z()) < 2f64.to_radians());
        assert!((moved.norm() - d).abs() < 2e-3, "{moved:?} against {d}");
        assert!(off < 1.5e-3, "{off} m off the line");

        // Bad values name their field, over both transports.
        let bad: Vec<(PlanRequest, &str)> = vec![
            (
                PlanRequest {
                    goal_tolerance: Some(rest::GoalTolerance {
                        position: -0.01,
                        orientation: rest::OrientationTolerance::default(),
                    }),
                    ..req.clone()
                },
                "goal_tolerance.position",
            ),
            (
                PlanRequest {
                    goal_tolerance: Some(rest::GoalTolerance {
                        position: 0.0,
                        orientation: rest::OrientationTolerance {
                            absolute_z_axis_tolerance: 4.0,
                            ..Default::default()
                        },
                    }),
                    ..req.clone()
                },
                "goal_tolerance.orientation.absolute_z_axis_tolerance",
            ),
            (approach(0.05, 0.06), "pre_grasp_approach.min_distance"),
            (approach(20.0, 0.02), "pre_grasp_approach.desired_distance"),
            (
                PlanRequest {
                    pre_grasp_approach: Some(rest::GripperTranslation {
                        direction: rest::Vector3 {
                            x: 0.0,
                            y: 0.0,
                            z: 0.0,
                        },
                        desired_distance: 0.05,
                        min_distance: 0.05,
                    }),
                    ..req.clone()
                },
                "pre_grasp_approach.direction",
            ),
            (
                PlanRequest {
                    max_velocity_scaling_factor: Some(0.001),
                    ..req.clone()
                },
                "max_velocity_scaling_factor",
            ),
            (
                PlanRequest {
                    max_acceleration_scaling_factor: Some(1.5),
                    ..req.clone()
                },
                "max_acceleration_scaling_factor",
            ),
        ];
        assert_refused(
            [&http, &grpc],
            bad.into_iter().map(|(b, f)| (b, [f, f])).collect(),
        )
        .await;
        s.stop().await;
    });
}

#[test]
fn a_grasp_set_is_answered_with_the_best_goal_served_stored_first() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let req = example_request();
    let goal = iso(req.goal.as_ref().unwrap());
    let far = beyond_reach(&robot, &goal, 0.02);
    let grasp = |p: &Iso, id: &str, quality: Option<f64>| rest::Grasp {
        id: Some(id.into()),
        grasp_pose: rest_iso(p),
        grasp_quality: quality,
        pre_grasp_approach: None,
        goal_tolerance: None,
    };
    let set = |grasps: Vec<rest::Grasp>| PlanRequest {
        goal: None,
        possible_grasps: Some(grasps),
        ..req.clone()
    };
    // A goal no stored trajectory ends near (4 cm above: beyond the pose filter) that planning
    // reaches on its own.
    let aside = Iso::from_parts(
        nalgebra::Translation3::from(
            goal.translation.vector + nalgebra::Vector3::new(0.0, 0.0, 0.04),
        ),
        goal.rotation,
    );
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = start_seeded("grasp-set").await;
        let http = Client::http(&s.http);
        let grpc = Client::grpc(&s.grpc).unwrap();
        let alone = http
            .plan(&PlanRequest {
                goal: Some(rest_iso(&aside)),
                goal_object: None,
                ..req.clone()
            })
            .await
            .unwrap();
        assert_eq!(
            (alone.outcome.name.as_str(), alone.provenance.as_deref()),
            ("SUCCESS", Some("planned")),
            "{:?}",
            alone.outcome
        );

        // Unreachable first, the stored goal second: the second, over both transports.
        for c in [&http, &grpc] {
            let r = c
                .plan(&set(vec![
                    grasp(&far, "far", None),
                    grasp(&goal, "stored", None),
                ]))
                .await
                .unwrap();
            assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
            assert_eq!(
                (r.grasp_index, r.grasp_id.as_deref()),
                (Some(1), Some("stored"))
            );
            assert_eq!(r.provenance.as_deref(), Some("retrieved"));
            let tries = r.diagnostics["grasps"].as_array().unwrap();
            assert_eq!(tries[0]["grasp_index"], 0);
            assert_eq!(tries[0]["outcome"], "no_stored_candidate");
            assert_eq!(tries[1]["outcome"], "served");
        }

        // A goal planning reaches, listed first, and the stored one: stored trajectories first.
        let r = http
            .plan(&set(vec![
                grasp(&aside, "aside", None),
                grasp(&goal, "stored", None),
            ]))
            .await
            .unwrap();
        assert_eq!(
            (r.grasp_index, r.provenance.as_deref()),
            (Some(1), Some("retrieved"))
        );

        // Quality decides the order: the higher one is tried first, whatever the list says.
        let r = http
            .plan(&set(vec![
                grasp(&goal, "stored", Some(0.2)),
                grasp(&aside, "aside", Some(0.9)),
            ]))
            .await
            .unwrap();
        let tries = r.diagnostics["grasps"].as_array().unwrap();
        assert_eq!(tries[0]["grasp_index"], 1, "{tries:?}");
        // (`aside` has no stored candidate: the stored goal is still served in the first phase.)
        assert_eq!(
            (r.grasp_index, r.grasp_id.as_deref()),
            (Some(0), Some("stored"))
        );

        // Nothing stored for either: planned, the first that planning reaches.
        let r = http
            .plan(&set(vec![
                grasp(&far, "far", None),
                grasp(&aside, "aside", None),
            ]))
            .await
            .unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        assert_eq!(
            (r.grasp_index, r.provenance.as_deref()),
            (Some(1), Some("planned"))
        );
        let phases: Vec<(&str, &str)> = r.diagnostics["grasps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| (t["phase"].as_str().unwrap(), t["outcome"].as_str().unwrap()))
            .collect();
        assert_eq!(
            phases,
            [
                ("stored", "no_stored_candidate"),
                ("stored", "no_stored_candidate"),
                ("planned", "no_ik"),
                ("planned", "served")
            ]
        );
        assert!(crate::server::free_at_1mm(
            &robot,
            &PlanRequest {
                goal: Some(rest_iso(&aside)),
                ..req.clone()
            },
            r.trajectory.as_ref().unwrap()
        ));

        // None served: the failure of the goals, every try listed.
        let far2 = beyond_reach(&robot, &aside, 0.02);
        let r = http
            .plan(&set(vec![
                grasp(&far, "far", None),
                grasp(&far2, "far2", None),
            ]))
            .await
            .unwrap();
        assert_eq!(r.outcome.name, "NO_IK_SOLUTION", "{:?}", r.outcome);
        assert_eq!(r.grasp_index, None);
        assert_eq!(r.diagnostics["grasps"].as_array().unwrap().len(), 4);

        // Bad sets name their field.
        let mut both = set(vec![grasp(&goal, "g", None)]);
        both.goal = Some(rest_iso(&goal));
        let mut bad_tolerance = vec![grasp(&goal, "g", None), grasp(&aside, "a", None)];
        bad_tolerance[1].goal_tolerance = Some(rest::GoalTolerance {
            position: -1.0,
            orientation: rest::OrientationTolerance::default(),
        });
        // (gRPC cannot tell an empty repeated field from an absent one: no goal at all.)
        let cases = vec![
            (both, ["possible_grasps", "possible_grasps"]),
            (set(vec![]), ["possible_grasps", "goal"]),
            (
                PlanRequest {
                    goal: None,
                    ..req.clone()
                },
                ["goal", "goal"],
            ),
            (
                set(bad_tolerance),
                [
                    "possible_grasps[1].goal_tolerance.position",
                    "possible_grasps[1].goal_tolerance.position",
                ],
            ),
        ];
        assert_refused([&http, &grpc], cases).await;
        s.stop().await;
    });
}

#[test]
fn a_joint_space_goal_is_planned_to_and_bad_ones_are_named() {
    use rand::SeedableRng;
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let req = example_request();
    let names = robot.group().joint_names.clone();
    let constraints = |q: &[f64]| -> Vec<rest::JointConstraint> {
        names
            .iter()
            .zip(q)
            .map(|(n, v)| rest::JointConstraint {
                joint_name: n.clone(),
                position: *v,
                tolerance_above: 1e-3,
                tolerance_below: 1e-3,
            })
            .collect()
    };
    let to = |q: &[f64]| PlanRequest {
        goal: None,
        joint_constraints: Some(constraints(q)),
        ..req.clone()
    };
    let sc = scene::Scenario::from_assets(&aad_tests::assets()).unwrap();
    let env = server::convert::prepare(&sc, &robot, &req)
        .unwrap()
        .environment;
    let world = robot::CollisionWorld::new(robot.clone(), &env).unwrap();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = start_seeded("joint-goal").await;
        let http = Client::http(&s.http);
        let grpc = Client::grpc(&s.grpc).unwrap();
        // A configuration the stored trajectory passes through (free in this scene).
        let stored = http.plan(&req).await.unwrap().trajectory.unwrap();
        let target = stored.points[stored.points.len() / 2].positions.clone();
        for c in [&http, &grpc] {
            let r = c
                .plan(&PlanRequest {
                    max_velocity_scaling_factor: Some(0.5),
                    ..to(&target)
                })
                .await
                .unwrap();
            assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
            assert_eq!(r.provenance.as_deref(), Some("planned"));
            let t = r.trajectory.as_ref().unwrap();
            let last = &t.points.last().unwrap().positions;
            assert!(last.iter().zip(&target).all(|(a, b)| (a - b).abs() < 1e-9));
            assert!(within_scaled_limits(&robot, t, 0.5, 1.0));
            assert!(crate::server::free_at_1mm(&robot, &req, t));
            check_reached(&robot, &robot.grasp_pose(&target).unwrap(), &r);
        }
        // A configuration in the table: GOAL_IN_COLLISION, naming the pair.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15_400);
        let colliding = (0..10_000)
            .map(|_| robot.random_configuration(&mut rng))
            .find(|q| {
                world
                    .contacts(q)
                    .unwrap()
                    .iter()
                    .any(|c| c.b.starts_with("table"))
            })
            .expect("a configuration in the table");
        let r = http.plan(&to(&colliding)).await.unwrap();
        assert_eq!(
            (r.outcome.code, r.outcome.name.as_str()),
            (-12, "GOAL_IN_COLLISION"),
            "{:?}",
            r.outcome
        );
        assert!(r.outcome.message.contains("table"), "{}", r.outcome.message);
        // Bad joint goals name their field.
        let mut unknown = constraints(&target);
        unknown[0].joint_name = "NO_SUCH_JOINT".into();
        let mut twice = constraints(&target);
        twice[1].joint_name = twice[0].joint_name.clone();
        let mut out = constraints(&target);
        out[2].position = 9.0;
        let cases = vec![
            (
                PlanRequest {
                    joint_constraints: Some(unknown),
                    ..to(&target)
                },
                "joint_constraints[0].joint_name",
            ),
            (
                PlanRequest {
                    joint_constraints: Some(twice),
                    ..to(&target)
                },
                "joint_constraints[1].joint_name",
            ),
            (
                PlanRequest {
                    joint_constraints: Some(out),
                    ..to(&target)
                },
                "joint_constraints[2].position",
            ),
            (
                PlanRequest {
                    joint_constraints: Some(constraints(&target)[1..].to_vec()),
                    ..to(&target)
                },
                "joint_constraints",
            ),
            (
                PlanRequest {
                    goal: req.goal,
                    ..to(&target)
                },
                "joint_constraints",
            ),
            (
                PlanRequest {
                    mode: Some(rest::Mode::Paper),
                    ..to(&target)
                },
                "joint_constraints",
            ),
            (
                PlanRequest {
                    goal_tolerance: Some(rest::GoalTolerance::default()),
                    ..to(&target)
                },
                "goal_tolerance",
            ),
        ];
        assert_refused(
            [&http, &grpc],
            cases.into_iter().map(|(b, f)| (b, [f, f])).collect(),
        )
        .await;
        s.stop().await;
    });
}
