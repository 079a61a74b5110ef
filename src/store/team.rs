//! Storage of team use (issue 13): tokens, sessions, annotations (tags and
//! notes with a version counter), soft deletion, history and purging.
//!
//! These writes go straight to the pool rather than through the writer task:
//! they are rare, single statements or short transactions, and SQLite's
//! busy timeout serialises them with the writer's batches. The `edlopt token`
//! and `edlopt gc` commands use them beside a running server the same way.
//!
//! Annotation functions take a [`ResourceKind`] so studies (issue 14) reuse
//! them: the kind's table must have `id`, `owner`, `note`,
//! `annotation_version` and `deleted_at` columns.

use std::collections::HashMap;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use serde::Serialize;
use serde_json::Value;
// Dynamic SQL here only ever interpolates `ResourceKind::table()`, a fixed
// table name per enum variant (audited: no user input reaches it).
use sqlx::{AssertSqlSafe, Row, Sqlite, Transaction};

use super::{JobRecord, Store, StoreError, format_rfc3339, now_rfc3339};
use crate::result::{ProgressEvent, SolveResult};
use crate::team::{self, Action, Identity, ResourceKind, Role};

/// A token as listed (never the token itself).
#[derive(Debug, Clone, Serialize)]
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

/// RFC 3339 of `now - age` (for age cut-offs; the stored format sorts as text).
pub fn rfc3339_ago(age: Duration) -> String {
    let now = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .unwrap_or_default()
        .saturating_sub(age);
    format_rfc3339(now.as_secs() as i64, now.subsec_millis())
}

/// Record an action in the history (inside a transaction).
pub(super) async fn record_tx(
    tx: &mut Transaction<'_, Sqlite>,
    kind: ResourceKind,
    id: &str,
    at: &str,
    actor: &str,
    action: Action,
    detail: Option<&Value>,
) -> Result<(), sqlx::Error> {
    sqlx::query(
        "INSERT INTO history (kind, resource_id, at, actor, action, detail_json) VALUES (?, ?, ?, ?, ?, ?)",
    )
    .bind(kind)
    .bind(id)
    .bind(at)
    .bind(actor)
    .bind(action)
    .bind(detail.map(Value::to_string))
    .execute(&mut **tx)
    .await?;
    Ok(())
}

impl Store {
    // ---------------------------------------------------------------- tokens

    /// Create a token; `Ok(None)` if the name is taken. Returns the token
    /// (the only time it exists outside its holder's hands).
    pub async fn create_token(&self, name: &str, role: Role) -> Result<Option<String>, StoreError> {
        let token = team::new_token().map_err(|e| StoreError::Decode(format!("OS RNG: {e}")))?;
        let res = sqlx::query(
            "INSERT INTO tokens (name, role, hash, created_at) VALUES (?, ?, ?, ?)
             ON CONFLICT (name) DO NOTHING",
        )
        .bind(name)
        .bind(role)
        .bind(&team::digest(&token)[..])
        .bind(now_rfc3339())
        .execute(&self.pool)
        .await?;
        Ok((res.rows_affected() == 1).then_some(token))
    }

    pub async fn list_tokens(&self) -> Result<Vec<TokenInfo>, StoreError> {
        let rows = sqlx::query(
            "SELECT name, role, created_at, last_used_at FROM tokens ORDER BY created_at, name",
        )
        .fetch_all(&self.pool)
        .await?;
        rows.iter()
            .map(|r| {
                Ok(TokenInfo {
                    name: r.try_get(0)?,
                    role: r.try_get(1)?,
                    created_at: r.try_get(2)?,
                    last_used_at: r.try_get(3)?,
                })
            })
            .collect::<Result<_, sqlx::Error>>()
            .map_err(Into::into)
    }

    pub async fn token_count(&self) -> Result<u64, StoreError> {
        let n: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM tokens")
            .fetch_one(&self.pool)
            .await?;
        Ok(n.max(0) as u64)
    }

