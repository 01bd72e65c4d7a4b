//! The reference HIRO description in `../shared` (development aids only: never committed, nothing
//! derived from it is committed except the numbers we measure).

#![allow(dead_code, clippy::unwrap_used)]
use std::path::PathBuf;

use robot::model::{Geometry, RobotModel};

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
    let Some(Geometry::Mesh {
        origin, filename, ..
    }) = reference.links()[r].collision.first()
    else {
        return None;
    };
    let path = urdf()
        .parent()
        .unwrap()
        .join(filename.trim_start_matches("package://hironx_moveit_config/models/"));
    let (points, triangles) = robot::mesh::load_triangles(&path, [1.0; 3]).unwrap();
    let at = |i: u32| {
        let p = points[i as usize];
        let q = origin * nalgebra::Point3::new(p[0], p[1], p[2]);
        [q.x, q.y, q.z]
    };
    Some(
        triangles
            .iter()
            .map(|t| [at(t[0]), at(t[1]), at(t[2])])
            .collect(),
    )
}

/// The reference collision mesh of `link` as a parry trimesh in the link frame (triangles as
/// they are in the file, not closed), or `None` when the reference has no mesh for it.
pub fn trimesh(reference: &RobotModel, link: &str) -> Option<parry3d::shape::TriMesh> {
    let tris = link_triangles(reference, link)?;
    let pts: Vec<parry3d::math::Point<f32>> = tris
        .iter()
        .flatten()
        .map(|p| parry3d::math::Point::new(p[0] as f32, p[1] as f32, p[2] as f32))
        .collect();
    let idx: Vec<[u32; 3]> = (0..pts.len() as u32 / 3)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    parry3d::shape::TriMesh::new(pts, idx).ok()
}
