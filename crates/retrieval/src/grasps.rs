//! Several goals in one request (a grasp set, like MoveIt's pick with its `possible_grasps`):
//! the engine answers with the first goal, in the caller's order, that it can serve from storage,
//! and only then plans from scratch, goal by goal.
//!
//! Mode `verified`, two phases within the request's deadline:
//! 1. **Stored**: for each goal in order, the stored candidates (checked, refined, repaired as for
//!    one goal) without planning from scratch, within the first half of the deadline, each goal
//!    with an equal share of what is left of it; the first usable one is the answer.
//! 2. **Planned**: for each goal in order, planning from scratch alone, with an equal share of the
//!    time left (what one goal leaves goes to the next).
//!
//! Modes `paper` and `swept`: the first goal the index has a usable sample for.
//!
//! A start state in collision is the answer for every goal: it ends the search. When no goal is
//! served, the failure reported is the first planning failure that got past IK (its approach or
//! transit failed), else the first goal's.

use std::time::{Duration, Instant};

use planner::{Approach, GoalTolerance};
use robot::{Environment, Iso};
use scene::VoxelMap;
use serde::Serialize;

use crate::RetrievalError;
use crate::VerifyOptions;
use crate::index::{Mode, QueryOptions};
use crate::verify::{Engine, Failure, NO_STORED_CANDIDATE, Plan, PlanDiagnostics, Request};

/// One goal of a grasp set.
#[derive(Clone, Debug)]
pub struct GraspChoice {
    /// The grasp pose (robot root frame).
    pub pose: Iso,
    /// Its tolerances.
    pub tolerance: GoalTolerance,
    /// Its approach (`None`: the stored one, +z by the pre-grasp distance).
    pub approach: Option<Approach>,
}

/// What one goal gave in one phase.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GraspTry {
    /// Its index in the request's list.
    pub index: usize,
    /// `stored` or `planned`.
    pub phase: &'static str,
    /// `served`, or the failure's code (`no_stored_candidate`, `no_ik`, `approach_blocked`, ...).
    pub outcome: String,
    /// Seconds spent.
    #[serde(serialize_with = "crate::seconds")]
    pub time: Duration,
}

/// A grasp-set answer: the goal served (its index) and its plan, or the failure reported.
pub type GraspAnswer = Result<(usize, Plan), Failure>;

impl Engine {
    /// Answers a request with several goals (see the module doc): `map`, `environment` and
    /// `start` as in [`Request`], `verify.tolerance` and `verify.approach` replaced by each
    /// goal's. Returns the answer, the diagnostics of the attempt that gave it (or of the
    /// failure reported) and what every goal gave.
    #[allow(clippy::type_complexity)]
    pub fn plan_grasps(
        &self,
        index: &crate::Index,
        (map, environment, start): (&VoxelMap, Option<&Environment>, Option<&[f64]>),
        grasps: &[GraspChoice],
        opts: &QueryOptions,
        verify: &VerifyOptions,
    ) -> Result<(GraspAnswer, PlanDiagnostics, Vec<GraspTry>), RetrievalError> {
        if grasps.is_empty() {
            return Err(RetrievalError::Invalid {
                field: "possible_grasps".into(),
                message: "at least one goal".into(),
            });
        }
        let t0 = Instant::now();
        let end = t0 + verify.deadline;
        let mut tries = Vec::new();
        let mut reported: Option<(Failure, PlanDiagnostics)> = None;
        let mut planned_failure: Option<(Failure, PlanDiagnostics)> = None;
        let attempt = |g: &GraspChoice, v: VerifyOptions| {
            let req = Request {
                map,
                environment,
                goal: g.pose,
                start,
            };
            let o = QueryOptions {
                tolerance: g.tolerance,
                ..*opts
            };
            let v = VerifyOptions {
                tolerance: g.tolerance,
                approach: g.approach,
                ..v
            };
            self.plan(index, &req, &o, &v)
        };
        let two_phases = opts.mode == Mode::Verified && grasps.len() > 1;
        // Phase 1 ends at half the deadline at the latest (all of it without a second phase).
        let phase1_end = if two_phases {
            t0 + verify.deadline / 2
        } else {
            end
        };
        // Phase 1 (or the only one): stored first.
        for (i, g) in grasps.iter().enumerate() {
            let now = Instant::now();
            if now >= phase1_end {
                break;
            }
            // An equal share of what is left of phase 1 each.
            let deadline = if two_phases {
                (phase1_end - now) / u32::try_from(grasps.len() - i).unwrap_or(u32::MAX)
            } else {
                end - now
            };
            let v = VerifyOptions {
                deadline,
                plan_from_scratch: !two_phases,
                ..verify.clone()
            };
            let (r, d) = attempt(g, v)?;
            tries.push(GraspTry {
                index: i,
                phase: if two_phases { "stored" } else { "only" },
                outcome: outcome(&r),
                time: now.elapsed(),
            });
            match r {
                Ok(p) => return Ok((Ok((i, p)), d, tries)),
                Err(f @ Failure::StartInCollision { .. }) => return Ok((Err(f), d, tries)),
                Err(f) => {
                    let past_ik = matches!(&f, Failure::NoSolution { planner, .. }
                        if *planner != "no_ik" && *planner != NO_STORED_CANDIDATE);
                    if past_ik && planned_failure.is_none() {
                        planned_failure = Some((f.clone(), d.clone()));
                    }
                    reported.get_or_insert((f, d));
                }
            }
        }
        // Phase 2: planning alone, an equal share of the time left each.
        if two_phases {
            reported = None;
            for (i, g) in grasps.iter().enumerate() {
                let now = Instant::now();
                if now >= end {
                    break;
                }
                let share = (end - now) / u32::try_from(grasps.len() - i).unwrap_or(u32::MAX);
                let v = VerifyOptions {
                    deadline: share,
                    use_stored: false,
                    ..verify.clone()
                };
                let (r, d) = attempt(g, v)?;
                tries.push(GraspTry {
                    index: i,
                    phase: "planned",
                    outcome: outcome(&r),
                    time: now.elapsed(),
                });
                match r {
                    Ok(p) => return Ok((Ok((i, p)), d, tries)),
                    Err(f) => {
                        let past_ik = matches!(&f, Failure::NoSolution { planner, .. } if *planner != "no_ik");
                        if past_ik && planned_failure.is_none() {
                            planned_failure = Some((f.clone(), d.clone()));
                        }
                        reported.get_or_insert((f, d));
                    }
                }
            }
        }
        let (f, d) = planned_failure.or(reported).unwrap_or_else(|| {
            (
                Failure::NoSolution {
                    planner: "deadline",
                    reason: format!("deadline of {:?} passed", verify.deadline),
                },
                PlanDiagnostics {
                    mode: opts.mode,
                    ..PlanDiagnostics::default()
                },
            )
        });
        Ok((Err(f), d, tries))
    }
}

fn outcome(r: &Result<Plan, Failure>) -> String {
    r.as_ref().map_or_else(|f| f.cause(), |_| "served").into()
}
