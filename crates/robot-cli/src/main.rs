//! `aad-robot`: ask the robot model questions from a shell, JSON in and JSON out.
//!
//! ```text
//! aad-robot fk --joints '[0, 0.01, 0, -1.75, -0.27, 0.16, -0.06]'
//! aad-robot ik --pose '{"position": [0.35, 0.15, 0.05], "orientation": [0, 1, 0, 0]}'
//! aad-robot check --joints '[...]' --scene scene.json
//! aad-robot acm --write          # regenerate assets/hiro/hiro.acm.toml
//! ```
//! Arguments that take JSON accept `@path` to read it from a file.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use robot::ik::{IkOptions, solve};
use robot::{Acm, CollisionWorld, Environment, Pose, Robot, RobotConfig, RobotModel};
use serde_json::json;

#[derive(Parser)]
#[command(
    name = "aad-robot",
    version,
    about = "HIRO kinematics and collision checks (JSON in, JSON out)"
)]
struct Cli {
    /// The assets directory (the robot in `hiro/`, `scenario.toml`).
    #[arg(long, env = "AAD_ASSETS_DIR", default_value = "assets", global = true)]
    assets_dir: PathBuf,
    /// The robot configuration (robot.toml; default: `hiro/robot.toml` of the assets directory).
    #[arg(long, env = "AAD_ROBOT_CONFIG", global = true)]
    config: Option<PathBuf>,
    /// `--urdf` (for fk, ik, check), `--package-path`.
    #[command(flatten)]
    robot: robot_flags::RobotFlags,
    /// Where mesh parts (and a generated allowed-collision matrix) are cached.
    #[arg(long, env = "AAD_MESH_CACHE", global = true)]
    mesh_cache: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Forward kinematics: where is the grasp frame (and every link) at these joint values?
    Fk {
        /// Group joint values as a JSON array (7 values for left_arm_waist), or a named pose.
        #[arg(long)]
        joints: String,
        /// Also print the pose of every link.
        #[arg(long)]
        all_links: bool,
    },
    /// Inverse kinematics of the grasp frame.
    Ik {
        /// Target pose as JSON: {"position": [x, y, z], "orientation": [x, y, z, w]} in the WAIST frame.
        #[arg(long)]
        pose: String,
        /// Return up to this many distinct solutions.
        #[arg(long, default_value_t = 1)]
        max_solutions: usize,
        /// Seed of the random restarts.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Number of restarts.
        #[arg(long, default_value_t = 64)]
        attempts: usize,
        /// Only return solutions free of collisions in this scene (JSON file or @file).
        #[arg(long)]
        scene: Option<String>,
    },
    /// Does this configuration collide with the scene? Names the colliding pairs.
    Check {
        /// Group joint values as a JSON array, or a named pose.
        #[arg(long)]
        joints: String,
        /// The scene: {"obstacles": [{"name", "shape": {"type", "dimensions"}, "pose"}]} (a path, or @path).
        #[arg(long)]
        scene: Option<String>,
    },
    /// Regenerate the allowed-collision matrix by sampling.
    Acm {
        /// Random configurations to sample.
        #[arg(long, default_value_t = 100_000)]
        samples: usize,
        /// Seed of the sampler.
        #[arg(long, default_value_t = 7)]
        seed: u64,
        /// Write the file named by robot.toml instead of printing it.
        #[arg(long)]
        write: bool,
    },
}

fn main() {
    if let Err(e) = run() {
        let msg = format!("{e:#}");
        println!("{}", json!({ "error": msg }));
        std::process::exit(2);
    }
}

fn config_path(cli: &Cli) -> PathBuf {
    cli.config
        .clone()
        .unwrap_or_else(|| cli.assets_dir.join("hiro/robot.toml"))
}

fn json_arg(arg: &str) -> Result<String> {
    match arg.strip_prefix('@') {
        Some(path) => std::fs::read_to_string(path).with_context(|| format!("cannot read {path}")),
        None => Ok(arg.to_string()),
    }
}

fn scene_arg(arg: Option<&str>) -> Result<Environment> {
    let Some(arg) = arg else {
        return Ok(Environment::default());
    };
    let path = arg.strip_prefix('@').unwrap_or(arg);
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read scene {path}"))?;
    serde_json::from_str(&text).with_context(|| format!("invalid scene {path}"))
}

