//! The planning server as a library: [`run`] serves REST (axum) and gRPC (tonic) on listeners the
//! caller has bound, over one [`State`] — the robot, the scenario, the retrieval [`Engine`] and a
//! [`LiveIndex`] that follows the SQLite store — until `shutdown` completes, then finishes the
//! requests in flight. Tests bind `127.0.0.1:0` and call it directly (after mini-redis's
//! `run(listener, shutdown)`); `aad-server` parses flags and signals and calls it too.
//!
//! **Architecture Invariant:** blocking work — SQLite, seeding, every engine call — runs on
//! tokio's blocking pool, never on the reactor. A plan request takes a permit of a semaphore
//! first and is answered 503/`UNAVAILABLE` when none is free, so load never queues without bound.
//!
//! **Architecture Invariant:** REST and gRPC share one implementation per operation
//! ([`ops`]): gRPC messages are converted to the REST bodies (`wire::convert`) and answered by the
//! same code; errors go through one table (`wire::ErrorCode`).

pub mod auth;
pub mod convert;
pub mod grpc;
pub mod http;
pub mod metrics;
pub mod ops;
pub mod serve;

use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use ingest::index::LiveIndex;
use retrieval::Engine;
use robot::Robot;
use scene::Scenario;

/// Everything the server is configured with.
#[derive(Clone, Debug)]
pub struct Config {
    /// Where the database lives (`<data_dir>/aad.sqlite`).
    pub data_dir: PathBuf,
    /// The assets: the robot (`hiro/robot.toml`) and the scenario (`scenario.toml`).
    pub assets_dir: PathBuf,
    /// Another URDF for the robot of `hiro/robot.toml` (e.g. the reference HiroNX.urdf with
    /// its meshes); its meshes are cached in `<data_dir>/mesh-cache`.
    pub urdf: Option<PathBuf>,
    /// Where `package://` mesh URIs are looked up.
    pub package_path: robot::mesh::PackagePath,
    /// Samples of the allowed-collision matrix generated for another URDF.
    pub acm_samples: usize,
    /// Entries to generate when the database is empty (0: none).
    pub seed_entries: u64,
    /// Largest request body or gRPC message, bytes.
    pub max_body_bytes: usize,
    /// Plan requests served at once; more are refused with 503 / `UNAVAILABLE`.
    pub max_in_flight: usize,
    /// Default and largest deadline of a plan request.
    pub deadline: Duration,
    /// How often the index looks for new entries in the store.
    pub poll: Duration,
    /// `swept` mode answers "no usable sample" rather than a stored trajectory whose swept
    /// voxels meet more than this many occupied voxels of the request's map
    /// ([`retrieval::QueryOptions::max_swept_overlap`]; `None`: the fewest, however many).
    pub max_swept_overlap: Option<usize>,
    /// Bearer tokens and their roles (none: every caller may do everything; loopback only).
    pub tokens: auth::Tokens,
    /// Connection limits and timeouts, and the shutdown grace period.
    pub timeouts: serve::Timeouts,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            data_dir: PathBuf::from("data"),
            assets_dir: PathBuf::from("assets"),
            urdf: None,
            package_path: robot::mesh::PackagePath::default(),
            acm_samples: 100_000,
            seed_entries: 200,
            max_body_bytes: 8 << 20,
            max_in_flight: 64,
            deadline: Duration::from_secs(2),
            poll: Duration::from_millis(200),
            max_swept_overlap: None,
            tokens: auth::Tokens::default(),
            timeouts: serve::Timeouts::default(),
        }
    }
}

impl Config {
    /// The database file.
    pub fn database(&self) -> PathBuf {
        self.data_dir.join("aad.sqlite")
    }

    /// The robot: `hiro/robot.toml` of the assets, with [`Config::urdf`] when given.
    pub fn robot_spec(&self) -> robot::RobotSpec {
        robot::RobotSpec {
            config: self.assets_dir.join("hiro/robot.toml"),
            urdf: self.urdf.clone(),
            meshes: robot::mesh::MeshOptions {
                package_path: self.package_path.clone(),
                cache_dir: Some(self.data_dir.join("mesh-cache")),
                ..robot::mesh::MeshOptions::default()
            },
            acm_samples: self.acm_samples,
        }
    }
}

/// What the handlers share.
pub struct State {
    /// The configuration.
    pub config: Config,
    /// The robot.
    pub robot: Arc<Robot>,
    /// The experiment's numbers (voxel space, table, tiles).
    pub scenario: Scenario,
    /// The retrieval engine.
    pub engine: Engine,
    /// The index, kept fresh from the store.
    pub index: LiveIndex,
    /// The database connection of the handlers (opened once: opening runs a `quick_check`),
    /// used on the blocking pool only.
    pub store: std::sync::Mutex<store::Store>,
    /// Permits for plan requests.
    pub permits: Arc<tokio::sync::Semaphore>,
    /// Counters and latencies.
    pub metrics: Arc<metrics::Metrics>,
    /// Permits for open connections (both ports).
    pub connections: Arc<tokio::sync::Semaphore>,
    /// Test-only fault injection: [`Fault::PanicInHandler`] or [`Fault::PanicInTask`] makes the
    /// next plan request panic there. No request can set it; `aad-server` never does.
    pub fault: std::sync::atomic::AtomicU8,
    /// The OpenAPI document this server answers (see `http::openapi_document`).
    pub openapi: String,
    /// What the warm-up before ready did: `{"requests", "seconds"}`.
    pub warm_up: std::sync::Mutex<Option<serde_json::Value>>,
    /// Whether the starter set has been generated (or was not needed).
    pub ready: AtomicBool,
    /// Seeding progress: entries stored so far of the starter set.
    pub seeded: std::sync::atomic::AtomicU64,
}

