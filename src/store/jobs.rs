//! Job reads, start-up recovery, and the statements every job write shares
//! (the next iteration number, the status-transition and iteration inserts,
//! the job row's latest progress).

use std::time::Duration;

use serde_json::Value;
use sqlx::AssertSqlSafe;

use super::db::{Dialect, Tx, on_pool, on_tx};
use super::events::transition_event_id;
use super::rows::{ITERATION_COLUMNS, IterationRow, JOB_COLUMNS, JobRow, TransitionRow};
use super::time::rfc3339_ago;
use super::writer::finite;
use super::{EncodedResult, JobRecord, Store, StoreError, Transition, blob, team};
use crate::case::JobCase;
use crate::result::{ProgressEvent, SolveResult};
use crate::status::JobStatus;
use crate::team::{Action, ResourceKind};

/// A job to store `queued`.
#[derive(Debug, Clone, Copy)]
pub struct NewJob<'a> {
    pub id: &'a str,
    pub case: &'a JobCase,
    /// The token name that submits it (a study's point: the study's owner).
    pub owner: &'a str,
    /// The client's `Idempotency-Key`, unique when given.
    pub idempotency_key: Option<&'a str>,
    /// `(study id, point index)` of a study's point.
    pub study: Option<(&'a str, u32)>,
}

/// Insert `job` as `queued` (its row, its `submit` history, its `queued`
/// transition) with its case as `case_json`; returns the transition's
/// event id. Admission is the caller's ([`super::admission`]).
pub(crate) async fn insert_queued_tx(
    tx: &mut Tx,
    job: &NewJob<'_>,
    case_json: &str,
    at: &str,
) -> Result<u64, sqlx::Error> {
    let case = job.case;
    on_tx!(&mut *tx, c => sqlx::query(
        "INSERT INTO jobs (id, name, problem, status, case_json, warm_start_job_id, created_at,
           idempotency_key, owner, study_id, study_index)
         VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11)",
    )
    .bind(job.id)
    .bind(case.name())
    .bind(case.problem())
    .bind(JobStatus::Queued)
    .bind(case_json)
    .bind(case.warm_start_job_id())
    .bind(at)
    .bind(job.idempotency_key)
    .bind(job.owner)
    .bind(job.study.map(|s| s.0))
    .bind(job.study.map(|s| i64::from(s.1)))
    .execute(&mut *c)
    .await.map(|r| r.rows_affected()))?;
    team::record_tx(
        tx,
        ResourceKind::Job,
        job.id,
        at,
        job.owner,
        Action::Submit,
        None,
    )
    .await?;
    insert_transition(tx, job.id, 0, JobStatus::Queued, at).await
}

/// Store a job's result: the summary in `results`, the compressed JSON in
/// `result_data` (its own table, so that reading a summary never walks the
/// blob's pages).
pub(crate) async fn insert_result_tx(
    tx: &mut Tx,
    job_id: &str,
    r: &EncodedResult,
) -> Result<(), sqlx::Error> {
    on_tx!(&mut *tx, c => sqlx::query(
        "INSERT INTO results (job_id, summary_json) VALUES ($1, $2)
         ON CONFLICT (job_id) DO UPDATE SET summary_json = excluded.summary_json",
    )
    .bind(job_id)
    .bind(&r.summary_json)
    .execute(&mut *c)
    .await.map(|r| r.rows_affected()))?;
    on_tx!(&mut *tx, c => sqlx::query(
        "INSERT INTO result_data (job_id, encoding, data) VALUES ($1, $2, $3)
         ON CONFLICT (job_id) DO UPDATE SET encoding = excluded.encoding, data = excluded.data",
    )
    .bind(job_id)
    .bind(blob::DEFLATE)
    .bind(&r.data)
    .execute(&mut *c)
    .await.map(|r| r.rows_affected()))?;
    Ok(())
}

