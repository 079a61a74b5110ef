//! The JSON API under `/v1` (with health, the spec and the dashboard's
//! sign-in): one module per resource, each listing its routes. See
//! `openapi.yaml` for the contract and `docs/service.md` for usage.

pub mod annotate;
pub mod annotations;
pub mod auth;
pub mod body_timeout;
pub mod csrf;
pub mod error;
pub mod extract;
pub mod http;
pub mod jobs;
pub mod meta;
pub mod sse;
pub mod studies;
pub mod tokens;

pub use error::ApiError;

use crate::web::{AppState, Route};

/// The OpenAPI description served at `/openapi.yaml`.
pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

/// Every route of the API, resource by resource.
pub fn routes() -> Vec<Route> {
    let mut all = jobs::routes();
    all.extend(tokens::routes());
    all.extend(auth::routes());
    all.extend(studies::routes());
    all.extend(meta::routes());
    all
}
