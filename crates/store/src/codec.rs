//! The stored form of a path's waypoints: a small versioned binary format, zstd-compressed.
//!
//! Layout before compression: magic `AADW`, format version (u8, = 1), joint count (u8), waypoint
//! count (u32 LE), then every value as f64 LE, waypoint by waypoint. Compression uses zstd with its
//! content checksum, so a damaged blob is detected when it is read.

use crate::error::{Result, invalid};

const MAGIC: &[u8; 4] = b"AADW";
const VERSION: u8 = 1;

/// Encodes waypoints (each of `joints` values). Validate before calling: see
/// [`crate::NewTrajectory::validate`].
pub fn encode_waypoints(waypoints: &[Vec<f64>], joints: usize) -> Vec<u8> {
    let mut raw = Vec::with_capacity(10 + waypoints.len() * joints * 8);
    raw.extend_from_slice(MAGIC);
    raw.push(VERSION);
    raw.push(joints as u8);
    raw.extend_from_slice(&(waypoints.len() as u32).to_le_bytes());
    for w in waypoints {
        for v in w {
            raw.extend_from_slice(&v.to_le_bytes());
        }
    }
    COMPRESSOR
        .with(|c| c.borrow_mut().compress(&raw))
        .unwrap_or_else(|e| panic!("zstd compression of an in-memory buffer failed: {e}"))
}

thread_local! {
    // One context per thread: creating one costs more than compressing a path.
    static COMPRESSOR: std::cell::RefCell<zstd::bulk::Compressor<'static>> =
        std::cell::RefCell::new({
            let mut c = zstd::bulk::Compressor::new(3)
                .unwrap_or_else(|e| panic!("zstd level 3 context: {e}"));
            c.include_checksum(true)
                .unwrap_or_else(|e| panic!("zstd checksum flag: {e}"));
            c
        });
}

/// Decodes what [`encode_waypoints`] wrote; `field` names the blob in errors.
pub fn decode_waypoints(blob: &[u8], field: &str) -> Result<Vec<Vec<f64>>> {
    let raw = zstd::stream::decode_all(blob)
        .map_err(|e| invalid(field, format!("not a waypoint blob: {e}")))?;
    if raw.len() < 10 || &raw[..4] != MAGIC {
        return Err(invalid(field, "not a waypoint blob (bad magic)"));
    }
    if raw[4] != VERSION {
        return Err(invalid(
            field,
            format!("unknown waypoint format version {}", raw[4]),
        ));
    }
    let joints = raw[5] as usize;
    let n = u32::from_le_bytes([raw[6], raw[7], raw[8], raw[9]]) as usize;
    if raw.len() != 10 + n * joints * 8 {
        return Err(invalid(field, "waypoint blob has the wrong length"));
    }
    Ok(raw[10..]
        .chunks_exact(8 * joints.max(1))
        .take(n)
        .map(|w| {
            w.chunks_exact(8)
                .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
                .collect()
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn waypoints_round_trip_bit_exactly_and_damage_is_detected() {
        let w = vec![vec![0.1, -2.5, 3.0], vec![f64::MIN_POSITIVE, 1e-300, -0.0]];
        let blob = encode_waypoints(&w, 3);
        let back = decode_waypoints(&blob, "w").unwrap();
        assert_eq!(
            back.iter()
                .flatten()
                .map(|v| v.to_bits())
                .collect::<Vec<_>>(),
            w.iter().flatten().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        // A flipped bit is either detected or harmless (zstd ignores its frame header's unused
        // bit): it never yields different values.
        for i in 0..blob.len() {
            for bit in 0..8 {
                let mut bad = blob.clone();
                bad[i] ^= 1 << bit;
                if let Ok(v) = decode_waypoints(&bad, "w") {
                    assert_eq!(
                        v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>(),
                        w.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>(),
                        "flip of bit {bit} of byte {i} changed the values"
                    );
                }
            }
        }
        assert!(decode_waypoints(&blob[..blob.len() - 1], "w").is_err());
    }
}
