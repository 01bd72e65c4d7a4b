//! Grasp planning: from the robot's start configuration to a grasp hand pose, through a pre-grasp
//! pose from which the hand moves the last centimetres straight along its approach axis.
//!
//! For one grasp target (the grasp frame's pose; +z is the approach direction):
//! 1. IK: up to [`GraspOptions::ik`]`.max_solutions` distinct collision-free solutions, nearest to
//!    the start first.
//!    A [`GraspGoal`] with tolerances: IK with bounds (any pose within them), then poses drawn
//!    within them ([`GraspOptions::tolerance_samples`]).
//! 2. Approach: walking back from the grasp solution along −z by
//!    [`GraspOptions::pregrasp_distance`] (a [`GraspGoal`]: against its approach direction by
//!    its desired distance, or by fewer steps down to its minimum when blocked) in small
//!    Cartesian steps (IK seeded with the previous
//!    step, so the arm stays on one branch), then keeping as few of those configurations as
//!    possible such that joint-space interpolation between them keeps the hand within
//!    [`GraspOptions::approach_tolerance`] of the straight line (and the grasp orientation within
//!    [`GraspOptions::approach_angle_tolerance`]); where those segments touch, every step of the
//!    chain is tried instead. Each approach segment is checked at
//!    [`GraspOptions::approach_resolution`].
//! 3. Transit: RRT-Connect from the start to the pre-grasp configuration, then shortcutting.
//! 4. Timing of the whole path (it stops at the pre-grasp configuration).
//!
//! **Every state of a returned trajectory is free of the exact obstacles**: motions checked at
//! Cartesian resolution `r` are checked against obstacles grown by `r / 2` (see
//! [`CollisionWorld::with_margin`]): the transit against obstacles grown by half the transit
//! resolution (5 mm by default), the approach — which ends with the fingers around the goal — by
//! half the approach resolution (1 mm; the open fingers clear the mug by 4 mm). Self-collision
//! between two moving links cannot be handled by growing obstacles, so every returned path (and
//! every connection and re-aimed approach) is re-checked for self-collision alone at
//! [`SELF_RESOLUTION`] before it is returned; a path that fails is not returned (the next IK
//! solution is tried). Without this re-check, about 2 in 100,000 planned transits grazed the
//! robot's own padded primitives between two 10 mm states (found by the evaluation's 1 mm
//! execution check).

use std::sync::Arc;
use std::time::{Duration, Instant};

use nalgebra::{Translation3, Vector3};
use robot::ik::{IkOptions, solve};
use robot::{CollisionWorld, Environment, Iso, Robot, RobotError, Trajectory};

use crate::goal::{Approach, GoalTolerance, GraspGoal};
use crate::rrt::{PlanError, PlanOptions, Planned, rrt_connect, rrt_connect_any};
use crate::shortcut::{length, shortcut};
use crate::timing::{TimingOptions, time_parameterize};

/// Options of grasp planning.
#[derive(Clone, Debug)]
pub struct GraspOptions {
    /// IK of the grasp pose: `max_solutions` is how many distinct solutions are tried per target.
    pub ik: IkOptions,
    /// Restarts of a second, wider IK search (random starts only, up to `ik.max_solutions`
    /// distinct solutions) when the first finds no collision-free solution; 0 for none. A
    /// target is answered `no_ik` only after both.
    pub ik_retry_attempts: usize,
    /// Length of the straight final approach (metres) of a target without its own
    /// [`Approach`] ([`GraspPlanner::plan`]); the approach of every stored trajectory.
    pub pregrasp_distance: f64,
    /// A goal with tolerances ([`GraspGoal`]): how many poses drawn within them are tried after
    /// the goal pose itself (each with the first, narrow IK search).
    pub tolerance_samples: usize,
    /// Cartesian step of the IK walk along the approach (metres).
    pub approach_step: f64,
    /// Largest distance of the hand from the straight approach line (metres).
    pub approach_tolerance: f64,
    /// Largest deviation of the hand's orientation from the grasp orientation during the approach
    /// (radians).
    pub approach_angle_tolerance: f64,
    /// Cartesian resolution of the approach checks (metres); obstacles are grown by half of it.
    pub approach_resolution: f64,
    /// Obstacles whose name starts with one of these are the object being grasped: in the
    /// approach and at the grasp they are grown by [`GraspOptions::grasped_margin`] only, and
    /// every approach motion is also checked against them alone at twice that resolution, so
    /// that the fingers may close in to a fraction of a millimetre with every intermediate state
    /// still free of the exact shape (`robot::CollisionWorld::with_close_margin`). The transit
    /// keeps its margin. Empty: the object is grown like any obstacle.
    pub grasped_prefixes: Vec<String>,
    /// See [`GraspOptions::grasped_prefixes`] (metres; in (0, `approach_resolution / 2`]).
    /// 0.2 mm by default: with 0.1 mm, a reach-benchmark answer free on our model touched the
    /// reference's convex hull of a finger (our primitives enclose the finger mesh's surface, not
    /// its hull; docs/EVALUATION.md).
    pub grasped_margin: f64,
    /// When every length of an approach's plain walk fails (a fixed approach, or no pre-grasp
    /// with an exit), try the walks that drift along the arm's self-motion too (see
    /// [`GraspPlanner::approach_path`]). Off by default: a dataset's generation meets many
    /// blocked approaches, whose median cost it raised from 0.7 to 16–18 ms, for 5 more of 880
    /// planned targets in 300 scenes (docs/PERFORMANCE.md); a robot's request turns it on
    /// (`retrieval::VerifyOptions`).
    pub drift_when_blocked: bool,
    /// The transit RRT (its `resolution` also sets the transit margin; `timeout` bounds the whole
    /// target, IK included).
    pub plan: PlanOptions,
    /// Random shortcuts of the transit path.
    pub shortcut_iterations: usize,
    /// Time parameterization.
    pub timing: TimingOptions,
}

impl Default for GraspOptions {
    fn default() -> Self {
        GraspOptions {
            ik: IkOptions {
                max_solutions: 4,
                // 32 restarts of 50 iterations find 142 of the 144 trajectories that 64 restarts
                // of 100 find on 100 condition-2 scenes, at a third of the cost of an unreachable
                // target (docs/PERFORMANCE.md).
                attempts: 32,
                iterations: 50,
                position_tolerance: 1e-5,
                orientation_tolerance: 0.01f64.to_radians(),
                ..IkOptions::default()
            },
            // None: dataset generation enumerates many candidates, most out of reach. The
            // server's requests search wider (`retrieval::VerifyOptions`).
            ik_retry_attempts: 0,
            pregrasp_distance: 0.05,
            tolerance_samples: 16,
            approach_step: 0.005,
            approach_tolerance: 0.001,
            approach_angle_tolerance: 1f64.to_radians(),
            approach_resolution: 0.001,
            grasped_prefixes: Vec::new(),
            grasped_margin: 0.0002,
            drift_when_blocked: false,
            // 30 % of the transit's samples grow the goal tree about itself: a pre-grasp in
            // a pocket (the reach benchmark's far-side goals, the chest against its limit) is
            // met in thousands of samples instead of hundreds of thousands; on 300 condition-2
            // scenes it plans the 2 targets that ran out of time (docs/EVALUATION.md,
            // docs/PERFORMANCE.md).
            plan: PlanOptions {
                local_fraction: 0.3,
                ..PlanOptions::default()
            },
            shortcut_iterations: 100,
            timing: TimingOptions::default(),
        }
    }
}

/// Height (m) the hand is lifted above a pre-grasp configuration for the goal tree's branch
/// ([`GraspPlanner::lift`]), in steps of [`LIFT_STEP`].
const LIFT_HEIGHT: f64 = 0.15;
/// See [`LIFT_HEIGHT`].
const LIFT_STEP: f64 = 0.01;

/// Iterations of each step's IK along an approach (seeded with the previous step).
const APPROACH_IK_ITERATIONS: usize = 200;

/// Drifts (radians of self-motion per approach step, each tried both ways) of the walks that
/// use a redundant arm's self-motion when the plain walk back along the approach is blocked
/// ([`GraspPlanner::approach_path`]).
const APPROACH_DRIFTS: [f64; 2] = [0.02, 0.05];

/// How far (metres) a side-stepping walk holds the hand off the approach line
/// ([`GraspPlanner::approach_path`]); within [`GraspOptions::approach_tolerance`] of it.
const APPROACH_SIDESTEP: f64 = 0.0005;

/// States per motion of a side-stepping walk at which its distance from the goal object is
/// measured ([`GraspPlanner::sidestep_clear`]).
const SIDESTEP_SAMPLES: usize = 5;

/// Margin (metres) kept from the obstacles other than the goal object by a walk that drifts
/// along the self-motion ([`GraspPlanner::drift_world`]).
const DRIFT_MARGIN: f64 = 0.002;

/// Exits searched as a tree ([`crate::escape::exit_search`]) per approach: each costs
/// milliseconds, and a blocked approach tries many lengths.
const EXIT_SEARCHES_PER_APPROACH: usize = 2;

