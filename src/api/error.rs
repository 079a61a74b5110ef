//! The one error type of the HTTP API: each variant maps to a status code and
//! a JSON body `{"error": <code>, "message": .., ...}`.

use axum::Json;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde_json::json;

use crate::case::CaseError;
use crate::store::StoreError;

/// Request body limit of `POST /v1/jobs`.
pub const BODY_LIMIT_BYTES: usize = 1 << 20;

#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// 422: the case was refused (parse or validation), naming field and rule.
    #[error("invalid case: {0}")]
    InvalidCase(#[from] CaseError),
    /// 422: a study was refused (STUDIES.md), naming the field and the rule.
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
    NoResult { status: String },
    /// 409: cancel of a finished job.
    #[error("job already finished (status {status})")]
    AlreadyFinished { status: String },
    /// 413: request body over [`BODY_LIMIT_BYTES`].
    #[error("request body larger than {BODY_LIMIT_BYTES} bytes")]
    PayloadTooLarge,
    /// 400: a query parameter that cannot be used.
    #[error("invalid query parameter {field}: {message}")]
    BadQuery { field: String, message: String },
    /// 500: the database failed.
    #[error("storage: {0}")]
    Store(#[from] StoreError),
}

impl ApiError {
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
            ApiError::BadQuery { .. } => StatusCode::BAD_REQUEST,
            ApiError::Store(_) => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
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
            ApiError::Store(e) => {
                tracing::error!(error = %e, "storage error");
                json!({"error": "internal", "message": message})
            }
        };
        (self.status_code(), Json(body)).into_response()
    }
}
