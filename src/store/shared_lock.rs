//! A lock shared by every node of a PostgreSQL database: a session advisory
//! lock taken and released around one operation on a connection of its own.
//! The studies coordinator runs on every `serve` node (docs/scale.md); its
//! reconcile, submit and cancel read then write many rows and must not
//! interleave across nodes, as they do not within one (its local mutex).
//! On SQLite (one process) the operation simply runs.

use std::future::Future;
use std::sync::Arc;

use sqlx::postgres::PgConnection;
use tokio::sync::Mutex;

use super::db::Pool;
use super::{Store, StoreError};

/// The held connection, and whether it is known to hold no lock.
#[derive(Default)]
struct Slot {
    conn: Option<PgConnection>,
    /// False while an operation runs: if that operation was abandoned
    /// (its future dropped) the connection may still hold the lock, so it
    /// is closed (which releases it) instead of reused.
    clean: bool,
}

/// Handle on one advisory lock key. Cheap to clone.
#[derive(Clone)]
pub struct SharedLock {
    key: i64,
    slot: Arc<Mutex<Slot>>,
}

impl SharedLock {
    /// The lock of `key` (one key per kind of operation).
    pub fn new(key: i64) -> SharedLock {
        SharedLock {
            key,
            slot: Arc::new(Mutex::new(Slot::default())),
        }
    }

    /// Run `op` holding the lock on every node of `store`'s database.
    pub async fn run<T>(
        &self,
        store: &Store,
        op: impl Future<Output = Result<T, StoreError>>,
    ) -> Result<T, StoreError> {
        let Pool::Postgres(pool) = &store.pool else {
            return op.await;
        };
        let mut slot = self.slot.lock().await;
        if !slot.clean {
            slot.conn = None;
        }
        let mut conn = match slot.conn.take() {
            Some(c) => c,
            None => pool.acquire().await?.detach(),
        };
        sqlx::query("SELECT pg_advisory_lock($1)")
            .bind(self.key)
            .execute(&mut conn)
            .await?;
        slot.clean = false;
        let out = op.await;
        // A failed unlock drops the connection, and the lock with it.
        if sqlx::query("SELECT pg_advisory_unlock($1)")
            .bind(self.key)
            .execute(&mut conn)
            .await
            .is_ok()
        {
            slot.conn = Some(conn);
            slot.clean = true;
        }
        out
    }
}

/// The key of the studies coordinator's lock ("edstud" in ASCII).
pub const STUDIES_KEY: i64 = 0x6564_7374_7564;
