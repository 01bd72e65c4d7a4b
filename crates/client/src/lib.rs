//! The thin robot client: [`Client`] talks to the planning server over REST ([`Client::http`])
//! or gRPC ([`Client::grpc`]) with the same calls and types (`wire::rest`).
//!
//! **Architecture Invariant:** the client depends on `wire` only among our crates: no robot
//! model, no parry3d, no SQLite (checked by `cargo tree` in the integration tests).

use std::time::Duration;

use bytes::Bytes;
use http_body_util::{BodyExt, Full};
use wire::rest::{
    ErrorBody, FeedbackRequest, FeedbackResponse, Job, PlanRequest, PlanResponse,
    SubmitSceneRequest, UploadRequest, UploadResponse,
};
use wire::{ApiError, pb};

/// What a call can fail with.
#[derive(Debug, thiserror::Error)]
pub enum ClientError {
    /// The server answered with an API error (its code, field and message).
    #[error("{0}")]
    Api(ApiError),
    /// The connection or the transport failed.
    #[error("transport: {0}")]
    Transport(String),
}

impl ClientError {
    /// The API error, if the server sent one.
    pub fn api(&self) -> Option<&ApiError> {
        match self {
            ClientError::Api(e) => Some(e),
            ClientError::Transport(_) => None,
        }
    }
}

fn transport(e: impl std::fmt::Display) -> ClientError {
    ClientError::Transport(e.to_string())
}

/// A status from the server as an API error.
fn from_status(s: tonic::Status) -> ClientError {
    ClientError::Api(ApiError::from_status(&s))
}

type HttpClient = hyper_util::client::legacy::Client<
    hyper_util::client::legacy::connect::HttpConnector,
    Full<Bytes>,
>;

enum Transport {
    Http { base: String, client: HttpClient },
    Grpc(pb::planner_client::PlannerClient<tonic::transport::Channel>),
}

/// A connection to one server.
pub struct Client {
    transport: Transport,
    timeout: Duration,
    token: Option<String>,
}

