//! The stored form of a path's waypoints: a small versioned binary format with a checksum.
//!
//! Layout: magic `AADW`, format version (u8, = 1), joint count (u8), waypoint count (u32 LE),
//! every value as f64 LE (waypoint by waypoint), then a CRC-32 (IEEE, LE) of everything before it.
//!
//! Not compressed: measured on 1,687 paths from `aad-ingest generate`, zstd made the blob no
//! smaller (304 bytes on average against about 301 raw: joint values in f64 do not compress) and
//! cost a compression context per thread and time on every insert and load.

use crate::error::{Result, invalid};

const MAGIC: &[u8; 4] = b"AADW";
const VERSION: u8 = 1;
const HEADER: usize = 10;

/// Encodes waypoints (each of `joints` values). Validate before calling: see
/// [`crate::TrajectoryRecord::validate`].
pub fn encode_waypoints(waypoints: &[Vec<f64>], joints: usize) -> Vec<u8> {
    let mut raw = Vec::with_capacity(HEADER + waypoints.len() * joints * 8 + 4);
    raw.extend_from_slice(MAGIC);
    raw.push(VERSION);
    raw.push(joints as u8);
    raw.extend_from_slice(&(waypoints.len() as u32).to_le_bytes());
    for w in waypoints {
        for v in w {
            raw.extend_from_slice(&v.to_le_bytes());
        }
    }
    let crc = scene::codec::crc32(&raw);
    raw.extend_from_slice(&crc.to_le_bytes());
    raw
}

/// Decodes what [`encode_waypoints`] wrote; `field` names the blob in errors.
pub fn decode_waypoints(blob: &[u8], field: &str) -> Result<Vec<Vec<f64>>> {
    if blob.len() < HEADER + 4 || &blob[..4] != MAGIC {
        return Err(invalid(
            field,
            "not a waypoint blob (bad magic or truncated)",
        ));
    }
    let (body, tail) = blob.split_at(blob.len() - 4);
    if scene::codec::crc32(body).to_le_bytes() != tail {
        return Err(invalid(
            field,
            "waypoint blob checksum mismatch (corrupt or truncated)",
        ));
    }
    if body[4] != VERSION {
        return Err(invalid(
            field,
            format!("unknown waypoint format version {}", body[4]),
        ));
    }
    let joints = body[5] as usize;
    let n = u32::from_le_bytes([body[6], body[7], body[8], body[9]]) as usize;
    if joints == 0 || body.len() != HEADER + n * joints * 8 {
        return Err(invalid(field, "waypoint blob has the wrong length"));
    }
    Ok(body[HEADER..]
        .chunks_exact(8 * joints)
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
        // Every single flipped bit and every truncation is detected.
        for i in 0..blob.len() {
            for bit in 0..8 {
                let mut bad = blob.clone();
                bad[i] ^= 1 << bit;
                assert!(
                    decode_waypoints(&bad, "w").is_err(),
                    "bit {bit} of byte {i}"
                );
            }
            assert!(
                decode_waypoints(&blob[..i], "w").is_err(),
                "truncated to {i}"
            );
        }
    }
}
