//! COSPAR nominal northern-hemisphere Mars atmosphere (docs/model.md §3, Eq. 3.24–3.25).

use crate::dual::Scalar;

/// Lowest and highest altitude (m) the fits cover.
pub const Y_MIN_M: f64 = 0.0;
pub const Y_MAX_M: f64 = 100_000.0;

/// Joins of the density fits (m).
pub const DENSITY_JOIN_LOW_M: f64 = 22_750.0;
pub const DENSITY_JOIN_HIGH_M: f64 = 47_230.0;

/// CO2 gas constant (J/(kg K)) and ratio of specific heats for the speed of sound.
pub const GAS_CONSTANT_J_KGK: f64 = 189.0;
pub const GAMMA_GAS: f64 = 1.297;

/// Is `y_m` inside the model (0–100 km)?
pub fn in_range(y_m: f64) -> bool {
    (Y_MIN_M..=Y_MAX_M).contains(&y_m)
}

/// Density (kg/m^3), three exponential fits (§3).
#[inline]
pub fn density_kg_m3<S: Scalar>(y_m: S) -> S {
    let y = y_m.re();
    let (a, b) = if y <= DENSITY_JOIN_LOW_M {
        (0.015569, -0.088574e-3)
    } else if y < DENSITY_JOIN_HIGH_M {
        (0.022405, -0.104572e-3)
    } else {
        (0.074733, -0.130080e-3)
    };
    (y_m * b).exp() * a
}

/// Temperature (K), three fits (§3; the lowest one reconstructed).
#[inline]
pub fn temperature_k<S: Scalar>(y_m: S) -> S {
    let y = y_m.re();
    if y <= 4_000.0 {
        y_m * (y_m * -0.025e-6 + 0.50e-3) + 214.0
    } else if y <= 70_000.0 {
        y_m * (y_m * (y_m * 1.3362e-14 + 9.1707e-9) - 1.9094e-3) + 223.17
    } else {
        S::cst(139.0)
    }
}

/// Speed of sound (m/s) in CO2 at altitude `y_m`.
#[inline]
pub fn speed_of_sound_mps<S: Scalar>(y_m: S) -> S {
    (temperature_k(y_m) * (GAMMA_GAS * GAS_CONSTANT_J_KGK)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn density_fits_join_to_1e4() {
        // Measured: 4.8e-5 at 22.75 km and 1.05e-4 at 47.23 km ("1e-4" in docs/model.md, rounded).
        for join in [DENSITY_JOIN_LOW_M, DENSITY_JOIN_HIGH_M] {
            let below = density_kg_m3(join - 1e-6);
            let above = density_kg_m3(join + 1e-6);
            assert!(
                rel(below, above) < 1.1e-4,
                "join {join}: {below} vs {above}"
            );
        }
    }

    /// d rho / dy, per km, from the dual-number derivative.
    fn slope_per_km(y: f64) -> f64 {
        density_kg_m3(crate::dual::Dual::<1>::var(y, 0)).eps[0] * 1000.0
    }

    #[test]
    fn density_slope_jumps_match_table_3_1() {
        // Table 3-1 prints the slopes either side of each join (per km).
        let lo_below = slope_per_km(DENSITY_JOIN_LOW_M - 1e-6);
        let lo_above = slope_per_km(DENSITY_JOIN_LOW_M + 1e-6);
        assert!(rel(lo_below, -1.83797e-4) < 1e-3, "{lo_below}");
        assert!(rel(lo_above, -2.16994e-4) < 1e-3, "{lo_above}");
        // "15.299 %": the difference relative to the larger slope.
        assert!(((lo_above - lo_below) / lo_above - 0.15299).abs() < 1e-3);
        let hi_above = slope_per_km(DENSITY_JOIN_HIGH_M + 1e-6);
        assert!(rel(hi_above, -2.088314e-5) < 1e-3, "{hi_above}");
        // The second jump is 19.6 % by the printed fits (docs/model.md's "2 %" is an OCR loss).
        let hi_below = slope_per_km(DENSITY_JOIN_HIGH_M - 1e-6);
        assert!(((hi_above - hi_below) / hi_above - 0.196).abs() < 2e-3);
    }

    #[test]
    fn temperature_checks() {
        assert!((temperature_k(70_000.0) - 139.03).abs() < 0.01);
        assert!((temperature_k(4_000.0 + 1e-9) - 215.68).abs() < 0.01);
        // Lowest fit reconstructed: 215.6 K at 4 km, joining the middle fit.
        assert!((temperature_k(4_000.0) - 215.6).abs() < 0.01);
        assert!((temperature_k(4_000.0) - temperature_k(4_000.0 + 1e-6)).abs() < 0.1);
        assert_eq!(temperature_k(80_000.0), 139.0);
        assert_eq!(temperature_k(0.0), 214.0);
    }

    #[test]
    fn speed_of_sound_at_surface() {
        let a = speed_of_sound_mps(0.0);
        assert!((a - (1.297f64 * 189.0 * 214.0).sqrt()).abs() < 1e-9);
        assert!((a - 229.0).abs() < 1.0, "{a}");
    }

    #[test]
    fn validity_range() {
        assert!(in_range(0.0) && in_range(100_000.0) && in_range(33_428.0));
        assert!(!in_range(-1.0) && !in_range(100_000.1) && !in_range(f64::NAN));
    }
}
