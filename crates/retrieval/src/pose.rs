//! The pose filter of the paper (Eq. 2–4): a stored goal hand pose (R_D, d) is usable for a
//! requested one (R_G, g) when `l = |d − g| < l_t` and, with `R = R_Gᵀ R_D`, each diagonal
//! element's arccos is below `θ_t`.

use robot::Iso;
use serde::{Deserialize, Serialize};

/// Thresholds of the pose filter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseFilter {
    /// `l_t`, metres (paper: 3 mm).
    pub distance: f64,
    /// `θ_t`, radians (paper: 5°).
    pub angle: f64,
}

impl Default for PoseFilter {
    fn default() -> Self {
        PoseFilter {
            distance: 0.003,
            angle: 5f64.to_radians(),
        }
    }
}

/// Whether a stored goal pose `stored` passes the filter for the requested `goal` (Eq. 2–4,
/// strict inequalities as in the paper).
pub fn pose_filter_accepts(filter: &PoseFilter, goal: &Iso, stored: &Iso) -> bool {
    let l = (stored.translation.vector - goal.translation.vector).norm();
    // (A NaN distance fails this comparison too.)
    if l.partial_cmp(&filter.distance) != Some(std::cmp::Ordering::Less) {
        return false;
    }
    let r = goal.rotation.to_rotation_matrix().matrix().transpose()
        * stored.rotation.to_rotation_matrix().matrix();
    // (Clamped into arccos's domain: rounding can put a diagonal element just above 1.)
    (0..3).all(|i| r[(i, i)].clamp(-1.0, 1.0).acos() < filter.angle)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion, Vector3};

    #[test]
    fn accepts_and_rejects_at_the_thresholds() {
        let f = PoseFilter::default();
        let g = Iso::from_parts(
            Translation3::new(0.3, 0.15, -0.035),
            UnitQuaternion::from_euler_angles(0.2, -1.0, 0.4),
        );
        let moved =
            |dx: f64| Iso::from_parts(Translation3::new(0.3 + dx, 0.15, -0.035), g.rotation);
        assert!(pose_filter_accepts(&f, &g, &g));
        assert!(pose_filter_accepts(&f, &g, &moved(0.003 - 1e-9)));
        assert!(!pose_filter_accepts(&f, &g, &moved(0.003 + 1e-9)));
        // A rotation by θ about one axis moves two diagonal elements to cos θ.
        let turned = |deg: f64| {
            Iso::from_parts(
                g.translation,
                g.rotation * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), deg.to_radians()),
            )
        };
        assert!(pose_filter_accepts(&f, &g, &turned(4.999)));
        assert!(!pose_filter_accepts(&f, &g, &turned(5.001)));
    }
}
