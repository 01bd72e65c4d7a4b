//! Bad input is a clear error that names what is wrong, never a panic.

use std::sync::Arc;

use aad_tests::{cuboid, env, table};
use robot::acm::Acm;
use robot::model::RobotModel;
use robot::{CollisionWorld, Pose, Robot, RobotConfig, RobotError, SolidPrimitive};

fn config() -> RobotConfig {
    RobotConfig::from_file(&aad_tests::assets().join("hiro/robot.toml")).unwrap()
}

fn model() -> RobotModel {
    RobotModel::from_urdf_file(&aad_tests::assets().join("hiro/hiro.urdf")).unwrap()
}

#[test]
fn a_urdf_without_the_group_joints_is_rejected_by_name() {
    let urdf = r#"<robot name="tiny"><link name="base"/><link name="tip"/>
        <joint name="J" type="revolute"><parent link="base"/><child link="tip"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#;
    let m = RobotModel::from_urdf_str(urdf).unwrap();
    let err = Robot::from_parts(m, &config(), Acm::empty()).unwrap_err();
    assert!(
        matches!(err, RobotError::UnknownJoint(ref j) if j == "CHEST_JOINT0"),
        "{err}"
    );
    assert!(err.to_string().contains("CHEST_JOINT0"));

    let mut c = config();
    c.group.tip_link = "NO_SUCH_LINK".into();
    let err = Robot::from_parts(model(), &c, Acm::empty()).unwrap_err();
    assert!(err.to_string().contains("NO_SUCH_LINK"), "{err}");

    let err = RobotModel::from_urdf_str("<robot name='x'><link name='a'/><joint name='j' type='fixed'><parent link='a'/><child link='b'/></joint></robot>").unwrap_err();
    assert!(err.to_string().contains("`b`"), "{err}");
    assert!(RobotModel::from_urdf_str("not xml").is_err());
}

#[test]
fn joint_vectors_of_the_wrong_length_non_finite_or_out_of_limits_are_rejected() {
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    let err = robot.fk(&[0.0; 6]).unwrap_err().to_string();
    assert!(err.contains("expected 7") && err.contains("got 6"), "{err}");
    let err = robot
        .grasp_pose(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0])
        .unwrap_err()
        .to_string();
    assert!(err.contains("joints[2]") && err.contains("finite"), "{err}");
    let err = robot
        .jacobian(&[0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("LARM_JOINT2") && err.contains("limits"),
        "{err}"
    );
    let world = CollisionWorld::new(Arc::new(robot), &env(vec![table(-0.1)])).unwrap();
    let err = world
        .check_motion(&[0.0; 7], &[f64::INFINITY; 7])
        .unwrap_err()
        .to_string();
    assert!(err.contains("to[0]"), "{err}");
    assert!(world.is_valid(&[0.0; 8]).is_err());
}

#[test]
fn scene_objects_with_bad_dimensions_or_poses_are_rejected_by_field() {
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let mut bad = cuboid("b", [0.1, 0.1, 0.1], [0.4, 0.0, 0.0]);
    bad.shape = SolidPrimitive::cuboid(0.0, 0.1, 0.1);
    let err = CollisionWorld::new(robot.clone(), &env(vec![table(-0.1), bad.clone()])).unwrap_err();
    assert!(
        err.to_string().contains("obstacles[1].shape.dimensions[0]"),
        "{err}"
    );

    bad.shape = SolidPrimitive::cylinder(0.1, f64::NAN);
    let err = CollisionWorld::new(robot.clone(), &env(vec![bad.clone()])).unwrap_err();
    assert!(
        err.to_string().contains("obstacles[0].shape.dimensions[1]")
            && err.to_string().contains("radius"),
        "{err}"
    );

    bad.shape = SolidPrimitive {
        kind: robot::SolidPrimitiveType::Sphere,
        dimensions: vec![0.1, 0.2],
    };
    let err = CollisionWorld::new(robot.clone(), &env(vec![bad.clone()])).unwrap_err();
    assert!(
        err.to_string().contains("obstacles[0].shape.dimensions")
            && err.to_string().contains("1 dimensions"),
        "{err}"
    );

    bad.shape = SolidPrimitive::sphere(0.05);
    bad.pose = Pose {
        position: [0.4, 0.0, 0.0],
        orientation: [0.0, 0.0, 0.5, 0.5],
    };
    let err = CollisionWorld::new(robot.clone(), &env(vec![bad.clone()])).unwrap_err();
    assert!(
        err.to_string().contains("obstacles[0].pose.orientation")
            && err.to_string().contains("unit"),
        "{err}"
    );

    bad.pose = Pose {
        position: [0.4, f64::NEG_INFINITY, 0.0],
        orientation: [0.0, 0.0, 0.0, 1.0],
    };
    let err = CollisionWorld::new(robot, &env(vec![bad])).unwrap_err();
    assert!(
        err.to_string().contains("obstacles[0].pose.position[1]"),
        "{err}"
    );
}

