//! The terminal engines and their propellant (docs/model.md §12): engine
//! and tank masses, and the mass flow of a thrust. The constants are common
//! preliminary-design values (a hydrazine monopropellant), case fields, not
//! truths.

use crate::dual::Scalar;
use crate::model::loads::EARTH_G0_MPS2;

/// Default specific impulse (s) of `vehicle.engine_isp_s`.
pub const DEFAULT_ENGINE_ISP_S: f64 = 225.0;
/// Default `vehicle.engine_thrust_to_weight`: full thrust over the engines' Earth weight.
pub const DEFAULT_ENGINE_THRUST_TO_WEIGHT: f64 = 40.0;
/// Default `vehicle.tank_mass_fraction`: tank mass per kg of loaded propellant.
pub const DEFAULT_TANK_MASS_FRACTION: f64 = 0.10;

/// Engine mass `T_max / (thrust_to_weight g0)` (kg).
#[inline]
pub fn engine_mass_kg<S: Scalar>(max_thrust_n: S, thrust_to_weight: f64) -> S {
    max_thrust_n * (1.0 / (thrust_to_weight * EARTH_G0_MPS2))
}

/// Tank mass `fraction P` (kg).
#[inline]
pub fn tank_mass_kg<S: Scalar>(propellant_mass_kg: S, fraction: f64) -> S {
    propellant_mass_kg * fraction
}

/// Effective exhaust speed `Isp g0` (m/s): mass flow = thrust / this.
#[inline]
pub fn exhaust_speed_mps(isp_s: f64) -> f64 {
    isp_s * EARTH_G0_MPS2
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/model.md §12 checks by hand: 15 kN of engines at T/W 40 weigh
    /// 15000 / (40 * 9.80665) = 38.239 kg; 300 kg of propellant need 30 kg of
    /// tanks; at Isp 225 s, 15 kN burns 15000 / 2206.496 = 6.79811 kg/s.
    #[test]
    fn masses_and_flow_at_hand_computed_points() {
        let e: f64 = engine_mass_kg(15_000.0, DEFAULT_ENGINE_THRUST_TO_WEIGHT);
        assert!((e - 38.2394).abs() < 1e-4, "{e}");
        let t: f64 = tank_mass_kg(300.0, DEFAULT_TANK_MASS_FRACTION);
        assert!((t - 30.0).abs() < 1e-12, "{t}");
        let flow = 15_000.0 / exhaust_speed_mps(DEFAULT_ENGINE_ISP_S);
        assert!((flow - 6.79811).abs() < 1e-5, "{flow}");
    }
}
