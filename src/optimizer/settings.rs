//! The solver's settings with their defaults filled in (docs/cases.md, `solver`).

use super::smoothing::RateSmoothing;
use crate::case::{AlphaBox, Case, Direction, QFormulation};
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
    /// How the alpha box is kept.
    pub alpha_box: AlphaBox,
}

/// Default weight of the alpha-rate regulariser (kg s / rad^2; see
/// `smoothing`): a 10 deg/s rate held for 10 s costs 0.03 kg, a 73 deg ramp
/// over 0.4 s 0.4 kg. Without a rate price the coupled history does not
/// re-fly at half the step; a much smaller weight leaves blocks of nodes
/// thrown onto the alpha bound early in a solve, released one node per
/// iteration; at 0.1 the entry end is flat, as IPOPT's, and the optima stay
/// where they were to 1e-4 kg; at 1 the history is over-smoothed where the
/// box binds (docs/validation.md).
pub const DEFAULT_ALPHA_RATE_WEIGHT: f64 = 0.1;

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
            alpha_box: s.alpha_box.unwrap_or_default(),
        }
    }

    pub fn smoothing(&self, cfg: &SimConfig) -> RateSmoothing {
        RateSmoothing {
            weight: self.alpha_rate_weight,
            step_s: cfg.step_s,
        }
    }
}
