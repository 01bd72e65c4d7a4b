//! RRT-Connect: two trees, one from the start and one from the goal, grown towards random samples
//! and towards each other with the *connect* heuristic (extend repeatedly until blocked).
//!
//! # Performance
//! Nearest neighbours are found by a linear scan of the tree, which is cheap for the trees of a
//! few hundred nodes that tabletop problems grow; every edge costs one `check_motion`.

use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::{CollisionWorld, RobotError};

/// Why planning failed.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    /// The start configuration is invalid (in collision).
    #[error("the start configuration is in collision")]
    StartInCollision,
    /// The goal configuration is invalid (in collision).
    #[error("the goal configuration is in collision")]
    GoalInCollision,
    /// No path within the iteration bound or the deadline.
    #[error("no path found within {iterations} iterations and {elapsed:?}")]
    NoPath {
        /// Iterations used.
        iterations: usize,
        /// Time used.
        elapsed: Duration,
    },
    /// Bad input (wrong joint count, non-finite or out-of-limit values).
    #[error(transparent)]
    Input(#[from] RobotError),
}

/// Options of one planning call.
#[derive(Clone, Debug)]
pub struct PlanOptions {
    /// Seed of the sampler.
    pub seed: u64,
    /// Largest joint-space step of one extension (radians, max norm).
    pub step: f64,
    /// Iteration bound (samples drawn).
    pub max_iterations: usize,
    /// Wall-clock deadline from the start of the call.
    pub timeout: Duration,
    /// Cartesian resolution of every edge check (metres).
    pub resolution: f64,
    /// Share of the iterations (in [0, 1)) that grow the goal tree near itself: a sample drawn
    /// within [`PlanOptions::local_radius`] of one of its nodes, the start tree then connected
    /// towards what it reached. A goal in a narrow pocket (against a joint limit, among
    /// obstacles) is rarely met by uniform samples; 0 (the default) draws every sample uniformly,
    /// and the sampler's sequence is then that of a search without the option.
    pub local_fraction: f64,
    /// Half-width (radians, per joint) of the box about a goal-tree node that a local sample is
    /// drawn in ([`PlanOptions::local_fraction`]).
    pub local_radius: f64,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            seed: 0,
            step: 0.3,
            max_iterations: 20_000,
            timeout: Duration::from_secs(1),
            resolution: robot::collision::DEFAULT_MOTION_RESOLUTION,
            local_fraction: 0.0,
            local_radius: 0.5,
        }
    }
}

/// What a planning call did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlanStats {
    /// Samples drawn.
    pub iterations: usize,
    /// Nodes in both trees.
    pub nodes: usize,
    /// Collision checks of single configurations (each `check_motion` counts its states).
    pub collision_checks: usize,
    /// Time spent.
    pub elapsed: Duration,
}

/// A path and how it was found.
#[derive(Clone, Debug, PartialEq)]
pub struct Planned {
    /// Waypoints from start to goal (both included).
    pub path: Vec<Vec<f64>>,
    /// Statistics.
    pub stats: PlanStats,
}

struct Tree {
    nodes: Vec<Vec<f64>>,
    parent: Vec<usize>,
}

impl Tree {
    fn new(root: Vec<f64>) -> Self {
        Tree {
            nodes: vec![root],
            parent: vec![usize::MAX],
        }
    }

