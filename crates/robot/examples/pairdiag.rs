//! Development aid: which primitives of two links touch where the reference meshes (`../shared`)
//! do not, over meshstats' 2,000 random configurations (seed 1), ignoring the allowed-collision
//! matrix: per primitive pair, in how many configurations, and the largest mesh gap among them.
//! Run: `cargo run --release -p robot --example pairdiag -- LINK_A LINK_B [--refined]
//! [--configs FILE]` (`--refined`: the refined level's primitives; `--configs`: the
//! configurations of FILE instead, one JSON array of group joint values per line, e.g. the
//! reference solutions of `aad-eval reach`'s failures; `AAD_ASSETS_DIR` names another copy of
//! `assets/`).

#![allow(clippy::unwrap_used)]

#[path = "common/reference.rs"]
mod reference;

use std::collections::BTreeMap;
use std::sync::Arc;

use parry3d::shape::SharedShape;
use rand::SeedableRng;
use robot::model::RobotModel;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [an, bn] = [0, 1].map(|i| args.get(i).cloned());
    let (Some(an), Some(bn)) = (an, bn) else {
        eprintln!("usage: pairdiag LINK_A LINK_B");
        std::process::exit(2);
    };
    let refined = args.iter().any(|a| a == "--refined");
    let urdf = reference::urdf();
    if !urdf.exists() {
        eprintln!("pairdiag: {} is absent; nothing to compare", urdf.display());
        std::process::exit(2);
    }
    let reference = RobotModel::from_urdf_file(&urdf).unwrap();
    let robot = Arc::new(robot::Robot::hiro(&reference::assets()).unwrap());
    let model = robot.model();
    let (ia, ib) = (model.link_id(&an).unwrap(), model.link_id(&bn).unwrap());
    let (ma, mb) = (
        reference::trimesh(&reference, &an).unwrap(),
        reference::trimesh(&reference, &bn).unwrap(),
    );
    let prims = |link: &str| -> Vec<(String, robot::math::Iso32, SharedShape)> {
        reference::level_primitives(model, link, refined)
            .into_iter()
            .map(|(n, pose, s)| (n, robot::math::to_parry(&pose), s))
            .collect()
    };
    let (pa_, pb_) = (prims(&an), prims(&bn));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let configs: Vec<Vec<f64>> = match args.iter().position(|a| a == "--configs") {
        Some(i) => std::fs::read_to_string(&args[i + 1])
            .unwrap()
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| serde_json::from_str(l).unwrap())
            .collect(),
        None => (0..2000)
            .map(|_| robot.random_configuration(&mut rng))
            .collect(),
    };
    let mut by: BTreeMap<(String, String), (usize, f32)> = BTreeMap::new();
    // Per primitive pair: each side's slack at the deepest contact (its primitive's contact point
    // to its own mesh), over the configurations the pair is falsely in contact.
    let mut slack: BTreeMap<(String, String), (Vec<f32>, Vec<f32>)> = BTreeMap::new();
    let (mut false_cfg, mut miss) = (0, 0);
    let mut gaps = Vec::new();
    for q in &configs {
        let poses = robot.fk(q).unwrap();
        let (pa, pb) = (poses[ia].cast::<f32>(), poses[ib].cast::<f32>());
        let mesh_hit = parry3d::query::intersection_test(&pa, &ma, &pb, &mb).unwrap();
        let mut any = false;
        for (na, oa, sa) in &pa_ {
            for (nb, ob, sb) in &pb_ {
                if parry3d::query::intersection_test(
                    &(pa * oa),
                    sa.as_ref(),
                    &(pb * ob),
                    sb.as_ref(),
                )
                .unwrap()
                {
                    any = true;
                    if !mesh_hit {
                        let d = parry3d::query::distance(&pa, &ma, &pb, &mb).unwrap();
                        let e = by.entry((na.clone(), nb.clone())).or_default();
                        e.0 += 1;
                        e.1 = e.1.max(d);
                        let (ga, gb) = (pa * oa, pb * ob);
                        if let Ok(Some(c)) =
                            parry3d::query::contact(&ga, sa.as_ref(), &gb, sb.as_ref(), 0.0)
                        {
                            use parry3d::query::PointQuery;
                            let s = slack.entry((na.clone(), nb.clone())).or_default();
                            s.0.push(ma.distance_to_point(&pa, &c.point1, false));
                            s.1.push(mb.distance_to_point(&pb, &c.point2, false));
                        }
                    }
                }
            }
        }
        if any && !mesh_hit {
            false_cfg += 1;
            gaps.push(parry3d::query::distance(&pa, &ma, &pb, &mb).unwrap());
        }
        if mesh_hit && !any {
            miss += 1;
        }
    }
    gaps.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "{an} vs {bn}: false {false_cfg}, missed {miss}; mesh gap of false ones: median {:?} max {:?}",
        gaps.get(gaps.len() / 2),
        gaps.last()
    );
    let mut v: Vec<_> = by.into_iter().collect();
    v.sort_by_key(|x| std::cmp::Reverse(x.1.0));
    let median = |v: &[f32]| {
        let mut v = v.to_vec();
        v.sort_by(|a, b| a.partial_cmp(b).unwrap());
        v.get(v.len() / 2).map_or(f32::NAN, |x| x * 1000.0)
    };
    for ((a, b), (n, d)) in v.iter().take(25) {
        let (sa, sb) = slack
            .get(&(a.clone(), b.clone()))
            .cloned()
            .unwrap_or_default();
        println!(
            "  {n:5} {a} x {b} (max mesh gap {:.1} mm; slack at the deepest contact, median: \
             {:.1} mm on {an}, {:.1} mm on {bn})",
            d * 1000.0,
            median(&sa),
            median(&sb)
        );
    }
}
