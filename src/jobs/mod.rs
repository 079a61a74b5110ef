//! The job queue and the worker pool.
//!
//! The queue's durable form is the `jobs` table; in memory it is a FIFO of job
//! ids, filled at start-up from the queued jobs (after re-queueing the ones a
//! dead process left `running`) and by each committed submission. Solves are
//! CPU-bound and blocking: they run on dedicated `std::thread` workers, never
//! on the async runtime. Each running job has a cancel flag the solver checks
//! every iteration.

pub mod studies;

use std::collections::{HashMap, VecDeque};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use tracing::{error, info, info_span, warn};

use crate::case::Case;
use crate::optimizer::{self, Interrupt, Observer, StartPoint};
use crate::result::{ProgressEvent, SolveResult};
use crate::store::{EncodedResult, JobStatus, Store, StoreError};

/// The solve a worker runs (the optimiser's `solve`; tests inject others).
pub type SolveFn = Arc<
    dyn Fn(&Case, Option<&StartPoint>, &mut dyn Observer, Interrupt<'_>) -> SolveResult
        + Send
        + Sync,
>;

/// Flags of one running job.
#[derive(Debug, Default)]
struct RunFlags {
    /// Passed to the solver: set by a user cancel or by shutdown.
    cancel: AtomicBool,
    /// A user asked for the cancel (as opposed to a shutdown).
    user_cancel: AtomicBool,
}

#[derive(Default)]
struct QueueState {
    pending: VecDeque<String>,
    running: HashMap<String, Arc<RunFlags>>,
    shutdown: bool,
}

struct QueueInner {
    state: Mutex<QueueState>,
    cv: Condvar,
}

/// What a cancel request found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CancelOutcome {
    /// The job was waiting: it is out of the queue and must be marked cancelled.
    WasQueued,
    /// The job is running: its solver was told to stop.
    Signalled,
    /// The job is neither queued nor running in this process.
    NotActive,
}

/// Handle on the in-memory queue. Cheap to clone.
#[derive(Clone)]
pub struct JobQueue {
    inner: Arc<QueueInner>,
}

impl Default for JobQueue {
    fn default() -> Self {
        Self::new()
    }
}

impl JobQueue {
    pub fn new() -> JobQueue {
        JobQueue {
            inner: Arc::new(QueueInner {
                state: Mutex::new(QueueState::default()),
                cv: Condvar::new(),
            }),
        }
    }

    fn lock(&self) -> MutexGuard<'_, QueueState> {
        // A panic while holding this lock cannot leave the state inconsistent
        // (every critical section is a single container operation).
        self.inner.state.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Append a committed job at the end of the queue.
    pub fn push(&self, id: String) {
        self.lock().pending.push_back(id);
        self.inner.cv.notify_one();
    }

    /// Jobs waiting.
    pub fn queued_len(&self) -> usize {
        self.lock().pending.len()
    }

    /// Jobs running.
    pub fn running_len(&self) -> usize {
        self.lock().running.len()
    }

    /// Cancel a job: out of the queue if it waits, signalled if it runs.
    pub fn cancel(&self, id: &str) -> CancelOutcome {
        let mut st = self.lock();
        if let Some(pos) = st.pending.iter().position(|p| p == id) {
            st.pending.remove(pos);
            return CancelOutcome::WasQueued;
        }
        if let Some(flags) = st.running.get(id) {
            flags.user_cancel.store(true, Ordering::SeqCst);
            flags.cancel.store(true, Ordering::SeqCst);
            return CancelOutcome::Signalled;
        }
        CancelOutcome::NotActive
    }

    /// Wait for the next job; `None` once shut down.
    fn pop(&self) -> Option<(String, Arc<RunFlags>)> {
        let mut st = self.lock();
        loop {
            if st.shutdown {
                return None;
            }
            if let Some(id) = st.pending.pop_front() {
                let flags = Arc::new(RunFlags::default());
                st.running.insert(id.clone(), flags.clone());
                return Some((id, flags));
            }
            st = self.inner.cv.wait(st).unwrap_or_else(|p| p.into_inner());
        }
    }

    fn done(&self, id: &str) {
        self.lock().running.remove(id);
    }

    fn is_shut_down(&self) -> bool {
        self.lock().shutdown
    }

