//! The node's workers and its view of the queue.
//!
//! The queue is the `jobs` table: a worker claims the oldest queued job from
//! the database ([`Store::claim`], docs/scale.md), so every node's workers
//! share one queue and nothing of it lives only in memory. In memory a node
//! keeps the runs it holds (their cancel flags and leases, renewed by the
//! [`lease`] task) and a wake-up signal: a submission on this node wakes an
//! idle worker at once; otherwise idle workers look again every
//! [`LeaseConfig::poll`]. Solves are CPU-bound and blocking: they run on
//! dedicated `std::thread` workers, never on the async runtime. Each run
//! has a stop flag the solver checks every iteration, raised by a user
//! cancel, by shutdown, or by the loss of the run's lease.

pub mod bundle;
pub mod lease;
pub mod node;
mod run;
mod run_entry;
pub mod studies;

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use tracing::{info, info_span, warn};

use crate::case::Case;
use crate::optimizer::{self, Interrupt, Observer, StartPoint};
use crate::result::SolveResult;
use crate::status::JobStatus;
use crate::store::{Lease, Store, StoreError};
pub use lease::LeaseConfig;

/// The solve a worker runs (the optimiser's `solve`; tests inject others).
pub type SolveFn = Arc<
    dyn Fn(&Case, Option<&StartPoint>, &mut dyn Observer, Interrupt<'_>) -> SolveResult
        + Send
        + Sync,
>;

/// Flags of one run this node holds.
#[derive(Debug)]
struct RunFlags {
    /// Passed to the solver: set by a user cancel, by shutdown, or when the
    /// lease is lost.
    cancel: Arc<AtomicBool>,
    /// A user asked for the cancel (as opposed to a shutdown).
    user_cancel: AtomicBool,
    lease: Lease,
}

#[derive(Default)]
struct QueueState {
    running: HashMap<String, Arc<RunFlags>>,
    /// Bumped by every wake-up, so a worker that looked for work just
    /// before a wake-up does not sleep through it.
    wakes: u64,
    shutdown: bool,
}

struct QueueInner {
    node: Arc<str>,
    state: Mutex<QueueState>,
    cv: Condvar,
}

/// What a cancel request found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CancelOutcome {
    /// The job runs on this node: its solver was told to stop.
    Signalled,
    /// The job does not run on this node (queued, on another node, or
    /// ended): see [`cancel_anywhere`].
    NotActive,
}

/// Where a cancel went.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CancelRoute {
    /// The job runs on this node: its solver was told to stop.
    Signalled,
    /// It runs under another node's live lease: that node was asked to stop
    /// it, and stores the partial result.
    Requested,
    /// It was queued, or its node is gone: finished `cancelled` here.
    Finished,
    /// It had ended meanwhile, with this status: nothing was changed.
    AlreadyEnded(JobStatus),
    /// It no longer exists (purged meanwhile).
    Gone,
}

/// Cancel job `id` (not yet ended) wherever it runs (docs/scale.md,
/// "Cancelling a job another node runs").
pub async fn cancel_anywhere(
    queue: &JobQueue,
    store: &Store,
    id: &str,
) -> Result<CancelRoute, StoreError> {
    if queue.cancel(id) == CancelOutcome::Signalled {
        return Ok(CancelRoute::Signalled);
    }
    if store.request_cancel(id, queue.node()).await? {
        return Ok(CancelRoute::Requested);
    }
    match store.job(id).await? {
        Some(j) if j.is_terminal() => return Ok(CancelRoute::AlreadyEnded(j.status)),
        None => return Ok(CancelRoute::Gone),
        Some(_) => {}
    }
    store.finish(id, JobStatus::Cancelled, None).await?;
    Ok(CancelRoute::Finished)
}

/// Handle on this node's runs and wake-up signal. Cheap to clone.
#[derive(Clone)]
pub struct JobQueue {
    inner: Arc<QueueInner>,
}

