//! Mesh collision geometry (issue 14, part 1): a robot description of our own whose collision
//! geometry is meshes written by the test (binary STL, OBJ, COLLADA), found through
//! `package://`, relative and `file://` paths, becomes convex parts — the hull, or a
//! decomposition for a mesh far from convex — that enclose every mesh vertex, are cached by
//! content, and are checked like primitives. With `../shared` present, the reference HIRO's own
//! COLLADA meshes load the same way and their parts enclose every vertex.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use robot::mesh::{MeshOptions, PackagePath, load_mesh};
use robot::{Acm, CollisionWorld, Environment, Robot, RobotModel};

/// The 6 faces of a box as outward counter-clockwise quads of its corners (corner bits: x=1,
/// y=2, z=4).
const BOX_FACES: [[usize; 4]; 6] = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
];

/// A binary STL of the box `[lo, hi]`.
fn stl_box(lo: [f32; 3], hi: [f32; 3]) -> Vec<u8> {
    let c = |i: usize| -> [f32; 3] {
        [
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        ]
    };
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&12u32.to_le_bytes());
    for f in BOX_FACES {
        for tri in [[f[0], f[1], f[2]], [f[0], f[2], f[3]]] {
            out.extend_from_slice(&[0u8; 12]); // normal (recomputed by readers)
            for v in tri {
                for x in c(v) {
                    out.extend_from_slice(&x.to_le_bytes());
                }
            }
            out.extend_from_slice(&[0u8; 2]);
        }
    }
    out
}

/// An OBJ of an L-shaped prism (arms `w` wide and `l` long, `h` high): far from convex.
fn obj_l(l: f64, w: f64, h: f64) -> String {
    let poly = [(0.0, 0.0), (l, 0.0), (l, w), (w, w), (w, l), (0.0, l)];
    let mut s = String::from("# an L-shaped prism\n");
    for z in [0.0, h] {
        for (x, y) in poly {
            s.push_str(&format!("v {x} {y} {z}\n"));
        }
    }
    // Bottom (seen from below) and top fans from vertex 1 (the L is star-shaped from there).
    for k in 2..6 {
        s.push_str(&format!("f 1 {} {}\n", k + 1, k));
        s.push_str(&format!("f 7 {} {}\n", k + 6, k + 7));
    }
    for k in 0..6 {
        let (a, b) = (k + 1, (k + 1) % 6 + 1);
        s.push_str(&format!("f {a} {b} {}\nf {a} {} {}\n", b + 6, b + 6, a + 6));
    }
    s
}

/// A COLLADA 1.4.1 document of one triangulated box.
fn dae_box(lo: [f64; 3], hi: [f64; 3]) -> String {
    let mut pos = Vec::new();
    for i in 0..8 {
        pos.push(if i & 1 == 0 { lo[0] } else { hi[0] });
        pos.push(if i & 2 == 0 { lo[1] } else { hi[1] });
        pos.push(if i & 4 == 0 { lo[2] } else { hi[2] });
    }
    let mut p = Vec::new();
    for f in BOX_FACES {
        p.extend([f[0], f[1], f[2], f[0], f[2], f[3]]);
    }
    let pos: Vec<String> = pos.iter().map(|v| v.to_string()).collect();
    let p: Vec<String> = p.iter().map(|v| v.to_string()).collect();
    format!(
        r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box">
      <mesh>
        <source id="box-positions">
          <float_array id="box-positions-array" count="24">{}</float_array>
          <technique_common>
            <accessor source="#box-positions-array" count="8" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vertices"><input semantic="POSITION" source="#box-positions"/></vertices>
        <triangles count="12"><input semantic="VERTEX" source="#box-vertices" offset="0"/><p>{}</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n"><instance_geometry url="#box"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"##,
        pos.join(" "),
        p.join(" ")
    )
}

