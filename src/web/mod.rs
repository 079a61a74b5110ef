//! What the HTTP side shares: the handlers' state ([`AppState`],
//! [`ServiceConfig`]), the route table's rows ([`Route`], [`Access`]), the
//! `Host` policy and the authentication mode. `api` and `dashboard` build
//! their routes on it; `service` assembles them into the application.

pub mod auth;
pub mod hosts;
pub mod routes;

use std::sync::Arc;
use std::time::Duration;

use tokio_util::sync::CancellationToken;

pub use auth::{Auth, AuthMode};
pub use hosts::HostPolicy;
pub use routes::{Access, Route};

use crate::jobs::JobQueue;
use crate::jobs::studies::Studies;
use crate::store::{QueueLimits, Store};

/// Settings handlers need.
#[derive(Debug, Clone)]
pub struct ServiceConfig {
    /// SSE keep-alive interval.
    pub keepalive: Duration,
    /// SSE progress coalescing period (at most one progress event per period).
    pub sse_coalesce: Duration,
    pub workers: usize,
    /// What the queue admits (`--max-queued-jobs`, `--max-queued-per-owner`).
    pub limits: QueueLimits,
    /// `Host` values served.
    pub hosts: HostPolicy,
    /// Time to receive a request's body, from the end of its headers.
    pub body_timeout: Duration,
    /// Peers whose `X-Forwarded-Proto` is believed.
    pub trusted_proxies: Vec<std::net::IpAddr>,
    /// How long an `Idempotency-Key` names the job it created.
    pub idempotency_key_lifetime: Duration,
}

/// Shared state of every handler (the dashboard's too).
#[derive(Clone)]
pub struct AppState {
    pub store: Store,
    pub queue: JobQueue,
    /// Cancelled on shutdown: SSE streams end on it.
    pub shutdown: CancellationToken,
    pub config: Arc<ServiceConfig>,
    /// How requests are identified.
    pub auth: Arc<Auth>,
    /// The studies coordinator.
    pub studies: Studies,
}
