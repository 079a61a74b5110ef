//! The iteration: constraint-first phase, then cost descent along the
//! constraint surface (ALGORITHM.md §4–5), with a step search and stopping
//! rules that say which one fired.

use super::lbfgs::Lbfgs;
use super::newton::{NewtonStep, steihaug};
use super::smoothing::RateSmoothing;
use super::space::{
    FreeDesign, Linearisation, axpy, design_array, dot, glide_interval, hat_weight, norm,
};
use super::{External, Interrupt, Observer, StartPoint};
use crate::adjoint::{Gradients, Workspace, gradients_into};
use crate::case::{
    CONE_HALF_ANGLE_DEG, Case, Direction, PARACHUTE_DIAMETER_M, Problem, SWITCH_TIME_S,
};
use crate::dynamics::{Phase, flight_path_angle_rad};
use crate::result::{
    ActiveBounds, ConstraintViolation, DesignOut, MassBreakdown, ProgressEvent, SolveResult,
    SolveStatus, SolverEcho, TrajectoryOut,
};
use crate::simulator::{
    AlphaGrid, AlphaSchedule, ControlLaw, Design, SimConfig, SimError, Trajectory, simulate,
};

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
}

impl Settings {
    pub fn from_case(case: &Case) -> Settings {
        let s = &case.solver;
        Settings {
            max_iterations: s.max_iterations.unwrap_or(500),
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
            alpha_rate_weight: s.alpha_rate_weight.unwrap_or(match case.problem {
                Problem::Glide => 0.0,
                Problem::GlideParachute => DEFAULT_ALPHA_RATE_WEIGHT_COUPLED,
            }),
        }
    }

    fn smoothing(&self, cfg: &SimConfig) -> RateSmoothing {
        RateSmoothing {
            weight: self.alpha_rate_weight,
            step_s: cfg.step_s,
        }
    }
}

/// Default weight of the alpha-rate regulariser in the coupled problem
/// (kg s / rad^2; see `smoothing`): a 10 deg/s rate held for 10 s costs
/// 3e-4 kg, a 97 deg jump between 0.025 s nodes 0.11 kg. Measured on the
/// coupled baseline: without it the theta history re-flown at half the step
/// misses the entry state by 80 m; with it by a few metres, and the mass is
/// 0.15 kg lower. The glide problem defaults to none: its answers are already
/// step-independent (19 m at most, Qmax 400), and with the regulariser the
/// alpha box's active set on Qmax 400 shrinks a node per iteration and stalls.
pub const DEFAULT_ALPHA_RATE_WEIGHT_COUPLED: f64 = 1e-3;

/// Restart period of the L-BFGS memory (iterations): curvature learnt while a
/// large penalty dominated misleads once the bound is met.
const LBFGS_RESTART: u32 = 25;

/// The built-in first guess: alpha linear in time from `alpha_landing` at
/// t = 0 to `alpha_entry` at t = -GUESS_SPAN_S (held beyond), the pair picked
/// from a coarse grid as the one whose trajectory misses the entry state least
/// (counting the bound penalties as a miss too).
const GUESS_SPAN_S: f64 = 200.0;
const GUESS_STEP_S: f64 = 0.1;
const GUESS_ALPHAS_DEG: [f64; 17] = [
    -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0,
    60.0, 70.0,
];

fn default_alpha_guess(cfg: &SimConfig, design: &Design) -> AlphaSchedule {
    let miss_scale = [1000.0, 1000.0, 10.0];
    let mut best = (f64::INFINITY, 20.0, 20.0);
    for &a0 in &GUESS_ALPHAS_DEG {
        for &a1 in &GUESS_ALPHAS_DEG {
            let alpha = linear_guess(a0, a1);
            if let Ok(t) = simulate(cfg, design, ControlLaw::Alpha(&alpha)) {
                // The miss, plus the bound penalty in units of 10 kg: a guess that
                // already respects the Q bound spares the cost phase a long descent.
                let miss = scaled_norm(&t.psi(&cfg.entry), &miss_scale) + t.penalty() / 10.0;
                if miss < best.0 && t.max_abs_alpha_rad(&cfg.wind) < cfg.bounds.alpha_max_rad {
                    best = (miss, a0, a1);
                }
            }
        }
    }
    linear_guess(best.1, best.2)
}

fn linear_guess(alpha_landing_deg: f64, alpha_entry_deg: f64) -> AlphaSchedule {
    AlphaSchedule {
        points: vec![
            (-GUESS_SPAN_S, alpha_entry_deg.to_radians()),
            (0.0, alpha_landing_deg.to_radians()),
        ],
    }
}

/// The current iterate.
struct Iterate {
    design: Design,
    traj: Trajectory,
    /// J = mass + penalty, as reported.
    cost: f64,
    /// What the optimiser minimises: J plus the alpha-rate regulariser.
    objective: f64,
    psi: [f64; 3],
    psi_norm: f64,
    smoothing: RateSmoothing,
}

impl Iterate {
    fn new(
        cfg: &SimConfig,
        design: Design,
        traj: Trajectory,
        tol: &[f64; 3],
        smoothing: RateSmoothing,
    ) -> Iterate {
        let psi = traj.psi(&cfg.entry);
        let psi_norm = scaled_norm(&psi, tol);
        let cost = traj.cost();
        Iterate {
            design,
            cost,
            objective: cost + smoothing.value(traj.control_nodes()),
            traj,
            psi,
            psi_norm,
            smoothing,
        }
    }

    /// A trial iterate, with this one's regulariser.
    fn next(&self, cfg: &SimConfig, design: Design, traj: Trajectory, tol: &[f64; 3]) -> Iterate {
        Iterate::new(cfg, design, traj, tol, self.smoothing)
    }

    /// The sweep's gradients plus the regulariser's.
    fn gradients<'w>(&self, cfg: &SimConfig, ws: &'w mut Workspace) -> &'w Gradients {
        with_smoothing(cfg, &self.design, &self.traj, self.smoothing, ws)
    }
}