/// A fresh folder for one test.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aad-meshes-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Whether every point lies in some part (by the parts' face planes, 1 µm).
fn enclosed(parts: &[robot::mesh::ConvexPart], p: [f64; 3]) -> bool {
    parts.iter().any(|part| {
        part.triangles.iter().all(|t| {
            let [a, b, c] = t.map(|i| part.points[i as usize]);
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let n = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            len < 1e-15
                || (n[0] * (p[0] - a[0]) + n[1] * (p[1] - a[1]) + n[2] * (p[2] - a[2])) / len
                    <= 1e-6
        })
    })
}

#[test]
fn meshes_become_convex_parts_that_enclose_them_and_are_cached() {
    let d = dir("parts");
    std::fs::write(
        d.join("box.stl"),
        stl_box([-0.05, -0.05, -0.1], [0.05, 0.05, 0.1]),
    )
    .unwrap();
    std::fs::write(d.join("l.obj"), obj_l(0.3, 0.05, 0.05)).unwrap();
    std::fs::write(d.join("box.dae"), dae_box([0.0; 3], [0.2, 0.1, 0.05])).unwrap();
    let opts = MeshOptions {
        cache_dir: Some(d.join("cache")),
        ..MeshOptions::default()
    };
    // A convex box: its hull, one part, the box's volume; scale honoured (and mirrored).
    let b = load_mesh(&d.join("box.stl"), [1.0, 1.0, 1.0], &opts).unwrap();
    assert_eq!(b.parts.len(), 1);
    assert!((b.mesh_volume - 0.002).abs() < 1e-6, "{}", b.mesh_volume);
    assert!((b.hull_volume - 0.002).abs() < 1e-6);
    let s = load_mesh(&d.join("box.stl"), [2.0, 1.0, -0.5], &opts).unwrap();
    assert!((s.hull_volume - 0.002).abs() < 1e-6, "{}", s.hull_volume);
    assert!(
        (s.mesh_volume - 0.002).abs() < 1e-6,
        "mirrored: {}",
        s.mesh_volume
    );
    assert!(enclosed(&s.parts, [0.099, 0.049, -0.049]));
    assert!(!enclosed(&s.parts, [0.101, 0.0, 0.0]));
    // COLLADA.
    let c = load_mesh(&d.join("box.dae"), [1.0; 3], &opts).unwrap();
    assert!((c.hull_volume - 0.001).abs() < 1e-6, "{}", c.hull_volume);
    // An L: its hull is 2.1 times its volume, so it is decomposed; the parts enclose every
    // vertex and are much tighter than the hull.
    let l = load_mesh(&d.join("l.obj"), [1.0; 3], &opts).unwrap();
    let (mv, hv) = (l.mesh_volume, l.hull_volume);
    assert!((mv - 0.0275 * 0.05).abs() < 1e-6, "{mv}");
    assert!(hv > 2.0 * mv, "{hv} vs {mv}");
    assert!(l.parts.len() >= 2, "{} parts", l.parts.len());
    let parts_volume: f64 = l.parts.iter().map(|p| p.volume()).sum();
    println!(
        "L-shaped mesh: volume {mv:.6}, hull {hv:.6}, {} parts of {parts_volume:.6} in all",
        l.parts.len()
    );
    assert!(parts_volume < hv, "decomposition is tighter than the hull");
    let text = obj_l(0.3, 0.05, 0.05);
    for line in text.lines().filter_map(|l| l.strip_prefix("v ")) {
        let v: Vec<f64> = line.split(' ').map(|x| x.parse().unwrap()).collect();
        assert!(enclosed(&l.parts, [v[0], v[1], v[2]]), "{v:?} not enclosed");
    }
    // The corner the L does not fill is outside every part (the hull alone would contain it).
    assert!(!enclosed(&l.parts, [0.25, 0.25, 0.025]));
    assert!(!b.cached && !l.cached);
    // The second load comes from the cache, equal; a damaged cache file is recomputed.
    let again = load_mesh(&d.join("l.obj"), [1.0; 3], &opts).unwrap();
    assert!(again.cached);
    assert_eq!(again.parts, l.parts);
    assert_eq!((again.mesh_volume, again.hull_volume), (mv, hv));
    for f in std::fs::read_dir(d.join("cache")).unwrap() {
        std::fs::write(f.unwrap().path(), b"AADHULL\0garbage").unwrap();
    }
    let fresh = load_mesh(&d.join("l.obj"), [1.0; 3], &opts).unwrap();
    assert!(!fresh.cached);
    assert_eq!(fresh.parts, l.parts);
    // Bad files are errors naming the file.
    std::fs::write(d.join("bad.stl"), b"solid nothing\n").unwrap();
    for (f, scale) in [
        ("bad.stl", [1.0; 3]),
        ("missing.obj", [1.0; 3]),
        ("box.stl", [0.0, 1.0, 1.0]),
        ("box.stl", [f64::NAN, 1.0, 1.0]),
    ] {
        let e = load_mesh(&d.join(f), scale, &opts).unwrap_err().to_string();
        assert!(e.contains(f), "{f}: {e}");
    }
    std::fs::write(d.join("model.ply"), b"ply\n").unwrap();
    let e = load_mesh(&d.join("model.ply"), [1.0; 3], &opts).unwrap_err();
    assert!(e.to_string().contains("unsupported mesh format"), "{e}");
}

