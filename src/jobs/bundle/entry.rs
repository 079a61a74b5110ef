//! The checks of an `entry_3dof` bundle: its case re-validated
//! ([`Entry3dofCase::from_json`]), its result read as an [`EntryResult`]
//! and held to its case (the problem, the objective, the iteration limit,
//! the control grid's interval, columns of one length), its iteration rows
//! numbered as stored. The result is not re-flown (docs/service.md).

use serde_json::value::RawValue;

use super::BundleError;
use crate::case::entry_3dof::{self, Entry3dofCase};
use crate::entry_3dof::report::EntryResult;
use crate::result::ProgressEvent;

/// The case and result of an `entry_3dof` bundle, checked.
pub fn check(
    case: &RawValue,
    result: &RawValue,
    iterations: &[ProgressEvent],
) -> Result<(Entry3dofCase, EntryResult), BundleError> {
    let case = Entry3dofCase::from_json(case.get())
        .map_err(|e| BundleError::new(format!("case.{}", e.field), e.rule))?;
    let result: EntryResult = super::parse_result(result)?;
    check_result(&case, &result)?;
    check_iterations(&case, &result, iterations)?;
    Ok((case, result))
}

fn check_result(case: &Entry3dofCase, r: &EntryResult) -> Result<(), BundleError> {
    if r.problem != entry_3dof::PROBLEM {
        return Err(BundleError::new(
            "result.problem",
            format!(
                "{:?} is not the case's problem",
                super::fields::excerpt(&r.problem)
            ),
        ));
    }
    let objective = serde_json::to_value(case.objective)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default();
    if r.objective != objective {
        return Err(BundleError::new(
            "result.objective",
            format!("is not the case's objective {objective:?}"),
        ));
    }
    let limit = case.settings().max_iterations;
    if r.iterations > limit {
        return Err(BundleError::new(
            "result.iterations",
            format!(
                "{} is past the case's solver.max_iterations ({limit})",
                r.iterations
            ),
        ));
    }
    let g = &r.control_grid;
    if g.node_interval_s != case.controls.node_interval_s {
        return Err(BundleError::new(
            "result.control_grid.node_interval_s",
            "is not the case's controls.node_interval_s",
        ));
    }
    if g.alpha_deg.len() != g.bank_deg.len() {
        return Err(BundleError::new(
            "result.control_grid.bank_deg",
            "has not as many nodes as alpha_deg",
        ));
    }
    let t = &r.trajectory;
    let n = t.t_s.len();
    for (name, col) in [
        ("altitude_m", &t.altitude_m),
        ("longitude_deg", &t.longitude_deg),
        ("latitude_deg", &t.latitude_deg),
        ("speed_mps", &t.speed_mps),
        ("flight_path_deg", &t.flight_path_deg),
        ("heading_deg", &t.heading_deg),
        ("alpha_deg", &t.alpha_deg),
        ("bank_deg", &t.bank_deg),
        ("q_pa", &t.q_pa),
        ("load_g", &t.load_g),
    ] {
        if col.len() != n {
            return Err(BundleError::new(
                format!("result.trajectory.{name}"),
                format!("has {} values where t_s has {n}", col.len()),
            ));
        }
    }
    Ok(())
}

/// One row per iteration, numbered strictly increasing, no more than the
/// result's iterations.
fn check_iterations(
    case: &Entry3dofCase,
    r: &EntryResult,
    iterations: &[ProgressEvent],
) -> Result<(), BundleError> {
    let limit = case.settings().max_iterations.max(r.iterations) as usize;
    if iterations.len() > limit {
        return Err(BundleError::new(
            "iterations",
            format!("{} rows for at most {limit} iterations", iterations.len()),
        ));
    }
    for (k, pair) in iterations.windows(2).enumerate() {
        if pair[1].iteration <= pair[0].iteration {
            return Err(BundleError::new(
                format!("iterations[{}].iteration", k + 1),
                format!(
                    "{} does not follow {}: iterations are numbered strictly increasing",
                    pair[1].iteration, pair[0].iteration
                ),
            ));
        }
    }
    Ok(())
}
