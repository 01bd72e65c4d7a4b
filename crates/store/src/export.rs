//! Export and import: a whole database as one portable file (so a fleet can ship a dataset),
//! independent of SQLite versions and of sequence numbers.
//!
//! Format: zstd-compressed (with content checksum) JSON lines. Line 1 is a header
//! `{"format": "aad-action-data", "version": 1, "entries": N}`; then N lines, one [`NewEntry`]
//! each. Import validates every entry, checks the count (a truncated file is rejected), and
//! inserts in batches; entries already present (same content hash) are not stored twice.

use std::io::{BufRead, BufReader, Write};
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Result, StoreError};
use crate::store::Store;
use crate::types::{NewEntry, StoredEntry};

const FORMAT: &str = "aad-action-data";
const VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
struct Header {
    format: String,
    version: u32,
    entries: u64,
}

/// What an import did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct ImportReport {
    /// Entries in the file.
    pub read: u64,
    /// Newly stored.
    pub stored: u64,
    /// Already present.
    pub duplicates: u64,
}

fn file_err(path: &Path, e: impl std::fmt::Display) -> StoreError {
    StoreError::File {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// The entry as it is exported: its content and source, without sequence number or time.
pub fn to_new_entry(e: &StoredEntry) -> NewEntry {
    NewEntry {
        tile: e.tile,
        map: e.map.clone(),
        source: e.source.clone(),
        scene: e.scene.clone(),
        trajectories: e.trajectories.clone(),
    }
}

/// Writes every entry of `store` to a new file `to`. Returns the number of entries.
pub fn export(store: &Store, to: &Path) -> Result<u64> {
    if to.exists() {
        return Err(file_err(to, "already exists"));
    }
    let entries = store.load_all_with_scenes()?;
    let tmp = to.with_extension("partial");
    let file = std::fs::File::create(&tmp).map_err(|e| file_err(&tmp, e))?;
    let mut z = zstd::Encoder::new(file, 3).map_err(|e| file_err(&tmp, e))?;
    z.include_checksum(true).map_err(|e| file_err(&tmp, e))?;
    let header = Header {
        format: FORMAT.into(),
        version: VERSION,
        entries: entries.len() as u64,
    };
    let mut line = serde_json::to_string(&header).expect("header serializes");
    line.push('\n');
    z.write_all(line.as_bytes())
        .map_err(|e| file_err(&tmp, e))?;
    for e in &entries {
        let mut line = serde_json::to_string(&to_new_entry(e)).expect("entries serialize");
        line.push('\n');
        z.write_all(line.as_bytes())
            .map_err(|e| file_err(&tmp, e))?;
    }
    let file = z.finish().map_err(|e| file_err(&tmp, e))?;
    file.sync_all().map_err(|e| file_err(&tmp, e))?;
    std::fs::rename(&tmp, to).map_err(|e| file_err(to, e))?;
    Ok(entries.len() as u64)
}

/// Reads a file written by [`export`] into `store`. The whole file is read and validated before
/// anything is written; then it is stored in one transaction.
pub fn import(store: &mut Store, from: &Path) -> Result<ImportReport> {
    let file = std::fs::File::open(from).map_err(|e| file_err(from, e))?;
    let z = zstd::Decoder::new(file).map_err(|e| file_err(from, e))?;
    let mut lines = BufReader::new(z).lines();
    let first = lines
        .next()
        .ok_or_else(|| file_err(from, "empty file"))?
        .map_err(|e| file_err(from, e))?;
    let header: Header =
        serde_json::from_str(&first).map_err(|e| file_err(from, format!("bad header: {e}")))?;
    if header.format != FORMAT || header.version != VERSION {
        return Err(file_err(
            from,
            format!(
                "not an {FORMAT} v{VERSION} file ({} v{})",
                header.format, header.version
            ),
        ));
    }
    let mut entries = Vec::new();
    for (i, line) in lines.enumerate() {
        let line = line.map_err(|e| file_err(from, e))?;
        let e: NewEntry = serde_json::from_str(&line)
            .map_err(|err| file_err(from, format!("entry {i}: {err}")))?;
        entries.push(e);
    }
    if entries.len() as u64 != header.entries {
        return Err(file_err(
            from,
            format!(
                "header says {} entries, file has {}",
                header.entries,
                entries.len()
            ),
        ));
    }
    let inserted = store.insert_batch(&entries)?;
    let duplicates = inserted.iter().filter(|i| i.duplicate).count() as u64;
    Ok(ImportReport {
        read: entries.len() as u64,
        stored: entries.len() as u64 - duplicates,
        duplicates,
    })
}
