//! Issue 14, "done when": goals the reference HIRO can reach are not refused as unreachable.
//! Goals come from a generator that shares nothing with the planner or our grasp list: uniform
//! draws of the group (their own seed) that the reference — HiroNX.urdf's meshes as convex
//! parts, its own SRDF's checked pairs — calls free by at least 5 mm in a condition-2 scene
//! (and whose raw meshes do not intersect on the pairs that SRDF calls never in collision),
//! with the grasp frame in the scenario's voxel space above the table; the goal is that grasp
//! frame's pose. Each goal is sent to the real server in mode `verified`; every returned
//! trajectory is re-checked at 1 mm against our model and against the reference's parts.

use std::sync::Arc;

use client::Client;
use rand::SeedableRng;
use robot::{CollisionWorld, Robot};
use wire::rest::{self, PlanRequest};

use crate::server::{free_at_1mm, fresh_dir, request_parts, start};

#[test]
fn goals_the_reference_reaches_with_5mm_to_spare_get_an_ik_solution() {
    let Some(shared) = aad_tests::shared_dir("goals_the_reference_reaches") else {
        return;
    };
    let assets = aad_tests::assets();
    let reference = crate::start_states::reference_robot(&shared, "reference-goals-cache");
    let ours = Arc::new(Robot::hiro(&assets).unwrap());
    let sc = scene::Scenario::from_assets(&assets).unwrap();
    let (t, v) = (sc.table.position, &sc.voxels);
    let lo = [0, 1, 2].map(|i| t[i] + v.origin[i]);
    let hi = [0, 1, 2].map(|i| lo[i] + v.dims[i] as f64 * v.voxel);
    let tip = reference.model().link_id("LARM_GRASP_Link").unwrap();
    let meshes = aad_tests::ReferenceMeshes::load(&shared, &reference);
    let never = crate::start_states::never_pairs(&reference);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(14_201);
    let mut requests = Vec::new();
    let mut drawn_at = Vec::new();
    let mut drawn = 0;
    for seed in 14_200..14_210u64 {
        // The reference places the mug (the scene generator keeps it reachable): nothing here
        // depends on our geometry.
        let s = scene::random_scene(&sc, &reference, "2", seed).unwrap();
        let env = s.environment(&sc).unwrap();
        let world = CollisionWorld::new(reference.clone(), &env).unwrap();
        let (mut objects, goal_object) = request_parts(&sc, &s);
        // The mug is one more obstacle here: the goals are not grasps of it.
        objects.extend(goal_object.into_iter().map(|o| rest::SceneObject {
            name: o.name.trim_start_matches("goal/").to_string(),
            ..o
        }));
        let mut found = 0;
        while found < 10 {
            drawn += 1;
            assert!(drawn < 200_000, "no configuration passes the filters");
            let q = ours.random_configuration(&mut rng);
            let pose = reference.fk(&q).unwrap()[tip];
            let p = pose.translation.vector;
            if !(0..3).all(|i| p[i] > lo[i] && p[i] < hi[i])
                || !world.is_clear_by(&q, 0.005).unwrap()
                || meshes.touching(&reference, &q, &never).is_some()
            {
                continue;
            }
            found += 1;
            drawn_at.push((q.clone(), env.clone()));
            requests.push(PlanRequest {
                seed: Some(seed),
                deadline: Some(10.0),
                ..PlanRequest::new(
                    rest::Scene::Objects(objects.clone()),
                    server::convert::rest_pose(&robot::Pose::from_iso(&pose)),
                )
            });
        }
    }
    let rt = tokio::runtime::Runtime::new().unwrap();
    let outcomes = rt.block_on(async {
        let config = server::Config {
            seed_entries: 0,
            deadline: std::time::Duration::from_secs(10),
            ..server::Config::default()
        };
        let s = start(&fresh_dir("reference-goals"), config).await;
        let http = Client::http(&s.http);
        let mut out = Vec::new();
        for req in &requests {
            let r = http.plan(req).await.unwrap();
            if let Some(t) = &r.trajectory {
                assert!(
                    free_at_1mm(&ours, req, t),
                    "a returned trajectory touches our model"
                );
                assert!(
                    free_at_1mm(&reference, req, t),
                    "a returned trajectory touches the reference's parts"
                );
            }
            out.push(r.outcome.name);
        }
        s.stop().await;
        out
    });
    // Why a goal failed: is the reference's own configuration for it in collision in our model,
    // and on which pairs?
    let mut why = std::collections::BTreeMap::<(String, String), usize>::new();
    for (o, (q, env)) in outcomes.iter().zip(&drawn_at) {
        if o == "SUCCESS" {
            continue;
        }
        let contacts = CollisionWorld::new(ours.clone(), env)
            .unwrap()
            .contacts(q)
            .unwrap();
        let pairs = if contacts.is_empty() {
            "free in our model".to_string()
        } else {
            let names: Vec<String> = contacts
                .iter()
                .map(|c| format!("{}/{}", c.a, c.b))
                .collect();
            names.join(" + ")
        };
        *why.entry((o.clone(), pairs)).or_default() += 1;
    }
    println!("the reference's own configuration of each goal that failed, in our model: {why:#?}");
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    for o in &outcomes {
        *counts.entry(o.clone()).or_default() += 1;
    }
    let no_ik = counts.get("NO_IK_SOLUTION").copied().unwrap_or(0);
    println!(
        "{} goals the reference reaches with 5 mm to spare ({drawn} drawn): {counts:?}",
        outcomes.len()
    );
    assert_eq!(outcomes.len(), 100);
    // Issue 14's target: at most 1 % NO_IK_SOLUTION (none measured with the shipped primitives
    // and the server's wider IK search; docs/EVALUATION.md).
    assert!(
        no_ik <= 1,
        "{no_ik} of {} NO_IK_SOLUTION (issue 14 asks for at most 1 %)",
        outcomes.len()
    );
}