/// Of the walks `walk(0..n)` (a chain and its free steps, `None` when it could not be walked),
/// computed in order until one is free all `steps` or the deadline passes, the one free for
/// longest if that is longer than `than`.
fn longest_walk(
    n: usize,
    than: usize,
    steps: usize,
    deadline: Instant,
    mut walk: impl FnMut(usize) -> Option<(Vec<Vec<f64>>, usize)>,
) -> Option<(Vec<Vec<f64>>, usize)> {
    let mut best: Option<(Vec<Vec<f64>>, usize)> = None;
    for i in 0..n {
        if Instant::now() >= deadline {
            break;
        }
        let Some((c, free)) = walk(i) else {
            continue;
        };
        if free > best.as_ref().map_or(than, |b| b.1) {
            let whole = free == steps;
            best = Some((c, free));
            if whole {
                break;
            }
        }
    }
    best
}

/// Largest joint change (radians) between consecutive states of an approach walk: more is IK
/// jumping to another branch.
const MAX_APPROACH_JUMP: f64 = 0.2;

/// The largest joint change between `a` and `b` (radians, max norm).
fn joint_jump(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The first motion `k` of `path` (from `path[k]` to `path[k + 1]`) that `check` finds invalid,
/// with its result; every motion's states are counted as approach checks.
fn first_invalid(
    path: &[Vec<f64>],
    stats: &mut GraspStats,
    mut check: impl FnMut(&[f64], &[f64]) -> robot::MotionCheck,
) -> Option<(usize, robot::MotionCheck)> {
    path.windows(2).enumerate().find_map(|(k, w)| {
        let m = check(&w[0], &w[1]);
        stats.collision_checks += m.states_checked;
        stats.approach_checks += m.states_checked;
        (!m.valid).then_some((k, m))
    })
}

/// The pairs touching at `q` in `world`, named `a–b` and joined by commas (empty when none or
/// when `q` is not a valid state): for failure messages.
fn touching(world: &CollisionWorld, q: &[f64]) -> String {
    world
        .contacts(q)
        .map(|c| {
            c.iter()
                .map(|c| format!("{}–{}", c.a, c.b))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .unwrap_or_default()
}

/// The unit self-motion of a redundant arm at `q`: the null vector of the grasp frame's
/// Jacobian (the eigenvector of `JᵀJ` of the smallest eigenvalue), signed to agree with `prev`
/// when given (else with the first joint's positive direction, then the next nonzero one);
/// `None` for an arm without redundancy or when the Jacobian fails.
fn self_motion(
    robot: &Robot,
    q: &[f64],
    prev: Option<&nalgebra::DVector<f64>>,
) -> Option<nalgebra::DVector<f64>> {
    let j = robot.jacobian(q).ok()?;
    if j.ncols() <= 6 {
        return None;
    }
    let jtj = j.transpose() * &j;
    let eig = nalgebra::SymmetricEigen::new(jtj);
    let (i, _) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    let mut n: nalgebra::DVector<f64> = eig.eigenvectors.column(i).into_owned();
    let reference = match prev {
        Some(p) => n.dot(p),
        None => n.iter().copied().find(|v| v.abs() > 1e-9).unwrap_or(1.0),
    };
    if reference < 0.0 {
        n = -n;
    }
    let norm = n.norm();
    (norm > 1e-12 && norm.is_finite()).then(|| n / norm)
}

/// An IK solution with a checked approach, waiting for its transit.
struct Ready {
    /// The grasp pose reached.
    reached: Iso,
    /// Transit end (the exit's last state, when `exit > 0`), …, pre-grasp, …, grasp.
    approach: Vec<Vec<f64>>,
    /// The approach's length (metres).
    distance: f64,
    /// How many exit states out of the transit margin precede the pre-grasp configuration.
    exit: usize,
}

/// Why a grasp target got no trajectory.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GraspFailure {
    /// No collision-free IK solution of the grasp pose.
    #[error("no collision-free ik solution for the grasp pose")]
    NoIk,
    /// Every IK solution's straight approach is blocked or leaves the tolerance.
    #[error("no ik solution has a free straight approach ({0})")]
    Approach(String),
    /// The transit planner found no path to any pre-grasp configuration.
    #[error("no path to a pre-grasp configuration: {0}")]
    NoPath(String),
    /// The deadline passed.
    #[error("deadline of {0:?} passed")]
    Deadline(Duration),
    /// The planner's own output failed its check (a bug); nothing was returned.
    #[error("{0}")]
    Internal(String),
}

impl GraspFailure {
    /// A short machine-readable name: `no_ik`, `approach_blocked`, `no_path`, `deadline`,
    /// `internal_error`.
    pub fn code(&self) -> &'static str {
        match self {
            GraspFailure::NoIk => "no_ik",
            GraspFailure::Approach(_) => "approach_blocked",
            GraspFailure::NoPath(_) => "no_path",
            GraspFailure::Deadline(_) => "deadline",
            GraspFailure::Internal(_) => "internal_error",
        }
    }

    /// Whether the target was reachable (IK and approach found) but the planner found no path:
    /// the failures the planner's failure rate counts.
    pub fn is_planner_failure(&self) -> bool {
        matches!(
            self,
            GraspFailure::NoPath(_) | GraspFailure::Deadline(_) | GraspFailure::Internal(_)
        )
    }
}

/// Time and work spent on one target.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GraspStats {
    /// IK of the grasp pose.
    pub ik_time: Duration,
    /// IK walk, simplification and checks of the approach.
    pub approach_time: Duration,
    /// RRT-Connect.
    pub rrt_time: Duration,
    /// Shortcutting.
    pub shortcut_time: Duration,
    /// Time parameterization.
    pub timing_time: Duration,
    /// Everything.
    pub total_time: Duration,
    /// Collision-free IK solutions of the grasp pose found.
    pub ik_solutions: usize,
    /// The first IK search found no collision-free solution and the wider one
    /// ([`GraspOptions::ik_retry_attempts`], up to `ik.max_solutions` distinct solutions) ran
    /// (it does not start after the deadline).
    pub ik_retried: bool,
    /// IK solutions tried (approach and transit) until one succeeded.
    pub solutions_tried: usize,
    /// States collision-checked by the approach, RRT and shortcut (IK's own checks excluded).
    pub collision_checks: usize,
    /// Of which by the approach (all IK solutions tried).
    pub approach_checks: usize,
    /// Of which by RRT-Connect.
    pub rrt_checks: usize,
    /// Of which by shortcutting and the final re-validation of the transit.
    pub shortcut_checks: usize,
    /// RRT samples drawn.
    pub rrt_iterations: usize,
    /// Joint-space length of the path before shortcutting (radians).
    pub length_before: f64,
    /// Joint-space length after shortcutting.
    pub length_after: f64,
    /// An approach tried ended inside the transit margin and got a straight exit out of it (the
    /// hand moved on, else [`crate::escape::exit_margin`]'s sampled one).
    pub margin_exit: bool,
    /// An approach found (for some IK solution tried) was walked with the arm's self-motion (the
    /// plain walk back was blocked sooner; [`GraspPlanner::approach_path`]).
    pub approach_drift: bool,
    /// An approach found was walked back with the hand held beside the line
    /// ([`APPROACH_SIDESTEP`]; the plain walk was blocked sooner).
    pub approach_sidestep: bool,
    /// Transit searches run (each towards one goal or several at once).
    pub searches: usize,
    /// The last transit search ran out of samples or time.
    pub rrt_exhausted: bool,
}

/// A planned grasp.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspPlan {
    /// The grasp pose reached (root frame): the goal pose, or one within its tolerances.
    pub target: Iso,
    /// Length of the approach into it (metres): the desired distance, or less when that was
    /// blocked (never below the minimum).
    pub approach_distance: f64,
    /// The pre-grasp configuration (where the straight approach starts). When it is inside the
    /// transit margin (near the object), the transit ends at an exit out of it — one state, or
    /// a few found by [`crate::escape::exit_search`] — just before it, and the motions from there
    /// are checked with the approach's margin ([`GraspStats::margin_exit`]).
    pub pregrasp: Vec<f64>,
    /// Waypoints: start, transit, (exit states,) pre-grasp, approach, grasp.
    pub path: Vec<Vec<f64>>,
    /// Index in `path` of the pre-grasp configuration.
    pub pregrasp_index: usize,
    /// The timed trajectory along `path`.
    pub trajectory: Trajectory,
}

/// What happened for one target.
#[derive(Clone, Debug)]
pub struct GraspAttempt {
    /// The plan, or why there is none.
    pub result: Result<GraspPlan, GraspFailure>,
    /// Work and time.
    pub stats: GraspStats,
}

