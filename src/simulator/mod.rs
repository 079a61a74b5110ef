//! The negative-time simulator (docs/algorithm.md §1).
//!
//! Time before landing `s = -t` runs from the known landing state at `s = 0`
//! toward entry. RK4 on a uniform grid `s_n = n h`; in the coupled problem the
//! parachute phase comes first and a partial step lands exactly on the switch
//! `s1 = -t_s1`; the last step is shortened to land exactly on the energy
//! cutoff `Omega = 0`. The state carries a fifth component, the running-cost
//! integral `z = integral L ds`, so that the cost is `J = m_v + z(S)`.

use std::ops::{Add, Mul, Neg, Sub};

use crate::case::ConstraintSpec;
use crate::case::{Case, Problem, VehicleSpec};
use crate::dual::Scalar;
pub use crate::dynamics::Switch;
use crate::dynamics::layout::DesignParam;
pub use crate::dynamics::planar::VehicleDesign;
use crate::dynamics::planar::{Glide, GlideParachute, GlideParachutePowered, Model};
use crate::dynamics::{
    Attitude, AttitudeTrig, Bounds, Environment, PathBound, PathBounds, PathQuantity, PathTerm,
    Phase, State, air_data, energy_cutoff, rates_trig,
};
use crate::model::aero::parachute_mach_in_range;
use crate::model::atmosphere;
use crate::model::vehicle::Vehicle;
use crate::model::wind::Wind;
pub use trajectory::{Segment, Trajectory};

mod controls;
pub mod drag_fit_joins;
mod integration;
mod powered;
pub mod trajectory;
pub use crate::root::{self, RootTolerance, illinois};
pub use controls::{
    AlphaGrid, AlphaSchedule, ControlLaw, PitchHistory, interpolate, linear_control,
};
use controls::{grid_at, grid_interval, implied_pitch, lerp, pitch_at};
use integration::{Integration, Stepped};
pub use powered::{
    FIRST_GUESS_THROTTLE, FIRST_GUESS_TILT_DEG, PoweredGrid, PoweredLaw, PoweredSchedule,
    fly_descent, linear_thrust, rk4_powered_step,
};

/// Default weight KQ of a dynamic-pressure bound (SI: kg / (Pa^2 s)); docs/cases.md:
/// 4.0 holds a glide bound to ~0.1 Pa.
pub const DEFAULT_Q_WEIGHT: f64 = 4.0;
/// Default penalty weight of a heat-rate or load bound of maximum `g_max`:
/// this over `g_max^2` (kg/s), so an excess of a given share of the bound
/// costs what it costs a 1000 Pa Q bound at KQ = 4.
pub const DEFAULT_RELATIVE_WEIGHT_KG_S: f64 = 4.0e6;

/// The penalty weight of a path bound when the case gives none.
pub fn default_path_weight(quantity: PathQuantity, max: f64) -> f64 {
    match quantity {
        PathQuantity::DynamicPressure => DEFAULT_Q_WEIGHT,
        PathQuantity::HeatRate | PathQuantity::Load => DEFAULT_RELATIVE_WEIGHT_KG_S / (max * max),
    }
}
/// Weight of the |alpha| bound penalty (kg / (rad^2 s)): 1 deg over for 10 s costs 30 kg.
pub const DEFAULT_ALPHA_WEIGHT: f64 = 1.0e5;
/// Longest trajectory simulated before giving up on the energy cutoff (s).
pub const MAX_DURATION_S: f64 = 2_000.0;
/// Default integration step (s) per problem. The coupled problem is badly
/// conditioned backward from landing (docs/algorithm.md §6): at 0.025 s, with the
/// optimiser's alpha-rate regulariser, the coupled baseline's theta history
/// re-flown at half and a quarter of the step meets the entry state within a
/// few metres (`tests/integration/solver.rs`); without the regulariser it
/// misses by tens of metres.
pub const DEFAULT_STEP_GLIDE_S: f64 = 0.1;
pub const DEFAULT_STEP_GLIDE_PARACHUTE_S: f64 = 0.025;

