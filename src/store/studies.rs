//! Studies in the database (migration 0004): the study, its points, its
//! SSE events. The jobs a study queues at submission are inserted with it
//! ([`Store::insert_study`]); later ones go through the ordinary job writer
//! ([`Store::insert_queued`]); both are admitted like any job
//! ([`super::admission`]). The study's own rows are written here, in short
//! transactions, by the studies coordinator (one task) and the
//! submit/cancel handlers (under the coordinator's lock).

use sqlx::{AssertSqlSafe, Database, Encode, QueryBuilder, Type};

use super::admission::{Admitter, QueueLimits};
use super::db::{Tx, on_pool, on_tx};
use super::jobs::{NewJob, insert_queued_tx};
use super::list::{distinct_tags, push_tags_filter};
use super::study_points::insert_point_tx;
pub use super::study_points::{NewPoint, PointRecord};
use super::writer::status_event;
use super::{Store, StoreError, now_rfc3339};
use crate::status::{JobStatus, SseEvent, StudyStatus};
use crate::study::StudySpec;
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

/// `WHERE` of a study listing, every user value bound. Deleted studies are
/// invisible to every read until `edlopt gc` purges them, as deleted jobs are.
fn push_study_where<DB: Database>(qb: &mut QueryBuilder<DB>, f: &StudyFilter, tags: &[String])
where
    StudyStatus: for<'t> Encode<'t, DB> + Type<DB>,
    ResourceKind: for<'t> Encode<'t, DB> + Type<DB>,
    String: for<'t> Encode<'t, DB> + Type<DB>,
    i64: for<'t> Encode<'t, DB> + Type<DB>,
{
    qb.push(" WHERE deleted_at IS NULL");
    if let Some(status) = f.status {
        qb.push(" AND status = ").push_bind(status);
    }
    if let Some(owner) = &f.owner {
        qb.push(" AND owner = ").push_bind(owner.clone());
    }
    push_tags_filter(qb, ResourceKind::Study, "studies.id", tags);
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
struct StudyEventRow {
    event_id: i64,
    event: String,
    data: String,
}

pub(super) async fn append_event_tx(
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
        let tags = distinct_tags(&f.tags);
        let rows: Vec<StudyRow> = on_pool!(&self.pool, p => {
            let mut qb = QueryBuilder::new(format!("SELECT {STUDY_COLUMNS} FROM studies"));
            push_study_where(&mut qb, f, &tags);
            qb.push(" ORDER BY seq DESC LIMIT ")
                .push_bind(i64::from(f.limit))
                .push(" OFFSET ")
                .push_bind(i64::try_from(f.offset).unwrap_or(i64::MAX));
            qb.build_query_as().fetch_all(p).await
        })?;
        let total: i64 = on_pool!(&self.pool, p => {
            let mut qb = QueryBuilder::new("SELECT COUNT(*) FROM studies");
            push_study_where(&mut qb, f, &tags);
            qb.build_query_scalar().fetch_one(p).await
        })?;
        let mut list = rows
            .into_iter()
            .map(StudyRecord::try_from)
            .collect::<Result<Vec<_>, _>>()?;
        self.fill_study_tags(&mut list).await?;
        Ok((list, total.max(0) as u64))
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
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use super::*;
    use crate::case::JobCase;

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
        let case = JobCase::from_json(base).unwrap();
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
