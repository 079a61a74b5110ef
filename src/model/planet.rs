//! Planets of the 3-DOF entry (docs/entry_3dof.md §2): a point-mass gravity
//! field over a sphere that turns at a constant rate.

use crate::dual::Scalar;

/// Gravitational parameter, mean equatorial radius and rotation rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Planet {
    pub mu_m3_s2: f64,
    pub radius_m: f64,
    pub rotation_rad_s: f64,
}

impl Planet {
    pub const MARS: Planet = Planet {
        mu_m3_s2: 4.282837e13,
        radius_m: 3_396_200.0,
        rotation_rad_s: 7.088218e-5,
    };
    pub const EARTH: Planet = Planet {
        mu_m3_s2: 3.986004e14,
        radius_m: 6_378_137.0,
        rotation_rad_s: 7.292115e-5,
    };

    /// Gravity `mu / r^2` (m/s^2) at radius `radius_m`.
    #[inline(always)]
    pub fn gravity_mps2<S: Scalar>(&self, radius_m: S) -> S {
        S::cst(self.mu_m3_s2) / (radius_m * radius_m)
    }

    /// The same planet without its rotation (Betts' Shuttle problem, `Omega = 0`).
    pub fn without_rotation(self) -> Planet {
        Planet {
            rotation_rad_s: 0.0,
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn surface_gravity_of_the_tabled_planets() {
        // mu / R^2: 3.713 m/s^2 on Mars (the thesis' flat-planet 3.7176 is
        // the same to 0.1 %), 9.798 m/s^2 on Earth's equator.
        let mars = Planet::MARS.gravity_mps2(Planet::MARS.radius_m);
        let earth = Planet::EARTH.gravity_mps2(Planet::EARTH.radius_m);
        assert!((mars - 3.7132).abs() < 1e-3, "{mars}");
        assert!((mars - crate::model::G0_MPS2).abs() / mars < 2e-3);
        assert!((earth - 9.7983).abs() < 1e-3, "{earth}");
        assert_eq!(Planet::EARTH.without_rotation().rotation_rad_s, 0.0);
    }
}