/// Everything about a case that stays fixed while the optimiser works.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    pub problem: Problem,
    pub landing: [f64; 4],
    pub entry: [f64; 4],
    pub vehicle: VehicleSpec,
    pub wind: Wind,
    pub bounds: Bounds,
    pub step_s: f64,
    pub max_duration_s: f64,
    /// Augmented-Lagrangian multipliers of the path bounds; `None` flies
    /// the thesis' penalty.
    pub path_multipliers: Option<PathMultipliers>,
}

/// Augmented-Lagrangian state of the path bounds: each quantity's penalty
/// parameter and hinge rounding, and one multiplier per grid interval
/// `[s_n, s_n+1]`, quantity and phase (docs/algorithm.md §9). Intervals past
/// the end of a vector have none.
#[derive(Debug, Clone, PartialEq)]
pub struct PathMultipliers {
    /// rho of each quantity, kg / (unit^2 s) (`PathQuantity::index`).
    pub rho: [f64; PathQuantity::COUNT],
    /// Half-width of each quantity's hinge rounding (its unit).
    pub rounding: [f64; PathQuantity::COUNT],
    /// kg / (unit s) per grid interval, by quantity and phase.
    pub lambda: [[Vec<f64>; Phase::COUNT]; PathQuantity::COUNT],
}

impl PathMultipliers {
    /// One bound's multipliers, per grid interval.
    pub fn lambdas(&self, quantity: PathQuantity, phase: Phase) -> &[f64] {
        &self.lambda[quantity.index()][phase.index()]
    }

    /// The penalty parameter of `quantity`.
    pub fn rho_of(&self, quantity: PathQuantity) -> f64 {
        self.rho[quantity.index()]
    }
}

/// The path bounds of a case's constraints, their weights defaulted.
fn path_bounds(c: &ConstraintSpec) -> PathBounds {
    let mut bounds = PathBounds::default();
    for quantity in PathQuantity::ALL {
        for phase in [Phase::Glide, Phase::Parachute] {
            let (max, weight) = c.path_bound(quantity, phase);
            bounds.set(
                quantity,
                phase,
                max.map(|max| PathBound {
                    max,
                    weight: weight.unwrap_or_else(|| default_path_weight(quantity, max)),
                }),
            );
        }
    }
    bounds
}

impl SimConfig {
    pub fn from_case(case: &Case) -> SimConfig {
        let c = &case.constraints;
        let default_step = match case.problem {
            Problem::Glide => DEFAULT_STEP_GLIDE_S,
            Problem::GlideParachute | Problem::GlideParachutePowered => {
                DEFAULT_STEP_GLIDE_PARACHUTE_S
            }
        };
        SimConfig {
            problem: case.problem,
            landing: case.landing.as_array(),
            entry: case.entry.as_array(),
            vehicle: case.vehicle,
            wind: Wind::from_spec(&case.wind),
            bounds: Bounds {
                path: path_bounds(c),
                alpha_max_rad: c.alpha_max_deg.to_radians(),
                alpha_weight: DEFAULT_ALPHA_WEIGHT,
            },
            step_s: case.solver.step_s.unwrap_or(default_step),
            max_duration_s: MAX_DURATION_S,
            path_multipliers: None,
        }
    }

    /// Set the path bounds' running costs of grid interval `n` on `env`:
    /// under an augmented Lagrangian each interval has its own; the
    /// penalty's are the same everywhere (set by [`Environment::new`]).
    #[inline]
    pub fn set_path_terms<S>(&self, env: &mut Environment<S>, n: usize) {
        let Some(m) = &self.path_multipliers else {
            return;
        };
        for phase in [Phase::Glide, Phase::Parachute] {
            for quantity in PathQuantity::ALL {
                env.terms.0[phase.index()][quantity.index()] =
                    self.bounds.path.get(quantity, phase).map(|b| {
                        let lambda = m.lambdas(quantity, phase).get(n).copied().unwrap_or(0.0);
                        PathTerm::augmented(
                            b.max,
                            m.rho_of(quantity),
                            lambda,
                            m.rounding[quantity.index()],
                        )
                    });
            }
        }
    }

