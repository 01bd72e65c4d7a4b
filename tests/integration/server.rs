//! The planning server (issue 7) started in-process on 127.0.0.1:0 over a real database file,
//! driven through the thin client over REST and gRPC.

use std::sync::Arc;
use std::time::Duration;

use client::Client;
use ingest::GenerateSpec;
use planner::GraspOptions;
use robot::Robot;
use scene::{Scenario, Scene};
use store::Store;
use wire::ErrorCode;
use wire::rest::{self, PlanRequest};

/// An empty directory for one test's database.
pub(crate) fn fresh_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("aad-server-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The README's example request.
pub(crate) fn example_request() -> PlanRequest {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/plan-request.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A server running in this process (the one test-server helper of the suite).
pub(crate) struct Running {
    /// `http://127.0.0.1:port` of REST.
    pub http: String,
    /// `http://127.0.0.1:port` of gRPC.
    pub grpc: String,
    /// REST's address.
    pub http_addr: std::net::SocketAddr,
    /// gRPC's address.
    pub grpc_addr: std::net::SocketAddr,
    /// The server's state (metrics, index, fault injection).
    pub state: Arc<server::State>,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    /// The serving task.
    pub done: tokio::task::JoinHandle<Result<(), server::ServerError>>,
}

impl Running {
    /// Asks the server to stop (as SIGTERM does).
    pub fn signal_stop(&mut self) {
        if let Some(tx) = self.stop.take() {
            let _ = tx.send(());
        }
    }

    /// Stops the server and waits until `serve` has returned.
    pub async fn stop(mut self) {
        self.signal_stop();
        (&mut self.done).await.unwrap().unwrap();
    }

    /// Waits until the index holds entry `id` (an event; the guard only catches a hang).
    pub async fn wait_for_entry(&self, id: i64) {
        let state = self.state.clone();
        let found =
            tokio::task::spawn_blocking(move || state.index.wait_for(id, Duration::from_secs(300)))
                .await
                .unwrap();
        assert!(
            found,
            "entry {id} never reached the index: {:?}",
            self.state.index.status()
        );
    }
}

/// Starts a server on 127.0.0.1:0 over the database in `dir` (the repository's assets) and
/// waits until it is ready (seeded, warmed up).
pub(crate) async fn start(dir: &std::path::Path, config: server::Config) -> Running {
    let config = server::Config {
        data_dir: dir.to_path_buf(),
        assets_dir: aad_tests::assets(),
        ..config
    };
    let state = Arc::new(
        tokio::task::spawn_blocking(move || server::open_state(config))
            .await
            .unwrap()
            .unwrap(),
    );
    let http = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let grpc = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let (h, g) = (http.local_addr().unwrap(), grpc.local_addr().unwrap());
    let (tx, rx) = tokio::sync::oneshot::channel::<()>();
    let done = tokio::spawn(server::serve(
        server::Listeners { http, grpc },
        state.clone(),
        async {
            let _ = rx.await;
        },
    ));
    // Ready once seeding (if any) and the warm-up are over: a condition polled, no deadline
    // but a guard against a hang.
    let t0 = std::time::Instant::now();
    while !state.ready.load(std::sync::atomic::Ordering::Relaxed) {
        assert!(
            t0.elapsed() < Duration::from_secs(600),
            "hang guard: the server never became ready"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    Running {
        http: format!("http://{h}"),
        grpc: format!("http://{g}"),
        http_addr: h,
        grpc_addr: g,
        state,
        stop: Some(tx),
        done,
    }
}

/// A server in `fresh_dir(name)` seeded with one entry (the README's example is stored) and a
/// generous deadline: plans from scratch must not time out on a loaded machine.
pub(crate) async fn start_seeded(name: &str) -> Running {
    let config = server::Config {
        seed_entries: 1,
        deadline: Duration::from_secs(30),
        ..server::Config::default()
    };
    start(&fresh_dir(name), config).await
}

/// Whether every segment of trajectory `t` is free at 1 mm for `robot` (self-collision
/// included) in the exact scene of `req` (the table, its objects, its goal object).
pub(crate) fn free_at_1mm(
    robot: &Arc<Robot>,
    req: &PlanRequest,
    t: &rest::JointTrajectory,
) -> bool {
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let p = server::convert::prepare(&sc, robot, req).unwrap();
    let world = robot::CollisionWorld::new(robot.clone(), &p.environment).unwrap();
    t.points.windows(2).all(|w| {
        world
            .check_motion_with(&w[0].positions, &w[1].positions, 0.001)
            .unwrap()
            .valid
    })
}

/// The REST scene (objects, goal excluded) and goal object of a stored scene.
pub(crate) fn request_parts(
    sc: &Scenario,
    scene: &Scene,
) -> (Vec<rest::SceneObject>, Vec<rest::SceneObject>) {
    let r = server::convert::plan_request(sc, scene, &robot::Iso::identity()).unwrap();
    let rest::Scene::Objects(objects) = r.scene else {
        unreachable!("plan_request gives objects")
    };
    (objects, r.goal_object.unwrap_or_default())
}

pub(crate) fn rest_pose(g: &store::GoalPose) -> rest::Pose {
    server::convert::rest_pose(&robot::Pose {
        position: g.position,
        orientation: g.orientation,
    })
}

#[test]
fn the_server_answers_plans_over_rest_and_grpc_and_refuses_bad_input_by_field() {
    let dir = fresh_dir("main");
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    let db = dir.join("aad.sqlite");
    let mut st = Store::open(&db).unwrap();
    let spec = GenerateSpec {
        condition: "2".into(),
        count: 8,
        seed: 40,
        batch: 4,
    };
    ingest::generate(
        &mut st,
        &sc,
        &robot,
        &GraspOptions::default(),
        &spec,
        |_| {},
    )
    .unwrap();
    let entry = st.load_all_with_scenes().unwrap().remove(0);
    let scene: Scene = serde_json::from_str(entry.scene.as_deref().unwrap()).unwrap();
    let (objects, goal_object) = request_parts(&sc, &scene);
    let request = PlanRequest {
        goal_object: Some(goal_object),
        ..PlanRequest::new(
            rest::Scene::Objects(objects),
            rest_pose(&entry.trajectories[0].goal),
        )
    };
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 0,
            max_body_bytes: 1 << 20,
            poll: Duration::from_millis(100),
            ..server::Config::default()
        };
        let s = start(&dir, config).await;
        let http = Client::http(&s.http);
        let grpc = Client::grpc(&s.grpc).unwrap();
        // The stored scene and goal: its own trajectory, checked, over both transports.
        for (name, c) in [("rest", &http), ("grpc", &grpc)] {
            let r = c.plan(&request).await.unwrap();
            assert_eq!(
                (r.outcome.code, r.outcome.name.as_str()),
                (1, "SUCCESS"),
                "{name}: {r:?}"
            );
            assert_eq!(r.provenance.as_deref(), Some("retrieved"), "{name}");
            assert_eq!(r.entry, Some(entry.id), "{name}");
            assert!(r.checked);
            let t = r.trajectory.unwrap();
            assert_eq!(t.joint_names, robot.group().joint_names);
            assert_eq!(t.points[0].positions, entry.trajectories[0].waypoints[0]);
            assert_eq!(r.diagnostics["mode"], "verified", "{name}");
            // Paper mode: unchecked.
            let p = c
                .plan(&PlanRequest {
                    mode: Some(rest::Mode::Paper),
                    ..request.clone()
                })
                .await
                .unwrap();
            assert_eq!((p.entry, p.checked), (Some(entry.id), false), "{name}");
            // A goal off the table: a planning outcome, not a transport error.
            let mut off = request.clone();
            off.goal.as_mut().unwrap().position.x += 2.0;
            off.mode = Some(rest::Mode::Paper);
            let f = c.plan(&off).await.unwrap();
            assert_eq!(
                (f.outcome.code, f.outcome.name.as_str()),
                (-1, "NO_USABLE_SAMPLE"),
                "{name}"
            );
            assert!(f.trajectory.is_none());
            off.mode = None;
            let f = c.plan(&off).await.unwrap();
            assert!(f.outcome.code < 0, "{name}: {f:?}");
        }
        // Bad input names the field, over both transports; never a 500.
        let bad = |f: &dyn Fn(&mut PlanRequest)| {
            let mut r = request.clone();
            f(&mut r);
            r
        };
        let cases: Vec<(PlanRequest, &str)> = vec![
            (
                bad(&|r| r.goal.as_mut().unwrap().orientation.w += 0.3),
                "goal.orientation",
            ),
            (bad(&|r| r.start = Some(vec![0.0; 6])), "start"),
            (bad(&|r| r.start = Some(vec![9.0; 7])), "start"),
            (bad(&|r| r.deadline = Some(-1.0)), "deadline"),
            (
                bad(&|r| {
                    if let rest::Scene::Objects(o) = &mut r.scene {
                        o[0].shape.dimensions = vec![0.1];
                    }
                }),
                "scene.objects[0].shape.dimensions",
            ),
            (
                bad(&|r| {
                    if let rest::Scene::Objects(o) = &mut r.scene {
                        o[1].pose.position.y = f64::INFINITY;
                    }
                }),
                "scene.objects[1].pose.position.y",
            ),
            (
                bad(&|r| r.scene = rest::Scene::Voxels(vec![10_000_000])),
                "scene.voxels[0]",
            ),
        ];
        for (req, field) in &cases {
            for (name, c) in [("rest", &http), ("grpc", &grpc)] {
                let e = c.plan(req).await.expect_err(field);
                let e = e.api().unwrap_or_else(|| panic!("{name} {field}: {e}"));
                // (JSON has no infinity: serde_json sends null, a schema error, 400 not 422.)
                assert!(
                    matches!(e.code, ErrorCode::InvalidArgument | ErrorCode::BadRequest),
                    "{name} {field}: {e}"
                );
                assert!(e.to_string().contains(field), "{name} {field}: {e}");
            }
        }
        // REST-only shapes of bad input: not JSON, a missing field, a body over the limit.
        let (status, body) = http
            .raw("POST", "/v1/plan", Some(b"{".to_vec()))
            .await
            .unwrap();
        assert_eq!(status, 400, "{}", String::from_utf8_lossy(&body));
        let mut v = serde_json::to_value(&request).unwrap();
        v.as_object_mut().unwrap().remove("scene");
        let (status, body) = http
            .raw("POST", "/v1/plan", Some(v.to_string().into_bytes()))
            .await
            .unwrap();
        assert_eq!(status, 400);
        assert!(String::from_utf8_lossy(&body).contains("scene"));
        // A body over the limit: refused with 413 from its Content-Length, before it is read.
        // (Sent as headers only: a client still writing a large body when the server answers
        // and closes may see its write fail instead of the answer, on a loaded machine.)
        let big = serde_json::to_vec(&PlanRequest {
            scene: rest::Scene::Voxels(vec![0; 700_000]),
            ..request.clone()
        })
        .unwrap();
        let mut c = crate::hardening::Raw::connect(s.http_addr).await;
        c.send(
            format!(
                "POST /v1/plan HTTP/1.1\r\nhost: t\r\ncontent-type: application/json\r\n\
                 content-length: {}\r\n\r\n",
                big.len()
            )
            .as_bytes(),
        )
        .await;
        assert_eq!(c.answer().await.expect("an answer").status, 413);
        // Over gRPC the message-size limit answers RESOURCE_EXHAUSTED.
        let e = grpc
            .plan(&PlanRequest {
                // (Five bytes each on the wire.)
                scene: rest::Scene::Voxels(vec![u32::MAX; 300_000]),
                ..request.clone()
            })
            .await
            .unwrap_err();
        assert_eq!(
            e.api().map(|e| e.code),
            Some(ErrorCode::PayloadTooLarge),
            "{}",
            e.to_string().chars().take(300).collect::<String>()
        );
        let (status, _) = http.raw("GET", "/nowhere", None).await.unwrap();
        assert_eq!(status, 404);
        // The OpenAPI document lists every REST path, and each one answers (not 404).
        let (status, doc) = http.raw("GET", "/openapi.json", None).await.unwrap();
        assert_eq!(status, 200);
        let doc: serde_json::Value = serde_json::from_slice(&doc).unwrap();
        let mut paths: Vec<&str> = doc["paths"]
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        paths.sort();
        assert_eq!(
            paths,
            [
                "/healthz",
                "/metrics",
                "/openapi.json",
                "/readyz",
                "/v1/action-data",
                "/v1/feedback",
                "/v1/jobs/{id}",
                "/v1/plan",
                "/v1/scenes",
                "/v1/stats"
            ]
        );
        for (path, method) in doc["paths"].as_object().unwrap().iter().flat_map(|(p, m)| {
            m.as_object()
                .unwrap()
                .keys()
                .map(move |k| (p.replace("{id}", "1"), k.to_uppercase()))
        }) {
            // (A route that exists may still answer 404 for a missing job, but not "no such path".)
            let (status, body) = http
                .raw(&method, &path, Some(b"{}".to_vec()))
                .await
                .unwrap();
            assert!(
                !String::from_utf8_lossy(&body).contains("no such path"),
                "{method} {path}"
            );
            assert_ne!(status, 405, "{method} {path}");
        }
        // gRPC health and reflection.
        let channel = tonic::transport::Endpoint::from_shared(s.grpc.clone())
            .unwrap()
            .connect()
            .await
            .unwrap();
        let mut health = tonic_health::pb::health_client::HealthClient::new(channel.clone());
        let h = health
            .check(tonic_health::pb::HealthCheckRequest {
                service: "aad.v1.Planner".into(),
            })
            .await
            .unwrap()
            .into_inner();
        assert_eq!(
            h.status,
            tonic_health::pb::health_check_response::ServingStatus::Serving as i32
        );
        {
            use tonic_reflection::pb::v1::server_reflection_request::MessageRequest;
            use tonic_reflection::pb::v1::server_reflection_response::MessageResponse;
            let mut refl =
                tonic_reflection::pb::v1::server_reflection_client::ServerReflectionClient::new(
                    channel,
                );
            let req = tonic_reflection::pb::v1::ServerReflectionRequest {
                host: String::new(),
                message_request: Some(MessageRequest::ListServices(String::new())),
            };
            let mut stream = refl
                .server_reflection_info(tokio_stream::iter([req]))
                .await
                .unwrap()
                .into_inner();
            let msg = stream.message().await.unwrap().unwrap();
            let Some(MessageResponse::ListServicesResponse(list)) = msg.message_response else {
                panic!("{msg:?}");
            };
            let names: Vec<String> = list.service.into_iter().map(|s| s.name).collect();
            assert!(names.contains(&"aad.v1.Planner".to_string()), "{names:?}");
            assert!(
                names.contains(&"grpc.health.v1.Health".to_string()),
                "{names:?}"
            );
        }
        // Health, readiness, metrics, stats.
        assert_eq!(http.raw("GET", "/healthz", None).await.unwrap().0, 200);
        let (status, metrics) = http.raw("GET", "/metrics", None).await.unwrap();
        let metrics = String::from_utf8(metrics).unwrap();
        assert_eq!(status, 200);
        assert!(
            metrics.contains("aad_plan_requests_total{outcome=\"SUCCESS\"}"),
            "{metrics}"
        );
        assert!(metrics.contains("aad_index_entries 8"), "{metrics}");
        for c in [&http, &grpc] {
            let stats = c.stats().await.unwrap();
            assert_eq!(stats["index"]["entries"], 8, "{stats}");
            assert!(stats["requests"]["plan"]["count"].as_u64().unwrap() >= 4);
        }
        // An entry stored while the server runs is served within a second.
        let spec = GenerateSpec {
            condition: "2".into(),
            count: 2,
            seed: 700,
            batch: 1,
        };
        let mut st = Store::open(&db).unwrap();
        ingest::generate(
            &mut st,
            &sc,
            &robot,
            &GraspOptions::default(),
            &spec,
            |_| {},
        )
        .unwrap();
        let newest = st.load_all_with_scenes().unwrap().pop().unwrap();
        let scene: Scene = serde_json::from_str(newest.scene.as_deref().unwrap()).unwrap();
        let (objects, goal_object) = request_parts(&sc, &scene);
        let fresh = PlanRequest {
            scene: rest::Scene::Objects(objects),
            goal: Some(rest_pose(&newest.trajectories[0].goal)),
            goal_object: Some(goal_object),
            mode: Some(rest::Mode::Paper),
            ..request.clone()
        };
        // (How soon: the follower-lag benchmark in docs/PERFORMANCE.md. Here: once the index
        // has it, it is served.)
        s.wait_for_entry(newest.id).await;
        let r = http.plan(&fresh).await.unwrap();
        assert_eq!(r.entry, Some(newest.id), "not served: {r:?}");
        // Feedback: a trajectory that keeps failing stops being served.
        let report = |outcome: &str| rest::FeedbackRequest {
            entry: entry.id,
            ordinal: 0,
            outcome: outcome.into(),
            message: Some("test".into()),
        };
        let f = http.feedback(&report("success")).await.unwrap();
        assert_eq!((f.successes, f.failures, f.served), (1, 0, true));
        grpc.feedback(&report("collision")).await.unwrap();
        let f = http.feedback(&report("collision")).await.unwrap();
        assert!(f.served, "two failures against one success: still served");
        let f = grpc.feedback(&report("aborted")).await.unwrap();
        assert_eq!((f.successes, f.failures, f.served), (1, 3, false));
        let r = http
            .plan(&PlanRequest {
                mode: Some(rest::Mode::Paper),
                ..request.clone()
            })
            .await
            .unwrap();
        assert_ne!(
            r.entry,
            Some(entry.id),
            "a withdrawn trajectory is not served: {r:?}"
        );
        for c in [&http, &grpc] {
            let e = c.feedback(&report("exploded")).await.unwrap_err();
            assert!(e.to_string().contains("outcome"), "{e}");
            let e = c
                .feedback(&rest::FeedbackRequest {
                    entry: 999_999,
                    ..report("success")
                })
                .await
                .unwrap_err();
            assert_eq!(
                e.api().map(|a| a.code),
                Some(ErrorCode::InvalidArgument),
                "{e}"
            );
            assert!(e.to_string().contains("entry"), "{e}");
        }
        // Shutdown: serve returns.
        s.stop().await;
        // After a restart on the same database the withdrawal holds.
        let config = server::Config {
            seed_entries: 0,
            ..server::Config::default()
        };
        let s = start(&dir, config).await;
        let r = Client::http(&s.http)
            .plan(&PlanRequest {
                mode: Some(rest::Mode::Paper),
                ..request.clone()
            })
            .await
            .unwrap();
        assert_ne!(r.entry, Some(entry.id), "{r:?}");
        s.stop().await;
    });
}

#[test]
fn an_empty_database_is_seeded_and_the_readme_example_request_is_answered() {
    // The README's example request (`examples/plan-request.json`) is the first scene of the
    // starter set the server generates into an empty database. AAD_WRITE_EXAMPLES=1 rewrites it.
    let dir = fresh_dir("seed");
    let example =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/plan-request.json");
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 3,
            ..server::Config::default()
        };
        let s = start(&dir, config).await;
        let http = Client::http(&s.http);
        let stats = http.stats().await.unwrap();
        assert_eq!(stats["index"]["entries"], 3, "{stats}");
        assert_eq!(stats["ready"], true);
        if std::env::var_os("AAD_WRITE_EXAMPLES").is_some() {
            let first = Store::open(&dir.join("aad.sqlite"))
                .unwrap()
                .load_all_with_scenes()
                .unwrap()
                .remove(0);
            let scene: Scene = serde_json::from_str(first.scene.as_deref().unwrap()).unwrap();
            let (objects, goal_object) = request_parts(&sc, &scene);
            let req = PlanRequest {
                goal_object: Some(goal_object),
                mode: Some(rest::Mode::Verified),
                ..PlanRequest::new(
                    rest::Scene::Objects(objects),
                    rest_pose(&first.trajectories[0].goal),
                )
            };
            std::fs::write(&example, serde_json::to_string_pretty(&req).unwrap() + "\n").unwrap();
        }
        let req: PlanRequest =
            serde_json::from_str(&std::fs::read_to_string(&example).unwrap()).unwrap();
        let r = http.plan(&req).await.unwrap();
        assert_eq!(r.outcome.name, "SUCCESS", "{r:?}");
        assert_eq!(r.provenance.as_deref(), Some("retrieved"));
        s.stop().await;
    });
}

