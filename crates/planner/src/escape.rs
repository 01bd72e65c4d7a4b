//! Real start states (in the role of MoveIt's start-state fixing). A robot's current state may
//! sit inside the planner's transit margin (it has just put something down), or even a hair into
//! an obstacle (sensor and model error). Instead of refusing such a start, [`fix_start`] finds a
//! nearby state outside the margin and a straight escape motion to it:
//!
//! - **Inside the margin, free in the exact model** (clearance `c > 0`): the escape is checked
//!   against the obstacles grown by `g = min(approach margin, c / 2)` at resolution `2 g`, so
//!   every intermediate state is free of the exact obstacles (the planner's own rule), and for
//!   self-collision at [`crate::SELF_RESOLUTION`].
//! - **In slight penetration** (every penetrating pair, an obstacle's or the robot's own, at
//!   most [`EscapeOptions::max_penetration`] deep; static links are never escaped), or touching
//!   (clearance under 0.1 mm): the escape is sampled every [`ESCAPE_RESOLUTION`]; no pair (link
//!   and obstacle, or two links) that did not penetrate at the start, or has come free since, may
//!   penetrate, none may go deeper than its least depth so far, and the last sample is free —
//!   the motion only ever leaves what it starts in. Between two samples a point moves at most the
//!   resolution, so an unsampled state may be up to half of it (0.25 mm) into an obstacle: the
//!   bound this rule gives, weaker than the planner's (a start already inside an obstacle has no
//!   grown-world guarantee to keep). It ends free of the margin; without a self-contact at the
//!   start, self-collision as above. A robot's measured state is never really inside itself, so
//!   a shallow self-contact is the collision model's slack (the chest and upper-arm primitives
//!   meet where the meshes are a few millimetres apart): escaped, not refused.
//!
//! Candidates are drawn around the start in growing joint-space boxes (seeded, reproducible) and
//! the nearest acceptable one is taken. The caller plans from the escape's end and prepends the
//! escape to whatever it returns.

use std::sync::Arc;
use std::time::Instant;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::{CollisionWorld, Environment, Penetration, Robot, RobotError};

/// Sampling step (metres of Cartesian travel) of an escape out of a penetration.
pub const ESCAPE_RESOLUTION: f64 = 0.0005;

/// How [`fix_start`] searches.
#[derive(Clone, Debug, PartialEq)]
pub struct EscapeOptions {
    /// Deepest penetration still escaped (metres); deeper is refused.
    pub max_penetration: f64,
    /// Half-widths of the joint-space boxes searched, radians, in order.
    pub radii: Vec<f64>,
    /// Candidates drawn per box.
    pub samples: usize,
    /// Seed of the draws.
    pub seed: u64,
}

impl Default for EscapeOptions {
    fn default() -> Self {
        EscapeOptions {
            max_penetration: 0.002,
            radii: vec![0.005, 0.01, 0.02, 0.05, 0.1, 0.2],
            samples: 48,
            seed: 0,
        }
    }
}

/// What [`fix_start`] decided.
#[derive(Clone, Debug, PartialEq)]
pub enum StartFix {
    /// The start is outside the transit margin already.
    Free,
    /// A straight escape `path = [start, end]`; plan from `end`.
    Escaped(Escape),
    /// The start cannot be escaped: why, and the penetrating pairs with their depths.
    Refused {
        /// Why.
        reason: String,
        /// The colliding pairs at the start (empty when it only lies inside the margin).
        pairs: Vec<Penetration>,
    },
}

/// An escape motion.
#[derive(Clone, Debug, PartialEq)]
pub struct Escape {
    /// `[start, end]`.
    pub path: Vec<Vec<f64>>,
    /// The start's deepest penetration (0 when it was only inside the margin).
    pub penetration: f64,
    /// The start's clearance to the exact obstacles (0 when penetrating).
    pub clearance: f64,
    /// Joint-space length of the escape (radians).
    pub length: f64,
    /// Candidates tried.
    pub tried: usize,
}

