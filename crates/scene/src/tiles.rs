//! Tiles and classes (paper V-B): the table plane divided into equal square tiles; an entry's
//! class is the tile of its goal hand position.

use serde::{Deserialize, Serialize};

use crate::error::{Result, SceneError};

/// A tile, by column (`x`) and row (`y`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct TileId {
    /// Index along x.
    pub ix: u16,
    /// Index along y.
    pub iy: u16,
}

/// The tiling of a rectangle of the table plane (map frame x–y).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tiling {
    /// Minimum corner `[x, y]` of the tiled rectangle, metres.
    pub origin: [f64; 2],
    /// Size `[x, y]` of the tiled rectangle, metres.
    pub extent: [f64; 2],
    /// Side of one square tile, metres.
    pub tile: f64,
}

impl Tiling {
    /// A validated tiling.
    pub fn new(origin: [f64; 2], extent: [f64; 2], tile: f64) -> Result<Self> {
        for (f, v) in [
            ("origin[0]", origin[0]),
            ("origin[1]", origin[1]),
            ("extent[0]", extent[0]),
            ("extent[1]", extent[1]),
            ("tile", tile),
        ] {
            if !v.is_finite() {
                return Err(SceneError::NonFinite {
                    field: f.into(),
                    value: v,
                });
            }
        }
        if !(tile > 0.0 && extent[0] > 0.0 && extent[1] > 0.0) {
            return Err(SceneError::Grid(format!(
                "tiling needs positive extent and tile size, got {extent:?} and {tile}"
            )));
        }
        let t = Tiling {
            origin,
            extent,
            tile,
        };
        if t.counts().iter().any(|&c| c > u16::MAX as usize) {
            return Err(SceneError::Grid("too many tiles".into()));
        }
        Ok(t)
    }

    /// Number of tiles along x and y (the last row/column may be partial).
    pub fn counts(&self) -> [usize; 2] {
        // A hair of tolerance so that 1.08 / 0.09 counts 12 tiles, not 13.
        let n = |e: f64| ((e / self.tile) - 1e-9).ceil().max(1.0) as usize;
        [n(self.extent[0]), n(self.extent[1])]
    }

    /// The tile containing `p = [x, y]` (half-open tiles), or `None` off the tiled rectangle.
    pub fn tile_of(&self, p: [f64; 2]) -> Option<TileId> {
        let c = self.counts();
        let mut id = [0u16; 2];
        for a in 0..2 {
            let rel = p[a] - self.origin[a];
            if !(rel >= 0.0 && rel < self.extent[a]) {
                return None;
            }
            id[a] = ((rel / self.tile).floor() as usize).min(c[a] - 1) as u16;
        }
        Some(TileId {
            ix: id[0],
            iy: id[1],
        })
    }

    /// Centre of a tile (of the full square, even for a partial border tile).
    pub fn centre(&self, t: TileId) -> [f64; 2] {
        [
            self.origin[0] + (t.ix as f64 + 0.5) * self.tile,
            self.origin[1] + (t.iy as f64 + 0.5) * self.tile,
        ]
    }

    /// The tile of `p` and the distance from `p` to that tile's centre.
    pub fn classify(&self, p: [f64; 2]) -> Option<(TileId, f64)> {
        let t = self.tile_of(p)?;
        let c = self.centre(t);
        Some((t, ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)).sqrt()))
    }

    /// A dense class number for a tile (row-major).
    pub fn class(&self, t: TileId) -> u32 {
        t.iy as u32 * self.counts()[0] as u32 + t.ix as u32
    }
}
