//! The studies coordinator: turns a study into child jobs on the ordinary
//! queue and advances it as they finish.
//!
//! One task follows the store's committed job events; whenever a job changes
//! status (and every couple of seconds, and at start-up) it *reconciles* each
//! active study from the database alone: a point whose job ended is taken in
//! (row + `point` event), a point that has a job id but no job yet gets its
//! job, a chained grid schedules its next point, a threshold search replays
//! its stored attempts into [`ThresholdSearch`] and schedules the next one.
//! Reconciling is idempotent, so a restart after a crash simply resumes: every
//! point's job id is stored before its job is inserted, so no point runs twice.
//! Submit, cancel and reconcile hold one lock, so they never interleave: a
//! local mutex, and on PostgreSQL an advisory lock every node takes too
//! (several `serve` nodes each run a coordinator, docs/scale.md).

use std::sync::Arc;
use std::time::Duration;

use serde_json::Value;
use tokio::sync::{Mutex, Notify, broadcast};
use tokio::task::JoinHandle;
use tokio_util::sync::CancellationToken;
use tracing::{debug, error, info, warn};

use super::{JobQueue, cancel_anywhere};
use crate::case::entry_3dof::Entry3dofCase;
use crate::case::{JobCase, WarmStartSpec};
use crate::entry_3dof::report::EntryResult;
use crate::status::StudyStatus;
use crate::store::shared_lock::{STUDIES_KEY, SharedLock};
use crate::store::studies::{NewPoint, PointRecord, StudyRecord};
use crate::store::{EventKind, JobStatus, NewJob, QueueLimits, Store, StoreError};
use crate::study::local::threshold_json;
use crate::study::threshold::{Attempt, Next, ThresholdSearch};
use crate::study::{
    DesignRow, PointRow, Start, StudySpec, Sweep, entry, kept_attempt, needs_retry, point_case,
    score,
};
use crate::team::{Action, ResourceKind};

/// Safety net: reconcile at least this often.
const RECONCILE_PERIOD: Duration = Duration::from_secs(2);

struct Inner {
    store: Store,
    queue: JobQueue,
    /// What the queue admits: a study's points count as jobs.
    limits: QueueLimits,
    /// Submit, cancel and reconcile of this node, one at a time...
    lock: Mutex<()>,
    /// ... and of every node on a shared database (docs/scale.md).
    shared: SharedLock,
    notify: Notify,
    changed: broadcast::Sender<Arc<str>>,
}

/// What a study cancel found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StudyCancel {
    NotFound,
    AlreadyFinished(StudyStatus),
    Cancelled,
}

/// Handle on the coordinator. Cheap to clone.
#[derive(Clone)]
pub struct Studies {
    inner: Arc<Inner>,
}

fn new_id() -> String {
    uuid::Uuid::new_v4().to_string()
}

impl Studies {
    pub fn new(store: Store, queue: JobQueue, limits: QueueLimits) -> Studies {
        let (changed, _) = broadcast::channel(1024);
        Studies {
            inner: Arc::new(Inner {
                store,
                queue,
                limits,
                lock: Mutex::new(()),
                shared: SharedLock::new(STUDIES_KEY),
                notify: Notify::new(),
                changed,
            }),
        }
    }

    /// The ids of studies with new stored events (sent after they are committed).
    pub fn subscribe(&self) -> broadcast::Receiver<Arc<str>> {
        self.inner.changed.subscribe()
    }

    fn changed(&self, id: &str) {
        let _ = self.inner.changed.send(id.into());
    }

    /// Start the coordinator task; it stops when `shutdown` is cancelled.
    pub fn start(&self, shutdown: CancellationToken) -> JoinHandle<()> {
        let me = self.clone();
        tokio::spawn(async move { me.run(shutdown).await })
    }

    async fn run(self, shutdown: CancellationToken) {
        let mut sub = self.inner.store.subscribe();
        let mut tick = tokio::time::interval(RECONCILE_PERIOD);
        tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        loop {
            if let Err(e) = self.reconcile_all().await {
                error!(error = %e, "study reconcile failed");
            }
            // Wait for a job status change (progress events do not count).
            loop {
                tokio::select! {
                    _ = shutdown.cancelled() => return,
                    _ = self.inner.notify.notified() => break,
                    _ = tick.tick() => break,
                    r = sub.recv() => match r {
                        Ok(ev) if matches!(ev.kind, EventKind::Status { .. }) => {
                            // Take in everything already waiting before reconciling.
                            while sub.try_recv().is_ok() {}
                            break;
                        }
                        Ok(_) => continue,
                        Err(broadcast::error::RecvError::Lagged(_)) => break,
                        Err(broadcast::error::RecvError::Closed) => return,
                    },
                }
            }
        }
    }