    /// Revoke (delete) a token and its dashboard sessions; whether it existed.
    pub async fn revoke_token(&self, name: &str) -> Result<bool, StoreError> {
        let res = sqlx::query("DELETE FROM tokens WHERE name = ?")
            .bind(name)
            .execute(&self.pool)
            .await?;
        Ok(res.rows_affected() == 1)
    }

    /// The identity of a presented token, if it is a live one.
    pub async fn identify_token(&self, token: &str) -> Result<Option<Identity>, StoreError> {
        let d = team::digest(token);
        let row = sqlx::query("SELECT name, role, hash FROM tokens WHERE hash = ?")
            .bind(&d[..])
            .fetch_optional(&self.pool)
            .await?;
        let Some(r) = row else { return Ok(None) };
        let stored: Vec<u8> = r.try_get(2)?;
        if !team::digest_eq(&stored, &d) {
            return Ok(None);
        }
        Ok(Some(Identity {
            name: r.try_get(0)?,
            role: r.try_get(1)?,
        }))
    }

    /// Set a token's `last_used_at` (callers rate-limit this).
    pub async fn touch_token(&self, name: &str, at: &str) -> Result<(), StoreError> {
        sqlx::query("UPDATE tokens SET last_used_at = ? WHERE name = ?")
            .bind(at)
            .bind(name)
            .execute(&self.pool)
            .await?;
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
        let expires = {
            let t = SystemTime::now()
                .duration_since(UNIX_EPOCH)
                .unwrap_or_default()
                + lifetime;
            format_rfc3339(t.as_secs() as i64, t.subsec_millis())
        };
        sqlx::query(
            "INSERT INTO sessions (hash, token_name, created_at, expires_at) VALUES (?, ?, ?, ?)",
        )
        .bind(&team::digest(&secret)[..])
        .bind(token_name)
        .bind(now_rfc3339())
        .bind(expires)
        .execute(&self.pool)
        .await?;
        Ok(secret)
    }

    /// The identity behind a session cookie, if the session (and its token) lives.
    pub async fn identify_session(&self, secret: &str) -> Result<Option<Identity>, StoreError> {
        let d = team::digest(secret);
        let row = sqlx::query(
            "SELECT t.name, t.role, s.hash FROM sessions s JOIN tokens t ON t.name = s.token_name
             WHERE s.hash = ? AND s.expires_at > ?",
        )
        .bind(&d[..])
        .bind(now_rfc3339())
        .fetch_optional(&self.pool)
        .await?;
        let Some(r) = row else { return Ok(None) };
        let stored: Vec<u8> = r.try_get(2)?;
        if !team::digest_eq(&stored, &d) {
            return Ok(None);
        }
        Ok(Some(Identity {
            name: r.try_get(0)?,
            role: r.try_get(1)?,
        }))
    }

    pub async fn delete_session(&self, secret: &str) -> Result<(), StoreError> {
        sqlx::query("DELETE FROM sessions WHERE hash = ? OR expires_at <= ?")
            .bind(&team::digest(secret)[..])
            .bind(now_rfc3339())
            .execute(&self.pool)
            .await?;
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
        let rows = sqlx::query(
            "SELECT resource_id, tag FROM tags
             WHERE kind = ? AND resource_id IN (SELECT value FROM json_each(?)) ORDER BY tag",
        )
        .bind(kind)
        .bind(ids_json)
        .fetch_all(&self.pool)
        .await?;
        let mut out: HashMap<String, Vec<String>> = HashMap::new();
        for r in rows {
            out.entry(r.try_get(0)?).or_default().push(r.try_get(1)?);
        }
        Ok(out)
    }

