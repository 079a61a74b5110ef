//! An isothermal exponential atmosphere `rho0 exp(-h / H)` (docs/entry_3dof.md
//! §2). It has no temperature, so no speed of sound: Mach-dependent models
//! cannot fly in it.

use crate::dual::Scalar;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExponentialAtmosphere {
    /// Density at zero altitude (kg/m^3).
    pub rho0_kg_m3: f64,
    /// Scale height (m).
    pub scale_height_m: f64,
}

impl ExponentialAtmosphere {
    /// Density (kg/m^3) at altitude `altitude_m`.
    #[inline(always)]
    pub fn density_kg_m3<S: Scalar>(&self, altitude_m: S) -> S {
        (altitude_m * (-1.0 / self.scale_height_m)).exp() * self.rho0_kg_m3
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn density_falls_by_e_over_a_scale_height() {
        let a = ExponentialAtmosphere {
            rho0_kg_m3: 1.225,
            scale_height_m: 7200.0,
        };
        assert_eq!(a.density_kg_m3(0.0), 1.225);
        let ratio = a.density_kg_m3(7200.0) / a.density_kg_m3(0.0);
        assert!((ratio - (-1.0f64).exp()).abs() < 1e-15);
    }
}
