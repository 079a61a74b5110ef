//! Durable job store: one interface over SQLite (embedded, the default) and
//! PostgreSQL (many nodes).
//!
//! Reads go straight to the pool (SQLite in WAL mode: readers never wait for
//! the writer). Job writes go through one writer task ([`writer`]) that
//! batches them into transactions and publishes each event on the
//! [`Store::subscribe`] broadcast only once it is committed. Event ids are
//! derived from the stored rows ([`events`]).
//!
//! Modules: [`db`] (the pools and the dispatch macros), [`rows`] (rows as
//! read), [`jobs`] (job reads, recovery, the job and transition inserts),
//! [`admission`] (the queue's bounds), [`claim`] (claiming jobs, leases and
//! fencing), [`list`] (the job list's filters, search and sort), [`writer`],
//! [`studies`] and [`study_cancel`], [`team`], [`blob`] (result encoding),
//! [`lock`] (one server per SQLite file), [`time`], [`events`], [`error`].

pub mod admission;
pub mod blob;
pub mod claim;
pub(crate) mod db;
pub mod error;
pub mod events;
mod jobs;
mod list;
pub mod listen;
pub mod lock;
mod rows;
pub mod shared_lock;
pub mod studies;
mod study_cancel;
mod study_points;
pub mod team;
pub mod time;
pub mod url;
mod writer;

use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use serde::Serialize;
use serde_json::Value;
use sqlx::postgres::PgPoolOptions;
use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteSynchronous,
};
use tokio::sync::{broadcast, mpsc, oneshot};
use tokio::task::JoinHandle;

use crate::case::{Case, JobCase, ProblemKind};
use crate::result::{ProgressEvent, SolvePhase, SolveResult};
pub use crate::status::JobStatus;
pub use admission::{Bound, QueueLimits, Refusal};
pub use blob::EncodedResult;
pub use claim::{Claimed, Lease, Renewal};
use db::Pool;
pub use error::StoreError;
pub use events::{
    EventKind, StoreEvent, done_event_id, first_iteration_after_event, progress_event_id,
};
pub use jobs::NewJob;
pub use list::{JobSort, ListFilter, SortKey};
pub use study_cancel::ClosedQueue;
pub use time::{now_rfc3339, rfc3339_ago};
pub use url::DatabaseUrl;
use writer::{WriteHealth, WriteOp, wait_ack, writer_loop};

/// The latest progress of a job.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Progress {
    pub iteration: u32,
    pub cost: Option<f64>,
    pub psi_norm: Option<f64>,
    pub gamma: Option<f64>,
    /// `None` for iterations stored before migration 0006 (SQLite) / 0003
    /// (PostgreSQL), which did not keep it on the job row.
    pub phase: Option<SolvePhase>,
    pub mass_kg: Option<f64>,
    pub max_q_pa: Option<f64>,
}

/// A job as stored.
#[derive(Debug, Clone)]
pub struct JobRecord {
    pub id: String,
    pub name: String,
    pub problem: ProblemKind,
    pub status: JobStatus,
    pub created_at: String,
    pub started_at: Option<String>,
    pub finished_at: Option<String>,
    /// The case as submitted, normalised with defaults.
    pub case: JobCase,
    /// Latest stored iteration, if any.
    pub progress: Option<Progress>,
    /// Final total mass, once there is a result.
    pub mass_kg: Option<f64>,
    /// Final max dynamic pressure, once there is a result.
    pub max_q_pa: Option<f64>,
    /// The objective's value of a finished `entry_3dof` job (planar jobs'
    /// objective is `mass_kg`).
    pub objective_value: Option<f64>,
    /// Why a `failed` job failed without a result (e.g. a solver panic).
    pub error: Option<String>,
    /// How many times a worker started this job (> 1 after a restart).
    pub attempts: u32,
    /// The token name that submitted (or imported) it; `local` without auth.
    pub owner: String,
    /// Markdown note.
    pub note: String,
    /// Bumped by every change of the tags or the note.
    pub annotation_version: u32,
    /// Sorted, without repeats.
    pub tags: Vec<String>,
    /// For an imported job: where it came from (`{"server", "job_id"}`).
    pub source: Option<Value>,
    /// The study this job is a point of, and its index there.
    pub study_id: Option<String>,
    pub study_index: Option<u32>,
}

impl JobRecord {
    pub fn is_terminal(&self) -> bool {
        self.status.is_terminal()
    }
}

