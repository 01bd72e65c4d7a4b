//! Voxel maps: exact voxelization, smoothing (Eq. 1), similarity (Eq. 5), the codec and tiles.

use nalgebra::{Translation3, UnitQuaternion};
use proptest::prelude::*;
use robot::Iso;
use robot::model::Primitive;
use scene::codec::{decode, encode};
use scene::smooth::similarity_dense;
use scene::{GridSpec, Kernel, Solid, SparseMap, Tiling, VoxelMap, rasterize, similarity, smooth};

/// The paper's voxel space: 570 × 1080 × 240 mm in 30 mm voxels.
fn paper_grid() -> GridSpec {
    GridSpec::new([19, 36, 8], 0.03, [0.0, 0.0, 0.0]).unwrap()
}

fn at(p: [f64; 3]) -> Iso {
    Iso::from_parts(
        Translation3::new(p[0], p[1], p[2]),
        UnitQuaternion::identity(),
    )
}

fn count(prim: Primitive, pose: Iso) -> usize {
    rasterize(
        paper_grid(),
        &[Solid {
            primitive: prim,
            pose,
        }],
    )
    .count()
}

#[test]
fn boxes_on_voxel_boundaries_occupy_exactly_the_voxels_they_fill() {
    // A box exactly covering voxels (2..4, 3..4, 0..1): its faces lie on voxel faces.
    let b = Primitive::Box {
        size: [0.06, 0.03, 0.03],
    };
    assert_eq!(count(b, at([0.09, 0.105, 0.015])), 2);
    // Shifted by a nanometre along x it reaches into one more column of voxels.
    assert_eq!(count(b, at([0.09 + 1e-9, 0.105, 0.015])), 3);
    // A flat box lying exactly on the grid's bottom face, 1 cm tall, covers one layer.
    let plate = Primitive::Box {
        size: [0.09, 0.09, 0.01],
    };
    let m = rasterize(
        paper_grid(),
        &[Solid {
            primitive: plate,
            pose: at([0.045, 0.045, 0.005]),
        }],
    );
    assert_eq!(m.count(), 9);
    assert!(m.occupied_coords().iter().all(|v| v[2] == 0));
    // Rotated 45° about z, a 0.03 cube centred on a voxel centre pokes into its 4 side neighbours
    // (its corners reach 0.0212 m from the centre) but not the diagonal ones.
    let rot = Iso::from_parts(
        Translation3::new(0.045, 0.045, 0.045),
        UnitQuaternion::from_euler_angles(0.0, 0.0, std::f64::consts::FRAC_PI_4),
    );
    assert_eq!(
        count(
            Primitive::Box {
                size: [0.03, 0.03, 0.03]
            },
            rot
        ),
        5
    );
}

#[test]
fn cylinders_touching_voxel_faces_do_not_count() {
    // Upright cylinder centred on voxel (1, 1), radius 15 mm: it touches the 4 side faces of its
    // column without entering the neighbours; 60 mm tall from z = 0: 2 layers.
    let c = |r: f64| Primitive::Cylinder {
        radius: r,
        length: 0.06,
    };
    assert_eq!(count(c(0.015), at([0.045, 0.045, 0.03])), 2);
    // 0.1 mm wider: the 4 side neighbours of each layer too (the diagonals are 21 mm away).
    assert_eq!(count(c(0.0151), at([0.045, 0.045, 0.03])), 10);
    // Centred on a voxel corner, radius 10 mm: the four voxels around the corner, 2 layers.
    assert_eq!(count(c(0.01), at([0.06, 0.06, 0.03])), 8);
    // Radius bigger than the corner distance sqrt(2)·15 mm: a full 3×3 block per layer.
    assert_eq!(count(c(0.0213), at([0.045, 0.045, 0.03])), 18);
}

#[test]
fn spheres_are_counted_by_exact_distance() {
    let s = |r: f64| Primitive::Sphere { radius: r };
    let centre = at([0.045, 0.045, 0.045]);
    assert_eq!(count(s(0.015), centre), 1); // touches 6 faces
    assert_eq!(count(s(0.0151), centre), 7); // + the 6 face neighbours
    assert_eq!(count(s(0.0213), centre), 19); // + the 12 edge neighbours (21.2 mm)
    assert_eq!(count(s(0.026), centre), 27); // + the 8 corners (26.0 mm)
    assert_eq!(count(s(0.01), at([0.06, 0.06, 0.06])), 8); // around a grid vertex
}

#[test]
fn objects_outside_or_across_the_grid_are_clipped() {
    assert_eq!(
        count(Primitive::Sphere { radius: 0.05 }, at([-1.0, 0.0, 0.0])),
        0
    );
    // Half of a box sticks out of the grid's x = 0 face.
    assert_eq!(
        count(
            Primitive::Box {
                size: [0.06, 0.03, 0.03]
            },
            at([0.0, 0.015, 0.015])
        ),
        1
    );
}

