//! How the store fails, and which failures mean "the storage is down"
//! (a 503 with a cause) rather than "this write was refused".

#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("database: {0}")]
    Db(#[from] sqlx::Error),
    #[error("migration: {0}")]
    Migrate(#[from] sqlx::migrate::MigrateError),
    #[error("stored data could not be decoded: {0}")]
    Decode(String),
    #[error("data could not be encoded for storage: {0}")]
    Encode(String),
    /// The storage itself fails (disk full, read-only, I/O error): nothing
    /// wrong with the request, try again later.
    #[error("storage unavailable: {cause}")]
    Unavailable { cause: String },
    /// A write was refused for another reason (rolled back).
    #[error("write failed: {0}")]
    Write(String),
    /// An insert collided with a unique key (an idempotency key in use).
    #[error("conflicting write: {0}")]
    Conflict(String),
    /// A fenced write of a run whose lease no longer holds (another node
    /// took the job over, or it ended): nothing was written.
    #[error("the lease of this run was lost: the job belongs to another run now")]
    LeaseLost,
    /// Work the queue's bounds did not admit (nothing was written).
    #[error("not admitted: {0}")]
    Refused(super::Refusal),
    #[error("the store's writer has stopped")]
    WriterGone,
    #[error("unsupported database URL {0:?}: expected a file path, sqlite:PATH or postgres://…")]
    BadUrl(String),
}

impl StoreError {
    /// Why the storage is unavailable, if that is what this error says.
    pub fn unavailable_cause(&self) -> Option<String> {
        match self {
            StoreError::Unavailable { cause } => Some(cause.clone()),
            StoreError::Db(e) => storage_cause(e),
            _ => None,
        }
    }
}

/// The cause, if `e` says the storage (not the statement) failed. SQLite's
/// primary result codes: 8 READONLY, 10 IOERR (a write past a file-size
/// limit is IOERR_WRITE), 13 FULL, 14 CANTOPEN. PostgreSQL's SQLSTATE
/// classes 08 (connection), 53 (insufficient resources), 57P (shutdown)
/// and 58 (system error).
pub(crate) fn storage_cause(e: &sqlx::Error) -> Option<String> {
    match e {
        sqlx::Error::Database(db) => {
            let code = db.code()?;
            let cause = if let Ok(n) = code.parse::<i64>() {
                match n & 0xff {
                    8 => "the database is read-only",
                    10 => "disk I/O error (disk full or failing)",
                    13 => "disk full",
                    14 => "the database file cannot be opened",
                    _ => return None,
                }
            } else if code.starts_with("08") || code.starts_with("57P") {
                "the database connection was lost"
            } else if code.starts_with("53") || code.starts_with("58") {
                "the database server is out of resources"
            } else {
                return None;
            };
            Some(format!("{cause} ({})", db.message()))
        }
        sqlx::Error::Io(e) => Some(format!("I/O error: {e}")),
        sqlx::Error::PoolTimedOut => Some("the database did not answer in time".into()),
        sqlx::Error::PoolClosed => Some("the database pool is closed".into()),
        sqlx::Error::Protocol(m) => Some(format!("database protocol error: {m}")),
        _ => None,
    }
}

/// How a write failed, as the writer reports it to whoever waits for it.
#[derive(Debug, Clone)]
pub(crate) enum WriteFailure {
    Unavailable(String),
    Conflict(String),
    Other(String),
    /// A fenced operation whose lease did not hold (nothing written).
    LeaseLost,
    /// An insert the queue's bounds did not admit (nothing written).
    Refused(super::Refusal),
}

impl WriteFailure {
    pub(crate) fn of(e: &sqlx::Error) -> WriteFailure {
        if let Some(cause) = storage_cause(e) {
            return WriteFailure::Unavailable(cause);
        }
        match e {
            sqlx::Error::Database(db) if db.is_unique_violation() => {
                WriteFailure::Conflict(db.message().to_string())
            }
            _ => WriteFailure::Other(e.to_string()),
        }
    }
}

impl From<WriteFailure> for StoreError {
    fn from(f: WriteFailure) -> StoreError {
        match f {
            WriteFailure::Unavailable(cause) => StoreError::Unavailable { cause },
            WriteFailure::Conflict(msg) => StoreError::Conflict(msg),
            WriteFailure::Other(msg) => StoreError::Write(msg),
            WriteFailure::LeaseLost => StoreError::LeaseLost,
            WriteFailure::Refused(r) => StoreError::Refused(r),
        }
    }
}
