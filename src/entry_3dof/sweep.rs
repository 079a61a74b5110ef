//! Gradients of the final state of a 3-DOF flight with respect to its
//! control nodes (docs/entry_3dof.md §4): the discrete adjoint of the RK4
//! flight, the final step's free length eliminated through the stopping
//! condition, as the planar cutoff is (docs/algorithm.md §2).

use super::equations::check_state;
use super::flight::{FlightError, StopCondition, TerminalField, rk4};
use super::model::{Controls, EntryModel};
use super::state::EntryState;
use crate::dual::{Dual, Scalar};
use crate::simulator::root::{RootTolerance, illinois};

/// Angle of attack and bank at nodes `step_s` apart from t = 0, linear
/// between nodes. The integration steps are the node intervals.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlGrid {
    pub step_s: f64,
    pub alpha_rad: Vec<f64>,
    pub bank_rad: Vec<f64>,
}

impl ControlGrid {
    fn node(&self, n: usize) -> Controls<f64> {
        let last = self.alpha_rad.len() - 1;
        Controls {
            alpha_rad: self.alpha_rad[n.min(last)],
            bank_rad: self.bank_rad[n.min(last)],
        }
    }
}

/// A flight on a control grid: the nodes' states, and the final step's
/// length (the stopping condition is met inside the last interval).
#[derive(Debug, Clone, PartialEq)]
pub struct GridFlight {
    pub x: Vec<EntryState<f64>>,
    pub last_step_s: f64,
}

impl GridFlight {
    pub fn final_time_s(&self, step_s: f64) -> f64 {
        (self.x.len() - 2) as f64 * step_s + self.last_step_s
    }

    pub fn final_state(&self) -> EntryState<f64> {
        self.x[self.x.len() - 1]
    }
}

/// One RK4 step of length `h` of the interval whose nodes are `lo` and
/// `hi`, `step_s` apart, generic so that duals give its Jacobian.
#[inline]
fn grid_step<S: Scalar>(
    model: &EntryModel,
    x: &EntryState<S>,
    lo: Controls<S>,
    hi: Controls<S>,
    h: S,
    step_s: f64,
) -> EntryState<S> {
    let at = |fraction: S| Controls {
        alpha_rad: lo.alpha_rad + (hi.alpha_rad - lo.alpha_rad) * fraction,
        bank_rad: lo.bank_rad + (hi.bank_rad - lo.bank_rad) * fraction,
    };
    let full = h * (1.0 / step_s);
    rk4(model, x, [lo, at(full * 0.5), at(full)], h)
}

/// Fly `grid` from `x0` until `stop`, at most over the grid's span.
pub fn fly_grid(
    model: &EntryModel,
    x0: EntryState<f64>,
    grid: &ControlGrid,
    stop: StopCondition,
) -> Result<GridFlight, FlightError> {
    let h = grid.step_s;
    let check = |t_s: f64, x: &EntryState<f64>| {
        check_state(x).map_err(|singularity| FlightError::Singular { t_s, singularity })
    };
    check(0.0, &x0)?;
    let miss = |x: &EntryState<f64>| stop.field.value(model, x) - stop.value;
    let side = miss(&x0).signum();
    let mut xs = vec![x0];
    for n in 0..grid.alpha_rad.len().saturating_sub(1) {
        let x = xs[n];
        let (lo, hi) = (grid.node(n), grid.node(n + 1));
        let next = grid_step(model, &x, lo, hi, h, h);
        check((n + 1) as f64 * h, &next)?;
        let g = miss(&next);
        if g == 0.0 || g.signum() != side {
            let last = illinois(
                |s| miss(&grid_step(model, &x, lo, hi, s, h)),
                (0.0, miss(&x)),
                (h, g),
                RootTolerance {
                    g_tolerance: 1e-10,
                    width: 1e-13 * h,
                    iterations: 60,
                },
            );
            xs.push(grid_step(model, &x, lo, hi, last, h));
            return Ok(GridFlight {
                x: xs,
                last_step_s: last,
            });
        }
        xs.push(next);
    }
    Err(FlightError::NotStopped {
        max_time_s: (grid.alpha_rad.len() - 1) as f64 * h,
    })
}

/// d x_f / d (alpha_n, bank_n): for each of the six final-state components,
/// its derivatives with respect to every node, and the final time's.
#[derive(Debug, Clone, PartialEq)]
pub struct FinalStateGradients {
    pub alpha: [Vec<f64>; 6],
    pub bank: [Vec<f64>; 6],
    pub final_time_alpha: Vec<f64>,
    pub final_time_bank: Vec<f64>,
}

/// Dual slots of a step: the six states, then alpha and bank at the
/// interval's two nodes, then the step length.
const SLOTS: usize = 11;
const SLOT_ALPHA_LO: usize = 6;
const SLOT_BANK_LO: usize = 7;
const SLOT_ALPHA_HI: usize = 8;
const SLOT_BANK_HI: usize = 9;
const SLOT_STEP: usize = 10;

