//! Durable job store (SQLite through sqlx).
//!
//! Reads go straight to the pool (WAL: readers never wait for the writer).
//! Every write goes through one writer task fed by a channel: consecutive
//! operations are applied in order, batched into one transaction, and only
//! once that transaction has committed are they acknowledged and published
//! on the [`Store::subscribe`] broadcast. So an event a subscriber sees is
//! always already in the database, which is what makes SSE resume gap-free.
//!
//! SSE event ids are derived from the database, so they survive restarts:
//! with `n` the number of the job's next iteration (one past the last stored),
//! a `queued` transition gets `4n`, `running` `4n+1`, a final status `4n+2`,
//! the `done` event `4n+3`, and the progress event of iteration `i` `4i+3`.

pub mod blob;
pub mod lock;

use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use serde_json::Value;
use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteRow,
    SqliteSynchronous,
};
use sqlx::{Row, Sqlite, Transaction};
use tokio::sync::{broadcast, mpsc, oneshot};
use tokio::task::JoinHandle;

use crate::case::Case;
use crate::result::{DesignOut, ProgressEvent, SolvePhase, SolveResult};
pub use blob::EncodedResult;

use crate::team::{Action, ResourceKind};

pub mod team;

pub mod studies;

/// Statuses a job may have.
pub const STATUSES: [&str; 9] = [
    "queued",
    "running",
    "converged",
    "stalled",
    "infeasible",
    "diverged",
    "out_of_model",
    "cancelled",
    "failed",
];

/// Whether a job in this status is finished for good.
pub fn is_terminal(status: &str) -> bool {
    !matches!(status, "queued" | "running")
}

/// SSE event id of the progress event of iteration `i`.
pub fn progress_event_id(iteration: u32) -> u64 {
    4 * iteration as u64 + 3
}

/// SSE event id of the `done` event of a job whose next iteration would be `next`.
pub fn done_event_id(next: u32) -> u64 {
    4 * next as u64 + 3
}

fn transition_event_id(next: u32, status: &str) -> u64 {
    let k = match status {
        "queued" => 0,
        "running" => 1,
        _ => 2,
    };
    4 * next as u64 + k
}

/// The smallest iteration whose progress event id exceeds `event_id`.
pub fn first_iteration_after_event(event_id: u64) -> u32 {
    if event_id < 3 {
        0
    } else {
        u32::try_from((event_id - 3) / 4 + 1).unwrap_or(u32::MAX)
    }
}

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
    #[error("the store's writer has stopped")]
    WriterGone,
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
/// limit is IOERR_WRITE), 13 FULL, 14 CANTOPEN.
fn storage_cause(e: &sqlx::Error) -> Option<String> {
    match e {
        sqlx::Error::Database(db) => {
            let code: i64 = db.code().and_then(|c| c.parse().ok())?;
            let cause = match code & 0xff {
                8 => "the database is read-only",
                10 => "disk I/O error (disk full or failing)",
                13 => "disk full",
                14 => "the database file cannot be opened",
                _ => return None,
            };
            Some(format!("{cause} ({})", db.message()))
        }
        sqlx::Error::Io(e) => Some(format!("I/O error: {e}")),
        sqlx::Error::PoolTimedOut => Some("the database did not answer in time".into()),
        _ => None,
    }
}

/// How a write failed, as the writer reports it to whoever waits for it.
#[derive(Debug, Clone)]
enum WriteFailure {
    Unavailable(String),
    Conflict(String),
    Other(String),
}

impl WriteFailure {
    fn of(e: &sqlx::Error) -> WriteFailure {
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

/// The outcome of the latest write, for `/healthz`.
#[derive(Debug, Clone)]
struct WriteHealth {
    at: Instant,
    /// `Some(cause)` while writes fail for lack of storage.
    failing: Option<String>,
}

/// The latest progress of a job.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Progress {
    pub iteration: u32,
    pub cost: Option<f64>,
    pub psi_norm: Option<f64>,
    pub gamma: Option<f64>,
    pub phase: Option<SolvePhase>,
    pub mass_kg: Option<f64>,
    pub max_q_pa: Option<f64>,
}

/// A job as stored.
#[derive(Debug, Clone)]
pub struct JobRecord {
    pub id: String,
    pub name: String,
    pub problem: String,
    pub status: String,
    pub created_at: String,
    pub started_at: Option<String>,
    pub finished_at: Option<String>,
    /// The case as submitted, normalised with defaults.
    pub case: Case,
    /// Latest stored iteration, if any.
    pub progress: Option<Progress>,
    /// Final total mass, once there is a result.
    pub mass_kg: Option<f64>,
    /// Final max dynamic pressure, once there is a result.
    pub max_q_pa: Option<f64>,
    /// Why a `failed` job failed without a result (e.g. a solver panic).
    pub error: Option<String>,
    /// How many times a worker started this job (> 1 after a restart).
    pub attempts: u32,
    /// The token name that submitted (or imported) it; `local` without auth.
    pub owner: String,
    /// Markdown note (issue 13).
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
        is_terminal(&self.status)
    }
}

/// One status transition, as stored.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    pub event_id: u64,
    pub status: String,
    pub at: String,
}

/// What the writer publishes after a commit.
#[derive(Debug, Clone)]
pub enum EventKind {
    Progress(Arc<ProgressEvent>),
    Status {
        status: String,
        /// For a final status: the result without its trajectory (or null).
        result_summary: Option<Arc<Value>>,
        /// For a final status: the id of the `done` event.
        done_id: Option<u64>,
    },
}

#[derive(Debug, Clone)]
pub struct StoreEvent {
    pub job_id: Arc<str>,
    pub event_id: u64,
    pub kind: EventKind,
}

/// Filters of a job listing.
#[derive(Debug, Clone, Default)]
pub struct ListFilter {
    pub status: Option<String>,
    pub problem: Option<String>,
    /// Case-insensitive substring of the name.
    pub name: Option<String>,
    /// Jobs of this owner only.
    pub owner: Option<String>,
    /// Jobs carrying every one of these tags.
    pub tags: Vec<String>,
    /// Only the points of this study.
    pub study_id: Option<String>,
    /// Search terms, all of which must match (see [`SEARCH_TERM_MATCHES`]).
    pub search: Vec<String>,
    pub sort: JobSort,
    pub limit: u32,
    pub offset: u32,
}