    /// Reconcile every active study.
    pub async fn reconcile_all(&self) -> Result<(), StoreError> {
        for id in self.inner.store.active_study_ids().await? {
            let _g = self.inner.lock.lock().await;
            let r = self
                .inner
                .shared
                .run(&self.inner.store, self.reconcile(&id))
                .await;
            if let Err(e) = r {
                error!(study_id = %id, error = %e, "study reconcile failed");
            }
        }
        Ok(())
    }

    /// Validate-free: `spec` has passed [`StudySpec::from_value`]. Stores the
    /// study, owned by `owner` (as its child jobs will be), and queues its
    /// first points — every point of a parallel grid, the first of a chained
    /// grid or a threshold search — if the queue admits them all
    /// ([`StoreError::Refused`], nothing stored, if not); returns its id.
    pub async fn submit(&self, spec: &StudySpec, owner: &str) -> Result<String, StoreError> {
        let _g = self.inner.lock.lock().await;
        self.inner
            .shared
            .run(&self.inner.store, self.submit_locked(spec, owner))
            .await
    }

    async fn submit_locked(&self, spec: &StudySpec, owner: &str) -> Result<String, StoreError> {
        let id = new_id();
        let points: Vec<NewPoint> = match &spec.sweep {
            Sweep::Grid { .. } => {
                let chained = spec.chained();
                spec.grid_points()
                    .into_iter()
                    .map(|p| NewPoint {
                        index: p.index as u32,
                        job_id: (!chained || p.index == 0).then(new_id),
                        values: p.values,
                        warm_start_job_id: None,
                        start: None,
                    })
                    .collect()
            }
            Sweep::Threshold(t) => vec![NewPoint {
                index: 0,
                values: vec![(t.path.clone(), t.start)],
                job_id: Some(new_id()),
                warm_start_job_id: None,
                start: Some(Start::Guess),
            }],
        };
        let cases: Vec<(&str, u32, JobCase)> = points
            .iter()
            .filter_map(|p| {
                // A case that no longer passes is recorded failed by the reconcile.
                let case = point_case(spec, &p.values).ok()?;
                Some((p.job_id.as_deref()?, p.index, case))
            })
            .collect();
        let jobs: Vec<NewJob<'_>> = cases
            .iter()
            .map(|(job_id, index, case)| NewJob {
                id: job_id,
                case,
                owner,
                idempotency_key: None,
                study: Some((&id, *index)),
            })
            .collect();
        self.inner
            .store
            .insert_study(&id, spec, owner, &points, &jobs, &self.inner.limits)
            .await?;
        self.inner.queue.wake();
        info!(study_id = %id, kind = spec.kind().as_str(), points = points.len(), name = %spec.name, "study created");
        self.reconcile(&id).await?;
        Ok(id)
    }

    /// Cancel a study on behalf of `actor` (recorded in the study's history
    /// and in that of each child job it stops): queued points are cancelled
    /// all at once ([`Store::cancel_study_queue`]), running ones told to
    /// stop, finished ones stay.
    pub async fn cancel(&self, id: &str, actor: &str) -> Result<StudyCancel, StoreError> {
        let _g = self.inner.lock.lock().await;
        self.inner
            .shared
            .run(&self.inner.store, self.cancel_locked(id, actor))
            .await
    }

