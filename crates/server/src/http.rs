//! The REST API (axum): `POST /v1/plan`, `POST /v1/action-data`, `POST /v1/scenes`,
//! `GET /v1/jobs/{id}`, `POST /v1/feedback`, `GET /v1/stats`, `GET /healthz`, `GET /readyz`,
//! `GET /metrics`, `GET /openapi.json`. Errors are `{"error": {"code", "field", "message"}}` with the status of
//! `wire::ErrorCode`.

use std::marker::PhantomData;
use std::sync::Arc;
use std::sync::atomic::Ordering;

use axum::Router;
use axum::extract::{Request, State as AxState};
use axum::http::{HeaderMap, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use wire::{ApiError, ErrorCode};

use crate::State;
use crate::auth::Role;

/// What a route needs: a role (when tokens are configured).
pub trait Needs {
    /// The role.
    const ROLE: Role;
}

/// The robot role: plan, feedback.
pub struct RobotRole;
/// The fleet role: uploads, scenes, jobs.
pub struct FleetRole;
/// The operator role: stats, metrics.
pub struct OperatorRole;

impl Needs for RobotRole {
    const ROLE: Role = Role::Robot;
}
impl Needs for FleetRole {
    const ROLE: Role = Role::Fleet;
}
impl Needs for OperatorRole {
    const ROLE: Role = Role::Operator;
}

fn authorize(state: &State, headers: &HeaderMap, need: Role) -> Result<(), ApiError> {
    let h = headers
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok());
    state.config.tokens.authorize(h, need)
}

/// An API error as an HTTP response (with the request's id; `close` ends the connection after
/// it, for a request whose body was not read).
pub struct HttpError {
    /// The error.
    pub error: ApiError,
    /// Send `Connection: close`.
    pub close: bool,
}

impl IntoResponse for HttpError {
    fn into_response(self) -> Response {
        let status = StatusCode::from_u16(self.error.code.http_status())
            .unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
        let mut body = self.error.body();
        body.error.request_id = crate::serve::request_id();
        let mut r = (status, axum::Json(body)).into_response();
        if self.close {
            r.headers_mut().insert(
                header::CONNECTION,
                header::HeaderValue::from_static("close"),
            );
        }
        r
    }
}

impl From<ApiError> for HttpError {
    fn from(error: ApiError) -> Self {
        HttpError {
            error,
            close: false,
        }
    }
}

/// The answer of a handler that panicked: 500 with the request id (see `crate::serve`).
pub fn panic_response(request_id: &str) -> Response {
    let mut body = ApiError::new(
        ErrorCode::Internal,
        "the server failed while answering this request (a bug; it is logged under the request id)",
    )
    .body();
    body.error.request_id = Some(request_id.to_string());
    (StatusCode::INTERNAL_SERVER_ERROR, axum::Json(body)).into_response()
}

/// Whether a `Content-Type` is JSON (`application/json`, any parameters, any case).
fn is_json(content_type: Option<&header::HeaderValue>) -> bool {
    content_type
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.split(';').next())
        .is_some_and(|m| m.trim().eq_ignore_ascii_case("application/json"))
}

/// The field a serde message names (`missing field `goal``, `unknown field `x``), under `path`.
fn field_of(path: &str, message: &str) -> Option<String> {
    let named = ["missing field `", "unknown field `"]
        .iter()
        .find_map(|p| message.strip_prefix(p))
        .and_then(|rest| rest.split('`').next())
        .filter(|n| !n.is_empty());
    match (path, named) {
        (".", None) => None,
        (".", Some(n)) => Some(n.to_string()),
        // (For an unknown field the path already ends with it.)
        (p, Some(n)) if p == n || p.ends_with(&format!(".{n}")) => Some(p.to_string()),
        (p, Some(n)) => Some(format!("{p}.{n}")),
        (p, None) => Some(p.to_string()),
    }
}

/// Parses a JSON document that must end after its value; a schema error names the field (its
/// JSON path, or the missing or unknown field).
pub fn parse_json<T: serde::de::DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    let de = &mut serde_json::Deserializer::from_slice(bytes);
    let value: T = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        let message = inner.to_string();
        ApiError {
            code: ErrorCode::BadRequest,
            field: field_of(&path, &message),
            message,
        }
    })?;
    de.end().map_err(|e| {
        ApiError::new(
            ErrorCode::BadRequest,
            format!("the body must end after its json value: {e}"),
        )
    })?;
    Ok(value)
}

