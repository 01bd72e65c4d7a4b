//! The server against hostile and clumsy clients (issue 13): each numbered defect of the issue
//! has a regression test here, over REST and gRPC where both apply, on raw sockets where a
//! well-behaved client could not reproduce it. No test orders events with sleeps or asserts a
//! time: a timeout is tested by waiting for its effect (the server closes the connection), with
//! generous hang guards only.

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use bytes::{Buf, BufMut};
use client::Client;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;
use wire::ErrorCode;
use wire::rest::{self, PlanRequest};

use crate::server::{Running, example_request, fresh_dir, planned_uploads, start};

/// A guard against a hang (never a measure of speed).
const HANG_GUARD: Duration = Duration::from_secs(120);

async fn guard<T>(what: &str, f: impl std::future::Future<Output = T>) -> T {
    tokio::time::timeout(HANG_GUARD, f)
        .await
        .unwrap_or_else(|_| panic!("hang guard: {what}"))
}

/// One HTTP/1.1 connection driven byte by byte.
pub(crate) struct Raw {
    s: TcpStream,
    buf: Vec<u8>,
}

/// A response read off a [`Raw`] connection.
#[derive(Debug)]
pub(crate) struct Answer {
    pub(crate) status: u16,
    headers: Vec<(String, String)>,
    body: Vec<u8>,
}

impl Answer {
    fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.as_str())
    }

    fn json(&self) -> serde_json::Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&self.body)))
    }
}

impl Raw {
    pub(crate) async fn connect(addr: SocketAddr) -> Raw {
        Raw {
            s: TcpStream::connect(addr).await.unwrap(),
            buf: Vec::new(),
        }
    }

    pub(crate) async fn send(&mut self, bytes: &[u8]) {
        self.s.write_all(bytes).await.unwrap();
    }

    /// Reads more bytes; false at EOF (or a reset).
    async fn fill(&mut self) -> bool {
        let mut chunk = [0u8; 8192];
        match guard("reading an answer", self.s.read(&mut chunk)).await {
            Ok(0) | Err(_) => false,
            Ok(n) => {
                self.buf.extend_from_slice(&chunk[..n]);
                true
            }
        }
    }

    /// The next response, or None when the connection closed first.
    pub(crate) async fn answer(&mut self) -> Option<Answer> {
        let head_end = loop {
            if let Some(i) = self.buf.windows(4).position(|w| w == b"\r\n\r\n") {
                break i;
            }
            if !self.fill().await {
                return None;
            }
        };
        let head = String::from_utf8_lossy(&self.buf[..head_end]).to_string();
        self.buf.drain(..head_end + 4);
        let mut lines = head.split("\r\n");
        let status: u16 = lines.next()?.split(' ').nth(1)?.parse().ok()?;
        let headers: Vec<(String, String)> = lines
            .filter_map(|l| l.split_once(':'))
            .map(|(k, v)| (k.trim().to_lowercase(), v.trim().to_string()))
            .collect();
        let len: usize = headers
            .iter()
            .find(|(k, _)| k == "content-length")
            .and_then(|(_, v)| v.parse().ok())
            .unwrap_or(0);
        while self.buf.len() < len {
            if !self.fill().await {
                return None;
            }
        }
        let body = self.buf.drain(..len).collect();
        Some(Answer {
            status,
            headers,
            body,
        })
    }

    /// Waits until the server closes the connection (true), reading and discarding.
    async fn closed_by_server(&mut self) -> bool {
        while self.fill().await {}
        true
    }
}

/// An HTTP/1.1 request with a JSON body (or the given content type).
fn post(path: &str, body: &[u8], content_type: Option<&str>, extra: &str) -> Vec<u8> {
    let mut r = format!(
        "POST {path} HTTP/1.1\r\nhost: test\r\ncontent-length: {}\r\n{extra}",
        body.len()
    );
    if let Some(ct) = content_type {
        r.push_str(&format!("content-type: {ct}\r\n"));
    }
    r.push_str("\r\n");
    let mut v = r.into_bytes();
    v.extend_from_slice(body);
    v
}

fn get(path: &str, extra: &str) -> Vec<u8> {
    format!("GET {path} HTTP/1.1\r\nhost: test\r\n{extra}\r\n").into_bytes()
}

const JSON: Option<&str> = Some("application/json");

/// The server for most tests: one starter entry (the README's example), short timeouts.
async fn short_timeouts(name: &str, t: server::serve::Timeouts) -> Running {
    let config = server::Config {
        seed_entries: 1,
        timeouts: t,
        ..server::Config::default()
    };
    start(&fresh_dir(name), config).await
}

/// Timeouts short enough for a test and long enough for any client on a loaded machine.
fn quick() -> server::serve::Timeouts {
    server::serve::Timeouts {
        header: Duration::from_millis(1500),
        body: Duration::from_millis(1500),
        idle: Duration::from_millis(3000),
        grace: Duration::from_millis(300),
        ..server::serve::Timeouts::default()
    }
}

/// Connections the server has closed for `reason` so far.
fn closed(s: &Running, reason: &str) -> u64 {
    s.state.metrics.summary()["connections"]["closed"][reason]
        .as_u64()
        .unwrap_or(0)
}

