//! Studies in the database (migration 0004): the study, its points, its
//! SSE events. Child jobs go through the ordinary job writer
//! ([`Store::insert_job_in`]); the study's own rows are written here, in
//! short transactions, by the studies coordinator (one task) and the
//! submit/cancel handlers (under the coordinator's lock).

use serde::{Deserialize, Serialize};
use serde_json::Value;
use sqlx::Row;
use sqlx::sqlite::SqliteRow;

use super::{Store, StoreError, now_rfc3339};
use crate::study::{DesignRow, PointRow, Start, StudySpec};
use crate::team::{Action, ResourceKind};

/// A study's status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, sqlx::Type)]
#[serde(rename_all = "snake_case")]
#[sqlx(rename_all = "snake_case")]
pub enum StudyStatus {
    /// No point has started yet.
    Queued,
    Running,
    /// Every point ran to a final status (a threshold search: it has ended).
    Finished,
    Cancelled,
}

impl StudyStatus {
    pub const ALL: [StudyStatus; 4] = [
        StudyStatus::Queued,
        StudyStatus::Running,
        StudyStatus::Finished,
        StudyStatus::Cancelled,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            StudyStatus::Queued => "queued",
            StudyStatus::Running => "running",
            StudyStatus::Finished => "finished",
            StudyStatus::Cancelled => "cancelled",
        }
    }

    pub fn parse(s: &str) -> Option<StudyStatus> {
        Self::ALL.into_iter().find(|x| x.as_str() == s)
    }

    pub fn is_terminal(self) -> bool {
        matches!(self, StudyStatus::Finished | StudyStatus::Cancelled)
    }
}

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
    /// Team use (issue 13): the same annotations as a job's.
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
    pub recorded: Option<String>,
    pub iterations: Option<u32>,
    pub mass_kg: Option<f64>,
    pub max_q_pa: Option<f64>,
    pub design: Option<DesignRow>,
    pub wall_s: Option<f64>,
    /// The job's status (None: no job yet).
    pub job_status: Option<String>,
    pub job_mass_kg: Option<f64>,
    pub job_max_q_pa: Option<f64>,
}

impl PointRecord {
    /// The point's status: recorded, else its job's, else `queued` (not yet due).
    pub fn status(&self) -> &str {
        self.recorded
            .as_deref()
            .or(self.job_status.as_deref())
            .unwrap_or("queued")
    }

    pub fn is_final(&self) -> bool {
        self.recorded.is_some()
    }

