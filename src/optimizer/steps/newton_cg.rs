//! The default cost step: truncated Newton in a trust region on the
//! constraint tangent space (Steihaug CG on finite-difference Hessian-vector
//! products of the Lagrangian), plus the constraint correction, judged on
//! an augmented Lagrangian merit (`J + nu.psi~ + mu/2 |psi~|^2`).

use super::descent::SteepestDescent;
use super::{Accepted, CostStep, trial_with_correction};
use crate::adjoint::Workspace;
use crate::optimizer::active_set::{ACTIVE_SET_PASSES, held_after, onto_bound};
use crate::optimizer::newton::{NewtonStep, steihaug};
use crate::optimizer::problem::{Iterate, Problem, Refusal};
use crate::optimizer::space::{Linearisation, axpy, dot, norm};

/// Trust-region radius of the first Newton step (scaled metric: 1 is an RMS
/// pitch change of 1 rad over the glide), its bounds, and the ratio-test
/// thresholds that grow and shrink it.
const INITIAL_RADIUS: f64 = 0.05;
const MAX_RADIUS: f64 = 2.0;
const MIN_RADIUS: f64 = 1e-9;
const RATIO_GROW: f64 = 0.75;
const RATIO_SHRINK: f64 = 0.25;
const RATIO_ACCEPT: f64 = 0.1;
/// Step of the finite-difference Hessian-vector product (scaled metric). The
/// gradient is exact for the discrete map to round-off (~1e-12 relative), so
/// a forward difference this short is accurate to ~1e-5 relative.
const HESSIAN_FD_STEP: f64 = 1e-6;
/// Most Hessian-vector products (one simulation + one sweep each) per Newton step.
const MAX_PRODUCTS: usize = 60;
/// CG's residual goal as a share of `sqrt(gamma_target)`, and the loosest
/// relative forcing that goal may set (0.5 made the step a scaled gradient
/// step and crawled).
const GOAL_RESIDUAL_SHARE: f64 = 0.1;
const MAX_FORCING: f64 = 0.1;
/// Back-tracking of a refused step: tries and the factor each.
const BACKTRACKS: usize = 8;
const BACKTRACK: f64 = 0.25;
/// The merit's price of psi as a multiple of the correction's second-order
/// cost (`mu/2 |psi~|^2 = 2 x` that cost): the full correction's predicted
/// gain is then at least its cost.
const MERIT_PSI_PRICE: f64 = 4.0;
/// Below this share of the objective, merit differences are round-off.
const MERIT_NOISE: f64 = 1e-12;

/// The constraint correction's share of the model change of a composite
/// step of scale `a`: `a slope + a^2 curvature` (kg).
#[derive(Debug, Default, Clone, Copy)]
struct CorrectionModel {
    slope: f64,
    curvature: f64,
}

impl CorrectionModel {
    fn change(&self, a: f64) -> f64 {
        a * self.slope + a * a * self.curvature
    }
}

/// Truncated Newton: the trust radius carries over between iterations.
pub struct NewtonCg {
    radius: f64,
    /// The model decrease of the last accepted step if it was a whole step
    /// inside the trust region: about how far the minimum is (kg).
    interior_decrease: Option<f64>,
    ws: Workspace,
    /// When Newton cannot improve (bad curvature far from the optimum, or a
    /// model boundary): one steepest-descent step instead.
    fallback: SteepestDescent,
}

impl NewtonCg {
    pub fn new() -> Self {
        NewtonCg {
            radius: INITIAL_RADIUS,
            interior_decrease: None,
            ws: Workspace::default(),
            fallback: SteepestDescent::new(),
        }
    }
}

impl CostStep for NewtonCg {
    fn step(
        &mut self,
        prob: &Problem,
        cur: &Iterate,
        lin: &Linearisation,
        pg: &[f64],
        pull: &[f64],
        refusal: &mut Option<Refusal>,
    ) -> Option<Accepted> {
        let mut model = Model {
            prob,
            cur,
            lin: lin.clone(),
            pg: pg.to_vec(),
            pull,
            ws: &mut self.ws,
        };
        match model.step(&mut self.radius, refusal) {
            Some((accepted, interior_decrease)) => {
                self.interior_decrease = interior_decrease;
                Some(accepted)
            }
            None => {
                self.interior_decrease = None;
                self.fallback.step(prob, cur, lin, pg, pull, refusal)
            }
        }
    }

