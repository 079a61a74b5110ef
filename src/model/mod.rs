//! Physical models of docs/model.md, one small module each. All are pure
//! functions, generic over [`crate::dual::Scalar`] so that dual numbers give
//! their exact partial derivatives.

pub mod aero;
pub mod atmosphere;
pub mod exponential_atmosphere;
pub mod lift_drag;
pub mod loads;
pub mod planet;
pub mod propulsion;
pub mod vehicle;
pub mod wind;

/// Mars surface gravity (docs/model.md §1, Eq. 4.1).
pub const G0_MPS2: f64 = 3.7176;
