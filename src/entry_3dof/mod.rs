//! Entry over a round, rotating planet with bank-angle steering
//! (docs/entry_3dof.md): the typed state, Vinh's planet-relative equations
//! of motion with the planet's rotation, the forces that drive them, a
//! forward flight to a stopping condition, and the gradients of its final
//! state with respect to the control nodes.
//!
//! The optimiser does not fly these yet (`problem: "entry_3dof"` is not
//! accepted by cases).

pub mod equations;
pub mod flight;
pub mod model;
pub mod state;
pub mod sweep;

pub use equations::{Accelerations, Singularity, check_state, vinh_rates};
pub use flight::{Flight, FlightError, StopCondition, TerminalField, fly};
pub use model::{Atmosphere, Controls, EntryModel, LiftDrag};
pub use state::EntryState;
pub use sweep::{ControlGrid, FinalStateGradients, GridFlight, final_state_gradients, fly_grid};
