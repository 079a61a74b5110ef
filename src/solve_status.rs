//! How a solve ended: one status for every problem's result, the jobs
//! that carry it and the studies that count it.

use serde::{Deserialize, Serialize};

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SolveStatus {
    Converged,
    Stalled,
    Infeasible,
    Diverged,
    OutOfModel,
    Cancelled,
    Failed,
}

impl SolveStatus {
    pub fn as_str(self) -> &'static str {
        match self {
            SolveStatus::Converged => "converged",
            SolveStatus::Stalled => "stalled",
            SolveStatus::Infeasible => "infeasible",
            SolveStatus::Diverged => "diverged",
            SolveStatus::OutOfModel => "out_of_model",
            SolveStatus::Cancelled => "cancelled",
            SolveStatus::Failed => "failed",
        }
    }
}