/// [`gradients_into`] along `traj` with the regulariser's gradient added to the cost's.
fn with_smoothing<'w>(
    cfg: &SimConfig,
    design: &Design,
    traj: &Trajectory,
    smoothing: RateSmoothing,
    ws: &'w mut Workspace,
) -> &'w Gradients {
    let grads = gradients_into(cfg, design, traj, ws);
    smoothing.add_gradient(traj.control_nodes(), &mut grads.cost_control);
    grads
}

fn scaled_norm(psi: &[f64; 3], tol: &[f64; 3]) -> f64 {
    ((psi[0] / tol[0]).powi(2) + (psi[1] / tol[1]).powi(2) + (psi[2] / tol[2]).powi(2)).sqrt()
}

/// Why a trial step was refused.
enum Refusal {
    Model(SimError),
    NotBetter,
}

/// The simulation setup the optimiser flies: the case's, with the alpha-bound
/// penalty off, because the optimiser's control is alpha on the grid and its
/// bound a box the iterates never leave. (A penalty would only see the
/// finite-difference probes that cross the bound, one-sidedly, and wreck the
/// Hessian-vector products.)
fn optimiser_config(case: &Case) -> SimConfig {
    let mut cfg = SimConfig::from_case(case);
    cfg.bounds.alpha_weight = 0.0;
    cfg
}

/// Solve with explicit settings (see [`super::solve`]).
pub fn solve_with(
    case: &Case,
    settings: &Settings,
    start: Option<&StartPoint>,
    observer: &mut dyn Observer,
    interrupt: Interrupt,
) -> SolveResult {
    if start.is_none()
        && let Some(coarse) = coarse_start(case, settings, interrupt)
    {
        return solve_from(case, settings, Some(&coarse), observer, interrupt);
    }
    solve_from(case, settings, start, observer, interrupt)
}

/// Step of the coarse pre-solve of a fine-stepped case without a warm start.
const COARSE_STEP_S: f64 = 0.05;
/// Its iteration budget.
const COARSE_ITERATIONS: u32 = 200;

/// Solve a fine-stepped case (the coupled default, 0.025 s) once at 0.05 s
/// from the built-in guess and start the fine solve from that answer, when it
/// meets the constraints. From the thesis' guess the constraint phase found
/// the entry state at 0.05 s but not at 0.025 s (Qmax 600 coupled: infeasible
/// after 500 iterations); re-flown at the fine step the coarse answer misses by
/// ~160 m, which the fine constraint phase removes in a few iterations. The
/// coarse solve reports no progress and counts no iterations.
fn coarse_start(case: &Case, settings: &Settings, interrupt: Interrupt) -> Option<StartPoint> {
    if SimConfig::from_case(case).step_s >= COARSE_STEP_S {
        return None;
    }
    let mut coarse = case.clone();
    coarse.solver.step_s = Some(COARSE_STEP_S);
    let coarse_settings = Settings {
        max_iterations: settings.max_iterations.min(COARSE_ITERATIONS),
        ..settings.clone()
    };
    let r = solve_from(
        &coarse,
        &coarse_settings,
        None,
        &mut super::NoObserver,
        interrupt,
    );
    let feasible = matches!(r.status, SolveStatus::Converged | SolveStatus::Stalled);
    feasible.then(|| StartPoint::from_result(&r))
}

