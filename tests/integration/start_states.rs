//! Real start states (issue 14, part 5): a start a hair outside a joint limit is clamped; a start
//! free in the exact model but inside the planner's transit margin, or in slight penetration,
//! is moved out by a checked escape motion and then planned from; deeper penetration, or a
//! request that forbids the escape, is refused with the pairs and depths named. Every returned
//! trajectory is re-checked here against the request's exact scene.

use std::sync::Arc;

use client::Client;
use robot::{CollisionWorld, Robot};
use wire::rest::{self, PlanRequest};

use crate::server::{example_request, fresh_dir, start};

/// The request's exact obstacles (table, scene objects, goal object), as the server builds them.
fn exact_world(robot: &Arc<Robot>, req: &PlanRequest) -> CollisionWorld {
    let sc = scene::Scenario::from_assets(&aad_tests::assets()).unwrap();
    let p = server::convert::prepare(&sc, robot, req).unwrap();
    CollisionWorld::new(robot.clone(), &p.environment).unwrap()
}

/// A sphere of radius `r` beside the hand at `q`, its surface `gap` metres from the robot
/// (negative: that deep into it), found by bisection along +y from the hand.
fn sphere_at_gap(
    robot: &Arc<Robot>,
    req: &PlanRequest,
    q: &[f64],
    r: f64,
    gap: f64,
) -> rest::SceneObject {
    let hand = robot.model().link_id("LARM_JOINT5_Link").unwrap();
    let p = robot.fk(q).unwrap()[hand].translation.vector;
    let object = |y: f64| rest::SceneObject {
        name: "sphere".into(),
        shape: rest::SolidPrimitive {
            kind: rest::PrimitiveType::Sphere,
            dimensions: vec![r],
        },
        pose: rest::Pose {
            position: rest::Vector3 { x: p.x, y, z: p.z },
            orientation: rest::Quaternion::default(),
        },
    };
    let signed = |y: f64| {
        let mut with = req.clone();
        if let rest::Scene::Objects(o) = &mut with.scene {
            o.push(object(y));
        }
        let w = exact_world(robot, &with);
        let deep = w.penetrations(q).unwrap();
        match deep.iter().find(|d| d.contact.b == "sphere") {
            Some(d) => -d.depth,
            None => w.obstacle_distance(q).unwrap().distance,
        }
    };
    let (mut lo, mut hi) = (p.y, p.y + 0.3);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if signed(mid) < gap {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let o = object(hi);
    let got = signed(hi);
    assert!((got - gap).abs() < 2e-4, "wanted {gap}, got {got}");
    o
}

fn with_object(req: &PlanRequest, o: rest::SceneObject) -> PlanRequest {
    let mut r = req.clone();
    if let rest::Scene::Objects(list) = &mut r.scene {
        list.push(o);
    }
    r
}

/// Every segment of `t` free in `world` at 1 mm, from segment `from` on.
fn free_from(world: &CollisionWorld, t: &rest::JointTrajectory, from: usize) -> bool {
    t.points.windows(2).skip(from).all(|w| {
        world
            .check_motion_with(&w[0].positions, &w[1].positions, 0.001)
            .unwrap()
            .valid
    })
}

#[test]
fn starts_a_hair_out_of_limits_inside_the_margin_or_slightly_in_an_obstacle_are_planned_from() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let home = robot.named_pose("home").unwrap().to_vec();
    let req = PlanRequest {
        start: Some(home.clone()),
        ..example_request()
    };
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 1,
            // Generous: a loaded machine must not turn an escape into a timeout.
            deadline: std::time::Duration::from_secs(30),
            ..server::Config::default()
        };
        let s = start(&fresh_dir("starts"), config).await;
        let http = Client::http(&s.http);
        // Limits: 0.5 mrad beyond is clamped onto the limit, 2 mrad beyond is bad input.
        let limits = robot.group().limits.clone();
        let mut q = home.clone();
        q[3] = limits[3].upper + 5e-4;
        let r = http
            .plan(&PlanRequest {
                start: Some(q.clone()),
                ..req.clone()
            })
            .await
            .unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        assert_eq!(r.diagnostics["start_clamped"], true);
        let first = &r.trajectory.unwrap().points[0].positions;
        assert_eq!(first[3], limits[3].upper);
        q[3] = limits[3].upper + 2e-3;
        let e = http
            .plan(&PlanRequest {
                start: Some(q),
                ..req.clone()
            })
            .await
            .unwrap_err();
        let e = e.api().unwrap();
        assert_eq!(e.field.as_deref(), Some("start[3]"), "{e}");
        // Inside the 5 mm transit margin (3 mm from a sphere), free in the exact model.
        let near = with_object(&req, sphere_at_gap(&robot, &req, &home, 0.03, 0.003));
        let world = exact_world(&robot, &near);
        assert!(world.is_valid(&home).unwrap());
        let r = http.plan(&near).await.unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        let esc = &r.diagnostics["start_escape"];
        println!(
            "3 mm from a sphere: {} via {esc}",
            r.provenance.as_deref().unwrap_or("-")
        );
        assert!(esc.is_object(), "{}", r.diagnostics);
        assert_eq!(esc["penetration"], 0.0);
        assert!(
            (esc["clearance"].as_f64().unwrap() - 0.003).abs() < 5e-4,
            "{esc}"
        );
        let t = r.trajectory.unwrap();
        assert_eq!(t.points[0].positions, home, "it starts where the robot is");
        assert!(
            free_from(&world, &t, 0),
            "every segment free of the exact scene at 1 mm"
        );
        // Refused when the request forbids the escape.
        let r = http
            .plan(&PlanRequest {
                fix_start_state: Some(false),
                ..near.clone()
            })
            .await
            .unwrap();
        assert_eq!(r.outcome.name, "START_STATE_IN_COLLISION");
        assert!(
            r.outcome.message.contains("fix_start_state"),
            "{:?}",
            r.outcome
        );
        // 1 mm into the sphere: escaped, never deeper on the way out, then free.
        let into = with_object(&req, sphere_at_gap(&robot, &req, &home, 0.03, -0.001));
        let world = exact_world(&robot, &into);
        let r = http.plan(&into).await.unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        let esc = &r.diagnostics["start_escape"];
        println!(
            "1 mm into a sphere: {} via {esc}",
            r.provenance.as_deref().unwrap_or("-")
        );
        assert!(
            (esc["penetration"].as_f64().unwrap() - 0.001).abs() < 3e-4,
            "{esc}"
        );
        let t = r.trajectory.unwrap();
        assert_eq!(t.points[0].positions, home);
        // The trajectory passes through the escape's end (timing follows the path exactly).
        let to: Vec<f64> = serde_json::from_value(esc["to"].clone()).unwrap();
        let k = t
            .points
            .iter()
            .position(|p| {
                p.positions
                    .iter()
                    .zip(&to)
                    .all(|(a, b)| (a - b).abs() < 1e-9)
            })
            .expect("the escape's end is a point of the trajectory");
        let mut deepest = f64::INFINITY;
        for w in t.points[..=k].windows(2) {
            let (a, b) = (&w[0].positions, &w[1].positions);
            for i in 0..=50 {
                let f = f64::from(i) / 50.0;
                let q: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + f * (y - x)).collect();
                let d = world
                    .penetrations(&q)
                    .unwrap()
                    .first()
                    .map_or(0.0, |p| p.depth);
                assert!(
                    d <= deepest + 3e-4,
                    "deeper on the way out: {d} after {deepest}"
                );
                deepest = d;
            }
        }
        assert_eq!(deepest, 0.0);
        assert!(
            free_from(&world, &t, k),
            "after the escape every segment is free"
        );
        // 5 mm in: refused, the pair and its depth named.
        let deep = with_object(&req, sphere_at_gap(&robot, &req, &home, 0.03, -0.005));
        let r = http.plan(&deep).await.unwrap();
        assert_eq!(r.outcome.name, "START_STATE_IN_COLLISION");
        println!("5 mm into a sphere: {}", r.outcome.message);
        assert!(
            r.outcome.message.contains("sphere") && r.outcome.message.contains("mm"),
            "{:?}",
            r.outcome
        );
        s.stop().await;
    });
}

