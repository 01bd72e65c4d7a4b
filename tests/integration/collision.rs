//! Collision checking against a small table scene, motion checks and the allowed-collision matrix.

use std::sync::Arc;

use aad_tests::{cuboid, env, random_q, table};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::acm::Acm;
use robot::{CollisionWorld, Environment, Obstacle, Robot, SolidPrimitive};

fn hiro() -> Arc<Robot> {
    Arc::new(Robot::hiro(&aad_tests::assets()).unwrap())
}

#[test]
fn init_pose_fingers_hit_a_table_at_waist_height_but_not_a_lower_one() {
    let robot = hiro();
    let init = robot.named_pose("init").unwrap().to_vec();
    // HIRO's initial pose puts the hand just above a tabletop ~0.1 m below the waist; at waist
    // height (OpenRAVE's scene) the fingers go through it.
    let high = CollisionWorld::new(robot.clone(), &env(vec![table(0.0)])).unwrap();
    let contacts = high.contacts(&init).unwrap();
    assert!(!contacts.is_empty());
    assert!(
        contacts.iter().all(|c| c.environment && c.b == "table"),
        "{contacts:?}"
    );
    assert!(
        contacts.iter().any(|c| c.a.starts_with("LHAND_JOINT")),
        "{contacts:?}"
    );
    assert!(!high.is_valid(&init).unwrap());
    assert_eq!(high.distance(&init).unwrap().distance, 0.0);

    let low = CollisionWorld::new(robot.clone(), &env(vec![table(-0.1)])).unwrap();
    assert!(low.is_valid(&init).unwrap());
    assert!(low.contacts(&init).unwrap().is_empty());
    let d = low.distance(&init).unwrap();
    assert!(d.distance > 0.0 && d.distance < 0.2, "{d:?}");
}

#[test]
fn the_open_hand_straddles_a_mug_sized_cylinder_but_hits_a_wider_one() {
    let robot = hiro();
    let init = robot.named_pose("init").unwrap().to_vec();
    let grasp = robot.grasp_pose(&init).unwrap();
    // A cylinder centred on the grasp frame, its axis along the grasp frame's x: the fingers
    // close along y, the hand approaches along z.
    let along_x = nalgebra::UnitQuaternion::from_axis_angle(
        &nalgebra::Vector3::y_axis(),
        std::f64::consts::FRAC_PI_2,
    );
    let pose = robot::Pose::from_iso(
        &(grasp * nalgebra::Isometry3::from_parts(Default::default(), along_x)),
    );
    let mug = |diameter: f64| Obstacle {
        name: "mug".into(),
        shape: SolidPrimitive::cylinder(0.10, diameter / 2.0),
        pose,
    };
    for (d, free) in [(0.060, true), (0.066, true), (0.072, false)] {
        let w = CollisionWorld::new(robot.clone(), &env(vec![table(-0.1), mug(d)])).unwrap();
        let contacts = w.contacts(&init).unwrap();
        assert_eq!(contacts.is_empty(), free, "diameter {d}: {contacts:?}");
        if !free {
            assert!(contacts.iter().all(|c| c.b == "mug"), "{contacts:?}");
            assert!(
                contacts.iter().any(|c| c.a.starts_with("LHAND_JOINT")),
                "{contacts:?}"
            );
        }
    }
}

#[test]
fn objects_on_the_table_are_hit_and_missed_as_expected() {
    let robot = hiro();
    let init = robot.named_pose("init").unwrap().to_vec();
    let hand = robot.grasp_pose(&init).unwrap().translation.vector;
    let scene = |x: f64, y: f64| {
        let mut obs = vec![table(-0.1)];
        for (i, (dx, dy)) in [
            (0.0, 0.0),
            (0.1, 0.3),
            (0.2, -0.3),
            (0.3, 0.1),
            (0.25, -0.1),
        ]
        .iter()
        .enumerate()
        {
            obs.push(cuboid(
                &format!("box{i}"),
                [0.15, 0.15, 0.1],
                [x + dx, y + dy, -0.05],
            ));
        }
        env(obs)
    };
    // A box wider than the open hand right under it: the fingers touch its top.
    let w = CollisionWorld::new(robot.clone(), &scene(hand.x, hand.y)).unwrap();
    let c = w.contacts(&init).unwrap();
    assert!(
        c.iter()
            .any(|c| c.b == "box0" && c.a.starts_with("LHAND_JOINT")),
        "{c:?}"
    );
    assert!(!w.is_valid(&init).unwrap());
    // Shift everything 0.25 m away from the hand: free.
    let w = CollisionWorld::new(robot.clone(), &scene(hand.x + 0.25, hand.y - 0.45)).unwrap();
    assert!(
        w.is_valid(&init).unwrap(),
        "{:?}",
        w.contacts(&init).unwrap()
    );
}

