//! The browser dashboard (issue 6).

pub mod plots;
