//! The simulator: executes a trajectory in a test scene — a dense exact collision check between
//! consecutive points — and classifies the run like the paper's Fig. 7.
//!
//! The robot moves in straight joint-space segments between the trajectory's points; every
//! segment is checked at [`RESOLUTION`] (no point of any link moves further between two checked
//! states) against the exact scene: no margins, the robot's own links included. The robot stops
//! at the first contact, and that contact names the failure: the goal mug alone is "bump into
//! the goal object"; anything else (an obstacle, the table, or the robot itself) is "bump into an
//! obstacle".

use robot::CollisionWorld;
use serde::Serialize;

use crate::EvalError;

/// Cartesian resolution of the execution check (metres).
pub const RESOLUTION: f64 = 0.001;

use scene::GOAL_PREFIX;

/// How a run ended (the paper's Fig. 7 classes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The trajectory reaches the grasp without touching anything.
    Success,
    /// It touches an obstacle (or the table, or the robot itself) first.
    BumpObstacle,
    /// It touches the goal object first (and nothing else at that moment).
    BumpGoal,
    /// The engine returned no trajectory.
    NoUsableSample,
}

impl Outcome {
    /// Every outcome, in the column order of the outputs.
    pub const ALL: [Outcome; 4] = [
        Outcome::Success,
        Outcome::BumpObstacle,
        Outcome::BumpGoal,
        Outcome::NoUsableSample,
    ];

    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Success => "success",
            Outcome::BumpObstacle => "bump_obstacle",
            Outcome::BumpGoal => "bump_goal",
            Outcome::NoUsableSample => "no_usable_sample",
        }
    }
}

/// The execution of one trajectory.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Execution {
    /// The class.
    pub outcome: Outcome,
    /// The contacts at the first colliding state (`link|object`, `;`-separated), if any.
    pub contacts: String,
    /// Where: the segment's index and the interpolation parameter.
    pub at: Option<(usize, f64)>,
}

/// Executes `points` (joint states in group order) in `world` (the exact test scene).
pub fn execute(world: &CollisionWorld, points: &[&[f64]]) -> Result<Execution, EvalError> {
    // A single point is a motion that stays there.
    let doubled;
    let points = match points {
        [q] => {
            doubled = [*q, *q];
            &doubled[..]
        }
        _ => points,
    };
    for (i, w) in points.windows(2).enumerate() {
        let m = world.check_motion_with(w[0], w[1], RESOLUTION)?;
        let Some(t) = m.invalid_at else { continue };
        let q: Vec<f64> = w[0]
            .iter()
            .zip(w[1])
            .map(|(a, b)| a + t * (b - a))
            .collect();
        let contacts = world.contacts(&q)?;
        let goal_only = !contacts.is_empty()
            && contacts
                .iter()
                .all(|c| c.environment && c.b.starts_with(GOAL_PREFIX));
        let names = contacts
            .iter()
            .map(|c| {
                if c.environment {
                    format!("{}|{}", c.a, c.b)
                } else {
                    format!("{}|self:{}", c.a, c.b)
                }
            })
            .collect::<Vec<_>>()
            .join(";");
        return Ok(Execution {
            outcome: if goal_only {
                Outcome::BumpGoal
            } else {
                Outcome::BumpObstacle
            },
            contacts: names,
            at: Some((i, t)),
        });
    }
    Ok(Execution {
        outcome: Outcome::Success,
        contacts: String::new(),
        at: None,
    })
}

/// Executes a timed trajectory's points in `world`.
pub fn execute_trajectory(
    world: &CollisionWorld,
    t: &robot::Trajectory,
) -> Result<Execution, EvalError> {
    let points: Vec<&[f64]> = t.points.iter().map(|p| p.positions.as_slice()).collect();
    execute(world, &points)
}

/// The run of an engine that returned nothing.
pub fn no_usable_sample() -> Execution {
    Execution {
        outcome: Outcome::NoUsableSample,
        contacts: String::new(),
        at: None,
    }
}
