//! Storage of team use: tokens, sessions, annotations (tags and
//! notes with a version counter), soft deletion, history and purging.
//!
//! These writes go straight to the pool rather than through the writer task:
//! they are rare, single statements or short transactions, and SQLite's
//! busy timeout serialises them with the writer's batches. The `edlopt token`
//! and `edlopt gc` commands use them beside a running server the same way.
//!
//! Annotation functions take a [`ResourceKind`] so studies reuse
//! them: the kind's table must have `id`, `owner`, `note`,
//! `annotation_version` and `deleted_at` columns.

use std::collections::HashMap;
use std::time::Duration;

use serde::Serialize;
use serde_json::Value;
// Dynamic SQL here only ever interpolates `ResourceKind::table()`, a fixed
// table name per enum variant (audited: no user input reaches it).
use sqlx::AssertSqlSafe;

use super::db::{Dialect, Tx, on_pool, on_tx};
use super::jobs::{insert_iteration_tx, insert_result_tx, insert_transition, update_progress_tx};
use super::time::{rfc3339_ago, rfc3339_in};
use super::writer::finite;
use super::{JobRecord, Store, StoreError, now_rfc3339};
use crate::result::{ProgressEvent, SolveResult};
use crate::status::JobStatus;
use crate::team::{self, Action, Identity, ResourceKind, Role};

/// A token as listed (never the token itself).
#[derive(Debug, Clone, Serialize, sqlx::FromRow)]
pub struct TokenInfo {
    pub name: String,
    pub role: Role,
    pub created_at: String,
    pub last_used_at: Option<String>,
}

/// The annotations of one resource.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Annotations {
    pub owner: String,
    pub tags: Vec<String>,
    pub note: String,
    pub version: u32,
}

/// What an annotation update found.
#[derive(Debug)]
pub enum AnnotateOutcome {
    Updated(Annotations),
    /// The expected version is not the current one; nothing was changed.
    Conflict(Annotations),
    NotFound,
}

/// A change of tags and/or note.
#[derive(Debug, Clone, Default)]
pub struct AnnotationPatch {
    /// Already checked and normalised ([`team::normalise_tags`]).
    pub tags: Option<Vec<String>>,
    pub note: Option<String>,
    pub expected_version: u32,
}

/// One history entry (actions; status changes come from `transitions`).
#[derive(Debug, Clone, Serialize)]
pub struct HistoryEntry {
    pub at: String,
    pub actor: String,
    pub action: Action,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<Value>,
}

/// What `edlopt gc` removed.
#[derive(Debug, Clone, Default, Serialize)]
pub struct GcReport {
    /// Deleted jobs, a deleted study's child jobs included.
    pub deleted_jobs_purged: u64,
    pub finished_jobs_purged: u64,
    pub deleted_studies_purged: u64,
}

/// A job to import: finished, with its result and iteration history.
pub struct ImportedJob<'a> {
    pub id: &'a str,
    pub case: &'a crate::case::Case,
    pub result: &'a SolveResult,
    pub iterations: &'a [ProgressEvent],
    pub owner: &'a str,
    pub tags: &'a [String],
    pub note: &'a str,
    pub source: &'a Value,
    pub created_at: &'a str,
}

/// A token or session joined with its token: who it is, and the stored hash.
#[derive(sqlx::FromRow)]
struct IdentityRow {
    name: String,
    role: Role,
    hash: Vec<u8>,
}

impl IdentityRow {
    /// The identity, if the stored hash is the presented one (compared in constant time).
    fn identity_if(self, digest: &[u8]) -> Option<Identity> {
        team::digest_eq(&self.hash, digest).then_some(Identity {
            name: self.name,
            role: self.role,
        })
    }
}

#[derive(sqlx::FromRow)]
struct HistoryRow {
    at: String,
    actor: String,
    action: Action,
    detail_json: Option<String>,
}

