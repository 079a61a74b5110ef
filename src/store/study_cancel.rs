//! A study's cancel, set-based: its queued jobs and the points they (or no
//! job yet) stand for are closed in one transaction of a few statements,
//! whatever the number of points, instead of a transaction per job and per
//! point. Running points are the coordinator's to stop, one by one (a
//! node's workers run only a few at once).

use std::collections::{HashMap, HashSet};

use serde_json::Value;

use super::db::{Dialect, Tx, on_tx};
use super::events::{EventKind, StoreEvent, done_event_id, transition_event_id};
use super::jobs::EVENTS_CHANNEL;
use super::studies::PointRecord;
use super::{Store, StoreError, now_rfc3339};
use crate::status::{JobStatus, SseEvent};
use crate::study::PointRow;
use crate::team::{Action, ResourceKind};

/// Rows per multi-row statement: far below either backend's bound on
/// parameters (SQLite 32766, PostgreSQL 65535) at 6 per row.
const CHUNK: usize = 500;

/// What [`Store::cancel_study_queue`] closed.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ClosedQueue {
    /// The queued jobs cancelled.
    pub jobs: HashSet<String>,
    /// The indexes of the points recorded `cancelled` (each with its
    /// `point` event).
    pub points: HashSet<u32>,
}

impl Store {
    /// Cancel every queued job of study `study_id` on behalf of `actor` (a
    /// `cancelled` transition and a `cancel` history entry each, their
    /// events published after commit), and record `cancelled` every point
    /// of `points` (the study's, as just read under the coordinator's lock)
    /// that no job stands behind any more: no job yet, its job missing
    /// (waiting for room), or its job among those cancelled now. Points
    /// with a running job, or with a retry, are left to the caller.
    pub async fn cancel_study_queue(
        &self,
        study_id: &str,
        actor: &str,
        points: &[PointRecord],
    ) -> Result<ClosedQueue, StoreError> {
        let at = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        let cancelled = cancel_queued_jobs_tx(&mut tx, study_id, &at).await?;
        let next = next_iterations_tx(&mut tx, study_id).await?;
        let jobs: Vec<(String, u32)> = cancelled
            .into_iter()
            .map(|id| {
                let n = next.get(&id).copied().unwrap_or(0);
                (id, n)
            })
            .collect();
        record_cancels_tx(&mut tx, &jobs, actor, &at).await?;
        let gone: HashSet<&str> = jobs.iter().map(|(id, _)| id.as_str()).collect();
        let rows: Vec<PointRow> = points
            .iter()
            .filter(|p| !p.is_final() && p.retry_job_id.is_none())
            .filter(|p| match &p.job_id {
                None => true,
                Some(id) => p.job_status.is_none() || gone.contains(id.as_str()),
            })
            .map(|p| PointRow {
                status: JobStatus::Cancelled,
                ..p.row()
            })
            .collect();
        let closed = close_points_tx(&mut tx, study_id, &rows).await?;
        tx.commit().await?;
        for (id, n) in &jobs {
            let _ = self.events.send(StoreEvent {
                job_id: id.as_str().into(),
                event_id: transition_event_id(*n, JobStatus::Cancelled),
                kind: EventKind::Status {
                    status: JobStatus::Cancelled,
                    result_summary: None,
                    done_id: Some(done_event_id(*n)),
                },
            });
        }
        Ok(ClosedQueue {
            jobs: jobs.into_iter().map(|(id, _)| id).collect(),
            points: closed,
        })
    }
}

/// Cancel the study's queued jobs; returns their ids. One statement: the
/// set is exactly the rows it changed (a job claimed meanwhile is running,
/// and left out).
async fn cancel_queued_jobs_tx(
    tx: &mut Tx,
    study_id: &str,
    at: &str,
) -> Result<Vec<String>, sqlx::Error> {
    on_tx!(&mut *tx, c => sqlx::query_scalar(
        "UPDATE jobs SET status = $1, finished_at = $2, lease_owner = NULL,
           lease_expires_at = NULL, cancel_requested_at = NULL
         WHERE study_id = $3 AND status = $4
         RETURNING id",
    )
    .bind(JobStatus::Cancelled)
    .bind(at)
    .bind(study_id)
    .bind(JobStatus::Queued)
    .fetch_all(&mut *c)
    .await)
}

#[derive(sqlx::FromRow)]
struct NextIterationRow {
    job_id: String,
    next_iteration: i64,
}

/// One past the last stored iteration of each cancelled job of the study
/// that has any (a job that never ran has none: 0).
async fn next_iterations_tx(
    tx: &mut Tx,
    study_id: &str,
) -> Result<HashMap<String, u32>, sqlx::Error> {
    let rows: Vec<NextIterationRow> = on_tx!(&mut *tx, c => sqlx::query_as(
        "SELECT i.job_id, MAX(i.iteration) + 1 AS next_iteration FROM iterations i
         WHERE i.job_id IN (SELECT id FROM jobs WHERE study_id = $1 AND status = $2)
         GROUP BY i.job_id",
    )
    .bind(study_id)
    .bind(JobStatus::Cancelled)
    .fetch_all(&mut *c)
    .await)?;
    Ok(rows
        .into_iter()
        .map(|r| {
            (
                r.job_id,
                u32::try_from(r.next_iteration).unwrap_or(u32::MAX),
            )
        })
        .collect())
}

