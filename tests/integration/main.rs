//! The integration tests, one module per former test file, in one binary:
//! a binary per file compiled and linked the shared code (common, tokio,
//! reqwest, serde) once per file, the largest part of a CI run's build.
//! Run one group with `cargo test --test integration service_nodes::`.

#[macro_use]
mod common;

mod case_properties;
mod dashboard_browser;
mod dashboard_http;
mod gradients;
mod service_api;
mod service_fuzz;
mod service_hardening;
mod service_nodes;
mod service_openapi;
mod service_recovery;
mod service_storage;
mod service_studies;
mod service_studies_recovery;
mod service_team;
mod service_team_studies;
mod simulator;
mod solver;
mod study_cli;