/// One status transition, as stored.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    pub event_id: u64,
    pub status: JobStatus,
    pub at: String,
}

/// Handle on the database. Cheap to clone.
#[derive(Clone)]
pub struct Store {
    pool: Pool,
    tx: mpsc::Sender<WriteOp>,
    events: broadcast::Sender<StoreEvent>,
    /// Jobs with events committed by other nodes ([`listen`]).
    pokes: broadcast::Sender<Arc<str>>,
    health: Arc<Mutex<WriteHealth>>,
}

/// How long a write outcome stands for the health of the storage before
/// `/healthz` probes again.
const HEALTH_FRESH: Duration = Duration::from_secs(1);

/// The writer task; [`Writer::close`] drains it and waits for it.
pub struct Writer {
    tx: mpsc::Sender<WriteOp>,
    join: JoinHandle<()>,
}

impl Writer {
    /// Apply everything sent so far, then stop the writer.
    pub async fn close(self) {
        let _ = self.tx.send(WriteOp::Close).await;
        let _ = self.join.await;
    }
}

async fn open_sqlite(path: &Path) -> Result<Pool, StoreError> {
    let options = SqliteConnectOptions::new()
        .filename(path)
        .create_if_missing(true)
        .journal_mode(SqliteJournalMode::Wal)
        .synchronous(SqliteSynchronous::Normal)
        .busy_timeout(Duration::from_secs(5))
        .foreign_keys(true);
    let pool = SqlitePoolOptions::new()
        .max_connections(8)
        .connect_with(options)
        .await?;
    sqlx::migrate!("migrations/sqlite").run(&pool).await?;
    compress_legacy_results(&pool).await?;
    Ok(Pool::Sqlite(pool))
}

/// Connections per node to PostgreSQL unless told otherwise (docs/scale.md).
pub const DEFAULT_PG_POOL_SIZE: u32 = 8;

async fn open_postgres(url: &str, pool_size: u32) -> Result<Pool, StoreError> {
    let pool = PgPoolOptions::new()
        .max_connections(pool_size.max(2))
        .acquire_timeout(Duration::from_secs(5))
        .connect(url)
        .await?;
    // sqlx holds an advisory lock while migrating: nodes starting together
    // migrate once.
    sqlx::migrate!("migrations/postgres").run(&pool).await?;
    Ok(Pool::Postgres(pool))
}

impl Store {
    /// Open (creating if needed) and migrate a SQLite file, start the writer.
    /// Must be called inside a tokio runtime.
    pub async fn open(path: &Path) -> Result<(Store, Writer), StoreError> {
        let pool = open_sqlite(path).await?;
        Ok(Self::start(pool))
    }

    /// Open and migrate the database `url` names, start the writer.
    pub async fn connect(url: &DatabaseUrl) -> Result<(Store, Writer), StoreError> {
        Self::connect_with(url, DEFAULT_PG_POOL_SIZE).await
    }

    /// As [`Store::connect`], with `pg_pool_size` connections to PostgreSQL.
    pub async fn connect_with(
        url: &DatabaseUrl,
        pg_pool_size: u32,
    ) -> Result<(Store, Writer), StoreError> {
        let pool = match url {
            DatabaseUrl::Sqlite(path) => open_sqlite(path).await?,
            DatabaseUrl::Postgres(url) => open_postgres(url, pg_pool_size).await?,
        };
        Ok(Self::start(pool))
    }

    /// Whether this store can serve many nodes (PostgreSQL).
    pub fn is_shared(&self) -> bool {
        matches!(self.pool, Pool::Postgres(_))
    }

    fn start(pool: Pool) -> (Store, Writer) {
        let (tx, rx) = mpsc::channel(8192);
        let (events, _) = broadcast::channel(4096);
        let (pokes, _) = broadcast::channel(4096);
        let health = Arc::new(Mutex::new(WriteHealth {
            at: Instant::now(),
            failing: None,
        }));
        let join = tokio::spawn(writer_loop(
            pool.clone(),
            rx,
            events.clone(),
            health.clone(),
        ));
        let store = Store {
            pool,
            tx: tx.clone(),
            events,
            pokes,
            health,
        };
        (store, Writer { tx, join })
    }

    #[cfg(test)]
    fn sqlite_pool(&self) -> &SqlitePool {
        match &self.pool {
            Pool::Sqlite(p) => p,
            Pool::Postgres(_) => panic!("not a SQLite store"),
        }
    }

