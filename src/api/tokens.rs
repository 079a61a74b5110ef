//! `/v1/tokens`: token management over HTTP (admins only).

use axum::Json;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::{Value, json};

use super::AppState;
use super::error::{ApiError, TeamError};
use super::extract::parse_body;
use crate::team::{self, Identity, Role};
use crate::web::Route;
use axum::routing::{delete, post};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NewToken {
    name: String,
    role: Role,
}

/// `/v1/tokens`: creating, listing and revoking tokens (admins).
pub fn routes() -> Vec<Route> {
    vec![
        Route::identity("/v1/tokens", post(create).get(list)),
        Route::identity("/v1/tokens/{name}", delete(revoke)),
    ]
}

/// `POST /v1/tokens` `{"name","role"}` -> 201 `{"name","role","token"}`.
pub async fn create(
    State(state): State<AppState>,
    id: Identity,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ApiError> {
    id.require(Role::Admin)?;
    let body = body.map_err(|e| TeamError::invalid("(body)", e.body_text()))?;
    let req: NewToken = parse_body(&body)?;
    team::check_token_name(&req.name).map_err(|m| TeamError::invalid("name", m))?;
    let Some(token) = state.store.create_token(&req.name, req.role).await? else {
        return Err(TeamError::TokenExists(req.name).into());
    };
    tracing::info!(token = %req.name, role = %req.role, by = %id.name, "token created");
    Ok((
        StatusCode::CREATED,
        Json(json!({"name": req.name, "role": req.role, "token": token})),
    )
        .into_response())
}

/// `GET /v1/tokens`: names, roles, created, last used; never the tokens.
pub async fn list(State(state): State<AppState>, id: Identity) -> Result<Json<Value>, ApiError> {
    id.require(Role::Admin)?;
    let tokens = state.store.list_tokens().await?;
    Ok(Json(json!({ "tokens": tokens })))
}

/// `DELETE /v1/tokens/{name}`: revoke at once (and end its dashboard sessions).
pub async fn revoke(
    State(state): State<AppState>,
    id: Identity,
    Path(name): Path<String>,
) -> Result<StatusCode, ApiError> {
    id.require(Role::Admin)?;
    if !state.store.revoke_token(&name).await? {
        return Err(TeamError::TokenNotFound(name).into());
    }
    tracing::info!(token = %name, by = %id.name, "token revoked");
    Ok(StatusCode::NO_CONTENT)
}
