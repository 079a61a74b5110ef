//! Why a solve stopped (argmin's `TerminationReason`): every termination is
//! named here, with the status it earns and the reason a user reads.

use std::time::Duration;

use super::problem::Refusal;
use crate::result::SolveStatus;
use crate::simulator::SimError;

#[derive(Debug, Clone)]
pub enum Stop {
    /// Gamma, the entry constraints and any Q bound met.
    Converged,
    Cancelled,
    /// The wall-clock limit ran out; `feasible`: the entry constraints were met.
    TimeLimit {
        limit: Duration,
        feasible: bool,
    },
    IterationLimit {
        feasible: bool,
    },
    /// The objective changed less than `kg` over `iterations`.
    CostStalled {
        kg: f64,
        iterations: u32,
    },
    /// No cost step improved (the constraints were met).
    StepSearchFailed(Option<Refusal>),
    /// No constraint step reduced the violation.
    ConstraintsStuck(Option<Refusal>),
    /// The controls cannot move the entry state.
    SingularJacobian,
    /// The augmented Lagrangian's multipliers grow while the Q excess does not
    /// fall: the bound cannot be met.
    QBoundUnreachable {
        q_max_pa: f64,
        lowest_peak_q_pa: f64,
    },
}

fn refusal_text(r: &Option<Refusal>) -> String {
    match r {
        Some(Refusal::Model(e)) => format!("every trial step left the model: {e}"),
        _ => "no trial step improved".into(),
    }
}

impl Stop {
    pub fn status(&self) -> SolveStatus {
        match self {
            Stop::Converged => SolveStatus::Converged,
            Stop::Cancelled => SolveStatus::Cancelled,
            Stop::TimeLimit { feasible, .. } | Stop::IterationLimit { feasible } => {
                if *feasible {
                    SolveStatus::Stalled
                } else {
                    SolveStatus::Infeasible
                }
            }
            Stop::CostStalled { .. } | Stop::StepSearchFailed(_) => SolveStatus::Stalled,
            Stop::ConstraintsStuck(r) => match r {
                Some(Refusal::Model(SimError::NonFinite { .. })) => SolveStatus::Diverged,
                Some(Refusal::Model(_)) => SolveStatus::OutOfModel,
                _ => SolveStatus::Infeasible,
            },
            Stop::SingularJacobian => SolveStatus::Failed,
            Stop::QBoundUnreachable { .. } => SolveStatus::Infeasible,
        }
    }

    pub fn reason(&self) -> String {
        match self {
            Stop::Converged => "gamma and constraint tolerance met".into(),
            Stop::Cancelled => "cancelled by request".into(),
            Stop::TimeLimit { limit, .. } => {
                format!("wall-clock limit of {} s reached", limit.as_secs_f64())
            }
            Stop::IterationLimit { feasible: true } => {
                "iteration limit reached with the constraints met".into()
            }
            Stop::IterationLimit { feasible: false } => {
                "iteration limit reached with the constraints not met".into()
            }
            Stop::CostStalled { kg, iterations } => {
                format!("cost changed less than {kg} kg over {iterations} iterations")
            }
            Stop::StepSearchFailed(r) => format!("step search failed: {}", refusal_text(r)),
            Stop::ConstraintsStuck(r) => match r {
                Some(Refusal::Model(_)) => refusal_text(r),
                _ => format!(
                    "constraint violation cannot be reduced: {}",
                    refusal_text(r)
                ),
            },
            Stop::SingularJacobian => {
                "the constraint Jacobian is singular: the controls cannot move the entry state"
                    .into()
            }
            Stop::QBoundUnreachable {
                q_max_pa,
                lowest_peak_q_pa,
            } => format!(
                "the dynamic-pressure bound {q_max_pa} Pa cannot be met: the multipliers grow \
                 while the peak stays at {lowest_peak_q_pa:.1} Pa (the lowest peak reached)"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stop_has_a_status_and_a_reason() {
        let stops = [
            (Stop::Converged, SolveStatus::Converged),
            (Stop::Cancelled, SolveStatus::Cancelled),
            (
                Stop::TimeLimit {
                    limit: Duration::from_secs(3),
                    feasible: true,
                },
                SolveStatus::Stalled,
            ),
            (
                Stop::IterationLimit { feasible: false },
                SolveStatus::Infeasible,
            ),
            (
                Stop::ConstraintsStuck(Some(Refusal::Model(SimError::NonFinite { t_s: -1.0 }))),
                SolveStatus::Diverged,
            ),
            (
                Stop::ConstraintsStuck(Some(Refusal::Model(SimError::AltitudeOutOfModel {
                    t_s: -1.0,
                    y_m: -3.0,
                }))),
                SolveStatus::OutOfModel,
            ),
            (Stop::ConstraintsStuck(None), SolveStatus::Infeasible),
            (Stop::SingularJacobian, SolveStatus::Failed),
            (
                Stop::QBoundUnreachable {
                    q_max_pa: 350.0,
                    lowest_peak_q_pa: 376.8,
                },
                SolveStatus::Infeasible,
            ),
        ];
        for (stop, status) in stops {
            assert_eq!(stop.status(), status, "{stop:?}");
            assert!(!stop.reason().is_empty());
        }
        let r = Stop::QBoundUnreachable {
            q_max_pa: 350.0,
            lowest_peak_q_pa: 376.8,
        }
        .reason();
        assert!(r.contains("cannot be met") && r.contains("376.8"), "{r}");
    }
}