/// Column the job list is ordered by; `descending` reverses it. Ties (and
/// jobs without the value, last either way) keep newest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JobSort {
    pub key: SortKey,
    pub descending: bool,
}

impl Default for JobSort {
    /// Newest first.
    fn default() -> Self {
        JobSort {
            key: SortKey::Created,
            descending: true,
        }
    }
}

/// The sortable columns of the job list (`?sort=`, `-` prefix for descending).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SortKey {
    #[default]
    Created,
    Name,
    Problem,
    Status,
    Iteration,
    MassKg,
    MaxQPa,
}

impl SortKey {
    pub const ALL: [&'static str; 7] = [
        "created",
        "name",
        "problem",
        "status",
        "iteration",
        "mass_kg",
        "max_q_pa",
    ];

    pub fn parse(s: &str) -> Option<SortKey> {
        serde_json::from_value(Value::String(s.to_string())).ok()
    }

    /// The SQL expression; a final mass or max Q falls back to the running
    /// job's latest iterate, as the list shows it.
    fn column(self) -> &'static str {
        match self {
            SortKey::Created => "seq",
            SortKey::Name => "lower(name)",
            SortKey::Problem => "problem",
            SortKey::Status => "status",
            SortKey::Iteration => "progress_iteration",
            SortKey::MassKg => "COALESCE(mass_kg, progress_mass_kg)",
            SortKey::MaxQPa => "COALESCE(max_q_pa, progress_max_q_pa)",
        }
    }
}

impl JobSort {
    /// `ORDER BY` clause: only fixed column expressions, never user text.
    fn order_by(self) -> String {
        let dir = if self.descending { "DESC" } else { "ASC" };
        match self.key {
            SortKey::Created => format!("seq {dir}"),
            k => format!("({c}) IS NULL, {c} {dir}, seq DESC", c = k.column()),
        }
    }
}

type Ack = oneshot::Sender<Result<(), WriteFailure>>;

enum WriteOp {
    Insert {
        id: String,
        case: Box<Case>,
        case_json: String,
        idempotency_key: Option<String>,
        owner: String,
        at: String,
        /// `(study id, point index)` of a study's child job.
        study: Option<(String, u32)>,
        ack: Option<Ack>,
    },
    Started {
        job_id: String,
        at: String,
    },
    Iteration {
        job_id: String,
        event: ProgressEvent,
    },
    Finish {
        job_id: String,
        status: String,
        result: Option<Box<EncodedResult>>,
        error: Option<String>,
        at: String,
        ack: Option<Ack>,
    },
    /// A one-row write that tells whether writes succeed (`/healthz`).
    Probe {
        at: String,
        ack: Option<Ack>,
    },
    Close,
}

impl WriteOp {
    fn is_iteration(&self) -> bool {
        matches!(self, WriteOp::Iteration { .. })
    }

    fn take_ack(&mut self) -> Option<Ack> {
        match self {
            WriteOp::Insert { ack, .. }
            | WriteOp::Finish { ack, .. }
            | WriteOp::Probe { ack, .. } => ack.take(),
            _ => None,
        }
    }

    fn job_id(&self) -> &str {
        match self {
            WriteOp::Insert { id, .. } => id,
            WriteOp::Started { job_id, .. }
            | WriteOp::Iteration { job_id, .. }
            | WriteOp::Finish { job_id, .. } => job_id,
            WriteOp::Probe { .. } | WriteOp::Close => "",
        }
    }
}

/// Iterations are flushed when this many are pending...
const BATCH_MAX: usize = 512;
/// ... or this long after the first one arrived.
const BATCH_LINGER: Duration = Duration::from_millis(50);

/// Handle on the database. Cheap to clone.
#[derive(Clone)]
pub struct Store {
    pool: SqlitePool,
    tx: mpsc::Sender<WriteOp>,
    events: broadcast::Sender<StoreEvent>,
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

impl Store {
    /// Open (creating if needed) and migrate the database, start the writer.
    /// Must be called inside a tokio runtime.
    pub async fn open(path: &Path) -> Result<(Store, Writer), StoreError> {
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
        sqlx::migrate!().run(&pool).await?;
        compress_legacy_results(&pool).await?;
        let (tx, rx) = mpsc::channel(8192);
        let (events, _) = broadcast::channel(4096);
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
            health,
        };
        Ok((store, Writer { tx, join }))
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
        self.tx
            .send(WriteOp::Probe {
                at: now_rfc3339(),
                ack: Some(ack),
            })
            .await
            .map_err(|_| StoreError::WriterGone)?;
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

    // ---------------------------------------------------------------- writes

    /// Store a new `queued` job owned by `local`; returns once it is committed.
    pub async fn insert_job(&self, id: &str, case: &Case) -> Result<(), StoreError> {
        self.insert_job_as(id, case, crate::team::LOCAL_OWNER, None)
            .await
    }

    /// Store a new `queued` job that is point `study.1` of study `study.0`,
    /// owned by `owner` (the study's owner).
    pub async fn insert_job_in(
        &self,
        id: &str,
        case: &Case,
        owner: &str,
        study: Option<(String, u32)>,
    ) -> Result<(), StoreError> {
        self.insert_job_full(id, case, owner, None, study).await
    }

    /// Store a new `queued` job owned by `owner`, under an idempotency key
    /// if given ([`StoreError::Conflict`] if a job already has it); returns
    /// once it is committed.
    pub async fn insert_job_as(
        &self,
        id: &str,
        case: &Case,
        owner: &str,
        idempotency_key: Option<&str>,
    ) -> Result<(), StoreError> {
        self.insert_job_full(id, case, owner, idempotency_key, None)
            .await
    }