#[test]
fn the_thin_client_depends_on_neither_parry3d_nor_sqlite() {
    // The dependency closure of `client` in Cargo.lock (all targets and features resolved).
    let lock: toml::Value = toml::from_str(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../Cargo.lock")).unwrap(),
    )
    .unwrap();
    let packages = lock["package"].as_array().unwrap();
    let deps = |name: &str| -> Vec<String> {
        packages
            .iter()
            .filter(|p| p["name"].as_str() == Some(name))
            .flat_map(|p| {
                p.get("dependencies")
                    .and_then(|d| d.as_array())
                    .cloned()
                    .unwrap_or_default()
            })
            .filter_map(|d| {
                d.as_str()
                    .map(|s| s.split(' ').next().unwrap_or(s).to_string())
            })
            .collect()
    };
    let mut seen = std::collections::BTreeSet::new();
    let mut todo = vec!["client".to_string()];
    while let Some(p) = todo.pop() {
        if seen.insert(p.clone()) {
            todo.extend(deps(&p));
        }
    }
    assert!(seen.contains("wire") && seen.contains("tonic"), "{seen:?}");
    for banned in [
        "parry3d",
        "rusqlite",
        "libsqlite3-sys",
        "nalgebra",
        "robot",
        "store",
    ] {
        assert!(!seen.contains(banned), "client pulls in {banned}");
    }
}

