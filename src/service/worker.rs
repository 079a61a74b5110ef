//! `edlopt worker`: a compute-only node (no HTTP) that claims jobs from a
//! shared database like any other (docs/scale.md).

use std::time::Duration;

use anyhow::Result;
use tokio_util::sync::CancellationToken;
use tracing::info;

use super::runtime::run_node;
use crate::jobs::lease::LeaseArgs;
use crate::jobs::node::{listen, lock_sqlite, open_and_recover, stop_workers};
use crate::jobs::{JobQueue, WorkerPool};
use crate::store::DatabaseUrl;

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
    run_node(|token| run_worker(args, token))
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