    fn scale(&self) -> f64 {
        self.radius
    }

    fn distance_to_minimum(&self) -> Option<f64> {
        self.interior_decrease
    }

    /// Under another objective the last step's prediction says nothing.
    fn forget(&mut self) {
        self.interior_decrease = None;
    }
}

/// One Newton step's context: the iterate, its linearisation (the step may
/// hold more nodes on the bound) and a sweep workspace.
struct Model<'a, 'p> {
    prob: &'a Problem<'p>,
    cur: &'a Iterate,
    lin: Linearisation,
    pg: Vec<f64>,
    pull: &'a [f64],
    ws: &'a mut Workspace,
}

impl Model<'_, '_> {
    /// `P H P v` for the Lagrangian `J + nu.psi~` with the multipliers held: the
    /// forward difference of its gradient along `v`.
    fn hessian_product(&mut self, v: &[f64]) -> Option<Vec<f64>> {
        let nv = norm(v);
        if nv == 0.0 {
            return Some(vec![0.0; v.len()]);
        }
        let mut v = v.to_vec();
        self.lin.project(&mut v);
        let base = self.pg.clone();
        let mut hv = self.gradient_difference(&v, HESSIAN_FD_STEP / nv, &base)?;
        self.lin.project(&mut hv);
        Some(hv)
    }

    /// `(gL(cur + eps v) - base) / eps`: the forward difference of the
    /// Lagrangian gradient (this linearisation's metric and multipliers)
    /// along `v`, against `base`, its value here (projected or not, as the
    /// caller compares). `None` if the probe does not fly or is not finite.
    fn gradient_difference(&mut self, v: &[f64], eps: f64, base: &[f64]) -> Option<Vec<f64>> {
        let step: Vec<f64> = v.iter().map(|x| x * eps).collect();
        let prob = self.prob;
        let at = self.lin.apply(&step, &self.cur.variables(), &prob.free);
        let probe = prob.fly_variables(at).ok()?;
        let grads = prob.gradients(&probe, self.ws);
        let mut d = self
            .lin
            .lagrangian_gradient_of(grads, &prob.free, &prob.tol);
        for (x, b) in d.iter_mut().zip(base) {
            *x = (*x - b) / eps;
        }
        d.iter().all(|x| x.is_finite()).then_some(d)
    }

    /// The Lagrangian model's terms of the constraint correction `c` in a
    /// composite step `a (c + n)`: `a gL.c + a^2 (n.Hc + c.Hc / 2)`, from one
    /// more (unprojected) Hessian product along `c`.
    fn correction_model(&mut self, c: &[f64], n: &[f64]) -> CorrectionModel {
        let nc = norm(c);
        if nc == 0.0 {
            return CorrectionModel::default();
        }
        let lg = self.lin.lagrangian_gradient_with(&self.lin);
        let Some(hc) = self.gradient_difference(c, HESSIAN_FD_STEP / nc, &lg) else {
            return CorrectionModel::default();
        };
        CorrectionModel {
            slope: dot(&lg, c),
            curvature: dot(n, &hc) + 0.5 * dot(c, &hc),
        }
    }

    /// The trust-region subproblem: preconditioned Steihaug CG on the
    /// projected gradient. The preconditioner is `P M^-1 P` with `M` the
    /// identity plus the alpha-rate regulariser's (scaled) Hessian: CG meets
    /// the regulariser's stiff, exactly known high-frequency curvature
    /// already inverted, its trust region is an ellipsoid that lets smooth
    /// changes go further than rough ones, and Gamma measured with it does
    /// not demand that round-off-sized node wiggles be resolved.
    fn solve(&mut self, radius: f64, forcing: f64) -> Option<NewtonStep> {
        let lin = self.lin.clone();
        let prob = self.prob;
        let scales = prob.node_scales(&lin, self.cur);
        let precondition = |r: &[f64]| {
            let mut x = r.to_vec();
            lin.project(&mut x);
            prob.precondition_nodes(&lin, &scales, &mut x);
            lin.project(&mut x);
            x
        };
        let metric = |v: &[f64]| {
            let mut x = v.to_vec();
            prob.apply_node_metric(&lin, &scales, &mut x);
            x
        };
        let g = self.pg.clone();
        let gamma = dot(&g, &precondition(&g));
        let forcing = goal_forcing(forcing, gamma, self.prob.gamma_target);
        steihaug(
            &g,
            radius,
            forcing,
            MAX_PRODUCTS,
            |v| self.hessian_product(v),
            precondition,
            metric,
        )
    }

