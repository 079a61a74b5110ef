//! Shared helpers of the service integration tests: start the real `edlopt`
//! binary on an ephemeral loopback port with a temporary database file, talk
//! to it over real HTTP (reqwest) and SSE (eventsource-stream).
#![allow(dead_code)]

use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use eventsource_stream::{Event, Eventsource};
use futures::{Stream, StreamExt};
use serde_json::{Value, json};

pub const BIN: &str = env!("CARGO_BIN_EXE_edlopt");

#[macro_use]
pub mod backend;
#[allow(unused_imports)]
pub use backend::{Backend, Db};

/// A running `edlopt serve`.
pub struct Server {
    pub child: Child,
    pub base: String,
    pub db: Db,
    pub log: PathBuf,
}

impl Server {
    /// Start on `db` with `workers` worker threads; waits for the bound address.
    pub fn start(db: impl Into<Db>, workers: usize) -> Server {
        Self::start_with(db, workers, &[])
    }

    /// As [`Server::start`], with extra `serve` arguments. The database is
    /// given through `EDLOPT_DATABASE` (the env form of `--database`).
    pub fn start_with(db: impl Into<Db>, workers: usize, extra: &[&str]) -> Server {
        Self::start_configured(db, workers, extra, |_| {})
    }

    /// As [`Server::start_with`]; `configure` may adjust the command (e.g.
    /// resource limits through `pre_exec`) before it is spawned.
    pub fn start_configured(
        db: impl Into<Db>,
        workers: usize,
        extra: &[&str],
        configure: impl FnOnce(&mut Command),
    ) -> Server {
        let db: Db = db.into();
        let log = db.log_path(unique());
        let log_file = std::fs::File::create(&log).expect("log file");
        let mut cmd = Command::new(BIN);
        cmd.arg("serve")
            .args(["--bind", "127.0.0.1:0", "--workers", &workers.to_string()])
            .args(extra)
            .env("EDLOPT_DATABASE", &db)
            // The older tests predate tokens: they run in
            // one-person mode unless they pass `--auth on`.
            .env("EDLOPT_AUTH", "off")
            .env("RUST_LOG", "info,edlopt=debug")
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::from(log_file));
        configure(&mut cmd);
        let mut child = cmd.spawn().expect("spawning edlopt serve");
        let stdout = child.stdout.take().expect("stdout");
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if let Some(addr) = line.strip_prefix("edlopt listening on ") {
                    let _ = tx.send(addr.trim().to_string());
                }
            }
        });
        let base = match rx.recv_timeout(Duration::from_secs(30)) {
            Ok(b) => b,
            Err(_) => {
                let _ = child.kill();
                panic!(
                    "server did not report its address; log:\n{}",
                    std::fs::read_to_string(&log).unwrap_or_default()
                );
            }
        };
        Server {
            child,
            base,
            db,
            log,
        }
    }

    pub fn url(&self, path: &str) -> String {
        format!("{}{}", self.base, path)
    }

    /// SIGKILL: a crash, nothing flushed.
    pub fn kill(mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// SIGTERM, then wait (bounded) for a clean exit; returns the exit code.
    pub fn terminate(mut self, timeout: Duration) -> Option<i32> {
        let pid = self.child.id().to_string();
        let _ = Command::new("kill").args(["-TERM", &pid]).status();
        let deadline = Instant::now() + timeout;
        while Instant::now() < deadline {
            if let Ok(Some(status)) = self.child.try_wait() {
                return status.code();
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    }

    pub fn log_text(&self) -> String {
        std::fs::read_to_string(&self.log).unwrap_or_default()
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn unique() -> u128 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0)
}

pub fn client() -> reqwest::Client {
    reqwest::Client::builder()
        .no_proxy()
        .timeout(Duration::from_secs(60))
        .build()
        .expect("client")
}

/// A client without a total timeout (for SSE streams), loopback only.
pub fn stream_client() -> reqwest::Client {
    reqwest::Client::builder()
        .no_proxy()
        .build()
        .expect("client")
}

/// The glide baseline example, with `max_iterations` and a name.
pub fn case(name: &str, max_iterations: u32) -> Value {
    let mut v: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_baseline.json"
    )))
    .unwrap();
    v["name"] = json!(name);
    v["solver"] = json!({ "max_iterations": max_iterations });
    v
}