/// Solve from a given start (or the built-in guess).
fn solve_from(
    case: &Case,
    settings: &Settings,
    start: Option<&StartPoint>,
    observer: &mut dyn Observer,
    interrupt: Interrupt,
) -> SolveResult {
    let cfg = optimiser_config(case);
    let tol = settings.tolerance;
    let free = free_design(case);

    let first = first_iterate(case, &cfg, start, &tol, settings.smoothing(&cfg));
    let mut cur = match first {
        Ok(it) => it,
        Err((design, e)) => return model_failure(case, &cfg, settings, &design, &e),
    };
    let mut ws = Workspace::default();
    let mut ws_product = Workspace::default();
    let mut radius = INITIAL_RADIUS;
    let mut lbfgs = Lbfgs::new(10);
    let mut previous: Option<(Linearisation, Vec<f64>)> = None;
    let mut step_length = 0.02;
    let mut damping = 1e-3;
    let mut cost_history: Vec<f64> = Vec::new();
    let mut gamma = f64::NAN;
    let mut iteration = 0u32;
    let mut last_refusal: Option<Refusal> = None;

    let (status, reason) = loop {
        match interrupt.fired() {
            Some(External::Cancelled) => {
                break (SolveStatus::Cancelled, "cancelled by request".to_string());
            }
            // The best iterate so far, with the status its constraints earn.
            Some(External::TimeLimit(limit)) => {
                let status = if cur.psi_norm > 1.0 {
                    SolveStatus::Infeasible
                } else {
                    SolveStatus::Stalled
                };
                break (
                    status,
                    format!("wall-clock limit of {} s reached", limit.as_secs_f64()),
                );
            }
            None => {}
        }
        let grads = cur.gradients(&cfg, &mut ws);
        let Some(mut lin) = Linearisation::new(&cur.traj, grads, &free, &tol, &cur.psi) else {
            break (
                SolveStatus::Failed,
                "the constraint Jacobian is singular: the controls cannot move the entry state"
                    .into(),
            );
        };
        let constraint_phase = cur.psi_norm > 1.0;
        let limit = cfg.bounds.alpha_max_rad;
        let near = near_bound(&lin, &cur.traj, limit);
        lin.hold_for_corrections(&near);
        // How the Lagrangian pulls every variable, held ones included: the
        // sign on a held node says whether the bound is really active.
        let mut pull = lin.projected_gradient();
        if !constraint_phase {
            pull = hold_active_set(&mut lin, near, cur.traj.control_nodes());
        }
        let pg = lin.projected_gradient();
        gamma = dot(&pg, &precondition(&lin, cur.smoothing, &pg));

        // L-BFGS pair from the step just taken, on the Lagrangian gradient.
        if let Some((prev, step)) = previous.take()
            && !constraint_phase
        {
            let y_old = prev.lagrangian_gradient_with(&lin);
            let mut y = pg.clone();
            for (yi, oi) in y.iter_mut().zip(&y_old) {
                *yi -= oi;
            }
            lbfgs.push(step, y);
            if iteration.is_multiple_of(LBFGS_RESTART) {
                lbfgs.clear();
            }
        }

        observer.observe_iter(&progress(
            &cfg,
            &cur,
            iteration,
            gamma,
            step_length,
            constraint_phase,
        ));
        if !constraint_phase && gamma <= settings.gamma_tolerance {
            break (
                SolveStatus::Converged,
                "gamma and constraint tolerance met".into(),
            );
        }
        if iteration >= settings.max_iterations {
            break if constraint_phase {
                (
                    SolveStatus::Infeasible,
                    "iteration limit reached with the constraints not met".into(),
                )
            } else {
                (
                    SolveStatus::Stalled,
                    "iteration limit reached with the constraints met".into(),
                )
            };
        }
        if !constraint_phase && stalled(&cost_history, settings) {
            break (
                SolveStatus::Stalled,
                format!(
                    "cost changed less than {} kg over {} iterations",
                    settings.stall_cost_kg, settings.stall_iterations
                ),
            );
        }
        iteration += 1;

        // A cost step along the given L-BFGS memory (empty: steepest descent).
        let cost_step_with =
            |lbfgs: &Lbfgs, step_length: &mut f64, refusal: &mut Option<Refusal>| {
                cost_step(
                    &cfg,
                    &cur,
                    &lin,
                    &pg,
                    &free,
                    settings,
                    &tol,
                    lbfgs,
                    step_length,
                    refusal,
                )
            };
        let accepted = if constraint_phase {
            lbfgs.clear();
            constraint_step(
                &cfg,
                &cur,
                &lin,
                &free,
                settings,
                &tol,
                &mut damping,
                &mut last_refusal,
            )
        } else if settings.direction == Direction::NewtonCg {
            let mut newton = NewtonContext {
                cfg: &cfg,
                cur: &cur,
                lin: lin.clone(),
                pg: pg.clone(),
                pull: &pull,
                free: &free,
                tol: &tol,
                ws: &mut ws_product,
            };
            match newton.step(&mut radius, &mut last_refusal) {
                Some(accepted) => {
                    step_length = radius;
                    Some(accepted)
                }
                // Newton could not improve (bad curvature far from the optimum,
                // or a model boundary): one steepest-descent step instead.
                None => cost_step_with(&Lbfgs::new(0), &mut step_length, &mut last_refusal),
            }
        } else {
            let result = cost_step_with(&lbfgs, &mut step_length, &mut last_refusal);
            if result.is_none() && !lbfgs.is_empty() {
                // A quasi-Newton direction that fails is dropped once for steepest descent.
                lbfgs.clear();
                cost_step_with(&lbfgs, &mut step_length, &mut last_refusal)
            } else {
                result
            }
        };
        match accepted {
            Some((next, step)) => {
                if !constraint_phase {
                    let mut s = step;
                    lin.project(&mut s);
                    previous = Some((lin, s));
                }
                cur = hold_beyond_cutoff(&cfg, next, &tol);
                cost_history.push(cur.objective);
            }
            None => {
                let why = match &last_refusal {
                    Some(Refusal::Model(e)) => format!("every trial step left the model: {e}"),
                    _ => "no trial step improved".into(),
                };
                break if constraint_phase {
                    match last_refusal {
                        Some(Refusal::Model(SimError::NonFinite { .. })) => {
                            (SolveStatus::Diverged, why)
                        }
                        Some(Refusal::Model(_)) => (SolveStatus::OutOfModel, why),
                        _ => (
                            SolveStatus::Infeasible,
                            format!("constraint violation cannot be reduced: {why}"),
                        ),
                    }
                } else {
                    (SolveStatus::Stalled, format!("step search failed: {why}"))
                };
            }
        }
    };
    let final_status = if status == SolveStatus::Stalled && cur.psi_norm > 1.0 {
        SolveStatus::Infeasible
    } else {
        status
    };
    finish(
        case,
        &cfg,
        settings,
        &cur,
        final_status,
        reason,
        iteration,
        gamma,
    )
}

/// Constraint-only step: Levenberg-Marquardt on |psi~|^2 in the metric.
///
/// Far from feasible the linearisation can be poor (a trajectory flown near
/// the lift peak has small first-order sensitivities, so the plain least-norm
/// step asks for radians of pitch change); the damping `mu` moves the step
/// from Newton's (mu -> 0) toward steepest descent of the violation, and adapts.
#[allow(clippy::too_many_arguments)]
fn constraint_step(
    cfg: &SimConfig,
    cur: &Iterate,
    lin: &Linearisation,
    free: &FreeDesign,
    settings: &Settings,
    tol: &[f64; 3],
    damping: &mut f64,
    refusal: &mut Option<Refusal>,
) -> Option<(Iterate, Vec<f64>)> {
    for _ in 0..20 {
        let full = lin.damped_constraint_step(settings.constraint_gain, *damping);
        let scale = bound_fraction(lin, &full, &cur.design, free, cfg);
        let step: Vec<f64> = full.iter().map(|v| v * scale).collect();
        match trial(cfg, cur, lin, &step, free, tol) {
            Ok(next) if next.psi_norm < cur.psi_norm => {
                *damping = (*damping / 3.0).max(1e-9);
                return Some((next, step));
            }
            Ok(_) => *refusal = Some(Refusal::NotBetter),
            Err(r) => *refusal = Some(r),
        }
        *damping = (*damping * 4.0).max(1e-6);
    }
    None
}

