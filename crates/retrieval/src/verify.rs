//! [`Engine`]: the whole answer to a plan request — the index's ranking, then, in mode
//! `verified`, the exact check of the best candidates against the current scene, goal
//! refinement, the start-state connection, repair and planning; and the timing of the result.
//!
//! Mode `verified`, for the ranked candidates (those stored for exactly the requested goal
//! first, then the swept ranking — fewest swept voxels meeting the current map, then S — at most
//! [`VerifyOptions::candidates`]):
//! 1. **Split** the stored path at its pre-grasp configuration (found by FK: the last waypoint at
//!    least the pre-grasp distance from the final hand position). Before it is the transit,
//!    after it the straight approach.
//! 2. **Goal refinement**: when the stored goal differs from the requested one (the pose filter
//!    let it through), a new approach to the requested pose is solved by IK starting from the
//!    stored final configuration and walked back along the approach axis, checked like a planned
//!    one ([`GraspPlanner::approach_near`]); the stored pre-grasp configuration is linked to the
//!    new one. Otherwise the stored approach is checked as it is. "Differs": beyond
//!    [`VerifyOptions::goal_tolerance`] and the request's own tolerances
//!    ([`VerifyOptions::tolerance`]), or the request asks for another approach
//!    ([`VerifyOptions::approach`]: direction or desired distance), which the re-aimed one then
//!    follows.
//! 3. **Start state**: the transit starts at the request's start state (the robot's `home` when
//!    the request has none): the stored first waypoint is replaced by it when they agree within
//!    [`VerifyOptions::start_tolerance`], else the start is linked to it.
//! 4. **Exact check**: every transit segment in the planner's transit world (obstacles grown by
//!    half the transit resolution, checked at that resolution), every approach segment in its
//!    approach world — the same guarantee as a planned trajectory: every state of the returned
//!    trajectory is free of the exact obstacles. Stored segments are checked against the
//!    environment only: their self-collision does not depend on the scene and was checked when
//!    they were made (see the invariant below). Links (start, refinement) and the segment leaving
//!    the start state get the full check; a link that is not free is connected by RRT-Connect
//!    ([`GraspPlanner::connect`]).
//! 5. A candidate whose stored transit collides is **repaired** in a second pass over the same
//!    candidates: the stretch from the first to the last colliding segment is re-planned between
//!    its free ends. When no candidate can be used, the target is **planned** from scratch
//!    ([`GraspPlanner::plan_within`]) in the time left of [`VerifyOptions::deadline`].
//!
//! Modes `paper` and `swept` return the best candidate's stored path as it is, timed; when the
//! request's start state is not the path's first waypoint they say so
//! ([`Plan::start_offset`]) and do not pretend otherwise.
//!
//! **Architecture Invariant:** a trajectory returned in mode `verified` has been checked against
//! the request's exact obstacles in full; nothing unchecked is ever appended to it.
//!
//! **Architecture Invariant:** the store holds only paths whose segments were checked for
//! self-collision when they were made (the planner's output; uploads must be checked before they
//! are stored), so the engine re-checks stored segments against the environment only.

use std::sync::Arc;
use std::time::{Duration, Instant};

use planner::{
    Approach, EscapeOptions, GoalTolerance, GraspGoal, GraspOptions, GraspPlanner,
    GraspPlannerError, PoseError, StartFix, TimingOptions,
};
use robot::{CollisionWorld, Environment, Iso, Robot, Trajectory};
use scene::VoxelMap;
use serde::Serialize;

use crate::RetrievalError;
use crate::index::{Answer, Diagnostics, Index, Mode, NoUsableSample, QueryOptions};

/// [`Failure::NoSolution`]'s planner code when [`VerifyOptions::plan_from_scratch`] is off and
/// nothing stored was usable.
pub const NO_STORED_CANDIDATE: &str = "no_stored_candidate";

/// Mode `verified` reorders at most this many of the index's best candidates (the ones stored for
/// the very goal first) before it checks the first [`VerifyOptions::candidates`]: materialising
/// every candidate of a large class (k-NN skipped) would cost more than checking them.
pub const RANKED_POOL: usize = 64;

/// Options of mode `verified` (and the timing of every mode).
#[derive(Clone, Debug)]
pub struct VerifyOptions {
    /// Ranked candidates checked exactly (and, if none is free, considered for repair).
    pub candidates: usize,
    /// A start state within this of a stored path's first waypoint (radians, every joint)
    /// replaces it; a larger difference is linked by a checked segment.
    pub start_tolerance: f64,
    /// A stored goal within this distance (metres) and angle (radians) of the requested one is
    /// the same goal; beyond, the approach is refined.
    pub goal_tolerance: (f64, f64),
    /// The whole request, planning included.
    pub deadline: Duration,
    /// The planner: collision worlds, IK, approach, RRT-Connect, shortcutting, timing.
    pub grasp: GraspOptions,
    /// Seed of IK restarts and RRT sampling: the same request and seed give the same answer.
    pub seed: u64,
    /// A start the transit margin refuses is escaped first ([`planner::escape`]); `None`
    /// refuses it with the pairs and depths named.
    pub escape: Option<EscapeOptions>,
    /// The request's goal tolerances (default exact): a stored goal within them is used as it
    /// is, and planning may end at any pose within them.
    pub tolerance: GoalTolerance,
    /// The request's approach (`None`: along the grasp frame's +z by
    /// `grasp.pregrasp_distance`, as every stored trajectory). A stored approach is used only
    /// when it is one of these; otherwise the approach is refined.
    pub approach: Option<Approach>,
    /// Mode `verified`: try the stored candidates (default true).
    pub use_stored: bool,
    /// Mode `verified`: plan from scratch when no stored candidate is usable (default true).
    pub plan_from_scratch: bool,
}

