//! Pre-solve iterations on the real server, both backends: the coupled
//! baseline (pre-solved at 0.1 s and 0.05 s, then solved at its own 0.025 s)
//! stores its pre-solve rows with their stage, on one monotone row sequence
//! before the case's own, and its SSE progress events name their stage.

use crate::common;

use std::time::Duration;

use common::backend::Backend;
use common::*;
use serde_json::Value;

const T: Duration = Duration::from_secs(300);

/// The coupled baseline example (glide + parachute, 0.025 s): a fine-stepped
/// case, so pre-solved (docs/algorithm.md §8).
fn coupled_baseline() -> Value {
    let mut v: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_baseline.json"
    )))
    .unwrap();
    v["name"] = "coupled baseline (stages)".into();
    v
}

const STAGES: [&str; 3] = ["presolve", "presolve_bounded", "main"];

/// Runs of (stage, step) in the order the rows came, with their lengths.
fn runs(rows: &[Value]) -> Vec<(String, f64, usize)> {
    let mut out: Vec<(String, f64, usize)> = Vec::new();
    for r in rows {
        let stage = r["stage"].as_str().expect("a stage").to_string();
        let step = r["stage_step_s"].as_f64().expect("a stage step");
        match out.last_mut() {
            Some((s, st, n)) if *s == stage && *st == step => *n += 1,
            _ => out.push((stage, step, 1)),
        }
    }
    out
}

async fn presolve_rows_are_stored_with_their_stage_in_order(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "stages.db").await, 1);
    let c = client();
    let id = submit(&c, &s, &coupled_baseline()).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let j = wait_finished(&c, &s, &id, T).await;
    assert_eq!(j["status"], "converged", "{j}");
    let summary = &j["result_summary"];
    let presolve = summary["presolve_iterations"].as_u64().unwrap();
    let main = summary["iterations"].as_u64().unwrap();
    assert!(
        presolve > 50,
        "the coupled baseline's pre-solves: {summary}"
    );

    let (code, v) = get_json(&c, &s.url(&format!("/v1/jobs/{id}/iterations?limit=10000"))).await;
    assert_eq!(code, 200, "{v}");
    let rows = v["iterations"].as_array().unwrap();
    // One row sequence, monotone and without a gap, over every stage.
    let numbers: Vec<u64> = rows
        .iter()
        .map(|r| r["iteration"].as_u64().unwrap())
        .collect();
    assert_eq!(numbers, (0..rows.len() as u64).collect::<Vec<_>>());
    for r in rows {
        assert!(STAGES.contains(&r["stage"].as_str().unwrap_or("")), "{r}");
    }
    // The stages in the order they ran: relaxed at 0.1 s, at 0.05 s, then the
    // case at its own step; each stage numbering its own iterations from 0.
    let order = runs(rows);
    let kinds: Vec<(&str, f64)> = order.iter().map(|(s, st, _)| (s.as_str(), *st)).collect();
    assert_eq!(
        kinds,
        vec![("presolve", 0.1), ("presolve", 0.05), ("main", 0.025)],
        "{order:?}"
    );
    let mut at = 0;
    for (_, _, n) in &order {
        let within: Vec<u64> = rows[at..at + n]
            .iter()
            .map(|r| r["stage_iteration"].as_u64().unwrap())
            .collect();
        assert_eq!(within, (0..*n as u64).collect::<Vec<_>>(), "{order:?}");
        at += n;
    }
    // The pre-solve rows are the reported pre-solve iterations (at least one
    // row each); the summary's `iterations` still counts the case's own.
    let pre_rows = rows.iter().filter(|r| r["stage"] != "main").count() as u64;
    let main_rows = rows.iter().filter(|r| r["stage"] == "main").count() as u64;
    assert!(
        pre_rows >= presolve && pre_rows <= presolve + 2,
        "{pre_rows} rows, {summary}"
    );
    assert!(
        main_rows >= main && main_rows <= main + 1,
        "{main_rows} rows, {summary}"
    );
    assert!(main_rows >= 1);

    // The CSV carries the stage too.
    let csv = c
        .get(s.url(&format!("/v1/jobs/{id}/iterations?format=csv&limit=10000")))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .ends_with(",phase,stage,stage_iteration")
    );
    assert!(lines.next().unwrap().ends_with(",presolve,0"), "{csv}");
}

async fn sse_progress_events_name_their_stage(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "stages-sse.db").await, 1);
    let c = client();
    let id = submit(&c, &s, &coupled_baseline()).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let mut stream = events(&s, &id, None).await;
    let evs = collect_until_done(&mut stream, T).await;
    let progress: Vec<Value> = evs
        .iter()
        .filter(|e| e.event == "progress")
        .map(|e| serde_json::from_str(&e.data).unwrap())
        .collect();
    assert!(!progress.is_empty(), "no progress events");
    for p in &progress {
        assert!(STAGES.contains(&p["stage"].as_str().unwrap_or("")), "{p}");
        assert!(p["stage_iteration"].as_u64().is_some(), "{p}");
        assert!(p["stage_step_s"].as_f64().is_some(), "{p}");
    }
    // The pre-solves take ~99 % of the rows: the stream shows them live.
    assert!(
        progress
            .iter()
            .any(|p| p["stage"] == "presolve" && p["stage_step_s"] == 0.1),
        "{progress:?}"
    );
    let numbers: Vec<u64> = progress
        .iter()
        .map(|p| p["iteration"].as_u64().unwrap())
        .collect();
    assert!(numbers.windows(2).all(|w| w[0] < w[1]), "{numbers:?}");
}

both_backends!(
    presolve_rows_are_stored_with_their_stage_in_order,
    sse_progress_events_name_their_stage,
);