/// Waits until the server has counted one more connection closed for `reason` than `before`
/// (the count follows the close by a moment; the guard only catches a hang).
async fn counted(s: &Running, reason: &str, before: u64) {
    let t0 = std::time::Instant::now();
    while closed(s, reason) <= before {
        assert!(
            t0.elapsed() < HANG_GUARD,
            "hang guard: no close for {reason}: {}",
            s.state.metrics.summary()["connections"]
        );
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
}

#[test]
fn bad_json_bodies_get_4xx_naming_the_field_and_never_a_panic() {
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = crate::server::start_seeded("hard-json").await;
        let req = example_request();
        let valid = serde_json::to_vec(&req).unwrap();
        let mut c = Raw::connect(s.http_addr).await;
        // 1. A huge deadline is clamped to the server's, not a panic (REST and gRPC).
        let mut v = serde_json::to_value(&req).unwrap();
        v["deadline"] = serde_json::json!(1e20);
        c.send(&post("/v1/plan", v.to_string().as_bytes(), JSON, ""))
            .await;
        let a = c.answer().await.expect("an answer to deadline 1e20");
        assert_eq!(a.status, 200, "{}", String::from_utf8_lossy(&a.body));
        assert_eq!(a.json()["outcome"]["name"], "SUCCESS");
        let grpc = Client::grpc(&s.grpc).unwrap();
        let r = grpc
            .plan(&PlanRequest {
                deadline: Some(1e20),
                ..req.clone()
            })
            .await
            .unwrap();
        assert_eq!(r.outcome.name, "SUCCESS");
        // (gRPC's 0 is proto3's "absent": the server's deadline.)
        for d in [-1.0, f64::NAN, f64::INFINITY] {
            let e = grpc
                .plan(&PlanRequest {
                    deadline: Some(d),
                    ..req.clone()
                })
                .await
                .unwrap_err();
            assert_eq!(e.api().unwrap().field.as_deref(), Some("deadline"), "{e}");
        }
        // 4. Trailing bytes after the JSON value.
        for tail in [&b" xyz"[..], b"{}", b"\n[1]"] {
            let mut body = valid.clone();
            body.extend_from_slice(tail);
            c.send(&post("/v1/plan", &body, JSON, "")).await;
            let a = c.answer().await.unwrap();
            assert_eq!(a.status, 400, "{:?}", String::from_utf8_lossy(tail));
            assert_eq!(a.json()["error"]["code"], "bad_request");
        }
        // Trailing whitespace is no value: accepted.
        let mut body = valid.clone();
        body.extend_from_slice(b" \r\n\t ");
        c.send(&post("/v1/plan", &body, JSON, "")).await;
        assert_eq!(c.answer().await.unwrap().status, 200);
        // 10. JSON bodies need `Content-Type: application/json` (415), any case, parameters.
        for ct in [
            None,
            Some("text/plain"),
            Some("application/xml"),
            Some("json"),
        ] {
            c.send(&post("/v1/plan", &valid, ct, "")).await;
            let a = c.answer().await.unwrap();
            assert_eq!(a.status, 415, "{ct:?}");
            assert_eq!(a.json()["error"]["field"], "content-type", "{ct:?}");
        }
        for ct in ["application/json; charset=utf-8", "Application/JSON"] {
            c.send(&post("/v1/plan", &valid, Some(ct), "")).await;
            assert_eq!(c.answer().await.unwrap().status, 200, "{ct}");
        }
        // 3. A missing or unknown top-level field is named (`goal` may be replaced by
        // `possible_grasps`: without either, the request is well-formed but unusable, 422).
        for (drop, field, status) in [("goal", "goal", 422), ("scene", "scene", 400)] {
            let mut v = serde_json::to_value(&req).unwrap();
            v.as_object_mut().unwrap().remove(drop);
            c.send(&post("/v1/plan", v.to_string().as_bytes(), JSON, ""))
                .await;
            let a = c.answer().await.unwrap();
            assert_eq!(a.status, status);
            assert_eq!(a.json()["error"]["field"], field, "{:?}", a.json());
        }
        let mut v = serde_json::to_value(&req).unwrap();
        v["colour"] = "red".into();
        c.send(&post("/v1/plan", v.to_string().as_bytes(), JSON, ""))
            .await;
        assert_eq!(c.answer().await.unwrap().json()["error"]["field"], "colour");
        let mut v = serde_json::to_value(&req).unwrap();
        v["goal"].as_object_mut().unwrap().remove("orientation");
        c.send(&post("/v1/plan", v.to_string().as_bytes(), JSON, ""))
            .await;
        assert_eq!(
            c.answer().await.unwrap().json()["error"]["field"],
            "goal.orientation"
        );
        let e = Client::http(&s.http)
            .upload(&rest::UploadRequest {
                entries: vec![],
                idempotency_key: None,
            })
            .await
            .unwrap_err();
        assert_eq!(e.api().unwrap().field.as_deref(), Some("entries"));
        c.send(&post("/v1/action-data", b"{}", JSON, "")).await;
        let a = c.answer().await.unwrap();
        assert_eq!(
            (a.status, a.json()["error"]["field"].as_str()),
            (400, Some("entries"))
        );
        // 12. Idempotency keys of scenes are 1 to 200 characters, like uploads' (REST, gRPC).
        // (An empty key is proto3's "no key" over gRPC: REST only.)
        let long = "k".repeat(100_000);
        for (key, transports) in [("", 1), (long.as_str(), 2)] {
            for c in [Client::http(&s.http), Client::grpc(&s.grpc).unwrap()]
                .into_iter()
                .take(transports)
            {
                let e = c
                    .submit_scene(&rest::SubmitSceneRequest {
                        scene: serde_json::json!({}),
                        idempotency_key: Some(key.into()),
                    })
                    .await
                    .unwrap_err();
                let e = e.api().unwrap();
                assert_eq!(
                    (e.code, e.field.as_deref()),
                    (ErrorCode::InvalidArgument, Some("idempotency_key"))
                );
            }
        }
        // 12. The quaternion norm tolerance is 1e-3, as documented.
        let mut near = req.clone();
        let q = &mut near.goal.as_mut().unwrap().orientation;
        let k = 1.0005 / (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
        (q.x, q.y, q.z, q.w) = (q.x * k, q.y * k, q.z * k, q.w * k);
        assert_eq!(grpc.plan(&near).await.unwrap().outcome.name, "SUCCESS");
        let q = &mut near.goal.as_mut().unwrap().orientation;
        (q.x, q.y, q.z, q.w) = (q.x * 1.002, q.y * 1.002, q.z * 1.002, q.w * 1.002);
        let e = grpc.plan(&near).await.unwrap_err();
        assert!(e.to_string().contains("within 1e-3"), "{e}");
        // 12. A plan made from scratch reports its time parameterization.
        // (The goal and its object moved a few cm on the table, the other objects gone: no
        // stored goal within the pose filter; some of the moves are reachable.)
        let mut planned = 0;
        for (dx, dy) in [
            (0.0, 0.02),
            (0.0, -0.02),
            (-0.02, 0.0),
            (0.02, 0.0),
            (0.0, -0.04),
        ] {
            let mut fresh = req.clone();
            fresh.scene = rest::Scene::Objects(Vec::new());
            fresh.goal.as_mut().unwrap().position.x += dx;
            fresh.goal.as_mut().unwrap().position.y += dy;
            for o in fresh.goal_object.iter_mut().flatten() {
                o.pose.position.x += dx;
                o.pose.position.y += dy;
            }
            let r = grpc.plan(&fresh).await.unwrap();
            if r.provenance.as_deref() == Some("planned") {
                planned += 1;
                let t = r.diagnostics["timing_time"].as_f64().unwrap();
                assert!(t > 0.0, "{}", r.diagnostics);
            }
        }
        assert!(planned > 0, "no move was planned from scratch");
        // 12. One database size in the stats (the store's, pages × page size), and the
        // warm-up done before ready.
        let stats = Client::http(&s.http).stats().await.unwrap();
        assert!(stats.get("database_bytes").is_none(), "{stats}");
        assert!(stats["store"]["database_bytes"].as_u64().unwrap() > 4096);
        assert_eq!(stats["warm_up"]["requests"], 3, "{stats}");
        s.stop().await;
    });
}

