//! The browser dashboard (issue 6). It serves `/` and `/dashboard/...`; the
//! service merges this router.

use axum::Router;

use crate::api::AppState;

pub mod plots;

/// The dashboard's routes, merged into the service's router.
pub fn router() -> Router<AppState> {
    Router::new()
}
