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
use super::space::{
    FreeDesign, Linearisation, OwnedVariables, Variables, design_array, design_from_array,
};
use crate::adjoint::{Gradients, NP, Workspace, gradients_into};
use crate::case::Case;
use crate::simulator::{
    AlphaGrid, ControlLaw, Design, PoweredGrid, PoweredLaw, SimConfig, SimError, Trajectory,
    simulate, simulate_with,
};

/// Everything fixed while the optimiser works, but the Q multipliers in `cfg`
/// (changed between inner minimisations, see `path_bounds`).
#[derive(Debug, Clone)]
pub struct Problem<'a> {
    pub case: &'a Case,
    pub settings: &'a Settings,
    pub cfg: SimConfig,
    pub free: FreeDesign,
    /// Tolerances of the equality constraints: the entry state's x (m), y
    /// (m), vx (m/s) and, powered, the propellant match (kg).
    pub tol: Vec<f64>,
    pub smoothing: RateSmoothing,
    pub alpha_map: AlphaMap,
    /// The stationarity (Gamma) the current minimisation aims for: the
    /// Q bounds' round tolerance while a bound is unmet, else the solve's.
    /// Newton's inner CG solves no tighter than this asks.
    pub gamma_target: f64,
}

/// Tolerance of the propellant match (kg): a tenth of the 0.1 kg docs/cases.md promises.
pub const PROPELLANT_TOLERANCE_KG: f64 = 0.01;

/// The current (or a trial) iterate.
#[derive(Debug, Clone)]
pub struct Iterate {
    pub design: Design,
    /// The control at every grid node (rad): what `alpha_map` maps to the
    /// angle of attack flown (`traj.control_nodes()`). The powered phase's
    /// throttle and direction nodes are `traj.powered_grid`'s.
    pub control: Vec<f64>,
    pub traj: Trajectory,
    /// J = mass + Q running cost, as reported.
    pub cost: f64,
    /// What the optimiser minimises: J plus the rate regularisers.
    pub objective: f64,
    /// The equality constraints: psi (x, y, vx at entry) and, powered,
    /// the propellant match `m(s2) - m(0) - P` (kg).
    pub psi: Vec<f64>,
    /// |psi| over its tolerances (<= 1: the constraints are met).
    pub psi_norm: f64,
}

impl Iterate {
    /// The variables the optimiser moves.
    pub fn variables(&self) -> Variables<'_> {
        Variables {
            control: &self.control,
            powered: self.traj.powered_grid.as_ref(),
            design: &self.design,
        }
    }
}

/// Why a trial point was refused.
#[derive(Debug, Clone)]
pub enum Refusal {
    Model(SimError),
    NotBetter,
}