    fn nearest(&self, q: &[f64]) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (i, n) in self.nodes.iter().enumerate() {
            let d: f64 = n.iter().zip(q).map(|(a, b)| (a - b) * (a - b)).sum();
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    fn path_to_root(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut out = Vec::new();
        while i != usize::MAX {
            out.push(self.nodes[i].clone());
            i = self.parent[i];
        }
        out
    }
}

enum Extend {
    Reached(usize),
    Advanced(usize),
    Trapped,
}

/// A state drawn uniformly in the joint-space box of half-width `r` about `q`, clamped to the
/// limits (one draw per joint, in order).
pub(crate) fn draw_near(
    q: &[f64],
    limits: &[robot::model::JointLimits],
    r: f64,
    rng: &mut impl Rng,
) -> Vec<f64> {
    q.iter()
        .zip(limits)
        .map(|(v, l)| (v + rng.random_range(-r..=r)).clamp(l.lower, l.upper))
        .collect()
}

/// Plans a collision-free joint-space path from `start` to `goal` in `world`.
pub fn rrt_connect(
    world: &CollisionWorld,
    start: &[f64],
    goal: &[f64],
    opts: &PlanOptions,
) -> Result<Planned, PlanError> {
    rrt_connect_any(world, start, &[vec![goal.to_vec()]], opts)
}

/// Plans a collision-free joint-space path from `start` to any of several goals (a goal region
/// given by several configurations, such as the pre-grasp configurations of several IK
/// solutions): the goal tree grows from all of them at once, so that one goal in a narrow
/// passage does not hold the search. Each goal comes as a chain `[goal, q1, q2, …]` whose
/// consecutive configurations the caller has checked to be connected by motions free in `world`
/// (a retreat from the goal, say): the chain starts the goal tree as a branch, and a path that
/// meets it follows it down to its goal. The path ends at one of the goals (exactly); the
/// straight line to each goal is tried first, in order.
pub fn rrt_connect_any(
    world: &CollisionWorld,
    start: &[f64],
    chains: &[Vec<Vec<f64>>],
    opts: &PlanOptions,
) -> Result<Planned, PlanError> {
    let goals: Vec<Vec<f64>> = chains.iter().filter_map(|c| c.first().cloned()).collect();
    let robot = world.robot();
    robot.validate("start", start)?;
    if goals.is_empty() {
        return Err(PlanError::GoalInCollision);
    }
    for g in &goals {
        robot.validate("goal", g)?;
    }
    let t0 = Instant::now();
    let mut scratch = world.scratch();
    let mut stats = PlanStats::default();
    if !world.is_valid_unchecked(start, &mut scratch) {
        return Err(PlanError::StartInCollision);
    }
    for g in &goals {
        stats.collision_checks += 1;
        if !world.is_valid_unchecked(g, &mut scratch) {
            return Err(PlanError::GoalInCollision);
        }
    }
    stats.collision_checks += 1;
    // Straight line first: tabletop problems are often that easy.
    for goal in &goals {
        let direct = world.check_motion_unchecked(start, goal, opts.resolution, &mut scratch);
        stats.collision_checks += direct.states_checked;
        if direct.valid {
            stats.elapsed = t0.elapsed();
            return Ok(Planned {
                path: vec![start.to_vec(), goal.clone()],
                stats,
            });
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let mut a = Tree::new(start.to_vec());
    let mut b = Tree {
        nodes: Vec::new(),
        parent: Vec::new(),
    };
    for chain in chains.iter().filter(|c| !c.is_empty()) {
        for (i, q) in chain.iter().enumerate() {
            robot.validate("goal chain", q)?;
            b.parent.push(if i == 0 {
                usize::MAX
            } else {
                b.nodes.len() - 1
            });
            b.nodes.push(q.clone());
        }
    }
    let mut a_is_start = true;
    let extend = |tree: &mut Tree,
                  target: &[f64],
                  stats: &mut PlanStats,
                  scratch: &mut robot::Scratch|
     -> Extend {
        let near = tree.nearest(target);
        let from = tree.nodes[near].clone();
        let dist = from
            .iter()
            .zip(target)
            .map(|(x, y)| (y - x).abs())
            .fold(0.0, f64::max);
        let (to, reached) = if dist <= opts.step {
            (target.to_vec(), true)
        } else {
            let s = opts.step / dist;
            (
                from.iter()
                    .zip(target)
                    .map(|(x, y)| x + s * (y - x))
                    .collect(),
                false,
            )
        };
        let m = world.check_motion_unchecked(&from, &to, opts.resolution, scratch);
        stats.collision_checks += m.states_checked;
        if !m.valid {
            return Extend::Trapped;
        }
        tree.nodes.push(to);
        tree.parent.push(near);
        let id = tree.nodes.len() - 1;
        if reached {
            Extend::Reached(id)
        } else {
            Extend::Advanced(id)
        }
    };
    // Connect: extend `tree` towards `target` until blocked (`None`) or reached (the node).
    let connect = |tree: &mut Tree,
                   target: &[f64],
                   stats: &mut PlanStats,
                   scratch: &mut robot::Scratch|
     -> Option<usize> {
        loop {
            match extend(tree, target, stats, scratch) {
                Extend::Advanced(_) => continue,
                Extend::Trapped => return None,
                Extend::Reached(met) => return Some(met),
            }
        }
    };
    // The path through the meeting of start-tree node `s` and goal-tree node `g` (equal
    // configurations).
    let join = |start_tree: &Tree, s: usize, goal_tree: &Tree, g: usize| -> Vec<Vec<f64>> {
        let mut path = start_tree.path_to_root(s);
        path.reverse();
        path.extend(goal_tree.path_to_root(g).into_iter().skip(1));
        path
    };
    let limits = &robot.group().limits;
    // (A radius that is not a positive distance leaves every sample uniform.)
    let local =
        opts.local_fraction > 0.0 && opts.local_radius > 0.0 && opts.local_radius.is_finite();
    // (Wider than a turn is no more local, and keeps the sampler's range finite.)
    let radius = opts.local_radius.min(std::f64::consts::TAU);
    while stats.iterations < opts.max_iterations && t0.elapsed() < opts.timeout {
        stats.iterations += 1;
        if local && rng.random::<f64>() < opts.local_fraction {
            // Grow the goal tree about one of its nodes, then connect the start tree to it.
            let (start_tree, goal_tree) = if a_is_start {
                (&mut a, &mut b)
            } else {
                (&mut b, &mut a)
            };
            let about = &goal_tree.nodes[rng.random_range(0..goal_tree.nodes.len())];
            let sample = draw_near(about, limits, radius, &mut rng);
            if let Extend::Advanced(new) | Extend::Reached(new) =
                extend(goal_tree, &sample, &mut stats, &mut scratch)
            {
                let target = goal_tree.nodes[new].clone();
                if let Some(met) = connect(start_tree, &target, &mut stats, &mut scratch) {
                    let path = join(start_tree, met, goal_tree, new);
                    stats.nodes = a.nodes.len() + b.nodes.len();
                    stats.elapsed = t0.elapsed();
                    return Ok(Planned { path, stats });
                }
            }
            continue;
        }
        let sample = robot.random_configuration(&mut rng);
        if let Extend::Advanced(new) | Extend::Reached(new) =
            extend(&mut a, &sample, &mut stats, &mut scratch)
        {
            let target = a.nodes[new].clone();
            // The other tree towards the new node: `b`'s meeting node equals `target`, `a`'s
            // node `new`.
            if let Some(met) = connect(&mut b, &target, &mut stats, &mut scratch) {
                let path = if a_is_start {
                    join(&a, new, &b, met)
                } else {
                    join(&b, met, &a, new)
                };
                stats.nodes = a.nodes.len() + b.nodes.len();
                stats.elapsed = t0.elapsed();
                return Ok(Planned { path, stats });
            }
        }
        std::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    }
    Err(PlanError::NoPath {
        iterations: stats.iterations,
        elapsed: t0.elapsed(),
    })
}
