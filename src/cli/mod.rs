//! Subcommands of the `edlopt` binary that live outside `main.rs`.

pub mod entry_3dof;
pub mod study;
