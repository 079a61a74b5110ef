//! Property test of the edge: any request body is either refused with the
//! field it is wrong about, or a case whose solve ends in a final status with
//! a result that reads back. In process (the solver itself, a small
//! iteration cap and a wall-clock limit keep it under a minute); the same
//! generator drives the fuzz run against the real server (`service_fuzz.rs`).

use crate::common;

use std::sync::atomic::AtomicBool;
use std::time::Duration;

use edlopt::case::Case;
use edlopt::optimizer::{Interrupt, NoObserver, solve};
use edlopt::result::SolveResult;
use proptest::prelude::*;
use serde_json::Value;

const TOP_LEVEL: [&str; 11] = [
    "name",
    "problem",
    "landing",
    "entry",
    "vehicle",
    "design",
    "control",
    "wind",
    "constraints",
    "solver",
    "warm_start",
];

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 64,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn any_body_is_refused_naming_a_field_or_solves_to_a_final_status(
        (_ct, body) in common::fuzzgen::body(serde_json::json!({"max_iterations": 2}))
    ) {
        let Ok(text) = std::str::from_utf8(&body) else {
            // The server answers 422 on `(case)` before parsing.
            return Ok(());
        };
        match Case::from_json(text) {
            Err(e) => {
                prop_assert!(!e.field.is_empty() && !e.rule.is_empty(), "{e:?}");
                let root = e.field.split(['.', '[']).next().unwrap_or("");
                let keys: Vec<String> = serde_json::from_str::<Value>(text)
                    .ok()
                    .and_then(|v| v.as_object().map(|o| o.keys().cloned().collect()))
                    .unwrap_or_default();
                prop_assert!(
                    e.field == "(case)" || TOP_LEVEL.contains(&root) || keys.iter().any(|k| k == root),
                    "field {:?} names no part of the case ({})", e.field, e.rule
                );
            }
            Ok(mut case) => {
                // What the fuzz run's server does with --max-job-seconds.
                case.solver.max_iterations = Some(case.solver.max_iterations.unwrap_or(2).min(2));
                // A warm start needs a stored job: not this test's business.
                case.warm_start = None;
                let cancel = AtomicBool::new(false);
                let r = solve(
                    &case,
                    None,
                    &mut NoObserver,
                    Interrupt::new(&cancel).with_time_limit(Duration::from_secs(3)),
                );
                let json = serde_json::to_string(&r).expect("a result serialises");
                let back: SolveResult = serde_json::from_str(&json).expect("and reads back");
                prop_assert_eq!(back.status, r.status);
                prop_assert_eq!(back.trajectory.t_s.len(), r.trajectory.t_s.len());
            }
        }
    }
}
