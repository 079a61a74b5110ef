//! Service load benchmark — not a timed test.
//!
//! Starts the real `edlopt serve` on a loopback port with a temporary
//! database and N workers, submits J jobs of a short case, and while the
//! workers drain the queue keeps probing the API; then stops the server and
//! measures the database. Reports jobs per second, p50/p99 API latency while
//! the workers are busy, and database bytes per 1000 stored iterations.
//!
//! ```text
//! cargo bench --profile dev --bench service_load
//! EDLOPT_BENCH_JOBS=200 EDLOPT_BENCH_WORKERS=2 EDLOPT_BENCH_ITERATIONS=10 cargo bench --profile dev --bench service_load
//! ```
//! (`--profile dev` reuses the test build: opt-level 2, as the tests.)

#[path = "../tests/integration/common/mod.rs"]
mod common;

use std::time::{Duration, Instant};

use common::*;
use serde_json::Value;

fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let k = ((p / 100.0) * (sorted.len() - 1) as f64).round() as usize;
    sorted[k.min(sorted.len() - 1)]
}

fn report(label: &str, mut ms: Vec<f64>) {
    ms.sort_by(|a, b| a.total_cmp(b));
    println!(
        "  {label:<34} n={:>5}  p50={:>7.2} ms  p99={:>7.2} ms  max={:>7.2} ms",
        ms.len(),
        percentile(&ms, 50.0),
        percentile(&ms, 99.0),
        ms.last().copied().unwrap_or(f64::NAN)
    );
}

async fn timed(req: reqwest::RequestBuilder) -> (f64, u16, Value) {
    let t = Instant::now();
    let r = req.send().await.expect("request");
    let st = r.status().as_u16();
    let body: Value = r.json().await.unwrap_or(Value::Null);
    (t.elapsed().as_secs_f64() * 1e3, st, body)
}

fn main() {
    // `cargo bench` passes `--bench`; nothing else is accepted.
    let jobs = env_usize("EDLOPT_BENCH_JOBS", 200);
    let workers = env_usize("EDLOPT_BENCH_WORKERS", 2);
    let iterations = env_usize("EDLOPT_BENCH_ITERATIONS", 10) as u32;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .expect("runtime");
    match std::env::var("EDLOPT_BENCH_SCENARIO").as_deref() {
        Ok("soak") => rt.block_on(soak::run(
            workers,
            env_usize("EDLOPT_BENCH_SSE_CLIENTS", 100),
            env_usize("EDLOPT_BENCH_SUBMITTERS", 20),
            Duration::from_secs(env_usize("EDLOPT_BENCH_SECS", 60) as u64),
        )),
        _ => rt.block_on(run(jobs, workers, iterations)),
    }
}

/// Issue 12's bounded load test: SSE clients following jobs, submitters,
/// and a prober of `GET /v1/jobs/{id}` (large results included), for a fixed
/// time; errors counted, latency percentiles and the server's memory reported.
mod soak {
    use std::sync::Arc;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::time::{Duration, Instant};

    use futures::StreamExt;
    use serde_json::{Value, json};
    use tokio::sync::Mutex;

    use super::common::*;
    use super::{percentile, report, timed};

    #[derive(Default)]
    struct Counts {
        submitted: AtomicUsize,
        throttled: AtomicUsize,
        errors: AtomicUsize,
        streams: AtomicUsize,
        streams_done: AtomicUsize,
        events: AtomicUsize,
    }

    fn rss_kib(pid: u32, key: &str) -> u64 {
        std::fs::read_to_string(format!("/proc/{pid}/status"))
            .ok()
            .and_then(|s| {
                s.lines()
                    .find(|l| l.starts_with(key))
                    .and_then(|l| l.split_whitespace().nth(1))
                    .and_then(|v| v.parse().ok())
            })
            .unwrap_or(0)
    }

