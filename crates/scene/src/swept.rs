//! The voxels a robot sweeps along a joint-space path: what the retrieval engine's `swept` mode
//! compares with the current scene, precomputed once per stored trajectory.
//!
//! The path is sampled so that no point of any collision primitive travels more than `step`
//! between two samples (`robot::collision::motion_steps`); at every sample each primitive is
//! rasterized grown by `step / 2`, so everything the robot passes through between samples is
//! covered too. The map is conservative: it may include voxels the robot only comes near.
//!
//! # Performance
//! Dominated by the rasterization of the primitives that reach the voxel space at each sample;
//! see `docs/PERFORMANCE.md`.

use std::sync::Arc;

use robot::Robot;
use robot::collision::motion_steps;
use robot::model::Primitive;

use crate::error::{Result, SceneError};
use crate::grid::VoxelMap;
use crate::rasterize::{Solid, rasterize_into};
use crate::scenario::Scenario;

/// A primitive grown by `m` in every direction (a superset of the Minkowski sum with a ball).
fn grown(p: Primitive, m: f64) -> Primitive {
    match p {
        Primitive::Box { size } => Primitive::Box {
            size: [size[0] + 2.0 * m, size[1] + 2.0 * m, size[2] + 2.0 * m],
        },
        Primitive::Sphere { radius } => Primitive::Sphere { radius: radius + m },
        Primitive::Cylinder { radius, length } => Primitive::Cylinder {
            radius: radius + m,
            length: length + 2.0 * m,
        },
        Primitive::Capsule { radius, length } => Primitive::Capsule {
            radius: radius + m,
            length,
        },
    }
}

/// The voxels of the scenario's grid swept by `robot`'s collision primitives along `path`
/// (group configurations, straight joint-space segments between them), sampled at `step` metres.
pub fn swept_map(
    sc: &Scenario,
    robot: &Arc<Robot>,
    path: &[Vec<f64>],
    step: f64,
) -> Result<VoxelMap> {
    if !(step.is_finite() && step > 0.0) {
        return Err(SceneError::OutOfRange {
            field: "step".into(),
            message: format!("must be positive and finite, got {step}"),
        });
    }
    for (i, q) in path.iter().enumerate() {
        robot.validate(&format!("path[{i}]"), q)?;
    }
    let spec = sc.grid()?;
    let mut map = VoxelMap::new(spec);
    let chain = robot.chain();
    let colliders = robot.collision_model().colliders();
    let corrections: Vec<_> = colliders
        .iter()
        .map(|c| c.offset * robot::math::parry_shape(&c.primitive).1.inverse())
        .collect();
    let to_map = sc.table_pose().inverse();
    let mut frames = vec![robot::Iso::identity(); chain.frame_count()];
    let mut bound_frames = Vec::new();
    let mut solids = Vec::with_capacity(colliders.len());
    let mut sample = |q: &[f64], map: &mut VoxelMap| {
        chain.frames_into(q, &mut frames);
        solids.clear();
        for (c, corr) in colliders.iter().zip(&corrections) {
            solids.push(Solid {
                primitive: grown(c.primitive, 0.5 * step),
                pose: to_map * frames[c.frame] * corr,
            });
        }
        rasterize_into(map, &solids);
    };
    if let [only] = path {
        sample(only, &mut map);
    }
    let mut q = Vec::new();
    for (i, w) in path.windows(2).enumerate() {
        let n = motion_steps(robot, &w[0], &w[1], step, &mut bound_frames);
        for k in usize::from(i > 0)..=n {
            let t = k as f64 / n as f64;
            q.clear();
            q.extend(w[0].iter().zip(&w[1]).map(|(a, b)| a + t * (b - a)));
            sample(&q, &mut map);
        }
    }
    Ok(map)
}