#[test]
fn a_tilted_cylinder_is_voxelized_conservatively_by_parry() {
    let tilt = Iso::from_parts(
        Translation3::new(0.3, 0.5, 0.12),
        UnitQuaternion::from_euler_angles(0.7, 0.0, 0.3),
    );
    let solid = Solid {
        primitive: Primitive::Cylinder {
            radius: 0.03,
            length: 0.15,
        },
        pose: tilt,
    };
    let m = rasterize(paper_grid(), &[solid]);
    // Every voxel whose centre lies inside the cylinder is occupied.
    let spec = paper_grid();
    for idx in 0..spec.len() {
        let c = spec.voxel_min(spec.coords(idx)).map(|v| v + 0.015);
        let l = tilt.inverse_transform_point(&nalgebra::Point3::from(c));
        if l.coords.xy().norm() < 0.03 && l.z.abs() < 0.075 {
            assert!(m.get(idx), "voxel {:?}", spec.coords(idx));
        }
    }
    assert!(m.count() > 0 && m.count() < 200);
}

#[test]
fn a_single_occupied_voxel_smooths_to_the_mask() {
    let spec = paper_grid();
    let k = Kernel::new(0.8).unwrap();
    let mut m = VoxelMap::new(spec);
    m.set(spec.index(5, 7, 3));
    let s = smooth(&m, &k);
    for x in -1..=1 {
        for y in -1..=1 {
            for z in -1..=1 {
                let idx = spec.index((5 + x) as usize, (7 + y) as usize, (3 + z) as usize);
                let expected = (-((x * x + y * y + z * z) as f32) / (2.0 * 0.64)).exp();
                assert!((s.value(idx) - expected).abs() < 1e-6);
                assert!((k.weight(x, y, z) - expected).abs() < 1e-6);
            }
        }
    }
    assert_eq!(k.weight(0, 0, 0), 1.0);
    let total: f32 = s.values().iter().sum();
    let mask: f32 = (0..27)
        .map(|n| k.weight(n % 3 - 1, (n / 3) % 3 - 1, n / 9 - 1))
        .sum();
    assert!(
        (total - mask).abs() < 1e-5,
        "nothing outside the 3×3×3 block"
    );
    // At a grid corner the part of the mask outside the grid is dropped (zero padding).
    let mut c = VoxelMap::new(spec);
    c.set(0);
    let sc = smooth(&c, &k);
    let kept: f32 = sc.values().iter().sum();
    let inside: f32 = (0..8).map(|n| k.weight(n % 2, (n / 2) % 2, n / 4)).sum();
    assert!((kept - inside).abs() < 1e-5);
}

fn random_map(spec: GridSpec, seed: u64, density: f64) -> VoxelMap {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut m = VoxelMap::new(spec);
    for i in 0..spec.len() {
        if rng.random_bool(density) {
            m.set(i);
        }
    }
    m
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn sparse_similarity_equals_dense_eq5_and_is_additive(seed in 0u64..10_000, d1 in 0.0f64..0.5, d2 in 0.0f64..0.5, sigma in 0.3f64..2.0) {
        let spec = paper_grid();
        let current = smooth(&random_map(spec, seed, d1), &Kernel::new(sigma).unwrap());
        let stored = random_map(spec, seed + 1, d2);
        let fast = similarity(&current, &SparseMap::from(&stored));
        let dense = similarity_dense(&current, &stored);
        prop_assert!((fast - dense).abs() <= 1e-6 * dense.max(1.0));
        // The arena scores the same.
        let mut arena = scene::MapArena::new();
        arena.push(&VoxelMap::new(spec));
        let at = arena.push(&stored);
        prop_assert_eq!(arena.similarity(&current, at), fast);
        prop_assert_eq!(arena.scores(&current).collect::<Vec<_>>(), vec![0.0, fast]);
        // Split the stored map into two disjoint halves: S adds up.
        let (mut a, mut b) = (VoxelMap::new(spec), VoxelMap::new(spec));
        for (n, i) in stored.occupied().enumerate() {
            if n % 2 == 0 { a.set(i) } else { b.set(i) }
        }
        prop_assert!(!a.intersects(&b));
        let sum = similarity(&current, &SparseMap::from(&a)) + similarity(&current, &SparseMap::from(&b));
        prop_assert!((sum - fast).abs() <= 1e-9 * fast.max(1.0));
    }

    #[test]
    fn codec_round_trips_maps_of_every_density(seed in 0u64..10_000, density in prop::sample::select(vec![0.0, 0.001, 0.01, 0.1, 0.5, 0.9, 1.0])) {
        let spec = paper_grid();
        let m = random_map(spec, seed, density);
        let blob = encode(&m);
        prop_assert_eq!(decode(&blob).unwrap(), m);
    }
}

#[test]
fn codec_round_trips_odd_grids_and_keeps_the_header() {
    let spec = GridSpec::new([3, 5, 7], 0.025, [0.1, -0.54, 0.0]).unwrap();
    let m = random_map(spec, 3, 0.3);
    let back = decode(&encode(&m)).unwrap();
    assert_eq!(back.spec(), spec);
    assert_eq!(back, m);
}