    async fn cancel_locked(&self, id: &str, actor: &str) -> Result<StudyCancel, StoreError> {
        let store = &self.inner.store;
        let Some(st) = store.study(id).await? else {
            return Ok(StudyCancel::NotFound);
        };
        if st.status.is_terminal() {
            return Ok(StudyCancel::AlreadyFinished(st.status));
        }
        store
            .record(ResourceKind::Study, id, actor, Action::Cancel, None)
            .await?;
        let points = store.study_points(id).await?;
        let closed = store.cancel_study_queue(id, actor, &points).await?;
        // What is left runs (or ran, or was claimed meanwhile): stop each
        // where it runs, and take in what ended.
        let left: Vec<&PointRecord> = points
            .iter()
            .filter(|p| !p.is_final() && !closed.points.contains(&p.index))
            .collect();
        for p in &left {
            let jobs = [(&p.job_id, p.job_status), (&p.retry_job_id, p.retry_status)];
            for (job_id, status) in jobs {
                let (Some(job_id), Some(status)) = (job_id, status) else {
                    continue;
                };
                if status.is_terminal() || closed.jobs.contains(job_id) {
                    continue;
                }
                store
                    .record(ResourceKind::Job, job_id, actor, Action::Cancel, None)
                    .await?;
                cancel_anywhere(&self.inner.queue, store, job_id).await?;
            }
        }
        if !left.is_empty() {
            self.take_in(&st, false).await?;
        }
        store
            .set_study_status(id, StudyStatus::Cancelled, None)
            .await?;
        info!(study_id = %id, queued_jobs_cancelled = closed.jobs.len(),
            points_closed = closed.points.len(), "study cancelled");
        self.changed(id);
        Ok(StudyCancel::Cancelled)
    }

    /// Record every point whose job has ended; returns whether any was.
    /// With `schedule_retries`, a chained point that did not converge from
    /// its predecessor's answer first gets its retry from the guess, and is
    /// recorded once that ends (docs/studies.md, "Grid").
    async fn take_in(&self, st: &StudyRecord, schedule_retries: bool) -> Result<bool, StoreError> {
        let store = &self.inner.store;
        let mut any = false;
        for p in store.study_points(&st.id).await? {
            if p.is_final() {
                continue;
            }
            let (Some(job_id), Some(status)) = (&p.job_id, p.job_status) else {
                continue;
            };
            if !status.is_terminal() {
                continue;
            }
            let retried = st.spec.chained() && p.warm_start_job_id.is_some() && needs_retry(status);
            let row = match (&p.retry_job_id, p.retry_status) {
                (None, _) if retried && schedule_retries => {
                    let retry_id = new_id();
                    store.assign_retry(&st.id, p.index, &retry_id).await?;
                    self.create_job(st, p.index, &p.values, &retry_id, None)
                        .await?;
                    any = true;
                    continue;
                }
                // Its job is still to be created (a crash in between), or
                // still running; a closed study reports the warm attempt.
                (Some(_), None) if schedule_retries => continue,
                (Some(_), None) => self.finished_row(st, &p, job_id, status).await?,
                (Some(_), Some(s)) if !s.is_terminal() => continue,
                (Some(retry_id), Some(retry_status)) => {
                    let warm = self.finished_row(st, &p, job_id, status).await?;
                    let retry = self.finished_row(st, &p, retry_id, retry_status).await?;
                    let (warm_wall_s, retry_wall_s) = (warm.wall_s, retry.wall_s);
                    let kept = kept_attempt(
                        (warm.status, score(&st.spec, &warm)),
                        (retry.status, score(&st.spec, &retry)),
                    );
                    let mut row = match kept {
                        Start::Guess => PointRow {
                            job_id: Some(retry_id.clone()),
                            ..retry
                        },
                        Start::Warm => warm,
                    };
                    row.start = Some(kept);
                    row.retry_job_id = Some(retry_id.clone());
                    // The point cost both attempts, whichever it reports.
                    row.wall_s = total_wall_s(warm_wall_s, retry_wall_s);
                    row
                }
                _ => self.finished_row(st, &p, job_id, status).await?,
            };
            store.record_point(&st.id, &row).await?;
            any = true;
        }
        Ok(any)
    }

