//! The integration loop's state and its steps (docs/algorithm.md §1): one
//! grid interval at a time backward from the landing state, a partial step
//! onto each switch, the last step onto the energy cutoff.

use super::drag_fit_joins::parachute_step;
use super::{
    ControlLaw, Design, PoweredLaw, Segment, SimConfig, SimError, Switch, Trajectory, check_node,
    cutoff_step, phase_plan, pitch_at, rk4_powered_step, rk4_step,
};
use crate::dynamics::{Environment, Phase, State, air_data, energy_cutoff};
use crate::model::aero::DragFitPiece;
use crate::model::vehicle::Vehicle;

/// Whether the integration goes on after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Stepped {
    On,
    /// The step landed on the energy cutoff.
    AtCutoff,
}

/// Where the integration is: the state, the running-cost integral and the
/// time before landing; the grid interval and the stage of the phase plan.
pub(super) struct Integration<'a> {
    env: Environment<'a, f64>,
    vehicle: &'a Vehicle<f64>,
    design: &'a Design,
    plan: &'static [(Phase, Option<Switch>)],
    /// The plan's current stage: its phase and the switch that ends it
    /// (`None`: the cutoff does).
    stage: usize,
    phase: Phase,
    ends_with: Option<Switch>,
    x: State<f64>,
    /// Mass (kg): the phase's design mass, the state in the powered phase.
    m: f64,
    z: f64,
    s: f64,
    /// The grid interval `[n h, (n + 1) h]` holding `s`.
    n: usize,
    /// The switch the next step starts at.
    starts_at: Option<Switch>,
    /// The drag-fit piece the parachute phase has reached (from its first state).
    drag_piece: Option<DragFitPiece>,
}

impl<'a> Integration<'a> {
    pub(super) fn new(cfg: &'a SimConfig, design: &'a Design, vehicle: &'a Vehicle<f64>) -> Self {
        let plan = phase_plan(cfg.problem);
        let env = Environment::new(vehicle, design.cone_half_angle_rad, &cfg.wind, &cfg.bounds);
        let mut run = Integration {
            env,
            vehicle,
            design,
            plan,
            stage: 0,
            phase: plan[0].0,
            ends_with: plan[0].1,
            x: cfg.landing,
            m: 0.0,
            z: 0.0,
            s: 0.0,
            n: 0,
            starts_at: None,
            drag_piece: None,
        };
        run.m = run.phase_mass();
        run
    }

    pub(super) fn grid_interval(&self) -> usize {
        self.n
    }

    fn phase_mass(&self) -> f64 {
        match self.phase {
            Phase::Glide => self.vehicle.entry_mass_kg,
            Phase::Parachute => self.vehicle.descent_mass_kg,
            Phase::Powered => self.vehicle.powered.touchdown_mass_kg,
        }
    }

    fn switch_s(&self, switch: Switch) -> f64 {
        match switch {
            Switch::Deployment => self.design.switch_s,
            Switch::Ignition => self.design.ignition_s,
        }
    }

    /// Push the current node onto `traj` and check it is inside the model.
    #[inline]
    pub(super) fn record(&self, cfg: &SimConfig, traj: &mut Trajectory) -> Result<(), SimError> {
        traj.push_node(self.s, self.x, self.m, self.z, self.phase);
        check_node(cfg, &self.x, self.s, self.phase)
    }

    /// Where the next step ends: the grid point, or a switch before it
    /// (one within a hair of the grid point snaps onto it: no zero-length steps).
    fn step_end(&self, grid_hi: f64, snap: f64) -> (f64, Option<Switch>) {
        match self.ends_with {
            Some(switch) if self.switch_s(switch) <= grid_hi + snap => {
                let at = self.switch_s(switch);
                let at = if (at - grid_hi).abs() <= snap {
                    grid_hi
                } else {
                    at
                };
                (at, Some(switch))
            }
            _ => (grid_hi, None),
        }
    }

