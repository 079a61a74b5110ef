//! Identity of requests (issue 13): the authentication middleware, the
//! [`Identity`] extractor, the team errors and the dashboard's sign-in.
//!
//! A request to an `Identity` route (`api::routes`: `/v1/…` and the
//! dashboard's data routes) must carry `Authorization: Bearer TOKEN` or the
//! dashboard's session cookie. Both are
//! looked up by their SHA-256 on every request: nothing is cached, so a
//! revoked token stops working at once. `last_used_at` is written at most
//! once per [`TOUCH_PERIOD`] per token, off the request path.
//!
//! Every state-changing request passes `api::csrf` first; one with the
//! session cookie must moreover show it is same-origin: its `Origin` (or,
//! failing that, `Sec-Fetch-Site`) must name this server.

use std::collections::HashMap;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use axum::Json;
use axum::extract::{FromRequestParts, Request, State};
use axum::http::request::Parts;
use axum::http::{HeaderMap, HeaderValue, Method, StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::{Value, json};

use super::AppState;
use super::csrf::{is_safe, same_origin};
use super::error::ApiError;
use super::http::Transport;
use crate::store::Store;
use crate::team::{Identity, Role};

/// The dashboard's session cookie.
pub const SESSION_COOKIE: &str = "edlopt_session";
/// How long a dashboard sign-in lasts.
pub const SESSION_LIFETIME: Duration = Duration::from_secs(7 * 86_400);
/// `last_used_at` is written at most this often per token.
pub const TOUCH_PERIOD: Duration = Duration::from_secs(60);

/// `edlopt serve --auth on|off`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum AuthMode {
    /// Every `/v1` request needs a token.
    On,
    /// One person on their own machine: no identity, every owner is `local`.
    Off,
}

/// Authentication state shared by the handlers.
pub struct Auth {
    pub mode: AuthMode,
    /// When each token's `last_used_at` was last written.
    touched: Mutex<HashMap<String, Instant>>,
}

impl Auth {
    pub fn new(mode: AuthMode) -> Auth {
        Auth {
            mode,
            touched: Mutex::new(HashMap::new()),
        }
    }

    /// Record a use of `name`, writing it at most once per [`TOUCH_PERIOD`].
    fn touch(&self, store: &Store, name: &str) {
        let now = Instant::now();
        {
            let mut t = self.touched.lock().unwrap_or_else(|p| p.into_inner());
            if t.get(name)
                .is_some_and(|at| now.duration_since(*at) < TOUCH_PERIOD)
            {
                return;
            }
            t.insert(name.to_string(), now);
        }
        let store = store.clone();
        let name = name.to_string();
        tokio::spawn(async move {
            if let Err(e) = store.touch_token(&name, &crate::store::now_rfc3339()).await {
                tracing::warn!(error = %e, token = %name, "cannot record token use");
            }
        });
    }
}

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
    #[error("bundle larger than {} bytes", super::annotations::IMPORT_LIMIT_BYTES)]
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
                "limit_bytes": super::annotations::IMPORT_LIMIT_BYTES,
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

impl Identity {
    /// 403 unless this identity has at least `role`.
    pub fn require(&self, role: Role) -> Result<(), TeamError> {
        if self.role >= role {
            Ok(())
        } else {
            Err(TeamError::Forbidden(format!(
                "this needs the {role} role; token {:?} is {}",
                self.name, self.role
            )))
        }
    }

    /// 403 unless this identity may change a resource owned by `owner`.
    pub fn require_modify(&self, owner: &str, what: &str) -> Result<(), TeamError> {
        if self.may_modify(owner) {
            Ok(())
        } else if self.role < Role::Editor {
            self.require(Role::Editor)
        } else {
            Err(TeamError::Forbidden(format!(
                "{what} is owned by {owner:?}: only its owner or an admin may change it"
            )))
        }
    }
}

/// The identity the middleware attached to the request.
impl<S: Send + Sync> FromRequestParts<S> for Identity {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, Self::Rejection> {
        parts
            .extensions
            .get::<Identity>()
            .cloned()
            .ok_or(ApiError::Team(TeamError::Unauthorized(
                "a bearer token is required",
            )))
    }
}

fn bearer(headers: &HeaderMap) -> Option<Result<&str, ()>> {
    let v = headers.get(header::AUTHORIZATION)?;
    let s = v.to_str().map_err(|_| ());
    Some(s.and_then(|s| {
        let (scheme, token) = s.trim().split_once(' ').ok_or(())?;
        if scheme.eq_ignore_ascii_case("bearer") && !token.trim().is_empty() {
            Ok(token.trim())
        } else {
            Err(())
        }
    }))
}

/// The value of a cookie in the request.
pub fn cookie<'a>(headers: &'a HeaderMap, name: &str) -> Option<&'a str> {
    headers
        .get_all(header::COOKIE)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(';'))
        .filter_map(|kv| kv.trim().split_once('='))
        .find(|(k, _)| *k == name)
        .map(|(_, v)| v.trim())
}

/// The middleware of every [`super::Access::Identity`] route: attach an
/// [`Identity`] or answer 401 / 403.
pub async fn authenticate(State(state): State<AppState>, mut req: Request, next: Next) -> Response {
    if state.auth.mode == AuthMode::Off {
        req.extensions_mut().insert(Identity::local());
        return next.run(req).await;
    }
    match identify(&state, req.headers(), req.method()).await {
        Ok(id) => {
            state.auth.touch(&state.store, &id.name);
            req.extensions_mut().insert(id);
            next.run(req).await
        }
        Err(e) => e.into_response(),
    }
}

