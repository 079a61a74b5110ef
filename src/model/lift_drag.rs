//! Lift and drag models of the 3-DOF entry (docs/entry_3dof.md §2):
//! polynomials in the angle of attack, the thesis' Newtonian cone at a fixed
//! half-angle, and a trimmed capsule steered by bank alone.

use crate::dual::Scalar;
use crate::model::aero::{cone_coefficients, cone_zero_alpha_drag};

/// The thesis' Newtonian cone (docs/model.md §6.1) of a fixed half-angle,
/// on a reference area and a mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonianCone {
    pub cone_half_angle_rad: f64,
    pub reference_area_m2: f64,
    pub mass_kg: f64,
}

impl NewtonianCone {
    /// `(C_L, C_D)` at angle of attack `alpha_rad`.
    #[inline]
    pub fn coefficients<S: Scalar>(&self, alpha_rad: S) -> (S, S) {
        let cdo = cone_zero_alpha_drag(S::cst(self.cone_half_angle_rad));
        let (cd, cl) = cone_coefficients(cdo, alpha_rad);
        (cl, cd)
    }
}

/// `C_L` and `C_D` as polynomials in `alpha` in degrees, lowest order first.
#[derive(Debug, Clone, PartialEq)]
pub struct PolynomialAero {
    pub lift: Vec<f64>,
    pub drag: Vec<f64>,
}

impl PolynomialAero {
    /// `(C_L, C_D)` at angle of attack `alpha_rad`.
    #[inline]
    pub fn coefficients<S: Scalar>(&self, alpha_rad: S) -> (S, S) {
        let a = alpha_rad * (180.0 / std::f64::consts::PI);
        (horner(&self.lift, a), horner(&self.drag, a))
    }
}

/// `c[0] + c[1] a + c[2] a^2 + ...`
#[inline]
fn horner<S: Scalar>(c: &[f64], a: S) -> S {
    c.iter()
        .rev()
        .fold(S::cst(0.0), |acc, &coefficient| acc * a + coefficient)
}

/// A capsule flown at its trim angle: a fixed lift-to-drag ratio and
/// ballistic coefficient `m / (C_D S)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimAero {
    pub lift_to_drag: f64,
    pub ballistic_coefficient_kg_m2: f64,
}

impl TrimAero {
    /// Drag and lift accelerations (m/s^2) at dynamic pressure `q_pa`.
    #[inline]
    pub fn accelerations<S: Scalar>(&self, q_pa: S) -> (S, S) {
        let drag = q_pa * (1.0 / self.ballistic_coefficient_kg_m2);
        (drag, drag * self.lift_to_drag)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dual::Dual;

    /// Betts' Shuttle fit (docs/entry_3dof.md §4) at 20 deg, by hand:
    /// C_L = -0.20704 + 0.029244 * 20 = 0.37784,
    /// C_D = 0.07854 - 0.0061592 * 20 + 0.000621408 * 400 = 0.2039192.
    #[test]
    fn the_shuttle_fit_at_twenty_degrees() {
        let aero = PolynomialAero {
            lift: vec![-0.20704, 0.029244],
            drag: vec![0.07854, -0.61592e-2, 0.621408e-3],
        };
        let (cl, cd) = aero.coefficients(20f64.to_radians());
        assert!((cl - 0.37784).abs() < 1e-12, "{cl}");
        assert!((cd - 0.2039192).abs() < 1e-12, "{cd}");
        // d C_D / d alpha (per rad) against central differences.
        let d = aero
            .coefficients(Dual::<1>::var(20f64.to_radians(), 0))
            .1
            .eps[0];
        let h = 1e-6;
        let fd = (aero.coefficients(20f64.to_radians() + h).1
            - aero.coefficients(20f64.to_radians() - h).1)
            / (2.0 * h);
        assert!((d - fd).abs() < 1e-7 * fd.abs(), "{d} vs {fd}");
    }

    #[test]
    fn a_trimmed_capsule_keeps_its_lift_to_drag() {
        let trim = TrimAero {
            lift_to_drag: 0.24,
            ballistic_coefficient_kg_m2: 115.0,
        };
        let (drag, lift) = trim.accelerations(1150.0);
        assert!((drag - 10.0).abs() < 1e-12);
        assert!((lift - 2.4).abs() < 1e-12);
    }
}
