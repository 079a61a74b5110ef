//! `/v1/jobs` handlers.

use std::collections::HashMap;

use axum::Json;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use serde::Serialize;
use serde_json::{Value, json};
use tracing::info;

use super::error::ApiError;
use super::extract::{
    Links, body_or, filter_param, int_param, links, load, load_modifiable, param, tag_params,
};
use super::{AppState, annotations, sse};
use crate::case::{CaseError, JobCase, ProblemKind};
use crate::jobs::{CancelRoute, cancel_anywhere};
use crate::result::{ProgressEvent, SolvePhase, TrajectoryOut};
use crate::store::{
    JobRecord, JobSort, JobStatus, ListFilter, NewJob, Progress, SortKey, StoreError,
};
use crate::team::{Action, Identity, ResourceKind, Role};
use crate::web::Route;

/// `/v1/jobs` and each job's own paths.
pub fn routes() -> Vec<Route> {
    vec![
        Route::identity("/v1/jobs", post(submit).get(list)),
        Route::identity(
            "/v1/jobs/{id}",
            get(get_job)
                .patch(annotations::patch_job)
                .delete(annotations::delete_job),
        ),
        Route::identity("/v1/jobs/{id}/result", get(result)),
        Route::identity("/v1/jobs/{id}/trajectory", get(trajectory)),
        Route::identity("/v1/jobs/{id}/iterations", get(iterations)),
        Route::identity("/v1/jobs/{id}/events", get(sse::events)),
        Route::identity("/v1/jobs/{id}/cancel", post(cancel)),
        Route::identity("/v1/jobs/{id}/history", get(annotations::history)),
        Route::identity("/v1/jobs/{id}/export", get(annotations::export)),
        // Reads its body itself, to its own limit (`IMPORT_LIMIT_BYTES`).
        Route::identity("/v1/jobs/import", post(annotations::import)),
    ]
}

/// A job in a listing.
#[derive(Debug, Serialize)]
pub struct JobSummary<'a> {
    pub id: &'a str,
    pub name: &'a str,
    pub problem: ProblemKind,
    pub status: JobStatus,
    pub created_at: &'a str,
    pub started_at: Option<&'a str>,
    pub finished_at: Option<&'a str>,
    pub progress: Option<&'a Progress>,
    /// Where a running job's solve is (null unless running): `first_guess`
    /// until its first iteration is stored, then that iteration's phase.
    pub phase: Option<SolvePhase>,
    pub mass_kg: Option<f64>,
    pub max_q_pa: Option<f64>,
    /// A finished `entry_3dof` job's objective value (in the result's
    /// `objective_unit`); null for planar jobs, whose objective is `mass_kg`.
    pub objective_value: Option<f64>,
    pub owner: &'a str,
    pub tags: &'a [String],
    pub annotation_version: u32,
    /// The study this job is a point of, and its index there.
    pub study_id: Option<&'a str>,
    pub study_index: Option<u32>,
}

impl<'a> From<&'a JobRecord> for JobSummary<'a> {
    fn from(r: &'a JobRecord) -> Self {
        JobSummary {
            id: &r.id,
            name: &r.name,
            problem: r.problem,
            status: r.status,
            created_at: &r.created_at,
            started_at: r.started_at.as_deref(),
            finished_at: r.finished_at.as_deref(),
            progress: r.progress.as_ref(),
            phase: running_phase(r),
            mass_kg: r.mass_kg,
            max_q_pa: r.max_q_pa,
            objective_value: r.objective_value,
            owner: &r.owner,
            tags: &r.tags,
            annotation_version: r.annotation_version,
            study_id: r.study_id.as_deref(),
            study_index: r.study_index,
        }
    }
}

/// The phase of a running job. The optimiser reports a phase with each
/// iteration; before the first one it is searching for its first guess.
fn running_phase(r: &JobRecord) -> Option<SolvePhase> {
    if r.status != JobStatus::Running {
        return None;
    }
    Some(match &r.progress {
        None => SolvePhase::FirstGuess,
        Some(p) => p.phase.unwrap_or(SolvePhase::FirstGuess),
    })
}

/// A job in full.
#[derive(Debug, Serialize)]
pub struct JobDetail<'a> {
    #[serde(flatten)]
    pub summary: JobSummary<'a>,
    pub case: &'a JobCase,
    pub result_summary: Option<Value>,
    pub error: Option<&'a str>,
    pub attempts: u32,
    pub note: &'a str,
    /// For an imported job: `{"server", "job_id"}` it came from.
    pub source: Option<&'a Value>,
    pub links: Links,
}