#[test]
fn tokens_and_roles_are_enforced_over_rest_and_grpc() {
    use server::auth::{Role, Tokens};
    let dir = fresh_dir("auth");
    let req = example_request();
    let (robot_t, fleet_t, op_t) = (
        "robot-0123456789abcdef",
        "fleet-0123456789abcdef",
        "operator-0123456789abcdef",
    );
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 1,
            tokens: Tokens::new(&[
                (robot_t, Role::Robot),
                (fleet_t, Role::Fleet),
                (op_t, Role::Operator),
            ]),
            ..server::Config::default()
        };
        let s = start(&dir, config).await;
        for grpc in [false, true] {
            let c = |t: Option<&str>| {
                let c = if grpc {
                    Client::grpc(&s.grpc).unwrap()
                } else {
                    Client::http(&s.http)
                };
                match t {
                    Some(t) => c.with_token(t),
                    None => c,
                }
            };
            fn code<T>(r: Result<T, client::ClientError>) -> Option<ErrorCode> {
                r.err().and_then(|e| e.api().map(|a| a.code))
            }
            assert_eq!(
                code(c(None).plan(&req).await),
                Some(ErrorCode::Unauthenticated),
                "grpc {grpc}"
            );
            assert_eq!(
                code(c(Some("not-a-token-at-all-000")).plan(&req).await),
                Some(ErrorCode::Unauthenticated)
            );
            assert_eq!(
                code(c(Some(fleet_t)).plan(&req).await),
                Some(ErrorCode::PermissionDenied)
            );
            assert_eq!(
                code(c(Some(robot_t)).stats().await),
                Some(ErrorCode::PermissionDenied)
            );
            let r = c(Some(robot_t)).plan(&req).await.unwrap();
            assert_eq!(r.outcome.name, "SUCCESS");
            assert_eq!(c(Some(op_t)).stats().await.unwrap()["index"]["entries"], 1);
            // Uploads are the fleet's: a robot's token may not (the empty upload would be a 422
            // for the fleet; the role is checked first).
            let empty = rest::UploadRequest {
                entries: vec![],
                idempotency_key: None,
            };
            assert_eq!(
                code(c(Some(robot_t)).upload(&empty).await),
                Some(ErrorCode::PermissionDenied)
            );
            assert_eq!(
                code(c(Some(fleet_t)).upload(&empty).await),
                Some(ErrorCode::InvalidArgument)
            );
        }
        // Health and readiness need no token; metrics are the operator's.
        let http = Client::http(&s.http);
        assert_eq!(http.raw("GET", "/healthz", None).await.unwrap().0, 200);
        assert_eq!(http.raw("GET", "/metrics", None).await.unwrap().0, 401);
        let (status, _) = Client::http(&s.http)
            .with_token(op_t)
            .raw("GET", "/metrics", None)
            .await
            .unwrap();
        assert_eq!(status, 200);
        s.stop().await;
    });
}

