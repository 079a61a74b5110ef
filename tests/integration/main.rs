//! The integration tests, as one binary: each test binary links the whole
//! crate, so one binary of modules builds in a fraction of the time of one
//! per file. Run a group with `cargo test --test integration service_api::`.

#[macro_use]
mod common;

mod case_properties;
mod dashboard_browser;
mod dashboard_http;
mod docs_present;
mod drag_fit_joins;
mod entry_3dof_planar;
mod gradients;
mod layers;
mod powered_gradients;
mod powered_solver;
mod service_admission;
mod service_api;
mod service_edge;
mod service_entry3d;
mod service_entry3d_studies;
mod service_fuzz;
mod service_gaps;
mod service_hardening;
mod service_import;
mod service_nodes;
mod service_openapi;
mod service_paging;
mod service_presolve_stages;
mod service_recovery;
mod service_storage;
mod service_studies;
mod service_studies_recovery;
mod service_team;
mod service_team_studies;
mod simulator;
mod solver;
mod study_cli;
