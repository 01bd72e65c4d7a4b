//! Path shortcutting: random shortcuts between two points of the path, kept when the straight
//! segment between them is free; then a final pass that drops every waypoint whose neighbours can
//! be joined directly. The result is re-validated edge by edge before it is returned.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::CollisionWorld;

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

/// Shortens `path` with `iterations` random shortcuts (seeded) and a redundant-waypoint pass.
/// Returns `None` only if the input path itself fails re-validation.
pub fn shortcut(
    world: &CollisionWorld,
    path: &[Vec<f64>],
    iterations: usize,
    resolution: f64,
    seed: u64,
) -> Option<Vec<Vec<f64>>> {
    let mut s = world.scratch();
    let free = |a: &[f64], b: &[f64], s: &mut robot::Scratch| {
        world.check_motion_unchecked(a, b, resolution, s).valid
    };
    let mut p: Vec<Vec<f64>> = path.to_vec();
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
        if free(&qa, &qb, &mut s) {
            let mut next = p[..=i].to_vec();
            next.push(qa);
            next.push(qb);
            next.extend_from_slice(&p[j + 1..]);
            if length(&next) < length(&p) {
                p = next;
            }
        }
    }
    // Drop waypoints whose neighbours see each other.
    let mut k = 1;
    while k + 1 < p.len() {
        if free(&p[k - 1], &p[k + 1], &mut s) {
            p.remove(k);
        } else {
            k += 1;
        }
    }
    p.dedup();
    p.windows(2)
        .all(|w| free(&w[0], &w[1], &mut s))
        .then_some(p)
}
