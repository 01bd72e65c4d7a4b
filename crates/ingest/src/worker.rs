//! `worker`: plans the scenes robots uploaded (the job queue) and stores their entries.
//!
//! A job's scene is planned from `home` with the job id as seed; the entry is stored with the
//! submitting robot as its source and the job marked done with the entry's id. A job whose scene is
//! unreadable or unusable, or in which no grasp could be planned, is marked failed with the reason.
//! A worker restarted under the same name first puts the jobs it had claimed back in the queue.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use planner::GraspOptions;
use robot::Robot;
use scene::{Scenario, Scene};
use store::{Job, Source, SourceKind, Store};

use crate::entry::entry_from_plan;
use crate::generate::ServiceError;
use crate::plan::plan_scene;

/// What a worker did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct WorkerReport {
    /// Jobs taken.
    pub jobs: u64,
    /// Jobs that produced an entry.
    pub stored: u64,
    /// Jobs marked failed.
    pub failed: u64,
}

/// Plans one job; `Ok(entry id)` or `Err(reason)`.
fn plan_job(
    store: &mut Store,
    sc: &Scenario,
    robot: &Arc<Robot>,
    opts: &GraspOptions,
    start: &[f64],
    job: &Job,
) -> Result<i64, String> {
    let scene: Scene =
        serde_json::from_str(&job.scene).map_err(|e| format!("invalid scene json: {e}"))?;
    let plan = plan_scene(sc, robot, &scene, start, opts, job.id as u64)
        .map_err(|e| format!("scene refused: {e}"))?;
    let source = Source {
        kind: SourceKind::Robot,
        id: job.submitted_by.clone(),
        condition: None,
        seed: None,
    };
    let entry = entry_from_plan(sc, robot, &scene, &plan, source)
        .map_err(|e| format!("scene refused: {e}"))?;
    let Some(entry) = entry else {
        let mut why = std::collections::BTreeMap::<&str, usize>::new();
        for g in &plan.grasps {
            *why.entry(g.outcome()).or_default() += 1;
        }
        return Err(format!(
            "no grasp could be planned ({} candidates: {why:?})",
            plan.grasps.len()
        ));
    };
    let ins = store
        .insert_batch(&[entry])
        .map_err(|e| format!("entry refused by the store: {e}"))?;
    Ok(ins[0].id)
}

/// How a worker runs.
#[derive(Clone, Debug)]
pub struct WorkerOptions {
    /// Its name (jobs are claimed under it).
    pub name: String,
    /// Return when the queue is empty instead of waiting.
    pub until_empty: bool,
    /// Sleep between polls of an empty queue.
    pub poll: Duration,
}

/// Takes jobs until the queue is empty (`until_empty`) or `stop` is set, sleeping `poll` when
/// there is nothing to do.
pub fn work(
    store: &mut Store,
    sc: &Scenario,
    robot: &Arc<Robot>,
    opts: &GraspOptions,
    w: &WorkerOptions,
    stop: &AtomicBool,
) -> Result<WorkerReport, ServiceError> {
    let start = crate::plan::home(robot)?;
    let (name, until_empty, poll) = (w.name.as_str(), w.until_empty, w.poll);
    store.requeue_running(name)?;
    let mut report = WorkerReport::default();
    while !stop.load(Ordering::Relaxed) {
        let Some(job) = store.claim_job(name)? else {
            if until_empty {
                break;
            }
            std::thread::sleep(poll);
            continue;
        };
        report.jobs += 1;
        match plan_job(store, sc, robot, opts, &start, &job) {
            Ok(entry) => {
                store.finish_job(job.id, Some(entry), None)?;
                report.stored += 1;
            }
            Err(reason) => {
                store.fail_job(job.id, &reason)?;
                report.failed += 1;
            }
        }
    }
    Ok(report)
}
