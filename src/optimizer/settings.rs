//! The solver's settings with their defaults filled in (docs/cases.md, `solver`).

use super::smoothing::RateSmoothing;
use crate::case::{Case, Direction, QFormulation};
use crate::simulator::SimConfig;

/// Solver settings with their defaults filled in.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub max_iterations: u32,
    /// Constraint tolerances: x (m), y (m), vx (m/s).
    pub tolerance: [f64; 3],
    /// Converged when Gamma (projected-gradient norm squared, scaled metric) is below this.
    pub gamma_tolerance: f64,
    /// c_psi of the constraint-only phase.
    pub constraint_gain: f64,
    pub direction: Direction,
    pub stall_cost_kg: f64,
    pub stall_iterations: u32,
    /// Weight of the alpha-rate regulariser (kg s / rad^2; see `smoothing`).
    pub alpha_rate_weight: f64,
    /// How the dynamic-pressure bounds are enforced.
    pub q_formulation: QFormulation,
}

/// Default weight of the alpha-rate regulariser (kg s / rad^2; see
/// `smoothing`): a 10 deg/s rate held for 10 s costs 3e-4 kg, a 97 deg jump
/// between 0.025 s nodes 0.11 kg. Measured on the coupled baseline: without
/// it the theta history re-flown at half the step misses the entry state by
/// 80 m; with it by a few metres, and the mass is 0.15 kg lower. On the
/// glide problem (whose cost depends on delta_c alone, so its history is
/// not unique) it removes the entry-end jumps (17.6 deg on the baseline,
/// 71 deg at alpha_max 45) and leaves the optima as they were (baseline and
/// Qmax 400 within 1e-4 kg; at alpha_max 45 it finds IPOPT's 3083.775 kg,
/// 0.3 kg below the unregularised answer).
pub const DEFAULT_ALPHA_RATE_WEIGHT: f64 = 1e-3;

/// Default iteration limit.
pub const DEFAULT_MAX_ITERATIONS: u32 = 500;

impl Settings {
    pub fn from_case(case: &Case) -> Settings {
        let s = &case.solver;
        Settings {
            max_iterations: s.max_iterations.unwrap_or(DEFAULT_MAX_ITERATIONS),
            tolerance: [
                s.tolerance_x_m.unwrap_or(5.0),
                s.tolerance_y_m.unwrap_or(5.0),
                s.tolerance_vx_mps.unwrap_or(0.05),
            ],
            gamma_tolerance: s.gamma_tolerance.unwrap_or(1e-6),
            constraint_gain: s.constraint_gain.unwrap_or(1.0),
            direction: s.direction.unwrap_or_default(),
            stall_cost_kg: s.stall_cost_kg.unwrap_or(1e-5),
            stall_iterations: s.stall_iterations.unwrap_or(10),
            alpha_rate_weight: s.alpha_rate_weight.unwrap_or(DEFAULT_ALPHA_RATE_WEIGHT),
            q_formulation: case.constraints.q_formulation.unwrap_or_default(),
        }
    }

    pub fn smoothing(&self, cfg: &SimConfig) -> RateSmoothing {
        RateSmoothing {
            weight: self.alpha_rate_weight,
            step_s: cfg.step_s,
        }
    }
}
