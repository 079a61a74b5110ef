//! Stagnation-point heating and sensed load (docs/model.md §10): the
//! quantities of the heat-rate and load bounds.

use crate::dual::Scalar;

/// Sutton–Graves constant for a CO2 atmosphere (kg^0.5 / m): a common
/// preliminary-design value for Mars, not a truth (docs/model.md §10).
pub const SUTTON_GRAVES_K_CO2: f64 = 1.9027e-4;
/// Default nose radius (m) of `vehicle.nose_radius_m`.
pub const DEFAULT_NOSE_RADIUS_M: f64 = 0.5;
/// Standard Earth gravity (m/s^2): the sensed load is reported in Earth g.
pub const EARTH_G0_MPS2: f64 = 9.80665;

/// Stagnation-point convective heat rate `k sqrt(rho / r_n) V^3` (W/m^2),
/// V the air-relative speed (docs/model.md §10).
#[inline(always)]
pub fn heat_rate_w_m2<S: Scalar>(density_kg_m3: S, speed_mps: S, nose_radius_m: f64) -> S {
    (density_kg_m3 * (1.0 / nose_radius_m)).sqrt()
        * speed_mps
        * speed_mps
        * speed_mps
        * SUTTON_GRAVES_K_CO2
}

/// Sensed load `|aerodynamic force| / (m g0)` in Earth g, from drag and lift
/// (N) and the inverse mass (1/kg) (docs/model.md §10).
#[inline(always)]
pub fn sensed_load_g<S: Scalar>(drag_n: S, lift_n: S, inv_mass_per_kg: S) -> S {
    (drag_n * drag_n + lift_n * lift_n).sqrt() * inv_mass_per_kg * (1.0 / EARTH_G0_MPS2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/model.md §10 check: at rho = 1e-4 kg/m^3, V = 4000 m/s, r_n = 0.5 m,
    /// qdot = 1.9027e-4 * sqrt(2e-4) * 6.4e10 = 1.72212e5 W/m^2 (by hand).
    #[test]
    fn sutton_graves_at_a_hand_computed_point() {
        let q: f64 = heat_rate_w_m2(1e-4, 4000.0, 0.5);
        let expected = 1.9027e-4 * (2e-4f64).sqrt() * 6.4e10;
        assert!((q - expected).abs() < 1e-9 * expected, "{q}");
        assert!((q - 1.72212e5).abs() < 5.0, "{q}");
        // Scaling: V^3 and rho^0.5 and r_n^-0.5.
        let q2: f64 = heat_rate_w_m2(4e-4, 4000.0, 0.5);
        assert!((q2 / q - 2.0).abs() < 1e-12);
        let q3: f64 = heat_rate_w_m2(1e-4, 8000.0, 0.5);
        assert!((q3 / q - 8.0).abs() < 1e-12);
        let q4: f64 = heat_rate_w_m2(1e-4, 4000.0, 2.0);
        assert!((q4 / q - 0.5).abs() < 1e-12);
    }

    /// A 3-4-5 force triangle: 5000 N on 509.858 kg is 1 Earth g.
    #[test]
    fn sensed_load_is_the_resultant_over_weight() {
        let m = 5000.0 / EARTH_G0_MPS2;
        let n: f64 = sensed_load_g(3000.0, 4000.0, 1.0 / m);
        assert!((n - 1.0).abs() < 1e-12, "{n}");
        let drag_only: f64 = sensed_load_g(3000.0, 0.0, 1.0 / m);
        assert!((drag_only - 0.6).abs() < 1e-12);
    }
}