/// The Jacobian `[row][slot]` of step `n` of `flight`.
fn step_jacobian(
    model: &EntryModel,
    flight: &GridFlight,
    grid: &ControlGrid,
    n: usize,
    h: f64,
) -> [[f64; SLOTS]; 6] {
    type D = Dual<SLOTS>;
    let x = flight.x[n].to_array();
    let xd = EntryState::from_array(std::array::from_fn(|i| D::var(x[i], i)));
    let (lo, hi) = (grid.node(n), grid.node(n + 1));
    let lo = Controls {
        alpha_rad: D::var(lo.alpha_rad, SLOT_ALPHA_LO),
        bank_rad: D::var(lo.bank_rad, SLOT_BANK_LO),
    };
    let hi = Controls {
        alpha_rad: D::var(hi.alpha_rad, SLOT_ALPHA_HI),
        bank_rad: D::var(hi.bank_rad, SLOT_BANK_HI),
    };
    let out = grid_step(model, &xd, lo, hi, D::var(h, SLOT_STEP), grid.step_s).to_array();
    out.map(|d| d.eps)
}

/// The sensitivity of a field to the state, as a row over the six states.
fn field_row(field: TerminalField, model: &EntryModel, x: &EntryState<f64>) -> [f64; 6] {
    let xa = x.to_array();
    let xd = EntryState::from_array(std::array::from_fn(|i| Dual::<6>::var(xa[i], i)));
    let value = match field {
        TerminalField::Altitude => model.altitude_m(&xd),
        TerminalField::Longitude => xd.longitude_rad,
        TerminalField::Latitude => xd.latitude_rad,
        TerminalField::Speed => xd.speed_mps,
        TerminalField::FlightPath => xd.flight_path_rad,
        TerminalField::Heading => xd.heading_rad,
    };
    value.eps
}

/// The backward sweep along `flight`.
pub fn final_state_gradients(
    model: &EntryModel,
    flight: &GridFlight,
    grid: &ControlGrid,
    stop: StopCondition,
) -> FinalStateGradients {
    let nodes = grid.alpha_rad.len();
    let steps = flight.x.len() - 1;
    let mut g = FinalStateGradients {
        alpha: std::array::from_fn(|_| vec![0.0; nodes]),
        bank: std::array::from_fn(|_| vec![0.0; nodes]),
        final_time_alpha: vec![0.0; nodes],
        final_time_bank: vec![0.0; nodes],
    };
    // Functionals: the six final-state components, then the final time.
    // lam[f] = d f / d x at the current node.
    let mut lam = [[0.0f64; 6]; 7];
    // The last step: its length h moves with everything before it so that
    // the stopping field stays at its value, dh = -(g_x dPhi) / (g_x Phi_h).
    let last = steps - 1;
    let jac = step_jacobian(model, flight, grid, last, flight.last_step_s);
    let gx = field_row(stop.field, model, &flight.final_state());
    let g_phi: [f64; SLOTS] =
        std::array::from_fn(|s| (0..6).map(|r| gx[r] * jac[r][s]).sum::<f64>());
    let dh: [f64; SLOTS] = std::array::from_fn(|s| -g_phi[s] / g_phi[SLOT_STEP]);
    // Total derivative of the final state through the last step.
    let mut total = [[0.0f64; SLOTS]; 7];
    for s in 0..SLOTS {
        for r in 0..6 {
            total[r][s] = jac[r][s] + jac[r][SLOT_STEP] * dh[s];
        }
        total[6][s] = dh[s];
    }
    accumulate(&mut g, &total, last);
    for (f, l) in lam.iter_mut().enumerate() {
        l.copy_from_slice(&total[f][..6]);
    }
    for n in (0..last).rev() {
        let jac = step_jacobian(model, flight, grid, n, grid.step_s);
        let mut through = [[0.0f64; SLOTS]; 7];
        for (f, l) in lam.iter().enumerate() {
            for s in 0..SLOTS - 1 {
                through[f][s] = (0..6).map(|r| l[r] * jac[r][s]).sum();
            }
        }
        accumulate(&mut g, &through, n);
        for (f, l) in lam.iter_mut().enumerate() {
            l.copy_from_slice(&through[f][..6]);
        }
    }
    g
}

