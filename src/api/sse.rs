//! `GET /v1/jobs/{id}/events`: server-sent progress.
//!
//! Each stream subscribes to the store's broadcast first, then reads the
//! database (snapshot, or replay after `Last-Event-ID`), then follows live
//! events, dropping any whose id it has already sent. The store publishes an
//! event only after committing it, so nothing falls between the two.
//! Progress is coalesced (latest wins) to one event per `coalesce` period.
//!
//! On PostgreSQL a job may run on another node (docs/scale.md): its events
//! reach this node as *pokes* (the job id of a `NOTIFY`), and every few
//! seconds anyway (the fallback for a lost notification). Either marks the
//! stream stale; at the next coalescing tick it catches up from the
//! database: the transitions after the last event it sent and the latest
//! iteration. Event ids come from the rows, so they are the same on every
//! node, and the last-sent filter drops anything already sent.

use std::convert::Infallible;
use std::sync::Arc;
use std::time::Duration;

use axum::extract::{Path, State};
use axum::http::HeaderMap;
use axum::response::sse::{Event, KeepAlive, Sse};
use futures::Stream;
use futures::StreamExt;
use serde_json::{Value, json};
use tokio::sync::broadcast::error::RecvError;
use tokio::sync::{broadcast, mpsc};
use tokio_stream::wrappers::ReceiverStream;
use tokio_util::sync::CancellationToken;
use tracing::{Instrument, debug, info_span, warn};

use super::AppState;
use super::error::ApiError;
use crate::result::ProgressEvent;
use crate::status::SseEvent;
use crate::store::listen::ANY_JOB;
use crate::store::{
    EventKind, JobStatus, Store, StoreError, StoreEvent, first_iteration_after_event,
    progress_event_id,
};

const REPLAY_PAGE: u32 = 1000;

/// `GET /v1/jobs/{id}/events`
pub async fn events(
    State(state): State<AppState>,
    Path(id): Path<String>,
    headers: HeaderMap,
) -> Result<Sse<impl Stream<Item = Result<Event, Infallible>>>, ApiError> {
    // An id this server never sent is a client error, not "start afresh".
    let last_event_id = match headers.get("last-event-id") {
        None => None,
        Some(v) => Some(
            v.to_str()
                .ok()
                .and_then(|s| s.trim().parse::<u64>().ok())
                .ok_or_else(|| ApiError::BadHeader {
                    field: "Last-Event-ID".into(),
                    message: "must be an event id (a non-negative integer)".into(),
                })?,
        ),
    };
    // Subscribe before anything is read from the database.
    let sub = state.store.subscribe();
    let pokes = state.store.subscribe_pokes();
    if state.store.job(&id).await?.is_none() {
        return Err(ApiError::JobNotFound(id));
    }
    let (tx, rx) = mpsc::channel::<Event>(256);
    let stream_state = StreamTask {
        store: state.store.clone(),
        id: id.clone(),
        tx,
        last_sent: last_event_id,
        pending: None,
        coalesce: state.config.sse_coalesce,
        shared: state.store.is_shared(),
    };
    let token = state.shutdown.clone();
    let span = info_span!("sse", job_id = %id, last_event_id);
    tokio::spawn(
        async move {
            if let Err(e) = stream_state.run(sub, pokes, last_event_id, token).await {
                warn!(error = %e, "event stream ended on a storage error");
            }
        }
        .instrument(span),
    );
    let stream = ReceiverStream::new(rx)
        .map(Ok::<_, Infallible>)
        .take_until(state.shutdown.clone().cancelled_owned());
    Ok(Sse::new(stream).keep_alive(KeepAlive::new().interval(state.config.keepalive)))
}

struct StreamTask {
    store: Store,
    id: String,
    tx: mpsc::Sender<Event>,
    last_sent: Option<u64>,
    pending: Option<(u64, Arc<ProgressEvent>)>,
    coalesce: Duration,
    /// Whether other nodes write (PostgreSQL): then also follow pokes and poll.
    shared: bool,
}

/// How often a stream on a shared database reads the database anyway, in
/// case a notification was lost.
const SHARED_POLL: Duration = Duration::from_secs(2);

/// The client went away.
struct Gone;

enum Flow {
    Continue,
    Finished,
}

