//! The hand's geometry around a grasp: how close the robot's hand — every collider on the
//! planning group's last frame (for HIRO the wrist, the palm and the open fingers) — comes to
//! other shapes when its grasp frame is at a pose and along the straight approach into it.
//! The scenario's grasp candidates are filtered with it (a finger must not go into the mug's
//! handle), from the shapes, not from an angle.

use parry3d::shape::SharedShape;
use robot::environment::PreparedObstacle;
use robot::{Iso, Robot};

/// The hand's colliders, posed in the grasp frame.
#[derive(Clone)]
pub struct Hand {
    /// Each collider's pose in the grasp frame, its shape and the radius of its bounding sphere
    /// (centred at the pose's origin, [`robot::collision::RobotCollider::radius`]).
    parts: Vec<(Iso, SharedShape, f64)>,
}

impl std::fmt::Debug for Hand {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Hand")
            .field("parts", &self.parts.len())
            .finish()
    }
}

impl Hand {
    /// The colliders of `robot` that ride on the frame of its planning group's tip link, in the
    /// tip link's (the grasp frame's) coordinates.
    pub fn of(robot: &Robot) -> Hand {
        let chain = robot.chain();
        let tip = robot.group().tip_link;
        let frame = chain.link_frame(tip);
        let inv = chain.link_offset(tip).inverse();
        let parts = robot
            .collision_model()
            .colliders()
            .iter()
            .filter(|c| c.frame == frame)
            .map(|c| (inv * c.offset, c.shape.clone(), c.radius))
            .collect();
        Hand { parts }
    }

    /// Number of colliders.
    pub fn len(&self) -> usize {
        self.parts.len()
    }

    /// Whether the hand has no collider.
    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    /// The grasp frame at `grasp` and at every `step` back along its −z up to `approach`.
    fn poses(grasp: &Iso, approach: f64, step: f64) -> impl Iterator<Item = Iso> + '_ {
        let steps = if approach > 0.0 && step > 0.0 {
            (approach / step).ceil() as usize
        } else {
            0
        };
        (0..=steps).map(move |k| {
            let back = approach * k as f64 / steps.max(1) as f64;
            grasp * Iso::translation(0.0, 0.0, -back)
        })
    }

    /// The smallest distance (metres, 0 when touching) between the hand and `others` with its
    /// grasp frame at `grasp` and at every `step` back along the grasp frame's −z up to
    /// `approach` (the straight approach into the grasp).
    pub fn clearance(
        &self,
        grasp: &Iso,
        approach: f64,
        step: f64,
        others: &[PreparedObstacle],
    ) -> f64 {
        let mut best = f64::INFINITY;
        for at in Self::poses(grasp, approach, step) {
            for (offset, shape, _) in &self.parts {
                for o in others {
                    let d =
                        robot::collision::shape_distance(&(at * offset), shape, &o.pose, &o.shape);
                    best = best.min(d);
                }
            }
        }
        best
    }

    /// Whether [`Hand::clearance`] is at least `d`, for the same poses, answered without the
    /// exact distance of pairs whose bounding spheres are `d` apart (the sphere gap bounds the
    /// distance from below) and stopping at the first pair closer than `d`.
    pub fn is_clear_by(
        &self,
        grasp: &Iso,
        approach: f64,
        step: f64,
        others: &[PreparedObstacle],
        d: f64,
    ) -> bool {
        // Each obstacle's sphere around its box; 1 µm each for parry's single precision.
        let others: Vec<(&PreparedObstacle, nalgebra::Point3<f64>, f64)> = others
            .iter()
            .map(|o| {
                let (lo, hi) = (o.aabb_min, o.aabb_max);
                let c = nalgebra::Point3::from((lo + hi) / 2.0);
                (o, c, (hi - lo).norm() / 2.0 + 1e-6)
            })
            .collect();
        for at in Self::poses(grasp, approach, step) {
            for (offset, shape, radius) in &self.parts {
                let pose = at * offset;
                let c = nalgebra::Point3::from(pose.translation.vector);
                for (o, oc, or) in &others {
                    if (c - oc).norm() - (radius + 1e-6) - or >= d {
                        continue;
                    }
                    if robot::collision::shape_distance(&pose, shape, &o.pose, &o.shape) < d {
                        return false;
                    }
                }
            }
        }
        true
    }
}