    /// The row of the results table.
    pub fn row(&self) -> PointRow {
        PointRow {
            index: self.index,
            values: crate::study::values_json(&self.values),
            job_id: self.job_id.clone(),
            status: self.status().to_string(),
            iterations: self.iterations,
            mass_kg: self.mass_kg.or(self.job_mass_kg),
            max_q_pa: self.max_q_pa.or(self.job_max_q_pa),
            design: self.design,
            wall_s: self.wall_s,
            start: self.start,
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
    pub offset: u32,
}

/// Study transactions read, then write: take the write lock up front.
const IMMEDIATE: &str = "BEGIN IMMEDIATE";

// Deleted studies (issue 13) are invisible to every read until `edlopt gc`
// purges them, as deleted jobs are.
const STUDY_BY_ID: &str =
    "SELECT id, name, owner, status, spec_json, created_at, finished_at, threshold_json,
            note, annotation_version
     FROM studies WHERE id = ? AND deleted_at IS NULL";

/// ?1 status, ?2 owner, ?3 number of tags, ?4 the tags (JSON), ?5 the kind.
const STUDY_WHERE: &str = "WHERE deleted_at IS NULL AND (?1 IS NULL OR status = ?1)
       AND (?2 IS NULL OR owner = ?2)
       AND (?3 = 0 OR (SELECT COUNT(*) FROM tags t WHERE t.kind = ?5 AND t.resource_id = studies.id
                        AND t.tag IN (SELECT value FROM json_each(?4))) = ?3)";

fn study_from_row(r: &SqliteRow) -> Result<StudyRecord, StoreError> {
    let id: String = r.get(0);
    let spec_json: String = r.get(4);
    let spec: StudySpec = serde_json::from_str(&spec_json)
        .map_err(|e| StoreError::Decode(format!("spec of study {id}: {e}")))?;
    let threshold = r
        .get::<Option<String>, _>(7)
        .and_then(|t| serde_json::from_str(&t).ok());
    Ok(StudyRecord {
        id,
        name: r.get(1),
        owner: r.get(2),
        status: r
            .try_get::<StudyStatus, _>(3)
            .map_err(|e| StoreError::Decode(format!("study status: {e}")))?,
        spec,
        created_at: r.get(5),
        finished_at: r.get(6),
        threshold,
        note: r.get(8),
        annotation_version: u32::try_from(r.get::<i64, _>(9)).unwrap_or(0),
        tags: Vec::new(),
    })
}

fn point_from_row(r: &SqliteRow) -> Result<PointRecord, StoreError> {
    let values_json: String = r.get(1);
    let values: Vec<(String, f64)> = serde_json::from_str(&values_json)
        .map_err(|e| StoreError::Decode(format!("point values: {e}")))?;
    let recorded: Option<String> = r.get(5);
    let design = recorded.as_ref().map(|_| DesignRow {
        cone_half_angle_deg: r.get(9),
        parachute_diameter_m: r.get(10),
        switch_time_s: r.get(11),
    });
    Ok(PointRecord {
        index: u32::try_from(r.get::<i64, _>(0)).unwrap_or(0),
        values,
        job_id: r.get(2),
        warm_start_job_id: r.get(3),
        start: r
            .get::<Option<String>, _>(4)
            .as_deref()
            .and_then(Start::parse),
        recorded,
        iterations: r
            .get::<Option<i64>, _>(6)
            .and_then(|i| u32::try_from(i).ok()),
        mass_kg: r.get(7),
        max_q_pa: r.get(8),
        design,
        wall_s: r.get(12),
        job_status: r.get(13),
        job_mass_kg: r.get(14),
        job_max_q_pa: r.get(15),
    })
}

async fn append_event_tx(
    tx: &mut sqlx::Transaction<'_, sqlx::Sqlite>,
    study_id: &str,
    event: &str,
    data: &Value,
) -> Result<u64, sqlx::Error> {
    let next: i64 = sqlx::query_scalar(
        "SELECT COALESCE(MAX(event_id), 0) + 1 FROM study_events WHERE study_id = ?",
    )
    .bind(study_id)
    .fetch_one(&mut **tx)
    .await?;
    sqlx::query("INSERT INTO study_events (study_id, event_id, event, data) VALUES (?, ?, ?, ?)")
        .bind(study_id)
        .bind(next)
        .bind(event)
        .bind(data.to_string())
        .execute(&mut **tx)
        .await?;
    Ok(next.max(0) as u64)
}

impl Store {
    /// Store a new study and its first points (one transaction).
    pub async fn insert_study(
        &self,
        id: &str,
        spec: &StudySpec,
        owner: &str,
        points: &[NewPoint],
    ) -> Result<(), StoreError> {
        let spec_json =
            serde_json::to_string(spec).map_err(|e| StoreError::Decode(e.to_string()))?;
        let at = now_rfc3339();
        let mut tx = self.pool.begin_with(IMMEDIATE).await?;
        sqlx::query(
            "INSERT INTO studies (id, name, owner, kind, status, spec_json, created_at) VALUES (?, ?, ?, ?, ?, ?, ?)",
        )
        .bind(id)
        .bind(&spec.name)
        .bind(owner)
        .bind(spec.kind().as_str())
        .bind(StudyStatus::Queued)
        .bind(&spec_json)
        .bind(&at)
        .execute(&mut *tx)
        .await?;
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
        append_event_tx(
            &mut tx,
            id,
            "status",
            &serde_json::json!({"status": StudyStatus::Queued}),
        )
        .await?;
        tx.commit().await?;
        Ok(())
    }

    /// Add a point to a study (a threshold attempt).
    pub async fn insert_point(&self, study_id: &str, p: &NewPoint) -> Result<(), StoreError> {
        let mut tx = self.pool.begin_with(IMMEDIATE).await?;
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
        sqlx::query(
            "UPDATE study_points SET job_id = ?, warm_start_job_id = ? WHERE study_id = ? AND idx = ? AND job_id IS NULL",
        )
        .bind(job_id)
        .bind(warm_start_job_id)
        .bind(study_id)
        .bind(i64::from(index))
        .execute(&self.pool)
        .await?;
        Ok(())
    }

    /// Take a finished point in: its row, and a `point` event. Returns the event id.
    pub async fn record_point(&self, study_id: &str, row: &PointRow) -> Result<u64, StoreError> {
        let mut tx = self.pool.begin_with(IMMEDIATE).await?;
        let d = row.design;
        let changed = sqlx::query(
            "UPDATE study_points SET status = ?, iterations = ?, mass_kg = ?, max_q_pa = ?,
               cone_half_angle_deg = ?, parachute_diameter_m = ?, switch_time_s = ?, wall_s = ?
             WHERE study_id = ? AND idx = ? AND status IS NULL",
        )
        .bind(&row.status)
        .bind(row.iterations.map(i64::from))
        .bind(row.mass_kg)
        .bind(row.max_q_pa)
        .bind(d.and_then(|d| d.cone_half_angle_deg))
        .bind(d.and_then(|d| d.parachute_diameter_m))
        .bind(d.and_then(|d| d.switch_time_s))
        .bind(row.wall_s)
        .bind(study_id)
        .bind(i64::from(row.index))
        .execute(&mut *tx)
        .await?
        .rows_affected();
        let id = if changed > 0 {
            let data = serde_json::to_value(row).map_err(|e| StoreError::Decode(e.to_string()))?;
            append_event_tx(&mut tx, study_id, "point", &data).await?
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
        let mut tx = self.pool.begin_with(IMMEDIATE).await?;
        let finished_at = status.is_terminal().then(now_rfc3339);
        let changed = sqlx::query(
            "UPDATE studies SET status = ?, finished_at = COALESCE(?, finished_at),
               threshold_json = COALESCE(?, threshold_json)
             WHERE id = ? AND status NOT IN ('finished', 'cancelled') AND status <> ?",
        )
        .bind(status)
        .bind(finished_at)
        .bind(threshold.map(Value::to_string))
        .bind(study_id)
        .bind(status)
        .execute(&mut *tx)
        .await?
        .rows_affected();
        if changed > 0 {
            append_event_tx(
                &mut tx,
                study_id,
                "status",
                &serde_json::json!({"status": status}),
            )
            .await?;
            if status.is_terminal() {
                let t: Option<String> =
                    sqlx::query_scalar("SELECT threshold_json FROM studies WHERE id = ?")
                        .bind(study_id)
                        .fetch_one(&mut *tx)
                        .await?;
                let t: Value = t
                    .and_then(|t| serde_json::from_str(&t).ok())
                    .unwrap_or(Value::Null);
                append_event_tx(
                    &mut tx,
                    study_id,
                    "done",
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
        sqlx::query("UPDATE studies SET threshold_json = ? WHERE id = ?")
            .bind(t.to_string())
            .bind(study_id)
            .execute(&self.pool)
            .await?;
        Ok(())
    }

    pub async fn study(&self, id: &str) -> Result<Option<StudyRecord>, StoreError> {
        let row = sqlx::query(STUDY_BY_ID)
            .bind(id)
            .fetch_optional(&self.pool)
            .await?;
        let mut st = row.map(|r| study_from_row(&r)).transpose()?;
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
        // Only the fixed STUDY_WHERE text is interpolated (no user input).
        let list_sql = format!(
            "SELECT id, name, owner, status, spec_json, created_at, finished_at, threshold_json,
                    note, annotation_version
             FROM studies {STUDY_WHERE} ORDER BY seq DESC LIMIT ?6 OFFSET ?7"
        );
        let rows = sqlx::query(sqlx::AssertSqlSafe(list_sql))
            .bind(f.status)
            .bind(f.owner.as_deref())
            .bind(tags.len() as i64)
            .bind(&tags_json)
            .bind(ResourceKind::Study)
            .bind(i64::from(f.limit))
            .bind(i64::from(f.offset))
            .fetch_all(&self.pool)
            .await?;
        let count_sql = format!("SELECT COUNT(*) FROM studies {STUDY_WHERE}");
        let total: i64 = sqlx::query_scalar(sqlx::AssertSqlSafe(count_sql))
            .bind(f.status)
            .bind(f.owner.as_deref())
            .bind(tags.len() as i64)
            .bind(&tags_json)
            .bind(ResourceKind::Study)
            .fetch_one(&self.pool)
            .await?;
        let mut list = rows
            .iter()
            .map(study_from_row)
            .collect::<Result<Vec<_>, _>>()?;
        self.fill_study_tags(&mut list).await?;
        Ok((list, total.max(0) as u64))
    }

    /// A study's points in index order, with their jobs' state.
    pub async fn study_points(&self, study_id: &str) -> Result<Vec<PointRecord>, StoreError> {
        let rows = sqlx::query(
            "SELECT p.idx, p.values_json, p.job_id, p.warm_start_job_id, p.start, p.status,
                    p.iterations, p.mass_kg, p.max_q_pa, p.cone_half_angle_deg,
                    p.parachute_diameter_m, p.switch_time_s, p.wall_s,
                    j.status, j.mass_kg, j.max_q_pa
             FROM study_points p LEFT JOIN jobs j ON j.id = p.job_id
             WHERE p.study_id = ? ORDER BY p.idx",
        )
        .bind(study_id)
        .fetch_all(&self.pool)
        .await?;
        rows.iter().map(point_from_row).collect()
    }

    /// Studies the coordinator must look at: not finished, or with points
    /// whose jobs ended but were not yet taken in.
    pub async fn active_study_ids(&self) -> Result<Vec<String>, StoreError> {
        Ok(sqlx::query_scalar(
            "SELECT id FROM studies s WHERE s.deleted_at IS NULL
               AND (s.status IN ('queued', 'running')
                    OR EXISTS (SELECT 1 FROM study_points p WHERE p.study_id = s.id
                               AND p.status IS NULL AND p.job_id IS NOT NULL))
             ORDER BY seq",
        )
        .fetch_all(&self.pool)
        .await?)
    }

    /// Stored events of a study with id `> after`, in order.
    pub async fn study_events(
        &self,
        study_id: &str,
        after: u64,
    ) -> Result<Vec<StudyEvent>, StoreError> {
        let rows = sqlx::query(
            "SELECT event_id, event, data FROM study_events WHERE study_id = ? AND event_id > ? ORDER BY event_id",
        )
        .bind(study_id)
        .bind(i64::try_from(after).unwrap_or(i64::MAX))
        .fetch_all(&self.pool)
        .await?;
        Ok(rows
            .iter()
            .map(|r| StudyEvent {
                event_id: r.get::<i64, _>(0).max(0) as u64,
                event: r.get(1),
                data: r.get(2),
            })
            .collect())
    }

    /// Wall time of a finished job (from its start to its end), if known.
    pub async fn job_wall_s(&self, job_id: &str) -> Result<Option<f64>, StoreError> {
        let row: Option<(Option<f64>,)> = sqlx::query_as(
            "SELECT (julianday(finished_at) - julianday(started_at)) * 86400.0 FROM jobs WHERE id = ?",
        )
        .bind(job_id)
        .fetch_optional(&self.pool)
        .await?;
        Ok(row.and_then(|r| r.0))
    }
}

async fn insert_point_tx(
    tx: &mut sqlx::Transaction<'_, sqlx::Sqlite>,
    study_id: &str,
    p: &NewPoint,
) -> Result<(), StoreError> {
    let values = serde_json::to_string(&p.values).map_err(|e| StoreError::Decode(e.to_string()))?;
    sqlx::query(
        "INSERT INTO study_points (study_id, idx, values_json, job_id, warm_start_job_id, start)
         VALUES (?, ?, ?, ?, ?, ?)",
    )
    .bind(study_id)
    .bind(i64::from(p.index))
    .bind(values)
    .bind(p.job_id.as_deref())
    .bind(p.warm_start_job_id.as_deref())
    .bind(p.start.map(Start::as_str))
    .execute(&mut **tx)
    .await?;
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
        rt.block_on(store.insert_study("s1", &spec, "ann", &[point]))
            .unwrap();
        let case = Case::from_json(base).unwrap();
        rt.block_on(store.insert_job_in("j0", &case, "ann", Some(("s1".into(), 0))))
            .unwrap();
        store.job_started_blocking("j0").unwrap();
        rt.block_on(async {
            while store.job("j0").await.unwrap().unwrap().status != "running" {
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
            store.finish("j0", "cancelled", None).await.unwrap();
            let r = store.gc(Some(Duration::ZERO), None).await.unwrap();
            assert_eq!((r.deleted_studies_purged, r.deleted_jobs_purged), (1, 1));
            let left: i64 = sqlx::query_scalar(
                "SELECT (SELECT COUNT(*) FROM studies) + (SELECT COUNT(*) FROM jobs)
                      + (SELECT COUNT(*) FROM study_points) + (SELECT COUNT(*) FROM history)",
            )
            .fetch_one(&store.pool)
            .await
            .unwrap();
            assert_eq!(left, 0);
            writer.close().await;
        });
    }
}