    /// Stop handing out jobs and tell every running solver to stop.
    fn shutdown(&self) {
        let mut st = self.lock();
        st.shutdown = true;
        for flags in st.running.values() {
            flags.cancel.store(true, Ordering::SeqCst);
        }
        drop(st);
        self.inner.cv.notify_all();
    }
}

/// The worker threads.
pub struct WorkerPool {
    queue: JobQueue,
    handles: Vec<JoinHandle<()>>,
}

impl WorkerPool {
    /// Start `n` worker threads taking jobs from `queue`. `rt` runs the
    /// (short) database reads a worker needs.
    /// Each run of a job is stopped after `max_job` of wall-clock time.
    pub fn start(
        n: usize,
        queue: JobQueue,
        store: Store,
        rt: tokio::runtime::Handle,
        max_job: Duration,
    ) -> WorkerPool {
        Self::start_with(n, queue, store, rt, Arc::new(optimizer::solve), max_job)
    }

    /// As [`WorkerPool::start`], with another solve function.
    pub fn start_with(
        n: usize,
        queue: JobQueue,
        store: Store,
        rt: tokio::runtime::Handle,
        solve: SolveFn,
        max_job: Duration,
    ) -> WorkerPool {
        let handles = (0..n.max(1))
            .map(|k| {
                let ctx = Worker {
                    queue: queue.clone(),
                    store: store.clone(),
                    rt: rt.clone(),
                    solve: solve.clone(),
                    max_job,
                };
                std::thread::Builder::new()
                    .name(format!("edlopt-worker-{k}"))
                    .spawn(move || worker_loop(k, ctx))
                    .expect("spawning a worker thread")
            })
            .collect();
        WorkerPool { queue, handles }
    }

    /// Stop: running solves are cancelled (their jobs stay `running` in the
    /// database, to be re-queued at the next start). Waits up to `timeout`
    /// for the threads; returns whether all of them ended.
    pub fn shutdown(self, timeout: Duration) -> bool {
        self.queue.shutdown();
        let deadline = Instant::now() + timeout;
        let mut all = true;
        for h in self.handles {
            while !h.is_finished() && Instant::now() < deadline {
                std::thread::sleep(Duration::from_millis(10));
            }
            if h.is_finished() {
                let _ = h.join();
            } else {
                all = false;
            }
        }
        all
    }
}

/// What a worker thread needs.
struct Worker {
    queue: JobQueue,
    store: Store,
    rt: tokio::runtime::Handle,
    solve: SolveFn,
    max_job: Duration,
}

/// Niceness of the solver threads: solves are batch work, the HTTP runtime
/// is interactive. On a machine with fewer free cores than workers the
/// scheduler then serves requests first and a solve takes a little longer,
/// instead of every request waiting behind the solvers.
const WORKER_NICE: libc::c_int = 10;

fn lower_priority() {
    // On Linux a thread is a task with its own nice value: this changes the
    // calling worker thread only, not the process.
    // SAFETY: plain syscalls on the calling thread; no memory is passed.
    let rc = unsafe {
        let tid = libc::syscall(libc::SYS_gettid) as libc::id_t;
        libc::setpriority(libc::PRIO_PROCESS, tid, WORKER_NICE)
    };
    if rc != 0 {
        warn!(error = %std::io::Error::last_os_error(), "cannot lower the worker's priority");
    }
}

fn worker_loop(k: usize, w: Worker) {
    lower_priority();
    info!(worker = k, "worker started");
    while let Some((id, flags)) = w.queue.pop() {
        let span = info_span!("job", job_id = %id);
        let _enter = span.enter();
        match run_job(&id, &flags, &w) {
            Ran::Done => w.queue.done(&id),
            Ran::StorageFailed => {
                // Nothing could be read or written for it: put it back (it is
                // still `queued` or `running` in the file) after a pause, so
                // it runs once the storage answers again instead of sitting
                // in the file with no worker.
                w.queue.done(&id);
                std::thread::sleep(STORAGE_RETRY);
                if !w.queue.is_shut_down() {
                    w.queue.push(id);
                }
            }
        }
    }
    info!(worker = k, "worker stopped");
}

/// Pause between attempts at a write the storage refused.
const STORAGE_RETRY: Duration = Duration::from_secs(1);

enum Ran {
    Done,
    /// The job could not start because the storage failed; run it again later.
    StorageFailed,
}