#[test]
fn self_collision_is_detected_and_named() {
    let robot = hiro();
    let world = CollisionWorld::new(robot.clone(), &Environment::default()).unwrap();
    // Shoulder turned inwards, arm forward, elbow folded: the upper arm, elbow and forearm end in
    // the chest; the wrist and its flange stay clear (on the reference meshes too: they intersect
    // the chest's for J1–J3 and keep 34 and 47 mm from it for J4 and J5).
    let q = [0.0, -1.5, -1.6, -2.7, 0.0, 0.0, 0.0];
    let contacts = world.contacts(&q).unwrap();
    assert!(contacts.iter().all(|c| !c.environment));
    let with_chest = |link: &str| {
        contacts
            .iter()
            .any(|c| c.a == "CHEST_JOINT0_Link" && c.b == link)
    };
    for link in ["LARM_JOINT1_Link", "LARM_JOINT2_Link", "LARM_JOINT3_Link"] {
        assert!(with_chest(link), "{link}: {contacts:?}");
    }
    for link in ["LARM_JOINT4_Link", "LARM_JOINT5_Link"] {
        assert!(!with_chest(link), "{link}: {contacts:?}");
    }
    assert!(!world.is_valid(&q).unwrap());
    // The environment-only check (for stored paths re-checked in a new scene) ignores it.
    let mut s = world.scratch();
    assert!(world.is_free_of_environment_unchecked(&q, &mut s));
    // The named poses are free.
    for name in ["home", "init", "zero"] {
        let q = robot.named_pose(name).unwrap();
        assert!(
            world.is_valid(q).unwrap(),
            "{name}: {:?}",
            world.contacts(q).unwrap()
        );
    }
}

#[test]
fn check_motion_rejects_a_segment_through_an_obstacle_with_free_ends() {
    let robot = hiro();
    let init = robot.named_pose("init").unwrap().to_vec();
    let hand = robot.grasp_pose(&init).unwrap().translation.vector;
    // A thin post where the hand is at init; the waist swings the hand through it.
    let post = cuboid("post", [0.02, 0.02, 0.3], [hand.x, hand.y, hand.z]);
    let world = CollisionWorld::new(robot.clone(), &env(vec![table(-0.1), post])).unwrap();
    let mut a = init.clone();
    let mut b = init.clone();
    a[0] = 0.5;
    b[0] = -0.5;
    assert!(world.is_valid(&a).unwrap() && world.is_valid(&b).unwrap());
    assert!(!world.is_valid(&init).unwrap());
    let m = world.check_motion(&a, &b).unwrap();
    assert!(!m.valid, "{m:?}");
    assert!(m.invalid_at.is_some());
    // The environment-only check visits the same states and finds the same post.
    let e = world.check_motion_environment_unchecked(&a, &b, 0.01, &mut world.scratch());
    assert_eq!((e.valid, e.steps), (false, m.steps));
    assert!(!world.is_free_of_environment_unchecked(&init, &mut world.scratch()));
    // Without the post the same motion is free and every state was checked.
    let free = CollisionWorld::new(robot.clone(), &env(vec![table(-0.1)])).unwrap();
    let m = free.check_motion(&a, &b).unwrap();
    assert!(m.valid, "{m:?}");
    assert_eq!(m.states_checked, m.steps + 1);
}

