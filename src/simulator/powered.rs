//! The powered terminal phase's part of the simulation (docs/model.md §12):
//! its grid and first-guess laws, its RK4 step with the mass as a state, and
//! the descent below the glide flown alone for the first guess.

use std::ops::Mul;

use super::{
    Design, SimConfig, SimError, StepTime, axpy, check_node, grid_at, grid_interval, interpolate,
    lerp, rk4_step,
};
use crate::dual::Scalar;
use crate::dynamics::{Attitude, Environment, Phase, State, Thrust, powered_rates};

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
    pub(super) fn at(self, s_q: f64, n: usize, grid_lo: f64, h: f64) -> Thrust<f64> {
        match self {
            PoweredLaw::Grid(g) => {
                let ((u0, u1), (p0, p1)) = g.interval(n);
                let f = (s_q - grid_lo) / h;
                Thrust {
                    throttle: lerp((u0, u1), f),
                    direction_rad: lerp((p0, p1), f),
                }
            }
            PoweredLaw::Schedule(p) => p.at(-s_q),
        }
    }

    /// The grid this law flew, on `nodes` nodes (for a schedule: its
    /// values at the grid nodes).
    pub(super) fn grid(self, nodes: usize, h: f64) -> PoweredGrid {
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
            throttle: lerp(throttle, f),
            direction_rad: lerp(direction_rad, f),
        }
    }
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
