//! Goals as MoveIt states them: a grasp pose with position and orientation tolerances, and the
//! straight approach into it (moveit_msgs/Grasp's `pre_grasp_approach`, a GripperTranslation:
//! a direction in the grasp frame, a desired and a minimum distance).
//!
//! The orientation error is the rotation vector from the goal orientation to the reached one,
//! in the goal frame (MoveIt's `OrientationConstraint` with parameterization `ROTATION_VECTOR`):
//! each component is compared with its axis tolerance (`absolute_x_axis_tolerance`, …). A
//! symmetric grasp that may turn freely about its approach axis has a z tolerance of π.

use nalgebra::{Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use robot::Iso;

/// The longest approach a goal may ask for (metres): its IK walk takes one step per
/// [`crate::GraspOptions::approach_step`].
pub const MAX_APPROACH_DISTANCE: f64 = 0.5;

/// The largest position tolerance (metres): more than the arm's reach.
pub const MAX_POSITION_TOLERANCE: f64 = 1.0;

/// How far from the goal pose a reached pose may be.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GoalTolerance {
    /// Largest distance of the reached position from the goal position (metres, ≥ 0).
    pub position: f64,
    /// Largest absolute rotation-vector component about the goal frame's x, y and z axes
    /// (radians, each in [0, π]).
    pub orientation: [f64; 3],
}

impl GoalTolerance {
    /// Whether this asks for the exact pose (every tolerance 0).
    pub fn is_exact(&self) -> bool {
        self.position == 0.0 && self.orientation.iter().all(|&a| a == 0.0)
    }

    /// Whether `reached` is within these tolerances of `goal` (with `slack` added to each: the
    /// IK's own convergence tolerance).
    pub fn accepts(&self, goal: &Iso, reached: &Iso, slack: (f64, f64)) -> bool {
        let e = PoseError::between(goal, reached);
        e.position <= self.position + slack.0
            && (0..3).all(|i| e.orientation[i].abs() <= self.orientation[i] + slack.1)
    }

    /// Whether a stored goal `stored` is within these tolerances of `goal` (a few micrometres
    /// and microradians of slack: stored poses come back from the database rounded). Exact
    /// tolerances admit nothing: the caller's own goal filter decides then.
    pub fn admits_stored(&self, goal: &Iso, stored: &Iso) -> bool {
        !self.is_exact() && self.accepts(goal, stored, (1e-6, 1e-6))
    }

    /// Validates the tolerances, naming `field`'s parts in errors.
    pub fn validate(&self, field: &str) -> Result<(), (String, String)> {
        if !(0.0..=MAX_POSITION_TOLERANCE).contains(&self.position) {
            return Err((
                format!("{field}.position"),
                format!(
                    "must be in [0, {MAX_POSITION_TOLERANCE}] (metres), got {}",
                    self.position
                ),
            ));
        }
        for (i, a) in self.orientation.iter().enumerate() {
            if !(a.is_finite() && (0.0..=std::f64::consts::PI).contains(a)) {
                let axis = ["x", "y", "z"][i];
                return Err((
                    format!("{field}.orientation.absolute_{axis}_axis_tolerance"),
                    format!("must be in [0, π] (radians), got {a}"),
                ));
            }
        }
        Ok(())
    }

    /// Poses within the tolerances of `goal`: `goal` itself first, then `n` drawn uniformly (the
    /// position in the ball, the rotation vector in the box of the axis tolerances) with `seed`.
    /// An exact tolerance gives `goal` alone.
    pub fn samples(&self, goal: &Iso, n: usize, seed: u64) -> Vec<Iso> {
        let mut out = vec![*goal];
        // (Unvalidated tolerances draw nothing rather than loop or panic.)
        if self.is_exact() || self.validate("tolerance").is_err() {
            return out;
        }
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let uniform = |half: f64, rng: &mut rand_chacha::ChaCha8Rng| {
            if half > 0.0 {
                rng.random_range(-half..=half)
            } else {
                0.0
            }
        };
        for _ in 0..n {
            // Rejection sampling in the ball: accepted with probability π/6 per draw.
            let offset = (0..64)
                .map(|_| Vector3::from_fn(|_, _| uniform(self.position, &mut rng)))
                .find(|v| v.norm() <= self.position)
                .unwrap_or_else(Vector3::zeros);
            let rv = Vector3::from_fn(|i, _| uniform(self.orientation[i], &mut rng));
            out.push(Iso::from_parts(
                Translation3::from(goal.translation.vector + offset),
                goal.rotation * UnitQuaternion::from_scaled_axis(rv),
            ));
        }
        out
    }
}

