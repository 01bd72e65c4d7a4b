//! Voxelization: which voxels a solid occupies.
//!
//! A voxel is occupied exactly when its cube and the solid share a region of positive volume:
//! touching a face, an edge or a corner does not count. The tests are exact in `f64`:
//! - sphere: the squared distance from the centre to the cube is less than r²;
//! - box (any orientation): the separating-axis test over the 15 axes of two boxes, where touching
//!   projections separate;
//! - cylinder standing upright (axis along the map's z, as every object on a table does): the
//!   height intervals overlap and the disc reaches into the cube's footprint; a tilted cylinder is
//!   tested with parry's GJK in `f32` (exact to about 1e-7 m; touching then counts as overlap).
//!
//! # Performance
//! Only the voxels inside the solid's bounding box are tested; see `docs/PERFORMANCE.md`.

use nalgebra::Vector3;
use robot::model::Primitive;

use crate::grid::{GridSpec, VoxelMap};
use robot::Iso;

/// A primitive placed in the map frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solid {
    /// The shape (URDF conventions: full box sides; cylinder along its +z, centred).
    pub primitive: Primitive,
    /// Pose of the shape's centre in the map frame.
    pub pose: Iso,
}

/// Tolerance for treating a cylinder's axis as vertical.
const UPRIGHT: f64 = 1e-9;

impl Solid {
    /// Axis-aligned bounding box in the map frame.
    pub fn aabb(&self) -> ([f64; 3], [f64; 3]) {
        let c = self.pose.translation.vector;
        let r = self.pose.rotation.to_rotation_matrix();
        let m = r.matrix();
        let half: Vector3<f64> = match self.primitive {
            Primitive::Sphere { radius } => Vector3::repeat(radius),
            Primitive::Box { size } => {
                let h = Vector3::new(size[0], size[1], size[2]) * 0.5;
                m.abs() * h
            }
            Primitive::Cylinder { radius, length } | Primitive::Capsule { radius, length } => {
                // Extent of a disc of radius r with normal n along axis a: r·sqrt(1 − n_a²).
                let n = m.column(2);
                let cap = if matches!(self.primitive, Primitive::Capsule { .. }) {
                    radius
                } else {
                    0.0
                };
                Vector3::from_fn(|a, _| {
                    0.5 * length * n[a].abs() + radius * (1.0 - n[a] * n[a]).max(0.0).sqrt() + cap
                })
            }
        };
        ((c - half).into(), (c + half).into())
    }

    /// Whether the solid and the axis-aligned cube `[min, min + side]` share positive volume.
    pub fn overlaps_cube(&self, min: [f64; 3], side: f64) -> bool {
        let lo = Vector3::from(min);
        let hi = lo + Vector3::repeat(side);
        match self.primitive {
            Primitive::Sphere { radius } => {
                let c = self.pose.translation.vector;
                sq_dist_point_box(&c, &lo, &hi) < radius * radius
            }
            Primitive::Box { size } => box_overlaps_aabb(
                &self.pose,
                &(Vector3::new(size[0], size[1], size[2]) * 0.5),
                &lo,
                &hi,
            ),
            Primitive::Cylinder { radius, length } => {
                let axis = self.pose.rotation * Vector3::z();
                if (axis.z.abs() - 1.0).abs() <= UPRIGHT {
                    let c = self.pose.translation.vector;
                    let (z0, z1) = (c.z - 0.5 * length, c.z + 0.5 * length);
                    let z_overlap = z0 < hi.z && z1 > lo.z;
                    let dx = (lo.x - c.x).max(c.x - hi.x).max(0.0);
                    let dy = (lo.y - c.y).max(c.y - hi.y).max(0.0);
                    z_overlap && dx * dx + dy * dy < radius * radius
                } else {
                    parry_overlap(self, &lo, side)
                }
            }
            Primitive::Capsule { .. } => parry_overlap(self, &lo, side),
        }
    }
}

