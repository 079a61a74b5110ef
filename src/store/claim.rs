//! Claiming jobs from the database, and the leases that fence their runs
//! (docs/scale.md, "Claiming and leases").
//!
//! A worker claims the oldest queued job in one short transaction: the job
//! becomes `running`, its `attempts` (the run counter) goes up by one, and
//! `lease_owner` / `lease_expires_at` name the node and how long the run is
//! its own. PostgreSQL picks the row with `FOR UPDATE SKIP LOCKED`, so
//! workers on many nodes never wait for each other or take the same job;
//! SQLite has one writer (`BEGIN IMMEDIATE`), so the same statement without
//! the locking clause is equivalent. The node renews its leases while it
//! solves; any node re-queues the jobs whose lease expired. Every write of
//! a run is fenced by `(job id, attempt, lease owner)`: once a lease is
//! taken over, the old run's writes are refused and it stops.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use sqlx::AssertSqlSafe;

use super::db::{Dialect, Tx, on_pool, on_tx};
use super::jobs::{CANCEL_CHANNEL, insert_transition, next_iteration_tx, notify_tx};
use super::time::rfc3339_in;
use super::writer::status_event;
use super::{Store, StoreError, now_rfc3339};
use crate::status::JobStatus;

/// Most jobs one re-queue round takes (a round is one short transaction).
pub(crate) const REQUEUE_BATCH: i64 = 256;

/// What a lease renewal found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Renewal {
    /// Renewed: the run goes on.
    Held,
    /// Renewed, but another node asked for a cancel: stop and store the
    /// partial result.
    CancelRequested,
    /// Taken over, or the job ended: stop and write nothing more.
    Lost,
}

/// One run of a job: the claim's `(job id, attempt, node)`, which every
/// write of the run must still match. Cheap to clone (flags are shared).
#[derive(Debug, Clone)]
pub struct Lease {
    pub job_id: String,
    /// The job's `attempts` after this claim.
    pub attempt: u32,
    pub owner: Arc<str>,
    /// Set once a write or a renewal of this run was refused.
    lost: Arc<AtomicBool>,
    /// The run's interrupt flag, raised with `lost` so that the solve stops.
    stop: Arc<AtomicBool>,
}

impl Lease {
    /// A lease for a claimed run; `stop` is the flag its solve watches.
    pub fn new(claimed: &Claimed, owner: Arc<str>, stop: Arc<AtomicBool>) -> Lease {
        Lease {
            job_id: claimed.job_id.clone(),
            attempt: claimed.attempt,
            owner,
            lost: Arc::new(AtomicBool::new(false)),
            stop,
        }
    }

    /// Whether another run owns the job now (or it ended without this run).
    pub fn is_lost(&self) -> bool {
        self.lost.load(Ordering::SeqCst)
    }

    /// The database refused this run: stop it.
    pub(crate) fn refuse(&self) {
        if !self.lost.swap(true, Ordering::SeqCst) {
            tracing::warn!(job_id = %self.job_id, attempt = self.attempt,
                "lease lost: another node owns this job now (or it ended); stopping this run");
        }
        self.stop.store(true, Ordering::SeqCst);
    }
}

/// What a claim took.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Claimed {
    pub job_id: String,
    /// The job's run counter after the claim (1 for a first run).
    pub attempt: u32,
    /// One past the last stored iteration: this run numbers from here.
    pub next_iteration: u32,
}

/// Whether `lease` still holds, inside a write transaction. PostgreSQL: the
/// row is locked `FOR UPDATE` until the transaction ends, so a take-over or
/// a cancel (which lock the row too) waits for this write to commit and
/// then sees its rows: the new run numbers its iterations after them, and
/// a final transition's event id is past every stored iteration. (Only one
/// run writes to a job, so the lock costs no concurrency.)
pub(crate) async fn fence_holds(tx: &mut Tx, lease: &Lease) -> Result<bool, sqlx::Error> {
    let sql = tx.dialect().pick(
        "SELECT id FROM jobs WHERE id = $1 AND attempts = $2 AND lease_owner = $3 AND status = $4",
        "SELECT id FROM jobs WHERE id = $1 AND attempts = $2 AND lease_owner = $3 AND status = $4
         FOR UPDATE",
    );
    let row: Option<String> = on_tx!(tx, c => sqlx::query_scalar(sql)
        .bind(&lease.job_id)
        .bind(i64::from(lease.attempt))
        .bind(&*lease.owner)
        .bind(JobStatus::Running)
        .fetch_optional(&mut *c)
        .await)?;
    Ok(row.is_some())
}

