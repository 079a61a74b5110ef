//! The HTTP job service (`edlopt serve`): axum router, shared state, start-up
//! and graceful shutdown. See `openapi.yaml` for the contract and
//! `docs/service.md` for usage.

pub mod annotations;
pub mod auth;
pub mod body_timeout;
pub mod csrf;
pub mod error;
pub mod http;
pub mod jobs;
pub mod routes;
pub mod sse;
pub mod studies;
pub mod tokens;

use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, Result};
use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::IntoResponse;
use axum::routing::{delete, get, post};
use serde_json::json;
use tokio_util::sync::CancellationToken;
use tower_http::set_header::SetResponseHeaderLayer;
use tower_http::trace::{DefaultMakeSpan, DefaultOnResponse, TraceLayer};
use tracing::{Level, info, warn};

pub use error::ApiError;

use crate::jobs::{JobQueue, LeaseConfig, WorkerPool, node};
use crate::store::{DatabaseUrl, QueueLimits, Store};
pub use http::HostPolicy;
pub use routes::{Access, Route, routes};

/// The OpenAPI description served at `/openapi.yaml`.
pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

/// `edlopt serve` options.
#[derive(Debug, Clone, clap::Args)]
pub struct ServeArgs {
    /// Address to bind (port 0 picks a free port; the bound address is printed).
    #[arg(long, env = "EDLOPT_BIND", default_value = "127.0.0.1:8080")]
    pub bind: String,
    /// The database: a SQLite file (a path or `sqlite:PATH`; created if
    /// needed, one server per file) or `postgres://USER@HOST:PORT/DB` (many
    /// nodes, docs/scale.md). Migrated at start.
    #[arg(long, env = "EDLOPT_DATABASE", default_value = "./edlopt.db")]
    pub database: DatabaseUrl,
    /// Connections this node opens to PostgreSQL (unused with SQLite).
    #[arg(long, env = "EDLOPT_DB_POOL_SIZE", default_value_t = crate::store::DEFAULT_PG_POOL_SIZE)]
    pub db_pool_size: u32,
    /// Worker threads solving jobs [default: number of cores].
    #[arg(long, env = "EDLOPT_WORKERS")]
    pub workers: Option<usize>,
    /// Seconds between SSE keep-alive comments.
    #[arg(long, env = "EDLOPT_SSE_KEEPALIVE_SECS", default_value_t = 15)]
    pub sse_keepalive_secs: u64,
    /// Wall-clock limit of one run of a job (s): the job then ends with its
    /// best iterate. A job re-run after a restart gets the full limit again.
    #[arg(long, env = "EDLOPT_MAX_JOB_SECONDS", default_value_t = 3600)]
    pub max_job_seconds: u64,
    /// Most jobs waiting in the queue, study points included; a submission
    /// beyond answers 429.
    #[arg(long, env = "EDLOPT_MAX_QUEUED_JOBS", default_value_t = 1000,
          value_parser = clap::value_parser!(u64).range(1..))]
    pub max_queued_jobs: u64,
    /// Most jobs one owner (token) may have waiting, study points included;
    /// a submission beyond answers 429 [default: no per-owner bound].
    #[arg(long, env = "EDLOPT_MAX_QUEUED_PER_OWNER",
          value_parser = clap::value_parser!(u64).range(1..))]
    pub max_queued_per_owner: Option<u64>,
    /// Another `Host` this server answers for (`name` or `name:port`;
    /// repeatable), e.g. behind a reverse proxy. The bind address (and, for a
    /// loopback bind, localhost / 127.0.0.1 / [::1]) with its port always is.
    #[arg(
        long = "allowed-host",
        env = "EDLOPT_ALLOWED_HOSTS",
        value_delimiter = ','
    )]
    pub allowed_hosts: Vec<String>,
    /// Seconds a client has to send a request's headers, from the connection's
    /// opening or from the end of the previous response (so also the
    /// keep-alive idle timeout).
    #[arg(long, env = "EDLOPT_HEADER_READ_TIMEOUT_SECS", default_value_t = 30)]
    pub header_read_timeout_secs: u64,
    /// Seconds a client has to send a request's whole body, from the end of
    /// its headers; a body still incomplete then answers 408 and the
    /// connection is closed (slow or stalled uploads).
    #[arg(
        long = "body-timeout-s",
        env = "EDLOPT_BODY_TIMEOUT_S",
        default_value_t = 30
    )]
    pub body_timeout_s: u64,
    /// A reverse proxy whose `X-Forwarded-Proto` is believed (an IP address;
    /// repeatable): a request from it marked `https` gets a `Secure` session
    /// cookie. The header is ignored from any other peer.
    #[arg(
        long = "trusted-proxy",
        env = "EDLOPT_TRUSTED_PROXIES",
        value_delimiter = ','
    )]
    pub trusted_proxies: Vec<std::net::IpAddr>,
    /// `on`: every /v1 request needs a bearer token (see `edlopt token`).
    /// `off`: one person on their own machine, every job owned by `local`.
    #[arg(long, env = "EDLOPT_AUTH", value_enum, default_value = "on")]
    pub auth: auth::AuthMode,
    #[command(flatten)]
    pub lease: LeaseArgs,
}

