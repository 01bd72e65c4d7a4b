//! The reference HIRO description in `../shared` (development aids only: never committed, nothing
//! derived from it is committed except the numbers we measure).

#![allow(dead_code, clippy::unwrap_used)]
use std::path::{Path, PathBuf};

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

/// Every `positions-array` of a COLLADA file, as points (the reference meshes do not share
/// vertices: consecutive triples are triangles).
pub fn dae_vertices(path: &Path) -> Vec<[f64; 3]> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut out = Vec::new();
    let mut rest = text.as_str();
    while let Some(i) = rest.find("<float_array") {
        rest = &rest[i..];
        let head_end = rest.find('>').unwrap();
        let body_end = rest.find("</float_array>").unwrap();
        if rest[..head_end].contains("positions-array") {
            let nums: Vec<f64> = rest[head_end + 1..body_end]
                .split_whitespace()
                .map(|v| v.parse().unwrap())
                .collect();
            out.extend(nums.chunks(3).map(|c| [c[0], c[1], c[2]]));
        }
        rest = &rest[body_end..];
    }
    out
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
    let v = dae_vertices(&path);
    let p: Vec<[f64; 3]> = v
        .iter()
        .map(|p| {
            let q = origin * nalgebra::Point3::new(p[0], p[1], p[2]);
            [q.x, q.y, q.z]
        })
        .collect();
    Some(p.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect())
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