/// A start our primitives put slightly into the robot itself (the model's slack: a measured state
/// is never really inside itself) is escaped like a shallow obstacle contact — no pair deeper on
/// the way, free at the end; a deeper self-contact is refused with the pair and depth named.
#[test]
fn a_shallow_self_contact_at_the_start_is_escaped_and_a_deep_one_refused() {
    use rand::SeedableRng;
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let env = robot::Environment::default();
    let alone = CollisionWorld::new(robot.clone(), &env).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(14_500);
    // The first random configurations whose only contacts are the robot's own, at most 1.5 mm
    // and more than 3 mm deep.
    let (mut shallow, mut deep) = (None, None);
    for _ in 0..100_000 {
        if shallow.is_some() && deep.is_some() {
            break;
        }
        let q = robot.random_configuration(&mut rng);
        let pairs = alone.penetrations(&q).unwrap();
        let Some(d) = pairs.first().map(|p| p.depth) else {
            continue;
        };
        if (2e-4..1.5e-3).contains(&d) && shallow.is_none() {
            shallow = Some(q);
        } else if (3e-3..1e-2).contains(&d) && deep.is_none() {
            deep = Some(q);
        }
    }
    let (shallow, deep) = (shallow.unwrap(), deep.unwrap());
    let fix = |q: &[f64]| {
        planner::fix_start(
            &robot,
            &env,
            q,
            0.005,
            0.0005,
            &planner::EscapeOptions::default(),
            std::time::Instant::now() + std::time::Duration::from_secs(30),
        )
        .unwrap()
    };
    let planner::StartFix::Escaped(e) = fix(&shallow) else {
        panic!("a shallow self-contact is escaped");
    };
    println!(
        "self-contact {:.2} mm deep: escaped by {:.3} rad ({} candidates)",
        e.penetration * 1e3,
        e.length,
        e.tried
    );
    assert!(e.penetration > 0.0 && e.penetration < 1.5e-3);
    assert_eq!(e.path[0], shallow);
    assert!(alone.is_valid(&e.path[1]).unwrap(), "free at the end");
    let mut least = e.penetration;
    for i in 1..=200 {
        let t = f64::from(i) / 200.0;
        let q: Vec<f64> = e.path[0]
            .iter()
            .zip(&e.path[1])
            .map(|(a, b)| a + t * (b - a))
            .collect();
        let pairs = alone.penetrations(&q).unwrap();
        let d = pairs.first().map_or(0.0, |p| p.depth);
        assert!(
            d <= least + 3e-4,
            "deeper on the way out: {d} after {least}"
        );
        least = least.min(d);
    }
    match fix(&deep) {
        planner::StartFix::Refused { reason, pairs } => {
            println!("deeper self-contact: {reason}");
            assert!(
                reason.contains("self-collision") && reason.contains("mm deep"),
                "{reason}"
            );
            assert!(
                pairs
                    .iter()
                    .any(|p| !p.contact.environment && p.depth > 3e-3)
            );
        }
        other => panic!("a 3 mm self-contact is refused, got {other:?}"),
    }
}