/// One past the job's last stored iteration (0 if none), inside a transaction.
pub(crate) async fn next_iteration_tx(tx: &mut Tx, id: &str) -> Result<u32, sqlx::Error> {
    let n: i64 = on_tx!(tx, c => sqlx::query_scalar(
        "SELECT COALESCE(MAX(iteration) + 1, 0) FROM iterations WHERE job_id = $1",
    )
    .bind(id)
    .fetch_one(&mut *c)
    .await)?;
    Ok(u32::try_from(n).unwrap_or(u32::MAX))
}

/// Lock job `id`'s row until the transaction ends (PostgreSQL; SQLite's
/// single writer needs nothing), so that the next-iteration number read
/// after it stays the last one while this transaction writes.
pub(crate) async fn lock_job_tx(tx: &mut Tx, id: &str) -> Result<(), sqlx::Error> {
    if tx.dialect() == Dialect::Sqlite {
        return Ok(());
    }
    on_tx!(tx, c => sqlx::query("SELECT id FROM jobs WHERE id = $1 FOR UPDATE")
        .bind(id)
        .fetch_optional(&mut *c)
        .await
        .map(|_| ()))?;
    Ok(())
}

/// Wake the other nodes after commit (PostgreSQL `NOTIFY`, delivered only
/// if the transaction commits; one per payload and transaction): `channel`
/// is [`EVENTS_CHANNEL`], [`QUEUED_CHANNEL`] or [`CANCEL_CHANNEL`], `job_id` the only payload
/// (docs/scale.md). A no-op on SQLite (one process).
pub(crate) async fn notify_tx(tx: &mut Tx, channel: &str, job_id: &str) -> Result<(), sqlx::Error> {
    if tx.dialect() == Dialect::Sqlite {
        return Ok(());
    }
    on_tx!(tx, c => sqlx::query("SELECT pg_notify($1, $2)")
        .bind(channel)
        .bind(job_id)
        .execute(&mut *c)
        .await
        .map(|_| ()))?;
    Ok(())
}

/// Channel of "job `payload` has new committed events".
pub const EVENTS_CHANNEL: &str = "edlopt_job_events";
/// Channel of "job `payload` was queued": idle workers claim.
pub const QUEUED_CHANNEL: &str = "edlopt_job_queued";
/// Channel of "cancel job `payload`": the node that runs it stops it.
pub const CANCEL_CHANNEL: &str = "edlopt_job_cancel";

/// Record that job `id` entered `status` (its next iteration being `next`)
/// under the documented event id, which it returns, and tell the other
/// nodes after commit. The jobs row itself is the caller's to update.
pub(crate) async fn insert_transition(
    tx: &mut Tx,
    id: &str,
    next: u32,
    status: JobStatus,
    at: &str,
) -> Result<u64, sqlx::Error> {
    let event_id = transition_event_id(next, status);
    on_tx!(tx, c => sqlx::query(
        "INSERT INTO transitions (job_id, event_id, status, at) VALUES ($1, $2, $3, $4)
         ON CONFLICT (job_id, event_id) DO UPDATE SET status = excluded.status, at = excluded.at",
    )
    .bind(id)
    .bind(event_id as i64)
    .bind(status)
    .bind(at)
    .execute(&mut *c)
    .await.map(|r| r.rows_affected()))?;
    notify_tx(tx, EVENTS_CHANNEL, id).await?;
    if status == JobStatus::Queued {
        notify_tx(tx, QUEUED_CHANNEL, id).await?;
    }
    Ok(event_id)
}

