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
use crate::drag_fit_joins::parachute_step;
use crate::dual::Scalar;
use crate::dynamics::{
    Attitude, AttitudeTrig, Bounds, Environment, PathBound, PathBounds, PathQuantity, PathTerm,
    Phase, State, Thrust, air_data, energy_cutoff, flight_path_angle_rad, powered_rates,
    rates_trig,
};
use crate::model::aero::{DragFitPiece, parachute_mach_in_range};
use crate::model::atmosphere;
use crate::model::vehicle::Vehicle;
use crate::model::wind::Wind;
pub use crate::trajectory::{Segment, Switch, Trajectory};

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
/// few metres (`tests/solver.rs`). Without the regulariser it missed by 160 m
/// when optimised at 0.05 s and by 80 m at 0.025 s.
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
            Problem::Glide => Vehicle::glide(&self.vehicle, p.cone_half_angle_rad),
            Problem::GlideParachute => Vehicle::glide_parachute(
                &self.vehicle,
                p.cone_half_angle_rad,
                p.parachute_diameter_m,
            ),
            Problem::GlideParachutePowered => Vehicle::glide_parachute_powered(
                &self.vehicle,
                p.cone_half_angle_rad,
                p.parachute_diameter_m,
                p.max_thrust_n,
                p.propellant_mass_kg,
            ),
        }
    }

    /// The vehicle of a design, in plain numbers.
    pub fn vehicle_of(&self, d: &Design) -> Vehicle<f64> {
        self.vehicle(VehicleDesign::of(d))
    }
}

/// The design parameters a vehicle depends on (not the switch times), in
/// any scalar: a dual carries their derivatives.
#[derive(Debug, Clone, Copy)]
pub struct VehicleDesign<S> {
    pub cone_half_angle_rad: S,
    pub parachute_diameter_m: S,
    pub max_thrust_n: S,
    pub propellant_mass_kg: S,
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

/// Pitch on the uniform grid `s_n = n * step_s`, piecewise linear, held beyond its end.
#[derive(Debug, Clone, PartialEq)]
pub struct PitchHistory {
    pub step_s: f64,
    pub theta_rad: Vec<f64>,
}

impl PitchHistory {
    /// The node values bracketing grid interval `n` (between s_n and s_{n+1}).
    #[inline]
    pub fn interval(&self, n: usize) -> (f64, f64) {
        grid_interval(&self.theta_rad, n)
    }

    /// Pitch at time-before-landing `s`.
    pub fn at(&self, s: f64) -> f64 {
        grid_at(&self.theta_rad, self.step_s, s)
    }
}

/// Angle of attack on the uniform grid, piecewise linear, held beyond its end:
/// the optimiser's control, whose bound |alpha| <= alpha_max is then a box.
/// The pitch flown is `theta = alpha + gamma_f(x)`.
#[derive(Debug, Clone, PartialEq)]
pub struct AlphaGrid {
    pub step_s: f64,
    pub alpha_rad: Vec<f64>,
}

impl AlphaGrid {
    #[inline]
    pub fn interval(&self, n: usize) -> (f64, f64) {
        grid_interval(&self.alpha_rad, n)
    }

    pub fn at(&self, s: f64) -> f64 {
        grid_at(&self.alpha_rad, self.step_s, s)
    }
}

#[inline]
fn grid_interval(values: &[f64], n: usize) -> (f64, f64) {
    let last = values.len() - 1;
    (values[n.min(last)], values[(n + 1).min(last)])
}

fn grid_at(values: &[f64], step_s: f64, s: f64) -> f64 {
    let n = (s / step_s).floor().max(0.0) as usize;
    let (lo, hi) = grid_interval(values, n);
    let frac = (s / step_s - n as f64).clamp(0.0, 1.0);
    lo + (hi - lo) * frac
}

/// A piecewise-linear angle-of-attack schedule over physical time (docs/cases.md `control.alpha_deg`).
#[derive(Debug, Clone, PartialEq)]
pub struct AlphaSchedule {
    /// `(t_s, alpha_rad)`, t increasing.
    pub points: Vec<(f64, f64)>,
}

impl AlphaSchedule {
    pub fn at_time(&self, t_s: f64) -> f64 {
        interpolate(&self.points, t_s)
    }
}

/// Piecewise-linear interpolation in sorted `(x, y)` points, held beyond the ends.
pub fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    let first = points[0];
    let last = points[points.len() - 1];
    if x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    let i = points.partition_point(|p| p.0 <= x);
    let (a, b) = (points[i - 1], points[i]);
    a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
}

