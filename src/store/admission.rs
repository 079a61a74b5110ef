//! Admission control: every job that enters the queue — a submission, or
//! a study's point — is counted against `--max-queued-jobs` and against its
//! owner's `--max-queued-per-owner`, inside the transaction that inserts it
//! (docs/service.md, "Admission"), so concurrent submitters cannot overshoot.
//!
//! SQLite has one writer (`BEGIN IMMEDIATE`): the count and the insert are
//! one step already. PostgreSQL (many nodes, read committed) serialises
//! admissions with a transaction-scoped advisory lock, taken before any row
//! lock of the transaction (so no lock-order cycle with claims or cancels,
//! which never take it); the count that follows sees every admission that
//! committed before. Work that leaves the queue (claims, cancels) needs no
//! lock: it only makes room.

use std::collections::HashMap;

use super::db::{Dialect, Tx, on_tx};
use crate::status::JobStatus;

/// The key of the admission lock ("edladm" in ASCII).
const ADMISSION_KEY: i64 = 0x6564_6c61_646d;

/// How much queued work is admitted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct QueueLimits {
    /// Most jobs queued at once, all owners together.
    pub max_queued_jobs: u64,
    /// Most jobs one owner has queued at once (`None`: no per-owner bound).
    pub max_queued_per_owner: Option<u64>,
}

impl QueueLimits {
    /// No bound (tests, tools).
    pub const UNLIMITED: QueueLimits = QueueLimits {
        max_queued_jobs: u64::MAX,
        max_queued_per_owner: None,
    };
}

/// Which bound refused the work.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Bound {
    /// `--max-queued-jobs`.
    Queue,
    /// `--max-queued-per-owner`, for this owner.
    Owner(String),
}

/// Work that was not admitted: `asked` jobs on top of `queued`, at most `max`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", self.describe())]
pub struct Refusal {
    pub bound: Bound,
    /// Jobs queued under that bound when the work was refused.
    pub queued: u64,
    /// The bound.
    pub max: u64,
    /// Jobs the refused work would have queued.
    pub asked: u64,
    /// Jobs queued in all (for a `Retry-After` estimate).
    pub queued_total: u64,
}

impl Refusal {
    /// Whether the work could never be admitted, however empty the queue.
    pub fn never_fits(&self) -> bool {
        self.asked > self.max
    }

    fn describe(&self) -> String {
        let whose = match &self.bound {
            Bound::Queue => "the queue".to_string(),
            Bound::Owner(o) => format!("owner {o:?}'s queue"),
        };
        if self.never_fits() {
            format!(
                "{} jobs at once are more than {whose} ever holds (at most {})",
                self.asked, self.max
            )
        } else {
            format!(
                "{whose} is full ({} jobs waiting, at most {}; {} more asked); retry later",
                self.queued, self.max, self.asked
            )
        }
    }
}

/// The admissions of one transaction: counts taken once, then kept up to
/// date as work is admitted, so a batch of inserts counts the queue once.
#[derive(Default)]
pub(crate) struct Admitter {
    locked: bool,
    total: Option<u64>,
    by_owner: HashMap<String, u64>,
}

impl Admitter {
    /// Admit `asked` jobs of `owner` under `limits`, inside `tx` (which then
    /// inserts them, or rolls back). `Ok(Err(_))`: refused, nothing counted.
    pub(crate) async fn admit(
        &mut self,
        tx: &mut Tx,
        owner: &str,
        asked: u64,
        limits: &QueueLimits,
    ) -> Result<Result<(), Refusal>, sqlx::Error> {
        if *limits == QueueLimits::UNLIMITED {
            return Ok(Ok(()));
        }
        self.lock(tx).await?;
        let total = match self.total {
            Some(n) => n,
            None => count_queued(tx, None).await?,
        };
        self.total = Some(total);
        let refuse = |bound, queued, max| Refusal {
            bound,
            queued,
            max,
            asked,
            queued_total: total,
        };
        if total.saturating_add(asked) > limits.max_queued_jobs {
            return Ok(Err(refuse(Bound::Queue, total, limits.max_queued_jobs)));
        }
        let mut owned = None;
        if let Some(max) = limits.max_queued_per_owner {
            let n = match self.by_owner.get(owner) {
                Some(&n) => n,
                None => count_queued(tx, Some(owner)).await?,
            };
            if n.saturating_add(asked) > max {
                self.by_owner.insert(owner.to_string(), n);
                return Ok(Err(refuse(Bound::Owner(owner.to_string()), n, max)));
            }
            owned = Some(n);
        }
        self.total = Some(total + asked);
        if let Some(n) = owned {
            self.by_owner.insert(owner.to_string(), n + asked);
        }
        Ok(Ok(()))
    }

    /// Serialise admissions across nodes until `tx` ends (PostgreSQL).
    /// Call before the transaction takes any row lock.
    pub(crate) async fn lock(&mut self, tx: &mut Tx) -> Result<(), sqlx::Error> {
        if self.locked || tx.dialect() == Dialect::Sqlite {
            return Ok(());
        }
        on_tx!(tx, c => sqlx::query("SELECT pg_advisory_xact_lock($1)")
            .bind(ADMISSION_KEY)
            .execute(&mut *c)
            .await
            .map(|_| ()))?;
        self.locked = true;
        Ok(())
    }
}

/// Jobs queued (not deleted), of `owner` or of everyone.
async fn count_queued(tx: &mut Tx, owner: Option<&str>) -> Result<u64, sqlx::Error> {
    let n: i64 = match owner {
        None => on_tx!(tx, c => sqlx::query_scalar(
            "SELECT COUNT(*) FROM jobs WHERE status = $1 AND deleted_at IS NULL",
        )
        .bind(JobStatus::Queued)
        .fetch_one(&mut *c)
        .await)?,
        Some(owner) => on_tx!(tx, c => sqlx::query_scalar(
            "SELECT COUNT(*) FROM jobs WHERE status = $1 AND deleted_at IS NULL AND owner = $2",
        )
        .bind(JobStatus::Queued)
        .bind(owner)
        .fetch_one(&mut *c)
        .await)?,
    };
    Ok(n.max(0) as u64)
}

/// A `Retry-After` (s) for a refusal: about the time `workers` workers need
/// to make room for a few jobs.
pub fn retry_after_s(refusal: &Refusal, workers: usize) -> u64 {
    (refusal.queued_total / (workers.max(1) as u64 * 50)).clamp(1, 60)
}
