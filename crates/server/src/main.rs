//! `aad-server`: the planning server. With no flags it keeps its database in `./data`, seeds an
//! empty one with a starter set, and serves REST on 127.0.0.1:8080 and gRPC on 127.0.0.1:50051.
//!
//! ```text
//! aad-server --data-dir data --http-addr 127.0.0.1:8080 --grpc-addr 127.0.0.1:50051 --seed-entries 200
//! aad-server --data-dir data requests --count 500 --mode paper > requests.json   # for load tests
//! ```
//!
//! Without `--tokens-file` the server refuses to bind anything but a loopback address.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};

/// The planning server.
#[derive(Parser)]
#[command(version)]
struct Cli {
    /// Directory of the database (`aad.sqlite`) and, with `--urdf`, of the mesh cache
    /// (`mesh-cache/`), created if missing.
    #[arg(long, env = "AAD_DATA_DIR", default_value = "data")]
    data_dir: PathBuf,
    /// The assets directory: the robot (`hiro/robot.toml`) and the scenario (`scenario.toml`).
    #[arg(long, env = "AAD_ASSETS_DIR", default_value = "assets")]
    assets_dir: PathBuf,
    #[command(flatten)]
    robot: robot_flags::RobotFlags,
    /// Samples of the allowed-collision matrix generated for `--urdf` (cached).
    #[arg(long, env = "AAD_ACM_SAMPLES", default_value_t = 100_000)]
    acm_samples: usize,
    /// REST address.
    #[arg(long, env = "AAD_HTTP_ADDR", default_value = "127.0.0.1:8080")]
    http_addr: SocketAddr,
    /// gRPC address.
    #[arg(long, env = "AAD_GRPC_ADDR", default_value = "127.0.0.1:50051")]
    grpc_addr: SocketAddr,
    /// Entries to generate when the database is empty (0 disables seeding).
    #[arg(long, env = "AAD_SEED_ENTRIES", default_value_t = 200)]
    seed_entries: u64,
    /// Largest request body or gRPC message, bytes.
    #[arg(long, env = "AAD_MAX_BODY_BYTES", default_value_t = 8 << 20)]
    max_body_bytes: usize,
    /// Plan requests served at once (more get 503 / UNAVAILABLE).
    #[arg(long, env = "AAD_MAX_IN_FLIGHT", default_value_t = 64)]
    max_in_flight: usize,
    /// `swept` mode refuses ("no usable sample") a stored trajectory whose swept voxels meet
    /// more than this many occupied voxels of the request's map (default: no bound, the fewest
    /// is returned; docs/EVALUATION.md measures 7).
    #[arg(long, env = "AAD_MAX_SWEPT_OVERLAP")]
    max_swept_overlap: Option<usize>,
    /// Bearer tokens: a TOML file `robot = ["..."]`, `fleet = [...]`, `operator = [...]`.
    /// Without it the server only binds loopback addresses.
    #[arg(long, env = "AAD_TOKENS_FILE")]
    tokens_file: Option<PathBuf>,
    /// Default and largest plan deadline, milliseconds (a larger requested one is clamped).
    #[arg(long, env = "AAD_DEADLINE_MS", default_value_t = 2000)]
    deadline_ms: u64,
    /// A request's headers (and a new connection's first request) must arrive within this,
    /// milliseconds.
    #[arg(long, env = "AAD_HEADER_TIMEOUT_MS", default_value_t = 10_000)]
    header_timeout_ms: u64,
    /// A request body must arrive within this (REST) and may not stall longer (both ports),
    /// milliseconds.
    #[arg(long, env = "AAD_BODY_TIMEOUT_MS", default_value_t = 30_000)]
    body_timeout_ms: u64,
    /// A connection without a request in flight is closed after this, milliseconds.
    #[arg(long, env = "AAD_IDLE_TIMEOUT_MS", default_value_t = 60_000)]
    idle_timeout_ms: u64,
    /// HTTP/2 keep-alive PING interval, milliseconds.
    #[arg(long, env = "AAD_KEEPALIVE_INTERVAL_MS", default_value_t = 20_000)]
    keepalive_interval_ms: u64,
    /// An unanswered HTTP/2 keep-alive PING closes the connection after this, milliseconds.
    #[arg(long, env = "AAD_KEEPALIVE_TIMEOUT_MS", default_value_t = 10_000)]
    keepalive_timeout_ms: u64,
    /// Most open client connections, both ports together (more are closed at once).
    #[arg(long, env = "AAD_MAX_CONNECTIONS", default_value_t = 1024)]
    max_connections: usize,
    /// On SIGTERM/SIGINT, how long requests in flight may take to finish before the remaining
    /// connections are closed, milliseconds.
    #[arg(long, env = "AAD_SHUTDOWN_GRACE_MS", default_value_t = 10_000)]
    shutdown_grace_ms: u64,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Print plan requests (a JSON array) for the scenes stored in the database — each the
    /// first grasp of an evenly spaced entry — for load tests and examples; does not serve.
    Requests {
        /// How many.
        #[arg(long, default_value_t = 500)]
        count: usize,
        /// paper, swept or verified.
        #[arg(long, default_value = "paper")]
        mode: String,
    },
}

