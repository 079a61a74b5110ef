//! The executor (argmin's `Executor`): owns the iteration loop, the solver
//! state and the observer; constraint-first phase, then cost descent along
//! the constraint surface (docs/algorithm.md §4–5), the Q bounds' augmented
//! Lagrangian around it, and a [`Stop`] that names why it ended.

use super::active_set::{hold_active_set, near_bound};
use super::path_bounds::{self, PathBoundLoop, Verdict};
use super::problem::{Iterate, Problem, Refusal};
use super::report::{finish, model_failure, progress};
use super::settings::Settings;
use super::space::{Linearisation, dot};
use super::steps::{ConstraintStep, CostStep, for_direction};
use super::stop::Stop;
use super::{External, Interrupt, Observer, StartPoint};
use crate::adjoint::Workspace;
use crate::case::{Case, QFormulation};
use crate::result::SolveResult;
use crate::simulator::PathMultipliers;

/// The solver's state between iterations (argmin's `IterState`).
struct State {
    cur: Iterate,
    iteration: u32,
    gamma: f64,
    /// The objective after each accepted cost step (for the stall test).
    objectives: Vec<f64>,
    refusal: Option<Refusal>,
    /// The last accepted cost step's linearisation and projected step, for
    /// a quasi-Newton pair.
    previous: Option<(Linearisation, Vec<f64>)>,
}

/// Run the iteration from `start` (or the first guess); `multipliers_out`
/// receives the Q multipliers it ended with.
pub(super) fn run(
    case: &Case,
    settings: &Settings,
    start: Option<&StartPoint>,
    observer: &mut dyn Observer,
    interrupt: Interrupt,
    multipliers_out: &mut Option<PathMultipliers>,
) -> SolveResult {
    let mut prob = Problem::new(case, settings);
    let mut path_loop = match settings.q_formulation {
        QFormulation::AugmentedLagrangian => {
            prob.cfg.path_multipliers = start
                .and_then(|s| s.path_multipliers.as_ref())
                .map(|g| g.resampled(prob.cfg.step_s));
            PathBoundLoop::start(&mut prob.cfg, settings.gamma_tolerance)
        }
        QFormulation::Penalty => None,
    };
    let cur = match super::guess::first_iterate(&prob, start) {
        Ok(it) => it,
        Err((design, e)) => return model_failure(&prob, &design, &e),
    };
    let mut state = State {
        cur,
        iteration: 0,
        gamma: f64::NAN,
        objectives: Vec::new(),
        refusal: None,
        previous: None,
    };
    let mut ws = Workspace::default();
    let mut constraint = ConstraintStep::new();
    let mut cost = for_direction(settings.direction);
    let stop = loop {
        match next_iter(
            &mut prob,
            &mut state,
            &mut path_loop,
            &mut constraint,
            cost.as_mut(),
            &mut ws,
            observer,
            interrupt,
        ) {
            Ok(()) => {}
            Err(stop) => break stop,
        }
    };
    *multipliers_out = prob.cfg.path_multipliers.clone();
    finish(&prob, &state.cur, &stop, state.iteration, state.gamma)
}

