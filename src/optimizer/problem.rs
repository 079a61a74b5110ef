//! The problem context every step works in, and the iterate.
//!
//! The optimiser's variables are the free design parameters and the control
//! at every grid node (the angle of attack, or the variable it is a sine of:
//! `alpha_map`), in the scaled metric of `space`. A [`Problem`] flies them,
//! differentiates them, and projects them into their boxes (`|alpha| <=
//! alpha_max`, the physical design limits).

use super::alpha_map::AlphaMap;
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
    pub alpha_map: AlphaMap,
    /// The stationarity (Gamma) the current minimisation aims for: the
    /// Q bounds' round tolerance while a bound is unmet, else the solve's.
    /// Newton's inner CG solves no tighter than this asks.
    pub gamma_target: f64,
}

/// The current (or a trial) iterate.
#[derive(Debug, Clone)]
pub struct Iterate {
    pub design: Design,
    /// The control at every grid node (rad): what `alpha_map` maps to the
    /// angle of attack flown (`traj.control_nodes()`).
    pub control: Vec<f64>,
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

/// `(lower, upper)` of `[delta_c (rad), D0 (m), t_s1 (s)]` (docs/model.md §5:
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
            alpha_map: AlphaMap::new(settings.alpha_box, cfg.bounds.alpha_max_rad),
            cfg,
            free: FreeDesign {
                index,
                sigma: [0.05, 2.0, 5.0],
                design_weight: 1.0,
            },
            tol: settings.tolerance,
            gamma_target: settings.gamma_tolerance,
        }
    }

    /// Fly a design and control as given (a Hessian probe may cross the
    /// alpha bound by its tiny step: clamped, its difference would be one-sided).
    pub fn fly(&self, design: Design, mut control: Vec<f64>) -> Result<Iterate, Refusal> {
        let grid = AlphaGrid {
            step_s: self.cfg.step_s,
            alpha_rad: control.iter().map(|&u| self.alpha_map.alpha(u)).collect(),
        };
        let traj =
            simulate(&self.cfg, &design, ControlLaw::AlphaGrid(&grid)).map_err(Refusal::Model)?;
        if !traj.cost().is_finite() {
            return Err(Refusal::NotBetter);
        }
        // The simulator extends a short grid by holding its last value.
        let nodes = traj.control_nodes().len();
        let last = control.last().copied().unwrap_or(0.0);
        control.resize(nodes, last);
        Ok(self.iterate(design, control, traj))
    }

    /// Fly a design and an angle of attack per grid node (rad, inside the box).
    pub fn fly_alpha(&self, design: Design, alpha: &[f64]) -> Result<Iterate, Refusal> {
        let control = alpha.iter().map(|&a| self.alpha_map.control(a)).collect();
        self.fly(design, control)
    }

    /// The same point flown again (after the multipliers changed).
    pub fn refly(&self, it: Iterate) -> Iterate {
        let (design, control) = (it.design, it.control.clone());
        self.fly(design, control).unwrap_or(it)
    }

    fn iterate(&self, design: Design, control: Vec<f64>, traj: Trajectory) -> Iterate {
        let psi = traj.psi(&self.cfg.entry);
        let cost = traj.cost();
        Iterate {
            design,
            cost,
            objective: cost + self.smoothing.value(traj.control_nodes()),
            psi_norm: scaled_norm(&psi, &self.tol),
            psi,
            control,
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

    /// The gradients of the objective and psi with respect to the variables:
    /// the backward sweep's plus the regulariser's, in alpha, times
    /// `d alpha / d u` at each node.
    pub fn gradients<'w>(&self, it: &Iterate, ws: &'w mut Workspace) -> &'w Gradients {
        let g = gradients_into(&self.cfg, &it.design, &it.traj, ws);
        self.smoothing
            .add_gradient(it.traj.control_nodes(), &mut g.cost_control);
        if self.alpha_map.holds_nodes() {
            return g;
        }
        for (n, &u) in it.control.iter().enumerate() {
            let slope = self.alpha_map.slope(u);
            let rows = std::iter::once(&mut g.cost_control).chain(g.psi_control.iter_mut());
            for row in rows {
                if let Some(x) = row.get_mut(n) {
                    *x *= slope;
                }
            }
        }
        g
    }

    /// The linearisation at an iterate (`None`: the constraint Jacobian is singular).
    pub fn linearise(&self, it: &Iterate, ws: &mut Workspace) -> Option<Linearisation> {
        let grads = self.gradients(it, ws);
        Linearisation::new(&it.traj, grads, &self.free, &self.tol, &it.psi)
    }

    /// The scale of each node variable in which the regulariser's Hessian
    /// is expressed for the preconditioner: the metric's `sqrt_w` divided by
    /// `d alpha / d u` (a change `du` moves alpha by `slope du`). The slope
    /// is floored so that a node on the map's fold decouples instead of
    /// dividing by zero.
    pub fn smoothing_scale(&self, lin: &Linearisation, it: &Iterate) -> Vec<f64> {
        let nd = lin.n_design;
        (0..lin.n_nodes)
            .map(|n| {
                let slope = it.control.get(n).map_or(1.0, |&u| self.alpha_map.slope(u));
                let floored = if slope.abs() < SLOPE_FLOOR {
                    SLOPE_FLOOR.copysign(slope)
                } else {
                    slope
                };
                lin.sqrt_w[nd + n] / floored
            })
            .collect()
    }

    /// A scaled step applied to an iterate, projected into the boxes and flown.
    pub fn trial(
        &self,
        cur: &Iterate,
        lin: &Linearisation,
        step: &[f64],
    ) -> Result<Iterate, Refusal> {
        let (mut control, design) = lin.apply(step, &cur.control, &cur.design, &self.free);
        if self.alpha_map.holds_nodes() {
            let limit = self.cfg.bounds.alpha_max_rad;
            control.iter_mut().for_each(|a| *a = a.clamp(-limit, limit));
        }
        self.fly(self.project(design), control)
    }
}

