//! `/v1/studies`: trade sweeps and feasibility thresholds as one resource
//! (docs/studies.md). The coordinator (`jobs::studies`) runs them; this
//! router validates at the edge (422 naming the field, nothing queued) and
//! reads them back. Team use is the jobs' own code path with
//! `ResourceKind::Study`: owner, tags, note, `PATCH`, `DELETE`, history.

use std::collections::HashMap;
use std::convert::Infallible;
use std::time::Duration;

use axum::Json;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use futures::{Stream, StreamExt};
use serde_json::{Value, json};
use tokio::sync::broadcast::error::RecvError;
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tracing::info;

use super::AppState;
use super::annotate::patch_resource;
use super::error::ApiError;
use super::extract::{body_or, filter_param, int_param, param, tag_params};
use crate::case::CaseError;
use crate::jobs::studies::StudyCancel;
use crate::status::{SseEvent, StudyStatus};
use crate::store::studies::{PointRecord, StudyFilter, StudyRecord};
use crate::store::{Bound, JobStatus, StoreError};
use crate::study::{self, PointRow, StudySpec};
use crate::team::{Identity, ResourceKind, Role};
use crate::web::Route;

/// The studies resource.
pub fn routes() -> Vec<Route> {
    vec![
        Route::identity("/v1/studies", post(submit).get(list)),
        Route::identity(
            "/v1/studies/{id}",
            get(detail).patch(patch_study).delete(delete_study),
        ),
        Route::identity("/v1/studies/{id}/history", get(history)),
        Route::identity("/v1/studies/{id}/results", get(results)),
        Route::identity("/v1/studies/{id}/events", get(events)),
        Route::identity("/v1/studies/{id}/cancel", post(cancel)),
    ]
}

fn links(id: &str) -> Value {
    let base = format!("/v1/studies/{id}");
    json!({
        "self": base,
        "results": format!("{base}/results"),
        "events": format!("{base}/events"),
        "cancel": format!("{base}/cancel"),
        "history": format!("{base}/history"),
        "jobs": format!("/v1/jobs?study_id={id}"),
        "dashboard": format!("/studies/{id}"),
    })
}

/// The stored status, except that a queued study whose first point has
/// started reads `running` at once (the coordinator records it shortly).
fn status_of(st: &StudyRecord, rows: &[PointRow]) -> StudyStatus {
    if st.status == StudyStatus::Queued && rows.iter().any(|r| r.status != JobStatus::Queued) {
        StudyStatus::Running
    } else {
        st.status
    }
}

fn summary(st: &StudyRecord, rows: &[PointRow]) -> Value {
    json!({
        "id": st.id,
        "name": st.name,
        "owner": st.owner,
        "tags": st.tags,
        "note": st.note,
        "annotation_version": st.annotation_version,
        "kind": st.spec.kind().as_str(),
        "status": status_of(st, rows),
        "created_at": st.created_at,
        "finished_at": st.finished_at,
        "paths": st.spec.paths(),
        "total_points": rows.len(),
        "counts": study::counts(rows),
        "threshold": threshold_of(st),
    })
}

fn threshold_of(st: &StudyRecord) -> Value {
    match st.spec.kind() {
        study::StudyKind::Threshold => st.threshold.clone().unwrap_or(Value::Null),
        study::StudyKind::Grid => Value::Null,
    }
}

async fn load(state: &AppState, id: &str) -> Result<(StudyRecord, Vec<PointRecord>), ApiError> {
    let Some(st) = state.store.study(id).await? else {
        return Err(ApiError::StudyNotFound(id.to_string()));
    };
    let points = state.store.study_points(id).await?;
    Ok((st, points))
}

/// The full study, as `GET /v1/studies/{id}` returns it.
pub fn detail_json(st: &StudyRecord, points: &[PointRecord]) -> Value {
    let rows: Vec<PointRow> = points.iter().map(PointRecord::row).collect();
    let mut v = summary(st, &rows);
    if let Some(o) = v.as_object_mut() {
        o.insert(
            "sweep".into(),
            serde_json::to_value(&st.spec.sweep).unwrap_or(Value::Null),
        );
        o.insert(
            "base_case".into(),
            serde_json::to_value(&st.spec.base_case).unwrap_or(Value::Null),
        );
        o.insert(
            "points".into(),
            serde_json::to_value(&rows).unwrap_or(Value::Null),
        );
        o.insert("links".into(), links(&st.id));
    }
    v
}