#[test]
fn upload_validation_errors_name_their_field() {
    // 3. Time not increasing, wrong or reordered joint names, limits, zero points: each answer
    // carries a `field` key (REST) and names it (gRPC).
    let sc = scene::Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = Arc::new(robot::Robot::hiro(&aad_tests::assets()).unwrap());
    let (upload, _) = planned_uploads(&sc, &robot, 5000, 1).remove(0);
    let t = &upload.trajectories[0].trajectory;
    let last = t.points.len() - 1;
    type Edit = Box<dyn Fn(&mut rest::JointTrajectory)>;
    let cases: Vec<(Edit, String)> = vec![
        (
            Box::new(|t| t.points[2].time_from_start = t.points[1].time_from_start),
            "points[2].time_from_start".into(),
        ),
        (Box::new(|t| t.joint_names.swap(1, 2)), "joint_names".into()),
        (
            Box::new(|t| t.joint_names[0] = "HEAD_JOINT0".into()),
            "joint_names".into(),
        ),
        (
            Box::new(|t| t.points[1].positions[3] = 9.0),
            "points[1].positions[3]".into(),
        ),
        (
            Box::new(|t| t.points[1].velocities[0] = 1e6),
            "points[1].velocities[0]".into(),
        ),
        (Box::new(|t| t.points.clear()), "points".into()),
        (
            Box::new(move |t| t.points[last].positions.push(0.0)),
            format!("points[{last}].positions"),
        ),
    ];
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = short_timeouts("hard-upload", server::serve::Timeouts::default()).await;
        let mut c = Raw::connect(s.http_addr).await;
        let grpc = Client::grpc(&s.grpc).unwrap();
        for (edit, field) in &cases {
            let mut e = upload.clone();
            edit(&mut e.trajectories[0].trajectory);
            let req = rest::UploadRequest {
                entries: vec![e],
                idempotency_key: None,
            };
            let want = format!("entries[0].trajectories[0].trajectory.{field}");
            c.send(&post(
                "/v1/action-data",
                &serde_json::to_vec(&req).unwrap(),
                JSON,
                "",
            ))
            .await;
            let a = c.answer().await.unwrap();
            assert_eq!(a.status, 422, "{want}: {:?}", a.json());
            assert_eq!(a.json()["error"]["field"], want.as_str(), "{:?}", a.json());
            let e = grpc.upload(&req).await.unwrap_err();
            let e = e.api().unwrap();
            assert_eq!(e.code, ErrorCode::InvalidArgument);
            assert_eq!(e.field.as_deref(), Some(want.as_str()), "{e}");
        }
        assert_eq!(
            Client::http(&s.http).stats().await.unwrap()["store"]["entries"],
            1,
            "nothing stored"
        );
        s.stop().await;
    });
}