    fn health(&self) -> WriteHealth {
        self.health
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .clone()
    }

    /// Whether writes succeed: the outcome of the latest write if it is
    /// recent, else a probe write. `Err` carries the cause.
    pub async fn check_writable(&self) -> Result<(), StoreError> {
        let h = self.health();
        if h.at.elapsed() < HEALTH_FRESH {
            return match h.failing {
                None => Ok(()),
                Some(cause) => Err(StoreError::Unavailable { cause }),
            };
        }
        let (ack, done) = oneshot::channel();
        self.send(WriteOp::Probe {
            at: now_rfc3339(),
            ack: Some(ack),
        })
        .await?;
        wait_ack(done.await)
    }

    /// Close the pool (after the writer has been closed).
    pub async fn close(&self) {
        self.pool.close().await;
    }

    /// Live events, published after they are committed.
    pub fn subscribe(&self) -> broadcast::Receiver<StoreEvent> {
        self.events.subscribe()
    }

    async fn send(&self, op: WriteOp) -> Result<(), StoreError> {
        self.tx.send(op).await.map_err(|_| StoreError::WriterGone)
    }

    fn send_blocking(&self, op: WriteOp) -> Result<(), StoreError> {
        self.tx
            .blocking_send(op)
            .map_err(|_| StoreError::WriterGone)
    }

    // ---------------------------------------------------------------- writes

    /// Store a new `queued` job owned by `local`, without queue bounds
    /// (tests, tools); returns once it is committed.
    pub async fn insert_job(&self, id: &str, case: &Case) -> Result<(), StoreError> {
        let case = JobCase::Planar(case.clone());
        let job = NewJob {
            id,
            case: &case,
            owner: crate::team::LOCAL_OWNER,
            idempotency_key: None,
            study: None,
        };
        self.insert_queued(&job, &QueueLimits::UNLIMITED).await
    }

    /// Store a new `queued` job if `limits` admit it
    /// ([`StoreError::Refused`] if not; [`StoreError::Conflict`] if its
    /// idempotency key is taken); returns once it is committed.
    pub async fn insert_queued(
        &self,
        job: &NewJob<'_>,
        limits: &QueueLimits,
    ) -> Result<(), StoreError> {
        let case_json =
            serde_json::to_string(job.case).map_err(|e| StoreError::Encode(e.to_string()))?;
        let (ack, done) = oneshot::channel();
        self.send(WriteOp::Insert {
            id: job.id.to_string(),
            case: Box::new(job.case.clone()),
            case_json,
            idempotency_key: job.idempotency_key.map(str::to_string),
            owner: job.owner.to_string(),
            at: now_rfc3339(),
            study: job.study.map(|(s, i)| (s.to_string(), i)),
            limits: *limits,
            ack: Some(ack),
        })
        .await?;
        wait_ack(done.await)
    }

    /// Queue one iteration row for the next batch (from a worker thread),
    /// unfenced (tests).
    pub fn iteration_blocking(&self, job_id: &str, event: ProgressEvent) -> Result<(), StoreError> {
        self.send_blocking(WriteOp::Iteration {
            job_id: job_id.to_string(),
            event,
            lease: None,
        })
    }

    /// Queue one iteration row of the run `lease` (from its worker thread):
    /// stored only while the lease holds; if it does not, the lease is
    /// marked lost and the run's stop flag raised.
    pub fn iteration_fenced_blocking(
        &self,
        lease: &Lease,
        event: ProgressEvent,
    ) -> Result<(), StoreError> {
        self.send_blocking(WriteOp::Iteration {
            job_id: lease.job_id.clone(),
            event,
            lease: Some(Box::new(lease.clone())),
        })
    }

    /// Finish a job (from a worker thread); returns once committed.
    pub fn finish_blocking(
        &self,
        job_id: &str,
        status: JobStatus,
        result: Option<SolveResult>,
        error: Option<String>,
    ) -> Result<(), StoreError> {
        let encoded = result.as_ref().map(blob::encode).transpose()?;
        self.finish_encoded_blocking(job_id, status, encoded, error)
    }

    /// As [`Store::finish_blocking`], with the result already encoded (a
    /// worker retrying a write keeps the encoded form).
    pub fn finish_encoded_blocking(
        &self,
        job_id: &str,
        status: JobStatus,
        result: Option<EncodedResult>,
        error: Option<String>,
    ) -> Result<(), StoreError> {
        self.finish_op_blocking(job_id, status, result, error, None)
    }

