//! The gRPC API (tonic): `aad.v1.Planner`, the standard health service and server reflection. Each method converts
//! its message to the REST body and calls the same operation (`crate::ops`).

use std::sync::Arc;

use tonic::{Request, Response, Status};
use wire::pb;
use wire::pb::planner_server::{Planner, PlannerServer};
use wire::rest;

use crate::State;
use crate::auth::Role;

fn authorize<T>(state: &State, r: &Request<T>, need: Role) -> Result<(), Status> {
    let h = r
        .metadata()
        .get("authorization")
        .and_then(|v| v.to_str().ok());
    state
        .config
        .tokens
        .authorize(h, need)
        .map_err(|e| e.to_status())
}

/// The `aad.v1.Planner` service.
pub struct Service {
    state: Arc<State>,
}

#[tonic::async_trait]
impl Planner for Service {
    async fn plan(
        &self,
        request: Request<pb::PlanRequest>,
    ) -> Result<Response<pb::PlanResponse>, Status> {
        authorize(&self.state, &request, Role::Robot)?;
        let req = rest::PlanRequest::try_from(request.into_inner()).map_err(|e| e.to_status())?;
        let r = crate::ops::plan(&self.state, req)
            .await
            .map_err(|e| e.to_status())?;
        Ok(Response::new(r.into()))
    }

    async fn upload_action_data(
        &self,
        request: Request<pb::UploadRequest>,
    ) -> Result<Response<pb::UploadResponse>, Status> {
        authorize(&self.state, &request, Role::Fleet)?;
        let req = rest::UploadRequest::try_from(request.into_inner()).map_err(|e| e.to_status())?;
        let r = crate::ops::upload(&self.state, req, "grpc")
            .await
            .map_err(|e| e.to_status())?;
        Ok(Response::new(r.into()))
    }

    async fn upload_action_data_stream(
        &self,
        request: Request<tonic::Streaming<pb::UploadRequest>>,
    ) -> Result<Response<pb::UploadResponse>, Status> {
        authorize(&self.state, &request, Role::Fleet)?;
        let mut stream = request.into_inner();
        let mut total = rest::UploadResponse::default();
        let mut batch = 0usize;
        // Each batch must arrive within the body timeout (the stream as a whole may be long).
        let limit = self.state.config.timeouts.body;
        loop {
            let next = tokio::time::timeout(limit, stream.message())
                .await
                .map_err(|_| {
                    Status::deadline_exceeded(format!(
                        "batch[{batch}] did not arrive within {limit:?}"
                    ))
                })?;
            let Some(msg) = next? else {
                break;
            };
            // Each message is committed as it arrives; an error names the batch.
            let req = rest::UploadRequest::try_from(msg)
                .map_err(|e| e.under(&format!("batch[{batch}]")).to_status())?;
            let r = crate::ops::upload(&self.state, req, "grpc-stream")
                .await
                .map_err(|e| e.under(&format!("batch[{batch}]")).to_status())?;
            total.ids.extend(r.ids);
            total.new_entries += r.new_entries;
            total.duplicates += r.duplicates;
            total.replayed |= r.replayed;
            batch += 1;
        }
        Ok(Response::new(total.into()))
    }

    async fn submit_scene(
        &self,
        request: Request<pb::SubmitSceneRequest>,
    ) -> Result<Response<pb::Job>, Status> {
        authorize(&self.state, &request, Role::Fleet)?;
        let req =
            rest::SubmitSceneRequest::try_from(request.into_inner()).map_err(|e| e.to_status())?;
        let j = crate::ops::submit_scene(&self.state, req, "grpc")
            .await
            .map_err(|e| e.to_status())?;
        Ok(Response::new(j.into()))
    }

    async fn get_job(
        &self,
        request: Request<pb::GetJobRequest>,
    ) -> Result<Response<pb::Job>, Status> {
        authorize(&self.state, &request, Role::Fleet)?;
        let j = crate::ops::job(&self.state, request.into_inner().id)
            .await
            .map_err(|e| e.to_status())?;
        Ok(Response::new(j.into()))
    }