    /// One trust-region Newton step on the tangent space plus the constraint
    /// correction, judged on the Lagrangian merit `J + nu.psi~` (to first order
    /// the correction leaves it unchanged, so the tangent model predicts it).
    /// The accepted step, and its predicted decrease if it was the whole
    /// step and ended inside the trust region.
    fn step(
        &mut self,
        radius: &mut f64,
        refusal: &mut Option<Refusal>,
    ) -> Option<(Accepted, Option<f64>)> {
        let g_norm = norm(&self.pg);
        // CG stops at a residual of forcing * its start: tight enough that the
        // step resolves the stiff directions (0.5 made it a scaled gradient
        // step and crawled), tighter still near the optimum.
        let forcing = (0.1 * g_norm.sqrt()).min(0.01);
        let mut newton = self.solve(*radius, forcing)?;
        // Nodes the step would push through the alpha bound join the held set
        // (on the bound) and the step is recomputed without them: a clipped
        // step is not the step the model predicted.
        let limit = self.prob.cfg.bounds.alpha_max_rad;
        let alpha_box = self.prob.alpha_map.holds_nodes();
        let passes = if alpha_box || self.lin.n_powered > 0 {
            ACTIVE_SET_PASSES
        } else {
            0
        };
        for _ in 0..passes {
            let Some(held) = held_after(&self.lin, self.cur, &newton.step, limit, alpha_box) else {
                break;
            };
            if !self.lin.hold(&held) {
                break;
            }
            self.pg = self.lin.projected_gradient();
            newton = self.solve(*radius, forcing)?;
        }
        // Held nodes move onto the bound along the step (Bertsekas' projected
        // Newton: the projection of a gradient step for them), so the step is
        // continuous in its scale; to first order that lowers the merit by
        // -P g . onto_bound.
        let onto = onto_bound(&self.lin, self.cur, limit);
        let snap_slope = dot(self.pull, &onto);
        let correction = self.lin.constraint_step(1.0);
        let cm = self.correction_model(&correction, &newton.step);
        let (prob, cur, lin, pg) = (self.prob, self.cur, &self.lin, &self.pg);
        let tol = &prob.tol;
        let psi2 = |it: &Iterate| {
            it.psi
                .iter()
                .zip(tol)
                .map(|(p, t)| (p / t).powi(2))
                .sum::<f64>()
        };
        let psi2_cur = psi2(cur);
        // The Lagrangian merit alone does not reward a smaller psi: near the
        // optimum, the correction of a within-tolerance psi (~0.1 of the
        // tolerance, as after a change of step) costs ~1e-7 kg at second
        // order, against Newton gains of 1e-8 kg, and every trial scale was
        // refused alike. mu prices psi at MERIT_PSI_PRICE times that cost
        // (Byrd-Omojokun's rule: the step must buy its feasibility).
        let mu = if psi2_cur > 0.0 {
            MERIT_PSI_PRICE * cm.curvature.max(0.0) / psi2_cur
        } else {
            0.0
        };
        let merit = |it: &Iterate| {
            it.objective
                + (0..lin.constraints())
                    .map(|i| lin.nu[i] * it.psi[i] / tol[i])
                    .sum::<f64>()
                + 0.5 * mu * psi2(it)
        };
        let step_norm = newton.length;
        let mut a = 1.0;
        for _ in 0..BACKTRACKS {
            // The whole composite step scales: a correction applied in full at
            // every trial scale changes the merit at second order however
            // short the Newton part, and would refuse every scale alike.
            let mut step: Vec<f64> = correction.iter().map(|c| a * c).collect();
            axpy(&mut step, a, &newton.step);
            axpy(&mut step, a, &onto);
            let feasibility = 0.5 * mu * psi2_cur * (1.0 - (1.0 - a) * (1.0 - a));
            let predicted =
                -newton.model_change(pg, a) - a * snap_slope - cm.change(a) + feasibility;
            if predicted <= 0.0 {
                *refusal = Some(Refusal::NotBetter);
                return None;
            }
            let trial = trial_with_correction(prob, cur, lin, &mut step);
            log_trial(lin, cur, &newton, a, predicted, &trial, merit);
            match trial {
                Ok(next) if next.psi_norm <= 1.0 => {
                    let actual = merit(cur) - merit(&next);
                    let noise = MERIT_NOISE * cur.objective.abs();
                    if actual >= RATIO_ACCEPT * predicted - noise {
                        let rho = actual / predicted;
                        if rho > RATIO_GROW && newton.on_boundary && a == 1.0 {
                            *radius = (2.0 * *radius).min(MAX_RADIUS);
                        } else if rho < RATIO_SHRINK {
                            *radius = (0.5 * a * step_norm).max(MIN_RADIUS);
                        }
                        let interior = (a == 1.0 && !newton.on_boundary).then_some(predicted);
                        return Some(((next, step), interior));
                    }
                    *refusal = Some(Refusal::NotBetter);
                }
                Ok(_) => *refusal = Some(Refusal::NotBetter),
                Err(r) => *refusal = Some(r),
            }
            a *= BACKTRACK;
            *radius = (a * step_norm).max(MIN_RADIUS);
        }
        None
    }
}

