//! Checks against the public HIRO description in `../shared` (skipped when it is absent):
//! kinematics equal to the reference URDF, and our primitives enclosing the reference meshes.

use aad_tests::{dae_vertices, reference_urdf, shared_dir};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::Robot;
use robot::model::{Geometry, RobotModel};

fn our_model() -> RobotModel {
    RobotModel::from_urdf_file(&aad_tests::assets().join("hiro/hiro.urdf")).unwrap()
}

#[test]
fn fk_equals_reference_urdf_at_random_configurations() {
    let Some(shared) = shared_dir("fk_equals_reference_urdf_at_random_configurations") else {
        return;
    };
    let reference = RobotModel::from_urdf_file(&reference_urdf(&shared)).unwrap();
    let ours = our_model();
    // Same joints, same limits.
    for rj in reference.joints() {
        let oj = &ours.joints()[ours.joint_id(&rj.name).unwrap()];
        assert_eq!(oj.kind, rj.kind, "{}", rj.name);
        assert_eq!(
            (oj.limits.lower, oj.limits.upper),
            (rj.limits.lower, rj.limits.upper),
            "{}",
            rj.name
        );
        assert_eq!(
            ours.links()[oj.parent].name,
            reference.links()[rj.parent].name
        );
        assert_eq!(
            ours.links()[oj.child].name,
            reference.links()[rj.child].name
        );
    }
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut checked = 0;
    for _ in 0..1000 {
        let mut qr = vec![0.0; reference.variables().len()];
        let mut qo = vec![0.0; ours.variables().len()];
        for &j in reference.variables() {
            let rj = &reference.joints()[j];
            let v = rng.random_range(rj.limits.lower..=rj.limits.upper);
            qr[rj.variable.unwrap()] = v;
            qo[ours.joints()[ours.joint_id(&rj.name).unwrap()]
                .variable
                .unwrap()] = v;
        }
        let pr = reference.link_poses(&qr);
        let po = ours.link_poses(&qo);
        for (li, link) in reference.links().iter().enumerate() {
            let o = &po[ours.link_id(&link.name).unwrap()];
            let r = &pr[li];
            let dp = (o.translation.vector - r.translation.vector).norm();
            let da = o.rotation.angle_to(&r.rotation);
            assert!(
                dp < 1e-6 && da < 1e-6,
                "{}: {dp} m, {da} rad at {qr:?}",
                link.name
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 1000 * reference.links().len());
}

#[test]
fn velocity_limits_are_the_published_controller_speeds() {
    // kawada-hironx.dae <speed> (rad/s); the fingers have none and keep the URDF's 0.5.
    let expected = [
        ("CHEST_JOINT0", 2.268),
        ("HEAD_JOINT0", 2.61799),
        ("HEAD_JOINT1", 4.36332),
        ("LARM_JOINT0", 3.00197),
        ("LARM_JOINT1", 2.32129),
        ("LARM_JOINT2", 3.9968),
        ("LARM_JOINT3", 2.61799),
        ("LARM_JOINT4", 4.36332),
        ("LARM_JOINT5", 5.23599),
        ("RARM_JOINT5", 5.23599),
        ("LHAND_JOINT0", 0.5),
    ];
    let ours = our_model();
    for (name, v) in expected {
        let j = &ours.joints()[ours.joint_id(name).unwrap()];
        assert_eq!(j.limits.velocity, v, "{name}");
    }
    let robot = Robot::hiro(&aad_tests::assets()).unwrap();
    assert!(
        robot
            .group()
            .limits
            .iter()
            .all(|l| l.acceleration == Some(1.0))
    );
}

#[test]
fn primitives_enclose_every_reference_mesh_vertex() {
    let Some(shared) = shared_dir("primitives_enclose_every_reference_mesh_vertex") else {
        return;
    };
    let urdf = reference_urdf(&shared);
    let reference = RobotModel::from_urdf_file(&urdf).unwrap();
    let models = urdf.parent().unwrap();
    let ours = our_model();
    let (mut vertices, mut refined) = (0, 0);
    for link in reference.links() {
        let mine = &ours.links()[ours.link_id(&link.name).unwrap()];
        for g in &link.collision {
            let Geometry::Mesh {
                origin, filename, ..
            } = g
            else {
                panic!("reference uses meshes")
            };
            let path =
                models.join(filename.trim_start_matches("package://hironx_moveit_config/models/"));
            let verts = dae_vertices(&path);
            assert!(!verts.is_empty(), "{}", path.display());
            for v in verts {
                // Into the link frame through the reference's <collision><origin>.
                let p = origin * nalgebra::Point3::new(v[0], v[1], v[2]);
                let inside = |level: &[Geometry]| {
                    level.iter().any(|g| match g {
                        Geometry::Primitive { origin, shape, .. } => {
                            shape.contains(&(origin.inverse() * p).coords, 1e-9)
                        }
                        Geometry::Mesh { .. } => false,
                    })
                };
                assert!(
                    inside(&mine.collision),
                    "{}: vertex {p} of {} lies outside our primitives",
                    link.name,
                    path.display()
                );
                // The refined level must enclose the mesh too: a contact counts only where both
                // levels have it.
                assert!(
                    mine.refined.is_empty() || inside(&mine.refined),
                    "{}: vertex {p} of {} lies outside our refined primitives",
                    link.name,
                    path.display()
                );
                refined += usize::from(!mine.refined.is_empty());
                vertices += 1;
            }
        }
    }
    assert!(vertices > 50_000, "read {vertices} vertices");
    assert!(
        refined > 10_000,
        "{refined} vertices on links with a refined level"
    );
}

#[test]
fn link_origins_at_zero_match_the_published_table() {
    // NOTES.md: link origins in WAIST at q = 0 (HIRO J5 x = -0.070), rounded to 0.1 mm.
    let ours = our_model();
    let poses = ours.link_poses(&vec![0.0; ours.variables().len()]);
    for (link, xyz) in [
        ("LARM_JOINT1_Link", [0.0, 0.145, 0.3703]),
        ("LARM_JOINT2_Link", [0.0, 0.1721, 0.1042]),
        ("LARM_JOINT3_Link", [-0.030, 0.1721, 0.1042]),
        ("LARM_JOINT4_Link", [-0.030, 0.1112, -0.1228]),
        ("LARM_JOINT5_Link", [-0.070, 0.0879, -0.2097]),
        ("HEAD_JOINT1_Link", [0.0, 0.0, 0.5695]),
    ] {
        let t = poses[ours.link_id(link).unwrap()].translation.vector;
        let d = (t - nalgebra::Vector3::from(xyz)).norm();
        assert!(d < 1.5e-4, "{link}: {t} vs {xyz:?}");
    }
}