/// Finish a job, retrying for as long as the storage is unavailable (disk
/// full, read-only): the result is kept in memory meanwhile, and the job is
/// finished as soon as space returns. Gives up only on shutdown (the job is
/// then still `running` in the file and re-queued at the next start) or on a
/// failure that is not the storage's.
fn finish_retrying(
    w: &Worker,
    id: &str,
    status: JobStatus,
    result: Option<EncodedResult>,
    error: Option<String>,
) {
    let mut warned = false;
    loop {
        match w
            .store
            .finish_encoded_blocking(id, status, result.clone(), error.clone())
        {
            Ok(()) => {
                if warned {
                    info!(%status, "result stored after the storage recovered");
                }
                return;
            }
            Err(e) if e.unavailable_cause().is_some() => {
                if !warned {
                    error!(error = %e, "cannot store the job's end; retrying until the storage recovers");
                    warned = true;
                }
                if w.queue.is_shut_down() {
                    warn!(
                        "shutting down with the job's end unstored; it is re-run at the next start"
                    );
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
                    let _ = w
                        .store
                        .finish_blocking(id, JobStatus::Failed, None, Some(msg));
                }
                return;
            }
        }
    }
}

fn finish_plain(w: &Worker, id: &str, status: JobStatus, error: Option<String>) {
    finish_retrying(w, id, status, None, error);
}

fn storage_failed(e: &StoreError) -> bool {
    e.unavailable_cause().is_some()
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "solver panicked".to_string()
    }
}

