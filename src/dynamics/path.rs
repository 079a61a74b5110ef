//! The path bounds (docs/model.md §8, §10): which quantities a case bounds in
//! which phase, and the running cost each bound adds on a grid interval
//! (the thesis' penalty or an augmented-Lagrangian term, docs/algorithm.md §9).

use super::Phase;
use crate::dual::Scalar;

/// Half-width of the C2 rounding of a dynamic-pressure bound's penalty (Pa).
/// The thesis' `K (Q - Qmax)^2` for `Q > Qmax` (Eq. 7.1) has a jump in its
/// second derivative at the bound, where the optimum of a bounded case sits; a
/// Newton step cannot see a penalty that is not yet active, overshoots into it
/// and crawls (docs/algorithm.md §7). Rounded over `Qmax +- 1 Pa` (see
/// `Scalar::smooth_hinge_sq`) the curvature builds up before the bound is
/// reached; beyond `Qmax + 1 Pa` the penalty is the thesis' plus a constant
/// `K / 3 Pa^2`. The heat-rate and load penalties are rounded over the same
/// share of their bound (`PathQuantity::penalty_rounding`).
pub const Q_BOUND_ROUNDING_PA: f64 = 1.0;

/// A quantity along the path that a bound holds below a maximum, per phase
/// (docs/model.md §8, §10).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathQuantity {
    /// Q = rho V^2 / 2 (Pa).
    DynamicPressure,
    /// Sutton–Graves stagnation-point heat rate (W/m^2).
    HeatRate,
    /// Sensed aerodynamic load (Earth g).
    Load,
}

impl PathQuantity {
    pub const ALL: [PathQuantity; 3] = [
        PathQuantity::DynamicPressure,
        PathQuantity::HeatRate,
        PathQuantity::Load,
    ];
    /// How many quantities there are (the height of per-quantity tables).
    pub const COUNT: usize = 3;

    /// The quantity's place in per-quantity tables.
    pub const fn index(self) -> usize {
        match self {
            PathQuantity::DynamicPressure => 0,
            PathQuantity::HeatRate => 1,
            PathQuantity::Load => 2,
        }
    }

    /// Its unit, as the docs and messages write it.
    pub fn unit(self) -> &'static str {
        match self {
            PathQuantity::DynamicPressure => "Pa",
            PathQuantity::HeatRate => "W/m^2",
            PathQuantity::Load => "g",
        }
    }

    /// The name of a 3-DOF case's bound on it (`constraints.<name>`,
    /// docs/cases.md "3-DOF cases").
    pub fn max_field(self) -> &'static str {
        match self {
            PathQuantity::DynamicPressure => "q_max_pa",
            PathQuantity::HeatRate => "heat_rate_max_w_m2",
            PathQuantity::Load => "load_max_g",
        }
    }

    /// Its name in a sentence ("the heat-rate bound").
    pub fn describe(self) -> &'static str {
        match self {
            PathQuantity::DynamicPressure => "dynamic-pressure",
            PathQuantity::HeatRate => "heat-rate",
            PathQuantity::Load => "load",
        }
    }

    /// Half-width of the penalty formulation's hinge rounding for a bound of
    /// `max`: 1 Pa for Q (the thesis cases' bounds are 300-1000 Pa), the
    /// same 1/500 share of the bound for the others.
    pub fn penalty_rounding(self, max: f64) -> f64 {
        match self {
            PathQuantity::DynamicPressure => Q_BOUND_ROUNDING_PA,
            PathQuantity::HeatRate | PathQuantity::Load => 2e-3 * max,
        }
    }
}

/// One path bound of one phase: its maximum (in the quantity's unit) and
/// the weight of its penalty formulation (kg / (unit^2 s)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathBound {
    pub max: f64,
    pub weight: f64,
}

/// The path bounds of a case, by quantity and phase.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PathBounds([[Option<PathBound>; Phase::COUNT]; PathQuantity::COUNT]);

