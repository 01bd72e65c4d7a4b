//! `aad-eval`: the paper's evaluation (Section VI), rerunnable.
//!
//! ```text
//! aad-eval sweep --condition 1                 # the paper's sweep: 100 … 7,000 entries
//! aad-eval sweep --condition 2                 # 1,000 … 100,000 entries
//! aad-eval sweep --condition 2 --quick         # the quick variant (CI)
//! aad-eval sweep --condition 2 --sizes 1000,50000 --modes paper,verified
//! aad-eval check --condition 1 --out docs/evaluation   # re-check written output
//! ```
//!
//! A sweep builds (or reuses) the condition's database in `--data-dir` with the ingest pipeline,
//! draws `--scenes` test scenes from `--test-seed`, times BiRRT from scratch on them, asks the
//! retrieval engine in every mode at every size, executes each answer in the simulator, writes
//! CSV, JSON, Markdown and PNG files into `--out`, checks them, and prints a JSON summary.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Duration;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use eval::{SweepConfig, output, paper_sizes, parse_sizes, quick_sizes};
use retrieval::Mode;
use scene::Scenario;
use serde_json::{Value, json};

#[derive(Parser)]
#[command(
    name = "aad-eval",
    version,
    about = "Reproduces the paper's evaluation (Section VI) in every retrieval mode"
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

/// Which sweep: condition, sizes, modes, scenes, output.
#[derive(Args)]
struct Which {
    /// The paper's condition: 1 or 2.
    #[arg(long)]
    condition: String,
    /// Database sizes: numbers and first:last:step ranges, comma-separated (default: the
    /// paper's sizes for the condition; with --quick, a few small ones).
    #[arg(long)]
    sizes: Option<String>,
    /// The quick variant: small databases (CI runs it).
    #[arg(long)]
    quick: bool,
    /// Retrieval modes, comma-separated.
    #[arg(long, default_value = "paper,swept,verified", value_delimiter = ',')]
    modes: Vec<Mode>,
    /// Number of test scenes.
    #[arg(long, default_value_t = 300)]
    scenes: usize,
    /// Output directory.
    #[arg(long, default_value = "docs/evaluation")]
    out: PathBuf,
    /// File name prefix (default: `condition-N`, `quick-condition-N` with --quick).
    #[arg(long)]
    prefix: Option<String>,
}

impl Which {
    fn sizes(&self) -> Result<Vec<u64>> {
        let spec = match (&self.sizes, self.quick) {
            (Some(s), _) => s.as_str(),
            (None, false) => paper_sizes(&self.condition)
                .with_context(|| format!("--condition: no condition `{}`", self.condition))?,
            (None, true) => quick_sizes(&self.condition)
                .with_context(|| format!("--condition: no condition `{}`", self.condition))?,
        };
        Ok(parse_sizes(spec)?)
    }

    fn prefix(&self) -> String {
        self.prefix.clone().unwrap_or_else(|| {
            if self.quick {
                format!("quick-condition-{}", self.condition)
            } else {
                format!("condition-{}", self.condition)
            }
        })
    }
}

