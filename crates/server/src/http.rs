//! The REST API (axum): `POST /v1/plan`, `POST /v1/action-data`, `POST /v1/scenes`,
//! `GET /v1/jobs/{id}`, `POST /v1/feedback`, `GET /v1/stats`, `GET /healthz`, `GET /readyz`,
//! `GET /metrics`, `GET /openapi.json`. Errors are `{"error": {"code", "field", "message"}}` with the status of
//! `wire::ErrorCode`.

use std::sync::Arc;
use std::sync::atomic::Ordering;

use axum::Router;
use axum::body::Body;
use axum::extract::State as AxState;
use axum::http::{HeaderMap, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use wire::{ApiError, ErrorCode};

use crate::State;
use crate::auth::Role;

fn authorize(state: &State, headers: &HeaderMap, need: Role) -> Result<(), ApiError> {
    let h = headers
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok());
    state.config.tokens.authorize(h, need)
}

/// An API error as an HTTP response.
pub struct HttpError(pub ApiError);

impl IntoResponse for HttpError {
    fn into_response(self) -> Response {
        let status = StatusCode::from_u16(self.0.code.http_status())
            .unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
        (status, axum::Json(self.0.body())).into_response()
    }
}

impl From<ApiError> for HttpError {
    fn from(e: ApiError) -> Self {
        HttpError(e)
    }
}

/// Reads a JSON body within the size limit; a schema error names the field (its JSON path).
pub async fn json_body<T: serde::de::DeserializeOwned>(
    body: Body,
    limit: usize,
) -> Result<T, ApiError> {
    let bytes = axum::body::to_bytes(body, limit).await.map_err(|_| {
        ApiError::new(
            ErrorCode::PayloadTooLarge,
            format!("the request body is larger than {limit} bytes"),
        )
    })?;
    let de = &mut serde_json::Deserializer::from_slice(&bytes);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        ApiError {
            code: ErrorCode::BadRequest,
            field: (path != ".").then_some(path),
            message: inner.to_string(),
        }
    })
}

async fn plan(
    AxState(state): AxState<Arc<State>>,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, HttpError> {
    authorize(&state, &headers, Role::Robot)?;
    let req = json_body(body, state.config.max_body_bytes).await?;
    let r = crate::ops::plan(&state, req).await?;
    Ok(axum::Json(r).into_response())
}

async fn upload(
    AxState(state): AxState<Arc<State>>,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, HttpError> {
    authorize(&state, &headers, Role::Fleet)?;
    let req = json_body(body, state.config.max_body_bytes).await?;
    Ok(axum::Json(crate::ops::upload(&state, req, "rest").await?).into_response())
}

async fn submit_scene(
    AxState(state): AxState<Arc<State>>,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, HttpError> {
    authorize(&state, &headers, Role::Fleet)?;
    let req = json_body(body, state.config.max_body_bytes).await?;
    let job = crate::ops::submit_scene(&state, req, "rest").await?;
    Ok((StatusCode::ACCEPTED, axum::Json(job)).into_response())
}

async fn job(
    AxState(state): AxState<Arc<State>>,
    headers: HeaderMap,
    axum::extract::Path(id): axum::extract::Path<String>,
) -> Result<Response, HttpError> {
    authorize(&state, &headers, Role::Fleet)?;
    let id: i64 = id
        .parse()
        .map_err(|_| ApiError::invalid("id", format!("`{id}` is not a job id")))?;
    Ok(axum::Json(crate::ops::job(&state, id).await?).into_response())
}

async fn feedback(
    AxState(state): AxState<Arc<State>>,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, HttpError> {
    authorize(&state, &headers, Role::Robot)?;
    let req = json_body(body, state.config.max_body_bytes).await?;
    Ok(axum::Json(crate::ops::feedback(&state, req, "rest").await?).into_response())
}

async fn stats(
    AxState(state): AxState<Arc<State>>,
    headers: HeaderMap,
) -> Result<Response, HttpError> {
    authorize(&state, &headers, Role::Operator)?;
    Ok(axum::Json(crate::ops::stats(&state).await?).into_response())
}

async fn healthz() -> &'static str {
    "ok"
}

async fn readyz(AxState(state): AxState<Arc<State>>) -> Response {
    if state.ready.load(Ordering::Relaxed) {
        (StatusCode::OK, "ready").into_response()
    } else {
        HttpError(ApiError::new(
            ErrorCode::Unavailable,
            format!(
                "seeding the database: {} of {} entries",
                state.seeded.load(Ordering::Relaxed),
                state.config.seed_entries
            ),
        ))
        .into_response()
    }
}

async fn metrics(AxState(state): AxState<Arc<State>>, headers: HeaderMap) -> Response {
    if let Err(e) = authorize(&state, &headers, Role::Operator) {
        return HttpError(e).into_response();
    }
    let in_flight = state.config.max_in_flight
        - state
            .permits
            .available_permits()
            .min(state.config.max_in_flight);
    let text = state
        .metrics
        .prometheus(state.index.status().entries, in_flight);
    ([(header::CONTENT_TYPE, "text/plain; version=0.0.4")], text).into_response()
}

/// The OpenAPI document of this API (`crates/server/openapi.json`).
pub const OPENAPI: &str = include_str!("../openapi.json");

async fn openapi() -> Response {
    ([(header::CONTENT_TYPE, "application/json")], OPENAPI).into_response()
}

async fn not_found() -> HttpError {
    HttpError(ApiError::new(ErrorCode::NotFound, "no such path"))
}

/// The REST routes.
pub fn router(state: Arc<State>) -> Router {
    Router::new()
        .route("/v1/plan", post(plan))
        .route("/v1/action-data", post(upload))
        .route("/v1/scenes", post(submit_scene))
        .route("/v1/jobs/{id}", get(job))
        .route("/v1/feedback", post(feedback))
        .route("/v1/stats", get(stats))
        .route("/healthz", get(healthz))
        .route("/readyz", get(readyz))
        .route("/metrics", get(metrics))
        .route("/openapi.json", get(openapi))
        .fallback(not_found)
        // The body limit is applied by `json_body` itself (and answered as JSON).
        .layer(axum::extract::DefaultBodyLimit::disable())
        .with_state(state)
}