    /// The vehicle a design implies, for this problem (the thrust and the
    /// propellant only count in the powered problem).
    pub fn vehicle<S: Scalar>(&self, p: VehicleDesign<S>) -> Vehicle<S> {
        match self.problem {
            Problem::Glide => Glide::vehicle(&self.vehicle, p),
            Problem::GlideParachute => GlideParachute::vehicle(&self.vehicle, p),
            Problem::GlideParachutePowered => GlideParachutePowered::vehicle(&self.vehicle, p),
        }
    }

    /// The vehicle of a design, in plain numbers.
    pub fn vehicle_of(&self, d: &Design) -> Vehicle<f64> {
        self.vehicle(VehicleDesign::of(d))
    }
}

impl VehicleDesign<f64> {
    pub fn of(d: &Design) -> Self {
        VehicleDesign {
            cone_half_angle_rad: d.cone_half_angle_rad,
            parachute_diameter_m: d.parachute_diameter_m,
            max_thrust_n: d.max_thrust_n,
            propellant_mass_kg: d.propellant_mass_kg,
        }
    }
}

/// The design parameters in the optimiser's units.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Design {
    pub cone_half_angle_rad: f64,
    /// Parachute nominal diameter (glide_parachute only).
    pub parachute_diameter_m: f64,
    /// Switch (deployment) time as time before landing, `s1 = -t_s1 > 0` (glide_parachute only).
    pub switch_s: f64,
    /// Powered phase only (docs/model.md §12), zero otherwise: ignition as
    /// time before touchdown `s2 = -t_s2` (`0 < s2 < s1`), full thrust (N)
    /// and loaded propellant (kg).
    pub ignition_s: f64,
    pub max_thrust_n: f64,
    pub propellant_mass_kg: f64,
}

impl Design {
    /// A parameter in the design vector's units: the switch times as times
    /// (`t_s = -s`, negative before landing).
    pub fn get(&self, p: DesignParam) -> f64 {
        match p {
            DesignParam::ConeHalfAngle => self.cone_half_angle_rad,
            DesignParam::ParachuteDiameter => self.parachute_diameter_m,
            DesignParam::SwitchTime => -self.switch_s,
            DesignParam::IgnitionTime => -self.ignition_s,
            DesignParam::MaxThrust => self.max_thrust_n,
            DesignParam::PropellantMass => self.propellant_mass_kg,
        }
    }

    /// Set a parameter given as [`Design::get`] reads it.
    pub fn set(&mut self, p: DesignParam, value: f64) {
        match p {
            DesignParam::ConeHalfAngle => self.cone_half_angle_rad = value,
            DesignParam::ParachuteDiameter => self.parachute_diameter_m = value,
            DesignParam::SwitchTime => self.switch_s = -value,
            DesignParam::IgnitionTime => self.ignition_s = -value,
            DesignParam::MaxThrust => self.max_thrust_n = value,
            DesignParam::PropellantMass => self.propellant_mass_kg = value,
        }
    }
}

/// Leaving the model's validity, or never reaching the cutoff.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    #[error("altitude {y_m:.0} m at t = {t_s:.2} s is outside the atmosphere model (0-100 km)")]
    AltitudeOutOfModel { t_s: f64, y_m: f64 },
    #[error("parachute Mach {mach:.3} at t = {t_s:.2} s is outside the drag fit (0.1-2.6)")]
    MachOutOfModel { t_s: f64, mach: f64 },
    #[error("the state became non-finite at t = {t_s:.2} s")]
    NonFinite { t_s: f64 },
    #[error("no energy cutoff within {duration_s:.0} s of flight")]
    NoCutoff { duration_s: f64 },
    #[error(
        "the ignition time {ignition_time_s:.2} s must come after the switch time {switch_time_s:.2} s and before touchdown"
    )]
    IgnitionOrder {
        ignition_time_s: f64,
        switch_time_s: f64,
    },
    #[error(
        "the energy cutoff (t = {entry_time_s:.2} s) comes before the switch time {switch_time_s:.2} s"
    )]
    SwitchBeyondEntry {
        switch_time_s: f64,
        entry_time_s: f64,
    },
}

