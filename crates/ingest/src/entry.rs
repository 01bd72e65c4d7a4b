//! From a planned scene to an Action Data entry: the goal tile, the compressed arrangement map,
//! and per planned grasp the goal hand pose, the path and the voxels it sweeps.

use std::sync::Arc;

use robot::{Pose, Robot};
use scene::{Scenario, Scene};
use store::{GoalPose, NewEntry, Source, TrajectoryRecord};

use crate::plan::{IngestError, ScenePlan};

/// Sampling step of the swept-voxel maps (metres): half the paper's 30 mm voxel (primitives are
/// grown by half of it, see `scene::swept`).
pub const SWEPT_STEP: f64 = 0.015;

/// The entry of a planned scene, or `None` when no grasp was planned.
pub fn entry_from_plan(
    sc: &Scenario,
    robot: &Arc<Robot>,
    scene: &Scene,
    plan: &ScenePlan,
    source: Source,
) -> Result<Option<NewEntry>, IngestError> {
    let mut trajectories = Vec::new();
    for g in &plan.grasps {
        let Ok(p) = &g.attempt.result else { continue };
        let swept = scene::swept_map(sc, robot, &p.path, SWEPT_STEP)?;
        let pose = Pose::from_iso(&g.candidate.pose);
        trajectories.push(TrajectoryRecord {
            goal: GoalPose {
                position: pose.position,
                orientation: pose.orientation,
            },
            joint_names: p.trajectory.joint_names.clone(),
            waypoints: p.path.clone(),
            swept: scene::codec::encode(&swept),
            duration_s: p.trajectory.duration(),
        });
    }
    if trajectories.is_empty() {
        return Ok(None);
    }
    let tiling = sc.tiling()?;
    let (tile, _) = tiling
        .classify([scene.goal.x, scene.goal.y])
        .ok_or_else(|| {
            scene::SceneError::Scene(format!(
                "goal ({}, {}) is outside the tiled table area",
                scene.goal.x, scene.goal.y
            ))
        })?;
    Ok(Some(NewEntry {
        tile: [tile.ix, tile.iy],
        map: scene::codec::encode(&scene.map(sc, false)?),
        source,
        scene: Some(serde_json::to_string(scene).expect("scenes serialize")),
        trajectories,
    }))
}
