//! Inverse kinematics of the grasp frame for the planning group.
//!
//! Levenberg–Marquardt on the 6-D pose error (position in metres, orientation as the rotation
//! vector of `R_target · Rᵀ`), with the damping adapted per step, every step clamped to the joint
//! limits, and seeded random restarts inside the limits. A solution is accepted within
//! [`IkOptions::position_tolerance`] and [`IkOptions::orientation_tolerance`] (defaults 0.1 mm and
//! 0.1°). Up to [`IkOptions::max_solutions`] solutions are returned, pairwise distinct by more than
//! [`IkOptions::distinct_threshold`] in some joint; optionally only collision-free ones.
//!
//! With [`IkOptions::bounds`] (a goal with tolerances, like TRAC-IK's bounds), the error is
//! only what lies outside them — the position error beyond a sphere, each component of the
//! rotation vector (target frame) beyond its axis tolerance —, so a solution is any
//! configuration whose pose is within the tolerances (to the accepted errors above).
//!
//! # Performance
//! One iteration is a group forward kinematics, a 6 × 7 Jacobian and a 6 × 6 Cholesky solve; a
//! restart typically converges in 10–30 iterations. See `docs/PERFORMANCE.md`.

use nalgebra::{Matrix6, Matrix6xX, Vector6};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::collision::CollisionWorld;
use crate::error::Result;
use crate::math::Iso;
use crate::robot::Robot;

/// Options of an IK query.
#[derive(Clone, Debug)]
pub struct IkOptions {
    /// Stop after this many distinct solutions.
    pub max_solutions: usize,
    /// Number of starts (the first from `initial` if given, the rest random).
    pub attempts: usize,
    /// Iterations per start.
    pub iterations: usize,
    /// Accepted position error, metres.
    pub position_tolerance: f64,
    /// Accepted orientation error, radians.
    pub orientation_tolerance: f64,
    /// Two solutions are distinct when some joint differs by more than this (radians).
    pub distinct_threshold: f64,
    /// Seed of the random restarts.
    pub seed: u64,
    /// Optional first start (group values).
    pub initial: Option<Vec<f64>>,
    /// Optional deadline: no new start begins after it (a start in progress finishes, which takes
    /// at most `iterations` steps).
    pub deadline: Option<std::time::Instant>,
    /// Optional tolerances of the target: any pose within them is a solution.
    pub bounds: Option<IkBounds>,
}

/// Tolerances of an IK target.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct IkBounds {
    /// Radius of the sphere about the target position (metres).
    pub position: f64,
    /// Largest absolute component of the rotation vector from the target orientation to the
    /// solution's, in the target frame, per axis (radians).
    pub orientation: [f64; 3],
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            max_solutions: 1,
            attempts: 64,
            iterations: 100,
            position_tolerance: 1e-4,
            orientation_tolerance: 0.1f64.to_radians(),
            distinct_threshold: 0.1,
            seed: 0,
            initial: None,
            deadline: None,
            bounds: None,
        }
    }
}

/// One IK solution.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IkSolution {
    /// Group joint values.
    pub joints: Vec<f64>,
    /// Remaining position error, metres.
    pub position_error: f64,
    /// Remaining orientation error, radians.
    pub orientation_error: f64,
}

/// Solves IK for the grasp frame of `robot` at `target` (root frame). When `world` is given, only
/// collision-free solutions are returned. An empty vector means no solution was found within the
/// attempts.
pub fn solve(
    robot: &Robot,
    target: &Iso,
    opts: &IkOptions,
    world: Option<&CollisionWorld>,
) -> Result<Vec<IkSolution>> {
    for (i, v) in target.translation.vector.iter().enumerate() {
        crate::math::check_finite(&format!("target.position[{i}]"), *v)?;
    }
    if let Some(init) = &opts.initial {
        robot.validate("initial", init)?;
    }
    let n = robot.dof();
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let mut solutions: Vec<IkSolution> = Vec::new();
    let mut scratch = world.map(CollisionWorld::scratch);
    let mut ws = Workspace::new(robot);
    for attempt in 0..opts.attempts {
        if solutions.len() >= opts.max_solutions
            || opts
                .deadline
                .is_some_and(|d| std::time::Instant::now() >= d)
        {
            break;
        }
        let start: Vec<f64> = match (&opts.initial, attempt) {
            (Some(init), 0) => init.clone(),
            _ => robot.random_configuration(&mut rng),
        };
        let Some(sol) = ws.descend(robot, target, start, opts, opts.bounds.as_ref()) else {
            continue;
        };
        if solutions.iter().any(|s| {
            s.joints
                .iter()
                .zip(&sol.joints)
                .all(|(a, b)| (a - b).abs() <= opts.distinct_threshold)
        }) {
            continue;
        }
        if let (Some(w), Some(s)) = (world, scratch.as_mut())
            && !w.is_valid_unchecked(&sol.joints, s)
        {
            continue;
        }
        solutions.push(sol);
    }
    debug_assert!(solutions.iter().all(|s| s.joints.len() == n));
    Ok(solutions)
}

struct Workspace {
    frames: Vec<Iso>,
    jac: Matrix6xX<f64>,
}

