//! Criterion benchmarks of the voxel vocabulary on the scenario's condition-2 scenes: voxelize a
//! 5-object scene, smooth a 19×36×8 map, and score one smoothed map against 100,000 stored maps
//! (Eq. 5). Results: `docs/PERFORMANCE.md`.

#![allow(missing_docs)] // criterion's macros generate undocumented functions

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use std::sync::Arc;

use robot::Robot;
use scene::{
    MapArena, Scenario, Scene, Solid, SparseMap, VoxelMap, random_scene, rasterize, smooth,
};

fn bench(c: &mut Criterion) {
    // 64 seeded condition-2 scenes of the scenario: the mug (body + handle) and 4 obstacles.
    let sc = Scenario::from_assets(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets"
    )))
    .expect("scenario");
    let spec = sc.grid().expect("grid");
    let robot = Arc::new(
        Robot::hiro(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets"
        )))
        .expect("robot"),
    );
    let tables: Vec<Scene> = (0..64)
        .map(|s| random_scene(&sc, &robot, "2", s).expect("scene"))
        .collect();
    let scenes: Vec<Vec<Solid>> = tables
        .iter()
        .map(|t| t.solids(&sc, true).expect("solids"))
        .collect();
    let mut i = 0;
    c.bench_function("voxelize/5_objects", |b| {
        b.iter(|| {
            i = (i + 1) % scenes.len();
            black_box(rasterize(spec, black_box(&scenes[i])))
        })
    });
    // Stored maps leave the goal out, as the Action Data does.
    let maps: Vec<VoxelMap> = tables
        .iter()
        .map(|t| t.map(&sc, false).expect("map"))
        .collect();
    let kernel = sc.kernel().expect("kernel");
    c.bench_function("smooth/19x36x8", |b| {
        b.iter(|| {
            i = (i + 1) % maps.len();
            black_box(smooth(black_box(&maps[i]), &kernel))
        })
    });
    let mut stored = MapArena::new();
    for n in 0..100_000 {
        stored.push(&maps[n % maps.len()]);
    }
    let mean_voxels = maps.iter().map(|m| m.count()).sum::<usize>() as f64 / maps.len() as f64;
    let mean_runs = maps
        .iter()
        .map(|m| SparseMap::from(m).runs.len())
        .sum::<usize>() as f64
        / maps.len() as f64;
    println!("stored maps: {mean_voxels:.1} occupied voxels in {mean_runs:.1} runs on average");
    let mut sizes: Vec<usize> = maps.iter().map(|m| scene::codec::encode(m).len()).collect();
    sizes.sort_unstable();
    println!(
        "compressed map size: median {} bytes (min {}, max {})",
        sizes[sizes.len() / 2],
        sizes[0],
        sizes[sizes.len() - 1]
    );
    let current = smooth(&maps[0], &kernel);
    let mut g = c.benchmark_group("similarity");
    g.sample_size(20);
    g.bench_function("eq5_against_100k_maps", |b| {
        b.iter(|| black_box(stored.scores(&current).fold(f64::MIN, f64::max)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
