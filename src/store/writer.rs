//! The writer task. Every job write goes through it, fed by a channel:
//! consecutive operations are applied in order, batched into one
//! transaction, and only once that transaction has committed are they
//! acknowledged and published on the store's broadcast. So an event a
//! subscriber sees is always already in the database, which is what makes
//! SSE resume gap-free.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use tokio::sync::{broadcast, mpsc, oneshot};

use super::admission::{Admitter, QueueLimits};
use super::claim::{Lease, fence_holds};
use super::db::{Pool, Tx, on_tx};
use super::error::{WriteFailure, storage_cause};
use super::events::{EventKind, StoreEvent, done_event_id, progress_event_id};
use super::jobs::{
    EVENTS_CHANNEL, NewJob, insert_iteration_tx, insert_queued_tx, insert_result_tx,
    insert_transition, lock_job_tx, next_iteration_tx, notify_tx, update_progress_tx,
};
use super::{EncodedResult, StoreError};
use crate::case::JobCase;
use crate::result::ProgressEvent;
use crate::status::JobStatus;

pub(crate) type Ack = oneshot::Sender<Result<(), WriteFailure>>;

pub(crate) enum WriteOp {
    Insert {
        id: String,
        case: Box<JobCase>,
        case_json: String,
        idempotency_key: Option<String>,
        owner: String,
        at: String,
        /// `(study id, point index)` of a study's child job.
        study: Option<(String, u32)>,
        /// Admitted only within these (else the ack says
        /// [`WriteFailure::Refused`]).
        limits: QueueLimits,
        ack: Option<Ack>,
    },
    Iteration {
        job_id: String,
        event: ProgressEvent,
        /// The run that computed it: stored only while its lease holds.
        lease: Option<Box<Lease>>,
    },
    Finish {
        job_id: String,
        status: JobStatus,
        result: Option<Box<EncodedResult>>,
        error: Option<String>,
        at: String,
        /// The run that ends: stored only while its lease holds (else the
        /// ack says [`WriteFailure::LeaseLost`]). `None`: a cancel, any run.
        lease: Option<Box<Lease>>,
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

    fn is_insert(&self) -> bool {
        matches!(self, WriteOp::Insert { .. })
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
            WriteOp::Iteration { job_id, .. } | WriteOp::Finish { job_id, .. } => job_id,
            WriteOp::Probe { .. } | WriteOp::Close => "",
        }
    }
}

/// The outcome of the latest write, for `/healthz`.
#[derive(Debug, Clone)]
pub(crate) struct WriteHealth {
    pub(crate) at: Instant,
    /// `Some(cause)` while writes fail for lack of storage.
    pub(crate) failing: Option<String>,
}

/// Iterations are flushed when this many are pending...
const BATCH_MAX: usize = 512;
/// ... or this long after the first one arrived.
const BATCH_LINGER: Duration = Duration::from_millis(50);

/// What a waiting caller gets from its ack.
pub(crate) fn wait_ack<E>(r: Result<Result<(), WriteFailure>, E>) -> Result<(), StoreError> {
    match r {
        Ok(Ok(())) => Ok(()),
        Ok(Err(f)) => Err(f.into()),
        Err(_) => Err(StoreError::WriterGone),
    }
}

pub(crate) async fn writer_loop(
    pool: Pool,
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
    pool: &Pool,
    mut ops: Vec<WriteOp>,
    events: &broadcast::Sender<StoreEvent>,
    health: &Mutex<WriteHealth>,
) {
    if ops.is_empty() {
        return;
    }
    let acks: Vec<Option<Ack>> = ops.iter_mut().map(WriteOp::take_ack).collect();
    let note = |r: &Result<Applied, sqlx::Error>| {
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
        Ok(applied) => {
            tracing::trace!(ops = ops.len(), "batch committed");
            publish(events, applied, acks);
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
                    Ok(applied) => publish(events, applied, vec![ack]),
                    Err(e) => {
                        tracing::error!(job_id = op.job_id(), error = %e, "write failed; rolled back");
                        nack(vec![ack], &e);
                    }
                }
            }
        }
    }
}

/// What a committed batch did.
struct Applied {
    /// Events to publish, in order.
    published: Vec<StoreEvent>,
    /// Positions (in the batch) of the operations that were refused (a
    /// fence that did not hold, an insert not admitted), and why.
    refused: Vec<(usize, WriteFailure)>,
}

fn publish(events: &broadcast::Sender<StoreEvent>, applied: Applied, acks: Vec<Option<Ack>>) {
    for ev in applied.published {
        let _ = events.send(ev);
    }
    let mut refused = applied.refused.into_iter().peekable();
    for (k, ack) in acks.into_iter().enumerate() {
        let outcome = match refused.next_if(|(at, _)| *at == k) {
            Some((_, why)) => Err(why),
            None => Ok(()),
        };
        if let Some(ack) = ack {
            let _ = ack.send(outcome);
        }
    }
}

fn nack(acks: Vec<Option<Ack>>, e: &sqlx::Error) {
    let failure = WriteFailure::of(e);
    for ack in acks.into_iter().flatten() {
        let _ = ack.send(Err(failure.clone()));
    }
}

pub(crate) fn status_event(job_id: &str, event_id: u64, status: JobStatus) -> StoreEvent {
    StoreEvent {
        job_id: job_id.into(),
        event_id,
        kind: EventKind::Status {
            status,
            result_summary: None,
            done_id: None,
        },
    }
}

