//! Events and their ids.
//!
//! SSE event ids are derived from the database, so they survive restarts
//! and are the same on every node: with `n` the number of the job's next
//! iteration (one past the last stored), a `queued` transition gets `4n`,
//! `running` `4n+1`, a final status `4n+2`, the `done` event `4n+3`, and
//! the progress event of iteration `i` `4i+3`.

use std::sync::Arc;

use serde_json::Value;

use crate::result::ProgressEvent;
use crate::status::JobStatus;

/// SSE event id of the progress event of iteration `i`.
pub fn progress_event_id(iteration: u32) -> u64 {
    4 * iteration as u64 + 3
}

/// SSE event id of the `done` event of a job whose next iteration would be `next`.
pub fn done_event_id(next: u32) -> u64 {
    4 * next as u64 + 3
}

/// SSE event id of a transition to `status` of a job whose next iteration would be `next`.
pub fn transition_event_id(next: u32, status: JobStatus) -> u64 {
    let k = match status {
        JobStatus::Queued => 0,
        JobStatus::Running => 1,
        _ => 2,
    };
    4 * next as u64 + k
}

/// The smallest iteration whose progress event id exceeds `event_id`.
pub fn first_iteration_after_event(event_id: u64) -> u32 {
    if event_id < 3 {
        0
    } else {
        u32::try_from((event_id - 3) / 4 + 1).unwrap_or(u32::MAX)
    }
}

/// What the store publishes after a commit.
#[derive(Debug, Clone)]
pub enum EventKind {
    Progress(Arc<ProgressEvent>),
    Status {
        status: JobStatus,
        /// For a final status: the result without its trajectory (or null).
        result_summary: Option<Arc<Value>>,
        /// For a final status: the id of the `done` event.
        done_id: Option<u64>,
    },
}

#[derive(Debug, Clone)]
pub struct StoreEvent {
    pub job_id: Arc<str>,
    pub event_id: u64,
    pub kind: EventKind,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn event_ids_are_ordered() {
        use JobStatus::*;
        assert!(transition_event_id(0, Queued) < transition_event_id(0, Running));
        assert!(transition_event_id(0, Running) < progress_event_id(0));
        assert!(progress_event_id(0) < transition_event_id(1, Converged));
        assert!(progress_event_id(4) < transition_event_id(5, Queued));
        assert!(transition_event_id(5, Cancelled) < done_event_id(5));
        for k in 0..40u64 {
            let first = first_iteration_after_event(k);
            assert!(progress_event_id(first) > k);
            if first > 0 {
                assert!(progress_event_id(first - 1) <= k);
            }
        }
    }
}