/// `n` uploads of seeded condition-2 scenes from `first_seed` on (those with a planned grasp),
/// every planned grasp a trajectory — what a robot that planned them itself would send — with
/// each scene's goal object.
pub(crate) fn planned_uploads(
    sc: &Scenario,
    robot: &Arc<Robot>,
    first_seed: u64,
    n: usize,
) -> Vec<(rest::EntryUpload, Vec<rest::SceneObject>)> {
    let home = robot.named_pose("home").unwrap().to_vec();
    let mut out = Vec::new();
    for seed in first_seed.. {
        let scene = scene::random_scene(sc, robot, "2", seed).unwrap();
        let p =
            ingest::plan_scene(sc, robot, &scene, &home, &GraspOptions::default(), seed).unwrap();
        let trajectories: Vec<rest::TrajectoryUpload> = p
            .grasps
            .iter()
            .filter_map(|g| {
                let plan = g.attempt.result.as_ref().ok()?;
                Some(rest::TrajectoryUpload {
                    goal: server::convert::rest_pose(&robot::Pose::from_iso(&g.candidate.pose)),
                    trajectory: rest_trajectory(&plan.trajectory),
                })
            })
            .collect();
        if trajectories.is_empty() {
            continue;
        }
        let (objects, goal_object) = request_parts(sc, &scene);
        out.push((
            rest::EntryUpload {
                scene: rest::Scene::Objects(objects),
                trajectories,
            },
            goal_object,
        ));
        if out.len() == n {
            return out;
        }
    }
    unreachable!()
}

