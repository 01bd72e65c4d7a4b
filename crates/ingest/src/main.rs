//! `aad-ingest`: plans the grasp trajectories of table scenes (the Action Data), JSON out.
//!
//! ```text
//! aad-ingest plan --condition 2 --seed 5          # a seeded random scene: every grasp, timed
//! aad-ingest plan --scene scene.json              # a scene file (as `aad-scene random` writes)
//! aad-ingest report --condition 2 --scenes 300    # planning statistics over seeded scenes
//! aad-ingest generate --condition 2 --count 1000 --seed 0 --db data/aad.sqlite   # fill a database
//! aad-ingest submit --db data/aad.sqlite --scene scene.json   # queue a scene (as robots do)
//! aad-ingest worker --db data/aad.sqlite                      # plan queued scenes
//! aad-ingest stats --db data/aad.sqlite
//! aad-ingest query --db data/aad.sqlite --condition 2 --seed 9000   # answer from the database
//! aad-ingest export --db data/aad.sqlite --out dataset.aad.zst
//! aad-ingest import --db other.sqlite --file dataset.aad.zst
//! aad-ingest backup --db data/aad.sqlite --out backup.sqlite
//! ```

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use ingest::stats::Summary;
use ingest::{GraspResult, plan_scene};
use planner::GraspOptions;
use robot::{Pose, Robot};
use scene::{Scenario, Scene, random_scene};
use serde_json::{Value, json};

#[derive(Parser)]
#[command(
    name = "aad-ingest",
    version,
    about = "Plans grasp trajectories for table scenes (JSON out)"
)]
struct Cli {
    /// The assets directory (the robot in `hiro/`, `scenario.toml`).
    #[arg(long, env = "AAD_ASSETS_DIR", default_value = "assets", global = true)]
    assets_dir: PathBuf,
    /// The scenario file (default: `scenario.toml` of the assets directory).
    #[arg(long, env = "AAD_SCENARIO", global = true)]
    scenario: Option<PathBuf>,
    #[command(flatten)]
    robot: robot_flags::RobotFlags,
    /// Where mesh parts (and the allowed-collision matrix generated for `--urdf`) are cached.
    #[arg(long, env = "AAD_MESH_CACHE", global = true)]
    mesh_cache: Option<PathBuf>,
    /// Samples of the allowed-collision matrix generated for `--urdf`.
    #[arg(
        long,
        env = "AAD_ACM_SAMPLES",
        default_value_t = 100_000,
        global = true
    )]
    acm_samples: usize,
    #[command(subcommand)]
    command: Command,
}

#[derive(Args, Clone)]
struct PlanArgs {
    /// Start configuration: a named pose or a JSON array of the group's joint values.
    #[arg(long, default_value = "home")]
    start: String,
    /// Deadline per grasp target (IK, approach and transit), milliseconds.
    #[arg(long, default_value_t = 1000)]
    timeout_ms: u64,
    /// Distinct IK solutions tried per grasp target.
    #[arg(long, default_value_t = 4)]
    ik_solutions: usize,
    /// IK restarts per grasp pose.
    #[arg(long, default_value_t = GraspOptions::default().ik.attempts)]
    ik_attempts: usize,
    /// IK iterations per restart.
    #[arg(long, default_value_t = GraspOptions::default().ik.iterations)]
    ik_iterations: usize,
    /// Restarts of the wider IK search when the first finds nothing (the server answers a
    /// robot's goal with 512; generation enumerates many candidates, most out of reach, and an
    /// unreachable one would cost about 16 times as much).
    #[arg(long, default_value_t = GraspOptions::default().ik_retry_attempts)]
    ik_retry_attempts: usize,
    /// Largest joint-space step of one RRT extension (radians).
    #[arg(long, default_value_t = planner::PlanOptions::default().step)]
    rrt_step: f64,
    /// Cartesian resolution of the transit checks, millimetres (obstacles grow by half of it).
    #[arg(long, default_value_t = 1e3 * planner::PlanOptions::default().resolution)]
    resolution_mm: f64,
    /// Random shortcuts of each transit path.
    #[arg(long, default_value_t = GraspOptions::default().shortcut_iterations)]
    shortcut_iterations: usize,
}