/// Decides what to do with `start` when the transit world (obstacles grown by
/// `transit_margin`) refuses it; `approach_margin` is the approach's smaller margin. Gives up at
/// `deadline`.
pub fn fix_start(
    robot: &Arc<Robot>,
    env: &Environment,
    start: &[f64],
    transit_margin: f64,
    approach_margin: f64,
    opts: &EscapeOptions,
    deadline: Instant,
) -> Result<StartFix, RobotError> {
    let all = |_: &str| true;
    let transit = CollisionWorld::with_margin(robot.clone(), env, transit_margin, all)?;
    if transit.is_valid(start)? {
        return Ok(StartFix::Free);
    }
    let exact = CollisionWorld::new(robot.clone(), env)?;
    let alone = CollisionWorld::new(robot.clone(), &Environment::default())?;
    let pairs = exact.penetrations(start)?;
    // `pairs` is deepest first.
    let deepest = pairs.first().map_or(0.0, |p| p.depth);
    if deepest > opts.max_penetration {
        let p = &pairs[0];
        return Ok(StartFix::Refused {
            reason: if p.contact.environment {
                format!(
                    "the start penetrates {} by {:.1} mm (escaped up to {:.1} mm)",
                    p.contact.b,
                    deepest * 1e3,
                    opts.max_penetration * 1e3
                )
            } else {
                format!(
                    "the start is in self-collision ({} with {}, {:.1} mm deep; escaped up to \
                     {:.1} mm)",
                    p.contact.a,
                    p.contact.b,
                    deepest * 1e3,
                    opts.max_penetration * 1e3
                )
            },
            pairs,
        });
    }
    // A robot's measured state is never really inside itself: a shallow self-contact is the
    // model's slack and is escaped like an obstacle's (the sampled rule below covers the pair).
    let self_contact = pairs.iter().any(|p| !p.contact.environment);
    // (The robot's own pairs are not grown by any margin: only the obstacles count here.)
    let clearance = if pairs.is_empty() {
        exact.obstacle_distance(start)?.distance
    } else {
        0.0
    };
    // The world an escape from a free start is checked in (see the module doc); a clearance
    // under 0.1 mm would need millions of states per candidate: such a start is treated like a
    // touching one (the sampled rule below).
    let grown = (clearance > MIN_GROWN_CLEARANCE).then(|| {
        let g = approach_margin.min(clearance / 2.0);
        CollisionWorld::with_margin(robot.clone(), env, g, all).map(|w| (w, 2.0 * g))
    });
    let grown = grown.transpose()?;
    let limits = &robot.group().limits;
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let mut tried = 0;
    let mut frames = Vec::new();
    for &r in &opts.radii {
        for (length, q) in candidates(start, limits, r, opts.samples, &mut rng) {
            if Instant::now() >= deadline {
                return Ok(StartFix::Refused {
                    reason: "no escape found before the deadline".into(),
                    pairs,
                });
            }
            tried += 1;
            if !transit.is_valid(&q)? {
                continue;
            }
            let out_of_it = match &grown {
                Some((world, resolution)) => world.check_motion_with(start, &q, *resolution)?.valid,
                None => leaves_monotonically(robot, &exact, start, &q, &pairs, &mut frames)?,
            };
            // With a self-contact at the start, the sampled rule has already followed the
            // robot's own pairs (finer than the self-collision re-check).
            if out_of_it
                && (self_contact
                    || alone
                        .check_motion_with(start, &q, crate::SELF_RESOLUTION)?
                        .valid)
            {
                return Ok(StartFix::Escaped(Escape {
                    path: vec![start.to_vec(), q],
                    penetration: deepest,
                    clearance,
                    length,
                    tried,
                }));
            }
        }
    }
    Ok(StartFix::Refused {
        reason: format!("no escape found among {tried} nearby states"),
        pairs,
    })
}

