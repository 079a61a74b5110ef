//! Many-node drain benchmark (issue 15, docs/scale.md) — not a timed test.
//!
//! On the PostgreSQL cluster of `EDLOPT_TEST_POSTGRES_URL`, drains J jobs
//! of a short CPU-bound case (a) with one worker in total (one `serve` node)
//! and (b) with two workers in total spread over two nodes (a `serve` with
//! one worker and an `edlopt worker` with one). Reports the drain rate, the
//! speed-up, and the claim-to-start overhead per job: on a worker with a
//! backlog, the time from one job's final transition to its next job's
//! `running` transition (storing the end, claiming, loading), as the
//! median over all jobs; and, with idle workers, the median time from a
//! submission's `queued` transition to its `running` one (the wake-up).
//!
//! ```text
//! eval "$(.ci/postgres.sh start)"
//! cargo bench --profile dev --bench nodes_drain
//! EDLOPT_BENCH_JOBS=40 EDLOPT_BENCH_ITERATIONS=4 cargo bench --profile dev --bench nodes_drain
//! ```

#[path = "../tests/common/mod.rs"]
mod common;

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::*;

fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

struct Worker(Child);

impl Drop for Worker {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn worker(db: &Db, name: &str) -> Worker {
    let d = db.with_param(&format!("application_name={name}"));
    let mut child = Command::new(BIN)
        .args(["worker", "--workers", "1", "--node-id", name])
        .env("EDLOPT_DATABASE", &d)
        .env("RUST_LOG", "warn")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawning edlopt worker");
    let stdout = child.stdout.take().unwrap();
    let mut line = String::new();
    BufReader::new(stdout).read_line(&mut line).unwrap();
    assert!(line.starts_with("edlopt worker running"), "{line}");
    Worker(child)
}

/// Milliseconds since the epoch of each job's transitions to `status`.
async fn times(db: &Db, status: &str) -> Vec<(String, f64, String)> {
    db.rows(&format!(
        "SELECT t.job_id, (extract(epoch from t.at::timestamptz) * 1000)::text, j.id
           FROM transitions t JOIN jobs j ON j.id = t.job_id
          WHERE t.status {status} ORDER BY t.at"
    ))
    .await
    .into_iter()
    .map(|r| (r[0].clone(), r[1].parse().unwrap(), r[2].clone()))
    .collect()
}

/// Drain `jobs` jobs with `nodes` nodes of one worker each (the first a
/// `serve`); returns (jobs per second, median claim-to-start gap in ms).
async fn drain(nodes: usize, jobs: usize, iterations: u32) -> (f64, f64) {
    let dir = tempfile::tempdir().unwrap();
    let db = Backend::Postgres.db(dir.path(), "bench").await;
    let c = client();
    let a = Server::start_with(
        db.with_param("application_name=node-0"),
        1,
        &["--node-id", "node-0"],
    );
    // Submit everything first, then start the extra nodes, so every worker
    // starts with a backlog.
    let mut ids = Vec::new();
    for k in 0..jobs {
        let r = c
            .post(a.url("/v1/jobs"))
            .json(&long_case(&format!("bench{k}"), iterations))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 201);
        ids.push(
            r.json::<serde_json::Value>().await.unwrap()["id"]
                .as_str()
                .unwrap()
                .to_string(),
        );
    }
    let _others: Vec<Worker> = (1..nodes)
        .map(|k| worker(&db, &format!("node-{k}")))
        .collect();
    for id in &ids {
        wait_finished(&c, &a, id, Duration::from_secs(1800)).await;
    }
    let running = times(&db, "= 'running'").await;
    let ended = times(&db, "NOT IN ('queued', 'running')").await;
    let first = running.first().map_or(0.0, |r| r.1);
    let last = ended.last().map_or(0.0, |r| r.1);
    let rate = jobs as f64 / ((last - first) / 1e3);
    let mut gaps = Vec::new();
    let ends: std::collections::HashMap<&str, f64> =
        ended.iter().map(|e| (e.0.as_str(), e.1)).collect();
    // With one worker per node and a backlog, a node's jobs run back to
    // back: a start follows the latest end before it (exact with one node;
    // with two, the other node's end may be the later one: a lower bound).
    let mut starts: Vec<f64> = running.iter().map(|r| r.1).collect();
    starts.sort_by(|x, y| x.total_cmp(y));
    let mut end_list: Vec<f64> = ends.values().copied().collect();
    end_list.sort_by(|x, y| x.total_cmp(y));
    for s in starts.iter().skip(nodes) {
        if let Some(e) = end_list.iter().rev().find(|&&e| e <= *s) {
            gaps.push(s - e);
        }
    }
    drop(a);
    (rate, median(gaps))
}

/// Median submission-to-running time with an idle worker, in ms.
async fn wake_latency(samples: usize) -> f64 {
    let dir = tempfile::tempdir().unwrap();
    let db = Backend::Postgres.db(dir.path(), "bench").await;
    let c = client();
    let a = Server::start_with(&db, 1, &[]);
    let _w = worker(&db, "idle-worker");
    let mut lat = Vec::new();
    for k in 0..samples {
        let r = c
            .post(a.url("/v1/jobs"))
            .json(&case(&format!("wake{k}"), 1))
            .send()
            .await
            .unwrap();
        let id = r.json::<serde_json::Value>().await.unwrap()["id"]
            .as_str()
            .unwrap()
            .to_string();
        wait_finished(&c, &a, &id, Duration::from_secs(60)).await;
        let t = db
            .rows(&format!(
                "SELECT (extract(epoch from at::timestamptz) * 1000)::text, status
                   FROM transitions WHERE job_id = '{id}' ORDER BY event_id"
            ))
            .await;
        let q: f64 = t[0][1]
            .eq("queued")
            .then(|| t[0][0].parse().unwrap())
            .unwrap();
        let run: f64 = t[1][0].parse().unwrap();
        lat.push(run - q);
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    median(lat)
}

fn main() {
    if std::env::var_os(backend::PG_URL_ENV).is_none() {
        eprintln!(
            "nodes_drain: set {} (eval \"$(.ci/postgres.sh start)\")",
            backend::PG_URL_ENV
        );
        return;
    }
    let jobs = env_usize("EDLOPT_BENCH_JOBS", 24);
    let iterations = env_usize("EDLOPT_BENCH_ITERATIONS", 4) as u32;
    let rt = tokio::runtime::Runtime::new().unwrap();
    let t0 = Instant::now();
    let (r1, gap1) = rt.block_on(drain(1, jobs, iterations));
    let (r2, gap2) = rt.block_on(drain(2, jobs, iterations));
    let wake = rt.block_on(wake_latency(20));
    println!("nodes_drain: {jobs} jobs of long_case with {iterations} iterations");
    println!("  1 worker  (1 node):   {r1:>7.3} jobs/s, claim-to-start median {gap1:>6.1} ms");
    println!("  2 workers (2 nodes):  {r2:>7.3} jobs/s, claim-to-start median {gap2:>6.1} ms");
    println!("  speed-up 2 vs 1:      {:>7.2}x", r2 / r1);
    println!("  idle worker, queued -> running median: {wake:.1} ms (20 jobs)");
    println!("  ({:.0} s)", t0.elapsed().as_secs_f64());
}
