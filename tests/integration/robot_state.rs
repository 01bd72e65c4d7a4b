//! The whole robot state in a request (issue 14, part 4; the default right-arm pose is tested in
//! `collision.rs`): `robot_state.joint_state` gives the joints outside the planning group (HIRO's right
//! arm here) for this request, or the group's joints as the start. The answer is checked with
//! that state — a stored trajectory the other arm would hit is not served — and every returned
//! trajectory is re-checked here against the robot in that state (self-collision included).

use std::sync::Arc;

use client::Client;
use rand::{Rng, SeedableRng};
use robot::{CollisionWorld, Robot};

use wire::ErrorCode;
use wire::rest::{self, PlanRequest};

use crate::server::{example_request, start_seeded};

fn state(pairs: &[(&str, f64)]) -> rest::RobotState {
    rest::RobotState {
        joint_state: rest::JointState {
            name: pairs.iter().map(|(n, _)| n.to_string()).collect(),
            position: pairs.iter().map(|(_, v)| *v).collect(),
        },
    }
}

const RARM: [&str; 6] = [
    "RARM_JOINT0",
    "RARM_JOINT1",
    "RARM_JOINT2",
    "RARM_JOINT3",
    "RARM_JOINT4",
    "RARM_JOINT5",
];

#[test]
fn the_other_arm_where_the_request_says_decides_what_is_served() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let req = example_request();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = start_seeded("robot-state").await;
        let http = Client::http(&s.http);
        // Without a robot state: the stored trajectory, as always.
        let plain = http.plan(&req).await.unwrap();
        assert_eq!(
            plain.provenance.as_deref(),
            Some("retrieved"),
            "{:?}",
            plain.outcome
        );
        let stored = plain.trajectory.unwrap();
        // Right-arm states (seeded draws within the limits) in which the robot at `home` is
        // free but the stored trajectory hits the right arm or the table through it.
        let limits: Vec<_> = RARM
            .iter()
            .map(|n| robot.model().joints()[robot.model().joint_id(n).unwrap()].limits)
            .collect();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let home = robot.named_pose("home").unwrap().to_vec();
        let mut blocking = None;
        let mut harmless = None;
        for _ in 0..2000 {
            let values: Vec<(usize, String, f64)> = RARM
                .iter()
                .zip(&limits)
                .enumerate()
                .map(|(i, (n, l))| (i, n.to_string(), rng.random_range(l.lower..=l.upper)))
                .collect();
            let Ok(variant) = robot.with_joint_values("rarm", &values, 0.0) else {
                continue;
            };
            let variant = Arc::new(variant);
            let sc = scene::Scenario::from_assets(&aad_tests::assets()).unwrap();
            let p = server::convert::prepare(&sc, &robot, &req).unwrap();
            let w = CollisionWorld::new(variant.clone(), &p.environment).unwrap();
            if !w.is_valid(&home).unwrap() {
                continue;
            }
            let pairs: Vec<(&str, f64)> = values
                .iter()
                .map(|(_, n, v)| (RARM[RARM.iter().position(|r| r == n).unwrap()], *v))
                .collect();
            if crate::server::free_at_1mm(&variant, &req, &stored) {
                harmless.get_or_insert((variant, pairs));
            } else {
                blocking.get_or_insert((variant, pairs));
            }
            if blocking.is_some() && harmless.is_some() {
                break;
            }
        }
        let (blocker, pairs) = blocking.expect("a right-arm state that blocks the stored path");
        let r = http
            .plan(&PlanRequest {
                robot_state: Some(state(&pairs)),
                ..req.clone()
            })
            .await
            .unwrap();
        println!(
            "with the right arm in the way: {} ({})",
            r.outcome.name, r.outcome.message
        );
        assert_ne!(
            r.provenance.as_deref(),
            Some("retrieved"),
            "the stored path would hit it"
        );
        if let Some(t) = &r.trajectory {
            assert!(
                crate::server::free_at_1mm(&blocker, &req, t),
                "the answer is free with the right arm there"
            );
        }
        let (variant, pairs) = harmless.expect("a right-arm state that leaves the path free");
        let r = http
            .plan(&PlanRequest {
                robot_state: Some(state(&pairs)),
                ..req.clone()
            })
            .await
            .unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        assert!(crate::server::free_at_1mm(
            &variant,
            &req,
            r.trajectory.as_ref().unwrap()
        ));
        // The group's joints in the robot state are the start.
        let mut q = home.clone();
        q[0] = 0.1;
        let names = robot.group().joint_names.clone();
        let with_start: Vec<(&str, f64)> = names
            .iter()
            .map(String::as_str)
            .zip(q.iter().copied())
            .collect();
        let r = http
            .plan(&PlanRequest {
                robot_state: Some(state(&with_start)),
                ..req.clone()
            })
            .await
            .unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        assert_eq!(r.trajectory.unwrap().points[0].positions, q);
        // Bad states name the field.
        let bad: Vec<(rest::RobotState, Option<Vec<f64>>, &str)> = vec![
            (
                state(&[("NO_SUCH_JOINT", 0.0)]),
                None,
                "robot_state.joint_state.name[0]",
            ),
            (
                state(&[("RARM_JOINT0", 0.0), ("CHEST_JOINT0", 0.0)]),
                Some(home.clone()),
                "robot_state.joint_state.name[1]",
            ),
            (
                state(&[("RARM_JOINT0", 9.0)]),
                None,
                "robot_state.joint_state.name[0]",
            ),
            (
                state(&[("RARM_JOINT0", 0.0), ("RARM_JOINT0", 0.1)]),
                None,
                "robot_state.joint_state.name[1]",
            ),
            (
                state(&[("CHEST_JOINT0", 0.0)]),
                None,
                "robot_state.joint_state.name",
            ),
            (
                rest::RobotState {
                    joint_state: rest::JointState {
                        name: vec!["RARM_JOINT0".into()],
                        position: vec![],
                    },
                },
                None,
                "robot_state.joint_state.position",
            ),
        ];
        for (rs, start, field) in bad {
            for c in [Client::http(&s.http), Client::grpc(&s.grpc).unwrap()] {
                let e = c
                    .plan(&PlanRequest {
                        robot_state: Some(rs.clone()),
                        start: start.clone(),
                        ..req.clone()
                    })
                    .await
                    .unwrap_err();
                let e = e.api().unwrap();
                assert_eq!(e.code, ErrorCode::InvalidArgument, "{field}: {e}");
                assert_eq!(e.field.as_deref(), Some(field), "{e}");
            }
        }
        s.stop().await;
    });
}
