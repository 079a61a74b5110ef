//! The entry point of a solve: the pre-solves (`presolve`) and then the
//! case itself, both run by the executor (`driver`), each iteration
//! reported with its stage.

use super::driver::run;
use super::presolve::start_for;
use super::settings::Settings;
use super::stages::Stages;
use super::{Interrupt, Observer, StartPoint};
use crate::case::Case;
use crate::result::{SolveResult, SolveStage};

/// Solve with explicit settings (see [`super::solve`]): from `start`, or
/// from what the pre-solves reach (`presolve`), else the first guess.
pub fn solve_with(
    case: &Case,
    settings: &Settings,
    start: Option<&StartPoint>,
    observer: &mut dyn Observer,
    interrupt: Interrupt,
) -> SolveResult {
    if start.is_some() {
        return run(case, settings, start, observer, interrupt, &mut None);
    }
    // The pre-solves' iterations are reported too, each with its stage.
    let mut stages = Stages::new(observer);
    let (presolved, presolve_iterations) = start_for(case, settings, &mut stages, interrupt);
    stages.stage = SolveStage::Main;
    SolveResult {
        presolve_iterations,
        ..run(
            case,
            settings,
            presolved.as_ref(),
            &mut stages,
            interrupt,
            &mut None,
        )
    }
}
