//! First-order cost steps: the thesis' steepest descent with its step-scale
//! search (docs/algorithm.md §7 lesson 6), and L-BFGS on the projected gradient.

use super::{Accepted, CostStep, trial_with_correction};
use crate::optimizer::lbfgs;
use crate::optimizer::problem::{Iterate, Problem, Refusal};
use crate::optimizer::space::{Linearisation, axpy, dot, norm};

/// First steepest-descent step length (scaled metric).
const INITIAL_LENGTH: f64 = 0.02;
/// Armijo's sufficient-decrease fraction.
const ARMIJO: f64 = 1e-4;
/// Rounds of the steepest-descent band, each ten times shorter.
const BAND_ROUNDS: usize = 4;
/// L-BFGS memory and the scales tried along its direction.
const LBFGS_MEMORY: usize = 10;
const LBFGS_SCALES: [f64; 7] = [1.0, 0.3, 0.1, 0.03, 0.01, 3e-3, 1e-3];
/// Restart period of the L-BFGS memory (pairs): curvature learnt while a
/// large penalty dominated misleads once the bound is met.
const LBFGS_RESTART: usize = 25;

/// The thesis' steepest descent: try `r/4, r, 4r` along the normalised
/// projected gradient, keep the best, carry `r`; all three failing shrinks
/// the band tenfold.
#[derive(Debug, Clone)]
pub struct SteepestDescent {
    length: f64,
}

impl SteepestDescent {
    pub fn new() -> Self {
        SteepestDescent {
            length: INITIAL_LENGTH,
        }
    }
}

impl CostStep for SteepestDescent {
    fn step(
        &mut self,
        prob: &Problem,
        cur: &Iterate,
        lin: &Linearisation,
        pg: &[f64],
        _pull: &[f64],
        refusal: &mut Option<Refusal>,
    ) -> Option<Accepted> {
        let n = norm(pg).max(1e-300);
        let dir: Vec<f64> = pg.iter().map(|v| -v / n).collect();
        let r = self.length;
        let mut band = vec![r / 4.0, r, 4.0 * r];
        for _ in 0..BAND_ROUNDS {
            if let Some((next, step, a)) = search(prob, cur, lin, &dir, &band, false, refusal) {
                self.length = a;
                return Some((next, step));
            }
            band.iter_mut().for_each(|a| *a /= 10.0);
        }
        None
    }

    fn scale(&self) -> f64 {
        self.length
    }
}

/// L-BFGS on the projected gradient; a failed quasi-Newton direction falls
/// back once to a steepest-descent step.
#[derive(Debug, Clone)]
pub struct Lbfgs {
    memory: lbfgs::Lbfgs,
    pairs: usize,
    fallback: SteepestDescent,
}

impl Lbfgs {
    pub fn new() -> Self {
        Lbfgs {
            memory: lbfgs::Lbfgs::new(LBFGS_MEMORY),
            pairs: 0,
            fallback: SteepestDescent::new(),
        }
    }
}

impl CostStep for Lbfgs {
    fn step(
        &mut self,
        prob: &Problem,
        cur: &Iterate,
        lin: &Linearisation,
        pg: &[f64],
        pull: &[f64],
        refusal: &mut Option<Refusal>,
    ) -> Option<Accepted> {
        if !self.memory.is_empty() {
            let mut d = self.memory.direction(pg);
            lin.project(&mut d);
            if let Some((next, step, _)) = search(prob, cur, lin, &d, &LBFGS_SCALES, true, refusal)
            {
                return Some((next, step));
            }
            self.memory.clear();
        }
        self.fallback.step(prob, cur, lin, pg, pull, refusal)
    }

    fn scale(&self) -> f64 {
        self.fallback.scale()
    }

    fn learn(&mut self, s: Vec<f64>, y: Vec<f64>) {
        self.memory.push(s, y);
        self.pairs += 1;
        if self.pairs.is_multiple_of(LBFGS_RESTART) {
            self.memory.clear();
        }
    }

    fn forget(&mut self) {
        self.memory.clear();
    }
}

/// Try the correction plus `a * dir` for each scale `a`; the best trial that
/// meets the constraints and passes Armijo's test on the objective, with the
/// scale it took (`first`: take the first such, as a line search).
fn search(
    prob: &Problem,
    cur: &Iterate,
    lin: &Linearisation,
    dir: &[f64],
    scales: &[f64],
    first: bool,
    refusal: &mut Option<Refusal>,
) -> Option<(Iterate, Vec<f64>, f64)> {
    let correction = lin.constraint_step(1.0);
    let pred_correction = dot(&lin.g, &correction);
    let slope = dot(&lin.g, dir);
    if slope >= 0.0 {
        *refusal = Some(Refusal::NotBetter);
        return None;
    }
    let mut best: Option<(Iterate, Vec<f64>, f64)> = None;
    for &a in scales {
        let mut step = correction.clone();
        axpy(&mut step, a, dir);
        match trial_with_correction(prob, cur, lin, &mut step) {
            Ok(next) => {
                let armijo = cur.objective + pred_correction + ARMIJO * a * slope;
                if next.psi_norm <= 1.0
                    && next.objective < armijo.min(cur.objective + pred_correction.max(0.0))
                {
                    if best.as_ref().is_none_or(|b| next.objective < b.0.objective) {
                        best = Some((next, step, a));
                    }
                    if first {
                        break;
                    }
                } else {
                    *refusal = Some(Refusal::NotBetter);
                }
            }
            Err(r) => *refusal = Some(r),
        }
    }
    best
}
