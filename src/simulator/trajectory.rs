//! A simulated trajectory and what can be read off it: boundary states,
//! the path quantities at its nodes, the output columns (docs/cases.md).

use crate::dynamics::{
    AirData, Attitude, AttitudeTrig, Environment, PathQuantity, Phase, State, Switch, air_data,
    flight_path_angle_rad, forces, terminal_constraints,
};
use crate::model::vehicle::Vehicle;
use crate::model::wind::Wind;
use crate::simulator::drag_fit_joins::DragFit;
use crate::simulator::{AlphaGrid, Design, PitchHistory, PoweredGrid, SimConfig};

/// One RK4 step of the trajectory, from node `k` to node `k + 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub phase: Phase,
    pub s_start: f64,
    pub h: f64,
    /// Grid interval `[s_n, s_{n+1}]` that holds the step (for the pitch interpolation).
    pub grid_index: usize,
    /// The switch the step starts at (its start moves with that switch time).
    pub starts_at: Option<Switch>,
    /// The switch the step ends at (its length moves with that switch time).
    pub ends_at: Option<Switch>,
    /// The shortened last step that ends on Omega = 0.
    pub is_final: bool,
    /// A parachute step's pieces of the drag fit (`None` in the other phases).
    pub drag_fit: Option<DragFit>,
}

impl Segment {
    /// Does the step's start or length move with a design parameter (a
    /// switch time or the cutoff), or is it split at a state event (a join
    /// of the drag fit)?
    pub fn moves(&self) -> bool {
        self.is_final
            || self.starts_at.is_some()
            || self.ends_at.is_some()
            || matches!(self.drag_fit, Some(DragFit::Crossing { .. }))
    }
}

/// A simulated trajectory: nodes from landing (s = 0) to the cutoff (s = S).
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub s: Vec<f64>,
    pub x: Vec<State<f64>>,
    /// Mass at each node (kg): the phase's design mass, the state in the
    /// powered phase.
    pub mass_kg: Vec<f64>,
    /// Running-cost integral z at each node.
    pub cost_integral: Vec<f64>,
    /// Phase of each node (the switch node counts as parachute: the phase that ends there).
    pub phase: Vec<Phase>,
    /// `segments[k]` joins node k to node k + 1.
    pub segments: Vec<Segment>,
    /// The deployment node (s = s1) and the ignition node (s = s2).
    pub switch_node: Option<usize>,
    pub ignition_node: Option<usize>,
    /// The pitch history the trajectory flew (for an alpha law: the one it
    /// implies at the grid nodes).
    pub pitch: PitchHistory,
    /// The alpha grid it flew, when flown by [`ControlLaw::AlphaGrid`].
    pub alpha_grid: Option<AlphaGrid>,
    /// The powered phase's throttle and direction on the grid it flew.
    pub powered_grid: Option<PoweredGrid>,
    /// The design flown.
    pub design: Design,
    /// Masses of the design.
    pub entry_mass_kg: f64,
    pub aeroshell_mass_kg: f64,
    pub parachute_mass_kg: f64,
    pub lander_or_payload_kg: f64,
}

impl Trajectory {
    /// A trajectory of `design` with no nodes yet, its buffers sized for a
    /// typical flight.
    pub(super) fn start(design: &Design, vehicle: &Vehicle<f64>, step_s: f64) -> Trajectory {
        let nodes = 2_048;
        Trajectory {
            s: Vec::with_capacity(nodes),
            x: Vec::with_capacity(nodes),
            mass_kg: Vec::with_capacity(nodes),
            cost_integral: Vec::with_capacity(nodes),
            phase: Vec::with_capacity(nodes),
            segments: Vec::with_capacity(nodes),
            switch_node: None,
            ignition_node: None,
            pitch: PitchHistory {
                step_s,
                theta_rad: Vec::new(),
            },
            alpha_grid: None,
            powered_grid: None,
            design: *design,
            entry_mass_kg: vehicle.entry_mass_kg,
            aeroshell_mass_kg: vehicle.aeroshell_mass_kg,
            parachute_mass_kg: vehicle.parachute_mass_kg,
            lander_or_payload_kg: vehicle.lander_or_payload_kg,
        }
    }

    /// Append a node.
    #[inline]
    pub(super) fn push_node(&mut self, s: f64, x: State<f64>, m: f64, z: f64, phase: Phase) {
        self.s.push(s);
        self.x.push(x);
        self.mass_kg.push(m);
        self.cost_integral.push(z);
        self.phase.push(phase);
    }