    async fn insert_job_full(
        &self,
        id: &str,
        case: &Case,
        owner: &str,
        idempotency_key: Option<&str>,
        study: Option<(String, u32)>,
    ) -> Result<(), StoreError> {
        let case_json =
            serde_json::to_string(case).map_err(|e| StoreError::Encode(e.to_string()))?;
        let (ack, done) = oneshot::channel();
        self.tx
            .send(WriteOp::Insert {
                id: id.to_string(),
                case: Box::new(case.clone()),
                case_json,
                idempotency_key: idempotency_key.map(str::to_string),
                owner: owner.to_string(),
                at: now_rfc3339(),
                study,
                ack: Some(ack),
            })
            .await
            .map_err(|_| StoreError::WriterGone)?;
        wait_ack(done.await)
    }

    /// Mark a job `running` (from a worker thread; not waited for).
    pub fn job_started_blocking(&self, job_id: &str) -> Result<(), StoreError> {
        self.tx
            .blocking_send(WriteOp::Started {
                job_id: job_id.to_string(),
                at: now_rfc3339(),
            })
            .map_err(|_| StoreError::WriterGone)
    }

    /// Queue one iteration row for the next batch (from a worker thread).
    pub fn iteration_blocking(&self, job_id: &str, event: ProgressEvent) -> Result<(), StoreError> {
        self.tx
            .blocking_send(WriteOp::Iteration {
                job_id: job_id.to_string(),
                event,
            })
            .map_err(|_| StoreError::WriterGone)
    }

    /// Finish a job (from a worker thread); returns once committed.
    pub fn finish_blocking(
        &self,
        job_id: &str,
        status: &str,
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
        status: &str,
        result: Option<EncodedResult>,
        error: Option<String>,
    ) -> Result<(), StoreError> {
        let (ack, done) = oneshot::channel();
        self.tx
            .blocking_send(WriteOp::Finish {
                job_id: job_id.to_string(),
                status: status.to_string(),
                result: result.map(Box::new),
                error,
                at: now_rfc3339(),
                ack: Some(ack),
            })
            .map_err(|_| StoreError::WriterGone)?;
        wait_ack(done.blocking_recv())
    }

    /// Finish a job from async code (a queued job cancelled); returns once committed.
    pub async fn finish(
        &self,
        job_id: &str,
        status: &str,
        error: Option<String>,
    ) -> Result<(), StoreError> {
        let (ack, done) = oneshot::channel();
        self.tx
            .send(WriteOp::Finish {
                job_id: job_id.to_string(),
                status: status.to_string(),
                result: None,
                error,
                at: now_rfc3339(),
                ack: Some(ack),
            })
            .await
            .map_err(|_| StoreError::WriterGone)?;
        wait_ack(done.await)
    }

    /// Start-up recovery: jobs left `running` by a dead process go back to
    /// `queued`. Returns the ids of every queued job, oldest first (FIFO),
    /// and the ids of the jobs re-queued. Call before any worker starts.
    pub async fn recover(&self) -> Result<(Vec<String>, Vec<String>), StoreError> {
        let mut tx = self.pool.begin().await?;
        let running: Vec<String> =
            sqlx::query_scalar("SELECT id FROM jobs WHERE status = 'running' ORDER BY seq")
                .fetch_all(&mut *tx)
                .await?;
        let at = now_rfc3339();
        for id in &running {
            let next = next_iteration_tx(&mut tx, id).await?;
            sqlx::query("UPDATE jobs SET status = 'queued' WHERE id = ?")
                .bind(id)
                .execute(&mut *tx)
                .await?;
            sqlx::query(
                "INSERT OR REPLACE INTO transitions (job_id, event_id, status, at) VALUES (?, ?, 'queued', ?)",
            )
            .bind(id)
            .bind(transition_event_id(next, "queued") as i64)
            .bind(&at)
            .execute(&mut *tx)
            .await?;
        }
        let queued: Vec<String> =
            sqlx::query_scalar("SELECT id FROM jobs WHERE status = 'queued' ORDER BY seq")
                .fetch_all(&mut *tx)
                .await?;
        tx.commit().await?;
        Ok((queued, running))
    }

    // ----------------------------------------------------------------- reads

    /// A trivial query: is the database answering?
    pub async fn ping(&self) -> Result<(), StoreError> {
        sqlx::query("SELECT 1").execute(&self.pool).await?;
        Ok(())
    }

    /// One job, or `None` if there is no such job.
    pub async fn job(&self, id: &str) -> Result<Option<JobRecord>, StoreError> {
        let row = sqlx::query(JOB_SELECT_BY_ID)
            .bind(id)
            .fetch_optional(&self.pool)
            .await?;
        let mut job = row.map(|r| job_from_row(&r)).transpose()?;
        if let Some(j) = job.as_mut() {
            self.fill_tags(std::slice::from_mut(j)).await?;
        }
        Ok(job)
    }

    /// A page of jobs, newest first, and the number matching the filter.
    pub async fn list(&self, f: &ListFilter) -> Result<(Vec<JobRecord>, u64), StoreError> {
        let mut tags = f.tags.clone();
        tags.sort();
        tags.dedup();
        let tags_json = serde_json::to_string(&tags).unwrap_or_else(|_| "[]".into());
        let search_json = serde_json::to_string(&f.search).unwrap_or_else(|_| "[]".into());
        let list_sql = format!(
            "{} ORDER BY {} LIMIT ?4 OFFSET ?5",
            JOB_LIST.replace("TERM_MATCHES", SEARCH_TERM_MATCHES),
            f.sort.order_by()
        );
        // Built from fixed fragments only; user values are bound.
        let rows = sqlx::query(sqlx::AssertSqlSafe(list_sql))
            .bind(f.status.as_deref())
            .bind(f.problem.as_deref())
            .bind(f.name.as_deref())
            .bind(i64::from(f.limit))
            .bind(i64::from(f.offset))
            .bind(f.owner.as_deref())
            .bind(tags.len() as i64)
            .bind(&tags_json)
            .bind(ResourceKind::Job)
            .bind(f.study_id.as_deref())
            .bind(&search_json)
            .fetch_all(&self.pool)
            .await?;
        let count_sql = JOB_COUNT.replace("TERM_MATCHES", SEARCH_TERM_MATCHES);
        let total: i64 = sqlx::query_scalar(sqlx::AssertSqlSafe(count_sql))
            .bind(f.status.as_deref())
            .bind(f.problem.as_deref())
            .bind(f.name.as_deref())
            .bind(f.owner.as_deref())
            .bind(tags.len() as i64)
            .bind(&tags_json)
            .bind(ResourceKind::Job)
            .bind(f.study_id.as_deref())
            .bind(&search_json)
            .fetch_one(&self.pool)
            .await?;
        let mut jobs = rows
            .iter()
            .map(job_from_row)
            .collect::<Result<Vec<_>, _>>()?;
        self.fill_tags(&mut jobs).await?;
        Ok((jobs, total.max(0) as u64))
    }

