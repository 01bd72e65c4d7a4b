//! The operations, once for both transports.

use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use retrieval::{QueryOptions, VerifyOptions};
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

/// A task of the blocking pool that failed: a panic is counted and logged like a handler's.
fn task_failed(state: &State, e: tokio::task::JoinError) -> ApiError {
    if e.is_panic() {
        state.metrics.panicked();
        let id = crate::serve::request_id().unwrap_or_default();
        tracing::error!(request_id = %id, "blocking task panicked: {e}");
    }
    ApiError::new(
        ErrorCode::Internal,
        "the server failed while answering this request (a bug; it is logged under the request id)",
    )
}

/// Runs blocking work (SQLite, validation with collision checks) on tokio's blocking pool.
async fn blocking<T: Send + 'static>(
    state: &Arc<State>,
    f: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f)
        .await
        .map_err(|e| task_failed(state, e))?
}

/// Checks an idempotency key: 1 to 200 characters.
fn idempotency_key(key: Option<&str>) -> Result<(), ApiError> {
    match key {
        Some(k) if k.is_empty() || k.chars().count() > 200 => Err(ApiError::invalid(
            "idempotency_key",
            format!("must be 1 to 200 characters, got {}", k.chars().count()),
        )),
        _ => Ok(()),
    }
}

impl State {
    /// Whether the test-only fault `f` is set (then cleared).
    fn take_fault(&self, f: crate::Fault) -> bool {
        self.fault
            .compare_exchange(
                f as u8,
                crate::Fault::None as u8,
                Ordering::Relaxed,
                Ordering::Relaxed,
            )
            .is_ok()
    }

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

/// The deadline of a request: the server's when absent, clamped to it (never above), refused
/// when not a positive finite number of seconds.
fn deadline(state: &State, requested: Option<f64>) -> Result<Duration, ApiError> {
    let max = state.config.deadline;
    match requested {
        None => Ok(max),
        // Clamped before the conversion: `Duration` cannot hold 1e20 s.
        Some(d) if d.is_finite() && d > 0.0 => {
            Ok(Duration::from_secs_f64(d.min(max.as_secs_f64())))
        }
        Some(d) => Err(ApiError::invalid(
            "deadline",
            format!("must be positive and finite (seconds), got {d}"),
        )),
    }
}

async fn plan_inner(state: &Arc<State>, req: PlanRequest) -> Result<PlanResponse, ApiError> {
    let deadline = deadline(state, req.deadline)?;
    if state.take_fault(crate::Fault::PanicInHandler) {
        panic!("test-only fault: a panic in the plan handler");
    }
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
        if st.take_fault(crate::Fault::PanicInTask) {
            panic!("test-only fault: a panic in the planning task");
        }
        plan_blocking(&st, &req, deadline)
    });
    // The engine keeps to the deadline itself; this bounds the wait for a permit-holding task
    // that does not (a bug), with some slack for the answer's conversion.
    match tokio::time::timeout(deadline + Duration::from_millis(500), work).await {
        Err(_) => Err(ApiError::new(
            ErrorCode::DeadlineExceeded,
            format!("no answer within the deadline of {deadline:?}"),
        )),
        Ok(Err(join)) => Err(task_failed(state, join)),
        Ok(Ok(r)) => r,
    }
}

