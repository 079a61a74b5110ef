//! What leaves the solver: progress events and the result (docs/cases.md).

use super::path_bounds::{excess, multiplier_max};
use super::problem::{Iterate, Problem, physical_limits};
use super::settings::Settings;
use super::space::design_array;
use super::stop::Stop;
use crate::case::{Case, Direction, Problem as Kind, QFormulation};
use crate::dynamics::{PathQuantity, Phase};
use crate::result::{
    ActiveBounds, ConstraintViolation, ControlGrid, DesignOut, MassBreakdown, PathBoundReport,
    ProgressEvent, QBoundReport, SolvePhase, SolveResult, SolveStage, SolveStatus, SolverEcho,
    TrajectoryOut,
};
use crate::simulator::{Design, SimConfig, SimError, Trajectory};

pub fn design_out(kind: Kind, d: &Design) -> DesignOut {
    let (coupled, powered) = (kind.has_parachute(), kind.is_powered());
    DesignOut {
        cone_half_angle_deg: d.cone_half_angle_rad.to_degrees(),
        parachute_diameter_m: coupled.then_some(d.parachute_diameter_m),
        switch_time_s: coupled.then_some(-d.switch_s),
        ignition_time_s: powered.then_some(-d.ignition_s),
        max_thrust_n: powered.then_some(d.max_thrust_n),
        propellant_mass_kg: powered.then_some(d.propellant_mass_kg),
    }
}

/// The mass breakdown of a design.
fn mass_breakdown(cfg: &SimConfig, d: &Design) -> MassBreakdown {
    let v = cfg.vehicle_of(d);
    let (coupled, powered) = (cfg.problem.has_parachute(), cfg.problem.is_powered());
    MassBreakdown {
        total: v.entry_mass_kg,
        aeroshell: v.aeroshell_mass_kg,
        parachute: coupled.then_some(v.parachute_mass_kg),
        lander_or_payload: v.lander_or_payload_kg,
        engines: powered.then_some(v.powered.engine_mass_kg),
        tanks: powered.then_some(v.powered.tank_mass_kg),
        propellant: powered.then_some(v.powered.propellant_mass_kg),
    }
}

/// One iteration's progress event.
pub fn progress(
    prob: &Problem,
    cur: &Iterate,
    iteration: u32,
    gamma: f64,
    step: f64,
    constraint_phase: bool,
) -> ProgressEvent {
    ProgressEvent {
        iteration,
        // A pre-solve stage's observer (stages.rs) renames and renumbers.
        stage: SolveStage::Main,
        stage_iteration: iteration,
        stage_step_s: Some(prob.cfg.step_s),
        cost: cur.cost,
        mass_kg: cur.traj.entry_mass_kg,
        penalty: cur.traj.penalty(),
        psi_norm: cur.psi_norm,
        gamma,
        step_scale: step,
        design: design_out(prob.cfg.problem, &cur.design),
        max_q_pa: cur.traj.max_q_pa(&prob.cfg.wind),
        phase: if constraint_phase {
            SolvePhase::Constraint
        } else {
            SolvePhase::Cost
        },
        entry: None,
    }
}

fn echo(cfg: &SimConfig, settings: &Settings) -> SolverEcho {
    SolverEcho {
        step_s: cfg.step_s,
        direction: match settings.direction {
            Direction::Lbfgs => "lbfgs",
            Direction::SteepestDescent => "steepest_descent",
            Direction::NewtonCg => "newton_cg",
        }
        .into(),
        max_iterations: settings.max_iterations,
        alpha_box: settings.alpha_box,
        alpha_rate_weight: settings.alpha_rate_weight,
    }
}

/// The design parameters within 1e-3 of their range of a physical limit;
/// for the thrust and the propellant, of a typical range (10 kN, 1000 kg):
/// their limits are 1e6 N and 1e5 kg apart, and a 1e-3 share of that would
/// call 100 kg of propellant "on its lower limit".
const TYPICAL_RANGE: [f64; crate::adjoint::NP] = [
    f64::INFINITY,
    f64::INFINITY,
    f64::INFINITY,
    f64::INFINITY,
    1.0e4,
    1.0e3,
];

fn active_bounds(cfg: &SimConfig, d: &Design) -> ActiveBounds {
    let p = design_array(d);
    let limits = physical_limits(cfg);
    let names = cfg.problem.design_names();
    let design = (0..names.len())
        .filter(|&j| {
            let (lo, hi) = limits[j];
            let span = hi - lo;
            let span = span.min(TYPICAL_RANGE[j]);
            p[j] - lo < 1e-3 * span || hi - p[j] < 1e-3 * span
        })
        .map(|j| names[j].to_string())
        .collect();
    ActiveBounds { design }
}

/// How one quantity's path bounds were held, for a case that has one.
fn path_bound_report(
    prob: &Problem,
    cur: &Iterate,
    stop: &Stop,
    quantity: PathQuantity,
) -> Option<PathBoundReport> {
    let b = &prob.cfg.bounds.path;
    if !b.has(quantity) {
        return None;
    }
    let m = prob.cfg.path_multipliers.as_ref();
    let (glide, parachute) = multiplier_max(&prob.cfg, &cur.traj, quantity).unzip();
    Some(PathBoundReport {
        formulation: prob.settings.q_formulation,
        unit: quantity.unit().to_string(),
        multiplier_max_glide: glide.filter(|_| b.get(quantity, Phase::Glide).is_some()),
        multiplier_max_parachute: parachute.filter(|_| b.get(quantity, Phase::Parachute).is_some()),
        penalty_parameter: m.map(|m| m.rho_of(quantity)),
        max_excess: excess(&prob.cfg, &cur.traj, quantity),
        lowest_peak: match stop {
            Stop::PathBoundUnreachable {
                quantity: q,
                lowest_peak,
                ..
            } if *q == quantity => Some(*lowest_peak),
            _ => None,
        },
    })
}

