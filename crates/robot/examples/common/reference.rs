//! The reference HIRO description in `../shared` (development aids only: never committed, nothing
//! derived from it is committed except the numbers we measure).

#![allow(dead_code, clippy::unwrap_used)]
use std::path::PathBuf;

use robot::model::RobotModel;

/// `../shared/reference/hiro/rtmros_hironx/hironx_moveit_config/models/HiroNX.urdf`.
pub fn urdf() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(
        "../../../shared/reference/hiro/rtmros_hironx/hironx_moveit_config/models/HiroNX.urdf",
    )
}

/// The repository's `assets/`, or `AAD_ASSETS_DIR` when set (to try geometry in a copy).
pub fn assets() -> PathBuf {
    std::env::var_os("AAD_ASSETS_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets")))
}

/// The triangles of the reference collision mesh of `link`, in the link frame (after the
/// reference `<collision><origin>`), or `None` when the reference has no mesh for it.
pub fn link_triangles(reference: &RobotModel, link: &str) -> Option<Vec<[[f64; 3]; 3]>> {
    let r = reference.link_id(link).ok()?;
    let urdf = urdf();
    let models = urdf.parent().unwrap();
    // `package://hironx_moveit_config/...`: the package is two folders up from the URDF.
    let packages = robot::mesh::PackagePath::new(vec![models.join("../..")]);
    reference.mesh_triangles(r, models, &packages).unwrap()
}

/// The reference collision mesh of `link` as a parry trimesh in the link frame, or `None` when
/// the reference has no mesh for it.
pub fn trimesh(reference: &RobotModel, link: &str) -> Option<parry3d::shape::TriMesh> {
    robot::mesh::parry_trimesh(&link_triangles(reference, link)?)
}

/// The primitives of `link` in our `model`: name (`#i` when unnamed), pose in the link frame (of
/// the parry shape), parry shape.
pub fn primitives(
    model: &RobotModel,
    link: &str,
) -> Vec<(String, robot::math::Iso, parry3d::shape::SharedShape)> {
    level_primitives(model, link, false)
}

/// [`primitives`] of the first level, or of the refined level (`refined`).
pub fn level_primitives(
    model: &RobotModel,
    link: &str,
    refined: bool,
) -> Vec<(String, robot::math::Iso, parry3d::shape::SharedShape)> {
    let Ok(l) = model.link_id(link) else {
        return Vec::new();
    };
    let link = &model.links()[l];
    if refined {
        &link.refined
    } else {
        &link.collision
    }
    .iter()
    .enumerate()
    .filter_map(|(i, g)| match g {
        robot::model::Geometry::Primitive {
            name,
            origin,
            shape,
        } => {
            let (s, local) = robot::math::parry_shape(shape);
            Some((name.clone().unwrap_or(format!("#{i}")), origin * local, s))
        }
        robot::model::Geometry::Mesh { .. } => None,
    })
    .collect()
}