/// The cancelled jobs' transitions (under their documented event ids),
/// history entries, and wake-ups of the other nodes' streams.
async fn record_cancels_tx(
    tx: &mut Tx,
    jobs: &[(String, u32)],
    actor: &str,
    at: &str,
) -> Result<(), sqlx::Error> {
    for chunk in jobs.chunks(CHUNK) {
        on_tx!(&mut *tx, c => {
            let mut q = sqlx::QueryBuilder::new(
                "INSERT INTO transitions (job_id, event_id, status, at) ",
            );
            q.push_values(chunk, |mut b, (id, n)| {
                b.push_bind(id.as_str())
                    .push_bind(transition_event_id(*n, JobStatus::Cancelled) as i64)
                    .push_bind(JobStatus::Cancelled)
                    .push_bind(at);
            });
            q.push(
                " ON CONFLICT (job_id, event_id) DO UPDATE SET status = excluded.status, at = excluded.at",
            );
            q.build().execute(&mut *c).await.map(|_| ())
        })?;
        on_tx!(&mut *tx, c => {
            let mut q = sqlx::QueryBuilder::new(
                "INSERT INTO history (kind, resource_id, at, actor, action, detail_json) ",
            );
            q.push_values(chunk, |mut b, (id, _)| {
                b.push_bind(ResourceKind::Job)
                    .push_bind(id.as_str())
                    .push_bind(at)
                    .push_bind(actor)
                    .push_bind(Action::Cancel)
                    .push_bind(None::<String>);
            });
            q.build().execute(&mut *c).await.map(|_| ())
        })?;
    }
    if let Tx::Postgres(t) = tx {
        let ids: Vec<&str> = jobs.iter().map(|(id, _)| id.as_str()).collect();
        sqlx::query("SELECT pg_notify($1, id) FROM unnest($2::text[]) AS id")
            .bind(EVENTS_CHANNEL)
            .bind(ids)
            .execute(&mut **t)
            .await?;
    }
    Ok(())
}

/// Record `rows` (cancelled points) and append their `point` events, in
/// index order; returns the indexes of those that were still open.
async fn close_points_tx(
    tx: &mut Tx,
    study_id: &str,
    rows: &[PointRow],
) -> Result<HashSet<u32>, sqlx::Error> {
    let mut closed: Vec<&PointRow> = Vec::with_capacity(rows.len());
    for chunk in rows.chunks(CHUNK) {
        let changed: Vec<i64> = on_tx!(&mut *tx, c => {
            let mut q = sqlx::QueryBuilder::new("UPDATE study_points SET status = ");
            q.push_bind(JobStatus::Cancelled)
                .push(" WHERE study_id = ")
                .push_bind(study_id)
                .push(" AND status IS NULL AND idx IN (");
            let mut idx = q.separated(", ");
            for r in chunk {
                idx.push_bind(i64::from(r.index));
            }
            q.push(") RETURNING idx");
            q.build_query_scalar().fetch_all(&mut *c).await
        })?;
        let changed: HashSet<i64> = changed.into_iter().collect();
        closed.extend(
            chunk
                .iter()
                .filter(|r| changed.contains(&i64::from(r.index))),
        );
    }
    if closed.is_empty() {
        return Ok(HashSet::new());
    }
    closed.sort_by_key(|r| r.index);
    let first = next_study_event_tx(tx, study_id).await?;
    let events: Vec<(i64, String)> = closed
        .iter()
        .zip(first..)
        .map(|(r, id)| {
            let data = serde_json::to_value(r).unwrap_or(Value::Null);
            (id, data.to_string())
        })
        .collect();
    for chunk in events.chunks(CHUNK) {
        on_tx!(&mut *tx, c => {
            let mut q = sqlx::QueryBuilder::new(
                "INSERT INTO study_events (study_id, event_id, event, data) ",
            );
            q.push_values(chunk, |mut b, (id, data)| {
                b.push_bind(study_id)
                    .push_bind(*id)
                    .push_bind(SseEvent::Point.as_str())
                    .push_bind(data.as_str());
            });
            q.build().execute(&mut *c).await.map(|_| ())
        })?;
    }
    Ok(closed.iter().map(|r| r.index).collect())
}

/// The study's next event id, its row locked (PostgreSQL) so that no other
/// node appends in between (as `append_event_tx` does).
async fn next_study_event_tx(tx: &mut Tx, study_id: &str) -> Result<i64, sqlx::Error> {
    if tx.dialect() == Dialect::Postgres {
        on_tx!(&mut *tx, c => sqlx::query("SELECT id FROM studies WHERE id = $1 FOR UPDATE")
            .bind(study_id)
            .fetch_optional(&mut *c)
            .await
            .map(|_| ()))?;
    }
    on_tx!(&mut *tx, c => sqlx::query_scalar(
        "SELECT COALESCE(MAX(event_id), 0) + 1 FROM study_events WHERE study_id = $1",
    )
    .bind(study_id)
    .fetch_one(&mut *c)
    .await)
}