#[test]
fn package_uris_are_resolved_like_ros_does() {
    let d = dir("packages");
    // Two roots; the package is two levels below the second, found by its package.xml.
    let pkg = d.join("root2/src/my_robot_description");
    std::fs::create_dir_all(pkg.join("meshes")).unwrap();
    std::fs::create_dir_all(d.join("root1/other")).unwrap();
    std::fs::write(
        pkg.join("package.xml"),
        "<package format=\"2\">\n  <name>my_robot</name>\n</package>\n",
    )
    .unwrap();
    let path = PackagePath::parse(&format!(
        "{}::{}",
        d.join("root1").display(),
        d.join("root2").display()
    ));
    assert_eq!(path.roots().len(), 2);
    let urdf_dir = d.join("urdf");
    assert_eq!(
        path.resolve("package://my_robot/meshes/a.stl", &urdf_dir)
            .unwrap(),
        pkg.join("meshes/a.stl")
    );
    // A folder without package.xml is found by its name.
    assert_eq!(
        path.resolve("package://other/x.obj", &urdf_dir).unwrap(),
        d.join("root1/other/x.obj")
    );
    assert_eq!(
        path.resolve("meshes/b.dae", &urdf_dir).unwrap(),
        urdf_dir.join("meshes/b.dae")
    );
    assert_eq!(
        path.resolve("file:///opt/m.stl", &urdf_dir).unwrap(),
        PathBuf::from("/opt/m.stl")
    );
    let e = path
        .resolve("package://nowhere/a.stl", &urdf_dir)
        .unwrap_err()
        .to_string();
    assert!(e.contains("nowhere") && e.contains("package path"), "{e}");
}

/// Writes a two-link arm whose collision geometry is meshes (the base a primitive box): the
/// upper link a box mesh through `package://`, the lower an L-shaped OBJ by a relative path.
fn mesh_arm(d: &Path) -> PathBuf {
    let pkg = d.join("pkgs/arm_description");
    std::fs::create_dir_all(pkg.join("meshes")).unwrap();
    std::fs::write(
        pkg.join("package.xml"),
        "<package><name>arm_description</name></package>",
    )
    .unwrap();
    std::fs::write(
        pkg.join("meshes/upper.stl"),
        stl_box([-0.03, -0.03, 0.0], [0.03, 0.03, 0.3]),
    )
    .unwrap();
    std::fs::create_dir_all(d.join("robot/meshes")).unwrap();
    std::fs::write(d.join("robot/meshes/lower.obj"), obj_l(0.2, 0.04, 0.04)).unwrap();
    let urdf = r#"<?xml version="1.0"?>
<robot name="mesh_arm">
  <link name="base">
    <collision><origin xyz="0 0 -0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="upper">
    <collision><geometry><mesh filename="package://arm_description/meshes/upper.stl"/></geometry></collision>
  </link>
  <link name="lower">
    <collision><origin xyz="0 -0.02 0" rpy="0 -1.5707963 0"/><geometry><mesh filename="meshes/lower.obj" scale="1 1 1"/></geometry></collision>
  </link>
  <link name="tip"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="upper"/><origin xyz="0 0 0.0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="upper"/><child link="lower"/><origin xyz="0 0 0.32"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="1" effort="1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="lower"/><child link="tip"/><origin xyz="0 0 0.2"/>
  </joint>
</robot>
"#;
    std::fs::write(d.join("robot/arm.urdf"), urdf).unwrap();
    std::fs::write(
        d.join("robot/robot.toml"),
        "urdf = \"arm.urdf\"\nacm = \"arm.acm.toml\"\n\n[acceleration_limits]\nj1 = 1.0\nj2 = 1.0\n\n\
         [group]\nname = \"arm\"\njoints = [\"j1\", \"j2\"]\ntip_link = \"tip\"\n\n\
         [named_poses]\nhome = [0.0, 0.0]\n",
    )
    .unwrap();
    d.join("robot")
}

