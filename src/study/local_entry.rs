//! An `entry_3dof` study run in-process (`edlopt study`): independent grid
//! points on all cores (std threads), a chain in order, each chained point
//! starting from its predecessor's control history and solved once more
//! from the case's own guess when it does not converge (docs/studies.md
//! "3-DOF studies"). Threshold studies take planar cases only.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use super::local::StudyReport;
use super::{
    GridPoint, PointRow, Start, StudySpec, Sweep, counts, entry, kept_attempt, needs_retry,
    point_case, score, succeeded,
};
use crate::case::CaseError;
use crate::case::entry_3dof::Entry3dofCase;
use crate::entry_3dof::report::EntryResult;
use crate::status::StudyStatus;

/// Runs one 3-DOF solve; the optimiser's in production, stubs in tests.
pub trait EntrySolver: Sync {
    fn solve(&self, case: &Entry3dofCase) -> Result<EntryResult, CaseError>;
}

impl<F: Fn(&Entry3dofCase) -> Result<EntryResult, CaseError> + Sync> EntrySolver for F {
    fn solve(&self, case: &Entry3dofCase) -> Result<EntryResult, CaseError> {
        self(case)
    }
}

/// What a point's callback sees: its row and the result the row reports.
pub type OnEntryPoint<'a> = &'a (dyn Fn(&PointRow, Option<&EntryResult>) + Sync);

/// The point's case, or why it has none.
fn entry_case(spec: &StudySpec, p: &GridPoint) -> Result<Entry3dofCase, String> {
    let case = point_case(spec, &p.values).map_err(|e| e.to_string())?;
    case.entry_3dof()
        .cloned()
        .ok_or_else(|| "the study's base case is not an entry_3dof case".to_string())
}

/// One attempt: its result and row, or the row of a point that could not run.
fn attempt(
    solver: &dyn EntrySolver,
    case: &Entry3dofCase,
    p: &GridPoint,
) -> (Option<EntryResult>, PointRow) {
    let t = Instant::now();
    match solver.solve(case) {
        Ok(r) => {
            let row = PointRow::from_entry_result(
                p.index as u32,
                &p.values,
                &r,
                t.elapsed().as_secs_f64(),
                None,
            );
            (Some(r), row)
        }
        Err(e) => (None, failed_row(p, &e.to_string())),
    }
}

fn failed_row(p: &GridPoint, msg: &str) -> PointRow {
    tracing::error!(index = p.index, "point not run: {msg}");
    PointRow::failed(p.index as u32, &p.values)
}

/// Run a grid study over an `entry_3dof` base case; `threads` workers for
/// independent points. A threshold spec (refused at validation) runs no point.
pub fn run(
    spec: &StudySpec,
    threads: usize,
    solver: &dyn EntrySolver,
    on_point: OnEntryPoint<'_>,
) -> StudyReport {
    let t0 = Instant::now();
    let points = match &spec.sweep {
        Sweep::Grid { .. } if spec.chained() => run_chain(spec, solver, on_point),
        Sweep::Grid { .. } => run_parallel(spec, threads, solver, on_point),
        Sweep::Threshold(_) => Vec::new(),
    };
    StudyReport {
        name: spec.name.clone(),
        kind: spec.kind().as_str(),
        status: StudyStatus::Finished,
        sweep: spec.sweep.clone(),
        counts: counts(&points),
        points,
        threshold: None,
        wall_s: t0.elapsed().as_secs_f64(),
    }
}

fn run_parallel(
    spec: &StudySpec,
    threads: usize,
    solver: &dyn EntrySolver,
    on_point: OnEntryPoint<'_>,
) -> Vec<PointRow> {
    let pts = spec.grid_points();
    let next = AtomicUsize::new(0);
    let rows: Mutex<Vec<Option<PointRow>>> = Mutex::new(vec![None; pts.len()]);
    std::thread::scope(|s| {
        for _ in 0..threads.clamp(1, pts.len().max(1)) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    let Some(p) = pts.get(i) else { break };
                    let (r, row) = match entry_case(spec, p) {
                        Ok(c) => attempt(solver, &c, p),
                        Err(e) => (None, failed_row(p, &e)),
                    };
                    on_point(&row, r.as_ref());
                    if let Ok(mut g) = rows.lock() {
                        g[i] = Some(row);
                    }
                }
            });
        }
    });
    rows.into_inner()
        .unwrap_or_default()
        .into_iter()
        .flatten()
        .collect()
}

