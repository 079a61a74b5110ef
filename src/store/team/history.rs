//! The history of a resource: who did what, when.

use serde::Serialize;
use serde_json::Value;

use crate::store::db::{Tx, on_pool, on_tx};
use crate::store::{Store, StoreError, now_rfc3339};
use crate::team::{Action, ResourceKind};

/// One history entry (actions; status changes come from `transitions`).
#[derive(Debug, Clone, Serialize)]
pub struct HistoryEntry {
    pub at: String,
    pub actor: String,
    pub action: Action,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<Value>,
}

#[derive(sqlx::FromRow)]
struct HistoryRow {
    at: String,
    actor: String,
    action: Action,
    detail_json: Option<String>,
}

/// Record an action in the history (inside a transaction).
pub(in crate::store) async fn record_tx(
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
}
