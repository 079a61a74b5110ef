//! The dashboard's figures, drawn server-side as SVG by `plotters`.
//!
//! Pure functions: data in, an SVG document out, one file per figure group
//! on a shared drawing core:
//!
//! - [`draw`]: palette, sizes, ranges and ticks, the legend strip, the chart style;
//! - [`trajectory`]: the thesis' appendix set (altitude vs range, vx and vy,
//!   angle of attack, dynamic pressure with its bounds, Mach, pitch,
//!   flight-path angle), and the Sutton–Graves stagnation heat rate and the
//!   sensed load (Earth g) with their bounds, each bound drawn over the phase
//!   it holds in, with the parachute deployment marked (a result stored
//!   before the heat rate and load existed gets a message on those two);
//! - [`air`]: wind, and airspeed with ground speed (trajectory figures too);
//! - [`powered`]: the powered phase's throttle and thrust direction, the mass
//!   over the whole flight (a result stored before the mass existed, or
//!   without a powered phase, gets a message), and the powered phase's shade
//!   on every other figure;
//! - [`entry`]: the figures of an `entry_3dof` result (ground track,
//!   altitude against speed, bank and angle of attack with their bounds,
//!   heat rate and heat load, dynamic pressure, load, Mach, flight path);
//! - [`convergence`]: cost, |ψ| and Γ per iteration of one job;
//! - [`history`]: the design variables (δc, D0, t_s1) and the step scale per iteration.
//!
//! Every trajectory and history figure takes one job or several overlaid.
//! Colours: a trace carries a palette index, so the page that lists jobs and
//! every figure of that page agree on which colour is which job.

mod air;
mod convergence;
mod draw;
mod entry;
mod history;
mod powered;
mod trajectory;

#[cfg(test)]
mod tests;

pub use air::{airspeed_mps, ground_speed_mps};
pub use convergence::convergence_svg;
pub use draw::{CONV_SIZE, HEIGHT, PALETTE, WIDTH, color, message_svg, message_svg_sized};
pub use entry::{
    EntryFigure, EntryGap, EntryTrace, Level, altitude_speed_target, entry_figure_size,
    entry_figure_svg, equal_aspect, heat_load_j_m2, levels,
};
pub use history::{History, Run, history_svg};
pub use trajectory::{Figure, Trace, deployment_indices, deployment_time, figure_size, figure_svg};
