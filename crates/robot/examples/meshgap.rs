//! Development aid: how close two links of the reference HIRO (`../shared`) come, on their raw
//! meshes, over random configurations of the planning group (seed 1, as meshstats): how often
//! the meshes intersect, the distribution of the gap otherwise, and at which values of the
//! second joint of the group (the shoulder yaw) they intersect.
//! Run: `cargo run --release -p robot --example meshgap -- [LINK_A LINK_B]` (default: the chest
//! and the left upper arm).

#![allow(clippy::unwrap_used)]

#[path = "common/reference.rs"]
mod reference;

use std::sync::Arc;

use rand::SeedableRng;
use robot::model::RobotModel;

fn main() {
    let urdf = reference::urdf();
    if !urdf.exists() {
        eprintln!("meshgap: {} is absent; nothing to measure", urdf.display());
        std::process::exit(2);
    }
    let args: Vec<String> = std::env::args().skip(1).collect();
    let a = args.first().map_or("CHEST_JOINT0_Link", String::as_str);
    let b = args.get(1).map_or("LARM_JOINT1_Link", String::as_str);
    let reference = RobotModel::from_urdf_file(&urdf).unwrap();
    let robot = Arc::new(robot::Robot::hiro(&reference::assets()).unwrap());
    let (ia, ib) = (
        robot.model().link_id(a).unwrap(),
        robot.model().link_id(b).unwrap(),
    );
    let (ma, mb) = (
        reference::trimesh(&reference, a).unwrap(),
        reference::trimesh(&reference, b).unwrap(),
    );
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let n = 2000;
    let (mut gaps, mut hit_yaw) = (Vec::new(), Vec::new());
    for _ in 0..n {
        let q = robot.random_configuration(&mut rng);
        let poses = robot.fk(&q).unwrap();
        let (pa, pb) = (poses[ia].cast::<f32>(), poses[ib].cast::<f32>());
        if parry3d::query::intersection_test(&pa, &ma, &pb, &mb).unwrap() {
            hit_yaw.push(q[1]);
        } else {
            gaps.push(parry3d::query::distance(&pa, &ma, &pb, &mb).unwrap());
        }
    }
    gaps.sort_by(f32::total_cmp);
    let pct = |p: f64| gaps[((gaps.len() - 1) as f64 * p) as usize] * 1000.0;
    println!(
        "{a} / {b}: meshes intersect in {} of {n}; gap otherwise (mm): min {:.1}, 5 % {:.1}, \
         median {:.1}, 95 % {:.1}, max {:.1}",
        hit_yaw.len(),
        pct(0.0),
        pct(0.05),
        pct(0.5),
        pct(0.95),
        pct(1.0)
    );
    let below = |mm: f32| gaps.iter().filter(|&&g| g * 1000.0 < mm).count();
    println!(
        "  gaps under 2 mm: {}, under 4 mm: {}, under 4.5 mm: {}",
        below(2.0),
        below(4.0),
        below(4.5)
    );
    let inward = hit_yaw.iter().filter(|&&y| y > 0.0).count();
    let (lo, hi) = hit_yaw
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &y| {
            (l.min(y.abs()), h.max(y.abs()))
        });
    println!(
        "  where they intersect, the group's second joint: |q| from {lo:.2} to {hi:.2} rad \
         ({inward} positive, {} negative)",
        hit_yaw.len() - inward
    );
}