impl VerifyOptions {
    /// The request's approach.
    pub fn approach(&self) -> Approach {
        self.approach
            .unwrap_or_else(|| Approach::straight(self.grasp.pregrasp_distance))
    }

    /// Whether a stored goal `stored` (approached along +z by the pre-grasp distance) serves
    /// the requested `goal` as it is: within [`VerifyOptions::goal_tolerance`] or the request's
    /// tolerances, and with an approach the request admits.
    fn serves(&self, stored: &Iso, goal: &Iso) -> bool {
        self.approach()
            .admits_straight(self.grasp.pregrasp_distance)
            && (same_goal(stored, goal, self.goal_tolerance)
                || self.tolerance.admits_stored(goal, stored))
    }
}

impl Default for VerifyOptions {
    fn default() -> Self {
        VerifyOptions {
            candidates: 8,
            start_tolerance: 1e-3,
            goal_tolerance: (1e-4, 0.05f64.to_radians()),
            deadline: Duration::from_secs(1),
            grasp: GraspOptions {
                // A robot's goal is worth the wider IK search: of 5 goals answered
                // NO_IK_SOLUTION without it in the reference-goals test, 4 had collision-free
                // solutions that 512 restarts found with each of 20 seeds (docs/EVALUATION.md).
                ik_retry_attempts: 512,
                // The goal object: the fingers close in to 0.2 mm of it (`GraspOptions::
                // grasped_margin`; a grasp needs them nearer than the approach's 0.5 mm: 38 of
                // the reach benchmark's 600 goals had the reference hand within 1 mm of the mug,
                // docs/EVALUATION.md).
                grasped_prefixes: vec![scene::GOAL_PREFIX.to_string()],
                // A robot's goal is worth the self-motion drifts of a blocked fixed approach too
                // (the reach benchmark's 5 cm run: 163/149/149 -> 167/150/150 solved,
                // docs/EVALUATION.md).
                drift_when_blocked: true,
                ..GraspOptions::default()
            },
            seed: 0,
            escape: Some(EscapeOptions::default()),
            tolerance: GoalTolerance::default(),
            approach: None,
            use_stored: true,
            plan_from_scratch: true,
        }
    }
}

/// One plan request, as the engine receives it.
#[derive(Clone, Debug)]
pub struct Request<'a> {
    /// The current objects-arrangement map (goal excluded), for ranking.
    pub map: &'a VoxelMap,
    /// The current scene's exact obstacles (robot root frame; table, obstacles and goal object),
    /// for mode `verified`.
    pub environment: Option<&'a Environment>,
    /// The requested grasp hand pose (robot root frame).
    pub goal: Iso,
    /// The robot's current joint state (group order); `home` when absent.
    pub start: Option<&'a [f64]>,
}

impl Request<'_> {
    /// The exact obstacles, which mode `verified` needs.
    fn exact_obstacles(&self) -> Result<&Environment, RetrievalError> {
        self.environment.ok_or_else(|| RetrievalError::Invalid {
            field: "scene".into(),
            message: "mode verified needs the scene's obstacles".into(),
        })
    }
}

/// Where an answer came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Provenance {
    /// A stored path, as stored (apart from a start link).
    Retrieved,
    /// A stored path whose final approach was re-aimed at the requested pose by IK.
    Refined,
    /// A stored path part of whose transit was re-planned.
    Repaired,
    /// Planned from scratch: no stored candidate could be used.
    Planned,
}

/// How the trajectory's start was handled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StartHandling {
    /// The stored path starts at the start state (within the tolerance).
    AsStored,
    /// A straight checked segment from the start state to the stored path (mode `verified`).
    Straight,
    /// A planned (RRT-Connect) connection (mode `verified`).
    Planned,
    /// Modes `paper` and `swept`: the stored path starts elsewhere, and was returned unchanged.
    Mismatch,
}

