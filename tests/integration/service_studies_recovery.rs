//! Studies survive a crash: SIGKILL the server mid-study, restart
//! it on the same database; the study finishes with every point run once to
//! a final status (a chained point's retry from the guess included), and a
//! threshold search continues from its stored points.

use crate::common;

use std::collections::HashSet;
use std::time::Duration;

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(300);

async fn study(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    let (st, v) = get_json(c, &s.url(&format!("/v1/studies/{id}"))).await;
    assert_eq!(st, 200, "{v}");
    v
}

async fn wait_study(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    poll(T, "study to finish", || async {
        let v = study(c, s, id).await;
        (v["status"] == "finished").then_some(v)
    })
    .await
}

async fn create(c: &reqwest::Client, s: &Server, body: &Value) -> String {
    let r = c
        .post(s.url("/v1/studies"))
        .json(body)
        .send()
        .await
        .unwrap();
    let st = r.status().as_u16();
    let v: Value = r.json().await.unwrap();
    assert_eq!(st, 201, "{v}");
    v["id"].as_str().unwrap().to_string()
}

async fn study_jobs(c: &reqwest::Client, s: &Server, id: &str) -> Vec<Value> {
    let (_, v) = get_json(c, &s.url(&format!("/v1/jobs?study_id={id}&limit=500"))).await;
    v["jobs"].as_array().unwrap().clone()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_killed_server_finishes_the_study_running_every_point_once() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("studies.db");
    let c = client();
    let s = Server::start(&db, 1);
    // A chained grid: point 0 runs when the server dies, 1 and 2 are not yet due.
    let body = json!({
        "name": "survivor",
        "base_case": long_case("survivor", 150),
        "sweep": {"kind": "grid", "warm_start": "chain", "parameters": [
            {"path": "constraints.q_max_pa", "values": [1000, 900, 800]}
        ]}
    });
    let id = create(&c, &s, &body).await;
    let first = study(&c, &s, &id).await["points"][0]["job_id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_iterations(&c, &s, &first, 3, T).await;
    assert_eq!(study(&c, &s, &id).await["status"], "running");
    s.kill();

    let s = Server::start(&db, 1);
    let v = wait_study(&c, &s, &id).await;
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    for p in points {
        assert!(is_terminal(p["status"].as_str().unwrap()), "{p}");
        assert_ne!(p["status"], "failed", "{p}");
    }
    // One job per point (and per retry from the guess of a chained point
    // that did not converge warm), no more: the interrupted one re-ran
    // (attempt 2), the others once.
    let jobs = study_jobs(&c, &s, &id).await;
    let retries: Vec<&str> = points
        .iter()
        .filter_map(|p| p["retry_job_id"].as_str())
        .collect();
    assert_eq!(jobs.len(), 3 + retries.len(), "{jobs:?}");
    let ids: HashSet<&str> = jobs.iter().map(|j| j["id"].as_str().unwrap()).collect();
    for p in points {
        assert!(ids.contains(p["job_id"].as_str().unwrap()));
    }
    for r in &retries {
        assert!(ids.contains(r));
        assert_eq!(job(&c, &s, r).await["attempts"], 1);
    }
    assert_eq!(points[0]["job_id"], first.as_str());
    for (k, p) in points.iter().enumerate() {
        let j = job(&c, &s, p["job_id"].as_str().unwrap()).await;
        let own = p["start"] != "guess";
        let expected = if k == 0 && own { 2 } else { 1 };
        assert_eq!(j["attempts"], expected, "{j}");
    }
    // The stream tells it once: three point events, then finished and done.
    let evs = study_events(&s, &id, None).await;
    assert_eq!(evs.iter().filter(|e| e.event == "point").count(), 3);
    assert_strictly_increasing(&common::ids(&evs));
}

/// A chained point's retry from the guess (it did not converge warm) that is
/// running when the server dies re-runs once after the restart, and the
/// point is reported once.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_killed_retry_of_a_chained_point_runs_again_once() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("retry.db");
    let c = client();
    let s = Server::start(&db, 1);
    // Point 0 converges; point 1 (gamma tolerance 1e-300) cannot, so its
    // warm attempt is retried from the guess, and the crash hits the retry.
    let mut base: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_baseline.json"
    )))
    .unwrap();
    base["solver"] = json!({"max_iterations": 60, "step_s": 0.1,
                            "stall_cost_kg": 1e-300, "stall_iterations": 1000000});
    let body = json!({
        "name": "retried",
        "base_case": base,
        "sweep": {"kind": "grid", "warm_start": "chain", "parameters": [
            {"path": "solver.gamma_tolerance", "values": [1e-6, 1e-300]}
        ]}
    });
    let id = create(&c, &s, &body).await;
    let retry = poll(T, "point 1's retry", || async {
        study(&c, &s, &id).await["points"][1]["retry_job_id"]
            .as_str()
            .map(str::to_string)
    })
    .await;
    wait_iterations(&c, &s, &retry, 3, T).await;
    s.kill();

    let s = Server::start(&db, 1);
    let v = wait_study(&c, &s, &id).await;
    let points = v["points"].as_array().unwrap();
    assert_eq!(points[1]["retry_job_id"], retry.as_str(), "{v}");
    assert!(matches!(
        points[1]["start"].as_str(),
        Some("warm" | "guess")
    ));
    // Two points, one retry: three jobs, the retry on its second attempt.
    let jobs = study_jobs(&c, &s, &id).await;
    assert_eq!(jobs.len(), 3, "{jobs:?}");
    assert_eq!(job(&c, &s, &retry).await["attempts"], 2);
    let first_of_1 = jobs
        .iter()
        .find(|j| j["study_index"] == 1 && j["id"] != retry.as_str())
        .unwrap();
    assert_eq!(
        job(&c, &s, first_of_1["id"].as_str().unwrap()).await["attempts"],
        1
    );
    let evs = study_events(&s, &id, None).await;
    assert_eq!(evs.iter().filter(|e| e.event == "point").count(), 2);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_threshold_search_continues_from_its_stored_points_after_a_crash() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("threshold.db");
    let c = client();
    let mut base: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_baseline.json"
    )))
    .unwrap();
    base["solver"] = json!({"max_iterations": 40, "step_s": 0.1});
    base["wind"] = json!({"profile": "most_extreme", "scale": 0.0, "direction": "tail"});
    let body = json!({
        "name": "tail wind threshold",
        "base_case": base,
        "sweep": {"kind": "threshold", "path": "wind.scale",
                  "start": 0.0, "step": 0.05, "min_step": 0.025, "max": 0.5}
    });
    let s = Server::start(&db, 1);
    let id = create(&c, &s, &body).await;
    // Let two attempts finish, then crash.
    let before = poll(T, "two recorded points", || async {
        let v = study(&c, &s, &id).await;
        let done: Vec<Value> = v["points"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|p| is_terminal(p["status"].as_str().unwrap()))
            .cloned()
            .collect();
        (done.len() >= 2).then_some(done)
    })
    .await;
    s.kill();

    let s = Server::start(&db, 1);
    let v = wait_study(&c, &s, &id).await;
    let points = v["points"].as_array().unwrap();
    // The stored attempts are kept as they were; the search went on after them.
    for (k, p) in before.iter().enumerate() {
        assert_eq!(points[k]["job_id"], p["job_id"], "point {k} replaced");
        assert_eq!(points[k]["values"], p["values"]);
        assert_eq!(points[k]["status"], p["status"]);
    }
    assert!(points.len() > before.len());
    // Every point ran once, to a final status, one job each.
    let jobs = study_jobs(&c, &s, &id).await;
    assert_eq!(jobs.len(), points.len());
    for p in points {
        assert!(is_terminal(p["status"].as_str().unwrap()), "{p}");
        let j = job(&c, &s, p["job_id"].as_str().unwrap()).await;
        assert!(j["attempts"].as_u64().unwrap() <= 2, "{j}");
    }
    // Each warm attempt starts from the last success before it.
    for (k, p) in points.iter().enumerate().skip(1) {
        if p["start"] == "warm" {
            let j = job(&c, &s, p["job_id"].as_str().unwrap()).await;
            let from = &j["case"]["warm_start"]["job_id"];
            let last_ok = points[..k]
                .iter()
                .rev()
                .find(|q| matches!(q["status"].as_str(), Some("converged" | "stalled")))
                .unwrap();
            assert_eq!(from, &last_ok["job_id"], "point {k}");
        }
    }
    let t = &v["threshold"];
    assert!(t["largest_succeeded"].as_f64().is_some(), "{t}");
    assert!(t["first_failed"]["value"].as_f64().is_some(), "{t}");
}