pub(crate) fn rest_trajectory(t: &robot::Trajectory) -> rest::JointTrajectory {
    rest::JointTrajectory {
        joint_names: t.joint_names.clone(),
        points: t
            .points
            .iter()
            .map(|p| rest::JointTrajectoryPoint {
                positions: p.positions.clone(),
                velocities: p.velocities.clone(),
                accelerations: p.accelerations.clone(),
                time_from_start: p.time_from_start,
            })
            .collect(),
    }
}

#[test]
fn uploads_are_validated_idempotent_and_served() {
    let dir = fresh_dir("upload");
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    // Planned trajectories of scenes the server has not seen (a robot's own planning).
    let uploads: Vec<_> = planned_uploads(&sc, &robot, 5000, 3)
        .into_iter()
        .map(|(e, goal_object)| {
            let rest::Scene::Objects(objects) = e.scene else {
                unreachable!()
            };
            let t = e.trajectories.into_iter().next().unwrap();
            (objects, goal_object, t.goal, t.trajectory)
        })
        .collect();
    let entry = |k: usize| rest::EntryUpload {
        scene: rest::Scene::Objects(uploads[k].0.clone()),
        trajectories: vec![rest::TrajectoryUpload {
            goal: uploads[k].2,
            trajectory: uploads[k].3.clone(),
        }],
    };
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 0,
            poll: Duration::from_millis(100),
            ..server::Config::default()
        };
        let s = start(&dir, config).await;
        let http = Client::http(&s.http);
        let grpc = Client::grpc(&s.grpc).unwrap();
        let one = rest::UploadRequest {
            entries: vec![entry(0)],
            idempotency_key: None,
        };
        let r = http.upload(&one).await.unwrap();
        assert_eq!(
            (r.new_entries, r.duplicates, r.replayed),
            (1, 0, false),
            "{r:?}"
        );
        let id = r.ids[0];
        // The same content again (over gRPC): stored once.
        let again = grpc.upload(&one).await.unwrap();
        assert_eq!(
            (again.ids.clone(), again.new_entries, again.duplicates),
            (vec![id], 0, 1)
        );
        // An idempotency key: the second call replays the first result.
        let keyed = rest::UploadRequest {
            entries: vec![entry(1)],
            idempotency_key: Some("robot-7/upload-1".into()),
        };
        let first = http.upload(&keyed).await.unwrap();
        let second = grpc.upload(&keyed).await.unwrap();
        assert_eq!(second.ids, first.ids);
        assert!(second.replayed && second.new_entries == 0);
        // A stream of batches.
        let streamed = grpc
            .upload_stream(vec![
                rest::UploadRequest {
                    entries: vec![entry(2)],
                    idempotency_key: None,
                },
                rest::UploadRequest {
                    entries: vec![entry(0)],
                    idempotency_key: None,
                },
            ])
            .await
            .unwrap();
        assert_eq!((streamed.new_entries, streamed.duplicates), (1, 1));
        let stats = http.stats().await.unwrap();
        assert_eq!(stats["store"]["entries"], 3, "{stats}");
        // The uploaded entry is served.
        let req = PlanRequest {
            goal_object: Some(uploads[0].1.clone()),
            ..PlanRequest::new(rest::Scene::Objects(uploads[0].0.clone()), uploads[0].2)
        };
        s.wait_for_entry(id).await;
        let r = http.plan(&req).await.unwrap();
        assert_eq!(r.entry, Some(id), "{r:?}");
        assert_eq!(r.provenance.as_deref(), Some("retrieved"), "{r:?}");
        // Bad uploads name the field and store nothing.
        let bad = |f: &dyn Fn(&mut rest::EntryUpload)| {
            let mut e = entry(0);
            f(&mut e);
            rest::UploadRequest {
                entries: vec![entry(1), e],
                idempotency_key: Some("bad".into()),
            }
        };
        let last = uploads[0].3.points.len() - 1;
        let cases: Vec<(rest::UploadRequest, String)> = vec![
            (
                bad(&|e| e.trajectories[0].trajectory.joint_names.swap(0, 1)),
                "entries[1].trajectories[0].trajectory.joint_names".into(),
            ),
            (
                bad(&|e| {
                    e.trajectories[0].trajectory.points[1]
                        .positions
                        .pop()
                        .map(|_| ())
                        .unwrap()
                }),
                "entries[1].trajectories[0].trajectory.points[1]".into(),
            ),
            (
                bad(&|e| e.trajectories[0].trajectory.points[1].positions[3] = 9.0),
                "entries[1].trajectories[0].trajectory.points[1]".into(),
            ),
            (
                bad(&|e| e.trajectories[0].trajectory.points[2].time_from_start = 0.0),
                "entries[1].trajectories[0].trajectory.points[2]".into(),
            ),
            (
                bad(&|e| e.trajectories[0].goal.position.x += 0.01),
                format!("entries[1].trajectories[0].trajectory.points[{last}]"),
            ),
            (
                bad(&|e| e.trajectories[0].goal.orientation.w += 0.3),
                "entries[1].trajectories[0].goal.orientation".into(),
            ),
            (
                bad(&|e| e.trajectories.clear()),
                "entries[1].trajectories".into(),
            ),
            (
                bad(&|e| {
                    // A box around the whole arm's path: the trajectory collides with its scene.
                    if let rest::Scene::Objects(o) = &mut e.scene {
                        o.push(rest::SceneObject {
                            name: "wall".into(),
                            shape: rest::SolidPrimitive {
                                kind: rest::PrimitiveType::Box,
                                dimensions: vec![0.3, 0.6, 0.02],
                            },
                            pose: rest::Pose {
                                position: rest::Vector3 {
                                    x: 0.35,
                                    y: 0.2,
                                    z: 0.1,
                                },
                                orientation: rest::Quaternion::default(),
                            },
                        });
                    }
                }),
                "entries[1].trajectories[0].trajectory".into(),
            ),
        ];
        for (req, field) in &cases {
            for (name, c) in [("rest", &http), ("grpc", &grpc)] {
                let e = c.upload(req).await.expect_err(field);
                let e = e.api().unwrap_or_else(|| panic!("{name} {field}: {e}"));
                assert_eq!(e.code, ErrorCode::InvalidArgument, "{name} {field}: {e}");
                assert!(
                    e.to_string().contains(field.as_str()),
                    "{name} {field}: {e}"
                );
            }
        }
        let stats = http.stats().await.unwrap();
        assert_eq!(stats["store"]["entries"], 3, "nothing half-written");
        // Fleet uploads are not a robot's business when tokens are on (see the auth test); and a
        // wrong body shape is a 400 naming the field.
        let (status, body) = http
            .raw(
                "POST",
                "/v1/action-data",
                Some(br#"{"entries": [{"scene": {"objects": []}}]}"#.to_vec()),
            )
            .await
            .unwrap();
        assert_eq!(status, 400, "{}", String::from_utf8_lossy(&body));
        assert!(
            String::from_utf8_lossy(&body).contains("entries[0]"),
            "{}",
            String::from_utf8_lossy(&body)
        );
        s.stop().await;
    });
}

