//! Path shortcutting: a greedy pruning pass (from each kept waypoint, straight to the furthest
//! later waypoint in sight), random shortcuts between two points of the path (kept when shorter
//! and free), and the pruning pass again, which leaves no redundant waypoint. The result is
//! re-validated edge by edge before it is returned.
//!
//! # Performance
//! The cost is the states checked. A shortcut candidate is checked only when it shortens the path
//! by more than 1e-3 rad; the pruning pass tries the longest jump first, and a blocked segment is
//! usually rejected after a few states (bisection order).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::CollisionWorld;

/// Smallest length gain (radians) worth a collision check.
const MIN_GAIN: f64 = 1e-3;

/// Greedy pruning: from each kept waypoint, jump to the furthest later one it sees directly.
fn prune(
    p: &mut Vec<Vec<f64>>,
    free: &impl Fn(&[f64], &[f64], &mut robot::Scratch) -> bool,
    s: &mut robot::Scratch,
) {
    let mut out = vec![p[0].clone()];
    let mut i = 0;
    while i + 1 < p.len() {
        let mut j = p.len() - 1;
        while j > i + 1 && !free(&p[i], &p[j], s) {
            j -= 1;
        }
        out.push(p[j].clone());
        i = j;
    }
    *p = out;
}

/// Joint-space length of a path (sum of Euclidean segment lengths).
pub fn length(path: &[Vec<f64>]) -> f64 {
    path.windows(2)
        .map(|w| {
            w[0].iter()
                .zip(&w[1])
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt()
        })
        .sum()
}

/// A shortened path.
#[derive(Clone, Debug, PartialEq)]
pub struct Shortened {
    /// Waypoints, same start and end as the input.
    pub path: Vec<Vec<f64>>,
    /// States collision-checked while shortening and re-validating.
    pub collision_checks: usize,
}

/// Shortens `path` with `iterations` random shortcuts (seeded) and a redundant-waypoint pass.
/// Returns `None` only if the result fails re-validation (it cannot, when the input is valid).
pub fn shortcut(
    world: &CollisionWorld,
    path: &[Vec<f64>],
    iterations: usize,
    resolution: f64,
    seed: u64,
) -> Option<Shortened> {
    let mut s = world.scratch();
    let checks = std::cell::Cell::new(0usize);
    let free = |a: &[f64], b: &[f64], s: &mut robot::Scratch| {
        let m = world.check_motion_unchecked(a, b, resolution, s);
        checks.set(checks.get() + m.states_checked);
        m.valid
    };
    let mut p: Vec<Vec<f64>> = path.to_vec();
    prune(&mut p, &free, &mut s);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..iterations {
        if p.len() < 3 {
            break;
        }
        // Two points on different segments, at random fractions.
        let i = rng.random_range(0..p.len() - 1);
        let j = rng.random_range(0..p.len() - 1);
        let (i, j) = (i.min(j), i.max(j));
        if j <= i + 1 {
            continue;
        }
        let (ti, tj): (f64, f64) = (rng.random(), rng.random());
        let lerp = |a: &[f64], b: &[f64], t: f64| -> Vec<f64> {
            a.iter().zip(b).map(|(x, y)| x + t * (y - x)).collect()
        };
        let qa = lerp(&p[i], &p[i + 1], ti);
        let qb = lerp(&p[j], &p[j + 1], tj);
        // Length first: a collision check costs far more than a length.
        let mut next = p[..=i].to_vec();
        next.push(qa);
        next.push(qb);
        next.extend_from_slice(&p[j + 1..]);
        if length(&next) < length(&p) - MIN_GAIN && free(&next[i + 1], &next[i + 2], &mut s) {
            p = next;
        }
    }
    prune(&mut p, &free, &mut s);
    p.dedup();
    let valid = p.windows(2).all(|w| free(&w[0], &w[1], &mut s));
    valid.then(|| Shortened {
        path: p,
        collision_checks: checks.get(),
    })
}