impl StreamTask {
    async fn send(&mut self, id: u64, name: SseEvent, data: String) -> Result<(), Gone> {
        let ev = Event::default()
            .id(id.to_string())
            .event(name.as_str())
            .data(data);
        self.tx.send(ev).await.map_err(|_| Gone)?;
        self.last_sent = Some(self.last_sent.map_or(id, |l| l.max(id)));
        Ok(())
    }

    fn seen(&self, id: u64) -> bool {
        self.last_sent.is_some_and(|l| id <= l)
    }

    async fn send_progress(&mut self, id: u64, p: &ProgressEvent) -> Result<(), Gone> {
        let data = serde_json::to_string(p).unwrap_or_else(|_| "{}".into());
        self.send(id, SseEvent::Progress, data).await
    }

    async fn send_status(&mut self, id: u64, status: JobStatus) -> Result<(), Gone> {
        self.send(
            id,
            SseEvent::Status,
            json!({ "status": status }).to_string(),
        )
        .await
    }

    async fn send_done(
        &mut self,
        id: u64,
        status: JobStatus,
        summary: Option<&Value>,
    ) -> Result<(), Gone> {
        let data = json!({"status": status, "result_summary": summary}).to_string();
        self.send(id, SseEvent::Done, data).await
    }

    async fn flush(&mut self) -> Result<(), Gone> {
        if let Some((id, p)) = self.pending.take()
            && !self.seen(id)
        {
            self.send_progress(id, &p).await?;
        }
        Ok(())
    }

    /// After the stored events: `done` (with the stored result summary) if
    /// the last transition ended the job.
    async fn done_if_over(&mut self, last: Option<(u64, JobStatus)>) -> Result<Flow, StoreError> {
        match last {
            Some((final_id, status)) if status.is_terminal() => {
                let summary = self.store.result_summary(&self.id).await?;
                let _ = self.send_done(final_id + 1, status, summary.as_ref()).await;
                Ok(Flow::Finished)
            }
            _ => Ok(Flow::Continue),
        }
    }

    /// Fresh client: current status and latest progress, then `done` if over.
    async fn snapshot(&mut self) -> Result<Flow, StoreError> {
        // The iteration first: a transition committed after it has a larger
        // id, so the pair never hides one (see `catch_up`).
        let last_p = self.store.last_iteration(&self.id).await?;
        let last_t = self.store.last_transition(&self.id).await?;
        let mut items: Vec<(u64, Option<JobStatus>, Option<ProgressEvent>)> = Vec::new();
        if let Some(t) = &last_t {
            items.push((t.event_id, Some(t.status), None));
        }
        if let Some(p) = last_p {
            items.push((progress_event_id(p.iteration), None, Some(p)));
        }
        items.sort_by_key(|i| i.0);
        for (id, status, progress) in items {
            let r = match (status, progress) {
                (Some(s), _) => self.send_status(id, s).await,
                (None, Some(p)) => self.send_progress(id, &p).await,
                _ => Ok(()),
            };
            if r.is_err() {
                return Ok(Flow::Finished);
            }
        }
        self.done_if_over(last_t.map(|t| (t.event_id, t.status)))
            .await
    }

    /// Follow writes made on other nodes: the latest stored iteration (read
    /// first), then every transition after the last event sent; in id order,
    /// then `done` if over. Reading the iteration first keeps this gap-free:
    /// a transition committed after that read has an id above it.
    async fn catch_up(&mut self) -> Result<Flow, StoreError> {
        let Some(after) = self.last_sent else {
            return self.snapshot().await;
        };
        let last_p = self.store.last_iteration(&self.id).await?;
        let transitions = self.store.transitions(&self.id, Some(after)).await?;
        let mut progress = last_p
            .map(|p| (progress_event_id(p.iteration), p))
            .filter(|(pid, _)| *pid > after);
        for t in &transitions {
            if let Some((pid, p)) = progress.take_if(|(pid, _)| *pid < t.event_id)
                && self.send_progress(pid, &p).await.is_err()
            {
                return Ok(Flow::Finished);
            }
            if self.send_status(t.event_id, t.status).await.is_err() {
                return Ok(Flow::Finished);
            }
        }
        if let Some((pid, p)) = progress {
            // A coalesced progress still pending is dropped by `flush` if older.
            if self.send_progress(pid, &p).await.is_err() {
                return Ok(Flow::Finished);
            }
        }
        let last = transitions.last().map(|t| (t.event_id, t.status));
        self.done_if_over(last).await
    }