/// A case that keeps a solver busy for a while: tolerances no solve meets,
/// stall detection effectively off, many iterations allowed.
/// (The two-phase problem: a few seconds of solving on this machine.)
pub fn long_case(name: &str, max_iterations: u32) -> Value {
    let mut v: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_baseline.json"
    )))
    .unwrap();
    v["name"] = json!(name);
    v["solver"] = json!({
        "max_iterations": max_iterations,
        "gamma_tolerance": 1e-300,
        "tolerance_x_m": 1e-12,
        "tolerance_y_m": 1e-12,
        "tolerance_vx_mps": 1e-12,
        "stall_cost_kg": 1e-300,
        "stall_iterations": 1000000
    });
    v
}

/// A [`long_case`] with a 10x finer integration step: minutes of solving,
/// for jobs a test only ever cancels or interrupts (the most iterations a
/// case may ask for).
pub fn very_long_case(name: &str) -> Value {
    let mut v = long_case(name, 5000);
    v["solver"]["step_s"] = json!(0.01);
    v
}

/// POST a case; asserts 201 and returns the created body.
pub async fn submit(c: &reqwest::Client, s: &Server, case: &Value) -> Value {
    let r = c.post(s.url("/v1/jobs")).json(case).send().await.unwrap();
    let status = r.status().as_u16();
    let body: Value = r.json().await.unwrap();
    assert_eq!(status, 201, "submit: {body}");
    body
}

pub async fn get_json(c: &reqwest::Client, url: &str) -> (u16, Value) {
    let r = c.get(url).send().await.unwrap();
    let status = r.status().as_u16();
    let text = r.text().await.unwrap();
    let v = serde_json::from_str(&text).unwrap_or(Value::String(text));
    (status, v)
}