/// `(lower, upper)` of the design in `design_array` order (docs/model.md
/// §5, §12: 0 < delta_c < 90 deg, D0 > 0, t_s1 < t_s2 < 0 inside the
/// trajectory, thrust and propellant positive), with numerical margins.
/// (The order of the switch times is the simulator's to refuse.)
pub fn physical_limits(cfg: &SimConfig) -> [(f64, f64); NP] {
    [
        (1f64.to_radians(), 89f64.to_radians()),
        (0.1, 100.0),
        (-cfg.max_duration_s, -cfg.step_s),
        (-cfg.max_duration_s, -cfg.step_s),
        (100.0, 1.0e6),
        (0.0, 1.0e5),
    ]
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

/// The scale of each node variable in which the rate regularisers'
/// Hessians are expressed for the preconditioner (see
/// [`Problem::node_scales`]).
#[derive(Debug, Clone)]
pub struct NodeScales {
    pub glide: Vec<f64>,
    pub direction: Vec<f64>,
}

impl<'a> Problem<'a> {
    pub fn new(case: &'a Case, settings: &'a Settings) -> Problem<'a> {
        let cfg = optimiser_config(case);
        let names = case.problem.design_names();
        let index = (0..names.len())
            .filter(|&j| !case.design.is_fixed(names[j]))
            .collect();
        let mut tol = settings.tolerance.to_vec();
        if case.problem.is_powered() {
            tol.push(PROPELLANT_TOLERANCE_KG);
        }
        Problem {
            case,
            settings,
            smoothing: settings.smoothing(&cfg),
            alpha_map: AlphaMap::new(settings.alpha_box, cfg.bounds.alpha_max_rad),
            cfg,
            free: FreeDesign {
                index,
                sigma: [0.05, 2.0, 5.0, 2.0, 2000.0, 20.0],
                design_weight: 1.0,
            },
            tol,
            gamma_target: settings.gamma_tolerance,
        }
    }

    /// Fly a design and control as given (a Hessian probe may cross the
    /// alpha bound by its tiny step: clamped, its difference would be
    /// one-sided). A powered problem flies `powered` (its first-guess law
    /// without one).
    pub fn fly(
        &self,
        design: Design,
        mut control: Vec<f64>,
        powered: Option<&PoweredGrid>,
    ) -> Result<Iterate, Refusal> {
        let grid = AlphaGrid {
            step_s: self.cfg.step_s,
            alpha_rad: control.iter().map(|&u| self.alpha_map.alpha(u)).collect(),
        };
        let law = ControlLaw::AlphaGrid(&grid);
        let traj = match powered {
            Some(g) => simulate_with(&self.cfg, &design, law, PoweredLaw::Grid(g)),
            None => simulate(&self.cfg, &design, law),
        }
        .map_err(Refusal::Model)?;
        if !traj.cost().is_finite() {
            return Err(Refusal::NotBetter);
        }
        // The simulator extends a short grid by holding its last value.
        let nodes = traj.control_nodes().len();
        let last = control.last().copied().unwrap_or(0.0);
        control.resize(nodes, last);
        Ok(self.iterate(design, control, traj))
    }

    /// Fly a recorded angle-of-attack grid as it is (a re-flight): unlike
    /// [`Problem::fly_alpha`], nothing passes through the control variable.
    pub fn fly_grid(
        &self,
        design: Design,
        alpha: &AlphaGrid,
        powered: Option<&PoweredGrid>,
    ) -> Result<Iterate, SimError> {
        let law = ControlLaw::AlphaGrid(alpha);
        let traj = match powered {
            Some(g) => simulate_with(&self.cfg, &design, law, PoweredLaw::Grid(g)),
            None => simulate(&self.cfg, &design, law),
        }?;
        let control = alpha
            .alpha_rad
            .iter()
            .map(|&a| self.alpha_map.control(a))
            .collect();
        Ok(self.iterate(design, control, traj))
    }

    /// Fly owned variables.
    pub fn fly_variables(&self, v: OwnedVariables) -> Result<Iterate, Refusal> {
        self.fly(v.design, v.control, v.powered.as_ref())
    }

    /// Fly a design and an angle of attack per grid node (rad, inside the box).
    pub fn fly_alpha(
        &self,
        design: Design,
        alpha: &[f64],
        powered: Option<&PoweredGrid>,
    ) -> Result<Iterate, Refusal> {
        let control = alpha.iter().map(|&a| self.alpha_map.control(a)).collect();
        self.fly(design, control, powered)
    }

    /// The same point flown again (after the multipliers changed).
    pub fn refly(&self, it: Iterate) -> Iterate {
        let (design, control) = (it.design, it.control.clone());
        self.fly(design, control, it.traj.powered_grid.as_ref())
            .unwrap_or(it)
    }

    fn iterate(&self, design: Design, control: Vec<f64>, traj: Trajectory) -> Iterate {
        let mut psi = traj.psi(&self.cfg.entry).to_vec();
        if self.cfg.problem.is_powered() {
            psi.push(traj.propellant_residual_kg());
        }
        let cost = traj.cost();
        let mut objective = cost + self.smoothing.value(traj.control_nodes());
        if let Some(g) = &traj.powered_grid {
            objective += self.smoothing.value(&g.direction_rad);
        }
        Iterate {
            design,
            cost,
            objective,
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

    /// The gradients of the objective and the constraints with respect to
    /// the variables: the backward sweep's plus the regularisers', in alpha,
    /// times `d alpha / d u` at each node.
    pub fn gradients<'w>(&self, it: &Iterate, ws: &'w mut Workspace) -> &'w Gradients {
        let g = gradients_into(&self.cfg, &it.design, &it.traj, ws);
        self.smoothing
            .add_gradient(it.traj.control_nodes(), &mut g.cost_control);
        if let (Some(p), Some(grid)) = (g.powered.as_mut(), &it.traj.powered_grid) {
            self.smoothing
                .add_gradient(&grid.direction_rad, &mut p.direction[0]);
        }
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

    /// The scale of each node variable in which the regularisers' Hessians
    /// are expressed for the preconditioner: the metric's `sqrt_w` divided
    /// by `d alpha / d u` (a change `du` moves alpha by `slope du`; the
    /// thrust direction is its own variable). The slope is floored so that
    /// a node on the map's fold decouples instead of dividing by zero.
    pub fn node_scales(&self, lin: &Linearisation, it: &Iterate) -> NodeScales {
        let glide = (0..lin.n_nodes)
            .map(|n| {
                let slope = it.control.get(n).map_or(1.0, |&u| self.alpha_map.slope(u));
                let floored = if slope.abs() < SLOPE_FLOOR {
                    SLOPE_FLOOR.copysign(slope)
                } else {
                    slope
                };
                lin.sqrt_w[lin.glide_index(n)] / floored
            })
            .collect();
        NodeScales {
            glide,
            direction: lin.sqrt_w[lin.direction_block()].to_vec(),
        }
    }

    /// `x` through the inverse of the regularisers' preconditioner, block
    /// by block (the throttle has no regulariser: identity).
    pub fn precondition_nodes(&self, lin: &Linearisation, scales: &NodeScales, x: &mut [f64]) {
        for (block, scale) in [
            (lin.glide_block(), &scales.glide),
            (lin.direction_block(), &scales.direction),
        ] {
            let held = &lin.held[block.clone()];
            self.smoothing.precondition(scale, held, &mut x[block]);
        }
    }

    /// `x` through the regularisers' metric, block by block.
    pub fn apply_node_metric(&self, lin: &Linearisation, scales: &NodeScales, x: &mut [f64]) {
        for (block, scale) in [
            (lin.glide_block(), &scales.glide),
            (lin.direction_block(), &scales.direction),
        ] {
            let held = &lin.held[block.clone()];
            self.smoothing.apply_metric(scale, held, &mut x[block]);
        }
    }

    /// A scaled step applied to an iterate, projected into the boxes and flown.
    pub fn trial(
        &self,
        cur: &Iterate,
        lin: &Linearisation,
        step: &[f64],
    ) -> Result<Iterate, Refusal> {
        let mut v = lin.apply(step, &cur.variables(), &self.free);
        if self.alpha_map.holds_nodes() {
            let limit = self.cfg.bounds.alpha_max_rad;
            v.control
                .iter_mut()
                .for_each(|a| *a = a.clamp(-limit, limit));
        }
        if let Some(g) = v.powered.as_mut() {
            g.throttle.iter_mut().for_each(|u| *u = u.clamp(0.0, 1.0));
        }
        v.design = self.project(v.design);
        self.fly_variables(v)
    }
}

/// Smallest `|d alpha / d u|` the preconditioner divides by.
const SLOPE_FLOOR: f64 = 1e-3;

/// |psi / tol|.
pub fn scaled_norm(psi: &[f64], tol: &[f64]) -> f64 {
    psi.iter()
        .zip(tol)
        .map(|(p, t)| (p / t).powi(2))
        .sum::<f64>()
        .sqrt()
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
        let it = prob.fly(first.design, control, None).expect("flies");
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
            let a = prob.fly(it.design, up, None).expect("flies");
            let b = prob.fly(it.design, down, None).expect("flies");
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
