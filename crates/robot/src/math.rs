//! Math types and the one place where precisions and representations are converted.
//!
//! Kinematics runs in `f64` (nalgebra); parry3d runs in `f32`. Every conversion between the two, and
//! between our wire representation of a pose (position + quaternion `x, y, z, w`, as in
//! `geometry_msgs/Pose`) and nalgebra, lives here.
//!
//! **Architecture Invariant:** no other module calls `cast::<f32>()` or builds a parry isometry.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{Result, RobotError};

/// An `f64` rigid transform (kinematics precision).
pub type Iso = Isometry3<f64>;
/// An `f32` rigid transform (collision precision).
pub type Iso32 = parry3d::math::Isometry<f32>;

/// How far a quaternion's norm may be from 1 before it is rejected.
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;

/// A pose as it travels in files and over the wire: metres, and a unit quaternion `[x, y, z, w]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position `[x, y, z]` in metres.
    pub position: [f64; 3],
    /// Orientation as a unit quaternion `[x, y, z, w]`.
    pub orientation: [f64; 4],
}

impl Pose {
    /// The identity pose.
    pub const IDENTITY: Pose = Pose {
        position: [0.0; 3],
        orientation: [0.0, 0.0, 0.0, 1.0],
    };

    /// Converts to an isometry, checking that every number is finite and the quaternion is unit
    /// (within [`QUATERNION_NORM_TOLERANCE`]; it is then normalised). `field` names the pose in errors.
    pub fn to_iso(&self, field: &str) -> Result<Iso> {
        for (i, v) in self.position.iter().enumerate() {
            check_finite(&format!("{field}.position[{i}]"), *v)?;
        }
        for (i, v) in self.orientation.iter().enumerate() {
            check_finite(&format!("{field}.orientation[{i}]"), *v)?;
        }
        let [x, y, z, w] = self.orientation;
        let q = Quaternion::new(w, x, y, z);
        let norm = q.norm();
        if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
            return Err(RobotError::NonUnitQuaternion {
                field: format!("{field}.orientation"),
                norm,
            });
        }
        let [px, py, pz] = self.position;
        Ok(Iso::from_parts(
            Translation3::new(px, py, pz),
            UnitQuaternion::from_quaternion(q),
        ))
    }

    /// The pose of an isometry.
    pub fn from_iso(iso: &Iso) -> Pose {
        let t = iso.translation.vector;
        let q = iso.rotation.quaternion();
        Pose {
            position: [t.x, t.y, t.z],
            orientation: [q.i, q.j, q.k, q.w],
        }
    }
}

/// Like [`check_finite`], building the field name only when the value is not finite (for hot
/// loops).
pub fn check_finite_lazy(field: impl FnOnce() -> String, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(RobotError::NonFinite {
            field: field(),
            value,
        })
    }
}

/// Fails with [`RobotError::NonFinite`] unless `value` is finite.
pub fn check_finite(field: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(RobotError::NonFinite {
            field: field.to_string(),
            value,
        })
    }
}

/// Builds an isometry from URDF `xyz` and `rpy` (fixed-axis roll, pitch, yaw).
pub fn iso_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Iso {
    Iso::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

/// Converts a kinematics isometry to parry's precision.
#[inline]
pub fn to_parry(iso: &Iso) -> Iso32 {
    iso.cast::<f32>()
}

/// Builds the parry shape of a primitive and the correction from the primitive's frame to the
/// parry shape's frame. parry's cylinder runs along +y; URDF and MoveIt cylinders run along +z,
/// so a cylinder gets a +90° rotation about x. Every other shape needs none.
pub fn parry_shape(p: &crate::model::Primitive) -> (parry3d::shape::SharedShape, Iso) {
    use crate::model::Primitive;
    use parry3d::shape::SharedShape;
    match *p {
        Primitive::Box { size } => (
            SharedShape::cuboid(
                0.5 * size[0] as f32,
                0.5 * size[1] as f32,
                0.5 * size[2] as f32,
            ),
            Iso::identity(),
        ),
        Primitive::Sphere { radius } => (SharedShape::ball(radius as f32), Iso::identity()),
        Primitive::Capsule { radius, length } => (
            SharedShape::capsule_z(0.5 * length as f32, radius as f32),
            Iso::identity(),
        ),
        Primitive::Cylinder { radius, length } => (
            SharedShape::cylinder(0.5 * length as f32, radius as f32),
            Iso::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2),
        ),
    }
}

/// The parry shape of a primitive grown by `margin` in every direction (same frame convention as
/// [`parry_shape`]), or `None` when `margin` is 0.
pub fn grown_shape(
    p: &crate::model::Primitive,
    margin: f64,
) -> Option<parry3d::shape::SharedShape> {
    use crate::model::Primitive;
    use parry3d::shape::SharedShape;
    if margin <= 0.0 {
        return None;
    }
    let m = margin as f32;
    Some(match *p {
        Primitive::Box { size } => SharedShape::round_cuboid(
            0.5 * size[0] as f32,
            0.5 * size[1] as f32,
            0.5 * size[2] as f32,
            m,
        ),
        Primitive::Sphere { radius } => SharedShape::ball(radius as f32 + m),
        Primitive::Capsule { radius, length } => {
            SharedShape::capsule_z(0.5 * length as f32, radius as f32 + m)
        }
        Primitive::Cylinder { radius, length } => {
            SharedShape::round_cylinder(0.5 * length as f32, radius as f32, m)
        }
    })
}