    async fn finished_row(
        &self,
        st: &StudyRecord,
        p: &PointRecord,
        job_id: &str,
        status: JobStatus,
    ) -> Result<PointRow, StoreError> {
        let st_is_entry = st.spec.base_case.entry_3dof().is_some();
        let store = &self.inner.store;
        let summary = store.result_summary(job_id).await?;
        let wall_s = store.job_wall_s(job_id).await?;
        let f = |v: &Value| v.as_f64().filter(|x| x.is_finite());
        let mut row = PointRow {
            status,
            wall_s,
            ..p.row()
        };
        if let Some(s) = summary {
            row.iterations = s["iterations"].as_u64().and_then(|i| u32::try_from(i).ok());
            row.max_q_pa = f(&s["max_q_pa"]);
            if st_is_entry {
                // An entry_3dof result: an objective, no mass or design.
                row.objective_value = f(&s["objective_value"]);
                row.mass_kg = None;
                row.design = None;
            } else {
                row.mass_kg = f(&s["mass_kg"]["total"]);
                row.design = Some(DesignRow {
                    cone_half_angle_deg: f(&s["design"]["cone_half_angle_deg"]),
                    parachute_diameter_m: f(&s["design"]["parachute_diameter_m"]),
                    switch_time_s: f(&s["design"]["switch_time_s"]),
                });
            }
        }
        Ok(row)
    }

    /// Insert the job of a point that has a job id but no job, if the queue
    /// admits it; returns whether it was inserted. A point the queue has no
    /// room for keeps its job id and waits: a later reconcile (each job
    /// status change, and every [`RECONCILE_PERIOD`]) tries again.
    async fn create_job(
        &self,
        st: &StudyRecord,
        index: u32,
        values: &[(String, f64)],
        job_id: &str,
        warm: Option<&str>,
    ) -> Result<bool, StoreError> {
        let case = match point_case(&st.spec, values) {
            Ok(c) => c,
            Err(e) => {
                // Validated at submission; a stored spec that no longer passes is a bug.
                warn!(study_id = %st.id, index, error = %e, "point case invalid");
                let row = PointRow::failed(index, values);
                self.inner.store.record_point(&st.id, &row).await?;
                return Ok(true);
            }
        };
        let case = match (case, warm) {
            (JobCase::Planar(mut c), _) => {
                c.warm_start = warm.map(|w| WarmStartSpec {
                    job_id: w.to_string(),
                });
                JobCase::Planar(c)
            }
            (JobCase::Entry3dof(c), Some(w)) => {
                JobCase::Entry3dof(self.chained_entry_case(st, index, &c, w).await.unwrap_or(c))
            }
            (c, None) => c,
        };
        let job = NewJob {
            id: job_id,
            case: &case,
            owner: &st.owner,
            idempotency_key: None,
            study: Some((&st.id, index)),
        };
        match self
            .inner
            .store
            .insert_queued(&job, &self.inner.limits)
            .await
        {
            Ok(()) => {}
            Err(StoreError::Refused(r)) => {
                debug!(study_id = %st.id, index, job_id, refusal = %r, "study point waits for room in the queue");
                return Ok(false);
            }
            Err(e) => return Err(e),
        }
        self.inner.queue.wake();
        info!(study_id = %st.id, index, job_id, warm = warm.is_some(), "study point queued");
        Ok(true)
    }

    /// An `entry_3dof` point's case starting from the controls of the job
    /// `warm` (its predecessor); `None` (the point starts from its own
    /// guess) if that job has no result to start from.
    async fn chained_entry_case(
        &self,
        st: &StudyRecord,
        index: u32,
        case: &Entry3dofCase,
        warm: &str,
    ) -> Option<Entry3dofCase> {
        let text = match self.inner.store.result_json(warm).await {
            Ok(Some(t)) => t,
            Ok(None) => return None,
            Err(e) => {
                warn!(study_id = %st.id, index, warm, error = %e, "predecessor's result unreadable");
                return None;
            }
        };
        let previous: EntryResult = match serde_json::from_str(&text) {
            Ok(r) => r,
            Err(e) => {
                warn!(study_id = %st.id, index, warm, error = %e, "predecessor's result is no entry_3dof result");
                return None;
            }
        };
        entry::chained_case(case, &previous)
    }

