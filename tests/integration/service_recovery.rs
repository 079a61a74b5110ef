//! Durability: a crash (SIGKILL) or a shutdown (SIGTERM) while a job runs
//! loses neither the job nor its committed history.

use crate::common;

use std::time::Duration;

use common::*;
use futures::StreamExt;
use serde_json::Value;

const T: Duration = Duration::from_secs(180);

fn iteration_numbers(v: &Value) -> Vec<u64> {
    v["iterations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["iteration"].as_u64().unwrap())
        .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn killed_server_requeues_the_running_job_which_completes_with_its_history() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("jobs.db");
    let c = client();

    let s = Server::start(&db, 1);
    let id = submit(&c, &s, &long_case("survivor", 300)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let before = wait_iterations(&c, &s, &id, 3, T).await;
    let j = job(&c, &s, &id).await;
    assert_eq!(
        j["status"], "running",
        "the job must still run when the server dies: {j}"
    );
    s.kill();

    let s = Server::start(&db, 1);
    assert!(
        s.log_text().contains("requeued=1"),
        "log:\n{}",
        s.log_text()
    );
    let j = wait_finished(&c, &s, &id, T).await;
    assert_ne!(j["status"], "failed", "{j}");
    assert_eq!(j["attempts"], 2);

    let (_, after) = get_json(&c, &s.url(&format!("/v1/jobs/{id}/iterations?limit=10000"))).await;
    let nums = iteration_numbers(&after);
    // Every iteration committed before the crash is still there, unchanged.
    let all = after["iterations"].as_array().unwrap();
    for e in &before {
        let n = e["iteration"].as_u64().unwrap();
        let kept = all.iter().find(|x| x["iteration"].as_u64() == Some(n));
        assert_eq!(kept, Some(e), "iteration {n} lost or changed");
    }
    // The re-run appended after them: strictly increasing, more than before.
    assert!(nums.windows(2).all(|w| w[0] < w[1]), "{nums:?}");
    assert!(nums.len() > before.len());

    // The transitions tell the story; SSE replay from 0 shows them in order.
    let mut replay = events(&s, &id, Some(0)).await;
    let evs = collect_until_done(&mut replay, Duration::from_secs(10)).await;
    assert_strictly_increasing(&ids(&evs));
    let statuses = statuses(&evs);
    assert_eq!(
        &statuses[..3],
        ["running", "queued", "running"],
        "{statuses:?}"
    );
    assert_eq!(statuses.last().unwrap(), j["status"].as_str().unwrap());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_ends_streams_and_leaves_the_job_for_the_next_start() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("jobs.db");
    let c = client();

    let s = Server::start(&db, 1);
    let id = submit(&c, &s, &very_long_case("interrupted")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let waiting = submit(&c, &s, &case("still queued", 3)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let mut stream = events(&s, &id, None).await;
    wait_iterations(&c, &s, &id, 1, T).await;

    let code = tokio::task::spawn_blocking(move || s.terminate(Duration::from_secs(20)))
        .await
        .unwrap();
    assert_eq!(code, Some(0), "graceful exit within the timeout");
    // The open SSE stream ended rather than holding the shutdown up.
    let ended = tokio::time::timeout(Duration::from_secs(5), async {
        while stream.next().await.is_some() {}
    })
    .await;
    assert!(ended.is_ok(), "SSE stream still open after shutdown");

    let s = Server::start(&db, 1);
    assert!(
        s.log_text().contains("requeued=1"),
        "log:\n{}",
        s.log_text()
    );
    // It runs again, then finishes when cancelled; the queued job is not lost either.
    poll(T, "re-run", || async {
        let j = job(&c, &s, &id).await;
        (j["attempts"] == 2 && j["status"] == "running").then_some(())
    })
    .await;
    assert_eq!(job(&c, &s, &waiting).await["status"], "queued");
    cancel_through(&c, &s, &id).await;
    assert_eq!(wait_finished(&c, &s, &id, T).await["status"], "cancelled");
    let w = wait_finished(&c, &s, &waiting, T).await;
    assert_ne!(w["status"], "cancelled");
}