/// Longest accepted `Idempotency-Key`.
const MAX_IDEMPOTENCY_KEY_LEN: usize = 255;

/// The `Idempotency-Key` header, if any: 1..=255 visible ASCII characters.
fn idempotency_key(headers: &HeaderMap) -> Result<Option<String>, ApiError> {
    let Some(v) = headers.get("idempotency-key") else {
        return Ok(None);
    };
    let bad = |message: &str| ApiError::BadHeader {
        field: "Idempotency-Key".into(),
        message: message.into(),
    };
    let s = v
        .to_str()
        .map_err(|_| bad("must be visible ASCII characters"))?
        .trim();
    if s.is_empty() || s.len() > MAX_IDEMPOTENCY_KEY_LEN {
        return Err(bad("must be 1 to 255 characters"));
    }
    if !s.bytes().all(|b| b.is_ascii_graphic() || b == b' ') {
        return Err(bad("must be visible ASCII characters"));
    }
    Ok(Some(s.to_string()))
}

fn created_response(code: StatusCode, id: &str, status: JobStatus, owner: &str) -> Response {
    let links = links(id);
    let mut headers = HeaderMap::new();
    if let Ok(v) = HeaderValue::from_str(&links.self_) {
        headers.insert(header::LOCATION, v);
    }
    let body = json!({"id": id, "status": status, "owner": owner, "links": links});
    (code, headers, Json(body)).into_response()
}

/// The answer to a repeated idempotency key: the job it created (200), or
/// 422 if the key came with another case.
fn replay(rec: &JobRecord, case: &JobCase) -> Result<Response, ApiError> {
    if rec.case != *case {
        return Err(ApiError::IdempotencyKeyReused {
            job_id: rec.id.clone(),
        });
    }
    Ok(created_response(
        StatusCode::OK,
        &rec.id,
        rec.status,
        &rec.owner,
    ))
}