/// The job a claim took (`RETURNING id, attempts, started_at`).
#[derive(sqlx::FromRow)]
struct ClaimedRow {
    id: String,
    attempts: i64,
    started_at: String,
}

impl Store {
    /// Claim the oldest queued job for node `owner` with a lease of `ttl`;
    /// `None` if nothing waits. Deleted jobs are never claimed.
    /// Publishes the `running` transition.
    pub async fn claim(&self, owner: &str, ttl: Duration) -> Result<Option<Claimed>, StoreError> {
        let sql = self.pool.dialect().pick(
            "UPDATE jobs SET status = $1,
               started_at = CASE WHEN created_at > $2 THEN created_at ELSE $2 END, finished_at = NULL,
               attempts = attempts + 1, lease_owner = $3, lease_expires_at = $4
             WHERE id = (SELECT id FROM jobs WHERE status = $5 AND deleted_at IS NULL
                         ORDER BY seq LIMIT 1)
             RETURNING id, attempts, started_at",
            "UPDATE jobs SET status = $1,
               started_at = CASE WHEN created_at > $2 THEN created_at ELSE $2 END, finished_at = NULL,
               attempts = attempts + 1, lease_owner = $3, lease_expires_at = $4
             WHERE id = (SELECT id FROM jobs WHERE status = $5 AND deleted_at IS NULL ORDER BY seq LIMIT 1
                         FOR UPDATE SKIP LOCKED)
             RETURNING id, attempts, started_at",
        );
        let at = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        let row: Option<ClaimedRow> = on_tx!(&mut tx, c => sqlx::query_as(sql)
            .bind(JobStatus::Running)
            .bind(&at)
            .bind(owner)
            .bind(rfc3339_in(ttl))
            .bind(JobStatus::Queued)
            .fetch_optional(&mut *c)
            .await)?;
        // `started_at` is never before `created_at`: the claim may read a
        // job committed after `at` was taken.
        let Some(ClaimedRow {
            id: job_id,
            attempts,
            started_at: at,
        }) = row
        else {
            // Nothing written: the (empty) transaction just ends.
            tx.commit().await?;
            return Ok(None);
        };
        let next = next_iteration_tx(&mut tx, &job_id).await?;
        let event_id = insert_transition(&mut tx, &job_id, next, JobStatus::Running, &at).await?;
        tx.commit().await?;
        let _ = self
            .events
            .send(status_event(&job_id, event_id, JobStatus::Running));
        Ok(Some(Claimed {
            job_id,
            attempt: u32::try_from(attempts).unwrap_or(u32::MAX),
            next_iteration: next,
        }))
    }

    /// Extend `lease` to `ttl` from now, and tell whether another node
    /// asked for the run to be cancelled meanwhile.
    pub async fn renew(&self, lease: &Lease, ttl: Duration) -> Result<Renewal, StoreError> {
        let row: Option<Option<String>> = on_pool!(&self.pool, p => sqlx::query_scalar(
            "UPDATE jobs SET lease_expires_at = $1
             WHERE id = $2 AND attempts = $3 AND lease_owner = $4 AND status = $5
             RETURNING cancel_requested_at",
        )
        .bind(rfc3339_in(ttl))
        .bind(&lease.job_id)
        .bind(i64::from(lease.attempt))
        .bind(&*lease.owner)
        .bind(JobStatus::Running)
        .fetch_optional(p)
        .await)?;
        Ok(match row {
            None => Renewal::Lost,
            Some(None) => Renewal::Held,
            Some(Some(_)) => Renewal::CancelRequested,
        })
    }

    /// Ask the node that runs job `id` to cancel it (docs/scale.md,
    /// "Cancelling a job another node runs"): stamps the request on the job
    /// and notifies the other nodes; the running node stops the solve and
    /// stores its partial result. `Ok(false)`: the job is not running under
    /// a live lease of another node than `node` (queued, finished, running
    /// here, or its node is gone), so the caller cancels it directly.
    pub async fn request_cancel(&self, id: &str, node: &str) -> Result<bool, StoreError> {
        let now = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        let n = on_tx!(&mut tx, c => sqlx::query(
            "UPDATE jobs SET cancel_requested_at = COALESCE(cancel_requested_at, $1)
             WHERE id = $2 AND status = $3 AND lease_owner IS NOT NULL AND lease_owner <> $4
               AND lease_expires_at >= $1",
        )
        .bind(&now)
        .bind(id)
        .bind(JobStatus::Running)
        .bind(node)
        .execute(&mut *c)
        .await
        .map(|r| r.rows_affected()))?;
        if n > 0 {
            notify_tx(&mut tx, CANCEL_CHANNEL, id).await?;
        }
        tx.commit().await?;
        Ok(n > 0)
    }

