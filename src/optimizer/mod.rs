//! The integrated design/control/trajectory optimiser (ALGORITHM.md).
//!
//! Interface for the service: a validated case in, one [`ProgressEvent`] per
//! iteration out through an [`Observer`], a [`SolveResult`] at the end. No I/O.

mod driver;
pub mod lbfgs;
pub mod newton;
pub mod smoothing;
pub mod space;

use std::sync::atomic::AtomicBool;

use crate::case::Case;
use crate::result::{ProgressEvent, SolveResult};

pub use driver::{Settings, first_guess, solve_with};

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
}

impl StartPoint {
    pub fn from_result(r: &SolveResult) -> StartPoint {
        let t = &r.trajectory;
        StartPoint {
            cone_half_angle_deg: r.design.cone_half_angle_deg,
            parachute_diameter_m: r.design.parachute_diameter_m,
            switch_time_s: r.design.switch_time_s,
            alpha_deg: (0..t.t_s.len().min(t.alpha_deg.len()).min(t.phase.len()))
                .filter(|&k| t.phase[k] == "glide")
                .map(|k| (t.t_s[k], t.alpha_deg[k]))
                .collect(),
        }
    }
}

/// Solve a validated case. Never panics on user input: failure is a status.
pub fn solve(
    case: &Case,
    start: Option<&StartPoint>,
    observer: &mut dyn Observer,
    cancel: &AtomicBool,
) -> SolveResult {
    solve_with(case, &Settings::from_case(case), start, observer, cancel)
}