/// `POST /v1/jobs`
pub async fn submit(
    State(state): State<AppState>,
    who: Identity,
    headers: HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ApiError> {
    who.require(Role::Editor)?;
    let body = body_or(body, ApiError::PayloadTooLarge, |why| {
        CaseError::new("(case)", why).into()
    })?;
    let key = idempotency_key(&headers)?;
    let text = std::str::from_utf8(&body)
        .map_err(|_| CaseError::new("(case)", "the body must be UTF-8 JSON"))?;
    let case = JobCase::from_json(text).map_err(|mut e| {
        // serde_path_to_error names a syntax error outside any field "?".
        if e.field == "?" {
            e.field = "(case)".into();
        }
        e
    })?;
    if let Some(k) = &key
        && let Some(rec) = state
            .store
            .job_by_idempotency_key(k, state.config.idempotency_key_lifetime)
            .await?
    {
        return replay(&rec, &case);
    }
    if let Some(ws) = case.planar().and_then(|c| c.warm_start.as_ref()) {
        let Some(src) = state.store.job(&ws.job_id).await? else {
            return Err(CaseError::new("warm_start.job_id", "no job with this id").into());
        };
        if src.problem == ProblemKind::Entry3dof {
            return Err(CaseError::new(
                "warm_start.job_id",
                "the job is an entry_3dof job: a planar case starts from a planar job",
            )
            .into());
        }
        // The summary, not the result: this check must not cost a full decode.
        let Some(summary) = state.store.result_summary(&ws.job_id).await? else {
            return Err(CaseError::new(
                "warm_start.job_id",
                format!(
                    "the job has no result to start from (status {})",
                    src.status
                ),
            )
            .into());
        };
        if !summary["design"]["cone_half_angle_deg"].is_number() {
            return Err(CaseError::new(
                "warm_start.job_id",
                "the job's result has no finite design to start from",
            )
            .into());
        }
        if let Some(why) = no_answer_to_start_from(src.status, &summary) {
            return Err(CaseError::new("warm_start.job_id", why).into());
        }
    }
    let id = uuid::Uuid::new_v4().to_string();
    let job = NewJob {
        id: &id,
        case: &case,
        owner: &who.name,
        idempotency_key: key.as_deref(),
        study: None,
    };
    // Admitted (or not) in the insert's own transaction: concurrent
    // submissions cannot take the queue past its bounds.
    match state.store.insert_queued(&job, &state.config.limits).await {
        Ok(()) => {}
        // Another request with the same key won the race: answer as it did.
        Err(StoreError::Conflict(_)) if key.is_some() => {
            let k = key.as_deref().unwrap_or_default();
            if let Some(rec) = state
                .store
                .job_by_idempotency_key(k, state.config.idempotency_key_lifetime)
                .await?
            {
                return replay(&rec, &case);
            }
            return Err(StoreError::Write("idempotency key conflict without a job".into()).into());
        }
        Err(StoreError::Refused(r)) => {
            return Err(ApiError::not_admitted(r, state.config.workers));
        }
        Err(e) => return Err(e.into()),
    }
    state.queue.wake();
    // Debug formatting escapes control characters: a name cannot forge log lines.
    info!(job_id = %id, problem = case.problem().as_str(), name = ?case.name(), "job queued");
    Ok(created_response(
        StatusCode::CREATED,
        &id,
        JobStatus::Queued,
        &who.name,
    ))
}

/// Why a job's result is no start for a warm start, if it is none: the job
/// is still running, its trajectory left the model or never flew, or
/// nothing moved its design (no iteration and no pre-solve ran: the initial
/// guess, kilometres from the entry target).
fn no_answer_to_start_from(status: JobStatus, summary: &Value) -> Option<String> {
    if !status.is_terminal() {
        return Some(format!("the job is still {status}: wait for its result"));
    }
    if matches!(status, JobStatus::OutOfModel | JobStatus::Failed) {
        return Some(format!(
            "the job ended {status}: its result is no flown answer"
        ));
    }
    let count = |k: &str| summary[k].as_u64().unwrap_or(0);
    if status != JobStatus::Converged
        && count("iterations") == 0
        && count("presolve_iterations") == 0
    {
        return Some(format!(
            "the job ended {status} before its first iteration: its result is the initial guess"
        ));
    }
    None
}

/// `GET /v1/jobs`
pub async fn list(
    State(state): State<AppState>,
    _who: Identity,
    Query(pairs): Query<Vec<(String, String)>>,
) -> Result<Json<Value>, ApiError> {
    let (tags, q) = tag_params(pairs)?;
    let status = param(&q, "status")
        .map(|s| {
            JobStatus::parse(s).ok_or_else(|| ApiError::BadQuery {
                field: "status".into(),
                message: format!(
                    "unknown status {s:?}; expected one of {:?}",
                    JobStatus::ALL.map(JobStatus::as_str)
                ),
            })
        })
        .transpose()?;
    let problem = param(&q, "problem");
    let problem = problem
        .map(|p| {
            ProblemKind::parse(p).ok_or_else(|| ApiError::BadQuery {
                field: "problem".into(),
                message: format!(
                    "unknown problem {p:?}; expected one of {:?}",
                    ProblemKind::ALL.map(ProblemKind::as_str)
                ),
            })
        })
        .transpose()?;
    let limit = int_param::<u32>(&q, "limit")?.unwrap_or(50).min(500);
    let offset = int_param::<u32>(&q, "offset")?.unwrap_or(0);
    let sort = sort_param(&q)?;
    let search = search_terms(filter_param(&q, "q")?.unwrap_or(""))?;
    let filter = ListFilter {
        status,
        problem,
        name: filter_param(&q, "name")?.map(str::to_string),
        owner: filter_param(&q, "owner")?.map(str::to_string),
        tags,
        study_id: filter_param(&q, "study_id")?.map(str::to_string),
        hide_study_points: study_points_param(&q)?,
        search,
        sort,
        limit,
        offset,
    };
    let (jobs, total) = state.store.list(&filter).await?;
    let jobs: Vec<JobSummary<'_>> = jobs.iter().map(JobSummary::from).collect();
    Ok(Json(
        json!({"jobs": jobs, "total": total, "limit": limit, "offset": offset}),
    ))
}

/// `study_points`: `include` (the default) or `exclude`, which leaves every
/// study's points out of the list.
fn study_points_param(q: &HashMap<String, String>) -> Result<bool, ApiError> {
    match param(q, "study_points") {
        None | Some("include") => Ok(false),
        Some("exclude") => Ok(true),
        Some(v) => Err(ApiError::BadQuery {
            field: "study_points".into(),
            message: format!("{v:?} is neither \"include\" nor \"exclude\""),
        }),
    }
}

/// Most search terms in one `q`.
const MAX_SEARCH_TERMS: usize = 8;

/// `q`: whitespace-separated terms, each of which must match.
fn search_terms(q: &str) -> Result<Vec<String>, ApiError> {
    let terms: Vec<String> = q.split_whitespace().map(str::to_string).collect();
    if terms.len() > MAX_SEARCH_TERMS {
        return Err(ApiError::BadQuery {
            field: "q".into(),
            message: format!("at most {MAX_SEARCH_TERMS} search terms"),
        });
    }
    Ok(terms)
}

/// `sort`: a column name, `-` in front for descending.
fn sort_param(q: &HashMap<String, String>) -> Result<JobSort, ApiError> {
    let Some(s) = param(q, "sort") else {
        return Ok(JobSort::default());
    };
    let (descending, name) = match s.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, s),
    };
    let key = SortKey::parse(name).ok_or_else(|| ApiError::BadQuery {
        field: "sort".into(),
        message: format!(
            "unknown sort column {name:?}; expected one of {:?}, `-` in front for descending",
            SortKey::ALL
        ),
    })?;
    Ok(JobSort { key, descending })
}

