//! The pre-solves of a case without a warm start (docs/algorithm.md §8):
//! looser or cheaper versions of the case, solved quietly, each starting
//! from the one before and the case from the last. The alpha box relaxed to
//! the thesis' 60 deg, then the coarse step of a fine-stepped case.

use super::driver::run;
use super::settings::Settings;
use super::{GridMultipliers, Interrupt, NoObserver, StartPoint};
use crate::case::Case;
use crate::result::SolveStatus;
use crate::simulator::SimConfig;

/// Step of the coarse pre-solve of a fine-stepped case.
const COARSE_STEP_S: f64 = 0.05;
/// Iteration budget of each pre-solve.
const PRESOLVE_ITERATIONS: u32 = 200;
/// The box of the relaxed pre-solve of a case with a tighter one: the
/// thesis' (its cases fly `|alpha| <= 60 deg`).
///
/// Why: under a tight box the early, long Newton steps press the nodes of
/// the entry end onto the bound, where the optimum has none, and they leave
/// it one node per iteration from the block's edge (glide alpha_max 45:
/// the entry end at +45 deg from iteration 25, -23 deg in the answer; 323
/// iterations). From the 60 deg answer, clamped into the box, the few
/// nodes that must sit on the bound start there (glide: the landing end, at
/// 50.8 deg when free) and the rest near their place (glide alpha_max 45:
/// 37 and 16 iterations; coupled alpha_max 45, whose answer never reaches 45 deg:
/// the 60 deg answer meets it as it is). The model's own 90 deg is no
/// relaxation for the coupled problem: its entry end then presses onto
/// 90 deg, the same crawl (Qmax 1000: 500 iterations, 87-88 deg).
const RELAXED_ALPHA_MAX_DEG: f64 = 60.0;

/// The start point the pre-solves reach, and the iterations they spent.
pub fn start_for(
    case: &Case,
    settings: &Settings,
    interrupt: Interrupt,
) -> (Option<StartPoint>, u32) {
    let fine = SimConfig::from_case(case).step_s < COARSE_STEP_S;
    let mut start = None;
    let mut iterations = 0;
    if case.constraints.alpha_max_deg < RELAXED_ALPHA_MAX_DEG {
        let mut relaxed = case.clone();
        relaxed.constraints.alpha_max_deg = RELAXED_ALPHA_MAX_DEG;
        if fine {
            relaxed.solver.step_s = Some(COARSE_STEP_S);
        }
        let (s, n) = quiet_solve(&relaxed, settings, None, interrupt);
        start = s;
        iterations += n;
    }
    if fine {
        let mut coarse = case.clone();
        coarse.solver.step_s = Some(COARSE_STEP_S);
        let (s, n) = quiet_solve(&coarse, settings, start.as_ref(), interrupt);
        start = s.or(start);
        iterations += n;
    }
    (start, iterations)
}

/// Solve `case` with no progress reported; its answer (and Q multipliers)
/// as a start point when it meets the constraints.
///
/// The coarse step: from the thesis' guess the constraint phase found the
/// entry state at 0.05 s but not at 0.025 s (Qmax 600 coupled: infeasible
/// after 500 iterations); re-flown at the fine step the coarse answer misses
/// by ~160 m, which the fine constraint phase removes in a few iterations.
fn quiet_solve(
    case: &Case,
    settings: &Settings,
    start: Option<&StartPoint>,
    interrupt: Interrupt,
) -> (Option<StartPoint>, u32) {
    let settings = Settings {
        max_iterations: settings.max_iterations.min(PRESOLVE_ITERATIONS),
        ..settings.clone()
    };
    let mut multipliers = None;
    let r = run(
        case,
        &settings,
        start,
        &mut NoObserver,
        interrupt,
        &mut multipliers,
    );
    let feasible = matches!(r.status, SolveStatus::Converged | SolveStatus::Stalled);
    let step_s = SimConfig::from_case(case).step_s;
    let start = feasible.then(|| StartPoint {
        q_multipliers: multipliers.map(|m| GridMultipliers {
            step_s,
            multipliers: m,
        }),
        ..StartPoint::from_result(&r)
    });
    (start, r.iterations)
}