impl JobQueue {
    /// The queue of node `node` (its `lease_owner` id).
    pub fn new(node: Arc<str>) -> JobQueue {
        JobQueue {
            inner: Arc::new(QueueInner {
                node,
                state: Mutex::new(QueueState::default()),
                cv: Condvar::new(),
            }),
        }
    }

    /// This node's id.
    pub fn node(&self) -> &str {
        &self.inner.node
    }

    fn lock(&self) -> MutexGuard<'_, QueueState> {
        // A panic while holding this lock cannot leave the state inconsistent
        // (every critical section is a single container operation).
        self.inner.state.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// A job was queued (committed): wake idle workers to claim it.
    pub fn wake(&self) {
        self.lock().wakes += 1;
        self.inner.cv.notify_all();
    }

    /// Runs this node holds.
    pub fn running_len(&self) -> usize {
        self.lock().running.len()
    }

    /// Cancel a job if it runs here.
    pub fn cancel(&self, id: &str) -> CancelOutcome {
        let st = self.lock();
        if let Some(flags) = st.running.get(id) {
            flags.user_cancel.store(true, Ordering::SeqCst);
            flags.cancel.store(true, Ordering::SeqCst);
            return CancelOutcome::Signalled;
        }
        CancelOutcome::NotActive
    }

    /// The wake-up count now (to wait for the next one).
    fn wakes(&self) -> u64 {
        self.lock().wakes
    }

    /// Sleep until a wake-up after `seen`, shutdown, or `timeout`.
    fn wait_for_work(&self, seen: u64, timeout: Duration) {
        let deadline = Instant::now() + timeout;
        let mut st = self.lock();
        while !st.shutdown && st.wakes == seen {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return;
            }
            st = self
                .inner
                .cv
                .wait_timeout(st, left)
                .unwrap_or_else(|p| p.into_inner())
                .0;
        }
    }

    /// Hold a run: its flags, for cancel and the lease task (already told
    /// to stop if the node is shutting down).
    fn hold(&self, lease: Lease, cancel: Arc<AtomicBool>) -> Arc<RunFlags> {
        let flags = Arc::new(RunFlags {
            cancel,
            user_cancel: AtomicBool::new(false),
            lease,
        });
        let mut st = self.lock();
        if st.shutdown {
            flags.cancel.store(true, Ordering::SeqCst);
        }
        st.running.insert(flags.lease.job_id.clone(), flags.clone());
        flags
    }

    fn done(&self, id: &str) {
        self.lock().running.remove(id);
    }

    /// The leases this node holds now.
    fn leases(&self) -> Vec<Lease> {
        self.lock()
            .running
            .values()
            .map(|f| f.lease.clone())
            .collect()
    }

    fn is_shut_down(&self) -> bool {
        self.lock().shutdown
    }

    /// Stop claiming and tell every running solver to stop.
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

/// The worker threads and the lease task.
pub struct WorkerPool {
    queue: JobQueue,
    handles: Vec<JoinHandle<()>>,
    lease_task: tokio::task::JoinHandle<()>,
}

impl WorkerPool {
    /// Start `n` worker threads claiming jobs for node `lease.node`. `rt`
    /// runs the (short) database statements a worker needs, and the lease
    /// task. Each run of a job is stopped after `max_job` of wall-clock time.
    pub fn start(
        n: usize,
        queue: JobQueue,
        store: Store,
        rt: tokio::runtime::Handle,
        max_job: Duration,
        lease: LeaseConfig,
    ) -> WorkerPool {
        Self::start_with(
            n,
            queue,
            store,
            rt,
            Arc::new(optimizer::solve),
            max_job,
            lease,
        )
    }