fn run_job(id: &str, flags: &RunFlags, w: &Worker) -> Ran {
    let (store, rt, solve) = (&w.store, &w.rt, &w.solve);
    let record = match rt.block_on(store.job(id)) {
        Ok(Some(r)) => r,
        Ok(None) => {
            warn!("queued job vanished from the database");
            return Ran::Done;
        }
        Err(e) if storage_failed(&e) => {
            error!(error = %e, "cannot load job: storage unavailable; re-queued");
            return Ran::StorageFailed;
        }
        Err(e) => {
            error!(error = %e, "cannot load job");
            finish_plain(
                w,
                id,
                JobStatus::Failed,
                Some(format!("cannot load job: {e}")),
            );
            return Ran::Done;
        }
    };
    if record.is_terminal() {
        return Ran::Done;
    }
    if flags.user_cancel.load(Ordering::SeqCst) {
        finish_plain(w, id, JobStatus::Cancelled, None);
        return Ran::Done;
    }
    let start = match &record.case.warm_start {
        None => None,
        Some(ws) => match rt.block_on(store.result(&ws.job_id)) {
            Ok(Some(r)) => Some(StartPoint::from_result(&r)),
            Ok(None) => {
                let msg = format!("warm start job {} has no result", ws.job_id);
                error!("{msg}");
                finish_plain(w, id, JobStatus::Failed, Some(msg));
                return Ran::Done;
            }
            Err(e) if storage_failed(&e) => {
                error!(error = %e, "cannot load the warm start: storage unavailable; re-queued");
                return Ran::StorageFailed;
            }
            Err(e) => {
                let msg = format!("warm start job {}: {e}", ws.job_id);
                error!("{msg}");
                finish_plain(w, id, JobStatus::Failed, Some(msg));
                return Ran::Done;
            }
        },
    };
    // A job re-run after a restart continues its iteration numbering.
    let offset = match rt.block_on(store.next_iteration(id)) {
        Ok(n) => n,
        Err(e) => {
            error!(error = %e, "cannot read iteration history; re-queued");
            return Ran::StorageFailed;
        }
    };
    if store.job_started_blocking(id).is_err() {
        return Ran::Done;
    }
    info!(
        attempt = record.attempts + 1,
        offset,
        warm = start.is_some(),
        "solve started"
    );
    let t0 = Instant::now();
    let mut iterations = 0u32;
    let mut observer = |ev: &ProgressEvent| {
        let mut ev = ev.clone();
        ev.iteration = ev.iteration.saturating_add(offset);
        iterations += 1;
        let _ = store.iteration_blocking(id, ev);
    };
    // Each run gets the whole limit: a run cut short by a restart has
    // produced nothing durable but its iterations, and re-runs start over.
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        solve(
            &record.case,
            start.as_ref(),
            &mut observer,
            Interrupt::new(&flags.cancel).with_time_limit(w.max_job),
        )
    }));
    let elapsed = t0.elapsed();
    let shutting_down =
        flags.cancel.load(Ordering::SeqCst) && !flags.user_cancel.load(Ordering::SeqCst);
    match outcome {
        Ok(result) => {
            if shutting_down && result.status == crate::result::SolveStatus::Cancelled {
                info!(
                    iterations,
                    "solve interrupted by shutdown; left running for recovery"
                );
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
                Ok(encoded) => finish_retrying(w, id, status, Some(encoded), None),
                Err(e) => {
                    error!(error = %e, "cannot encode the result");
                    finish_plain(
                        w,
                        id,
                        JobStatus::Failed,
                        Some(format!("the result could not be encoded: {e}")),
                    );
                }
            }
        }
        Err(p) => {
            let msg = format!("solver panicked: {}", panic_message(p.as_ref()));
            error!(iterations, "{msg}");
            finish_plain(w, id, JobStatus::Failed, Some(msg));
        }
    }
    Ran::Done
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::result::DesignOut;

    fn event(i: u32) -> ProgressEvent {
        ProgressEvent {
            iteration: i,
            cost: 3000.0,
            mass_kg: 3000.0,
            penalty: 0.0,
            psi_norm: f64::NAN,
            gamma: 1.0,
            step_scale: 1.0,
            design: DesignOut {
                cone_half_angle_deg: 20.0,
                parachute_diameter_m: None,
                switch_time_s: None,
            },
            max_q_pa: 500.0,
            phase: crate::result::SolvePhase::Constraint,
        }
    }

    #[test]
    fn a_panicking_solve_fails_the_job_keeps_its_history_and_the_worker() {
        let rt = tokio::runtime::Runtime::new().unwrap();
        let dir = tempfile::tempdir().unwrap();
        let (store, writer) = rt.block_on(Store::open(&dir.path().join("t.db"))).unwrap();
        let case = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
        let queue = JobQueue::new();
        for id in ["a", "b"] {
            rt.block_on(store.insert_job(id, &case)).unwrap();
            queue.push(id.to_string());
        }
        let solve: SolveFn = Arc::new(|_c, _s, obs, _cancel| {
            obs.observe_iter(&event(0));
            obs.observe_iter(&event(1));
            panic!("boom at iteration 2")
        });
        let pool = WorkerPool::start_with(
            1,
            queue.clone(),
            store.clone(),
            rt.handle().clone(),
            solve,
            Duration::from_secs(60),
        );
        let deadline = Instant::now() + Duration::from_secs(20);
        let done = |id: &str| {
            rt.block_on(store.job(id))
                .unwrap()
                .is_some_and(|j| j.is_terminal())
        };
        while !(done("a") && done("b")) {
            assert!(Instant::now() < deadline, "jobs did not finish");
            std::thread::sleep(Duration::from_millis(10));
        }
        for id in ["a", "b"] {
            let j = rt.block_on(store.job(id)).unwrap().unwrap();
            assert_eq!(j.status, JobStatus::Failed);
            assert!(
                j.error
                    .as_deref()
                    .unwrap_or("")
                    .contains("boom at iteration 2"),
                "{:?}",
                j.error
            );
            assert!(rt.block_on(store.result(id)).unwrap().is_none());
            let it = rt.block_on(store.iterations(id, None, 100)).unwrap();
            assert_eq!(it.iter().map(|e| e.iteration).collect::<Vec<_>>(), [0, 1]);
            assert!(
                it[0].psi_norm.is_nan(),
                "non-finite values round-trip as NaN"
            );
            assert_eq!(j.progress.as_ref().map(|p| p.iteration), Some(1));
        }
        assert!(pool.shutdown(Duration::from_secs(5)));
        rt.block_on(writer.close());
    }

    #[test]
    fn cancel_finds_queued_then_nothing() {
        let q = JobQueue::new();
        q.push("x".into());
        q.push("y".into());
        assert_eq!(q.cancel("y"), CancelOutcome::WasQueued);
        assert_eq!(q.cancel("y"), CancelOutcome::NotActive);
        assert_eq!(q.queued_len(), 1);
        let (id, flags) = q.pop().unwrap();
        assert_eq!(id, "x");
        assert_eq!(q.cancel("x"), CancelOutcome::Signalled);
        assert!(flags.cancel.load(Ordering::SeqCst) && flags.user_cancel.load(Ordering::SeqCst));
        q.done("x");
        assert_eq!(q.running_len(), 0);
    }
}
