//! Team use of jobs: annotations (`PATCH`), deletion, history, export and
//! checked import of result bundles.

use axum::Json;
use axum::body::{Body, Bytes};
use axum::extract::rejection::BytesRejection;
use axum::extract::{Path, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use futures::StreamExt;
use serde_json::{Value, json};
use tracing::info;

use super::AppState;
use super::annotate::patch_resource;
use super::error::{ApiError, IMPORT_LIMIT_BYTES, TeamError};
use super::extract::{links, load, load_modifiable};
use crate::jobs::bundle;
use crate::jobs::cancel_anywhere;
use crate::store::team::ImportedJob;
use crate::store::{JobRecord, JobStatus, Transition};
use crate::team::{Action, Identity, ResourceKind, Role};

fn invalid_body(why: String) -> ApiError {
    TeamError::invalid("(body)", why).into()
}

/// `PATCH /v1/jobs/{id}` `{"tags", "note", "version"}`.
pub async fn patch_job(
    State(state): State<AppState>,
    who: Identity,
    Path(id): Path<String>,
    body: Result<Bytes, BytesRejection>,
) -> Result<Json<Value>, ApiError> {
    patch_resource(&state, ResourceKind::Job, &id, &who, body).await
}

/// Cancel a job if it still runs or waits (for deletion).
pub async fn stop_if_active(state: &AppState, rec: &JobRecord) -> Result<(), ApiError> {
    if rec.is_terminal() {
        return Ok(());
    }
    cancel_anywhere(&state.queue, &state.store, &rec.id).await?;
    Ok(())
}

/// `DELETE /v1/jobs/{id}`: owner or admin; a running job is cancelled first.
pub async fn delete_job(
    State(state): State<AppState>,
    who: Identity,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    let rec = load_modifiable(&state, &who, &id).await?;
    if !rec.is_terminal() {
        state
            .store
            .record(ResourceKind::Job, &id, &who.name, Action::Cancel, None)
            .await?;
        stop_if_active(&state, &rec).await?;
    }
    if !state
        .store
        .soft_delete(ResourceKind::Job, &id, &who.name)
        .await?
    {
        return Err(ApiError::JobNotFound(id));
    }
    info!(job_id = %id, by = %who.name, "job deleted");
    Ok(StatusCode::NO_CONTENT)
}

/// The actor of a status transition: the submitter for `queued` at
/// submission, the canceller for `cancelled`, else the service itself.
fn transition_actor(t: &Transition, rec: &JobRecord, canceller: Option<&str>) -> String {
    if t.event_id == 0 {
        // Event id 0 is the `queued` of the submission (store's id scheme).
        rec.owner.clone()
    } else if t.status == JobStatus::Cancelled {
        canceller.unwrap_or(SYSTEM_ACTOR).to_string()
    } else {
        SYSTEM_ACTOR.to_string()
    }
}

/// The actor of what the service does by itself (runs, finishes, re-queues).
pub const SYSTEM_ACTOR: &str = "system";

/// `GET /v1/jobs/{id}/history`: status changes and actions, with their actor.
pub async fn history(
    State(state): State<AppState>,
    who: Identity,
    Path(id): Path<String>,
) -> Result<Json<Value>, ApiError> {
    // A deleted job's history (who deleted it) stays readable to an admin
    // until `edlopt gc` purges it; to everyone else it is gone.
    let deleted = if who.role == Role::Admin {
        state.store.deleted_job(&id).await?
    } else {
        None
    };
    let is_deleted = deleted.is_some();
    let rec = match deleted {
        Some(rec) => rec,
        None => load(&state, &id).await?,
    };
    let actions = state.store.history(ResourceKind::Job, &id).await?;
    let transitions = state.store.transitions(&id, None).await?;
    let canceller = actions
        .iter()
        .rev()
        .find(|a| a.action == Action::Cancel)
        .map(|a| a.actor.as_str());
    let mut entries: Vec<(String, u8, Value)> = Vec::new();
    for a in &actions {
        let mut v = json!({"at": a.at, "actor": a.actor, "action": a.action});
        if let Some(d) = &a.detail {
            v["detail"] = d.clone();
        }
        entries.push((a.at.clone(), 0, v));
    }
    for t in &transitions {
        entries.push((
            t.at.clone(),
            1,
            json!({
                "at": t.at, "actor": transition_actor(t, &rec, canceller),
                "action": "status", "status": t.status, "event_id": t.event_id,
            }),
        ));
    }
    // Oldest first; at equal times an action precedes the status it caused.
    entries.sort_by(|a, b| (&a.0, a.1).cmp(&(&b.0, b.1)));
    let history: Vec<Value> = entries.into_iter().map(|(_, _, v)| v).collect();
    let mut body = json!({"id": id, "owner": rec.owner, "history": history});
    if is_deleted {
        body["deleted"] = json!(true);
    }
    Ok(Json(body))
}

fn server_name(headers: &HeaderMap) -> String {
    headers
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
        .map(|h| format!("http://{h}"))
        .unwrap_or_else(|| "unknown".to_string())
}

/// `GET /v1/jobs/{id}/export`: the job as an `edlopt-bundle/1`.
pub async fn export(
    State(state): State<AppState>,
    _who: Identity,
    Path(id): Path<String>,
    headers: HeaderMap,
) -> Result<Response, ApiError> {
    let rec = load(&state, &id).await?;
    let Some(text) = state.store.result_json(&id).await? else {
        return Err(ApiError::NoResult { status: rec.status });
    };
    let result: Value =
        serde_json::from_str(&text).map_err(|e| crate::store::StoreError::Decode(e.to_string()))?;
    let iterations = state.store.iterations(&id, None, u32::MAX).await?;
    let source = rec
        .source
        .clone()
        .unwrap_or_else(|| json!({"server": server_name(&headers), "job_id": rec.id}));
    let bundle = json!({
        "format": bundle::BUNDLE_FORMAT,
        "case": rec.case,
        "result": result,
        "iterations": iterations,
        "owner": rec.owner,
        "tags": rec.tags,
        "note": rec.note,
        "created_at": rec.created_at,
        "finished_at": rec.finished_at,
        "source": source,
    });
    let disposition =
        HeaderValue::from_str(&format!("attachment; filename=\"{id}.edlopt-bundle.json\""))
            .unwrap_or_else(|_| HeaderValue::from_static("attachment"));
    Ok(([(header::CONTENT_DISPOSITION, disposition)], Json(bundle)).into_response())
}

/// A bundle's body, into one buffer sized from its `Content-Length`: held
/// once, not as received chunks and then their copy (the `Bytes`
/// extractor's way, twice the body at its peak). 413 past
/// [`IMPORT_LIMIT_BYTES`], declared or sent.
async fn read_bundle(body: Body, headers: &HeaderMap) -> Result<Vec<u8>, ApiError> {
    let declared = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<usize>().ok());
    if declared.is_some_and(|n| n > IMPORT_LIMIT_BYTES) {
        return Err(TeamError::BundleTooLarge.into());
    }
    let mut buf = Vec::with_capacity(declared.unwrap_or(0));
    let mut chunks = body.into_data_stream();
    while let Some(chunk) = chunks.next().await {
        let chunk = chunk.map_err(|e| invalid_body(format!("reading the body: {e}")))?;
        if buf.len() + chunk.len() > IMPORT_LIMIT_BYTES {
            return Err(TeamError::BundleTooLarge.into());
        }
        buf.extend_from_slice(&chunk);
    }
    Ok(buf)
}

