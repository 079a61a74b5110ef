//! Studies in the database (migration 0004): the study, its points, its
//! SSE events. The jobs a study queues at submission are inserted with it
//! ([`Store::insert_study`]); later ones go through the ordinary job writer
//! ([`Store::insert_queued`]); both are admitted like any job
//! ([`super::admission`]). The study's own rows are written here, in short
//! transactions, by the studies coordinator (one task) and the
//! submit/cancel handlers (under the coordinator's lock).

use sqlx::AssertSqlSafe;

use super::admission::{Admitter, QueueLimits};
use super::db::{Dialect, Tx, on_pool, on_tx};
use super::jobs::{NewJob, insert_queued_tx};
use super::writer::status_event;
use super::{Store, StoreError, now_rfc3339};
use crate::status::{JobStatus, SseEvent, StudyStatus};
use crate::study::{DesignRow, PointRow, Start, StudySpec};
use crate::team::{Action, ResourceKind};
use serde_json::Value;

/// A study as stored.
#[derive(Debug, Clone)]
pub struct StudyRecord {
    pub id: String,
    pub name: String,
    pub owner: String,
    pub status: StudyStatus,
    pub spec: StudySpec,
    pub created_at: String,
    pub finished_at: Option<String>,
    pub threshold: Option<Value>,
    /// The same annotations as a job's.
    pub note: String,
    pub annotation_version: u32,
    pub tags: Vec<String>,
}

/// A point as stored, with its job's current state.
#[derive(Debug, Clone)]
pub struct PointRecord {
    pub index: u32,
    pub values: Vec<(String, f64)>,
    pub job_id: Option<String>,
    pub warm_start_job_id: Option<String>,
    pub start: Option<Start>,
    /// The point's final status, once the study has taken it in.
    pub recorded: Option<JobStatus>,
    pub iterations: Option<u32>,
    pub mass_kg: Option<f64>,
    pub max_q_pa: Option<f64>,
    pub design: Option<DesignRow>,
    pub wall_s: Option<f64>,
    /// The job's status (None: no job yet).
    pub job_status: Option<JobStatus>,
    pub job_mass_kg: Option<f64>,
    pub job_max_q_pa: Option<f64>,
    /// A chained point's retry from the guess, once scheduled, and its job's status.
    pub retry_job_id: Option<String>,
    pub retry_status: Option<JobStatus>,
}

impl PointRecord {
    /// The point's status: recorded, else its job's, else `queued` (not yet due).
    pub fn status(&self) -> JobStatus {
        self.recorded
            .or(self.job_status)
            .unwrap_or(JobStatus::Queued)
    }

    pub fn is_final(&self) -> bool {
        self.recorded.is_some()
    }

    /// The row of the results table.
    pub fn row(&self) -> PointRow {
        PointRow {
            index: self.index,
            values: crate::study::values_json(&self.values),
            job_id: self.kept_job_id().map(str::to_string),
            status: self.status(),
            iterations: self.iterations,
            mass_kg: self.mass_kg.or(self.job_mass_kg),
            max_q_pa: self.max_q_pa.or(self.job_max_q_pa),
            design: self.design,
            wall_s: self.wall_s,
            start: self.start,
            retry_job_id: self.retry_job_id.clone(),
            attempt_job_ids: self
                .job_id
                .iter()
                .chain(&self.retry_job_id)
                .cloned()
                .collect(),
        }
    }

    /// The job whose result the point reports: its retry's once that was
    /// kept (`start` = `guess` on a retried point), else its own.
    pub fn kept_job_id(&self) -> Option<&str> {
        match (&self.retry_job_id, self.start) {
            (Some(retry), Some(Start::Guess)) => Some(retry),
            _ => self.job_id.as_deref(),
        }
    }
}

/// A new point.
#[derive(Debug, Clone)]
pub struct NewPoint {
    pub index: u32,
    pub values: Vec<(String, f64)>,
    pub job_id: Option<String>,
    pub warm_start_job_id: Option<String>,
    pub start: Option<Start>,
}