fn parry_overlap(solid: &Solid, lo: &Vector3<f64>, side: f64) -> bool {
    let (shape, corr) = robot::math::parry_shape(&solid.primitive);
    let cube = robot::math::parry_shape(&Primitive::Box { size: [side; 3] }).0;
    let centre = lo + Vector3::repeat(0.5 * side);
    let cube_pose = Iso::translation(centre.x, centre.y, centre.z);
    parry3d::query::intersection_test(
        &robot::math::to_parry(&(solid.pose * corr)),
        shape.as_ref(),
        &robot::math::to_parry(&cube_pose),
        cube.as_ref(),
    )
    .unwrap_or(true)
}

#[inline]
fn sq_dist_point_box(c: &Vector3<f64>, lo: &Vector3<f64>, hi: &Vector3<f64>) -> f64 {
    let d = Vector3::from_fn(|a, _| (lo[a] - c[a]).max(c[a] - hi[a]).max(0.0));
    d.norm_squared()
}

/// Separating-axis test between an oriented box (`pose`, half extents `h`) and an axis-aligned box;
/// `true` only for positive-volume overlap.
fn box_overlaps_aabb(pose: &Iso, h: &Vector3<f64>, lo: &Vector3<f64>, hi: &Vector3<f64>) -> bool {
    let r = pose.rotation.to_rotation_matrix();
    let a = r.matrix(); // columns: the box axes in the map frame
    let hb = (hi - lo) * 0.5;
    let d = pose.translation.vector - (lo + hb);
    let overlaps_on = |l: &Vector3<f64>| {
        let ra = (0..3).map(|j| h[j] * a.column(j).dot(l).abs()).sum::<f64>();
        let rb = (0..3).map(|i| hb[i] * l[i].abs()).sum::<f64>();
        d.dot(l).abs() < ra + rb
    };
    for i in 0..3 {
        if !overlaps_on(&Vector3::ith(i, 1.0)) || !overlaps_on(&a.column(i).into()) {
            return false;
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            let col: Vector3<f64> = a.column(j).into();
            let c: Vector3<f64> = Vector3::<f64>::ith(i, 1.0).cross(&col);
            // Parallel edges give no axis; the face axes already cover that case.
            if c.norm_squared() > 1e-18 && !overlaps_on(&c) {
                return false;
            }
        }
    }
    true
}

/// Occupies every voxel of `map` that overlaps one of `solids`.
pub fn rasterize_into(map: &mut VoxelMap, solids: &[Solid]) {
    let spec = map.spec();
    for s in solids {
        let (lo, hi) = s.aabb();
        let Some(range) = voxel_range(&spec, lo, hi) else {
            continue;
        };
        for k in range[0][2]..range[1][2] {
            for j in range[0][1]..range[1][1] {
                for i in range[0][0]..range[1][0] {
                    let idx = spec.index(i, j, k);
                    if !map.get(idx) && s.overlaps_cube(spec.voxel_min([i, j, k]), spec.voxel) {
                        map.set(idx);
                    }
                }
            }
        }
    }
}

/// The voxel index range `[start, end)` per axis that a box `[lo, hi]` can overlap, or `None`
/// when it misses the grid.
fn voxel_range(spec: &GridSpec, lo: [f64; 3], hi: [f64; 3]) -> Option<[[usize; 3]; 2]> {
    let mut r = [[0usize; 3]; 2];
    for a in 0..3 {
        let n = spec.dims[a] as f64;
        let f0 = ((lo[a] - spec.origin[a]) / spec.voxel).floor().max(0.0);
        let f1 = ((hi[a] - spec.origin[a]) / spec.voxel).ceil().min(n);
        if f0.partial_cmp(&f1) != Some(std::cmp::Ordering::Less) {
            return None;
        }
        r[0][a] = f0 as usize;
        r[1][a] = f1 as usize;
    }
    Some(r)
}

/// A fresh map of `solids`.
pub fn rasterize(spec: GridSpec, solids: &[Solid]) -> VoxelMap {
    let mut map = VoxelMap::new(spec);
    rasterize_into(&mut map, solids);
    map
}
