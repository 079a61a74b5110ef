//! Import of a finished job (a bundle from another server) in one transaction.

use serde_json::Value;

use super::annotations::insert_tags_tx;
use super::history::record_tx;
use crate::case::JobCase;
use crate::result::ProgressEvent;
use crate::status::JobStatus;
use crate::store::db::on_tx;
use crate::store::jobs::{
    insert_iteration_tx, insert_result_tx, insert_transition, update_progress_tx,
};
use crate::store::{EncodedResult, Store, StoreError, now_rfc3339};
use crate::team::{Action, ResourceKind};

/// A job to import: finished, with its result and iteration history.
pub struct ImportedJob<'a> {
    pub id: &'a str,
    pub case: &'a JobCase,
    /// The result, encoded (off the runtime) by the caller, and the status it ended in.
    pub result: &'a EncodedResult,
    pub status: JobStatus,
    pub iterations: &'a [ProgressEvent],
    pub owner: &'a str,
    pub tags: &'a [String],
    pub note: &'a str,
    pub source: &'a Value,
    pub created_at: &'a str,
}

impl Store {
    /// Store an imported, finished job in one transaction.
    pub async fn import_job(&self, job: &ImportedJob<'_>) -> Result<(), StoreError> {
        let case_json =
            serde_json::to_string(job.case).map_err(|e| StoreError::Decode(e.to_string()))?;
        let encoded = job.result;
        let status = job.status;
        let at = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        on_tx!(&mut tx, c => sqlx::query(
            "INSERT INTO jobs (id, name, problem, status, case_json, created_at, started_at, finished_at,
                               mass_kg, max_q_pa, objective_value, owner, note, source_json)
             VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14)",
        )
        .bind(job.id)
        .bind(job.case.name())
        .bind(job.case.problem())
        .bind(status)
        .bind(&case_json)
        .bind(job.created_at)
        .bind(&at)
        .bind(&at)
        .bind(encoded.mass_kg)
        .bind(encoded.max_q_pa)
        .bind(encoded.objective_value)
        .bind(job.owner)
        .bind(job.note)
        .bind(job.source.to_string())
        .execute(&mut *c)
        .await.map(|r| r.rows_affected()))?;
        let mut next = 0u32;
        for e in job.iterations {
            insert_iteration_tx(&mut tx, job.id, e).await?;
            next = next.max(e.iteration.saturating_add(1));
        }
        if let Some(last) = job.iterations.iter().max_by_key(|e| e.iteration) {
            update_progress_tx(&mut tx, job.id, last).await?;
        }
        insert_result_tx(&mut tx, job.id, encoded).await?;
        // The documented event ids: queued 4n (n = 0 at submission), final 4n+2.
        insert_transition(&mut tx, job.id, 0, JobStatus::Queued, &at).await?;
        insert_transition(&mut tx, job.id, next, status, &at).await?;
        insert_tags_tx(&mut tx, ResourceKind::Job, job.id, job.tags).await?;
        record_tx(
            &mut tx,
            ResourceKind::Job,
            job.id,
            &at,
            job.owner,
            Action::Import,
            Some(job.source),
        )
        .await?;
        tx.commit().await?;
        Ok(())
    }
}