#[test]
fn check_motion_steps_bound_the_cartesian_displacement() {
    let robot = hiro();
    let world = CollisionWorld::new(robot.clone(), &Environment::default()).unwrap();
    let cm = robot.collision_model();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..50 {
        let qa = random_q(&robot, &mut rng);
        let qb = random_q(&robot, &mut rng);
        let res = 0.01;
        let n = world.motion_steps(&qa, &qb, res);
        let at =
            |t: f64| -> Vec<f64> { qa.iter().zip(&qb).map(|(a, b)| a + t * (b - a)).collect() };
        // Largest displacement of any corner or end point of any primitive between two steps,
        // measured on a finer grid inside each step.
        let points = |q: &[f64]| -> Vec<nalgebra::Point3<f64>> {
            let poses = robot.fk(q).unwrap();
            let mut pts = Vec::new();
            for link in robot.model().links().iter().enumerate() {
                for g in &link.1.collision {
                    let robot::model::Geometry::Primitive { origin, shape, .. } = g else {
                        continue;
                    };
                    let p = poses[link.0] * origin;
                    let r = shape.bounding_radius();
                    for s in [
                        [1.0, 1.0, 1.0],
                        [-1.0, 1.0, -1.0],
                        [1.0, -1.0, -1.0],
                        [-1.0, -1.0, 1.0],
                    ] {
                        pts.push(
                            p * nalgebra::Point3::new(s[0] * r, s[1] * r, s[2] * r) / 3f64.sqrt(),
                        );
                    }
                }
            }
            pts
        };
        // Path length of every point within each step, from 4 sub-steps (a lower bound of the
        // true path length, which the step bound must exceed).
        let sub = 4;
        let mut worst_step = 0.0f64;
        for i in 0..n {
            let mut travel: Vec<f64> = Vec::new();
            let mut prev = points(&at(i as f64 / n as f64));
            for k in 1..=sub {
                let next = points(&at((i as f64 + k as f64 / sub as f64) / n as f64));
                travel.resize(next.len(), 0.0);
                for (t, (a, b)) in travel.iter_mut().zip(prev.iter().zip(&next)) {
                    *t += (a - b).norm();
                }
                prev = next;
            }
            let worst = travel.iter().cloned().fold(0.0, f64::max);
            worst_step = worst_step.max(worst);
            assert!(
                worst <= res + 1e-12,
                "step {i}/{n}: a point travelled {worst} m"
            );
        }
        // Nor absurdly loose: on these long random segments the worst point travels 0.14 of the
        // resolution in its worst step (measured when the bound was introduced).
        assert!(worst_step > 0.1 * res, "{worst_step}");
        assert!(cm.reach().iter().all(|r| *r > 0.0));
    }
}

#[test]
fn the_committed_allowed_collision_matrix_is_current() {
    let path = aad_tests::assets().join("hiro/hiro.acm.toml");
    let committed = Acm::from_file(&path).unwrap();
    let (samples, seed) = committed.provenance();
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    let (fresh, report) = Acm::generate(robot.model(), samples, seed).unwrap();
    assert_eq!(
        fresh, committed,
        "assets/hiro/hiro.acm.toml is stale: regenerate with `cargo run --release -p robot-cli -- acm --write`"
    );
    assert!(report.adjacent >= 23 && report.never > 0);
    // Adjacent links are allowed; arm links against the chest are still checked.
    assert!(committed.allows("CHEST_JOINT0_Link", "WAIST"));
    assert!(!committed.allows("CHEST_JOINT0_Link", "LARM_JOINT1_Link"));
    assert!(!committed.allows("CHEST_JOINT0_Link", "LARM_JOINT5_Link"));
    assert!(!committed.allows("WAIST", "LHAND_JOINT1_Link"));
}

