//! A node's start-up and shutdown, shared by `edlopt serve` and `edlopt
//! worker` (`service::serve`, `service::worker`): the SQLite file lock,
//! opening and recovering the store, following other nodes, stopping the
//! workers.

use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, Result};
use tokio_util::sync::CancellationToken;
use tracing::{info, warn};

use super::{CancelOutcome, JobQueue, LeaseConfig, WorkerPool};
use crate::store::listen::Notified;
use crate::store::lock::DbLock;
use crate::store::{DatabaseUrl, Store, Writer};

/// PostgreSQL: follow other nodes' notifications (docs/scale.md) until
/// `shutdown`, waking this node's idle workers when a job is queued and
/// stopping a run here whose cancel another node requested.
pub fn listen(
    store: &Store,
    queue: &JobQueue,
    shutdown: CancellationToken,
) -> Option<tokio::task::JoinHandle<()>> {
    let (wake, cancel) = (queue.clone(), queue.clone());
    let handlers = Notified {
        on_queued: Arc::new(move || wake.wake()),
        on_cancel: Arc::new(move |id: &str| {
            if cancel.cancel(id) == CancelOutcome::Signalled {
                info!(job_id = %id, "cancel requested by another node: stopping");
            }
        }),
    };
    store.start_listener(handlers, shutdown)
}

/// SQLite: one process per file (`flock` on the file itself, whatever
/// name reaches it), taken before anything touches the database, so a
/// second process cannot re-queue the first one's running jobs; held until
/// the process stops (drop it after the store is closed). PostgreSQL takes
/// many nodes (docs/scale.md): leases keep their runs apart.
pub fn lock_sqlite(database: &DatabaseUrl) -> Result<Option<DbLock>> {
    match database {
        DatabaseUrl::Sqlite(path) => {
            let lock = DbLock::acquire(path)?;
            info!(file = %lock.path().display(), "database file locked for this process");
            Ok(Some(lock))
        }
        DatabaseUrl::Postgres(_) => Ok(None),
    }
}

/// Open and migrate the database, then re-queue the runs a dead process
/// left (SQLite: all; PostgreSQL: those whose lease expired).
pub async fn open_and_recover(
    database: &DatabaseUrl,
    pool_size: u32,
    workers: usize,
    lease: &LeaseConfig,
) -> Result<(Store, Writer)> {
    let (store, writer) = Store::connect_with(database, pool_size)
        .await
        .with_context(|| format!("opening database {database}"))?;
    let requeued = store.recover().await.context("recovering the queue")?;
    for id in &requeued {
        info!(job_id = %id, "job was running when its node stopped: re-queued");
    }
    let queued = store.queued_count().await?;
    info!(
        %database,
        node = %lease.node,
        queued,
        requeued = requeued.len(),
        workers,
        lease_s = lease.ttl.as_secs_f64(),
        heartbeat_s = lease.heartbeat.as_secs_f64(),
        "database ready"
    );
    Ok((store, writer))
}

/// Stop the workers (their runs are given back), then the writer and the pool.
pub async fn stop_workers(pool: WorkerPool, writer: Writer, store: &Store) {
    let stopped = tokio::task::spawn_blocking(move || pool.shutdown(Duration::from_secs(30)))
        .await
        .unwrap_or(false);
    if !stopped {
        warn!("a worker did not stop in time; its job is re-queued once its lease expires");
    }
    writer.close().await;
    store.close().await;
}