#[test]
fn oversized_slow_and_idle_connections_are_answered_or_closed() {
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = short_timeouts("hard-conn", quick()).await;
        let valid = serde_json::to_vec(&example_request()).unwrap();
        // 5. A Content-Length over the limit is answered 413 at once, and the connection ends.
        let mut c = Raw::connect(s.http_addr).await;
        c.send(
            b"POST /v1/plan HTTP/1.1\r\nhost: t\r\ncontent-type: application/json\r\ncontent-length: 999999999999\r\n\r\n{\"scene\"",
        )
        .await;
        let a = c.answer().await.expect("an answer to content-length 999999999999");
        assert_eq!(a.status, 413);
        assert_eq!(a.header("connection"), Some("close"));
        assert!(c.closed_by_server().await);
        // 6. Nothing sent at all: closed after the header timeout.
        let before = closed(&s, "header_timeout");
        let mut c = Raw::connect(s.http_addr).await;
        assert!(c.closed_by_server().await);
        counted(&s, "header_timeout", before).await;
        // An incomplete head.
        let before = closed(&s, "header_timeout");
        let mut c = Raw::connect(s.http_addr).await;
        c.send(b"POST /v1/plan HTTP/1.1\r\nhost: t\r\n").await;
        assert!(c.closed_by_server().await);
        counted(&s, "header_timeout", before).await;
        // A head sent one byte at a time (slowloris), never finished: the head's deadline runs
        // from its first byte; the writer stops when the server has closed.
        let before = closed(&s, "header_timeout");
        let mut c = Raw::connect(s.http_addr).await;
        let (mut rd, mut wr) = c.s.split();
        let drip = async {
            for b in b"GET /healthz HTTP/1.1\r\nx-padding: ".iter().cycle() {
                if wr.write_all(&[*b]).await.is_err() {
                    break;
                }
                // (Pacing of the attacker, not an ordering of events.)
                tokio::time::sleep(Duration::from_millis(20)).await;
            }
        };
        let gone = async {
            let mut sink = [0u8; 64];
            while rd.read(&mut sink).await.is_ok_and(|n| n > 0) {}
        };
        guard("slowloris", async {
            tokio::select! {
                _ = drip => {}
                _ = gone => {}
            }
        })
        .await;
        counted(&s, "header_timeout", before).await;
        // An incomplete body: 408, then closed.
        let mut c = Raw::connect(s.http_addr).await;
        let mut req = post("/v1/plan", &valid, JSON, "");
        req.truncate(req.len() - 10);
        c.send(&req).await;
        let a = c.answer().await.expect("an answer to a stalled body");
        assert_eq!(a.status, 408, "{:?}", String::from_utf8_lossy(&a.body));
        assert_eq!(a.json()["error"]["code"], "request_timeout");
        assert!(c.closed_by_server().await);
        // An idle keep-alive connection: closed after the idle timeout.
        let before = closed(&s, "idle");
        let mut c = Raw::connect(s.http_addr).await;
        c.send(&get("/healthz", "")).await;
        assert_eq!(c.answer().await.unwrap().status, 200);
        assert!(c.closed_by_server().await);
        counted(&s, "idle", before).await;
        // The gRPC port: a connection that sends nothing, and one that stops in its preface.
        for bytes in [&b""[..], b"PRI * HTTP/2.0\r\n"] {
            let before = closed(&s, "header_timeout");
            let mut c = Raw::connect(s.grpc_addr).await;
            c.send(bytes).await;
            assert!(c.closed_by_server().await);
            counted(&s, "header_timeout", before).await;
        }
        // An idle HTTP/2 connection after a call gets a GOAWAY; the channel reconnects.
        let before = closed(&s, "idle");
        let g = Client::grpc(&s.grpc).unwrap();
        g.stats().await.unwrap();
        counted(&s, "idle", before).await;
        g.stats().await.unwrap();
        // A gRPC request whose body stalls: DEADLINE_EXCEEDED, not a held stream; one whose
        // message frame is cut short: INVALID_ARGUMENT (both answered in the headers).
        let (status, _) = grpc_raw(s.grpc_addr, "/aad.v1.Planner/Plan", &[0, 0, 0, 0, 9, 0x0a], true).await;
        assert_eq!(status.as_deref(), Some("4"), "stalled body");
        let (status, message) =
            grpc_raw(s.grpc_addr, "/aad.v1.Planner/Plan", &[0, 0, 0, 0, 9, 0x0a], false).await;
        assert_eq!(status.as_deref(), Some("3"), "truncated frame: {message:?}");
        let (_, text) = Client::http(&s.http).raw("GET", "/metrics", None).await.unwrap();
        let text = String::from_utf8(text).unwrap();
        for line in [
            "aad_connections_closed_total{reason=\"idle\"}",
            "aad_connections_closed_total{reason=\"header_timeout\"}",
            "aad_connections_open ",
            "aad_panics_total 0",
        ] {
            assert!(text.contains(line), "{line}: {text}");
        }
        s.stop().await;
    });
}