    /// The full result of a job, typed (`None`: no such job or no result yet).
    pub async fn result(&self, id: &str) -> Result<Option<SolveResult>, StoreError> {
        match self.result_json(id).await? {
            None => Ok(None),
            Some(text) => serde_json::from_str(&text)
                .map(Some)
                .map_err(|e| StoreError::Decode(format!("result of job {id}: {e}"))),
        }
    }

    /// The full result of a job as JSON text (decompressed off the runtime).
    pub async fn result_json(&self, id: &str) -> Result<Option<String>, StoreError> {
        let row: Option<(String, Vec<u8>)> =
            sqlx::query_as("SELECT encoding, data FROM results WHERE job_id = ?")
                .bind(id)
                .fetch_optional(&self.pool)
                .await?;
        let Some((encoding, data)) = row else {
            return Ok(None);
        };
        let id = id.to_string();
        tokio::task::spawn_blocking(move || blob::decode(&id, &encoding, &data))
            .await
            .map_err(|e| StoreError::Decode(format!("decompressing a result: {e}")))?
            .map(Some)
    }

    /// Whether the job has a stored result.
    pub async fn has_result(&self, id: &str) -> Result<bool, StoreError> {
        let n: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM results WHERE job_id = ?")
            .bind(id)
            .fetch_one(&self.pool)
            .await?;
        Ok(n > 0)
    }

    /// The result without its trajectory, as JSON (`None` if there is none),
    /// from its own column: the cost does not grow with the result.
    pub async fn result_summary(&self, id: &str) -> Result<Option<Value>, StoreError> {
        let text: Option<String> =
            sqlx::query_scalar("SELECT summary_json FROM results WHERE job_id = ?")
                .bind(id)
                .fetch_optional(&self.pool)
                .await?;
        text.map(|t| {
            serde_json::from_str(&t)
                .map_err(|e| StoreError::Decode(format!("result summary of job {id}: {e}")))
        })
        .transpose()
    }

    /// The job submitted under this idempotency key, if any.
    pub async fn job_by_idempotency_key(&self, key: &str) -> Result<Option<JobRecord>, StoreError> {
        let row = sqlx::query(JOB_SELECT_BY_KEY)
            .bind(key)
            .fetch_optional(&self.pool)
            .await?;
        row.map(|r| job_from_row(&r)).transpose()
    }

    /// Stored iterations with number `> after`, in order, at most `limit`.
    pub async fn iterations(
        &self,
        id: &str,
        after: Option<u32>,
        limit: u32,
    ) -> Result<Vec<ProgressEvent>, StoreError> {
        let after = after.map_or(-1, i64::from);
        let rows = sqlx::query(
            "SELECT iteration, cost, mass_kg, penalty, psi_norm, gamma, step_scale,
                    cone_half_angle_deg, parachute_diameter_m, switch_time_s, max_q_pa, phase
             FROM iterations WHERE job_id = ? AND iteration > ? ORDER BY iteration LIMIT ?",
        )
        .bind(id)
        .bind(after)
        .bind(i64::from(limit))
        .fetch_all(&self.pool)
        .await?;
        rows.iter().map(progress_from_row).collect()
    }

    /// The last stored iteration of a job.
    pub async fn last_iteration(&self, id: &str) -> Result<Option<ProgressEvent>, StoreError> {
        let row = sqlx::query(
            "SELECT iteration, cost, mass_kg, penalty, psi_norm, gamma, step_scale,
                    cone_half_angle_deg, parachute_diameter_m, switch_time_s, max_q_pa, phase
             FROM iterations WHERE job_id = ? ORDER BY iteration DESC LIMIT 1",
        )
        .bind(id)
        .fetch_optional(&self.pool)
        .await?;
        row.as_ref().map(progress_from_row).transpose()
    }

    /// One past the job's last stored iteration (0 if none).
    pub async fn next_iteration(&self, id: &str) -> Result<u32, StoreError> {
        let n: i64 = sqlx::query_scalar(
            "SELECT COALESCE(MAX(iteration) + 1, 0) FROM iterations WHERE job_id = ?",
        )
        .bind(id)
        .fetch_one(&self.pool)
        .await?;
        Ok(u32::try_from(n).unwrap_or(u32::MAX))
    }

    /// The job's status transitions with event id `> after`, in order.
    pub async fn transitions(
        &self,
        id: &str,
        after: Option<u64>,
    ) -> Result<Vec<Transition>, StoreError> {
        let after = after.map_or(-1, |a| i64::try_from(a).unwrap_or(i64::MAX));
        let rows = sqlx::query(
            "SELECT event_id, status, at FROM transitions WHERE job_id = ? AND event_id > ? ORDER BY event_id",
        )
        .bind(id)
        .bind(after)
        .fetch_all(&self.pool)
        .await?;
        Ok(rows
            .iter()
            .map(|r| Transition {
                event_id: r.get::<i64, _>(0).max(0) as u64,
                status: r.get(1),
                at: r.get(2),
            })
            .collect())
    }

    /// The job's latest status transition.
    pub async fn last_transition(&self, id: &str) -> Result<Option<Transition>, StoreError> {
        let row = sqlx::query(
            "SELECT event_id, status, at FROM transitions WHERE job_id = ? ORDER BY event_id DESC LIMIT 1",
        )
        .bind(id)
        .fetch_optional(&self.pool)
        .await?;
        Ok(row.map(|r| Transition {
            event_id: r.get::<i64, _>(0).max(0) as u64,
            status: r.get(1),
            at: r.get(2),
        }))
    }