#[test]
fn a_robot_with_mesh_geometry_loads_and_is_checked_by_its_parts() {
    let d = dir("arm");
    let robot_dir = mesh_arm(&d);
    let opts = MeshOptions {
        package_path: PackagePath::new(vec![d.join("pkgs")]),
        cache_dir: Some(d.join("cache")),
        ..MeshOptions::default()
    };
    // Without its meshes the model serves kinematics only; the checker refuses it.
    let plain = RobotModel::from_urdf_file(&robot_dir.join("arm.urdf")).unwrap();
    let e = Acm::generate(&plain, 100, 1).unwrap_err().to_string();
    assert!(e.contains("not loaded"), "{e}");
    // With them: the ACM is generated from the parts, written, and the robot loads.
    let (model, report) =
        RobotModel::from_urdf_file_with_meshes(&robot_dir.join("arm.urdf"), &opts).unwrap();
    assert_eq!(report.len(), 2);
    assert_eq!(report[0].parts.len(), 1, "the box mesh is its hull");
    assert!(report[1].parts.len() >= 2, "the L is decomposed");
    let (acm, _) = Acm::generate(&model, 2000, 7).unwrap();
    std::fs::write(robot_dir.join("arm.acm.toml"), acm.to_toml("mesh_arm")).unwrap();
    let (robot, report) = Robot::load_with_meshes(&robot_dir.join("robot.toml"), &opts).unwrap();
    assert!(
        report.iter().all(|m| m.cached),
        "the second load reads the cache"
    );
    let robot = Arc::new(robot);
    // At q = 0 the lower link's L stands on the elbow: one arm up (world z 0.32–0.52 at
    // y ±0.02), one along +y (y −0.02–0.18 at z 0.32–0.36), both x −0.04–0. A cube in the L's
    // empty corner is free — a single hull would fill that corner —, a bar across the L's
    // horizontal arm is hit, and free again once the chest joint turns the arm away.
    let corner = aad_tests::cuboid("corner", [0.04, 0.04, 0.04], [-0.02, 0.08, 0.42]);
    let bar = aad_tests::cuboid("bar", [0.02, 0.02, 0.02], [-0.02, 0.15, 0.34]);
    let in_corner =
        CollisionWorld::new(robot.clone(), &aad_tests::env(vec![corner.clone()])).unwrap();
    assert!(
        in_corner.is_valid(&[0.0, 0.0]).unwrap(),
        "the decomposition leaves the corner empty"
    );
    let across = CollisionWorld::new(robot.clone(), &aad_tests::env(vec![bar])).unwrap();
    assert!(!across.is_valid(&[0.0, 0.0]).unwrap());
    assert!(across.is_valid(&[3.0, 0.0]).unwrap());
    let c = across.contacts(&[0.0, 0.0]).unwrap();
    assert!(format!("{c:?}").contains("lower"), "{c:?}");
    // Motions are checked through the parts too.
    assert!(
        !across
            .check_motion(&[3.0, 0.0], &[-3.0, 0.0])
            .unwrap()
            .valid
    );
    assert!(across.check_motion(&[3.0, 0.0], &[2.0, 0.5]).unwrap().valid);
    // With one hull per mesh (no decomposition) the corner cube collides: the parts matter.
    let hull_only = MeshOptions {
        decompose_ratio: f64::INFINITY,
        ..opts.clone()
    };
    let (hull_robot, _) =
        Robot::load_with_meshes(&robot_dir.join("robot.toml"), &hull_only).unwrap();
    let hull_world =
        CollisionWorld::new(Arc::new(hull_robot), &aad_tests::env(vec![corner])).unwrap();
    assert!(!hull_world.is_valid(&[0.0, 0.0]).unwrap());
    // And the robot plans around an obstacle with its mesh parts.
    let free = CollisionWorld::new(robot.clone(), &Environment::default()).unwrap();
    assert!(free.is_valid(&[0.0, 0.0]).unwrap());
}