#[test]
fn a_submitted_scene_is_planned_by_the_worker_and_its_entry_served() {
    let dir = fresh_dir("jobs");
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    // A scene with at least one plannable grasp.
    let scene = (6000..)
        .map(|s| scene::random_scene(&sc, &robot, "2", s).unwrap())
        .find(|s| scene::scene::reachable(&sc, &robot, s, 0).unwrap())
        .unwrap();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 0,
            poll: Duration::from_millis(100),
            ..server::Config::default()
        };
        let s = start(&dir, config).await;
        let http = Client::http(&s.http);
        let grpc = Client::grpc(&s.grpc).unwrap();
        let req = rest::SubmitSceneRequest {
            scene: serde_json::to_value(&scene).unwrap(),
            idempotency_key: Some("robot-7/scene-1".into()),
        };
        let job = http.submit_scene(&req).await.unwrap();
        assert_eq!(job.state, "queued");
        // The same key over gRPC: the same job.
        assert_eq!(grpc.submit_scene(&req).await.unwrap().id, job.id);
        // The ingest worker (a separate service on the same database) plans it.
        let db = dir.join("aad.sqlite");
        let (sc2, robot2) = (sc.clone(), robot.clone());
        std::thread::spawn(move || {
            let mut st = Store::open(&db).unwrap();
            let w = ingest::worker::WorkerOptions {
                name: "test-worker".into(),
                until_empty: true,
                poll: Duration::from_millis(50),
            };
            let stop = std::sync::atomic::AtomicBool::new(false);
            ingest::worker::work(&mut st, &sc2, &robot2, &GraspOptions::default(), &w, &stop)
                .unwrap();
        })
        .join()
        .unwrap();
        let done = grpc.job(job.id).await.unwrap();
        assert_eq!(done.state, "done", "{done:?}");
        let entry = done.entry.unwrap();
        assert_eq!(http.job(job.id).await.unwrap(), done);
        // Its entry is served.
        let stored = Store::open(&dir.join("aad.sqlite"))
            .unwrap()
            .load_all_with_scenes()
            .unwrap();
        let e = stored.iter().find(|e| e.id == entry).unwrap();
        let (objects, goal_object) = request_parts(&sc, &scene);
        let plan = PlanRequest {
            goal_object: Some(goal_object),
            ..PlanRequest::new(
                rest::Scene::Objects(objects),
                rest_pose(&e.trajectories[0].goal),
            )
        };
        s.wait_for_entry(entry).await;
        let r = http.plan(&plan).await.unwrap();
        assert_eq!(r.entry, Some(entry), "{r:?}");
        // Bad scenes and unknown jobs.
        for c in [&http, &grpc] {
            let e = c
                .submit_scene(&rest::SubmitSceneRequest {
                    scene: serde_json::json!({"goal": "mug"}),
                    idempotency_key: None,
                })
                .await
                .unwrap_err();
            let e = e.api().unwrap();
            assert_eq!(e.code, ErrorCode::InvalidArgument, "{e}");
            assert!(e.to_string().contains("scene"), "{e}");
            let e = c.job(987_654).await.unwrap_err();
            assert_eq!(e.api().map(|e| e.code), Some(ErrorCode::NotFound), "{e}");
        }
        assert_eq!(http.raw("GET", "/v1/jobs/abc", None).await.unwrap().0, 422);
        s.stop().await;
    });
}

