//! Helpers shared by the integration tests: locating `../shared`, reading reference meshes, seeded
//! random configurations, a small table scene, and an independent check of a trajectory.

#![allow(clippy::unwrap_used)]

use std::path::PathBuf;

use rand::Rng;
use robot::{CollisionWorld, Environment, Obstacle, Pose, Robot, SolidPrimitive, Trajectory};

/// The `shared/` folder beside the checkout (or `AAD_SHARED_DIR`), if present. Prints why a test
/// is skipped when it is not.
pub fn shared_dir(test: &str) -> Option<PathBuf> {
    let dir = std::env::var_os("AAD_SHARED_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared"));
    if dir.join("reference/hiro").is_dir() {
        Some(dir)
    } else {
        println!(
            "skipping {test}: reference data not found at {} (set AAD_SHARED_DIR)",
            dir.display()
        );
        None
    }
}

/// The reference HiroNX.urdf.
pub fn reference_urdf(shared: &std::path::Path) -> PathBuf {
    shared.join("reference/hiro/rtmros_hironx/hironx_moveit_config/models/HiroNX.urdf")
}

/// Every vertex position of a COLLADA file (all `<float_array id="...positions-array">`), in the
/// file's own frame. The files' `<up_axis>` tag is wrong and is ignored, as ROS tools do.
pub fn dae_vertices(path: &std::path::Path) -> Vec<[f64; 3]> {
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|e| panic!("read {}: {e}", path.display()));
    let mut out = Vec::new();
    let mut rest = text.as_str();
    while let Some(i) = rest.find("<float_array") {
        rest = &rest[i..];
        let head_end = rest.find('>').expect("tag end");
        let head = &rest[..head_end];
        let body_end = rest.find("</float_array>").expect("closing tag");
        if head.contains("positions-array") {
            let nums: Vec<f64> = rest[head_end + 1..body_end]
                .split_whitespace()
                .map(|v| v.parse().expect("number"))
                .collect();
            assert_eq!(nums.len() % 3, 0, "positions come in triples");
            out.extend(nums.chunks(3).map(|c| [c[0], c[1], c[2]]));
        }
        rest = &rest[body_end..];
    }
    out
}

/// A random group configuration within the limits.
pub fn random_q(robot: &Robot, rng: &mut impl Rng) -> Vec<f64> {
    robot.random_configuration(rng)
}

/// A box obstacle.
pub fn cuboid(name: &str, size: [f64; 3], position: [f64; 3]) -> Obstacle {
    Obstacle {
        name: name.into(),
        shape: SolidPrimitive::cuboid(size[0], size[1], size[2]),
        pose: Pose {
            position,
            orientation: [0.0, 0.0, 0.0, 1.0],
        },
    }
}

/// OpenRAVE's HIRO table (0.6 × 1.2 × 0.03 top, near edge 0.15 m in front of the waist) with its top
/// surface at height `top_z` in the WAIST frame.
pub fn table(top_z: f64) -> Obstacle {
    cuboid("table", [0.6, 1.2, 0.03], [0.45, 0.0, top_z - 0.015])
}

/// An environment of the given obstacles.
pub fn env(obstacles: Vec<Obstacle>) -> Environment {
    Environment { obstacles }
}

/// Checks a trajectory without the planner's own validation code: limits by hand, motion between
/// consecutive points re-checked at 1 mm against the exact scene.
pub fn assert_trajectory_ok(robot: &Robot, exact: &CollisionWorld, t: &Trajectory, what: &str) {
    let g = robot.group();
    assert_eq!(t.joint_names, g.joint_names, "{what}");
    assert_eq!(t.points[0].time_from_start, 0.0, "{what}");
    for (i, p) in t.points.iter().enumerate() {
        for (k, l) in g.limits.iter().enumerate() {
            let (q, v, a) = (p.positions[k], p.velocities[k], p.accelerations[k]);
            assert!(
                q >= l.lower && q <= l.upper,
                "{what}: point {i} joint {k} at {q}"
            );
            assert!(
                v.abs() <= l.velocity * (1.0 + 1e-9),
                "{what}: point {i} v{k} = {v}"
            );
            let amax = l.acceleration.unwrap();
            assert!(
                a.abs() <= amax * (1.0 + 1e-9),
                "{what}: point {i} a{k} = {a}"
            );
        }
        if i > 0 {
            let prev = &t.points[i - 1];
            let dt = p.time_from_start - prev.time_from_start;
            assert!(dt > 0.0, "{what}: time not increasing at point {i}");
            for (k, l) in g.limits.iter().enumerate() {
                let speed = (p.positions[k] - prev.positions[k]).abs() / dt;
                assert!(
                    speed <= l.velocity * (1.0 + 1e-9),
                    "{what}: mean speed {speed}"
                );
                let acc = (p.velocities[k] - prev.velocities[k]).abs() / dt;
                let amax = l.acceleration.unwrap();
                assert!(
                    acc <= amax * (1.0 + 1e-9),
                    "{what}: mean acceleration {acc}"
                );
            }
            let m = exact
                .check_motion_with(&prev.positions, &p.positions, 0.001)
                .unwrap();
            assert!(
                m.valid,
                "{what}: collision between points {} and {i} at t = {:?}: {:?}",
                i - 1,
                m.invalid_at,
                exact.contacts(&p.positions).unwrap()
            );
        }
    }
    // The planner's own validation agrees.
    robot.validate_trajectory("trajectory", t).unwrap();
}