/// How a node claims and keeps jobs (docs/scale.md); `serve` and `worker`.
#[derive(Debug, Clone, clap::Args)]
pub struct LeaseArgs {
    /// This node's id in `lease_owner` [default: HOST-PID-RANDOM].
    #[arg(long, env = "EDLOPT_NODE_ID")]
    pub node_id: Option<String>,
    /// Seconds a claimed job stays this node's without a renewal; after
    /// that (the node died) any node re-queues it.
    #[arg(long = "lease-s", env = "EDLOPT_LEASE_S", default_value_t = crate::jobs::lease::DEFAULT_LEASE_S)]
    pub lease_s: u64,
    /// Seconds between lease renewals (kept at most half the lease).
    #[arg(long = "heartbeat-s", env = "EDLOPT_HEARTBEAT_S", default_value_t = crate::jobs::lease::DEFAULT_HEARTBEAT_S)]
    pub heartbeat_s: u64,
}

impl LeaseArgs {
    pub fn config(&self) -> LeaseConfig {
        LeaseConfig::new(self.node_id.clone(), self.lease_s, self.heartbeat_s)
    }
}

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
}

/// Shared state of every handler (the dashboard's too).
#[derive(Clone)]
pub struct AppState {
    pub store: Store,
    pub queue: JobQueue,
    /// Cancelled on shutdown: SSE streams end on it.
    pub shutdown: CancellationToken,
    pub config: Arc<ServiceConfig>,
    /// Identity of requests (issue 13).
    pub auth: Arc<auth::Auth>,
    /// The studies coordinator (issue 14).
    pub studies: crate::jobs::studies::Studies,
}

/// The service's own routes (without the studies' and the dashboard's).
pub fn api_routes() -> Vec<Route> {
    vec![
        Route::identity("/v1/jobs", post(jobs::submit).get(jobs::list)),
        Route::identity(
            "/v1/jobs/{id}",
            get(jobs::get)
                .patch(annotations::patch_job)
                .delete(annotations::delete_job),
        ),
        Route::identity("/v1/jobs/{id}/result", get(jobs::result)),
        Route::identity("/v1/jobs/{id}/trajectory", get(jobs::trajectory)),
        Route::identity("/v1/jobs/{id}/iterations", get(jobs::iterations)),
        Route::identity("/v1/jobs/{id}/events", get(sse::events)),
        Route::identity("/v1/jobs/{id}/cancel", post(jobs::cancel)),
        Route::identity("/v1/jobs/{id}/history", get(annotations::history)),
        Route::identity("/v1/jobs/{id}/export", get(annotations::export)),
        // Reads its body itself, to its own limit (`IMPORT_LIMIT_BYTES`).
        Route::identity("/v1/jobs/import", post(annotations::import)),
        Route::identity("/v1/tokens", post(tokens::create).get(tokens::list)),
        Route::identity("/v1/tokens/{name}", delete(tokens::revoke)),
        Route::identity("/v1/whoami", get(auth::whoami)),
        // Sign-in checks the token it is given; sign-out ends whatever session it carries.
        Route::public(
            "/dashboard/session",
            post(auth::sign_in).delete(auth::sign_out),
        ),
        Route::public("/healthz", get(healthz)),
        Route::public("/openapi.yaml", get(openapi)),
    ]
}

