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
/// over 0.4 s 0.4 kg. Without a rate price the coupled theta history re-flown
/// at half the step missed the entry state by 80 m (1e-3 brought that to a few
/// metres). At 1e-3 the coupled baseline's 0.05 s pre-solve still ended with
/// its entry end ramping from -13 to +60 deg over the last 0.4 s (the fine
/// solve smoothed it in 14 more iterations), the leftover of a block of nodes
/// thrown onto the bound early in the solve and released one node per
/// iteration (150 of its 218 iterations). At 0.1 the pre-solve's entry end is
/// flat (-16 deg, as IPOPT's), it takes 161 iterations and the fine solve
/// none, and the optima stay where they were (measured, same
/// start, 1e-3 against 0.1: coupled baseline +7e-5 kg, glide Qmax 400 -8e-5,
/// glide alpha_max 45 +1e-4; coupled Qmax 600 / 1000 0.02 / 0.03 kg lighter,
/// in 39 / 234 instead of 91 / 500 iterations). 1 over-smooths where the box
/// binds (coupled alpha_max 45: 0.33 kg heavy).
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