/// The right arm's default (HIRO's off pose, robot.toml) clears the table and a box filling the
/// scenario's voxel space (every object a scene can hold) by 1 cm for every chest angle; the arm
/// hanging at 0 does not (it swings into the table's near edge).
#[test]
fn the_right_arm_default_clears_the_table_for_every_chest_angle() {
    let robot = hiro();
    let sc = scene::Scenario::from_assets(&aad_tests::assets()).unwrap();
    let v = &sc.voxels;
    let t = sc.table.position;
    assert_eq!(
        sc.table.yaw, 0.0,
        "the box below assumes an unrotated table"
    );
    let size = [0, 1, 2].map(|i| v.dims[i] as f64 * v.voxel);
    let centre = [0, 1, 2].map(|i| t[i] + v.origin[i] + size[i] / 2.0);
    let environment = env(vec![
        cuboid(
            "table",
            sc.table.size,
            [t[0], t[1], t[2] - sc.table.size[2] / 2.0],
        ),
        cuboid("voxel_space", size, centre),
    ]);
    let right_arm_hits = |robot: Arc<Robot>| -> usize {
        let world =
            CollisionWorld::with_margin(robot.clone(), &environment, 0.01, |_| true).unwrap();
        let chest = robot.model().joints()[robot.model().joint_id("CHEST_JOINT0").unwrap()].limits;
        let mut q = robot.named_pose("zero").unwrap().to_vec();
        (0..=360)
            .filter(|k| {
                q[0] = chest.lower + (chest.upper - chest.lower) * *k as f64 / 360.0;
                world
                    .contacts(&q)
                    .unwrap()
                    .iter()
                    .any(|c| c.environment && (c.a.starts_with("RARM") || c.a.starts_with("RHAND")))
            })
            .count()
    };
    assert_eq!(right_arm_hits(robot.clone()), 0);
    let hanging: Vec<(usize, String, f64)> =
        (0..6).map(|i| (i, format!("RARM_JOINT{i}"), 0.0)).collect();
    let hanging = Arc::new(robot.with_joint_values("rarm", &hanging, 0.0).unwrap());
    let n = right_arm_hits(hanging);
    println!(
        "the hanging right arm reaches the table or the voxel space at {n} of 361 chest angles"
    );
    assert!(n > 0);
}

/// `is_clear_by(q, d)` says what `distance(q) >= d` says, on random configurations against a
/// table scene, for clearances around the ones that occur.
#[test]
fn is_clear_by_agrees_with_the_distance_query() {
    let robot = hiro();
    let world = CollisionWorld::new(
        robot.clone(),
        &env(vec![
            table(-0.1),
            cuboid("box", [0.1, 0.1, 0.2], [0.4, 0.2, 0.0]),
        ]),
    )
    .unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let (mut clear, mut near) = (0, 0);
    for _ in 0..300 {
        let q = random_q(&robot, &mut rng);
        let dist = world.distance(&q).unwrap().distance;
        for d in [0.001, 0.005, 0.01, 0.03] {
            // Away from the boundary, where f32 GJK and f64 rounding could disagree.
            if (dist - d).abs() < 1e-4 {
                continue;
            }
            let c = world.is_clear_by(&q, d).unwrap();
            assert_eq!(c, dist >= d, "q = {q:?}, distance {dist}, d = {d}");
            if c { clear += 1 } else { near += 1 }
        }
    }
    println!("{clear} clear, {near} not");
    assert!(clear > 0 && near > 0);
}

/// A base with two links on it: `upper` (about z at the origin), an L whose first level is the
/// one box around it (x and z 0–0.2) and whose refined level is the L itself (a post x 0–0.04 and
/// a foot z 0–0.04); `bar` (about y at x 0.31, z 0.13), a 25 cm bar pointing at the L's corner.
fn two_level_robot(d: &std::path::Path) -> std::path::PathBuf {
    let urdf = r#"<?xml version="1.0"?>
<robot name="two_level">
  <link name="base">
    <collision><origin xyz="0 0 -0.06"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="upper">
    <collision name="box"><origin xyz="0.1 0 0.1"/><geometry><box size="0.2 0.04 0.2"/></geometry></collision>
    <collision name="fine/post"><origin xyz="0.02 0 0.1"/><geometry><box size="0.04 0.04 0.2"/></geometry></collision>
    <collision name="fine/foot"><origin xyz="0.1 0 0.02"/><geometry><box size="0.2 0.04 0.04"/></geometry></collision>
  </link>
  <link name="bar">
    <collision name="rod"><origin xyz="-0.125 0 0"/><geometry><box size="0.25 0.02 0.02"/></geometry></collision>
  </link>
  <link name="tip"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" velocity="1" effort="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="base"/><child link="bar"/><origin xyz="0.31 0 0.13"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="upper"/><child link="tip"/><origin xyz="0 0 0.2"/>
  </joint>
</robot>
"#;
    std::fs::write(d.join("two.urdf"), urdf).unwrap();
    std::fs::write(
        d.join("robot.toml"),
        "urdf = \"two.urdf\"\nacm = \"two.acm.toml\"\n\n[acceleration_limits]\nj1 = 1.0\nj2 = 1.0\n\n\
         [group]\nname = \"both\"\njoints = [\"j1\", \"j2\"]\ntip_link = \"tip\"\n",
    )
    .unwrap();
    let model = robot::RobotModel::from_urdf_file(&d.join("two.urdf")).unwrap();
    assert!(model.has_refined());
    let (acm, _) = Acm::generate(&model, 2_000, 7).unwrap();
    let text = acm.to_toml("two_level");
    std::fs::write(d.join("two.acm.toml"), text).unwrap();
    d.join("robot.toml")
}

