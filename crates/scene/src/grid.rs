//! The voxel grid and binary occupancy maps (the paper's "objects arrangement map").
//!
//! A [`GridSpec`] places `dims = [nx, ny, nz]` cubic voxels of side `voxel` with the minimum
//! corner at `origin`, axis-aligned in the map frame (the table frame: x depth, y width, z up).
//! Voxel `(i, j, k)` spans `origin + voxel·[i, i+1) × [j, j+1) × [k, k+1)`; its linear index is
//! `i + nx·(j + ny·k)`. A [`VoxelMap`] is a bit set over those indices.

use serde::{Deserialize, Serialize};

use crate::error::{Result, SceneError};

/// Largest number of voxels a grid may have (keeps linear indices in `u16`-packable ranges for
/// sparse lists and bounds memory per map).
pub const MAX_VOXELS: usize = 1 << 16;

/// Where the voxels are.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridSpec {
    /// Voxels along x, y, z.
    pub dims: [u16; 3],
    /// Side of one voxel, metres.
    pub voxel: f64,
    /// Minimum corner of voxel (0, 0, 0) in the map frame, metres.
    pub origin: [f64; 3],
}

impl GridSpec {
    /// A validated grid.
    pub fn new(dims: [u16; 3], voxel: f64, origin: [f64; 3]) -> Result<Self> {
        let spec = GridSpec {
            dims,
            voxel,
            origin,
        };
        spec.validate()?;
        Ok(spec)
    }

    /// Checks dimensions, voxel size and origin.
    pub fn validate(&self) -> Result<()> {
        if self.dims.contains(&0) {
            return Err(SceneError::Grid(format!(
                "dims {:?} must all be positive",
                self.dims
            )));
        }
        if self.len() > MAX_VOXELS {
            return Err(SceneError::Grid(format!(
                "dims {:?} give {} voxels, more than {MAX_VOXELS}",
                self.dims,
                self.len()
            )));
        }
        if !(self.voxel.is_finite() && self.voxel > 0.0) {
            return Err(SceneError::Grid(format!(
                "voxel size must be positive and finite, got {}",
                self.voxel
            )));
        }
        for (i, o) in self.origin.iter().enumerate() {
            if !o.is_finite() {
                return Err(SceneError::NonFinite {
                    field: format!("origin[{i}]"),
                    value: *o,
                });
            }
        }
        Ok(())
    }

    /// Number of voxels.
    pub fn len(&self) -> usize {
        self.dims.iter().map(|&d| d as usize).product()
    }

    /// Whether the grid has no voxels (never true for a validated grid).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Linear index of voxel `(i, j, k)` (unchecked against the dims).
    #[inline]
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.dims[0] as usize * (j + self.dims[1] as usize * k)
    }

    /// `(i, j, k)` of a linear index.
    #[inline]
    pub fn coords(&self, index: usize) -> [usize; 3] {
        let (nx, ny) = (self.dims[0] as usize, self.dims[1] as usize);
        [index % nx, (index / nx) % ny, index / (nx * ny)]
    }

    /// Minimum corner of voxel `(i, j, k)`.
    #[inline]
    pub fn voxel_min(&self, v: [usize; 3]) -> [f64; 3] {
        [
            self.origin[0] + v[0] as f64 * self.voxel,
            self.origin[1] + v[1] as f64 * self.voxel,
            self.origin[2] + v[2] as f64 * self.voxel,
        ]
    }

    /// The maximum corner of the whole grid.
    pub fn max_corner(&self) -> [f64; 3] {
        self.voxel_min([
            self.dims[0] as usize,
            self.dims[1] as usize,
            self.dims[2] as usize,
        ])
    }

    /// The voxel containing point `p` (half-open cells), or `None` outside the grid.
    pub fn locate(&self, p: [f64; 3]) -> Option<[usize; 3]> {
        let mut v = [0usize; 3];
        for a in 0..3 {
            let f = ((p[a] - self.origin[a]) / self.voxel).floor();
            if !(f >= 0.0 && f < self.dims[a] as f64) {
                return None;
            }
            v[a] = f as usize;
        }
        Some(v)
    }
}

/// A binary occupancy map over a grid.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VoxelMap {
    spec: GridSpecKey,
    bits: Vec<u64>,
}

/// `GridSpec` with its floats as bit patterns, so maps can be `Eq`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct GridSpecKey {
    dims: [u16; 3],
    voxel: u64,
    origin: [u64; 3],
}

impl From<GridSpec> for GridSpecKey {
    fn from(s: GridSpec) -> Self {
        GridSpecKey {
            dims: s.dims,
            voxel: s.voxel.to_bits(),
            origin: s.origin.map(f64::to_bits),
        }
    }
}

impl From<GridSpecKey> for GridSpec {
    fn from(k: GridSpecKey) -> Self {
        GridSpec {
            dims: k.dims,
            voxel: f64::from_bits(k.voxel),
            origin: k.origin.map(f64::from_bits),
        }
    }
}

