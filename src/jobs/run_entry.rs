//! One run of a claimed `entry_3dof` job on a worker thread: its solve,
//! every iteration stored in the planar iteration row (the mapping is
//! [`progress_event`], docs/service.md "3-DOF entry jobs"), its end stored
//! with the same lease fencing, retries and shutdown hand-back as a planar
//! run ([`super::run`]).

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use tracing::{error, info};

use super::run::{finish_plain, finish_retrying, give_back, panic_message, shutting_down};
use super::{RunFlags, Worker};
use crate::case::entry_3dof::Entry3dofCase;
use crate::entry_3dof::problem::SCALED_TOLERANCE;
use crate::entry_3dof::report::EntryResult;
use crate::entry_3dof::solve::EntryProgress;
use crate::result::{
    DesignOut, EntryIterationOut, ProgressEvent, SolvePhase, SolveStage, SolveStatus,
};
use crate::store::JobStatus;

/// An `entry_3dof` iteration as an iteration row (docs/service.md "3-DOF
/// entry jobs"): `cost` is the SQP's minimised value `f` (the scaled
/// objective with the regulariser and the augmented-Lagrangian terms),
/// `psi_norm` the largest terminal miss in tolerances, `step_scale` the
/// line search's step; phase `cost`, stage `main`; [`EntryIterationOut`]
/// the rest. The planar-only fields (mass, penalty, gamma, design, max q)
/// are null. `iteration` is the row number from `offset` (the SQP counts
/// from 1, rows from 0).
pub(super) fn progress_event(p: &EntryProgress, offset: u32) -> ProgressEvent {
    let within = p.iteration.saturating_sub(1);
    let miss = p.sqp.max_violation / SCALED_TOLERANCE;
    ProgressEvent {
        iteration: offset.saturating_add(within),
        stage: SolveStage::Main,
        stage_iteration: within,
        stage_step_s: None,
        cost: p.sqp.f,
        mass_kg: f64::NAN,
        penalty: f64::NAN,
        psi_norm: miss,
        gamma: f64::NAN,
        step_scale: p.sqp.step_scale,
        design: DesignOut::NONE,
        max_q_pa: f64::NAN,
        phase: SolvePhase::Cost,
        entry: Some(EntryIterationOut {
            round: p.round,
            objective_value: p.objective_value,
            max_violation_in_tolerances: miss,
            step_norm_rad: p.sqp.step_norm,
            bound_excess: (p.bounded && p.bound_excess.is_finite()).then_some(p.bound_excess),
        }),
    }
}

/// The wall-clock limit of a run: the case's `solver.time_limit_s`, within
/// the server's own limit.
fn time_limit(case: &Entry3dofCase, server: Duration) -> Duration {
    case.solver
        .time_limit_s
        .and_then(|s| Duration::try_from_secs_f64(s).ok())
        .map_or(server, |c| c.min(server))
}

/// A solve the time limit stopped ends as a planar one does: `stalled`
/// with its terminal targets met, `infeasible` without, the limit named.
fn stopped_by_time_limit(result: &mut EntryResult, limit: Duration) {
    let met = result
        .terminal
        .iter()
        .all(|t| t.miss_in_tolerances.abs() <= 1.0);
    result.status = if met {
        SolveStatus::Stalled
    } else {
        SolveStatus::Infeasible
    };
    result.stop_reason = format!("wall-clock limit of {} s reached", limit.as_secs_f64());
}

