//! Every route of the server in one table, each with who may call it. The
//! router is built from the table alone: the identity check is a
//! `route_layer` over the [`Access::Identity`] routes, so a route is public
//! only where its module says so, and the tests walk the same table
//! (`routes()`) to show that no other route answers without credentials.

use axum::Router;
use axum::middleware::from_fn_with_state;
use axum::routing::MethodRouter;

use super::{AppState, auth};

/// Who may call a route.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// Anyone: the route serves nothing stored (health, the spec, the
    /// dashboard's page shell and embedded assets, sign-in itself).
    Public,
    /// A bearer token or the dashboard's session cookie (with `--auth off`,
    /// everyone is `local`).
    Identity,
}

/// One path of the router, its handlers and its [`Access`].
pub struct Route {
    pub path: &'static str,
    pub access: Access,
    pub methods: MethodRouter<AppState>,
}

impl Route {
    pub fn public(path: &'static str, methods: MethodRouter<AppState>) -> Route {
        Route {
            path,
            access: Access::Public,
            methods,
        }
    }

    pub fn identity(path: &'static str, methods: MethodRouter<AppState>) -> Route {
        Route {
            path,
            access: Access::Identity,
            methods,
        }
    }
}

/// Every route: the API's, the studies', the dashboard's.
pub fn routes() -> Vec<Route> {
    let mut all = super::api_routes();
    all.extend(super::studies::routes());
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
