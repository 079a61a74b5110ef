//! Stagnation-point heating and sensed load (docs/model.md §10): the
//! quantities of the heat-rate and load bounds.

use crate::dual::Scalar;

/// Sutton–Graves constant for a CO2 atmosphere (kg^0.5 / m): a common
/// preliminary-design value for Mars, not a truth (docs/model.md §10).
pub const SUTTON_GRAVES_K_CO2: f64 = 1.9027e-4;
/// Sutton–Graves constant for air (kg^0.5 / m), the Earth value.
pub const SUTTON_GRAVES_K_AIR: f64 = 1.7415e-4;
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

/// Betts' Space Shuttle heat-rate fit (docs/entry_3dof.md §4), in SI:
/// `q = q_a(alpha) q_r` BTU/ft^2/s with `q_r = 17 700 sqrt(rho) (1e-4 V)^3.07`
/// (rho in slug/ft^3, V in ft/s) and `q_a` a cubic in alpha in degrees.
#[inline]
pub fn betts_shuttle_heat_rate_w_m2<S: Scalar>(density_kg_m3: S, speed_mps: S, alpha_rad: S) -> S {
    let rho = density_kg_m3 * (1.0 / SLUG_PER_FT3_KG_M3);
    let v = speed_mps * (1.0 / FT_M);
    let radiative = rho.sqrt() * (v * 1e-4).powf(3.07) * 17_700.0;
    let a = alpha_rad * (180.0 / std::f64::consts::PI);
    let attitude = ((a * -0.10117249e-5 + 0.21286289e-3) * a - 0.19213774e-1) * a + 1.0672181;
    attitude * radiative * BTU_FT2_S_W_M2
}

/// Exact unit conversions of Betts' data (docs/entry_3dof.md §4).
pub const FT_M: f64 = 0.3048;
pub const SLUG_KG: f64 = 14.59390294;
/// 1 slug/ft^3 in kg/m^3.
pub const SLUG_PER_FT3_KG_M3: f64 = SLUG_KG / (FT_M * FT_M * FT_M);
/// 1 BTU/ft^2/s in W/m^2.
pub const BTU_FT2_S_W_M2: f64 = 11_356.53;

#[cfg(test)]
mod tests {
    use super::*;

    /// Betts' fit at h 200 000 ft, V 20 000 ft/s, alpha 40 deg, by hand in
    /// his units: rho = 0.002378 exp(-200000/23800) = 5.3294e-7 slug/ft^3,
    /// q_r = 17700 sqrt(rho) 2^3.07 = 108.51, q_a(40) = 0.57450:
    /// 62.34 BTU/ft^2/s.
    #[test]
    fn the_shuttle_heat_rate_at_a_hand_computed_point() {
        let rho_slug = 0.002378 * (-200_000.0f64 / 23_800.0).exp();
        let q_r = 17_700.0 * rho_slug.sqrt() * 2.0f64.powf(3.07);
        let a = 40.0f64;
        let q_a = 1.0672181 - 0.19213774e-1 * a + 0.21286289e-3 * a * a - 0.10117249e-5 * a * a * a;
        let q = betts_shuttle_heat_rate_w_m2(
            rho_slug * SLUG_PER_FT3_KG_M3,
            20_000.0 * FT_M,
            a.to_radians(),
        ) / BTU_FT2_S_W_M2;
        assert!((q - q_a * q_r).abs() < 1e-9 * q, "{q} vs {}", q_a * q_r);
        assert!((q - 62.34).abs() < 0.01, "{q}");
    }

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
