//! Entry over a round, rotating planet with bank-angle steering
//! (docs/entry_3dof.md): the typed state, and Vinh's planet-relative
//! equations of motion with the planet's rotation.
//!
//! These are the equations and their checks; the engine that optimises
//! them (`problem: "entry_3dof"`) is not built on them yet.

pub mod equations;
pub mod state;

pub use equations::{Accelerations, Singularity, check_state, vinh_rates};
pub use state::EntryState;