/// One gRPC call over HTTP/2 with raw body bytes: `stall` keeps the body open after them
/// (never finished), else it ends there. The answer's `grpc-status` and `grpc-message`.
async fn grpc_raw(
    addr: SocketAddr,
    path: &str,
    bytes: &[u8],
    stall: bool,
) -> (Option<String>, Option<String>) {
    use http_body_util::BodyExt;
    let io = hyper_util::rt::TokioIo::new(TcpStream::connect(addr).await.unwrap());
    let (mut send, conn) =
        hyper::client::conn::http2::handshake(hyper_util::rt::TokioExecutor::new(), io)
            .await
            .unwrap();
    tokio::spawn(conn);
    let (tx, rx) = tokio::sync::mpsc::channel::<
        Result<hyper::body::Frame<bytes::Bytes>, std::convert::Infallible>,
    >(1);
    tx.send(Ok(hyper::body::Frame::data(bytes::Bytes::copy_from_slice(
        bytes,
    ))))
    .await
    .unwrap();
    let keep = stall.then_some(tx);
    let body = http_body_util::StreamBody::new(tokio_stream::wrappers::ReceiverStream::new(rx));
    let req = hyper::Request::post(format!("http://{addr}{path}"))
        .header("content-type", "application/grpc")
        .header("te", "trailers")
        .body(body)
        .unwrap();
    let r = guard("a raw grpc call", send.send_request(req))
        .await
        .unwrap();
    let header =
        |h: &hyper::HeaderMap, k: &str| h.get(k).and_then(|v| v.to_str().ok()).map(str::to_string);
    let (mut status, mut message) = (
        header(r.headers(), "grpc-status"),
        header(r.headers(), "grpc-message"),
    );
    if status.is_none() {
        let collected = guard("the grpc trailers", r.into_body().collect())
            .await
            .unwrap();
        if let Some(t) = collected.trailers() {
            status = header(t, "grpc-status");
            message = header(t, "grpc-message");
        }
    }
    drop(keep);
    (status, message)
}

#[test]
fn connections_beyond_the_limit_are_closed_and_counted() {
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = short_timeouts(
            "hard-limit",
            server::serve::Timeouts {
                max_connections: 4,
                ..server::serve::Timeouts::default()
            },
        )
        .await;
        // Four connections, each seen to be served (so each holds a permit).
        let mut held = Vec::new();
        for _ in 0..4 {
            let mut c = Raw::connect(s.http_addr).await;
            c.send(&get("/healthz", "")).await;
            assert_eq!(c.answer().await.unwrap().status, 200);
            held.push(c);
        }
        // The fifth is closed at once, on either port.
        for addr in [s.http_addr, s.grpc_addr] {
            let mut c = Raw::connect(addr).await;
            c.send(&get("/healthz", "")).await;
            assert!(c.answer().await.is_none(), "served beyond the limit");
        }
        assert_eq!(
            s.state.metrics.summary()["connections"]["refused"],
            2,
            "{}",
            s.state.metrics.summary()
        );
        // One closes: a new one is served again.
        drop(held.pop());
        let t0 = std::time::Instant::now();
        while s.state.connections.available_permits() == 0 {
            assert!(t0.elapsed() < HANG_GUARD, "hang guard: permit not returned");
            tokio::time::sleep(Duration::from_millis(5)).await;
        }
        let mut c = Raw::connect(s.http_addr).await;
        c.send(&get("/healthz", "")).await;
        assert_eq!(c.answer().await.unwrap().status, 200);
        drop((c, held));
        s.stop().await;
    });
}

