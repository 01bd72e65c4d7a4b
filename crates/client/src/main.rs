//! `aad-client`: the robot's side, JSON files in and out.
//!
//! ```text
//! aad-client --http http://127.0.0.1:8080 plan --request request.json > answer.json
//! aad-client --grpc http://127.0.0.1:50051 plan --request request.json
//! aad-client --http http://127.0.0.1:8080 upload --file entries.json
//! aad-client --http http://127.0.0.1:8080 submit-scene --scene scene.json --key robot-7/42
//! aad-client --http http://127.0.0.1:8080 job --id 1
//! aad-client --http http://127.0.0.1:8080 feedback --entry 12 --ordinal 0 --outcome collision
//! aad-client --http http://127.0.0.1:8080 stats
//! aad-client --grpc http://127.0.0.1:50051 load --requests requests.json --count 20000 --concurrency 8
//! ```
//!
//! A request is the body of `POST /v1/plan` (see the README). Errors print `{"error": ...}` and
//! exit with 2; a planning failure is an answer (exit 0) whose `outcome.code` is not 1.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};

/// The thin planning client.
#[derive(Parser)]
#[command(version)]
struct Cli {
    /// REST endpoint.
    #[arg(long, env = "AAD_HTTP", conflicts_with = "grpc")]
    http: Option<String>,
    /// gRPC endpoint.
    #[arg(long, env = "AAD_GRPC")]
    grpc: Option<String>,
    /// Bearer token (sent as `Authorization: Bearer ...`).
    #[arg(long, env = "AAD_TOKEN", hide_env_values = true)]
    token: Option<String>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Ask for a trajectory: the request file (`-` for stdin), the answer on stdout.
    Plan {
        /// The request (JSON).
        #[arg(long)]
        request: PathBuf,
    },
    /// Upload finished entries: the body of `POST /v1/action-data` (JSON file, `-` for stdin).
    Upload {
        /// The upload (JSON).
        #[arg(long)]
        file: PathBuf,
    },
    /// Queue a scene (as `aad-scene random` writes it) for the ingest service to plan.
    SubmitScene {
        /// The scene (JSON).
        #[arg(long)]
        scene: PathBuf,
        /// Idempotency key: the same key queues the scene once.
        #[arg(long)]
        key: Option<String>,
    },
    /// A job's state.
    Job {
        /// The job id.
        #[arg(long)]
        id: i64,
    },
    /// Report how executing a returned trajectory went.
    Feedback {
        /// The answer's entry.
        #[arg(long)]
        entry: i64,
        /// The answer's ordinal.
        #[arg(long, default_value_t = 0)]
        ordinal: u32,
        /// success, collision, grasp_failed or aborted.
        #[arg(long)]
        outcome: String,
        /// Free text.
        #[arg(long)]
        message: Option<String>,
    },
    /// Operator statistics.
    Stats,
    /// A bounded load test: `--count` plan requests from a file (one request or a JSON array,
    /// used in turn) with `--concurrency` in flight, stopping early after `--max-seconds`;
    /// prints requests per second, latency percentiles and every error or failed outcome.
    Load {
        /// The requests (JSON: one request or an array).
        #[arg(long)]
        requests: PathBuf,
        /// Requests to send.
        #[arg(long, default_value_t = 10_000)]
        count: usize,
        /// Requests in flight at once.
        #[arg(long, default_value_t = 8)]
        concurrency: usize,
        /// Stop sending after this long.
        #[arg(long, default_value_t = 60.0)]
        max_seconds: f64,
    },
}

