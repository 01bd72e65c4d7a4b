//! From stored entries to the retrieval index: decode the map blob, the goal poses and the swept
//! voxels; and catch an index up with the store.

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

/// Brings `index` up to date with `store`: loads the entries with a sequence number above the
/// index's last one and inserts them. Returns how many were added. An entry that does not decode
/// stops the catch-up with its reason (nothing after it is added, so nothing is skipped silently).
pub fn catch_up(index: &mut retrieval::Index, store: &store::Store) -> Result<usize, String> {
    let fresh = store
        .load_since(index.last_id())
        .map_err(|e| e.to_string())?;
    let n = fresh.len();
    for e in &fresh {
        index
            .insert(index_entry(e)?)
            .map_err(|err| format!("entry {}: {err}", e.id))?;
    }
    Ok(n)
}