/// One stored study event.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyEvent {
    pub event_id: u64,
    pub event: String,
    pub data: String,
}

/// Filters of a study listing.
#[derive(Debug, Clone, Default)]
pub struct StudyFilter {
    pub status: Option<StudyStatus>,
    pub owner: Option<String>,
    /// Studies carrying every one of these tags.
    pub tags: Vec<String>,
    pub limit: u32,
    pub offset: u64,
}

const STUDY_COLUMNS: &str =
    "id, name, owner, status, spec_json, created_at, finished_at, threshold_json,
     note, annotation_version";

/// `WHERE` of a study listing: $1 status, $2 owner, $3 number of tags, $4
/// the tags (JSON), $5 the kind. Deleted studies are invisible to
/// every read until `edlopt gc` purges them, as deleted jobs are.
fn study_where(d: Dialect) -> String {
    let tags = d.pick(
        "SELECT value FROM json_each($4)",
        "SELECT jsonb_array_elements_text($4::jsonb)",
    );
    format!(
        "WHERE deleted_at IS NULL AND ($1 IS NULL OR status = $1)
           AND ($2 IS NULL OR owner = $2)
           AND ($3 = 0 OR (SELECT COUNT(*) FROM tags t WHERE t.kind = $5 AND t.resource_id = studies.id
                            AND t.tag IN ({tags})) = $3)"
    )
}

#[derive(sqlx::FromRow)]
struct StudyRow {
    id: String,
    name: String,
    owner: String,
    status: StudyStatus,
    spec_json: String,
    created_at: String,
    finished_at: Option<String>,
    threshold_json: Option<String>,
    note: String,
    annotation_version: i64,
}

impl TryFrom<StudyRow> for StudyRecord {
    type Error = StoreError;

    fn try_from(r: StudyRow) -> Result<StudyRecord, StoreError> {
        let spec: StudySpec = serde_json::from_str(&r.spec_json)
            .map_err(|e| StoreError::Decode(format!("spec of study {}: {e}", r.id)))?;
        Ok(StudyRecord {
            id: r.id,
            name: r.name,
            owner: r.owner,
            status: r.status,
            spec,
            created_at: r.created_at,
            finished_at: r.finished_at,
            threshold: r.threshold_json.and_then(|t| serde_json::from_str(&t).ok()),
            note: r.note,
            annotation_version: u32::try_from(r.annotation_version).unwrap_or(0),
            tags: Vec::new(),
        })
    }
}

/// A point joined with its job (`job_*` columns).
#[derive(sqlx::FromRow)]
struct PointRowDb {
    idx: i64,
    values_json: String,
    job_id: Option<String>,
    warm_start_job_id: Option<String>,
    start: Option<String>,
    status: Option<JobStatus>,
    iterations: Option<i64>,
    mass_kg: Option<f64>,
    max_q_pa: Option<f64>,
    cone_half_angle_deg: Option<f64>,
    parachute_diameter_m: Option<f64>,
    switch_time_s: Option<f64>,
    wall_s: Option<f64>,
    job_status: Option<JobStatus>,
    job_mass_kg: Option<f64>,
    job_max_q_pa: Option<f64>,
    retry_job_id: Option<String>,
    retry_status: Option<JobStatus>,
}

impl TryFrom<PointRowDb> for PointRecord {
    type Error = StoreError;

    fn try_from(r: PointRowDb) -> Result<PointRecord, StoreError> {
        let values: Vec<(String, f64)> = serde_json::from_str(&r.values_json)
            .map_err(|e| StoreError::Decode(format!("point values: {e}")))?;
        let design = r.status.map(|_| DesignRow {
            cone_half_angle_deg: r.cone_half_angle_deg,
            parachute_diameter_m: r.parachute_diameter_m,
            switch_time_s: r.switch_time_s,
        });
        Ok(PointRecord {
            index: u32::try_from(r.idx).unwrap_or(0),
            values,
            job_id: r.job_id,
            warm_start_job_id: r.warm_start_job_id,
            start: r.start.as_deref().and_then(Start::parse),
            recorded: r.status,
            iterations: r.iterations.and_then(|i| u32::try_from(i).ok()),
            mass_kg: r.mass_kg,
            max_q_pa: r.max_q_pa,
            design,
            wall_s: r.wall_s,
            job_status: r.job_status,
            job_mass_kg: r.job_mass_kg,
            job_max_q_pa: r.job_max_q_pa,
            retry_job_id: r.retry_job_id,
            retry_status: r.retry_status,
        })
    }
}

