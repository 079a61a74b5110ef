//! Events across nodes (docs/scale.md): every node `LISTEN`s on one
//! dedicated PostgreSQL connection. A committed write `NOTIFY`s with the job
//! id only ([`super::jobs::notify_tx`]); the listener turns each into a
//! *poke* for that job, on which SSE streams read the committed rows after
//! the last event they sent (the same ids on every node), and wakes idle
//! workers when a job was queued; a cancel request stops the run it names
//! if it runs here. A notification lost while the connection is down is
//! caught by the streams' and workers' slow polls and the lease renewals;
//! the listener reconnects with backoff.

use std::convert::Infallible;
use std::sync::Arc;
use std::time::Duration;

use sqlx::postgres::PgListener;
use tokio::sync::broadcast;
use tokio::task::JoinHandle;
use tokio_util::sync::CancellationToken;
use tracing::{debug, info, warn};

use super::Store;
use super::db::Pool;
use super::jobs::{CANCEL_CHANNEL, EVENTS_CHANNEL, QUEUED_CHANNEL};

/// What a node does on the other nodes' notifications.
pub struct Notified {
    /// A job was queued anywhere: wake idle workers.
    pub on_queued: Arc<dyn Fn() + Send + Sync>,
    /// Another node asked for the cancel of this job (it may run here).
    pub on_cancel: Arc<dyn Fn(&str) + Send + Sync>,
}

/// The poke that means "any job may have new events" (after a reconnect).
pub const ANY_JOB: &str = "*";

/// Longest pause between reconnection attempts.
const BACKOFF_MAX: Duration = Duration::from_secs(5);

impl Store {
    /// PostgreSQL: follow the other nodes' notifications until `shutdown`,
    /// calling `handlers` on them. `None` on SQLite (one process: its own
    /// broadcast is complete).
    pub fn start_listener(
        &self,
        handlers: Notified,
        shutdown: CancellationToken,
    ) -> Option<JoinHandle<()>> {
        let Pool::Postgres(pool) = &self.pool else {
            return None;
        };
        let (pool, pokes) = (pool.clone(), self.pokes.clone());
        Some(tokio::spawn(async move {
            let mut backoff = Duration::from_millis(100);
            let mut failing = false;
            loop {
                tokio::select! {
                    _ = shutdown.cancelled() => return,
                    r = listen_once(&pool, &pokes, &handlers, &mut failing) => {
                        let e = match r {
                            Err(e) => e,
                            Ok(never) => match never {},
                        };
                        if matches!(e, sqlx::Error::PoolClosed) {
                            return;
                        }
                        if !failing {
                            warn!(error = %e, "the event listener lost the database; retrying with backoff");
                            failing = true;
                        }
                    }
                }
                tokio::select! {
                    _ = shutdown.cancelled() => return,
                    _ = tokio::time::sleep(backoff) => {}
                }
                backoff = (backoff * 2).min(BACKOFF_MAX);
            }
        }))
    }

    /// Pokes: ids of jobs whose committed events may be newer than this
    /// node's broadcast told ([`ANY_JOB`]: any job). PostgreSQL only.
    pub fn subscribe_pokes(&self) -> broadcast::Receiver<Arc<str>> {
        self.pokes.subscribe()
    }
}

/// Listen on one connection until it fails for good.
async fn listen_once(
    pool: &sqlx::PgPool,
    pokes: &broadcast::Sender<Arc<str>>,
    handlers: &Notified,
    failing: &mut bool,
) -> Result<Infallible, sqlx::Error> {
    let on_queued = handlers.on_queued.as_ref();
    let mut l = PgListener::connect_with(pool).await?;
    l.listen_all([EVENTS_CHANNEL, QUEUED_CHANNEL, CANCEL_CHANNEL])
        .await?;
    if *failing {
        info!("listening for other nodes' events again");
        *failing = false;
    }
    // Whatever was missed while not listening.
    let _ = pokes.send(ANY_JOB.into());
    on_queued();
    loop {
        match l.try_recv().await? {
            Some(n) if n.channel() == QUEUED_CHANNEL => on_queued(),
            // A lost one is caught by the running node's next lease renewal.
            Some(n) if n.channel() == CANCEL_CHANNEL => (handlers.on_cancel)(n.payload()),
            Some(n) => {
                let _ = pokes.send(n.payload().into());
            }
            None => {
                // Reconnected inside try_recv: anything may have been missed.
                debug!("listener reconnected");
                let _ = pokes.send(ANY_JOB.into());
                on_queued();
            }
        }
    }
}
