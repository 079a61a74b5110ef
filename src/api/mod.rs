//! The HTTP job service (`edlopt serve`): axum router, shared state, start-up
//! and graceful shutdown. See `openapi.yaml` for the contract and
//! `docs/service.md` for usage.

pub mod error;
pub mod jobs;
pub mod sse;
pub mod studies;

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, Result};
use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderValue, header};
use axum::response::IntoResponse;
use axum::routing::{get, post};
use serde_json::json;
use tokio_util::sync::CancellationToken;
use tower_http::trace::{DefaultMakeSpan, DefaultOnResponse, TraceLayer};
use tracing::{Level, info, warn};

pub use error::ApiError;

use crate::jobs::{JobQueue, WorkerPool};
use crate::store::Store;

/// The OpenAPI description served at `/openapi.yaml`.
pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

/// `edlopt serve` options.
#[derive(Debug, Clone, clap::Args)]
pub struct ServeArgs {
    /// Address to bind (port 0 picks a free port; the bound address is printed).
    #[arg(long, env = "EDLOPT_BIND", default_value = "127.0.0.1:8080")]
    pub bind: String,
    /// SQLite database file (created and migrated if needed).
    #[arg(long, env = "EDLOPT_DATABASE", default_value = "./edlopt.db")]
    pub database: PathBuf,
    /// Worker threads solving jobs [default: number of cores].
    #[arg(long, env = "EDLOPT_WORKERS")]
    pub workers: Option<usize>,
    /// Seconds between SSE keep-alive comments.
    #[arg(long, env = "EDLOPT_SSE_KEEPALIVE_SECS", default_value_t = 15)]
    pub sse_keepalive_secs: u64,
}

/// Settings handlers need.
#[derive(Debug, Clone)]
pub struct ServiceConfig {
    /// SSE keep-alive interval.
    pub keepalive: Duration,
    /// SSE progress coalescing period (at most one progress event per period).
    pub sse_coalesce: Duration,
    pub workers: usize,
}

/// Shared state of every handler (the dashboard's too).
#[derive(Clone)]
pub struct AppState {
    pub store: Store,
    pub queue: JobQueue,
    /// Cancelled on shutdown: SSE streams end on it.
    pub shutdown: CancellationToken,
    pub config: Arc<ServiceConfig>,
    /// The studies coordinator (issue 14).
    pub studies: crate::jobs::studies::Studies,
}

/// The service's own routes (without the dashboard, without state).
pub fn api_router() -> Router<AppState> {
    Router::new()
        .route("/v1/jobs", post(jobs::submit).get(jobs::list))
        .route("/v1/jobs/{id}", get(jobs::get))
        .route("/v1/jobs/{id}/result", get(jobs::result))
        .route("/v1/jobs/{id}/trajectory", get(jobs::trajectory))
        .route("/v1/jobs/{id}/iterations", get(jobs::iterations))
        .route("/v1/jobs/{id}/events", get(sse::events))
        .route("/v1/jobs/{id}/cancel", post(jobs::cancel))
        .route("/healthz", get(healthz))
        .route("/openapi.yaml", get(openapi))
        .merge(studies::router())
}

/// The full application: API + dashboard, with state and layers.
pub fn app(state: AppState) -> Router {
    api_router()
        .merge(crate::dashboard::router())
        .fallback(fallback)
        .layer(DefaultBodyLimit::max(error::BODY_LIMIT_BYTES))
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(DefaultMakeSpan::new().level(Level::INFO))
                .on_response(DefaultOnResponse::new().level(Level::DEBUG)),
        )
        .with_state(state)
}

async fn healthz(
    axum::extract::State(state): axum::extract::State<AppState>,
) -> Result<axum::Json<serde_json::Value>, ApiError> {
    state.store.ping().await?;
    Ok(axum::Json(json!({"status": "ok"})))
}

async fn openapi() -> impl IntoResponse {
    (
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/yaml"),
        )],
        OPENAPI_YAML,
    )
}

async fn fallback() -> ApiError {
    ApiError::NoRoute
}

/// Start the service and block until it stops (SIGINT/SIGTERM).
pub fn serve_blocking(args: ServeArgs) -> Result<()> {
    let _ = tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,sqlx=warn")),
        )
        .with_writer(std::io::stderr)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .try_init();
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_name("edlopt-rt")
        .build()
        .context("building the tokio runtime")?;
    rt.block_on(async {
        let token = CancellationToken::new();
        tokio::spawn(shutdown_on_signal(token.clone()));
        serve(args, token, |addr| {
            use std::io::Write;
            println!("edlopt listening on http://{addr}");
            let _ = std::io::stdout().flush();
        })
        .await
    })
}

async fn shutdown_on_signal(token: CancellationToken) {
    let ctrl_c = tokio::signal::ctrl_c();
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(e) => {
                warn!(error = %e, "cannot listen for SIGTERM");
                std::future::pending::<()>().await
            }
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => info!("SIGINT: shutting down"),
        _ = term => info!("SIGTERM: shutting down"),
    }
    token.cancel();
}

/// Run the service until `shutdown` is cancelled. `on_bound` gets the bound
/// address once the listener is up.
pub async fn serve(
    args: ServeArgs,
    shutdown: CancellationToken,
    on_bound: impl FnOnce(std::net::SocketAddr),
) -> Result<()> {
    let workers = args
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let (store, writer) = Store::open(&args.database)
        .await
        .with_context(|| format!("opening database {}", args.database.display()))?;
    let (queued, requeued) = store.recover().await.context("recovering the queue")?;
    for id in &requeued {
        info!(job_id = %id, "job was running when the service stopped: re-queued");
    }
    let requeued = requeued.len();
    info!(
        database = %args.database.display(),
        queued = queued.len(),
        requeued,
        workers,
        "database ready"
    );
    // Bind before any worker starts: a taken port fails fast and cleanly.
    let listener = tokio::net::TcpListener::bind(&args.bind)
        .await
        .with_context(|| format!("binding {}", args.bind))?;
    let addr = listener.local_addr()?;
    let queue = JobQueue::new();
    for id in queued {
        queue.push(id);
    }
    let pool = WorkerPool::start(
        workers,
        queue.clone(),
        store.clone(),
        tokio::runtime::Handle::current(),
    );
    let studies = crate::jobs::studies::Studies::new(store.clone(), queue.clone());
    let coordinator = studies.start(shutdown.clone());
    let state = AppState {
        store: store.clone(),
        studies,
        queue,
        shutdown: shutdown.clone(),
        config: Arc::new(ServiceConfig {
            keepalive: Duration::from_secs(args.sse_keepalive_secs.max(1)),
            sse_coalesce: Duration::from_millis(100),
            workers,
        }),
    };
    info!(%addr, "listening");
    on_bound(addr);
    let served = axum::serve(listener, app(state))
        .with_graceful_shutdown(shutdown.clone().cancelled_owned())
        .await;
    info!("HTTP server stopped; stopping workers");
    let _ = coordinator.await;
    let stopped = tokio::task::spawn_blocking(move || pool.shutdown(Duration::from_secs(30)))
        .await
        .unwrap_or(false);
    if !stopped {
        warn!(
            "a worker did not stop in time; its job stays running and is re-queued at the next start"
        );
    }
    writer.close().await;
    store.close().await;
    info!("stopped");
    served.context("serving HTTP")
}
