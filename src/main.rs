//! The `edlopt` command line: `serve`, `solve`, `simulate`.

use anyhow::Result;
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "edlopt", version, about = "Integrated design/control/trajectory optimisation of a Mars entry vehicle")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the HTTP job service.
    Serve(edlopt::api::ServeArgs),
}

fn main() -> Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Serve(args) => edlopt::api::serve_blocking(args),
    }
}
