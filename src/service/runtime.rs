//! A node process's runtime (`serve` and `worker` alike): the service's
//! logs, a multi-threaded tokio runtime, and a token cancelled on
//! SIGINT/SIGTERM.

use anyhow::{Context, Result};
use tokio_util::sync::CancellationToken;
use tracing::{info, warn};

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