/// Characteristic length that puts orientation errors (rad) on the scale of position errors (m).
const ORIENTATION_WEIGHT: f64 = 0.1;

impl Workspace {
    fn new(robot: &Robot) -> Self {
        Workspace {
            frames: vec![Iso::identity(); robot.chain().frame_count()],
            jac: Matrix6xX::zeros(robot.dof()),
        }
    }

    fn error(
        &mut self,
        robot: &Robot,
        target: &Iso,
        q: &[f64],
        bounds: Option<&IkBounds>,
    ) -> Vector6<f64> {
        let chain = robot.chain();
        chain.frames_into(q, &mut self.frames);
        let tip = chain.link_pose(&self.frames, robot.group().tip_link);
        let mut dp = target.translation.vector - tip.translation.vector;
        let Some(b) = bounds else {
            let dr = (target.rotation * tip.rotation.inverse()).scaled_axis();
            return Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z);
        };
        // Only what lies outside the tolerances: the position beyond the sphere, each
        // rotation-vector component (target frame) beyond its bound. `R_t · R_tipᵀ` is
        // `R_t exp(−v) R_tᵀ` for `v` = log(R_tᵀ R_tip), so its rotation vector is `−R_t v`.
        let n = dp.norm();
        dp *= if n > b.position {
            (n - b.position) / n
        } else {
            0.0
        };
        let v = (target.rotation.inverse() * tip.rotation).scaled_axis();
        let outside = nalgebra::Vector3::from_fn(|i, _| {
            v[i].signum() * (v[i].abs() - b.orientation[i]).max(0.0)
        });
        let dr = -(target.rotation * outside);
        Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
    }

    fn cost(e: &Vector6<f64>) -> f64 {
        e.fixed_rows::<3>(0).norm_squared()
            + (ORIENTATION_WEIGHT * e.fixed_rows::<3>(3).norm()).powi(2)
    }

    fn descend(
        &mut self,
        robot: &Robot,
        target: &Iso,
        mut q: Vec<f64>,
        opts: &IkOptions,
        bounds: Option<&IkBounds>,
    ) -> Option<IkSolution> {
        let limits = &robot.group().limits;
        let n = q.len();
        let mut lambda = 1e-3;
        let mut e = self.error(robot, target, &q, bounds);
        let mut cost = Self::cost(&e);
        let w = Vector6::new(
            1.0,
            1.0,
            1.0,
            ORIENTATION_WEIGHT,
            ORIENTATION_WEIGHT,
            ORIENTATION_WEIGHT,
        );
        let mut trial = vec![0.0; n];
        let mut jw = vec![0.0; 6 * n];
        let mut dq = vec![0.0; n];
        for _ in 0..opts.iterations {
            let pe = e.fixed_rows::<3>(0).norm();
            let oe = e.fixed_rows::<3>(3).norm();
            if pe <= opts.position_tolerance && oe <= opts.orientation_tolerance {
                return Some(IkSolution {
                    joints: q,
                    position_error: pe,
                    orientation_error: oe,
                });
            }
            // Jacobian at q (frames were filled by the last call to `error` at q).
            robot
                .chain()
                .jacobian_into(&self.frames, robot.group().tip_link, &mut self.jac);
            // Weighted Jacobian, row-major in `jw` (no allocation per iteration).
            for r in 0..6 {
                for c in 0..n {
                    jw[r * n + c] = w[r] * self.jac[(r, c)];
                }
            }
            let ew = e.component_mul(&w);
            // dq = Jwᵀ (Jw Jwᵀ + λ I)⁻¹ ew
            let jjt =
                Matrix6::from_fn(|r, c| (0..n).map(|k| jw[r * n + k] * jw[c * n + k]).sum::<f64>());
            let mut improved = false;
            for _ in 0..8 {
                let a = jjt + Matrix6::identity() * lambda;
                let Some(chol) = a.cholesky() else {
                    lambda *= 10.0;
                    continue;
                };
                let y = chol.solve(&ew);
                for (k, d) in dq.iter_mut().enumerate() {
                    *d = (0..6).map(|r| jw[r * n + k] * y[r]).sum();
                }
                let scale = (0.5 / dq.iter().fold(0.0f64, |m, d| m.max(d.abs()))).min(1.0);
                for k in 0..n {
                    trial[k] = (q[k] + scale * dq[k]).clamp(limits[k].lower, limits[k].upper);
                }
                let et = self.error(robot, target, &trial, bounds);
                let ct = Self::cost(&et);
                if ct < cost {
                    q.copy_from_slice(&trial);
                    e = et;
                    cost = ct;
                    lambda = (lambda * 0.3).max(1e-9);
                    improved = true;
                    break;
                }
                lambda *= 10.0;
            }
            if !improved {
                break;
            }
            // `frames` already hold the accepted q: the last `error` call evaluated it.
        }
        let pe = e.fixed_rows::<3>(0).norm();
        let oe = e.fixed_rows::<3>(3).norm();
        (pe <= opts.position_tolerance && oe <= opts.orientation_tolerance).then_some(IkSolution {
            joints: q,
            position_error: pe,
            orientation_error: oe,
        })
    }
}
