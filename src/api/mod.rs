//! HTTP API (axum). Owned by the service work (issue 5).

use anyhow::Result;

/// `edlopt serve` options.
#[derive(Debug, Clone, clap::Args)]
pub struct ServeArgs {
    /// Address to bind.
    #[arg(long, env = "EDLOPT_BIND", default_value = "127.0.0.1:8080")]
    pub bind: String,
}

/// Start the service and block until it stops.
pub fn serve_blocking(args: ServeArgs) -> Result<()> {
    let _ = args;
    anyhow::bail!("the service lands with issue 5")
}