/// Record an action in the history (inside a transaction).
pub(super) async fn record_tx(
    tx: &mut Tx,
    kind: ResourceKind,
    id: &str,
    at: &str,
    actor: &str,
    action: Action,
    detail: Option<&Value>,
) -> Result<(), sqlx::Error> {
    on_tx!(&mut *tx, c => sqlx::query(
        "INSERT INTO history (kind, resource_id, at, actor, action, detail_json) VALUES ($1, $2, $3, $4, $5, $6)",
    )
    .bind(kind)
    .bind(id)
    .bind(at)
    .bind(actor)
    .bind(action)
    .bind(detail.map(Value::to_string))
    .execute(&mut *c)
    .await.map(|r| r.rows_affected()))?;
    Ok(())
}

impl Store {
    // ---------------------------------------------------------------- tokens

    /// Create a token; `Ok(None)` if the name is taken. Returns the token
    /// (the only time it exists outside its holder's hands).
    pub async fn create_token(&self, name: &str, role: Role) -> Result<Option<String>, StoreError> {
        let token = team::new_token().map_err(|e| StoreError::Decode(format!("OS RNG: {e}")))?;
        let res = on_pool!(&self.pool, p => sqlx::query(
            "INSERT INTO tokens (name, role, hash, created_at) VALUES ($1, $2, $3, $4)
             ON CONFLICT (name) DO NOTHING",
        )
        .bind(name)
        .bind(role)
        .bind(&team::digest(&token)[..])
        .bind(now_rfc3339())
        .execute(p)
        .await.map(|r| r.rows_affected()))?;
        Ok((res == 1).then_some(token))
    }