impl VoxelMap {
    /// An empty map.
    pub fn new(spec: GridSpec) -> Self {
        VoxelMap {
            spec: spec.into(),
            bits: vec![0; spec.len().div_ceil(64)],
        }
    }

    /// The grid.
    pub fn spec(&self) -> GridSpec {
        self.spec.into()
    }

    /// Whether voxel `index` is occupied.
    #[inline]
    pub fn get(&self, index: usize) -> bool {
        self.bits[index / 64] >> (index % 64) & 1 == 1
    }

    /// Marks voxel `index` occupied.
    #[inline]
    pub fn set(&mut self, index: usize) {
        self.bits[index / 64] |= 1 << (index % 64);
    }

    /// Number of occupied voxels.
    pub fn count(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// Linear indices of the occupied voxels, ascending.
    pub fn occupied(&self) -> impl Iterator<Item = usize> + '_ {
        self.bits.iter().enumerate().flat_map(|(w, &word)| {
            let mut word = word;
            std::iter::from_fn(move || {
                if word == 0 {
                    return None;
                }
                let b = word.trailing_zeros() as usize;
                word &= word - 1;
                Some(w * 64 + b)
            })
        })
    }

    /// `(i, j, k)` of the occupied voxels, ascending by linear index.
    pub fn occupied_coords(&self) -> Vec<[usize; 3]> {
        let spec = self.spec();
        self.occupied().map(|i| spec.coords(i)).collect()
    }

    /// A map from explicit voxel indices; each must lie inside the grid.
    pub fn from_indices(spec: GridSpec, indices: &[[i64; 3]]) -> Result<Self> {
        spec.validate()?;
        let mut map = VoxelMap::new(spec);
        for (n, v) in indices.iter().enumerate() {
            let inside = (0..3).all(|a| v[a] >= 0 && v[a] < spec.dims[a] as i64);
            if !inside {
                return Err(SceneError::OutOfGrid {
                    field: format!("voxels[{n}]"),
                    index: *v,
                    dims: spec.dims,
                });
            }
            map.set(spec.index(v[0] as usize, v[1] as usize, v[2] as usize));
        }
        Ok(map)
    }

    /// A map from a point cloud in the map frame: every voxel that contains a point is occupied.
    /// Returns the map and how many points fell outside the grid. A non-finite coordinate is an
    /// error naming the point.
    pub fn from_points(spec: GridSpec, points: &[[f64; 3]]) -> Result<(Self, usize)> {
        spec.validate()?;
        let mut map = VoxelMap::new(spec);
        let mut outside = 0;
        for (n, p) in points.iter().enumerate() {
            for (a, c) in p.iter().enumerate() {
                if !c.is_finite() {
                    return Err(SceneError::NonFinite {
                        field: format!("points[{n}][{a}]"),
                        value: *c,
                    });
                }
            }
            match spec.locate(*p) {
                Some(v) => map.set(spec.index(v[0], v[1], v[2])),
                None => outside += 1,
            }
        }
        Ok((map, outside))
    }

    /// The voxel-wise union with another map on the same grid.
    pub fn union_with(&mut self, other: &VoxelMap) -> Result<()> {
        if self.spec != other.spec {
            return Err(SceneError::GridMismatch(format!(
                "{:?} vs {:?}",
                self.spec(),
                other.spec()
            )));
        }
        for (a, b) in self.bits.iter_mut().zip(&other.bits) {
            *a |= b;
        }
        Ok(())
    }

    /// Whether two maps share an occupied voxel.
    pub fn intersects(&self, other: &VoxelMap) -> bool {
        self.spec == other.spec && self.bits.iter().zip(&other.bits).any(|(a, b)| a & b != 0)
    }

    /// The raw bit words: voxel with linear index `i` is bit `i % 64` of word `i / 64`.
    pub fn words(&self) -> &[u64] {
        &self.bits
    }

    /// The map grown by `voxels` in every direction (each occupied voxel marks its 26-neighbourhood,
    /// `voxels` times).
    pub fn dilated(&self, voxels: usize) -> VoxelMap {
        let spec = self.spec();
        let mut cur = self.clone();
        let [nx, ny, nz] = spec.dims.map(usize::from);
        for _ in 0..voxels {
            let mut next = cur.clone();
            for v in cur.occupied() {
                let [i, j, k] = spec.coords(v);
                for dk in k.saturating_sub(1)..=(k + 1).min(nz - 1) {
                    for dj in j.saturating_sub(1)..=(j + 1).min(ny - 1) {
                        for di in i.saturating_sub(1)..=(i + 1).min(nx - 1) {
                            next.set(spec.index(di, dj, dk));
                        }
                    }
                }
            }
            cur = next;
        }
        cur
    }

    /// A map from raw words (for the codec); the caller guarantees the length.
    pub(crate) fn from_words(spec: GridSpec, bits: Vec<u64>) -> Self {
        VoxelMap {
            spec: spec.into(),
            bits,
        }
    }
}