    /// Advance one study from what is stored (idempotent). Call under the lock.
    async fn reconcile(&self, id: &str) -> Result<(), StoreError> {
        let store = &self.inner.store;
        let Some(st) = store.study(id).await? else {
            return Ok(());
        };
        let mut changed = self.take_in(&st, !st.status.is_terminal()).await?;
        if st.status.is_terminal() {
            if changed {
                self.changed(id);
            }
            return Ok(());
        }
        let mut points = store.study_points(id).await?;
        // Points scheduled but whose job is missing (waiting for room in the
        // queue, or a crash in between): create it.
        for p in &points {
            if let (Some(job_id), None, false) = (&p.job_id, &p.job_status, p.is_final()) {
                changed |= self
                    .create_job(
                        &st,
                        p.index,
                        &p.values,
                        job_id,
                        p.warm_start_job_id.as_deref(),
                    )
                    .await?;
            }
            if let (Some(retry_id), None, false) = (&p.retry_job_id, &p.retry_status, p.is_final())
            {
                changed |= self
                    .create_job(&st, p.index, &p.values, retry_id, None)
                    .await?;
            }
        }
        let started = points
            .iter()
            .any(|p| p.is_final() || p.job_status.is_some_and(|s| s != JobStatus::Queued));
        if started && st.status == StudyStatus::Queued {
            store
                .set_study_status(id, StudyStatus::Running, None)
                .await?;
            changed = true;
        }
        let finished = match &st.spec.sweep {
            Sweep::Grid { .. } => {
                if st.spec.chained()
                    && let Some(pos) = points.iter().position(|p| p.job_id.is_none())
                {
                    let due = pos == 0 || points[pos - 1].is_final();
                    if due {
                        let prev = pos.checked_sub(1).map(|i| &points[i]);
                        let warm = prev
                            .filter(|p| p.status().is_success())
                            .and_then(|p| p.kept_job_id().map(str::to_string));
                        let job_id = new_id();
                        store
                            .assign_point(id, points[pos].index, &job_id, warm.as_deref())
                            .await?;
                        let (index, values) = (points[pos].index, points[pos].values.clone());
                        self.create_job(&st, index, &values, &job_id, warm.as_deref())
                            .await?;
                        changed = true;
                        points = store.study_points(id).await?;
                    }
                }
                points.iter().all(PointRecord::is_final)
            }
            Sweep::Threshold(t) => {
                if points.iter().all(PointRecord::is_final) {
                    let mut search = ThresholdSearch::new(t.clone());
                    for p in &points {
                        let value = p.values.first().map_or(t.start, |v| v.1);
                        let from = p.warm_start_job_id.as_ref().and_then(|w| {
                            points
                                .iter()
                                .position(|q| q.job_id.as_deref() == Some(w.as_str()))
                        });
                        let a = Attempt {
                            value,
                            start: p.start.unwrap_or(Start::Guess),
                            from,
                        };
                        search.record(a, p.status().is_success(), p.status());
                    }
                    let job_of = |i: usize| points.get(i).and_then(|p| p.job_id.clone());
                    match search.next() {
                        Next::Done(o) => {
                            let tj = threshold_json(&o, job_of);
                            store
                                .set_study_status(id, StudyStatus::Finished, Some(&tj))
                                .await?;
                            info!(study_id = %id, threshold = %tj, "threshold search ended");
                            self.changed(id);
                            return Ok(());
                        }
                        Next::Run(a) => {
                            let tj = threshold_json(&search.outcome(), job_of);
                            store.set_threshold(id, &tj).await?;
                            let warm = match a.start {
                                Start::Warm => a.from.and_then(&job_of),
                                Start::Guess => None,
                            };
                            let index = points.len() as u32;
                            let job_id = new_id();
                            let values = vec![(t.path.clone(), a.value)];
                            store
                                .insert_point(
                                    id,
                                    &NewPoint {
                                        index,
                                        values: values.clone(),
                                        job_id: Some(job_id.clone()),
                                        warm_start_job_id: warm.clone(),
                                        start: Some(if warm.is_some() {
                                            Start::Warm
                                        } else {
                                            Start::Guess
                                        }),
                                    },
                                )
                                .await?;
                            self.create_job(&st, index, &values, &job_id, warm.as_deref())
                                .await?;
                            changed = true;
                        }
                    }
                }
                false
            }
        };
        if finished {
            store
                .set_study_status(id, StudyStatus::Finished, None)
                .await?;
            info!(study_id = %id, "study finished");
            changed = true;
        }
        if changed {
            self.changed(id);
        }
        Ok(())
    }

    /// Ask the coordinator to reconcile soon.
    pub fn kick(&self) {
        self.inner.notify.notify_one();
    }
}

/// The wall time of a point's attempts together: the sum of those known.
fn total_wall_s(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (None, None) => None,
        _ => Some(a.unwrap_or(0.0) + b.unwrap_or(0.0)),
    }
}
