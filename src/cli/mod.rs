//! Subcommands of the `edlopt` binary that live outside `main.rs`.

pub mod study;