    pub async fn run(workers: usize, sse_clients: usize, submitters: usize, secs: Duration) {
        let dir = tempfile::tempdir().expect("tempdir");
        let s = Arc::new(Server::start(&dir.path().join("soak.db"), workers));
        let pid = s.child.id();
        let c = client();
        println!(
            "edlopt soak: {sse_clients} SSE clients, {submitters} submitters (1 submit/s each), \
             1 prober of GET /v1/jobs/{{id}} every 10 ms, {workers} workers, {} s, {}",
            secs.as_secs(),
            s.base
        );
        // Two large results first (the finest step allowed), so the prober
        // also reads jobs whose result is megabytes.
        let mut big = long_case("big", 1);
        big["solver"]["step_s"] = json!(0.005);
        let mut big_ids = Vec::new();
        for _ in 0..2 {
            let (_, st, v) = timed(c.post(s.url("/v1/jobs")).json(&big)).await;
            assert_eq!(st, 201, "{v}");
            big_ids.push(v["id"].as_str().unwrap_or_default().to_string());
        }
        for id in &big_ids {
            wait_finished(&c, &s, id, Duration::from_secs(600)).await;
        }
        let (_, _, r) = timed(c.get(s.url(&format!("/v1/jobs/{}/result", big_ids[0])))).await;
        let points = r["trajectory"]["t_s"].as_array().map_or(0, Vec::len);
        let result_bytes = r.to_string().len();
        println!("  large results: {points} grid points, {result_bytes} B of JSON each");

        let ids: Arc<Mutex<Vec<String>>> = Arc::new(Mutex::new(big_ids.clone()));
        let counts = Arc::new(Counts::default());
        let t0 = Instant::now();
        let deadline = t0 + secs;
        let rss_start = rss_kib(pid, "VmRSS:");
        let mut tasks = Vec::new();

        for k in 0..submitters {
            let (c, s, ids, counts) = (c.clone(), s.clone(), ids.clone(), counts.clone());
            tasks.push(tokio::spawn(async move {
                let body = case(&format!("soak {k}"), 2);
                while Instant::now() < deadline {
                    match c.post(s.url("/v1/jobs")).json(&body).send().await {
                        Ok(r) => {
                            let st = r.status().as_u16();
                            let v: Value = r.json().await.unwrap_or(Value::Null);
                            match st {
                                201 => {
                                    counts.submitted.fetch_add(1, Ordering::Relaxed);
                                    ids.lock()
                                        .await
                                        .push(v["id"].as_str().unwrap_or_default().into());
                                }
                                429 => {
                                    counts.throttled.fetch_add(1, Ordering::Relaxed);
                                }
                                _ => {
                                    counts.errors.fetch_add(1, Ordering::Relaxed);
                                    eprintln!("submit: {st} {v}");
                                }
                            }
                        }
                        Err(e) => {
                            counts.errors.fetch_add(1, Ordering::Relaxed);
                            eprintln!("submit: {e}");
                        }
                    }
                    tokio::time::sleep(Duration::from_secs(1)).await;
                }
            }));
        }
        for k in 0..sse_clients {
            let (s, ids, counts) = (s.clone(), ids.clone(), counts.clone());
            tasks.push(tokio::spawn(async move {
                let sc = stream_client();
                let mut n = k;
                while Instant::now() < deadline {
                    let id = {
                        let ids = ids.lock().await;
                        // Mostly recent jobs (live streams), some finished ones (replays).
                        let len = ids.len();
                        ids[len - 1 - (n % len.min(50))].clone()
                    };
                    n += 7;
                    let r = sc.get(s.url(&format!("/v1/jobs/{id}/events"))).send().await;
                    let Ok(r) = r.map_err(|e| {
                        counts.errors.fetch_add(1, Ordering::Relaxed);
                        eprintln!("sse connect: {e}");
                    }) else {
                        continue;
                    };
                    if r.status().as_u16() != 200 {
                        counts.errors.fetch_add(1, Ordering::Relaxed);
                        eprintln!("sse: {}", r.status());
                        continue;
                    }
                    counts.streams.fetch_add(1, Ordering::Relaxed);
                    let mut es = eventsource_stream::Eventsource::eventsource(r.bytes_stream());
                    let left = deadline.saturating_duration_since(Instant::now());
                    let got_done = tokio::time::timeout(left, async {
                        while let Some(ev) = es.next().await {
                            match ev {
                                Ok(ev) => {
                                    counts.events.fetch_add(1, Ordering::Relaxed);
                                    if ev.event == "done" {
                                        return true;
                                    }
                                }
                                Err(e) => {
                                    counts.errors.fetch_add(1, Ordering::Relaxed);
                                    eprintln!("sse read: {e}");
                                    return false;
                                }
                            }
                        }
                        false
                    })
                    .await;
                    if let Ok(true) = got_done {
                        counts.streams_done.fetch_add(1, Ordering::Relaxed);
                    }
                }
            }));
        }
        // The prober: every other read is one of the large jobs.
        let prober = {
            let (c, s, ids, counts, big_ids) = (
                c.clone(),
                s.clone(),
                ids.clone(),
                counts.clone(),
                big_ids.clone(),
            );
            tokio::spawn(async move {
                let mut ms = Vec::new();
                let mut k = 0usize;
                while Instant::now() < deadline {
                    let id = if k.is_multiple_of(2) {
                        big_ids[k / 2 % big_ids.len()].clone()
                    } else {
                        let ids = ids.lock().await;
                        ids[k % ids.len()].clone()
                    };
                    k += 1;
                    let (t, st, _) = timed(c.get(s.url(&format!("/v1/jobs/{id}")))).await;
                    if st != 200 {
                        counts.errors.fetch_add(1, Ordering::Relaxed);
                    }
                    ms.push(t);
                    tokio::time::sleep(Duration::from_millis(10)).await;
                }
                ms
            })
        };
        let sampler = tokio::spawn(async move {
            let mut peak = 0u64;
            let mut samples = Vec::new();
            while Instant::now() < deadline {
                let r = rss_kib(pid, "VmRSS:");
                peak = peak.max(r);
                samples.push(r);
                tokio::time::sleep(Duration::from_secs(1)).await;
            }
            (peak, samples)
        });
        for t in tasks {
            let _ = t.await;
        }
        let detail_ms = prober.await.unwrap_or_default();
        let (peak, samples) = sampler.await.unwrap_or_default();
        let hwm = rss_kib(pid, "VmHWM:");
        let elapsed = t0.elapsed().as_secs_f64();
        let (_, _, q) = timed(c.get(s.url("/v1/jobs?status=queued&limit=1"))).await;
        println!();
        println!("after {elapsed:.1} s");
        println!(
            "  errors {} (5xx, unexpected status, transport); submits accepted {}, refused 429 {}",
            counts.errors.load(Ordering::Relaxed),
            counts.submitted.load(Ordering::Relaxed),
            counts.throttled.load(Ordering::Relaxed)
        );
        println!(
            "  SSE streams opened {}, ended with done {}, events received {}; jobs still queued {}",
            counts.streams.load(Ordering::Relaxed),
            counts.streams_done.load(Ordering::Relaxed),
            counts.events.load(Ordering::Relaxed),
            q["total"]
        );
        let mut sorted = detail_ms.clone();
        sorted.sort_by(|a, b| a.total_cmp(b));
        report("GET /v1/jobs/{id} (half large)", detail_ms);
        println!(
            "  p99 GET /v1/jobs/{{id}}: {:.2} ms",
            percentile(&sorted, 99.0)
        );
        let last = samples.last().copied().unwrap_or(0);
        let mid = samples.get(samples.len() / 2).copied().unwrap_or(0);
        println!(
            "  server RSS: start {} MiB, middle {} MiB, end {} MiB, peak sampled {} MiB, VmHWM {} MiB",
            rss_start / 1024,
            mid / 1024,
            last / 1024,
            peak / 1024,
            hwm / 1024
        );
    }
}

