//! A study's points in the database: created with the study or later (a
//! threshold's attempts), given their jobs as they fall due, and taken in
//! as their jobs end.

use super::db::{Tx, on_pool, on_tx};
use super::studies::append_event_tx;
use super::{Store, StoreError};
use crate::status::{JobStatus, SseEvent};
use crate::study::{DesignRow, PointRow, Start};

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
    /// An `entry_3dof` point's objective value (planar points: none).
    pub objective_value: Option<f64>,
    pub max_q_pa: Option<f64>,
    pub design: Option<DesignRow>,
    pub wall_s: Option<f64>,
    /// The job's status (None: no job yet).
    pub job_status: Option<JobStatus>,
    pub job_mass_kg: Option<f64>,
    pub job_objective_value: Option<f64>,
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
            objective_value: self.objective_value.or(self.job_objective_value),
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
    objective_value: Option<f64>,
    max_q_pa: Option<f64>,
    cone_half_angle_deg: Option<f64>,
    parachute_diameter_m: Option<f64>,
    switch_time_s: Option<f64>,
    wall_s: Option<f64>,
    job_status: Option<JobStatus>,
    job_mass_kg: Option<f64>,
    job_objective_value: Option<f64>,
    job_max_q_pa: Option<f64>,
    retry_job_id: Option<String>,
    retry_status: Option<JobStatus>,
}

impl TryFrom<PointRowDb> for PointRecord {
    type Error = StoreError;

    fn try_from(r: PointRowDb) -> Result<PointRecord, StoreError> {
        let values: Vec<(String, f64)> = serde_json::from_str(&r.values_json)
            .map_err(|e| StoreError::Decode(format!("point values: {e}")))?;
        // An entry_3dof point (one with an objective value) has no design.
        let planar = r.objective_value.is_none() && r.job_objective_value.is_none();
        let design = r.status.filter(|_| planar).map(|_| DesignRow {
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
            objective_value: r.objective_value,
            max_q_pa: r.max_q_pa,
            design,
            wall_s: r.wall_s,
            job_status: r.job_status,
            job_mass_kg: r.job_mass_kg,
            job_objective_value: r.job_objective_value,
            job_max_q_pa: r.job_max_q_pa,
            retry_job_id: r.retry_job_id,
            retry_status: r.retry_status,
        })
    }
}

impl Store {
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
               start = COALESCE($11, start), objective_value = $12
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
        .bind(row.objective_value)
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

    /// A study's points in index order, with their jobs' state.
    pub async fn study_points(&self, study_id: &str) -> Result<Vec<PointRecord>, StoreError> {
        let rows: Vec<PointRowDb> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT p.idx, p.values_json, p.job_id, p.warm_start_job_id, p.start, p.status,
                    p.iterations, p.mass_kg, p.objective_value, p.max_q_pa, p.cone_half_angle_deg,
                    p.parachute_diameter_m, p.switch_time_s, p.wall_s,
                    j.status AS job_status, j.mass_kg AS job_mass_kg,
                    j.objective_value AS job_objective_value, j.max_q_pa AS job_max_q_pa,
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

    /// Wall time of a finished job (from its start to its end), if known.
    pub async fn job_wall_s(&self, job_id: &str) -> Result<Option<f64>, StoreError> {
        let sql = self.pool.dialect().pick(
            "SELECT (julianday(finished_at) - julianday(started_at)) * 86400.0 FROM jobs WHERE id = $1",
            "SELECT EXTRACT(EPOCH FROM finished_at::timestamptz - started_at::timestamptz)::float8
             FROM jobs WHERE id = $1",
        );
        let wall_s: Option<Option<f64>> = on_pool!(&self.pool, p => sqlx::query_scalar(sql)
        .bind(job_id)
        .fetch_optional(p)
        .await)?;
        Ok(wall_s.flatten())
    }
}

pub(super) async fn insert_point_tx(
    tx: &mut Tx,
    study_id: &str,
    p: &NewPoint,
) -> Result<(), StoreError> {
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
