//! Why a solve stopped (argmin's `TerminationReason`): every termination is
//! named here, with the status it earns and the reason a user reads.

use std::time::Duration;

use super::problem::Refusal;
use crate::dynamics::PathQuantity;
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
    /// The augmented Lagrangian's multipliers grow while a path bound's
    /// excess does not fall: the bound cannot be met. Its maximum and the
    /// lowest peak reached, in the quantity's unit.
    PathBoundUnreachable {
        quantity: PathQuantity,
        bound: f64,
        lowest_peak: f64,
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
            Stop::PathBoundUnreachable { .. } => SolveStatus::Infeasible,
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
            Stop::PathBoundUnreachable {
                quantity,
                bound,
                lowest_peak,
            } => {
                let (name, unit) = (quantity.describe(), quantity.unit());
                let digits = match quantity {
                    PathQuantity::DynamicPressure => 1,
                    PathQuantity::HeatRate => 0,
                    PathQuantity::Load => 3,
                };
                format!(
                    "the {name} bound {bound} {unit} cannot be met: the multipliers grow \
                     while the peak stays at {lowest_peak:.digits$} {unit} (the lowest peak reached)"
                )
            }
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
                Stop::PathBoundUnreachable {
                    quantity: PathQuantity::DynamicPressure,
                    bound: 350.0,
                    lowest_peak: 376.8,
                },
                SolveStatus::Infeasible,
            ),
        ];
        for (stop, status) in stops {
            assert_eq!(stop.status(), status, "{stop:?}");
            assert!(!stop.reason().is_empty());
        }
        let r = Stop::PathBoundUnreachable {
            quantity: PathQuantity::DynamicPressure,
            bound: 350.0,
            lowest_peak: 376.8,
        }
        .reason();
        assert_eq!(
            r,
            "the dynamic-pressure bound 350 Pa cannot be met: the multipliers grow while the \
             peak stays at 376.8 Pa (the lowest peak reached)"
        );
        let r = Stop::PathBoundUnreachable {
            quantity: PathQuantity::Load,
            bound: 2.5,
            lowest_peak: 2.71234,
        }
        .reason();
        assert!(
            r.contains("load bound 2.5 g") && r.contains("2.712 g"),
            "{r}"
        );
    }
}