/// Cost step along the constraint surface plus the constraint correction.
#[allow(clippy::too_many_arguments)]
fn cost_step(
    cfg: &SimConfig,
    cur: &Iterate,
    lin: &Linearisation,
    pg: &[f64],
    free: &FreeDesign,
    settings: &Settings,
    tol: &[f64; 3],
    lbfgs: &Lbfgs,
    step_length: &mut f64,
    refusal: &mut Option<Refusal>,
) -> Option<(Iterate, Vec<f64>)> {
    let correction = lin.constraint_step(1.0);
    let pred_correction = dot(&lin.g, &correction);
    let use_lbfgs = settings.direction == Direction::Lbfgs && !lbfgs.is_empty();
    let (dir, candidates): (Vec<f64>, Vec<f64>) = if use_lbfgs {
        let mut d = lbfgs.direction(pg);
        lin.project(&mut d);
        (d, vec![1.0, 0.3, 0.1, 0.03, 0.01, 3e-3, 1e-3])
    } else {
        let n = norm(pg).max(1e-300);
        let d: Vec<f64> = pg.iter().map(|v| -v / n).collect();
        let r = *step_length;
        (d, vec![r / 4.0, r, 4.0 * r])
    };
    let slope = dot(&lin.g, &dir);
    if slope >= 0.0 {
        *refusal = Some(Refusal::NotBetter);
        return None;
    }
    let mut best: Option<(Iterate, Vec<f64>, f64)> = None;
    let mut tries = 0;
    let mut scale_list = candidates;
    loop {
        for &a in &scale_list {
            let mut step = correction.clone();
            axpy(&mut step, a, &dir);
            let frac = bound_fraction(lin, &step, &cur.design, free, cfg);
            if frac < 1.0 {
                for v in step.iter_mut() {
                    *v *= frac;
                }
            }
            match trial_with_correction(cfg, cur, lin, &mut step, free, tol) {
                Ok(next) => {
                    let armijo = cur.objective + pred_correction + 1e-4 * a * frac * slope;
                    if next.psi_norm <= 1.0
                        && next.objective < armijo.min(cur.objective + pred_correction.max(0.0))
                    {
                        let better = best.as_ref().is_none_or(|b| next.objective < b.0.objective);
                        if better {
                            best = Some((next, step, a));
                        }
                        if use_lbfgs {
                            break;
                        }
                    } else {
                        *refusal = Some(Refusal::NotBetter);
                    }
                }
                Err(r) => *refusal = Some(r),
            }
        }
        tries += 1;
        if best.is_some() || use_lbfgs || tries >= 4 {
            break;
        }
        // Steepest descent: all three failed, shrink the band tenfold.
        scale_list = scale_list.iter().map(|a| a / 10.0).collect();
    }
    let (next, step, a) = best?;
    if !use_lbfgs {
        *step_length = a;
    }
    Some((next, step))
}

/// Trust-region radius of the first Newton step (scaled metric: 1 is an RMS
/// pitch change of 1 rad over the glide).
const INITIAL_RADIUS: f64 = 0.05;
const MAX_RADIUS: f64 = 2.0;
const MIN_RADIUS: f64 = 1e-9;
/// Step of the finite-difference Hessian-vector product (scaled metric). The
/// gradient is exact for the discrete map to round-off (~1e-12 relative), so
/// a forward difference this short is accurate to ~1e-5 relative.
const HESSIAN_FD_STEP: f64 = 1e-6;
/// Times a Newton step is recomputed with the nodes it pushed through the bound held.
const ACTIVE_SET_PASSES: usize = 2;
/// Most Hessian-vector products (one simulation + one sweep each) per Newton step.
const MAX_PRODUCTS: usize = 60;

/// What a Newton step needs: the iterate, its linearisation and a sweep workspace.
struct NewtonContext<'a> {
    cfg: &'a SimConfig,
    cur: &'a Iterate,
    /// The iteration's linearisation; the step may hold more nodes on the bound.
    lin: Linearisation,
    pg: Vec<f64>,
    /// The Lagrangian gradient on every variable (see [`hold_active_set`]).
    pull: &'a [f64],
    free: &'a FreeDesign,
    tol: &'a [f64; 3],
    ws: &'a mut Workspace,
}