#[derive(sqlx::FromRow)]
struct StudyEventRow {
    event_id: i64,
    event: String,
    data: String,
}

async fn append_event_tx(
    tx: &mut Tx,
    study_id: &str,
    event: SseEvent,
    data: &Value,
) -> Result<u64, sqlx::Error> {
    // Several nodes append to one study's events (PostgreSQL): the study's
    // row lock orders them, so MAX + 1 cannot be taken twice. SQLite has a
    // single writer.
    if tx.dialect() == super::db::Dialect::Postgres {
        on_tx!(&mut *tx, c => sqlx::query("SELECT id FROM studies WHERE id = $1 FOR UPDATE")
            .bind(study_id)
            .fetch_optional(&mut *c)
            .await
            .map(|_| ()))?;
    }
    let next: i64 = on_tx!(&mut *tx, c => sqlx::query_scalar(
        "SELECT COALESCE(MAX(event_id), 0) + 1 FROM study_events WHERE study_id = $1",
    )
    .bind(study_id)
    .fetch_one(&mut *c)
    .await)?;
    on_tx!(&mut *tx, c => sqlx::query("INSERT INTO study_events (study_id, event_id, event, data) VALUES ($1, $2, $3, $4)")
        .bind(study_id)
        .bind(next)
        .bind(event.as_str())
        .bind(data.to_string())
        .execute(&mut *c)
        .await.map(|r| r.rows_affected()))?;
    Ok(next.max(0) as u64)
}