/// The full application: every route of [`routes::routes`], with state and
/// layers (the first listed runs innermost).
pub fn app(state: AppState) -> Router {
    routes::router(&state)
        .fallback(fallback)
        .layer(DefaultBodyLimit::max(error::BODY_LIMIT_BYTES))
        .layer(axum::middleware::from_fn(csrf::refuse_cross_site))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            body_timeout::limit_body_time,
        ))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            http::check_head,
        ))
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

/// `/healthz`: 200 while the database answers and accepts writes; 503
/// `storage_unavailable` with the cause while writes fail (a recent write's
/// outcome, else a one-row probe write).
async fn healthz(
    axum::extract::State(state): axum::extract::State<AppState>,
) -> Result<axum::response::Response, ApiError> {
    state.store.ping().await?;
    if let Err(e) = state.store.check_writable().await {
        if let Some(cause) = e.unavailable_cause() {
            let body = json!({
                "status": "storage_unavailable",
                "error": "storage_unavailable",
                "cause": cause,
                "message": format!("writes fail: {cause}"),
            });
            return Ok((StatusCode::SERVICE_UNAVAILABLE, axum::Json(body)).into_response());
        }
        return Err(e.into());
    }
    Ok(axum::Json(json!({"status": "ok"})).into_response())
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

/// The service's log filter when `RUST_LOG` is unset.
pub const SERVICE_LOG_FILTER: &str = "info,sqlx=warn";

/// Logs to stderr, filtered by `RUST_LOG` (default `default_filter`).
pub fn init_tracing(default_filter: &str) {
    let _ = tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(default_filter)),
        )
        .with_writer(std::io::stderr)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .try_init();
}

/// A node process (`serve`, `worker`): the service's logs, a runtime, and
/// `run` with a token cancelled on SIGINT/SIGTERM; blocks until it returns.
pub fn run_node<F, Fut>(run: F) -> Result<()>
where
    F: FnOnce(CancellationToken) -> Fut,
    Fut: std::future::Future<Output = Result<()>>,
{
    init_tracing(SERVICE_LOG_FILTER);
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_name("edlopt-rt")
        .build()
        .context("building the tokio runtime")?;
    rt.block_on(async {
        let token = CancellationToken::new();
        tokio::spawn(shutdown_on_signal(token.clone()));
        run(token).await
    })
}

/// Start the service and block until it stops (SIGINT/SIGTERM).
pub fn serve_blocking(args: ServeArgs) -> Result<()> {
    run_node(|token| {
        serve(args, token, |addr| {
            use std::io::Write;
            println!("edlopt listening on http://{addr}");
            let _ = std::io::stdout().flush();
        })
    })
}

/// With auth on and no token yet: create the admin token `admin` and print
/// it, once, on stderr with the dashboard's sign-in URL.
async fn first_admin_token(
    store: &Store,
    addr: std::net::SocketAddr,
    database: &DatabaseUrl,
) -> Result<()> {
    if store.token_count().await? > 0 {
        return Ok(());
    }
    let Some(token) = store
        .create_token("admin", crate::team::Role::Admin)
        .await?
    else {
        return Ok(());
    };
    let host = if addr.ip().is_unspecified() {
        format!("127.0.0.1:{}", addr.port())
    } else {
        addr.to_string()
    };
    eprintln!(
        "\nedlopt: no API token existed, so an admin token named `admin` was created.\n\
         It is shown this once (the database keeps only its SHA-256):\n\n    {token}\n\n\
         Dashboard sign-in: http://{host}/signin#token={token}\n\
         API: curl -H \"Authorization: Bearer {token}\" http://{host}/v1/jobs\n\
         More tokens: {}\n",
        token_tip(database)
    );
    Ok(())
}

