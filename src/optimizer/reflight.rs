//! A result flown again from its own design and control grid, with no
//! iteration: every value of it that follows from them, re-derived (what
//! an import compares a bundle's stated numbers with).

use super::problem::Problem;
use super::report::{finish, model_failure};
use super::settings::Settings;
use super::stop::Stop;
use crate::case::Case;
use crate::result::SolveResult;
use crate::simulator::{AlphaGrid, Design, PoweredGrid};

/// Re-fly `r`'s design and `control_grid` on `case`; `None` for a result
/// without a control grid. The result's status is that of an iteration
/// limit at 0 (stalled if feasible, else infeasible) or `out_of_model`; its
/// path-bound multipliers are absent (a result does not carry them), so
/// under the augmented Lagrangian its penalty is the penalty formulation's.
pub fn reflight(case: &Case, r: &SolveResult) -> Option<SolveResult> {
    let grid = r.control_grid.as_ref()?;
    let settings = Settings::from_case(case);
    let prob = Problem::new(case, &settings);
    let step_s = prob.cfg.step_s;
    let d = &r.design;
    let design = Design {
        cone_half_angle_rad: d.cone_half_angle_deg.to_radians(),
        parachute_diameter_m: d
            .parachute_diameter_m
            .unwrap_or(case.design.parachute_diameter_m),
        switch_s: -d.switch_time_s.unwrap_or(case.design.switch_time_s),
        ignition_s: d.ignition_time_s.map_or(0.0, |t| -t),
        max_thrust_n: d.max_thrust_n.unwrap_or(0.0),
        propellant_mass_kg: d.propellant_mass_kg.unwrap_or(0.0),
    };
    let alpha = AlphaGrid {
        step_s,
        alpha_rad: grid.alpha_rad.clone(),
    };
    let powered = case.problem.is_powered().then(|| PoweredGrid {
        step_s,
        throttle: grid.throttle.clone(),
        direction_rad: grid.thrust_direction_rad.clone(),
    });
    Some(match prob.fly_grid(design, &alpha, powered.as_ref()) {
        Ok(it) => {
            let stop = Stop::IterationLimit {
                feasible: it.psi_norm <= 1.0,
            };
            finish(&prob, &it, &stop, 0, f64::NAN)
        }
        Err(e) => model_failure(&prob, &design, &e),
    })
}
