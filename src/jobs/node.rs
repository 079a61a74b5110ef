//! A node's start-up and shutdown, shared by `edlopt serve` and `edlopt
//! worker`, and `edlopt worker` itself: a compute-only node (no HTTP) that
//! claims jobs from a shared database like any other (docs/scale.md).

use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, Result};
use tokio_util::sync::CancellationToken;
use tracing::{info, warn};

use super::{CancelOutcome, JobQueue, LeaseConfig, WorkerPool};
use crate::api::LeaseArgs;
use crate::store::listen::Notified;
use crate::store::lock::DbLock;
use crate::store::{DatabaseUrl, Store, Writer};

/// `edlopt worker` options.
#[derive(Debug, Clone, clap::Args)]
pub struct WorkerArgs {
    /// The database: `postgres://USER@HOST:PORT/DB` (shared with the `serve`
    /// nodes), or a SQLite file no other process uses.
    #[arg(long, env = "EDLOPT_DATABASE")]
    pub database: DatabaseUrl,
    /// Connections this node opens to PostgreSQL (unused with SQLite).
    #[arg(long, env = "EDLOPT_DB_POOL_SIZE", default_value_t = crate::store::DEFAULT_PG_POOL_SIZE)]
    pub db_pool_size: u32,
    /// Worker threads solving jobs [default: number of cores].
    #[arg(long, env = "EDLOPT_WORKERS")]
    pub workers: Option<usize>,
    /// Wall-clock limit of one run of a job (s), as for `serve`.
    #[arg(long, env = "EDLOPT_MAX_JOB_SECONDS", default_value_t = 3600)]
    pub max_job_seconds: u64,
    #[command(flatten)]
    pub lease: LeaseArgs,
}

/// Run `edlopt worker` until SIGINT/SIGTERM.
pub fn worker_blocking(args: WorkerArgs) -> Result<()> {
    crate::api::run_node(|token| run_worker(args, token))
}

/// Claim and solve jobs until `shutdown` is cancelled.
pub async fn run_worker(args: WorkerArgs, shutdown: CancellationToken) -> Result<()> {
    let workers = args
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let file_lock = lock_sqlite(&args.database)?;
    let lease = args.lease.config();
    let (store, writer) =
        open_and_recover(&args.database, args.db_pool_size, workers, &lease).await?;
    let queue = JobQueue::new(lease.node.clone());
    let listener = listen(&store, &queue, shutdown.clone());
    let pool = WorkerPool::start(
        workers,
        queue,
        store.clone(),
        tokio::runtime::Handle::current(),
        Duration::from_secs(args.max_job_seconds.max(1)),
        lease,
    );
    {
        use std::io::Write;
        println!("edlopt worker running");
        let _ = std::io::stdout().flush();
    }
    shutdown.cancelled().await;
    info!("stopping workers");
    if let Some(l) = listener {
        let _ = l.await;
    }
    stop_workers(pool, writer, &store).await;
    drop(file_lock);
    info!("stopped");
    Ok(())
}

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