/// The powered phase's control on the uniform grid (docs/model.md §12):
/// throttle in [0, 1] and thrust direction (rad from the local horizontal)
/// at every node that reaches the phase, piecewise linear, held beyond its end.
#[derive(Debug, Clone, PartialEq)]
pub struct PoweredGrid {
    pub step_s: f64,
    pub throttle: Vec<f64>,
    pub direction_rad: Vec<f64>,
}

impl PoweredGrid {
    /// The thrust at time-before-landing `s`.
    pub fn at(&self, s: f64) -> Thrust<f64> {
        Thrust {
            throttle: grid_at(&self.throttle, self.step_s, s),
            direction_rad: grid_at(&self.direction_rad, self.step_s, s),
        }
    }

    /// The node values of throttle and direction bracketing interval `n`.
    #[inline]
    pub fn interval(&self, n: usize) -> ((f64, f64), (f64, f64)) {
        (
            grid_interval(&self.throttle, n),
            grid_interval(&self.direction_rad, n),
        )
    }

    /// Extended to at least `nodes` nodes, the last values held.
    pub fn extended_to(&self, nodes: usize) -> PoweredGrid {
        let hold = |v: &[f64]| {
            let mut v = v.to_vec();
            let last = v.last().copied().unwrap_or(0.0);
            v.resize(nodes.max(v.len()), last);
            v
        };
        PoweredGrid {
            step_s: self.step_s,
            throttle: hold(&self.throttle),
            direction_rad: hold(&self.direction_rad),
        }
    }
}

/// The powered phase's first-guess law over physical time (docs/cases.md
/// `control.throttle`, `control.thrust_direction_deg`): throttle and
/// direction piecewise linear in t, held beyond their ends.
#[derive(Debug, Clone, PartialEq)]
pub struct PoweredSchedule {
    /// `(t_s, u)`, t increasing.
    pub throttle: Vec<(f64, f64)>,
    /// `(t_s, phi_rad)`, t increasing.
    pub direction_rad: Vec<(f64, f64)>,
}

/// The built-in first guess's throttle (0.6 of full thrust; the guess
/// refits it, `optimizer::guess`) and its thrust's tilt off the vertical,
/// against the downrange travel: a vertical thrust keeps a lander that
/// touches down at vx = 0 vertical all the way up (backward) through the
/// parachute phase, and no glide reaches the entry state from a vertical
/// dive; tilted 20 deg, the shipped example's guess misses it by 5 km.
pub const FIRST_GUESS_THROTTLE: f64 = 0.6;
pub const FIRST_GUESS_TILT_DEG: f64 = 20.0;

impl PoweredSchedule {
    /// A constant 0.6 throttle, the thrust tilted [`FIRST_GUESS_TILT_DEG`]
    /// off vertical against the travel from `entry` to `landing`.
    pub fn first_guess(cfg: &SimConfig) -> PoweredSchedule {
        let downrange = (cfg.landing[0] - cfg.entry[0]).signum();
        PoweredSchedule {
            throttle: vec![(0.0, FIRST_GUESS_THROTTLE)],
            direction_rad: vec![(0.0, (90.0 + downrange * FIRST_GUESS_TILT_DEG).to_radians())],
        }
    }

    fn at(&self, t_s: f64) -> Thrust<f64> {
        Thrust {
            throttle: interpolate(&self.throttle, t_s).clamp(0.0, 1.0),
            direction_rad: interpolate(&self.direction_rad, t_s),
        }
    }
}