#[test]
// The server's store lock is held across awaits on purpose: it keeps the upload from committing
// until the shutdown has begun.
#[allow(clippy::await_holding_lock)]
fn shutdown_during_an_upload_finishes_it_and_loses_nothing_acknowledged() {
    let dir = fresh_dir("shutdown");
    let sc = Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = Arc::new(Robot::hiro(&aad_tests::assets()).unwrap());
    // A batch large enough to be in flight when the shutdown comes (validation checks every
    // trajectory at 2 mm).
    let entries: Vec<rest::EntryUpload> = planned_uploads(&sc, &robot, 7000, 40)
        .into_iter()
        .map(|(e, _)| e)
        .collect();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 0,
            // The grace period is a hang guard here: the upload must be answered, however
            // long its validation takes on a loaded machine.
            timeouts: server::serve::Timeouts {
                grace: Duration::from_secs(600),
                ..server::serve::Timeouts::default()
            },
            ..server::Config::default()
        };
        let mut s = start(&dir, config).await;
        let grpc = Client::grpc(&s.grpc).unwrap();
        let req = rest::UploadRequest {
            entries,
            idempotency_key: Some("bulk-1".into()),
        };
        // The handlers' database connection is held here, so the upload cannot commit until the
        // shutdown has begun: the order of events is fixed, not guessed with sleeps.
        let state = s.state.clone();
        let held = state.store();
        let upload = tokio::spawn(async move { grpc.upload(&req).await });
        // Once the upload is in flight, shut down.
        while s.state.metrics.requests_in_flight() == 0 {
            tokio::task::yield_now().await;
            tokio::time::sleep(Duration::from_millis(1)).await;
        }
        s.signal_stop();
        // The server stops accepting connections...
        while tokio::net::TcpStream::connect(s.http_addr).await.is_ok() {
            tokio::time::sleep(Duration::from_millis(5)).await;
        }
        assert!(!upload.is_finished(), "the upload cannot commit yet");
        // ...and the upload in flight still commits and is answered.
        drop(held);
        let r = upload
            .await
            .unwrap()
            .expect("an in-flight upload is answered");
        assert_eq!(r.new_entries, 40, "{r:?}");
        (&mut s.done).await.unwrap().unwrap();
        // Everything acknowledged is in the database.
        let st = Store::open(&dir.join("aad.sqlite")).unwrap();
        assert_eq!(st.entry_count().unwrap(), 40);
        st.integrity_check().unwrap();
    });
}