/// `aad-server requests`.
fn requests(cli: &Cli, count: usize, mode: &str) -> Result<()> {
    let mode: wire::rest::Mode = serde_json::from_value(serde_json::Value::String(mode.into()))
        .with_context(|| format!("--mode: `{mode}` is not paper, swept or verified"))?;
    let sc = scene::Scenario::from_assets(&cli.assets_dir)?;
    let db = cli.data_dir.join("aad.sqlite");
    let entries = store::Store::open(&db)
        .with_context(|| format!("cannot open {}", db.display()))?
        .load_all_with_scenes()?;
    let with_scene: Vec<_> = entries.iter().filter(|e| e.scene.is_some()).collect();
    if with_scene.is_empty() {
        bail!("{} holds no generated scene", db.display());
    }
    let step = (with_scene.len() / count.max(1)).max(1);
    let mut out = Vec::new();
    for e in with_scene.iter().step_by(step).take(count) {
        let scene: scene::Scene = serde_json::from_str(e.scene.as_deref().unwrap_or_default())?;
        let g = &e.trajectories[0].goal;
        let goal = robot::Pose {
            position: g.position,
            orientation: g.orientation,
        }
        .to_iso("goal")?;
        let mut r = server::convert::plan_request(&sc, &scene, &goal)?;
        r.mode = Some(mode);
        out.push(r);
    }
    println!("{}", serde_json::to_string(&out)?);
    Ok(())
}

fn main() -> Result<()> {
    // Built by hand, not `#[tokio::main]`: at exit a plan or the seeding may still run on the
    // blocking pool, and dropping a runtime would wait for it without bound.
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("cannot start the async runtime")?;
    let result = rt.block_on(serve());
    rt.shutdown_timeout(Duration::from_secs(1));
    result
}

async fn serve() -> Result<()> {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "info".into()),
        )
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    if let Some(Command::Requests { count, mode }) = &cli.command {
        return requests(&cli, *count, mode);
    }
    let tokens = match &cli.tokens_file {
        Some(p) => server::auth::Tokens::from_file(p).map_err(anyhow::Error::msg)?,
        None => server::auth::Tokens::default(),
    };
    if tokens.enabled() {
        tracing::info!("bearer tokens configured: {tokens:?}");
    } else {
        for (flag, a) in [
            ("--http-addr", cli.http_addr),
            ("--grpc-addr", cli.grpc_addr),
        ] {
            if !a.ip().is_loopback() {
                bail!(
                    "{flag} {a}: without bearer tokens (--tokens-file) the server only binds to loopback addresses"
                );
            }
        }
        tracing::info!(
            "no bearer tokens configured: serving on loopback only, every caller allowed"
        );
    }
    let http = tokio::net::TcpListener::bind(cli.http_addr)
        .await
        .with_context(|| format!("cannot bind {}", cli.http_addr))?;
    let grpc = tokio::net::TcpListener::bind(cli.grpc_addr)
        .await
        .with_context(|| format!("cannot bind {}", cli.grpc_addr))?;
    for (flag, v) in [
        ("--header-timeout-ms", cli.header_timeout_ms),
        ("--body-timeout-ms", cli.body_timeout_ms),
        ("--idle-timeout-ms", cli.idle_timeout_ms),
        ("--keepalive-interval-ms", cli.keepalive_interval_ms),
        ("--keepalive-timeout-ms", cli.keepalive_timeout_ms),
        ("--deadline-ms", cli.deadline_ms),
        ("--shutdown-grace-ms", cli.shutdown_grace_ms.max(1)),
    ] {
        if v == 0 || v > 86_400_000 {
            bail!("{flag}: must be 1 millisecond to 1 day, got {v}");
        }
    }
    if cli.acm_samples < robot::robot::MIN_ACM_SAMPLES {
        bail!(
            "--acm-samples: at least {} (a pair never seen colliding is not checked)",
            robot::robot::MIN_ACM_SAMPLES
        );
    }
    if cli.max_connections == 0 {
        bail!("--max-connections: must be at least 1");
    }
    let ms = Duration::from_millis;
    let config = server::Config {
        data_dir: cli.data_dir,
        assets_dir: cli.assets_dir,
        package_path: cli.robot.package_search_path(),
        urdf: cli.robot.urdf,
        acm_samples: cli.acm_samples,
        seed_entries: cli.seed_entries,
        max_body_bytes: cli.max_body_bytes,
        max_in_flight: cli.max_in_flight,
        deadline: Duration::from_millis(cli.deadline_ms),
        max_swept_overlap: cli.max_swept_overlap,
        tokens,
        timeouts: server::serve::Timeouts {
            header: ms(cli.header_timeout_ms),
            body: ms(cli.body_timeout_ms),
            idle: ms(cli.idle_timeout_ms),
            keepalive_interval: ms(cli.keepalive_interval_ms),
            keepalive: ms(cli.keepalive_timeout_ms),
            max_connections: cli.max_connections,
            grace: ms(cli.shutdown_grace_ms),
        },
        ..server::Config::default()
    };
    let shutdown = async {
        let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())
            .expect("install the SIGTERM handler");
        tokio::select! {
            _ = tokio::signal::ctrl_c() => {}
            _ = term.recv() => {}
        }
        tracing::info!("shutting down: no new connections; finishing the requests in flight");
    };
    server::run(server::Listeners { http, grpc }, config, shutdown).await?;
    Ok(())
}
