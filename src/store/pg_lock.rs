//! One server per PostgreSQL database, as per SQLite file ([`super::lock`]):
//! a session advisory lock held on a connection of its own for the life of
//! the process. Until leases and claiming by `SKIP LOCKED` let several nodes
//! share a database (docs/scale.md), two servers on one database would each
//! re-queue the other's running jobs at start-up and solve them twice.
//! PostgreSQL drops the lock with the connection, so a node killed with
//! SIGKILL leaves no stale lock.

use std::str::FromStr;

use sqlx::postgres::{PgConnectOptions, PgConnection};
use sqlx::{ConnectOptions, Connection};

use super::StoreError;

/// The advisory lock key ("edlopt" in ASCII).
const KEY: i64 = 0x6564_6c6f_7074;

/// How long a start waits for the lock before refusing.
const EXITING_HOLDER_WAIT: std::time::Duration = std::time::Duration::from_secs(3);

/// Why the lock could not be taken.
#[derive(Debug, thiserror::Error)]
pub enum PgLockError {
    #[error(
        "database {db} is in use by another edlopt serve (pid {pid}; PostgreSQL advisory lock): \
         one server per database"
    )]
    InUse { db: String, pid: String },
    #[error("cannot take the server lock of {db}: {source}")]
    Db {
        db: String,
        #[source]
        source: StoreError,
    },
}

/// The held lock; released when dropped or when the process ends.
pub struct PgServerLock {
    _conn: PgConnection,
}

impl PgServerLock {
    /// Take the lock of the database `url` without waiting. `shown` names
    /// it in messages (without a password).
    pub async fn acquire(url: &str, shown: &str) -> Result<PgServerLock, PgLockError> {
        let db_err = |e: sqlx::Error| PgLockError::Db {
            db: shown.to_string(),
            source: e.into(),
        };
        // The application name carries the pid, for the message a second
        // server prints.
        let opts = PgConnectOptions::from_str(url)
            .map_err(db_err)?
            .application_name(&format!("edlopt serve pid {}", std::process::id()));
        let mut conn = opts.connect().await.map_err(db_err)?;
        // A holder that just died (SIGKILL) still holds the lock until its
        // backend has noticed the closed connection: try for a few seconds
        // before refusing.
        let deadline = std::time::Instant::now() + EXITING_HOLDER_WAIT;
        let pid = loop {
            let got: bool = sqlx::query_scalar("SELECT pg_try_advisory_lock($1)")
                .bind(KEY)
                .fetch_one(&mut conn)
                .await
                .map_err(db_err)?;
            if got {
                return Ok(PgServerLock { _conn: conn });
            }
            let holder: Option<String> = sqlx::query_scalar(
                "SELECT a.application_name FROM pg_locks l JOIN pg_stat_activity a ON a.pid = l.pid
                 WHERE l.locktype = 'advisory' AND l.granted AND l.database = (
                         SELECT oid FROM pg_database WHERE datname = current_database())
                   AND ((l.classid::bigint << 32) | l.objid::bigint) = $1
                 LIMIT 1",
            )
            .bind(KEY)
            .fetch_optional(&mut conn)
            .await
            .map_err(db_err)?;
            if std::time::Instant::now() >= deadline {
                break holder
                    .as_deref()
                    .and_then(|a| a.strip_prefix("edlopt serve pid "))
                    .unwrap_or("unknown")
                    .to_string();
            }
            tokio::time::sleep(std::time::Duration::from_millis(100)).await;
        };
        conn.close().await.ok();
        Err(PgLockError::InUse {
            db: shown.to_string(),
            pid,
        })
    }
}