#[test]
fn a_refined_level_clears_what_only_the_first_level_touches() {
    let d = std::env::temp_dir().join(format!("aad-two-level-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let robot = Arc::new(Robot::load(&two_level_robot(&d)).unwrap());
    let twin = robot.refined().expect("the refined twin");
    assert!(twin.refined().is_none());
    assert_eq!(robot.collision_model().colliders().len(), 3);
    assert_eq!(twin.collision_model().colliders().len(), 4);

    // Self: the bar level (j2 = 0) ends at x 0.06 inside the first level's box but in the L's
    // empty corner; turned down by 0.455 rad its end (x 0.085, z 0.02) is in the foot.
    let free = CollisionWorld::new(robot.clone(), &Environment::default()).unwrap();
    let level = [0.0, 0.0];
    let down = [0.0, -0.455];
    assert!(
        !CollisionWorld::new(twin.clone(), &Environment::default())
            .unwrap()
            .contacts(&down)
            .unwrap()
            .is_empty()
    );
    let first_only = {
        // The first level alone calls the level bar a contact.
        let plain = robot::RobotModel::from_urdf_str(
            &std::fs::read_to_string(d.join("two.urdf"))
                .unwrap()
                .replace("fine/", "coarse-"),
        )
        .unwrap();
        let cfg = robot::RobotConfig::from_file(&d.join("robot.toml")).unwrap();
        let (acm, _) = Acm::generate(&plain, 2_000, 7).unwrap();
        let r = Arc::new(Robot::from_parts(plain, &cfg, acm).unwrap());
        CollisionWorld::new(r, &Environment::default()).unwrap()
    };
    assert!(
        !first_only.is_valid(&level).unwrap(),
        "the box alone touches"
    );
    assert!(free.is_valid(&level).unwrap(), "both levels must touch");
    assert!(free.contacts(&level).unwrap().is_empty());
    assert!(free.penetrations(&level).unwrap().is_empty());
    let gap = free.distance(&level).unwrap().distance;
    // To the post, 2 cm from the bar's end.
    assert!((gap - 0.02).abs() < 1e-3, "the refined level's gap: {gap}");
    assert!(free.is_clear_by(&level, 0.01).unwrap());
    assert!(!free.is_valid(&down).unwrap());
    let c = free.contacts(&down).unwrap();
    assert!(
        c.iter()
            .any(|c| (c.a == "upper" && c.b == "bar") || (c.a == "bar" && c.b == "upper")),
        "{c:?}"
    );
    assert!(!free.penetrations(&down).unwrap().is_empty());
    // Motions: swinging the bar up through the box is free, down into the foot is not.
    assert!(free.check_motion(&[0.0, 0.3], &level).unwrap().valid);
    assert!(!free.check_motion(&level, &down).unwrap().valid);

    // Environment: a cube in the L's corner touches the box only; one on the foot touches both;
    // one where only the refined level would reach cannot be (the refined level lies within the
    // first here), and the L turned away clears both.
    let corner = CollisionWorld::new(
        robot.clone(),
        &env(vec![cuboid(
            "corner",
            [0.04, 0.04, 0.04],
            [0.13, 0.0, 0.13],
        )]),
    )
    .unwrap();
    assert!(corner.is_valid(&[0.0, 1.0]).unwrap());
    assert!(corner.contacts(&[0.0, 1.0]).unwrap().is_empty());
    let on_foot = CollisionWorld::new(
        robot.clone(),
        &env(vec![cuboid(
            "on_foot",
            [0.04, 0.04, 0.04],
            [0.15, 0.0, 0.03],
        )]),
    )
    .unwrap();
    assert!(!on_foot.is_valid(&[0.0, 1.0]).unwrap());
    let c = on_foot.contacts(&[0.0, 1.0]).unwrap();
    assert!(c.iter().all(|c| c.environment && c.b == "on_foot"), "{c:?}");
    assert!(on_foot.is_valid(&[3.0, 1.0]).unwrap());
    assert!(
        !on_foot
            .check_motion(&[3.0, 1.0], &[0.0, 1.0])
            .unwrap()
            .valid
    );
}

#[test]
fn a_refined_level_must_refine_primitives() {
    let with = |collisions: &str| {
        robot::RobotModel::from_urdf_str(&format!(
            r#"<robot name="r"><link name="a">{collisions}</link></robot>"#
        ))
    };
    let e = with(
        r#"<collision name="fine/x"><geometry><box size="0.1 0.1 0.1"/></geometry></collision>"#,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("link `a`") && e.contains("no other"), "{e}");
    let e = with(
        r#"<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
           <collision name="fine/m"><geometry><mesh filename="m.stl"/></geometry></collision>"#,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("collision[1]") && e.contains("primitives"),
        "{e}"
    );
}

#[test]
fn a_refined_level_of_many_primitives_is_checked_part_by_part() {
    // A plate (one 0.4 × 0.4 m box on the first level) whose refined level is a grid of 10 × 10
    // tiles of 3 cm with 1 cm gaps: 100 primitives on one link, more than one bound holds.
    let mut tiles = String::new();
    let centre = |k: usize| -0.18 + 0.04 * k as f64;
    for i in 0..10 {
        for j in 0..10 {
            tiles.push_str(&format!(
                "<collision name=\"fine/t{i}_{j}\"><origin xyz=\"{} {} 0\"/><geometry><box size=\"0.03 0.03 0.02\"/></geometry></collision>\n",
                centre(i),
                centre(j)
            ));
        }
    }
    let urdf = format!(
        r#"<robot name="plate">
  <link name="base"/>
  <link name="plate">
    <collision name="slab"><geometry><box size="0.4 0.4 0.02"/></geometry></collision>
    {tiles}
  </link>
  <link name="tip"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="plate"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="t" type="fixed"><parent link="plate"/><child link="tip"/></joint>
</robot>"#
    );
    let d = std::env::temp_dir().join(format!("aad-plate-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("plate.urdf"), &urdf).unwrap();
    std::fs::write(d.join("plate.acm.toml"), Acm::empty().to_toml("plate")).unwrap();
    std::fs::write(
        d.join("robot.toml"),
        "urdf = \"plate.urdf\"\nacm = \"plate.acm.toml\"\n\n[acceleration_limits]\nj = 1.0\n\n\
         [group]\nname = \"g\"\njoints = [\"j\"]\ntip_link = \"tip\"\n",
    )
    .unwrap();
    let robot = Arc::new(Robot::load(&d.join("robot.toml")).unwrap());
    assert_eq!(
        robot.refined().unwrap().collision_model().colliders().len(),
        100
    );
    // A 4 mm cube at random places over the plate, at its height: in contact exactly when it
    // overlaps a tile (places within 0.5 mm of a tile's edge are skipped).
    let mut rng = ChaCha8Rng::seed_from_u64(64);
    let (mut hits, mut clear) = (0, 0);
    for _ in 0..300 {
        use rand::Rng;
        let (x, y) = (rng.random_range(-0.2..0.2), rng.random_range(-0.2..0.2));
        // Distance outside the nearest tile along each axis (negative inside), less the cube's
        // half size.
        let gap = |v: f64| {
            (0..10)
                .map(|k| (v - centre(k)).abs() - 0.015)
                .fold(f64::INFINITY, f64::min)
                - 0.002
        };
        let (gx, gy) = (gap(x), gap(y));
        if gx.abs() < 5e-4 || gy.abs() < 5e-4 {
            continue;
        }
        let touches = gx < 0.0 && gy < 0.0;
        let world = CollisionWorld::new(
            robot.clone(),
            &env(vec![cuboid("cube", [0.004, 0.004, 0.004], [x, y, 0.5])]),
        )
        .unwrap();
        assert_eq!(
            !world.is_valid(&[0.0]).unwrap(),
            touches,
            "cube at ({x:.4}, {y:.4})"
        );
        if touches {
            hits += 1;
        } else {
            clear += 1;
        }
    }
    assert!(hits > 50 && clear > 50, "{hits} on tiles, {clear} in gaps");
}

#[test]
fn a_close_margin_lets_a_hand_near_the_grasped_object_and_checks_its_motions_finer() {
    let robot = hiro();
    let init = robot.named_pose("init").unwrap().to_vec();
    let hand = robot.grasp_pose(&init).unwrap().translation.vector;
    // A post beside the hand, its surface 0.3 mm from the robot at init.
    let post = |name: &str, x: f64| cuboid(name, [0.02, 0.02, 0.1], [x, hand.y, hand.z]);
    let gap = |x: f64| {
        let w = CollisionWorld::new(robot.clone(), &env(vec![table(-0.1), post("p", x)])).unwrap();
        if w.is_valid(&init).unwrap() {
            w.obstacle_distance(&init).unwrap().distance
        } else {
            -1.0
        }
    };
    let hi = aad_tests::bisect(hand.x, hand.x + 0.3, |x| gap(x) < 0.0003);
    assert!((gap(hi) - 0.0003).abs() < 2e-5, "{}", gap(hi));
    let goal = |name: &str| name.starts_with("goal/");
    for (name, close_ok) in [("goal/post", true), ("post", false)] {
        let e = env(vec![table(-0.1), post(name, hi)]);
        let grown = CollisionWorld::with_margin(robot.clone(), &e, 0.0005, |_| true).unwrap();
        let close =
            CollisionWorld::with_close_margin(robot.clone(), &e, 0.0005, goal, 0.0001).unwrap();
        assert!(!grown.is_valid(&init).unwrap(), "{name}: 0.5 mm margin");
        assert_eq!(
            close.is_valid(&init).unwrap(),
            close_ok,
            "{name}: close margin"
        );
    }
    // Motions in a world with a close object are also checked against it alone: far from it,
    // once more at the same states (grown by the world's margin, which proves them free); near
    // it, each interval next to a state within that margin at twice the close margin.
    let far = env(vec![table(-0.1), post("goal/post", hi + 0.05)]);
    let close =
        CollisionWorld::with_close_margin(robot.clone(), &far, 0.0005, goal, 0.0001).unwrap();
    let mut b = init.clone();
    b[1] += 0.02;
    let m = close.check_motion_with(&init, &b, 0.001).unwrap();
    let coarse = close.motion_steps(&init, &b, 0.001);
    assert!(m.valid, "{m:?}");
    assert_eq!(m.states_checked, 2 * (coarse + 1), "{m:?}");
    let plain = CollisionWorld::with_margin(robot.clone(), &far, 0.0005, |_| true).unwrap();
    assert_eq!(
        plain
            .check_motion_with(&init, &b, 0.001)
            .unwrap()
            .states_checked,
        coarse + 1
    );
    let e = env(vec![table(-0.1), post("goal/post", hi)]);
    let close = CollisionWorld::with_close_margin(robot.clone(), &e, 0.0005, goal, 0.0001).unwrap();
    let exact = CollisionWorld::new(robot.clone(), &e).unwrap();
    let mut fine_passes = 0;
    for (joint, delta) in [
        (0, 0.02),
        (0, -0.02),
        (1, 0.02),
        (1, -0.02),
        (2, 0.02),
        (2, -0.02),
    ] {
        let mut b = init.clone();
        b[joint] += delta;
        let m = close.check_motion_with(&init, &b, 0.001).unwrap();
        let n = close.motion_steps(&init, &b, 0.001);
        if m.valid {
            // Sound: free at every state of a dense check of the exact post.
            let dense = exact.check_motion_with(&init, &b, 0.00002).unwrap();
            assert!(dense.valid, "joint {joint} by {delta}: {dense:?}");
            assert!(
                m.states_checked > 2 * (n + 1),
                "joint {joint} by {delta}: {m:?}"
            );
            fine_passes += 1;
        }
    }
    assert!(
        fine_passes >= 2,
        "{fine_passes} motions near the post were free"
    );
    // Bad margins name the field.
    let err = CollisionWorld::with_close_margin(robot.clone(), &e, 0.0005, goal, 0.001)
        .unwrap_err()
        .to_string();
    assert!(err.contains("close_margin"), "{err}");
}
