//! `aad-scene`: table scenes from the command line, JSON in and JSON out.
//!
//! ```text
//! aad-scene random --condition 2 --seed 5 > scene.json   # a seeded random scene
//! aad-scene voxels --scene scene.json                    # its occupied voxels, tile, blob size
//! aad-scene map-sizes --condition 2 --count 300          # compressed map sizes over many scenes
//! ```

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use robot::Robot;
use scene::{Scenario, Scene, random_scene};
use serde_json::json;

#[derive(Parser)]
#[command(
    name = "aad-scene",
    version,
    about = "Random table scenes and their voxel maps (JSON out)"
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

#[derive(Subcommand)]
enum Command {
    /// Write a seeded random scene for a condition.
    Random {
        /// The paper's condition: 1 (goal fixed) or 2 (goal x and yaw random).
        #[arg(long)]
        condition: String,
        /// Seed of the scene.
        #[arg(long)]
        seed: u64,
    },
    /// Print the occupied voxel indices of a scene file.
    Voxels {
        /// The scene (JSON, as `random` writes it).
        #[arg(long)]
        scene: PathBuf,
        /// Count the goal object as an obstacle too.
        #[arg(long)]
        with_goal: bool,
    },
    /// Compressed map sizes over `count` seeded random scenes of a condition.
    MapSizes {
        /// The condition.
        #[arg(long)]
        condition: String,
        /// How many scenes.
        #[arg(long, default_value_t = 300)]
        count: u64,
        /// Seed of the first scene (the others follow).
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
}

fn main() {
    if let Err(e) = run() {
        println!("{}", json!({ "error": format!("{e:#}") }));
        std::process::exit(2);
    }
}

/// The robot the flags describe.
fn robot_spec(cli: &Cli) -> robot::RobotSpec {
    cli.robot
        .spec(&cli.assets_dir, cli.mesh_cache.clone(), cli.acm_samples)
}

fn run() -> Result<()> {
    let cli = Cli::parse();
    let sc = Scenario::from_file(
        &cli.scenario
            .clone()
            .unwrap_or_else(|| cli.assets_dir.join("scenario.toml")),
    )?;
    let spec = robot_spec(&cli);
    let out = match cli.command {
        Command::Random { condition, seed } => {
            let robot = Arc::new(Robot::from_spec(&spec)?.0);
            serde_json::to_value(random_scene(&sc, &robot, &condition, seed)?)?
        }
        Command::Voxels { scene, with_goal } => {
            let text = std::fs::read_to_string(&scene)
                .with_context(|| format!("cannot read {}", scene.display()))?;
            let s: Scene = serde_json::from_str(&text)
                .with_context(|| format!("invalid scene {}", scene.display()))?;
            let map = s.map(&sc, with_goal)?;
            let grid = sc.grid()?;
            let tile = sc.tiling()?.classify([s.goal.x, s.goal.y]);
            json!({
                "dims": grid.dims,
                "voxel": grid.voxel,
                "origin": grid.origin,
                "count": map.count(),
                "occupied": map.occupied_coords(),
                "goal_tile": tile.map(|(t, d)| json!({ "ix": t.ix, "iy": t.iy, "distance_from_centre": d })),
                "compressed_bytes": scene::codec::encode(&map).len(),
            })
        }
        Command::MapSizes {
            condition,
            count,
            seed,
        } => {
            let robot = Arc::new(Robot::from_spec(&spec)?.0);
            let mut sizes = Vec::new();
            let mut voxels = Vec::new();
            for s in seed..seed + count {
                let map = random_scene(&sc, &robot, &condition, s)?.map(&sc, false)?;
                sizes.push(scene::codec::encode(&map).len());
                voxels.push(map.count());
            }
            sizes.sort_unstable();
            voxels.sort_unstable();
            let median = |v: &[usize]| v.get(v.len() / 2).copied().unwrap_or(0);
            json!({
                "condition": condition,
                "scenes": count,
                "compressed_bytes": { "median": median(&sizes), "min": sizes.first(), "max": sizes.last() },
                "occupied_voxels": { "median": median(&voxels), "min": voxels.first(), "max": voxels.last() },
                "uncompressed_bitmap_bytes": sc.grid()?.len().div_ceil(8),
            })
        }
    };
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}