/// `aad-client load`.
async fn load(
    client: client::Client,
    requests: PathBuf,
    count: usize,
    concurrency: usize,
    max_seconds: f64,
) -> Result<serde_json::Value> {
    let text = std::fs::read_to_string(&requests)
        .with_context(|| format!("cannot read {}", requests.display()))?;
    let list: Vec<wire::rest::PlanRequest> = match serde_json::from_str::<serde_json::Value>(&text)?
    {
        serde_json::Value::Array(a) => a
            .into_iter()
            .map(serde_json::from_value)
            .collect::<Result<_, _>>()?,
        v => vec![serde_json::from_value(v)?],
    };
    if list.is_empty() {
        bail!("{}: no requests", requests.display());
    }
    let client = std::sync::Arc::new(client);
    let list = std::sync::Arc::new(list);
    let next = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let t0 = std::time::Instant::now();
    let limit = std::time::Duration::from_secs_f64(max_seconds);
    let tasks: Vec<_> = (0..concurrency.max(1))
        .map(|_| {
            let (client, list, next) = (client.clone(), list.clone(), next.clone());
            tokio::spawn(async move {
                let mut lat = Vec::new();
                let mut errors: std::collections::BTreeMap<String, usize> = Default::default();
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    if i >= count || t0.elapsed() > limit {
                        break;
                    }
                    let t = std::time::Instant::now();
                    match client.plan(&list[i % list.len()]).await {
                        Ok(r) if r.outcome.code == 1 => {}
                        Ok(r) => {
                            *errors
                                .entry(format!("outcome {}", r.outcome.name))
                                .or_default() += 1
                        }
                        Err(e) => *errors.entry(e.to_string()).or_default() += 1,
                    }
                    lat.push(t.elapsed().as_secs_f64());
                }
                (lat, errors)
            })
        })
        .collect();
    let mut lat = Vec::new();
    let mut errors: std::collections::BTreeMap<String, usize> = Default::default();
    for t in tasks {
        let (l, e) = t.await?;
        lat.extend(l);
        for (k, n) in e {
            *errors.entry(k).or_default() += n;
        }
    }
    let secs = t0.elapsed().as_secs_f64();
    lat.sort_by(f64::total_cmp);
    let pct = |p: f64| {
        (!lat.is_empty())
            .then(|| lat[((p / 100.0 * lat.len() as f64).ceil() as usize).clamp(1, lat.len()) - 1])
    };
    Ok(serde_json::json!({
        "requests": lat.len(),
        "concurrency": concurrency,
        "seconds": secs,
        "requests_per_second": lat.len() as f64 / secs,
        "latency_p50_s": pct(50.0),
        "latency_p99_s": pct(99.0),
        "latency_max_s": lat.last(),
        "errors": errors.values().sum::<usize>(),
        "error_kinds": errors,
    }))
}

async fn run() -> Result<serde_json::Value> {
    let cli = Cli::parse();
    let client = match (&cli.http, &cli.grpc) {
        (Some(h), None) => client::Client::http(h),
        (None, Some(g)) => client::Client::grpc(g)?,
        _ => bail!("give --http or --grpc"),
    };
    let client = match cli.token {
        Some(t) => client.with_token(t),
        None => client,
    };
    Ok(match cli.command {
        Command::Plan { request } => {
            let text = if request.as_os_str() == "-" {
                std::io::read_to_string(std::io::stdin()).context("stdin")?
            } else {
                std::fs::read_to_string(&request)
                    .with_context(|| format!("cannot read {}", request.display()))?
            };
            let req: wire::rest::PlanRequest = serde_json::from_str(&text)
                .with_context(|| format!("invalid request {}", request.display()))?;
            serde_json::to_value(client.plan(&req).await?)?
        }
        Command::Upload { file } => {
            let text = if file.as_os_str() == "-" {
                std::io::read_to_string(std::io::stdin()).context("stdin")?
            } else {
                std::fs::read_to_string(&file)
                    .with_context(|| format!("cannot read {}", file.display()))?
            };
            let req: wire::rest::UploadRequest = serde_json::from_str(&text)
                .with_context(|| format!("invalid upload {}", file.display()))?;
            serde_json::to_value(client.upload(&req).await?)?
        }
        Command::SubmitScene { scene, key } => {
            let text = std::fs::read_to_string(&scene)
                .with_context(|| format!("cannot read {}", scene.display()))?;
            let scene: serde_json::Value = serde_json::from_str(&text)
                .with_context(|| format!("invalid scene {}", scene.display()))?;
            let req = wire::rest::SubmitSceneRequest {
                scene,
                idempotency_key: key,
            };
            serde_json::to_value(client.submit_scene(&req).await?)?
        }
        Command::Job { id } => serde_json::to_value(client.job(id).await?)?,
        Command::Feedback {
            entry,
            ordinal,
            outcome,
            message,
        } => serde_json::to_value(
            client
                .feedback(&wire::rest::FeedbackRequest {
                    entry,
                    ordinal,
                    outcome,
                    message,
                })
                .await?,
        )?,
        Command::Stats => client.stats().await?,
        Command::Load {
            requests,
            count,
            concurrency,
            max_seconds,
        } => load(client, requests, count, concurrency, max_seconds).await?,
    })
}

#[tokio::main]
async fn main() {
    match run().await {
        Ok(v) => println!("{v:#}"),
        Err(e) => {
            println!("{}", serde_json::json!({ "error": format!("{e:#}") }));
            std::process::exit(2);
        }
    }
}
