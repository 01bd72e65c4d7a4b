//! Joint trajectories of the planning group, shaped like ROS `trajectory_msgs/JointTrajectory`
//! (joint names; points with positions, velocities, accelerations and `time_from_start`), and
//! their validation against the group's limits.
//!
//! Validation is what every trajectory must pass before it is stored, served or executed, whoever
//! produced it: the planner checks its own output with it, the server checks uploads with it.
//! Messages name the offending field (`points[3].velocities[2]`).

use serde::{Deserialize, Serialize};

use crate::error::{Result, RobotError};
use crate::math::check_finite_lazy;
use crate::robot::Robot;

/// Relative slack of the limit checks (floating-point rounding of a limit-saturating trajectory).
pub const LIMIT_TOLERANCE: f64 = 1e-9;

/// One point of a trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryPoint {
    /// Joint positions (rad), in the order of [`Trajectory::joint_names`].
    pub positions: Vec<f64>,
    /// Joint velocities (rad/s).
    pub velocities: Vec<f64>,
    /// Joint accelerations (rad/s²).
    pub accelerations: Vec<f64>,
    /// Seconds from the start of the trajectory; strictly increasing along the trajectory.
    pub time_from_start: f64,
}

/// A timed joint trajectory of one planning group.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trajectory {
    /// The group's joint names, in group order.
    pub joint_names: Vec<String>,
    /// The points, in time order.
    pub points: Vec<TrajectoryPoint>,
}

impl Trajectory {
    /// Time of the last point (0 for an empty trajectory).
    pub fn duration(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.time_from_start)
    }

    /// The positions of the points, in order.
    pub fn positions(&self) -> impl Iterator<Item = &[f64]> {
        self.points.iter().map(|p| p.positions.as_slice())
    }

    /// The first point's positions.
    pub fn start(&self) -> Option<&[f64]> {
        self.points.first().map(|p| p.positions.as_slice())
    }

    /// The last point's positions.
    pub fn end(&self) -> Option<&[f64]> {
        self.points.last().map(|p| p.positions.as_slice())
    }
}

fn invalid(field: String, message: String) -> RobotError {
    RobotError::InvalidTrajectory { field, message }
}

impl Robot {
    /// Checks a trajectory of the planning group: the group's joint names in order; at least one
    /// point; every position, velocity and acceleration finite, of the group's length and within
    /// the joint's position, velocity and acceleration limits; `time_from_start` finite,
    /// non-negative and strictly increasing; and between consecutive points neither the average
    /// speed nor the change of velocity exceeds what the limits allow over that interval.
    /// `field` prefixes the field names in errors.
    pub fn validate_trajectory(&self, field: &str, t: &Trajectory) -> Result<()> {
        let group = self.group();
        if t.joint_names != group.joint_names {
            return Err(invalid(
                format!("{field}.joint_names"),
                format!(
                    "expected the joints of group `{}` in order {:?}, got {:?}",
                    group.name, group.joint_names, t.joint_names
                ),
            ));
        }
        if t.points.is_empty() {
            return Err(invalid(
                format!("{field}.points"),
                "a trajectory needs at least one point".into(),
            ));
        }
        let limits = &group.limits;
        let slack = 1.0 + LIMIT_TOLERANCE;
        for (i, p) in t.points.iter().enumerate() {
            // Field names are formatted only on the error path.
            let pf = || format!("{field}.points[{i}]");
            // (NaN fails both comparisons.)
            let in_limits = p.positions.len() == limits.len()
                && p.positions
                    .iter()
                    .zip(limits)
                    .all(|(v, l)| *v >= l.lower && *v <= l.upper);
            if !in_limits {
                self.validate(&format!("{}.positions", pf()), &p.positions)?;
            }
            check_finite_lazy(|| format!("{}.time_from_start", pf()), p.time_from_start)?;
            if p.time_from_start < 0.0 {
                return Err(invalid(
                    format!("{}.time_from_start", pf()),
                    format!("must not be negative, got {}", p.time_from_start),
                ));
            }
            for (name, values) in [
                ("velocities", &p.velocities),
                ("accelerations", &p.accelerations),
            ] {
                if values.len() != limits.len() {
                    return Err(RobotError::WrongJointCount {
                        field: format!("{}.{name}", pf()),
                        expected: limits.len(),
                        got: values.len(),
                    });
                }
                for (k, &v) in values.iter().enumerate() {
                    let f = || format!("{}.{name}[{k}]", pf());
                    check_finite_lazy(f, v)?;
                    let max = if name == "velocities" {
                        limits[k].velocity
                    } else {
                        limits[k].acceleration.unwrap_or(f64::INFINITY)
                    };
                    if v.abs() > max * slack {
                        return Err(invalid(
                            f(),
                            format!(
                                "{v} exceeds the limit {max} of joint `{}`",
                                group.joint_names[k]
                            ),
                        ));
                    }
                }
            }
            if i == 0 {
                continue;
            }
            let prev = &t.points[i - 1];
            let dt = p.time_from_start - prev.time_from_start;
            if dt <= 0.0 {
                return Err(invalid(
                    format!("{}.time_from_start", pf()),
                    format!(
                        "must be greater than the previous point's {}, got {}",
                        prev.time_from_start, p.time_from_start
                    ),
                ));
            }
            for (k, l) in limits.iter().enumerate() {
                let (vmax, amax) = (l.velocity, l.acceleration.unwrap_or(f64::INFINITY));
                let dq = (p.positions[k] - prev.positions[k]).abs();
                if dq > vmax * dt * slack + 1e-12 {
                    return Err(invalid(
                        format!("{}.positions[{k}]", pf()),
                        format!(
                            "joint `{}` moves {dq} rad in {dt} s, faster than its velocity limit {vmax}",
                            group.joint_names[k]
                        ),
                    ));
                }
                let dv = (p.velocities[k] - prev.velocities[k]).abs();
                if dv > amax * dt * slack + 1e-12 {
                    return Err(invalid(
                        format!("{}.velocities[{k}]", pf()),
                        format!(
                            "joint `{}` changes velocity by {dv} rad/s in {dt} s, more than its acceleration limit {amax} allows",
                            group.joint_names[k]
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}
