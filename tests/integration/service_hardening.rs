//! Issue 12 (hardening) against the real binary: limits at the edge, the
//! bounded queue, the per-job wall-clock limit, idempotent submission, one
//! server per database file, HTTP hygiene (415, trailing data, Host, nosniff,
//! header-read timeout, log escaping), non-finite results that still read.
//! The disk-full test is in `service_storage.rs`.

use crate::common;

use std::io::{Read, Write};
use std::net::TcpStream;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(120);

/// A job that runs for many seconds: [`very_long_case`] at the finest step allowed.
fn endless_case(name: &str) -> Value {
    let mut v = very_long_case(name);
    v["solver"]["step_s"] = json!(0.005);
    v
}

async fn post(
    c: &reqwest::Client,
    s: &Server,
    ct: Option<&str>,
    body: Vec<u8>,
) -> reqwest::Response {
    let mut req = c.post(s.url("/v1/jobs")).body(body);
    if let Some(ct) = ct {
        req = req.header("content-type", ct);
    }
    req.send().await.unwrap()
}

async fn status_and_json(r: reqwest::Response) -> (u16, Value) {
    let st = r.status().as_u16();
    (st, r.json().await.unwrap_or(Value::Null))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn limits_and_http_hygiene_at_the_edge() {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&dir.path().join("jobs.db"), 1);
    let c = client();

    // Limits: 422 naming the field.
    for (edit, field) in [
        (
            json!({"solver": {"max_iterations": 1_000_000_000u64}}),
            "solver.max_iterations",
        ),
        (json!({"solver": {"step_s": 0.001}}), "solver.step_s"),
        (
            json!({"vehicle": {"volume_m3": 1e308}}),
            "vehicle.volume_m3",
        ),
        (json!({"wind": {"scale": 1e300}}), "wind.scale"),
    ] {
        let mut v = case("limit", 5);
        for (k, val) in edit.as_object().unwrap() {
            v[k] = val.clone();
        }
        let (st, e) =
            status_and_json(post(&c, &s, Some("application/json"), v.to_string().into()).await)
                .await;
        assert_eq!((st, e["field"].as_str()), (422, Some(field)), "{e}");
    }

    // Trailing data after the case: 422 on `(case)`.
    let mut trailing = case("trailing", 1).to_string().into_bytes();
    trailing.extend_from_slice(b" {\"x\":1}");
    let (st, e) = status_and_json(post(&c, &s, Some("application/json"), trailing).await).await;
    assert_eq!((st, e["field"].as_str()), (422, Some("(case)")), "{e}");

    // 415 unless the body is declared JSON (no cross-site form posts).
    let body = case("ct", 1).to_string().into_bytes();
    for ct in [
        Some("text/plain"),
        Some("application/x-www-form-urlencoded"),
        Some("multipart/form-data; boundary=x"),
        None,
    ] {
        let (st, e) = status_and_json(post(&c, &s, ct, body.clone()).await).await;
        assert_eq!(
            (st, e["error"].as_str()),
            (415, Some("unsupported_media_type")),
            "{ct:?}"
        );
    }
    let r = post(
        &c,
        &s,
        Some("Application/JSON; charset=utf-8"),
        body.clone(),
    )
    .await;
    assert_eq!(r.status().as_u16(), 201);

    // nosniff on every response: success, 404, 422, the spec, a figure.
    for path in ["/healthz", "/v1/jobs", "/nope", "/openapi.yaml", "/"] {
        let r = c.get(s.url(path)).send().await.unwrap();
        assert_eq!(
            r.headers()
                .get("x-content-type-options")
                .and_then(|v| v.to_str().ok()),
            Some("nosniff"),
            "{path}"
        );
    }

    // Host: a rebinding name is refused, loopback names with the port are served.
    let port = s.base.rsplit(':').next().unwrap().to_string();
    let raw = |host: &str| {
        let mut t = TcpStream::connect(s.base.trim_start_matches("http://")).unwrap();
        t.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
        write!(
            t,
            "GET /healthz HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\r\n"
        )
        .unwrap();
        let mut out = String::new();
        let _ = t.read_to_string(&mut out);
        out
    };
    for ok in [
        format!("localhost:{port}"),
        format!("127.0.0.1:{port}"),
        format!("[::1]:{port}"),
    ] {
        assert!(raw(&ok).starts_with("HTTP/1.1 200"), "{ok}");
    }
    for bad in [
        format!("evil.example:{port}"),
        "localhost:1".to_string(),
        "localhost".to_string(),
    ] {
        let resp = raw(&bad);
        assert!(resp.starts_with("HTTP/1.1 400"), "{bad}: {resp}");
        assert!(resp.contains("invalid_host"), "{resp}");
        assert!(
            resp.to_ascii_lowercase()
                .contains("x-content-type-options: nosniff")
        );
    }

    // An SSE resume from an id this server never sent: 400, not a fresh stream.
    let any = submit(&c, &s, &case("sse id", 1)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    for bad in ["-1", "x", "18446744073709551616"] {
        let r = c
            .get(s.url(&format!("/v1/jobs/{any}/events")))
            .header("last-event-id", bad)
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 400, "{bad}");
        let e: Value = r.json().await.unwrap();
        assert_eq!(e["field"], "Last-Event-ID");
    }

    // A newline in a job name does not forge a log line.
    let mut evil = case("evil\nFORGED level=ERROR job_id=none", 1);
    evil["solver"] = json!({"max_iterations": 1});
    submit(&c, &s, &evil).await;
    let log = poll(T, "the job to be logged", || async {
        let l = s.log_text();
        l.contains("FORGED").then_some(l)
    })
    .await;
    assert!(
        log.lines().all(|l| !l.starts_with("FORGED")),
        "a name started a log line:\n{log}"
    );
    assert!(log.contains(r"evil\nFORGED"), "the name is logged escaped");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn full_queue_answers_429_with_retry_after() {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start_with(&dir.path().join("jobs.db"), 1, &["--max-queued-jobs", "2"]);
    let c = client();
    let running = submit(&c, &s, &endless_case("runs")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    poll(T, "the first job to run", || async {
        (job(&c, &s, &running).await["status"] == "running").then_some(())
    })
    .await;
    let q1 = submit(&c, &s, &case("q1", 1)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    submit(&c, &s, &case("q2", 1)).await;
    let r = c
        .post(s.url("/v1/jobs"))
        .json(&case("q3", 1))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 429);
    let retry: u64 = r.headers()["retry-after"]
        .to_str()
        .unwrap()
        .parse()
        .unwrap();
    assert!((1..=60).contains(&retry), "{retry}");
    let e: Value = r.json().await.unwrap();
    assert_eq!(e["error"], "queue_full");
    // Nothing refused was stored.
    let (_, l) = get_json(&c, &s.url("/v1/jobs")).await;
    assert_eq!(l["total"], 3);
    // Room again once a queued job leaves the queue.
    cancel_through(&c, &s, &q1).await;
    submit(&c, &s, &case("q3", 1)).await;
    cancel_through(&c, &s, &running).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_job_over_its_wall_clock_limit_ends_with_its_best_iterate() {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start_with(&dir.path().join("jobs.db"), 1, &["--max-job-seconds", "1"]);
    let c = client();
    let id = submit(&c, &s, &endless_case("endless")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let t0 = Instant::now();
    let j = wait_finished(&c, &s, &id, T).await;
    let took = t0.elapsed();
    assert!(
        matches!(j["status"].as_str(), Some("stalled" | "infeasible")),
        "the status its constraints earn: {j}"
    );
    assert!(took < Duration::from_secs(60), "took {took:?}");
    let summary = &j["result_summary"];
    assert!(
        summary["stop_reason"]
            .as_str()
            .unwrap()
            .contains("wall-clock limit of 1 s"),
        "{summary}"
    );
    let (st, r) = get_json(&c, &s.url(&format!("/v1/jobs/{id}/result"))).await;
    assert_eq!(st, 200);
    assert_eq!(r["status"], j["status"]);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn idempotency_key_returns_the_same_job_across_restarts() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("jobs.db");
    let c = client();
    let s = Server::start(&db, 1);
    let body = case("idem", 1);
    let send = |s: &Server, key: &str, body: &Value| {
        c.post(s.url("/v1/jobs"))
            .header("idempotency-key", key)
            .json(body)
            .send()
    };
    let r = send(&s, "retry-me-1", &body).await.unwrap();
    assert_eq!(r.status().as_u16(), 201);
    let first: Value = r.json().await.unwrap();
    let id = first["id"].as_str().unwrap().to_string();
    let r = send(&s, "retry-me-1", &body).await.unwrap();
    assert_eq!(
        r.status().as_u16(),
        200,
        "a repeated key answers 200 with the same job"
    );
    assert_eq!(r.headers()["location"], format!("/v1/jobs/{id}").as_str());
    let again: Value = r.json().await.unwrap();
    assert_eq!(again["id"], id.as_str());
    // Same key, another case: 422 naming the header, no job created.
    let mut other = body.clone();
    other["name"] = json!("something else");
    let r = send(&s, "retry-me-1", &other).await.unwrap();
    assert_eq!(r.status().as_u16(), 422);
    let e: Value = r.json().await.unwrap();
    assert_eq!(
        (e["error"].as_str(), e["field"].as_str()),
        (Some("idempotency_key_reused"), Some("Idempotency-Key"))
    );
    assert_eq!(e["job_id"], id.as_str());
    // A bad key is refused.
    let r = send(&s, "", &body).await.unwrap();
    assert_eq!(r.status().as_u16(), 400);
    // Concurrent retries with a fresh key create one job.
    let futs: Vec<_> = (0..8).map(|_| send(&s, "burst", &body)).collect();
    let mut ids = Vec::new();
    for r in futures::future::join_all(futs).await {
        let r = r.unwrap();
        assert!(matches!(r.status().as_u16(), 200 | 201), "{}", r.status());
        ids.push(
            r.json::<Value>().await.unwrap()["id"]
                .as_str()
                .unwrap()
                .to_string(),
        );
    }
    ids.dedup();
    assert_eq!(ids.len(), 1, "one job for one key: {ids:?}");
    let (_, l) = get_json(&c, &s.url("/v1/jobs")).await;
    assert_eq!(l["total"], 2);
    // Durable: after a crash the key still names the job.
    s.kill();
    let s = Server::start(&db, 1);
    let r = send(&s, "retry-me-1", &body).await.unwrap();
    assert_eq!(r.status().as_u16(), 200);
    assert_eq!(r.json::<Value>().await.unwrap()["id"], id.as_str());
}

async fn a_second_server_on_the_same_database_refuses_to_start(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "jobs.db").await;
    let c = client();
    let first = Server::start(&db, 1);
    let id = submit(&c, &first, &endless_case("owned")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    poll(T, "the job to run", || async {
        (job(&c, &first, &id).await["status"] == "running").then_some(())
    })
    .await;
    if backend == Backend::Postgres {
        // PostgreSQL takes many nodes (docs/scale.md): a second one starts,
        // and leaves the first one's run alone (its lease holds).
        let second = Server::start(&db, 1);
        assert!(
            second.log_text().contains("requeued=0"),
            "{}",
            second.log_text()
        );
        tokio::time::sleep(Duration::from_secs(1)).await;
        let j = job(&c, &second, &id).await;
        assert_eq!(
            (j["status"].as_str(), j["attempts"].as_u64()),
            (Some("running"), Some(1))
        );
        let r = c
            .post(second.url(&format!("/v1/jobs/{id}/cancel")))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 202, "a cancel on any node");
        assert_eq!(
            wait_finished(&c, &first, &id, T).await["status"],
            "cancelled"
        );
        return;
    }
    let out = Command::new(BIN)
        .args(["serve", "--bind", "127.0.0.1:0", "--workers", "1"])
        .env("EDLOPT_DATABASE", &db)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert!(!out.status.success(), "the second server must not start");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("is in use by another edlopt serve"), "{err}");
    assert!(err.contains(&format!("pid {}", first.child.id())), "{err}");
    // The first one's running job was not touched.
    let j = job(&c, &first, &id).await;
    assert_eq!(
        (j["status"].as_str(), j["attempts"].as_u64()),
        (Some("running"), Some(1))
    );
    // Once the first is gone (even by SIGKILL), the file can be served again.
    first.kill();
    let second = Server::start(&db, 1);
    let j = job(&c, &second, &id).await;
    assert!(
        j["attempts"].as_u64() <= Some(2),
        "re-run by the new owner only: {j}"
    );
    cancel_through(&c, &second, &id).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn partial_headers_and_idle_connections_are_closed() {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start_with(
        &dir.path().join("jobs.db"),
        1,
        &["--header-read-timeout-secs", "1"],
    );
    let addr = s.base.trim_start_matches("http://").to_string();
    let closed_within = |mut t: TcpStream, limit: Duration| {
        t.set_read_timeout(Some(limit)).unwrap();
        let t0 = Instant::now();
        let mut buf = [0u8; 4096];
        loop {
            match t.read(&mut buf) {
                Ok(0) => return Some(t0.elapsed()),
                Ok(_) => continue,
                Err(_) => return None, // still open at the limit
            }
        }
    };
    // Slowloris: half a request, then nothing.
    let mut t = TcpStream::connect(&addr).unwrap();
    t.write_all(b"GET /healthz HTTP/1.1\r\nHost: loc").unwrap();
    let took = closed_within(t, Duration::from_secs(10)).expect("held open with partial headers");
    assert!(took < Duration::from_secs(5), "{took:?}");
    // A connection that never sends anything.
    let t = TcpStream::connect(&addr).unwrap();
    assert!(
        closed_within(t, Duration::from_secs(10)).is_some(),
        "silent connection held open"
    );
    // Keep-alive: served, then closed once idle.
    let mut t = TcpStream::connect(&addr).unwrap();
    write!(t, "GET /healthz HTTP/1.1\r\nHost: {addr}\r\n\r\n").unwrap();
    t.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
    let mut buf = [0u8; 1024];
    let n = t.read(&mut buf).unwrap();
    assert!(String::from_utf8_lossy(&buf[..n]).starts_with("HTTP/1.1 200"));
    assert!(
        closed_within(t, Duration::from_secs(10)).is_some(),
        "idle keep-alive held open"
    );
    // A slow but complete SSE stream is not cut by the timeout.
    let c = client();
    let id = submit(&c, &s, &case("sse", 30)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let mut stream = events(&s, &id, None).await;
    let evs = collect_until_done(&mut stream, T).await;
    assert_eq!(evs.last().unwrap().event, "done");
}

/// A stored result with NaN/inf everywhere (as an absurd-but-finite case
/// could produce before the limits): every read, figure and comparison works,
/// and so do the other jobs'.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_result_with_non_finite_values_reads_back_and_breaks_no_figure() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("jobs.db");
    let c = client();
    // A good job first, from the real solver.
    let s = Server::start(&db, 1);
    let good = submit(&c, &s, &case("good", 3)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_finished(&c, &s, &good, T).await;
    let (_, good_result) = get_json(&c, &s.url(&format!("/v1/jobs/{good}/result"))).await;
    assert!(s.terminate(Duration::from_secs(30)).is_some());
    // Then a bad one, written through the store as the worker would.
    let mut bad: edlopt::result::SolveResult = serde_json::from_value(good_result).unwrap();
    bad.cost = f64::NAN;
    bad.mass_kg.total = f64::INFINITY;
    bad.max_q_pa = f64::NAN;
    bad.constraint_violation.x_m = f64::NEG_INFINITY;
    let n = bad.trajectory.t_s.len();
    for k in (0..n).step_by(3) {
        bad.trajectory.q_pa[k] = f64::NAN;
        bad.trajectory.y_m[k] = f64::INFINITY;
        bad.trajectory.mach[k] = f64::NAN;
    }
    let case_v: edlopt::case::Case =
        edlopt::case::Case::from_json(&case("nan", 3).to_string()).unwrap();
    let db2 = db.clone();
    tokio::task::spawn_blocking(move || {
        let rt = tokio::runtime::Runtime::new().unwrap();
        let (store, writer) = rt.block_on(edlopt::store::Store::open(&db2)).unwrap();
        rt.block_on(store.insert_job("00000000-0000-4000-8000-00000000bad0", &case_v))
            .unwrap();
        store
            .finish_blocking(
                "00000000-0000-4000-8000-00000000bad0",
                edlopt::store::JobStatus::Converged,
                Some(bad),
                None,
            )
            .unwrap();
        rt.block_on(writer.close());
        rt.block_on(store.close());
    })
    .await
    .unwrap();
    let bad_id = "00000000-0000-4000-8000-00000000bad0";
    let s = Server::start(&db, 1);
    let (st, j) = get_json(&c, &s.url(&format!("/v1/jobs/{bad_id}"))).await;
    assert_eq!(st, 200, "{j}");
    assert!(
        j["mass_kg"].is_null() && j["result_summary"]["cost"].is_null(),
        "{j}"
    );
    let (st, r) = get_json(&c, &s.url(&format!("/v1/jobs/{bad_id}/result"))).await;
    assert_eq!(st, 200);
    assert!(r["trajectory"]["q_pa"][0].is_null());
    let r = c
        .get(s.url(&format!("/v1/jobs/{bad_id}/trajectory")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    assert!(
        r.text()
            .await
            .unwrap()
            .lines()
            .nth(1)
            .unwrap()
            .contains("NaN")
    );
    for fig in [
        "altitude",
        "q",
        "velocity",
        "alpha",
        "mach",
        "pitch",
        "gamma",
        "convergence",
    ] {
        let r = c
            .get(s.url(&format!("/dashboard/plots/{bad_id}/{fig}.svg")))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 200, "{fig}");
        let r = c
            .get(s.url(&format!(
                "/dashboard/compare/{fig}.svg?jobs={good},{bad_id}"
            )))
            .send()
            .await
            .unwrap();
        assert!(
            matches!(r.status().as_u16(), 200 | 404),
            "compare {fig}: {}",
            r.status()
        );
    }
    let (st, l) = get_json(&c, &s.url("/v1/jobs")).await;
    assert_eq!((st, l["total"].as_u64()), (200, Some(2)));
    // Warm start from it: accepted (its design is finite) and the job ends.
    let mut ws = case("warm from nan", 2);
    ws["warm_start"] = json!({"job_id": bad_id});
    let id = submit(&c, &s, &ws).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let j = wait_finished(&c, &s, &id, T).await;
    assert!(is_terminal(j["status"].as_str().unwrap()), "{j}");
}

both_backends!(a_second_server_on_the_same_database_refuses_to_start);