async fn identify(
    state: &AppState,
    headers: &HeaderMap,
    method: &Method,
) -> Result<Identity, ApiError> {
    match bearer(headers) {
        Some(Ok(token)) => {
            return state.store.identify_token(token).await?.ok_or(
                TeamError::Unauthorized("the token is not valid (unknown or revoked)").into(),
            );
        }
        Some(Err(())) => {
            return Err(
                TeamError::Unauthorized("the Authorization header must be `Bearer TOKEN`").into(),
            );
        }
        None => {}
    }
    if let Some(secret) = cookie(headers, SESSION_COOKIE) {
        let Some(id) = state.store.identify_session(secret).await? else {
            return Err(TeamError::Unauthorized("the session has ended: sign in again").into());
        };
        if !is_safe(method) && !same_origin(headers) {
            return Err(TeamError::CrossSite.into());
        }
        return Ok(id);
    }
    Err(TeamError::Unauthorized("a bearer token is required (Authorization: Bearer TOKEN)").into())
}

#[derive(Debug, Deserialize)]
pub struct SignIn {
    token: String,
}

/// The session cookie; `Secure` when the browser reached us over TLS (a
/// trusted proxy said so), so that it is never sent in clear text.
fn session_cookie(value: &str, max_age: u64, transport: Transport) -> HeaderValue {
    let secure = if transport.over_tls { "; Secure" } else { "" };
    HeaderValue::from_str(&format!(
        "{SESSION_COOKIE}={value}; HttpOnly; SameSite=Strict; Path=/; Max-Age={max_age}{secure}"
    ))
    .unwrap_or_else(|_| HeaderValue::from_static("edlopt_session=; Max-Age=0; Path=/"))
}

/// `POST /dashboard/session` `{"token"}`: sign in, set the session cookie.
pub async fn sign_in(
    State(state): State<AppState>,
    transport: Transport,
    headers: HeaderMap,
    body: Result<Json<SignIn>, axum::extract::rejection::JsonRejection>,
) -> Result<Response, ApiError> {
    if !same_origin(&headers) {
        return Err(TeamError::CrossSite.into());
    }
    let Json(body) = body.map_err(|e| TeamError::invalid("token", e.body_text()))?;
    if state.auth.mode == AuthMode::Off {
        return Ok(Json(
            json!({"name": crate::team::LOCAL_OWNER, "role": Role::Admin, "auth": "off"}),
        )
        .into_response());
    }
    let Some(id) = state.store.identify_token(body.token.trim()).await? else {
        return Err(TeamError::Unauthorized("the token is not valid (unknown or revoked)").into());
    };
    let secret = state
        .store
        .create_session(&id.name, SESSION_LIFETIME)
        .await?;
    state.auth.touch(&state.store, &id.name);
    let mut resp = Json(json!({"name": id.name, "role": id.role, "auth": "on"})).into_response();
    resp.headers_mut().insert(
        header::SET_COOKIE,
        session_cookie(&secret, SESSION_LIFETIME.as_secs(), transport),
    );
    Ok(resp)
}

/// `DELETE /dashboard/session`: sign out (ends the session, clears the cookie).
pub async fn sign_out(
    State(state): State<AppState>,
    transport: Transport,
    headers: HeaderMap,
) -> Result<Response, ApiError> {
    if !same_origin(&headers) {
        return Err(TeamError::CrossSite.into());
    }
    if let Some(secret) = cookie(&headers, SESSION_COOKIE) {
        state.store.delete_session(secret).await?;
    }
    let mut resp = StatusCode::NO_CONTENT.into_response();
    resp.headers_mut()
        .insert(header::SET_COOKIE, session_cookie("", 0, transport));
    Ok(resp)
}

/// `GET /v1/whoami`: the caller's identity.
pub async fn whoami(State(state): State<AppState>, id: Identity) -> Json<Value> {
    let auth = match state.auth.mode {
        AuthMode::On => "on",
        AuthMode::Off => "off",
    };
    Json(json!({"name": id.name, "role": id.role, "auth": auth}))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bearer_and_cookies_parse() {
        let mut h = HeaderMap::new();
        assert!(bearer(&h).is_none());
        h.insert(
            header::AUTHORIZATION,
            HeaderValue::from_static("Bearer edl_x"),
        );
        assert_eq!(bearer(&h), Some(Ok("edl_x")));
        h.insert(header::AUTHORIZATION, HeaderValue::from_static("Basic abc"));
        assert_eq!(bearer(&h), Some(Err(())));
        h.insert(
            header::COOKIE,
            HeaderValue::from_static("a=1; edlopt_session=s3cret; b=2"),
        );
        assert_eq!(cookie(&h, SESSION_COOKIE), Some("s3cret"));
    }

    #[test]
    fn the_cookie_is_secure_over_tls_only() {
        let plain = session_cookie("s", 60, Transport { over_tls: false });
        let tls = session_cookie("s", 60, Transport { over_tls: true });
        assert!(!plain.to_str().unwrap().contains("Secure"));
        assert!(tls.to_str().unwrap().ends_with("; Secure"));
    }
}