    /// Total database size in bytes (main file pages, excluding the WAL).
    pub async fn database_bytes(&self) -> Result<u64, StoreError> {
        let pages: i64 = sqlx::query_scalar("PRAGMA page_count")
            .fetch_one(&self.pool)
            .await?;
        let size: i64 = sqlx::query_scalar("PRAGMA page_size")
            .fetch_one(&self.pool)
            .await?;
        Ok((pages * size).max(0) as u64)
    }

    /// Number of stored iteration rows.
    pub async fn iteration_count(&self) -> Result<u64, StoreError> {
        let n: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM iterations")
            .fetch_one(&self.pool)
            .await?;
        Ok(n.max(0) as u64)
    }
}

fn wait_ack<E>(r: Result<Result<(), WriteFailure>, E>) -> Result<(), StoreError> {
    match r {
        Ok(Ok(())) => Ok(()),
        Ok(Err(WriteFailure::Unavailable(cause))) => Err(StoreError::Unavailable { cause }),
        Ok(Err(WriteFailure::Conflict(msg))) => Err(StoreError::Conflict(msg)),
        Ok(Err(WriteFailure::Other(msg))) => Err(StoreError::Write(msg)),
        Err(_) => Err(StoreError::WriterGone),
    }
}

/// Compress the results a server before migration 0002 stored as plain JSON
/// (their summaries were filled by the migration). Once, at start-up.
async fn compress_legacy_results(pool: &SqlitePool) -> Result<(), StoreError> {
    loop {
        let rows: Vec<(String, Vec<u8>)> =
            sqlx::query_as("SELECT job_id, data FROM results WHERE encoding = 'json' LIMIT 32")
                .fetch_all(pool)
                .await?;
        if rows.is_empty() {
            return Ok(());
        }
        let mut tx = pool.begin().await?;
        for (job_id, data) in rows {
            let packed = blob::compress_json(&data)?;
            sqlx::query("UPDATE results SET encoding = 'deflate', data = ? WHERE job_id = ?")
                .bind(packed)
                .bind(&job_id)
                .execute(&mut *tx)
                .await?;
        }
        tx.commit().await?;
    }
}

// Deleted jobs (issue 13) are invisible to every read until `edlopt gc`
// purges them.
const JOB_SELECT_BY_ID: &str = "SELECT id, name, problem, status, created_at, started_at, finished_at, case_json,
     progress_iteration, progress_cost, progress_psi_norm, progress_gamma, mass_kg, max_q_pa, error, attempts,
     owner, note, annotation_version, source_json, study_id, study_index,
     progress_phase, progress_mass_kg, progress_max_q_pa
     FROM jobs WHERE id = ? AND deleted_at IS NULL";

const JOB_SELECT_BY_KEY: &str = "SELECT id, name, problem, status, created_at, started_at, finished_at, case_json,
     progress_iteration, progress_cost, progress_psi_norm, progress_gamma, mass_kg, max_q_pa, error, attempts,
     owner, note, annotation_version, source_json, study_id, study_index,
     progress_phase, progress_mass_kg, progress_max_q_pa
     FROM jobs WHERE idempotency_key = ?";

const JOB_LIST: &str = "SELECT id, name, problem, status, created_at, started_at, finished_at, case_json,
     progress_iteration, progress_cost, progress_psi_norm, progress_gamma, mass_kg, max_q_pa, error, attempts,
     owner, note, annotation_version, source_json, study_id, study_index,
     progress_phase, progress_mass_kg, progress_max_q_pa
     FROM jobs
     WHERE (?1 IS NULL OR status = ?1) AND (?2 IS NULL OR problem = ?2)
       AND (?3 IS NULL OR instr(lower(name), lower(?3)) > 0)
       AND deleted_at IS NULL AND (?6 IS NULL OR owner = ?6)
       AND (?7 = 0 OR (SELECT COUNT(*) FROM tags t WHERE t.kind = ?9 AND t.resource_id = jobs.id
                        AND t.tag IN (SELECT value FROM json_each(?8))) = ?7)
       AND (?10 IS NULL OR study_id = ?10)
       AND NOT EXISTS (SELECT 1 FROM json_each(?11) term WHERE NOT (TERM_MATCHES))";

const JOB_COUNT: &str = "SELECT COUNT(*) FROM jobs
     WHERE (?1 IS NULL OR status = ?1) AND (?2 IS NULL OR problem = ?2)
       AND (?3 IS NULL OR instr(lower(name), lower(?3)) > 0)
       AND deleted_at IS NULL AND (?4 IS NULL OR owner = ?4)
       AND (?5 = 0 OR (SELECT COUNT(*) FROM tags t WHERE t.kind = ?7 AND t.resource_id = jobs.id
                        AND t.tag IN (SELECT value FROM json_each(?6))) = ?5)
       AND (?8 IS NULL OR study_id = ?8)
       AND NOT EXISTS (SELECT 1 FROM json_each(?9) term WHERE NOT (TERM_MATCHES))";

/// What one search term of the job list matches (case-insensitive; columns
/// qualified, as `json_each` has an `id` of its own): a
/// substring of the name, a prefix of the id, a substring of the problem or
/// of the wind profile or direction, or, as a number, a Q bound (Pa) of
/// either phase.
pub const SEARCH_TERM_MATCHES: &str = "instr(lower(jobs.name), lower(term.value)) > 0
       OR substr(jobs.id, 1, length(term.value)) = lower(term.value)
       OR instr(jobs.problem, lower(term.value)) > 0
       OR instr(lower(COALESCE(json_extract(jobs.case_json, '$.wind.profile'), '')), lower(term.value)) > 0
       OR instr(lower(COALESCE(json_extract(jobs.case_json, '$.wind.direction'), '')), lower(term.value)) > 0
       OR (json_extract(jobs.case_json, '$.constraints.q_max_pa') IS NOT NULL
           AND printf('%g', json_extract(jobs.case_json, '$.constraints.q_max_pa')) = term.value)
       OR (json_extract(jobs.case_json, '$.constraints.q_max_parachute_pa') IS NOT NULL
           AND printf('%g', json_extract(jobs.case_json, '$.constraints.q_max_parachute_pa')) = term.value)";

fn job_from_row(r: &SqliteRow) -> Result<JobRecord, StoreError> {
    let id: String = r.get(0);
    let case_json: String = r.get(7);
    let case: Case = serde_json::from_str(&case_json)
        .map_err(|e| StoreError::Decode(format!("case of job {id}: {e}")))?;
    let progress = r.get::<Option<i64>, _>(8).map(|it| Progress {
        iteration: u32::try_from(it).unwrap_or(0),
        cost: r.get(9),
        psi_norm: r.get(10),
        gamma: r.get(11),
        // Rows from before migration 0005 have no phase: shown as unknown.
        phase: r.get::<Option<String>, _>(22).and_then(|p| p.parse().ok()),
        mass_kg: r.get(23),
        max_q_pa: r.get(24),
    });
    Ok(JobRecord {
        id,
        name: r.get(1),
        problem: r.get(2),
        status: r.get(3),
        created_at: r.get(4),
        started_at: r.get(5),
        finished_at: r.get(6),
        case,
        progress,
        mass_kg: r.get(12),
        max_q_pa: r.get(13),
        error: r.get(14),
        attempts: u32::try_from(r.get::<i64, _>(15)).unwrap_or(0),
        owner: r.get(16),
        note: r.get(17),
        annotation_version: u32::try_from(r.get::<i64, _>(18)).unwrap_or(0),
        tags: Vec::new(),
        source: r
            .get::<Option<String>, _>(19)
            .and_then(|s| serde_json::from_str(&s).ok()),
        study_id: r.get(20),
        study_index: r
            .get::<Option<i64>, _>(21)
            .and_then(|i| u32::try_from(i).ok()),
    })
}

fn nan_if_null(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

fn progress_from_row(r: &SqliteRow) -> Result<ProgressEvent, StoreError> {
    let phase: String = r.get(11);
    let phase = phase
        .parse()
        .map_err(|e: crate::result::UnknownPhase| StoreError::Decode(e.to_string()))?;
    Ok(ProgressEvent {
        iteration: u32::try_from(r.get::<i64, _>(0)).unwrap_or(0),
        cost: nan_if_null(r.get(1)),
        mass_kg: nan_if_null(r.get(2)),
        penalty: nan_if_null(r.get(3)),
        psi_norm: nan_if_null(r.get(4)),
        gamma: nan_if_null(r.get(5)),
        step_scale: nan_if_null(r.get(6)),
        design: DesignOut {
            cone_half_angle_deg: nan_if_null(r.get(7)),
            parachute_diameter_m: r.get(8),
            switch_time_s: r.get(9),
        },
        max_q_pa: nan_if_null(r.get(10)),
        phase,
    })
}

async fn next_iteration_tx(tx: &mut Transaction<'_, Sqlite>, id: &str) -> Result<u32, sqlx::Error> {
    let n: i64 = sqlx::query_scalar(
        "SELECT COALESCE(MAX(iteration) + 1, 0) FROM iterations WHERE job_id = ?",
    )
    .bind(id)
    .fetch_one(&mut **tx)
    .await?;
    Ok(u32::try_from(n).unwrap_or(u32::MAX))
}

/// Finite values only: SQLite turns NaN into NULL anyway; keep infinities as NULL too.
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

async fn writer_loop(
    pool: SqlitePool,
    mut rx: mpsc::Receiver<WriteOp>,
    events: broadcast::Sender<StoreEvent>,
    health: Arc<Mutex<WriteHealth>>,
) {
    let mut buf: Vec<WriteOp> = Vec::with_capacity(BATCH_MAX);
    let mut closing = false;
    while !closing {
        if rx.recv_many(&mut buf, BATCH_MAX).await == 0 {
            break;
        }
        // Only iteration rows pending: linger a little to batch more of them.
        if buf.iter().all(WriteOp::is_iteration) {
            let deadline = tokio::time::Instant::now() + BATCH_LINGER;
            while buf.len() < BATCH_MAX && buf.iter().all(WriteOp::is_iteration) {
                let room = BATCH_MAX - buf.len();
                tokio::select! {
                    n = rx.recv_many(&mut buf, room) => if n == 0 { break },
                    _ = tokio::time::sleep_until(deadline) => break,
                }
            }
        }
        if let Some(pos) = buf.iter().position(|op| matches!(op, WriteOp::Close)) {
            closing = true;
            buf.truncate(pos);
        }
        let ops = std::mem::take(&mut buf);
        apply_batch(&pool, ops, &events, &health).await;
    }
    // Drain whatever was sent after Close, if anything.
    rx.close();
    let mut rest = Vec::new();
    while let Ok(op) = rx.try_recv() {
        if !matches!(op, WriteOp::Close) {
            rest.push(op);
        }
    }
    if !rest.is_empty() {
        apply_batch(&pool, rest, &events, &health).await;
    }
}

/// Apply `ops` in one transaction; if that fails, apply them one by one, so
/// that one bad operation does not take the rest of its batch down with it.
async fn apply_batch(
    pool: &SqlitePool,
    mut ops: Vec<WriteOp>,
    events: &broadcast::Sender<StoreEvent>,
    health: &Mutex<WriteHealth>,
) {
    if ops.is_empty() {
        return;
    }
    let acks: Vec<Option<Ack>> = ops.iter_mut().map(WriteOp::take_ack).collect();
    let note = |r: &Result<Vec<StoreEvent>, sqlx::Error>| {
        // A commit proves the storage works; a storage-class failure proves
        // it does not; any other failure (a bad row) says nothing about it.
        let failing = match r {
            Ok(_) => None,
            Err(e) => match storage_cause(e) {
                Some(cause) => Some(cause),
                None => return,
            },
        };
        let mut h = health.lock().unwrap_or_else(|p| p.into_inner());
        if h.failing.is_some() && failing.is_none() {
            tracing::info!("storage writable again");
        }
        *h = WriteHealth {
            at: Instant::now(),
            failing,
        };
    };
    let first = try_apply(pool, &ops).await;
    note(&first);
    match first {
        Ok(published) => {
            tracing::trace!(ops = ops.len(), "batch committed");
            publish(events, published, acks);
        }
        Err(e) if ops.len() == 1 => {
            tracing::error!(job_id = ops[0].job_id(), error = %e, "write failed; rolled back");
            nack(acks, &e);
        }
        Err(e) if storage_cause(&e).is_some() => {
            // The storage, not an operation, failed: one by one would fail the same way.
            tracing::error!(ops = ops.len(), error = %e, "write batch failed: storage unavailable; rolled back");
            nack(acks, &e);
        }
        Err(e) => {
            tracing::warn!(ops = ops.len(), error = %e, "write batch failed; retrying its operations one by one");
            for (op, ack) in ops.iter().zip(acks) {
                let r = try_apply(pool, std::slice::from_ref(op)).await;
                note(&r);
                match r {
                    Ok(published) => publish(events, published, vec![ack]),
                    Err(e) => {
                        tracing::error!(job_id = op.job_id(), error = %e, "write failed; rolled back");
                        nack(vec![ack], &e);
                    }
                }
            }
        }
    }
}

fn publish(
    events: &broadcast::Sender<StoreEvent>,
    published: Vec<StoreEvent>,
    acks: Vec<Option<Ack>>,
) {
    for ev in published {
        let _ = events.send(ev);
    }
    for ack in acks.into_iter().flatten() {
        let _ = ack.send(Ok(()));
    }
}

fn nack(acks: Vec<Option<Ack>>, e: &sqlx::Error) {
    let failure = WriteFailure::of(e);
    for ack in acks.into_iter().flatten() {
        let _ = ack.send(Err(failure.clone()));
    }
}

async fn try_apply(pool: &SqlitePool, ops: &[WriteOp]) -> Result<Vec<StoreEvent>, sqlx::Error> {
    let mut published: Vec<StoreEvent> = Vec::with_capacity(ops.len());
    {
        // IMMEDIATE: take the write lock first (waiting up to the busy
        // timeout), so that a commit by another connection (the studies
        // coordinator) between this batch's first read and first write
        // cannot fail it with SQLITE_BUSY_SNAPSHOT.
        let mut tx = pool.begin_with("BEGIN IMMEDIATE").await?;
        let mut last_progress: HashMap<String, ProgressEvent> = HashMap::new();
        for op in ops {
            match op {
                WriteOp::Insert {
                    id,
                    case,
                    case_json,
                    idempotency_key,
                    owner,
                    at,
                    study,
                    ..
                } => {
                    sqlx::query(
                        "INSERT INTO jobs (id, name, problem, status, case_json, warm_start_job_id, created_at,
                           idempotency_key, owner, study_id, study_index)
                         VALUES (?, ?, ?, 'queued', ?, ?, ?, ?, ?, ?, ?)",
                    )
                    .bind(id)
                    .bind(&case.name)
                    .bind(case.problem.as_str())
                    .bind(case_json)
                    .bind(case.warm_start.as_ref().map(|w| w.job_id.clone()))
                    .bind(at)
                    .bind(idempotency_key)
                    .bind(owner)
                    .bind(study.as_ref().map(|s| s.0.clone()))
                    .bind(study.as_ref().map(|s| i64::from(s.1)))
                    .execute(&mut *tx)
                    .await?;
                    team::record_tx(
                        &mut tx,
                        ResourceKind::Job,
                        id,
                        at,
                        owner,
                        Action::Submit,
                        None,
                    )
                    .await?;
                    sqlx::query(
                        "INSERT INTO transitions (job_id, event_id, status, at) VALUES (?, 0, 'queued', ?)",
                    )
                    .bind(id)
                    .bind(at)
                    .execute(&mut *tx)
                    .await?;
                    published.push(StoreEvent {
                        job_id: id.as_str().into(),
                        event_id: 0,
                        kind: EventKind::Status {
                            status: "queued".into(),
                            result_summary: None,
                            done_id: None,
                        },
                    });
                }
                WriteOp::Started { job_id, at } => {
                    let next = next_iteration_tx(&mut tx, job_id).await?;
                    sqlx::query(
                        "UPDATE jobs SET status = 'running', started_at = ?, finished_at = NULL,
                         attempts = attempts + 1 WHERE id = ?",
                    )
                    .bind(at)
                    .bind(job_id)
                    .execute(&mut *tx)
                    .await?;
                    let event_id = transition_event_id(next, "running");
                    sqlx::query(
                        "INSERT OR REPLACE INTO transitions (job_id, event_id, status, at) VALUES (?, ?, 'running', ?)",
                    )
                    .bind(job_id)
                    .bind(event_id as i64)
                    .bind(at)
                    .execute(&mut *tx)
                    .await?;
                    published.push(StoreEvent {
                        job_id: job_id.as_str().into(),
                        event_id,
                        kind: EventKind::Status {
                            status: "running".into(),
                            result_summary: None,
                            done_id: None,
                        },
                    });
                }
                WriteOp::Iteration { job_id, event } => {
                    let e = event;
                    sqlx::query(
                        "INSERT OR REPLACE INTO iterations (job_id, iteration, cost, mass_kg, penalty, psi_norm,
                           gamma, step_scale, cone_half_angle_deg, parachute_diameter_m, switch_time_s,
                           max_q_pa, phase)
                         VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    )
                    .bind(job_id)
                    .bind(i64::from(e.iteration))
                    .bind(finite(e.cost))
                    .bind(finite(e.mass_kg))
                    .bind(finite(e.penalty))
                    .bind(finite(e.psi_norm))
                    .bind(finite(e.gamma))
                    .bind(finite(e.step_scale))
                    .bind(finite(e.design.cone_half_angle_deg))
                    .bind(e.design.parachute_diameter_m.and_then(finite))
                    .bind(e.design.switch_time_s.and_then(finite))
                    .bind(finite(e.max_q_pa))
                    .bind(e.phase.as_str())
                    .execute(&mut *tx)
                    .await?;
                    published.push(StoreEvent {
                        job_id: job_id.as_str().into(),
                        event_id: progress_event_id(e.iteration),
                        kind: EventKind::Progress(Arc::new(event.clone())),
                    });
                    last_progress.insert(job_id.clone(), event.clone());
                }
                WriteOp::Finish {
                    job_id,
                    status,
                    result,
                    error,
                    at,
                    ..
                } => {
                    let next = next_iteration_tx(&mut tx, job_id).await?;
                    let (mass, max_q) = match &result {
                        Some(r) => (r.mass_kg, r.max_q_pa),
                        None => (None, None),
                    };
                    sqlx::query(
                        "UPDATE jobs SET status = ?, finished_at = ?, mass_kg = ?, max_q_pa = ?, error = ?
                         WHERE id = ?",
                    )
                    .bind(status)
                    .bind(at)
                    .bind(mass)
                    .bind(max_q)
                    .bind(error)
                    .bind(job_id)
                    .execute(&mut *tx)
                    .await?;
                    let mut summary = None;
                    if let Some(r) = &result {
                        sqlx::query(
                            "INSERT OR REPLACE INTO results (job_id, encoding, data, summary_json)
                             VALUES (?, ?, ?, ?)",
                        )
                        .bind(job_id)
                        .bind(blob::DEFLATE)
                        .bind(&r.data)
                        .bind(&r.summary_json)
                        .execute(&mut *tx)
                        .await?;
                        summary = Some(r.summary.clone());
                    }
                    let event_id = transition_event_id(next, status);
                    sqlx::query(
                        "INSERT OR REPLACE INTO transitions (job_id, event_id, status, at) VALUES (?, ?, ?, ?)",
                    )
                    .bind(job_id)
                    .bind(event_id as i64)
                    .bind(status)
                    .bind(at)
                    .execute(&mut *tx)
                    .await?;
                    published.push(StoreEvent {
                        job_id: job_id.as_str().into(),
                        event_id,
                        kind: EventKind::Status {
                            status: status.clone(),
                            result_summary: summary,
                            done_id: Some(done_event_id(next)),
                        },
                    });
                }
                WriteOp::Probe { at, .. } => {
                    sqlx::query("INSERT OR REPLACE INTO health (id, at) VALUES (1, ?)")
                        .bind(at)
                        .execute(&mut *tx)
                        .await?;
                }
                WriteOp::Close => {}
            }
        }
        for (job_id, e) in &last_progress {
            sqlx::query(
                "UPDATE jobs SET progress_iteration = ?, progress_cost = ?, progress_psi_norm = ?,
                 progress_gamma = ?, progress_phase = ?, progress_mass_kg = ?, progress_max_q_pa = ?
                 WHERE id = ? AND (progress_iteration IS NULL OR progress_iteration <= ?)",
            )
            .bind(i64::from(e.iteration))
            .bind(finite(e.cost))
            .bind(finite(e.psi_norm))
            .bind(finite(e.gamma))
            .bind(e.phase.as_str())
            .bind(finite(e.mass_kg))
            .bind(finite(e.max_q_pa))
            .bind(job_id)
            .bind(i64::from(e.iteration))
            .execute(&mut *tx)
            .await?;
        }
        tx.commit().await?;
    }
    Ok(published)
}

