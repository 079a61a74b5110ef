//! `edlopt solve` on an `entry_3dof` case (docs/entry_3dof.md §5): the
//! solve with a progress line on a terminal, a summary on stderr, the
//! result JSON on stdout or in a file.

use std::io::IsTerminal;
use std::path::Path;

use anyhow::{Context, Result};
use edlopt::case::entry_3dof::Entry3dofCase;

/// Solve the case in `text` (read from `path`).
pub fn solve(path: &Path, text: &str, output: Option<&Path>) -> Result<()> {
    let case = Entry3dofCase::from_json(text)
        .map_err(|e| anyhow::anyhow!("invalid case {}: {e}", path.display()))?;
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new_spinner();
        b.set_style(
            indicatif::ProgressStyle::with_template("{spinner} {elapsed} {msg}")
                .expect("static template"),
        );
        b
    });
    let started = std::time::Instant::now();
    let result = case
        .solve(|p| {
            if let Some(b) = &bar {
                b.set_message(format!(
                    "iter {:>4} round {} objective {:.6}  miss {:.2e}  bound excess {:.2e}",
                    p.iteration, p.round, p.sqp.f, p.sqp.max_violation, p.bound_excess
                ));
                b.tick();
            }
            true
        })
        .map_err(|e| anyhow::anyhow!("invalid case {}: {e}", path.display()))?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let fmt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.6}"));
    eprintln!(
        "{}: {} after {} iterations ({} rounds) in {:.2} s; {} {} {}, final time {} s, re-flight at half the step {}",
        result.status.as_str(),
        result.stop_reason,
        result.iterations,
        result.rounds,
        started.elapsed().as_secs_f64(),
        result.objective,
        fmt(result.objective_value),
        result.objective_unit,
        fmt(result.final_time_s),
        if result.reflight.meets_constraints {
            "meets the constraints"
        } else {
            "misses a constraint"
        },
    );
    let json = serde_json::to_string_pretty(&result)?;
    match output {
        Some(p) => std::fs::write(p, json).with_context(|| format!("writing {}", p.display()))?,
        None => println!("{json}"),
    }
    Ok(())
}
