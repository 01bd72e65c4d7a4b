//! `generate`: fills a database with the entries of seeded random scenes, in parallel on all
//! cores, in batched transactions, resumable.
//!
//! A run is named by its condition and first seed (`generate:c2:s0`). It tries seeds upward from
//! the first one and records every tried seed with the entry it gave (or none: a scene where no
//! grasp could be planned) in the same transaction as the entry. Killed at any moment and
//! restarted with the same arguments, it skips the recorded seeds and goes on; it stops at exactly
//! the requested number of entries — the entries of the first `count` seeds that give one — so
//! the result does not depend on how often it was interrupted or on the number of threads.

use std::sync::Arc;
use std::time::{Duration, Instant};

use planner::GraspOptions;
use rayon::prelude::*;
use robot::Robot;
use scene::{Scenario, random_scene};
use store::{NewEntry, Source, SourceKind, Store};

use crate::entry::entry_from_plan;
use crate::plan::{IngestError, plan_scene};

/// What to generate.
#[derive(Clone, Debug)]
pub struct GenerateSpec {
    /// The paper's condition.
    pub condition: String,
    /// Number of entries the run must end with.
    pub count: u64,
    /// First seed.
    pub seed: u64,
    /// Scenes planned between two commits.
    pub batch: usize,
}

/// Progress after each committed batch.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    /// Entries of this run stored so far.
    pub entries: u64,
    /// Entries requested.
    pub count: u64,
    /// Scenes tried so far (this process and earlier ones).
    pub scenes: u64,
    /// Time since this process started.
    pub elapsed: Duration,
    /// Entries stored by this process.
    pub new_entries: u64,
}

/// The run's name in the database.
pub fn run_name(spec: &GenerateSpec) -> String {
    format!("generate:c{}:s{}", spec.condition, spec.seed)
}

/// Plans one seeded scene into an entry (or `None`).
pub fn plan_seed(
    sc: &Scenario,
    robot: &Arc<Robot>,
    opts: &GraspOptions,
    start: &[f64],
    run: &str,
    condition: &str,
    seed: u64,
) -> Result<Option<NewEntry>, IngestError> {
    let scene = random_scene(sc, robot, condition, seed)?;
    let plan = plan_scene(sc, robot, &scene, start, opts, seed)?;
    entry_from_plan(
        sc,
        robot,
        &scene,
        &plan,
        Source {
            kind: SourceKind::Generator,
            id: run.to_string(),
            condition: Some(condition.to_string()),
            seed: Some(seed),
        },
    )
}

/// Errors of a `generate` run or a worker.
#[derive(Debug, thiserror::Error)]
pub enum ServiceError {
    /// Planning input was refused.
    #[error(transparent)]
    Ingest(#[from] IngestError),
    /// The database failed.
    #[error(transparent)]
    Store(#[from] store::StoreError),
}

/// Runs (or resumes) a `generate` run into `store`, calling `progress` after every commit.
pub fn generate(
    store: &mut Store,
    sc: &Scenario,
    robot: &Arc<Robot>,
    opts: &GraspOptions,
    spec: &GenerateSpec,
    mut progress: impl FnMut(Progress),
) -> Result<Progress, ServiceError> {
    let run = run_name(spec);
    let start = crate::plan::home(robot)?;
    let t0 = Instant::now();
    let tried = store.generated_seeds(&run)?;
    let mut entries = tried.iter().filter(|(_, e)| e.is_some()).count() as u64;
    let mut scenes = tried.len() as u64;
    let done: std::collections::HashSet<u64> = tried.iter().map(|(s, _)| *s).collect();
    let mut next = spec.seed;
    let mut new_entries = 0;
    let report = |entries, scenes, new_entries| Progress {
        entries,
        count: spec.count,
        scenes,
        elapsed: t0.elapsed(),
        new_entries,
    };
    progress(report(entries, scenes, new_entries));
    while entries < spec.count {
        let mut seeds = Vec::with_capacity(spec.batch);
        while seeds.len() < spec.batch.max(1) {
            if !done.contains(&next) {
                seeds.push(next);
            }
            next += 1;
        }
        let planned: Vec<(u64, Option<NewEntry>)> = seeds
            .par_iter()
            .map(|&s| plan_seed(sc, robot, opts, &start, &run, &spec.condition, s).map(|e| (s, e)))
            .collect::<Result<_, _>>()?;
        // Keep seeds in order up to the one that completes the count.
        let mut keep = Vec::new();
        for (s, e) in planned {
            if entries >= spec.count {
                break;
            }
            if e.is_some() {
                entries += 1;
                new_entries += 1;
            }
            keep.push((s, e));
        }
        scenes += keep.len() as u64;
        store.insert_generated(&run, &keep)?;
        progress(report(entries, scenes, new_entries));
    }
    Ok(report(entries, scenes, new_entries))
}