fn joints_arg(robot: &Robot, arg: &str) -> Result<Vec<f64>> {
    if let Some(q) = robot.named_pose(arg) {
        return Ok(q.to_vec());
    }
    let text = json_arg(arg)?;
    let q: Vec<f64> = serde_json::from_str(&text)
        .context("joints: expected a JSON array of numbers or a named pose")?;
    robot.validate("joints", &q)?;
    Ok(q)
}

/// The robot the flags describe.
fn load_robot(cli: &Cli, config: &std::path::Path) -> Result<Robot> {
    let spec = robot::RobotSpec {
        // `--config` may name another robot.toml than the assets'.
        config: config.to_path_buf(),
        ..cli
            .robot
            .spec(&cli.assets_dir, cli.mesh_cache.clone(), 100_000)
    };
    Ok(Robot::from_spec(&spec)?.0)
}

fn run() -> Result<()> {
    let cli = Cli::parse();
    let config = config_path(&cli);
    let out = match &cli.command {
        Command::Acm {
            samples,
            seed,
            write,
        } => return acm(&config, *samples, *seed, *write),
        Command::Fk { joints, all_links } => {
            let robot = load_robot(&cli, &config)?;
            let q = joints_arg(&robot, joints)?;
            let poses = robot.fk(&q)?;
            let grasp = Pose::from_iso(&poses[robot.group().tip_link]);
            let mut out = json!({ "joints": q, "grasp_link": robot.group().tip_link_name, "grasp_pose": grasp });
            if *all_links {
                let links: BTreeMap<&str, Pose> = robot
                    .model()
                    .links()
                    .iter()
                    .zip(&poses)
                    .map(|(l, p)| (l.name.as_str(), Pose::from_iso(p)))
                    .collect();
                out["links"] = serde_json::to_value(links)?;
            }
            out
        }
        Command::Ik {
            pose,
            max_solutions,
            seed,
            attempts,
            scene,
        } => {
            let robot = Arc::new(load_robot(&cli, &config)?);
            let pose: Pose = serde_json::from_str(&json_arg(pose)?).context(
                "pose: expected {\"position\": [x, y, z], \"orientation\": [x, y, z, w]}",
            )?;
            let target = pose.to_iso("pose")?;
            let world = match scene {
                Some(s) => Some(CollisionWorld::new(robot.clone(), &scene_arg(Some(s))?)?),
                None => None,
            };
            let opts = IkOptions {
                max_solutions: *max_solutions,
                seed: *seed,
                attempts: *attempts,
                ..IkOptions::default()
            };
            let t = std::time::Instant::now();
            let sols = solve(&robot, &target, &opts, world.as_ref())?;
            let elapsed = t.elapsed().as_secs_f64();
            let found = !sols.is_empty();
            let out = json!({ "found": found, "solutions": sols, "seconds": elapsed });
            println!("{}", serde_json::to_string_pretty(&out)?);
            if !found {
                std::process::exit(1);
            }
            return Ok(());
        }
        Command::Check { joints, scene } => {
            let robot = Arc::new(load_robot(&cli, &config)?);
            let q = joints_arg(&robot, joints)?;
            let world = CollisionWorld::new(robot, &scene_arg(scene.as_deref())?)?;
            let contacts = world.contacts(&q)?;
            let distance = world.distance(&q)?;
            json!({ "valid": contacts.is_empty(), "contacts": contacts, "closest": distance })
        }
    };
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}

fn acm(config_path: &Path, samples: usize, seed: u64, write: bool) -> Result<()> {
    if samples == 0 {
        bail!("samples: must be positive");
    }
    let config = RobotConfig::from_file(config_path)?;
    let dir = config_path.parent().unwrap_or(Path::new("."));
    let model = RobotModel::from_urdf_file(&dir.join(&config.urdf))?;
    let t = std::time::Instant::now();
    let (acm, report) = Acm::generate(&model, samples, seed)?;
    let text = acm.to_toml(model.name());
    if write {
        let path = dir.join(&config.acm);
        std::fs::write(&path, &text).with_context(|| format!("cannot write {}", path.display()))?;
        eprintln!(
            "wrote {} ({} allowed pairs) in {:.1} s",
            path.display(),
            acm.len(),
            t.elapsed().as_secs_f64()
        );
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{text}");
    }
    Ok(())
}