fn run_chain(
    spec: &StudySpec,
    solver: &dyn EntrySolver,
    on_point: OnEntryPoint<'_>,
) -> Vec<PointRow> {
    // The last success (converged or stalled): where the next point starts.
    let mut prev: Option<EntryResult> = None;
    let mut rows = Vec::new();
    for p in spec.grid_points() {
        let case = match entry_case(spec, &p) {
            Ok(c) => c,
            Err(e) => {
                let row = failed_row(&p, &e);
                on_point(&row, None);
                rows.push(row);
                continue;
            }
        };
        let warm = prev.as_ref().and_then(|r| entry::chained_case(&case, r));
        let (mut result, mut row) = attempt(solver, warm.as_ref().unwrap_or(&case), &p);
        if warm.is_some() && needs_retry(row.status) {
            let (retry_result, retry) = attempt(solver, &case, &p);
            let wall_s = row.wall_s.unwrap_or(0.0) + retry.wall_s.unwrap_or(0.0);
            let kept = kept_attempt(
                (row.status, score(spec, &row)),
                (retry.status, score(spec, &retry)),
            );
            if kept == Start::Guess {
                (result, row) = (retry_result, retry);
            }
            row.start = Some(kept);
            // The point's cost is both attempts'.
            row.wall_s = Some(wall_s);
        }
        on_point(&row, result.as_ref());
        prev = result.filter(|r| succeeded(r.status));
        rows.push(row);
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::entry_3dof::GuessSpec;
    use crate::result::SolveStatus;
    use serde_json::{Value, json};

    fn spec(sweep: Value) -> StudySpec {
        let base: Value =
            serde_json::from_str(include_str!("../../examples/shuttle_max_crossrange.json"))
                .unwrap();
        StudySpec::from_value(&json!({"name": "s", "base_case": base, "sweep": sweep})).unwrap()
    }

    /// A real first-iteration result, its status and objective set by the
    /// case: the objective is the final flight-path target; a point whose
    /// bank guess is a history from another point's grid (a warm start)
    /// at -4.5 deg or above stalls, from its own guess it converges.
    fn solver() -> impl Fn(&Entry3dofCase) -> Result<EntryResult, CaseError> + Sync {
        let mut one =
            Entry3dofCase::from_json(include_str!("../../examples/shuttle_max_crossrange.json"))
                .unwrap();
        one.solver.max_iterations = Some(1);
        let base = one.solve(|_| true).unwrap();
        move |c: &Entry3dofCase| {
            let mut r = base.clone();
            let target = c.terminal.flight_path_deg.unwrap().value;
            r.objective_value = Some(40.0 + target);
            let warm = matches!(&c.controls.bank.guess_deg, Some(GuessSpec::History(h)) if h.len() == r.control_grid.bank_deg.len());
            r.status = if warm && target >= -4.5 {
                SolveStatus::Stalled
            } else {
                SolveStatus::Converged
            };
            Ok(r)
        }
    }

    #[test]
    fn independent_points_all_run_and_report_their_objective() {
        let s = spec(json!({"kind": "grid", "parameters": [
            {"path": "terminal.flight_path_deg.value", "values": [-5.0, -4.0, -3.0]}]}));
        let seen = AtomicUsize::new(0);
        let rep = run(&s, 2, &solver(), &|_, r| {
            assert!(r.is_some());
            seen.fetch_add(1, Ordering::SeqCst);
        });
        assert_eq!(seen.load(Ordering::SeqCst), 3);
        let objectives: Vec<Option<f64>> = rep.points.iter().map(|p| p.objective_value).collect();
        assert_eq!(objectives, [Some(35.0), Some(36.0), Some(37.0)]);
        assert!(
            rep.points
                .iter()
                .all(|p| p.mass_kg.is_none() && p.design.is_none())
        );
        assert_eq!(rep.counts, json!({"converged": 3}));
    }

    #[test]
    fn a_chained_point_short_of_converged_is_retried_from_its_own_guess() {
        let s = spec(
            json!({"kind": "grid", "warm_start": "chain", "parameters": [
            {"path": "terminal.flight_path_deg.value", "values": [-5.0, -4.8, -4.0]}]}),
        );
        let rep = run(&s, 1, &solver(), &|_, _| {});
        // -5 from its guess; -4.8 converges warm; -4 stalls warm and
        // converges from its own guess, which its row reports.
        let st: Vec<&str> = rep.points.iter().map(|p| p.status.as_str()).collect();
        assert_eq!(st, ["converged", "converged", "converged"]);
        assert_eq!(rep.points[0].start, None);
        assert_eq!(rep.points[1].start, None);
        assert_eq!(rep.points[2].start, Some(Start::Guess));
    }
}
