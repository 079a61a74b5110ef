//! Identity of requests: the authentication middleware and the dashboard's
//! sign-in (the [`Identity`] extractor is `api::extract`'s).
//!
//! A request to an `Identity` route (`service::routes`: `/v1/…` and the
//! dashboard's data routes) must carry `Authorization: Bearer TOKEN` or the
//! dashboard's session cookie. Both are
//! looked up by their SHA-256 on every request: nothing is cached, so a
//! revoked token stops working at once. `last_used_at` is written at most
//! once per [`TOUCH_PERIOD`] per token, off the request path.
//!
//! Every state-changing request passes `api::csrf` first; one with the
//! session cookie must moreover show it is same-origin: its `Origin` (or,
//! failing that, `Sec-Fetch-Site`) must name this server.

use std::time::Duration;

use axum::Json;
use axum::extract::{Request, State};
use axum::http::{HeaderMap, HeaderValue, Method, StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::{Value, json};

use super::AppState;
use super::csrf::{is_safe, same_origin};
use super::error::ApiError;
use super::error::TeamError;
use super::http::Transport;
use crate::team::{Identity, Role};
use crate::web::AuthMode;
use crate::web::Route;
use axum::routing::{get, post};

/// Who am I, and the dashboard's sign-in and sign-out.
pub fn routes() -> Vec<Route> {
    vec![
        Route::identity("/v1/whoami", get(whoami)),
        // Sign-in checks the token it is given; sign-out ends whatever session it carries.
        Route::public("/dashboard/session", post(sign_in).delete(sign_out)),
    ]
}

/// The dashboard's session cookie.
pub const SESSION_COOKIE: &str = "edlopt_session";
/// How long a dashboard sign-in lasts.
pub const SESSION_LIFETIME: Duration = Duration::from_secs(7 * 86_400);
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

/// The middleware of every [`crate::web::Access::Identity`] route: attach an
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