/// `POST /v1/jobs/import`: a bundle becomes a finished job of the importer,
/// once every field has its form and its result re-flies to what it states
/// ([`bundle::check_import`], off the runtime: it parses up to 64 MiB and
/// re-flies the result).
pub async fn import(
    State(state): State<AppState>,
    who: Identity,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, ApiError> {
    who.require(Role::Editor)?;
    let bytes = read_bundle(body, &headers).await?;
    let server = server_name(&headers);
    let checked = tokio::task::spawn_blocking(move || bundle::check_import(bytes, &server))
        .await
        .map_err(|e| ApiError::Internal(format!("the import check stopped: {e}")))?
        .map_err(|e| TeamError::invalid(e.field, e.message))?;
    let id = uuid::Uuid::new_v4().to_string();
    let created_at = checked
        .created_at
        .clone()
        .unwrap_or_else(crate::store::now_rfc3339);
    state
        .store
        .import_job(&ImportedJob {
            id: &id,
            case: &checked.case,
            result: &checked.result,
            status: checked.status,
            iterations: &checked.iterations,
            owner: &who.name,
            tags: &checked.tags,
            note: &checked.note,
            source: &checked.source,
            created_at: &created_at,
        })
        .await?;
    info!(job_id = %id, by = %who.name, source = %checked.source, "bundle imported");
    let links = links(&id);
    let mut h = HeaderMap::new();
    if let Ok(v) = HeaderValue::from_str(&links.self_) {
        h.insert(header::LOCATION, v);
    }
    Ok((
        StatusCode::CREATED,
        h,
        Json(json!({
            "id": id, "status": checked.status, "owner": who.name,
            "source": checked.source, "links": links,
            "check": checked.check,
        })),
    )
        .into_response())
}