#[test]
fn plan_requests_beyond_the_concurrency_limit_get_unavailable() {
    let dir = fresh_dir("busy");
    let req = example_request();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let config = server::Config {
            seed_entries: 1,
            max_in_flight: 2,
            ..server::Config::default()
        };
        let s = start(&dir, config).await;
        let http = Client::http(&s.http);
        let grpc = Client::grpc(&s.grpc).unwrap();
        assert_eq!(http.plan(&req).await.unwrap().outcome.name, "SUCCESS");
        // Both permits held (as by two long plans): the next request is refused at once.
        let held = s.state.permits.clone().acquire_many_owned(2).await.unwrap();
        for c in [&http, &grpc] {
            let e = c.plan(&req).await.unwrap_err();
            assert_eq!(e.api().map(|a| a.code), Some(ErrorCode::Unavailable), "{e}");
        }
        let (status, _) = http
            .raw("POST", "/v1/plan", Some(serde_json::to_vec(&req).unwrap()))
            .await
            .unwrap();
        assert_eq!(status, 503);
        drop(held);
        assert_eq!(http.plan(&req).await.unwrap().outcome.name, "SUCCESS");
        s.stop().await;
    });
}

/// `--max-swept-overlap`: a box put into the hand's approach path makes the stored trajectory's
/// swept volume meet the map; mode `swept` reports how many voxels (REST and gRPC), a server
/// bounded just below that answers NO_USABLE_SAMPLE, one bounded at it answers the same entry.
#[test]
fn a_bound_on_the_swept_overlap_refuses_stored_trajectories_that_meet_the_map() {
    let dir = fresh_dir("swept-bound");
    let mut v = serde_json::to_value(example_request()).unwrap();
    v["mode"] = serde_json::json!("swept");
    // 3 cm back from the grasp along its approach axis (+z of the grasp frame), a 2 cm cube.
    let g = &v["goal"];
    let f = |p: &serde_json::Value, k: &str| p[k].as_f64().unwrap();
    let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        f(&g["orientation"], "w"),
        f(&g["orientation"], "x"),
        f(&g["orientation"], "y"),
        f(&g["orientation"], "z"),
    ));
    let at = nalgebra::Vector3::new(
        f(&g["position"], "x"),
        f(&g["position"], "y"),
        f(&g["position"], "z"),
    ) - 0.03 * (q * nalgebra::Vector3::z());
    v["scene"]["objects"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!({
            "name": "in_the_approach",
            "shape": {"type": "box", "dimensions": [0.02, 0.02, 0.02]},
            "pose": {
                "position": {"x": at.x, "y": at.y, "z": at.z},
                "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
            }
        }));
    let req: PlanRequest = serde_json::from_value(v).unwrap();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let seeded = server::Config {
            seed_entries: 1,
            ..server::Config::default()
        };
        let s = start(&dir, seeded.clone()).await;
        let free = Client::http(&s.http).plan(&req).await.unwrap();
        assert_eq!(free.outcome.name, "SUCCESS", "{free:?}");
        let n = free.swept_overlap.expect("mode swept reports the overlap");
        assert!(
            n > 0,
            "the box in the approach meets no swept voxel: {free:?}"
        );
        let over_grpc = Client::grpc(&s.grpc).unwrap().plan(&req).await.unwrap();
        assert_eq!(over_grpc.swept_overlap, Some(n));
        s.stop().await;
        for (bound, ok) in [(n - 1, false), (n, true)] {
            let config = server::Config {
                max_swept_overlap: Some(bound as usize),
                ..seeded.clone()
            };
            let s = start(&dir, config).await;
            for r in [
                Client::http(&s.http).plan(&req).await.unwrap(),
                Client::grpc(&s.grpc).unwrap().plan(&req).await.unwrap(),
            ] {
                if ok {
                    assert_eq!(r.outcome.name, "SUCCESS", "{r:?}");
                    assert_eq!((r.entry, r.swept_overlap), (free.entry, Some(n)));
                } else {
                    assert_eq!(r.outcome.name, "NO_USABLE_SAMPLE", "{r:?}");
                    assert!(r.outcome.message.contains("Swept"), "{r:?}");
                    assert_eq!(r.trajectory, None);
                }
            }
            s.stop().await;
        }
    });
}
