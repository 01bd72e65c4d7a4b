//! A joint-space goal (MoveIt's `joint_constraints`): a motion from the start state to a
//! configuration of the planning group, planned from scratch — stored trajectories end at grasp
//! poses, not at arbitrary configurations — with the same checks as a planned grasp's transit:
//! the straight segment when it is free, else RRT-Connect and shortcutting in the transit world,
//! the self-collision re-check, the timing with the request's scaling. A start inside the
//! transit margin is escaped first, as for a grasp.

use std::time::Instant;

use planner::{GraspPlanner, GraspPlannerError, PoseError};
use robot::{CollisionWorld, Environment};

use crate::RetrievalError;
use crate::index::Mode;
use crate::verify::{
    Engine, Failure, Plan, PlanDiagnostics, Provenance, StartHandling, VerifyOptions,
};

/// [`Failure::NoSolution`]'s planner code for a target configuration that collides (or is
/// within the transit margin of an obstacle).
pub const GOAL_IN_COLLISION: &str = "goal_in_collision";

impl Engine {
    /// Plans from `start` (the robot's `home` when absent) to the group configuration `target`
    /// among `environment`'s obstacles within `verify.deadline`.
    pub fn plan_to_joints(
        &self,
        environment: &Environment,
        start: Option<&[f64]>,
        target: &[f64],
        verify: &VerifyOptions,
    ) -> Result<(Result<Plan, Failure>, PlanDiagnostics), RetrievalError> {
        let t0 = Instant::now();
        let robot = self.robot();
        let home = robot.named_pose("home").map(<[f64]>::to_vec);
        let start = match (start, &home) {
            (Some(s), _) => s.to_vec(),
            (None, Some(h)) => h.clone(),
            (None, None) => {
                return Err(RetrievalError::Invalid {
                    field: "start".into(),
                    message: "the robot has no named pose `home`".into(),
                });
            }
        };
        robot.validate("start", &start)?;
        robot.validate("joint_constraints", target)?;
        let mut d = PlanDiagnostics {
            mode: Mode::Verified,
            ..PlanDiagnostics::default()
        };
        let deadline = t0 + verify.deadline;
        let mut grasp = verify.grasp.clone();
        grasp.plan.timeout = verify.deadline;
        let margin = grasp.plan.resolution / 2.0;
        // The start, escaped first when the transit margin refuses it.
        let (from, escape) =
            match GraspPlanner::new(robot.clone(), environment, &start, grasp.clone()) {
                Ok(p) => (p, None),
                Err(GraspPlannerError::StartInCollision { margin }) => {
                    let end = match self.escape_start(
                        environment,
                        &start,
                        margin,
                        verify,
                        deadline,
                        &mut d,
                    )? {
                        Ok(end) => end,
                        Err(f) => return Ok((Err(f), d)),
                    };
                    let p = GraspPlanner::new(robot.clone(), environment, &end, grasp.clone())
                        .map_err(|e| RetrievalError::Internal(format!("after the escape: {e}")))?;
                    (p, Some(start.clone()))
                }
                Err(GraspPlannerError::Input(e)) => return Err(e.into()),
                Err(GraspPlannerError::Options { field, message }) => {
                    return Err(RetrievalError::Internal(format!("{field}: {message}")));
                }
            };
        d.collision_checks += 1;
        if !from.transit_world().is_valid(target)? {
            let pairs = CollisionWorld::new(robot.clone(), environment)?.penetrations(target)?;
            let what = if pairs.is_empty() {
                format!("within {margin} m of an obstacle (the transit margin; no pair touches)")
            } else {
                format!(
                    "in collision ({})",
                    pairs
                        .iter()
                        .map(|p| format!("{} / {}", p.contact.a, p.contact.b))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            };
            d.total_time = t0.elapsed();
            return Ok((
                Err(Failure::NoSolution {
                    planner: GOAL_IN_COLLISION,
                    reason: format!("the goal configuration is {what}"),
                }),
                d,
            ));
        }
        let tp = Instant::now();
        let connected = from.connect(from.start(), target, verify.seed, deadline);
        d.plan_time = tp.elapsed();
        let mut path = match connected {
            Ok((path, checks)) => {
                d.collision_checks += checks;
                path
            }
            Err(f) => {
                d.total_time = t0.elapsed();
                return Ok((
                    Err(Failure::NoSolution {
                        planner: f.code(),
                        reason: f.to_string(),
                    }),
                    d,
                ));
            }
        };
        if let Some(s) = escape {
            path.insert(0, s);
        }
        let tt = Instant::now();
        let trajectory = planner::time_parameterize(robot, &path, &verify.grasp.timing)
            .map_err(|e| RetrievalError::Internal(format!("timing: {e}")))?;
        d.timing_time = tt.elapsed();
        let reached = robot.grasp_pose(target)?;
        d.provenance = Some(Provenance::Planned);
        d.total_time = t0.elapsed();
        Ok((
            Ok(Plan {
                provenance: Provenance::Planned,
                entry: None,
                ordinal: None,
                similarity: None,
                swept_overlap: None,
                stored_goal: robot::Pose::from_iso(&reached),
                start_offset: 0.0,
                start: StartHandling::AsStored,
                checked: true,
                path,
                trajectory,
                reached: robot::Pose::from_iso(&reached),
                goal_error: PoseError::default(),
                approach_distance: None,
            }),
            d,
        ))
    }
}
