//! Fuzz run against the real server: generated bodies (`common::fuzzgen`) are
//! posted to `POST /v1/jobs`; no answer may be a 5xx, every refusal names a
//! field, and every accepted job must reach a final status (none stuck).
//!
//! `EDLOPT_FUZZ_CASES` sets the count (300 by default, what CI runs); the
//! figures in docs/service.md come from `EDLOPT_FUZZ_CASES=10000`.

use crate::common;

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use common::*;
use futures::StreamExt;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, TestRng, TestRunner};
use serde_json::Value;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn generated_cases_never_get_a_5xx_and_no_job_is_left_unfinished() {
    let n: usize = std::env::var("EDLOPT_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300);
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start_with(
        &dir.path().join("fuzz.db"),
        2,
        // A queue as long as the run: the no-5xx part does not wait on the
        // solvers (the bounded queue has its own test).
        &["--max-job-seconds", "2", "--max-queued-jobs", "20000"],
    );
    let c = client();
    // Deterministic: the same bodies on every run.
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(proptest::test_runner::RngAlgorithm::ChaCha, &[7; 32]),
    );
    // One iteration on a 1 s grid: an accepted job costs milliseconds to
    // a few tenths of a second, so thousands of them drain in minutes.
    let strategy = fuzzgen::body(serde_json::json!({"max_iterations": 1, "step_s": 1.0}));
    let bodies: Vec<(Option<&'static str>, Vec<u8>)> = (0..n)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect();

    let t0 = Instant::now();
    let mut codes: BTreeMap<u16, usize> = BTreeMap::new();
    let mut accepted: Vec<String> = Vec::new();
    let mut retries_429 = 0usize;
    let results = futures::stream::iter(bodies.into_iter().map(|(ct, body)| {
        let c = c.clone();
        let url = s.url("/v1/jobs");
        async move {
            let mut retries = 0;
            loop {
                let mut req = c.post(&url).body(body.clone());
                if let Some(ct) = ct {
                    req = req.header("content-type", ct);
                }
                let r = req.send().await.expect("the server answers");
                let st = r.status().as_u16();
                let text = r.text().await.unwrap_or_default();
                if st == 429 {
                    retries += 1;
                    tokio::time::sleep(Duration::from_millis(200)).await;
                    continue;
                }
                return (st, text, retries, body);
            }
        }
    }))
    .buffer_unordered(4)
    .collect::<Vec<_>>()
    .await;
    for (st, text, retries, body) in results {
        retries_429 += retries;
        *codes.entry(st).or_default() += 1;
        assert!(
            st < 500,
            "{st} for {}: {text}",
            String::from_utf8_lossy(&body)
        );
        let v: Value = serde_json::from_str(&text).unwrap_or(Value::Null);
        match st {
            201 => accepted.push(v["id"].as_str().unwrap().to_string()),
            422 => assert!(v["field"].is_string(), "422 without a field: {text}"),
            415 => assert_eq!(v["error"], "unsupported_media_type"),
            other => panic!("unexpected {other}: {text}"),
        }
    }
    let submitted = t0.elapsed();

    // No job left unfinished.
    let deadline = Instant::now() + Duration::from_secs(600 + n as u64 / 4);
    loop {
        let (_, q) = get_json(&c, &s.url("/v1/jobs?status=queued&limit=1")).await;
        let (_, r) = get_json(&c, &s.url("/v1/jobs?status=running&limit=1")).await;
        let left = q["total"].as_u64().unwrap() + r["total"].as_u64().unwrap();
        if left == 0 {
            break;
        }
        assert!(Instant::now() < deadline, "{left} jobs still unfinished");
        tokio::time::sleep(Duration::from_millis(500)).await;
    }
    let mut finals: BTreeMap<String, u64> = BTreeMap::new();
    for st in [
        "converged",
        "stalled",
        "infeasible",
        "diverged",
        "out_of_model",
        "cancelled",
        "failed",
    ] {
        let (_, l) = get_json(&c, &s.url(&format!("/v1/jobs?status={st}&limit=1"))).await;
        finals.insert(st.into(), l["total"].as_u64().unwrap());
    }
    let total_final: u64 = finals.values().sum();
    assert_eq!(total_final as usize, accepted.len());
    assert_eq!(finals["failed"], 0, "no job failed: {finals:?}");
    let (st, _) = get_json(&c, &s.url("/healthz")).await;
    assert_eq!(st, 200);
    println!(
        "fuzz: {n} bodies in {:.1} s, answers {codes:?} (429 retries {retries_429}); \
         {} jobs accepted, all final after {:.1} s: {finals:?}",
        submitted.as_secs_f64(),
        accepted.len(),
        t0.elapsed().as_secs_f64()
    );
}
