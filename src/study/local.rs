//! A study run in-process (`edlopt study`): independent grid points on all
//! cores (std threads), chained points and threshold searches in order.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use serde::Serialize;
use serde_json::{Value, json};

use super::threshold::{Attempt, Start, ThresholdOutcome, ThresholdSearch};
use super::{PointRow, StudySpec, Sweep, counts, kept_attempt, needs_retry, point_case, succeeded};
use crate::case::{Case, CaseError, JobCase};
use crate::optimizer::StartPoint;
use crate::result::{SolveResult, SolveStatus};
use crate::status::StudyStatus;

/// The report of a study run in-process (the service's study detail without ids).
#[derive(Debug, Clone, Serialize)]
pub struct StudyReport {
    pub name: String,
    pub kind: &'static str,
    pub status: StudyStatus,
    pub sweep: Sweep,
    pub counts: Value,
    pub points: Vec<PointRow>,
    pub threshold: Option<Value>,
    pub wall_s: f64,
}

/// The `threshold` object of a study (docs/studies.md); `job_of` maps a point
/// index to its job id (the service's) if any.
pub fn threshold_json(o: &ThresholdOutcome, job_of: impl Fn(usize) -> Option<String>) -> Value {
    json!({
        "path": o.path,
        "largest_succeeded": o.largest_succeeded,
        "largest_succeeded_index": o.largest_succeeded_index,
        "largest_succeeded_job_id": o.largest_succeeded_index.and_then(&job_of),
        "first_failed": o.first_failed,
        "finished": o.finished,
        "reached_max": o.reached_max,
    })
}

/// Runs one solve; the optimiser's in production, stubs in tests.
pub trait Solver: Sync {
    fn solve(&self, case: &Case, start: Option<&StartPoint>) -> SolveResult;
}

impl<F: Fn(&Case, Option<&StartPoint>) -> SolveResult + Sync> Solver for F {
    fn solve(&self, case: &Case, start: Option<&StartPoint>) -> SolveResult {
        self(case, start)
    }
}

fn timed(solver: &dyn Solver, case: &Case, start: Option<&SolveResult>) -> (SolveResult, f64) {
    let start = start.map(StartPoint::from_result);
    let t = Instant::now();
    let r = solver.solve(case, start.as_ref());
    (r, t.elapsed().as_secs_f64())
}

/// Run `spec`: `threads` workers for independent points; `on_point` sees
/// every finished point (from any thread) with the result its row reports
/// (none for a point that could not be run).
pub fn run(
    spec: &StudySpec,
    threads: usize,
    solver: &dyn Solver,
    on_point: &(dyn Fn(&PointRow, Option<&SolveResult>) + Sync),
) -> StudyReport {
    let t0 = Instant::now();
    if !spec.chained() && matches!(spec.sweep, Sweep::Grid { .. }) {
        crate::optimizer::share_cores_among(threads);
    }
    let (points, threshold) = match &spec.sweep {
        Sweep::Grid { .. } if !spec.chained() => {
            (run_parallel(spec, threads, solver, on_point), None)
        }
        Sweep::Grid { .. } => (run_chain(spec, solver, on_point), None),
        Sweep::Threshold(_) => {
            let (rows, o) = run_threshold(spec, solver, on_point);
            (rows, Some(threshold_json(&o, |_| None)))
        }
    };
    StudyReport {
        name: spec.name.clone(),
        kind: spec.kind().as_str(),
        status: StudyStatus::Finished,
        sweep: spec.sweep.clone(),
        counts: counts(&points),
        points,
        threshold,
        wall_s: t0.elapsed().as_secs_f64(),
    }
}

/// A point's planar case (an `entry_3dof` study runs in [`super::local_entry`]).
fn planar_case(spec: &StudySpec, values: &[(String, f64)]) -> Result<Case, CaseError> {
    match point_case(spec, values)? {
        JobCase::Planar(c) => Ok(c),
        JobCase::Entry3dof(_) => Err(CaseError::new(
            "base_case.problem",
            "an entry_3dof study runs in study::local_entry",
        )),
    }
}

fn failed_row(index: usize, values: &[(String, f64)], msg: &str) -> PointRow {
    let row = PointRow::failed(index as u32, values);
    tracing::error!(index, "point not run: {msg}");
    row
}