    pub fn duration_s(&self) -> f64 {
        *self.s.last().expect("a trajectory has nodes")
    }
    pub fn final_state(&self) -> &State<f64> {
        self.x.last().expect("a trajectory has nodes")
    }
    /// The running-cost integral: the penalty part of the cost.
    pub fn penalty(&self) -> f64 {
        *self.cost_integral.last().expect("a trajectory has nodes")
    }
    /// J = m_v + penalty.
    pub fn cost(&self) -> f64 {
        self.entry_mass_kg + self.penalty()
    }
    /// psi at entry.
    pub fn psi(&self, entry: &[f64; 4]) -> [f64; 3] {
        terminal_constraints(self.final_state(), entry)
    }
    /// The propellant match `m(s2) - m(0) - P` (kg; docs/model.md §12): what
    /// the powered phase burned less what the tanks hold. Zero without one.
    pub fn propellant_residual_kg(&self) -> f64 {
        self.ignition_node.map_or(0.0, |k| {
            self.mass_kg[k] - self.mass_kg[0] - self.design.propellant_mass_kg
        })
    }
    /// Pitch at node `k` (for the parachute and powered phases: gamma_f, alpha = 0).
    pub fn theta_at_node(&self, k: usize, wind: &Wind) -> f64 {
        match self.phase[k] {
            Phase::Parachute | Phase::Powered => flight_path_angle_rad(&self.x[k], wind),
            Phase::Glide => match &self.alpha_grid {
                Some(a) => a.at(self.s[k]) + flight_path_angle_rad(&self.x[k], wind),
                None => self.pitch.at(self.s[k]),
            },
        }
    }
    /// The grid control the optimiser moves: the alpha nodes when flown by an
    /// alpha grid, else the pitch nodes.
    pub fn control_nodes(&self) -> &[f64] {
        match &self.alpha_grid {
            Some(a) => &a.alpha_rad,
            None => &self.pitch.theta_rad,
        }
    }
    /// Air data at every node.
    pub fn air(&self, wind: &Wind) -> Vec<AirData<f64>> {
        self.x.iter().map(|x| air_data(x, wind)).collect()
    }
    pub fn max_q_pa(&self, wind: &Wind) -> f64 {
        self.x
            .iter()
            .map(|x| air_data(x, wind).dynamic_pressure_pa)
            .fold(0.0, f64::max)
    }
    /// Largest |alpha| over the glide nodes (rad).
    pub fn max_abs_alpha_rad(&self, wind: &Wind) -> f64 {
        (0..self.s.len())
            .filter(|&k| self.phase[k] == Phase::Glide)
            .map(|k| (self.theta_at_node(k, wind) - flight_path_angle_rad(&self.x[k], wind)).abs())
            .fold(0.0, f64::max)
    }
}

impl Trajectory {
    /// A path quantity's value at every node, each node in the phase it is
    /// labelled with (the switch node is the parachute phase's last).
    pub fn path_values(&self, cfg: &SimConfig, quantity: PathQuantity) -> Vec<f64> {
        self.sample(cfg, |probe| {
            (0..self.s.len())
                .map(|k| probe.value(quantity, self.phase[k], k))
                .collect()
        })
    }

    /// A path quantity's values at the two end nodes of every segment, in
    /// the segment's phase: what the running cost integrated over it saw.
    /// (Only the load differs from [`Self::path_values`]: at the switch
    /// node the glide's aeroshell and the parachute load differently.)
    pub fn segment_path_values(&self, cfg: &SimConfig, quantity: PathQuantity) -> Vec<(f64, f64)> {
        self.sample(cfg, |probe| {
            self.segments
                .iter()
                .enumerate()
                .map(|(k, seg)| {
                    (
                        probe.value(quantity, seg.phase, k),
                        probe.value(quantity, seg.phase, k + 1),
                    )
                })
                .collect()
        })
    }

    /// The largest value of a path quantity over the nodes.
    pub fn max_path_value(&self, cfg: &SimConfig, quantity: PathQuantity) -> f64 {
        self.path_values(cfg, quantity)
            .into_iter()
            .fold(0.0, f64::max)
    }

    /// Stagnation-point heat load, the integral of the heat rate over the
    /// flight (J/m^2, trapezoidal over the nodes; docs/model.md §10).
    pub fn heat_load_j_m2(&self, cfg: &SimConfig) -> f64 {
        let q = self.path_values(cfg, PathQuantity::HeatRate);
        (1..q.len())
            .map(|k| 0.5 * (q[k] + q[k - 1]) * (self.s[k] - self.s[k - 1]))
            .sum()
    }

    /// Run `f` with a probe that evaluates path quantities at nodes.
    fn sample<T>(&self, cfg: &SimConfig, f: impl FnOnce(&NodeProbe) -> T) -> T {
        let d = &self.design;
        let vehicle = cfg.vehicle_of(d);
        let env = Environment::new(&vehicle, d.cone_half_angle_rad, &cfg.wind, &cfg.bounds);
        f(&NodeProbe { traj: self, env })
    }
}

/// Evaluates path quantities at a trajectory's nodes (docs/model.md §10).
struct NodeProbe<'a> {
    traj: &'a Trajectory,
    env: Environment<'a, f64>,
}

impl NodeProbe<'_> {
    /// `quantity` at node `k`, flown in `phase` (the load depends on it).
    fn value(&self, quantity: PathQuantity, phase: Phase, k: usize) -> f64 {
        let t = self.traj;
        let x = &t.x[k];
        let attitude = match phase {
            Phase::Parachute | Phase::Powered => AttitudeTrig::level(),
            Phase::Glide => match &t.alpha_grid {
                Some(a) => Attitude::AlphaRad(a.at(t.s[k])).trig(),
                None => Attitude::PitchRad(t.pitch.at(t.s[k])).trig(),
            },
        };
        let mut f = forces(phase, x, attitude, &self.env);
        if phase == Phase::Powered {
            f = f.with_mass(t.mass_kg[k]);
        }
        f.path_value(quantity, self.env.nose_radius_m)
    }
}
