//! The pre-solves of a case without a warm start (docs/algorithm.md §8):
//! looser or cheaper versions of the case, each starting
//! from the one before and the case from the last: a tight alpha box
//! relaxed to the problem's thesis box and, for a fine-stepped case, the
//! relaxed case solved at coarser steps first; a bounded fine-stepped case
//! then solved under its bounds at those steps.

use super::driver::run;
use super::settings::Settings;
use super::stages::Stages;
use super::{GridMultipliers, Interrupt, StartPoint};
use crate::case::{Case, Problem};
use crate::result::{SolveStage, SolveStatus};
use crate::simulator::SimConfig;

/// Step of the coarse pre-solve of a fine-stepped case.
const COARSE_STEP_S: f64 = 0.05;
/// A coarser step first: fewer iterations on the fine grid (the coupled
/// baseline in about half the time). A bounded case is solved under its
/// bounds at this step too, from the unbounded answer, before the 0.05 s
/// stage: the augmented-Lagrangian rounds that find the multipliers then
/// run on half the nodes, and the 0.05 s stage takes a few iterations
/// instead of 80-100 (docs/algorithm.md §8).
const COARSEST_STEP_S: f64 = 0.1;
/// Gamma tolerance of a bounded fine-stepped case's pre-solves (the
/// default tolerance is 1e-6): the fine solve re-polishes under the same
/// bounds anyway, and the looser stages are about 1.6 times faster on the
/// coupled Qmax cases (docs/algorithm.md §8).
const COARSE_GAMMA: f64 = 1e-5;
/// Iteration budget of each pre-solve.
const PRESOLVE_ITERATIONS: u32 = 200;
/// A box tighter than this (the thesis' `|alpha| <= 60 deg`, Chapter 6) is
/// relaxed for a pre-solve.
///
/// Why: under a tight box the early, long Newton steps press the nodes of
/// the entry end onto the bound, where the optimum has none, and they leave
/// it one node per iteration from the block's edge (glide alpha_max 45:
/// the entry end at +45 deg from iteration 25, -23 deg in the answer; 323
/// iterations). From a wider box's answer, clamped into the box, the few
/// nodes that must sit on the bound start there and the rest near their
/// place.
const TIGHT_BOX_DEG: f64 = 60.0;

/// The box a problem's relaxed pre-solve flies: its thesis baseline's.
///
/// Glide: the model's 90 deg (Chapter 5 flew no box). Its answer has the
/// entry end at -6 deg, inside any box: glide alpha_max 45 in 37 + 16
/// iterations, 1.2 s (from the 60 deg answer, whose entry end sits on
/// that bound: 20 + 235, 5.1 s). Coupled: Chapter 6's 60 deg, whose answer
/// never reaches 45 deg (coupled alpha_max 45: 151 + 0); at 90 deg its
/// entry end presses onto 90 deg, the same crawl (Qmax 1000: 500
/// iterations, 87-88 deg).
fn relaxed_box_deg(problem: Problem) -> f64 {
    match problem {
        Problem::Glide => 90.0,
        Problem::GlideParachute | Problem::GlideParachutePowered => TIGHT_BOX_DEG,
    }
}

/// The start point the pre-solves reach, and the iterations they spent.
///
/// A fine-stepped case (the coupled problem) is pre-solved relaxed: without
/// its dynamic-pressure bounds and with a tight box relaxed, at the
/// coarsest step, then at the coarse one and at its own. With Q bounds the
/// case itself follows the coarsest relaxed stage, at the coarsest and then
/// the coarse step (docs/algorithm.md §8). The case then starts from the
/// last answer. A coarse case is pre-solved only for a box tighter than
/// [`TIGHT_BOX_DEG`]. Each stage's iterations go to `observer`, named by
/// their stage.
pub fn start_for(
    case: &Case,
    settings: &Settings,
    observer: &mut Stages,
    interrupt: Interrupt,
) -> (Option<StartPoint>, u32) {
    let step_s = SimConfig::from_case(case).step_s;
    let fine = step_s < COARSE_STEP_S;
    let relaxed = relaxed(case, fine);
    // A bounded fine-stepped case is polished again at its own step, its
    // multipliers settling anew there: its pre-solves stop at COARSE_GAMMA.
    // (An unbounded one's are not: from a looser 0.05 s answer its fine
    // solve needs 1-2 iterations instead of none.)
    let bounded_fine = fine && has_path_bounds(case);
    let gamma = if bounded_fine {
        settings.gamma_tolerance.max(COARSE_GAMMA)
    } else {
        settings.gamma_tolerance
    };
    let mut stages = Vec::new();
    if fine {
        stages.push((SolveStage::Presolve, at_step(&relaxed, COARSEST_STEP_S)));
    }
    if bounded_fine {
        // The bounded case at the coarsest step from the unbounded answer,
        // then at the coarse one from that (its multipliers resampled): the
        // 0.05 s stage then takes ~3 iterations and the fine solve only
        // polishes (2-4). The augmented-Lagrangian rounds that find the
        // multipliers run on half the nodes (docs/algorithm.md §8).
        stages.push((SolveStage::PresolveBounded, at_step(case, COARSEST_STEP_S)));
        stages.push((SolveStage::PresolveBounded, at_step(case, COARSE_STEP_S)));
    } else {
        if fine {
            stages.push((SolveStage::Presolve, at_step(&relaxed, COARSE_STEP_S)));
        }
        if relaxed != *case {
            stages.push((SolveStage::Presolve, relaxed));
        }
    }
    let stage_settings = Settings {
        gamma_tolerance: gamma,
        ..settings.clone()
    };
    let mut start = None;
    let mut iterations = 0;
    for (kind, stage) in &stages {
        let began = std::time::Instant::now();
        observer.stage = *kind;
        let mut end = stage_solve(stage, &stage_settings, start.as_ref(), observer, interrupt);
        if let Some(from) = end.start.as_ref().filter(|_| restarts(stage, &end)) {
            let again = stage_solve(
                &restarted(stage, from),
                &stage_settings,
                None,
                observer,
                interrupt,
            );
            tracing::debug!(
                iterations = again.iterations,
                converged = again.converged,
                "pre-solve stage restarted from its design"
            );
            iterations += end.iterations;
            if again.converged {
                end = again;
            } else {
                end.iterations = again.iterations;
            }
        }
        tracing::debug!(
            step_s = SimConfig::from_case(stage).step_s,
            bounded = has_path_bounds(stage),
            iterations = end.iterations,
            reached = end.start.is_some(),
            elapsed_s = began.elapsed().as_secs_f64(),
            "pre-solve stage ended"
        );
        start = end.start.or(start);
        iterations += end.iterations;
    }
    (start, iterations)
}