fn run_parallel(
    spec: &StudySpec,
    threads: usize,
    solver: &dyn Solver,
    on_point: &(dyn Fn(&PointRow, Option<&SolveResult>) + Sync),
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
                    let (row, r) = match planar_case(spec, &p.values) {
                        Ok(c) => {
                            let (r, wall) = timed(solver, &c, None);
                            let row = PointRow::from_result(i as u32, &p.values, &r, wall, None);
                            (row, Some(r))
                        }
                        Err(e) => (failed_row(i, &p.values, &e.to_string()), None),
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
    solver: &dyn Solver,
    on_point: &(dyn Fn(&PointRow, Option<&SolveResult>) + Sync),
) -> Vec<PointRow> {
    // The last success (converged or stalled) and the last converged point.
    let mut prev: Option<SolveResult> = None;
    let mut converged: Option<SolveResult> = None;
    let mut rows = Vec::new();
    for p in spec.grid_points() {
        let (row, result) = match planar_case(spec, &p.values) {
            Ok(c) => {
                let index = p.index as u32;
                let attempt = |start: Option<&SolveResult>| {
                    let (r, wall) = timed(solver, &c, start);
                    let row = PointRow::from_result(index, &p.values, &r, wall, None);
                    (r, row)
                };
                let (mut r, mut row) = attempt(prev.as_ref());
                let mut wall_s = row.wall_s.unwrap_or(0.0);
                if prev.is_some() && needs_retry(row.status) {
                    let mut kept = Start::Warm;
                    // From the guess, then (if the predecessor had not
                    // converged) from the nearest converged point.
                    let neighbour = converged.as_ref().filter(|_| {
                        prev.as_ref()
                            .is_some_and(|p| p.status != SolveStatus::Converged)
                    });
                    for (start, from) in [(Start::Guess, None), (Start::Warm, neighbour)] {
                        if (start == Start::Warm && from.is_none()) || !needs_retry(row.status) {
                            continue;
                        }
                        let (r2, retry) = attempt(from);
                        wall_s += retry.wall_s.unwrap_or(0.0);
                        let better =
                            kept_attempt((row.status, row.mass_kg), (retry.status, retry.mass_kg));
                        if better == Start::Guess {
                            (r, row, kept) = (r2, retry, start);
                        }
                    }
                    row.start = Some(kept);
                }
                // The point's cost is every attempt's.
                row.wall_s = Some(wall_s);
                (row, Some(r))
            }
            Err(e) => (failed_row(p.index, &p.values, &e.to_string()), None),
        };
        on_point(&row, result.as_ref());
        if let Some(r) = result
            .as_ref()
            .filter(|r| r.status == SolveStatus::Converged)
        {
            converged = Some(r.clone());
        }
        prev = result.filter(|r| succeeded(r.status));
        rows.push(row);
    }
    rows
}

fn run_threshold(
    spec: &StudySpec,
    solver: &dyn Solver,
    on_point: &(dyn Fn(&PointRow, Option<&SolveResult>) + Sync),
) -> (Vec<PointRow>, ThresholdOutcome) {
    let Sweep::Threshold(t) = &spec.sweep else {
        unreachable!("run_threshold on a grid")
    };
    let mut results: Vec<Option<SolveResult>> = Vec::new();
    let mut rows: Vec<PointRow> = Vec::new();
    let outcome = ThresholdSearch::new(t.clone()).run(|a: &Attempt| {
        let values = vec![(t.path.clone(), a.value)];
        let index = rows.len();
        let from = a.from.and_then(|i| results.get(i)).and_then(Option::as_ref);
        let (row, result) = match planar_case(spec, &values) {
            Ok(c) => {
                let start = if a.start == Start::Warm { from } else { None };
                let (r, wall) = timed(solver, &c, start);
                let row = PointRow::from_result(index as u32, &values, &r, wall, None);
                (row, Some(r))
            }
            Err(e) => (failed_row(index, &values, &e.to_string()), None),
        };
        let row = PointRow {
            start: Some(a.start),
            ..row
        };
        on_point(&row, result.as_ref());
        let kept = result.filter(|r| succeeded(r.status));
        let status = row.status;
        let ok = kept.is_some();
        results.push(kept);
        rows.push(row);
        (ok, status)
    });
    (rows, outcome)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::result::SolveStatus;
    use crate::status::JobStatus;

    fn fake() -> impl Fn(&Case, Option<&StartPoint>) -> SolveResult + Sync {
        let base: SolveResult = {
            let c = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
            crate::optimizer::first_guess(&c).expect("first guess flies")
        };
        move |c: &Case, start: Option<&StartPoint>| {
            let mut r = base.clone();
            r.mass_kg.total = 1000.0 + c.wind.scale * 100.0;
            // Succeeds up to 0.3 from a warm start, 0.1 from the guess.
            let limit = if start.is_some() { 0.3 } else { 0.1 };
            r.status = if c.wind.scale <= limit + 1e-12 {
                SolveStatus::Converged
            } else {
                SolveStatus::Infeasible
            };
            r
        }
    }

    fn spec(sweep: Value) -> StudySpec {
        let base: Value =
            serde_json::from_str(include_str!("../../examples/glide_baseline.json")).unwrap();
        StudySpec::from_value(&json!({"name": "s", "base_case": base, "sweep": sweep})).unwrap()
    }

    #[test]
    fn grid_points_all_run_in_order_on_several_threads() {
        let s = spec(json!({"kind": "grid", "parameters": [
            {"path": "wind.scale", "values": [0.0, 0.05, 0.1, 0.2, 0.25]}]}));
        let seen = AtomicUsize::new(0);
        let rep = run(&s, 3, &fake(), &|_, _| {
            seen.fetch_add(1, Ordering::SeqCst);
        });
        assert_eq!(seen.load(Ordering::SeqCst), 5);
        let idx: Vec<u32> = rep.points.iter().map(|p| p.index).collect();
        assert_eq!(idx, [0, 1, 2, 3, 4]);
        assert_eq!(rep.counts, json!({"converged": 3, "infeasible": 2}));
    }

    #[test]
    fn a_chain_warm_starts_after_successes() {
        let s = spec(
            json!({"kind": "grid", "warm_start": "chain", "parameters": [
            {"path": "wind.scale", "values": [0.0, 0.2, 0.3, 0.5, 0.2]}]}),
        );
        let rep = run(&s, 1, &fake(), &|_, _| {});
        let st: Vec<&str> = rep.points.iter().map(|p| p.status.as_str()).collect();
        // 0.2 and 0.3 only succeed warm; after the 0.5 failure, 0.2 starts from the guess.
        assert_eq!(
            st,
            [
                "converged",
                "converged",
                "converged",
                "infeasible",
                "infeasible"
            ]
        );
    }

    #[test]
    fn a_chained_point_short_of_converged_is_retried_from_the_guess() {
        let base: SolveResult = {
            let c = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
            crate::optimizer::first_guess(&c).expect("first guess flies")
        };
        let calls = AtomicUsize::new(0);
        // From a warm start 0.2 stalls 5 kg heavy; from the guess it converges.
        let solver = |c: &Case, start: Option<&StartPoint>| {
            calls.fetch_add(1, Ordering::SeqCst);
            let mut r = base.clone();
            r.mass_kg.total = 1000.0 + c.wind.scale * 100.0;
            r.status = SolveStatus::Converged;
            if start.is_some() && c.wind.scale > 0.1 {
                r.mass_kg.total += 5.0;
                r.status = SolveStatus::Stalled;
            }
            r
        };
        let s = spec(
            json!({"kind": "grid", "warm_start": "chain", "parameters": [
            {"path": "wind.scale", "values": [0.0, 0.05, 0.2]}]}),
        );
        let rep = run(&s, 1, &solver, &|_, _| {});
        // The first point starts from the guess and the second converges warm:
        // neither is retried.
        assert_eq!(calls.load(Ordering::SeqCst), 4);
        assert_eq!(rep.points[0].start, None);
        assert_eq!(rep.points[1].start, None);
        let p = &rep.points[2];
        assert_eq!(p.status, JobStatus::Converged);
        assert_eq!(p.start, Some(Start::Guess));
        assert!((p.mass_kg.unwrap() - 1020.0).abs() < 1e-9);
    }

    #[test]
    fn a_chained_point_stalled_warm_and_from_the_guess_is_retried_from_the_nearest_converged() {
        let base: SolveResult = {
            let c = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
            crate::optimizer::first_guess(&c).expect("first guess flies")
        };
        let starts = Mutex::new(Vec::new());
        // Each answer's cone angle names its point (10 deg + 100 x scale):
        // every start stalls but 0.3 from the converged 0.0.
        let solver = |c: &Case, start: Option<&StartPoint>| {
            let from =
                start.map(|s| ((s.cone_half_angle_deg - 10.0) / 100.0 * 10.0).round() / 10.0);
            starts.lock().unwrap().push((c.wind.scale, from));
            let mut r = base.clone();
            r.design.cone_half_angle_deg = 10.0 + 100.0 * c.wind.scale;
            r.mass_kg.total = 1000.0 + c.wind.scale * 100.0;
            let from_first = from == Some(0.0);
            r.status = if c.wind.scale == 0.0 || (c.wind.scale == 0.3 && from_first) {
                SolveStatus::Converged
            } else {
                SolveStatus::Stalled
            };
            r
        };
        let s = spec(
            json!({"kind": "grid", "warm_start": "chain", "parameters": [
            {"path": "wind.scale", "values": [0.0, 0.2, 0.3]}]}),
        );
        let rep = run(&s, 1, &solver, &|_, _| {});
        assert_eq!(
            *starts.lock().unwrap(),
            [
                (0.0, None),
                // 0.2 stalls warm (from the converged 0.0) and from the guess.
                (0.2, Some(0.0)),
                (0.2, None),
                // 0.3: warm from the stalled 0.2, the guess, then the nearest
                // converged point, 0.0, from which it converges.
                (0.3, Some(0.2)),
                (0.3, None),
                (0.3, Some(0.0)),
            ]
        );
        let p = &rep.points[2];
        assert_eq!(p.status, JobStatus::Converged);
        assert_eq!(p.start, Some(Start::Warm));
        assert_eq!(rep.points[1].status, JobStatus::Stalled);
    }

    #[test]
    fn a_threshold_runs_the_continuation() {
        let s = spec(json!({"kind": "threshold", "path": "wind.scale",
            "start": 0.0, "step": 0.1, "min_step": 0.05, "max": 1.0}));
        let rep = run(&s, 1, &fake(), &|_, _| {});
        let t = rep.threshold.unwrap();
        assert_eq!(t["largest_succeeded"], json!(0.3));
        assert_eq!(t["first_failed"]["value"], json!(0.35));
        assert_eq!(rep.points[0].start, Some(Start::Guess));
        assert_eq!(rep.points.last().unwrap().start, Some(Start::Guess));
    }
}