/// The reference HIRO as a collision model: HiroNX.urdf with its meshes (as convex parts, which
/// enclose them) and, as the allowed-collision matrix, the pairs its own MoveIt configuration
/// (`hironx_moveit_config/config/HiroNX.srdf`) disables — the reference's choices, not ours.
pub(crate) fn reference_robot(shared: &std::path::Path, cache: &str) -> Arc<Robot> {
    let assets = aad_tests::assets();
    let opts = robot::mesh::MeshOptions {
        package_path: robot::mesh::PackagePath::new(vec![
            shared.join("reference/hiro/rtmros_hironx"),
        ]),
        cache_dir: Some(crate::server::fresh_dir(cache)),
        ..robot::mesh::MeshOptions::default()
    };
    let urdf = aad_tests::reference_urdf(shared);
    let (mut model, _) = robot::RobotModel::from_urdf_file_with_meshes(&urdf, &opts).unwrap();
    model.adopt_frames(&robot::RobotModel::from_urdf_file(&assets.join("hiro/hiro.urdf")).unwrap());
    let mut acm = robot::Acm::empty();
    for (a, b, reason) in srdf_pairs(shared) {
        acm.allow(&a, &b, reason);
    }
    let config = robot::RobotConfig::from_file(&assets.join("hiro/robot.toml")).unwrap();
    Arc::new(Robot::from_parts(model, &config, acm).unwrap())
}