impl Client {
    /// REST at `base` (`http://127.0.0.1:8080`).
    pub fn http(base: &str) -> Self {
        let client =
            hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new())
                .build_http();
        Client {
            transport: Transport::Http {
                base: base.trim_end_matches('/').to_string(),
                client,
            },
            timeout: Duration::from_secs(30),
            token: None,
        }
    }

    /// Sends `token` as `Authorization: Bearer <token>` with every call.
    pub fn with_token(mut self, token: impl Into<String>) -> Self {
        self.token = Some(token.into());
        self
    }

    /// A gRPC request carrying the token.
    fn grpc_request<T>(&self, msg: T) -> Result<tonic::Request<T>, ClientError> {
        let mut r = tonic::Request::new(msg);
        if let Some(t) = &self.token {
            r.metadata_mut().insert(
                "authorization",
                format!("Bearer {t}").parse().map_err(transport)?,
            );
        }
        r.set_timeout(self.timeout);
        Ok(r)
    }

    /// gRPC at `endpoint` (`http://127.0.0.1:50051`), connected lazily.
    pub fn grpc(endpoint: &str) -> Result<Self, ClientError> {
        let channel = tonic::transport::Endpoint::from_shared(endpoint.to_string())
            .map_err(transport)?
            .connect_lazy();
        Ok(Client {
            transport: Transport::Grpc(pb::planner_client::PlannerClient::new(channel)),
            timeout: Duration::from_secs(30),
            token: None,
        })
    }

    async fn http_call(
        &self,
        method: hyper::Method,
        path: &str,
        body: Option<Vec<u8>>,
    ) -> Result<(u16, Vec<u8>), ClientError> {
        let Transport::Http { base, client } = &self.transport else {
            return Err(transport("not an http client"));
        };
        let mut req = hyper::Request::builder()
            .method(method)
            .uri(format!("{base}{path}"))
            .header("content-type", "application/json");
        if let Some(t) = &self.token {
            req = req.header("authorization", format!("Bearer {t}"));
        }
        let req = req
            .body(Full::new(Bytes::from(body.unwrap_or_default())))
            .map_err(transport)?;
        let res = tokio::time::timeout(self.timeout, client.request(req))
            .await
            .map_err(|_| transport("timed out"))?
            .map_err(transport)?;
        let status = res.status().as_u16();
        let bytes = res
            .into_body()
            .collect()
            .await
            .map_err(transport)?
            .to_bytes();
        Ok((status, bytes.to_vec()))
    }

    /// The body of a successful REST answer, or the server's error.
    fn decode<T: serde::de::DeserializeOwned>(
        (status, body): (u16, Vec<u8>),
    ) -> Result<T, ClientError> {
        if (200..300).contains(&status) {
            serde_json::from_slice(&body).map_err(transport)
        } else {
            match serde_json::from_slice::<ErrorBody>(&body) {
                Ok(e) => Err(ClientError::Api(ApiError::from_body(&e))),
                Err(_) => Err(transport(format!(
                    "http {status}: {}",
                    String::from_utf8_lossy(&body)
                ))),
            }
        }
    }

    /// Asks for a trajectory.
    pub async fn plan(&self, req: &PlanRequest) -> Result<PlanResponse, ClientError> {
        match &self.transport {
            Transport::Http { .. } => {
                let body = serde_json::to_vec(req).map_err(transport)?;
                Self::decode(
                    self.http_call(hyper::Method::POST, "/v1/plan", Some(body))
                        .await?,
                )
            }
            Transport::Grpc(c) => {
                let mut c = c.clone();
                let r = tokio::time::timeout(
                    self.timeout,
                    c.plan(self.grpc_request(pb::PlanRequest::from(req.clone()))?),
                )
                .await
                .map_err(|_| transport("timed out"))?
                .map_err(from_status)?;
                Ok(r.into_inner().into())
            }
        }
    }

    /// Uploads finished entries (fleet role); answered after the commit.
    pub async fn upload(&self, req: &UploadRequest) -> Result<UploadResponse, ClientError> {
        match &self.transport {
            Transport::Http { .. } => {
                let body = serde_json::to_vec(req).map_err(transport)?;
                Self::decode(
                    self.http_call(hyper::Method::POST, "/v1/action-data", Some(body))
                        .await?,
                )
            }
            Transport::Grpc(c) => {
                let mut c = c.clone();
                let r = c
                    .upload_action_data(self.grpc_request(pb::UploadRequest::from(req.clone()))?)
                    .await
                    .map_err(from_status)?;
                Ok(r.into_inner().into())
            }
        }
    }

    /// Uploads batches over one gRPC stream (each committed as it arrives); the sums.
    pub async fn upload_stream(
        &self,
        batches: Vec<UploadRequest>,
    ) -> Result<UploadResponse, ClientError> {
        let Transport::Grpc(c) = &self.transport else {
            return Err(transport("streaming uploads need gRPC"));
        };
        let mut c = c.clone();
        let msgs: Vec<pb::UploadRequest> = batches.into_iter().map(Into::into).collect();
        let r = c
            .upload_action_data_stream(self.grpc_request(tokio_stream::iter(msgs))?)
            .await
            .map_err(from_status)?;
        Ok(r.into_inner().into())
    }

    /// Queues a scene for the ingest service to plan (fleet role).
    pub async fn submit_scene(&self, req: &SubmitSceneRequest) -> Result<Job, ClientError> {
        match &self.transport {
            Transport::Http { .. } => {
                let body = serde_json::to_vec(req).map_err(transport)?;
                Self::decode(
                    self.http_call(hyper::Method::POST, "/v1/scenes", Some(body))
                        .await?,
                )
            }
            Transport::Grpc(c) => {
                let mut c = c.clone();
                let r = c
                    .submit_scene(self.grpc_request(pb::SubmitSceneRequest::from(req.clone()))?)
                    .await
                    .map_err(from_status)?;
                Ok(r.into_inner().into())
            }
        }
    }

    /// A job's state.
    pub async fn job(&self, id: i64) -> Result<Job, ClientError> {
        match &self.transport {
            Transport::Http { .. } => Self::decode(
                self.http_call(hyper::Method::GET, &format!("/v1/jobs/{id}"), None)
                    .await?,
            ),
            Transport::Grpc(c) => {
                let mut c = c.clone();
                let r = c
                    .get_job(self.grpc_request(pb::GetJobRequest { id })?)
                    .await
                    .map_err(from_status)?;
                Ok(r.into_inner().into())
            }
        }
    }

    /// Reports how executing a returned trajectory went (robot role).
    pub async fn feedback(&self, req: &FeedbackRequest) -> Result<FeedbackResponse, ClientError> {
        match &self.transport {
            Transport::Http { .. } => {
                let body = serde_json::to_vec(req).map_err(transport)?;
                Self::decode(
                    self.http_call(hyper::Method::POST, "/v1/feedback", Some(body))
                        .await?,
                )
            }
            Transport::Grpc(c) => {
                let mut c = c.clone();
                let r = c
                    .feedback(self.grpc_request(pb::FeedbackRequest::from(req.clone()))?)
                    .await
                    .map_err(from_status)?;
                Ok(r.into_inner().into())
            }
        }
    }

    /// Operator statistics.
    pub async fn stats(&self) -> Result<serde_json::Value, ClientError> {
        match &self.transport {
            Transport::Http { .. } => Self::decode(
                self.http_call(hyper::Method::GET, "/v1/stats", None)
                    .await?,
            ),
            Transport::Grpc(c) => {
                let mut c = c.clone();
                let r = c
                    .stats(self.grpc_request(pb::StatsRequest {})?)
                    .await
                    .map_err(from_status)?;
                serde_json::from_str(&r.into_inner().stats_json).map_err(transport)
            }
        }
    }

    /// A raw REST request (for health checks and tests): status and body.
    pub async fn raw(
        &self,
        method: &str,
        path: &str,
        body: Option<Vec<u8>>,
    ) -> Result<(u16, Vec<u8>), ClientError> {
        let m = hyper::Method::from_bytes(method.as_bytes()).map_err(transport)?;
        self.http_call(m, path, body).await
    }
}
