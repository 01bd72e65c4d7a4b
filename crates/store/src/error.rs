//! The error type of the store. Messages are lowercase and name the offending field.

/// Everything that can go wrong in the store.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    /// SQLite failed (I/O, a busy database past the timeout, a constraint).
    #[error("sqlite: {0}")]
    Sqlite(#[from] rusqlite::Error),
    /// A value to be written breaks a rule; nothing was written.
    #[error("{field}: {message}")]
    Invalid {
        /// The field, e.g. `entries[3].trajectories[0].waypoints[2]`.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The database was written by a newer version of this software.
    #[error("database schema version {found} is newer than this build knows ({known})")]
    NewerSchema {
        /// `PRAGMA user_version` of the file.
        found: u32,
        /// The newest migration compiled in.
        known: u32,
    },
    /// `PRAGMA quick_check` or `integrity_check` did not say "ok".
    #[error("database is damaged: {0}")]
    Damaged(String),
    /// A stored value could not be decoded (a bug or tampering).
    #[error("stored {what} of entry {entry} is unreadable: {message}")]
    Unreadable {
        /// Which column.
        what: &'static str,
        /// The entry.
        entry: i64,
        /// The cause.
        message: String,
    },
    /// Reading or writing an export file failed.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: String,
        /// The cause.
        message: String,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = StoreError> = std::result::Result<T, E>;

pub(crate) fn invalid(field: impl Into<String>, message: impl Into<String>) -> StoreError {
    StoreError::Invalid {
        field: field.into(),
        message: message.into(),
    }
}