    /// Running jobs with a cancel request whose lease expired: their node
    /// died before it could stop them. The caller finishes them `cancelled`.
    pub async fn expired_cancel_requests(&self) -> Result<Vec<String>, StoreError> {
        let ids: Vec<String> = on_pool!(&self.pool, p => sqlx::query_scalar(
            "SELECT id FROM jobs WHERE status = $1 AND cancel_requested_at IS NOT NULL
               AND (lease_expires_at IS NULL OR lease_expires_at < $2)
             ORDER BY seq LIMIT $3",
        )
        .bind(JobStatus::Running)
        .bind(now_rfc3339())
        .bind(REQUEUE_BATCH)
        .fetch_all(p)
        .await)?;
        Ok(ids)
    }

    /// Re-queue (with a `queued` transition) every running job whose lease
    /// expired, or that has none (left by a release before leases). Returns
    /// their ids. Any node may call it at any time.
    pub async fn requeue_expired(&self) -> Result<Vec<String>, StoreError> {
        // A job whose cancel was requested is finished instead (see
        // `expired_cancel_requests`), never run again.
        self.requeue_where(
            "AND (lease_expires_at IS NULL OR lease_expires_at < $2) AND cancel_requested_at IS NULL",
        )
        .await
    }

    /// Re-queue every running job, whatever its lease: for a database only
    /// this process uses (SQLite, one process per file), at start-up.
    pub(crate) async fn requeue_all_running(&self) -> Result<Vec<String>, StoreError> {
        self.requeue_where("AND $2 IS NOT NULL").await
    }

    async fn requeue_where(&self, cond: &str) -> Result<Vec<String>, StoreError> {
        let lock = match self.pool.dialect() {
            Dialect::Sqlite => "",
            // A row locked by a write in flight is left for the next round.
            Dialect::Postgres => "FOR UPDATE SKIP LOCKED",
        };
        let select = format!(
            "SELECT id FROM jobs WHERE status = $1 {cond} ORDER BY seq LIMIT {REQUEUE_BATCH} {lock}"
        );
        let at = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        let ids: Vec<String> = on_tx!(&mut tx, c => sqlx::query_scalar(AssertSqlSafe(select.clone()))
            .bind(JobStatus::Running)
            .bind(&at)
            .fetch_all(&mut *c)
            .await)?;
        let mut events = Vec::with_capacity(ids.len());
        for id in &ids {
            let next = next_iteration_tx(&mut tx, id).await?;
            on_tx!(&mut tx, c => sqlx::query(
                "UPDATE jobs SET status = $1, lease_owner = NULL, lease_expires_at = NULL,
               cancel_requested_at = NULL WHERE id = $2",
            )
            .bind(JobStatus::Queued)
            .bind(id)
            .execute(&mut *c)
            .await
            .map(|r| r.rows_affected()))?;
            let event_id = insert_transition(&mut tx, id, next, JobStatus::Queued, &at).await?;
            events.push(status_event(id, event_id, JobStatus::Queued));
        }
        tx.commit().await?;
        for ev in events {
            let _ = self.events.send(ev);
        }
        Ok(ids)
    }

    /// Give a run back (a node shutting down): the job is `queued` again at
    /// once for any node, instead of after its lease expires. Fenced:
    /// `Ok(false)` if the lease did not hold.
    pub async fn release(&self, lease: &Lease) -> Result<bool, StoreError> {
        let at = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        if !fence_holds(&mut tx, lease).await? {
            tx.commit().await?;
            return Ok(false);
        }
        let next = next_iteration_tx(&mut tx, &lease.job_id).await?;
        on_tx!(&mut tx, c => sqlx::query(
            "UPDATE jobs SET status = $1, lease_owner = NULL, lease_expires_at = NULL,
               cancel_requested_at = NULL WHERE id = $2",
        )
        .bind(JobStatus::Queued)
        .bind(&lease.job_id)
        .execute(&mut *c)
        .await
        .map(|r| r.rows_affected()))?;
        let event_id =
            insert_transition(&mut tx, &lease.job_id, next, JobStatus::Queued, &at).await?;
        tx.commit().await?;
        let _ = self
            .events
            .send(status_event(&lease.job_id, event_id, JobStatus::Queued));
        Ok(true)
    }