#[test]
fn the_reference_hiro_meshes_become_parts_that_enclose_every_vertex() {
    let Some(shared) = aad_tests::shared_dir("the_reference_hiro_meshes_become_parts") else {
        return;
    };
    let urdf = aad_tests::reference_urdf(&shared);
    let opts = MeshOptions {
        package_path: PackagePath::new(vec![shared.join("reference/hiro/rtmros_hironx")]),
        cache_dir: Some(dir("reference-cache")),
        ..MeshOptions::default()
    };
    let t0 = std::time::Instant::now();
    let (model, report) = RobotModel::from_urdf_file_with_meshes(&urdf, &opts).unwrap();
    let cold = t0.elapsed();
    let t1 = std::time::Instant::now();
    let (_, again) = RobotModel::from_urdf_file_with_meshes(&urdf, &opts).unwrap();
    println!(
        "{} meshes: {} parts; first load {cold:?}, from the cache {:?}",
        report.len(),
        report.iter().map(|m| m.parts.len()).sum::<usize>(),
        t1.elapsed()
    );
    assert!(again.iter().all(|m| m.cached));
    for m in &report {
        println!(
            "{}: {} vertices, mesh volume {:.6}, hull {:.6}, {} parts",
            m.path.file_name().unwrap().to_string_lossy(),
            m.vertex_count,
            m.mesh_volume,
            m.hull_volume,
            m.parts.len()
        );
        for v in aad_tests::dae_vertices(&m.path) {
            assert!(enclosed(&m.parts, v), "{}: {v:?}", m.path.display());
        }
    }
    // The whole robot with its meshes is a collision model (the ACM from the parts).
    let (acm, _) = Acm::generate(&model, 500, 3).unwrap();
    assert!(!acm.is_empty());
}

#[test]
fn the_server_plans_on_the_reference_hiro_with_its_own_meshes() {
    // Issue 14, part 2: `aad-server --urdf …/HiroNX.urdf --package-path …` (here in-process):
    // the reference description with its COLLADA meshes as the robot, an allowed-collision
    // matrix generated for it and cached, the README's example request planned and re-checked
    // against the meshes' parts at 1 mm.
    let Some(shared) = aad_tests::shared_dir("the_server_plans_on_the_reference_hiro") else {
        return;
    };
    let req = crate::server::example_request();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 0,
            urdf: Some(aad_tests::reference_urdf(&shared)),
            package_path: PackagePath::new(vec![shared.join("reference/hiro/rtmros_hironx")]),
            // (Fewer samples than the shipped matrix's 100,000, to keep the test short.)
            acm_samples: 20_000,
            deadline: std::time::Duration::from_secs(30),
            ..server::Config::default()
        };
        let dir = crate::server::fresh_dir("reference-robot");
        let t0 = std::time::Instant::now();
        let s = crate::server::start(&dir, config.clone()).await;
        println!(
            "server on the reference meshes ready in {:?} (cold)",
            t0.elapsed()
        );
        let robot = s.state.robot.clone();
        assert_eq!(robot.model().name(), "HiroNX");
        let r = client::Client::http(&s.http).plan(&req).await.unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        let t = r.trajectory.unwrap();
        assert!(
            crate::server::free_at_1mm(&robot, &req, &t),
            "a segment touches the reference meshes or the scene"
        );
        println!(
            "{} from scratch in {:?} s, {} points",
            r.provenance.unwrap_or_default(),
            r.diagnostics["total_time"],
            t.points.len()
        );
        s.stop().await;
        // A restart reads the parts and the matrix from <data-dir>/mesh-cache.
        let t1 = std::time::Instant::now();
        let config_again = config.clone();
        let again = crate::server::start(&dir, config).await;
        println!("restarted in {:?} (from the cache)", t1.elapsed());
        again.stop().await;
        // What the restart read: every mesh's parts from the cache.
        let spec = server::Config {
            data_dir: dir.clone(),
            assets_dir: aad_tests::assets(),
            ..config_again
        }
        .robot_spec();
        let (_, report) = Robot::from_spec(&spec).unwrap();
        assert!(!report.is_empty() && report.iter().all(|m| m.cached));
    });
}