/// The world-space axis-aligned box of a parry shape at `pose`, in `f64`.
pub fn parry_aabb(shape: &parry3d::shape::SharedShape, pose: &Iso) -> (Vector3<f64>, Vector3<f64>) {
    let aabb = shape.compute_aabb(&to_parry(pose));
    (
        aabb.mins.coords.cast::<f64>(),
        aabb.maxs.coords.cast::<f64>(),
    )
}

/// The convex hull of points (parry's, in its `f32`), or `None` when they span no volume.
pub fn convex_hull(points: &[[f64; 3]]) -> Option<crate::mesh::ConvexPart> {
    let pts: Vec<parry3d::math::Point<f32>> = points
        .iter()
        .map(|p| parry3d::math::Point::new(p[0] as f32, p[1] as f32, p[2] as f32))
        .collect();
    let (v, t) = parry3d::transformation::try_convex_hull(&pts).ok()?;
    let part = crate::mesh::ConvexPart {
        points: v
            .iter()
            .map(|p| [f64::from(p.x), f64::from(p.y), f64::from(p.z)])
            .collect(),
        triangles: t,
    };
    (part.points.len() >= 4 && part.triangles.len() >= 4 && part.volume() > 0.0).then_some(part)
}

/// A convex decomposition of a triangle mesh by parry's VHACD (at most `max_parts` parts; each
/// the exact hull of the mesh triangles of its part).
pub fn convex_decomposition(
    points: &[[f64; 3]],
    triangles: &[[u32; 3]],
    max_parts: u32,
) -> Vec<crate::mesh::ConvexPart> {
    use parry3d::transformation::vhacd::{VHACD, VHACDParameters};
    let pts: Vec<parry3d::math::Point<f32>> = points
        .iter()
        .map(|p| parry3d::math::Point::new(p[0] as f32, p[1] as f32, p[2] as f32))
        .collect();
    let params = VHACDParameters {
        max_convex_hulls: max_parts.max(1),
        ..VHACDParameters::default()
    };
    let v = VHACD::decompose(&params, &pts, triangles, true);
    v.compute_exact_convex_hulls(&pts, triangles)
        .into_iter()
        .filter_map(|(hp, _)| {
            convex_hull(
                &hp.iter()
                    .map(|p| [f64::from(p.x), f64::from(p.y), f64::from(p.z)])
                    .collect::<Vec<_>>(),
            )
        })
        .collect()
}

/// A convex part as a collider of link `link`: its pose in the mesh frame (at its centre), its
/// parry shape about that centre, and its bounding radius.
pub fn convex_part_collider(
    part: &crate::mesh::ConvexPart,
    link: &str,
) -> crate::Result<(Iso, parry3d::shape::SharedShape, f64)> {
    let centre = part.centre();
    let shape = convex_shape(part, centre).ok_or_else(|| {
        crate::RobotError::Model(format!(
            "link `{link}`: a convex part of its mesh is degenerate"
        ))
    })?;
    Ok((
        Iso::translation(centre[0], centre[1], centre[2]),
        shape,
        part.radius_about(centre),
    ))
}

/// The parry shape of a convex part, its points relative to `centre`.
pub fn convex_shape(
    part: &crate::mesh::ConvexPart,
    centre: [f64; 3],
) -> Option<parry3d::shape::SharedShape> {
    let pts: Vec<parry3d::math::Point<f32>> = part
        .points
        .iter()
        .map(|p| {
            parry3d::math::Point::new(
                (p[0] - centre[0]) as f32,
                (p[1] - centre[1]) as f32,
                (p[2] - centre[2]) as f32,
            )
        })
        .collect();
    parry3d::shape::SharedShape::convex_mesh(pts, &part.triangles)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_round_trip_and_validation() {
        let iso = iso_from_xyz_rpy([0.1, -0.2, 0.3], [0.3, -0.2, 1.0]);
        let pose = Pose::from_iso(&iso);
        let back = pose.to_iso("pose").unwrap();
        assert!((back.translation.vector - iso.translation.vector).norm() < 1e-12);
        assert!(back.rotation.angle_to(&iso.rotation) < 1e-12);

        let bad = Pose {
            position: [0.0, f64::NAN, 0.0],
            orientation: [0.0, 0.0, 0.0, 1.0],
        };
        let err = bad.to_iso("goal").unwrap_err().to_string();
        assert!(err.contains("goal.position[1]"), "{err}");

        let bad = Pose {
            position: [0.0; 3],
            orientation: [0.0, 0.0, 0.0, 2.0],
        };
        let err = bad.to_iso("goal").unwrap_err().to_string();
        assert!(
            err.contains("goal.orientation") && err.contains("unit norm"),
            "{err}"
        );
    }
}