/// The pairs HiroNX.srdf disables, with its reasons.
fn srdf_pairs(shared: &std::path::Path) -> Vec<(String, String, robot::acm::Reason)> {
    let srdf = std::fs::read_to_string(
        shared.join("reference/hiro/rtmros_hironx/hironx_moveit_config/config/HiroNX.srdf"),
    )
    .unwrap();
    let attr = |tag: &str, name: &str| -> String {
        let k = format!("{name}=\"");
        let i = tag.find(&k).unwrap() + k.len();
        tag[i..i + tag[i..].find('"').unwrap()].to_string()
    };
    srdf.split("<disable_collisions")
        .skip(1)
        .map(|tag| {
            let reason = match attr(tag, "reason").as_str() {
                "Adjacent" => robot::acm::Reason::Adjacent,
                "Default" | "Always" => robot::acm::Reason::Always,
                _ => robot::acm::Reason::Never,
            };
            (attr(tag, "link1"), attr(tag, "link2"), reason)
        })
        .collect()
}

/// The link pairs `reference` (see [`reference_robot`]) allows as "Never" in collision, the
/// SRDF's reason. Its meshes contradict that for some (the upper arm against the chest: their
/// meshes intersect in 4 % of the starts below), so a configuration is free on the reference only
/// if these meshes do not intersect either.
pub(crate) fn never_pairs(reference: &Robot) -> Vec<(String, String)> {
    reference
        .acm()
        .entries()
        .filter(|(a, b, r)| *r == robot::acm::Reason::Never && a.1.is_none() && b.1.is_none())
        .map(|(a, b, _)| (a.0.clone(), b.0.clone()))
        .collect()
}