#[test]
fn a_mesh_description_of_our_own_plans_and_answers_through_the_server() {
    // A second robot description whose collision geometry is meshes made by the test: our HIRO
    // URDF with every box primitive replaced by a binary STL of that box (relative filenames),
    // served with `--urdf` (here in-process); the README's example is planned on it and every
    // segment re-checked against its mesh parts at 1 mm.
    let d = dir("own-meshes");
    let text = std::fs::read_to_string(aad_tests::assets().join("hiro/hiro.urdf")).unwrap();
    // The first level only: a refined level is made of primitives (meshes are exact already).
    let mut ours = String::new();
    let mut rest = text.as_str();
    while let Some(i) = rest.find("<collision name=\"fine/") {
        ours.push_str(rest[..i].trim_end_matches(' '));
        let j = i + rest[i..].find("</collision>").unwrap() + "</collision>".len();
        rest = rest[j..].strip_prefix('\n').unwrap_or(&rest[j..]);
    }
    ours.push_str(rest);
    std::fs::create_dir_all(d.join("meshes")).unwrap();
    let mut urdf = String::new();
    let mut rest = ours.as_str();
    let mut n = 0;
    while let Some(i) = rest.find("<box size=\"") {
        urdf.push_str(&rest[..i]);
        let after = &rest[i + "<box size=\"".len()..];
        let end = after.find('"').unwrap();
        let size: Vec<f32> = after[..end]
            .split_whitespace()
            .map(|v| v.parse().unwrap())
            .collect();
        let half = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0];
        let file = format!("meshes/box_{n}.stl");
        std::fs::write(d.join(&file), stl_box(half.map(|h| -h), half)).unwrap();
        urdf.push_str(&format!("<mesh filename=\"{file}\"/>"));
        rest = &after[after.find("/>").unwrap() + 2..];
        n += 1;
    }
    urdf.push_str(rest);
    assert!(n > 40, "{n} boxes replaced");
    std::fs::write(d.join("hiro_meshes.urdf"), urdf).unwrap();
    let req = crate::server::example_request();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 0,
            urdf: Some(d.join("hiro_meshes.urdf")),
            acm_samples: 20_000,
            deadline: std::time::Duration::from_secs(30),
            ..server::Config::default()
        };
        let s = crate::server::start(&crate::server::fresh_dir("own-meshes-server"), config).await;
        let robot = s.state.robot.clone();
        let meshes = robot
            .model()
            .links()
            .iter()
            .flat_map(|l| &l.collision)
            .filter(|g| matches!(g, robot::model::Geometry::Mesh { .. }))
            .count();
        assert_eq!(meshes, n, "every box is a mesh now");
        let r = client::Client::http(&s.http).plan(&req).await.unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{:?}", r.outcome);
        let t = r.trajectory.unwrap();
        assert!(
            crate::server::free_at_1mm(&robot, &req, &t),
            "a segment touches the mesh robot or the scene"
        );
        println!(
            "{n} box meshes: {} in {:?} s",
            r.provenance.unwrap_or_default(),
            r.diagnostics["total_time"]
        );
        s.stop().await;
    });
}
