//! Development aid: compares the primitive model with the reference meshes (`../shared`) on random
//! configurations of the planning group: how often each says "in self-collision", and on which
//! pairs the primitives are conservative. Run: `cargo run --release -p robot --example meshstats`.

#![allow(clippy::unwrap_used)]

#[path = "common/reference.rs"]
mod reference;

use std::collections::BTreeMap;
use std::sync::Arc;

use parry3d::shape::TriMesh;
use rand::SeedableRng;
use robot::model::RobotModel;

fn main() {
    let urdf = reference::urdf();
    if !urdf.exists() {
        eprintln!(
            "meshstats: {} is absent; nothing to compare",
            urdf.display()
        );
        std::process::exit(2);
    }
    let reference = RobotModel::from_urdf_file(&urdf).unwrap();
    let robot = Arc::new(robot::Robot::hiro(&reference::assets()).unwrap());
    let world = robot::CollisionWorld::new(robot.clone(), &robot::Environment::default()).unwrap();
    let ours = robot.model();
    // One trimesh per link, in the link frame (triangles are consecutive vertex triples).
    let meshes: Vec<Option<TriMesh>> = ours
        .links()
        .iter()
        .map(|l| reference::trimesh(&reference, &l.name))
        .collect();
    let names: Vec<&str> = ours.links().iter().map(|l| l.name.as_str()).collect();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let n = 2000;
    let (mut prim_bad, mut mesh_bad) = (0, 0);
    let mut fp: BTreeMap<(String, String), usize> = BTreeMap::new();
    let mut fnn = 0;
    for _ in 0..n {
        let q = robot.random_configuration(&mut rng);
        let contacts = world.contacts(&q).unwrap();
        let poses = robot.fk(&q).unwrap();
        let mut mesh_hit = false;
        for c in &contacts {
            let (a, b) = (
                names.iter().position(|x| *x == c.a).unwrap(),
                names.iter().position(|x| *x == c.b).unwrap(),
            );
            let hit = match (&meshes[a], &meshes[b]) {
                (Some(ma), Some(mb)) => {
                    parry3d::query::intersection_test(&poses[a].cast(), ma, &poses[b].cast(), mb)
                        .unwrap_or(true)
                }
                _ => true,
            };
            if hit {
                mesh_hit = true;
            } else {
                *fp.entry((c.a.clone(), c.b.clone())).or_default() += 1;
            }
        }
        if !contacts.is_empty() {
            prim_bad += 1;
        } else {
            // The primitives say free: the meshes must agree on every link pair the ACM does not
            // allow (adjacent pairs are allowed).
            for a in 0..names.len() {
                for b in a + 1..names.len() {
                    let (Some(ma), Some(mb)) = (&meshes[a], &meshes[b]) else {
                        continue;
                    };
                    // Allowed pairs, and pairs that ride on one rigid frame (constant at the fixed
                    // pose; the reference head mesh, for one, sits inside the chest mesh).
                    let chain = robot.chain();
                    if robot.acm().allows(names[a], names[b])
                        || chain.link_frame(a) == chain.link_frame(b)
                    {
                        continue;
                    }
                    let (pa, pb) = (poses[a].cast(), poses[b].cast());
                    if parry3d::query::intersection_test(&pa, ma, &pb, mb).unwrap_or(true) {
                        fnn += 1;
                        println!(
                            "  meshes collide where the primitives do not: {} / {}",
                            names[a], names[b]
                        );
                    }
                }
            }
        }
        if mesh_hit {
            mesh_bad += 1;
        }
    }
    println!(
        "primitives say invalid: {prim_bad}/{n}; meshes confirm a contact in {mesh_bad} of those; \
         mesh contacts in configurations the primitives call free: {fnn}"
    );
    let mut v: Vec<_> = fp.into_iter().collect();
    v.sort_by_key(|x| std::cmp::Reverse(x.1));
    for (k, c) in v.iter().take(12) {
        println!("  {c:5} primitive-only {} / {}", k.0, k.1);
    }
}