/// How the powered phase's thrust is given to a simulation.
#[derive(Debug, Clone, Copy)]
pub enum PoweredLaw<'a> {
    /// On the grid: the optimiser's control.
    Grid(&'a PoweredGrid),
    /// A first guess over physical time.
    Schedule(&'a PoweredSchedule),
}

impl PoweredLaw<'_> {
    /// The thrust at `s_q` inside grid interval `n`.
    #[inline]
    fn at(self, s_q: f64, n: usize, grid_lo: f64, h: f64) -> Thrust<f64> {
        match self {
            PoweredLaw::Grid(g) => {
                let ((u0, u1), (p0, p1)) = g.interval(n);
                let f = (s_q - grid_lo) / h;
                Thrust {
                    throttle: u0 + (u1 - u0) * f,
                    direction_rad: p0 + (p1 - p0) * f,
                }
            }
            PoweredLaw::Schedule(p) => p.at(-s_q),
        }
    }

    /// The grid this law flew, on `nodes` nodes (for a schedule: its
    /// values at the grid nodes).
    fn grid(self, nodes: usize, h: f64) -> PoweredGrid {
        match self {
            PoweredLaw::Grid(g) => g.extended_to(nodes),
            PoweredLaw::Schedule(p) => {
                let (mut throttle, mut direction_rad) = (Vec::new(), Vec::new());
                for n in 0..nodes {
                    let thrust = p.at(-(n as f64) * h);
                    throttle.push(thrust.throttle);
                    direction_rad.push(thrust.direction_rad);
                }
                PoweredGrid {
                    step_s: h,
                    throttle,
                    direction_rad,
                }
            }
        }
    }
}

