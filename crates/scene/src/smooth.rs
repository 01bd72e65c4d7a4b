//! Smoothing (the paper's Eq. 1) and similarity (Eq. 5).
//!
//! `M'(X) = Σ_{x ∈ {−1,0,1}³} H(x) · M(X − x)`, with the 3 × 3 × 3 mask
//! `H(x) = exp(−|x|² / (2σ²))` (σ in voxels): its maximum, `H(0) = 1`, is at the centre, so a
//! lone occupied voxel keeps the value 1 and its 26 neighbours get `e^{−1/(2σ²)}`,
//! `e^{−2/(2σ²)}` or `e^{−3/(2σ²)}`. The paper does not normalise H; neither do we.
//!
//! **Borders:** voxels outside the grid count as empty (zero padding), and `M'` has the grid's
//! shape, so an obstacle at the border spreads only inwards.
//!
//! **Similarity:** `S = Σ_X M'(X) · D(X)` between a smoothed current map `M'` and a stored binary
//! map `D`. Because `D` is binary, `S` is the sum of `M'` over the occupied voxels of `D`. A stored
//! map is kept as runs of consecutive linear indices ([`SparseMap`]; objects are compact, so a run
//! covers several voxels) and `M'` carries prefix sums, so each run costs two lookups.
//!
//! **Weakness (kept faithfully):** `S` is not normalised. A stored map with more occupied voxels
//! collects more terms, so a cluttered map can outscore an exact match of a sparse scene. The
//! retrieval engine decides how to rank better; [`similarity`] is Eq. 5 exactly.
//!
//! # Performance
//! Smoothing is separable (`H` is a product of three 1-D Gaussians), so it runs as three 1-D
//! passes of 3 taps. Scoring many stored maps should go through a [`MapArena`], which keeps all
//! their runs in one contiguous buffer. See `docs/PERFORMANCE.md`.

use crate::error::{Result, SceneError};
use crate::grid::{GridSpec, VoxelMap};

/// The 3 × 3 × 3 Gaussian mask.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kernel {
    sigma: f64,
    /// The 1-D factor: `[e^{−1/(2σ²)}, 1, e^{−1/(2σ²)}]`.
    taps: [f32; 3],
}

impl Kernel {
    /// A mask with standard deviation `sigma` voxels (positive, finite).
    pub fn new(sigma: f64) -> Result<Self> {
        if !(sigma.is_finite() && sigma > 0.0) {
            return Err(SceneError::NonFinite {
                field: "sigma".into(),
                value: sigma,
            });
        }
        let side = (-1.0 / (2.0 * sigma * sigma)).exp() as f32;
        Ok(Kernel {
            sigma,
            taps: [side, 1.0, side],
        })
    }

    /// σ in voxels.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// `H(x, y, z)` for offsets in −1..=1.
    pub fn weight(&self, x: i32, y: i32, z: i32) -> f32 {
        let t = |v: i32| self.taps[(v + 1) as usize];
        t(x) * t(y) * t(z)
    }
}

/// A smoothed map `M'`: one `f32` per voxel, and their prefix sums in `f64`.
#[derive(Clone, Debug, PartialEq)]
pub struct SmoothedMap {
    spec: GridSpec,
    values: Vec<f32>,
    /// `prefix[i] = Σ_{t < i} values[t]`, `len + 1` entries, computed on first use by
    /// [`similarity`] (Eq. 1 itself does not need it).
    prefix: std::sync::OnceLock<Vec<f64>>,
}

impl SmoothedMap {
    /// The grid.
    pub fn spec(&self) -> GridSpec {
        self.spec
    }

    /// `M'` at linear index `i`.
    #[inline]
    pub fn value(&self, i: usize) -> f32 {
        self.values[i]
    }

    /// All values, by linear index.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// Prefix sums of the values in `f64` (computed once).
    fn prefix(&self) -> &[f64] {
        self.prefix.get_or_init(|| {
            let mut prefix = Vec::with_capacity(self.values.len() + 1);
            let mut acc = 0.0f64;
            prefix.push(0.0);
            for v in &self.values {
                acc += *v as f64;
                prefix.push(acc);
            }
            prefix
        })
    }
}