/// A JSON request body for a route that needs role `R`: the size limit (413 before anything is
/// read when `Content-Length` says so), the token (401/403) and `Content-Type: application/json`
/// (415) before the body is read (a body of at most 64 KiB is then read and dropped so that the
/// keep-alive connection stays usable; a larger one closes it), the body timeout (408), and the
/// schema (400 naming the field; nothing may follow the value).
pub struct JsonRequest<T, R>(pub T, PhantomData<R>);

impl<T, R> axum::extract::FromRequest<Arc<State>> for JsonRequest<T, R>
where
    T: serde::de::DeserializeOwned,
    R: Needs,
{
    type Rejection = HttpError;

    async fn from_request(req: Request, state: &Arc<State>) -> Result<Self, HttpError> {
        let limit = state.config.max_body_bytes;
        let timeout = state.config.timeouts.body;
        let (parts, body) = req.into_parts();
        // `Connection: close` only means something to HTTP/1.
        let http1 = parts.version <= axum::http::Version::HTTP_11;
        let too_large = || HttpError {
            error: ApiError::new(
                ErrorCode::PayloadTooLarge,
                format!("the request body is larger than {limit} bytes"),
            ),
            close: http1,
        };
        let declared = parts
            .headers
            .get(header::CONTENT_LENGTH)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.parse::<u64>().ok());
        if declared.is_some_and(|n| n > limit as u64) {
            return Err(too_large());
        }
        // Refused before the body is read (an unknown client makes the server buffer nothing);
        // a small body is read and dropped so that the connection stays usable, a larger one
        // ends the connection after the answer.
        let early = authorize(state, &parts.headers, R::ROLE).err().or_else(|| {
            (!is_json(parts.headers.get(header::CONTENT_TYPE))).then(|| ApiError {
                code: ErrorCode::UnsupportedMediaType,
                field: Some("content-type".into()),
                message: format!(
                    "the body must be sent as `application/json`, got {}",
                    parts
                        .headers
                        .get(header::CONTENT_TYPE)
                        .and_then(|v| v.to_str().ok())
                        .map(|v| format!("`{v}`"))
                        .unwrap_or_else(|| "no content-type".into())
                ),
            })
        });
        if let Some(error) = early {
            let drained = declared.is_some_and(|n| n <= DRAIN_BYTES as u64)
                && tokio::time::timeout(timeout, axum::body::to_bytes(body, DRAIN_BYTES))
                    .await
                    .is_ok_and(|r| r.is_ok());
            return Err(HttpError {
                error,
                close: http1 && !drained,
            });
        }
        let bytes = match tokio::time::timeout(timeout, axum::body::to_bytes(body, limit)).await {
            Err(_) => {
                return Err(HttpError {
                    error: ApiError::new(
                        ErrorCode::RequestTimeout,
                        format!("the request body did not arrive within {timeout:?}"),
                    ),
                    close: http1,
                });
            }
            Ok(Err(e)) => {
                // Over the limit, or the body failed (late, a broken connection).
                let over = std::error::Error::source(&e)
                    .is_some_and(|s| s.is::<http_body_util::LengthLimitError>());
                if over {
                    return Err(too_large());
                }
                let late = std::error::Error::source(&e).is_some_and(crate::serve::is_body_timeout);
                return Err(HttpError {
                    error: ApiError::new(
                        if late {
                            ErrorCode::RequestTimeout
                        } else {
                            ErrorCode::BadRequest
                        },
                        format!("cannot read the request body: {e}"),
                    ),
                    close: http1,
                });
            }
            Ok(Ok(b)) => b,
        };
        Ok(JsonRequest(parse_json(&bytes)?, PhantomData))
    }
}

/// The most body bytes read and dropped to keep a connection usable after an early refusal.
const DRAIN_BYTES: usize = 64 << 10;

/// A request without a body (GET) for a route that needs role `R`.
pub struct Authorized<R>(PhantomData<R>);

impl<R: Needs> axum::extract::FromRequestParts<Arc<State>> for Authorized<R> {
    type Rejection = HttpError;

    async fn from_request_parts(
        parts: &mut axum::http::request::Parts,
        state: &Arc<State>,
    ) -> Result<Self, HttpError> {
        authorize(state, &parts.headers, R::ROLE)?;
        Ok(Authorized(PhantomData))
    }
}