#[inline(always)]
fn axpy<S: Scalar + Mul<T, Output = S>, T: Copy>(x: &State<S>, a: T, k: &State<S>) -> State<S> {
    [
        x[0] + k[0] * a,
        x[1] + k[1] * a,
        x[2] + k[2] * a,
        x[3] + k[3] * a,
    ]
}

/// One classical RK4 step of length `h` from `(x, z)` at `s_a`, in
/// time-before-landing (`dX/ds = -f`, `dz/ds = L`). `control(s)` gives the
/// glide's attitude; it is evaluated once per distinct stage time.
///
/// Time has its own type `T`: plain `f64` on the sweep's ordinary steps,
/// whose start and length carry no derivatives (half the multiplications of a
/// dual-by-dual product), the state's scalar where they do.
#[inline]
pub fn rk4_step<S, T>(
    phase: Phase,
    x: &State<S>,
    z: S,
    s_a: T,
    h: T,
    control: impl Fn(T) -> Attitude<S>,
    env: &Environment<S>,
) -> (State<S>, S)
where
    S: Scalar + Mul<T, Output = S>,
    T: StepTime,
{
    let half = h * 0.5;
    let trig = |s: T| match phase {
        Phase::Glide => control(s).trig(),
        Phase::Parachute | Phase::Powered => AttitudeTrig::level(),
    };
    let (u1, u23, u4) = (trig(s_a), trig(s_a + half), trig(s_a + h));
    let back_half = -half;
    let (k1, l1) = rates_trig(phase, x, u1, env);
    let x2 = axpy(x, back_half, &k1);
    let (k2, l2) = rates_trig(phase, &x2, u23, env);
    let x3 = axpy(x, back_half, &k2);
    let (k3, l3) = rates_trig(phase, &x3, u23, env);
    let x4 = axpy(x, -h, &k3);
    let (k4, l4) = rates_trig(phase, &x4, u4, env);
    let w = h * (1.0 / 6.0);
    let mut out = *x;
    for i in 0..4 {
        out[i] = x[i] - (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * w;
    }
    (out, z + (l1 + (l2 + l3) * 2.0 + l4) * w)
}

/// The arithmetic a step's start and length need (`f64`, or a dual when they move).
pub trait StepTime:
    Copy + Add<Output = Self> + Neg<Output = Self> + Mul<f64, Output = Self> + Sub<f64, Output = Self>
{
}
impl<T> StepTime for T where
    T: Copy + Add<Output = T> + Neg<Output = T> + Mul<f64, Output = T> + Sub<f64, Output = T>
{
}

/// Simulate a design flown with a control law. Never panics on a bad design:
/// leaving the model is a [`SimError`]. A powered problem's terminal phase
/// flies its first-guess law ([`PoweredLaw::first_guess`]).
pub fn simulate(cfg: &SimConfig, design: &Design, law: ControlLaw) -> Result<Trajectory, SimError> {
    let guess = PoweredSchedule::first_guess(cfg);
    simulate_with(cfg, design, law, PoweredLaw::Schedule(&guess))
}

/// The phases a problem flies, in backward order from the landing state,
/// each with the switch that ends it (the last ends at the energy cutoff).
pub fn phase_plan(problem: Problem) -> &'static [(Phase, Option<Switch>)] {
    match problem {
        Problem::Glide => Glide::PHASES,
        Problem::GlideParachute => GlideParachute::PHASES,
        Problem::GlideParachutePowered => GlideParachutePowered::PHASES,
    }
}