pub(super) fn run(case: &Entry3dofCase, offset: u32, flags: &RunFlags, w: &Worker) {
    let store = &w.store;
    let limit = time_limit(case, w.max_job);
    info!(
        offset,
        limit_s = limit.as_secs_f64(),
        "entry_3dof solve started"
    );
    let t0 = Instant::now();
    let mut iterations = 0u32;
    let mut timed_out = false;
    let progress = |p: &EntryProgress| {
        if flags.lease.is_lost() {
            return false;
        }
        iterations += 1;
        let _ = store.iteration_fenced_blocking(&flags.lease, progress_event(p, offset));
        if t0.elapsed() >= limit {
            timed_out = true;
            return false;
        }
        !flags.cancel.load(Ordering::SeqCst)
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| case.solve(progress)));
    if flags.lease.is_lost() {
        info!(
            iterations,
            "solve stopped: the lease was lost; nothing more written"
        );
        return;
    }
    let mut result = match outcome {
        Ok(Ok(r)) => r,
        Ok(Err(e)) => {
            // Validated at submission: a stored case that no longer passes.
            error!(error = %e, "the stored case does not pass");
            finish_plain(
                w,
                flags,
                JobStatus::Failed,
                Some(format!("invalid case: {e}")),
            );
            return;
        }
        Err(p) => {
            let msg = format!("solver panicked: {}", panic_message(p.as_ref()));
            error!(iterations, "{msg}");
            finish_plain(w, flags, JobStatus::Failed, Some(msg));
            return;
        }
    };
    if result.status == SolveStatus::Cancelled {
        if shutting_down(flags) {
            give_back(w, flags, iterations);
            return;
        }
        if timed_out && !flags.user_cancel.load(Ordering::SeqCst) {
            stopped_by_time_limit(&mut result, limit);
        }
    }
    let status = JobStatus::from(result.status);
    info!(
        %status,
        iterations,
        elapsed_s = t0.elapsed().as_secs_f64(),
        objective_value = result.objective_value,
        "entry_3dof solve finished"
    );
    match crate::store::blob::encode_entry(&result) {
        Ok(encoded) => finish_retrying(w, flags, status, Some(encoded), None),
        Err(e) => {
            error!(error = %e, "cannot encode the result");
            finish_plain(
                w,
                flags,
                JobStatus::Failed,
                Some(format!("the result could not be encoded: {e}")),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::entry_3dof::sqp::SqpProgress;

    #[test]
    fn an_iteration_maps_onto_its_row_with_the_planar_fields_null() {
        let mut p = EntryProgress {
            iteration: 1,
            round: 2,
            sqp: SqpProgress {
                iteration: 1,
                f: -0.5,
                reported: 0.6,
                max_violation: 2e-3,
                step_norm: 0.1,
                step_scale: 0.5,
            },
            objective_value: 34.0,
            bounded: true,
            bound_excess: 0.25,
        };
        let e = progress_event(&p, 7);
        assert_eq!((e.iteration, e.stage_iteration), (7, 0));
        assert_eq!((e.cost, e.step_scale), (-0.5, 0.5));
        assert!((e.psi_norm - 2.0).abs() < 1e-12);
        assert!(e.mass_kg.is_nan() && e.penalty.is_nan() && e.gamma.is_nan());
        assert!(e.max_q_pa.is_nan());
        assert_eq!((e.phase, e.stage), (SolvePhase::Cost, SolveStage::Main));
        let entry = e.entry.unwrap();
        assert_eq!((entry.round, entry.objective_value), (2, 34.0));
        assert!((entry.max_violation_in_tolerances - 2.0).abs() < 1e-12);
        assert_eq!((entry.step_norm_rad, entry.bound_excess), (0.1, Some(0.25)));
        let json = serde_json::to_value(&e).unwrap();
        assert!(
            json["design"].is_null() && json["mass_kg"].is_null(),
            "{json}"
        );
        assert_eq!(
            serde_json::from_value::<ProgressEvent>(json).unwrap().entry,
            e.entry
        );
        // Not yet measured (the first round), or nothing to measure.
        p.bound_excess = f64::INFINITY;
        assert_eq!(progress_event(&p, 0).entry.unwrap().bound_excess, None);
        p.bound_excess = 0.0;
        p.bounded = false;
        assert_eq!(progress_event(&p, 0).entry.unwrap().bound_excess, None);
    }

    #[test]
    fn the_case_limit_applies_within_the_servers() {
        let mut case =
            Entry3dofCase::from_json(include_str!("../../examples/shuttle_max_crossrange.json"))
                .unwrap();
        let server = Duration::from_secs(60);
        assert_eq!(time_limit(&case, server), server);
        case.solver.time_limit_s = Some(2.5);
        assert_eq!(time_limit(&case, server), Duration::from_secs_f64(2.5));
        case.solver.time_limit_s = Some(600.0);
        assert_eq!(time_limit(&case, server), server);
    }
}