/// An answer.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plan {
    /// Where it came from.
    pub provenance: Provenance,
    /// The stored entry used (not for `planned`).
    pub entry: Option<i64>,
    /// The trajectory's ordinal in that entry.
    pub ordinal: Option<u16>,
    /// Its similarity S (Eq. 5).
    pub similarity: Option<f64>,
    /// Its swept voxels that meet the current map (`swept`/`verified` ranking).
    pub swept_overlap: Option<usize>,
    /// The stored goal hand pose (for `planned`: the requested one).
    pub stored_goal: robot::Pose,
    /// Largest joint difference between the start state and the stored path's first waypoint
    /// (radians), before any link.
    pub start_offset: f64,
    /// How the start was handled.
    pub start: StartHandling,
    /// Whether the trajectory was checked against the request's exact obstacles (`verified`).
    pub checked: bool,
    /// The waypoints.
    pub path: Vec<Vec<f64>>,
    /// The timed trajectory along them.
    pub trajectory: Trajectory,
    /// The grasp pose the trajectory ends at (FK of its last waypoint).
    pub reached: robot::Pose,
    /// How far that is from the requested goal.
    #[serde(serialize_with = "serialize_pose_error")]
    pub goal_error: PoseError,
    /// Length of the approach into it (metres), when the engine checked or made it (`verified`).
    pub approach_distance: Option<f64>,
}

fn serialize_pose_error<S: serde::Serializer>(e: &PoseError, s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeStruct;
    let mut st = s.serialize_struct("PoseError", 2)?;
    st.serialize_field("position", &e.position)?;
    st.serialize_field("orientation", &e.orientation)?;
    st.end()
}

impl StartEscape {
    /// What the diagnostics say of escape `e`.
    pub fn of(e: &planner::Escape) -> StartEscape {
        StartEscape {
            penetration: e.penetration,
            clearance: e.clearance,
            length: e.length,
            to: e.path[1].clone(),
            tried: e.tried,
        }
    }
}

/// Why a request got no trajectory (an outcome, not an error).
#[derive(Clone, Debug, PartialEq, Serialize, thiserror::Error)]
#[serde(tag = "code", rename_all = "snake_case")]
pub enum Failure {
    /// Modes `paper` and `swept`: no stored candidate (or, in `swept` with
    /// [`QueryOptions::max_swept_overlap`], none within the bound).
    #[error(transparent)]
    NoUsableSample(NoUsableSample),
    /// The start state collides (or is within the transit margin of an obstacle) and was not
    /// escaped.
    #[error("the start state is in collision (or within {margin} m of an obstacle): {reason}")]
    StartInCollision {
        /// The transit margin (metres).
        margin: f64,
        /// Why it was not escaped.
        reason: String,
        /// The colliding pairs at the start, deepest first, with their depths (metres).
        pairs: Vec<robot::Penetration>,
    },
    /// Mode `verified`: no candidate was free or repairable, and planning failed.
    #[error("no collision-free trajectory: {reason}")]
    NoSolution {
        /// The planner's failure code (`no_ik`, `approach_blocked`, `no_path`, `deadline`).
        planner: &'static str,
        /// Its message.
        reason: String,
    },
}

impl Failure {
    /// The finest machine-readable name: the planner's code of a [`Failure::NoSolution`]
    /// (`no_ik`, `approach_blocked`, ...), else [`Failure::code`].
    pub fn cause(&self) -> &'static str {
        match self {
            Failure::NoSolution { planner, .. } => planner,
            f => f.code(),
        }
    }

    /// A short machine-readable name.
    pub fn code(&self) -> &'static str {
        match self {
            Failure::NoUsableSample(_) => "no_usable_sample",
            Failure::StartInCollision { .. } => "start_in_collision",
            Failure::NoSolution { planner, .. } => planner,
        }
    }
}

/// A candidate that mode `verified` did not use, and why.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Rejection {
    /// Entry id.
    pub entry: i64,
    /// Trajectory ordinal.
    pub ordinal: u16,
    /// Why.
    pub reason: String,
}

/// Everything measured while answering one request (times serialise as seconds).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct PlanDiagnostics {
    /// The mode.
    pub mode: Mode,
    /// The index's stages: counts and times.
    pub retrieval: Diagnostics,
    /// Where the answer came from (none on failure).
    pub provenance: Option<Provenance>,
    /// `verified`: candidates checked exactly.
    pub candidates_checked: usize,
    /// `verified`: candidates not used, in rank order, with the reason.
    pub rejected: Vec<Rejection>,
    /// `verified`: single-configuration collision checks (IK's own excluded).
    pub collision_checks: usize,
    /// `verified`: exact checks, refinement and start links of the first pass.
    #[serde(serialize_with = "crate::seconds")]
    pub verify_time: Duration,
    /// `verified`: the repair pass.
    #[serde(serialize_with = "crate::seconds")]
    pub repair_time: Duration,
    /// `verified`: planning from scratch.
    #[serde(serialize_with = "crate::seconds")]
    pub plan_time: Duration,
    /// `verified`, planning from scratch: the first IK search found no collision-free solution
    /// of the goal and the wider one ran (absent when it did not).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub ik_retried: bool,
    /// `verified`, planning from scratch: an approach ended inside the transit margin (near the
    /// goal object) and got a straight exit out of it, checked with the approach's margin
    /// (absent when not).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub approach_exit: bool,
    /// `verified`, planning from scratch: an approach was walked back using the arm's
    /// self-motion because the plain walk was blocked sooner (absent when not).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub approach_drift: bool,
    /// `verified`, planning from scratch: an approach was walked back with the hand half a
    /// millimetre beside the line because the plain walk was blocked sooner (absent when not).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub approach_sidestep: bool,
    /// `verified`, planning from scratch: IK solutions tried and RRT-Connect samples drawn.
    #[serde(skip_serializing_if = "is_zero")]
    pub solutions_tried: usize,
    /// See `solutions_tried`.
    #[serde(skip_serializing_if = "is_zero")]
    pub rrt_iterations: usize,
    /// Time parameterization of the answer.
    #[serde(serialize_with = "crate::seconds")]
    pub timing_time: Duration,
    /// `verified`: the start was moved out of the margin (or a slight penetration) first.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start_escape: Option<StartEscape>,
    /// Everything.
    #[serde(serialize_with = "crate::seconds")]
    pub total_time: Duration,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// An escape motion that moved the start out of the margin before planning.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct StartEscape {
    /// The start's deepest penetration (metres; 0 when it was only inside the margin).
    pub penetration: f64,
    /// The start's clearance to the exact obstacles (metres; 0 when penetrating).
    pub clearance: f64,
    /// Joint-space length of the escape (radians).
    pub length: f64,
    /// Where it ends (the state planned from).
    pub to: Vec<f64>,
    /// Candidates tried.
    pub tried: usize,
}

