//! The forces of the 3-DOF entry: a planet, an atmosphere and a lift/drag
//! model composed into the right-hand side (docs/entry_3dof.md §2).

use super::equations::{Accelerations, vinh_rates};
use super::state::EntryState;
use crate::dual::Scalar;
use crate::model::atmosphere;
use crate::model::exponential_atmosphere::ExponentialAtmosphere;
use crate::model::lift_drag::{NewtonianCone, PolynomialAero, TrimAero};
use crate::model::planet::Planet;

/// The density model, as a function of altitude `h = r - R`.
#[derive(Debug, Clone, PartialEq)]
pub enum Atmosphere {
    Exponential(ExponentialAtmosphere),
    /// The thesis' Mars fits (docs/model.md §3).
    MarsThesis,
}

impl Atmosphere {
    #[inline]
    pub fn density_kg_m3<S: Scalar>(&self, altitude_m: S) -> S {
        match self {
            Atmosphere::Exponential(a) => a.density_kg_m3(altitude_m),
            Atmosphere::MarsThesis => atmosphere::density_kg_m3(altitude_m),
        }
    }

    /// The altitudes (m) the model covers, where it has limits: the
    /// thesis' fits hold from 0 to 100 km (docs/model.md §3).
    pub fn altitude_range_m(&self) -> Option<(f64, f64)> {
        match self {
            Atmosphere::Exponential(_) => None,
            Atmosphere::MarsThesis => Some((atmosphere::Y_MIN_M, atmosphere::Y_MAX_M)),
        }
    }

    /// The speed of sound, where the atmosphere has a temperature.
    pub fn speed_of_sound_mps<S: Scalar>(&self, altitude_m: S) -> Option<S> {
        match self {
            Atmosphere::Exponential(_) => None,
            Atmosphere::MarsThesis => Some(atmosphere::speed_of_sound_mps(altitude_m)),
        }
    }
}

/// The vehicle's lift and drag.
#[derive(Debug, Clone, PartialEq)]
pub enum LiftDrag {
    /// Coefficients in `alpha`, on a reference area and a mass.
    Polynomial {
        coefficients: PolynomialAero,
        reference_area_m2: f64,
        mass_kg: f64,
    },
    /// The thesis' cone at a fixed half-angle.
    NewtonianCone(NewtonianCone),
    /// A capsule at its trim angle, steered by bank alone.
    Trim(TrimAero),
}

/// Angle of attack and bank angle (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controls<S> {
    pub alpha_rad: S,
    pub bank_rad: S,
}

/// Planet, atmosphere and vehicle: everything the right-hand side needs.
#[derive(Debug, Clone, PartialEq)]
pub struct EntryModel {
    pub planet: Planet,
    pub atmosphere: Atmosphere,
    pub lift_drag: LiftDrag,
}

impl EntryModel {
    /// Altitude above the sphere (m).
    #[inline]
    pub fn altitude_m<S: Scalar>(&self, x: &EntryState<S>) -> S {
        x.radius_m - self.planet.radius_m
    }

    /// Dynamic pressure (Pa) on the planet-relative speed (no wind).
    #[inline]
    pub fn dynamic_pressure_pa<S: Scalar>(&self, x: &EntryState<S>) -> S {
        let rho = self.atmosphere.density_kg_m3(self.altitude_m(x));
        rho * x.speed_mps * x.speed_mps * 0.5
    }

    /// Drag and lift per unit mass at `x` flown at `alpha_rad`.
    #[inline]
    pub fn accelerations<S: Scalar>(&self, x: &EntryState<S>, alpha_rad: S) -> Accelerations<S> {
        let q = self.dynamic_pressure_pa(x);
        match &self.lift_drag {
            LiftDrag::Polynomial {
                coefficients,
                reference_area_m2,
                mass_kg,
            } => {
                let (cl, cd) = coefficients.coefficients(alpha_rad);
                let per_mass = q * (reference_area_m2 / mass_kg);
                Accelerations {
                    drag_mps2: per_mass * cd,
                    lift_mps2: per_mass * cl,
                }
            }
            LiftDrag::NewtonianCone(cone) => {
                let (cl, cd) = cone.coefficients(alpha_rad);
                let per_mass = q * (cone.reference_area_m2 / cone.mass_kg);
                Accelerations {
                    drag_mps2: per_mass * cd,
                    lift_mps2: per_mass * cl,
                }
            }
            LiftDrag::Trim(trim) => {
                let (drag_mps2, lift_mps2) = trim.accelerations(q);
                Accelerations {
                    drag_mps2,
                    lift_mps2,
                }
            }
        }
    }

    /// The state's time derivative under `controls`.
    #[inline]
    pub fn rates<S: Scalar>(&self, x: &EntryState<S>, controls: Controls<S>) -> EntryState<S> {
        let a = self.accelerations(x, controls.alpha_rad);
        vinh_rates(x, a, controls.bank_rad, &self.planet)
    }
}