impl NewtonContext<'_> {
    /// The scaled step that puts every held node on the alpha bound.
    fn onto_bound(&self) -> Vec<f64> {
        let limit = self.cfg.bounds.alpha_max_rad;
        let alpha = self.cur.traj.control_nodes();
        let mut out = vec![0.0; self.lin.len()];
        for n in 0..self.lin.n_nodes {
            let j = self.lin.n_design + n;
            if self.lin.held[j] {
                let a = alpha.get(n).copied().unwrap_or(0.0);
                out[j] = (limit.copysign(a) - a) * self.lin.sqrt_w[j];
            }
        }
        out
    }

    /// The held set grown by the nodes `step` would carry past the alpha
    /// bound, or `None` if it carries none past.
    fn held_after(&self, step: &[f64]) -> Option<Vec<bool>> {
        let limit = self.cfg.bounds.alpha_max_rad;
        let alpha = self.cur.traj.control_nodes();
        let mut held = self.lin.held.clone();
        let mut grown = false;
        for n in 0..self.lin.n_nodes {
            let j = self.lin.n_design + n;
            let moved = alpha.get(n).copied().unwrap_or(0.0) + step[j] / self.lin.sqrt_w[j];
            if !held[j] && moved.abs() > limit {
                held[j] = true;
                grown = true;
            }
        }
        grown.then_some(held)
    }

    /// `P H P v` for the Lagrangian `J + nu.psi~` with the multipliers held: the
    /// forward difference of its gradient along `v`.
    fn hessian_product(&mut self, v: &[f64]) -> Option<Vec<f64>> {
        let nv = norm(v);
        if nv == 0.0 {
            return Some(vec![0.0; v.len()]);
        }
        let eps = HESSIAN_FD_STEP / nv;
        let mut v = v.to_vec();
        self.lin.project(&mut v);
        let step: Vec<f64> = v.iter().map(|x| x * eps).collect();
        let (alpha, design) = self.lin.apply(
            &step,
            self.cur.traj.control_nodes(),
            &self.cur.design,
            self.free,
        );
        let grid = AlphaGrid {
            step_s: self.cfg.step_s,
            alpha_rad: alpha,
        };
        let traj = simulate(self.cfg, &design, ControlLaw::AlphaGrid(&grid)).ok()?;
        let grads = with_smoothing(self.cfg, &design, &traj, self.cur.smoothing, self.ws);
        let mut hv = self.lin.lagrangian_gradient_of(grads, self.free, self.tol);
        for (h, p) in hv.iter_mut().zip(&self.pg) {
            *h = (*h - p) / eps;
        }
        self.lin.project(&mut hv);
        hv.iter().all(|x| x.is_finite()).then_some(hv)
    }

    /// The trust-region subproblem on the current held set: preconditioned
    /// Steihaug CG on the projected gradient.
    fn solve_model(&mut self, radius: f64, forcing: f64) -> Option<NewtonStep> {
        let (pre, metric) = self.preconditioner();
        let g = self.pg.clone();
        steihaug(
            &g,
            radius,
            forcing,
            MAX_PRODUCTS,
            |v| self.hessian_product(v),
            pre,
            metric,
        )
    }

    /// [`precondition`] and its inverse, the trust region's metric, with
    /// this step's linearisation.
    #[allow(clippy::type_complexity)]
    fn preconditioner(
        &self,
    ) -> (
        impl Fn(&[f64]) -> Vec<f64> + use<>,
        impl Fn(&[f64]) -> Vec<f64> + use<>,
    ) {
        let lin = self.lin.clone();
        let (sqrt_w, held, nd) = (lin.sqrt_w.clone(), lin.held.clone(), lin.n_design);
        let smoothing = self.cur.smoothing;
        let metric = move |v: &[f64]| {
            let mut x = v.to_vec();
            smoothing.apply_metric(&sqrt_w[nd..], &held[nd..], &mut x[nd..]);
            x
        };
        (move |r: &[f64]| precondition(&lin, smoothing, r), metric)
    }

    /// One trust-region Newton step on the tangent space plus the constraint
    /// correction, judged on the Lagrangian merit `J + nu.psi~` (to first order
    /// the correction leaves it unchanged, so the tangent model predicts it).
    fn step(
        &mut self,
        radius: &mut f64,
        refusal: &mut Option<Refusal>,
    ) -> Option<(Iterate, Vec<f64>)> {
        let g_norm = norm(&self.pg);
        // CG stops at a residual of forcing * its start: tight enough that the
        // step resolves the penalty's stiff directions (0.5 made it a scaled
        // gradient step and crawled), tighter still near the optimum.
        let forcing = (0.1 * g_norm.sqrt()).min(0.01);
        let mut newton = self.solve_model(*radius, forcing)?;
        // Nodes the step would push through the alpha bound join the held set
        // (on the bound) and the step is recomputed without them: a clipped
        // step is not the step the model predicted.
        for _ in 0..ACTIVE_SET_PASSES {
            let Some(held) = self.held_after(&newton.step) else {
                break;
            };
            if !self.lin.hold(&held) {
                break;
            }
            self.pg = self.lin.projected_gradient();
            newton = self.solve_model(*radius, forcing)?;
        }
        let pg = self.pg.clone();
        // Held nodes move onto the bound along the step (Bertsekas' projected
        // Newton: the projection of a gradient step for them), so the step is
        // continuous in its scale; to first order that lowers the merit by
        // -P g . onto_bound.
        let onto_bound = self.onto_bound();
        let snap_slope = dot(self.pull, &onto_bound);
        let (cfg, cur, free, tol) = (self.cfg, self.cur, self.free, self.tol);
        let lin = &self.lin;
        let merit = |it: &Iterate| {
            it.objective + (0..3).map(|i| lin.nu[i] * it.psi[i] / tol[i]).sum::<f64>()
        };
        let correction = lin.constraint_step(1.0);
        let step_norm = newton.length;
        let mut a = 1.0;
        for _ in 0..8 {
            // The whole composite step scales: a correction applied in full at
            // every trial scale changes the merit at second order however
            // short the Newton part, and would refuse every scale alike.
            let mut step: Vec<f64> = correction.iter().map(|c| a * c).collect();
            axpy(&mut step, a, &newton.step);
            axpy(&mut step, a, &onto_bound);
            let frac = bound_fraction(lin, &step, &cur.design, free, cfg);
            if frac < 1.0 {
                step.iter_mut().for_each(|v| *v *= frac);
            }
            let predicted = -newton.model_change(&pg, a * frac) - a * frac * snap_slope;
            if predicted <= 0.0 {
                *refusal = Some(Refusal::NotBetter);
                return None;
            }
            match trial_with_correction(cfg, cur, lin, &mut step, free, tol) {
                Ok(next) if next.psi_norm <= 1.0 => {
                    let actual = merit(cur) - merit(&next);
                    // Below ~1e-12 of the cost, differences are round-off.
                    let noise = 1e-12 * cur.objective.abs();
                    if actual >= 0.1 * predicted - noise {
                        let rho = actual / predicted;
                        if rho > 0.75 && newton.on_boundary && a == 1.0 {
                            *radius = (2.0 * *radius).min(MAX_RADIUS);
                        } else if rho < 0.25 {
                            *radius = (0.5 * a * frac * step_norm).max(MIN_RADIUS);
                        }
                        return Some((next, step));
                    }
                    *refusal = Some(Refusal::NotBetter);
                }
                Ok(_) => *refusal = Some(Refusal::NotBetter),
                Err(r) => *refusal = Some(r),
            }
            a *= 0.25;
            *radius = (a * step_norm).max(MIN_RADIUS);
        }
        None
    }
}

/// `P M^-1 P r` with `M` the identity plus the alpha-rate regulariser's
/// (scaled) Hessian: the inverse of the metric the regulariser implies. CG
/// preconditioned with it meets the regulariser's stiff, exactly known
/// high-frequency curvature already inverted, its trust region is an
/// ellipsoid that lets smooth changes go further than rough ones, and Gamma
/// measured with it does not demand that round-off-sized node wiggles, which
/// the regulariser's curvature makes expensive in gradient, be resolved.
fn precondition(lin: &Linearisation, smoothing: RateSmoothing, r: &[f64]) -> Vec<f64> {
    let mut x = r.to_vec();
    lin.project(&mut x);
    let nd = lin.n_design;
    smoothing.precondition(&lin.sqrt_w[nd..], &lin.held[nd..], &mut x[nd..]);
    lin.project(&mut x);
    x
}