/// The engine: the robot, its `home`, and the timing; stateless between requests, `Sync`.
#[derive(Debug, Clone)]
pub struct Engine {
    robot: Arc<Robot>,
    home: Vec<f64>,
    /// See [`Engine::stored_self_checked`].
    stored_self_checked: bool,
}

/// What a transit segment is: stored, or a link the engine added.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Segment {
    Stored,
    Link,
}

/// A stored candidate made usable.
struct Assembled {
    path: Vec<Vec<f64>>,
    provenance: Provenance,
    start: StartHandling,
    approach_distance: f64,
}

impl Engine {
    /// An engine for `robot`, whose default start state is its named pose `home`.
    pub fn new(robot: Arc<Robot>) -> Result<Self, RetrievalError> {
        let home = robot
            .named_pose("home")
            .ok_or_else(|| RetrievalError::Invalid {
                field: "robot".into(),
                message: "the robot has no named pose `home`".into(),
            })?
            .to_vec();
        Ok(Engine {
            robot,
            home,
            stored_self_checked: true,
        })
    }

    /// Whether the stored paths' self-collision was checked with this robot's geometry (true by
    /// default: the store holds only paths checked with the robot that serves them). A robot of
    /// other geometry (another URDF, its meshes) must say false: every stored segment then gets
    /// the full check, self-collision included.
    pub fn stored_self_checked(mut self, yes: bool) -> Self {
        self.stored_self_checked = yes;
        self
    }

    /// The robot.
    pub fn robot(&self) -> &Arc<Robot> {
        &self.robot
    }

    /// Answers `req` from `index` in `opts.mode`. Bad input (map grid, non-finite goal, start
    /// state of the wrong size or outside the limits, a malformed obstacle, `verified` without
    /// obstacles) is an `Err`; "no trajectory" is an `Ok(Err(Failure))` with its reason.
    pub fn plan(
        &self,
        index: &Index,
        req: &Request<'_>,
        opts: &QueryOptions,
        verify: &VerifyOptions,
    ) -> Result<(Result<Plan, Failure>, PlanDiagnostics), RetrievalError> {
        let t0 = Instant::now();
        let start = match req.start {
            Some(s) => {
                self.robot.validate("start", s)?;
                s
            }
            None => &self.home[..],
        };
        let mut d = PlanDiagnostics {
            mode: opts.mode,
            ..PlanDiagnostics::default()
        };
        let result = match opts.mode {
            Mode::Paper | Mode::Swept => {
                let (answer, rd) = index.query(req.map, &req.goal, opts)?;
                d.retrieval = rd;
                match answer {
                    Err(n) => Err(Failure::NoUsableSample(n)),
                    Ok(a) => {
                        let offset = max_difference(start, &a.waypoints[0]);
                        let handling = if offset <= verify.start_tolerance {
                            StartHandling::AsStored
                        } else {
                            StartHandling::Mismatch
                        };
                        let path = a.waypoints.clone();
                        self.finish(
                            &a,
                            Provenance::Retrieved,
                            handling,
                            offset,
                            false,
                            path,
                            &verify.grasp.timing,
                            &mut d,
                        )
                        .map(Ok)?
                    }
                }
            }
            Mode::Verified => self.verified(index, req, start, opts, verify, t0, &mut d)?,
        };
        // Where the trajectory ends, against the requested goal.
        let result = match result {
            Ok(mut plan) => {
                let last = plan.path.last().ok_or_else(|| {
                    RetrievalError::Internal("an answer without waypoints".into())
                })?;
                let reached = self.robot.grasp_pose(last)?;
                plan.goal_error = PoseError::between(&req.goal, &reached);
                plan.reached = robot::Pose::from_iso(&reached);
                Ok(plan)
            }
            Err(f) => Err(f),
        };
        d.provenance = result.as_ref().ok().map(|p| p.provenance);
        d.total_time = t0.elapsed();
        Ok((result, d))
    }