#[test]
fn a_panicking_handler_answers_500_with_a_request_id_and_the_connection_lives() {
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = short_timeouts("hard-panic", server::serve::Timeouts::default()).await;
        let valid = serde_json::to_vec(&example_request()).unwrap();
        let mut c = Raw::connect(s.http_addr).await;
        for fault in [server::Fault::PanicInHandler, server::Fault::PanicInTask] {
            s.state
                .fault
                .store(fault as u8, std::sync::atomic::Ordering::Relaxed);
            c.send(&post(
                "/v1/plan",
                &valid,
                JSON,
                "x-request-id: robot-7-req-1\r\n",
            ))
            .await;
            let a = c
                .answer()
                .await
                .expect("an answer from a panicking handler");
            assert_eq!(a.status, 500, "{fault:?}");
            let body = a.json();
            assert_eq!(body["error"]["code"], "internal");
            assert_eq!(body["error"]["request_id"], "robot-7-req-1", "{body}");
            assert_eq!(a.header("x-request-id"), Some("robot-7-req-1"));
            // The same connection answers the next request.
            c.send(&get("/healthz", "")).await;
            let a = c.answer().await.unwrap();
            assert_eq!(a.status, 200);
            assert!(a.header("x-request-id").is_some_and(|id| !id.is_empty()));
        }
        // gRPC: INTERNAL with the request id in the metadata; the channel lives on.
        let channel = tonic::transport::Endpoint::from_shared(s.grpc.clone())
            .unwrap()
            .connect()
            .await
            .unwrap();
        let mut planner = wire::pb::planner_client::PlannerClient::new(channel);
        for fault in [server::Fault::PanicInHandler, server::Fault::PanicInTask] {
            s.state
                .fault
                .store(fault as u8, std::sync::atomic::Ordering::Relaxed);
            let e = planner
                .plan(wire::pb::PlanRequest::from(example_request()))
                .await
                .unwrap_err();
            assert_eq!(e.code(), tonic::Code::Internal, "{e}");
            assert!(e.message().contains("request id"), "{e}");
            assert!(
                e.metadata().get("x-request-id").is_some(),
                "{fault:?}: {e:?}"
            );
            let ok = planner
                .plan(wire::pb::PlanRequest::from(example_request()))
                .await
                .unwrap()
                .into_inner();
            assert_eq!(ok.outcome.unwrap().name, "SUCCESS");
        }
        assert_eq!(s.state.metrics.panics(), 4);
        let (_, text) = Client::http(&s.http)
            .raw("GET", "/metrics", None)
            .await
            .unwrap();
        assert!(String::from_utf8_lossy(&text).contains("aad_panics_total 4"));
        s.stop().await;
    });
}

#[test]
fn rejected_tokens_leave_the_keep_alive_connection_usable() {
    // 11. A 401/403 on a POST whose body the handler did not need: the body is read anyway, so
    // the next request on the same connection is answered (240 rounds, no reset).
    use server::auth::{Role, Tokens};
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 1,
            tokens: Tokens::new(&[
                ("robot-0123456789abcdef", Role::Robot),
                ("fleet-0123456789abcdef", Role::Fleet),
            ]),
            ..server::Config::default()
        };
        let s = start(&fresh_dir("hard-keepalive"), config).await;
        let valid = serde_json::to_vec(&example_request()).unwrap();
        let mut c = Raw::connect(s.http_addr).await;
        for i in 0..240 {
            let (auth, want) = if i % 2 == 0 {
                ("", 401)
            } else {
                ("authorization: Bearer fleet-0123456789abcdef\r\n", 403)
            };
            c.send(&post("/v1/plan", &valid, JSON, auth)).await;
            let a = c
                .answer()
                .await
                .unwrap_or_else(|| panic!("round {i}: reset"));
            assert_eq!(a.status, want, "round {i}");
            c.send(&get("/healthz", "")).await;
            assert_eq!(c.answer().await.unwrap().status, 200, "round {i}");
        }
        // 9. With tokens the document says which operations need one.
        let (_, doc) = Client::http(&s.http)
            .raw("GET", "/openapi.json", None)
            .await
            .unwrap();
        let doc: serde_json::Value = serde_json::from_slice(&doc).unwrap();
        assert_eq!(
            doc["paths"]["/v1/plan"]["post"]["security"][0]["bearer"],
            serde_json::json!([])
        );
        assert!(doc["paths"]["/v1/plan"]["post"]["responses"]["401"].is_object());
        s.stop().await;
    });
}

#[test]
fn shutdown_closes_half_sent_requests_after_the_grace_period() {
    // 7. A client holds a half-sent REST request (and an idle gRPC connection): the stop still
    // ends `serve` — after the grace period — and requests sent in full are answered.
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let mut s = short_timeouts(
            "hard-stop",
            server::serve::Timeouts {
                // Longer than any wait below: only the shutdown can end these connections.
                header: Duration::from_secs(3600),
                body: Duration::from_secs(3600),
                idle: Duration::from_secs(3600),
                grace: Duration::from_millis(300),
                ..server::serve::Timeouts::default()
            },
        )
        .await;
        let mut head = Raw::connect(s.http_addr).await;
        head.send(b"POST /v1/plan HTTP/1.1\r\nhost: t\r\n").await;
        let mut body = Raw::connect(s.http_addr).await;
        let mut req = post(
            "/v1/plan",
            &serde_json::to_vec(&example_request()).unwrap(),
            JSON,
            "",
        );
        req.truncate(req.len() / 2);
        body.send(&req).await;
        let mut idle = Raw::connect(s.grpc_addr).await;
        // Both connections are open on the server before the stop.
        let t0 = std::time::Instant::now();
        while s.state.metrics.summary()["connections"]["open"].as_u64() < Some(3) {
            assert!(
                t0.elapsed() < HANG_GUARD,
                "hang guard: connections not accepted"
            );
            tokio::time::sleep(Duration::from_millis(5)).await;
        }
        s.signal_stop();
        guard("serve did not return after the grace period", &mut s.done)
            .await
            .unwrap()
            .unwrap();
        for c in [&mut head, &mut body, &mut idle] {
            assert!(c.closed_by_server().await);
        }
        let closed = &s.state.metrics.summary()["connections"]["closed"];
        // (The half-sent body holds a request in flight: closed at the end of the grace.)
        assert!(closed["shutdown"].as_u64() >= Some(1), "{closed}");
    });
}