async fn run(jobs: usize, workers: usize, iterations: u32) {
    let dir = tempfile::tempdir().expect("tempdir");
    let db = dir.path().join("bench.db");
    let s = Server::start(&db, workers);
    let c = client();
    println!(
        "edlopt service load: {jobs} jobs of the glide baseline with max_iterations={iterations}, {workers} workers, {}",
        s.base
    );
    let body = case("bench", iterations);

    // Submit everything (the workers start on the first job at once).
    let t0 = Instant::now();
    let mut submit_ms = Vec::with_capacity(jobs);
    let mut ids = Vec::with_capacity(jobs);
    for _ in 0..jobs {
        let (ms, st, v) = timed(c.post(s.url("/v1/jobs")).json(&body)).await;
        assert_eq!(st, 201, "{v}");
        submit_ms.push(ms);
        ids.push(v["id"].as_str().unwrap_or_default().to_string());
    }
    let submitted_s = t0.elapsed().as_secs_f64();

    // Probe while the workers drain the queue (bounded in time).
    let mut list_ms = Vec::new();
    let mut detail_ms = Vec::new();
    let mut iter_ms = Vec::new();
    let mut health_ms = Vec::new();
    let deadline = Instant::now() + Duration::from_secs(1800);
    let mut k = 0usize;
    let drained_s = loop {
        let (ms, _, queued) = timed(c.get(s.url("/v1/jobs?status=queued&limit=50"))).await;
        list_ms.push(ms);
        let (ms, _, running) = timed(c.get(s.url("/v1/jobs?status=running&limit=50"))).await;
        list_ms.push(ms);
        if queued["total"] == 0 && running["total"] == 0 {
            break t0.elapsed().as_secs_f64();
        }
        let id = &ids[k % ids.len()];
        k += 1;
        let (ms, _, _) = timed(c.get(s.url(&format!("/v1/jobs/{id}")))).await;
        detail_ms.push(ms);
        let (ms, _, _) = timed(c.get(s.url(&format!("/v1/jobs/{id}/iterations")))).await;
        iter_ms.push(ms);
        let (ms, _, _) = timed(c.get(s.url("/healthz"))).await;
        health_ms.push(ms);
        assert!(Instant::now() < deadline, "queue not drained in time");
        tokio::time::sleep(Duration::from_millis(10)).await;
    };

    let (_, _, all) = timed(c.get(s.url("/v1/jobs?limit=500"))).await;
    let mut by_status = std::collections::BTreeMap::new();
    for j in all["jobs"].as_array().into_iter().flatten() {
        *by_status
            .entry(j["status"].as_str().unwrap_or("?").to_string())
            .or_insert(0) += 1;
    }

    // Stop cleanly (checkpoints the WAL into the main file), then measure.
    let code = tokio::task::spawn_blocking(move || s.terminate(Duration::from_secs(30)))
        .await
        .expect("join");
    assert_eq!(code, Some(0), "server did not stop cleanly");
    let file_bytes = std::fs::metadata(&db).map(|m| m.len()).unwrap_or(0);
    let pool = sqlx::sqlite::SqlitePoolOptions::new()
        .max_connections(1)
        .connect_with(
            sqlx::sqlite::SqliteConnectOptions::new()
                .filename(&db)
                .create_if_missing(false),
        )
        .await
        .expect("open db");
    let stored: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM iterations")
        .fetch_one(&pool)
        .await
        .expect("count");
    let table_bytes = |name: &'static str| {
        let pool = pool.clone();
        async move {
            sqlx::query_scalar::<_, i64>(
                "SELECT COALESCE(SUM(pgsize), 0) FROM dbstat WHERE name = ?",
            )
            .bind(name)
            .fetch_one(&pool)
            .await
            .unwrap_or(0)
        }
    };
    let iter_bytes = table_bytes("iterations").await;
    let result_bytes = table_bytes("results").await;
    let jobs_bytes = table_bytes("jobs").await;
    pool.close().await;

    println!();
    println!("throughput");
    println!(
        "  submitted {jobs} jobs in {submitted_s:.2} s ({:.0} submits/s)",
        jobs as f64 / submitted_s
    );
    println!(
        "  drained in {drained_s:.2} s from the first submit: {:.2} jobs/s ({workers} workers); final statuses {by_status:?}",
        jobs as f64 / drained_s
    );
    println!("API latency while the workers were busy");
    report("POST /v1/jobs", submit_ms);
    report("GET /v1/jobs?status=..&limit=50", list_ms);
    report("GET /v1/jobs/{id}", detail_ms);
    report("GET /v1/jobs/{id}/iterations", iter_ms);
    report("GET /healthz", health_ms);
    let per_k = |b: i64| {
        if stored > 0 {
            b as f64 * 1000.0 / stored as f64
        } else {
            f64::NAN
        }
    };
    println!("database ({stored} stored iterations)");
    println!(
        "  whole file {file_bytes} B = {:.0} B per 1000 iterations (jobs + results with trajectories included)",
        per_k(file_bytes as i64)
    );
    println!(
        "  iterations table {iter_bytes} B = {:.0} B per 1000 iterations ({:.0} B/row)",
        per_k(iter_bytes),
        per_k(iter_bytes) / 1000.0
    );
    println!("  results table {result_bytes} B, jobs table {jobs_bytes} B");
}
