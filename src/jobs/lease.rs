//! The node's lease task (docs/scale.md, "Claiming and leases"): every
//! heartbeat it renews the lease of each run this node holds, stops a run
//! whose lease does not hold any more, and cancels one another node asked
//! to cancel; then it re-queues the jobs whose lease expired anywhere (their
//! node died), wakes this node's workers to take them, and cancels the
//! expired ones whose cancel was requested. It never holds a transaction
//! across the period.

use std::sync::Arc;
use std::time::Duration;

use tracing::{info, warn};

use super::{CancelOutcome, JobQueue};
use crate::status::JobStatus;
use crate::store::{Renewal, Store};

/// How a node claims and keeps jobs (docs/scale.md); `serve` and `worker`.
#[derive(Debug, Clone, clap::Args)]
pub struct LeaseArgs {
    /// This node's id in `lease_owner` [default: HOST-PID-RANDOM].
    #[arg(long, env = "EDLOPT_NODE_ID")]
    pub node_id: Option<String>,
    /// Seconds a claimed job stays this node's without a renewal; after
    /// that (the node died) any node re-queues it.
    #[arg(long = "lease-s", env = "EDLOPT_LEASE_S", default_value_t = crate::jobs::lease::DEFAULT_LEASE_S)]
    pub lease_s: u64,
    /// Seconds between lease renewals (kept at most half the lease).
    #[arg(long = "heartbeat-s", env = "EDLOPT_HEARTBEAT_S", default_value_t = crate::jobs::lease::DEFAULT_HEARTBEAT_S)]
    pub heartbeat_s: u64,
}

impl LeaseArgs {
    pub fn config(&self) -> LeaseConfig {
        LeaseConfig::new(self.node_id.clone(), self.lease_s, self.heartbeat_s)
    }
}

/// How this node claims and keeps jobs.
#[derive(Debug, Clone)]
pub struct LeaseConfig {
    /// This node's id, stored as `lease_owner` on the jobs it runs.
    pub node: Arc<str>,
    /// How long a claim or a renewal holds.
    pub ttl: Duration,
    /// How often leases are renewed and expired ones re-queued.
    pub heartbeat: Duration,
    /// How often an idle worker looks for queued jobs without a wake-up.
    pub poll: Duration,
}

/// Lease defaults (SCALE contract in docs/scale.md): 30 s, renewed every 10 s.
pub const DEFAULT_LEASE_S: u64 = 30;
pub const DEFAULT_HEARTBEAT_S: u64 = 10;
/// Idle workers look for jobs queued on other nodes this often.
pub const DEFAULT_POLL: Duration = Duration::from_millis(500);

impl LeaseConfig {
    /// `node` (or a fresh id when `None`), lease `ttl_s`, heartbeat
    /// `heartbeat_s`; the heartbeat is kept below the lease.
    pub fn new(node: Option<String>, ttl_s: u64, heartbeat_s: u64) -> LeaseConfig {
        let ttl = Duration::from_secs(ttl_s.max(1));
        let heartbeat = Duration::from_secs(heartbeat_s.max(1)).min(ttl / 2);
        LeaseConfig {
            node: node.unwrap_or_else(default_node_id).into(),
            ttl,
            heartbeat: heartbeat.max(Duration::from_millis(100)),
            poll: DEFAULT_POLL,
        }
    }
}

/// `HOST-PID-RANDOM`: unique per process, readable in `lease_owner`.
pub fn default_node_id() -> String {
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|h| h.trim().to_string())
        .ok()
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "node".into());
    let rand = uuid::Uuid::new_v4().simple().to_string();
    format!("{host}-{}-{}", std::process::id(), &rand[..8])
}

/// Renew, re-queue, repeat, until aborted.
pub(super) async fn run(queue: JobQueue, store: Store, cfg: LeaseConfig) {
    let mut tick = tokio::time::interval(cfg.heartbeat);
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let mut failing = false;
    loop {
        tick.tick().await;
        let mut ok = true;
        for lease in queue.leases() {
            match store.renew(&lease, cfg.ttl).await {
                Ok(Renewal::Held) => {}
                // The fallback for a lost cancel notification.
                Ok(Renewal::CancelRequested) => {
                    if queue.cancel(&lease.job_id) == CancelOutcome::Signalled {
                        info!(job_id = %lease.job_id, "cancel requested by another node: stopping");
                    }
                }
                Ok(Renewal::Lost) => lease.refuse(),
                Err(e) => {
                    // Kept: when the database answers again the renewal
                    // either succeeds (nobody took the job) or is refused.
                    ok = false;
                    if !failing {
                        warn!(job_id = %lease.job_id, error = %e, "cannot renew a lease; retrying");
                    }
                }
            }
        }
        match store.requeue_expired().await {
            Ok(ids) if !ids.is_empty() => {
                for id in &ids {
                    info!(job_id = %id, "lease expired (its node is gone): job re-queued");
                }
                queue.wake();
            }
            Ok(_) => {}
            Err(e) => {
                ok = false;
                if !failing {
                    warn!(error = %e, "cannot re-queue expired leases; retrying");
                }
            }
        }
        match store.expired_cancel_requests().await {
            Ok(ids) => {
                for id in &ids {
                    match store.finish(id, JobStatus::Cancelled, None).await {
                        Ok(()) => {
                            info!(job_id = %id, "cancel requested and its node is gone: cancelled")
                        }
                        Err(e) => {
                            ok = false;
                            if !failing {
                                warn!(job_id = %id, error = %e, "cannot cancel a job whose node is gone; retrying");
                            }
                        }
                    }
                }
            }
            Err(e) => {
                ok = false;
                if !failing {
                    warn!(error = %e, "cannot read expired cancel requests; retrying");
                }
            }
        }
        if failing && ok {
            info!("leases renewed again");
        }
        failing = !ok;
    }
}