/// Whether a stage's answer is solved again from its own design with a
/// fresh control guess (a restart): a powered stage that met the
/// constraints but did not converge.
///
/// Why: the powered problem's controls can settle into a narrow valley
/// along which the design crawls. Restarted from where it stopped, the
/// design kept and the built-in guess flown anew for its controls, the
/// stage leaves the valley (docs/algorithm.md §12).
fn restarts(stage: &Case, end: &StageEnd) -> bool {
    stage.problem.is_powered() && !end.converged
}

/// `case` with its design guess moved to `from`'s design and its control
/// guess dropped: the built-in guess is flown for that design.
fn restarted(case: &Case, from: &StartPoint) -> Case {
    let mut c = case.clone();
    let d = &mut c.design;
    d.cone_half_angle_deg = from.cone_half_angle_deg;
    d.parachute_diameter_m = from.parachute_diameter_m.unwrap_or(d.parachute_diameter_m);
    d.switch_time_s = from.switch_time_s.unwrap_or(d.switch_time_s);
    d.ignition_time_s = from.ignition_time_s.or(d.ignition_time_s);
    d.max_thrust_n = from.max_thrust_n.or(d.max_thrust_n);
    d.propellant_mass_kg = from.propellant_mass_kg.or(d.propellant_mass_kg);
    c.control = None;
    c
}

/// `case` with a tight box widened to its problem's [`relaxed_box_deg`] and, when
/// `without_path_bounds`, its path bounds (Q, heat rate, load) removed.
///
/// Why without the Q bounds (fine-stepped cases only): from the thesis'
/// guess the bounded coupled solves crawl, the active block at the entry end
/// moving a node per iteration; from the unbounded answer they converge. On
/// the glide problem the same start is no better than the guess, so its
/// cases keep their bounds (docs/algorithm.md §8).
fn relaxed(case: &Case, without_path_bounds: bool) -> Case {
    let mut relaxed = case.clone();
    let c = &mut relaxed.constraints;
    if c.alpha_max_deg < TIGHT_BOX_DEG {
        c.alpha_max_deg = relaxed_box_deg(case.problem);
    }
    if without_path_bounds {
        *c = c.without_path_bounds();
    }
    relaxed
}

fn has_path_bounds(case: &Case) -> bool {
    case.constraints.has_path_bounds()
}

fn at_step(case: &Case, step_s: f64) -> Case {
    let mut c = case.clone();
    c.solver.step_s = Some(step_s);
    c
}

/// How a pre-solve stage ended.
struct StageEnd {
    /// Its answer (and Q multipliers) when it met the constraints.
    start: Option<StartPoint>,
    iterations: u32,
    converged: bool,
}

/// Solve a pre-solve stage `case`, its iterations to `observer`; its answer
/// (and Q multipliers) as a start point when it meets the constraints.
///
/// The coarse step: from the thesis' guess the constraint phase found the
/// entry state at 0.05 s but not at 0.025 s (Qmax 600 coupled: infeasible
/// after 500 iterations); re-flown at the fine step the coarse answer misses
/// by ~160 m, which the fine constraint phase removes in a few iterations.
fn stage_solve(
    case: &Case,
    settings: &Settings,
    start: Option<&StartPoint>,
    observer: &mut Stages,
    interrupt: Interrupt,
) -> StageEnd {
    let settings = Settings {
        max_iterations: settings.max_iterations.min(PRESOLVE_ITERATIONS),
        ..settings.clone()
    };
    let mut multipliers = None;
    let r = run(
        case,
        &settings,
        start,
        observer,
        interrupt,
        &mut multipliers,
    );
    let feasible = matches!(r.status, SolveStatus::Converged | SolveStatus::Stalled);
    let step_s = SimConfig::from_case(case).step_s;
    let start = feasible.then(|| StartPoint {
        path_multipliers: multipliers.map(|m| GridMultipliers {
            step_s,
            multipliers: m,
        }),
        ..StartPoint::from_result(&r)
    });
    StageEnd {
        start,
        iterations: r.iterations,
        converged: r.status == SolveStatus::Converged,
    }
}