/// Issue 14, "done when": start states that the reference HIRO calls free by at least 1 cm —
/// from every obstacle of a scene and between every pair of links its own MoveIt configuration
/// checks, on the convex parts of its meshes (so the meshes are at least as far apart), and with
/// no intersection of the raw meshes on the pairs that configuration calls never in collision —
/// are accepted by our shipped model: free, or escaped out of the transit margin, never refused.
/// Scenes are condition-2 scenes of seeds no other test uses; configurations are uniform draws
/// of the group with their own seed, kept when the reference says free by 1 cm, 50 per scene.
#[test]
fn starts_the_reference_meshes_call_free_by_a_centimetre_are_accepted() {
    let Some(shared) = aad_tests::shared_dir("starts_the_reference_meshes_call_free") else {
        return;
    };
    use rand::SeedableRng;
    let assets = aad_tests::assets();
    let reference = reference_robot(&shared, "start-acceptance-cache");
    let ours = Arc::new(Robot::hiro(&assets).unwrap());
    let sc = scene::Scenario::from_assets(&assets).unwrap();
    let meshes = aad_tests::ReferenceMeshes::load(&shared, &reference);
    let never = never_pairs(&reference);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(14_001);
    let (mut kept, mut drawn, mut free, mut escaped) = (0, 0, 0, 0);
    let mut meshes_touch = std::collections::BTreeMap::<String, usize>::new();
    let mut refused = Vec::new();
    for seed in 14_000..14_020u64 {
        // The reference places the mug (the scene generator keeps it reachable): nothing here
        // depends on our geometry.
        let s = scene::random_scene(&sc, &reference, "2", seed).unwrap();
        let env = s.environment(&sc).unwrap();
        let reference_world = CollisionWorld::new(reference.clone(), &env).unwrap();
        let mut in_scene = 0;
        while in_scene < 50 {
            drawn += 1;
            assert!(drawn < 200_000, "no configuration passes the filters");
            let q = ours.random_configuration(&mut rng);
            if !reference_world.is_clear_by(&q, 0.01).unwrap() {
                continue;
            }
            if let Some((a, b)) = meshes.touching(&reference, &q, &never) {
                *meshes_touch.entry(format!("{a} / {b}")).or_default() += 1;
                continue;
            }
            in_scene += 1;
            kept += 1;
            let fix = planner::fix_start(
                &ours,
                &env,
                &q,
                0.005,
                0.001,
                &planner::EscapeOptions::default(),
                std::time::Instant::now() + std::time::Duration::from_secs(5),
            )
            .unwrap();
            match fix {
                planner::StartFix::Free => free += 1,
                planner::StartFix::Escaped(e) => {
                    escaped += 1;
                    // The escape motion, executed on the reference meshes at 1 mm.
                    // (and the raw meshes of the pairs the SRDF never checks, at its end).
                    let m = reference_world
                        .check_motion_with(&e.path[0], &e.path[1], 0.001)
                        .unwrap();
                    assert!(
                        m.valid && meshes.touching(&reference, &e.path[1], &never).is_none(),
                        "scene {seed}: the escape from {q:?} touches the reference meshes"
                    );
                }
                planner::StartFix::Refused { pairs, .. } => refused.push((seed, q, pairs)),
            }
        }
    }
    println!(
        "{kept} starts the reference calls free by 1 cm ({drawn} drawn): {free} free in our \
         transit margin, {escaped} escaped, {} refused",
        refused.len()
    );
    let mut by_pair = std::collections::BTreeMap::<String, usize>::new();
    for (_, _, pairs) in &refused {
        for p in pairs {
            *by_pair
                .entry(format!("{} / {}", p.contact.a, p.contact.b))
                .or_default() += 1;
        }
    }
    println!(
        "left out: free by 1 cm on the pairs the SRDF checks, but meshes intersect on a pair it \
         calls never in collision: {meshes_touch:?}"
    );
    println!("refused, by colliding pair: {by_pair:?}");
    // How close the reference's own chest and upper arm come in the refused starts (the SRDF
    // does not check that pair, so "free by 1 cm" does not bound it).
    let mut gaps: Vec<f64> = refused
        .iter()
        .filter_map(|(_, q, _)| {
            meshes.distance(&reference, q, "CHEST_JOINT0_Link", "LARM_JOINT1_Link")
        })
        .collect();
    gaps.sort_by(f64::total_cmp);
    if !gaps.is_empty() {
        let at = |f: f64| gaps[((gaps.len() - 1) as f64 * f) as usize] * 1e3;
        println!(
            "refused starts: the reference's chest and upper-arm meshes are {:.1} / {:.1} / {:.1} / \
             {:.1} / {:.1} mm apart (min / 25 % / median / 75 % / max); {} of {} within 2 mm",
            at(0.0),
            at(0.25),
            at(0.5),
            at(0.75),
            at(1.0),
            gaps.iter().filter(|&&g| g < 0.002).count(),
            gaps.len()
        );
    }
    assert_eq!(kept, 1000);
    // Issue 14: at least 99 % accepted (free, or escaped out of the margin or out of a shallow
    // contact of our primitives).
    assert!(
        refused.len() <= 10,
        "{} of {kept} refused (at most 1 % may be)",
        refused.len()
    );
}