    /// A start the transit world refuses: escaped ([`planner::fix_start`]) and planned from the
    /// escape's end, the escape put in front of the answer; or refused with the pairs named.
    #[allow(clippy::too_many_arguments)]
    fn escaped(
        &self,
        index: &Index,
        req: &Request<'_>,
        start: &[f64],
        opts: &QueryOptions,
        verify: &VerifyOptions,
        t0: Instant,
        d: &mut PlanDiagnostics,
        margin: f64,
    ) -> Result<Result<Plan, Failure>, RetrievalError> {
        let env = req.exact_obstacles()?;
        let end = match self.escape_start(env, start, margin, verify, t0 + verify.deadline, d)? {
            Ok(end) => end,
            Err(f) => return Ok(Err(f)),
        };
        // The escape's end is free of the margin: this cannot come back here.
        let verify = VerifyOptions {
            escape: None,
            ..verify.clone()
        };
        match self.verified(index, req, &end, opts, &verify, t0, d)? {
            Err(f) => Ok(Err(f)),
            Ok(mut plan) => {
                let mut path = vec![start.to_vec()];
                path.extend(plan.path.iter().cloned());
                let tt = Instant::now();
                plan.trajectory =
                    planner::time_parameterize(&self.robot, &path, &verify.grasp.timing)
                        .map_err(|e| RetrievalError::Internal(format!("timing: {e}")))?;
                d.timing_time += tt.elapsed();
                plan.path = path;
                Ok(Ok(plan))
            }
        }
    }

