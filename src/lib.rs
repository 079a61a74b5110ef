//! edlopt: integrated design, control and trajectory optimisation of a Mars
//! entry vehicle (hypersonic glide, then parachute descent).
//!
//! Numerical core: [`model`], [`dual`], [`dynamics`], [`simulator`], [`optimizer`].
//! Service: `api`, `jobs`, `store`. They meet at [`case::Case`] in,
//! [`result::ProgressEvent`] out, [`result::SolveResult`] at the end.

pub mod case;
pub mod model;
pub mod optimizer;
pub mod result;

pub mod api;
pub mod dashboard;
pub mod jobs;
pub mod store;
pub mod dual;
pub mod adjoint;
pub mod dynamics;
pub mod simulator;
