//! Many-node drain benchmark (docs/scale.md) — not a timed test.
//!
//! On the PostgreSQL cluster of `EDLOPT_TEST_POSTGRES_URL`, drains J jobs
//! of a short CPU-bound case (a) with one worker in total (one `serve` node)
//! and (b) with two workers in total spread over two nodes (a `serve` with
//! one worker and an `edlopt worker` with one). Reports the drain rate, the
//! speed-up, and the overhead per job, as medians over all jobs: claim to
//! start (a job's `running` transition, stamped as its claim begins, to its
//! node's "solve started" log line: claiming and loading the job); on a
//! worker with a backlog, the time from one job's final transition to its
//! next job's `running` transition (storing the result, then claiming);
//! and, with idle workers, the time from a submission's `queued`
//! transition to its `running` one (the wake-up).
//!
//! ```text
//! eval "$(.ci/postgres.sh start)"
//! cargo bench --profile dev --bench nodes_drain
//! EDLOPT_BENCH_JOBS=40 EDLOPT_BENCH_ITERATIONS=4 cargo bench --profile dev --bench nodes_drain
//! ```

#[path = "../tests/integration/common/mod.rs"]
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

fn worker(db: &Db, name: &str, log: &std::path::Path) -> Worker {
    let d = db.with_param(&format!("application_name={name}"));
    let mut child = Command::new(BIN)
        .args(["worker", "--workers", "1", "--node-id", name])
        .env("EDLOPT_DATABASE", &d)
        .env("RUST_LOG", "info")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::from(std::fs::File::create(log).unwrap()))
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
/// `serve`).
async fn drain(nodes: usize, jobs: usize, iterations: u32) -> Drain {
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
    let logs: Vec<std::path::PathBuf> = (1..nodes)
        .map(|k| dir.path().join(format!("node-{k}.log")))
        .collect();
    let _others: Vec<Worker> = logs
        .iter()
        .enumerate()
        .map(|(k, log)| worker(&db, &format!("node-{}", k + 1), log))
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
    // Claim to solve start: each job's `running` transition (stamped as
    // the claim begins) to its node's "solve started" log line (the job
    // loaded, the solver about to run).
    let mut started = std::collections::HashMap::new();
    for log in logs.iter().chain(std::iter::once(&a.log)) {
        solve_starts(log, &mut started);
    }
    let claim_to_start: Vec<f64> = running
        .iter()
        .filter_map(|(id, at, _)| started.get(id).map(|s| s - at))
        .collect();
    assert_eq!(
        claim_to_start.len(),
        jobs,
        "a solve start per job in the logs"
    );
    drop(a);
    Drain {
        jobs_per_s: rate,
        end_to_next_start_ms: median(gaps),
        claim_to_start_ms: median(claim_to_start),
    }
}

struct Drain {
    jobs_per_s: f64,
    /// A node's previous job's final transition to its next `running` one.
    end_to_next_start_ms: f64,
    /// A job's `running` transition to its solve's start.
    claim_to_start_ms: f64,
}

/// Add each "solve started" line of a node's log (`job_id` -> ms since the
/// epoch, from the line's RFC 3339 time stamp).
fn solve_starts(log: &std::path::Path, out: &mut std::collections::HashMap<String, f64>) {
    let text = std::fs::read_to_string(log).unwrap_or_default();
    for line in text.lines().filter(|l| l.contains("solve started")) {
        let Some(stamp) = line.split_whitespace().next() else {
            continue;
        };
        let Some(id) = line
            .split("job_id=")
            .nth(1)
            .and_then(|r| r.split([' ', '}', ':']).next())
        else {
            continue;
        };
        if let Some(ms) = rfc3339_ms(stamp) {
            out.insert(id.to_string(), ms);
        }
    }
}

/// `YYYY-MM-DDTHH:MM:SS.ffffffZ` (UTC) to ms since the epoch.
fn rfc3339_ms(s: &str) -> Option<f64> {
    let (date, time) = s.trim_end_matches('Z').split_once('T')?;
    let d: Vec<i64> = date
        .split('-')
        .map(|x| x.parse().ok())
        .collect::<Option<_>>()?;
    let (hms, frac) = time.split_once('.').unwrap_or((time, "0"));
    let t: Vec<i64> = hms
        .split(':')
        .map(|x| x.parse().ok())
        .collect::<Option<_>>()?;
    let (y, m, day) = (d[0], d[1], d[2]);
    // Days from the civil date (Howard Hinnant's algorithm).
    let y2 = if m <= 2 { y - 1 } else { y };
    let era = y2.div_euclid(400);
    let yoe = y2 - era * 400;
    let mp = (m + 9) % 12;
    let doy = (153 * mp + 2) / 5 + day - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    let days = era * 146097 + doe - 719468;
    let secs = days * 86400 + t[0] * 3600 + t[1] * 60 + t[2];
    let frac: f64 = format!("0.{frac}").parse().ok()?;
    Some((secs as f64 + frac) * 1000.0)
}

/// Median submission-to-running time with an idle worker, in ms.
async fn wake_latency(samples: usize) -> f64 {
    let dir = tempfile::tempdir().unwrap();
    let db = Backend::Postgres.db(dir.path(), "bench").await;
    let c = client();
    let a = Server::start_with(&db, 1, &[]);
    let _w = worker(&db, "idle-worker", &dir.path().join("idle-worker.log"));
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
    let one = rt.block_on(drain(1, jobs, iterations));
    let two = rt.block_on(drain(2, jobs, iterations));
    let wake = rt.block_on(wake_latency(20));
    println!("nodes_drain: {jobs} jobs of long_case with {iterations} iterations");
    println!("  medians: claim -> solve start; previous job's end -> next job's claim");
    for (label, d) in [
        ("1 worker  (1 node): ", &one),
        ("2 workers (2 nodes):", &two),
    ] {
        println!(
            "  {label} {:>7.3} jobs/s, claim -> start {:>6.1} ms, end -> next {:>6.1} ms",
            d.jobs_per_s, d.claim_to_start_ms, d.end_to_next_start_ms
        );
    }
    println!(
        "  speed-up 2 vs 1:      {:>7.2}x",
        two.jobs_per_s / one.jobs_per_s
    );
    println!("  idle worker, queued -> running median: {wake:.1} ms (20 jobs)");
    println!("  ({:.0} s)", t0.elapsed().as_secs_f64());
}