#[test]
fn urdf_collision_geometry_with_bad_sizes_or_meshes_is_rejected() {
    let urdf = |geom: &str| {
        format!(
            r#"<robot name="t"><link name="a"><collision><geometry>{geom}</geometry></collision></link></robot>"#
        )
    };
    let err = RobotModel::from_urdf_str(&urdf(r#"<box size="0.1 -0.2 0.1"/>"#)).unwrap_err();
    assert!(
        err.to_string().contains("link `a` collision[0]") && err.to_string().contains("size[1]"),
        "{err}"
    );
    let err = RobotModel::from_urdf_str(&urdf(r#"<sphere radius="0"/>"#)).unwrap_err();
    assert!(err.to_string().contains("sphere radius"), "{err}");
    // A mesh loads for kinematics but the checker refuses it.
    let m = RobotModel::from_urdf_str(&urdf(r#"<mesh filename="a.dae"/>"#)).unwrap();
    assert_eq!(m.links().len(), 1);
}

#[test]
fn a_trajectory_that_breaks_a_rule_is_rejected_naming_the_field() {
    use planner::{TimingOptions, time_parameterize};
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    let home = robot.named_pose("home").unwrap().to_vec();
    let mut b = home.clone();
    b[0] += 0.5;
    b[2] -= 0.3;
    let good = time_parameterize(&robot, &[home, b], &TimingOptions::default()).unwrap();
    robot.validate_trajectory("t", &good).unwrap();
    let n = good.points.len();
    assert!(n >= 4);
    let mut cases: Vec<(robot::Trajectory, &str)> = Vec::new();
    let mut t = good.clone();
    t.joint_names.swap(0, 1);
    cases.push((t, "t.joint_names"));
    let mut t = good.clone();
    t.points.clear();
    cases.push((t, "t.points"));
    let mut t = good.clone();
    t.points[2].positions.pop();
    cases.push((t, "t.points[2].positions"));
    let mut t = good.clone();
    t.points[1].velocities[3] = f64::NAN;
    cases.push((t, "t.points[1].velocities[3]"));
    let mut t = good.clone();
    t.points[1].accelerations[0] = 5.0;
    cases.push((t, "t.points[1].accelerations[0]"));
    let mut t = good.clone();
    t.points[1].velocities[0] = 100.0;
    cases.push((t, "t.points[1].velocities[0]"));
    let mut t = good.clone();
    t.points[2].time_from_start = t.points[1].time_from_start;
    cases.push((t, "t.points[2].time_from_start"));
    let mut t = good.clone();
    t.points[0].time_from_start = -1.0;
    cases.push((t, "t.points[0].time_from_start"));
    let mut t = good.clone();
    t.points[3].positions[1] = 9.0;
    cases.push((t, "t.points[3].positions[1]"));
    // Moving faster than the velocity limit between two points, with in-limit point velocities.
    let mut t = good.clone();
    let last = t.points.len() - 1;
    t.points[last].time_from_start = t.points[last - 1].time_from_start + 1e-6;
    let field = format!("t.points[{last}].positions");
    cases.push((t, &field));
    for (t, field) in cases {
        let err = robot.validate_trajectory("t", &t).unwrap_err().to_string();
        assert!(err.starts_with(field), "expected {field}: {err}");
    }
}
