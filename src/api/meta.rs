//! The service's own routes: health and the OpenAPI description.

use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::IntoResponse;
use axum::routing::get;
use serde_json::json;

use super::{ApiError, AppState, OPENAPI_YAML};
use crate::web::Route;

/// Health and the spec: public, they serve nothing stored.
pub fn routes() -> Vec<Route> {
    vec![
        Route::public("/healthz", get(healthz)),
        Route::public("/openapi.yaml", get(openapi)),
    ]
}

/// `/healthz`: 200 while the database answers and accepts writes; 503
/// `storage_unavailable` with the cause while writes fail (a recent write's
/// outcome, else a one-row probe write).
async fn healthz(State(state): State<AppState>) -> Result<axum::response::Response, ApiError> {
    state.store.ping().await?;
    if let Err(e) = state.store.check_writable().await {
        if let Some(cause) = e.unavailable_cause() {
            let body = json!({
                "status": "storage_unavailable",
                "error": "storage_unavailable",
                "cause": cause,
                "message": format!("writes fail: {cause}"),
            });
            return Ok((StatusCode::SERVICE_UNAVAILABLE, axum::Json(body)).into_response());
        }
        return Err(e.into());
    }
    Ok(axum::Json(json!({"status": "ok"})).into_response())
}

async fn openapi() -> impl IntoResponse {
    (
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/yaml"),
        )],
        OPENAPI_YAML,
    )
}

pub async fn fallback() -> ApiError {
    ApiError::NoRoute
}
