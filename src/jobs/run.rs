//! One run of a claimed job on a worker thread: load it, solve it with its
//! iterations streamed to the store, store its end. Every write is fenced by
//! the run's lease (docs/scale.md): once another node owns the job, the
//! solve is interrupted and nothing more is written.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use tracing::{error, info, warn};

use super::{RunFlags, Worker, run_entry};
use crate::case::{Case, JobCase};
use crate::optimizer::{Interrupt, StartPoint};
use crate::result::ProgressEvent;
use crate::store::{Claimed, EncodedResult, JobStatus, StoreError};

/// Pause between attempts at a write the storage refused.
pub(super) const STORAGE_RETRY: Duration = Duration::from_secs(1);

pub(super) enum Ran {
    Done,
    /// The job could not start because the storage failed. Its lease is no
    /// longer renewed, so it expires and the job is re-queued (by any node).
    StorageFailed,
}

/// Finish the run, retrying for as long as the storage is unavailable (disk
/// full, read-only, connection lost): the result is kept in memory
/// meanwhile, and stored as soon as the storage returns, unless the lease
/// was lost meanwhile (another node re-runs the job). Gives up on shutdown
/// (the job is then re-run) or on a failure that is not the storage's.
pub(super) fn finish_retrying(
    w: &Worker,
    flags: &RunFlags,
    status: JobStatus,
    result: Option<EncodedResult>,
    error: Option<String>,
) {
    let lease = &flags.lease;
    let mut warned = false;
    loop {
        match w
            .store
            .finish_fenced_blocking(lease, status, result.clone(), error.clone())
        {
            Ok(()) => {
                if warned {
                    info!(%status, "result stored after the storage recovered");
                }
                return;
            }
            Err(StoreError::LeaseLost) => {
                warn!(%status, "the job's end was not stored: this run's lease was lost");
                return;
            }
            Err(e) if e.unavailable_cause().is_some() => {
                if !warned {
                    error!(error = %e, "cannot store the job's end; retrying until the storage recovers");
                    warned = true;
                }
                if w.queue.is_shut_down() {
                    warn!("shutting down with the job's end unstored; the job is run again");
                    return;
                }
                std::thread::sleep(STORAGE_RETRY);
            }
            Err(e) => {
                error!(error = %e, "cannot store the job's end");
                if result.is_some() {
                    // The result itself was refused: say so rather than
                    // leaving the job running forever.
                    let msg = format!("the result could not be stored: {e}");
                    let _ =
                        w.store
                            .finish_fenced_blocking(lease, JobStatus::Failed, None, Some(msg));
                }
                return;
            }
        }
    }
}

pub(super) fn finish_plain(w: &Worker, flags: &RunFlags, status: JobStatus, error: Option<String>) {
    finish_retrying(w, flags, status, None, error);
}

fn storage_failed(e: &StoreError) -> bool {
    e.unavailable_cause().is_some()
}

pub(super) fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "solver panicked".to_string()
    }
}

/// The solve was interrupted by this node's shutdown: give the job back
/// at once on a shared database (any node takes it); on SQLite leave it
/// `running` for the next start's recovery, as before leases.
pub(super) fn give_back(w: &Worker, flags: &RunFlags, iterations: u32) {
    if !w.store.is_shared() {
        info!(
            iterations,
            "solve interrupted by shutdown; left running for recovery"
        );
        return;
    }
    match w.rt.block_on(w.store.release(&flags.lease)) {
        Ok(true) => info!(iterations, "solve interrupted by shutdown; job re-queued"),
        Ok(false) => info!(
            iterations,
            "solve interrupted by shutdown; lease already lost"
        ),
        Err(e) => warn!(error = %e, "cannot re-queue the job at shutdown; its lease expires"),
    }
}