impl Store {
    /// Store a new study, its first points and the jobs of those it queues
    /// at once (`jobs`, the study's owner's), in one transaction, if
    /// `limits` admit those jobs ([`StoreError::Refused`] and nothing
    /// stored if not). Publishes the jobs' `queued` transitions.
    pub async fn insert_study(
        &self,
        id: &str,
        spec: &StudySpec,
        owner: &str,
        points: &[NewPoint],
        jobs: &[NewJob<'_>],
        limits: &QueueLimits,
    ) -> Result<(), StoreError> {
        let spec_json =
            serde_json::to_string(spec).map_err(|e| StoreError::Decode(e.to_string()))?;
        let case_jsons = jobs
            .iter()
            .map(|j| serde_json::to_string(j.case).map_err(|e| StoreError::Encode(e.to_string())))
            .collect::<Result<Vec<_>, _>>()?;
        let at = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        let mut admitter = Admitter::default();
        if let Err(refusal) = admitter
            .admit(&mut tx, owner, jobs.len() as u64, limits)
            .await?
        {
            // Nothing written yet: the transaction just ends.
            tx.commit().await?;
            return Err(StoreError::Refused(refusal));
        }
        on_tx!(&mut tx, c => sqlx::query(
            "INSERT INTO studies (id, name, owner, kind, status, spec_json, created_at)
             VALUES ($1, $2, $3, $4, $5, $6, $7)",
        )
        .bind(id)
        .bind(&spec.name)
        .bind(owner)
        .bind(spec.kind().as_str())
        .bind(StudyStatus::Queued)
        .bind(&spec_json)
        .bind(&at)
        .execute(&mut *c)
        .await.map(|r| r.rows_affected()))?;
        super::team::record_tx(
            &mut tx,
            ResourceKind::Study,
            id,
            &at,
            owner,
            Action::Submit,
            None,
        )
        .await?;
        for p in points {
            insert_point_tx(&mut tx, id, p).await?;
        }
        let mut queued = Vec::with_capacity(jobs.len());
        for (job, case_json) in jobs.iter().zip(&case_jsons) {
            let event_id = insert_queued_tx(&mut tx, job, case_json, &at).await?;
            queued.push(status_event(job.id, event_id, JobStatus::Queued));
        }
        append_event_tx(
            &mut tx,
            id,
            SseEvent::Status,
            &serde_json::json!({"status": StudyStatus::Queued}),
        )
        .await?;
        tx.commit().await?;
        for ev in queued {
            let _ = self.events.send(ev);
        }
        Ok(())
    }

    /// Add a point to a study (a threshold attempt).
    pub async fn insert_point(&self, study_id: &str, p: &NewPoint) -> Result<(), StoreError> {
        let mut tx = self.pool.begin_write().await?;
        insert_point_tx(&mut tx, study_id, p).await?;
        tx.commit().await?;
        Ok(())
    }

    /// Schedule a chained point: give it its job id (before the job exists).
    pub async fn assign_point(
        &self,
        study_id: &str,
        index: u32,
        job_id: &str,
        warm_start_job_id: Option<&str>,
    ) -> Result<(), StoreError> {
        on_pool!(&self.pool, p => sqlx::query(
            "UPDATE study_points SET job_id = $1, warm_start_job_id = $2 WHERE study_id = $3 AND idx = $4 AND job_id IS NULL",
        )
        .bind(job_id)
        .bind(warm_start_job_id)
        .bind(study_id)
        .bind(i64::from(index))
        .execute(p)
        .await.map(|r| r.rows_affected()))?;
        Ok(())
    }

    /// Schedule a chained point's retry from the guess: give it its job id
    /// (before the job exists).
    pub async fn assign_retry(
        &self,
        study_id: &str,
        index: u32,
        job_id: &str,
    ) -> Result<(), StoreError> {
        on_pool!(&self.pool, p => sqlx::query(
            "UPDATE study_points SET retry_job_id = $1
             WHERE study_id = $2 AND idx = $3 AND retry_job_id IS NULL AND status IS NULL",
        )
        .bind(job_id)
        .bind(study_id)
        .bind(i64::from(index))
        .execute(p)
        .await.map(|r| r.rows_affected()))?;
        Ok(())
    }

    /// Take a finished point in: its row, and a `point` event. Returns the event id.
    pub async fn record_point(&self, study_id: &str, row: &PointRow) -> Result<u64, StoreError> {
        let mut tx = self.pool.begin_write().await?;
        let d = row.design;
        let changed = on_tx!(&mut tx, c => sqlx::query(
            "UPDATE study_points SET status = $1, iterations = $2, mass_kg = $3, max_q_pa = $4,
               cone_half_angle_deg = $5, parachute_diameter_m = $6, switch_time_s = $7, wall_s = $8,
               start = COALESCE($11, start)
             WHERE study_id = $9 AND idx = $10 AND status IS NULL",
        )
        .bind(row.status)
        .bind(row.iterations.map(i64::from))
        .bind(row.mass_kg)
        .bind(row.max_q_pa)
        .bind(d.and_then(|d| d.cone_half_angle_deg))
        .bind(d.and_then(|d| d.parachute_diameter_m))
        .bind(d.and_then(|d| d.switch_time_s))
        .bind(row.wall_s)
        .bind(study_id)
        .bind(i64::from(row.index))
        .bind(row.start.map(Start::as_str))
        .execute(&mut *c)
        .await.map(|r| r.rows_affected()))?;
        let id = if changed > 0 {
            let data = serde_json::to_value(row).map_err(|e| StoreError::Decode(e.to_string()))?;
            append_event_tx(&mut tx, study_id, SseEvent::Point, &data).await?
        } else {
            0
        };
        tx.commit().await?;
        Ok(id)
    }

    /// Change a study's status (with its `status` event, and `done` when final).
    pub async fn set_study_status(
        &self,
        study_id: &str,
        status: StudyStatus,
        threshold: Option<&Value>,
    ) -> Result<(), StoreError> {
        let mut tx = self.pool.begin_write().await?;
        let finished_at = status.is_terminal().then(now_rfc3339);
        let changed = on_tx!(&mut tx, c => sqlx::query(
            "UPDATE studies SET status = $1, finished_at = COALESCE($2, finished_at),
               threshold_json = COALESCE($3, threshold_json)
             WHERE id = $4 AND status NOT IN ($6, $7) AND status <> $5",
        )
        .bind(status)
        .bind(finished_at)
        .bind(threshold.map(Value::to_string))
        .bind(study_id)
        .bind(status)
        .bind(StudyStatus::Finished)
        .bind(StudyStatus::Cancelled)
        .execute(&mut *c)
        .await.map(|r| r.rows_affected()))?;
        if changed > 0 {
            append_event_tx(
                &mut tx,
                study_id,
                SseEvent::Status,
                &serde_json::json!({"status": status}),
            )
            .await?;
            if status.is_terminal() {
                let t: Option<String> = on_tx!(&mut tx, c => sqlx::query_scalar("SELECT threshold_json FROM studies WHERE id = $1")
                        .bind(study_id)
                        .fetch_one(&mut *c)
                        .await)?;
                let t: Value = t
                    .and_then(|t| serde_json::from_str(&t).ok())
                    .unwrap_or(Value::Null);
                append_event_tx(
                    &mut tx,
                    study_id,
                    SseEvent::Done,
                    &serde_json::json!({"status": status, "threshold": t}),
                )
                .await?;
            }
        }
        tx.commit().await?;
        Ok(())
    }

    /// Store a threshold search's outcome so far.
    pub async fn set_threshold(&self, study_id: &str, t: &Value) -> Result<(), StoreError> {
        on_pool!(&self.pool, p => sqlx::query("UPDATE studies SET threshold_json = $1 WHERE id = $2")
            .bind(t.to_string())
            .bind(study_id)
            .execute(p)
            .await.map(|r| r.rows_affected()))?;
        Ok(())
    }

    /// The owner of a deleted study not yet purged (its history stays
    /// readable to an admin); `None` for a live study or none.
    pub async fn deleted_study_owner(&self, id: &str) -> Result<Option<String>, StoreError> {
        Ok(on_pool!(&self.pool, p => sqlx::query_scalar(
                "SELECT owner FROM studies WHERE id = $1 AND deleted_at IS NOT NULL")
            .bind(id)
            .fetch_optional(p)
            .await)?)
    }

    pub async fn study(&self, id: &str) -> Result<Option<StudyRecord>, StoreError> {
        let sql =
            format!("SELECT {STUDY_COLUMNS} FROM studies WHERE id = $1 AND deleted_at IS NULL");
        let row: Option<StudyRow> = on_pool!(&self.pool, p => sqlx::query_as(AssertSqlSafe(sql))
            .bind(id)
            .fetch_optional(p)
            .await)?;
        let mut st = row.map(StudyRecord::try_from).transpose()?;
        if let Some(s) = st.as_mut() {
            self.fill_study_tags(std::slice::from_mut(s)).await?;
        }
        Ok(st)
    }

    async fn fill_study_tags(&self, studies: &mut [StudyRecord]) -> Result<(), StoreError> {
        if studies.is_empty() {
            return Ok(());
        }
        let ids: Vec<&str> = studies.iter().map(|s| s.id.as_str()).collect();
        let mut by_id = self.tags_of(ResourceKind::Study, &ids).await?;
        for s in studies {
            s.tags = by_id.remove(&s.id).unwrap_or_default();
        }
        Ok(())
    }

    /// A page of studies, newest first, and the number matching.
    pub async fn studies(&self, f: &StudyFilter) -> Result<(Vec<StudyRecord>, u64), StoreError> {
        let mut tags = f.tags.clone();
        tags.sort();
        tags.dedup();
        let tags_json = serde_json::to_string(&tags).unwrap_or_else(|_| "[]".into());
        let filter = study_where(self.pool.dialect());
        let list_sql = format!(
            "SELECT {STUDY_COLUMNS} FROM studies {filter} ORDER BY seq DESC LIMIT $6 OFFSET $7"
        );
        let count_sql = format!("SELECT COUNT(*) FROM studies {filter}");
        macro_rules! bind_filter {
            ($q:expr) => {
                $q.bind(f.status)
                    .bind(f.owner.as_deref())
                    .bind(tags.len() as i64)
                    .bind(&tags_json)
                    .bind(ResourceKind::Study)
            };
        }
        let rows: Vec<StudyRow> = on_pool!(&self.pool, p => bind_filter!(sqlx::query_as(AssertSqlSafe(list_sql)))
            .bind(i64::from(f.limit))
            .bind(i64::try_from(f.offset).unwrap_or(i64::MAX))
            .fetch_all(p)
            .await)?;
        let total: i64 = on_pool!(&self.pool, p => bind_filter!(sqlx::query_scalar(AssertSqlSafe(count_sql)))
            .fetch_one(p)
            .await)?;
        let mut list = rows
            .into_iter()
            .map(StudyRecord::try_from)
            .collect::<Result<Vec<_>, _>>()?;
        self.fill_study_tags(&mut list).await?;
        Ok((list, total.max(0) as u64))
    }

    /// A study's points in index order, with their jobs' state.
    pub async fn study_points(&self, study_id: &str) -> Result<Vec<PointRecord>, StoreError> {
        let rows: Vec<PointRowDb> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT p.idx, p.values_json, p.job_id, p.warm_start_job_id, p.start, p.status,
                    p.iterations, p.mass_kg, p.max_q_pa, p.cone_half_angle_deg,
                    p.parachute_diameter_m, p.switch_time_s, p.wall_s,
                    j.status AS job_status, j.mass_kg AS job_mass_kg, j.max_q_pa AS job_max_q_pa,
                    p.retry_job_id, r.status AS retry_status
             FROM study_points p LEFT JOIN jobs j ON j.id = p.job_id
               LEFT JOIN jobs r ON r.id = p.retry_job_id
             WHERE p.study_id = $1 ORDER BY p.idx",
        )
        .bind(study_id)
        .fetch_all(p)
        .await)?;
        rows.into_iter().map(PointRecord::try_from).collect()
    }

    /// Studies the coordinator must look at: not finished, or with points
    /// whose jobs ended but were not yet taken in.
    pub async fn active_study_ids(&self) -> Result<Vec<String>, StoreError> {
        Ok(on_pool!(&self.pool, p => sqlx::query_scalar(
            "SELECT id FROM studies s WHERE s.deleted_at IS NULL
               AND (s.status IN ($1, $2)
                    OR EXISTS (SELECT 1 FROM study_points p WHERE p.study_id = s.id
                               AND p.status IS NULL AND p.job_id IS NOT NULL))
             ORDER BY seq",
        )
        .bind(StudyStatus::Queued)
        .bind(StudyStatus::Running)
        .fetch_all(p)
        .await)?)
    }

    /// Stored events of a study with id `> after`, in order.
    pub async fn study_events(
        &self,
        study_id: &str,
        after: u64,
    ) -> Result<Vec<StudyEvent>, StoreError> {
        let rows: Vec<StudyEventRow> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT event_id, event, data FROM study_events WHERE study_id = $1 AND event_id > $2 ORDER BY event_id",
        )
        .bind(study_id)
        .bind(i64::try_from(after).unwrap_or(i64::MAX))
        .fetch_all(p)
        .await)?;
        Ok(rows
            .into_iter()
            .map(|r| StudyEvent {
                event_id: r.event_id.max(0) as u64,
                event: r.event,
                data: r.data,
            })
            .collect())
    }

    /// Wall time of a finished job (from its start to its end), if known.
    pub async fn job_wall_s(&self, job_id: &str) -> Result<Option<f64>, StoreError> {
        let sql = self.pool.dialect().pick(
            "SELECT (julianday(finished_at) - julianday(started_at)) * 86400.0 FROM jobs WHERE id = $1",
            "SELECT EXTRACT(EPOCH FROM finished_at::timestamptz - started_at::timestamptz)::float8
             FROM jobs WHERE id = $1",
        );
        let row: Option<(Option<f64>,)> = on_pool!(&self.pool, p => sqlx::query_as(sql)
        .bind(job_id)
        .fetch_optional(p)
        .await)?;
        Ok(row.and_then(|r| r.0))
    }
}

