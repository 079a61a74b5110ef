//! The steps of an iteration (docs/algorithm.md §4–5): the constraint-only
//! Levenberg–Marquardt step, and one cost-step type per `solver.direction`,
//! each a correction toward the constraints plus descent along them.

mod descent;
mod newton_cg;

pub use descent::{Lbfgs, SteepestDescent};
pub use newton_cg::NewtonCg;

use super::problem::{Iterate, Problem, Refusal};
use super::space::{Linearisation, axpy};
use crate::case::Direction;

/// An accepted step: the new iterate and the scaled step that reached it.
pub type Accepted = (Iterate, Vec<f64>);

/// A cost step of one kind (argmin's `Solver::next_iter` for one direction).
pub trait CostStep {
    /// Try a step from `cur`; `pg` is the projected gradient of `lin` and
    /// `pull` the Lagrangian gradient on every variable, held ones included
    /// (see `active_set`). `None` if no trial improved; `refusal` says why
    /// the last one failed.
    fn step(
        &mut self,
        prob: &Problem,
        cur: &Iterate,
        lin: &Linearisation,
        pg: &[f64],
        pull: &[f64],
        refusal: &mut Option<Refusal>,
    ) -> Option<Accepted>;

    /// The step scale to report (trust radius or step length).
    fn scale(&self) -> f64;

    /// How far (kg of merit) the last accepted step says the minimum still
    /// is, where it knows: a Newton step that ended inside its trust region
    /// predicted its own decrease. `None` for the others.
    fn distance_to_minimum(&self) -> Option<f64> {
        None
    }

    /// Learn from an accepted step (`s`, projected) and the gradient change
    /// it caused; only quasi-Newton memories use it.
    fn learn(&mut self, _s: Vec<f64>, _y: Vec<f64>) {}

    /// Forget curvature learnt under another objective (the constraint
    /// phase, or multipliers that changed).
    fn forget(&mut self) {}
}

/// The cost step for a direction.
pub fn for_direction(direction: Direction) -> Box<dyn CostStep> {
    match direction {
        Direction::SteepestDescent => Box::new(SteepestDescent::new()),
        Direction::Lbfgs => Box::new(Lbfgs::new()),
        Direction::NewtonCg => Box::new(NewtonCg::new()),
    }
}

/// Levenberg–Marquardt damping: start, bounds, and the factors it moves by.
const DAMPING_START: f64 = 1e-3;
const DAMPING_MIN: f64 = 1e-9;
const DAMPING_FLOOR_ON_FAILURE: f64 = 1e-6;
const DAMPING_DOWN: f64 = 3.0;
const DAMPING_UP: f64 = 4.0;
const CONSTRAINT_TRIES: usize = 20;

/// The constraint-only step: Levenberg–Marquardt on |psi~|^2 in the metric.
///
/// Far from feasible the linearisation can be poor (a trajectory flown near
/// the lift peak has small first-order sensitivities, so the plain least-norm
/// step asks for radians of pitch change); the damping `mu` moves the step
/// from Newton's (mu -> 0) toward steepest descent of the violation, and adapts.
#[derive(Debug, Clone)]
pub struct ConstraintStep {
    damping: f64,
}

impl ConstraintStep {
    pub fn new() -> Self {
        ConstraintStep {
            damping: DAMPING_START,
        }
    }

    pub fn step(
        &mut self,
        prob: &Problem,
        cur: &Iterate,
        lin: &Linearisation,
        refusal: &mut Option<Refusal>,
    ) -> Option<Accepted> {
        for _ in 0..CONSTRAINT_TRIES {
            let step = lin.damped_constraint_step(prob.settings.constraint_gain, self.damping);
            match prob.trial(cur, lin, &step) {
                Ok(next) if next.psi_norm < cur.psi_norm => {
                    self.damping = (self.damping / DAMPING_DOWN).max(DAMPING_MIN);
                    return Some((next, step));
                }
                Ok(_) => *refusal = Some(Refusal::NotBetter),
                Err(r) => *refusal = Some(r),
            }
            self.damping = (self.damping * DAMPING_UP).max(DAMPING_FLOOR_ON_FAILURE);
        }
        None
    }
}

/// Most second-order corrections after a trial step that leaves the
/// constraint tolerance. Each costs one simulation (a Hessian product costs
/// a simulation and a sweep). Too few, and long steps near a tight alpha
/// box or a Q bound are refused as infeasible, so the solve takes many more
/// short ones.
const CORRECTIONS: usize = 6;

/// A trial step followed by second-order corrections while they help: when the
/// step leaves the constraint tolerance, re-apply the least-norm correction
/// for the new psi with the same Jacobian (one more simulation each). This
/// keeps iterates feasible while letting the cost steps be long.
pub fn trial_with_correction(
    prob: &Problem,
    cur: &Iterate,
    lin: &Linearisation,
    step: &mut Vec<f64>,
) -> Result<Iterate, Refusal> {
    let tol = &prob.tol;
    let mut next = prob.trial(cur, lin, step)?;
    for _ in 0..CORRECTIONS {
        if next.psi_norm <= 1.0 {
            break;
        }
        let psi_scaled: Vec<f64> = next.psi.iter().zip(tol).map(|(p, t)| p / t).collect();
        let soc = lin.correction_for(&psi_scaled);
        let mut corrected = step.clone();
        axpy(&mut corrected, 1.0, &soc);
        match prob.trial(cur, lin, &corrected) {
            Ok(n) if n.psi_norm < next.psi_norm => {
                next = n;
                *step = corrected;
            }
            _ => break,
        }
    }
    Ok(next)
}
