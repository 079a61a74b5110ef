//! Deletion: soft deletion of a resource (a study's child jobs with it),
//! and `edlopt gc`'s purging of deleted and old finished resources.

use std::time::Duration;

use serde::Serialize;
// Dynamic SQL here only ever interpolates `ResourceKind::table()`, a fixed
// table name per enum variant (audited: no user input reaches it).
use sqlx::AssertSqlSafe;

use super::history::record_tx;
use crate::status::JobStatus;
use crate::store::db::{Tx, on_tx};
use crate::store::time::rfc3339_ago;
use crate::store::{Store, StoreError, now_rfc3339};
use crate::team::{Action, ResourceKind};

/// What `edlopt gc` removed.
#[derive(Debug, Clone, Default, Serialize)]
pub struct GcReport {
    /// Deleted jobs, a deleted study's child jobs included.
    pub deleted_jobs_purged: u64,
    pub finished_jobs_purged: u64,
    pub deleted_studies_purged: u64,
}

impl Store {
    /// Mark a live resource deleted; whether it was live. A study's child
    /// jobs go with it (each with its own `delete` entry naming the study).
    pub async fn soft_delete(
        &self,
        kind: ResourceKind,
        id: &str,
        actor: &str,
    ) -> Result<bool, StoreError> {
        let at = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        let sql = format!(
            "UPDATE {} SET deleted_at = $1 WHERE id = $2 AND deleted_at IS NULL",
            kind.table()
        );
        let res = on_tx!(&mut tx, c => sqlx::query(AssertSqlSafe(sql))
            .bind(&at)
            .bind(id)
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
        if res != 1 {
            return Ok(false);
        }
        record_tx(&mut tx, kind, id, &at, actor, Action::Delete, None).await?;
        if kind == ResourceKind::Study {
            delete_children_tx(&mut tx, id, &at, actor).await?;
        }
        tx.commit().await?;
        Ok(true)
    }

    /// Purge deleted studies (with their child jobs, points and events) and
    /// deleted jobs older than `deleted_older_than`, and finished jobs older
    /// than `finished_older_than` (their iterations, transitions, results,
    /// tags and history with them). Retention leaves a live study's child
    /// jobs alone: a study goes whole, by deletion. A deleted job still
    /// stopping (its worker writes its end yet) waits for a later run, as
    /// does its study. Nothing else is touched.
    pub async fn gc(
        &self,
        deleted_older_than: Option<Duration>,
        finished_older_than: Option<Duration>,
    ) -> Result<GcReport, StoreError> {
        let mut report = GcReport::default();
        let mut tx = self.pool.begin_write().await?;
        if let Some(age) = deleted_older_than {
            // $2, $3: queued and running (a deleted job still stopping waits
            // for a later run, as does its study).
            let studies: Vec<String> = on_tx!(&mut tx, c => sqlx::query_scalar(
                "SELECT id FROM studies s WHERE deleted_at IS NOT NULL AND deleted_at <= $1
                 AND NOT EXISTS (SELECT 1 FROM jobs j WHERE j.study_id = s.id
                                 AND j.status IN ($2, $3))",
            )
            .bind(rfc3339_ago(age))
            .bind(JobStatus::Queued)
            .bind(JobStatus::Running)
            .fetch_all(&mut *c)
            .await)?;
            for id in &studies {
                report.deleted_jobs_purged += purge_study_tx(&mut tx, id).await?;
                report.deleted_studies_purged += 1;
            }
            let ids: Vec<String> = on_tx!(&mut tx, c => sqlx::query_scalar(
                "SELECT id FROM jobs WHERE deleted_at IS NOT NULL AND deleted_at <= $1
                 AND status NOT IN ($2, $3)",
            )
            .bind(rfc3339_ago(age))
            .bind(JobStatus::Queued)
            .bind(JobStatus::Running)
            .fetch_all(&mut *c)
            .await)?;
            report.deleted_jobs_purged += purge_jobs_tx(&mut tx, &ids).await?;
        }
        if let Some(age) = finished_older_than {
            let ids: Vec<String> = on_tx!(&mut tx, c => sqlx::query_scalar(
                "SELECT id FROM jobs WHERE status NOT IN ($2, $3)
                 AND finished_at IS NOT NULL AND finished_at <= $1
                 AND (study_id IS NULL OR study_id NOT IN (SELECT id FROM studies))",
            )
            .bind(rfc3339_ago(age))
            .bind(JobStatus::Queued)
            .bind(JobStatus::Running)
            .fetch_all(&mut *c)
            .await)?;
            report.finished_jobs_purged = purge_jobs_tx(&mut tx, &ids).await?;
        }
        // Expired dashboard sessions go too.
        on_tx!(&mut tx, c => sqlx::query("DELETE FROM sessions WHERE expires_at <= $1")
            .bind(now_rfc3339())
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
        tx.commit().await?;
        Ok(report)
    }
}

async fn purge_jobs_tx(tx: &mut Tx, ids: &[String]) -> Result<u64, StoreError> {
    let mut n = 0;
    for id in ids {
        // A warm start's source may go; the case JSON keeps its id as text.
        on_tx!(&mut *tx, c => sqlx::query("UPDATE jobs SET warm_start_job_id = NULL WHERE warm_start_job_id = $1")
            .bind(id)
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
        delete_tags_and_history_tx(tx, ResourceKind::Job, id).await?;
        let res = on_tx!(&mut *tx, c => sqlx::query("DELETE FROM jobs WHERE id = $1")
            .bind(id)
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
        n += res;
    }
    Ok(n)
}

/// Mark a deleted study's live child jobs deleted too.
async fn delete_children_tx(
    tx: &mut Tx,
    study_id: &str,
    at: &str,
    actor: &str,
) -> Result<(), StoreError> {
    let children: Vec<String> = on_tx!(&mut *tx, c => sqlx::query_scalar(
        "SELECT id FROM jobs WHERE study_id = $1 AND deleted_at IS NULL",
    )
    .bind(study_id)
    .fetch_all(&mut *c)
    .await)?;
    let detail = serde_json::json!({"study_id": study_id});
    for job in &children {
        on_tx!(&mut *tx, c => sqlx::query("UPDATE jobs SET deleted_at = $1 WHERE id = $2")
            .bind(at)
            .bind(job)
            .execute(&mut *c)
            .await
            .map(|_| ()))?;
        record_tx(
            tx,
            ResourceKind::Job,
            job,
            at,
            actor,
            Action::Delete,
            Some(&detail),
        )
        .await?;
    }
    Ok(())
}

/// Purge one study, its child jobs (returns how many), tags and history;
/// its points and events go by cascade.
async fn purge_study_tx(tx: &mut Tx, id: &str) -> Result<u64, StoreError> {
    let children: Vec<String> = on_tx!(&mut *tx, c => sqlx::query_scalar(
        "SELECT id FROM jobs WHERE study_id = $1",
    )
    .bind(id)
    .fetch_all(&mut *c)
    .await)?;
    let n = purge_jobs_tx(tx, &children).await?;
    delete_tags_and_history_tx(tx, ResourceKind::Study, id).await?;
    on_tx!(&mut *tx, c => sqlx::query("DELETE FROM studies WHERE id = $1")
        .bind(id)
        .execute(&mut *c)
        .await
        .map(|_| ()))?;
    Ok(n)
}

/// Delete a resource's tags and history (before the resource itself).
async fn delete_tags_and_history_tx(
    tx: &mut Tx,
    kind: ResourceKind,
    id: &str,
) -> Result<(), sqlx::Error> {
    for sql in [
        "DELETE FROM tags WHERE kind = $1 AND resource_id = $2",
        "DELETE FROM history WHERE kind = $1 AND resource_id = $2",
    ] {
        on_tx!(&mut *tx, c => sqlx::query(sql)
            .bind(kind)
            .bind(id)
            .execute(&mut *c)
            .await
            .map(|_| ()))?;
    }
    Ok(())
}