    /// As [`WorkerPool::start`], with another solve function.
    pub fn start_with(
        n: usize,
        queue: JobQueue,
        store: Store,
        rt: tokio::runtime::Handle,
        solve: SolveFn,
        max_job: Duration,
        lease: LeaseConfig,
    ) -> WorkerPool {
        optimizer::share_cores_among(n);
        let lease_task = rt.spawn(lease::run(queue.clone(), store.clone(), lease.clone()));
        let handles = (0..n.max(1))
            .map(|k| {
                let ctx = Worker {
                    queue: queue.clone(),
                    store: store.clone(),
                    rt: rt.clone(),
                    solve: solve.clone(),
                    max_job,
                    lease: lease.clone(),
                };
                std::thread::Builder::new()
                    .name(format!("edlopt-worker-{k}"))
                    .spawn(move || worker_loop(k, ctx))
                    .expect("spawning a worker thread")
            })
            .collect();
        WorkerPool {
            queue,
            handles,
            lease_task,
        }
    }

    /// Stop: running solves are interrupted and their jobs given back
    /// (PostgreSQL: `queued` at once for any node; SQLite: left `running`
    /// for the next start's recovery). Waits up to `timeout` for the
    /// threads; returns whether all of them ended.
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
        // Renewals stop once no worker runs: a run left over now expires.
        self.lease_task.abort();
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
    lease: LeaseConfig,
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

/// Longest pause between claims while the database fails (backoff from
/// [`LeaseConfig::poll`], doubling).
const CLAIM_BACKOFF_MAX: Duration = Duration::from_secs(5);

fn worker_loop(k: usize, w: Worker) {
    lower_priority();
    info!(worker = k, node = %w.lease.node, "worker started");
    let mut backoff = w.lease.poll;
    let mut failing = false;
    while !w.queue.is_shut_down() {
        let seen = w.queue.wakes();
        match w.rt.block_on(w.store.claim(&w.lease.node, w.lease.ttl)) {
            Ok(Some(claimed)) => {
                if failing {
                    info!(worker = k, "claiming works again");
                    failing = false;
                }
                backoff = w.lease.poll;
                let cancel = Arc::new(AtomicBool::new(false));
                let lease = Lease::new(&claimed, w.lease.node.clone(), cancel.clone());
                let flags = w.queue.hold(lease, cancel);
                let span = info_span!("job", job_id = %claimed.job_id, attempt = claimed.attempt);
                let _enter = span.enter();
                let ran = run::run_job(&claimed, &flags, &w);
                w.queue.done(&claimed.job_id);
                if matches!(ran, run::Ran::StorageFailed) {
                    std::thread::sleep(run::STORAGE_RETRY);
                }
            }
            Ok(None) => {
                backoff = w.lease.poll;
                w.queue.wait_for_work(seen, w.lease.poll);
            }
            Err(e) => {
                if !failing {
                    warn!(worker = k, error = %e, "cannot claim a job; retrying with backoff");
                    failing = true;
                }
                w.queue.wait_for_work(seen, backoff);
                backoff = (backoff * 2).min(CLAIM_BACKOFF_MAX);
            }
        }
    }
    info!(worker = k, "worker stopped");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;
    use crate::result::ProgressEvent;
    use crate::store::JobStatus;

    fn event(i: u32) -> ProgressEvent {
        ProgressEvent {
            cost: 3000.0,
            mass_kg: 3000.0,
            psi_norm: f64::NAN,
            phase: crate::result::SolvePhase::Constraint,
            ..ProgressEvent::sample(i)
        }
    }

    #[test]
    fn a_panicking_solve_fails_the_job_keeps_its_history_and_the_worker() {
        let rt = tokio::runtime::Runtime::new().unwrap();
        let dir = tempfile::tempdir().unwrap();
        let (store, writer) = rt.block_on(Store::open(&dir.path().join("t.db"))).unwrap();
        let case = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
        let queue = JobQueue::new("test-node".into());
        for id in ["a", "b"] {
            rt.block_on(store.insert_job(id, &case)).unwrap();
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
            LeaseConfig::new(Some("test-node".into()), 30, 10),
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
}
