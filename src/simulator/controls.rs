//! The glide's control laws on the grid and over time (docs/cases.md
//! `control`): pitch and angle-of-attack grids, the alpha schedule of a
//! first guess, and how a law is read inside a step.

use std::ops::Mul;

use super::{StepTime, Trajectory};
use crate::dual::Scalar;
use crate::dynamics::{Attitude, flight_path_angle_rad};
use crate::model::wind::Wind;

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
pub(super) fn grid_interval(values: &[f64], n: usize) -> (f64, f64) {
    let last = values.len() - 1;
    (values[n.min(last)], values[(n + 1).min(last)])
}

pub(super) fn grid_at(values: &[f64], step_s: f64, s: f64) -> f64 {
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
/// NaN where nothing brackets `x` (no points, NaN among them or in `x`):
/// a simulation then stops with [`super::SimError::NonFinite`].
pub fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    let (Some(&first), Some(&last)) = (points.first(), points.last()) else {
        return f64::NAN;
    };
    if x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    let i = points.partition_point(|p| p.0 <= x);
    match (i.checked_sub(1).map(|j| points[j]), points.get(i)) {
        (Some(a), Some(&b)) => a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0),
        _ => f64::NAN,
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

/// `lo + (hi - lo) f`: a grid control at fraction `f` of its interval.
#[inline]
pub(super) fn lerp<S, T>((lo, hi): (S, S), f: T) -> S
where
    S: Scalar + Mul<T, Output = S>,
{
    lo + (hi - lo) * f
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
        let u = lerp((lo, hi), (s - s_lo) * inv_h);
        if as_alpha {
            Attitude::AlphaRad(u)
        } else {
            Attitude::PitchRad(u)
        }
    }
}

/// The attitude a control law flies at `s_q` inside grid interval `n`.
#[inline]
pub(super) fn pitch_at(law: ControlLaw, s_q: f64, n: usize, grid_lo: f64, h: f64) -> Attitude<f64> {
    match law {
        ControlLaw::Pitch(p) => {
            let (lo, hi) = p.interval(n);
            Attitude::PitchRad(lerp((lo, hi), (s_q - grid_lo) / h))
        }
        ControlLaw::Alpha(a) => Attitude::AlphaRad(a.at_time(-s_q)),
        ControlLaw::AlphaGrid(a) => {
            let (lo, hi) = a.interval(n);
            Attitude::AlphaRad(lerp((lo, hi), (s_q - grid_lo) / h))
        }
    }
}

/// Pitch on the grid implied by an alpha law along a simulated trajectory.
pub(super) fn implied_pitch(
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

#[cfg(test)]
mod tests {
    use super::interpolate;

    #[test]
    fn interpolation_reads_sorted_points_and_never_panics() {
        let p = [(-10.0, 1.0), (0.0, 3.0)];
        assert_eq!(interpolate(&p, -5.0), 2.0);
        assert_eq!(interpolate(&p, -20.0), 1.0);
        assert_eq!(interpolate(&p, 5.0), 3.0);
        // What no control law holds gives NaN (a simulation then stops on
        // a non-finite state), not an index out of bounds.
        assert!(interpolate(&[], 0.0).is_nan());
        assert!(interpolate(&[(f64::NAN, 1.0), (f64::NAN, 2.0)], -1.0).is_nan());
        assert!(interpolate(&p, f64::NAN).is_nan());
        assert!(interpolate(&[(0.0, 1.0), (f64::NAN, 2.0), (-5.0, 0.0)], -1.0).is_finite());
    }
}
