//! Schema migrations: the numbered SQL files of the top-level `migrations/` directory, compiled
//! in, applied in order, tracked with `PRAGMA user_version`.

use rusqlite::{Connection, TransactionBehavior};

use crate::error::{Result, StoreError};

/// Every migration, in order: (number, file name, SQL). Never edit an entry; append.
pub const MIGRATIONS: &[(u32, &str, &str)] = &[
    (
        1,
        "0001_initial.sql",
        include_str!("../../../migrations/0001_initial.sql"),
    ),
    (
        2,
        "0002_uploads.sql",
        include_str!("../../../migrations/0002_uploads.sql"),
    ),
];

/// The schema version this build writes.
pub fn latest() -> u32 {
    MIGRATIONS.last().map_or(0, |m| m.0)
}

/// Applies every migration above the database's `user_version`, each in its own transaction.
pub fn apply(conn: &mut Connection) -> Result<()> {
    apply_up_to(conn, latest())
}

/// Applies migrations up to `target` (tests build databases of every earlier version with it).
///
/// Each step reads `user_version` and applies the next migration inside one `IMMEDIATE`
/// transaction, so processes opening a fresh file at the same moment (a server and a generator
/// started together) serialise on SQLite's write lock instead of both creating the tables.
pub fn apply_up_to(conn: &mut Connection, target: u32) -> Result<()> {
    loop {
        let tx = conn.transaction_with_behavior(TransactionBehavior::Immediate)?;
        let current: u32 = tx.query_row("PRAGMA user_version", [], |r| r.get(0))?;
        if current > latest() {
            return Err(StoreError::NewerSchema {
                found: current,
                known: latest(),
            });
        }
        let Some((n, _name, sql)) = MIGRATIONS
            .iter()
            .find(|(n, _, _)| *n > current && *n <= target)
        else {
            return Ok(()); // Nothing to do: the read-only transaction just ends.
        };
        tx.execute_batch(sql)?;
        tx.pragma_update(None, "user_version", n)?;
        tx.commit()?;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn migrations_are_numbered_consecutively_from_one() {
        for (i, (n, name, _)) in MIGRATIONS.iter().enumerate() {
            assert_eq!(*n as usize, i + 1);
            assert!(name.starts_with(&format!("{n:04}_")), "{name}");
        }
    }
}