/// [`simulate`] with the powered phase's law given.
pub fn simulate_with(
    cfg: &SimConfig,
    design: &Design,
    law: ControlLaw,
    powered: PoweredLaw,
) -> Result<Trajectory, SimError> {
    let vehicle = cfg.vehicle_of(design);
    if cfg.problem.is_powered() && !(design.ignition_s < design.switch_s && design.ignition_s > 0.0)
    {
        return Err(SimError::IgnitionOrder {
            ignition_time_s: -design.ignition_s,
            switch_time_s: -design.switch_s,
        });
    }
    let mut traj = Trajectory::start(design, &vehicle, cfg.step_s);
    let mut run = Integration::new(cfg, design, &vehicle);
    run.record(cfg, &mut traj)?;
    while run.step(cfg, law, powered, &mut traj)? == Stepped::On {}
    let n = run.grid_interval();
    finish_controls(cfg, law, powered, n, &mut traj);
    Ok(traj)
}

/// The control histories a trajectory flew, once it has: the pitch (for an
/// alpha law, the one it implies), the alpha grid and the powered grid, out
/// to the node after the final interval `n`.
fn finish_controls(
    cfg: &SimConfig,
    law: ControlLaw,
    powered: PoweredLaw,
    n: usize,
    traj: &mut Trajectory,
) {
    let h = cfg.step_s;
    traj.pitch = match law {
        ControlLaw::Pitch(p) => {
            let needed = n + 2;
            let mut theta = p.theta_rad.clone();
            let last = *theta.last().unwrap_or(&0.0);
            theta.resize(needed.max(theta.len()), last);
            PitchHistory {
                step_s: h,
                theta_rad: theta,
            }
        }
        ControlLaw::Alpha(a) => implied_pitch(traj, |s| a.at_time(-s), n + 2, h, &cfg.wind),
        ControlLaw::AlphaGrid(a) => {
            let mut alpha = a.alpha_rad.clone();
            let last = *alpha.last().unwrap_or(&0.0);
            alpha.resize((n + 2).max(alpha.len()), last);
            let grid = AlphaGrid {
                step_s: h,
                alpha_rad: alpha,
            };
            let pitch = implied_pitch(traj, |s| grid.at(s), grid.alpha_rad.len(), h, &cfg.wind);
            traj.alpha_grid = Some(grid);
            pitch
        }
    };
    if let Some(k) = traj.ignition_node {
        // The nodes whose hat functions reach the powered phase.
        let nodes = traj.segments[k - 1].grid_index + 2;
        traj.powered_grid = Some(powered.grid(nodes, h));
    }
}

/// Step length in `(0, h_seg]` that lands on Omega = 0 (to 1e-9 relative).
pub(crate) fn cutoff_step(
    cfg: &SimConfig,
    x: &State<f64>,
    z: f64,
    s: f64,
    h_seg: f64,
    env: &Environment<f64>,
    theta_fn: &impl Fn(f64) -> Attitude<f64>,
) -> f64 {
    let omega = |hq: f64| {
        let (xq, _) = rk4_step(Phase::Glide, x, z, s, hq, theta_fn, env);
        energy_cutoff(&xq, &cfg.entry)
    };
    let scale = energy_cutoff(&[0.0; 4], &cfg.entry).abs().max(1.0);
    let tol = RootTolerance {
        g_tolerance: 1e-9 * scale,
        width: 1e-14 * h_seg,
        iterations: 100,
    };
    let start = (0.0, energy_cutoff(x, &cfg.entry));
    let end = (h_seg, omega(h_seg));
    illinois(omega, start, end, tol)
}

pub(crate) fn check_node(
    cfg: &SimConfig,
    x: &State<f64>,
    s: f64,
    phase: Phase,
) -> Result<(), SimError> {
    if !x.iter().all(|v| v.is_finite()) {
        return Err(SimError::NonFinite { t_s: -s });
    }
    if !atmosphere::in_range(x[1]) {
        return Err(SimError::AltitudeOutOfModel { t_s: -s, y_m: x[1] });
    }
    if phase == Phase::Parachute {
        let mach = air_data(x, &cfg.wind).mach;
        if !parachute_mach_in_range(mach) {
            return Err(SimError::MachOutOfModel { t_s: -s, mach });
        }
    }
    Ok(())
}