    /// Resume: every stored event after `after`, in id order, then `done` if over.
    async fn replay(&mut self, after: u64) -> Result<Flow, StoreError> {
        let transitions = self.store.transitions(&self.id, None).await?;
        let mut pending_t: std::collections::VecDeque<_> = transitions
            .iter()
            .filter(|t| t.event_id > after)
            .cloned()
            .collect();
        let first = first_iteration_after_event(after);
        let mut cursor: Option<u32> = first.checked_sub(1);
        loop {
            let page = self.store.iterations(&self.id, cursor, REPLAY_PAGE).await?;
            for p in &page {
                let pid = progress_event_id(p.iteration);
                while let Some(t) = pending_t.front().filter(|t| t.event_id < pid) {
                    let (tid, ts) = (t.event_id, t.status);
                    pending_t.pop_front();
                    if self.send_status(tid, ts).await.is_err() {
                        return Ok(Flow::Finished);
                    }
                }
                if !self.seen(pid) && self.send_progress(pid, p).await.is_err() {
                    return Ok(Flow::Finished);
                }
            }
            if (page.len() as u32) < REPLAY_PAGE {
                break;
            }
            cursor = page.last().map(|p| p.iteration);
        }
        while let Some(t) = pending_t.pop_front() {
            if !self.seen(t.event_id) && self.send_status(t.event_id, t.status).await.is_err() {
                return Ok(Flow::Finished);
            }
        }
        let last = transitions.last().map(|t| (t.event_id, t.status));
        self.done_if_over(last).await
    }

    async fn run(
        mut self,
        mut sub: broadcast::Receiver<StoreEvent>,
        mut pokes: broadcast::Receiver<Arc<str>>,
        last_event_id: Option<u64>,
        token: CancellationToken,
    ) -> Result<(), StoreError> {
        let flow = match last_event_id {
            Some(k) => self.replay(k).await?,
            None => self.snapshot().await?,
        };
        if let Flow::Finished = flow {
            return Ok(());
        }
        let mut ticker = tokio::time::interval(self.coalesce);
        ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        let mut poll = tokio::time::interval(SHARED_POLL);
        poll.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        // Events may have been committed elsewhere since the last read.
        let mut stale = false;
        loop {
            tokio::select! {
                _ = token.cancelled() => return Ok(()),
                _ = self.tx.closed() => return Ok(()),
                _ = ticker.tick() => {
                    if self.flush().await.is_err() {
                        return Ok(());
                    }
                    if stale {
                        stale = false;
                        if let Flow::Finished = self.catch_up().await? {
                            return Ok(());
                        }
                    }
                }
                _ = poll.tick(), if self.shared => stale = true,
                r = pokes.recv(), if self.shared => match r {
                    Ok(job) => {
                        if *job == *self.id || &*job == ANY_JOB {
                            stale = true;
                        }
                    }
                    Err(RecvError::Lagged(_)) => stale = true,
                    Err(RecvError::Closed) => self.shared = false,
                },
                r = sub.recv() => match r {
                    Ok(ev) => {
                        if *ev.job_id != *self.id || self.seen(ev.event_id) {
                            continue;
                        }
                        match ev.kind {
                            EventKind::Progress(p) => self.pending = Some((ev.event_id, p)),
                            EventKind::Status { status, result_summary, done_id } => {
                                if self.flush().await.is_err()
                                    || self.send_status(ev.event_id, status).await.is_err()
                                {
                                    return Ok(());
                                }
                                if status.is_terminal() {
                                    let done = done_id.unwrap_or(ev.event_id + 1);
                                    let _ = self.send_done(done, status, result_summary.as_deref()).await;
                                    return Ok(());
                                }
                            }
                        }
                    }
                    Err(RecvError::Lagged(n)) => {
                        debug!(skipped = n, "broadcast lagged; replaying from the database");
                        self.pending = None;
                        let after = self.last_sent.unwrap_or(0);
                        let flow = if self.last_sent.is_some() {
                            self.replay(after).await?
                        } else {
                            self.snapshot().await?
                        };
                        if let Flow::Finished = flow {
                            return Ok(());
                        }
                    }
                    Err(RecvError::Closed) => return Ok(()),
                }
            }
        }
    }
}
