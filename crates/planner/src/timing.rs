//! Time parameterization: a piecewise-linear joint path becomes a [`Trajectory`] that respects
//! every joint's velocity and acceleration limit.
//!
//! The trajectory follows the path *exactly* — the straight joint-space segments that the
//! collision checks validated — so it stops at every waypoint where the path turns: a corner of a
//! piecewise-linear path cannot be passed at non-zero speed with finite acceleration. Each
//! segment is then time-optimal for its own limits: accelerate at the largest rate every joint
//! allows, cruise at the largest common speed, decelerate (a trapezoidal, or triangular, speed
//! profile along the segment, all joints in proportion). Shortcutting leaves few corners, so few
//! stops.
//!
//! Points are emitted at the phase boundaries of every segment and in between at most
//! [`TimingOptions::sample_period`] apart. Within a segment every point lies on the segment and
//! its velocity and acceleration are parallel to it, so a controller that interpolates between
//! points with linear, cubic or quintic splines stays on the checked segment. At a stop (first
//! point, corners, last point) the acceleration jumps; the point reports 0 there, which keeps
//! spline interpolation on both neighbouring segments. Elsewhere a point reports the acceleration
//! of the phase that starts at it.
//!
//! Before returning, the output is checked with [`Robot::validate_trajectory`] and for consistency
//! (positions are the integral of the velocities); a failure is an internal error and the
//! trajectory is never returned.

use robot::{Robot, RobotError, Trajectory, TrajectoryPoint};

/// Options of the time parameterization.
#[derive(Clone, Debug, PartialEq)]
pub struct TimingOptions {
    /// Fraction of every joint's velocity limit to use, in (0, 1] (MoveIt's velocity scaling).
    pub velocity_scale: f64,
    /// Fraction of every joint's acceleration limit to use, in (0, 1].
    pub acceleration_scale: f64,
    /// Largest time between two points (seconds, > 0).
    pub sample_period: f64,
}

impl Default for TimingOptions {
    fn default() -> Self {
        TimingOptions {
            velocity_scale: 1.0,
            acceleration_scale: 1.0,
            sample_period: 0.1,
        }
    }
}