async fn plan(
    AxState(state): AxState<Arc<State>>,
    JsonRequest(req, _): JsonRequest<wire::rest::PlanRequest, RobotRole>,
) -> Result<Response, HttpError> {
    Ok(axum::Json(crate::ops::plan(&state, req).await?).into_response())
}

async fn upload(
    AxState(state): AxState<Arc<State>>,
    JsonRequest(req, _): JsonRequest<wire::rest::UploadRequest, FleetRole>,
) -> Result<Response, HttpError> {
    Ok(axum::Json(crate::ops::upload(&state, req, "rest").await?).into_response())
}

async fn submit_scene(
    AxState(state): AxState<Arc<State>>,
    JsonRequest(req, _): JsonRequest<wire::rest::SubmitSceneRequest, FleetRole>,
) -> Result<Response, HttpError> {
    let job = crate::ops::submit_scene(&state, req, "rest").await?;
    Ok((StatusCode::ACCEPTED, axum::Json(job)).into_response())
}

async fn job(
    AxState(state): AxState<Arc<State>>,
    _: Authorized<FleetRole>,
    axum::extract::Path(id): axum::extract::Path<String>,
) -> Result<Response, HttpError> {
    let id: i64 = id
        .parse()
        .map_err(|_| ApiError::invalid("id", format!("`{id}` is not a job id")))?;
    Ok(axum::Json(crate::ops::job(&state, id).await?).into_response())
}

async fn feedback(
    AxState(state): AxState<Arc<State>>,
    JsonRequest(req, _): JsonRequest<wire::rest::FeedbackRequest, RobotRole>,
) -> Result<Response, HttpError> {
    Ok(axum::Json(crate::ops::feedback(&state, req, "rest").await?).into_response())
}

async fn stats(
    AxState(state): AxState<Arc<State>>,
    _: Authorized<OperatorRole>,
) -> Result<Response, HttpError> {
    Ok(axum::Json(crate::ops::stats(&state).await?).into_response())
}

async fn healthz() -> &'static str {
    "ok"
}

async fn readyz(AxState(state): AxState<Arc<State>>) -> Response {
    if state.ready.load(Ordering::Relaxed) {
        (StatusCode::OK, "ready").into_response()
    } else {
        HttpError::from(ApiError::new(
            ErrorCode::Unavailable,
            format!(
                "starting: {} of {} starter entries stored",
                state.seeded.load(Ordering::Relaxed),
                state.config.seed_entries
            ),
        ))
        .into_response()
    }
}

async fn metrics(AxState(state): AxState<Arc<State>>, _: Authorized<OperatorRole>) -> Response {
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

/// The OpenAPI document of this API (`crates/server/openapi.json`), as written for a server with
/// tokens.
pub const OPENAPI: &str = include_str!("../openapi.json");

/// The OpenAPI document as this server answers: without tokens no operation needs one, so the
/// bearer requirement and the 401/403 answers are left out.
pub fn openapi_document(tokens: bool) -> String {
    let Ok(mut doc) = serde_json::from_str::<serde_json::Value>(OPENAPI) else {
        return OPENAPI.to_string();
    };
    if !tokens {
        if let Some(paths) = doc.get_mut("paths").and_then(|p| p.as_object_mut()) {
            for ops in paths.values_mut().filter_map(|o| o.as_object_mut()) {
                for op in ops.values_mut().filter_map(|o| o.as_object_mut()) {
                    op.remove("security");
                    if let Some(r) = op.get_mut("responses").and_then(|r| r.as_object_mut()) {
                        r.remove("401");
                        r.remove("403");
                    }
                }
            }
        }
        if let Some(d) = doc.pointer_mut("/info/description")
            && let Some(text) = d.as_str()
        {
            *d = format!("{text} This server runs without tokens: no operation needs one.").into();
        }
    }
    serde_json::to_string_pretty(&doc).unwrap_or_else(|_| OPENAPI.to_string())
}

async fn openapi(AxState(state): AxState<Arc<State>>) -> Response {
    (
        [(header::CONTENT_TYPE, "application/json")],
        state.openapi.clone(),
    )
        .into_response()
}

async fn not_found() -> HttpError {
    ApiError::new(ErrorCode::NotFound, "no such path").into()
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
        // The body limit is applied by `JsonRequest` itself (and answered as JSON).
        .layer(axum::extract::DefaultBodyLimit::disable())
        .with_state(state)
}
