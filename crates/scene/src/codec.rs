//! Compact storage of a binary map: a versioned header, then the bit-packed voxels compressed with
//! zstd (with zstd's content checksum).
//!
//! Layout (little-endian), version 1:
//!
//! | bytes | field |
//! | --- | --- |
//! | 4 | magic `AADV` |
//! | 1 | version = 1 |
//! | 1 | flags = 0 (reserved) |
//! | 6 | dims `nx, ny, nz` (`u16` each) |
//! | 8 | voxel size, metres (`f64`) |
//! | 24 | origin `x, y, z`, metres (`f64` each) |
//! | 4 | length of the compressed payload (`u32`) |
//! | … | zstd frame of `⌈n/8⌉` bytes: voxel `i` is bit `i % 8` of byte `i / 8` |
//! | 4 | CRC-32 (IEEE) of every byte before it |
//!
//! Decoding checks the CRC first (any flipped bit anywhere is caught), then every field, and rejects a wrong magic or version, an invalid grid, a length that
//! does not match, a payload that fails zstd's checksum or decompresses to the wrong size, and set
//! bits beyond the last voxel.

use crate::error::{Result, SceneError};
use crate::grid::{GridSpec, VoxelMap};

const MAGIC: &[u8; 4] = b"AADV";
const VERSION: u8 = 1;
const HEADER: usize = 4 + 1 + 1 + 6 + 8 + 24 + 4;
/// zstd level: maps are tiny; level 19 costs little and saves bytes that are stored many times.
const LEVEL: i32 = 19;

/// Encodes a map.
pub fn encode(map: &VoxelMap) -> Vec<u8> {
    let spec = map.spec();
    let n = spec.len();
    let mut packed: Vec<u8> = map.words().iter().flat_map(|w| w.to_le_bytes()).collect();
    packed.truncate(n.div_ceil(8));
    let payload = compress(&packed);
    let mut out = Vec::with_capacity(HEADER + payload.len() + 4);
    out.extend_from_slice(MAGIC);
    out.push(VERSION);
    out.push(0);
    for d in spec.dims {
        out.extend_from_slice(&d.to_le_bytes());
    }
    out.extend_from_slice(&spec.voxel.to_le_bytes());
    for o in spec.origin {
        out.extend_from_slice(&o.to_le_bytes());
    }
    out.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as the map format uses it (also used by
/// the store's waypoint format).
pub fn crc32(bytes: &[u8]) -> u32 {
    const TABLE: [u32; 256] = {
        let mut t = [0u32; 256];
        let mut i = 0;
        while i < 256 {
            let mut c = i as u32;
            let mut k = 0;
            while k < 8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
                k += 1;
            }
            t[i] = c;
            i += 1;
        }
        t
    };
    !bytes.iter().fold(!0u32, |c, &b| {
        TABLE[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8)
    })
}

thread_local! {
    // One compression and one decompression context per thread: creating a level-19 context
    // allocates and clears megabytes, far more work than compressing a 684-byte map.
    static COMPRESSOR: std::cell::RefCell<zstd::bulk::Compressor<'static>> =
        std::cell::RefCell::new({
            let mut c = zstd::bulk::Compressor::new(LEVEL)
                .unwrap_or_else(|e| panic!("zstd level {LEVEL} context: {e}"));
            c.include_checksum(true)
                .unwrap_or_else(|e| panic!("zstd checksum flag: {e}"));
            c
        });
    static DECOMPRESSOR: std::cell::RefCell<zstd::bulk::Decompressor<'static>> =
        std::cell::RefCell::new(
            zstd::bulk::Decompressor::new()
                .unwrap_or_else(|e| panic!("zstd decompression context: {e}")),
        );
}

fn compress(bytes: &[u8]) -> Vec<u8> {
    // Compressing into a Vec cannot fail for I/O reasons; only a zstd internal error could.
    COMPRESSOR
        .with(|c| c.borrow_mut().compress(bytes))
        .unwrap_or_else(|e| panic!("zstd compression of an in-memory buffer failed: {e}"))
}

/// Decompresses a payload that must hold exactly `expected` bytes.
fn decompress(payload: &[u8], expected: usize) -> std::io::Result<Vec<u8>> {
    // One byte of slack: a payload that decompresses to more than `expected` is then reported
    // with its size instead of as a generic overflow.
    DECOMPRESSOR.with(|d| d.borrow_mut().decompress(payload, expected + 1))
}

fn check_magic_and_version(blob: &[u8]) -> Result<()> {
    if &blob[0..4] != MAGIC {
        return Err(SceneError::Codec("wrong magic (not a voxel map)".into()));
    }
    if blob[4] != VERSION {
        return Err(SceneError::Codec(format!(
            "unsupported version {} (this build reads {VERSION})",
            blob[4]
        )));
    }
    Ok(())
}

/// Decodes a map, validating everything (see the module docs).
pub fn decode(blob: &[u8]) -> Result<VoxelMap> {
    let bad = |m: String| SceneError::Codec(m);
    if blob.len() < HEADER + 4 {
        return Err(bad(format!(
            "truncated: {} bytes, the header alone is {}",
            blob.len(),
            HEADER + 4
        )));
    }
    let (body, tail) = blob.split_at(blob.len() - 4);
    if crc32(body).to_le_bytes() != tail {
        // Say what looks wrong when we can, the checksum otherwise.
        check_magic_and_version(blob)?;
        return Err(bad(
            "checksum mismatch (corrupt or truncated payload)".into()
        ));
    }
    let blob = body;
    check_magic_and_version(blob)?;
    if blob[5] != 0 {
        return Err(bad(format!("unknown flags {:#04x}", blob[5])));
    }
    let u16_at = |o: usize| u16::from_le_bytes([blob[o], blob[o + 1]]);
    let f64_at = |o: usize| {
        let mut b = [0u8; 8];
        b.copy_from_slice(&blob[o..o + 8]);
        f64::from_le_bytes(b)
    };
    let dims = [u16_at(6), u16_at(8), u16_at(10)];
    let voxel = f64_at(12);
    let origin = [f64_at(20), f64_at(28), f64_at(36)];
    let spec = GridSpec::new(dims, voxel, origin).map_err(|e| bad(format!("header: {e}")))?;
    let len = u32::from_le_bytes([blob[44], blob[45], blob[46], blob[47]]) as usize;
    if blob.len() - HEADER != len {
        return Err(bad(format!(
            "payload is {} bytes, the header says {len} (truncated or padded)",
            blob.len() - HEADER
        )));
    }
    let n = spec.len();
    let packed = decompress(&blob[HEADER..], n.div_ceil(8))
        .map_err(|e| bad(format!("payload does not decompress: {e}")))?;
    if packed.len() != n.div_ceil(8) {
        return Err(bad(format!(
            "payload holds {} bytes, {} voxels need {}",
            packed.len(),
            n,
            n.div_ceil(8)
        )));
    }
    let mut words = vec![0u64; n.div_ceil(64)];
    for (i, b) in packed.iter().enumerate() {
        words[i / 8] |= (*b as u64) << (8 * (i % 8));
    }
    if n % 64 != 0 {
        let last = words[n / 64];
        if last >> (n % 64) != 0 {
            return Err(bad("bits set beyond the last voxel".into()));
        }
    }
    Ok(VoxelMap::from_words(spec, words))
}

#[cfg(test)]
mod tests {
    #[test]
    fn crc32_matches_the_standard_check_value() {
        assert_eq!(super::crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(super::crc32(b""), 0);
    }
}
