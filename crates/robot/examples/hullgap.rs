//! Development aid: how far the reference HIRO's collision bodies — the convex parts (hulls) its
//! meshes become when loaded, as the reach benchmark checks answers on them — reach beyond our
//! primitives. Our primitives are fitted to the meshes' surfaces; a hull spans a mesh's
//! concavities, so it may stick out. For every sample of every part's surface (each triangle
//! subdivided 8 times per edge), the distance outside the union of our first level's primitives
//! and outside the union of the refined level's (a contact needs both levels, so a point outside
//! either is where our model may call free what the hull touches).
//! Run: `cargo run --release -p robot --example hullgap -- [LINK ...]` (default: the left
//! forearm, wrist and fingers).

#![allow(clippy::unwrap_used)]

#[path = "common/reference.rs"]
mod reference;

use robot::model::{Geometry, RobotModel};

fn main() {
    let urdf = reference::urdf();
    if !urdf.exists() {
        eprintln!("hullgap: {} is absent; nothing to measure", urdf.display());
        std::process::exit(2);
    }
    let args: Vec<String> = std::env::args().skip(1).collect();
    let links: Vec<String> = if args.is_empty() {
        [
            "LARM_JOINT4_Link",
            "LARM_JOINT5_Link",
            "LHAND_JOINT0_Link",
            "LHAND_JOINT1_Link",
            "LHAND_JOINT2_Link",
            "LHAND_JOINT3_Link",
        ]
        .map(String::from)
        .to_vec()
    } else {
        args
    };
    let models = urdf.parent().unwrap();
    let opts = robot::mesh::MeshOptions {
        package_path: robot::mesh::PackagePath::new(vec![models.join("../..")]),
        ..robot::mesh::MeshOptions::default()
    };
    let (theirs, _) = RobotModel::from_urdf_file_with_meshes(&urdf, &opts).unwrap();
    let ours = RobotModel::from_urdf_file(&reference::assets().join("hiro/hiro.urdf")).unwrap();
    println!(
        "link | parts | samples | outside level 1: p99 / max (mm) | outside refined: p99 / max (mm) | outside either: p99 / max (mm) | the mesh's own surface outside either: p99 / max (mm)"
    );
    for link in &links {
        let l = theirs.link_id(link).unwrap();
        let levels = [
            reference::level_primitives(&ours, link, false),
            reference::level_primitives(&ours, link, true),
        ];
        let outside = |level: &[(String, robot::math::Iso, parry3d::shape::SharedShape)],
                       p: &nalgebra::Point3<f64>| {
            if level.is_empty() {
                return f64::INFINITY;
            }
            level
                .iter()
                .map(|(_, pose, s)| {
                    let local = pose.inverse() * p;
                    f64::from(s.distance_to_local_point(&local.cast::<f32>(), true))
                })
                .fold(f64::INFINITY, f64::min)
        };
        let (mut o1, mut o2, mut oe) = (Vec::new(), Vec::new(), Vec::new());
        let mut parts = 0;
        for g in &theirs.links()[l].collision {
            let Geometry::Mesh {
                origin, parts: ps, ..
            } = g
            else {
                continue;
            };
            for part in ps {
                parts += 1;
                for t in &part.triangles {
                    let v = t.map(|i| origin * nalgebra::Point3::from(part.points[i as usize]));
                    for p in triangle_samples(&v) {
                        let (d1, d2) = (outside(&levels[0], &p), outside(&levels[1], &p));
                        o1.push(d1);
                        if d2.is_finite() {
                            o2.push(d2);
                        }
                        oe.push(if d2.is_finite() { d1.max(d2) } else { d1 });
                    }
                }
            }
        }
        // The same on the mesh's own triangles (our primitives enclose those: about 0).
        let mut om = Vec::new();
        for t in reference::link_triangles(&theirs, link).unwrap_or_default() {
            for p in triangle_samples(&t.map(nalgebra::Point3::from)) {
                let (d1, d2) = (outside(&levels[0], &p), outside(&levels[1], &p));
                om.push(if d2.is_finite() { d1.max(d2) } else { d1 });
            }
        }
        let stat = |v: &mut Vec<f64>| -> String {
            if v.is_empty() {
                return "—".into();
            }
            v.sort_by(f64::total_cmp);
            let p99 = v[(v.len() - 1) * 99 / 100];
            format!("{:.2} / {:.2}", 1e3 * p99, 1e3 * v[v.len() - 1])
        };
        println!(
            "{link} | {parts} | {} | {} | {} | {} | {}",
            oe.len(),
            stat(&mut o1),
            stat(&mut o2),
            stat(&mut oe),
            stat(&mut om)
        );
    }
}

/// Points of triangle `v`: the barycentric grid with 8 steps per edge (45 points).
fn triangle_samples(v: &[nalgebra::Point3<f64>; 3]) -> Vec<nalgebra::Point3<f64>> {
    let n = 8;
    let mut out = Vec::new();
    for a in 0..=n {
        for b in 0..=(n - a) {
            let (wa, wb) = (a as f64 / n as f64, b as f64 / n as f64);
            out.push(nalgebra::Point3::from(
                v[0].coords * (1.0 - wa - wb) + v[1].coords * wa + v[2].coords * wb,
            ));
        }
    }
    out
}