/// A plan request answered on the calling thread (blocking: the engine runs here).
pub fn plan_blocking(
    st: &State,
    req: &PlanRequest,
    deadline: Duration,
) -> Result<PlanResponse, ApiError> {
    let p = crate::convert::prepare(&st.scenario, &st.robot, req)?;
    let opts = QueryOptions {
        mode: p.mode,
        max_swept_overlap: st.config.max_swept_overlap,
        ..QueryOptions::default()
    };
    let defaults = VerifyOptions::default();
    let verify = VerifyOptions {
        seed: p.seed,
        deadline,
        escape: defaults.escape.clone().filter(|_| p.fix_start_state),
        grasp: planner::GraspOptions {
            timing: planner::TimingOptions {
                velocity_scale: p.scaling.0,
                acceleration_scale: p.scaling.1,
                ..defaults.grasp.timing.clone()
            },
            ..defaults.grasp.clone()
        },
        ..defaults
    };
    // A robot state with other values for the joints outside the group: this request's robot
    // (its stored paths were self-checked with the fixed pose: every segment is checked in full).
    let own;
    let engine = if p.other_joints.is_empty() {
        &st.engine
    } else {
        let robot = st
            .robot
            .with_joint_values(
                "robot_state.joint_state.name",
                &p.other_joints,
                crate::convert::START_LIMIT_TOLERANCE,
            )
            .map_err(|e| crate::convert::robot_error(&e, "robot_state.joint_state"))?;
        own = retrieval::Engine::new(Arc::new(robot))
            .map_err(|e| ApiError::new(ErrorCode::Internal, e.to_string()))?
            .stored_self_checked(false);
        &own
    };
    let choices: Vec<retrieval::GraspChoice> = p.grasps.iter().map(|g| g.0.clone()).collect();
    let answer = match &p.joint_goal {
        Some(target) => engine
            .plan_to_joints(&p.environment, p.start.as_deref(), target, &verify)
            .map(|(r, d)| (r.map(|plan| (0, plan)), d, Vec::new())),
        // (A joint goal uses no stored trajectory: the index is read for grasps only.)
        None => engine.plan_grasps(
            &st.index.read(),
            (&p.map, Some(&p.environment), p.start.as_deref()),
            &choices,
            &opts,
            &verify,
        ),
    };
    let (r, d, tries) = answer.map_err(|e| match e {
        retrieval::RetrievalError::Invalid { field, message } => ApiError::invalid(field, message),
        retrieval::RetrievalError::Robot(e) => crate::convert::robot_error(&e, "request"),
        retrieval::RetrievalError::Internal(m) => ApiError::new(ErrorCode::Internal, m),
    })?;
    let served = r.as_ref().ok().map(|(i, _)| *i);
    let mut response = crate::convert::response(r.map(|(_, plan)| plan), &d);
    if p.grasp_set {
        if let Some(i) = served {
            response.grasp_index = u32::try_from(p.grasps[i].1).ok();
            response.grasp_id = p.grasps[i].2.clone();
        }
        // Per try: the index in the request's list.
        let tries: Vec<serde_json::Value> = tries
            .iter()
            .map(|t| {
                serde_json::json!({
                    "grasp_index": p.grasps[t.index].1,
                    "phase": t.phase,
                    "outcome": t.outcome,
                    "time": t.time.as_secs_f64(),
                })
            })
            .collect();
        response.diagnostics["grasps"] = tries.into();
    }
    if p.points_outside > 0 {
        response.diagnostics["points_outside_voxel_space"] = p.points_outside.into();
    }
    if p.start_clamped {
        response.diagnostics["start_clamped"] = true.into();
    }
    Ok(response)
}

/// Operator statistics: the index, the follower, the store (entries per tile, jobs, feedback),
/// the trajectories withdrawn by feedback, the requests, the voxel space.
pub async fn stats(state: &Arc<State>) -> Result<serde_json::Value, ApiError> {
    let st = state.clone();
    blocking(state, move || {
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
        Ok(serde_json::json!({
            "ready": st.ready.load(Ordering::Relaxed),
            "seeded": st.seeded.load(Ordering::Relaxed),
            "index": {"entries": entries, "trajectories": trajectories},
            "follower": st.index.status(),
            "store": store,
            "withdrawn_trajectories": withdrawn,
            "warm_up": st.warm_up.lock().unwrap_or_else(std::sync::PoisonError::into_inner).clone(),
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
    idempotency_key(req.idempotency_key.as_deref())?;
    let st = state.clone();
    let by = by.to_string();
    blocking(state, move || {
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
    idempotency_key(req.idempotency_key.as_deref())?;
    let st = state.clone();
    let by = by.to_string();
    blocking(state, move || {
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
    blocking(state, move || {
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
    blocking(state, move || {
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
