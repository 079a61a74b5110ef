//! Parachute steps that cross a join of the drag fit (docs/algorithm.md §2,
//! "Steps across the drag fit's joins").
//!
//! The Viking fit `C_Dpa(M)` (docs/model.md §6.2) is three polynomials, and
//! at `M = 1.01123` its slope falls from 4.15 to 0.92. The flow is smooth
//! through the kink, but an RK4 step whose stages straddle it is not: as
//! the design moves, the stages cross the join one by one and each
//! crossing is a kink of the simulated trajectory, the gradient jumping.
//! Amplified by the backward parachute phase of the powered problem these
//! jumps hold its Gamma at 1e-4..1e-3, far above the tolerance.
//! So every parachute step flies one piece of the fit, and the step that
//! crosses a join is split where the Mach number reaches it: one sub-step
//! on the piece before, one on the piece after. The split point is a state
//! event; the adjoint eliminates its length like the cutoff's
//! (`adjoint::step_jacobian`).

use std::ops::Mul;

use crate::dual::Scalar;
use crate::dynamics::{Attitude, Environment, Phase, State, air_data};
use crate::model::aero::DragFitPiece;
use crate::model::wind::Wind;
use crate::simulator::{RootTolerance, StepTime, illinois, rk4_step};

/// The drag-fit pieces a parachute step flies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DragFit {
    /// The whole step on one piece.
    On(DragFitPiece),
    /// The step crosses the join between `before` and `after`: a sub-step
    /// of length `split_h` on `before` ends on it, the rest flies `after`.
    Crossing {
        before: DragFitPiece,
        after: DragFitPiece,
        split_h: f64,
    },
}

/// Most false-position iterations that locate a join (each one sub-step).
const ROOT_ITERATIONS: usize = 60;
/// A join is located to 1e-14 in Mach, or to a bracket of 1e-15 of the step.
fn join_tolerance(h: f64) -> RootTolerance {
    RootTolerance {
        g_tolerance: 1e-14,
        width: 1e-15 * h,
        iterations: ROOT_ITERATIONS,
    }
}

/// One parachute step of length `h` from `(x, z)` at `s`, on `piece` (the
/// piece the phase has reached), split where it crosses a join; `piece`
/// becomes the piece at the step's end.
pub fn parachute_step(
    x: &State<f64>,
    z: f64,
    s: f64,
    h: f64,
    piece: &mut DragFitPiece,
    env: &mut Environment<f64>,
) -> (State<f64>, f64, DragFit) {
    let before = *piece;
    env.drag_fit_piece = Some(before);
    let (x_end, z_end) = rk4_step(Phase::Parachute, x, z, s, h, level, env);
    let after = DragFitPiece::of_mach(air_data(&x_end, env.wind).mach);
    *piece = after;
    let split_h = before
        .join_with(after)
        .and_then(|join| join_crossing(x, s, h, join, env, &x_end));
    let Some(split_h) = split_h else {
        return (x_end, z_end, DragFit::On(before));
    };
    let (x_out, z_out, _) = crossing_step(x, z, s, h, split_h, before, after, env);
    let fit = DragFit::Crossing {
        before,
        after,
        split_h,
    };
    (x_out, z_out, fit)
}

/// The split step: `split_h` on `before`, then the rest of `h` on `after`.
/// Also returns the state at the join (the adjoint's event). Generic in the
/// arithmetic so the adjoint's dual numbers fly the same operations.
#[allow(clippy::too_many_arguments)]
pub fn crossing_step<S, T>(
    x: &State<S>,
    z: S,
    s: T,
    h: T,
    split_h: T,
    before: DragFitPiece,
    after: DragFitPiece,
    env: &mut Environment<S>,
) -> (State<S>, S, State<S>)
where
    S: Scalar + Mul<T, Output = S>,
    T: StepTime + std::ops::Sub<T, Output = T>,
{
    let level = |_: T| Attitude::AlphaRad(S::cst(0.0));
    env.drag_fit_piece = Some(before);
    let (x_mid, z_mid) = rk4_step(Phase::Parachute, x, z, s, split_h, level, env);
    env.drag_fit_piece = Some(after);
    let (x_out, z_out) = rk4_step(
        Phase::Parachute,
        &x_mid,
        z_mid,
        s + split_h,
        h - split_h,
        level,
        env,
    );
    (x_out, z_out, x_mid)
}

/// The Mach number's distance from the join `join` at a state: the event
/// that fixes a split (zero at the split point).
pub fn join_distance<S: Scalar>(x: &State<S>, wind: &Wind, join: f64) -> S {
    air_data(x, wind).mach - join
}

/// The length of the sub-step from `x` at `s` on the current piece whose
/// end sits on the join; `None` if the step's ends do not bracket it.
fn join_crossing(
    x: &State<f64>,
    s: f64,
    h: f64,
    join: f64,
    env: &Environment<f64>,
    x_end: &State<f64>,
) -> Option<f64> {
    let g = |x: &State<f64>| join_distance(x, env.wind, join);
    let (ga, gb) = (g(x), g(x_end));
    let bracket = ga * gb;
    if bracket.is_nan() || bracket >= 0.0 {
        return None;
    }
    let at = |c: f64| g(&rk4_step(Phase::Parachute, x, 0.0, s, c, level, env).0);
    Some(illinois(at, (0.0, ga), (h, gb), join_tolerance(h)))
}

fn level(_: f64) -> Attitude<f64> {
    Attitude::AlphaRad(0.0)
}