/// One iteration, or the reason to stop.
#[allow(clippy::too_many_arguments)]
fn next_iter(
    prob: &mut Problem,
    state: &mut State,
    path_loop: &mut Option<PathBoundLoop>,
    constraint: &mut ConstraintStep,
    cost: &mut dyn CostStep,
    ws: &mut Workspace,
    observer: &mut dyn Observer,
    interrupt: Interrupt,
) -> Result<(), Stop> {
    let feasible = state.cur.psi_norm <= 1.0;
    match interrupt.fired() {
        Some(External::Cancelled) => return Err(Stop::Cancelled),
        Some(External::TimeLimit(limit)) => return Err(Stop::TimeLimit { limit, feasible }),
        None => {}
    }
    let Some(mut lin) = prob.linearise(&state.cur, ws) else {
        return Err(Stop::SingularJacobian);
    };
    let constraint_phase = !feasible;
    let near = near_bound(prob, &lin, &state.cur);
    // The powered problem's corrections move the glide, the canopy, the
    // deployment and the propellant, not the powered descent: integrated
    // backward, the parachute phase amplifies a change of the ignition state
    // ~e^5-fold, and corrections through it only held within a hair
    // (measured: from the shipped example's guess, 500 constraint
    // iterations ended 100-800 m from the entry state).
    if lin.n_powered > 0 {
        let held = lin.with_powered_held(&near, &prob.free);
        if !lin.hold_for_corrections(&held) {
            lin.hold_for_corrections(&near);
        }
    } else {
        lin.hold_for_corrections(&near);
    }
    let mut pull = lin.projected_gradient();
    if !constraint_phase {
        pull = hold_active_set(prob, &state.cur, &mut lin, &near);
    }
    let pg = lin.projected_gradient();
    state.gamma = gamma(prob, &state.cur, &lin, &pg);

    if let Some((prev, step)) = state.previous.take()
        && !constraint_phase
    {
        let y_old = prev.lagrangian_gradient_with(&lin);
        let y = pg.iter().zip(&y_old).map(|(a, b)| a - b).collect();
        cost.learn(step, y);
    }

    // The Q bounds' outer loop: an approximately minimised augmented
    // Lagrangian gets new multipliers, and the iterate is flown again under them.
    let bounds_met = PathBoundLoop::met(&prob.cfg, &state.cur.traj);
    if let Some(q) = path_loop.as_mut()
        && !constraint_phase
        && !bounds_met
        && q.inner_done(
            state.gamma,
            stalled(&state.objectives, prob.settings),
            cost.distance_to_minimum(),
            path_bounds::round_resolution_kg(
                prob.settings.stall_cost_kg,
                state.cur.traj.penalty(),
                path_bounds::update_change_kg(&prob.cfg, &state.cur.traj),
            ),
        )
    {
        return end_inner_round(prob, state, q, cost);
    }

    prob.gamma_target = match path_loop.as_ref() {
        Some(q) if !bounds_met => q.inner_gamma,
        _ => prob.settings.gamma_tolerance,
    };

    observer.observe_iter(&progress(
        prob,
        &state.cur,
        state.iteration,
        state.gamma,
        cost.scale(),
        constraint_phase,
    ));
    let settings = prob.settings;
    if !constraint_phase && state.gamma <= settings.gamma_tolerance && bounds_met {
        return Err(Stop::Converged);
    }
    if state.iteration >= settings.max_iterations {
        return Err(Stop::IterationLimit { feasible });
    }
    if !constraint_phase && bounds_met && stalled(&state.objectives, settings) {
        return Err(Stop::CostStalled {
            kg: settings.stall_cost_kg,
            iterations: settings.stall_iterations,
        });
    }
    state.iteration += 1;
    if let Some(q) = path_loop.as_mut() {
        q.inner_iterations += 1;
    }

    let accepted = if constraint_phase {
        cost.forget();
        constraint.step(prob, &state.cur, &lin, &mut state.refusal)
    } else {
        cost.step(prob, &state.cur, &lin, &pg, &pull, &mut state.refusal)
    };
    match accepted {
        Some((next, step)) => {
            if !constraint_phase {
                let mut s = step;
                lin.project(&mut s);
                state.previous = Some((lin, s));
            }
            state.cur = hold_beyond_cutoff(prob, next);
            state.objectives.push(state.cur.objective);
            Ok(())
        }
        None if constraint_phase => Err(Stop::ConstraintsStuck(state.refusal.take())),
        // No step improves this augmented Lagrangian: its round is over
        // (the multipliers move, or the bound is shown unreachable), not
        // the solve.
        None => match path_loop.as_mut() {
            Some(q) if !bounds_met => end_inner_round(prob, state, q, cost),
            _ => Err(Stop::StepSearchFailed(state.refusal.take())),
        },
    }
}

/// The end of an inner minimisation of the Q bounds' augmented Lagrangian:
/// new multipliers and the iterate flown again under them, or the verdict
/// that the bound cannot be met.
fn end_inner_round(
    prob: &mut Problem,
    state: &mut State,
    q: &mut PathBoundLoop,
    cost: &mut dyn CostStep,
) -> Result<(), Stop> {
    match q.update(&mut prob.cfg, &state.cur.traj) {
        Verdict::Unreachable {
            quantity,
            bound,
            lowest_peak,
        } => Err(Stop::PathBoundUnreachable {
            quantity,
            bound,
            lowest_peak,
        }),
        Verdict::Met | Verdict::Updated => {
            state.cur = prob.refly(state.cur.clone());
            state.objectives.clear();
            cost.forget();
            Ok(())
        }
    }
}

/// Gamma: the projected gradient's norm squared in the preconditioner's metric.
fn gamma(prob: &Problem, cur: &Iterate, lin: &Linearisation, pg: &[f64]) -> f64 {
    let mut x = pg.to_vec();
    lin.project(&mut x);
    let scales = prob.node_scales(lin, cur);
    prob.precondition_nodes(lin, &scales, &mut x);
    lin.project(&mut x);
    dot(pg, &x)
}

/// Hold the control beyond the cutoff at its value on the last grid node
/// inside the trajectory (docs/algorithm.md §1: "when S grows, extend it by
/// holding the last value"). The node just past the cutoff only shapes the
/// final sliver of a step, so its gradient is tiny and a quasi-Newton step
/// can drive it anywhere; left alone, that value would be flown as soon as S
/// grows. The trajectory is re-simulated so the iterate stays exact.
fn hold_beyond_cutoff(prob: &Problem, it: Iterate) -> Iterate {
    let last_inside = (it.traj.duration_s() / prob.cfg.step_s).floor() as usize;
    let control = &it.control;
    if last_inside + 1 >= control.len()
        || control[last_inside + 1..]
            .iter()
            .all(|&a| a == control[last_inside])
    {
        return it;
    }
    let mut held = control.clone();
    let hold = held[last_inside];
    held[last_inside + 1..].iter_mut().for_each(|a| *a = hold);
    let design = it.design;
    prob.fly(design, held, it.traj.powered_grid.as_ref())
        .unwrap_or(it)
}

fn stalled(history: &[f64], settings: &Settings) -> bool {
    let n = settings.stall_iterations as usize;
    if history.len() <= n {
        return false;
    }
    let last = history[history.len() - 1];
    let before = history[history.len() - 1 - n];
    (before - last).abs() < settings.stall_cost_kg
}