/// `POST /v1/jobs/{id}/cancel` through server `s`; asserts 202.
pub async fn cancel_through(c: &reqwest::Client, s: &Server, id: &str) {
    let r = c
        .post(s.url(&format!("/v1/jobs/{id}/cancel")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
}

pub async fn job(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    let (st, v) = get_json(c, &s.url(&format!("/v1/jobs/{id}"))).await;
    assert_eq!(st, 200, "{v}");
    v
}

pub fn is_terminal(status: &str) -> bool {
    !matches!(status, "queued" | "running")
}

/// Poll `f` every 20 ms until it returns `Some`, or panic after `timeout`.
pub async fn poll<T, F, Fut>(timeout: Duration, what: &str, mut f: F) -> T
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Option<T>>,
{
    let deadline = Instant::now() + timeout;
    loop {
        if let Some(v) = f().await {
            return v;
        }
        assert!(Instant::now() < deadline, "timed out waiting for {what}");
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
}

/// Wait until the job is finished; returns its detail.
pub async fn wait_finished(c: &reqwest::Client, s: &Server, id: &str, timeout: Duration) -> Value {
    poll(timeout, "job to finish", || async {
        let j = job(c, s, id).await;
        is_terminal(j["status"].as_str().unwrap_or("")).then_some(j)
    })
    .await
}

/// Wait until at least `n` iterations of the job are stored.
pub async fn wait_iterations(
    c: &reqwest::Client,
    s: &Server,
    id: &str,
    n: usize,
    timeout: Duration,
) -> Vec<Value> {
    poll(timeout, "iterations to be stored", || async {
        let (_, v) = get_json(c, &s.url(&format!("/v1/jobs/{id}/iterations?limit=10000"))).await;
        let it = v["iterations"].as_array().cloned().unwrap_or_default();
        (it.len() >= n).then_some(it)
    })
    .await
}

/// Wait until the job has stored `n` iterations of its main solve (its
/// pre-solve stages' rows come first and do not count).
pub async fn wait_main_iterations(
    c: &reqwest::Client,
    s: &Server,
    id: &str,
    n: usize,
    timeout: Duration,
) -> Vec<Value> {
    poll(timeout, "main iterations to be stored", || async {
        let (_, v) = get_json(c, &s.url(&format!("/v1/jobs/{id}/iterations?limit=10000"))).await;
        let it = v["iterations"].as_array().cloned().unwrap_or_default();
        let main = it.iter().filter(|r| r["stage"] == "main").count();
        (main >= n).then_some(it)
    })
    .await
}

/// Open the job's SSE stream.
pub async fn events(
    s: &Server,
    id: &str,
    last_event_id: Option<u64>,
) -> impl Stream<Item = Event> + Unpin + use<> {
    sse(s, &format!("/v1/jobs/{id}/events"), last_event_id).await
}

/// Every event of the study's SSE stream up to `done`, from `last_event_id` on.
pub async fn study_events(s: &Server, id: &str, last_event_id: Option<u64>) -> Vec<Event> {
    let mut stream = sse(s, &format!("/v1/studies/{id}/events"), last_event_id).await;
    collect_until_done(&mut stream, Duration::from_secs(300)).await
}

/// Open an SSE stream at `path` (asserting 200 and the event-stream type).
async fn sse(
    s: &Server,
    path: &str,
    last_event_id: Option<u64>,
) -> impl Stream<Item = Event> + Unpin + use<> {
    // A client without a total timeout: the stream may outlive it.
    let mut req = stream_client().get(s.url(path));
    if let Some(k) = last_event_id {
        req = req.header("Last-Event-ID", k.to_string());
    }
    let resp = req.send().await.unwrap();
    assert_eq!(resp.status().as_u16(), 200);
    let ct = resp
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_string();
    assert!(ct.starts_with("text/event-stream"), "content-type {ct}");
    Box::pin(
        resp.bytes_stream()
            .eventsource()
            .take_while(|r| futures::future::ready(r.is_ok()))
            .filter_map(|r| futures::future::ready(r.ok())),
    )
}

/// Read events until `done` (included) or the stream ends; panics on timeout.
pub async fn collect_until_done(
    stream: &mut (impl Stream<Item = Event> + Unpin),
    timeout: Duration,
) -> Vec<Event> {
    let mut out = Vec::new();
    let r = tokio::time::timeout(timeout, async {
        while let Some(ev) = stream.next().await {
            let done = ev.event == "done";
            out.push(ev);
            if done {
                break;
            }
        }
    })
    .await;
    assert!(
        r.is_ok(),
        "timed out waiting for done; got {} events",
        out.len()
    );
    out
}

/// The `status` values of a stream's `status` events, in order.
pub fn statuses(events: &[Event]) -> Vec<String> {
    events
        .iter()
        .filter(|e| e.event == "status")
        .map(|e| {
            serde_json::from_str::<Value>(&e.data).expect("status JSON")["status"]
                .as_str()
                .expect("status string")
                .to_string()
        })
        .collect()
}

pub fn ids(events: &[Event]) -> Vec<u64> {
    events
        .iter()
        .map(|e| e.id.parse::<u64>().expect("numeric event id"))
        .collect()
}

pub fn assert_strictly_increasing(ids: &[u64]) {
    for w in ids.windows(2) {
        assert!(w[0] < w[1], "event ids not increasing: {ids:?}");
    }
}

pub mod fuzzgen;
/// `edlopt token create` on `db`: the real command; returns the token (its
/// stdout's last line).
pub fn create_token(db: impl AsRef<std::ffi::OsStr>, name: &str, role: &str) -> String {
    let out = Command::new(BIN)
        .args(["token", "create", "--name", name, "--role", role])
        .arg("--database")
        .arg(db)
        .output()
        .expect("running edlopt token create");
    assert!(
        out.status.success(),
        "token create failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).expect("utf-8");
    let token = stdout.lines().last().unwrap_or("").trim().to_string();
    assert!(token.starts_with("edl_"), "token: {stdout:?}");
    token
}

/// Run `edlopt ARGS…` to completion; returns (success, stdout, stderr).
pub fn run_cli(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(BIN)
        .args(args)
        .output()
        .expect("running edlopt");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A client sending `Authorization: Bearer TOKEN` on every request.
pub fn client_as(token: &str) -> reqwest::Client {
    let mut h = reqwest::header::HeaderMap::new();
    h.insert(
        reqwest::header::AUTHORIZATION,
        reqwest::header::HeaderValue::from_str(&format!("Bearer {token}")).expect("header"),
    );
    reqwest::Client::builder()
        .no_proxy()
        .timeout(Duration::from_secs(60))
        .default_headers(h)
        .build()
        .expect("client")
}

/// A request's status and its body as JSON (a string when it is not JSON).
pub async fn status_of(r: reqwest::RequestBuilder) -> (u16, Value) {
    let r = r.send().await.unwrap();
    let st = r.status().as_u16();
    let text = r.text().await.unwrap();
    (
        st,
        serde_json::from_str(&text).unwrap_or(Value::String(text)),
    )
}