    /// A start the transit margin refuses, moved out by a checked escape (recorded in
    /// `d.start_escape`): the escape's end, or the refusal with the pairs and depths named (also
    /// when `verify.escape` is off).
    pub(crate) fn escape_start(
        &self,
        env: &Environment,
        start: &[f64],
        margin: f64,
        verify: &VerifyOptions,
        deadline: Instant,
        d: &mut PlanDiagnostics,
    ) -> Result<Result<Vec<f64>, Failure>, RetrievalError> {
        let Some(eo) = &verify.escape else {
            let pairs = CollisionWorld::new(self.robot.clone(), env)?.penetrations(start)?;
            return Ok(Err(Failure::StartInCollision {
                margin,
                reason: "the request does not allow an escape (fix_start_state: false)".into(),
                pairs,
            }));
        };
        let fix = planner::fix_start(
            &self.robot,
            env,
            start,
            margin,
            verify.grasp.approach_resolution / 2.0,
            &EscapeOptions {
                seed: verify.seed,
                ..eo.clone()
            },
            deadline,
        )?;
        match fix {
            StartFix::Escaped(e) => {
                d.start_escape = Some(StartEscape::of(&e));
                Ok(Ok(e.path[1].clone()))
            }
            StartFix::Refused { reason, pairs } => Ok(Err(Failure::StartInCollision {
                margin,
                reason,
                pairs,
            })),
            StartFix::Free => Err(RetrievalError::Internal(
                "the transit world refused a start that the escape found free".into(),
            )),
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn finish(
        &self,
        a: &Answer,
        provenance: Provenance,
        start: StartHandling,
        start_offset: f64,
        checked: bool,
        path: Vec<Vec<f64>>,
        timing: &TimingOptions,
        d: &mut PlanDiagnostics,
    ) -> Result<Plan, RetrievalError> {
        let tt = Instant::now();
        let trajectory = planner::time_parameterize(&self.robot, &path, timing)
            .map_err(|e| RetrievalError::Internal(format!("timing: {e}")))?;
        d.timing_time = tt.elapsed();
        Ok(Plan {
            provenance,
            entry: Some(a.entry),
            ordinal: Some(a.ordinal),
            similarity: Some(a.similarity),
            swept_overlap: a.swept_overlap,
            stored_goal: a.goal,
            start_offset,
            start,
            checked,
            path,
            trajectory,
            reached: a.goal,
            goal_error: PoseError::default(),
            approach_distance: None,
        })
    }

    /// [`Engine::finish`] for a candidate made usable by [`Engine::assemble`].
    fn finish_checked(
        &self,
        a: &Answer,
        x: Assembled,
        start: &[f64],
        timing: &TimingOptions,
        d: &mut PlanDiagnostics,
    ) -> Result<Plan, RetrievalError> {
        let offset = max_difference(start, &a.waypoints[0]);
        let mut plan = self.finish(a, x.provenance, x.start, offset, true, x.path, timing, d)?;
        plan.approach_distance = Some(x.approach_distance);
        Ok(plan)
    }

    #[allow(clippy::too_many_arguments)]
    fn verified(
        &self,
        index: &Index,
        req: &Request<'_>,
        start: &[f64],
        opts: &QueryOptions,
        verify: &VerifyOptions,
        t0: Instant,
        d: &mut PlanDiagnostics,
    ) -> Result<Result<Plan, Failure>, RetrievalError> {
        let env = req.exact_obstacles()?;
        let deadline = t0 + verify.deadline;
        let mut grasp = verify.grasp.clone();
        grasp.plan.timeout = verify.deadline;
        let planner = match GraspPlanner::new(self.robot.clone(), env, start, grasp) {
            Ok(p) => p,
            Err(GraspPlannerError::StartInCollision { margin }) => {
                return self.escaped(index, req, start, opts, verify, t0, d, margin);
            }
            Err(GraspPlannerError::Input(e)) => return Err(e.into()),
            Err(GraspPlannerError::Options { field, message }) => {
                return Err(RetrievalError::Invalid { field, message });
            }
        };
        let coarse = Coarse::new(&self.robot, env, &verify.grasp)?;
        // The best candidates that passed the pose filter (at most `RANKED_POOL`), in the
        // index's order (fewest swept overlaps, then S), the ones stored for this very goal
        // first: their check is cheap and their stored approach is used as it is (the swept
        // overlap is a conservative proxy, so an overlapping one is often free); the others need
        // refinement. Then the first `candidates`.
        let pool = opts.k.min(RANKED_POOL).max(verify.candidates);
        let mut candidates = if verify.use_stored {
            let (ranked, rd) = index.ranked(req.map, &req.goal, opts, pool)?;
            d.retrieval = rd;
            ranked.unwrap_or_default()
        } else {
            Vec::new()
        };
        candidates.sort_by_key(|a| {
            let same = a
                .goal
                .to_iso("goal")
                .is_ok_and(|g| verify.serves(&g, &req.goal));
            (!same, a.swept_overlap.unwrap_or(0))
        });
        candidates.truncate(verify.candidates);
        // Pass 1: candidates usable without re-planning stored segments; pass 2: repairs.
        let tv = Instant::now();
        let mut repairable = Vec::new();
        for (rank, a) in candidates.iter().enumerate() {
            if Instant::now() >= deadline {
                break;
            }
            d.candidates_checked += 1;
            match self.assemble(
                &planner, &coarse, a, req, start, verify, deadline, false, rank, d,
            ) {
                Ok(x) => {
                    d.verify_time = tv.elapsed();
                    return Ok(Ok(self.finish_checked(
                        a,
                        x,
                        start,
                        &verify.grasp.timing,
                        d,
                    )?));
                }
                Err((reason, can_repair)) => {
                    if can_repair {
                        repairable.push((rank, a));
                    }
                    d.rejected.push(Rejection {
                        entry: a.entry,
                        ordinal: a.ordinal,
                        reason,
                    });
                }
            }
        }
        d.verify_time = tv.elapsed();
        let tr = Instant::now();
        for (rank, a) in repairable {
            if Instant::now() >= deadline {
                break;
            }
            match self.assemble(
                &planner, &coarse, a, req, start, verify, deadline, true, rank, d,
            ) {
                Ok(x) => {
                    d.repair_time = tr.elapsed();
                    return Ok(Ok(self.finish_checked(
                        a,
                        x,
                        start,
                        &verify.grasp.timing,
                        d,
                    )?));
                }
                Err((reason, _)) => d.rejected.push(Rejection {
                    entry: a.entry,
                    ordinal: a.ordinal,
                    reason: format!("repair: {reason}"),
                }),
            }
        }
        d.repair_time = tr.elapsed();
        if !verify.plan_from_scratch {
            return Ok(Err(Failure::NoSolution {
                planner: NO_STORED_CANDIDATE,
                reason: "no stored candidate is usable (planning from scratch not asked for)"
                    .into(),
            }));
        }
        // Nothing stored is usable: plan from scratch in the time left.
        let tp = Instant::now();
        let left = deadline.saturating_duration_since(tp);
        let goal = GraspGoal {
            pose: req.goal,
            tolerance: verify.tolerance,
            approach: verify.approach(),
        };
        let attempt = planner.plan_goal_within(&goal, verify.seed, left);
        d.plan_time = tp.elapsed();
        let attempt = match attempt {
            Ok(a) => a,
            Err(GraspPlannerError::Input(e)) => return Err(e.into()),
            Err(e) => return Err(RetrievalError::Internal(e.to_string())),
        };
        d.collision_checks += attempt.stats.collision_checks;
        d.ik_retried = attempt.stats.ik_retried;
        d.approach_exit = attempt.stats.margin_exit;
        d.approach_drift = attempt.stats.approach_drift;
        d.approach_sidestep = attempt.stats.approach_sidestep;
        d.solutions_tried = attempt.stats.solutions_tried;
        d.rrt_iterations = attempt.stats.rrt_iterations;
        // The planner timed the trajectory itself.
        d.timing_time = attempt.stats.timing_time;
        match attempt.result {
            Ok(p) => Ok(Ok(Plan {
                provenance: Provenance::Planned,
                entry: None,
                ordinal: None,
                similarity: None,
                swept_overlap: None,
                stored_goal: robot::Pose::from_iso(&req.goal),
                start_offset: 0.0,
                start: StartHandling::AsStored,
                checked: true,
                path: p.path,
                trajectory: p.trajectory,
                reached: robot::Pose::from_iso(&p.target),
                goal_error: PoseError::default(),
                approach_distance: Some(p.approach_distance),
            })),
            Err(f) => Ok(Err(Failure::NoSolution {
                planner: f.code(),
                reason: f.to_string(),
            })),
        }
    }

    /// Makes candidate `a` usable (see the module doc), or says why not and whether a repair
    /// pass could help (the approach and the links are fine, a stored transit segment is not).
    #[allow(clippy::too_many_arguments)]
    fn assemble(
        &self,
        planner: &GraspPlanner,
        coarse: &Coarse,
        a: &Answer,
        req: &Request<'_>,
        start: &[f64],
        verify: &VerifyOptions,
        deadline: Instant,
        repair: bool,
        rank: usize,
        d: &mut PlanDiagnostics,
    ) -> Result<Assembled, (String, bool)> {
        let robot = &*self.robot;
        let g = &verify.grasp;
        let p = &a.waypoints;
        if let Err(e) = p.iter().try_for_each(|q| robot.validate("waypoint", q)) {
            return Err((format!("stored path: {e}"), false));
        }
        let seed = verify.seed.wrapping_add(rank as u64);
        let ip = pregrasp_index(robot, p, g.pregrasp_distance);
        // The approach: stored, or re-aimed at the requested pose.
        let stored_goal = a.goal.to_iso("goal").map_err(|e| (e.to_string(), false))?;
        let same_goal = verify.serves(&stored_goal, &req.goal);
        let approach_world = planner.approach_world();
        let transit_world = planner.transit_world();
        let mut s = transit_world.scratch();
        let offset = max_difference(start, &p[0]);
        let start_link = offset > verify.start_tolerance;
        let mut approach_distance = g.pregrasp_distance;
        let approach: Vec<Vec<f64>> = if same_goal {
            let mut stored = p[ip..].to_vec();
            if ip == 0 && !start_link {
                stored[0] = start.to_vec(); // the start state replaces the first waypoint
            }
            for (i, w) in stored.windows(2).enumerate() {
                // Stored: the environment only (the module doc), but a segment that now leaves
                // the start state instead of the stored first waypoint gets the full check.
                let full = (i == 0 && ip == 0) || !self.stored_self_checked;
                if !check_stored(
                    approach_world,
                    &coarse.approach,
                    (&w[0], &w[1]),
                    g.approach_resolution,
                    full,
                    &mut s,
                    &mut d.collision_checks,
                ) {
                    return Err(("the stored approach collides".into(), false));
                }
            }
            stored
        } else {
            let last = &p[p.len() - 1];
            match planner.approach_near(&req.goal, &verify.approach(), last, seed, deadline) {
                Ok((ap, checks, distance)) => {
                    d.collision_checks += checks;
                    approach_distance = distance;
                    ap
                }
                Err(f) => return Err((format!("refinement: {f}"), false)),
            }
        };
        // The transit: the start state, the stored waypoints up to the pre-grasp configuration,
        // and the new pre-grasp configuration when refined.
        let mut transit: Vec<Vec<f64>> = vec![start.to_vec()];
        let mut kinds: Vec<Segment> = Vec::new();
        let first = if start_link { 0 } else { 1 };
        for (i, q) in p[..=ip].iter().enumerate().skip(first) {
            transit.push(q.clone());
            // The segment into stored waypoint 0 leaves the start state: a link.
            kinds.push(if i == 0 {
                Segment::Link
            } else {
                Segment::Stored
            });
        }
        let end = transit.last().cloned().unwrap_or_default();
        if !same_goal && max_difference(&end, &approach[0]) > 0.0 {
            transit.push(approach[0].clone());
            kinds.push(Segment::Link);
        }
        // Exact check of every transit segment; which are bad.
        let mut bad = Vec::new();
        for (i, w) in transit.windows(2).enumerate() {
            // A stored segment's self-collision was checked when it was made (and does not
            // depend on the scene): the environment only. A link, and the first segment (which
            // now leaves the start state), get the full check.
            let full = kinds[i] == Segment::Link || i == 0 || !self.stored_self_checked;
            if !check_stored(
                transit_world,
                &coarse.transit,
                (&w[0], &w[1]),
                g.plan.resolution,
                full,
                &mut s,
                &mut d.collision_checks,
            ) {
                bad.push(i);
            }
        }
        if bad.is_empty() {
            let provenance = if same_goal {
                Provenance::Retrieved
            } else {
                Provenance::Refined
            };
            let handling = if start_link {
                StartHandling::Straight
            } else {
                StartHandling::AsStored
            };
            return Ok(Assembled {
                path: join(transit, &approach),
                provenance,
                start: handling,
                approach_distance,
            });
        }
        let stored_bad = bad.iter().any(|&i| kinds[i] == Segment::Stored);
        if stored_bad && !repair {
            return Err((
                format!(
                    "the stored transit collides ({} of {} segments)",
                    bad.iter().filter(|&&i| kinds[i] == Segment::Stored).count(),
                    kinds.len()
                ),
                true,
            ));
        }
        // Connect around the bad segments: each bad link alone, or (repair) the whole stretch
        // from the first to the last bad segment, between free ends.
        let spans: Vec<(usize, usize)> = if stored_bad {
            vec![(bad[0], bad[bad.len() - 1] + 1)]
        } else {
            bad.iter().map(|&i| (i, i + 1)).collect()
        };
        let mut out: Vec<Vec<f64>> = Vec::new();
        let mut next = 0;
        let mut planned_start = false;
        for (lo, hi) in spans {
            out.extend(transit[next..lo].iter().cloned());
            // The far end must be free itself (the near end is the start or ends a free segment).
            let free_end = transit_world.is_valid_unchecked(&transit[hi], &mut s);
            d.collision_checks += 1;
            if !free_end {
                return Err((format!("waypoint {hi} of the transit collides"), false));
            }
            match planner.connect(&transit[lo], &transit[hi], seed, deadline) {
                Ok((piece, checks)) => {
                    d.collision_checks += checks;
                    planned_start |= lo == 0 && piece.len() > 2;
                    out.extend(piece[..piece.len() - 1].iter().cloned());
                }
                Err(f) => return Err((format!("connection: {f}"), false)),
            }
            next = hi;
        }
        out.extend(transit[next..].iter().cloned());
        let provenance = if stored_bad {
            Provenance::Repaired
        } else if same_goal {
            Provenance::Retrieved
        } else {
            Provenance::Refined
        };
        let handling = if !start_link {
            StartHandling::AsStored
        } else if planned_start || bad.first() == Some(&0) {
            StartHandling::Planned
        } else {
            StartHandling::Straight
        };
        Ok(Assembled {
            path: join(out, &approach),
            provenance,
            start: handling,
            approach_distance,
        })
    }
}

/// The planner's two worlds at twice their resolutions, obstacles grown by the resolution (twice
/// the planner's margins): a segment free there is proven free with half the states.
struct Coarse {
    transit: CollisionWorld,
    approach: CollisionWorld,
}

impl Coarse {
    fn new(
        robot: &Arc<Robot>,
        env: &Environment,
        g: &GraspOptions,
    ) -> Result<Self, RetrievalError> {
        let all = |_: &str| true;
        Ok(Coarse {
            transit: CollisionWorld::with_margin(robot.clone(), env, g.plan.resolution, all)?,
            approach: CollisionWorld::with_margin(robot.clone(), env, g.approach_resolution, all)?,
        })
    }
}

/// Checks segment `a`–`b` at `resolution` in `fine` (obstacles grown by half of it), first at
/// twice the resolution in `coarse` (grown by all of it): both prove every intermediate state free
/// of the exact obstacles, the coarse one with half the states, so the fine one runs only where
/// the path comes within `resolution` of an obstacle. `full`: self-collision too.
fn check_stored(
    fine: &CollisionWorld,
    coarse: &CollisionWorld,
    (a, b): (&[f64], &[f64]),
    resolution: f64,
    full: bool,
    s: &mut robot::Scratch,
    checks: &mut usize,
) -> bool {
    let check = |w: &CollisionWorld, r: f64, s: &mut robot::Scratch| {
        if full {
            w.check_motion_unchecked(a, b, r, s)
        } else {
            w.check_motion_environment_unchecked(a, b, r, s)
        }
    };
    let m = check(coarse, 2.0 * resolution, s);
    *checks += m.states_checked;
    if m.valid {
        return true;
    }
    let m = check(fine, resolution, s);
    *checks += m.states_checked;
    m.valid
}

/// The transit followed by the approach (whose first configuration ends the transit).
fn join(mut transit: Vec<Vec<f64>>, approach: &[Vec<f64>]) -> Vec<Vec<f64>> {
    transit.extend(approach.iter().skip(1).cloned());
    transit
}

/// Whether a stored goal is the requested one within `(distance, angle)`.
fn same_goal(stored: &Iso, goal: &Iso, (distance, angle): (f64, f64)) -> bool {
    (stored.translation.vector - goal.translation.vector).norm() <= distance
        && stored.rotation.angle_to(&goal.rotation) <= angle
}

/// Largest joint difference.
fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Index of a path's pre-grasp configuration: the last waypoint whose hand is at least
/// `distance` (less 1 mm) from the final hand position; 0 when there is none.
pub fn pregrasp_index(robot: &Robot, path: &[Vec<f64>], distance: f64) -> usize {
    let Some(last) = path.last() else {
        return 0;
    };
    let end = robot.grasp_pose_unchecked(last).translation.vector;
    (0..path.len())
        .rev()
        .find(|&i| {
            (robot.grasp_pose_unchecked(&path[i]).translation.vector - end).norm()
                >= distance - 1e-3
        })
        .unwrap_or(0)
}