    async fn feedback(
        &self,
        request: Request<pb::FeedbackRequest>,
    ) -> Result<Response<pb::FeedbackResponse>, Status> {
        authorize(&self.state, &request, Role::Robot)?;
        let r = crate::ops::feedback(&self.state, request.into_inner().into(), "grpc")
            .await
            .map_err(|e| e.to_status())?;
        Ok(Response::new(r.into()))
    }

    async fn stats(
        &self,
        request: Request<pb::StatsRequest>,
    ) -> Result<Response<pb::StatsResponse>, Status> {
        authorize(&self.state, &request, Role::Operator)?;
        let s = crate::ops::stats(&self.state)
            .await
            .map_err(|e| e.to_status())?;
        Ok(Response::new(pb::StatsResponse {
            stats_json: s.to_string(),
        }))
    }
}

/// The gRPC services: `aad.v1.Planner`, health, reflection (`v1` and `v1alpha`: many tools —
/// older grpcurl, grpc_cli, Python's reflection stubs — speak only the latter). A request whose
/// last message is cut short is the caller's fault: tonic's `INTERNAL` "Unexpected EOF" becomes
/// `INVALID_ARGUMENT` ([`truncated_is_invalid`]).
pub async fn routes(
    state: Arc<State>,
) -> impl tower::Service<
    axum::http::Request<crate::serve::IdleBody>,
    Response = axum::http::Response<tonic::body::Body>,
    Error = std::convert::Infallible,
    Future = impl Send,
> + Clone
+ Send
+ 'static {
    use tower::ServiceExt;
    let (reporter, health) = tonic_health::server::health_reporter();
    reporter.set_serving::<PlannerServer<Service>>().await;
    let reflection = || {
        tonic_reflection::server::Builder::configure()
            .register_encoded_file_descriptor_set(wire::FILE_DESCRIPTOR_SET)
            .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
    };
    let v1 = reflection()
        .build_v1()
        .expect("the compiled descriptor sets are valid");
    let v1alpha = reflection()
        .build_v1alpha()
        .expect("the compiled descriptor sets are valid");
    let limit = state.config.max_body_bytes;
    let planner = PlannerServer::new(Service { state })
        .max_decoding_message_size(limit)
        .max_encoding_message_size(limit);
    let routes = tonic::service::Routes::new(health)
        .add_service(v1)
        .add_service(v1alpha)
        .add_service(planner)
        .prepare();
    ServiceExt::<axum::http::Request<crate::serve::IdleBody>>::map_response(
        routes,
        truncated_is_invalid,
    )
}

/// tonic answers a request whose message frame ends early with `INTERNAL` "Unexpected EOF
/// decoding stream."; that is malformed input, `INVALID_ARGUMENT`. (The status of such an early
/// answer is in the response headers.)
pub fn truncated_is_invalid(
    mut r: axum::http::Response<tonic::body::Body>,
) -> axum::http::Response<tonic::body::Body> {
    let h = r.headers_mut();
    let internal = h.get("grpc-status").is_some_and(|v| v == "13");
    let eof = h
        .get("grpc-message")
        .and_then(|v| v.to_str().ok())
        .is_some_and(|m| m.starts_with("Unexpected%20EOF") || m.starts_with("Unexpected EOF"));
    if internal && eof {
        h.insert("grpc-status", axum::http::HeaderValue::from_static("3"));
        h.insert(
            "grpc-message",
            axum::http::HeaderValue::from_static(
                "the%20request%27s%20last%20message%20is%20cut%20short",
            ),
        );
    }
    r
}

/// The answer of a handler that panicked: `INTERNAL` with the request id (see `crate::serve`).
pub fn panic_response(request_id: &str) -> axum::http::Response<tonic::body::Body> {
    let mut status = Status::internal(format!(
        "the server failed while answering this request (a bug; it is logged under request id {request_id})"
    ));
    if let Ok(v) = request_id.parse() {
        status.metadata_mut().insert("x-request-id", v);
    }
    status.into_http()
}
