//! The partial derivatives of the planar dynamics at one point, for the
//! finite-difference checks of the model's derivatives
//! (`tests/integration/gradients.rs`).

use super::step::dual_state;
use crate::dual::{Dual, Scalar};
use crate::dynamics::layout::{DesignParam, End, Layout, Var};
use crate::dynamics::planar::STEERING;
use crate::dynamics::{
    Attitude, Environment, Phase, State, energy_cutoff, rates, terminal_constraints,
};
use crate::simulator::{SimConfig, VehicleDesign};

/// The partial derivatives of the physical dynamics at one point (docs/algorithm.md §2–3):
/// `f_x`, `f_u`, `f_p` with `p = [delta_c (rad), D0 (m)]`, and those of the running cost L.
#[derive(Debug, Clone, PartialEq)]
pub struct PointPartials {
    pub f: [f64; 4],
    pub f_x: [[f64; 4]; 4],
    pub f_u: [f64; 4],
    pub f_p: [[f64; 2]; 4],
    pub l: f64,
    pub l_x: [f64; 4],
    pub l_u: f64,
    pub l_p: [f64; 2],
    /// Vehicle mass of the phase and its design derivatives.
    pub mass_kg: f64,
    pub mass_p: [f64; 2],
}

/// The slots of [`point_partials`]: state, pitch, cone, diameter.
const POINT: Layout<7> = Layout::new([
    Var::State(0),
    Var::State(1),
    Var::State(2),
    Var::State(3),
    Var::Control(STEERING, End::Lo),
    Var::Design(DesignParam::ConeHalfAngle),
    Var::Design(DesignParam::ParachuteDiameter),
]);
const POINT_STATES: [usize; 4] = POINT.states::<4>();
const POINT_PITCH: usize = POINT.required(Var::Control(STEERING, End::Lo));
const POINT_CONE: usize = POINT.required(Var::Design(DesignParam::ConeHalfAngle));
const POINT_DIAMETER: usize = POINT.required(Var::Design(DesignParam::ParachuteDiameter));

/// [`PointPartials`] at state `x`, pitch `theta_rad`, design `(cone, diameter)`.
pub fn point_partials(
    cfg: &SimConfig,
    phase: Phase,
    x: &State<f64>,
    theta_rad: f64,
    cone_half_angle_rad: f64,
    parachute_diameter_m: f64,
) -> PointPartials {
    type P = Dual<7>;
    let xd: State<P> = dual_state(x, POINT_STATES);
    let cone = P::var(cone_half_angle_rad, POINT_CONE);
    let vehicle = cfg.vehicle(VehicleDesign {
        cone_half_angle_rad: cone,
        parachute_diameter_m: P::var(parachute_diameter_m, POINT_DIAMETER),
        max_thrust_n: P::cst(0.0),
        propellant_mass_kg: P::cst(0.0),
    });
    let env = Environment::new(&vehicle, cone, &cfg.wind, &cfg.bounds);
    let pitch = Attitude::PitchRad(P::var(theta_rad, POINT_PITCH));
    let (f, l) = rates(phase, &xd, pitch, &env);
    let mass = match phase {
        Phase::Glide => vehicle.entry_mass_kg,
        Phase::Parachute => vehicle.descent_mass_kg,
        Phase::Powered => vehicle.powered.touchdown_mass_kg,
    };
    let of_x = |d: &P| POINT_STATES.map(|i| d.eps[i]);
    let of_p = |d: &P| [d.eps[POINT_CONE], d.eps[POINT_DIAMETER]];
    PointPartials {
        f: f.map(|fi| fi.re),
        f_x: f.map(|fi| of_x(&fi)),
        f_u: f.map(|fi| fi.eps[POINT_PITCH]),
        f_p: f.map(|fi| of_p(&fi)),
        l: l.re,
        l_x: of_x(&l),
        l_u: l.eps[POINT_PITCH],
        l_p: of_p(&l),
        mass_kg: mass.re,
        mass_p: of_p(&mass),
    }
}

/// `Omega_x` at `x` (docs/model.md §8).
pub fn cutoff_partials(x: &State<f64>, entry: &[f64; 4]) -> [f64; 4] {
    let xd: State<Dual<4>> = dual_state(x, [0, 1, 2, 3]);
    energy_cutoff(&xd, entry).eps
}

/// `psi_x` at `x` (docs/model.md §8): rows x, y, vx.
pub fn constraint_partials(x: &State<f64>, entry: &[f64; 4]) -> [[f64; 4]; 3] {
    let xd: State<Dual<4>> = dual_state(x, [0, 1, 2, 3]);
    terminal_constraints(&xd, entry).map(|p| p.eps)
}
