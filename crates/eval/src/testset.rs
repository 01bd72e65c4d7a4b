//! The test set: seeded random scenes of a condition, drawn with seeds apart from the database's,
//! each with the goal hand pose the robot asks for.
//!
//! The robot's grasp choice, as a grasp filter in a pick pipeline makes it: the first of the
//! scene's grasp candidates (the scenario's approach angles, in order) that has a collision-free
//! IK solution in the whole test scene — table, goal object and obstacles — and a free straight
//! pre-grasp approach from it (the grasp method: the hand moves the last
//! `grasp.pregrasp_distance` along its approach axis, checked as the grasp planner checks it). A
//! scene where no candidate passes cannot be grasped this way by any planner; it is skipped (and
//! counted) and the next seed is drawn, so that every test scene can be solved.
//!
//! [`GraspFilter::Ik`] drops the approach condition (the paper's set-up has no grasp filter): then
//! some requests ask for a grasp whose approach is blocked, which no planner solves with this grasp
//! method, and the outcomes show what that costs.

use std::sync::Arc;

use planner::GraspPlanner;
use rayon::prelude::*;
use robot::ik::{IkOptions, solve};
use robot::{CollisionWorld, Environment, Iso, Robot};
use scene::{Scenario, Scene, VoxelMap, random_scene};

use crate::EvalError;

/// How the robot picks its grasp among the scene's candidates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GraspFilter {
    /// A collision-free IK solution and a free straight approach (a pick pipeline's filter).
    #[default]
    Approach,
    /// A collision-free IK solution only.
    Ik,
}

impl std::str::FromStr for GraspFilter {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "approach" => Ok(GraspFilter::Approach),
            "ik" => Ok(GraspFilter::Ik),
            _ => Err(format!("`{s}`: want approach or ik")),
        }
    }
}

/// One test scene and its request.
#[derive(Clone, Debug)]
pub struct TestCase {
    /// The scene's seed.
    pub seed: u64,
    /// The scene.
    pub scene: Scene,
    /// Its exact obstacles (WAIST frame): table, goal object, obstacles.
    pub environment: Environment,
    /// The robot in them, exact (no margins): where the simulator executes answers.
    pub world: CollisionWorld,
    /// Its objects-arrangement map (goal excluded).
    pub map: VoxelMap,
    /// The requested grasp hand pose.
    pub goal: Iso,
    /// The chosen candidate's index in the scene's candidate list.
    pub candidate: usize,
    /// Its approach angle (radians).
    pub angle: f64,
}

/// The drawn test set.
#[derive(Clone, Debug)]
pub struct TestSet {
    /// The test scenes, in seed order.
    pub cases: Vec<TestCase>,
    /// Seeds skipped because no grasp candidate had a collision-free IK solution and approach.
    pub skipped: Vec<u64>,
}

/// The case of seed `seed`, or `None` when no grasp candidate is reachable and approachable
/// without collision.
pub fn case(
    sc: &Scenario,
    robot: &Arc<Robot>,
    condition: &str,
    seed: u64,
    filter: GraspFilter,
) -> Result<Option<TestCase>, EvalError> {
    let scene = random_scene(sc, robot, condition, seed)?;
    let environment = scene.environment(sc)?;
    let world = CollisionWorld::new(robot.clone(), &environment)?;
    let planner = GraspPlanner::new(
        robot.clone(),
        &environment,
        &crate::home(robot)?,
        crate::grasp_options(sc),
    )?;
    for (candidate, g) in scene.grasp_candidates(sc, robot)?.into_iter().enumerate() {
        let opts = IkOptions {
            seed,
            attempts: 32,
            max_solutions: 1,
            ..IkOptions::default()
        };
        let Some(sol) = solve(robot, &g.pose, &opts, Some(&world))?
            .into_iter()
            .next()
        else {
            continue;
        };
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(1);
        if filter == GraspFilter::Ik
            || planner
                .approach_near(
                    &g.pose,
                    &planner::Approach::straight(planner.options().pregrasp_distance),
                    &sol.joints,
                    seed,
                    deadline,
                )
                .is_ok()
        {
            let map = scene.map(sc, false)?;
            return Ok(Some(TestCase {
                seed,
                scene,
                environment,
                world,
                map,
                goal: g.pose,
                candidate,
                angle: g.angle,
            }));
        }
    }
    Ok(None)
}

/// Draws `count` solvable test scenes of `condition` from seed `first_seed` upward (in parallel;
/// the result depends only on the arguments).
pub fn draw(
    sc: &Scenario,
    robot: &Arc<Robot>,
    condition: &str,
    first_seed: u64,
    count: usize,
    filter: GraspFilter,
) -> Result<TestSet, EvalError> {
    let mut cases = Vec::with_capacity(count);
    let mut skipped = Vec::new();
    let mut next = first_seed;
    while cases.len() < count {
        let want = count - cases.len();
        // A little more than needed: most seeds give a case.
        let seeds: Vec<u64> = (next..next + want as u64 + want as u64 / 8 + 1).collect();
        next = seeds[seeds.len() - 1] + 1;
        let drawn: Vec<(u64, Option<TestCase>)> = seeds
            .par_iter()
            .map(|&s| case(sc, robot, condition, s, filter).map(|c| (s, c)))
            .collect::<Result<_, _>>()?;
        for (s, c) in drawn {
            if cases.len() == count {
                break;
            }
            match c {
                Some(c) => cases.push(c),
                None => skipped.push(s),
            }
        }
    }
    Ok(TestSet { cases, skipped })
}
