//! A job's and a study's status: the vocabulary the store, the workers, the HTTP API, the
//! dashboard and studies share. Stored as text (its snake_case name), sent
//! as the same text in JSON.

use serde::{Deserialize, Serialize};

use crate::result::SolveStatus;

/// Statuses a job may have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, sqlx::Type)]
#[serde(rename_all = "snake_case")]
#[sqlx(type_name = "TEXT", rename_all = "snake_case")]
pub enum JobStatus {
    Queued,
    Running,
    Converged,
    Stalled,
    Infeasible,
    Diverged,
    OutOfModel,
    Cancelled,
    Failed,
}

impl JobStatus {
    pub const ALL: [JobStatus; 9] = [
        JobStatus::Queued,
        JobStatus::Running,
        JobStatus::Converged,
        JobStatus::Stalled,
        JobStatus::Infeasible,
        JobStatus::Diverged,
        JobStatus::OutOfModel,
        JobStatus::Cancelled,
        JobStatus::Failed,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            JobStatus::Queued => "queued",
            JobStatus::Running => "running",
            JobStatus::Converged => "converged",
            JobStatus::Stalled => "stalled",
            JobStatus::Infeasible => "infeasible",
            JobStatus::Diverged => "diverged",
            JobStatus::OutOfModel => "out_of_model",
            JobStatus::Cancelled => "cancelled",
            JobStatus::Failed => "failed",
        }
    }

    pub fn parse(s: &str) -> Option<JobStatus> {
        Self::ALL.into_iter().find(|x| x.as_str() == s)
    }

    /// Whether a job in this status is finished for good.
    pub fn is_terminal(self) -> bool {
        !matches!(self, JobStatus::Queued | JobStatus::Running)
    }

    /// Whether a point that ended so met the entry constraints (a study's success).
    pub fn is_success(self) -> bool {
        matches!(self, JobStatus::Converged | JobStatus::Stalled)
    }
}

impl From<SolveStatus> for JobStatus {
    fn from(s: SolveStatus) -> JobStatus {
        match s {
            SolveStatus::Converged => JobStatus::Converged,
            SolveStatus::Stalled => JobStatus::Stalled,
            SolveStatus::Infeasible => JobStatus::Infeasible,
            SolveStatus::Diverged => JobStatus::Diverged,
            SolveStatus::OutOfModel => JobStatus::OutOfModel,
            SolveStatus::Cancelled => JobStatus::Cancelled,
            SolveStatus::Failed => JobStatus::Failed,
        }
    }
}

impl std::fmt::Display for JobStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_as_text_and_json() {
        for s in JobStatus::ALL {
            assert_eq!(JobStatus::parse(s.as_str()), Some(s));
            assert_eq!(
                serde_json::to_value(s).unwrap(),
                serde_json::json!(s.as_str())
            );
        }
        assert_eq!(JobStatus::parse("done"), None);
        assert_eq!(
            JobStatus::from(SolveStatus::OutOfModel).as_str(),
            SolveStatus::OutOfModel.as_str()
        );
    }
}

/// A study's status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, sqlx::Type)]
#[serde(rename_all = "snake_case")]
#[sqlx(type_name = "TEXT", rename_all = "snake_case")]
pub enum StudyStatus {
    /// No point has started yet.
    Queued,
    Running,
    /// Every point ran to a final status (a threshold search: it has ended).
    Finished,
    Cancelled,
}

impl StudyStatus {
    pub const ALL: [StudyStatus; 4] = [
        StudyStatus::Queued,
        StudyStatus::Running,
        StudyStatus::Finished,
        StudyStatus::Cancelled,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            StudyStatus::Queued => "queued",
            StudyStatus::Running => "running",
            StudyStatus::Finished => "finished",
            StudyStatus::Cancelled => "cancelled",
        }
    }

    pub fn parse(s: &str) -> Option<StudyStatus> {
        Self::ALL.into_iter().find(|x| x.as_str() == s)
    }

    pub fn is_terminal(self) -> bool {
        matches!(self, StudyStatus::Finished | StudyStatus::Cancelled)
    }
}

/// The name of a server-sent event, on every stream: a job's (`status`,
/// `progress`, `done`), a study's (`status`, `point`, `done`, stored by this
/// name) and the dashboard's list (`hello`, `job`, `progress`, `resync`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SseEvent {
    /// A job's or a study's new status.
    Status,
    /// A job's latest iteration.
    Progress,
    /// The last event: the job's or study's end.
    Done,
    /// A study's point with its results row.
    Point,
    /// The dashboard list: a job changed status.
    Job,
    /// The dashboard list: the stream starts.
    Hello,
    /// The dashboard list: events were missed; reload.
    Resync,
}

impl SseEvent {
    pub fn as_str(self) -> &'static str {
        match self {
            SseEvent::Status => "status",
            SseEvent::Progress => "progress",
            SseEvent::Done => "done",
            SseEvent::Point => "point",
            SseEvent::Job => "job",
            SseEvent::Hello => "hello",
            SseEvent::Resync => "resync",
        }
    }
}