/// `GET /v1/jobs/{id}`
pub async fn get_job(
    State(state): State<AppState>,
    _who: Identity,
    Path(id): Path<String>,
) -> Result<Json<Value>, ApiError> {
    let rec = load(&state, &id).await?;
    let result_summary = state.store.result_summary(&id).await?;
    let detail = JobDetail {
        summary: JobSummary::from(&rec),
        case: &rec.case,
        result_summary,
        error: rec.error.as_deref(),
        attempts: rec.attempts,
        note: &rec.note,
        source: rec.source.as_ref(),
        links: links(&rec.id),
    };
    Ok(Json(serde_json::to_value(&detail).unwrap_or(Value::Null)))
}

/// `GET /v1/jobs/{id}/result`
pub async fn result(
    State(state): State<AppState>,
    _who: Identity,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let rec = load(&state, &id).await?;
    match state.store.result_json(&id).await? {
        Some(text) => Ok((
            [(
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            )],
            text,
        )
            .into_response()),
        None => Err(ApiError::NoResult { status: rec.status }),
    }
}

/// `GET /v1/jobs/{id}/trajectory`
pub async fn trajectory(
    State(state): State<AppState>,
    _who: Identity,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let rec = load(&state, &id).await?;
    let Some(text) = state.store.result_json(&id).await? else {
        return Err(ApiError::NoResult { status: rec.status });
    };
    if rec.problem == ProblemKind::Entry3dof {
        let r: crate::entry_3dof::report::EntryResult = serde_json::from_str(&text)
            .map_err(|e| StoreError::Decode(format!("result of job {id}: {e}")))?;
        return Ok(csv_response(
            r.trajectory.to_csv(),
            &format!("{id}-trajectory.csv"),
        ));
    }
    let csv = match serde_json::from_str::<crate::result::SolveResult>(&text) {
        Ok(r) => r.trajectory.to_csv(),
        // Non-finite values are stored as JSON null: write them as NaN.
        Err(_) => trajectory_csv_lenient(&text),
    };
    Ok(csv_response(csv, &format!("{id}-trajectory.csv")))
}

fn csv_response(csv: String, filename: &str) -> Response {
    let disposition = HeaderValue::from_str(&format!("inline; filename=\"{filename}\""))
        .unwrap_or_else(|_| HeaderValue::from_static("inline"));
    (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/csv; charset=utf-8"),
            ),
            (header::CONTENT_DISPOSITION, disposition),
        ],
        csv,
    )
        .into_response()
}

