//! The operations, once for both transports.

use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use retrieval::{QueryOptions, Request, VerifyOptions};
use wire::rest::{
    FeedbackRequest, FeedbackResponse, Job, PlanRequest, PlanResponse, SubmitSceneRequest,
    UploadRequest, UploadResponse,
};
use wire::{ApiError, ErrorCode};

use crate::State;

/// A store error as an API error: its own field-named validation errors are bad input, the
/// rest the server's fault.
fn db_error(e: store::StoreError) -> ApiError {
    match e {
        store::StoreError::Invalid { field, message } => ApiError::invalid(field, message),
        e => ApiError::new(ErrorCode::Internal, format!("database: {e}")),
    }
}

/// Runs blocking work (SQLite, validation with collision checks) on tokio's blocking pool.
async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f).await.map_err(|e| {
        ApiError::new(
            ErrorCode::Internal,
            format!("the blocking task failed: {e}"),
        )
    })?
}

impl State {
    /// The handlers' database connection.
    pub fn store(&self) -> std::sync::MutexGuard<'_, store::Store> {
        // A panic while holding it cannot leave a transaction open (rusqlite rolls back on drop).
        self.store
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

/// Answers a plan request: validates it, takes a permit (503 when none is free), runs the engine
/// on the blocking pool within the request's deadline.
pub async fn plan(state: &Arc<State>, req: PlanRequest) -> Result<PlanResponse, ApiError> {
    let t0 = Instant::now();
    let result = plan_inner(state, req).await;
    let label = match &result {
        Ok(r) => r.outcome.name.clone(),
        Err(e) => e.code.name().to_uppercase(),
    };
    state.metrics.record_plan(&label, t0.elapsed());
    result
}

async fn plan_inner(state: &Arc<State>, req: PlanRequest) -> Result<PlanResponse, ApiError> {
    let deadline = match req.deadline {
        None => state.config.deadline,
        Some(d) if d.is_finite() && d > 0.0 => {
            Duration::from_secs_f64(d).min(state.config.deadline)
        }
        Some(d) => {
            return Err(ApiError::invalid(
                "deadline",
                format!("must be positive and finite (seconds), got {d}"),
            ));
        }
    };
    let permit = state.permits.clone().try_acquire_owned().map_err(|_| {
        ApiError::new(
            ErrorCode::Unavailable,
            format!(
                "{} plan requests in flight: try again",
                state.config.max_in_flight
            ),
        )
    })?;
    let st = state.clone();
    let work = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        let p = crate::convert::prepare(&st.scenario, &st.robot, &req)?;
        let index = st.index.read();
        let opts = QueryOptions {
            mode: p.mode,
            ..QueryOptions::default()
        };
        let verify = VerifyOptions {
            seed: p.seed,
            deadline,
            ..VerifyOptions::default()
        };
        let request = Request {
            map: &p.map,
            environment: Some(&p.environment),
            goal: p.goal,
            start: p.start.as_deref(),
        };
        let (r, d) = st
            .engine
            .plan(&index, &request, &opts, &verify)
            .map_err(|e| match e {
                retrieval::RetrievalError::Invalid { field, message } => {
                    ApiError::invalid(field, message)
                }
                retrieval::RetrievalError::Robot(e) => {
                    ApiError::new(ErrorCode::InvalidArgument, e.to_string())
                }
                retrieval::RetrievalError::Internal(m) => ApiError::new(ErrorCode::Internal, m),
            })?;
        let mut response = crate::convert::response(r, &d);
        if p.points_outside > 0 {
            response.diagnostics["points_outside_voxel_space"] = p.points_outside.into();
        }
        Ok::<_, ApiError>(response)
    });
    // The engine keeps to the deadline itself; this bounds the wait for a permit-holding task
    // that does not (a bug), with some slack for the answer's conversion.
    match tokio::time::timeout(deadline + Duration::from_millis(500), work).await {
        Err(_) => Err(ApiError::new(
            ErrorCode::DeadlineExceeded,
            format!("no answer within the deadline of {deadline:?}"),
        )),
        Ok(Err(join)) => Err(ApiError::new(
            ErrorCode::Internal,
            format!("the planning task failed: {join}"),
        )),
        Ok(Ok(r)) => r,
    }
}

/// Operator statistics: the index, the follower, the store (entries per tile, jobs, feedback),
/// the trajectories withdrawn by feedback, the requests, the voxel space.
pub async fn stats(state: &Arc<State>) -> Result<serde_json::Value, ApiError> {
    let st = state.clone();
    blocking(move || {
        let db = st.store();
        let store = db.stats().map_err(db_error)?;
        let withdrawn = db
            .failing(ingest::index::WITHDRAW_AFTER_FAILURES)
            .map_err(db_error)?;
        let (entries, trajectories) = {
            let index = st.index.read();
            (index.len(), index.trajectory_count())
        };
        let grid = st.scenario.grid().ok();
        let db_bytes = std::fs::metadata(st.config.database())
            .map(|m| m.len())
            .unwrap_or(0);
        Ok(serde_json::json!({
            "ready": st.ready.load(Ordering::Relaxed),
            "seeded": st.seeded.load(Ordering::Relaxed),
            "index": {"entries": entries, "trajectories": trajectories},
            "follower": st.index.status(),
            "store": store,
            "withdrawn_trajectories": withdrawn,
            "database_bytes": db_bytes,
            "requests": st.metrics.summary(),
            "voxel_space": grid.map(|g| serde_json::json!({
                "dims": g.dims, "voxel": g.voxel, "origin": g.origin, "frame": "TABLE",
                "index": "ix + nx * (iy + ny * iz)",
            })),
            "joint_names": st.robot.group().joint_names,
        }))
    })
    .await
}