/// Raw bytes as a gRPC message, both ways (for malformed requests).
#[derive(Clone, Copy, Default)]
struct RawCodec;

impl tonic::codec::Codec for RawCodec {
    type Encode = Vec<u8>;
    type Decode = Vec<u8>;
    type Encoder = RawCodec;
    type Decoder = RawCodec;
    fn encoder(&mut self) -> RawCodec {
        RawCodec
    }
    fn decoder(&mut self) -> RawCodec {
        RawCodec
    }
}

impl tonic::codec::Encoder for RawCodec {
    type Item = Vec<u8>;
    type Error = tonic::Status;
    fn encode(
        &mut self,
        item: Vec<u8>,
        dst: &mut tonic::codec::EncodeBuf<'_>,
    ) -> Result<(), tonic::Status> {
        dst.put_slice(&item);
        Ok(())
    }
}

impl tonic::codec::Decoder for RawCodec {
    type Item = Vec<u8>;
    type Error = tonic::Status;
    fn decode(
        &mut self,
        src: &mut tonic::codec::DecodeBuf<'_>,
    ) -> Result<Option<Vec<u8>>, tonic::Status> {
        let n = src.remaining();
        Ok(Some(src.copy_to_bytes(n).to_vec()))
    }
}

#[test]
fn grpc_malformed_messages_are_invalid_argument_and_both_reflection_versions_answer() {
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = short_timeouts("hard-grpc", server::serve::Timeouts::default()).await;
        let channel = tonic::transport::Endpoint::from_shared(s.grpc.clone())
            .unwrap()
            .connect()
            .await
            .unwrap();
        // 2. Every method of aad.v1.Planner: an incomplete varint, a wire type that does not
        // exist.
        let methods = [
            "Plan",
            "UploadActionData",
            "SubmitScene",
            "GetJob",
            "Feedback",
            "Stats",
        ];
        for bad in [vec![0xff, 0xff, 0xff], vec![0x0f]] {
            for m in methods {
                let mut g = tonic::client::Grpc::new(channel.clone());
                g.ready().await.unwrap();
                let path: tonic::codegen::http::uri::PathAndQuery =
                    format!("/aad.v1.Planner/{m}").parse().unwrap();
                let e = g
                    .unary(tonic::Request::new(bad.clone()), path, RawCodec)
                    .await
                    .unwrap_err();
                assert_eq!(e.code(), tonic::Code::InvalidArgument, "{m}: {e}");
                assert!(e.message().contains("not a valid"), "{m}: {e}");
            }
            let mut g = tonic::client::Grpc::new(channel.clone());
            g.ready().await.unwrap();
            let e = g
                .client_streaming(
                    tonic::Request::new(tokio_stream::iter(vec![bad.clone()])),
                    "/aad.v1.Planner/UploadActionDataStream".parse().unwrap(),
                    RawCodec,
                )
                .await
                .unwrap_err();
            assert_eq!(e.code(), tonic::Code::InvalidArgument, "stream: {e}");
        }
        // 8. Reflection v1alpha (older grpcurl, grpc_cli, Python's stubs) beside v1.
        use tonic_reflection::pb::v1alpha::server_reflection_request::MessageRequest;
        use tonic_reflection::pb::v1alpha::server_reflection_response::MessageResponse;
        let mut refl =
            tonic_reflection::pb::v1alpha::server_reflection_client::ServerReflectionClient::new(
                channel.clone(),
            );
        let list = tonic_reflection::pb::v1alpha::ServerReflectionRequest {
            host: String::new(),
            message_request: Some(MessageRequest::ListServices(String::new())),
        };
        let file = tonic_reflection::pb::v1alpha::ServerReflectionRequest {
            host: String::new(),
            message_request: Some(MessageRequest::FileContainingSymbol(
                "aad.v1.Planner".into(),
            )),
        };
        let mut stream = refl
            .server_reflection_info(tokio_stream::iter([list, file]))
            .await
            .unwrap()
            .into_inner();
        let msg = stream.message().await.unwrap().unwrap();
        let Some(MessageResponse::ListServicesResponse(l)) = msg.message_response else {
            panic!("{msg:?}");
        };
        let names: Vec<String> = l.service.into_iter().map(|s| s.name).collect();
        assert!(names.contains(&"aad.v1.Planner".to_string()), "{names:?}");
        let msg = stream.message().await.unwrap().unwrap();
        let Some(MessageResponse::FileDescriptorResponse(f)) = msg.message_response else {
            panic!("{msg:?}");
        };
        assert!(!f.file_descriptor_proto.is_empty());
        s.stop().await;
    });
}