    /// Finish the run `lease` (from its worker thread); returns once
    /// committed. [`StoreError::LeaseLost`] if the lease did not hold:
    /// nothing was written.
    pub fn finish_fenced_blocking(
        &self,
        lease: &Lease,
        status: JobStatus,
        result: Option<EncodedResult>,
        error: Option<String>,
    ) -> Result<(), StoreError> {
        self.finish_op_blocking(&lease.job_id, status, result, error, Some(lease))
    }

    fn finish_op_blocking(
        &self,
        job_id: &str,
        status: JobStatus,
        result: Option<EncodedResult>,
        error: Option<String>,
        lease: Option<&Lease>,
    ) -> Result<(), StoreError> {
        let (ack, done) = oneshot::channel();
        self.send_blocking(WriteOp::Finish {
            job_id: job_id.to_string(),
            status,
            result: result.map(Box::new),
            error,
            at: now_rfc3339(),
            lease: lease.map(|l| Box::new(l.clone())),
            ack: Some(ack),
        })?;
        wait_ack(done.blocking_recv())
    }

    /// Finish a job from async code (a queued job cancelled); returns once committed.
    pub async fn finish(
        &self,
        job_id: &str,
        status: JobStatus,
        error: Option<String>,
    ) -> Result<(), StoreError> {
        let (ack, done) = oneshot::channel();
        self.send(WriteOp::Finish {
            job_id: job_id.to_string(),
            status,
            result: None,
            error,
            at: now_rfc3339(),
            lease: None,
            ack: Some(ack),
        })
        .await?;
        wait_ack(done.await)
    }
}

/// A result stored as plain JSON, to compress.
#[derive(sqlx::FromRow)]
struct LegacyResultRow {
    job_id: String,
    data: Vec<u8>,
}