impl PathBounds {
    pub fn get(&self, quantity: PathQuantity, phase: Phase) -> Option<PathBound> {
        self.0[quantity.index()][phase.index()]
    }

    pub fn set(&mut self, quantity: PathQuantity, phase: Phase, bound: Option<PathBound>) {
        self.0[quantity.index()][phase.index()] = bound;
    }

    /// Does `quantity` have a bound in any phase?
    pub fn has(&self, quantity: PathQuantity) -> bool {
        self.0[quantity.index()].iter().any(Option::is_some)
    }

    /// Is there any path bound at all?
    pub fn any(&self) -> bool {
        PathQuantity::ALL.iter().any(|&q| self.has(q))
    }
}

/// The path bounds' running costs, by phase and quantity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PathTerms(pub [[Option<PathTerm>; PathQuantity::COUNT]; Phase::COUNT]);

impl PathTerms {
    /// The thesis-style penalties of `bounds`, the same on every interval.
    pub fn penalties(bounds: &PathBounds) -> PathTerms {
        let mut t = PathTerms::default();
        for phase in Phase::ALL {
            for q in PathQuantity::ALL {
                t.0[phase.index()][q.index()] = bounds
                    .get(q, phase)
                    .map(|b| PathTerm::penalty(b.max, b.weight, q.penalty_rounding(b.max)));
            }
        }
        t
    }

    #[inline(always)]
    pub fn get(&self, phase: Phase, quantity: PathQuantity) -> Option<&PathTerm> {
        self.0[phase.index()][quantity.index()].as_ref()
    }
}

/// One phase's running cost of one path bound `g <= g_max` on one grid
/// interval, `weight * hinge^2(g - threshold) - offset`, the hinge's corner
/// rounded (C2) over `+- rounding` (docs/algorithm.md §9). Units are the
/// quantity's (Pa, W/m^2, g).
///
/// The thesis' penalty (Eq. 7.1) is `weight = KQ`, `threshold = Qmax`,
/// `offset = 0`. Rockafellar's augmented-Lagrangian term for `g <= g_max` with
/// multiplier `lambda >= 0` and penalty parameter `rho`,
/// `(rho/2) max(0, c + lambda/rho)^2 - lambda^2/(2 rho)` with `c = g - g_max`,
/// is `weight = rho/2`, `threshold = g_max - lambda/rho`,
/// `offset = lambda^2/(2 rho)`: the same shape, so one code path serves both.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathTerm {
    pub threshold: f64,
    /// kg / (unit^2 s).
    pub weight: f64,
    /// kg / s.
    pub offset: f64,
    pub rounding: f64,
}

impl PathTerm {
    /// The thesis' penalty `K hinge^2(g - g_max)`.
    pub fn penalty(max: f64, weight: f64, rounding: f64) -> PathTerm {
        PathTerm {
            threshold: max,
            weight,
            offset: 0.0,
            rounding,
        }
    }

    /// The augmented-Lagrangian term of multiplier `lambda` (kg / (unit s))
    /// and penalty parameter `rho` (kg / (unit^2 s)).
    pub fn augmented(max: f64, rho: f64, lambda: f64, rounding: f64) -> PathTerm {
        PathTerm {
            threshold: max - lambda / rho,
            weight: 0.5 * rho,
            offset: 0.5 * lambda * lambda / rho,
            rounding,
        }
    }

    /// The running cost at value `g` (kg / s).
    #[inline(always)]
    pub fn cost<S: Scalar>(&self, g: S) -> S {
        (g - self.threshold).smooth_hinge_sq(self.rounding) * self.weight - self.offset
    }

    /// Its derivative in `g`: the first-order multiplier estimate
    /// `max(0, lambda + rho c)` of the augmented Lagrangian (kg / (unit s)).
    pub fn slope(&self, g: f64) -> f64 {
        let d = crate::dual::Dual::<1>::var(g - self.threshold, 0);
        d.smooth_hinge_sq(self.rounding).eps[0] * self.weight
    }
}