/// How far a reached pose is from the goal.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PoseError {
    /// Distance between the positions (metres).
    pub position: f64,
    /// The rotation vector from the goal orientation to the reached one, in the goal frame
    /// (radians).
    pub orientation: [f64; 3],
}

impl PoseError {
    /// The error of `reached` against `goal`.
    pub fn between(goal: &Iso, reached: &Iso) -> PoseError {
        let rv = (goal.rotation.inverse() * reached.rotation).scaled_axis();
        PoseError {
            position: (reached.translation.vector - goal.translation.vector).norm(),
            orientation: [rv.x, rv.y, rv.z],
        }
    }
}

/// The straight last stretch into the grasp (moveit_msgs/GripperTranslation): the hand moves
/// along `direction` (grasp frame, unit) by `desired_distance`, or by less when that is blocked,
/// but never by less than `min_distance`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Approach {
    /// Direction of the hand's motion, in the grasp frame (unit).
    pub direction: Vector3<f64>,
    /// Metres (> 0).
    pub desired_distance: f64,
    /// Metres (in (0, `desired_distance`]).
    pub min_distance: f64,
}

impl Approach {
    /// Along the grasp frame's +z by exactly `distance` (what every stored trajectory has).
    pub fn straight(distance: f64) -> Approach {
        Approach {
            direction: Vector3::z(),
            desired_distance: distance,
            min_distance: distance,
        }
    }

    /// Whether a stored approach along +z of `distance` is this one at its desired distance
    /// (a shorter one is only taken when the desired distance is blocked).
    pub fn admits_straight(&self, distance: f64) -> bool {
        (self.direction - Vector3::z()).norm() <= 1e-9
            && (distance - self.desired_distance).abs() <= 1e-9
    }

    /// Validates the approach, naming `field`'s parts in errors (a desired distance at most
    /// `max`: [`MAX_APPROACH_DISTANCE`] for a request); the direction is normalised.
    pub fn validated(mut self, field: &str, max: f64) -> Result<Approach, (String, String)> {
        // Scaled by its largest component first: a huge finite vector is a direction too.
        let big = self.direction.amax();
        let unit = if big.is_finite() && big > 0.0 {
            let v = self.direction / big;
            v / v.norm()
        } else {
            Vector3::zeros()
        };
        if !(unit.iter().all(|c| c.is_finite()) && unit.norm() > 0.5) {
            return Err((
                format!("{field}.direction"),
                "must be a finite non-zero vector".into(),
            ));
        }
        self.direction = unit;
        if !(self.desired_distance > 0.0 && self.desired_distance <= max) {
            return Err((
                format!("{field}.desired_distance"),
                format!(
                    "must be in (0, {max}] (metres), got {}",
                    self.desired_distance
                ),
            ));
        }
        if !(self.min_distance.is_finite()
            && self.min_distance > 0.0
            && self.min_distance <= self.desired_distance)
        {
            return Err((
                format!("{field}.min_distance"),
                format!(
                    "must be in (0, desired_distance = {}] (metres), got {}",
                    self.desired_distance, self.min_distance
                ),
            ));
        }
        Ok(self)
    }
}