impl std::fmt::Debug for State {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("State")
            .field("config", &self.config)
            .field("index", &self.index)
            .finish()
    }
}

/// Faults a test can inject through [`State::fault`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Fault {
    /// None (always, outside tests).
    None = 0,
    /// The next plan request panics in its async handler.
    PanicInHandler = 1,
    /// The next plan request panics on the blocking pool.
    PanicInTask = 2,
}

/// The listeners [`run`] serves.
#[derive(Debug)]
pub struct Listeners {
    /// REST.
    pub http: tokio::net::TcpListener,
    /// gRPC.
    pub grpc: tokio::net::TcpListener,
}

/// Why the server could not start or stopped.
#[derive(Debug, thiserror::Error)]
pub enum ServerError {
    /// The database, the robot or the scenario.
    #[error("startup: {0}")]
    Startup(String),
    /// A transport failed.
    #[error("serving: {0}")]
    Serve(String),
}

/// Opens the database (creating it), loads the index, and builds the shared state. Blocking.
pub fn open_state(config: Config) -> Result<State, ServerError> {
    let err = |e: &dyn std::fmt::Display| ServerError::Startup(e.to_string());
    std::fs::create_dir_all(&config.data_dir)
        .map_err(|e| ServerError::Startup(format!("{}: {e}", config.data_dir.display())))?;
    let scenario = Scenario::from_assets(&config.assets_dir).map_err(|e| err(&e))?;
    let (robot, meshes) = Robot::from_spec(&config.robot_spec()).map_err(|e| err(&e))?;
    if !meshes.is_empty() {
        tracing::info!(
            "robot meshes: {} files, {} convex parts ({} from the cache)",
            meshes.len(),
            meshes.iter().map(|m| m.parts.len()).sum::<usize>(),
            meshes.iter().filter(|m| m.cached).count()
        );
    }
    let robot = Arc::new(robot);
    // Creates the file and applies the migrations before the follower opens it.
    let db = store::Store::open(&config.database()).map_err(|e| err(&e))?;
    let index = ingest::index::new_index(&scenario, &robot).map_err(|e| err(&e))?;
    let index = LiveIndex::start(&config.database(), index, config.poll).map_err(|e| err(&e))?;
    // Stored paths were self-checked with the shipped robot; another URDF re-checks them all.
    let engine = Engine::new(robot.clone())
        .map_err(|e| err(&e))?
        .stored_self_checked(config.urdf.is_none());
    Ok(State {
        permits: Arc::new(tokio::sync::Semaphore::new(config.max_in_flight.max(1))),
        connections: Arc::new(tokio::sync::Semaphore::new(
            config.timeouts.max_connections.max(1),
        )),
        fault: std::sync::atomic::AtomicU8::new(Fault::None as u8),
        openapi: http::openapi_document(config.tokens.enabled()),
        config,
        robot,
        scenario,
        engine,
        index,
        store: std::sync::Mutex::new(db),
        metrics: Arc::new(metrics::Metrics::default()),
        warm_up: std::sync::Mutex::new(None),
        ready: AtomicBool::new(false),
        seeded: std::sync::atomic::AtomicU64::new(0),
    })
}

/// Generates the starter set when the database is empty (visible progress on stderr), then
/// marks the server ready. Blocking.
pub fn seed(state: &State) -> Result<(), ServerError> {
    let err = |e: &dyn std::fmt::Display| ServerError::Startup(e.to_string());
    let mut st = store::Store::open(&state.config.database()).map_err(|e| err(&e))?;
    let n = state.config.seed_entries;
    if n > 0 && st.entry_count().map_err(|e| err(&e))? == 0 {
        tracing::info!("empty database: generating a starter set of {n} condition-2 entries");
        let spec = ingest::GenerateSpec {
            condition: "2".into(),
            count: n,
            seed: 0,
            batch: 16,
        };
        ingest::generate(
            &mut st,
            &state.scenario,
            &state.robot,
            &planner::GraspOptions::default(),
            &spec,
            |p| {
                state.seeded.store(p.entries, Ordering::Relaxed);
                eprint!(
                    "\rseeding the database: {}/{} entries   ",
                    p.entries, p.count
                );
            },
        )
        .map_err(|e| err(&e))?;
        eprintln!();
        tracing::info!("starter set stored");
    }
    // Ready when the index holds everything stored now, and the plan path is warm.
    let last = st.stats().map_err(|e| err(&e))?.last_sequence;
    while !state
        .index
        .wait_for(last, std::time::Duration::from_secs(5))
    {
        tracing::warn!(
            "waiting for the index to load entry {last}: {:?}",
            state.index.status()
        );
    }
    warm_up(state, &st);
    state.ready.store(true, Ordering::Relaxed);
    Ok(())
}