/// CG's relative forcing for a step from stationarity `gamma` toward
/// `gamma_target`: `forcing`, but no tighter than the goal needs. The new
/// gradient is about CG's residual, so a residual of a share of
/// `sqrt(gamma_target)` meets it; an augmented-Lagrangian round's early,
/// loose goal would otherwise be solved to the final one's precision and
/// then discarded with the multipliers.
fn goal_forcing(forcing: f64, gamma: f64, gamma_target: f64) -> f64 {
    if gamma <= 0.0 {
        return forcing;
    }
    forcing
        .max(GOAL_RESIDUAL_SHARE * (gamma_target / gamma).sqrt())
        .min(MAX_FORCING.max(forcing))
}

/// The step log (`RUST_LOG=edlopt::optimizer=debug`): each trial's scale,
/// predicted and actual merit decrease, and where the Newton part lives.
fn log_trial(
    lin: &Linearisation,
    cur: &Iterate,
    newton: &NewtonStep,
    a: f64,
    predicted: f64,
    trial: &Result<Iterate, Refusal>,
    merit: impl Fn(&Iterate) -> f64,
) {
    if !tracing::enabled!(tracing::Level::DEBUG) {
        return;
    }
    let nd = lin.n_design;
    let d = &newton.step;
    let design = norm(&d[..nd]);
    let nodes = &d[nd..];
    let (peak, peak_node) = nodes
        .iter()
        .enumerate()
        .fold((0.0_f64, 0), |(m, k), (n, x)| {
            if x.abs() > m { (x.abs(), n) } else { (m, k) }
        });
    // Share of the node part in the tenth of the grid at the entry end.
    let tail = nodes.len() - nodes.len() / 10;
    let tail_share = norm(&nodes[tail..]) / norm(nodes).max(1e-300);
    let (actual, psi_norm, dobj) = match trial {
        Ok(n) => (
            merit(cur) - merit(n),
            n.psi_norm,
            cur.objective - n.objective,
        ),
        Err(_) => (f64::NAN, f64::NAN, f64::NAN),
    };
    tracing::debug!(
        a,
        length = newton.length,
        products = newton.products,
        on_boundary = newton.on_boundary,
        predicted,
        actual,
        ratio = actual / predicted,
        objective_decrease = dobj,
        psi_norm,
        design,
        peak,
        peak_node,
        nodes = nodes.len(),
        tail_share,
        refused = ?trial.as_ref().err(),
        "newton trial"
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_forcing_loosens_to_the_goal_and_no_further() {
        // Far from a tight goal: the default.
        assert_eq!(goal_forcing(0.01, 1e4, 1e-6), 0.01);
        // Near a loose goal: residual 0.1 sqrt(1e-2) = 0.01 of sqrt(1) = 1.
        assert!((goal_forcing(1e-3, 1.0, 1e-2) - 0.01).abs() < 1e-15);
        // At the goal already: capped, never a gradient step.
        assert_eq!(goal_forcing(1e-3, 1e-3, 1e-2), MAX_FORCING);
        assert_eq!(goal_forcing(0.01, 0.0, 1e-2), 0.01);
    }
}