/// Largest fraction (<= 1) of a scaled step that keeps the design physical
/// (MODEL.md §5: 0 < delta_c < 90 deg, D0 > 0, t_s1 < 0 and inside the trajectory).
fn bound_fraction(
    lin: &Linearisation,
    step: &[f64],
    design: &Design,
    free: &FreeDesign,
    cfg: &SimConfig,
) -> f64 {
    let d = lin.design_change(step, free);
    let p = design_array(design);
    let limits = physical_limits(cfg, p[2]);
    let mut frac: f64 = 1.0;
    for j in 0..3 {
        let (lo, hi) = limits[j];
        let target = p[j] + d[j];
        if d[j] < 0.0 && target < lo {
            frac = frac.min(0.9 * (p[j] - lo) / -d[j]);
        }
        if d[j] > 0.0 && target > hi {
            frac = frac.min(0.9 * (hi - p[j]) / d[j]);
        }
    }
    frac.max(0.0)
}

/// `(lower, upper)` of `[delta_c (rad), D0 (m), t_s1 (s)]`.
fn physical_limits(cfg: &SimConfig, _t_s1: f64) -> [(f64, f64); 3] {
    let _ = cfg;
    [
        (1f64.to_radians(), 89f64.to_radians()),
        (0.1, 100.0),
        (-cfg.max_duration_s, -cfg.step_s),
    ]
}

/// A trial step followed by up to two second-order corrections: when the
/// step leaves the constraint tolerance, re-apply the least-norm correction
/// for the new psi with the same Jacobian (one more simulation each). This
/// keeps iterates feasible while letting the cost steps be long.
fn trial_with_correction(
    cfg: &SimConfig,
    cur: &Iterate,
    lin: &Linearisation,
    step: &mut Vec<f64>,
    free: &FreeDesign,
    tol: &[f64; 3],
) -> Result<Iterate, Refusal> {
    let mut next = trial(cfg, cur, lin, step, free, tol)?;
    for _ in 0..2 {
        if next.psi_norm <= 1.0 {
            break;
        }
        let psi_scaled = [
            next.psi[0] / tol[0],
            next.psi[1] / tol[1],
            next.psi[2] / tol[2],
        ];
        let soc = lin.correction_for(&psi_scaled);
        let mut corrected = step.clone();
        axpy(&mut corrected, 1.0, &soc);
        match trial(cfg, cur, lin, &corrected, free, tol) {
            Ok(n) if n.psi_norm < next.psi_norm => {
                next = n;
                *step = corrected;
            }
            _ => break,
        }
    }
    Ok(next)
}

fn trial(
    cfg: &SimConfig,
    cur: &Iterate,
    lin: &Linearisation,
    step: &[f64],
    free: &FreeDesign,
    tol: &[f64; 3],
) -> Result<Iterate, Refusal> {
    let (mut alpha, design) = lin.apply(step, cur.traj.control_nodes(), &cur.design, free);
    // The alpha bound is a box on the nodes: project onto it.
    let limit = cfg.bounds.alpha_max_rad;
    for a in alpha.iter_mut() {
        *a = a.clamp(-limit, limit);
    }
    let grid = AlphaGrid {
        step_s: cfg.step_s,
        alpha_rad: alpha,
    };
    let traj = simulate(cfg, &design, ControlLaw::AlphaGrid(&grid)).map_err(Refusal::Model)?;
    if !traj.cost().is_finite() {
        return Err(Refusal::NotBetter);
    }
    Ok(cur.next(cfg, design, traj, tol))
}

/// How close to the alpha bound a node counts as on it (rad): Bertsekas'
/// epsilon-active set. Without it, nodes a hair inside the bound take a full
/// Newton step, are clipped, and the clipped step's poor model shrinks the
/// trust region to nothing.
const ALPHA_ACTIVE_BAND_RAD: f64 = 0.25 * std::f64::consts::PI / 180.0;

/// Control nodes within the active band of the alpha bound.
///
/// Only nodes that shape the glide count: one in the parachute phase or
/// beyond the cutoff flies nowhere, so no bound is active on it. (With the
/// alpha-rate regulariser such nodes follow their neighbours; held, a block
/// of them on the bound was released one node per iteration from its edge.)
fn near_bound(lin: &Linearisation, traj: &Trajectory, limit: f64) -> Vec<bool> {
    let alpha = traj.control_nodes();
    let h = traj.pitch.step_s;
    let (start, end) = glide_interval(traj);
    let mut near = vec![false; lin.len()];
    for n in 0..lin.n_nodes {
        let a = alpha.get(n).copied().unwrap_or(0.0);
        let flown = hat_weight(n as f64 * h, h, start, end) > 0.0;
        near[lin.n_design + n] = flown && a.abs() >= limit - ALPHA_ACTIVE_BAND_RAD;
    }
    near
}

/// Hold the active set of the alpha box and return the Lagrangian gradient
/// `g~ + A~^T nu` on every variable. Start from every node in the band of
/// the bound; with the multipliers of that set, release the nodes the
/// Lagrangian pulls inward (their bound is not active), and repeat until the
/// set settles: then the held nodes all press outward (a KKT point of the
/// box when the free part of the projected gradient vanishes).
fn hold_active_set(lin: &mut Linearisation, near: Vec<bool>, alpha: &[f64]) -> Vec<f64> {
    let unheld = lin.clone();
    let mut held = near;
    let mut pull = unheld.projected_gradient();
    for _ in 0..ACTIVE_SET_PASSES + 2 {
        let mut trial = unheld.clone();
        if !held.iter().any(|&h| h) || !trial.hold(&held) {
            break;
        }
        pull = unheld.g.clone();
        for i in 0..3 {
            axpy(&mut pull, trial.nu[i], &unheld.a[i]);
        }
        let mut changed = false;
        for n in 0..lin.n_nodes {
            let j = lin.n_design + n;
            let a = alpha.get(n).copied().unwrap_or(0.0);
            if held[j] && a.signum() * pull[j] > 0.0 {
                held[j] = false;
                changed = true;
            }
        }
        *lin = trial;
        if !changed {
            break;
        }
    }
    pull
}