/// The Q bound's report, in the field names results have had since before
/// the other path bounds existed.
fn q_bound_report(prob: &Problem, cur: &Iterate, stop: &Stop) -> Option<QBoundReport> {
    let r = path_bound_report(prob, cur, stop, PathQuantity::DynamicPressure)?;
    Some(QBoundReport {
        formulation: r.formulation,
        multiplier_max_glide: r.multiplier_max_glide,
        multiplier_max_parachute: r.multiplier_max_parachute,
        penalty_parameter: r.penalty_parameter,
        max_excess_pa: r.max_excess,
        lowest_peak_q_pa: r.lowest_peak,
    })
}

/// The grid control a trajectory flew (an optimiser's iterate flies one).
fn control_grid(t: &Trajectory) -> Option<ControlGrid> {
    let alpha = t.alpha_grid.as_ref()?;
    let (throttle, thrust_direction_rad) = t
        .powered_grid
        .as_ref()
        .map(|g| (g.throttle.clone(), g.direction_rad.clone()))
        .unwrap_or_default();
    Some(ControlGrid {
        step_s: alpha.step_s,
        alpha_rad: alpha.alpha_rad.clone(),
        throttle,
        thrust_direction_rad,
    })
}

/// The result at the iterate a solve stopped on.
pub fn finish(
    prob: &Problem,
    cur: &Iterate,
    stop: &Stop,
    iterations: u32,
    gamma: f64,
) -> SolveResult {
    let (cfg, t) = (&prob.cfg, &cur.traj);
    SolveResult {
        status: stop.status(),
        stop_reason: stop.reason(),
        iterations,
        presolve_iterations: 0,
        design: design_out(cfg.problem, &cur.design),
        mass_kg: mass_breakdown(cfg, &cur.design),
        cost: cur.cost,
        penalty: t.penalty(),
        gamma,
        constraint_violation: ConstraintViolation {
            x_m: cur.psi[0],
            y_m: cur.psi[1],
            vx_mps: cur.psi[2],
            propellant_kg: cur.psi.get(3).copied(),
        },
        max_q_pa: t.max_q_pa(&cfg.wind),
        max_heat_rate_w_m2: t.max_path_value(cfg, PathQuantity::HeatRate),
        heat_load_j_m2: t.heat_load_j_m2(cfg),
        max_load_g: t.max_path_value(cfg, PathQuantity::Load),
        flight_time_s: t.duration_s(),
        solver: echo(cfg, prob.settings),
        active_bounds: active_bounds(cfg, &cur.design),
        q_bound: q_bound_report(prob, cur, stop),
        heat_rate_bound: path_bound_report(prob, cur, stop, PathQuantity::HeatRate),
        load_bound: path_bound_report(prob, cur, stop, PathQuantity::Load),
        control_grid: control_grid(t),
        trajectory: TrajectoryOut::of(t, cfg),
    }
}

/// The first trajectory already leaves the model: report it, with the design's masses.
pub fn model_failure(prob: &Problem, design: &Design, e: &SimError) -> SolveResult {
    let cfg = &prob.cfg;
    let v = cfg.vehicle_of(design);
    SolveResult {
        status: SolveStatus::OutOfModel,
        stop_reason: format!("the initial guess leaves the model: {e}"),
        iterations: 0,
        presolve_iterations: 0,
        design: design_out(cfg.problem, design),
        mass_kg: mass_breakdown(cfg, design),
        cost: v.entry_mass_kg,
        penalty: 0.0,
        gamma: f64::NAN,
        constraint_violation: ConstraintViolation {
            x_m: f64::NAN,
            y_m: f64::NAN,
            vx_mps: f64::NAN,
            propellant_kg: None,
        },
        max_q_pa: f64::NAN,
        max_heat_rate_w_m2: f64::NAN,
        heat_load_j_m2: f64::NAN,
        max_load_g: f64::NAN,
        flight_time_s: f64::NAN,
        solver: echo(cfg, prob.settings),
        active_bounds: ActiveBounds::default(),
        q_bound: None,
        heat_rate_bound: None,
        load_bound: None,
        control_grid: None,
        trajectory: TrajectoryOut::default(),
    }
}

/// The first-guess trajectory of a case, as a result with zero iterations
/// (what `edlopt simulate` prints), flown with the thesis' penalty so its
/// cost prices any Q excess. Leaving the model is an error.
pub fn first_guess(case: &Case) -> Result<SolveResult, SimError> {
    let mut settings = Settings::from_case(case);
    settings.q_formulation = QFormulation::Penalty;
    let prob = Problem::new(case, &settings);
    let it = super::guess::first_iterate(&prob, None).map_err(|(_, e)| e)?;
    let mut r = finish(&prob, &it, &Stop::Converged, 0, f64::NAN);
    if it.psi_norm > 1.0 {
        r.status = SolveStatus::Infeasible;
    }
    r.stop_reason = "first guess, not optimised".into();
    Ok(r)
}
