//! Planning one scene: every grasp candidate of its goal, from one start configuration.

use std::sync::Arc;
use std::time::{Duration, Instant};

use planner::grasp::GraspPlannerError;
use planner::{GraspAttempt, GraspOptions, GraspPlanner};
use robot::Robot;
use scene::{GraspCandidate, Scenario, Scene};

/// Why a scene could not be planned at all (a candidate without a trajectory is not an error).
#[derive(Debug, thiserror::Error)]
pub enum IngestError {
    /// The scene does not fit the scenario (unknown object, outside the table...).
    #[error(transparent)]
    Scene(#[from] scene::SceneError),
    /// Bad robot input (start configuration, environment).
    #[error(transparent)]
    Robot(#[from] robot::RobotError),
    /// The grasp planner refused the problem (start in collision, bad option).
    #[error(transparent)]
    Planner(#[from] GraspPlannerError),
}

/// One grasp candidate and what planning it gave.
#[derive(Clone, Debug)]
pub struct GraspResult {
    /// Index of the candidate in the scene's candidate list.
    pub index: usize,
    /// The candidate (approach angle and grasp pose).
    pub candidate: GraspCandidate,
    /// The seed its planning used.
    pub seed: u64,
    /// The plan or the failure, with statistics.
    pub attempt: GraspAttempt,
}

impl GraspResult {
    /// `planned`, or the failure's code (`no_ik`, `approach_blocked`, ...).
    pub fn outcome(&self) -> &'static str {
        match &self.attempt.result {
            Ok(_) => "planned",
            Err(e) => e.code(),
        }
    }

    /// Whether the planner failed on a reachable target (see `GraspFailure::is_planner_failure`).
    pub fn is_planner_failure(&self) -> bool {
        self.attempt
            .result
            .as_ref()
            .is_err_and(|e| e.is_planner_failure())
    }
}

/// Every candidate of one scene.
#[derive(Clone, Debug)]
pub struct ScenePlan {
    /// The start configuration of every trajectory.
    pub start: Vec<f64>,
    /// One result per grasp candidate (handle-side approaches are not candidates).
    pub grasps: Vec<GraspResult>,
    /// Building the collision worlds.
    pub prepare_time: Duration,
    /// Everything.
    pub total_time: Duration,
}

/// The robot's `home` configuration, where every planned trajectory starts.
pub fn home(robot: &Robot) -> Result<Vec<f64>, IngestError> {
    robot
        .named_pose("home")
        .map(<[f64]>::to_vec)
        .ok_or_else(|| {
            IngestError::Robot(robot::RobotError::Config {
                path: "robot.toml".into(),
                message: "no named pose `home`".into(),
            })
        })
}

/// The seed of candidate `index` of a scene planned with `seed` (SplitMix64 of both), so that
/// candidates draw independent random numbers and any one can be re-planned alone.
pub fn target_seed(seed: u64, index: usize) -> u64 {
    let mut z = seed ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Plans a trajectory from `start` to every grasp candidate of `scene`, one thread, seeded.
pub fn plan_scene(
    sc: &Scenario,
    robot: &Arc<Robot>,
    scene: &Scene,
    start: &[f64],
    opts: &GraspOptions,
    seed: u64,
) -> Result<ScenePlan, IngestError> {
    let t0 = Instant::now();
    let env = scene.environment(sc)?;
    let opts = GraspOptions {
        pregrasp_distance: sc.grasp.pregrasp_distance,
        ..opts.clone()
    };
    let planner = GraspPlanner::new(robot.clone(), &env, start, opts)?;
    let prepare_time = t0.elapsed();
    let mut grasps = Vec::new();
    for (index, candidate) in scene.grasp_candidates(sc, robot)?.into_iter().enumerate() {
        let seed = target_seed(seed, index);
        let attempt = planner.plan(&candidate.pose, seed)?;
        grasps.push(GraspResult {
            index,
            candidate,
            seed,
            attempt,
        });
    }
    Ok(ScenePlan {
        start: start.to_vec(),
        grasps,
        prepare_time,
        total_time: t0.elapsed(),
    })
}
