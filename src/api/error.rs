//! The one error type of the HTTP API: each variant maps to a status code and
//! a JSON body `{"error": <code>, "message": .., ...}`.

use axum::Json;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde_json::json;

use serde_json::Value;

use crate::case::CaseError;
use crate::store::{Bound, JobStatus, Refusal, StoreError};

/// Request body limit of `POST /v1/jobs`.
pub const BODY_LIMIT_BYTES: usize = 1 << 20;

/// The message of every 500: the cause is in the server's log only.
pub const INTERNAL_MESSAGE: &str = "internal error; the server's log has the cause";

/// `Retry-After` (s) of a 503 `storage_unavailable`.
pub const STORAGE_RETRY_AFTER_S: u64 = 5;

#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// 422: the case was refused (parse or validation), naming field and rule.
    #[error("invalid case: {0}")]
    InvalidCase(#[from] CaseError),
    /// 422: a study was refused (docs/studies.md), naming the field and the rule.
    #[error("invalid study: {0}")]
    InvalidStudy(CaseError),
    /// 404: no study with this id.
    #[error("no study with id {0}")]
    StudyNotFound(String),
    /// 404: no job with this id.
    #[error("no job with id {0}")]
    JobNotFound(String),
    /// 404: no such route.
    #[error("no such resource")]
    NoRoute,
    /// 409: the job has no result (yet, or ever).
    #[error("job has no result (status {status})")]
    NoResult { status: JobStatus },
    /// 409: cancel of a finished job.
    #[error("job already finished (status {status})")]
    /// `status` is the job's or the study's.
    AlreadyFinished { status: &'static str },
    /// 413: request body over [`BODY_LIMIT_BYTES`].
    #[error("request body larger than {BODY_LIMIT_BYTES} bytes")]
    PayloadTooLarge,
    /// 400: a query parameter that cannot be used.
    #[error("invalid query parameter {field}: {message}")]
    BadQuery { field: String, message: String },
    /// 400: a request header that cannot be used.
    #[error("invalid header {field}: {message}")]
    BadHeader { field: String, message: String },
    /// 400: the `Host` header names no host this server answers for.
    #[error("host {0:?} is not served here (DNS rebinding protection; see --allowed-host)")]
    BadHost(String),
    /// 408: the body did not arrive within `--body-timeout-s`.
    #[error("the request body did not arrive within {seconds} s; the connection is closed")]
    BodyTimeout { seconds: u64 },
    /// 415: a body that is not declared as JSON.
    #[error("the body must be sent as application/json (got {0:?})")]
    UnsupportedMediaType(String),
    /// 422: an idempotency key reused with another case.
    #[error("the Idempotency-Key was used for job {job_id} with a different case")]
    IdempotencyKeyReused { job_id: String },
    /// 429: the queue, or the owner's share of it, has no room for the
    /// work now (docs/service.md, "Admission").
    #[error("{refusal}")]
    QueueFull {
        refusal: Refusal,
        retry_after_s: u64,
    },
    /// 500: the database failed.
    #[error("storage: {0}")]
    Store(#[from] StoreError),
    /// 500: the server failed, not the request (a task that stopped).
    #[error("internal error: {0}")]
    Internal(String),
    /// 401 / 403 / 409 / 422 of team use.
    #[error(transparent)]
    Team(#[from] TeamError),
}

impl ApiError {
    /// The answer to work the queue's bounds did not admit now: 429 with a
    /// `Retry-After` estimated from `workers`. (Work that could never be
    /// admitted, [`Refusal::never_fits`], is the route's 422 to give.)
    pub fn not_admitted(refusal: Refusal, workers: usize) -> ApiError {
        let retry_after_s = crate::store::admission::retry_after_s(&refusal, workers);
        ApiError::QueueFull {
            refusal,
            retry_after_s,
        }
    }

    pub fn status_code(&self) -> StatusCode {
        match self {
            ApiError::InvalidCase(_) | ApiError::InvalidStudy(_) => {
                StatusCode::UNPROCESSABLE_ENTITY
            }
            ApiError::JobNotFound(_) | ApiError::StudyNotFound(_) | ApiError::NoRoute => {
                StatusCode::NOT_FOUND
            }
            ApiError::NoResult { .. } | ApiError::AlreadyFinished { .. } => StatusCode::CONFLICT,
            ApiError::PayloadTooLarge => StatusCode::PAYLOAD_TOO_LARGE,
            ApiError::BadQuery { .. } | ApiError::BadHeader { .. } | ApiError::BadHost(_) => {
                StatusCode::BAD_REQUEST
            }
            ApiError::UnsupportedMediaType(_) => StatusCode::UNSUPPORTED_MEDIA_TYPE,
            ApiError::BodyTimeout { .. } => StatusCode::REQUEST_TIMEOUT,
            ApiError::IdempotencyKeyReused { .. } => StatusCode::UNPROCESSABLE_ENTITY,
            ApiError::QueueFull { .. } => StatusCode::TOO_MANY_REQUESTS,
            ApiError::Store(e) if e.unavailable_cause().is_some() => {
                StatusCode::SERVICE_UNAVAILABLE
            }
            ApiError::Store(_) | ApiError::Internal(_) => StatusCode::INTERNAL_SERVER_ERROR,
            ApiError::Team(e) => e.status_code(),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if let ApiError::Team(e) = self {
            return e.into_response();
        }
        let message = self.to_string();
        let body = match &self {
            ApiError::InvalidCase(e) => json!({
                "error": "invalid_case", "field": e.field, "rule": e.rule, "message": message,
            }),
            ApiError::InvalidStudy(e) => json!({
                "error": "invalid_study", "field": e.field, "rule": e.rule, "message": message,
            }),
            ApiError::JobNotFound(_) | ApiError::StudyNotFound(_) | ApiError::NoRoute => {
                json!({"error": "not_found", "message": message})
            }
            ApiError::NoResult { status } => {
                json!({"error": "no_result", "status": status, "message": message})
            }
            ApiError::AlreadyFinished { status } => {
                json!({"error": "already_finished", "status": status, "message": message})
            }
            ApiError::PayloadTooLarge => json!({
                "error": "payload_too_large", "limit_bytes": BODY_LIMIT_BYTES, "message": message,
            }),
            ApiError::BadQuery { field, .. } => {
                json!({"error": "invalid_query", "field": field, "message": message})
            }
            ApiError::BadHeader { field, .. } => {
                json!({"error": "invalid_header", "field": field, "message": message})
            }
            ApiError::BadHost(_) => json!({"error": "invalid_host", "message": message}),
            ApiError::UnsupportedMediaType(_) => {
                json!({"error": "unsupported_media_type", "message": message})
            }
            ApiError::BodyTimeout { .. } => {
                json!({"error": "request_timeout", "message": message})
            }
            ApiError::IdempotencyKeyReused { job_id } => json!({
                "error": "idempotency_key_reused", "field": "Idempotency-Key", "job_id": job_id,
                "message": message,
            }),
            ApiError::QueueFull {
                refusal,
                retry_after_s,
            } => {
                let mut body = json!({
                    "error": "queue_full", "retry_after_s": retry_after_s,
                    "queued": refusal.queued, "max": refusal.max, "asked": refusal.asked,
                    "message": message,
                });
                if let Bound::Owner(owner) = &refusal.bound {
                    body["error"] = json!("owner_queue_full");
                    body["owner"] = json!(owner);
                }
                body
            }
            // The database's own words stay in the log: they describe the
            // schema and the statement, nothing a client can act on.
            ApiError::Store(e) => match e.unavailable_cause() {
                Some(cause) => {
                    tracing::error!(error = %e, "storage unavailable");
                    json!({
                        "error": "storage_unavailable", "cause": cause,
                        "message": format!("the storage is unavailable: {cause}; retry later"),
                    })
                }
                None => {
                    tracing::error!(error = %e, "storage error");
                    json!({"error": "internal", "message": INTERNAL_MESSAGE})
                }
            },
            ApiError::Internal(why) => {
                tracing::error!(error = %why, "internal error");
                json!({"error": "internal", "message": message})
            }
            ApiError::Team(_) => json!({"error": "internal", "message": message}),
        };
        let retry_after = match &self {
            ApiError::QueueFull { retry_after_s, .. } => Some(*retry_after_s),
            ApiError::Store(e) if e.unavailable_cause().is_some() => Some(STORAGE_RETRY_AFTER_S),
            _ => None,
        };
        let mut resp = (self.status_code(), Json(body)).into_response();
        if matches!(self, ApiError::BodyTimeout { .. }) {
            resp.headers_mut()
                .insert(header::CONNECTION, HeaderValue::from_static("close"));
        }
        if let Some(s) = retry_after
            && let Ok(v) = HeaderValue::from_str(&s.to_string())
        {
            resp.headers_mut().insert(header::RETRY_AFTER, v);
        }
        resp
    }
}

/// Request body limit of `POST /v1/jobs/import` (a coupled job's bundle,
/// trajectory at 0.025 s and every iteration, is a few MiB).
pub const IMPORT_LIMIT_BYTES: usize = 64 << 20;

/// Errors of identity, permission, annotations and bundles.
#[derive(Debug, thiserror::Error)]
pub enum TeamError {
    /// 401: no token, or not a live one.
    #[error("{0}")]
    Unauthorized(&'static str),
    /// 403: the role or ownership does not allow it.
    #[error("{0}")]
    Forbidden(String),
    /// 403: a state-changing request from another site (CSRF), or a cookie
    /// request that does not show it is same-origin.
    #[error(
        "cross-site request refused: a request that changes state must come from this server's own pages (Origin, Sec-Fetch-Site)"
    )]
    CrossSite,
    /// 409: the annotations changed since `version` was read.
    #[error("annotation version {sent} is not the current version {current}")]
    VersionConflict {
        sent: u32,
        current: u32,
        annotations: Value,
    },
    /// 409: a token with this name exists.
    #[error("a token named {0:?} exists")]
    TokenExists(String),
    /// 404: no token with this name.
    #[error("no token named {0:?}")]
    TokenNotFound(String),
    /// 413: a bundle over the import limit.
    #[error("bundle larger than {} bytes", IMPORT_LIMIT_BYTES)]
    BundleTooLarge,
    /// 422: a field of the request body is invalid.
    #[error("invalid {field}: {message}")]
    InvalidField { field: String, message: String },
}

impl TeamError {
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> TeamError {
        TeamError::InvalidField {
            field: field.into(),
            message: message.into(),
        }
    }

    pub fn status_code(&self) -> StatusCode {
        match self {
            TeamError::Unauthorized(_) => StatusCode::UNAUTHORIZED,
            TeamError::Forbidden(_) | TeamError::CrossSite => StatusCode::FORBIDDEN,
            TeamError::VersionConflict { .. } | TeamError::TokenExists(_) => StatusCode::CONFLICT,
            TeamError::TokenNotFound(_) => StatusCode::NOT_FOUND,
            TeamError::InvalidField { .. } => StatusCode::UNPROCESSABLE_ENTITY,
            TeamError::BundleTooLarge => StatusCode::PAYLOAD_TOO_LARGE,
        }
    }
}

impl IntoResponse for TeamError {
    fn into_response(self) -> Response {
        let message = self.to_string();
        let body = match &self {
            TeamError::Unauthorized(_) => json!({"error": "unauthorized", "message": message}),
            TeamError::Forbidden(_) => json!({"error": "forbidden", "message": message}),
            TeamError::CrossSite => json!({"error": "cross_site", "message": message}),
            TeamError::VersionConflict {
                current,
                annotations,
                ..
            } => json!({
                "error": "version_conflict", "message": message,
                "version": current, "current": annotations,
            }),
            TeamError::TokenExists(_) => json!({"error": "token_exists", "message": message}),
            TeamError::TokenNotFound(_) => json!({"error": "not_found", "message": message}),
            TeamError::BundleTooLarge => json!({
                "error": "payload_too_large", "message": message,
                "limit_bytes": IMPORT_LIMIT_BYTES,
            }),
            TeamError::InvalidField { field, .. } => {
                json!({"error": "invalid_field", "field": field, "message": message})
            }
        };
        let mut resp = (self.status_code(), Json(body)).into_response();
        if matches!(self, TeamError::Unauthorized(_)) {
            resp.headers_mut().insert(
                header::WWW_AUTHENTICATE,
                HeaderValue::from_static("Bearer realm=\"edlopt\""),
            );
        }
        resp
    }
}
