//! From stored entries to the retrieval index: decode the map blob and the goal poses.

use retrieval::{IndexEntry, IndexTrajectory};
use robot::Pose;
use store::StoredEntry;

/// The index form of a stored entry; `Err` names what does not decode.
pub fn index_entry(e: &StoredEntry) -> Result<IndexEntry, String> {
    let map = scene::codec::decode(&e.map).map_err(|err| format!("entry {}: map: {err}", e.id))?;
    let trajectories = e
        .trajectories
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let goal = Pose {
                position: t.goal.position,
                orientation: t.goal.orientation,
            }
            .to_iso(&format!("entry {} trajectory {k} goal", e.id))
            .map_err(|err| err.to_string())?;
            let swept = scene::codec::decode(&t.swept)
                .map_err(|err| format!("entry {} trajectory {k}: swept: {err}", e.id))?;
            Ok(IndexTrajectory {
                goal,
                waypoints: t.waypoints.clone(),
                swept,
            })
        })
        .collect::<Result<_, String>>()?;
    Ok(IndexEntry {
        id: e.id,
        map,
        trajectories,
    })
}