/// Smallest `|d alpha / d u|` the preconditioner divides by.
const SLOPE_FLOOR: f64 = 1e-3;

pub fn scaled_norm(psi: &[f64; 3], tol: &[f64; 3]) -> f64 {
    ((psi[0] / tol[0]).powi(2) + (psi[1] / tol[1]).powi(2) + (psi[2] / tol[2]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::AlphaBox;

    fn coupled_case() -> Case {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/glide_parachute_qmax600.json"
        );
        let text = std::fs::read_to_string(path).expect("shipped example");
        let mut case = Case::from_json(&text).expect("valid example");
        case.solver.step_s = Some(0.1);
        case.solver.alpha_box = Some(AlphaBox::Substitution);
        case
    }

    /// The chain rule through `alpha = L sin(u / L)`: the gradients in the
    /// control against central differences of the flown objective and psi,
    /// at nodes in the middle of the glide, near the fold and past it.
    #[test]
    fn substituted_gradients_match_central_differences() {
        let case = coupled_case();
        let settings = Settings::from_case(&case);
        let prob = Problem::new(&case, &settings);
        let first = super::super::guess::first_iterate(&prob, None).expect("first guess flies");
        let (start, end) = super::super::space::glide_interval(&first.traj);
        let h = prob.cfg.step_s;
        let glide: Vec<usize> = (0..first.control.len())
            .filter(|&n| n as f64 * h > start + 2.0 && (n as f64 * h) < end - 2.0)
            .collect();
        assert!(glide.len() > 100, "{} glide nodes", glide.len());
        // Some nodes near the fold (u/L = 0.97 pi/2) and past it (1.1 pi/2).
        let limit = prob.alpha_map.limit;
        let mut control = first.control.clone();
        let third = glide.len() / 3;
        for &n in &glide[third..third + 20] {
            control[n] = 0.97 * limit * std::f64::consts::FRAC_PI_2;
        }
        for &n in &glide[2 * third..2 * third + 20] {
            control[n] = 1.1 * limit * std::f64::consts::FRAC_PI_2;
        }
        let it = prob.fly(first.design, control).expect("flies");
        let mut ws = Workspace::default();
        let g = prob.gradients(&it, &mut ws).clone();
        let mut checked = 0;
        for &n in [
            glide[10],
            glide[third + 5],
            glide[2 * third + 5],
            glide[glide.len() - 10],
        ]
        .iter()
        {
            let eps = 1e-5;
            let mut up = it.control.clone();
            up[n] += eps;
            let mut down = it.control.clone();
            down[n] -= eps;
            let a = prob.fly(it.design, up).expect("flies");
            let b = prob.fly(it.design, down).expect("flies");
            let fd = (a.objective - b.objective) / (2.0 * eps);
            let scale = g.cost_control.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(
                (g.cost_control[n] - fd).abs() <= 1e-5 * scale,
                "node {n}: analytic {} vs fd {fd}",
                g.cost_control[n]
            );
            for i in 0..3 {
                let fd = (a.psi[i] - b.psi[i]) / (2.0 * eps);
                let scale = g.psi_control[i].iter().fold(0.0f64, |m, x| m.max(x.abs()));
                assert!(
                    (g.psi_control[i][n] - fd).abs() <= 1e-5 * scale,
                    "psi {i} node {n}: analytic {} vs fd {fd}",
                    g.psi_control[i][n]
                );
            }
            checked += 1;
        }
        assert_eq!(checked, 4);
        // Past the fold the slope is negative: the gradient changes sign
        // against alpha's.
        let n = glide[2 * third + 5];
        assert!(prob.alpha_map.slope(it.control[n]) < 0.0);
    }
}