#[test]
fn the_openapi_document_matches_what_the_server_answers() {
    // 9. Without tokens no operation needs the Authorization header; every documented status
    // of a route is one it can answer, and the 404 of an unknown job is documented.
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = short_timeouts("hard-openapi", server::serve::Timeouts::default()).await;
        let http = Client::http(&s.http);
        let (_, doc) = http.raw("GET", "/openapi.json", None).await.unwrap();
        let doc: serde_json::Value = serde_json::from_slice(&doc).unwrap();
        for (path, ops) in doc["paths"].as_object().unwrap() {
            for (method, op) in ops.as_object().unwrap() {
                assert!(
                    op.get("security").is_none(),
                    "{method} {path} needs a token"
                );
                let r = op["responses"].as_object().unwrap();
                assert!(
                    !r.contains_key("401") && !r.contains_key("403"),
                    "{method} {path}"
                );
                if op.get("requestBody").is_some() {
                    for code in ["400", "408", "413", "415", "422"] {
                        assert!(r.contains_key(code), "{method} {path}: {code}");
                    }
                }
            }
        }
        let job = &doc["paths"]["/v1/jobs/{id}"]["get"]["responses"];
        assert!(job["404"].is_object(), "{job}");
        let (status, body) = http.raw("GET", "/v1/jobs/424242", None).await.unwrap();
        assert_eq!(status, 404, "{}", String::from_utf8_lossy(&body));
        // Every error code the server can send is in the schema's list.
        let codes: Vec<&str> = doc["components"]["schemas"]["Error"]["properties"]["error"]
            ["properties"]["code"]["enum"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|v| v.as_str())
            .collect();
        for c in ErrorCode::ALL {
            assert!(codes.contains(&c.name()), "{}", c.name());
        }
        s.stop().await;
    });
}

#[test]
fn the_api_reference_exists_and_covers_every_operation_and_code() {
    // 12. The proto points to docs/API.md; it must exist and name every REST path, gRPC method
    // and error code.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let proto = std::fs::read_to_string(root.join("proto/aad/v1/planner.proto")).unwrap();
    assert!(proto.contains("docs/API.md"));
    let api = std::fs::read_to_string(root.join("docs/API.md")).expect("docs/API.md exists");
    let doc: serde_json::Value = serde_json::from_str(server::http::OPENAPI).unwrap();
    for path in doc["paths"].as_object().unwrap().keys() {
        assert!(api.contains(path.as_str()), "docs/API.md lacks {path}");
    }
    for m in proto
        .lines()
        .filter_map(|l| l.trim().strip_prefix("rpc "))
        .filter_map(|l| l.split('(').next())
    {
        assert!(api.contains(m), "docs/API.md lacks the rpc {m}");
    }
    for c in ErrorCode::ALL {
        assert!(api.contains(c.name()), "docs/API.md lacks {}", c.name());
    }
}

#[test]
fn an_http2_client_that_stops_answering_pings_is_disconnected() {
    // HTTP/2 keep-alive: the server PINGs; a peer that no longer answers (its connection is not
    // polled any more, as with a dead host) is closed after the keep-alive timeout, long before
    // the idle timeout.
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let s = short_timeouts(
            "hard-ping",
            server::serve::Timeouts {
                // Only the keep-alive may close this connection.
                header: Duration::from_secs(3600),
                idle: Duration::from_secs(3600),
                keepalive_interval: Duration::from_millis(200),
                keepalive: Duration::from_millis(500),
                ..server::serve::Timeouts::default()
            },
        )
        .await;
        let before = closed(&s, "error");
        // The h2 crate's client leaves the connection to its caller (hyper's would drive it
        // on a task of its own and keep answering PINGs).
        let tcp = TcpStream::connect(s.grpc_addr).await.unwrap();
        let (client, conn) = h2::client::handshake(tcp).await.unwrap();
        let (stop_tx, stop_rx) = tokio::sync::oneshot::channel::<()>();
        tokio::spawn(async move {
            let mut conn = std::pin::pin!(conn);
            tokio::select! {
                _ = &mut conn => {}
                _ = stop_rx => {}
            }
            // Held, never polled again: PINGs go unanswered.
            std::future::pending::<()>().await;
        });
        // One call while the client is alive.
        let mut client = client.ready().await.unwrap();
        let req = hyper::Request::post(format!(
            "http://{}/grpc.health.v1.Health/Check",
            s.grpc_addr
        ))
        .header("content-type", "application/grpc")
        .header("te", "trailers")
        .body(())
        .unwrap();
        let (response, mut body) = client.send_request(req, false).unwrap();
        body.send_data(bytes::Bytes::from_static(&[0, 0, 0, 0, 0]), true)
            .unwrap();
        let r = guard("a health check", response).await.unwrap();
        assert_eq!(r.status(), 200);
        // (The client handle is kept: dropping the last one makes the h2 connection close
        // itself gracefully, which is not what this test is about.)
        drop((r, body));
        stop_tx.send(()).unwrap();
        counted(&s, "error", before).await;
        drop(client);
        s.stop().await;
    });
}