async fn insert_point_tx(tx: &mut Tx, study_id: &str, p: &NewPoint) -> Result<(), StoreError> {
    let values = serde_json::to_string(&p.values).map_err(|e| StoreError::Decode(e.to_string()))?;
    on_tx!(&mut *tx, c => sqlx::query(
        "INSERT INTO study_points (study_id, idx, values_json, job_id, warm_start_job_id, start)
         VALUES ($1, $2, $3, $4, $5, $6)",
    )
    .bind(study_id)
    .bind(i64::from(p.index))
    .bind(values)
    .bind(p.job_id.as_deref())
    .bind(p.warm_start_job_id.as_deref())
    .bind(p.start.map(Start::as_str))
    .execute(&mut *c)
    .await.map(|r| r.rows_affected()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use super::*;
    use crate::case::Case;

    /// A deleted study whose running point has not stopped yet stays for the
    /// next `gc`: its worker still writes that job's end.
    #[test]
    fn gc_waits_for_a_deleted_studys_running_point_to_stop() {
        let rt = tokio::runtime::Runtime::new().unwrap();
        let dir = tempfile::tempdir().unwrap();
        let (store, writer) = rt.block_on(Store::open(&dir.path().join("t.db"))).unwrap();
        let base = include_str!("../../examples/glide_baseline.json");
        let spec = StudySpec::from_json(&format!(
            r#"{{"name": "s", "base_case": {base}, "sweep": {{"kind": "grid",
                 "parameters": [{{"path": "constraints.q_max_pa", "values": [900]}}]}}}}"#
        ))
        .unwrap();
        let point = NewPoint {
            index: 0,
            values: vec![("constraints.q_max_pa".into(), 900.0)],
            job_id: Some("j0".into()),
            warm_start_job_id: None,
            start: None,
        };
        let case = Case::from_json(base).unwrap();
        let job = NewJob {
            id: "j0",
            case: &case,
            owner: "ann",
            idempotency_key: None,
            study: Some(("s1", 0)),
        };
        rt.block_on(store.insert_study(
            "s1",
            &spec,
            "ann",
            &[point],
            &[job],
            &QueueLimits::UNLIMITED,
        ))
        .unwrap();
        rt.block_on(store.claim("test-node", Duration::from_secs(30)))
            .unwrap()
            .unwrap();
        rt.block_on(async {
            while store.job("j0").await.unwrap().unwrap().status != JobStatus::Running {
                tokio::time::sleep(Duration::from_millis(10)).await;
            }
            assert_eq!(store.job("j0").await.unwrap().unwrap().owner, "ann");
            assert!(
                store
                    .soft_delete(ResourceKind::Study, "s1", "ann")
                    .await
                    .unwrap()
            );
            assert!(
                store.job("j0").await.unwrap().is_none(),
                "the child went with it"
            );
            let r = store.gc(Some(Duration::ZERO), None).await.unwrap();
            assert_eq!((r.deleted_studies_purged, r.deleted_jobs_purged), (0, 0));
            // The worker stops it: now both go.
            store
                .finish("j0", JobStatus::Cancelled, None)
                .await
                .unwrap();
            let r = store.gc(Some(Duration::ZERO), None).await.unwrap();
            assert_eq!((r.deleted_studies_purged, r.deleted_jobs_purged), (1, 1));
            let left: i64 = sqlx::query_scalar(
                "SELECT (SELECT COUNT(*) FROM studies) + (SELECT COUNT(*) FROM jobs)
                      + (SELECT COUNT(*) FROM study_points) + (SELECT COUNT(*) FROM history)",
            )
            .fetch_one(store.sqlite_pool())
            .await
            .unwrap();
            assert_eq!(left, 0);
            writer.close().await;
        });
    }
}