/// Hold the control beyond the cutoff at its value on the last grid node
/// inside the trajectory (ALGORITHM.md §1: "when S grows, extend it by
/// holding the last value"). The node just past the cutoff only shapes the
/// final sliver of a step, so its gradient is tiny and a quasi-Newton step
/// can drive it anywhere; left alone, that value would be flown as soon as S
/// grows. The trajectory is re-simulated so the iterate stays exact.
fn hold_beyond_cutoff(cfg: &SimConfig, it: Iterate, tol: &[f64; 3]) -> Iterate {
    let last_inside = (it.traj.duration_s() / cfg.step_s).floor() as usize;
    let nodes = it.traj.control_nodes();
    if last_inside + 1 >= nodes.len()
        || nodes[last_inside + 1..]
            .iter()
            .all(|&t| t == nodes[last_inside])
    {
        return it;
    }
    let mut alpha = nodes.to_vec();
    let hold = alpha[last_inside];
    for a in alpha[last_inside + 1..].iter_mut() {
        *a = hold;
    }
    let grid = AlphaGrid {
        step_s: cfg.step_s,
        alpha_rad: alpha,
    };
    match simulate(cfg, &it.design, ControlLaw::AlphaGrid(&grid)) {
        Ok(traj) => it.next(cfg, it.design, traj, tol),
        Err(_) => it,
    }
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

fn free_design(case: &Case) -> FreeDesign {
    let mut index = Vec::new();
    let names = [CONE_HALF_ANGLE_DEG, PARACHUTE_DIAMETER_M, SWITCH_TIME_S];
    let count = match case.problem {
        Problem::Glide => 1,
        Problem::GlideParachute => 3,
    };
    for (j, name) in names.iter().enumerate().take(count) {
        if !case.design.is_fixed(name) {
            index.push(j);
        }
    }
    FreeDesign {
        index,
        sigma: [0.05, 2.0, 5.0],
        design_weight: 1.0,
    }
}

/// Alpha at every grid node of a flown trajectory, clamped to the alpha box.
/// Nodes the glide does not reach (the parachute phase, beyond the cutoff)
/// take the nearest glide node's value, so moving the switch or the cutoff
/// flies a continuation of the history.
fn alpha_nodes(traj: &Trajectory, cfg: &SimConfig) -> Vec<f64> {
    let h = cfg.step_s;
    let limit = cfg.bounds.alpha_max_rad;
    let theta = &traj.pitch.theta_rad;
    let mut alpha: Vec<Option<f64>> = vec![None; theta.len()];
    for (k, &s) in traj.s.iter().enumerate() {
        let n = (s / h).round();
        if traj.phase[k] != Phase::Glide || (s - n * h).abs() > 1e-6 * h {
            continue;
        }
        if let Some(slot) = alpha.get_mut(n as usize) {
            let gamma = flight_path_angle_rad(&traj.x[k], &cfg.wind);
            *slot = Some((traj.theta_at_node(k, &cfg.wind) - gamma).clamp(-limit, limit));
        }
    }
    let first = alpha.iter().flatten().next().copied().unwrap_or(0.0);
    let mut last = first;
    alpha
        .into_iter()
        .map(|a| {
            last = a.unwrap_or(last);
            last
        })
        .collect()
}

/// Shrink the first guess' parachute until its phase stays inside the drag
/// fit's Mach range (MODEL.md §6.2). The parachute phase has no control, so
/// only the design can mend it: integrated backward from landing, a large
/// canopy's drag raises the speed fast, and a strong head wind raises the air
/// speed further (the thesis' guess, D0 = 17 m, leaves the fit within 6 s of
/// landing in the most extreme head wind, where the thesis' optimum is 2.5 m).
/// Each try costs one parachute phase; at most 20 tries (a factor 0.8 each).
fn fit_parachute_to_model(cfg: &SimConfig, design: &mut Design) {
    let level = AlphaSchedule {
        points: vec![(0.0, 0.0)],
    };
    for _ in 0..20 {
        match simulate(cfg, design, ControlLaw::Alpha(&level)) {
            Err(SimError::MachOutOfModel { .. }) => design.parachute_diameter_m *= 0.8,
            _ => return,
        }
    }
}

/// The design and trajectory to start from.
fn first_iterate(
    case: &Case,
    cfg: &SimConfig,
    start: Option<&StartPoint>,
    tol: &[f64; 3],
    smoothing: RateSmoothing,
) -> Result<Iterate, (Design, SimError)> {
    let d = &case.design;
    let mut design = Design {
        cone_half_angle_rad: d.cone_half_angle_deg.to_radians(),
        parachute_diameter_m: d.parachute_diameter_m,
        switch_s: -d.switch_time_s,
    };
    // A warm start's history, flown with its design; if that leaves the model
    // (backward from landing the coupled problem amplifies a small change of
    // wind into kilometres of altitude), its design with the built-in guess.
    let warm = start.map(|sp| {
        design.cone_half_angle_rad = sp.cone_half_angle_deg.to_radians();
        if let Some(d0) = sp.parachute_diameter_m {
            design.parachute_diameter_m = d0;
        }
        if let Some(ts) = sp.switch_time_s {
            design.switch_s = -ts;
        }
        let mut points: Vec<(f64, f64)> = sp
            .alpha_deg
            .iter()
            .map(|&(t, a)| (t, a.to_radians()))
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        points.dedup_by(|a, b| a.0 == b.0);
        if points.is_empty() {
            points.push((0.0, 0.0));
        }
        simulate(cfg, &design, ControlLaw::Alpha(&AlphaSchedule { points }))
    });
    let traj = match warm {
        Some(Ok(t)) => Ok(t),
        _ => {
            if start.is_none() && !case.design.is_fixed(PARACHUTE_DIAMETER_M) {
                fit_parachute_to_model(cfg, &mut design);
            }
            let alpha = match &case.control {
                Some(c) if start.is_none() => AlphaSchedule {
                    points: c
                        .alpha_deg
                        .iter()
                        .map(|p| (p[0], p[1].to_radians()))
                        .collect(),
                },
                _ => {
                    // The guess search flies 289 trajectories: at the glide step it
                    // is 4x cheaper than at the coupled one, and its pick does not
                    // depend on the step the case is optimised at.
                    let mut coarse = cfg.clone();
                    coarse.step_s = cfg.step_s.max(GUESS_STEP_S);
                    default_alpha_guess(&coarse, &design)
                }
            };
            simulate(cfg, &design, ControlLaw::Alpha(&alpha))
        }
    };
    // The optimiser's control: alpha on the grid, inside its box.
    let traj = traj.and_then(|t| {
        let grid = AlphaGrid {
            step_s: cfg.step_s,
            alpha_rad: alpha_nodes(&t, cfg),
        };
        simulate(cfg, &design, ControlLaw::AlphaGrid(&grid))
    });
    match traj {
        Ok(t) => Ok(Iterate::new(cfg, design, t, tol, smoothing)),
        Err(e) => Err((design, e)),
    }
}

fn design_out(case: &Case, d: &Design) -> DesignOut {
    let coupled = case.problem == Problem::GlideParachute;
    DesignOut {
        cone_half_angle_deg: d.cone_half_angle_rad.to_degrees(),
        parachute_diameter_m: coupled.then_some(d.parachute_diameter_m),
        switch_time_s: coupled.then_some(-d.switch_s),
    }
}

fn progress(
    cfg: &SimConfig,
    cur: &Iterate,
    iteration: u32,
    gamma: f64,
    step: f64,
    constraint: bool,
) -> ProgressEvent {
    let coupled = cfg.problem == Problem::GlideParachute;
    ProgressEvent {
        iteration,
        cost: cur.cost,
        mass_kg: cur.traj.entry_mass_kg,
        penalty: cur.traj.penalty(),
        psi_norm: cur.psi_norm,
        gamma,
        step_scale: step,
        design: DesignOut {
            cone_half_angle_deg: cur.design.cone_half_angle_rad.to_degrees(),
            parachute_diameter_m: coupled.then_some(cur.design.parachute_diameter_m),
            switch_time_s: coupled.then_some(-cur.design.switch_s),
        },
        max_q_pa: cur.traj.max_q_pa(&cfg.wind),
        phase: if constraint { "constraint" } else { "cost" }.into(),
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
        alpha_rate_weight: settings.alpha_rate_weight,
    }
}

fn active_bounds(cfg: &SimConfig, d: &Design) -> ActiveBounds {
    let p = design_array(d);
    let limits = physical_limits(cfg, p[2]);
    let names = [CONE_HALF_ANGLE_DEG, PARACHUTE_DIAMETER_M, SWITCH_TIME_S];
    let count = if cfg.problem == Problem::Glide { 1 } else { 3 };
    let mut design = Vec::new();
    for j in 0..count {
        let (lo, hi) = limits[j];
        let span = hi - lo;
        if p[j] - lo < 1e-3 * span || hi - p[j] < 1e-3 * span {
            design.push(names[j].to_string());
        }
    }
    ActiveBounds { design }
}

#[allow(clippy::too_many_arguments)]
fn finish(
    case: &Case,
    cfg: &SimConfig,
    settings: &Settings,
    cur: &Iterate,
    status: SolveStatus,
    stop_reason: String,
    iterations: u32,
    gamma: f64,
) -> SolveResult {
    let t = &cur.traj;
    let coupled = cfg.problem == Problem::GlideParachute;
    SolveResult {
        status,
        stop_reason,
        iterations,
        design: design_out(case, &cur.design),
        mass_kg: MassBreakdown {
            total: t.entry_mass_kg,
            aeroshell: t.aeroshell_mass_kg,
            parachute: coupled.then_some(t.parachute_mass_kg),
            lander_or_payload: t.lander_or_payload_kg,
        },
        cost: cur.cost,
        penalty: t.penalty(),
        gamma,
        constraint_violation: ConstraintViolation {
            x_m: cur.psi[0],
            y_m: cur.psi[1],
            vx_mps: cur.psi[2],
        },
        max_q_pa: t.max_q_pa(&cfg.wind),
        flight_time_s: t.duration_s(),
        solver: echo(cfg, settings),
        active_bounds: active_bounds(cfg, &cur.design),
        trajectory: t.to_output(&cfg.wind),
    }
}

/// The first trajectory already leaves the model: report it, with the design's masses.
fn model_failure(
    case: &Case,
    cfg: &SimConfig,
    settings: &Settings,
    design: &Design,
    e: &SimError,
) -> SolveResult {
    let v = cfg.vehicle(design.cone_half_angle_rad, design.parachute_diameter_m);
    let coupled = cfg.problem == Problem::GlideParachute;
    SolveResult {
        status: SolveStatus::OutOfModel,
        stop_reason: format!("the initial guess leaves the model: {e}"),
        iterations: 0,
        design: design_out(case, design),
        mass_kg: MassBreakdown {
            total: v.entry_mass_kg,
            aeroshell: v.aeroshell_mass_kg,
            parachute: coupled.then_some(v.parachute_mass_kg),
            lander_or_payload: v.lander_or_payload_kg,
        },
        cost: v.entry_mass_kg,
        penalty: 0.0,
        gamma: f64::NAN,
        constraint_violation: ConstraintViolation {
            x_m: f64::NAN,
            y_m: f64::NAN,
            vx_mps: f64::NAN,
        },
        max_q_pa: f64::NAN,
        flight_time_s: f64::NAN,
        solver: echo(cfg, settings),
        active_bounds: ActiveBounds::default(),
        trajectory: TrajectoryOut::default(),
    }
}

/// The first-guess trajectory of a case, as a result with zero iterations
/// (what `edlopt simulate` prints). Leaving the model is an error.
pub fn first_guess(case: &Case) -> Result<SolveResult, SimError> {
    let cfg = optimiser_config(case);
    let settings = Settings::from_case(case);
    let it = first_iterate(
        case,
        &cfg,
        None,
        &settings.tolerance,
        settings.smoothing(&cfg),
    )
    .map_err(|(_, e)| e)?;
    let status = if it.psi_norm <= 1.0 {
        SolveStatus::Converged
    } else {
        SolveStatus::Infeasible
    };
    Ok(finish(
        case,
        &cfg,
        &settings,
        &it,
        status,
        "first guess, not optimised".into(),
        0,
        f64::NAN,
    ))
}