/// Store one iteration row (a re-sent iteration replaces its row).
pub(crate) async fn insert_iteration_tx(
    tx: &mut Tx,
    job_id: &str,
    e: &ProgressEvent,
) -> Result<(), sqlx::Error> {
    on_tx!(tx, c => sqlx::query(
        "INSERT INTO iterations (job_id, iteration, cost, mass_kg, penalty, psi_norm,
           gamma, step_scale, cone_half_angle_deg, parachute_diameter_m, switch_time_s,
           max_q_pa, phase, ignition_time_s, max_thrust_n, propellant_mass_kg,
           stage, stage_iteration, stage_step_s, entry_round, entry_objective_value,
           entry_max_violation_in_tolerances, entry_step_norm_rad, entry_bound_excess)
         VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16,
           $17, $18, $19, $20, $21, $22, $23, $24)
         ON CONFLICT (job_id, iteration) DO UPDATE SET cost = excluded.cost,
           mass_kg = excluded.mass_kg, penalty = excluded.penalty,
           psi_norm = excluded.psi_norm, gamma = excluded.gamma,
           step_scale = excluded.step_scale,
           cone_half_angle_deg = excluded.cone_half_angle_deg,
           parachute_diameter_m = excluded.parachute_diameter_m,
           switch_time_s = excluded.switch_time_s, max_q_pa = excluded.max_q_pa,
           phase = excluded.phase, ignition_time_s = excluded.ignition_time_s,
           max_thrust_n = excluded.max_thrust_n,
           propellant_mass_kg = excluded.propellant_mass_kg,
           stage = excluded.stage, stage_iteration = excluded.stage_iteration,
           stage_step_s = excluded.stage_step_s, entry_round = excluded.entry_round,
           entry_objective_value = excluded.entry_objective_value,
           entry_max_violation_in_tolerances = excluded.entry_max_violation_in_tolerances,
           entry_step_norm_rad = excluded.entry_step_norm_rad,
           entry_bound_excess = excluded.entry_bound_excess",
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
    .bind(e.phase)
    .bind(e.design.ignition_time_s.and_then(finite))
    .bind(e.design.max_thrust_n.and_then(finite))
    .bind(e.design.propellant_mass_kg.and_then(finite))
    .bind(e.stage)
    .bind(i64::from(e.stage_iteration))
    .bind(e.stage_step_s.and_then(finite))
    .bind(e.entry.map(|x| i64::from(x.round)))
    .bind(e.entry.and_then(|x| finite(x.objective_value)))
    .bind(e.entry.and_then(|x| finite(x.max_violation_in_tolerances)))
    .bind(e.entry.and_then(|x| finite(x.step_norm_rad)))
    .bind(e.entry.and_then(|x| x.bound_excess).and_then(finite))
    .execute(&mut *c)
    .await
    .map(|_| ()))?;
    Ok(())
}

/// Put iteration `e` on the job row as its latest progress, unless a later
/// iteration is there already.
pub(crate) async fn update_progress_tx(
    tx: &mut Tx,
    job_id: &str,
    e: &ProgressEvent,
) -> Result<(), sqlx::Error> {
    on_tx!(tx, c => sqlx::query(
        "UPDATE jobs SET progress_iteration = $1, progress_cost = $2, progress_psi_norm = $3,
           progress_gamma = $4, progress_phase = $5, progress_mass_kg = $6, progress_max_q_pa = $7
         WHERE id = $8 AND (progress_iteration IS NULL OR progress_iteration <= $1)",
    )
    .bind(i64::from(e.iteration))
    .bind(finite(e.cost))
    .bind(finite(e.psi_norm))
    .bind(finite(e.gamma))
    .bind(e.phase)
    .bind(finite(e.mass_kg))
    .bind(finite(e.max_q_pa))
    .bind(job_id)
    .execute(&mut *c)
    .await
    .map(|_| ()))?;
    Ok(())
}

/// A stored result's bytes and how they are encoded ([`blob::decode`]).
#[derive(sqlx::FromRow)]
struct ResultDataRow {
    encoding: String,
    data: Vec<u8>,
}