pub(super) fn run_job(claimed: &Claimed, flags: &RunFlags, w: &Worker) -> Ran {
    let (store, rt) = (&w.store, &w.rt);
    let id = claimed.job_id.as_str();
    let record = match rt.block_on(store.job(id)) {
        Ok(Some(r)) => r,
        Ok(None) => {
            // Deleted between the claim and now: nothing to run.
            warn!("claimed job vanished from the database");
            return Ran::Done;
        }
        Err(e) if storage_failed(&e) => {
            error!(error = %e, "cannot load job: storage unavailable; its lease will expire");
            return Ran::StorageFailed;
        }
        Err(e) => {
            error!(error = %e, "cannot load job");
            finish_plain(
                w,
                flags,
                JobStatus::Failed,
                Some(format!("cannot load job: {e}")),
            );
            return Ran::Done;
        }
    };
    if flags.user_cancel.load(Ordering::SeqCst) {
        finish_plain(w, flags, JobStatus::Cancelled, None);
        return Ran::Done;
    }
    match &record.case {
        JobCase::Planar(case) => run_planar(case, claimed, flags, w),
        JobCase::Entry3dof(case) => {
            run_entry::run(case, claimed.next_iteration, flags, w);
            Ran::Done
        }
    }
}

/// Whether a stopped solve was stopped by this node's shutdown (rather
/// than by a user's cancel).
pub(super) fn shutting_down(flags: &RunFlags) -> bool {
    flags.cancel.load(Ordering::SeqCst) && !flags.user_cancel.load(Ordering::SeqCst)
}

fn run_planar(case: &Case, claimed: &Claimed, flags: &RunFlags, w: &Worker) -> Ran {
    let (store, rt, solve) = (&w.store, &w.rt, &w.solve);
    let start = match &case.warm_start {
        None => None,
        Some(ws) => match rt.block_on(store.result(&ws.job_id)) {
            Ok(Some(r)) => Some(StartPoint::from_result(&r)),
            Ok(None) => {
                let msg = format!("warm start job {} has no result", ws.job_id);
                error!("{msg}");
                finish_plain(w, flags, JobStatus::Failed, Some(msg));
                return Ran::Done;
            }
            Err(e) if storage_failed(&e) => {
                error!(error = %e, "cannot load the warm start: storage unavailable; its lease will expire");
                return Ran::StorageFailed;
            }
            Err(e) => {
                let msg = format!("warm start job {}: {e}", ws.job_id);
                error!("{msg}");
                finish_plain(w, flags, JobStatus::Failed, Some(msg));
                return Ran::Done;
            }
        },
    };
    // A job re-run (after a restart or a take-over) continues its iteration
    // numbering from what is stored; the fence keeps the old run from
    // adding rows after the claim.
    let offset = claimed.next_iteration;
    info!(
        attempt = claimed.attempt,
        offset,
        warm = start.is_some(),
        "solve started"
    );
    let t0 = Instant::now();
    let mut iterations = 0u32;
    let mut observer = |ev: &ProgressEvent| {
        if flags.lease.is_lost() {
            return;
        }
        let mut ev = ev.clone();
        ev.iteration = ev.iteration.saturating_add(offset);
        iterations += 1;
        let _ = store.iteration_fenced_blocking(&flags.lease, ev);
    };
    // Each run gets the whole limit: a run cut short by a restart has
    // produced nothing durable but its iterations, and re-runs start over.
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        solve(
            case,
            start.as_ref(),
            &mut observer,
            Interrupt::new(&flags.cancel).with_time_limit(w.max_job),
        )
    }));
    let elapsed = t0.elapsed();
    if flags.lease.is_lost() {
        info!(
            iterations,
            "solve stopped: the lease was lost; nothing more written"
        );
        return Ran::Done;
    }
    match outcome {
        Ok(result) => {
            if shutting_down(flags) && result.status == crate::result::SolveStatus::Cancelled {
                give_back(w, flags, iterations);
                return Ran::Done;
            }
            let status = JobStatus::from(result.status);
            info!(
                %status,
                iterations,
                elapsed_s = elapsed.as_secs_f64(),
                mass_kg = result.mass_kg.total,
                "solve finished"
            );
            // Serialised and compressed here, on the worker thread, once:
            // retries after a storage failure reuse it.
            match crate::store::blob::encode(&result) {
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
        Err(p) => {
            let msg = format!("solver panicked: {}", panic_message(p.as_ref()));
            error!(iterations, "{msg}");
            finish_plain(w, flags, JobStatus::Failed, Some(msg));
        }
    }
    Ran::Done
}