/// The repository's `assets/` (the robot and the scenario). Binaries take it from
/// `--assets-dir` / `AAD_ASSETS_DIR`; only test code knows where the source tree is.
pub fn assets() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets")
}

/// The reference HIRO's raw collision meshes (triangles as they are in the COLLADA files, read
/// with the loader the server uses, not their convex parts), one per link of `robot`'s model,
/// posed with `robot`'s kinematics.
pub struct ReferenceMeshes {
    meshes: Vec<Option<parry3d::shape::TriMesh>>,
    names: Vec<String>,
}

impl ReferenceMeshes {
    /// Loads the mesh of every link of `robot` that HiroNX.urdf gives one.
    pub fn load(shared: &std::path::Path, robot: &Robot) -> ReferenceMeshes {
        let urdf = reference_urdf(shared);
        let reference = robot::RobotModel::from_urdf_file(&urdf).unwrap();
        let packages =
            robot::mesh::PackagePath::new(vec![shared.join("reference/hiro/rtmros_hironx")]);
        let names: Vec<String> = robot
            .model()
            .links()
            .iter()
            .map(|l| l.name.clone())
            .collect();
        let meshes = names
            .iter()
            .map(|name| {
                let r = reference.link_id(name).ok()?;
                let triangles = reference
                    .mesh_triangles(r, urdf.parent().unwrap(), &packages)
                    .unwrap()?;
                robot::mesh::parry_trimesh(&triangles)
            })
            .collect();
        ReferenceMeshes { meshes, names }
    }

    /// The distance between the meshes of links `a` and `b` at `q` (0 when they intersect), or
    /// `None` when one has no mesh.
    pub fn distance(&self, robot: &Robot, q: &[f64], a: &str, b: &str) -> Option<f64> {
        let poses = robot.fk(q).unwrap();
        let id = |n: &str| self.names.iter().position(|x| x == n);
        let (a, b) = (id(a)?, id(b)?);
        let (ma, mb) = (self.meshes[a].as_ref()?, self.meshes[b].as_ref()?);
        let d = parry3d::query::distance(&poses[a].cast(), ma, &poses[b].cast(), mb).ok()?;
        Some(f64::from(d))
    }

    /// The first of `pairs` (link names) whose meshes intersect at `q`, if any. Pairs that no
    /// group joint moves apart are left out: their contact is the meshes' own (the reference
    /// head's mesh crosses the chest's at every pose), not something a configuration causes.
    pub fn touching<'a>(
        &self,
        robot: &Robot,
        q: &[f64],
        pairs: &'a [(String, String)],
    ) -> Option<&'a (String, String)> {
        let poses = robot.fk(q).unwrap();
        let id = |n: &str| self.names.iter().position(|x| x == n);
        pairs.iter().find(|(a, b)| {
            let (Some(a), Some(b)) = (id(a), id(b)) else {
                return false;
            };
            if robot.chain().link_frame(a) == robot.chain().link_frame(b) {
                return false;
            }
            let (Some(ma), Some(mb)) = (&self.meshes[a], &self.meshes[b]) else {
                return false;
            };
            parry3d::query::intersection_test(&poses[a].cast(), ma, &poses[b].cast(), mb)
                .unwrap_or(true)
        })
    }
}

/// Bisection on `[lo, hi]`: the smallest `x` found (within `(hi - lo) / 2^60`) for which
/// `below(x)` is false, given `below(lo)` and not `below(hi)`.
pub fn bisect(mut lo: f64, mut hi: f64, below: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if below(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}