/// The `edlopt token create` line the first start prints: with this
/// server's database, so it works as printed from any folder (a SQLite path
/// made absolute; a PostgreSQL URL's password left out, to be filled in).
pub fn token_tip(database: &DatabaseUrl) -> String {
    let db = match database {
        DatabaseUrl::Sqlite(p) => {
            let abs = std::fs::canonicalize(p)
                .or_else(|_| std::path::absolute(p))
                .unwrap_or_else(|_| p.clone());
            shell_quote(&abs.to_string_lossy())
        }
        DatabaseUrl::Postgres(_) => shell_quote(&database.to_string()),
    };
    format!("edlopt token create --name NAME --role viewer|editor|admin --database {db}")
}

/// A word the shell reads back as `s`: bare when it holds only safe
/// characters, else in single quotes.
fn shell_quote(s: &str) -> String {
    let safe = |c: char| c.is_ascii_alphanumeric() || "/._-+:@%=,".contains(c);
    if !s.is_empty() && s.chars().all(safe) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

pub(crate) async fn shutdown_on_signal(token: CancellationToken) {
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
    let file_lock = node::lock_sqlite(&args.database)?;
    let lease = args.lease.config();
    let (store, writer) =
        node::open_and_recover(&args.database, args.db_pool_size, workers, &lease).await?;
    // Bind before any worker starts: a taken port fails fast and cleanly.
    let listener = tokio::net::TcpListener::bind(&args.bind)
        .await
        .with_context(|| format!("binding {}", args.bind))?;
    let addr = listener.local_addr()?;
    if args.auth == auth::AuthMode::On {
        first_admin_token(&store, addr, &args.database).await?;
    } else {
        warn!("authentication is off (--auth off): every request acts as `local`, an admin");
    }
    let queue = JobQueue::new(lease.node.clone());
    let notifications = node::listen(&store, &queue, shutdown.clone());
    let pool = WorkerPool::start(
        workers,
        queue.clone(),
        store.clone(),
        tokio::runtime::Handle::current(),
        Duration::from_secs(args.max_job_seconds.max(1)),
        lease,
    );
    let limits = QueueLimits {
        max_queued_jobs: args.max_queued_jobs,
        max_queued_per_owner: args.max_queued_per_owner,
    };
    let studies = crate::jobs::studies::Studies::new(store.clone(), queue.clone(), limits);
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
            limits,
            hosts: HostPolicy::new(addr, &args.allowed_hosts),
            body_timeout: Duration::from_secs(args.body_timeout_s.max(1)),
            trusted_proxies: args.trusted_proxies.clone(),
        }),
        auth: Arc::new(auth::Auth::new(args.auth)),
    };
    info!(
        %addr,
        max_job_seconds = args.max_job_seconds,
        max_queued_jobs = args.max_queued_jobs,
        max_queued_per_owner = ?args.max_queued_per_owner,
        "listening"
    );
    on_bound(addr);
    http::serve(
        listener,
        app(state),
        shutdown.clone(),
        Duration::from_secs(args.header_read_timeout_secs.max(1)),
        Duration::from_secs(10),
    )
    .await;
    info!("HTTP server stopped; stopping workers");
    let _ = coordinator.await;
    if let Some(l) = notifications {
        let _ = l.await;
    }
    node::stop_workers(pool, writer, &store).await;
    drop(file_lock);
    info!("stopped");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_token_tip_names_the_database_absolute_and_quoted() {
        let dir = tempfile::tempdir().unwrap();
        let db = dir.path().join("a b's.db");
        std::fs::write(&db, b"").unwrap();
        let tip = token_tip(&DatabaseUrl::Sqlite(db.clone()));
        let real = std::fs::canonicalize(&db).unwrap();
        let quoted = format!("'{}'", real.to_string_lossy().replace('\'', r"'\''"));
        assert!(tip.ends_with(&format!("--database {quoted}")), "{tip}");
        let plain = token_tip(&DatabaseUrl::Sqlite("/srv/edlopt.db".into()));
        assert!(plain.ends_with("--database /srv/edlopt.db"), "{plain}");
        let pg = token_tip(&DatabaseUrl::Postgres(
            "postgres://u:secret@db:5432/edl".into(),
        ));
        assert!(!pg.contains("secret"), "{pg}");
        assert!(
            pg.ends_with("--database 'postgres://u:***@db:5432/edl'"),
            "{pg}"
        );
    }
}