/// `samples` states drawn uniformly in the joint-space box of half-width `r` about `q` (clamped
/// to `limits`), nearest first, each with its distance from `q` (radians).
fn candidates(
    q: &[f64],
    limits: &[robot::model::JointLimits],
    r: f64,
    samples: usize,
    rng: &mut ChaCha8Rng,
) -> Vec<(f64, Vec<f64>)> {
    let mut out: Vec<(f64, Vec<f64>)> = (0..samples)
        .map(|_| {
            let c = crate::rrt::draw_near(q, limits, r, rng);
            let d = c
                .iter()
                .zip(q)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt();
            (d, c)
        })
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// A way out of the transit margin for a configuration the approach world accepts (the end of
/// an approach that stops near the goal object, where a grasp always is): the nearest candidate,
/// drawn as [`fix_start`] draws them (`opts.radii`, `opts.samples`, `opts.seed`), that is free in
/// `transit` and reached from `q` by a straight joint motion free in `approach` at
/// `resolution` — the approach's own rule, so the planner's margins hold on the whole path: the
/// transit ends at the returned state, the exit and the approach follow with the approach's
/// margin. Returns the state and the candidates tried; `None` when none qualifies or at
/// `deadline`. Self-collision is left to the caller's re-check of the whole path.
pub fn exit_margin(
    transit: &CollisionWorld,
    approach: &CollisionWorld,
    q: &[f64],
    resolution: f64,
    opts: &EscapeOptions,
    deadline: Instant,
) -> (Option<Vec<f64>>, usize) {
    let limits = &transit.robot().group().limits;
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let (mut ts, mut as_) = (transit.scratch(), approach.scratch());
    let mut tried = 0;
    for &r in &opts.radii {
        for (_, c) in candidates(q, limits, r, opts.samples, &mut rng) {
            if Instant::now() >= deadline {
                return (None, tried);
            }
            tried += 1;
            if transit.is_valid_unchecked(&c, &mut ts)
                && approach
                    .check_motion_unchecked(q, &c, resolution, &mut as_)
                    .valid
            {
                return (Some(c), tried);
            }
        }
    }
    (None, tried)
}

/// A way out of the transit margin for `q` (as [`exit_margin`]'s) when no straight one is free:
/// a tree grown from `q` in `approach` (each edge a straight joint motion free there at
/// `resolution`, at most [`EXIT_SEARCH_STEP`] radians on any joint, towards samples drawn in the
/// joint-space box of half-width [`EXIT_SEARCH_RADIUS`] about `q`, seeded with `seed`) until a
/// node is free in `transit`, for at most [`EXIT_SEARCH_ITERATIONS`] samples. Returns the path
/// from `q` (excluded) to that node (included) and the states checked; `None` when the budget or
/// `deadline` runs out first.
pub fn exit_search(
    transit: &CollisionWorld,
    approach: &CollisionWorld,
    q: &[f64],
    resolution: f64,
    seed: u64,
    deadline: Instant,
) -> (Option<Vec<Vec<f64>>>, usize) {
    let limits = &transit.robot().group().limits;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut ts, mut as_) = (transit.scratch(), approach.scratch());
    let mut nodes: Vec<(Vec<f64>, usize)> = vec![(q.to_vec(), usize::MAX)];
    let mut checked = 0;
    for _ in 0..EXIT_SEARCH_ITERATIONS {
        if Instant::now() >= deadline {
            break;
        }
        let sample = crate::rrt::draw_near(q, limits, EXIT_SEARCH_RADIUS, &mut rng);
        let dist = |a: &[f64]| -> f64 {
            a.iter()
                .zip(&sample)
                .map(|(x, y)| (x - y).powi(2))
                .sum::<f64>()
        };
        let Some((near, _)) = nodes
            .iter()
            .enumerate()
            .map(|(i, (n, _))| (i, dist(n)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
        else {
            break;
        };
        let from = nodes[near].0.clone();
        let largest = from
            .iter()
            .zip(&sample)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let t = if largest > EXIT_SEARCH_STEP {
            EXIT_SEARCH_STEP / largest
        } else {
            1.0
        };
        let to: Vec<f64> = from
            .iter()
            .zip(&sample)
            .map(|(a, b)| a + t * (b - a))
            .collect();
        let m = approach.check_motion_unchecked(&from, &to, resolution, &mut as_);
        checked += m.states_checked;
        if !m.valid {
            continue;
        }
        nodes.push((to, near));
        checked += 1;
        if transit.is_valid_unchecked(&nodes[nodes.len() - 1].0, &mut ts) {
            let mut path = Vec::new();
            let mut i = nodes.len() - 1;
            while i != 0 {
                path.push(nodes[i].0.clone());
                i = nodes[i].1;
            }
            path.reverse();
            return (Some(path), checked);
        }
    }
    (None, checked)
}

/// Samples of [`exit_search`]'s tree.
pub const EXIT_SEARCH_ITERATIONS: usize = 800;
/// Largest joint change (radians) of one edge of [`exit_search`]'s tree.
pub const EXIT_SEARCH_STEP: f64 = 0.05;
/// Half-width (radians) of the joint-space box [`exit_search`] samples in.
pub const EXIT_SEARCH_RADIUS: f64 = 0.8;

/// Smallest clearance (metres) escaped in a grown world; below, the sampled rule applies.
const MIN_GROWN_CLEARANCE: f64 = 1e-4;

/// Whether the straight motion `a → b` only ever leaves the obstacles it starts in: sampled
/// every [`ESCAPE_RESOLUTION`], no pair (link, obstacle) that was not penetrating at the start,
/// or that has come free, penetrates again, no pair goes deeper than its least depth so far, and
/// the last sample is free.
fn leaves_monotonically(
    robot: &Arc<Robot>,
    exact: &CollisionWorld,
    a: &[f64],
    b: &[f64],
    start_pairs: &[Penetration],
    frames: &mut Vec<robot::Iso>,
) -> Result<bool, RobotError> {
    use std::collections::BTreeMap;
    // The deepest penetration per pair of names (a link's several colliders count as one).
    let by_pair = |list: &[Penetration]| {
        let mut m: BTreeMap<(String, String), f64> = BTreeMap::new();
        for p in list {
            let e = m
                .entry((p.contact.a.clone(), p.contact.b.clone()))
                .or_insert(0.0);
            *e = e.max(p.depth);
        }
        m
    };
    let mut least = by_pair(start_pairs);
    let n = robot::collision::motion_steps(robot, a, b, ESCAPE_RESOLUTION, frames).max(1);
    let mut q = vec![0.0; a.len()];
    for k in 1..=n {
        let t = k as f64 / n as f64;
        for (i, v) in q.iter_mut().enumerate() {
            *v = a[i] + t * (b[i] - a[i]);
        }
        let now = by_pair(&exact.penetrations(&q)?);
        for (pair, depth) in &now {
            match least.get_mut(pair) {
                None => return Ok(false),
                Some(m) if *depth > *m + 1e-7 => return Ok(false),
                Some(m) => *m = m.min(*depth),
            }
        }
        least.retain(|pair, _| now.contains_key(pair));
    }
    Ok(least.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;
    use robot::{Obstacle, Pose, SolidPrimitive, SolidPrimitiveType};

    fn hiro() -> Arc<Robot> {
        let assets = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"));
        Arc::new(Robot::hiro(assets).unwrap())
    }

    /// A 2 cm sphere beside the hand at `q` (along the root's +y from the wrist link's origin),
    /// its surface `gap` metres from the robot.
    fn sphere_beside(robot: &Arc<Robot>, q: &[f64], gap: f64) -> Environment {
        let link = robot.model().link_id("LARM_JOINT5_Link").unwrap();
        let c = robot.fk(q).unwrap()[link].translation.vector;
        let at = |y: f64| Environment {
            obstacles: vec![Obstacle {
                name: "sphere".into(),
                shape: SolidPrimitive {
                    kind: SolidPrimitiveType::Sphere,
                    dimensions: vec![0.02],
                },
                pose: Pose {
                    position: [c.x, y, c.z],
                    orientation: [0.0, 0.0, 0.0, 1.0],
                },
            }],
        };
        let distance = |y: f64| {
            let w = CollisionWorld::new(robot.clone(), &at(y)).unwrap();
            if w.is_valid(q).unwrap() {
                w.obstacle_distance(q).unwrap().distance
            } else {
                -1.0
            }
        };
        let (mut lo, mut hi) = (c.y, c.y + 0.3);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if distance(mid) < gap {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        assert!((distance(hi) - gap).abs() < 1e-4, "{}", distance(hi));
        at(hi)
    }

    #[test]
    fn an_exit_search_leaves_the_margin_through_motions_free_in_the_approach_world() {
        let robot = hiro();
        let q = robot.named_pose("home").unwrap().to_vec();
        let env = sphere_beside(&robot, &q, 0.003);
        // A wide margin, so that the way out takes several edges.
        let transit = CollisionWorld::with_margin(robot.clone(), &env, 0.03, |_| true).unwrap();
        let approach = CollisionWorld::with_margin(robot.clone(), &env, 0.0005, |_| true).unwrap();
        assert!(!transit.is_valid(&q).unwrap(), "inside the transit margin");
        assert!(approach.is_valid(&q).unwrap());
        let far = Instant::now() + std::time::Duration::from_secs(60);
        let (path, checked) = exit_search(&transit, &approach, &q, 0.001, 3, far);
        let path = path.expect("an exit");
        assert!(checked > 0);
        assert!(path.len() >= 2, "{} states", path.len());
        let mut from = q.clone();
        for p in &path {
            let largest = p
                .iter()
                .zip(&from)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(largest <= EXIT_SEARCH_STEP + 1e-12);
            assert!(approach.check_motion_with(&from, p, 0.001).unwrap().valid);
            from = p.clone();
        }
        assert!(transit.is_valid(path.last().unwrap()).unwrap());
        for p in &path[..path.len() - 1] {
            assert!(!transit.is_valid(p).unwrap(), "the first free node ends it");
        }
        // Seeded: the same search finds the same exit.
        assert_eq!(
            exit_search(&transit, &approach, &q, 0.001, 3, far).0,
            Some(path)
        );
        // Past the deadline nothing is searched.
        let (none, n) = exit_search(&transit, &approach, &q, 0.001, 3, Instant::now());
        assert_eq!((none, n), (None, 0));
    }
}
