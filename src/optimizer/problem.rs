//! The problem context every step works in, and the iterate.
//!
//! The optimiser's variables are the free design parameters and the angle
//! of attack at every grid node, in the scaled metric of `space`. A
//! [`Problem`] flies them, differentiates them, and projects them into
//! their boxes (`|alpha| <= alpha_max`, the physical design limits).

use super::settings::Settings;
use super::smoothing::RateSmoothing;
use super::space::{FreeDesign, Linearisation, design_array, design_from_array};
use crate::adjoint::{Gradients, Workspace, gradients_into};
use crate::case::{
    CONE_HALF_ANGLE_DEG, Case, PARACHUTE_DIAMETER_M, Problem as Kind, SWITCH_TIME_S,
};
use crate::simulator::{AlphaGrid, ControlLaw, Design, SimConfig, SimError, Trajectory, simulate};

/// Everything fixed while the optimiser works, but the Q multipliers in `cfg`
/// (changed between inner minimisations, see `path_bounds`).
#[derive(Debug, Clone)]
pub struct Problem<'a> {
    pub case: &'a Case,
    pub settings: &'a Settings,
    pub cfg: SimConfig,
    pub free: FreeDesign,
    pub tol: [f64; 3],
    pub smoothing: RateSmoothing,
}

/// The current (or a trial) iterate.
#[derive(Debug, Clone)]
pub struct Iterate {
    pub design: Design,
    /// The angle of attack at every grid node (rad), inside its box.
    pub alpha: Vec<f64>,
    pub traj: Trajectory,
    /// J = mass + Q running cost, as reported.
    pub cost: f64,
    /// What the optimiser minimises: J plus the alpha-rate regulariser.
    pub objective: f64,
    pub psi: [f64; 3],
    /// |psi| over its tolerances (<= 1: the entry constraints are met).
    pub psi_norm: f64,
}

/// Why a trial point was refused.
#[derive(Debug, Clone)]
pub enum Refusal {
    Model(SimError),
    NotBetter,
}

/// `(lower, upper)` of `[delta_c (rad), D0 (m), t_s1 (s)]` (MODEL.md §5:
/// 0 < delta_c < 90 deg, D0 > 0, t_s1 < 0 inside the trajectory), with
/// numerical margins.
pub fn physical_limits(cfg: &SimConfig) -> [(f64, f64); 3] {
    [
        (1f64.to_radians(), 89f64.to_radians()),
        (0.1, 100.0),
        (-cfg.max_duration_s, -cfg.step_s),
    ]
}

/// Names of the design parameters in `[cone, diameter, switch]` order.
pub const DESIGN_NAMES: [&str; 3] = [CONE_HALF_ANGLE_DEG, PARACHUTE_DIAMETER_M, SWITCH_TIME_S];

/// How many design parameters a problem has (`[cone]` or all three).
pub fn design_count(kind: Kind) -> usize {
    match kind {
        Kind::Glide => 1,
        Kind::GlideParachute => 3,
    }
}

/// The optimiser's simulation setup: the case's, with the alpha-bound
/// penalty off, because its iterates never leave the box. (A penalty would
/// only see the finite-difference probes that cross the bound, one-sidedly,
/// and wreck the Hessian-vector products.)
pub fn optimiser_config(case: &Case) -> SimConfig {
    let mut cfg = SimConfig::from_case(case);
    cfg.bounds.alpha_weight = 0.0;
    cfg
}

impl<'a> Problem<'a> {
    pub fn new(case: &'a Case, settings: &'a Settings) -> Problem<'a> {
        let cfg = optimiser_config(case);
        let index = (0..design_count(case.problem))
            .filter(|&j| !case.design.is_fixed(DESIGN_NAMES[j]))
            .collect();
        Problem {
            case,
            settings,
            smoothing: settings.smoothing(&cfg),
            cfg,
            free: FreeDesign {
                index,
                sigma: [0.05, 2.0, 5.0],
                design_weight: 1.0,
            },
            tol: settings.tolerance,
        }
    }

    /// Fly a design and control as given (a Hessian probe may cross the
    /// alpha bound by its tiny step: clamped, its difference would be one-sided).
    pub fn fly(&self, design: Design, alpha: Vec<f64>) -> Result<Iterate, Refusal> {
        let grid = AlphaGrid {
            step_s: self.cfg.step_s,
            alpha_rad: alpha,
        };
        let traj =
            simulate(&self.cfg, &design, ControlLaw::AlphaGrid(&grid)).map_err(Refusal::Model)?;
        if !traj.cost().is_finite() {
            return Err(Refusal::NotBetter);
        }
        // The simulator extends a short grid by holding its last value.
        let alpha = traj.control_nodes().to_vec();
        Ok(self.iterate(design, alpha, traj))
    }

    /// The same point flown again (after the multipliers changed).
    pub fn refly(&self, it: Iterate) -> Iterate {
        let (design, alpha) = (it.design, it.alpha.clone());
        self.fly(design, alpha).unwrap_or(it)
    }

    fn iterate(&self, design: Design, alpha: Vec<f64>, traj: Trajectory) -> Iterate {
        let psi = traj.psi(&self.cfg.entry);
        let cost = traj.cost();
        Iterate {
            design,
            cost,
            objective: cost + self.smoothing.value(traj.control_nodes()),
            psi_norm: scaled_norm(&psi, &self.tol),
            psi,
            alpha,
            traj,
        }
    }

    /// The design clamped into its physical limits (projected search).
    pub fn project(&self, design: Design) -> Design {
        let mut p = design_array(&design);
        for (v, (lo, hi)) in p.iter_mut().zip(physical_limits(&self.cfg)) {
            *v = v.clamp(lo, hi);
        }
        design_from_array(&p)
    }

    /// The gradients of the objective and psi: the backward sweep's plus the regulariser's.
    pub fn gradients<'w>(
        &self,
        design: &Design,
        traj: &Trajectory,
        ws: &'w mut Workspace,
    ) -> &'w Gradients {
        let g = gradients_into(&self.cfg, design, traj, ws);
        self.smoothing
            .add_gradient(traj.control_nodes(), &mut g.cost_control);
        g
    }

    /// The linearisation at an iterate (`None`: the constraint Jacobian is singular).
    pub fn linearise(&self, it: &Iterate, ws: &mut Workspace) -> Option<Linearisation> {
        let grads = self.gradients(&it.design, &it.traj, ws);
        Linearisation::new(&it.traj, grads, &self.free, &self.tol, &it.psi)
    }

    /// A scaled step applied to an iterate, projected into the boxes and flown.
    pub fn trial(
        &self,
        cur: &Iterate,
        lin: &Linearisation,
        step: &[f64],
    ) -> Result<Iterate, Refusal> {
        let (mut alpha, design) = lin.apply(step, &cur.alpha, &cur.design, &self.free);
        let limit = self.cfg.bounds.alpha_max_rad;
        alpha.iter_mut().for_each(|a| *a = a.clamp(-limit, limit));
        self.fly(self.project(design), alpha)
    }
}

pub fn scaled_norm(psi: &[f64; 3], tol: &[f64; 3]) -> f64 {
    ((psi[0] / tol[0]).powi(2) + (psi[1] / tol[1]).powi(2) + (psi[2] / tol[2]).powi(2)).sqrt()
}