#[test]
fn corrupt_or_truncated_blobs_are_rejected_with_a_reason() {
    let m = random_map(paper_grid(), 7, 0.05);
    let blob = encode(&m);
    let err = |b: &[u8]| decode(b).unwrap_err().to_string();
    assert!(err(&blob[..10]).contains("truncated"));
    assert!(err(&blob[..blob.len() - 1]).contains("checksum"));
    let mut b = blob.clone();
    b[0] = b'X';
    assert!(err(&b).contains("magic"));
    let mut b = blob.clone();
    b[4] = 9;
    assert!(err(&b).contains("version 9"));
    // A consistent blob (valid checksum) with a bad header is still rejected field by field.
    let reseal = |mut b: Vec<u8>| {
        let n = b.len() - 4;
        b.truncate(n);
        let crc = crc32_for_test(&b);
        b.extend_from_slice(&crc.to_le_bytes());
        b
    };
    let mut b = blob.clone();
    b[6] = 0;
    b[7] = 0;
    assert!(err(&reseal(b)).contains("dims"));
    let mut b = blob.clone();
    b[12..20].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(err(&reseal(b)).contains("voxel size"));
    // Flip one bit in every byte in turn: each is caught.
    for i in 0..blob.len() {
        let mut b = blob.clone();
        b[i] ^= 0x10;
        assert!(decode(&b).is_err(), "flipped byte {i} was accepted");
    }
}

#[test]
fn point_clouds_and_index_lists_become_maps() {
    let spec = paper_grid();
    let (m, outside) = VoxelMap::from_points(
        spec,
        &[
            [0.01, 0.01, 0.01],
            [0.0, 0.0, 0.0],
            [0.29, 0.5, 0.2],
            [0.57, 0.0, 0.0],
            [-0.001, 0.0, 0.0],
        ],
    )
    .unwrap();
    assert_eq!(m.occupied_coords(), vec![[0, 0, 0], [9, 16, 6]]);
    assert_eq!(
        outside, 2,
        "x = 0.57 is the open upper face; x < 0 is outside"
    );
    let err = VoxelMap::from_points(spec, &[[0.0, 0.0, 0.0], [0.1, f64::NAN, 0.0]])
        .unwrap_err()
        .to_string();
    assert!(err.contains("points[1][1]"), "{err}");

    let m = VoxelMap::from_indices(spec, &[[0, 0, 0], [18, 35, 7]]).unwrap();
    assert_eq!(m.count(), 2);
    let err = VoxelMap::from_indices(spec, &[[0, 0, 0], [19, 0, 0]])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("voxels[1]") && err.contains("outside"),
        "{err}"
    );
    assert!(VoxelMap::from_indices(spec, &[[0, -1, 0]]).is_err());
}

#[test]
fn bad_grids_and_kernels_are_rejected() {
    assert!(
        GridSpec::new([0, 36, 8], 0.03, [0.0; 3])
            .unwrap_err()
            .to_string()
            .contains("dims")
    );
    assert!(
        GridSpec::new([19, 36, 8], -0.03, [0.0; 3])
            .unwrap_err()
            .to_string()
            .contains("voxel size")
    );
    assert!(
        GridSpec::new([19, 36, 8], 0.03, [0.0, f64::INFINITY, 0.0])
            .unwrap_err()
            .to_string()
            .contains("origin[1]")
    );
    assert!(GridSpec::new([300, 300, 8], 0.03, [0.0; 3]).is_err());
    assert!(Kernel::new(0.0).unwrap_err().to_string().contains("sigma"));
    assert!(Kernel::new(f64::NAN).is_err());
}

#[test]
fn tiles_classify_goal_positions() {
    let t = Tiling::new([0.0, -0.54], [0.57, 1.08], 0.09).unwrap();
    assert_eq!(t.counts(), [7, 12]);
    let (id, d) = t.classify([0.10, 0.0]).unwrap();
    assert_eq!((id.ix, id.iy), (1, 6));
    let c = t.centre(id);
    assert!((c[0] - 0.135).abs() < 1e-12 && (c[1] - 0.045).abs() < 1e-12);
    assert!((d - ((0.035f64).powi(2) + (0.045f64).powi(2)).sqrt()).abs() < 1e-12);
    assert_eq!(t.class(id), 6 * 7 + 1);
    assert!(t.tile_of([0.6, 0.0]).is_none());
    assert!(t.tile_of([0.1, 0.54]).is_none(), "upper edge is open");
    // The partial last column still classifies.
    assert_eq!(t.tile_of([0.565, -0.5]).unwrap().ix, 6);
    assert!(Tiling::new([0.0, 0.0], [0.5, 0.5], 0.0).is_err());
}

/// An independent bitwise CRC-32 (IEEE), to re-seal blobs whose header the test edits.
fn crc32_for_test(bytes: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}