/// How the glide-phase pitch is given to a simulation.
#[derive(Debug, Clone, Copy)]
pub enum ControlLaw<'a> {
    /// Pitch on the grid: the optimiser's control.
    Pitch(&'a PitchHistory),
    /// theta = alpha(t) + gamma_f(x): turns an alpha guess into a pitch history.
    Alpha(&'a AlphaSchedule),
    /// theta = alpha + gamma_f(x), alpha on the grid: the optimiser's control.
    AlphaGrid(&'a AlphaGrid),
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

/// One RK4 step of the powered phase (docs/model.md §12) from `(x, m, z)`
/// at `s_a`, in time-before-landing: the mass is a state (`dm/ds = T / (Isp
/// g0)`, it grows backward). `control(s)` gives the thrust at a stage.
#[inline]
pub fn rk4_powered_step<S, T>(
    x: &State<S>,
    m: S,
    z: S,
    s_a: T,
    h: T,
    control: impl Fn(T) -> Thrust<S>,
    env: &Environment<S>,
) -> (State<S>, S, S)
where
    S: Scalar + Mul<T, Output = S>,
    T: StepTime,
{
    let half = h * 0.5;
    let back_half = -half;
    // The two middle stages fly the same thrust: three evaluations.
    let thrust = |s: T| control(s).components(env.max_thrust_n);
    let (t1, t23, t4) = (thrust(s_a), thrust(s_a + half), thrust(s_a + h));
    let (k1, m1, l1) = powered_rates(x, m, t1, env);
    let x2 = axpy(x, back_half, &k1);
    let (k2, m2, l2) = powered_rates(&x2, m + m1 * back_half, t23, env);
    let x3 = axpy(x, back_half, &k2);
    let (k3, m3, l3) = powered_rates(&x3, m + m2 * back_half, t23, env);
    let x4 = axpy(x, -h, &k3);
    let (k4, m4, l4) = powered_rates(&x4, m - m3 * h, t4, env);
    let w = h * (1.0 / 6.0);
    let mut out = *x;
    for i in 0..4 {
        out[i] = x[i] - (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * w;
    }
    (
        out,
        m - (m1 + (m2 + m3) * 2.0 + m4) * w,
        z + (l1 + (l2 + l3) * 2.0 + l4) * w,
    )
}

/// A grid control of the powered phase on interval `[s_lo, s_lo + grid_h]`:
/// throttle and direction linear in s between their end values.
#[inline]
pub fn linear_thrust<S, T>(
    throttle: (S, S),
    direction_rad: (S, S),
    s_lo: f64,
    grid_h: f64,
) -> impl Fn(T) -> Thrust<S>
where
    S: Scalar + Mul<T, Output = S>,
    T: StepTime,
{
    let inv_h = 1.0 / grid_h;
    move |s: T| {
        let f = (s - s_lo) * inv_h;
        Thrust {
            throttle: throttle.0 + (throttle.1 - throttle.0) * f,
            direction_rad: direction_rad.0 + (direction_rad.1 - direction_rad.0) * f,
        }
    }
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

/// A grid control on interval `[s_lo, s_lo + grid_h]` with end values `lo`,
/// `hi`: linear in s, read as a pitch or as an angle of attack.
#[inline]
pub fn linear_control<S, T>(
    lo: S,
    hi: S,
    s_lo: f64,
    grid_h: f64,
    as_alpha: bool,
) -> impl Fn(T) -> Attitude<S>
where
    S: Scalar + Mul<T, Output = S>,
    T: StepTime,
{
    let inv_h = 1.0 / grid_h;
    move |s: T| {
        let u = lo + (hi - lo) * ((s - s_lo) * inv_h);
        if as_alpha {
            Attitude::AlphaRad(u)
        } else {
            Attitude::PitchRad(u)
        }
    }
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
fn phase_plan(problem: Problem) -> &'static [(Phase, Option<Switch>)] {
    match problem {
        Problem::Glide => &[(Phase::Glide, None)],
        Problem::GlideParachute => &[
            (Phase::Parachute, Some(Switch::Deployment)),
            (Phase::Glide, None),
        ],
        Problem::GlideParachutePowered => &[
            (Phase::Powered, Some(Switch::Ignition)),
            (Phase::Parachute, Some(Switch::Deployment)),
            (Phase::Glide, None),
        ],
    }
}

/// [`simulate`] with the powered phase's law given.
pub fn simulate_with(
    cfg: &SimConfig,
    design: &Design,
    law: ControlLaw,
    powered: PoweredLaw,
) -> Result<Trajectory, SimError> {
    let h = cfg.step_s;
    let vehicle = cfg.vehicle_of(design);
    let mut env = Environment::new(&vehicle, design.cone_half_angle_rad, &cfg.wind, &cfg.bounds);
    let plan = phase_plan(cfg.problem);
    if cfg.problem.is_powered() && !(design.ignition_s < design.switch_s && design.ignition_s > 0.0)
    {
        return Err(SimError::IgnitionOrder {
            ignition_time_s: -design.ignition_s,
            switch_time_s: -design.switch_s,
        });
    }
    let switch_s = |switch: Switch| match switch {
        Switch::Deployment => design.switch_s,
        Switch::Ignition => design.ignition_s,
    };

    let x0 = cfg.landing;
    let est_nodes = 2_048;
    let mut traj = Trajectory {
        s: Vec::with_capacity(est_nodes),
        x: Vec::with_capacity(est_nodes),
        mass_kg: Vec::with_capacity(est_nodes),
        cost_integral: Vec::with_capacity(est_nodes),
        phase: Vec::with_capacity(est_nodes),
        segments: Vec::with_capacity(est_nodes),
        switch_node: None,
        ignition_node: None,
        pitch: PitchHistory {
            step_s: h,
            theta_rad: Vec::new(),
        },
        alpha_grid: None,
        powered_grid: None,
        design: *design,
        entry_mass_kg: vehicle.entry_mass_kg,
        aeroshell_mass_kg: vehicle.aeroshell_mass_kg,
        parachute_mass_kg: vehicle.parachute_mass_kg,
        lander_or_payload_kg: vehicle.lander_or_payload_kg,
    };
    let mut stage = 0;
    let (mut phase, mut ends_with) = plan[0];
    let phase_mass = |phase: Phase| match phase {
        Phase::Glide => vehicle.entry_mass_kg,
        Phase::Parachute => vehicle.descent_mass_kg,
        Phase::Powered => vehicle.powered.touchdown_mass_kg,
    };
    let mut x = x0;
    let mut m = phase_mass(phase);
    let mut z = 0.0;
    let mut s = 0.0;
    let mut n = 0usize;
    push_node(&mut traj, s, x, m, z, phase);
    check_node(cfg, &x, s, phase)?;

    // Snap a switch within a hair of a grid point onto it: no zero-length steps.
    let snap = 1e-9 * h;
    let mut starts_at = None;
    // The drag-fit piece the parachute phase has reached (from its first state).
    let mut drag_piece: Option<DragFitPiece> = None;
    loop {
        let grid_lo = n as f64 * h;
        let grid_hi = grid_lo + h;
        let (s_b, ends_at) = match ends_with {
            Some(switch) if switch_s(switch) <= grid_hi + snap => {
                let at = switch_s(switch);
                let at = if (at - grid_hi).abs() <= snap {
                    grid_hi
                } else {
                    at
                };
                (at, Some(switch))
            }
            _ => (grid_hi, None),
        };
        let h_seg = s_b - s;
        cfg.set_path_terms(&mut env, n);
        let theta_fn = |s_q: f64| pitch_at(law, s_q, n, grid_lo, h);
        let mut drag_fit = None;
        let (x_new, m_new, z_new) = match phase {
            Phase::Powered => {
                let thrust = |s_q: f64| powered.at(s_q, n, grid_lo, h);
                rk4_powered_step(&x, m, z, s, h_seg, thrust, &env)
            }
            Phase::Parachute => {
                let piece = drag_piece
                    .get_or_insert_with(|| DragFitPiece::of_mach(air_data(&x, &cfg.wind).mach));
                let (x_new, z_new, fit) = parachute_step(&x, z, s, h_seg, piece, &mut env);
                env.drag_fit_piece = None;
                drag_fit = Some(fit);
                (x_new, m, z_new)
            }
            Phase::Glide => {
                let (x_new, z_new) = rk4_step(phase, &x, z, s, h_seg, theta_fn, &env);
                (x_new, m, z_new)
            }
        };

        let omega_new = energy_cutoff(&x_new, &cfg.entry);
        if !omega_new.is_finite() {
            return Err(SimError::NonFinite { t_s: -s_b });
        }
        if omega_new >= 0.0 {
            if let Some(switch) = ends_with {
                return Err(SimError::SwitchBeyondEntry {
                    switch_time_s: -switch_s(switch),
                    entry_time_s: -s_b,
                });
            }
            let h_f = cutoff_step(cfg, &x, z, s, h_seg, &env, &theta_fn);
            let (x_f, z_f) = rk4_step(phase, &x, z, s, h_f, theta_fn, &env);
            traj.segments.push(Segment {
                phase,
                s_start: s,
                h: h_f,
                grid_index: n,
                starts_at,
                ends_at: None,
                is_final: true,
                drag_fit: None,
            });
            push_node(&mut traj, s + h_f, x_f, m, z_f, phase);
            check_node(cfg, &x_f, s + h_f, phase)?;
            break;
        }
        traj.segments.push(Segment {
            phase,
            s_start: s,
            h: h_seg,
            grid_index: n,
            starts_at,
            ends_at,
            is_final: false,
            drag_fit,
        });
        x = x_new;
        m = m_new;
        z = z_new;
        s = s_b;
        push_node(&mut traj, s, x, m, z, phase);
        check_node(cfg, &x, s, phase)?;
        starts_at = None;
        if let Some(switch) = ends_at {
            let node = Some(traj.s.len() - 1);
            match switch {
                Switch::Deployment => traj.switch_node = node,
                Switch::Ignition => traj.ignition_node = node,
            }
            stage += 1;
            (phase, ends_with) = plan[stage];
            m = phase_mass(phase);
            starts_at = Some(switch);
        }
        if (s - grid_hi).abs() <= snap {
            n += 1;
            s = n as f64 * h;
        }
        if s > cfg.max_duration_s {
            return Err(SimError::NoCutoff {
                duration_s: cfg.max_duration_s,
            });
        }
    }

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
        ControlLaw::Alpha(a) => implied_pitch(&traj, |s| a.at_time(-s), n + 2, h, &cfg.wind),
        ControlLaw::AlphaGrid(a) => {
            let mut alpha = a.alpha_rad.clone();
            let last = *alpha.last().unwrap_or(&0.0);
            alpha.resize((n + 2).max(alpha.len()), last);
            let grid = AlphaGrid {
                step_s: h,
                alpha_rad: alpha,
            };
            let pitch = implied_pitch(&traj, |s| grid.at(s), grid.alpha_rad.len(), h, &cfg.wind);
            traj.alpha_grid = Some(grid);
            pitch
        }
    };
    if let Some(k) = traj.ignition_node {
        // The nodes whose hat functions reach the powered phase.
        let nodes = traj.segments[k - 1].grid_index + 2;
        traj.powered_grid = Some(powered.grid(nodes, h));
    }
    Ok(traj)
}

/// The descent below the glide alone (the powered phase, then the
/// parachute's), flown backward from the landing state to deployment: the
/// state there, or where it left the model (for a first guess that fits
/// the powered phase's throttle to the parachute phase).
pub fn fly_descent(
    cfg: &SimConfig,
    design: &Design,
    law: &PoweredSchedule,
) -> Result<State<f64>, SimError> {
    let h = cfg.step_s;
    let vehicle = cfg.vehicle_of(design);
    let env = Environment::new(&vehicle, design.cone_half_angle_rad, &cfg.wind, &cfg.bounds);
    let (mut x, mut m, mut s) = (cfg.landing, vehicle.powered.touchdown_mass_kg, 0.0);
    let thrust = |s_q: f64| law.at(-s_q);
    let level = |_: f64| Attitude::AlphaRad(0.0);
    for (phase, end) in [
        (Phase::Powered, design.ignition_s),
        (Phase::Parachute, design.switch_s),
    ] {
        while s < end {
            let step = h.min(end - s);
            if phase == Phase::Powered {
                (x, m, _) = rk4_powered_step(&x, m, 0.0, s, step, thrust, &env);
            } else {
                (x, _) = rk4_step(phase, &x, 0.0, s, step, level, &env);
            }
            s += step;
            check_node(cfg, &x, s, phase)?;
        }
    }
    Ok(x)
}

/// The attitude a control law flies at `s_q` inside grid interval `n`.
#[inline]
fn pitch_at(law: ControlLaw, s_q: f64, n: usize, grid_lo: f64, h: f64) -> Attitude<f64> {
    match law {
        ControlLaw::Pitch(p) => {
            let (lo, hi) = p.interval(n);
            Attitude::PitchRad(lo + (hi - lo) * ((s_q - grid_lo) / h))
        }
        ControlLaw::Alpha(a) => Attitude::AlphaRad(a.at_time(-s_q)),
        ControlLaw::AlphaGrid(a) => {
            let (lo, hi) = a.interval(n);
            Attitude::AlphaRad(lo + (hi - lo) * ((s_q - grid_lo) / h))
        }
    }
}

/// Pitch on the grid implied by an alpha law along a simulated trajectory.
fn implied_pitch(
    traj: &Trajectory,
    alpha_at_s: impl Fn(f64) -> f64,
    nodes: usize,
    h: f64,
    wind: &Wind,
) -> PitchHistory {
    // The state at grid time s: the first node at or past it. Nodes and grid
    // times both increase, so one forward walk finds them all.
    let last = traj.s.len() - 1;
    let mut k = 0;
    let theta = (0..nodes)
        .map(|n| {
            let s = n as f64 * h;
            while k < last && traj.s[k] < s - 1e-9 * h {
                k += 1;
            }
            let gamma = flight_path_angle_rad(&traj.x[k], wind);
            alpha_at_s(s) + gamma
        })
        .collect();
    PitchHistory {
        step_s: h,
        theta_rad: theta,
    }
}

/// Step length in `(0, h_seg]` that lands on Omega = 0 (Illinois regula falsi, to 1e-9 relative).
fn cutoff_step(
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
    let (mut a, mut fa) = (0.0, energy_cutoff(x, &cfg.entry));
    let (mut b, mut fb) = (h_seg, omega(h_seg));
    let mut side = 0i8;
    let mut c = b;
    for _ in 0..100 {
        c = (a * fb - b * fa) / (fb - fa);
        let fc = omega(c);
        if fc.abs() <= 1e-9 * scale || (b - a).abs() <= 1e-14 * h_seg {
            return c;
        }
        if (fc > 0.0) == (fb > 0.0) {
            b = c;
            fb = fc;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        } else {
            a = c;
            fa = fc;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        }
    }
    c
}

fn push_node(traj: &mut Trajectory, s: f64, x: State<f64>, m: f64, z: f64, phase: Phase) {
    traj.s.push(s);
    traj.x.push(x);
    traj.mass_kg.push(m);
    traj.cost_integral.push(z);
    traj.phase.push(phase);
}

fn check_node(cfg: &SimConfig, x: &State<f64>, s: f64, phase: Phase) -> Result<(), SimError> {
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