/// Which scene: a file, or a seeded random scene of a condition.
#[derive(Args, Clone)]
struct SceneArgs {
    /// A scene file (JSON). Without it, a random scene of `--condition` and `--seed`.
    #[arg(long, conflicts_with = "condition")]
    scene: Option<PathBuf>,
    /// The paper's condition of the random scene: 1 or 2.
    #[arg(long, required_unless_present = "scene")]
    condition: Option<String>,
    /// Seed of the random scene and of the planning (IK restarts, RRT).
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

#[derive(Subcommand)]
enum Command {
    /// Plan every grasp candidate of one scene and print the trajectories.
    Plan {
        #[command(flatten)]
        scene: SceneArgs,
        #[command(flatten)]
        plan: PlanArgs,
    },
    /// Fill a database with the entries of seeded random scenes (all cores; resumable: rerun the
    /// same command after an interruption and it continues; it ends with exactly `--count`
    /// entries for this condition and first seed).
    Generate {
        /// The condition.
        #[arg(long)]
        condition: String,
        /// Entries the run must end with.
        #[arg(long)]
        count: u64,
        /// First seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// The database file (created if missing).
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
        /// Scenes planned between two commits.
        #[arg(long, default_value_t = 64)]
        batch: usize,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Queue a scene file for the worker (what a robot's upload does through the server).
    Submit {
        /// The database file.
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
        /// The scene (JSON).
        #[arg(long)]
        scene: PathBuf,
        /// Who submits it.
        #[arg(long, default_value = "cli")]
        by: String,
        /// Idempotency key: the same key queues the scene once.
        #[arg(long)]
        key: Option<String>,
    },
    /// Plan queued scenes and store their entries.
    Worker {
        /// The database file.
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
        /// This worker's name (its claimed jobs are requeued when it restarts).
        #[arg(long, default_value = "worker")]
        name: String,
        /// Exit when the queue is empty instead of waiting for more.
        #[arg(long)]
        until_empty: bool,
        /// Milliseconds between polls of an empty queue.
        #[arg(long, default_value_t = 500)]
        poll_ms: u64,
    },
    /// Print a job's state.
    Job {
        /// The database file.
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
        /// Job id.
        #[arg(long)]
        id: i64,
    },
    /// Database statistics (entries per tile, jobs, feedback, size).
    Stats {
        /// The database file.
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
    },
    /// Write every entry to a portable file (zstd JSON lines).
    Export {
        /// The database file.
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
        /// The file to write (must not exist).
        #[arg(long)]
        out: PathBuf,
    },
    /// Read an exported file into a database (entries already present are skipped).
    Import {
        /// The database file.
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
        /// The exported file.
        #[arg(long)]
        file: PathBuf,
    },
    /// A consistent copy of the database (`VACUUM INTO`), safe while it is in use.
    Backup {
        /// The database file.
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
        /// The copy to write (must not exist).
        #[arg(long)]
        out: PathBuf,
    },
    /// Answer plan requests from a database with the retrieval engine: one scene (a file, or a
    /// seeded random scene), each of its grasp candidates (or one), and print every answer —
    /// where it came from, the trajectory — with the engine's diagnostics.
    Query {
        /// The database file.
        #[arg(long, env = "AAD_DB")]
        db: PathBuf,
        #[command(flatten)]
        scene: SceneArgs,
        /// paper, swept or verified.
        #[arg(long, default_value = "verified")]
        mode: retrieval::Mode,
        /// Only this grasp candidate (its index in the scene's list).
        #[arg(long)]
        candidate: Option<usize>,
        /// The robot's current joint state: a named pose or a JSON array (default: `home`).
        #[arg(long)]
        start: Option<String>,
        /// k of the k-NN step.
        #[arg(long, default_value_t = 64)]
        k: usize,
        /// Deadline of one request in mode `verified` (milliseconds).
        #[arg(long, default_value_t = 1000)]
        deadline_ms: u64,
    },
    /// Plan `--scenes` seeded random scenes one after the other (one thread) and report per-grasp
    /// planning times, outcomes, collision checks and path lengths.
    Report {
        /// The condition.
        #[arg(long, default_value = "2")]
        condition: String,
        /// How many scenes.
        #[arg(long, default_value_t = 300)]
        scenes: u64,
        /// Seed of the first scene (the others follow).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        plan: PlanArgs,
    },
}

fn main() {
    if let Err(e) = run() {
        println!("{}", json!({ "error": format!("{e:#}") }));
        std::process::exit(2);
    }
}

fn options(args: &PlanArgs) -> GraspOptions {
    let mut o = GraspOptions::default();
    o.plan.timeout = Duration::from_millis(args.timeout_ms);
    o.ik.max_solutions = args.ik_solutions;
    o.ik.attempts = args.ik_attempts;
    o.ik.iterations = args.ik_iterations;
    o.ik_retry_attempts = args.ik_retry_attempts;
    o.shortcut_iterations = args.shortcut_iterations;
    o.plan.step = args.rrt_step;
    o.plan.resolution = args.resolution_mm / 1e3;
    o
}

fn start_configuration(robot: &Robot, spec: &str) -> Result<Vec<f64>> {
    let q = match robot.named_pose(spec) {
        Some(q) => q.to_vec(),
        None => serde_json::from_str::<Vec<f64>>(spec).with_context(|| {
            format!("--start: `{spec}` is neither a named pose nor a JSON array of joint values")
        })?,
    };
    robot.validate("start", &q)?;
    Ok(q)
}

/// The scene `args` name.
fn load_scene(sc: &Scenario, robot: &Arc<Robot>, args: &SceneArgs) -> Result<Scene> {
    Ok(match (&args.scene, &args.condition) {
        (Some(path), _) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read {}", path.display()))?;
            serde_json::from_str(&text)
                .with_context(|| format!("invalid scene {}", path.display()))?
        }
        (None, Some(c)) => random_scene(sc, robot, c, args.seed)?,
        (None, None) => bail!("give --scene or --condition"),
    })
}

fn open(db: &std::path::Path) -> Result<store::Store> {
    if let Some(dir) = db.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    store::Store::open(db).with_context(|| format!("cannot open database {}", db.display()))
}

/// One line on stderr, rewritten in place: entries, rate and ETA.
fn print_progress(p: ingest::Progress) {
    let secs = p.elapsed.as_secs_f64();
    let rate = p.new_entries as f64 / secs.max(1e-9);
    let left = p.count.saturating_sub(p.entries);
    let eta = if p.new_entries > 0 {
        format!("{:.0} s", left as f64 / rate)
    } else {
        "?".into()
    };
    let width = 30;
    let filled = (width as u64 * p.entries / p.count.max(1)) as usize;
    eprint!(
        "\r[{}{}] {}/{} entries · {} scenes tried · {:.1} entries/s · ETA {}   ",
        "#".repeat(filled.min(width)),
        "-".repeat(width - filled.min(width)),
        p.entries,
        p.count,
        p.scenes,
        rate,
        eta
    );
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn grasp_json(g: &GraspResult) -> Value {
    let s = &g.attempt.stats;
    let mut v = json!({
        "candidate": g.index,
        "approach_angle": g.candidate.angle,
        "goal_pose": Pose::from_iso(&g.candidate.pose),
        "seed": g.seed,
        "outcome": g.outcome(),
        "stats": {
            "ik_ms": ms(s.ik_time),
            "approach_ms": ms(s.approach_time),
            "rrt_ms": ms(s.rrt_time),
            "shortcut_ms": ms(s.shortcut_time),
            "timing_ms": ms(s.timing_time),
            "total_ms": ms(s.total_time),
            "ik_solutions": s.ik_solutions,
            "solutions_tried": s.solutions_tried,
            "collision_checks": s.collision_checks,
            "approach_checks": s.approach_checks,
            "rrt_checks": s.rrt_checks,
            "shortcut_checks": s.shortcut_checks,
            "rrt_iterations": s.rrt_iterations,
            "path_length_before_shortcut": s.length_before,
            "path_length_after_shortcut": s.length_after,
        },
    });
    match &g.attempt.result {
        Ok(p) => {
            v["pregrasp"] = json!(p.pregrasp);
            v["path"] = json!(p.path);
            v["duration_s"] = json!(p.trajectory.duration());
            v["trajectory"] = json!(p.trajectory);
        }
        Err(e) => v["message"] = json!(e.to_string()),
    }
    v
}

fn run() -> Result<()> {
    let cli = Cli::parse();
    let sc = Scenario::from_file(
        &cli.scenario
            .clone()
            .unwrap_or_else(|| cli.assets_dir.join("scenario.toml")),
    )?;
    let robot = cli
        .robot
        .robot(&cli.assets_dir, cli.mesh_cache.clone(), cli.acm_samples)?;
    let out = match cli.command {
        Command::Generate {
            condition,
            count,
            seed,
            db,
            batch,
            threads,
        } => {
            if let Some(t) = threads {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build_global()
                    .context("--threads")?;
            }
            let mut st = open(&db)?;
            let spec = ingest::GenerateSpec {
                condition,
                count,
                seed,
                batch,
            };
            let opts = GraspOptions::default();
            let done = ingest::generate(&mut st, &sc, &robot, &opts, &spec, print_progress)?;
            eprintln!();
            json!({
                "run": ingest::generate::run_name(&spec),
                "entries": done.entries,
                "scenes_tried": done.scenes,
                "new_entries": done.new_entries,
                "seconds": done.elapsed.as_secs_f64(),
                "entries_per_second": done.new_entries as f64 / done.elapsed.as_secs_f64().max(1e-9),
                "database": db,
            })
        }
        Command::Submit { db, scene, by, key } => {
            let text = std::fs::read_to_string(&scene)
                .with_context(|| format!("cannot read {}", scene.display()))?;
            let _: Scene = serde_json::from_str(&text)
                .with_context(|| format!("invalid scene {}", scene.display()))?;
            let (job, existing) = open(&db)?.submit_job(&text, &by, key.as_deref())?;
            json!({ "job": job, "existing": existing })
        }
        Command::Worker {
            db,
            name,
            until_empty,
            poll_ms,
        } => {
            let mut st = open(&db)?;
            let stop = std::sync::atomic::AtomicBool::new(false);
            let r = ingest::worker::work(
                &mut st,
                &sc,
                &robot,
                &GraspOptions::default(),
                &ingest::worker::WorkerOptions {
                    name,
                    until_empty,
                    poll: Duration::from_millis(poll_ms),
                },
                &stop,
            )?;
            json!({ "jobs": r.jobs, "stored": r.stored, "failed": r.failed })
        }
        Command::Job { db, id } => match open(&db)?.job(id)? {
            Some(j) => json!(j),
            None => bail!("id: no job {id}"),
        },
        Command::Stats { db } => json!(open(&db)?.stats()?),
        Command::Export { db, out } => {
            let n = store::export(&open(&db)?, &out)?;
            json!({ "entries": n, "file": out })
        }
        Command::Import { db, file } => json!(store::import(&mut open(&db)?, &file)?),
        Command::Backup { db, out } => {
            open(&db)?.backup(&out)?;
            json!({ "backup": out })
        }
        Command::Plan { scene, plan } => {
            let s = load_scene(&sc, &robot, &scene)?;
            let seed = scene.seed;
            let start = start_configuration(&robot, &plan.start)?;
            let p = plan_scene(&sc, &robot, &s, &start, &options(&plan), seed)?;
            json!({
                "scene": s,
                "start": p.start,
                "joint_names": robot.group().joint_names,
                "grasps": p.grasps.iter().map(grasp_json).collect::<Vec<_>>(),
                "planned": p.grasps.iter().filter(|g| g.attempt.result.is_ok()).count(),
                "collision_checks": p.grasps.iter().map(|g| g.attempt.stats.collision_checks).sum::<usize>(),
                "prepare_ms": ms(p.prepare_time),
                "total_ms": ms(p.total_time),
            })
        }
        Command::Query {
            db,
            scene,
            mode,
            candidate,
            start,
            k,
            deadline_ms,
        } => {
            let s = load_scene(&sc, &robot, &scene)?;
            let seed = scene.seed;
            let st = open(&db)?;
            let t0 = std::time::Instant::now();
            let mut index = ingest::index::new_index(&sc, &robot)?;
            ingest::index::catch_up(&mut index, &st).map_err(anyhow::Error::msg)?;
            let load = t0.elapsed();
            let engine = retrieval::Engine::new(robot.clone())?;
            let start = start.map(|s| start_configuration(&robot, &s)).transpose()?;
            let map = s.map(&sc, false)?;
            let env = s.environment(&sc)?;
            let opts = retrieval::QueryOptions {
                mode,
                k,
                ..retrieval::QueryOptions::default()
            };
            let verify = retrieval::VerifyOptions {
                seed,
                deadline: Duration::from_millis(deadline_ms),
                ..retrieval::VerifyOptions::default()
            };
            let grasps = s.grasp_candidates(&sc, &robot)?;
            if let Some(c) = candidate.filter(|&c| c >= grasps.len()) {
                bail!(
                    "--candidate: the scene has {} grasp candidates, not {}",
                    grasps.len(),
                    c + 1
                );
            }
            let mut answers = Vec::new();
            for (i, g) in grasps.iter().enumerate() {
                if candidate.is_some_and(|c| c != i) {
                    continue;
                }
                let req = retrieval::Request {
                    map: &map,
                    environment: Some(&env),
                    goal: g.pose,
                    start: start.as_deref(),
                };
                let (r, d) = engine.plan(&index, &req, &opts, &verify)?;
                let mut v = json!({
                    "candidate": i,
                    "approach_angle": g.angle,
                    "goal_pose": Pose::from_iso(&g.pose),
                    "diagnostics": d,
                });
                match r {
                    Ok(p) => {
                        v["outcome"] = json!(p.provenance);
                        v["answer"] = json!(p);
                    }
                    Err(f) => {
                        v["outcome"] = json!(f.code());
                        v["message"] = json!(f.to_string());
                    }
                }
                answers.push(v);
            }
            json!({
                "scene": s,
                "mode": mode,
                "entries": index.len(),
                "trajectories": index.trajectory_count(),
                "index_load_s": load.as_secs_f64(),
                "answers": answers,
            })
        }
        Command::Report {
            condition,
            scenes,
            seed,
            json,
            plan,
        } => {
            let start = start_configuration(&robot, &plan.start)?;
            let opts = options(&plan);
            let mut all = Vec::new();
            for s in seed..seed + scenes {
                let scene = random_scene(&sc, &robot, &condition, s)?;
                all.extend(plan_scene(&sc, &robot, &scene, &start, &opts, s)?.grasps);
            }
            let report = report(&all, &condition, scenes, seed, &plan);
            if !json {
                print_table(&report);
                return Ok(());
            }
            report
        }
    };
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}

fn report(all: &[GraspResult], condition: &str, scenes: u64, seed: u64, plan: &PlanArgs) -> Value {
    let mut counts = std::collections::BTreeMap::<&str, usize>::new();
    for g in all {
        *counts.entry(g.outcome()).or_default() += 1;
    }
    let planned: Vec<&GraspResult> = all.iter().filter(|g| g.attempt.result.is_ok()).collect();
    let reachable = all.iter().filter(|g| g.outcome() != "no_ik").count();
    let failed = all.iter().filter(|g| g.is_planner_failure()).count();
    let of = |f: &dyn Fn(&GraspResult) -> f64| -> Summary {
        Summary::of(&planned.iter().map(|g| f(g)).collect::<Vec<_>>())
    };
    let st = |g: &GraspResult| g.attempt.stats.clone();
    let unplanned_ms = |f: &dyn Fn(&GraspResult) -> bool| -> Summary {
        Summary::of(
            &all.iter()
                .filter(|g| f(g))
                .map(|g| ms(g.attempt.stats.total_time))
                .collect::<Vec<_>>(),
        )
    };
    json!({
        "condition": condition,
        "scenes": scenes,
        "first_seed": seed,
        "start": plan.start,
        "timeout_ms": plan.timeout_ms,
        "ik_solutions": plan.ik_solutions,
        "targets": all.len(),
        "outcomes": counts,
        "reachable_targets": reachable,
        "failures": failed,
        "failure_rate": if reachable == 0 { 0.0 } else { failed as f64 / reachable as f64 },
        "no_ik_target_ms": unplanned_ms(&|g| g.outcome() == "no_ik"),
        "approach_blocked_target_ms": unplanned_ms(&|g| g.outcome() == "approach_blocked"),
        "per_planned_target": {
            "total_ms": of(&|g| ms(st(g).total_time)),
            "planning_ms_without_ik": of(&|g| { let s = st(g); ms(s.total_time - s.ik_time) }),
            "ik_ms": of(&|g| ms(st(g).ik_time)),
            "approach_ms": of(&|g| ms(st(g).approach_time)),
            "rrt_ms": of(&|g| ms(st(g).rrt_time)),
            "shortcut_ms": of(&|g| ms(st(g).shortcut_time)),
            "timing_ms": of(&|g| ms(st(g).timing_time)),
            "collision_checks": of(&|g| st(g).collision_checks as f64),
            "approach_checks": of(&|g| st(g).approach_checks as f64),
            "rrt_checks": of(&|g| st(g).rrt_checks as f64),
            "shortcut_checks": of(&|g| st(g).shortcut_checks as f64),
            "rrt_iterations": of(&|g| st(g).rrt_iterations as f64),
            "path_length_before_shortcut": of(&|g| st(g).length_before),
            "path_length_after_shortcut": of(&|g| st(g).length_after),
            "trajectory_duration_s": of(&|g| g.attempt.result.as_ref().map_or(0.0, |p| p.trajectory.duration())),
            "waypoints": of(&|g| g.attempt.result.as_ref().map_or(0.0, |p| p.path.len() as f64)),
        },
    })
}

fn print_table(r: &Value) {
    println!(
        "condition {} · {} scenes from seed {} · start `{}` · deadline {} ms · {} IK solutions per target",
        r["condition"].as_str().unwrap_or(""),
        r["scenes"],
        r["first_seed"],
        r["start"].as_str().unwrap_or(""),
        r["timeout_ms"],
        r["ik_solutions"]
    );
    println!("targets {} · outcomes {}", r["targets"], r["outcomes"]);
    println!(
        "failures (reachable target, no path) {} of {} reachable = {:.2} %",
        r["failures"],
        r["reachable_targets"],
        100.0 * r["failure_rate"].as_f64().unwrap_or(0.0)
    );
    println!(
        "{:<30} {:>6} {:>10} {:>10} {:>10} {:>10} {:>10}",
        "per planned target", "n", "min", "median", "p90", "p99", "max"
    );
    let rows = r["per_planned_target"].as_object().map(|m| {
        m.iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .chain([
                (
                    "(no_ik target) total_ms".to_string(),
                    r["no_ik_target_ms"].clone(),
                ),
                (
                    "(blocked target) total_ms".to_string(),
                    r["approach_blocked_target_ms"].clone(),
                ),
            ])
            .collect::<Vec<_>>()
    });
    if let Some(m) = rows {
        for (k, s) in m {
            let f = |n: &str| s[n].as_f64().unwrap_or(f64::NAN);
            println!(
                "{:<30} {:>6} {:>10.3} {:>10.3} {:>10.3} {:>10.3} {:>10.3}",
                k,
                s["n"],
                f("min"),
                f("median"),
                f("p90"),
                f("p99"),
                f("max")
            );
        }
    }
}