/// Smooths `map` with `kernel` (Eq. 1, zero padding at the borders).
pub fn smooth(map: &VoxelMap, kernel: &Kernel) -> SmoothedMap {
    let spec = map.spec();
    let [nx, ny, nz] = spec.dims.map(|d| d as usize);
    let mut a = vec![0f32; spec.len()];
    for i in map.occupied() {
        a[i] = 1.0;
    }
    let mut b = vec![0f32; spec.len()];
    let [side, centre, _] = kernel.taps;
    // Along x: each row of nx contiguous samples; the missing neighbour at each end is empty.
    for (src, dst) in a.chunks_exact(nx).zip(b.chunks_exact_mut(nx)) {
        if nx == 1 {
            dst[0] = centre * src[0];
            continue;
        }
        dst[0] = centre * src[0] + side * src[1];
        for t in 1..nx - 1 {
            dst[t] = centre * src[t] + side * (src[t - 1] + src[t + 1]);
        }
        dst[nx - 1] = centre * src[nx - 1] + side * src[nx - 2];
    }
    // Along y and z: whole rows (y) or layers (z) at once, which vectorises.
    fn blocks(
        src: &[f32],
        dst: &mut [f32],
        block: usize,
        count: usize,
        group: usize,
        side: f32,
        centre: f32,
    ) {
        // `group` independent sequences of `count` blocks of `block` contiguous samples.
        for g in 0..group {
            let base = g * block * count;
            for c in 0..count {
                let at = base + c * block;
                let (d, s) = (&mut dst[at..at + block], &src[at..at + block]);
                for (x, y) in d.iter_mut().zip(s) {
                    *x = centre * y;
                }
                if c > 0 {
                    for (x, y) in d.iter_mut().zip(&src[at - block..at]) {
                        *x += side * y;
                    }
                }
                if c + 1 < count {
                    for (x, y) in d.iter_mut().zip(&src[at + block..at + 2 * block]) {
                        *x += side * y;
                    }
                }
            }
        }
    }
    blocks(&b, &mut a, nx, ny, nz, side, centre);
    blocks(&a, &mut b, nx * ny, nz, 1, side, centre);
    SmoothedMap {
        spec,
        values: b,
        prefix: std::sync::OnceLock::new(),
    }
}

/// A binary map as runs `[start, end)` of consecutive occupied linear indices (the form stored
/// maps take in memory).
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct SparseMap {
    /// Runs, ascending and disjoint.
    pub runs: Vec<[u16; 2]>,
}

impl SparseMap {
    /// Number of occupied voxels.
    pub fn count(&self) -> usize {
        self.runs.iter().map(|r| (r[1] - r[0]) as usize).sum()
    }
}

impl From<&VoxelMap> for SparseMap {
    fn from(m: &VoxelMap) -> Self {
        SparseMap { runs: runs_of(m) }
    }
}

fn runs_of(m: &VoxelMap) -> Vec<[u16; 2]> {
    let mut runs: Vec<[u16; 2]> = Vec::new();
    for i in m.occupied() {
        let i = i as u16;
        match runs.last_mut() {
            Some(r) if r[1] == i => r[1] = i + 1,
            _ => runs.push([i, i + 1]),
        }
    }
    runs
}

/// Eq. 5: `S = Σ M'(X)·D(X)` over the occupied voxels of `d`.
#[inline]
pub fn similarity(current: &SmoothedMap, d: &SparseMap) -> f64 {
    score_runs(current, &d.runs)
}

#[inline]
fn score_runs(current: &SmoothedMap, runs: &[[u16; 2]]) -> f64 {
    let p = current.prefix();
    runs.iter()
        .map(|r| p[r[1] as usize] - p[r[0] as usize])
        .sum()
}

/// Many stored maps in one contiguous buffer, for scoring a current map against all of them.
#[derive(Clone, Debug, Default)]
pub struct MapArena {
    runs: Vec<[u16; 2]>,
    /// Map `m` owns `runs[offsets[m]..offsets[m + 1]]`.
    offsets: Vec<u32>,
}

impl MapArena {
    /// Bytes the arena's contents occupy (runs and offsets, not spare capacity).
    pub fn content_bytes(&self) -> usize {
        self.runs.len() * std::mem::size_of::<[u16; 2]>() + self.offsets.len() * 4
    }

    /// An empty arena.
    pub fn new() -> Self {
        MapArena {
            runs: Vec::new(),
            offsets: vec![0],
        }
    }

    /// Appends a map; returns its position.
    pub fn push(&mut self, m: &VoxelMap) -> usize {
        if self.offsets.is_empty() {
            self.offsets.push(0);
        }
        self.runs.extend(runs_of(m));
        self.offsets.push(self.runs.len() as u32);
        self.offsets.len() - 2
    }

    /// Number of maps.
    pub fn len(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// Whether the arena holds no map.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Eq. 5 of map `m` against `current`.
    #[inline]
    pub fn similarity(&self, current: &SmoothedMap, m: usize) -> f64 {
        score_runs(
            current,
            &self.runs[self.offsets[m] as usize..self.offsets[m + 1] as usize],
        )
    }

    /// Eq. 5 of every map, in order.
    pub fn scores<'a>(&'a self, current: &'a SmoothedMap) -> impl Iterator<Item = f64> + 'a {
        self.offsets
            .windows(2)
            .map(move |w| score_runs(current, &self.runs[w[0] as usize..w[1] as usize]))
    }
}

/// Eq. 5 evaluated densely over every voxel (the reference the sparse form is tested against).
pub fn similarity_dense(current: &SmoothedMap, d: &VoxelMap) -> f64 {
    (0..current.spec.len())
        .map(|i| current.values[i] as f64 * if d.get(i) { 1.0 } else { 0.0 })
        .sum()
}
