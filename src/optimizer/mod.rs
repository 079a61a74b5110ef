//! The integrated design/control/trajectory optimiser (docs/algorithm.md).
//!
//! Interface for the service: a validated case in, one [`ProgressEvent`] per
//! iteration out through an [`Observer`], a [`SolveResult`] at the end. No I/O.

mod active_set;
mod alpha_map;
mod driver;
mod guess;
pub mod lbfgs;
pub mod newton;
pub mod path_bounds;
mod presolve;
mod problem;
mod reflight;
mod report;
mod settings;
pub mod smoothing;
mod solve;
pub mod space;
mod stages;
mod steps;
mod stop;

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crate::case::Case;
use crate::dynamics::Phase;
use crate::result::{ConstraintViolation, ProgressEvent, SolveResult};
use crate::simulator::PathMultipliers;

pub use solve::solve_with;

/// Share the machine's cores among `solves` running at once (a worker pool,
/// a study's parallel points): each solve's backward sweep gets
/// `cores / solves` threads, at least one. A lone solve uses every core
/// without this call.
pub fn share_cores_among(solves: usize) {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    crate::adjoint::set_sweep_threads((cores / solves.max(1)).max(1));
}
pub use reflight::reflight;
pub use report::first_guess;
pub use settings::{DEFAULT_ALPHA_RATE_WEIGHT, DEFAULT_MAX_ITERATIONS, Settings};

/// How progress leaves the solver (argmin's `Observe`).
pub trait Observer {
    fn observe_iter(&mut self, event: &ProgressEvent);
}

/// An observer that drops every event.
pub struct NoObserver;
impl Observer for NoObserver {
    fn observe_iter(&mut self, _event: &ProgressEvent) {}
}

impl<F: FnMut(&ProgressEvent)> Observer for F {
    fn observe_iter(&mut self, event: &ProgressEvent) {
        self(event)
    }
}

/// A warm start: the design and angle-of-attack history of an earlier result.
///
/// Alpha rather than pitch: it is the optimiser's control, and it is relative
/// to the air, so a history carries over to a case with another wind (the
/// thesis' continuation); the same pitch history flown in a stronger tail wind
/// dives into the ground.
#[derive(Debug, Clone, PartialEq)]
pub struct StartPoint {
    pub cone_half_angle_deg: f64,
    pub parachute_diameter_m: Option<f64>,
    pub switch_time_s: Option<f64>,
    /// `(t_s, alpha_deg)` pairs over the glide, t_s <= 0, any order.
    pub alpha_deg: Vec<(f64, f64)>,
    /// The powered phase's design and `(t_s, throttle)`, `(t_s,
    /// thrust_direction_deg)` pairs over it (empty without one).
    pub ignition_time_s: Option<f64>,
    pub max_thrust_n: Option<f64>,
    pub propellant_mass_kg: Option<f64>,
    pub throttle: Vec<(f64, f64)>,
    pub thrust_direction_deg: Vec<(f64, f64)>,
    /// Q-bound multipliers to start the augmented Lagrangian from (a
    /// continuation step, or the coarse pre-solve of a fine-stepped case).
    pub path_multipliers: Option<GridMultipliers>,
}

/// Augmented-Lagrangian multipliers on the grid of step `step_s`.
#[derive(Debug, Clone, PartialEq)]
pub struct GridMultipliers {
    pub step_s: f64,
    pub multipliers: PathMultipliers,
}

impl GridMultipliers {
    /// The multipliers on a grid of step `step_s`: each interval takes the
    /// value of the interval of this grid that holds its midpoint.
    pub fn resampled(&self, step_s: f64) -> PathMultipliers {
        let m = &self.multipliers;
        let map = |v: &[f64]| -> Vec<f64> {
            let n = (v.len() as f64 * self.step_s / step_s).ceil() as usize;
            (0..n)
                .map(|k| {
                    let i = ((k as f64 + 0.5) * step_s / self.step_s) as usize;
                    v.get(i).copied().unwrap_or(0.0)
                })
                .collect()
        };
        PathMultipliers {
            lambda: m.lambda.clone().map(|phases| phases.map(|v| map(&v))),
            ..m.clone()
        }
    }
}