/// Compress the results a server before migration 0002 stored as plain JSON
/// (their summaries were filled by the migration). Once, at start-up.
async fn compress_legacy_results(pool: &SqlitePool) -> Result<(), StoreError> {
    loop {
        let rows: Vec<LegacyResultRow> =
            sqlx::query_as("SELECT job_id, data FROM result_data WHERE encoding = 'json' LIMIT 32")
                .fetch_all(pool)
                .await?;
        if rows.is_empty() {
            return Ok(());
        }
        let mut tx = pool.begin().await?;
        for LegacyResultRow { job_id, data } in rows {
            let packed = blob::compress_json(&data)?;
            sqlx::query("UPDATE result_data SET encoding = 'deflate', data = ? WHERE job_id = ?")
                .bind(packed)
                .bind(&job_id)
                .execute(&mut *tx)
                .await?;
        }
        tx.commit().await?;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::result::DesignOut;
    use sqlx::sqlite::SqliteConnectOptions;

    fn event(i: u32) -> ProgressEvent {
        ProgressEvent {
            design: DesignOut {
                cone_half_angle_deg: 20.0,
                parachute_diameter_m: Some(17.0),
                switch_time_s: Some(-17.7),
                ..Default::default()
            },
            max_q_pa: f64::INFINITY,
            ..ProgressEvent::sample(i)
        }
    }

    #[test]
    fn a_bad_write_does_not_take_its_batch_down() {
        let rt = tokio::runtime::Runtime::new().unwrap();
        let dir = tempfile::tempdir().unwrap();
        let (store, writer) = rt.block_on(Store::open(&dir.path().join("t.db"))).unwrap();
        let case = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
        rt.block_on(store.insert_job("good", &case)).unwrap();
        // Same batch (no ack in between): good, bad (no such job: foreign key), good.
        store.iteration_blocking("good", event(0)).unwrap();
        store.iteration_blocking("missing", event(0)).unwrap();
        store.iteration_blocking("good", event(1)).unwrap();
        store
            .finish_blocking("good", JobStatus::Converged, None, None)
            .unwrap();
        let it = rt.block_on(store.iterations("good", None, 10)).unwrap();
        assert_eq!(it.iter().map(|e| e.iteration).collect::<Vec<_>>(), [0, 1]);
        assert_eq!(it[1].design.switch_time_s, Some(-17.7));
        assert!(
            it[1].max_q_pa.is_nan(),
            "non-finite values are stored as NULL"
        );
        assert!(
            rt.block_on(store.iterations("missing", None, 10))
                .unwrap()
                .is_empty()
        );
        let j = rt.block_on(store.job("good")).unwrap().unwrap();
        assert_eq!(
            (j.status, j.progress.map(|p| p.iteration)),
            (JobStatus::Converged, Some(1))
        );
        // Transitions got the documented event ids: queued 0, final 4n+2 with n = 2.
        let t = rt.block_on(store.transitions("good", None)).unwrap();
        assert_eq!(
            t.iter().map(|t| (t.event_id, t.status)).collect::<Vec<_>>(),
            [(0, JobStatus::Queued), (10, JobStatus::Converged)]
        );
        rt.block_on(writer.close());
    }

    #[test]
    fn a_database_from_before_0002_is_upgraded_in_place_and_its_results_still_read() {
        let rt = tokio::runtime::Runtime::new().unwrap();
        let dir = tempfile::tempdir().unwrap();
        let db = dir.path().join("old.db");
        // The schema as the previous release left it: migration 0001 only.
        let only_0001 = dir.path().join("migrations");
        std::fs::create_dir(&only_0001).unwrap();
        std::fs::write(
            only_0001.join("0001_jobs.sql"),
            include_str!("../../migrations/sqlite/0001_jobs.sql"),
        )
        .unwrap();
        let case = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
        let legacy = r#"{"status":"converged","stop_reason":"old","iterations":3,"design":{"cone_half_angle_deg":20.5,"parachute_diameter_m":null,"switch_time_s":null},"mass_kg":{"total":3000.25,"aeroshell":2000.25,"parachute":null,"lander_or_payload":1000.0},"cost":3000.25,"penalty":0.0,"gamma":null,"constraint_violation":{"x_m":0.5,"y_m":null,"vx_mps":0.01},"max_q_pa":512.0,"flight_time_s":150.0,"solver":{"step_s":0.1,"direction":"newton_cg","max_iterations":5},"trajectory":{"t_s":[0.0,-0.1],"x_m":[1.0,null],"y_m":[5000.0,5001.0],"vx_mps":[160.0,161.0],"vy_mps":[-140.0,-141.0],"theta_deg":[1.0,1.0],"alpha_deg":[2.0,2.0],"gamma_deg":[-40.0,-40.0],"q_pa":[100.0,null],"mach":[0.8,0.8],"wind_mps":[0.0,0.0],"phase":["glide","glide"]}}"#;
        rt.block_on(async {
            let pool = SqlitePoolOptions::new()
                .max_connections(1)
                .connect_with(
                    SqliteConnectOptions::new()
                        .filename(&db)
                        .create_if_missing(true),
                )
                .await
                .unwrap();
            sqlx::migrate::Migrator::new(only_0001.as_path())
                .await
                .unwrap()
                .run(&pool)
                .await
                .unwrap();
            sqlx::query(
                "INSERT INTO jobs (id, name, problem, status, case_json, created_at)
                 VALUES ('old', 'old', 'glide', 'converged', ?, '2026-01-01T00:00:00.000Z')",
            )
            .bind(serde_json::to_string(&case).unwrap())
            .execute(&pool)
            .await
            .unwrap();
            sqlx::query("INSERT INTO results (job_id, json) VALUES ('old', ?)")
                .bind(legacy)
                .execute(&pool)
                .await
                .unwrap();
            pool.close().await;
        });
        let (store, writer) = rt.block_on(Store::open(&db)).unwrap();
        assert_eq!(
            rt.block_on(store.result_json("old")).unwrap().as_deref(),
            Some(legacy)
        );
        let r = rt.block_on(store.result("old")).unwrap().unwrap();
        assert!(r.gamma.is_nan() && r.trajectory.q_pa[1].is_nan());
        let summary = rt.block_on(store.result_summary("old")).unwrap().unwrap();
        let mut expected: Value = serde_json::from_str(legacy).unwrap();
        expected.as_object_mut().unwrap().remove("trajectory");
        assert_eq!(summary, expected);
        let encoding: String = rt
            .block_on(
                sqlx::query_scalar("SELECT encoding FROM result_data WHERE job_id = 'old'")
                    .fetch_one(store.sqlite_pool()),
            )
            .unwrap();
        assert_eq!(encoding, "deflate", "compressed at the first start");
        rt.block_on(writer.close());
    }
}