    /// One step: to the next grid point, switch or (shortened) the cutoff.
    pub(super) fn step(
        &mut self,
        cfg: &SimConfig,
        law: ControlLaw,
        powered: PoweredLaw,
        traj: &mut Trajectory,
    ) -> Result<Stepped, SimError> {
        let h = cfg.step_s;
        let snap = 1e-9 * h;
        let n = self.n;
        let grid_lo = n as f64 * h;
        let grid_hi = grid_lo + h;
        let (s_b, ends_at) = self.step_end(grid_hi, snap);
        let h_seg = s_b - self.s;
        cfg.set_path_terms(&mut self.env, n);
        let phase = self.phase;
        let (x, m, z, s) = (self.x, self.m, self.z, self.s);
        let theta_fn = |s_q: f64| pitch_at(law, s_q, n, grid_lo, h);
        let mut drag_fit = None;
        let (x_new, m_new, z_new) = match phase {
            Phase::Powered => {
                let thrust = |s_q: f64| powered.at(s_q, n, grid_lo, h);
                rk4_powered_step(&x, m, z, s, h_seg, thrust, &self.env)
            }
            Phase::Parachute => {
                let piece = self
                    .drag_piece
                    .get_or_insert_with(|| DragFitPiece::of_mach(air_data(&x, &cfg.wind).mach));
                let (x_new, z_new, fit) = parachute_step(&x, z, s, h_seg, piece, &mut self.env);
                self.env.drag_fit_piece = None;
                drag_fit = Some(fit);
                (x_new, m, z_new)
            }
            Phase::Glide => {
                let (x_new, z_new) = rk4_step(phase, &x, z, s, h_seg, theta_fn, &self.env);
                (x_new, m, z_new)
            }
        };

        let omega_new = energy_cutoff(&x_new, &cfg.entry);
        if !omega_new.is_finite() {
            return Err(SimError::NonFinite { t_s: -s_b });
        }
        let mut segment = Segment {
            phase,
            s_start: s,
            h: h_seg,
            grid_index: n,
            starts_at: self.starts_at,
            ends_at,
            is_final: false,
            drag_fit,
        };
        if omega_new >= 0.0 {
            if let Some(switch) = self.ends_with {
                return Err(SimError::SwitchBeyondEntry {
                    switch_time_s: -self.switch_s(switch),
                    entry_time_s: -s_b,
                });
            }
            let h_f = cutoff_step(cfg, &x, z, s, h_seg, &self.env, &theta_fn);
            (self.x, self.z) = rk4_step(phase, &x, z, s, h_f, theta_fn, &self.env);
            self.s = s + h_f;
            segment.h = h_f;
            segment.ends_at = None;
            segment.is_final = true;
            segment.drag_fit = None;
            traj.segments.push(segment);
            self.record(cfg, traj)?;
            return Ok(Stepped::AtCutoff);
        }
        traj.segments.push(segment);
        (self.x, self.m, self.z, self.s) = (x_new, m_new, z_new, s_b);
        self.record(cfg, traj)?;
        self.starts_at = None;
        if let Some(switch) = ends_at {
            self.enter_next_phase(switch, traj);
        }
        if (self.s - grid_hi).abs() <= snap {
            self.n += 1;
            self.s = self.n as f64 * h;
        }
        if self.s > cfg.max_duration_s {
            return Err(SimError::NoCutoff {
                duration_s: cfg.max_duration_s,
            });
        }
        Ok(Stepped::On)
    }

    /// Past `switch` (the node just recorded): the plan's next phase, flown
    /// at its own mass, from that node.
    fn enter_next_phase(&mut self, switch: Switch, traj: &mut Trajectory) {
        let node = Some(traj.s.len() - 1);
        match switch {
            Switch::Deployment => traj.switch_node = node,
            Switch::Ignition => traj.ignition_node = node,
        }
        self.stage += 1;
        (self.phase, self.ends_with) = self.plan[self.stage];
        self.m = self.phase_mass();
        self.starts_at = Some(switch);
    }
}
