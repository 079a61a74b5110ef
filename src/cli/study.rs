//! `edlopt study STUDY.json [-o OUT] [--format table|csv|json] [--results-dir DIR]`:
//! a study run in-process (independent points on all cores), with a progress
//! bar on a terminal; prints the results table and, on request, writes each
//! point's whole result.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result};
use clap::ValueEnum;

use edlopt::case::Case;
use edlopt::case::entry_3dof::Entry3dofCase;
use edlopt::entry_3dof::report::EntryResult;
use edlopt::optimizer::{Interrupt, NoObserver, StartPoint, solve};
use edlopt::result::SolveResult;
use edlopt::study::{self, PointRow, StudySpec, local, local_entry};

/// A point's whole result of either problem, as the JSON `--results-dir` writes.
trait ErasedResult: Sync {
    fn to_json(&self) -> serde_json::Result<String>;
}

impl ErasedResult for SolveResult {
    fn to_json(&self) -> serde_json::Result<String> {
        serde_json::to_string(self)
    }
}

impl ErasedResult for EntryResult {
    fn to_json(&self) -> serde_json::Result<String> {
        serde_json::to_string(self)
    }
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum StudyFormat {
    /// A fixed-width text table.
    Table,
    /// The results table as CSV.
    Csv,
    /// The whole report as JSON.
    Json,
}

#[derive(Debug, clap::Args)]
pub struct StudyArgs {
    /// The study (docs/studies.md: name, base_case, sweep).
    pub study: PathBuf,
    /// Also write the report here: JSON, or CSV with `--format csv`.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// What to print on stdout.
    #[arg(long, value_enum, default_value = "table")]
    pub format: StudyFormat,
    /// Worker threads for independent points [default: number of cores].
    #[arg(long)]
    pub threads: Option<usize>,
    /// Also write each point's whole result (the `edlopt solve` JSON, its
    /// trajectory included) as `point-<index>.json` in this directory.
    #[arg(long)]
    pub results_dir: Option<PathBuf>,
}

fn solve_point(case: &Case, start: Option<&StartPoint>) -> SolveResult {
    solve(
        case,
        start,
        &mut NoObserver,
        Interrupt::new(&AtomicBool::new(false)),
    )
}

pub fn run(args: StudyArgs) -> Result<()> {
    let text = std::fs::read_to_string(&args.study)
        .with_context(|| format!("reading {}", args.study.display()))?;
    let spec = StudySpec::from_json(&text)
        .map_err(|e| anyhow::anyhow!("invalid study {}: {e}", args.study.display()))?;
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let total = match &spec.sweep {
        study::Sweep::Grid { .. } => spec.grid_points().len() as u64,
        study::Sweep::Threshold(_) => 0,
    };
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = if total > 0 {
            indicatif::ProgressBar::new(total)
        } else {
            indicatif::ProgressBar::new_spinner()
        };
        let template = if total > 0 {
            "{spinner} {elapsed} [{bar:30}] {pos}/{len} {msg}"
        } else {
            "{spinner} {elapsed} {pos} points {msg}"
        };
        b.set_style(
            indicatif::ProgressStyle::with_template(template)
                .expect("static template")
                .progress_chars("=> "),
        );
        b.enable_steady_tick(std::time::Duration::from_millis(200));
        b
    });
    if let Some(d) = &args.results_dir {
        std::fs::create_dir_all(d).with_context(|| format!("creating {}", d.display()))?;
    }
    let on_point = |row: &PointRow, result: Option<&dyn ErasedResult>| {
        if let (Some(d), Some(r)) = (&args.results_dir, result) {
            let path = d.join(format!("point-{}.json", row.index));
            let written = r
                .to_json()
                .map_err(anyhow::Error::from)
                .and_then(|text| std::fs::write(&path, text).map_err(anyhow::Error::from));
            if let Err(e) = written {
                eprintln!("writing {}: {e}", path.display());
            }
        }
        let line = match row.objective_value {
            Some(v) => format!(
                "point {} {}: {} objective {v:.4}",
                row.index, row.values, row.status
            ),
            None => format!(
                "point {} {}: {} mass {}",
                row.index,
                row.values,
                row.status,
                row.mass_kg.map_or("—".into(), |m| format!("{m:.2} kg"))
            ),
        };
        match &bar {
            Some(b) => {
                b.inc(1);
                b.set_message(line);
            }
            None => eprintln!("{line}"),
        }
    };
    let report = if spec.base_case.entry_3dof().is_some() {
        let solve = |c: &Entry3dofCase| c.solve(|_| true);
        local_entry::run(&spec, threads, &solve, &|row, r| {
            on_point(row, r.map(|r| r as &dyn ErasedResult))
        })
    } else {
        local::run(&spec, threads, &solve_point, &|row, r| {
            on_point(row, r.map(|r| r as &dyn ErasedResult))
        })
    };
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let paths = spec.paths();
    if let Some(t) = &report.threshold {
        eprintln!(
            "threshold of {}: largest succeeded {}, first failed {}",
            t["path"], t["largest_succeeded"], t["first_failed"]
        );
    }
    eprintln!(
        "{} points in {:.1} s: {}",
        report.points.len(),
        report.wall_s,
        report.counts
    );
    let csv = study::results_csv(&paths, &report.points);
    let json = serde_json::to_string_pretty(&report)?;
    match args.format {
        StudyFormat::Table => print!("{}", study::results_table(&paths, &report.points)),
        StudyFormat::Csv => print!("{csv}"),
        StudyFormat::Json => println!("{json}"),
    }
    if let Some(p) = args.output {
        let body = match args.format {
            StudyFormat::Csv => csv,
            _ => json,
        };
        std::fs::write(&p, body).with_context(|| format!("writing {}", p.display()))?;
    }
    Ok(())
}