/// The current UTC time as RFC 3339 with milliseconds, e.g. `2026-12-13T02:31:59.123Z`.
pub fn now_rfc3339() -> String {
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default();
    format_rfc3339(now.as_secs() as i64, now.subsec_millis())
}

pub(crate) fn format_rfc3339(secs: i64, millis: u32) -> String {
    let days = secs.div_euclid(86_400);
    let sod = secs.rem_euclid(86_400);
    // Howard Hinnant's civil_from_days.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = if m <= 2 { y + 1 } else { y };
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}.{millis:03}Z",
        sod / 3600,
        (sod / 60) % 60,
        sod % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn event(i: u32) -> ProgressEvent {
        ProgressEvent {
            iteration: i,
            cost: 1.0,
            mass_kg: 1.0,
            penalty: 0.0,
            psi_norm: 1.0,
            gamma: 1.0,
            step_scale: 1.0,
            design: DesignOut {
                cone_half_angle_deg: 20.0,
                parachute_diameter_m: Some(17.0),
                switch_time_s: Some(-17.7),
            },
            max_q_pa: f64::INFINITY,
            phase: crate::result::SolvePhase::Cost,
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
            .finish_blocking("good", "converged", None, None)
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
            (j.status.as_str(), j.progress.map(|p| p.iteration)),
            ("converged", Some(1))
        );
        // Transitions got the documented event ids: queued 0, final 4n+2 with n = 2.
        let t = rt.block_on(store.transitions("good", None)).unwrap();
        assert_eq!(
            t.iter()
                .map(|t| (t.event_id, t.status.as_str()))
                .collect::<Vec<_>>(),
            [(0, "queued"), (10, "converged")]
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
            include_str!("../../migrations/0001_jobs.sql"),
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
                sqlx::query_scalar("SELECT encoding FROM results WHERE job_id = 'old'")
                    .fetch_one(&store.pool),
            )
            .unwrap();
        assert_eq!(encoding, "deflate", "compressed at the first start");
        rt.block_on(writer.close());
    }

    #[test]
    fn rfc3339_formatting() {
        assert_eq!(format_rfc3339(0, 0), "1970-01-01T00:00:00.000Z");
        assert_eq!(format_rfc3339(951_782_400, 5), "2000-02-29T00:00:00.005Z");
        assert_eq!(
            format_rfc3339(1_796_960_000 + 3_661, 999),
            "2026-12-11T04:34:21.999Z"
        );
    }

    #[test]
    fn event_ids_are_ordered() {
        assert!(transition_event_id(0, "queued") < transition_event_id(0, "running"));
        assert!(transition_event_id(0, "running") < progress_event_id(0));
        assert!(progress_event_id(0) < transition_event_id(1, "converged"));
        assert!(progress_event_id(4) < transition_event_id(5, "queued"));
        assert!(transition_event_id(5, "cancelled") < done_event_id(5));
        for k in 0..40u64 {
            let first = first_iteration_after_event(k);
            assert!(progress_event_id(first) > k);
            if first > 0 {
                assert!(progress_event_id(first - 1) <= k);
            }
        }
    }
}