impl Store {
    /// Start-up recovery: jobs left `running` by a dead process go back to
    /// `queued` (a `queued` transition); returns their ids. SQLite (one
    /// process per file): every running job. PostgreSQL (many nodes): only
    /// those whose lease expired; live nodes' runs are theirs. Call before
    /// this process's workers start.
    pub async fn recover(&self) -> Result<Vec<String>, StoreError> {
        let mut all = Vec::new();
        loop {
            let batch = if self.is_shared() {
                self.requeue_expired().await?
            } else {
                self.requeue_all_running().await?
            };
            let more = batch.len() as i64 >= super::claim::REQUEUE_BATCH;
            all.extend(batch);
            if !more {
                return Ok(all);
            }
        }
    }

    /// A trivial query: is the database answering?
    pub async fn ping(&self) -> Result<(), StoreError> {
        on_pool!(&self.pool, p => sqlx::query("SELECT 1").execute(p).await.map(|_| ()))?;
        Ok(())
    }

    async fn job_where(&self, cond: &str, key: &str) -> Result<Option<JobRecord>, StoreError> {
        let sql = format!("SELECT {JOB_COLUMNS} FROM jobs WHERE {cond}");
        let row: Option<JobRow> = on_pool!(&self.pool, p => sqlx::query_as(AssertSqlSafe(sql))
            .bind(key)
            .fetch_optional(p)
            .await)?;
        row.map(JobRecord::try_from).transpose()
    }

    /// One job, or `None` if there is no such job.
    pub async fn job(&self, id: &str) -> Result<Option<JobRecord>, StoreError> {
        // Deleted jobs are invisible to every read until `edlopt
        // gc` purges them.
        let mut job = self.job_where("id = $1 AND deleted_at IS NULL", id).await?;
        if let Some(j) = job.as_mut() {
            self.fill_tags(std::slice::from_mut(j)).await?;
        }
        Ok(job)
    }

    /// A deleted job not yet purged (its history stays readable to an
    /// admin); `None` for a live job or none.
    pub async fn deleted_job(&self, id: &str) -> Result<Option<JobRecord>, StoreError> {
        self.job_where("id = $1 AND deleted_at IS NOT NULL", id)
            .await
    }

