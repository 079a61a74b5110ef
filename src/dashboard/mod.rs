//! Dashboard (placeholder: the dashboard branch replaces this file).
//! It serves `/` and `/dashboard/...`; the service merges this router.

use axum::Router;

use crate::api::AppState;

/// The dashboard's routes, merged into the service's router.
pub fn router() -> Router<AppState> {
    Router::new()
}
