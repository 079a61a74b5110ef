//! Horizontal wind profiles (docs/model.md §4, Eq. 3.26).

use serde::{Deserialize, Serialize};

use crate::dual::Scalar;

/// The profiles are defined up to this altitude; above it the value is held.
pub const PROFILE_TOP_M: f64 = 35_000.0;

/// The wind profiles of docs/model.md §4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum WindProfile {
    #[default]
    None,
    LeastExtreme,
    MedianOscillatory,
    MostExtreme,
}

/// Whether the wind blows against the flight (`head`) or with it (`tail`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum WindDirection {
    #[default]
    Head,
    Tail,
}

/// The wind of a case (`wind`): a profile, a factor on it and its direction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WindSpec {
    pub profile: WindProfile,
    pub scale: f64,
    pub direction: WindDirection,
}

impl Default for WindSpec {
    fn default() -> Self {
        WindSpec {
            profile: WindProfile::None,
            scale: 1.0,
            direction: WindDirection::Head,
        }
    }
}

/// A wind profile with its scale and direction folded into one signed factor:
/// `W(y) = factor * profile(y)`, positive `+x` (a tail wind).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wind {
    pub profile: WindProfile,
    pub factor: f64,
}

impl Wind {
    pub const NONE: Wind = Wind {
        profile: WindProfile::None,
        factor: 0.0,
    };

    pub fn from_spec(spec: &WindSpec) -> Wind {
        let sign = match spec.direction {
            WindDirection::Tail => 1.0,
            WindDirection::Head => -1.0,
        };
        Wind {
            profile: spec.profile,
            factor: sign * spec.scale,
        }
    }

    /// Horizontal wind (m/s) at altitude `y_m`.
    #[inline]
    pub fn speed_mps<S: Scalar>(&self, y_m: S) -> S {
        if self.profile == WindProfile::None || self.factor == 0.0 {
            return S::cst(0.0);
        }
        let y = if y_m.re() > PROFILE_TOP_M {
            S::cst(PROFILE_TOP_M)
        } else {
            y_m
        };
        profile_mps(self.profile, y) * self.factor
    }
}

/// The unscaled profile (m/s), `y_m` at most 35 km.
#[inline]
pub fn profile_mps<S: Scalar>(profile: WindProfile, y_m: S) -> S {
    match profile {
        WindProfile::None => S::cst(0.0),
        WindProfile::MostExtreme => y_m * (y_m * -0.06968e-6 + 8.284e-3) + 58.875,
        WindProfile::LeastExtreme => y_m * (y_m * -0.08380e-6 + 1.9811e-3) + 17.365,
        WindProfile::MedianOscillatory => {
            ((y_m - 5000.0) * (2.0 * std::f64::consts::PI / 30_000.0)).sin() * 30.0 + 40.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn peak(p: WindProfile) -> (f64, f64) {
        (0..=35_000)
            .step_by(10)
            .map(|y| (y as f64, profile_mps(p, y as f64)))
            .fold((0.0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a })
    }

    #[test]
    fn least_extreme_peak_and_sign_change() {
        let (y, w) = peak(WindProfile::LeastExtreme);
        assert!((w - 29.1).abs() < 0.05, "{w}");
        assert!((y - 11_820.0).abs() < 100.0, "{y}");
        let zero = (20_000..35_000)
            .find(|&y| profile_mps(WindProfile::LeastExtreme, y as f64) < 0.0)
            .unwrap();
        // docs/model.md says "above ~32 km"; the printed coefficients put the root at 30.45 km.
        assert!((zero as f64 - 30_448.0).abs() < 5.0, "{zero}");
    }

    #[test]
    fn median_peak() {
        let (y, w) = peak(WindProfile::MedianOscillatory);
        assert!((w - 70.0).abs() < 1e-6);
        assert!((y - 12_500.0).abs() < 10.0);
    }

    #[test]
    fn most_extreme_values() {
        assert!((profile_mps(WindProfile::MostExtreme, 3_000.0) - 83.1).abs() < 0.05);
        assert!((profile_mps(WindProfile::MostExtreme, 35_000.0) - 263.3).abs() < 0.5);
    }

    #[test]
    fn scale_direction_and_hold_above_top() {
        let spec = WindSpec {
            profile: WindProfile::MedianOscillatory,
            scale: 0.5,
            direction: WindDirection::Head,
        };
        let w = Wind::from_spec(&spec);
        assert!((w.speed_mps(12_500.0) + 35.0).abs() < 1e-9);
        assert_eq!(w.speed_mps(50_000.0), w.speed_mps(35_000.0));
        let tail = Wind::from_spec(&WindSpec {
            direction: WindDirection::Tail,
            ..spec
        });
        assert!((tail.speed_mps(12_500.0) - 35.0).abs() < 1e-9);
        assert_eq!(Wind::NONE.speed_mps(1000.0), 0.0);
    }
}
