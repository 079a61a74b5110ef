//! The application: the API's and the dashboard's routes in one router
//! behind the service's layers, and the node commands (`serve`, `worker`,
//! `token`, `gc`) that run it.

pub mod cli;
pub mod runtime;
pub mod serve;
pub mod worker;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderValue, header};
use axum::middleware::from_fn_with_state;
use tower_http::set_header::SetResponseHeaderLayer;
use tower_http::trace::{DefaultMakeSpan, DefaultOnResponse, TraceLayer};
use tracing::Level;

use crate::api::{auth, body_timeout, csrf, error, http, meta};
use crate::web::{Access, AppState, Route};

pub use serve::{ServeArgs, serve, serve_blocking};
pub use worker::{WorkerArgs, worker_blocking};

/// Every route: the API's and the dashboard's.
pub fn routes() -> Vec<Route> {
    let mut all = crate::api::routes();
    all.extend(crate::dashboard::routes());
    all
}

/// The router of [`routes`], the identity check on the routes that need one.
pub fn router(state: &AppState) -> Router<AppState> {
    let mut public = Router::new();
    let mut private = Router::new();
    for r in routes() {
        match r.access {
            Access::Public => public = public.route(r.path, r.methods),
            Access::Identity => private = private.route(r.path, r.methods),
        }
    }
    public.merge(private.route_layer(from_fn_with_state(state.clone(), auth::authenticate)))
}

/// The full application: every route of [`routes`], with state and
/// layers (the first listed runs innermost).
pub fn app(state: AppState) -> Router {
    router(&state)
        .fallback(meta::fallback)
        .layer(DefaultBodyLimit::max(error::BODY_LIMIT_BYTES))
        .layer(axum::middleware::from_fn(csrf::refuse_cross_site))
        .layer(from_fn_with_state(
            state.clone(),
            body_timeout::limit_body_time,
        ))
        .layer(from_fn_with_state(state.clone(), http::check_head))
        // Outside the Host check, so its 400 carries it too.
        .layer(SetResponseHeaderLayer::overriding(
            header::X_CONTENT_TYPE_OPTIONS,
            HeaderValue::from_static("nosniff"),
        ))
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(DefaultMakeSpan::new().level(Level::INFO))
                .on_response(DefaultOnResponse::new().level(Level::DEBUG)),
        )
        .with_state(state)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_appears_once() {
        let mut paths: Vec<&str> = routes().iter().map(|r| r.path).collect();
        let n = paths.len();
        paths.sort_unstable();
        paths.dedup();
        assert_eq!(
            paths.len(),
            n,
            "a path with two entries (and maybe two accesses)"
        );
    }

    #[test]
    fn data_routes_need_identity() {
        let access = |p: &str| {
            routes()
                .into_iter()
                .find(|r| r.path == p)
                .map(|r| r.access)
                .unwrap_or_else(|| panic!("no route {p}"))
        };
        for p in [
            "/v1/jobs",
            "/v1/jobs/{id}",
            "/dashboard/events",
            "/dashboard/plots/{id}/{figure}",
            "/dashboard/compare/{figure}",
            "/dashboard/studies/{id}/{figure}",
        ] {
            assert_eq!(access(p), Access::Identity, "{p}");
        }
        for p in [
            "/healthz",
            "/openapi.yaml",
            "/dashboard/assets/{file}",
            "/signin",
        ] {
            assert_eq!(access(p), Access::Public, "{p}");
        }
    }
}