    /// Jobs waiting in the database (every node's submissions).
    pub async fn queued_count(&self) -> Result<u64, StoreError> {
        let n: i64 = on_pool!(&self.pool, p => sqlx::query_scalar(
            "SELECT COUNT(*) FROM jobs WHERE status = $1",
        )
        .bind(JobStatus::Queued)
        .fetch_one(p)
        .await)?;
        Ok(n.max(0) as u64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;
    use crate::result::ProgressEvent;
    use crate::store::Writer;

    /// A runtime and a store on a fresh SQLite file with glide jobs `ids`
    /// queued (the directory lives as long as the store is used).
    fn store_with_jobs(
        ids: &[&str],
    ) -> (tokio::runtime::Runtime, tempfile::TempDir, Store, Writer) {
        let rt = tokio::runtime::Runtime::new().unwrap();
        let dir = tempfile::tempdir().unwrap();
        let (store, writer) = rt.block_on(Store::open(&dir.path().join("t.db"))).unwrap();
        let case = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
        for id in ids {
            rt.block_on(store.insert_job(id, &case)).unwrap();
        }
        (rt, dir, store, writer)
    }

    fn lease_of(c: &Claimed, owner: &str) -> Lease {
        Lease::new(c, owner.into(), Arc::new(AtomicBool::new(false)))
    }

    #[test]
    fn claims_take_the_oldest_queued_job_once_and_count_runs() {
        let (rt, _dir, store, writer) = store_with_jobs(&["first", "second"]);
        let ttl = Duration::from_secs(30);
        let a = rt.block_on(store.claim("node-a", ttl)).unwrap().unwrap();
        let b = rt.block_on(store.claim("node-b", ttl)).unwrap().unwrap();
        assert_eq!((a.job_id.as_str(), a.attempt), ("first", 1));
        assert_eq!((b.job_id.as_str(), b.attempt), ("second", 1));
        assert_eq!(rt.block_on(store.claim("node-a", ttl)).unwrap(), None);
        assert_eq!(rt.block_on(store.queued_count()).unwrap(), 0);
        let j = rt.block_on(store.job("first")).unwrap().unwrap();
        assert_eq!((j.status, j.attempts), (JobStatus::Running, 1));
        // Leases that have not expired are not re-queued.
        assert!(rt.block_on(store.requeue_expired()).unwrap().is_empty());
        assert_eq!(
            rt.block_on(store.renew(&lease_of(&a, "node-a"), ttl))
                .unwrap(),
            Renewal::Held
        );
        assert_eq!(
            rt.block_on(store.renew(&lease_of(&a, "node-b"), ttl))
                .unwrap(),
            Renewal::Lost,
            "another node cannot renew node-a's lease"
        );
        let t = rt.block_on(store.transitions("first", None)).unwrap();
        assert_eq!(
            t.iter().map(|t| (t.event_id, t.status)).collect::<Vec<_>>(),
            [(0, JobStatus::Queued), (1, JobStatus::Running)]
        );
        rt.block_on(writer.close());
    }

    #[test]
    fn a_cancel_request_reaches_the_running_node_and_outlives_it() {
        let (rt, _dir, store, writer) = store_with_jobs(&["live", "dead", "queued"]);
        let ttl = Duration::from_secs(30);
        let live = rt.block_on(store.claim("node-a", ttl)).unwrap().unwrap();
        rt.block_on(store.claim("node-a", ttl)).unwrap().unwrap();
        let expire = |id: &str| {
            rt.block_on(async {
                on_pool!(&store.pool, p => sqlx::query(
                    "UPDATE jobs SET lease_expires_at = '2000-01-01T00:00:00.000Z' WHERE id = $1"
                )
                .bind(id)
                .execute(p)
                .await
                .map(|_| ()))
                .unwrap();
            })
        };
        expire("dead");
        // Not through a request: a queued job, a job of the asking node, a
        // job whose node is gone, an unknown one.
        for (id, node) in [
            ("queued", "node-b"),
            ("live", "node-a"),
            ("dead", "node-b"),
            ("nope", "node-b"),
        ] {
            assert!(
                !rt.block_on(store.request_cancel(id, node)).unwrap(),
                "{id}"
            );
        }
        assert!(rt.block_on(store.request_cancel("live", "node-b")).unwrap());
        assert!(
            rt.block_on(store.request_cancel("live", "node-b")).unwrap(),
            "a repeated request is still a request"
        );
        let a = lease_of(&live, "node-a");
        assert_eq!(
            rt.block_on(store.renew(&a, ttl)).unwrap(),
            Renewal::CancelRequested
        );
        assert!(
            rt.block_on(store.expired_cancel_requests())
                .unwrap()
                .is_empty()
        );
        // The running node dies with the request pending: the job is not
        // re-queued once its lease expires, it is left to be cancelled.
        expire("live");
        assert_eq!(rt.block_on(store.requeue_expired()).unwrap(), ["dead"]);
        assert_eq!(
            rt.block_on(store.expired_cancel_requests()).unwrap(),
            ["live"]
        );
        rt.block_on(store.finish("live", JobStatus::Cancelled, None))
            .unwrap();
        assert!(
            rt.block_on(store.expired_cancel_requests())
                .unwrap()
                .is_empty()
        );
        rt.block_on(writer.close());
    }

    #[test]
    fn a_run_whose_lease_was_taken_over_writes_nothing_more() {
        let (rt, _dir, store, writer) = store_with_jobs(&["j"]);
        // A lease that expires at once: node-a "died".
        let a = rt
            .block_on(store.claim("node-a", Duration::ZERO))
            .unwrap()
            .unwrap();
        let old = lease_of(&a, "node-a");
        store
            .iteration_fenced_blocking(&old, ProgressEvent::sample(0))
            .unwrap();
        store
            .iteration_fenced_blocking(&old, ProgressEvent::sample(1))
            .unwrap();
        // Iterations are written in the background: wait for both.
        while rt.block_on(store.next_iteration("j")).unwrap() < 2 {
            std::thread::sleep(Duration::from_millis(5));
        }
        assert!(!old.is_lost(), "its lease held while they were written");
        assert_eq!(rt.block_on(store.requeue_expired()).unwrap(), ["j"]);
        let b = rt
            .block_on(store.claim("node-b", Duration::from_secs(30)))
            .unwrap()
            .unwrap();
        assert_eq!(
            (b.attempt, b.next_iteration),
            (2, 2),
            "continues after a's rows"
        );
        let new = lease_of(&b, "node-b");
        // The old run's late writes are refused, and it is told to stop.
        store
            .iteration_fenced_blocking(&old, ProgressEvent::sample(2))
            .unwrap();
        let r = store.finish_fenced_blocking(&old, JobStatus::Converged, None, None);
        assert!(matches!(r, Err(StoreError::LeaseLost)), "{r:?}");
        assert!(old.is_lost() && old.stop.load(Ordering::SeqCst));
        assert_eq!(
            rt.block_on(store.renew(&old, Duration::from_secs(30)))
                .unwrap(),
            Renewal::Lost
        );
        assert_eq!(
            rt.block_on(store.next_iteration("j")).unwrap(),
            2,
            "nothing of the old run after the take-over"
        );
        store
            .iteration_fenced_blocking(&new, ProgressEvent::sample(2))
            .unwrap();
        store
            .finish_fenced_blocking(&new, JobStatus::Converged, None, None)
            .unwrap();
        assert!(!new.is_lost());
        let j = rt.block_on(store.job("j")).unwrap().unwrap();
        assert_eq!((j.status, j.attempts), (JobStatus::Converged, 2));
        let t = rt.block_on(store.transitions("j", None)).unwrap();
        assert_eq!(
            t.iter().map(|t| (t.event_id, t.status)).collect::<Vec<_>>(),
            [
                (0, JobStatus::Queued),
                (1, JobStatus::Running),
                (8, JobStatus::Queued),
                (9, JobStatus::Running),
                (14, JobStatus::Converged)
            ]
        );
        // Hot queue columns are cleared once the job has ended.
        let lease_cols: (Option<String>, Option<String>) = rt
            .block_on(
                sqlx::query_as("SELECT lease_owner, lease_expires_at FROM jobs WHERE id = 'j'")
                    .fetch_one(store.sqlite_pool()),
            )
            .unwrap();
        assert_eq!(lease_cols, (None, None));
        rt.block_on(writer.close());
    }
}
