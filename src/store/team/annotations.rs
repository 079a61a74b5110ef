//! Annotations of a resource: tags and a note under a version counter.

use std::collections::HashMap;

use serde::Serialize;
use serde_json::Value;
// Dynamic SQL here only ever interpolates `ResourceKind::table()`, a fixed
// table name per enum variant (audited: no user input reaches it).
use sqlx::AssertSqlSafe;

use super::history::record_tx;
use crate::store::db::{Dialect, Tx, on_pool, on_tx};
use crate::store::{JobRecord, Store, StoreError, now_rfc3339};
use crate::team::{Action, ResourceKind};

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
    /// Already checked and normalised ([`crate::team::normalise_tags`]).
    pub tags: Option<Vec<String>>,
    pub note: Option<String>,
    pub expected_version: u32,
}

impl Store {
    /// Fill `tags` of each record.
    pub(in crate::store) async fn fill_tags(
        &self,
        jobs: &mut [JobRecord],
    ) -> Result<(), StoreError> {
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
        let rows: Vec<TagRow> = on_pool!(&self.pool, p => sqlx::query_as(sql)
        .bind(kind)
        .bind(ids_json)
        .fetch_all(p)
        .await)?;
        let mut out: HashMap<String, Vec<String>> = HashMap::new();
        for TagRow { resource_id, tag } in rows {
            out.entry(resource_id).or_default().push(tag);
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
}

#[derive(sqlx::FromRow)]
struct TagRow {
    resource_id: String,
    tag: String,
}

#[derive(sqlx::FromRow)]
struct AnnotationRow {
    owner: String,
    note: String,
    annotation_version: i64,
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
    let Some(AnnotationRow {
        owner,
        note,
        annotation_version: version,
    }): Option<AnnotationRow> = on_tx!(&mut *tx, c => sqlx::query_as(AssertSqlSafe(sql))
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
        insert_tags_tx(tx, kind, id, tags).await?;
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
    record_tx(
        tx,
        kind,
        id,
        &now_rfc3339(),
        actor,
        Action::Annotate,
        Some(&Value::Object(detail)),
    )
    .await?;
    Ok(match annotations_tx(tx, kind, id).await? {
        Some(a) => AnnotateOutcome::Updated(a),
        None => AnnotateOutcome::NotFound,
    })
}

/// Give a resource these tags (those it has already are kept once).
pub(super) async fn insert_tags_tx(
    tx: &mut Tx,
    kind: ResourceKind,
    id: &str,
    tags: &[String],
) -> Result<(), sqlx::Error> {
    for tag in tags {
        on_tx!(&mut *tx, c => sqlx::query(
            "INSERT INTO tags (kind, resource_id, tag) VALUES ($1, $2, $3) ON CONFLICT DO NOTHING",
        )
        .bind(kind)
        .bind(id)
        .bind(tag)
        .execute(&mut *c)
        .await
        .map(|_| ()))?;
    }
    Ok(())
}
