//! The `edlopt` command line: `serve`, `worker`, `solve`, `simulate`, `study`, `token`, `gc`.

mod cli;

use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand, ValueEnum};

use edlopt::case::Case;
use edlopt::optimizer::{Interrupt, StartPoint, solve};
use edlopt::result::{ProgressEvent, SolveResult};

#[derive(Parser)]
#[command(
    name = "edlopt",
    version,
    about = "Integrated design/control/trajectory optimisation of a Mars entry vehicle"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Summary,
    Csv,
    Json,
}

#[derive(Subcommand)]
enum Command {
    /// Run the HTTP job service.
    Serve(edlopt::service::ServeArgs),
    /// Run workers only (no HTTP): a compute node on a shared PostgreSQL database.
    Worker(edlopt::service::WorkerArgs),
    /// Manage API tokens (create prints the token once).
    #[command(subcommand)]
    Token(edlopt::service::cli::TokenCommand),
    /// Purge deleted (and, for retention, old finished) jobs.
    Gc(edlopt::service::cli::GcArgs),
    /// Optimise a case; the result JSON goes to stdout (or -o).
    Solve {
        case: PathBuf,
        /// Write the result JSON here instead of stdout.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Write the iteration history as CSV.
        #[arg(long)]
        history: Option<PathBuf>,
        /// Start from the design and angle-of-attack history of an earlier result JSON.
        #[arg(long)]
        warm_start: Option<PathBuf>,
    },
    /// Run a study (a grid sweep or a threshold search) in-process; prints the results table.
    Study(cli::study::StudyArgs),
    /// Simulate a case's first guess (no optimisation).
    Simulate {
        case: PathBuf,
        #[arg(long, value_enum, default_value = "summary")]
        format: Format,
    },
}

fn read_case(path: &PathBuf) -> Result<Case> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    Case::from_json(&text).map_err(|e| anyhow::anyhow!("invalid case {}: {e}", path.display()))
}

fn main() -> Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Serve(args) => edlopt::service::serve_blocking(args),
        Command::Worker(args) => edlopt::service::worker_blocking(args),
        Command::Token(cmd) => edlopt::service::cli::token(cmd),
        Command::Gc(args) => edlopt::service::cli::gc(args),
        Command::Study(args) => cli::study::run(args),
        Command::Solve {
            case,
            output,
            history,
            warm_start,
        } => {
            // Quiet by default; `RUST_LOG=edlopt::optimizer=debug` logs each step.
            edlopt::service::runtime::init_tracing("warn");
            let text = std::fs::read_to_string(&case)
                .with_context(|| format!("reading {}", case.display()))?;
            if edlopt::case::is_entry_3dof(&text) {
                return cli::entry_3dof::solve(&case, &text, output.as_deref());
            }
            let case = Case::from_json(&text)
                .map_err(|e| anyhow::anyhow!("invalid case {}: {e}", case.display()))?;
            let start = match warm_start {
                Some(p) => {
                    let text = std::fs::read_to_string(&p)
                        .with_context(|| format!("reading {}", p.display()))?;
                    let r: SolveResult = serde_json::from_str(&text)
                        .with_context(|| format!("{} is not a result JSON", p.display()))?;
                    Some(StartPoint::from_result(&r))
                }
                None => None,
            };
            let tty = std::io::stderr().is_terminal();
            let bar = tty.then(|| {
                let b = indicatif::ProgressBar::new_spinner();
                b.set_style(
                    indicatif::ProgressStyle::with_template("{spinner} {elapsed} {msg}")
                        .expect("static template"),
                );
                b
            });
            let mut events: Vec<ProgressEvent> = Vec::new();
            let mut observe = |e: &ProgressEvent| {
                if let Some(b) = &bar {
                    b.set_message(format!(
                        "iter {:>4} {} [{}] cost {:.4} kg  |psi| {:.3e}  Gamma {:.3e}  delta_c {:.3} deg",
                        e.iteration, e.stage, e.phase, e.cost, e.psi_norm, e.gamma, e.design.cone_half_angle_deg
                    ));
                    b.tick();
                }
                events.push(e.clone());
            };
            let result = solve(
                &case,
                start.as_ref(),
                &mut observe,
                Interrupt::new(&AtomicBool::new(false)),
            );
            if let Some(b) = bar {
                b.finish_and_clear();
            }
            eprintln!(
                "{}: {} after {} iterations; mass {:.3} kg, delta_c {:.3} deg, max Q {:.1} Pa",
                result.status.as_str(),
                result.stop_reason,
                result.iterations,
                result.mass_kg.total,
                result.design.cone_half_angle_deg,
                result.max_q_pa
            );
            if let Some(path) = history {
                std::fs::write(&path, ProgressEvent::csv(&events))
                    .with_context(|| format!("writing {}", path.display()))?;
            }
            let json = serde_json::to_string_pretty(&result)?;
            match output {
                Some(p) => {
                    std::fs::write(&p, json).with_context(|| format!("writing {}", p.display()))?
                }
                None => println!("{json}"),
            }
            Ok(())
        }
        Command::Simulate { case, format } => {
            let case = read_case(&case)?;
            let r = match edlopt::optimizer::first_guess(&case) {
                Ok(r) => r,
                Err(e) => bail!("the first guess leaves the model: {e}"),
            };
            match format {
                Format::Summary => {
                    let v = &r.constraint_violation;
                    println!("case:            {}", case.name);
                    println!("problem:         {}", case.problem.as_str());
                    println!("step:            {} s", r.solver.step_s);
                    println!("flight time:     {:.2} s", r.flight_time_s);
                    println!(
                        "mass:            {:.2} kg (aeroshell {:.2} kg)",
                        r.mass_kg.total, r.mass_kg.aeroshell
                    );
                    println!("max Q:           {:.1} Pa", r.max_q_pa);
                    println!("penalty:         {:.4} kg", r.penalty);
                    println!(
                        "psi (entry miss): x {:.1} m, y {:.1} m, vx {:.3} m/s",
                        v.x_m, v.y_m, v.vx_mps
                    );
                }
                Format::Csv => print!("{}", r.trajectory.to_csv()),
                Format::Json => println!("{}", serde_json::to_string_pretty(&r)?),
            }
            Ok(())
        }
    }
}
