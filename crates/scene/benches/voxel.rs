//! Criterion benchmarks of the voxel vocabulary: voxelize a 5-object scene, smooth a 19×36×8 map,
//! and score one smoothed map against 100,000 stored maps (Eq. 5). Results: `docs/PERFORMANCE.md`.

#![allow(missing_docs)] // criterion's macros generate undocumented functions

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Translation3, UnitQuaternion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::Iso;
use robot::model::Primitive;
use scene::{GridSpec, Kernel, MapArena, Solid, SparseMap, VoxelMap, rasterize, smooth};

/// Five tabletop objects of real-world size at random upright poses (seeded), in the table frame
/// with the voxel space's corner at the origin: bottle, bowl, beaker, dish, mug body.
pub fn random_objects(rng: &mut impl Rng) -> Vec<Solid> {
    let shapes = [
        Primitive::Cylinder {
            radius: 0.035,
            length: 0.22,
        },
        Primitive::Cylinder {
            radius: 0.075,
            length: 0.07,
        },
        Primitive::Cylinder {
            radius: 0.04,
            length: 0.12,
        },
        Primitive::Cylinder {
            radius: 0.10,
            length: 0.025,
        },
        Primitive::Box {
            size: [0.08, 0.06, 0.09],
        },
    ];
    shapes
        .iter()
        .map(|&primitive| {
            let h = match primitive {
                Primitive::Cylinder { length, .. } => length,
                Primitive::Box { size } => size[2],
                _ => 0.0,
            };
            let p = [
                rng.random_range(0.05..0.52),
                rng.random_range(0.05..1.03),
                h / 2.0,
            ];
            let yaw = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
            Solid {
                primitive,
                pose: Iso::from_parts(
                    Translation3::new(p[0], p[1], p[2]),
                    UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
                ),
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let spec = GridSpec::new([19, 36, 8], 0.03, [0.0; 3]).expect("grid");
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let scenes: Vec<Vec<Solid>> = (0..256).map(|_| random_objects(&mut rng)).collect();
    let mut i = 0;
    c.bench_function("voxelize/5_objects", |b| {
        b.iter(|| {
            i = (i + 1) % scenes.len();
            black_box(rasterize(spec, black_box(&scenes[i])))
        })
    });
    let maps: Vec<VoxelMap> = scenes.iter().map(|s| rasterize(spec, s)).collect();
    let kernel = Kernel::new(1.0).expect("kernel");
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