    pub async fn list_tokens(&self) -> Result<Vec<TokenInfo>, StoreError> {
        Ok(on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT name, role, created_at, last_used_at FROM tokens ORDER BY created_at, name",
        )
        .fetch_all(p)
        .await)?)
    }

    pub async fn token_count(&self) -> Result<u64, StoreError> {
        let n: i64 = on_pool!(&self.pool, p => sqlx::query_scalar("SELECT COUNT(*) FROM tokens")
            .fetch_one(p)
            .await)?;
        Ok(n.max(0) as u64)
    }

    /// Revoke (delete) a token and its dashboard sessions; whether it existed.
    pub async fn revoke_token(&self, name: &str) -> Result<bool, StoreError> {
        let res = on_pool!(&self.pool, p => sqlx::query("DELETE FROM tokens WHERE name = $1")
            .bind(name)
            .execute(p)
            .await.map(|r| r.rows_affected()))?;
        Ok(res == 1)
    }

    /// The identity of a presented token, if it is a live one.
    pub async fn identify_token(&self, token: &str) -> Result<Option<Identity>, StoreError> {
        let d = team::digest(token);
        let row: Option<IdentityRow> = on_pool!(&self.pool, p => sqlx::query_as("SELECT name, role, hash FROM tokens WHERE hash = $1")
            .bind(&d[..])
            .fetch_optional(p)
            .await)?;
        Ok(row.and_then(|r| r.identity_if(&d)))
    }

    /// Set a token's `last_used_at` (callers rate-limit this).
    pub async fn touch_token(&self, name: &str, at: &str) -> Result<(), StoreError> {
        on_pool!(&self.pool, p => sqlx::query("UPDATE tokens SET last_used_at = $1 WHERE name = $2")
            .bind(at)
            .bind(name)
            .execute(p)
            .await.map(|r| r.rows_affected()))?;
        Ok(())
    }

    // -------------------------------------------------------------- sessions

    /// Start a dashboard session for a token; returns the session secret.
    pub async fn create_session(
        &self,
        token_name: &str,
        lifetime: Duration,
    ) -> Result<String, StoreError> {
        let secret =
            team::random_secret("").map_err(|e| StoreError::Decode(format!("OS RNG: {e}")))?;
        let expires = rfc3339_in(lifetime);
        on_pool!(&self.pool, p => sqlx::query(
            "INSERT INTO sessions (hash, token_name, created_at, expires_at) VALUES ($1, $2, $3, $4)",
        )
        .bind(&team::digest(&secret)[..])
        .bind(token_name)
        .bind(now_rfc3339())
        .bind(expires)
        .execute(p)
        .await.map(|r| r.rows_affected()))?;
        Ok(secret)
    }

    /// The identity behind a session cookie, if the session (and its token) lives.
    pub async fn identify_session(&self, secret: &str) -> Result<Option<Identity>, StoreError> {
        let d = team::digest(secret);
        let row: Option<IdentityRow> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT t.name, t.role, s.hash FROM sessions s JOIN tokens t ON t.name = s.token_name
             WHERE s.hash = $1 AND s.expires_at > $2",
        )
        .bind(&d[..])
        .bind(now_rfc3339())
        .fetch_optional(p)
        .await)?;
        Ok(row.and_then(|r| r.identity_if(&d)))
    }

    pub async fn delete_session(&self, secret: &str) -> Result<(), StoreError> {
        on_pool!(&self.pool, p => sqlx::query("DELETE FROM sessions WHERE hash = $1 OR expires_at <= $2")
            .bind(&team::digest(secret)[..])
            .bind(now_rfc3339())
            .execute(p)
            .await.map(|r| r.rows_affected()))?;
        Ok(())
    }

    // ----------------------------------------------------------- annotations

    /// Fill `tags` of each record.
    pub(super) async fn fill_tags(&self, jobs: &mut [JobRecord]) -> Result<(), StoreError> {
        if jobs.is_empty() {
            return Ok(());
        }
        let ids: Vec<&str> = jobs.iter().map(|j| j.id.as_str()).collect();
        let mut by_id = self.tags_of(ResourceKind::Job, &ids).await?;
        for j in jobs {
            j.tags = by_id.remove(&j.id).unwrap_or_default();
        }
        Ok(())
    }

    /// Tags of some resources, sorted, by id.
    pub async fn tags_of(
        &self,
        kind: ResourceKind,
        ids: &[&str],
    ) -> Result<HashMap<String, Vec<String>>, StoreError> {
        let ids_json = serde_json::to_string(ids).unwrap_or_else(|_| "[]".into());
        let sql = self.pool.dialect().pick(
            "SELECT resource_id, tag FROM tags
             WHERE kind = $1 AND resource_id IN (SELECT value FROM json_each($2)) ORDER BY tag",
            "SELECT resource_id, tag FROM tags
             WHERE kind = $1 AND resource_id IN (SELECT jsonb_array_elements_text($2::jsonb))
             ORDER BY tag",
        );
        let rows: Vec<(String, String)> = on_pool!(&self.pool, p => sqlx::query_as(sql)
        .bind(kind)
        .bind(ids_json)
        .fetch_all(p)
        .await)?;
        let mut out: HashMap<String, Vec<String>> = HashMap::new();
        for (id, tag) in rows {
            out.entry(id).or_default().push(tag);
        }
        Ok(out)
    }

    /// The owner, tags, note and version of a live resource.
    pub async fn annotations(
        &self,
        kind: ResourceKind,
        id: &str,
    ) -> Result<Option<Annotations>, StoreError> {
        let mut tx = self.pool.begin_read().await?;
        annotations_tx(&mut tx, kind, id).await
    }

    /// Change tags and/or note if `expected_version` is current; bumps the
    /// version and records the actor.
    pub async fn annotate(
        &self,
        kind: ResourceKind,
        id: &str,
        patch: &AnnotationPatch,
        actor: &str,
    ) -> Result<AnnotateOutcome, StoreError> {
        // The version check and the update see one state: SQLite's BEGIN
        // IMMEDIATE makes a concurrent writer wait (busy timeout); on
        // PostgreSQL the row lock does.
        let mut tx = self.pool.begin_write().await?;
        if self.pool.dialect() == Dialect::Postgres {
            let sql = format!("SELECT id FROM {} WHERE id = $1 FOR UPDATE", kind.table());
            on_tx!(&mut tx, c => sqlx::query(AssertSqlSafe(sql))
                .bind(id)
                .execute(&mut *c)
                .await
    .map(|_| ()))?;
        }
        let out = annotate_in(&mut tx, kind, id, patch, actor).await?;
        if matches!(out, AnnotateOutcome::Updated(_)) {
            tx.commit().await?;
        }
        Ok(out)
    }

    /// Record an action in a resource's history.
    pub async fn record(
        &self,
        kind: ResourceKind,
        id: &str,
        actor: &str,
        action: Action,
        detail: Option<&Value>,
    ) -> Result<(), StoreError> {
        let mut tx = self.pool.begin_write().await?;
        record_tx(&mut tx, kind, id, &now_rfc3339(), actor, action, detail).await?;
        tx.commit().await?;
        Ok(())
    }

    /// A resource's recorded actions, oldest first.
    pub async fn history(
        &self,
        kind: ResourceKind,
        id: &str,
    ) -> Result<Vec<HistoryEntry>, StoreError> {
        let rows: Vec<HistoryRow> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT at, actor, action, detail_json FROM history
             WHERE kind = $1 AND resource_id = $2 ORDER BY seq",
        )
        .bind(kind)
        .bind(id)
        .fetch_all(p)
        .await)?;
        Ok(rows
            .into_iter()
            .map(|r| HistoryEntry {
                at: r.at,
                actor: r.actor,
                action: r.action,
                detail: r.detail_json.and_then(|s| serde_json::from_str(&s).ok()),
            })
            .collect())
    }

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

    /// Store an imported, finished job in one transaction.
    pub async fn import_job(&self, job: &ImportedJob<'_>) -> Result<(), StoreError> {
        let case_json =
            serde_json::to_string(job.case).map_err(|e| StoreError::Decode(e.to_string()))?;
        let encoded = super::blob::encode(job.result)?;
        let status = JobStatus::from(job.result.status);
        let at = now_rfc3339();
        let mut tx = self.pool.begin_write().await?;
        on_tx!(&mut tx, c => sqlx::query(
            "INSERT INTO jobs (id, name, problem, status, case_json, created_at, started_at, finished_at,
                               mass_kg, max_q_pa, owner, note, source_json)
             VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13)",
        )
        .bind(job.id)
        .bind(&job.case.name)
        .bind(job.case.problem.as_str())
        .bind(status)
        .bind(&case_json)
        .bind(job.created_at)
        .bind(&at)
        .bind(&at)
        .bind(finite(job.result.mass_kg.total))
        .bind(finite(job.result.max_q_pa))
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
        insert_result_tx(&mut tx, job.id, &encoded).await?;
        // The documented event ids: queued 4n (n = 0 at submission), final 4n+2.
        insert_transition(&mut tx, job.id, 0, JobStatus::Queued, &at).await?;
        insert_transition(&mut tx, job.id, next, status, &at).await?;
        for tag in job.tags {
            on_tx!(&mut tx, c => sqlx::query("INSERT INTO tags (kind, resource_id, tag) VALUES ($1, $2, $3) ON CONFLICT DO NOTHING")
                .bind(ResourceKind::Job)
                .bind(job.id)
                .bind(tag)
                .execute(&mut *c)
                .await.map(|r| r.rows_affected()))?;
        }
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