    /// The owner, tags, note and version of a live resource.
    pub async fn annotations(
        &self,
        kind: ResourceKind,
        id: &str,
    ) -> Result<Option<Annotations>, StoreError> {
        let mut conn = self.pool.acquire().await?;
        annotations_tx(&mut conn, kind, id).await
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
        // BEGIN IMMEDIATE: the version check and the update see one state,
        // and a concurrent writer makes us wait (busy timeout), not fail.
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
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
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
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
        let rows = sqlx::query(
            "SELECT at, actor, action, detail_json FROM history
             WHERE kind = ? AND resource_id = ? ORDER BY seq",
        )
        .bind(kind)
        .bind(id)
        .fetch_all(&self.pool)
        .await?;
        rows.iter()
            .map(|r| {
                Ok(HistoryEntry {
                    at: r.try_get(0)?,
                    actor: r.try_get(1)?,
                    action: r.try_get(2)?,
                    detail: r
                        .try_get::<Option<String>, _>(3)?
                        .and_then(|s| serde_json::from_str(&s).ok()),
                })
            })
            .collect::<Result<_, sqlx::Error>>()
            .map_err(Into::into)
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
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let sql = format!(
            "UPDATE {} SET deleted_at = ? WHERE id = ? AND deleted_at IS NULL",
            kind.table()
        );
        let res = sqlx::query(AssertSqlSafe(sql))
            .bind(&at)
            .bind(id)
            .execute(&mut *tx)
            .await?;
        if res.rows_affected() != 1 {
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
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        if let Some(age) = deleted_older_than {
            let studies: Vec<String> = sqlx::query_scalar(
                "SELECT id FROM studies s WHERE deleted_at IS NOT NULL AND deleted_at <= ?
                 AND NOT EXISTS (SELECT 1 FROM jobs j WHERE j.study_id = s.id
                                 AND j.status IN ('queued', 'running'))",
            )
            .bind(rfc3339_ago(age))
            .fetch_all(&mut *tx)
            .await?;
            for id in &studies {
                report.deleted_jobs_purged += purge_study_tx(&mut tx, id).await?;
                report.deleted_studies_purged += 1;
            }
            let ids: Vec<String> = sqlx::query_scalar(
                "SELECT id FROM jobs WHERE deleted_at IS NOT NULL AND deleted_at <= ?
                 AND status NOT IN ('queued', 'running')",
            )
            .bind(rfc3339_ago(age))
            .fetch_all(&mut *tx)
            .await?;
            report.deleted_jobs_purged += purge_jobs_tx(&mut tx, &ids).await?;
        }
        if let Some(age) = finished_older_than {
            let ids: Vec<String> = sqlx::query_scalar(
                "SELECT id FROM jobs WHERE status NOT IN ('queued', 'running')
                 AND finished_at IS NOT NULL AND finished_at <= ?
                 AND (study_id IS NULL OR study_id NOT IN (SELECT id FROM studies))",
            )
            .bind(rfc3339_ago(age))
            .fetch_all(&mut *tx)
            .await?;
            report.finished_jobs_purged = purge_jobs_tx(&mut tx, &ids).await?;
        }
        // Expired dashboard sessions go too.
        sqlx::query("DELETE FROM sessions WHERE expires_at <= ?")
            .bind(now_rfc3339())
            .execute(&mut *tx)
            .await?;
        tx.commit().await?;
        Ok(report)
    }

    /// Store an imported, finished job in one transaction.
    pub async fn import_job(&self, job: &ImportedJob<'_>) -> Result<(), StoreError> {
        let case_json =
            serde_json::to_string(job.case).map_err(|e| StoreError::Decode(e.to_string()))?;
        let encoded = super::blob::encode(job.result)?;
        let status = job.result.status.as_str();
        let at = now_rfc3339();
        let finite = |v: f64| v.is_finite().then_some(v);
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        sqlx::query(
            "INSERT INTO jobs (id, name, problem, status, case_json, created_at, started_at, finished_at,
                               mass_kg, max_q_pa, owner, note, source_json)
             VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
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
        .execute(&mut *tx)
        .await?;
        let mut next = 0u32;
        for e in job.iterations {
            sqlx::query(
                "INSERT OR REPLACE INTO iterations (job_id, iteration, cost, mass_kg, penalty, psi_norm,
                   gamma, step_scale, cone_half_angle_deg, parachute_diameter_m, switch_time_s,
                   max_q_pa, phase)
                 VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            )
            .bind(job.id)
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
            .bind(e.phase.as_str())
            .execute(&mut *tx)
            .await?;
            next = next.max(e.iteration.saturating_add(1));
        }
        if let Some(last) = job.iterations.iter().max_by_key(|e| e.iteration) {
            sqlx::query(
                "UPDATE jobs SET progress_iteration = ?, progress_cost = ?, progress_psi_norm = ?,
                 progress_gamma = ?, progress_phase = ?, progress_mass_kg = ?, progress_max_q_pa = ?
                 WHERE id = ?",
            )
            .bind(i64::from(last.iteration))
            .bind(finite(last.cost))
            .bind(finite(last.psi_norm))
            .bind(finite(last.gamma))
            .bind(last.phase.as_str())
            .bind(finite(last.mass_kg))
            .bind(finite(last.max_q_pa))
            .bind(job.id)
            .execute(&mut *tx)
            .await?;
        }
        sqlx::query(
            "INSERT INTO results (job_id, encoding, data, summary_json) VALUES (?, ?, ?, ?)",
        )
        .bind(job.id)
        .bind(super::blob::DEFLATE)
        .bind(&encoded.data)
        .bind(&encoded.summary_json)
        .execute(&mut *tx)
        .await?;
        // The documented event ids: queued 4n (n = 0 at submission), final 4n+2.
        for (event_id, st) in [(0u64, "queued"), (4 * u64::from(next) + 2, status)] {
            sqlx::query(
                "INSERT INTO transitions (job_id, event_id, status, at) VALUES (?, ?, ?, ?)",
            )
            .bind(job.id)
            .bind(event_id as i64)
            .bind(st)
            .bind(&at)
            .execute(&mut *tx)
            .await?;
        }
        for tag in job.tags {
            sqlx::query("INSERT OR IGNORE INTO tags (kind, resource_id, tag) VALUES (?, ?, ?)")
                .bind(ResourceKind::Job)
                .bind(job.id)
                .bind(tag)
                .execute(&mut *tx)
                .await?;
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
    tx: &mut sqlx::SqliteConnection,
    kind: ResourceKind,
    id: &str,
) -> Result<Option<Annotations>, StoreError> {
    let sql = format!(
        "SELECT owner, note, annotation_version FROM {} WHERE id = ? AND deleted_at IS NULL",
        kind.table()
    );
    let Some(row) = sqlx::query(AssertSqlSafe(sql))
        .bind(id)
        .fetch_optional(&mut *tx)
        .await?
    else {
        return Ok(None);
    };
    let tags: Vec<String> =
        sqlx::query_scalar("SELECT tag FROM tags WHERE kind = ? AND resource_id = ? ORDER BY tag")
            .bind(kind)
            .bind(id)
            .fetch_all(&mut *tx)
            .await?;
    Ok(Some(Annotations {
        owner: row.try_get(0)?,
        note: row.try_get(1)?,
        version: u32::try_from(row.try_get::<i64, _>(2)?).unwrap_or(0),
        tags,
    }))
}

async fn annotate_in(
    conn: &mut sqlx::SqliteConnection,
    kind: ResourceKind,
    id: &str,
    patch: &AnnotationPatch,
    actor: &str,
) -> Result<AnnotateOutcome, StoreError> {
    let Some(cur) = annotations_tx(conn, kind, id).await? else {
        return Ok(AnnotateOutcome::NotFound);
    };
    if cur.version != patch.expected_version {
        return Ok(AnnotateOutcome::Conflict(cur));
    }
    let mut detail = serde_json::Map::new();
    if let Some(tags) = &patch.tags {
        sqlx::query("DELETE FROM tags WHERE kind = ? AND resource_id = ?")
            .bind(kind)
            .bind(id)
            .execute(&mut *conn)
            .await?;
        for tag in tags {
            sqlx::query("INSERT OR IGNORE INTO tags (kind, resource_id, tag) VALUES (?, ?, ?)")
                .bind(kind)
                .bind(id)
                .bind(tag)
                .execute(&mut *conn)
                .await?;
        }
        detail.insert("tags".into(), serde_json::json!(tags));
    }
    if let Some(note) = &patch.note {
        let sql = format!("UPDATE {} SET note = ? WHERE id = ?", kind.table());
        sqlx::query(AssertSqlSafe(sql))
            .bind(note)
            .bind(id)
            .execute(&mut *conn)
            .await?;
        detail.insert("note_bytes".into(), serde_json::json!(note.len()));
    }
    let sql = format!(
        "UPDATE {} SET annotation_version = annotation_version + 1 WHERE id = ?",
        kind.table()
    );
    sqlx::query(AssertSqlSafe(sql))
        .bind(id)
        .execute(&mut *conn)
        .await?;
    detail.insert("version".into(), serde_json::json!(cur.version + 1));
    sqlx::query(
        "INSERT INTO history (kind, resource_id, at, actor, action, detail_json) VALUES (?, ?, ?, ?, ?, ?)",
    )
    .bind(kind)
    .bind(id)
    .bind(now_rfc3339())
    .bind(actor)
    .bind(Action::Annotate)
    .bind(Value::Object(detail).to_string())
    .execute(&mut *conn)
    .await?;
    Ok(match annotations_tx(conn, kind, id).await? {
        Some(a) => AnnotateOutcome::Updated(a),
        None => AnnotateOutcome::NotFound,
    })
}

async fn purge_jobs_tx(
    tx: &mut Transaction<'_, Sqlite>,
    ids: &[String],
) -> Result<u64, StoreError> {
    let mut n = 0;
    for id in ids {
        // A warm start's source may go; the case JSON keeps its id as text.
        sqlx::query("UPDATE jobs SET warm_start_job_id = NULL WHERE warm_start_job_id = ?")
            .bind(id)
            .execute(&mut **tx)
            .await?;
        sqlx::query("DELETE FROM tags WHERE kind = ? AND resource_id = ?")
            .bind(ResourceKind::Job)
            .bind(id)
            .execute(&mut **tx)
            .await?;
        sqlx::query("DELETE FROM history WHERE kind = ? AND resource_id = ?")
            .bind(ResourceKind::Job)
            .bind(id)
            .execute(&mut **tx)
            .await?;
        let res = sqlx::query("DELETE FROM jobs WHERE id = ?")
            .bind(id)
            .execute(&mut **tx)
            .await?;
        n += res.rows_affected();
    }
    Ok(n)
}

/// Mark a deleted study's live child jobs deleted too.
async fn delete_children_tx(
    tx: &mut Transaction<'_, Sqlite>,
    study_id: &str,
    at: &str,
    actor: &str,
) -> Result<(), StoreError> {
    let children: Vec<String> =
        sqlx::query_scalar("SELECT id FROM jobs WHERE study_id = ? AND deleted_at IS NULL")
            .bind(study_id)
            .fetch_all(&mut **tx)
            .await?;
    let detail = serde_json::json!({"study_id": study_id});
    for job in &children {
        sqlx::query("UPDATE jobs SET deleted_at = ? WHERE id = ?")
            .bind(at)
            .bind(job)
            .execute(&mut **tx)
            .await?;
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
async fn purge_study_tx(tx: &mut Transaction<'_, Sqlite>, id: &str) -> Result<u64, StoreError> {
    let children: Vec<String> = sqlx::query_scalar("SELECT id FROM jobs WHERE study_id = ?")
        .bind(id)
        .fetch_all(&mut **tx)
        .await?;
    let n = purge_jobs_tx(tx, &children).await?;
    sqlx::query("DELETE FROM tags WHERE kind = ? AND resource_id = ?")
        .bind(ResourceKind::Study)
        .bind(id)
        .execute(&mut **tx)
        .await?;
    sqlx::query("DELETE FROM history WHERE kind = ? AND resource_id = ?")
        .bind(ResourceKind::Study)
        .bind(id)
        .execute(&mut **tx)
        .await?;
    sqlx::query("DELETE FROM studies WHERE id = ?")
        .bind(id)
        .execute(&mut **tx)
        .await?;
    Ok(n)
}