fn trajectory_csv_lenient(text: &str) -> String {
    let v: Value = serde_json::from_str(text).unwrap_or(Value::Null);
    let t = &v["trajectory"];
    let cols: Vec<&str> = TrajectoryOut::CSV_HEADER.split(',').collect();
    let n = t["t_s"].as_array().map_or(0, Vec::len);
    let mut out = String::from(TrajectoryOut::CSV_HEADER);
    out.push('\n');
    for i in 0..n {
        let cells: Vec<String> = cols
            .iter()
            .map(|c| match &t[*c][i] {
                Value::Number(x) => x.to_string(),
                Value::String(s) => s.clone(),
                _ => "NaN".to_string(),
            })
            .collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// `GET /v1/jobs/{id}/iterations`
pub async fn iterations(
    State(state): State<AppState>,
    _who: Identity,
    Path(id): Path<String>,
    Query(q): Query<HashMap<String, String>>,
) -> Result<Response, ApiError> {
    let after = int_param::<u32>(&q, "after")?;
    let limit = int_param::<u32>(&q, "limit")?
        .unwrap_or(1000)
        .clamp(1, 10_000);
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
    let rec = load(&state, &id).await?;
    let rows = state.store.iterations(&id, after, limit).await?;
    let next_after = if rows.len() as u32 == limit {
        rows.last().map(|e| e.iteration)
    } else {
        None
    };
    if csv {
        let table = match rec.problem {
            ProblemKind::Entry3dof => ProgressEvent::entry_csv(&rows),
            _ => ProgressEvent::csv(&rows),
        };
        let mut resp = csv_response(table, &format!("{id}-iterations.csv"));
        if let Some(n) = next_after
            && let Ok(v) = HeaderValue::from_str(&n.to_string())
        {
            resp.headers_mut().insert("x-next-after", v);
        }
        Ok(resp)
    } else {
        Ok(Json(json!({"iterations": rows, "next_after": next_after})).into_response())
    }
}

/// `POST /v1/jobs/{id}/cancel`
pub async fn cancel(
    State(state): State<AppState>,
    who: Identity,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let rec = load_modifiable(&state, &who, &id).await?;
    if rec.is_terminal() {
        return Err(ApiError::AlreadyFinished {
            status: rec.status.as_str(),
        });
    }
    state
        .store
        .record(ResourceKind::Job, &id, &who.name, Action::Cancel, None)
        .await?;
    match cancel_anywhere(&state.queue, &state.store, &id).await {
        Ok(CancelRoute::Signalled) => info!(job_id = %id, "running job asked to stop"),
        Ok(CancelRoute::Requested) => {
            info!(job_id = %id, "job runs on another node: cancel requested there");
        }
        Ok(CancelRoute::Finished) => info!(job_id = %id, "job cancelled"),
        Ok(CancelRoute::AlreadyEnded(status)) => {
            return Err(ApiError::AlreadyFinished {
                status: status.as_str(),
            });
        }
        Ok(CancelRoute::Gone) => return Err(ApiError::JobNotFound(id)),
        Err(e) => return Err(e.into()),
    }
    let rec = load(&state, &id).await?;
    let mut body = serde_json::to_value(JobSummary::from(&rec)).unwrap_or(Value::Null);
    if let Some(o) = body.as_object_mut() {
        o.insert(
            "links".into(),
            serde_json::to_value(links(&id)).unwrap_or(Value::Null),
        );
    }
    Ok((StatusCode::ACCEPTED, Json(body)).into_response())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(status: JobStatus, progress: Option<Progress>) -> JobRecord {
        JobRecord {
            id: "j".into(),
            name: String::new(),
            problem: ProblemKind::Glide,
            status,
            created_at: String::new(),
            started_at: None,
            finished_at: None,
            case: JobCase::from_json(include_str!("../../examples/glide_baseline.json")).unwrap(),
            progress,
            mass_kg: None,
            max_q_pa: None,
            objective_value: None,
            error: None,
            attempts: 1,
            owner: "local".into(),
            note: String::new(),
            annotation_version: 0,
            tags: Vec::new(),
            source: None,
            study_id: None,
            study_index: None,
        }
    }

    fn progress(phase: Option<SolvePhase>) -> Progress {
        Progress {
            iteration: 3,
            cost: Some(3000.0),
            psi_norm: Some(0.5),
            gamma: Some(1.0),
            phase,
            mass_kg: Some(3000.0),
            max_q_pa: Some(500.0),
        }
    }

    #[test]
    fn a_running_job_without_iterations_is_in_its_first_guess() {
        assert_eq!(
            running_phase(&record(JobStatus::Running, None)),
            Some(SolvePhase::FirstGuess)
        );
        assert_eq!(
            running_phase(&record(
                JobStatus::Running,
                Some(progress(Some(SolvePhase::Cost)))
            )),
            Some(SolvePhase::Cost)
        );
        assert_eq!(
            running_phase(&record(
                JobStatus::Running,
                Some(progress(Some(SolvePhase::Constraint)))
            )),
            Some(SolvePhase::Constraint)
        );
        // Only a running job has a current phase.
        assert_eq!(running_phase(&record(JobStatus::Queued, None)), None);
        assert_eq!(
            running_phase(&record(
                JobStatus::Converged,
                Some(progress(Some(SolvePhase::Cost)))
            )),
            None
        );
    }

    #[test]
    fn sort_and_search_parameters_are_checked() {
        let q = |k: &str, v: &str| HashMap::from([(k.to_string(), v.to_string())]);
        assert_eq!(
            sort_param(&q("sort", "-mass_kg")).unwrap(),
            JobSort {
                key: SortKey::MassKg,
                descending: true
            }
        );
        assert_eq!(sort_param(&HashMap::new()).unwrap(), JobSort::default());
        assert!(sort_param(&q("sort", "colour")).is_err());
        assert_eq!(search_terms(" a  b ").unwrap(), vec!["a", "b"]);
        assert!(search_terms("1 2 3 4 5 6 7 8 9").is_err());
    }
}