async fn annotations_tx(
    tx: &mut Tx,
    kind: ResourceKind,
    id: &str,
) -> Result<Option<Annotations>, StoreError> {
    let sql = format!(
        "SELECT owner, note, annotation_version FROM {} WHERE id = $1 AND deleted_at IS NULL",
        kind.table()
    );
    let Some((owner, note, version)): Option<(String, String, i64)> = on_tx!(&mut *tx, c => sqlx::query_as(AssertSqlSafe(sql))
        .bind(id)
        .fetch_optional(&mut *c)
        .await)?
    else {
        return Ok(None);
    };
    let tags: Vec<String> = on_tx!(&mut *tx, c => sqlx::query_scalar("SELECT tag FROM tags WHERE kind = $1 AND resource_id = $2 ORDER BY tag")
            .bind(kind)
            .bind(id)
            .fetch_all(&mut *c)
            .await)?;
    Ok(Some(Annotations {
        owner,
        note,
        version: u32::try_from(version).unwrap_or(0),
        tags,
    }))
}

async fn annotate_in(
    tx: &mut Tx,
    kind: ResourceKind,
    id: &str,
    patch: &AnnotationPatch,
    actor: &str,
) -> Result<AnnotateOutcome, StoreError> {
    let Some(cur) = annotations_tx(tx, kind, id).await? else {
        return Ok(AnnotateOutcome::NotFound);
    };
    if cur.version != patch.expected_version {
        return Ok(AnnotateOutcome::Conflict(cur));
    }
    let mut detail = serde_json::Map::new();
    if let Some(tags) = &patch.tags {
        on_tx!(&mut *tx, c => sqlx::query("DELETE FROM tags WHERE kind = $1 AND resource_id = $2")
            .bind(kind)
            .bind(id)
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
        for tag in tags {
            on_tx!(&mut *tx, c => sqlx::query("INSERT INTO tags (kind, resource_id, tag) VALUES ($1, $2, $3) ON CONFLICT DO NOTHING")
                .bind(kind)
                .bind(id)
                .bind(tag)
                .execute(&mut *c)
                .await.map(|r| r.rows_affected()))?;
        }
        detail.insert("tags".into(), serde_json::json!(tags));
    }
    if let Some(note) = &patch.note {
        let sql = format!("UPDATE {} SET note = $1 WHERE id = $2", kind.table());
        on_tx!(&mut *tx, c => sqlx::query(AssertSqlSafe(sql))
            .bind(note)
            .bind(id)
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
        detail.insert("note_bytes".into(), serde_json::json!(note.len()));
    }
    let sql = format!(
        "UPDATE {} SET annotation_version = annotation_version + 1 WHERE id = $1",
        kind.table()
    );
    on_tx!(&mut *tx, c => sqlx::query(AssertSqlSafe(sql))
        .bind(id)
        .execute(&mut *c)
        .await.map(|r| r.rows_affected()))?;
    detail.insert("version".into(), serde_json::json!(cur.version + 1));
    on_tx!(&mut *tx, c => sqlx::query(
        "INSERT INTO history (kind, resource_id, at, actor, action, detail_json) VALUES ($1, $2, $3, $4, $5, $6)",
    )
    .bind(kind)
    .bind(id)
    .bind(now_rfc3339())
    .bind(actor)
    .bind(Action::Annotate)
    .bind(Value::Object(detail).to_string())
    .execute(&mut *c)
    .await.map(|r| r.rows_affected()))?;
    Ok(match annotations_tx(tx, kind, id).await? {
        Some(a) => AnnotateOutcome::Updated(a),
        None => AnnotateOutcome::NotFound,
    })
}

async fn purge_jobs_tx(tx: &mut Tx, ids: &[String]) -> Result<u64, StoreError> {
    let mut n = 0;
    for id in ids {
        // A warm start's source may go; the case JSON keeps its id as text.
        on_tx!(&mut *tx, c => sqlx::query("UPDATE jobs SET warm_start_job_id = NULL WHERE warm_start_job_id = $1")
            .bind(id)
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
        on_tx!(&mut *tx, c => sqlx::query("DELETE FROM tags WHERE kind = $1 AND resource_id = $2")
            .bind(ResourceKind::Job)
            .bind(id)
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
        on_tx!(&mut *tx, c => sqlx::query("DELETE FROM history WHERE kind = $1 AND resource_id = $2")
            .bind(ResourceKind::Job)
            .bind(id)
            .execute(&mut *c)
            .await.map(|r| r.rows_affected()))?;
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
    for sql in [
        "DELETE FROM tags WHERE kind = $1 AND resource_id = $2",
        "DELETE FROM history WHERE kind = $1 AND resource_id = $2",
    ] {
        on_tx!(&mut *tx, c => sqlx::query(sql)
            .bind(ResourceKind::Study)
            .bind(id)
            .execute(&mut *c)
            .await
            .map(|_| ()))?;
    }
    on_tx!(&mut *tx, c => sqlx::query("DELETE FROM studies WHERE id = $1")
        .bind(id)
        .execute(&mut *c)
        .await
        .map(|_| ()))?;
    Ok(n)
}
