//! Prints which pairs make random configurations invalid (development aid).
use rand::{Rng, SeedableRng};
use std::collections::BTreeMap;
use std::sync::Arc;
fn main() {
    let robot = Arc::new(robot::Robot::hiro().unwrap());
    let w = robot::CollisionWorld::new(robot.clone(), &robot::Environment::default()).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let mut counts: BTreeMap<(String, String), usize> = BTreeMap::new();
    let n = 20000;
    let mut bad = 0;
    for _ in 0..n {
        let q: Vec<f64> = robot
            .group()
            .limits
            .iter()
            .map(|l| rng.random_range(l.lower..=l.upper))
            .collect();
        let c = w.contacts(&q).unwrap();
        if !c.is_empty() {
            bad += 1;
        }
        for c in c {
            *counts.entry((c.a, c.b)).or_default() += 1;
        }
    }
    println!("invalid {bad}/{n}");
    let mut v: Vec<_> = counts.into_iter().collect();
    v.sort_by_key(|x| std::cmp::Reverse(x.1));
    for (k, c) in v.iter().take(15) {
        println!("{c:6} {} {}", k.0, k.1);
    }
}