impl StartPoint {
    pub fn from_result(r: &SolveResult) -> StartPoint {
        let t = &r.trajectory;
        // Only finite points: a stored result has no others in these
        // phases, and a control law cannot be read between NaNs.
        let column = |values: &[f64], phase: Phase| -> Vec<(f64, f64)> {
            (0..t.t_s.len().min(values.len()).min(t.phase.len()))
                .filter(|&k| t.phase[k] == phase.as_str())
                .map(|k| (t.t_s[k], values[k]))
                .filter(|(t, v)| t.is_finite() && v.is_finite())
                .collect()
        };
        StartPoint {
            cone_half_angle_deg: r.design.cone_half_angle_deg,
            parachute_diameter_m: r.design.parachute_diameter_m,
            switch_time_s: r.design.switch_time_s,
            alpha_deg: column(&t.alpha_deg, Phase::Glide),
            ignition_time_s: r.design.ignition_time_s,
            max_thrust_n: r.design.max_thrust_n,
            propellant_mass_kg: r.design.propellant_mass_kg,
            throttle: column(&t.throttle, Phase::Powered),
            thrust_direction_deg: column(&t.thrust_direction_deg, Phase::Powered),
            path_multipliers: None,
        }
    }
}

/// What may stop a solve from outside: a cancel flag (a user's cancel or a
/// shutdown) and a wall-clock limit. Checked once per iteration.
#[derive(Debug, Clone, Copy)]
pub struct Interrupt<'a> {
    cancel: &'a AtomicBool,
    deadline: Option<(Instant, Duration)>,
}

/// Which outside signal stopped a solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum External {
    Cancelled,
    /// The wall-clock limit (its length) ran out.
    TimeLimit(Duration),
}

impl<'a> Interrupt<'a> {
    /// Stopped only by the flag.
    pub fn new(cancel: &'a AtomicBool) -> Self {
        Interrupt {
            cancel,
            deadline: None,
        }
    }

    /// Also stopped `limit` after now.
    pub fn with_time_limit(self, limit: Duration) -> Self {
        Interrupt {
            deadline: Some((Instant::now() + limit, limit)),
            ..self
        }
    }

    /// The signal that has fired, if any (a cancel wins over the clock).
    pub fn fired(&self) -> Option<External> {
        if self.cancel.load(Ordering::Relaxed) {
            return Some(External::Cancelled);
        }
        match self.deadline {
            Some((at, limit)) if Instant::now() >= at => Some(External::TimeLimit(limit)),
            _ => None,
        }
    }
}

/// A stated entry miss (and, in the powered problem, propellant match) in
/// units of the case's tolerances, root-sum-square: what the solver calls
/// feasible when it is at most 1 (`psi_norm` of the progress events).
pub fn scaled_entry_miss(case: &Case, miss: &ConstraintViolation) -> f64 {
    let tol = Settings::from_case(case).tolerance;
    let mut psi = vec![miss.x_m, miss.y_m, miss.vx_mps];
    let mut scale = tol.to_vec();
    if case.problem.is_powered() {
        psi.push(miss.propellant_kg.unwrap_or(f64::NAN));
        scale.push(problem::PROPELLANT_TOLERANCE_KG);
    }
    problem::scaled_norm(&psi, &scale)
}

/// Solve a validated case. Never panics on user input: failure is a status.
pub fn solve(
    case: &Case,
    start: Option<&StartPoint>,
    observer: &mut dyn Observer,
    interrupt: Interrupt,
) -> SolveResult {
    solve_with(case, &Settings::from_case(case), start, observer, interrupt)
}
