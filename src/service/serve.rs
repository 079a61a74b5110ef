//! `edlopt serve`: the HTTP service with its workers, on one database.

use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, Result};
use tokio_util::sync::CancellationToken;
use tracing::{info, warn};

use super::runtime::run_node;
use crate::api::http;
use crate::jobs::lease::LeaseArgs;
use crate::jobs::studies::Studies;
use crate::jobs::{JobQueue, WorkerPool, node};
use crate::store::{DatabaseUrl, QueueLimits, Store};
use crate::web::{AppState, Auth, AuthMode, HostPolicy, ServiceConfig};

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
    pub auth: AuthMode,
    /// Seconds an `Idempotency-Key` names its job: a retry within this
    /// lifetime answers with the job it created; after it, the key is
    /// released and names a new job.
    #[arg(long = "idempotency-key-lifetime-s", env = "EDLOPT_IDEMPOTENCY_KEY_LIFETIME_S",
          default_value_t = 86_400, value_parser = clap::value_parser!(u64).range(1..))]
    pub idempotency_key_lifetime_s: u64,
    #[command(flatten)]
    pub lease: LeaseArgs,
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
    if args.auth == AuthMode::On {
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
    let studies = Studies::new(store.clone(), queue.clone(), limits);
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
            idempotency_key_lifetime: Duration::from_secs(args.idempotency_key_lifetime_s),
        }),
        auth: Arc::new(Auth::new(args.auth)),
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
        super::app(state),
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
