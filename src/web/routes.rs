//! The route table's rows: each path with its handlers and who may call it.
//! `api::routes` and `dashboard::routes` list theirs; `service::router`
//! builds the router from the table alone, the identity check a
//! `route_layer` over the [`Access::Identity`] routes, so a route is public
//! only where its module says so, and the tests walk the same table.

use axum::routing::MethodRouter;

use super::AppState;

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