/// Answers one request in every mode before the server says it is ready, so that the first
/// robot's plan does not pay for first-touch costs (page faults of the index and the engine,
/// the planner's first allocations): a stored scene and goal when there is one, else the hand
/// at `home` in an empty scene.
fn warm_up(state: &State, st: &store::Store) {
    let t0 = std::time::Instant::now();
    let first = st.load_page(0, 1).ok().and_then(|mut v| v.pop());
    let request = first.and_then(|e| {
        let g = e.trajectories.first()?.goal;
        let goal = robot::Pose {
            position: g.position,
            orientation: g.orientation,
        }
        .to_iso("goal")
        .ok()?;
        match e.scene.as_deref().map(serde_json::from_str::<scene::Scene>) {
            Some(Ok(scene)) => convert::plan_request(&state.scenario, &scene, &goal).ok(),
            _ => Some(empty_scene_request(&goal)),
        }
    });
    let request = request.or_else(|| {
        let home = state.robot.named_pose("home")?;
        let goal = state.robot.grasp_pose(home).ok()?;
        Some(empty_scene_request(&goal))
    });
    let Some(mut request) = request else {
        return;
    };
    let mut answered = 0;
    for mode in [
        wire::rest::Mode::Paper,
        wire::rest::Mode::Swept,
        wire::rest::Mode::Verified,
    ] {
        request.mode = Some(mode);
        match ops::plan_blocking(state, &request, state.config.deadline) {
            Ok(_) => answered += 1,
            Err(e) => tracing::warn!("warm-up request failed: {e}"),
        }
    }
    tracing::info!("plan path warmed up in {:?}", t0.elapsed());
    *state
        .warm_up
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner) = Some(serde_json::json!({
        "requests": answered,
        "seconds": t0.elapsed().as_secs_f64(),
    }));
}

fn empty_scene_request(goal: &robot::Iso) -> wire::rest::PlanRequest {
    wire::rest::PlanRequest::new(
        wire::rest::Scene::Objects(Vec::new()),
        convert::rest_pose(&robot::Pose::from_iso(goal)),
    )
}

/// Serves REST on `listeners.http` and gRPC on `listeners.grpc` until `shutdown` completes, then
/// lets the requests in flight finish. Seeds an empty database in the background first (plan
/// requests are answered from whatever is stored meanwhile; `/readyz` says when it is done).
pub async fn run(
    listeners: Listeners,
    config: Config,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> Result<(), ServerError> {
    let state = tokio::task::spawn_blocking(move || open_state(config))
        .await
        .map_err(|e| ServerError::Startup(e.to_string()))??;
    serve(listeners, Arc::new(state), shutdown).await
}

/// [`run`] on a state built by the caller with [`open_state`] (tests that look inside it).
pub async fn serve(
    listeners: Listeners,
    state: Arc<State>,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> Result<(), ServerError> {
    {
        let state = state.clone();
        tokio::task::spawn_blocking(move || {
            if let Err(e) = seed(&state) {
                tracing::error!("{e}");
            }
        });
    }
    let (stop_tx, stop_rx) = tokio::sync::watch::channel(false);
    tokio::spawn(async move {
        shutdown.await;
        let _ = stop_tx.send(true);
    });
    let addr = |l: &tokio::net::TcpListener| l.local_addr().ok();
    let (http_addr, grpc_addr): (Option<SocketAddr>, Option<SocketAddr>) =
        (addr(&listeners.http), addr(&listeners.grpc));
    tracing::info!(?http_addr, ?grpc_addr, "serving");
    // One line for scripts and tests that bind port 0 (stable format).
    if let (Some(h), Some(g)) = (http_addr, grpc_addr) {
        eprintln!("aad-server listening: http={h} grpc={g}");
    }
    let t = state.config.timeouts;
    let rest = serve::serve_connections(
        "http",
        listeners.http,
        http::router(state.clone()),
        serve::Protocols::Auto,
        t,
        state.connections.clone(),
        state.metrics.clone(),
        http::panic_response,
        stop_rx.clone(),
    );
    let grpc = serve::serve_connections(
        "grpc",
        listeners.grpc,
        grpc::routes(state.clone()).await,
        serve::Protocols::Http2,
        t,
        state.connections.clone(),
        state.metrics.clone(),
        grpc::panic_response,
        stop_rx,
    );
    let (h, g) = tokio::join!(rest, grpc);
    h.map_err(|e| ServerError::Serve(format!("http: {e}")))?;
    g.map_err(|e| ServerError::Serve(format!("grpc: {e}")))?;
    Ok(())
}