/// `POST /v1/studies`
async fn submit(
    State(state): State<AppState>,
    who: Identity,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ApiError> {
    who.require(Role::Editor)?;
    let body = body_or(body, ApiError::PayloadTooLarge, |why| {
        ApiError::InvalidStudy(CaseError::new("(study)", why))
    })?;
    let text = std::str::from_utf8(&body).map_err(|_| {
        ApiError::InvalidStudy(CaseError::new("(study)", "the body must be UTF-8 JSON"))
    })?;
    let spec = StudySpec::from_json(text).map_err(ApiError::InvalidStudy)?;
    let id = match state.studies.submit(&spec, &who.name).await {
        Ok(id) => id,
        Err(StoreError::Refused(r)) if r.never_fits() => {
            let bound = match r.bound {
                Bound::Queue => format!(
                    "this server's queue ever holds (--max-queued-jobs {})",
                    r.max
                ),
                Bound::Owner(_) => format!(
                    "one owner may have queued (--max-queued-per-owner {})",
                    r.max
                ),
            };
            return Err(ApiError::InvalidStudy(CaseError::new(
                "sweep",
                format!(
                    "the study queues {} points at once, more than {bound}",
                    r.asked
                ),
            )));
        }
        Err(StoreError::Refused(r)) => {
            return Err(ApiError::not_admitted(r, state.config.workers));
        }
        Err(e) => return Err(e.into()),
    };
    let (st, points) = load(&state, &id).await?;
    let mut headers = HeaderMap::new();
    if let Ok(v) = HeaderValue::from_str(&format!("/v1/studies/{id}")) {
        headers.insert(header::LOCATION, v);
    }
    Ok((
        StatusCode::CREATED,
        headers,
        Json(detail_json(&st, &points)),
    )
        .into_response())
}

/// `GET /v1/studies`
async fn list(
    State(state): State<AppState>,
    Query(pairs): Query<Vec<(String, String)>>,
) -> Result<Json<Value>, ApiError> {
    let (tags, q) = tag_params(pairs)?;
    let status = match param(&q, "status") {
        None => None,
        Some(s) => Some(StudyStatus::parse(s).ok_or_else(|| ApiError::BadQuery {
            field: "status".into(),
            message: format!(
                "unknown status {s:?}; expected queued, running, finished or cancelled"
            ),
        })?),
    };
    let limit = int_param::<u32>(&q, "limit")?.unwrap_or(50).min(500);
    // Any offset the spec allows: one past the end is an empty page.
    let offset = int_param::<u64>(&q, "offset")?.unwrap_or(0);
    let filter = StudyFilter {
        status,
        owner: filter_param(&q, "owner")?.map(str::to_string),
        tags,
        limit,
        offset,
    };
    let (list, total) = state.store.studies(&filter).await?;
    let mut out = Vec::with_capacity(list.len());
    for st in &list {
        let rows: Vec<PointRow> = state
            .store
            .study_points(&st.id)
            .await?
            .iter()
            .map(PointRecord::row)
            .collect();
        let mut v = summary(st, &rows);
        if let Some(o) = v.as_object_mut() {
            o.insert("links".into(), links(&st.id));
        }
        out.push(v);
    }
    Ok(Json(
        json!({"studies": out, "total": total, "limit": limit, "offset": offset}),
    ))
}

/// `GET /v1/studies/{id}`
async fn detail(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<Value>, ApiError> {
    let (st, points) = load(&state, &id).await?;
    Ok(Json(detail_json(&st, &points)))
}

/// `GET /v1/studies/{id}/results`
async fn results(
    State(state): State<AppState>,
    Path(id): Path<String>,
    Query(q): Query<HashMap<String, String>>,
) -> Result<Response, ApiError> {
    let csv = match param(&q, "format") {
        None | Some("json") => false,
        Some("csv") => true,
        Some(other) => {
            return Err(ApiError::BadQuery {
                field: "format".into(),
                message: format!("unknown format {other:?}; expected json or csv"),
            });
        }
    };
    let (st, points) = load(&state, &id).await?;
    let rows: Vec<PointRow> = points.iter().map(PointRecord::row).collect();
    let paths = st.spec.paths();
    if csv {
        let disposition = HeaderValue::from_str(&format!("inline; filename=\"{id}-results.csv\""))
            .unwrap_or_else(|_| HeaderValue::from_static("inline"));
        return Ok((
            [
                (
                    header::CONTENT_TYPE,
                    HeaderValue::from_static("text/csv; charset=utf-8"),
                ),
                (header::CONTENT_DISPOSITION, disposition),
            ],
            study::results_csv(&paths, &rows),
        )
            .into_response());
    }
    Ok(Json(json!({
        "id": st.id, "status": st.status, "paths": paths, "points": rows,
        "threshold": threshold_of(&st),
    }))
    .into_response())
}

/// `POST /v1/studies/{id}/cancel`: owner or admin.
async fn cancel(
    State(state): State<AppState>,
    who: Identity,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    who.require(Role::Editor)?;
    let Some(st) = state.store.study(&id).await? else {
        return Err(ApiError::StudyNotFound(id));
    };
    who.require_modify(&st.owner, "this study")?;
    match state.studies.cancel(&id, &who.name).await? {
        StudyCancel::NotFound => Err(ApiError::StudyNotFound(id)),
        StudyCancel::AlreadyFinished(s) => Err(ApiError::AlreadyFinished { status: s.as_str() }),
        StudyCancel::Cancelled => {
            let (st, points) = load(&state, &id).await?;
            Ok((StatusCode::ACCEPTED, Json(detail_json(&st, &points))).into_response())
        }
    }
}

/// `PATCH /v1/studies/{id}` `{"tags", "note", "version"}`: as for a job.
async fn patch_study(
    State(state): State<AppState>,
    who: Identity,
    Path(id): Path<String>,
    body: Result<Bytes, BytesRejection>,
) -> Result<Json<Value>, ApiError> {
    patch_resource(&state, ResourceKind::Study, &id, &who, body).await
}

/// `DELETE /v1/studies/{id}`: owner or admin. A study still running is
/// cancelled first (its queued and running points with it); then the study
/// and its child jobs are soft-deleted together, and `edlopt gc` purges
/// them together.
async fn delete_study(
    State(state): State<AppState>,
    who: Identity,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    who.require(Role::Editor)?;
    let (st, _) = load(&state, &id).await?;
    who.require_modify(&st.owner, "this study")?;
    if !st.status.is_terminal() {
        // Already finished in between is as good as cancelled here.
        if state.studies.cancel(&id, &who.name).await? == StudyCancel::NotFound {
            return Err(ApiError::StudyNotFound(id));
        }
    }
    if !state
        .store
        .soft_delete(ResourceKind::Study, &id, &who.name)
        .await?
    {
        return Err(ApiError::StudyNotFound(id));
    }
    info!(study_id = %id, by = %who.name, "study deleted");
    Ok(StatusCode::NO_CONTENT)
}

/// `GET /v1/studies/{id}/history`: who submitted, annotated, cancelled it.
async fn history(
    State(state): State<AppState>,
    who: Identity,
    Path(id): Path<String>,
) -> Result<Json<Value>, ApiError> {
    // As a job's: a deleted study's history stays readable to an admin.
    let deleted_owner = if who.role == Role::Admin {
        state.store.deleted_study_owner(&id).await?
    } else {
        None
    };
    let is_deleted = deleted_owner.is_some();
    let owner = match deleted_owner {
        Some(o) => o,
        None => load(&state, &id).await?.0.owner,
    };
    let actions = state.store.history(ResourceKind::Study, &id).await?;
    let mut body = json!({"id": id, "owner": owner, "history": actions});
    if is_deleted {
        body["deleted"] = json!(true);
    }
    Ok(Json(body))
}

/// Safety net of a study stream: re-read the database at least this often.
const STREAM_POLL: Duration = Duration::from_secs(2);

/// `GET /v1/studies/{id}/events`: every stored event after `Last-Event-ID`
/// (all of them for a fresh client), then live ones; ends after `done`.
async fn events(
    State(state): State<AppState>,
    Path(id): Path<String>,
    headers: HeaderMap,
) -> Result<Sse<impl Stream<Item = Result<Event, Infallible>>>, ApiError> {
    // Subscribe before reading the database: nothing falls in between.
    let mut sub = state.studies.subscribe();
    if state.store.study(&id).await?.is_none() {
        return Err(ApiError::StudyNotFound(id));
    }
    let mut last = headers
        .get("last-event-id")
        .and_then(|v| v.to_str().ok())
        .and_then(|s| s.trim().parse::<u64>().ok())
        .unwrap_or(0);
    let (tx, rx) = mpsc::channel::<Event>(256);
    let store = state.store.clone();
    let token = state.shutdown.clone();
    tokio::spawn(async move {
        let mut poll = tokio::time::interval(STREAM_POLL);
        loop {
            let evs = match store.study_events(&id, last).await {
                Ok(e) => e,
                Err(e) => {
                    tracing::warn!(study_id = %id, error = %e, "study stream ended on a storage error");
                    return;
                }
            };
            for ev in evs {
                let done = ev.event == SseEvent::Done.as_str();
                let sse = Event::default()
                    .id(ev.event_id.to_string())
                    .event(ev.event)
                    .data(ev.data);
                if tx.send(sse).await.is_err() {
                    return;
                }
                last = ev.event_id;
                if done {
                    return;
                }
            }
            loop {
                tokio::select! {
                    _ = token.cancelled() => return,
                    _ = tx.closed() => return,
                    _ = poll.tick() => break,
                    r = sub.recv() => match r {
                        Ok(sid) if *sid == *id => break,
                        Ok(_) => continue,
                        Err(RecvError::Lagged(_)) => break,
                        Err(RecvError::Closed) => return,
                    },
                }
            }
        }
    });
    let stream = ReceiverStream::new(rx)
        .map(Ok::<_, Infallible>)
        .take_until(state.shutdown.clone().cancelled_owned());
    Ok(Sse::new(stream).keep_alive(KeepAlive::new().interval(state.config.keepalive)))
}