#[derive(Subcommand)]
enum Command {
    /// Run a sweep and write its files.
    Sweep {
        #[command(flatten)]
        which: Which,
        /// Where the databases live (built when missing, resumed when short).
        #[arg(long, default_value = "data/eval")]
        data_dir: PathBuf,
        /// First seed of the database's generator run.
        #[arg(long, default_value_t = 0)]
        db_seed: u64,
        /// First seed of the test scenes.
        #[arg(long, default_value_t = 1_000_000_000)]
        test_seed: u64,
        /// The robot's grasp choice: `approach` (collision-free IK and a free straight approach)
        /// or `ik` (collision-free IK only).
        #[arg(long, default_value = "approach")]
        grasp_filter: eval::testset::GraspFilter,
        /// k of the k-NN step.
        #[arg(long, default_value_t = 64)]
        k: usize,
        /// Databases smaller than this skip the k-NN step (the paper's rule: 50,000).
        #[arg(long, default_value_t = 50_000)]
        knn_from: u64,
        /// `swept` mode answers "no usable sample" rather than a trajectory whose swept voxels
        /// meet more than this many occupied voxels of the scene's map (default: no bound).
        #[arg(long)]
        max_swept_overlap: Option<usize>,
        /// Deadline of one request in mode `verified` (milliseconds).
        #[arg(long, default_value_t = 1000)]
        verify_deadline_ms: u64,
        /// Deadline of one BiRRT plan from scratch (milliseconds).
        #[arg(long, default_value_t = 10_000)]
        birrt_deadline_ms: u64,
        /// Threads for building the database and drawing the test scenes (default: all cores;
        /// requests and BiRRT always run one at a time, for their timing).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Check a sweep's written files (every run classified, counts adding up).
    Check {
        #[command(flatten)]
        which: Which,
    },
    /// The reach benchmark: goals from the independent generator (eval::goalgen), qualified on
    /// the reference HIRO of `--shared` (our own model when it is absent, and the report says
    /// so), asked in every mode against the condition databases, every answer executed at 1 mm
    /// on our model and on the reference.
    Reach {
        /// Sets, comma-separated: 1, 2, anywhere.
        #[arg(long, default_value = "1,2,anywhere", value_delimiter = ',')]
        sets: Vec<String>,
        /// Cases per set.
        #[arg(long, default_value_t = 200)]
        cases: usize,
        /// First seed of the cases.
        #[arg(long, default_value_t = 2_000_000_000)]
        first_seed: u64,
        /// Entries of condition 1's database asked (set 1).
        #[arg(long, default_value_t = 2000)]
        entries_1: usize,
        /// Entries of condition 2's database asked (sets 2 and anywhere).
        #[arg(long, default_value_t = 5000)]
        entries_2: usize,
        /// Where the databases are (`c1-s0.sqlite`, `c2-s0.sqlite`, built by `aad-ingest
        /// generate --seed 0` or a sweep).
        #[arg(long, default_value = "data/eval")]
        data_dir: PathBuf,
        /// The directory holding `reference/hiro/` (HiroNX.urdf and its meshes).
        #[arg(long, default_value = "../shared")]
        shared: PathBuf,
        /// A goal qualifies when the reference reaches it this far (m) from everything.
        #[arg(long, default_value_t = 0.005)]
        min_clearance: f64,
        /// Retrieval modes, comma-separated.
        #[arg(long, default_value = "paper,swept,verified", value_delimiter = ',')]
        modes: Vec<Mode>,
        /// Deadline of one request (milliseconds).
        #[arg(long, default_value_t = 1000)]
        deadline_ms: u64,
        /// Requests may shorten the 5 cm approach down to this (m), as MoveIt's
        /// `pre_grasp_approach.min_distance`; without, the fixed approach of the stored paths.
        #[arg(long)]
        approach_min: Option<f64>,
        /// Where the goals come from: `random` (the generator's grasp-frame poses) or
        /// `grasp-list` (the scenario's grasp candidates at the generator's scenes, one the
        /// reference qualifies: the held-out test of `paper` and `swept`).
        #[arg(long, default_value = "random")]
        goals: eval::reach::Goals,
        /// `swept` mode's bound on the swept overlap (as `sweep --max-swept-overlap`).
        #[arg(long)]
        max_swept_overlap: Option<usize>,
        /// Where the report goes (`reach.md`, `reach.json`).
        #[arg(long, default_value = "docs/evaluation")]
        out: PathBuf,
    },
}

fn main() {
    if let Err(e) = run() {
        println!("{}", json!({ "error": format!("{e:#}") }));
        std::process::exit(2);
    }
}

/// Days since 1970-01-01 to a civil date (proleptic Gregorian).
fn civil(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

/// The machine and the build, for the record.
fn meta() -> Value {
    let read = |p: &str| std::fs::read_to_string(p).unwrap_or_default();
    let cpu = read("/proc/cpuinfo")
        .lines()
        .find(|l| l.starts_with("model name"))
        .and_then(|l| l.split(':').nth(1))
        .map(|s| s.trim().to_string())
        .unwrap_or_default();
    let mem_kib: u64 = read("/proc/meminfo")
        .lines()
        .find(|l| l.starts_with("MemTotal"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    let commit = std::process::Command::new("git")
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string());
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default()
        .as_secs() as i64;
    let (y, m, d) = civil(now.div_euclid(86_400));
    let s = now.rem_euclid(86_400);
    json!({
        "command": std::env::args().collect::<Vec<_>>().join(" "),
        "commit": commit,
        "started_utc": format!("{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z", s / 3600, s / 60 % 60, s % 60),
        "cpu": cpu,
        "cores": std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1),
        "memory_gib": (mem_kib as f64 / 1048576.0 * 10.0).round() / 10.0,
        "os": format!("{} {}", std::env::consts::OS, read("/proc/sys/kernel/osrelease").trim()),
        "build": if cfg!(debug_assertions) { "debug" } else { "release" },
    })
}

fn run() -> Result<()> {
    let cli = Cli::parse();
    let sc = Scenario::from_file(
        &cli.scenario
            .clone()
            .unwrap_or_else(|| cli.assets_dir.join("scenario.toml")),
    )?;
    // The robot the flags name (ours, or `--urdf`'s); the closure borrows only those flags.
    let make_robot = || {
        cli.robot
            .robot(&cli.assets_dir, cli.mesh_cache.clone(), cli.acm_samples)
    };
    match cli.command {
        Command::Sweep {
            which,
            data_dir,
            db_seed,
            test_seed,
            grasp_filter,
            k,
            knn_from,
            max_swept_overlap,
            verify_deadline_ms,
            birrt_deadline_ms,
            threads,
        } => {
            if !sc.conditions.contains_key(&which.condition) {
                bail!(
                    "--condition: the scenario has no condition `{}`",
                    which.condition
                );
            }
            if let Some(t) = threads {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build_global()
                    .context("--threads")?;
            }
            let robot = make_robot()?;
            let mut cfg = SweepConfig::new(&which.condition, which.sizes()?, data_dir);
            cfg.modes = which.modes.clone();
            cfg.scenes = which.scenes;
            cfg.db_seed = db_seed;
            cfg.test_seed = test_seed;
            cfg.grasp_filter = grasp_filter;
            cfg.k = k;
            cfg.knn_from = knn_from;
            cfg.max_swept_overlap = max_swept_overlap;
            cfg.verify_deadline = Duration::from_millis(verify_deadline_ms);
            cfg.birrt_deadline = Duration::from_millis(birrt_deadline_ms);
            let meta = meta();
            let result = eval::sweep::run(&sc, &robot, &cfg, |line| eprintln!("{line}"))?;
            let prefix = which.prefix();
            let files = output::write_all(&which.out, &prefix, &result, &meta)?;
            output::check(&which.out, &prefix, &cfg.sizes, &cfg.modes, cfg.scenes)?;
            let last = |m: Mode| {
                result
                    .rows
                    .iter()
                    .rev()
                    .find(|r| r.mode == m)
                    .map(|r| json!({ "size": r.size, "counts": r.counts, "details": r.details, "answer_ms": r.answer_ms }))
            };
            let out = json!({
                "condition": cfg.condition,
                "files": files,
                "checked": true,
                "test_scenes": result.birrt.len(),
                "skipped_test_seeds": result.skipped_test_seeds.len(),
                "birrt_ms": result.birrt_ms,
                "largest_size": cfg.modes.iter().map(|&m| (m.name().to_string(), json!(last(m)))).collect::<serde_json::Map<_, _>>(),
                "elapsed_s": result.elapsed_s,
            });
            println!("{}", serde_json::to_string_pretty(&out)?);
        }
        Command::Reach {
            sets,
            cases,
            first_seed,
            entries_1,
            entries_2,
            data_dir,
            shared,
            min_clearance,
            modes,
            deadline_ms,
            approach_min,
            goals,
            max_swept_overlap,
            out,
        } => {
            use eval::goalgen::ReachSet;
            if let Some(m) = approach_min
                && !(m.is_finite() && m > 0.0)
            {
                bail!("--approach-min: a distance above 0 (m), got {m}");
            }
            let robot = make_robot()?;
            let cache = data_dir.join("mesh-cache");
            let reference = eval::reach::reference_robot(&shared, &cli.assets_dir, &cache)?;
            let (reference, which) = match reference {
                Some(r) => (r, format!("the reference HIRO ({})", shared.display())),
                None => {
                    eprintln!(
                        "reach: {} has no reference HIRO: goals qualified and answers checked on \
                         our own model only",
                        shared.display()
                    );
                    (
                        robot.clone(),
                        "our own model (no reference available)".to_string(),
                    )
                }
            };
            let never = eval::reach::NeverPairs::load(&shared, &reference)?;
            let engine = retrieval::Engine::new(robot.clone())?;
            let meta = meta();
            let mut excluded: BTreeMap<String, BTreeMap<String, usize>> = BTreeMap::new();
            let mut rows = Vec::new();
            let mut all_runs = Vec::new();
            for name in &sets {
                let (set, db, entries) = match name.as_str() {
                    "1" => (ReachSet::Condition1, "c1-s0.sqlite", entries_1),
                    "2" => (ReachSet::Condition2, "c2-s0.sqlite", entries_2),
                    "anywhere" => (ReachSet::Anywhere, "c2-s0.sqlite", entries_2),
                    other => bail!("--sets: no set `{other}` (1, 2, anywhere)"),
                };
                let t = std::time::Instant::now();
                // Cases in seed order; with the reference meshes, those whose reference solution
                // or start brings an SRDF "Never" pair within the clearance are left out (and
                // counted).
                let mut drawn = Vec::with_capacity(cases);
                let mut seed = first_seed;
                let mut left_out = BTreeMap::new();
                while drawn.len() < cases {
                    if seed.wrapping_sub(first_seed) > 20 * cases.max(1) as u64 {
                        bail!(
                            "{name}: {} cases of {cases} after {} seeds (the rest left out: \
                             {left_out:?})",
                            drawn.len(),
                            seed.wrapping_sub(first_seed)
                        );
                    }
                    let n = cases - drawn.len();
                    let batch = eval::goalgen::draw(&sc, &reference, set, seed, n, min_clearance)?;
                    let batch: Vec<Option<eval::goalgen::ReachCase>> = match goals {
                        eval::reach::Goals::Random => batch.into_iter().map(Some).collect(),
                        eval::reach::Goals::GraspList => {
                            use rayon::prelude::*;
                            batch
                                .par_iter()
                                .map(|c| {
                                    eval::reach::grasp_list_case(
                                        &sc,
                                        &robot,
                                        &reference,
                                        c,
                                        min_clearance,
                                    )
                                })
                                .collect::<Result<_, _>>()?
                        }
                    };
                    for c in batch {
                        let Some(c) = c else {
                            *left_out
                                .entry("no grasp-list candidate qualifies".to_string())
                                .or_insert(0usize) += 1;
                            continue;
                        };
                        match &never {
                            Some(never) => {
                                // The goal's reference solution, then the start (a random
                                // start is drawn clear of the pairs the SRDF checks only).
                                let (d, pair) = never.closest(&reference, &c.reference_solution)?;
                                let (ds, pair_s) = never.closest(&reference, &c.start)?;
                                if d < min_clearance {
                                    *left_out.entry(pair).or_insert(0usize) += 1;
                                } else if ds < min_clearance {
                                    *left_out
                                        .entry(format!("{pair_s} (start)"))
                                        .or_insert(0usize) += 1;
                                } else {
                                    drawn.push(c);
                                }
                            }
                            None => drawn.push(c),
                        }
                    }
                    seed = seed.wrapping_add(n as u64);
                }
                eprintln!(
                    "{name}: {} cases drawn in {:.0} s; left out (a \"Never\" pair's reference \
                     meshes closer than the clearance, or no qualifying grasp-list goal): \
                     {left_out:?}",
                    drawn.len(),
                    t.elapsed().as_secs_f64()
                );
                excluded.insert(format!("{set:?}"), left_out);
                let index = eval::reach::index_of(&sc, &robot, &data_dir.join(db), entries)?;
                for &mode in &modes {
                    let runs = eval::reach::ask(
                        &sc,
                        &engine,
                        &reference,
                        &index,
                        &drawn,
                        mode,
                        Duration::from_millis(deadline_ms),
                        approach_min,
                        max_swept_overlap,
                    )?;
                    let row = eval::reach::row(set, mode, entries, &runs);
                    eprintln!(
                        "{name} {:<8} solved {}/{} collided {} ({} ours, {} reference) {:?}; \
                         reference solution colliding in our model in {} failures: {:?}",
                        mode.name(),
                        row.solved,
                        row.cases,
                        row.collided,
                        row.collided_ours,
                        row.collided_reference,
                        row.failures,
                        row.ours_refuses_reference,
                        row.refusing_pairs
                    );
                    all_runs.push(json!({"set": set, "mode": mode.name(), "runs": runs}));
                    rows.push(row);
                }
            }
            std::fs::create_dir_all(&out)?;
            let md = eval::reach::markdown(&rows, &which, &excluded);
            std::fs::write(out.join("reach.md"), &md)?;
            let report = json!({"meta": meta, "checked_on": which, "goals": goals, "max_swept_overlap": max_swept_overlap, "min_clearance": min_clearance, "approach_min": approach_min, "left_out": excluded, "rows": rows, "runs": all_runs});
            std::fs::write(
                out.join("reach.json"),
                serde_json::to_string_pretty(&report)?,
            )?;
            println!(
                "{}",
                serde_json::to_string_pretty(&json!({"rows": rows, "checked_on": which}))?
            );
        }
        Command::Check { which } => {
            let sizes = which.sizes()?;
            output::check(
                &which.out,
                &which.prefix(),
                &sizes,
                &which.modes,
                which.scenes,
            )?;
            println!(
                "{}",
                json!({ "checked": true, "out": which.out, "prefix": which.prefix() })
            );
        }
    }
    Ok(())
}