    /// The job submitted under this idempotency key within `lifetime`, if
    /// any. A key older than that is released first (its job keeps no key),
    /// so it can name a new job and the unique index stays small.
    pub async fn job_by_idempotency_key(
        &self,
        key: &str,
        lifetime: Duration,
    ) -> Result<Option<JobRecord>, StoreError> {
        on_pool!(&self.pool, p => sqlx::query(
            "UPDATE jobs SET idempotency_key = NULL WHERE idempotency_key = $1 AND created_at < $2",
        )
        .bind(key)
        .bind(rfc3339_ago(lifetime))
        .execute(p)
        .await.map(|r| r.rows_affected()))?;
        self.job_where("idempotency_key = $1", key).await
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
        let row: Option<ResultDataRow> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT encoding, data FROM result_data WHERE job_id = $1",
        )
        .bind(id)
        .fetch_optional(p)
        .await)?;
        let Some(ResultDataRow { encoding, data }) = row else {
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
        let n: i64 = on_pool!(&self.pool, p => sqlx::query_scalar(
            "SELECT COUNT(*) FROM results WHERE job_id = $1",
        )
        .bind(id)
        .fetch_one(p)
        .await)?;
        Ok(n > 0)
    }

    /// The result without its trajectory, as JSON (`None` if there is none),
    /// from its own column: the cost does not grow with the result.
    pub async fn result_summary(&self, id: &str) -> Result<Option<Value>, StoreError> {
        let text: Option<String> = on_pool!(&self.pool, p => sqlx::query_scalar(
            "SELECT summary_json FROM results WHERE job_id = $1",
        )
        .bind(id)
        .fetch_optional(p)
        .await)?;
        text.map(|t| {
            serde_json::from_str(&t)
                .map_err(|e| StoreError::Decode(format!("result summary of job {id}: {e}")))
        })
        .transpose()
    }

    /// Stored iterations with number `> after`, in order, at most `limit`.
    pub async fn iterations(
        &self,
        id: &str,
        after: Option<u32>,
        limit: u32,
    ) -> Result<Vec<ProgressEvent>, StoreError> {
        let after = after.map_or(-1, i64::from);
        let sql = format!(
            "SELECT {ITERATION_COLUMNS} FROM iterations
             WHERE job_id = $1 AND iteration > $2 ORDER BY iteration LIMIT $3"
        );
        let rows: Vec<IterationRow> = on_pool!(&self.pool, p => sqlx::query_as(AssertSqlSafe(sql))
            .bind(id)
            .bind(after)
            .bind(i64::from(limit))
            .fetch_all(p)
            .await)?;
        Ok(rows.into_iter().map(ProgressEvent::from).collect())
    }

    /// The last stored iteration of a job.
    pub async fn last_iteration(&self, id: &str) -> Result<Option<ProgressEvent>, StoreError> {
        let sql = format!(
            "SELECT {ITERATION_COLUMNS} FROM iterations WHERE job_id = $1 ORDER BY iteration DESC LIMIT 1"
        );
        let row: Option<IterationRow> = on_pool!(&self.pool, p => sqlx::query_as(AssertSqlSafe(sql))
            .bind(id)
            .fetch_optional(p)
            .await)?;
        Ok(row.map(ProgressEvent::from))
    }

    /// One past the job's last stored iteration (0 if none).
    pub async fn next_iteration(&self, id: &str) -> Result<u32, StoreError> {
        let n: i64 = on_pool!(&self.pool, p => sqlx::query_scalar(
            "SELECT COALESCE(MAX(iteration) + 1, 0) FROM iterations WHERE job_id = $1",
        )
        .bind(id)
        .fetch_one(p)
        .await)?;
        Ok(u32::try_from(n).unwrap_or(u32::MAX))
    }

    /// The job's status transitions with event id `> after`, in order.
    pub async fn transitions(
        &self,
        id: &str,
        after: Option<u64>,
    ) -> Result<Vec<Transition>, StoreError> {
        let after = after.map_or(-1, |a| i64::try_from(a).unwrap_or(i64::MAX));
        let rows: Vec<TransitionRow> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT event_id, status, at FROM transitions WHERE job_id = $1 AND event_id > $2 ORDER BY event_id",
        )
        .bind(id)
        .bind(after)
        .fetch_all(p)
        .await)?;
        Ok(rows.into_iter().map(Transition::from).collect())
    }

    /// The job's latest status transition.
    pub async fn last_transition(&self, id: &str) -> Result<Option<Transition>, StoreError> {
        let row: Option<TransitionRow> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT event_id, status, at FROM transitions WHERE job_id = $1 ORDER BY event_id DESC LIMIT 1",
        )
        .bind(id)
        .fetch_optional(p)
        .await)?;
        Ok(row.map(Transition::from))
    }

    /// Total database size in bytes (SQLite: the main file's pages, excluding the WAL;
    /// PostgreSQL: the whole database).
    pub async fn database_bytes(&self) -> Result<u64, StoreError> {
        let bytes: i64 = on_pool!(&self.pool, p => sqlx::query_scalar(self.pool.dialect().pick(
            "SELECT page_count * page_size FROM pragma_page_count(), pragma_page_size()",
            "SELECT pg_database_size(current_database())",
        ))
        .fetch_one(p)
        .await)?;
        Ok(bytes.max(0) as u64)
    }

    /// Number of stored iteration rows.
    pub async fn iteration_count(&self) -> Result<u64, StoreError> {
        let n: i64 = on_pool!(&self.pool, p => sqlx::query_scalar("SELECT COUNT(*) FROM iterations")
            .fetch_one(p)
            .await)?;
        Ok(n.max(0) as u64)
    }
}