/// Add one step's control columns to the node gradients.
fn accumulate(g: &mut FinalStateGradients, cols: &[[f64; SLOTS]; 7], n: usize) {
    for f in 0..6 {
        g.alpha[f][n] += cols[f][SLOT_ALPHA_LO];
        g.alpha[f][n + 1] += cols[f][SLOT_ALPHA_HI];
        g.bank[f][n] += cols[f][SLOT_BANK_LO];
        g.bank[f][n + 1] += cols[f][SLOT_BANK_HI];
    }
    g.final_time_alpha[n] += cols[6][SLOT_ALPHA_LO];
    g.final_time_alpha[n + 1] += cols[6][SLOT_ALPHA_HI];
    g.final_time_bank[n] += cols[6][SLOT_BANK_LO];
    g.final_time_bank[n + 1] += cols[6][SLOT_BANK_HI];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::entry_3dof::model::{Atmosphere, LiftDrag};
    use crate::model::exponential_atmosphere::ExponentialAtmosphere;
    use crate::model::lift_drag::PolynomialAero;
    use crate::model::planet::Planet;

    /// Betts' Shuttle in SI (docs/entry_3dof.md §4), on a turning Earth so
    /// that the rotation terms are in the Jacobians too.
    fn shuttle() -> EntryModel {
        EntryModel {
            planet: Planet::EARTH,
            atmosphere: Atmosphere::Exponential(ExponentialAtmosphere {
                rho0_kg_m3: 0.002378 * crate::model::loads::SLUG_PER_FT3_KG_M3,
                scale_height_m: 23_800.0 * 0.3048,
            }),
            lift_drag: LiftDrag::Polynomial {
                coefficients: PolynomialAero {
                    lift: vec![-0.20704, 0.029244],
                    drag: vec![0.07854, -0.61592e-2, 0.621408e-3],
                },
                reference_area_m2: 2690.0 * 0.3048 * 0.3048,
                mass_kg: 203_000.0 / 32.174 * 14.59390294,
            },
        }
    }

    /// Betts' entry state, but flying west: on a turning Earth a
    /// planet-relative 7.8 km/s to the east is faster than orbital, and the
    /// test's control history would skip out.
    fn entry() -> EntryState<f64> {
        EntryState {
            radius_m: Planet::EARTH.radius_m + 260_000.0 * 0.3048,
            longitude_rad: 0.0,
            latitude_rad: 0.0,
            speed_mps: 25_600.0 * 0.3048,
            flight_path_rad: (-1f64).to_radians(),
            heading_rad: 1.5 * std::f64::consts::PI,
        }
    }

    /// A smooth, non-trivial control history over 2200 s at a 10 s node spacing.
    fn grid() -> ControlGrid {
        let n = 221;
        let t = |k: usize| k as f64 / (n - 1) as f64;
        ControlGrid {
            step_s: 10.0,
            alpha_rad: (0..n)
                .map(|k| (17.0 + 6.0 * (3.0 * t(k)).sin()).to_radians())
                .collect(),
            bank_rad: (0..n).map(|k| (-70.0 + 25.0 * t(k)).to_radians()).collect(),
        }
    }

    /// Stop at 80 000 ft, Betts' terminal altitude.
    const STOP: StopCondition = StopCondition {
        field: TerminalField::Altitude,
        value: 80_000.0 * 0.3048,
    };

    #[test]
    fn the_flight_stops_at_the_terminal_altitude() {
        let f = fly_grid(&shuttle(), entry(), &grid(), STOP).unwrap();
        let alt = shuttle().altitude_m(&f.final_state());
        assert!((alt - STOP.value).abs() < 1e-8, "{alt}");
        assert!(f.last_step_s > 0.0 && f.last_step_s <= 10.0);
        let tf = f.final_time_s(10.0);
        assert!((300.0..2200.0).contains(&tf), "{tf}");
    }

    #[test]
    fn final_state_gradients_match_central_differences() {
        let model = shuttle();
        let g0 = grid();
        let f = fly_grid(&model, entry(), &g0, STOP).unwrap();
        let grads = final_state_gradients(&model, &f, &g0, STOP);
        let last_node = f.x.len() - 1;
        let end = |g: &ControlGrid| {
            let f = fly_grid(&model, entry(), g, STOP).unwrap();
            let mut v = f.final_state().to_array().to_vec();
            v.push(f.final_time_s(g.step_s));
            v
        };
        // Nodes early, in the middle and at the last interval's two ends.
        for n in [0, 7, last_node / 2, last_node - 1, last_node] {
            for bank in [false, true] {
                let h = 1e-6;
                let mut up = g0.clone();
                let mut down = g0.clone();
                let (u, d) = if bank {
                    (&mut up.bank_rad[n], &mut down.bank_rad[n])
                } else {
                    (&mut up.alpha_rad[n], &mut down.alpha_rad[n])
                };
                *u += h;
                *d -= h;
                let (eu, ed) = (end(&up), end(&down));
                for k in 0..7 {
                    let fd = (eu[k] - ed[k]) / (2.0 * h);
                    let exact = match (k, bank) {
                        (6, false) => grads.final_time_alpha[n],
                        (6, true) => grads.final_time_bank[n],
                        (_, false) => grads.alpha[k][n],
                        (_, true) => grads.bank[k][n],
                    };
                    let roundoff = 1e-14 * eu[k].abs().max(1.0) / h;
                    assert!(
                        (exact - fd).abs() <= 1e-5 * fd.abs().max(exact.abs()) + 10.0 * roundoff,
                        "node {n}, bank {bank}, component {k}: {exact} vs {fd}"
                    );
                }
            }
        }
        // Nodes beyond the stop do not move it.
        assert_eq!(grads.alpha[2][last_node + 1], 0.0);
        assert_eq!(grads.final_time_bank[last_node + 3], 0.0);
    }
}