/// A grasp goal: the pose, how close to it, and the approach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspGoal {
    /// The grasp frame's pose (root frame).
    pub pose: Iso,
    /// How far from it the reached pose may be.
    pub tolerance: GoalTolerance,
    /// The approach into the reached pose.
    pub approach: Approach,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn goal() -> Iso {
        Iso::from_parts(
            Translation3::new(0.3, 0.1, 0.05),
            UnitQuaternion::from_euler_angles(0.3, -1.2, 0.5),
        )
    }

    #[test]
    fn samples_stay_within_the_tolerances_and_the_goal_comes_first() {
        let t = GoalTolerance {
            position: 0.004,
            orientation: [0.02, 0.0, std::f64::consts::PI],
        };
        let s = t.samples(&goal(), 200, 7);
        assert_eq!(s.len(), 201);
        assert_eq!(s[0], goal());
        let mut far_z = 0;
        for p in &s {
            let e = PoseError::between(&goal(), p);
            assert!(t.accepts(&goal(), p, (1e-12, 1e-12)), "{e:?}");
            assert!(e.orientation[1].abs() < 1e-12, "{e:?}");
            far_z += usize::from(e.orientation[2].abs() > 1.5);
        }
        // The z tolerance of π is used, not only its middle.
        assert!(far_z > 20, "{far_z}");
        assert_eq!(s, t.samples(&goal(), 200, 7), "seeded");
        assert_eq!(GoalTolerance::default().samples(&goal(), 50, 1).len(), 1);
    }

    #[test]
    fn the_error_is_the_rotation_vector_in_the_goal_frame() {
        let g = goal();
        let turned = Iso::from_parts(
            g.translation,
            g.rotation * UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, 0.3)),
        );
        let e = PoseError::between(&g, &turned);
        assert!(e.position < 1e-12);
        assert!((e.orientation[2] - 0.3).abs() < 1e-12 && e.orientation[0].abs() < 1e-12);
        let t = GoalTolerance {
            position: 0.0,
            orientation: [0.0, 0.0, 0.29],
        };
        assert!(!t.accepts(&g, &turned, (0.0, 0.0)));
        assert!(t.accepts(&g, &turned, (0.0, 0.011)));
    }

    #[test]
    fn bad_tolerances_and_approaches_name_their_field() {
        let bad = GoalTolerance {
            position: 0.0,
            orientation: [0.0, 4.0, 0.0],
        };
        assert_eq!(
            bad.validate("goal_tolerance").unwrap_err().0,
            "goal_tolerance.orientation.absolute_y_axis_tolerance"
        );
        let a = Approach {
            direction: Vector3::new(0.0, 0.0, 2.0),
            desired_distance: 0.05,
            min_distance: 0.06,
        };
        assert_eq!(
            a.validated("pre_grasp_approach", MAX_APPROACH_DISTANCE)
                .unwrap_err()
                .0,
            "pre_grasp_approach.min_distance"
        );
        let ok = Approach {
            min_distance: 0.02,
            ..a
        }
        .validated("a", MAX_APPROACH_DISTANCE)
        .unwrap();
        assert!((ok.direction.norm() - 1.0).abs() < 1e-12);
        assert!(ok.admits_straight(0.05) && !ok.admits_straight(0.04));
        let zero = Approach {
            direction: Vector3::zeros(),
            ..ok
        };
        assert_eq!(
            zero.validated("a", MAX_APPROACH_DISTANCE).unwrap_err().0,
            "a.direction"
        );
        let huge = Approach {
            direction: Vector3::new(1e300, 0.0, 1e300),
            ..ok
        };
        let v = huge
            .validated("a", MAX_APPROACH_DISTANCE)
            .unwrap()
            .direction;
        assert!((v - Vector3::new(1.0, 0.0, 1.0).normalize()).norm() < 1e-12);
        let nan = GoalTolerance {
            position: f64::NAN,
            orientation: [0.1, 0.0, 0.0],
        };
        assert_eq!(
            nan.samples(&goal(), 10, 1).len(),
            1,
            "nothing drawn, no hang"
        );
    }
}