/// Finite values only: SQLite turns NaN into NULL anyway; keep infinities as NULL too.
pub(crate) fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// Whether a fenced operation may write, checked once per job and batch
/// (`holds` caches it; a finish of the job forgets it). Refusal stops the run.
async fn fenced_ok<'a>(
    tx: &mut Tx,
    holds: &mut HashMap<&'a str, bool>,
    job_id: &'a str,
    lease: Option<&Lease>,
) -> Result<bool, sqlx::Error> {
    let Some(lease) = lease else {
        return Ok(true);
    };
    let ok = match holds.get(job_id) {
        Some(&ok) => ok,
        None => {
            let ok = fence_holds(tx, lease).await?;
            holds.insert(job_id, ok);
            ok
        }
    };
    if !ok {
        lease.refuse();
    }
    Ok(ok)
}

async fn try_apply(pool: &Pool, ops: &[WriteOp]) -> Result<Applied, sqlx::Error> {
    let mut published: Vec<StoreEvent> = Vec::with_capacity(ops.len());
    let mut refused = Vec::new();
    let mut tx = pool.begin_write().await?;
    let mut last_progress: HashMap<&str, &ProgressEvent> = HashMap::new();
    let mut holds: HashMap<&str, bool> = HashMap::new();
    let mut admitter = Admitter::default();
    if ops.iter().any(WriteOp::is_insert) {
        // Before any row lock of this transaction (see `admission`).
        admitter.lock(&mut tx).await?;
    }
    for (k, op) in ops.iter().enumerate() {
        match op {
            WriteOp::Insert {
                id,
                case,
                case_json,
                idempotency_key,
                owner,
                at,
                study,
                limits,
                ..
            } => {
                if let Err(refusal) = admitter.admit(&mut tx, owner, 1, limits).await? {
                    refused.push((k, WriteFailure::Refused(refusal)));
                    continue;
                }
                let job = NewJob {
                    id,
                    case,
                    owner,
                    idempotency_key: idempotency_key.as_deref(),
                    study: study.as_ref().map(|(s, i)| (s.as_str(), *i)),
                };
                let event_id = insert_queued_tx(&mut tx, &job, case_json, at).await?;
                published.push(status_event(id, event_id, JobStatus::Queued));
            }
            WriteOp::Iteration {
                job_id,
                event: e,
                lease,
            } => {
                if !fenced_ok(&mut tx, &mut holds, job_id, lease.as_deref()).await? {
                    continue;
                }
                insert_iteration_tx(&mut tx, job_id, e).await?;
                published.push(StoreEvent {
                    job_id: job_id.as_str().into(),
                    event_id: progress_event_id(e.iteration),
                    kind: EventKind::Progress(Arc::new(e.clone())),
                });
                last_progress.insert(job_id, e);
            }
            WriteOp::Finish {
                job_id,
                status,
                result,
                error,
                at,
                lease,
                ..
            } => {
                if lease.is_some() {
                    // The fence check locks the row (and a cached one did).
                    if !fenced_ok(&mut tx, &mut holds, job_id, lease.as_deref()).await? {
                        refused.push((k, WriteFailure::LeaseLost));
                        continue;
                    }
                } else {
                    lock_job_tx(&mut tx, job_id).await?;
                }
                holds.remove(job_id.as_str());
                let next = next_iteration_tx(&mut tx, job_id).await?;
                let (mass, max_q, objective) = match &result {
                    Some(r) => (r.mass_kg, r.max_q_pa, r.objective_value),
                    None => (None, None, None),
                };
                on_tx!(&mut tx, c => sqlx::query(
                    "UPDATE jobs SET status = $1, finished_at = $2, mass_kg = $3, max_q_pa = $4,
                       objective_value = $5, error = $6,
                       lease_owner = NULL, lease_expires_at = NULL, cancel_requested_at = NULL
                     WHERE id = $7",
                )
                .bind(status)
                .bind(at)
                .bind(mass)
                .bind(max_q)
                .bind(objective)
                .bind(error)
                .bind(job_id)
                .execute(&mut *c)
                .await.map(|r| r.rows_affected()))?;
                let mut summary = None;
                if let Some(r) = &result {
                    insert_result_tx(&mut tx, job_id, r).await?;
                    summary = Some(r.summary.clone());
                }
                let event_id = insert_transition(&mut tx, job_id, next, *status, at).await?;
                published.push(StoreEvent {
                    job_id: job_id.as_str().into(),
                    event_id,
                    kind: EventKind::Status {
                        status: *status,
                        result_summary: summary,
                        done_id: Some(done_event_id(next)),
                    },
                });
            }
            WriteOp::Probe { at, .. } => {
                on_tx!(&mut tx, c => sqlx::query(
                    "INSERT INTO health (id, at) VALUES (1, $1)
                     ON CONFLICT (id) DO UPDATE SET at = excluded.at",
                )
                .bind(at)
                .execute(&mut *c)
                .await.map(|r| r.rows_affected()))?;
            }
            WriteOp::Close => {}
        }
    }
    for (job_id, e) in &last_progress {
        update_progress_tx(&mut tx, job_id, e).await?;
        // Transitions notify by themselves; iterations once per job and batch.
        notify_tx(&mut tx, EVENTS_CHANNEL, job_id).await?;
    }
    tx.commit().await?;
    Ok(Applied { published, refused })
}