/// Why a path could not be timed.
#[derive(Debug, thiserror::Error)]
pub enum TimingError {
    /// A waypoint is not a valid configuration (count, finite, limits).
    #[error(transparent)]
    Input(#[from] RobotError),
    /// An option or the path as a whole is unusable.
    #[error("{field}: {message}")]
    Invalid {
        /// The field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The output failed its own check. This is a bug; the trajectory was not returned.
    #[error("internal error: the timed trajectory failed its own check ({0})")]
    Internal(String),
}

/// The most points a timed trajectory may have.
pub const MAX_POINTS: usize = 100_000;

/// Absolute tolerance of the position-integrates-velocity check (rad).
const INTEGRATION_TOLERANCE: f64 = 1e-9;

/// Times `path` (waypoints of the robot's planning group, start first) for `robot`'s limits.
///
/// # Performance
/// Linear in the number of points emitted (about duration / `sample_period` plus three per
/// segment); microseconds for the paths the planner returns.
pub fn time_parameterize(
    robot: &Robot,
    path: &[Vec<f64>],
    opts: &TimingOptions,
) -> Result<Trajectory, TimingError> {
    for (field, v) in [
        ("velocity_scale", opts.velocity_scale),
        ("acceleration_scale", opts.acceleration_scale),
    ] {
        if !(v > 0.0 && v <= 1.0) {
            return Err(TimingError::Invalid {
                field: field.into(),
                message: format!("must be in (0, 1], got {v}"),
            });
        }
    }
    if !(opts.sample_period.is_finite() && opts.sample_period > 0.0) {
        return Err(TimingError::Invalid {
            field: "sample_period".into(),
            message: format!("must be positive and finite, got {}", opts.sample_period),
        });
    }
    if path.is_empty() {
        return Err(TimingError::Invalid {
            field: "path".into(),
            message: "needs at least one waypoint".into(),
        });
    }
    for (i, q) in path.iter().enumerate() {
        robot.validate(&format!("path[{i}]"), q)?;
    }
    let group = robot.group();
    let limits = &group.limits;
    let n = limits.len();
    let rest = || vec![0.0; n];
    let mut points = vec![TrajectoryPoint {
        positions: path[0].clone(),
        velocities: rest(),
        accelerations: rest(),
        time_from_start: 0.0,
    }];
    let mut t0 = 0.0;
    for w in path.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let delta: Vec<f64> = a.iter().zip(b).map(|(x, y)| y - x).collect();
        // Largest path speed and acceleration (in segment fractions per second) all joints allow.
        let (mut vmax, mut amax) = (f64::INFINITY, f64::INFINITY);
        for (d, l) in delta.iter().zip(limits) {
            if *d != 0.0 {
                vmax = vmax.min(opts.velocity_scale * l.velocity / d.abs());
                let acc = l.acceleration.unwrap_or(f64::INFINITY);
                amax = amax.min(opts.acceleration_scale * acc / d.abs());
            }
        }
        if !vmax.is_finite() {
            continue; // A repeated waypoint.
        }
        let profile = Profile::new(vmax, amax);
        // Bounded before anything is allocated: a tiny scaling factor or sample period must not
        // make a trajectory of billions of points.
        let steps = (profile.duration / opts.sample_period).ceil().max(1.0);
        // (A segment adds its samples, the ends of its acceleration and cruise, and its end.)
        if steps + points.len() as f64 + 3.0 > MAX_POINTS as f64 {
            return Err(TimingError::Invalid {
                field: "velocity_scale".into(),
                message: format!(
                    "the trajectory would have more than {MAX_POINTS} points ({:.0} s at {} s \
                     per point; scaling {} / {})",
                    profile.duration,
                    opts.sample_period,
                    opts.velocity_scale,
                    opts.acceleration_scale
                ),
            });
        }
        let steps = steps as usize;
        let mut times: Vec<f64> = (1..steps)
            .map(|k| profile.duration * k as f64 / steps as f64)
            .chain([profile.accel_end, profile.cruise_end])
            .filter(|&t| t > 0.0 && t < profile.duration)
            .collect();
        times.sort_by(f64::total_cmp);
        times.dedup_by(|x, y| (*x - *y).abs() <= 1e-12 * profile.duration.max(1.0));
        for t in times {
            let (s, sd, sdd) = profile.at(t);
            let positions = a
                .iter()
                .zip(&delta)
                .zip(limits)
                .map(|((x, d), l)| (x + s * d).clamp(l.lower, l.upper))
                .collect();
            points.push(TrajectoryPoint {
                positions,
                velocities: delta.iter().map(|d| sd * d).collect(),
                accelerations: delta.iter().map(|d| sdd * d).collect(),
                time_from_start: t0 + t,
            });
        }
        t0 += profile.duration;
        points.push(TrajectoryPoint {
            positions: b.clone(),
            velocities: rest(),
            accelerations: rest(),
            time_from_start: t0,
        });
    }
    let trajectory = Trajectory {
        joint_names: group.joint_names.clone(),
        points,
    };
    self_check(robot, &trajectory)?;
    Ok(trajectory)
}

/// The checks every output passes before it leaves [`time_parameterize`].
fn self_check(robot: &Robot, t: &Trajectory) -> Result<(), TimingError> {
    robot
        .validate_trajectory("trajectory", t)
        .map_err(|e| TimingError::Internal(e.to_string()))?;
    for (i, w) in t.points.windows(2).enumerate() {
        let dt = w[1].time_from_start - w[0].time_from_start;
        for k in 0..w[0].positions.len() {
            let moved = w[1].positions[k] - w[0].positions[k];
            let integrated = 0.5 * (w[0].velocities[k] + w[1].velocities[k]) * dt;
            if (moved - integrated).abs() > INTEGRATION_TOLERANCE {
                return Err(TimingError::Internal(format!(
                    "points {i}..{}: joint {k} moves {moved} rad but its velocities integrate to {integrated}",
                    i + 1
                )));
            }
        }
    }
    Ok(())
}

/// A rest-to-rest speed profile along one segment, parameterised by the fraction s ∈ [0, 1].
#[derive(Clone, Copy, Debug)]
struct Profile {
    accel: f64,
    peak: f64,
    accel_end: f64,
    cruise_end: f64,
    duration: f64,
}

impl Profile {
    fn new(vmax: f64, amax: f64) -> Self {
        if vmax * vmax / amax >= 1.0 {
            // Triangular: the speed limit is never reached.
            let ta = (1.0 / amax).sqrt();
            Profile {
                accel: amax,
                peak: amax * ta,
                accel_end: ta,
                cruise_end: ta,
                duration: 2.0 * ta,
            }
        } else {
            let ta = vmax / amax;
            let tc = (1.0 - vmax * ta) / vmax;
            Profile {
                accel: amax,
                peak: vmax,
                accel_end: ta,
                cruise_end: ta + tc,
                duration: 2.0 * ta + tc,
            }
        }
    }

    /// Fraction, speed and the acceleration of the phase that starts at `t` (0 < t < duration).
    fn at(&self, t: f64) -> (f64, f64, f64) {
        let ta = self.accel_end;
        if t < ta {
            (0.5 * self.accel * t * t, self.accel * t, self.accel)
        } else if t < self.cruise_end {
            let s = 0.5 * self.accel * ta * ta + self.peak * (t - ta);
            (s, self.peak, 0.0)
        } else {
            let r = self.duration - t;
            (1.0 - 0.5 * self.accel * r * r, self.accel * r, -self.accel)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangular_and_trapezoidal_profiles_end_at_rest_at_the_segment_end() {
        for (v, a) in [(10.0, 1.0), (0.5, 1.0), (1.0, 1.0), (2.0, 0.25)] {
            let p = Profile::new(v, a);
            let (s, sd, _) = p.at(p.duration * (1.0 - 1e-12));
            assert!(
                (s - 1.0).abs() < 1e-9 && sd.abs() < 1e-6,
                "{v} {a}: {s} {sd}"
            );
            assert!(p.peak <= v * (1.0 + 1e-12));
            // Continuity at the phase boundaries.
            for tb in [p.accel_end, p.cruise_end] {
                let (s1, v1, _) = p.at(tb - 1e-9);
                let (s2, v2, _) = p.at(tb + 1e-9);
                assert!((s1 - s2).abs() < 1e-8 && (v1 - v2).abs() < 1e-8);
            }
        }
        // 1 = v²/a: the triangle just reaches the speed limit; duration 2/√a.
        let p = Profile::new(1.0, 1.0);
        assert!((p.duration - 2.0).abs() < 1e-12);
        // Trapezoid: v = 0.5, a = 1 → accelerate 0.5 s (s = 0.125), cruise 1.5 s, decelerate 0.5 s.
        let p = Profile::new(0.5, 1.0);
        assert!((p.accel_end - 0.5).abs() < 1e-12 && (p.duration - 2.5).abs() < 1e-12);
    }
}