/// Errors that stop grasp planning before any target is tried.
#[derive(Debug, thiserror::Error)]
pub enum GraspPlannerError {
    /// Bad input: the start configuration, the environment or an option.
    #[error(transparent)]
    Input(#[from] RobotError),
    /// An option is out of range.
    #[error("{field}: {message}")]
    Options {
        /// The field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The start configuration collides (with the transit margin).
    #[error("the start configuration is in collision (or within {margin} m of an obstacle)")]
    StartInCollision {
        /// The transit margin.
        margin: f64,
    },
}

/// Cartesian resolution (metres) of the self-collision re-check of every returned path.
pub const SELF_RESOLUTION: f64 = 0.001;

/// Plans grasps in one scene from one start configuration. Build once per scene, then call
/// [`GraspPlanner::plan`] per target; it is `Sync`, so targets can be planned in parallel.
#[derive(Debug)]
pub struct GraspPlanner {
    robot: Arc<Robot>,
    transit: CollisionWorld,
    approach: CollisionWorld,
    /// The robot alone: the self-collision re-check.
    alone: CollisionWorld,
    /// The environment, for [`GraspPlanner::drift_world`].
    env: Environment,
    /// Built when first needed: see [`GraspPlanner::drift_world`].
    drift: std::sync::OnceLock<Option<CollisionWorld>>,
    /// Built when first needed: see [`GraspPlanner::goal_object_world`].
    goal_object: std::sync::OnceLock<Option<CollisionWorld>>,
    start: Vec<f64>,
    opts: GraspOptions,
}

impl GraspPlanner {
    /// Prepares the two collision worlds of `env` and checks the start configuration.
    pub fn new(
        robot: Arc<Robot>,
        env: &Environment,
        start: &[f64],
        opts: GraspOptions,
    ) -> Result<Self, GraspPlannerError> {
        robot.validate("start", start)?;
        for (field, v) in [
            ("pregrasp_distance", opts.pregrasp_distance),
            ("approach_step", opts.approach_step),
            ("approach_tolerance", opts.approach_tolerance),
            ("approach_angle_tolerance", opts.approach_angle_tolerance),
            ("approach_resolution", opts.approach_resolution),
            ("grasped_margin", opts.grasped_margin),
            ("plan.resolution", opts.plan.resolution),
            ("plan.step", opts.plan.step),
            ("plan.local_radius", opts.plan.local_radius),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(GraspPlannerError::Options {
                    field: field.into(),
                    message: format!("must be positive and finite, got {v}"),
                });
            }
        }
        if opts.plan.local_radius > std::f64::consts::TAU {
            return Err(GraspPlannerError::Options {
                field: "plan.local_radius".into(),
                message: format!("must be at most 2π, got {}", opts.plan.local_radius),
            });
        }
        if !(0.0..1.0).contains(&opts.plan.local_fraction) {
            return Err(GraspPlannerError::Options {
                field: "plan.local_fraction".into(),
                message: format!("must be in [0, 1), got {}", opts.plan.local_fraction),
            });
        }
        let all = |_: &str| true;
        let transit =
            CollisionWorld::with_margin(robot.clone(), env, opts.plan.resolution / 2.0, all)?;
        let margin = opts.approach_resolution / 2.0;
        let approach = if opts.grasped_prefixes.is_empty() {
            CollisionWorld::with_margin(robot.clone(), env, margin, all)?
        } else {
            if opts.grasped_margin > margin {
                return Err(GraspPlannerError::Options {
                    field: "grasped_margin".into(),
                    message: format!(
                        "must be at most approach_resolution / 2 = {margin}, got {}",
                        opts.grasped_margin
                    ),
                });
            }
            let grasped = |name: &str| opts.grasped_prefixes.iter().any(|p| name.starts_with(p));
            CollisionWorld::with_close_margin(
                robot.clone(),
                env,
                margin,
                grasped,
                opts.grasped_margin,
            )?
        };
        if !transit.is_valid(start)? {
            return Err(GraspPlannerError::StartInCollision {
                margin: opts.plan.resolution / 2.0,
            });
        }
        let alone = CollisionWorld::new(robot.clone(), &Environment::default())?;
        Ok(GraspPlanner {
            robot,
            transit,
            approach,
            alone,
            env: env.clone(),
            drift: std::sync::OnceLock::new(),
            goal_object: std::sync::OnceLock::new(),
            start: start.to_vec(),
            opts,
        })
    }

    /// Whether every segment of `path` is free of self-collision at [`SELF_RESOLUTION`], and the
    /// states checked.
    ///
    /// # Performance
    /// About a microsecond per state; a planned HIRO transit has several hundred states at 1 mm.
    pub fn self_collision_free(&self, path: &[Vec<f64>]) -> (bool, usize) {
        let mut s = self.alone.scratch();
        let mut checks = 0;
        for w in path.windows(2) {
            let m = self
                .alone
                .check_motion_unchecked(&w[0], &w[1], SELF_RESOLUTION, &mut s);
            checks += m.states_checked;
            if !m.valid {
                return (false, checks);
            }
        }
        (true, checks)
    }

    /// The world the transit is checked in (obstacles grown by half the transit resolution).
    pub fn transit_world(&self) -> &CollisionWorld {
        &self.transit
    }

    /// The world the approach and the grasp are checked in.
    pub fn approach_world(&self) -> &CollisionWorld {
        &self.approach
    }

    /// Plans a trajectory from the start to `target` (the grasp frame's pose, root frame). `seed`
    /// drives IK restarts, RRT sampling and shortcutting; the same seed gives the same result.
    pub fn plan(&self, target: &Iso, seed: u64) -> Result<GraspAttempt, GraspPlannerError> {
        self.plan_within(target, seed, self.opts.plan.timeout)
    }

    /// The goal of a bare target: that pose exactly, approached along its +z by
    /// [`GraspOptions::pregrasp_distance`].
    pub fn exact_goal(&self, target: &Iso) -> GraspGoal {
        GraspGoal {
            pose: *target,
            tolerance: GoalTolerance::default(),
            approach: Approach::straight(self.opts.pregrasp_distance),
        }
    }

    /// [`GraspPlanner::plan`] with its own time budget instead of `plan.timeout` (a caller that
    /// has already spent part of a request's deadline).
    pub fn plan_within(
        &self,
        target: &Iso,
        seed: u64,
        timeout: Duration,
    ) -> Result<GraspAttempt, GraspPlannerError> {
        self.plan_goal_within(&self.exact_goal(target), seed, timeout)
    }

    /// Plans a trajectory to `goal`: its pose, or (when no IK solution of that pose has a free
    /// approach and transit) one of up to [`GraspOptions::tolerance_samples`] poses drawn within
    /// its tolerances; the approach along its direction by its desired distance, shortened in
    /// approach steps down to its minimum when blocked. The wider IK search
    /// ([`GraspOptions::ik_retry_attempts`]) runs on the goal pose when no pose had a
    /// collision-free IK solution.
    pub fn plan_goal_within(
        &self,
        goal: &GraspGoal,
        seed: u64,
        timeout: Duration,
    ) -> Result<GraspAttempt, GraspPlannerError> {
        let target = &goal.pose;
        goal.tolerance
            .validate("goal_tolerance")
            .map_err(|(field, message)| GraspPlannerError::Options { field, message })?;
        // (The caller's limits: a request's approach is checked against MAX_APPROACH_DISTANCE by
        // whoever takes it in; options may ask for more.)
        let approach = goal
            .approach
            .validated("approach", f64::INFINITY)
            .map_err(|(field, message)| GraspPlannerError::Options { field, message })?;
        let p = target.translation.vector;
        let r = target.rotation.coords;
        for (i, v) in p.iter().enumerate() {
            robot::math::check_finite(&format!("target.position[{i}]"), *v)?;
        }
        for (i, v) in r.iter().enumerate() {
            robot::math::check_finite(&format!("target.orientation[{i}]"), *v)?;
        }
        let t0 = Instant::now();
        let deadline = timeout;
        let mut stats = GraspStats::default();
        let result = self.plan_goal(goal, &approach, seed, t0, timeout, &mut stats);
        stats.total_time = t0.elapsed();
        // A search cut short by the deadline says so, whichever stage it was in.
        let result = match result {
            Err(GraspFailure::NoIk | GraspFailure::Approach(_) | GraspFailure::NoPath(_))
                if stats.total_time >= deadline =>
            {
                Err(GraspFailure::Deadline(deadline))
            }
            r => r,
        };
        Ok(GraspAttempt { result, stats })
    }

    /// The goal pose, then poses within the tolerances (narrow IK each), then the wider IK
    /// search on the goal pose if no pose had a collision-free IK solution. The failure
    /// reported is the first that got past IK, else `no_ik`.
    fn plan_goal(
        &self,
        goal: &GraspGoal,
        approach: &Approach,
        seed: u64,
        t0: Instant,
        timeout: Duration,
        stats: &mut GraspStats,
    ) -> Result<GraspPlan, GraspFailure> {
        let targets = goal.tolerance.samples(
            &goal.pose,
            self.opts.tolerance_samples,
            seed.wrapping_add(0x7f4a_7c15),
        );
        if targets.len() == 1 {
            return self.plan_inner(&goal.pose, approach, None, seed, t0, timeout, true, stats);
        }
        let bounds = Some(robot::ik::IkBounds {
            position: goal.tolerance.position,
            orientation: goal.tolerance.orientation,
        });
        let mut failure: Option<GraspFailure> = None;
        for (i, target) in targets.iter().enumerate() {
            if i > 0 && t0.elapsed() >= timeout {
                return Err(GraspFailure::Deadline(timeout));
            }
            // The goal pose with its bounds (IK may end anywhere within them); the poses drawn
            // within them exactly (they spread the IK over the tolerances).
            let b = if i == 0 { bounds } else { None };
            match self.plan_inner(target, approach, b, seed, t0, timeout, false, stats) {
                Ok(p) => return Ok(p),
                Err(f @ (GraspFailure::Internal(_) | GraspFailure::Deadline(_))) => return Err(f),
                Err(GraspFailure::NoIk) => {}
                Err(f) => {
                    failure.get_or_insert(f);
                }
            }
        }
        if let Some(f) = failure {
            return Err(f);
        }
        if self.opts.ik_retry_attempts == 0 || t0.elapsed() >= timeout {
            return Err(GraspFailure::NoIk);
        }
        self.plan_inner(&goal.pose, approach, bounds, seed, t0, timeout, true, stats)
    }

    /// One target pose: IK (with `wider`, the wider search when the narrow one finds nothing),
    /// then per solution the approach, the transit and the timing.
    #[allow(clippy::too_many_arguments)]
    fn plan_inner(
        &self,
        target: &Iso,
        approach_spec: &Approach,
        bounds: Option<robot::ik::IkBounds>,
        seed: u64,
        t0: Instant,
        timeout: Duration,
        wider: bool,
        stats: &mut GraspStats,
    ) -> Result<GraspPlan, GraspFailure> {
        let robot = &*self.robot;
        let opts = &self.opts;
        let ik = IkOptions {
            seed,
            deadline: Some(t0 + timeout),
            bounds,
            ..opts.ik.clone()
        };
        let dist = |q: &[f64]| -> f64 {
            q.iter()
                .zip(&self.start)
                .map(|(a, b)| (a - b) * (a - b))
                .sum()
        };
        // Lazily: the first solution (IK started from the start configuration, so it tends to be
        // near it) is usually enough; more are computed only when it fails.
        let first = IkOptions {
            max_solutions: 1,
            initial: Some(self.start.clone()),
            ..ik.clone()
        };
        let mut solutions = solve(robot, target, &first, Some(&self.approach))
            .map_err(|e| GraspFailure::Internal(e.to_string()))?;
        // Nothing from the narrow search: a wider one (random restarts only, its own seed), whose
        // distinct solutions, nearest to the start first, are all there is to try.
        let mut expanded = false;
        if solutions.is_empty() && wider && opts.ik_retry_attempts > 0 && t0.elapsed() < timeout {
            let wider = IkOptions {
                attempts: opts.ik_retry_attempts,
                initial: None,
                seed: seed.wrapping_add(0x9e37_79b9),
                ..ik.clone()
            };
            solutions = solve(robot, target, &wider, Some(&self.approach))
                .map_err(|e| GraspFailure::Internal(e.to_string()))?;
            solutions.sort_by(|a, b| dist(&a.joints).total_cmp(&dist(&b.joints)));
            stats.ik_retried = true;
            expanded = true;
        }
        stats.ik_time = t0.elapsed();
        stats.ik_solutions += solutions.len();
        if solutions.is_empty() {
            return Err(GraspFailure::NoIk);
        }
        let mut last_failure = GraspFailure::NoIk;
        let mut ready: Vec<Ready> = Vec::new();
        let ready_of = |q: &[f64], stats: &mut GraspStats| {
            self.ready(q, bounds, target, approach_spec, t0, timeout, stats)
        };
        let mut k = 0;
        // The first solution with a free approach, and a transit search towards it bounded to a
        // quarter of the iterations while other solutions may follow.
        while k < solutions.len() && ready.is_empty() {
            k += 1;
            stats.solutions_tried = k;
            match ready_of(&solutions[k - 1].joints, stats)? {
                Ok(r) => ready.push(r),
                Err(f) => last_failure = f,
            }
        }
        let more = k < solutions.len() || (!expanded && opts.ik.max_solutions > 1);
        let mut searched = false;
        if !ready.is_empty() {
            let budget = if more {
                (opts.plan.max_iterations / 4).max(1)
            } else {
                opts.plan.max_iterations
            };
            match self.search(&mut ready, budget, seed, t0, timeout, stats)? {
                Ok(plan) => return Ok(plan),
                Err(f) => last_failure = f,
            }
            searched = !more;
        }
        if !more {
            // Nothing else to try (a goal whose joined path failed its re-check was dropped).
            if searched || ready.is_empty() {
                return Err(last_failure);
            }
        }
        if !expanded && opts.ik.max_solutions > 1 {
            // The other distinct solutions, nearest to the start first.
            let ti = Instant::now();
            let mut more = solve(robot, target, &ik, Some(&self.approach))
                .map_err(|e| GraspFailure::Internal(e.to_string()))?;
            more.retain(|m| {
                solutions.iter().all(|s| {
                    m.joints
                        .iter()
                        .zip(&s.joints)
                        .any(|(a, b)| (a - b).abs() > opts.ik.distinct_threshold)
                })
            });
            more.sort_by(|a, b| dist(&a.joints).total_cmp(&dist(&b.joints)));
            more.truncate(opts.ik.max_solutions - solutions.len());
            stats.ik_time += ti.elapsed();
            stats.ik_solutions += more.len();
            solutions.extend(more);
        }
        // Every other solution's approach; then one search grows towards all of them at once
        // (the first one's too), so that a pre-grasp in a narrow passage does not hold the
        // others back.
        let before = ready.len();
        while k < solutions.len() {
            k += 1;
            stats.solutions_tried = k;
            match ready_of(&solutions[k - 1].joints, stats)? {
                Ok(r) => ready.push(r),
                Err(f) => last_failure = f,
            }
        }
        if searched && ready.len() == before {
            return Err(last_failure);
        }
        while !ready.is_empty() {
            match self.search(
                &mut ready,
                opts.plan.max_iterations,
                seed,
                t0,
                timeout,
                stats,
            )? {
                Ok(plan) => return Ok(plan),
                Err(f @ GraspFailure::NoPath(_)) if stats.rrt_exhausted => {
                    return Err(f);
                }
                Err(f) => last_failure = f,
            }
        }
        Err(last_failure)
    }

    /// IK solution `joints`' approach into the grasp pose (the pose it reaches, with `bounds`),
    /// ready for its transit; or why not (the outer error is a bug or the deadline).
    #[allow(clippy::too_many_arguments)]
    fn ready(
        &self,
        joints: &[f64],
        bounds: Option<robot::ik::IkBounds>,
        target: &Iso,
        approach_spec: &Approach,
        t0: Instant,
        timeout: Duration,
        stats: &mut GraspStats,
    ) -> Result<Result<Ready, GraspFailure>, GraspFailure> {
        if t0.elapsed() >= timeout {
            return Err(GraspFailure::Deadline(timeout));
        }
        let ta = Instant::now();
        // With bounds, IK ends anywhere within them: the approach goes into the pose reached.
        let reached = if bounds.is_some() {
            self.robot.grasp_pose_unchecked(joints)
        } else {
            *target
        };
        let approach = self.approach_path(&reached, joints, approach_spec, t0 + timeout, stats);
        stats.approach_time += ta.elapsed();
        Ok(match approach {
            Ok((approach, distance, exit)) => Ok(Ready {
                reached,
                approach,
                distance,
                exit,
            }),
            Err(reason) => Err(GraspFailure::Approach(reason)),
        })
    }

    /// One transit search from the start towards every goal in `ready` at once (at most
    /// `max_iterations` samples, until the deadline); the goal it reaches is taken out of
    /// `ready` and finished. `stats.rrt_exhausted` tells whether a failed search ran out of
    /// samples or time (rather than finding a path that failed its re-check).
    #[allow(clippy::too_many_arguments)]
    fn search(
        &self,
        ready: &mut Vec<Ready>,
        max_iterations: usize,
        seed: u64,
        t0: Instant,
        timeout: Duration,
        stats: &mut GraspStats,
    ) -> Result<Result<GraspPlan, GraspFailure>, GraspFailure> {
        if t0.elapsed() >= timeout {
            return Err(GraspFailure::Deadline(timeout));
        }
        // The transit ends at each approach's first configuration (the exit out of the margin
        // when there is one; the pre-grasp configuration follows it).
        let ends: Vec<Vec<f64>> = ready.iter().map(|r| r.approach[0].clone()).collect();
        // Each with a lift of the hand above it, a branch of the goal tree out of the clutter.
        let chains: Vec<Vec<Vec<f64>>> = ends.iter().map(|e| self.lift(e, stats)).collect();
        let searches = stats.searches as u64;
        stats.searches += 1;
        let plan_opts = PlanOptions {
            seed: seed.wrapping_add(searches),
            timeout: timeout.saturating_sub(t0.elapsed()),
            max_iterations,
            ..self.opts.plan.clone()
        };
        let tr = Instant::now();
        let planned = rrt_connect_any(&self.transit, &self.start, &chains, &plan_opts);
        stats.rrt_time += tr.elapsed();
        let planned = match planned {
            Ok(p) => p,
            Err(e) => {
                if let PlanError::NoPath { iterations, .. } = &e {
                    stats.rrt_iterations += iterations;
                }
                stats.rrt_exhausted = true;
                return Ok(Err(GraspFailure::NoPath(e.to_string())));
            }
        };
        stats.rrt_exhausted = false;
        stats.rrt_iterations += planned.stats.iterations;
        stats.collision_checks += planned.stats.collision_checks;
        stats.rrt_checks += planned.stats.collision_checks;
        // The goal the path reached.
        let end = planned.path.last().cloned().unwrap_or_default();
        let Some(i) = ends.iter().position(|e| *e == end) else {
            return Err(GraspFailure::Internal(
                "the transit search ended at no goal".into(),
            ));
        };
        let r = ready.remove(i);
        self.finish_transit(planned, r, seed.wrapping_add(searches), stats)
    }

    /// A transit path found to `r`'s first configuration, shortcut, joined with `r`'s approach,
    /// re-checked for self-collision and timed: the plan, or why this goal failed (the outer
    /// error is a bug).
    fn finish_transit(
        &self,
        planned: Planned,
        r: Ready,
        seed: u64,
        stats: &mut GraspStats,
    ) -> Result<Result<GraspPlan, GraspFailure>, GraspFailure> {
        let opts = &self.opts;
        let ts = Instant::now();
        let short = shortcut(
            &self.transit,
            &planned.path,
            opts.shortcut_iterations,
            opts.plan.resolution,
            seed,
        );
        stats.shortcut_time = ts.elapsed();
        let Some(short) = short else {
            // Cannot happen for a valid input path; never return an unchecked path.
            return Ok(Err(GraspFailure::NoPath(
                "shortcut re-validation failed".into(),
            )));
        };
        stats.collision_checks += short.collision_checks;
        stats.shortcut_checks += short.collision_checks;
        let approach_len = length(&r.approach);
        stats.length_before = length(&planned.path) + approach_len;
        stats.length_after = length(&short.path) + approach_len;
        let pregrasp_index = short.path.len() - 1 + r.exit;
        let pregrasp = r.approach[r.exit].clone();
        let mut path = short.path;
        path.extend(r.approach.into_iter().skip(1));
        let (free, checks) = self.self_collision_free(&path);
        stats.collision_checks += checks;
        if !free {
            return Ok(Err(GraspFailure::NoPath(format!(
                "the path grazes the robot itself between checked states (re-check at {} mm)",
                SELF_RESOLUTION * 1e3
            ))));
        }
        let tt = Instant::now();
        let trajectory = time_parameterize(&self.robot, &path, &opts.timing)
            .map_err(|e| GraspFailure::Internal(e.to_string()))?;
        stats.timing_time = tt.elapsed();
        Ok(Ok(GraspPlan {
            target: r.reached,
            approach_distance: r.distance,
            pregrasp,
            path,
            pregrasp_index,
            trajectory,
        }))
    }

    /// The start configuration.
    pub fn start(&self) -> &[f64] {
        &self.start
    }

    /// The options.
    pub fn options(&self) -> &GraspOptions {
        &self.opts
    }

    /// A checked straight approach to `target` from an IK solution found first from `near` (a
    /// stored trajectory's final configuration, so the arm stays on its branch), for re-aiming a
    /// stored trajectory at a slightly different grasp pose. Returns the approach (from its first
    /// state outside the transit margin: the pre-grasp configuration, or an exit out of the
    /// margin before it) and the states checked; the IK is collision-checked in the approach
    /// world, the approach as in [`GraspPlanner::plan`].
    pub fn approach_near(
        &self,
        target: &Iso,
        approach: &Approach,
        near: &[f64],
        seed: u64,
        deadline: Instant,
    ) -> Result<(Vec<Vec<f64>>, usize, f64), GraspFailure> {
        let approach = approach
            .validated("approach", f64::INFINITY)
            .map_err(|(f, m)| GraspFailure::Internal(format!("{f}: {m}")))?;
        self.robot
            .validate("near", near)
            .map_err(|e| GraspFailure::Internal(e.to_string()))?;
        let ik = IkOptions {
            max_solutions: 1,
            attempts: 4,
            seed,
            initial: Some(near.to_vec()),
            deadline: Some(deadline),
            ..self.opts.ik.clone()
        };
        let sol = solve(&self.robot, target, &ik, Some(&self.approach))
            .map_err(|e| GraspFailure::Internal(e.to_string()))?
            .into_iter()
            .next()
            .ok_or(GraspFailure::NoIk)?;
        let mut stats = GraspStats::default();
        let (path, distance, _) = self
            .approach_path(target, &sol.joints, &approach, deadline, &mut stats)
            .map_err(GraspFailure::Approach)?;
        let (free, checks) = self.self_collision_free(&path);
        if !free {
            return Err(GraspFailure::Approach(
                "the approach grazes the robot itself between checked states".into(),
            ));
        }
        Ok((path, stats.collision_checks + checks, distance))
    }

    /// A checked transit path from `a` to `b` (both must be free in the transit world): the
    /// straight segment if it is free, else RRT-Connect and shortcutting, within `deadline`.
    /// Returns the path (both ends included) and the states checked.
    pub fn connect(
        &self,
        a: &[f64],
        b: &[f64],
        seed: u64,
        deadline: Instant,
    ) -> Result<(Vec<Vec<f64>>, usize), GraspFailure> {
        let now = Instant::now();
        if now >= deadline {
            return Err(GraspFailure::Deadline(Duration::ZERO));
        }
        let opts = PlanOptions {
            seed,
            timeout: deadline - now,
            ..self.opts.plan.clone()
        };
        let planned = rrt_connect(&self.transit, a, b, &opts).map_err(|e| match e {
            PlanError::Input(e) => GraspFailure::Internal(e.to_string()),
            e => GraspFailure::NoPath(e.to_string()),
        })?;
        let mut checks = planned.stats.collision_checks;
        let path = if planned.path.len() == 2 {
            planned.path
        } else {
            let short = shortcut(
                &self.transit,
                &planned.path,
                self.opts.shortcut_iterations,
                self.opts.plan.resolution,
                seed,
            )
            .ok_or_else(|| GraspFailure::NoPath("shortcut re-validation failed".into()))?;
            checks += short.collision_checks;
            short.path
        };
        let (free, self_checks) = self.self_collision_free(&path);
        if !free {
            return Err(GraspFailure::NoPath(
                "the connection grazes the robot itself between checked states".into(),
            ));
        }
        Ok((path, checks + self_checks))
    }

    /// The approach from the pre-grasp configuration to `grasp` (both included), checked, and its
    /// length: the hand moves along `approach.direction` (grasp frame) into `target`, by the
    /// desired distance or, when that is blocked, by the longest whole number of approach steps
    /// down to the minimum that is free; with the number of exit states out of the transit
    /// margin that precede the pre-grasp configuration (see [`crate::escape::exit_margin`] and
    /// [`crate::escape::exit_search`]).
    ///
    /// With a minimum shorter than the desired distance, a walk blocked before the whole
    /// distance (by a collision or by IK losing the line) is walked again using the arm's
    /// redundancy: each step drifts along the self-motion of the previous configuration (the
    /// Jacobian's null space, which leaves the hand where it is), both ways at
    /// [`APPROACH_DRIFTS`]; the one free for longest, if longer than the plain walk, has its
    /// lengths tried first; so has, next, the walk with the hand stepped [`APPROACH_SIDESTEP`]
    /// aside at the grasp and held beside the line (four directions across it; kept only as far
    /// as no state, and no motion of the path returned from it, comes nearer the goal object than
    /// the grasp configuration: [`GraspPlanner::sidestep_clear`]); then the plain walk's. A
    /// drifting walk keeps the robot
    /// [`DRIFT_MARGIN`] from the obstacles other than the goal object along every returned
    /// motion, exits included ([`GraspPlanner::drift_world`]). Otherwise (a fixed approach, or a
    /// plain walk free all the way), with [`GraspOptions::drift_when_blocked`], the drifting
    /// walks are tried when every length of the plain one fails, each from the longest length it
    /// keeps free, at lengths whose pre-grasp is outside the transit margin.
    fn approach_path(
        &self,
        target: &Iso,
        grasp: &[f64],
        approach: &Approach,
        deadline: Instant,
        stats: &mut GraspStats,
    ) -> Result<(Vec<Vec<f64>>, f64, usize), String> {
        let d = approach.desired_distance;
        let steps = (d / self.opts.approach_step).ceil().max(1.0) as usize;
        let back = -approach.direction;
        let along =
            |k: usize| -> Iso { target * Translation3::from(back * (d * k as f64 / steps as f64)) };
        let length = |n: usize| d * n as f64 / steps as f64;
        // The fewest steps the approach may be cut to (at least the minimum distance).
        let min_steps = ((approach.min_distance / d * steps as f64) - 1e-9)
            .ceil()
            .clamp(1.0, steps as f64) as usize;
        let (plain, mut failure) = self.walk_back(grasp, steps, &along, None)?;
        let mut plain_walked = plain.len() - 1;
        // With a shorter minimum: how far out from the grasp the step-by-step chain is free, so
        // that blocked lengths are not simplified and checked one by one. (Conservative: a
        // simplified path past the chain's first colliding step is not tried even where its
        // joint interpolation would have been free.)
        if min_steps < plain_walked
            && let Some((k, why)) = self.first_collision(&plain, stats)
        {
            plain_walked = k;
            failure = Some(format!(
                "the approach collides {:.3} m back ({why})",
                length(k)
            ));
        }
        // A drifting walk: the chain and how many of its steps are free in the approach world
        // and in the drift world (`None` when IK fails outright).
        let drifted = |drift: f64, stats: &mut GraspStats| -> Option<(Vec<Vec<f64>>, usize)> {
            let (c, _) = self.walk_back(grasp, steps, &along, Some(drift)).ok()?;
            let free = self.free_motions(&c, stats);
            let free = free.min(self.drift_clear(&c[..=free], stats));
            Some((c, free))
        };
        // Side-stepping walks: the same line, the hand held APPROACH_SIDESTEP off it on either
        // side (a finger sliding along the goal object a fraction of a millimetre from it).
        // (Only with a goal object to keep the walk from, and a line tolerance wider than the
        // step aside.)
        let sides: Vec<Vector3<f64>> = if self.goal_object_world().is_none()
            || self.opts.approach_tolerance <= APPROACH_SIDESTEP
        {
            Vec::new()
        } else {
            let b = back.normalize();
            let other = if b.x.abs() < 0.9 {
                Vector3::x()
            } else {
                Vector3::y()
            };
            let e1 = b.cross(&other).normalize();
            let e2 = b.cross(&e1);
            vec![e1, -e1, e2, -e2]
        };
        // The chain is `[grasp, beside, step 1, …]`: the hand first steps aside at the grasp,
        // then walks back beside the line (one configuration more than a plain walk's).
        let sidestepped = |u: &Vector3<f64>, stats: &mut GraspStats| {
            let shifted = |k: usize| -> Iso {
                target
                    * Translation3::from(
                        back * (d * k as f64 / steps as f64) + u * APPROACH_SIDESTEP,
                    )
            };
            let beside = solve(
                &self.robot,
                &shifted(0),
                &self.step_ik(grasp.to_vec()),
                None,
            )
            .ok()?
            .into_iter()
            .next()?;
            // One branch, as along the walk.
            if joint_jump(&beside.joints, grasp) > MAX_APPROACH_JUMP {
                return None;
            }
            let (c, _) = self.walk_back(&beside.joints, steps, &shifted, None).ok()?;
            let mut chain = vec![grasp.to_vec()];
            chain.extend(c);
            let free = self.free_motions(&chain, stats);
            let free = free.min(self.sidestep_clear(&chain[..=free], stats));
            Some((chain, free.saturating_sub(1)))
        };
        let drifts: Vec<f64> = if self.robot.dof() > 6 {
            APPROACH_DRIFTS.iter().flat_map(|a| [*a, -*a]).collect()
        } else {
            Vec::new()
        };
        // The walks to try, in this order: when the plain walk is blocked before a shortened
        // approach's desired distance, the drifting walk free for longest and the side-stepping
        // walk free for longest (each only if longer free than the plain walk); then the plain
        // one.
        // (chain, steps free, drifted, configurations before the first step's: 0, or 1 for a
        // side-stepping walk)
        let mut walks: Vec<(Vec<Vec<f64>>, usize, bool, usize)> = Vec::new();
        let blocked_short = min_steps < steps && plain_walked < steps;
        if blocked_short {
            let best = longest_walk(drifts.len(), plain_walked, steps, deadline, |i| {
                drifted(drifts[i], stats)
            });
            walks.extend(best.map(|(c, free)| (c, free, true, 0)));
            let best = longest_walk(sides.len(), plain_walked, steps, deadline, |i| {
                sidestepped(&sides[i], stats)
            });
            walks.extend(best.map(|(c, free)| (c, free, false, 1)));
        }
        walks.push((plain, plain_walked, false, 0));
        let failure = failure.unwrap_or_default();
        let mut searches = EXIT_SEARCHES_PER_APPROACH;
        let mut tried: Vec<(usize, String)> = Vec::new();
        for (chain, walked, drift, lead) in &walks {
            let extra = if *drift { self.drift_world() } else { None };
            if *drift && extra.is_none() {
                continue;
            }
            for n in (min_steps..=*walked).rev() {
                if Instant::now() >= deadline {
                    return Err("the deadline passed while shortening the approach".into());
                }
                match self.approach_prefix(
                    &chain[..=n + lead],
                    &along(n),
                    target,
                    deadline,
                    extra,
                    &mut searches,
                    stats,
                ) {
                    // A side-stepping walk's returned motions (simplified, exits included)
                    // keep its rule too.
                    Ok((path, _))
                        if *lead > 0 && {
                            let back: Vec<Vec<f64>> = path.iter().rev().cloned().collect();
                            self.sidestep_clear(&back, stats) < back.len() - 1
                        } =>
                    {
                        tried.push((
                            n,
                            "the simplified approach comes nearer the goal object \
                                        than the grasp"
                                .into(),
                        ));
                    }
                    Ok((path, exit)) => {
                        stats.approach_drift |= *drift;
                        stats.approach_sidestep |= *lead > 0;
                        return Ok((path, length(n), exit));
                    }
                    Err(e) => tried.push((n, e)),
                }
            }
        }
        // Every length of the walk failed (a fixed approach, or each pre-grasp without an exit):
        // with `drift_when_blocked`, the drifting walks, each at the lengths it keeps free whose
        // pre-grasp is outside the transit margin (no exits: a dataset's generation meets many
        // blocked approaches).
        if !blocked_short
            && self.opts.drift_when_blocked
            && let Some(extra) = self.drift_world()
        {
            let mut ts = self.transit.scratch();
            for &drift in &drifts {
                if Instant::now() >= deadline {
                    break;
                }
                let Some((c, free)) = drifted(drift, stats) else {
                    continue;
                };
                for n in (min_steps..=free).rev() {
                    if Instant::now() >= deadline {
                        return Err("the deadline passed while shortening the approach".into());
                    }
                    stats.collision_checks += 1;
                    if !self.transit.is_valid_unchecked(&c[n], &mut ts) {
                        continue;
                    }
                    if let Ok((path, exit)) = self.approach_prefix(
                        &c[..=n],
                        &along(n),
                        target,
                        deadline,
                        Some(extra),
                        &mut 0,
                        stats,
                    ) {
                        stats.approach_drift = true;
                        return Ok((path, length(n), exit));
                    }
                }
            }
        }
        // What stopped the walk, and what stopped the longest and the shortest length tried.
        let mut why: Vec<String> = Vec::new();
        if !failure.is_empty() {
            why.push(failure);
        }
        let ends = match tried.as_slice() {
            [] => vec![],
            [one] => vec![one],
            [first, .., last] => vec![first, last],
        };
        why.extend(
            ends.into_iter()
                .map(|(n, e)| format!("at {:.3} m: {e}", length(*n))),
        );
        Err(why.join("; "))
    }

    /// Whether every motion along `path` is free of `world`'s environment at the approach's
    /// resolution.
    fn environment_free(
        &self,
        world: &CollisionWorld,
        path: &[Vec<f64>],
        stats: &mut GraspStats,
    ) -> bool {
        self.environment_blocked_at(world, path, stats).is_none()
    }

    /// The first motion `k` (from `path[k]` to `path[k + 1]`) that meets `world`'s environment at
    /// the approach's resolution; `None` when every one is free.
    fn environment_blocked_at(
        &self,
        world: &CollisionWorld,
        path: &[Vec<f64>],
        stats: &mut GraspStats,
    ) -> Option<usize> {
        let mut s = world.scratch();
        let r = self.opts.approach_resolution;
        first_invalid(path, stats, |a, b| {
            world.check_motion_environment_unchecked(a, b, r, &mut s)
        })
        .map(|(k, _)| k)
    }

    /// Walks back from `grasp` through the poses `along(1..=steps)`, each IK seeded with the
    /// previous configuration — moved by `drift` radians along its self-motion when given (the
    /// unit null vector of the grasp frame's Jacobian, its sign kept from step to step) — until
    /// the last step or until IK loses the line (the reason returned with the chain).
    fn walk_back(
        &self,
        grasp: &[f64],
        steps: usize,
        along: &dyn Fn(usize) -> Iso,
        drift: Option<f64>,
    ) -> Result<(Vec<Vec<f64>>, Option<String>), String> {
        let robot = &*self.robot;
        let mut chain = vec![grasp.to_vec()];
        let mut sign: Option<nalgebra::DVector<f64>> = None;
        for k in 1..=steps {
            let prev = chain[k - 1].clone();
            let mut seed = prev.clone();
            if let Some(a) = drift {
                let Some(n) = self_motion(robot, &prev, sign.as_ref()) else {
                    return Ok((chain, Some("no self-motion to drift along".into())));
                };
                for ((s, v), l) in seed.iter_mut().zip(n.iter()).zip(&robot.group().limits) {
                    *s = (*s + a * v).clamp(l.lower, l.upper);
                }
                sign = Some(n);
            }
            let Some(sol) = solve(robot, &along(k), &self.step_ik(seed), None)
                .map_err(|e| e.to_string())?
                .into_iter()
                .next()
            else {
                let back = along(0).translation.vector - along(k).translation.vector;
                return Ok((
                    chain,
                    Some(format!(
                        "ik lost the approach line {:.3} m back",
                        back.norm()
                    )),
                ));
            };
            // One branch: a small Cartesian step is a small joint step.
            let jump = joint_jump(&sol.joints, &prev);
            if jump > MAX_APPROACH_JUMP {
                return Ok((
                    chain,
                    Some(format!("ik jumps {jump:.3} rad along the approach")),
                ));
            }
            chain.push(sol.joints);
        }
        Ok((chain, None))
    }

    /// The obstacles other than the goal object grown by [`DRIFT_MARGIN`] (the goal object exact):
    /// a walk that drifts along the self-motion moves the whole arm, so the whole robot keeps more
    /// than the approach's margin from the other obstacles along it (the approach world checks
    /// the goal object). `None` if the world cannot be built (never for a valid
    /// environment: the planner's own worlds were built from it).
    fn drift_world(&self) -> Option<&CollisionWorld> {
        self.drift
            .get_or_init(|| {
                let prefixes = &self.opts.grasped_prefixes;
                CollisionWorld::with_margin(self.robot.clone(), &self.env, DRIFT_MARGIN, |name| {
                    !prefixes.iter().any(|p| name.starts_with(p))
                })
                .ok()
            })
            .as_ref()
    }

    /// The goal object alone, exact (`None` without [`GraspOptions::grasped_prefixes`], or if the
    /// world cannot be built).
    fn goal_object_world(&self) -> Option<&CollisionWorld> {
        self.goal_object
            .get_or_init(|| {
                let prefixes = &self.opts.grasped_prefixes;
                if prefixes.is_empty() {
                    return None;
                }
                let env = Environment {
                    obstacles: self
                        .env
                        .obstacles
                        .iter()
                        .filter(|o| prefixes.iter().any(|p| o.name.starts_with(p)))
                        .cloned()
                        .collect(),
                };
                CollisionWorld::new(self.robot.clone(), &env).ok()
            })
            .as_ref()
    }

    /// How many motions of a side-stepping walk's `chain` (grasp first) keep the robot at least
    /// as far from the goal object as the grasp configuration is (our model's distance, at
    /// [`SIDESTEP_SAMPLES`] states a motion): stepping aside moves the other finger towards the
    /// object, and a walk that brings any part nearer than the grasp itself is not one the
    /// grasp's clearance vouches for. 0 without a goal object.
    fn sidestep_clear(&self, chain: &[Vec<f64>], stats: &mut GraspStats) -> usize {
        let Some(w) = self.goal_object_world() else {
            return 0;
        };
        // (A failed query counts as touching; at the grasp it rejects the walk.)
        let at = |q: &[f64]| w.obstacle_distance(q).map(|d| d.distance).unwrap_or(0.0);
        let Ok(floor) = w.obstacle_distance(&chain[0]).map(|d| d.distance) else {
            return 0;
        };
        let mut q = vec![0.0; chain[0].len()];
        for (k, m) in chain.windows(2).enumerate() {
            for i in 1..=SIDESTEP_SAMPLES {
                let t = i as f64 / SIDESTEP_SAMPLES as f64;
                for (j, v) in q.iter_mut().enumerate() {
                    *v = m[0][j] + t * (m[1][j] - m[0][j]);
                }
                stats.collision_checks += 1;
                stats.approach_checks += 1;
                if at(&q) < floor {
                    return k;
                }
            }
        }
        chain.len() - 1
    }

    /// How many steps of `chain` from its start are free in [`GraspPlanner::drift_world`]
    /// (the environment only, at the approach's resolution): `chain.len() - 1` when all are.
    fn drift_clear(&self, chain: &[Vec<f64>], stats: &mut GraspStats) -> usize {
        let Some(w) = self.drift_world() else {
            return 0;
        };
        self.environment_blocked_at(w, chain, stats)
            .unwrap_or(chain.len() - 1)
    }

    /// IK of one step along an approach, seeded with `seed` (the previous step's configuration):
    /// one solution, a few more iterations than a search from afar (near a wrist singularity
    /// the strict tolerances converge slowly).
    fn step_ik(&self, seed: Vec<f64>) -> IkOptions {
        IkOptions {
            max_solutions: 1,
            attempts: 1,
            iterations: self.opts.ik.iterations.max(APPROACH_IK_ITERATIONS),
            initial: Some(seed),
            ..self.opts.ik.clone()
        }
    }

    /// How many motions of `chain` from its start are free in the approach world
    /// ([`GraspPlanner::first_collision`]): `chain.len() - 1` when all are.
    fn free_motions(&self, chain: &[Vec<f64>], stats: &mut GraspStats) -> usize {
        match self.first_collision(chain, stats) {
            Some((k, _)) => k,
            None => chain.len() - 1,
        }
    }

    /// The first step `k` of `chain` whose motion to step `k + 1` collides in the approach
    /// world, with the pairs touching there; `None` when every motion is free.
    fn first_collision(
        &self,
        chain: &[Vec<f64>],
        stats: &mut GraspStats,
    ) -> Option<(usize, String)> {
        let mut s = self.approach.scratch();
        let r = self.opts.approach_resolution;
        let (k, m) = first_invalid(chain, stats, |a, b| {
            self.approach.check_motion_unchecked(a, b, r, &mut s)
        })?;
        let t = m.invalid_at.unwrap_or(1.0);
        let q: Vec<f64> = chain[k]
            .iter()
            .zip(&chain[k + 1])
            .map(|(a, b)| a + t * (b - a))
            .collect();
        Some((k, touching(&self.approach, &q)))
    }

    /// The approach along `chain` (grasp first, one configuration per approach step — a
    /// side-stepping walk's configuration beside the grasp before them —, the last near `pre`,
    /// the pose on the requested line whose tolerance the path keeps): as few of its configurations as the line tolerance allows, pre-grasp first,
    /// every segment checked, the pre-grasp configuration checked in the transit world — inside
    /// its margin, an exit out of it goes first (returned with the path: how many states it
    /// adds before the pre-grasp configuration).
    ///
    /// With `extra` (the drift world, for a walk that drifted), every returned motion is also
    /// checked there (the environment only, at the approach's resolution). An exit searched as a
    /// tree ([`crate::escape::exit_search`]) costs milliseconds: it runs only while `searches`
    /// (the caller's budget for one approach) is above zero, and takes one from it.
    #[allow(clippy::too_many_arguments)]
    fn approach_prefix(
        &self,
        chain: &[Vec<f64>],
        pre: &Iso,
        target: &Iso,
        deadline: Instant,
        extra: Option<&CollisionWorld>,
        searches: &mut usize,
        stats: &mut GraspStats,
    ) -> Result<(Vec<Vec<f64>>, usize), String> {
        let opts = &self.opts;
        let chain: Vec<&Vec<f64>> = chain.iter().rev().collect(); // pre-grasp first
        let steps = chain.len() - 1;
        // Keep as few configurations as the line tolerance allows.
        let start_p = pre.translation.vector;
        let end_p = target.translation.vector;
        let mut kept = vec![0usize];
        let mut i = 0;
        while i < steps {
            let mut j = steps;
            while j > i + 1 && !self.follows_line(chain[i], chain[j], &start_p, &end_p, target) {
                j -= 1;
            }
            if j == i + 1 && !self.follows_line(chain[i], chain[j], &start_p, &end_p, target) {
                return Err("joint interpolation leaves the approach line".into());
            }
            kept.push(j);
            i = j;
        }
        let mut s = self.approach.scratch();
        let mut free = |path: &[Vec<f64>], stats: &mut GraspStats| {
            first_invalid(path, stats, |a, b| {
                self.approach
                    .check_motion_unchecked(a, b, opts.approach_resolution, &mut s)
            })
            .is_none()
                && extra.is_none_or(|w| self.environment_free(w, path, stats))
        };
        let mut path: Vec<Vec<f64>> = kept.iter().map(|&k| chain[k].clone()).collect();
        // The simplified path may stray up to the line tolerance between its configurations; where
        // that touches, every step of the chain (closer to the line) is tried before giving up.
        if !free(&path, stats) {
            let every: Vec<Vec<f64>> = chain.iter().map(|q| (*q).clone()).collect();
            if every.len() == path.len() || !free(&every, stats) {
                return Err("the approach collides".into());
            }
            path = every;
        }
        let mut s = self.transit.scratch();
        // The pre-grasp configuration also starts the transit, checked with the larger margin;
        // inside it (near the object, as a short approach is), a straight exit out of the margin
        // checked like the approach goes first, and the transit ends there.
        stats.collision_checks += 1;
        if !self.transit.is_valid_unchecked(&path[0], &mut s) {
            // An exit's states, from the pre-grasp's next outwards; with `extra`, free there too.
            let pre_q = path[0].clone();
            let kept = |exit: Option<Vec<Vec<f64>>>, stats: &mut GraspStats| {
                exit.filter(|e| {
                    extra.is_none_or(|w| {
                        let mut all = vec![pre_q.clone()];
                        all.extend(e.iter().cloned());
                        self.environment_free(w, &all, stats)
                    })
                })
            };
            let found = self
                .directed_exit(&path[0], pre, target, deadline, stats)
                .map(|e| vec![e]);
            let mut exit = kept(found, stats);
            if exit.is_none() {
                let (random, tried) = crate::escape::exit_margin(
                    &self.transit,
                    &self.approach,
                    &path[0],
                    opts.approach_resolution,
                    &crate::EscapeOptions::default(),
                    deadline,
                );
                stats.collision_checks += tried;
                stats.approach_checks += tried;
                exit = kept(random.map(|e| vec![e]), stats);
            }
            if exit.is_none() && *searches > 0 {
                *searches -= 1;
                // No straight exit: a short search in the approach world, out of the margin.
                let (found, tried) = crate::escape::exit_search(
                    &self.transit,
                    &self.approach,
                    &path[0],
                    opts.approach_resolution,
                    crate::EscapeOptions::default().seed,
                    deadline,
                );
                stats.collision_checks += tried;
                stats.approach_checks += tried;
                exit = kept(found, stats);
            }
            let Some(exit) = exit else {
                let near = touching(&self.transit, &path[0]);
                return Err(format!(
                    "the pre-grasp configuration is within {} m of an obstacle ({near}) and no \
                     exit out of that margin is free",
                    opts.plan.resolution / 2.0
                ));
            };
            stats.margin_exit = true;
            let n = exit.len();
            // Transit end first: the exit's states from the farthest to the pre-grasp's next.
            let mut out: Vec<Vec<f64>> = exit.into_iter().rev().collect();
            out.extend(path);
            return Ok((out, n));
        }
        Ok((path, 0))
    }

    /// `[q, l1, l2, …]`: the hand lifted from `q` straight up (the root frame's +z, orientation
    /// kept; IK seeded with the previous state) in steps of [`LIFT_STEP`] up to [`LIFT_HEIGHT`],
    /// as far as each motion is free in the transit world at its resolution — a retreat out of
    /// the table's clutter the transit search can meet (a goal tree's branch,
    /// [`rrt_connect_any`]).
    fn lift(&self, q: &[f64], stats: &mut GraspStats) -> Vec<Vec<f64>> {
        let opts = &self.opts;
        let mut chain = vec![q.to_vec()];
        let base = self.robot.grasp_pose_unchecked(q);
        let mut s = self.transit.scratch();
        let steps = (LIFT_HEIGHT / LIFT_STEP).round() as usize;
        for k in 1..=steps {
            let prev = chain[k - 1].clone();
            let goal = Translation3::new(0.0, 0.0, LIFT_STEP * k as f64) * base;
            let ik = IkOptions {
                max_solutions: 1,
                attempts: 1,
                iterations: opts.ik.iterations.max(APPROACH_IK_ITERATIONS),
                initial: Some(prev.clone()),
                position_tolerance: 1e-3,
                orientation_tolerance: 1f64.to_radians(),
                ..opts.ik.clone()
            };
            let Some(c) = solve(&self.robot, &goal, &ik, None)
                .ok()
                .and_then(|v| v.into_iter().next())
                .map(|s| s.joints)
            else {
                break;
            };
            let m = self
                .transit
                .check_motion_unchecked(&prev, &c, opts.plan.resolution, &mut s);
            stats.collision_checks += m.states_checked;
            stats.rrt_checks += m.states_checked;
            if !m.valid {
                break;
            }
            chain.push(c);
        }
        chain
    }

    /// An exit out of the transit margin for the pre-grasp configuration `q` (hand at `pre`,
    /// approaching `target`) by moving the hand on: farther back along the approach line, up
    /// (the root frame's +z: a table's clutter is below), or back and up, by 5 to 50 mm with the
    /// grasp orientation (IK seeded at `q`); the first candidate free in the transit world whose
    /// straight joint motion from `q` is free in the approach world at the approach's resolution.
    /// `None` when none is (the caller then samples around `q`).
    fn directed_exit(
        &self,
        q: &[f64],
        pre: &Iso,
        target: &Iso,
        deadline: Instant,
        stats: &mut GraspStats,
    ) -> Option<Vec<f64>> {
        let opts = &self.opts;
        let back = pre.translation.vector - target.translation.vector;
        let back = if back.norm() > 1e-9 {
            back.normalize()
        } else {
            // No approach walked: back is against the grasp frame's +z.
            -(target.rotation * Vector3::z())
        };
        let up = Vector3::z();
        let dirs = [back, up, (back + up).normalize()];
        let (mut ts, mut as_) = (self.transit.scratch(), self.approach.scratch());
        for d in [0.005, 0.01, 0.02, 0.03, 0.05] {
            for dir in &dirs {
                if Instant::now() >= deadline || !dir.iter().all(|v| v.is_finite()) {
                    return None;
                }
                let goal = Translation3::from(dir * d) * pre;
                let ik = IkOptions {
                    max_solutions: 1,
                    attempts: 1,
                    iterations: opts.ik.iterations.max(APPROACH_IK_ITERATIONS),
                    initial: Some(q.to_vec()),
                    ..opts.ik.clone()
                };
                let Ok(sols) = solve(&self.robot, &goal, &ik, None) else {
                    continue;
                };
                let Some(c) = sols.into_iter().next().map(|s| s.joints) else {
                    continue;
                };
                stats.collision_checks += 1;
                stats.approach_checks += 1;
                if !self.transit.is_valid_unchecked(&c, &mut ts) {
                    continue;
                }
                let m =
                    self.approach
                        .check_motion_unchecked(q, &c, opts.approach_resolution, &mut as_);
                stats.collision_checks += m.states_checked;
                stats.approach_checks += m.states_checked;
                if m.valid {
                    return Some(c);
                }
            }
        }
        None
    }

    /// Whether joint interpolation from `a` to `b` keeps the hand on the line `p0`–`p1` (within
    /// the tolerance) with the target's orientation.
    fn follows_line(
        &self,
        a: &[f64],
        b: &[f64],
        p0: &Vector3<f64>,
        p1: &Vector3<f64>,
        target: &Iso,
    ) -> bool {
        let robot = &*self.robot;
        let axis = (p1 - p0).normalize();
        // Sample at a fifth of the approach step: the deviation is smooth in the interpolation.
        let moved = (robot.grasp_pose_unchecked(b).translation.vector
            - robot.grasp_pose_unchecked(a).translation.vector)
            .norm();
        let samples = ((moved / (self.opts.approach_step / 5.0)).ceil() as usize).max(4);
        let mut q = vec![0.0; a.len()];
        (1..samples).all(|k| {
            let t = k as f64 / samples as f64;
            for (i, v) in q.iter_mut().enumerate() {
                *v = a[i] + t * (b[i] - a[i]);
            }
            let pose = robot.grasp_pose_unchecked(&q);
            let r = pose.translation.vector - p0;
            let off = (r - axis * r.dot(&axis)).norm();
            off <= self.opts.approach_tolerance
                && pose.rotation.angle_to(&target.rotation) <= self.opts.approach_angle_tolerance
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn hiro() -> Arc<Robot> {
        let assets = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"));
        Arc::new(Robot::hiro(assets).unwrap())
    }

    #[test]
    fn bad_options_are_refused_naming_the_field() {
        let robot = hiro();
        let home = robot.named_pose("home").unwrap().to_vec();
        let env = Environment::default();
        let with = |f: &dyn Fn(&mut GraspOptions)| {
            let mut o = GraspOptions::default();
            f(&mut o);
            match GraspPlanner::new(robot.clone(), &env, &home, o) {
                Err(GraspPlannerError::Options { field, .. }) => field,
                other => panic!("accepted: {:?}", other.err()),
            }
        };
        assert_eq!(
            with(&|o| o.plan.local_fraction = 1.0),
            "plan.local_fraction"
        );
        assert_eq!(
            with(&|o| o.plan.local_fraction = -0.1),
            "plan.local_fraction"
        );
        assert_eq!(
            with(&|o| o.plan.local_fraction = f64::NAN),
            "plan.local_fraction"
        );
        assert_eq!(with(&|o| o.plan.local_radius = 0.0), "plan.local_radius");
        assert_eq!(with(&|o| o.plan.local_radius = 7.0), "plan.local_radius");
        assert_eq!(with(&|o| o.plan.step = f64::INFINITY), "plan.step");
        assert_eq!(with(&|o| o.pregrasp_distance = 0.0), "pregrasp_distance");
        // The defaults are accepted, and so is a search with uniform samples only.
        for f in [0.0, 0.3, 0.99] {
            let o = GraspOptions {
                plan: PlanOptions {
                    local_fraction: f,
                    ..PlanOptions::default()
                },
                ..GraspOptions::default()
            };
            assert!(GraspPlanner::new(robot.clone(), &env, &home, o).is_ok());
        }
    }

    #[test]
    fn the_self_motion_leaves_the_hand_where_it_is_and_keeps_its_sign() {
        let robot = hiro();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        for _ in 0..200 {
            let q = robot.random_configuration(&mut rng);
            let Some(n) = self_motion(&robot, &q, None) else {
                panic!("a 7-joint group has a self-motion at {q:?}");
            };
            assert!((n.norm() - 1.0).abs() < 1e-9);
            // The hand's velocity along it is (numerically) zero, against the Jacobian's scale.
            let j = robot.jacobian(&q).unwrap();
            let scale = j.norm();
            assert!((&j * &n).norm() <= 1e-9 * scale.max(1.0), "{q:?}");
            // A small step along it moves the hand by second order only.
            let eps = 1e-4;
            let moved: Vec<f64> = q.iter().zip(n.iter()).map(|(a, b)| a + eps * b).collect();
            let (p0, p1) = (
                robot.grasp_pose(&q).unwrap(),
                robot.grasp_pose(&moved).unwrap(),
            );
            assert!((p0.translation.vector - p1.translation.vector).norm() < 1e-6);
            // Asked to agree with a direction, it does; the opposite one flips it.
            let again = self_motion(&robot, &q, Some(&n)).unwrap();
            assert!(again.dot(&n) > 0.999);
            let flipped = self_motion(&robot, &q, Some(&-n.clone())).unwrap();
            assert!(flipped.dot(&n) < -0.999);
        }
    }
}