/// Stores an upload: validates every entry (on the blocking pool), then commits them in one
/// transaction; answers after the commit. The same idempotency key again returns the first
/// result.
pub async fn upload(
    state: &Arc<State>,
    req: UploadRequest,
    by: &str,
) -> Result<UploadResponse, ApiError> {
    if let Some(k) = &req.idempotency_key
        && (k.is_empty() || k.len() > 200)
    {
        return Err(ApiError::invalid(
            "idempotency_key",
            "must be 1 to 200 characters",
        ));
    }
    let st = state.clone();
    let by = by.to_string();
    blocking(move || {
        let entries = crate::convert::upload_entries(&st.scenario, &st.robot, &req, &by)?;
        let mut store = st.store();
        let (inserted, replayed) = store
            .insert_upload(req.idempotency_key.as_deref(), &by, &entries)
            .map_err(db_error)?;
        let duplicates = inserted.iter().filter(|i| i.duplicate).count() as u32;
        Ok(UploadResponse {
            ids: inserted.iter().map(|i| i.id).collect(),
            new_entries: if replayed {
                0
            } else {
                inserted.len() as u32 - duplicates
            },
            duplicates,
            replayed,
        })
    })
    .await
}

fn job_body(j: store::Job) -> Job {
    Job {
        id: j.id,
        state: serde_json::to_value(j.state)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default(),
        entry: j.entry_id,
        error: j.reason,
    }
}

/// Queues a scene for the ingest worker after checking it against the scenario (objects of the
/// catalog, placements on the table).
pub async fn submit_scene(
    state: &Arc<State>,
    req: SubmitSceneRequest,
    by: &str,
) -> Result<Job, ApiError> {
    let st = state.clone();
    let by = by.to_string();
    blocking(move || {
        let scene: scene::Scene = serde_json::from_value(req.scene.clone())
            .map_err(|e| ApiError::invalid("scene", e.to_string()))?;
        scene
            .validate(&st.scenario)
            .map_err(|e| ApiError::invalid("scene", e.to_string()))?;
        let mut store = st.store();
        let text = serde_json::to_string(&scene)
            .map_err(|e| ApiError::new(ErrorCode::Internal, e.to_string()))?;
        let (job, _) = store
            .submit_job(&text, &by, req.idempotency_key.as_deref())
            .map_err(db_error)?;
        Ok(job_body(job))
    })
    .await
}

/// A job's state.
pub async fn job(state: &Arc<State>, id: i64) -> Result<Job, ApiError> {
    let st = state.clone();
    blocking(move || {
        let store = st.store();
        store
            .job(id)
            .map_err(db_error)?
            .map(job_body)
            .ok_or_else(|| ApiError::new(ErrorCode::NotFound, format!("no job {id}")))
    })
    .await
}

/// Records a robot's report; withdraws the trajectory from serving when it keeps failing
/// (`ingest::index::WITHDRAW_AFTER_FAILURES`).
pub async fn feedback(
    state: &Arc<State>,
    req: FeedbackRequest,
    by: &str,
) -> Result<FeedbackResponse, ApiError> {
    let outcome: store::Outcome =
        serde_json::from_value(serde_json::Value::String(req.outcome.clone())).map_err(|_| {
            ApiError::invalid(
                "outcome",
                format!(
                    "`{}` is not one of success, collision, grasp_failed, aborted",
                    req.outcome
                ),
            )
        })?;
    let ordinal =
        u16::try_from(req.ordinal).map_err(|_| ApiError::invalid("ordinal", "out of range"))?;
    if req.message.as_ref().is_some_and(|m| m.len() > 4096) {
        return Err(ApiError::invalid("message", "at most 4096 bytes"));
    }
    let st = state.clone();
    let by = by.to_string();
    blocking(move || {
        let mut store = st.store();
        store
            .add_feedback(req.entry, req.ordinal, &by, outcome, req.message.as_deref())
            .map_err(|e| match e {
                store::StoreError::Invalid { message, .. } => ApiError::invalid("entry", message),
                e => db_error(e),
            })?;
        let (successes, failures) = store
            .feedback_counts(req.entry, req.ordinal)
            .map_err(db_error)?;
        if failures >= ingest::index::WITHDRAW_AFTER_FAILURES && failures > successes {
            st.index.withdraw(req.entry, ordinal);
        }
        Ok(FeedbackResponse {
            successes,
            failures,
            served: !st.index.read().is_withdrawn(req.entry, ordinal),
        })
    })
    .await
}
