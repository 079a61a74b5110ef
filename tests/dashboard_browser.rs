//! The dashboard in a real browser (issue 6): Debian's chromium driven by
//! chromedriver through fantoccini, against the real `edlopt serve` binary.
//!
//! Ignored by a plain `cargo test` (it needs chromium and chromedriver);
//! `.ci/browser-test.sh` installs them and runs
//! `cargo test --test dashboard_browser -- --ignored --nocapture`.
//!
//! Story: the jobs view is open in one tab; in another tab a user submits an
//! invalid case through the form (sees the field and rule), then a valid one
//! from a file, and the form opens the new job; back in the first tab the job
//! appears and reaches `converged` without a reload; a second job (100 % head
//! wind) is submitted; the first job is opened and every figure is checked
//! for drawn data; the two are compared. Screenshots go to `screenshots/`
//! (or `$EDLOPT_SCREENSHOTS`).
//!
//! Environment: `CHROMIUM` (default `/usr/bin/chromium`), `CHROMEDRIVER`
//! (default `chromedriver`), `EDLOPT_BROWSER_TIMEOUT_S` (default 180),
//! `EDLOPT_BROWSER_CASE` (the case submitted through the form, default
//! `examples/glide_baseline.json`; it must reach `converged`).

use std::io::{BufRead, BufReader};
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use fantoccini::{Client, ClientBuilder, Locator};
use futures::FutureExt;
use serde_json::{Value, json};
use std::panic::AssertUnwindSafe;

/// A child process killed (by its own handle) when the test ends.
struct Guard(Child);
impl Drop for Guard {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free loopback port")
}

fn timeout() -> Duration {
    let s = std::env::var("EDLOPT_BROWSER_TIMEOUT_S")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(180);
    Duration::from_secs(s)
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `edlopt token create` (the real command): the token on stdout's last line.
fn create_token(db: &Path, name: &str, role: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_edlopt"))
        .args([
            "token",
            "create",
            "--name",
            name,
            "--role",
            role,
            "--database",
        ])
        .arg(db)
        .output()
        .expect("edlopt token create");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = String::from_utf8(out.stdout).unwrap();
    out.lines().last().unwrap().trim().to_string()
}

/// A reqwest client sending `Authorization: Bearer TOKEN`.
fn client_as(token: &str) -> reqwest::Client {
    let mut h = reqwest::header::HeaderMap::new();
    h.insert(
        reqwest::header::AUTHORIZATION,
        reqwest::header::HeaderValue::from_str(&format!("Bearer {token}")).unwrap(),
    );
    reqwest::Client::builder()
        .default_headers(h)
        .build()
        .unwrap()
}

/// Start `edlopt serve` (auth on, the default) on a free loopback port with a
/// fresh database.
fn start_server(dir: &Path) -> (Guard, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_edlopt"))
        .args(["serve", "--bind", "127.0.0.1:0", "--workers", "2"])
        .arg("--database")
        .arg(dir.join("edlopt.db"))
        .env("RUST_LOG", "warn")
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("start edlopt serve");
    let stdout = child.stdout.take().expect("server stdout");
    let guard = Guard(child);
    let mut line = String::new();
    let mut reader = BufReader::new(stdout);
    loop {
        line.clear();
        let n = reader.read_line(&mut line).expect("read server stdout");
        assert!(n > 0, "server exited before printing its address");
        if let Some(url) = line.trim().strip_prefix("edlopt listening on ") {
            let url = url.to_string();
            // Keep draining stdout so the server never blocks on it.
            std::thread::spawn(move || for _ in reader.lines() {});
            return (guard, url);
        }
    }
}

async fn start_chromedriver() -> (Guard, String) {
    let port = free_port();
    let bin = std::env::var("CHROMEDRIVER").unwrap_or_else(|_| "chromedriver".into());
    let child = Command::new(&bin)
        .arg(format!("--port={port}"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap_or_else(|e| panic!("start {bin}: {e} (install chromium-driver)"));
    let guard = Guard(child);
    let url = format!("http://127.0.0.1:{port}");
    let http = reqwest::Client::new();
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(30) {
        if let Ok(r) = http.get(format!("{url}/status")).send().await
            && r.status().is_success()
        {
            return (guard, url);
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    panic!("chromedriver did not come up on {url}");
}

async fn connect(driver: &str, profile: &Path) -> Client {
    let chromium = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into());
    let mut caps = serde_json::Map::new();
    caps.insert(
        "goog:chromeOptions".into(),
        json!({
            "binary": chromium,
            "args": [
                "--headless", "--no-sandbox", "--disable-gpu",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--no-first-run", "--disable-dev-shm-usage",
                "--hide-scrollbars", "--window-size=1440,1000",
                format!("--user-data-dir={}", profile.display()),
            ],
        }),
    );
    ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new())
        .capabilities(caps)
        .connect(driver)
        .await
        .expect("a chromium session through chromedriver")
}

/// Run `script` (a function body returning a value) until it returns
/// something truthy; return that value.
async fn wait_for(c: &Client, what: &str, script: &str) -> Value {
    let t0 = Instant::now();
    let limit = timeout();
    let mut last = Value::Null;
    while t0.elapsed() < limit {
        match c.execute(script, vec![]).await {
            Ok(v) => {
                let truthy = match &v {
                    Value::Null => false,
                    Value::Bool(b) => *b,
                    Value::String(s) => !s.is_empty(),
                    Value::Array(a) => !a.is_empty(),
                    _ => true,
                };
                if truthy {
                    println!("  ok ({:.1} s): {what}", t0.elapsed().as_secs_f64());
                    return v;
                }
                last = v;
            }
            Err(e) => last = Value::String(format!("script error: {e}")),
        }
        tokio::time::sleep(Duration::from_millis(150)).await;
    }
    panic!(
        "timed out after {:?} waiting for: {what} (last: {last})",
        limit
    );
}

async fn screenshot(c: &Client, dir: &Path, name: &str) {
    // Grow the window to the page so the shot shows all of it.
    let h = c
        .execute(
            "return Math.max(document.documentElement.scrollHeight, document.body.scrollHeight);",
            vec![],
        )
        .await
        .ok()
        .and_then(|v| v.as_u64())
        .unwrap_or(1000)
        .clamp(700, 4000) as u32;
    let _ = c.set_window_size(1440, h + 90).await;
    tokio::time::sleep(Duration::from_millis(400)).await;
    let png = c.screenshot().await.expect("screenshot");
    let path = dir.join(name);
    std::fs::write(&path, png).expect("write screenshot");
    println!("  screenshot: {}", path.display());
    let _ = c.set_window_size(1440, 1000).await;
}

/// Every `.plot[data-figure]` on the page: figure, load state, data lines
/// (polylines with > 10 points) and their distinct stroke colours.
const PLOTS_JS: &str = r#"
return Array.from(document.querySelectorAll('.plot[data-figure]')).map(b => {
  const lines = Array.from(b.querySelectorAll('svg polyline')).filter(p =>
    (p.getAttribute('points') || '').trim().split(/\s+/).length > 10);
  const strokes = [...new Set(lines.map(p => (p.getAttribute('stroke') || '').toUpperCase()))];
  return { figure: b.dataset.figure, state: b.dataset.state, lines: lines.length, strokes,
           svg: !!b.querySelector('svg'), text: b.querySelectorAll('svg text').length };
});
"#;

fn check_plots(plots: &Value, expect: &[&str], min_strokes: usize) {
    let list = plots.as_array().expect("plot list");
    for fig in expect {
        let p = list
            .iter()
            .find(|p| p["figure"] == *fig)
            .unwrap_or_else(|| panic!("figure {fig} missing from the page: {plots}"));
        assert_eq!(p["state"], "ok", "figure {fig} not loaded: {p}");
        assert_eq!(p["svg"], true, "figure {fig} has no inline SVG: {p}");
        assert!(
            p["text"].as_u64().unwrap_or(0) > 5,
            "figure {fig} has no labels: {p}"
        );
        let lines = p["lines"].as_u64().unwrap_or(0);
        let min_lines = match *fig {
            "velocity" => 2 * min_strokes as u64,
            "convergence" => 2,
            _ => min_strokes as u64,
        };
        assert!(lines >= min_lines, "figure {fig}: {lines} data lines: {p}");
        let strokes = p["strokes"].as_array().map_or(0, |a| a.len());
        assert!(
            strokes >= min_strokes,
            "figure {fig}: {strokes} colours: {p}"
        );
    }
}

const FIGURES: [&str; 7] = [
    "altitude", "q", "velocity", "alpha", "mach", "pitch", "gamma",
];

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "needs chromium and chromedriver: run .ci/browser-test.sh"]
async fn dashboard_in_a_real_browser() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let shots = std::env::var("EDLOPT_SCREENSHOTS")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root().join("screenshots"));
    std::fs::create_dir_all(&shots).expect("screenshot dir");
    let db = tmp.path().join("edlopt.db");
    let ann = create_token(&db, "ann", "editor");
    let bob = create_token(&db, "bob", "editor");
    let (_server, base) = start_server(tmp.path());
    println!("server at {base}");
    let (_driver, driver_url) = start_chromedriver().await;
    let c = connect(&driver_url, &tmp.path().join("profile")).await;
    let outcome = AssertUnwindSafe(story(&c, &base, &shots, tmp.path(), &ann, &bob))
        .catch_unwind()
        .await;
    if outcome.is_err()
        && let Ok(png) = c.screenshot().await
    {
        let _ = std::fs::write(shots.join("failure.png"), png);
    }
    let _ = c.close().await;
    if let Err(panic) = outcome {
        std::panic::resume_unwind(panic);
    }
}

async fn story(c: &Client, base: &str, shots: &Path, tmp: &Path, ann: &str, bob: &str) {
    let http = client_as(ann);
    // 0. Signed out, the dashboard sends you to the sign-in page; the
    //    printed sign-in URL (token in the fragment) signs you in.
    println!("sign in");
    c.goto(&format!("{base}/jobs/nothing"))
        .await
        .expect("open a job page");
    wait_for(
        c,
        "redirected to the sign-in page",
        "return location.pathname === '/signin' && !!document.getElementById('signin-token')            ? location.search : null;",
    )
    .await;
    c.goto(&format!("{base}/signin#token=edl_not_a_token"))
        .await
        .unwrap();
    wait_for(
        c,
        "a wrong token is refused",
        "const m = document.getElementById('signin-message'); return m && m.textContent.includes('failed');",
    )
    .await;
    c.goto(&format!("{base}/signin")).await.unwrap();
    c.find(Locator::Css("#signin-token"))
        .await
        .unwrap()
        .send_keys(ann)
        .await
        .unwrap();
    c.find(Locator::Css("#signin-submit"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let who = wait_for(
        c,
        "signed in as ann",
        "const w = document.getElementById('whoami');          return location.pathname === '/' && w && w.textContent.includes('ann') ? w.textContent : null;",
    )
    .await;
    println!("  {who}");
    let js_cookie = c.execute("return document.cookie;", vec![]).await.unwrap();
    assert!(
        !js_cookie.as_str().unwrap_or("").contains("edlopt_session"),
        "the session cookie must be HttpOnly: {js_cookie}"
    );
    // 1. The jobs view, open in the first tab, stays open (a marker on
    //    `window` would vanish on any reload).
    println!("jobs view");
    c.goto(&format!("{base}/")).await.expect("open /");
    wait_for(
        c,
        "jobs table loaded",
        "return document.getElementById('app').dataset.loaded === '1';",
    )
    .await;
    wait_for(
        c,
        "live feed connected",
        "return document.getElementById('live').classList.contains('on');",
    )
    .await;
    c.execute("window.__edloptMarker = 'still-here'; return true;", vec![])
        .await
        .unwrap();
    let jobs_tab = c.window().await.expect("window handle");

    // 2. Submit form in a second tab: an invalid case first.
    println!("submit form");
    let tab = c.new_window(true).await.expect("new tab");
    c.switch_to_window(tab.handle).await.expect("switch tab");
    c.goto(&format!("{base}/submit"))
        .await
        .expect("open /submit");
    wait_for(
        c,
        "submit form",
        "return !!document.getElementById('case-json');",
    )
    .await;
    let bad = std::fs::read_to_string(root().join("examples/glide_baseline.json"))
        .unwrap()
        .replace(
            "\"cone_half_angle_deg\": 23.0",
            "\"cone_half_angle_deg\": 95.0",
        );
    assert!(bad.contains("95.0"), "could not make the invalid case");
    c.execute(
        "const t = document.getElementById('case-json'); t.value = arguments[0]; \
         t.dispatchEvent(new Event('input')); return true;",
        vec![json!(bad)],
    )
    .await
    .unwrap();
    c.find(Locator::Css("#submit-case"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let err = wait_for(
        c,
        "422 field and rule shown next to the field",
        "const f = document.getElementById('error-field'); \
         const row = document.querySelector('#case-outline tr.err'); \
         return f && row ? { field: f.textContent, row: row.dataset.field, text: row.textContent } : null;",
    )
    .await;
    assert_eq!(err["field"], "design.cone_half_angle_deg", "{err}");
    assert_eq!(err["row"], "design.cone_half_angle_deg", "{err}");
    assert!(
        err["text"].as_str().unwrap_or("").contains('✖'),
        "no rule next to the field: {err}"
    );
    // Still shown a moment later (no late event clears it).
    tokio::time::sleep(Duration::from_millis(800)).await;
    let still = c
        .execute(
            "const b = document.getElementById('submit-error'); \
             return !!b && !b.classList.contains('hidden') && !!document.querySelector('#case-outline tr.err');",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(still, true, "the 422 message vanished");
    screenshot(c, shots, "submit-invalid.png").await;

    // ... then a valid one from a file: the form opens the new job.
    let case_path = std::env::var("EDLOPT_BROWSER_CASE")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root().join("examples/glide_baseline.json"));
    let file = c.find(Locator::Css("#case-file")).await.unwrap();
    file.send_keys(case_path.to_str().unwrap())
        .await
        .expect("choose file");
    wait_for(
        c,
        "file loaded into the form",
        "return document.getElementById('case-json').value.includes('glide') && \
         !!document.querySelector('#case-outline tr[data-field=problem]');",
    )
    .await;
    c.find(Locator::Css("#submit-case"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let url = wait_for(
        c,
        "the new job opens",
        "return /\\/jobs\\/[^/]+$/.test(location.pathname) ? location.pathname : null;",
    )
    .await;
    let job_a = url
        .as_str()
        .unwrap()
        .rsplit('/')
        .next()
        .unwrap()
        .to_string();
    println!("job A = {job_a}");
    wait_for(
        c,
        "job A converged on its page (live)",
        "const b = document.querySelector('#job-status .badge'); \
         return b && b.dataset.status !== 'queued' && b.dataset.status !== 'running' ? b.dataset.status : null;",
    )
    .await;
    let status_a = c
        .execute(
            "return document.querySelector('#job-status .badge').dataset.status;",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(
        status_a, "converged",
        "job A (glide_baseline) did not converge"
    );

    // 3. Back to the jobs view: the job appeared and converged, no reload.
    println!("jobs view, live");
    c.close_window().await.expect("close submit tab");
    c.switch_to_window(jobs_tab)
        .await
        .expect("back to jobs tab");
    let row = format!("#jobs-body tr[data-id='{job_a}']");
    wait_for(
        c,
        "job A appears in the jobs view and reaches converged",
        &format!("const r = document.querySelector(\"{row}\"); return r && r.dataset.status === 'converged';"),
    )
    .await;
    let marker = c
        .execute("return window.__edloptMarker || null;", vec![])
        .await
        .unwrap();
    assert_eq!(marker, "still-here", "the jobs view reloaded");

    // A second job (100 % head wind), submitted by someone else: it too
    // appears live. (No Wind vs 100 % Wind, as in the thesis.)
    let case_b =
        std::fs::read_to_string(root().join("examples/glide_head_least_100.json")).unwrap();
    let id_b = c
        .execute_async(
            "const done = arguments[arguments.length - 1]; \
             fetch('/v1/jobs', {method: 'POST', headers: {'content-type': 'application/json'}, body: arguments[0]}) \
               .then(r => r.json()).then(b => done(b.id)).catch(e => done(null));",
            vec![json!(case_b)],
        )
        .await
        .unwrap();
    let job_b = id_b.as_str().expect("job B id").to_string();
    println!("job B = {job_b}");
    let row_b = format!("#jobs-body tr[data-id='{job_b}']");
    let status_b = wait_for(
        c,
        "job B appears and finishes in the jobs view",
        &format!(
            "const r = document.querySelector(\"{row_b}\"); \
             return r && r.dataset.status !== 'queued' && r.dataset.status !== 'running' \
               ? r.dataset.status : null;"
        ),
    )
    .await;
    println!("  job B status: {status_b}");
    let (st, detail) = {
        let r = http
            .get(format!("{base}/v1/jobs/{job_b}"))
            .send()
            .await
            .unwrap();
        (r.status().as_u16(), r.json::<Value>().await.unwrap())
    };
    assert_eq!(st, 200);
    assert!(
        !detail["result_summary"].is_null(),
        "job B ended {status_b} without a result: {}",
        detail["error"]
    );
    wait_for(
        c,
        "job B's mass shown in the jobs view",
        &format!("const r = document.querySelector(\"{row_b}\"); return r && r.cells[8].textContent !== '–';"),
    )
    .await;
    let marker = c
        .execute("return window.__edloptMarker || null;", vec![])
        .await
        .unwrap();
    assert_eq!(marker, "still-here", "the jobs view reloaded");
    let mass_a = c
        .execute(
            &format!("return document.querySelector(\"{row}\").cells[8].textContent;"),
            vec![],
        )
        .await
        .unwrap();
    assert_ne!(mass_a, "–", "job A's mass not shown");
    screenshot(c, shots, "jobs.png").await;

    // 4. Open job A from the list: every figure drawn, downloads offered.
    println!("job view");
    c.find(Locator::Css(&format!("{row} td.name a")))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_for(
        c,
        "job page",
        "return document.getElementById('app').dataset.final === '1';",
    )
    .await;
    let mut expect: Vec<&str> = vec!["convergence"];
    expect.extend(FIGURES);
    let plots = wait_for(
        c,
        "every figure loaded",
        &format!(
            "const p = (function() {{ {PLOTS_JS} }})(); \
             return p.length === {} && p.every(x => x.state === 'ok') ? p : null;",
            expect.len()
        ),
    )
    .await;
    check_plots(&plots, &expect, 1);
    let links = c
        .execute(
            "return Array.from(document.querySelectorAll('#downloads a:not(.hidden)')).map(a => a.getAttribute('href'));",
            vec![],
        )
        .await
        .unwrap();
    for want in ["/result", "/trajectory", "/iterations?format=csv"] {
        assert!(
            links
                .as_array()
                .unwrap()
                .iter()
                .any(|l| l.as_str().unwrap_or("").ends_with(want)),
            "download {want} missing: {links}"
        );
    }
    for l in links.as_array().unwrap() {
        let r = http
            .get(format!("{base}{}", l.as_str().unwrap()))
            .send()
            .await
            .unwrap();
        assert!(r.status().is_success(), "download {l} -> {}", r.status());
    }
    let mass = c
        .execute("return document.getElementById('result-panel') ? document.getElementById('result-panel').textContent : '';", vec![])
        .await
        .unwrap();
    let mass = mass.as_str().unwrap_or("");
    assert!(
        mass.contains("Mass breakdown") && mass.contains("aeroshell"),
        "no mass breakdown"
    );
    screenshot(c, shots, "job.png").await;

    // 5. Compare the two, picked in the jobs view.
    println!("compare view");
    c.goto(&format!("{base}/")).await.unwrap();
    wait_for(
        c,
        "jobs table loaded",
        "return document.getElementById('app').dataset.loaded === '1';",
    )
    .await;
    for id in [&job_a, &job_b] {
        c.find(Locator::Css(&format!(
            "#jobs-body tr[data-id='{id}'] input.pick"
        )))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    }
    c.find(Locator::Css("#compare-selected"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let plots = wait_for(
        c,
        "compare figures loaded",
        &format!(
            "if (location.pathname !== '/compare') return null; \
             const p = (function() {{ {PLOTS_JS} }})(); \
             return p.length === {} && p.every(x => x.state === 'ok') ? p : null;",
            FIGURES.len()
        ),
    )
    .await;
    check_plots(&plots, &FIGURES, 2);
    let cols = c
        .execute(
            "return document.querySelectorAll('#compare-table thead th').length;",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(
        cols, 3,
        "design table should have a label column and two jobs"
    );
    screenshot(c, shots, "compare.png").await;

    // 6. A long job: its page follows it live (convergence figure redrawn
    //    as iterations arrive), then the cancel button stops it.
    println!("running job, live convergence, cancel");
    let mut long: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("examples/glide_baseline.json")).unwrap(),
    )
    .unwrap();
    long["name"] = json!("long run (cancelled by the browser test)");
    // A fine integration step makes every iteration slow: the job runs for
    // many seconds, iteration by iteration.
    long["solver"] = json!({
        "step_s": 0.005, "max_iterations": 5000, "gamma_tolerance": 1e-300,
        "stall_cost_kg": 1e-300, "stall_iterations": 1_000_000
    });
    let r = http
        .post(format!("{base}/v1/jobs"))
        .json(&long)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 201);
    let job_c = r.json::<Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    c.goto(&format!("{base}/jobs/{job_c}")).await.unwrap();
    c.execute("window.__edloptMarker = 'job-page'; return true;", vec![])
        .await
        .unwrap();
    let conv_points = "const b = document.querySelector('.plot[data-figure=convergence]'); \
        if (!b || b.dataset.state !== 'ok') return null; \
        const n = Array.from(b.querySelectorAll('svg polyline')) \
          .map(p => (p.getAttribute('points') || '').trim().split(/\\s+/).length) \
          .filter(n => n > 1); \
        return n.length >= 2 ? Math.max(...n) : null;";
    let n0 = wait_for(c, "live convergence figure drawn", conv_points).await;
    let n0 = n0.as_u64().unwrap_or(0);
    wait_for(
        c,
        "convergence figure redrawn with more iterations",
        &format!(
            "const n = (function() {{ {conv_points} }})(); return n !== null && n > {n0} + 2;"
        ),
    )
    .await;
    let it = wait_for(
        c,
        "iteration counter running",
        "const v = document.querySelector('[data-stat=iteration]').textContent; \
         return /^[0-9]+$/.test(v) && +v > 3 ? +v : null;",
    )
    .await;
    println!("  iteration shown: {it}");
    screenshot(c, shots, "job-running.png").await;
    c.find(Locator::Css("#cancel-job"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_for(
        c,
        "job cancelled from its page",
        "const b = document.querySelector('#job-status .badge'); \
         return b && b.dataset.status === 'cancelled' \
           && document.getElementById('cancel-job').classList.contains('hidden');",
    )
    .await;
    let marker = c
        .execute("return window.__edloptMarker || null;", vec![])
        .await
        .unwrap();
    assert_eq!(marker, "job-page", "the job page reloaded");
    let study_id = study_pages(c, base, shots, &http).await;
    study_team(c, base, shots, &http, &study_id, bob).await;
    team_story(c, base, shots, &http, &job_a, ann, bob).await;
    let _ = tmp;
    println!("browser test passed; screenshots in {}", shots.display());
}

/// Issue 13 in the browser: an inert hostile name, owner, tags as chips that
/// filter, a sanitised markdown note, permalinks with a copy-link control,
/// the "mine" filter and sign-out.
async fn team_story(
    c: &Client,
    base: &str,
    shots: &Path,
    http: &reqwest::Client,
    job_a: &str,
    ann: &str,
    bob: &str,
) {
    println!("team: hostile name, owner, tags, note, permalinks, sign-out");
    let hostile = "<img src=x onerror=alert(1)>";
    let mut case: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("examples/glide_baseline.json")).unwrap(),
    )
    .unwrap();
    case["name"] = json!(hostile);
    case["solver"] = json!({"max_iterations": 3});
    let r = client_as(bob)
        .post(format!("{base}/v1/jobs"))
        .json(&case)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 201);
    let job_x = r.json::<Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    // Bob's note tries markup too.
    let r = client_as(bob)
        .patch(format!("{base}/v1/jobs/{job_x}"))
        .json(&json!({
            "note": "<script>window.__xss = 1</script>\n<img src=x onerror=alert(2)>\n[click](javascript:alert(3)) **bold**",
            "tags": ["hostile"], "version": 0
        }))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    c.goto(&format!("{base}/jobs/{job_x}")).await.unwrap();
    let seen = wait_for(
        c,
        "the hostile job rendered as text",
        "const n = document.getElementById('job-name'); const note = document.getElementById('job-note'); \
         return n && note ? { name: n.textContent, imgs: document.querySelectorAll('#app img').length, \
           scripts: document.querySelectorAll('#app script').length, \
           jsLinks: document.querySelectorAll('#app a[href^=\"javascript\"]').length, \
           strong: note.querySelectorAll('strong').length, note: note.textContent, \
           xss: window.__xss || null, owner: document.getElementById('job-owner').textContent, \
           canEdit: !!document.getElementById('edit-note'), \
           canDelete: !document.getElementById('delete-job').classList.contains('hidden') } : null;",
    )
    .await;
    assert_eq!(seen["name"], hostile, "{seen}");
    assert_eq!(seen["imgs"], 0, "markup from user text: {seen}");
    assert_eq!(seen["scripts"], 0, "{seen}");
    assert_eq!(seen["jsLinks"], 0, "{seen}");
    assert_eq!(seen["strong"], 1, "markdown is rendered: {seen}");
    assert!(
        seen["note"].as_str().unwrap().contains("<script>"),
        "{seen}"
    );
    assert!(seen["xss"].is_null(), "{seen}");
    assert_eq!(seen["owner"], "owner bob");
    assert_eq!(seen["canEdit"], false, "ann may not edit bob's job");
    assert_eq!(seen["canDelete"], false);
    // Its figures carry the name as SVG text, escaped by the drawing library.
    wait_for(
        c,
        "the hostile job finished",
        "const b = document.querySelector('#job-status .badge'); \
         return b && b.dataset.status !== 'queued' && b.dataset.status !== 'running';",
    )
    .await;
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let imgs = c
        .execute(
            "return [document.querySelectorAll('#app img').length, window.__xss || null];",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(imgs, json!([0, null]), "an image from user text");
    screenshot(c, shots, "job-hostile-name.png").await;

    // Ann's own job: tag it and write a note from the page.
    c.goto(&format!("{base}/jobs/{job_a}")).await.unwrap();
    wait_for(
        c,
        "own job page editable",
        "return !!document.getElementById('tag-input');",
    )
    .await;
    let copied = c
        .execute(
            "const b = document.getElementById('copy-link'); return b ? b.dataset.url : null;",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(copied, format!("{base}/jobs/{job_a}"), "the job permalink");
    c.find(Locator::Css("#tag-input"))
        .await
        .unwrap()
        .send_keys("baseline")
        .await
        .unwrap();
    c.find(Locator::Css("#tag-form button"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_for(
        c,
        "tag chip shown",
        "return !!document.querySelector('#job-tags .tag[data-tag=baseline]');",
    )
    .await;
    c.find(Locator::Css("#edit-note"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    c.execute(
        "document.getElementById('note-input').value = arguments[0]; return true;",
        vec![json!("# Design review\n\nThe **baseline** run, see [the thesis](https://example.org/thesis).\n\n- mass ok\n- `Qmax` none")],
    )
    .await
    .unwrap();
    c.find(Locator::Css("#save-note"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let note = wait_for(
        c,
        "note saved and rendered",
        "const n = document.getElementById('job-note'); \
         return n && n.querySelector('h3') ? { h: n.querySelector('h3').textContent, li: n.querySelectorAll('li').length, \
           href: n.querySelector('a') && n.querySelector('a').getAttribute('href') } : null;",
    )
    .await;
    assert_eq!(
        note,
        json!({"h": "Design review", "li": 2, "href": "https://example.org/thesis"})
    );
    let detail: Value = http
        .get(format!("{base}/v1/jobs/{job_a}"))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(detail["tags"], json!(["baseline"]));
    assert_eq!(detail["annotation_version"], 2);
    screenshot(c, shots, "job-annotated.png").await;

    // A tag chip is a link to the filtered list (a permalink too).
    c.find(Locator::Css("#job-tags .tag[data-tag=baseline] a"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let rows = wait_for(
        c,
        "list filtered by tag",
        "const rows = Array.from(document.querySelectorAll('#jobs-body tr[data-id]')).map(r => r.dataset.id); \
         return location.search === '?tag=baseline' && document.getElementById('app').dataset.loaded === '1' \
           && rows.length ? rows : null;",
    )
    .await;
    assert_eq!(rows, json!([job_a]), "only the tagged job");
    let copied = c
        .execute(
            "return document.getElementById('copy-link').dataset.url;",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(copied, format!("{base}/?tag=baseline"));
    screenshot(c, shots, "jobs-tag-filter.png").await;
    // "mine": ann's jobs only (bob's hostile one leaves the list).
    c.goto(&format!("{base}/")).await.unwrap();
    wait_for(
        c,
        "jobs list",
        "return document.getElementById('app').dataset.loaded === '1';",
    )
    .await;
    let owners = c
        .execute(
            "return Array.from(document.querySelectorAll('#jobs-body tr[data-id] td.owner')).map(t => t.textContent);",
            vec![],
        )
        .await
        .unwrap();
    assert!(
        owners.as_array().unwrap().iter().any(|o| o == "bob"),
        "{owners}"
    );
    c.find(Locator::Css("#filter-mine"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_for(
        c,
        "mine filter",
        "const o = Array.from(document.querySelectorAll('#jobs-body tr[data-id] td.owner')).map(t => t.textContent); \
         return location.search === '?owner=ann' && o.length && o.every(x => x === 'ann');",
    )
    .await;
    let hostile_row = c
        .execute(
            "const r = document.querySelector('#jobs-body tr[data-id=\"' + arguments[0] + '\"]'); return !!r;",
            vec![json!(job_x)],
        )
        .await
        .unwrap();
    assert_eq!(hostile_row, false);
    screenshot(c, shots, "jobs-mine.png").await;

    // Sign out: the session ends; the dashboard asks to sign in again.
    c.find(Locator::Css("#sign-out"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_for(c, "signed out", "return location.pathname === '/signin';").await;
    c.goto(&format!("{base}/")).await.unwrap();
    wait_for(
        c,
        "sign-in asked again",
        "return location.pathname === '/signin' && !!document.getElementById('signin-token');",
    )
    .await;
    screenshot(c, shots, "signin.png").await;

    // The copied permalink opens the same view in a fresh session, after sign-in.
    c.goto(copied.as_str().unwrap()).await.unwrap();
    wait_for(
        c,
        "the permalink asks to sign in first",
        "return location.pathname === '/signin' \
           && new URLSearchParams(location.search).get('next') === '/?tag=baseline';",
    )
    .await;
    c.find(Locator::Css("#signin-token"))
        .await
        .unwrap()
        .send_keys(ann)
        .await
        .unwrap();
    c.find(Locator::Css("#signin-submit"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let rows = wait_for(
        c,
        "the permalink's view after sign-in",
        "const rows = Array.from(document.querySelectorAll('#jobs-body tr[data-id]')).map(r => r.dataset.id); \
         return location.pathname + location.search === '/?tag=baseline' \
           && document.getElementById('app').dataset.loaded === '1' && rows.length ? rows : null;",
    )
    .await;
    assert_eq!(rows, json!([job_a]));
    screenshot(c, shots, "permalink-after-signin.png").await;
}

/// Study figures on the page: figure, state, number of data lines (polylines
/// with at least 2 points), and whether a threshold is marked.
const STUDY_PLOTS_JS: &str = r#"
return Array.from(document.querySelectorAll('#study-figures .plot[data-figure]')).map(b => {
  const meta = document.querySelector('meta[name="edlopt-palette"]');
  const palette = (meta ? JSON.parse(meta.content) : []).map(c => c.toUpperCase());
  const lines = Array.from(b.querySelectorAll('svg polyline')).filter(p =>
    (p.getAttribute('points') || '').trim().split(/\s+/).length >= 2
    && palette.includes((p.getAttribute('stroke') || '').toUpperCase()));
  const strokes = new Set(lines.map(p => p.getAttribute('stroke').toUpperCase()));
  const text = Array.from(b.querySelectorAll('svg text')).map(t => t.textContent).join(' | ');
  return { figure: b.dataset.figure, state: b.dataset.state, lines: strokes.size,
           threshold: text.includes('threshold') };
});
"#;

/// Issue 14: a grid study's page fills in live (table and figures, one line
/// per value of the second parameter); a threshold study's figures mark the
/// threshold; a point's job page links back to its study.
async fn study_pages(c: &Client, base: &str, shots: &Path, http: &reqwest::Client) -> String {
    println!("study page");
    let mut case: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("examples/glide_baseline.json")).unwrap(),
    )
    .unwrap();
    case["solver"] = json!({"max_iterations": 30, "step_s": 0.1});
    case["wind"] = json!({"profile": "least_extreme", "scale": 1.0, "direction": "head"});
    let grid = json!({
        "name": "Qmax x head wind (browser test)",
        "base_case": case,
        "sweep": {"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": [550, 500, 450, 400]},
            {"path": "wind.scale", "values": [0, 0.5]}
        ]}
    });
    let r = http
        .post(format!("{base}/v1/studies"))
        .json(&grid)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 201);
    let id = r.json::<Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    c.goto(&format!("{base}/studies/{id}")).await.unwrap();
    c.execute("window.__edloptMarker = 'study-page'; return true;", vec![])
        .await
        .unwrap();
    wait_for(
        c,
        "study results table",
        "return document.querySelectorAll('#study-results tbody tr').length === 8;",
    )
    .await;
    wait_for(
        c,
        "study finished, shown live",
        "const b = document.querySelector('#study-status .badge'); return b && b.dataset.status === 'finished';",
    )
    .await;
    let marker = c
        .execute("return window.__edloptMarker || null;", vec![])
        .await
        .unwrap();
    assert_eq!(marker, "study-page", "the study page reloaded");
    wait_for(
        c,
        "every row final with a mass",
        "return Array.from(document.querySelectorAll('#study-results tbody tr')).every(tr =>            !['queued', 'running'].includes(tr.querySelector('.badge').dataset.status)            && /[0-9]/.test(tr.cells[4].textContent));",
    )
    .await;
    let plots = wait_for(
        c,
        "study figures: one line per wind scale",
        &format!("const p = (function() {{ {STUDY_PLOTS_JS} }})();                   return p.length === 3 && p.every(f => f.state === 'ok' && f.lines >= 2) ? p : null;"),
    )
    .await;
    println!("  figures: {plots}");
    screenshot(c, shots, "study.png").await;

    // A threshold study: the threshold is marked on its figures.
    let mut tail = case.clone();
    tail["solver"] = json!({"max_iterations": 40, "step_s": 0.1});
    tail["wind"] = json!({"profile": "most_extreme", "scale": 0.0, "direction": "tail"});
    let threshold = json!({
        "name": "most extreme tail wind (browser test)",
        "base_case": tail,
        "sweep": {"kind": "threshold", "path": "wind.scale",
                  "start": 0.0, "step": 0.05, "min_step": 0.025, "max": 0.5}
    });
    let r = http
        .post(format!("{base}/v1/studies"))
        .json(&threshold)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 201);
    let tid = r.json::<Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    c.goto(&format!("{base}/studies/{tid}")).await.unwrap();
    wait_for(
        c,
        "threshold study finished",
        "const b = document.querySelector('#study-status .badge'); return b && b.dataset.status === 'finished';",
    )
    .await;
    wait_for(
        c,
        "threshold marked on the figures and named in the summary",
        &format!("const p = (function() {{ {STUDY_PLOTS_JS} }})();                   const t = document.getElementById('study-threshold');                   return p.length === 3 && p.every(f => f.state === 'ok' && f.threshold)                     && t && /largest succeeded 0\\.[0-9]/.test(t.textContent);"),
    )
    .await;
    screenshot(c, shots, "study-threshold.png").await;

    // The list shows both; a point's job page links back to its study.
    c.goto(&format!("{base}/studies")).await.unwrap();
    wait_for(
        c,
        "studies list",
        "return document.querySelectorAll('#studies-body tr[data-id]').length === 2;",
    )
    .await;
    screenshot(c, shots, "studies.png").await;
    c.goto(&format!("{base}/studies/{id}")).await.unwrap();
    wait_for(
        c,
        "study page again",
        "return document.querySelectorAll('#study-results tbody tr a').length === 8;",
    )
    .await;
    c.find(Locator::Css("#study-results tbody tr a"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let href = wait_for(
        c,
        "job page links to its study",
        "const a = document.getElementById('job-study'); return a ? a.getAttribute('href') : null;",
    )
    .await;
    assert_eq!(href, format!("/studies/{id}"));
    id
}

/// Issue 13 for studies in the browser (signed in as ann): the study page's
/// owner, tags and sanitised markdown note, edited in place; a copy-link
/// permalink; another's study read-only; the list's owner column, tag chips
/// that filter, and "mine".
async fn study_team(
    c: &Client,
    base: &str,
    shots: &Path,
    http: &reqwest::Client,
    id: &str,
    bob: &str,
) {
    println!("team: study owner, tags, note, permalink, filters");
    let mut case: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("examples/glide_baseline.json")).unwrap(),
    )
    .unwrap();
    case["solver"] = json!({"max_iterations": 3, "step_s": 0.1});
    let r = client_as(bob)
        .post(format!("{base}/v1/studies"))
        .json(&json!({
            "name": "bob's sweep", "base_case": case,
            "sweep": {"kind": "grid", "parameters": [{"path": "constraints.q_max_pa", "values": [900]}]}
        }))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 201);
    let bobs = r.json::<Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();

    c.goto(&format!("{base}/studies/{id}")).await.unwrap();
    let head = wait_for(
        c,
        "study page with owner and an editable annotations panel",
        "const o = document.getElementById('study-owner');          return o && document.getElementById('tag-input') && document.getElementById('edit-note')            ? { owner: o.textContent, del: !document.getElementById('delete-study').classList.contains('hidden') } : null;",
    )
    .await;
    assert_eq!(head, json!({"owner": "owner ann", "del": true}));
    c.find(Locator::Css("#tag-input"))
        .await
        .unwrap()
        .send_keys("qmax")
        .await
        .unwrap();
    c.find(Locator::Css("#tag-form button"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_for(
        c,
        "study tag chip shown",
        "return !!document.querySelector('#study-tags .tag[data-tag=qmax]');",
    )
    .await;
    c.find(Locator::Css("#edit-note"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    c.execute(
        "document.getElementById('note-input').value = arguments[0]; return true;",
        vec![json!("# Sweep review\n\nHead wind costs **mass** <img src=x onerror=\"window.__xss=1\">.\n\n- 550 Pa ok\n- [javascript](javascript:alert(1))")],
    )
    .await
    .unwrap();
    c.find(Locator::Css("#save-note"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let note = wait_for(
        c,
        "study note saved and rendered as sanitised markdown",
        "const n = document.getElementById('study-note');          return n && n.querySelector('h3') ? { h: n.querySelector('h3').textContent, li: n.querySelectorAll('li').length,            strong: n.querySelector('strong') && n.querySelector('strong').textContent, img: n.querySelectorAll('img').length,            js: Array.from(n.querySelectorAll('a')).filter(a => /^javascript:/i.test(a.getAttribute('href') || '')).length,            xss: window.__xss || 0 } : null;",
    )
    .await;
    assert_eq!(
        note,
        json!({"h": "Sweep review", "li": 2, "strong": "mass", "img": 0, "js": 0, "xss": 0})
    );
    let detail: Value = http
        .get(format!("{base}/v1/studies/{id}"))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(detail["tags"], json!(["qmax"]));
    assert_eq!(detail["annotation_version"], 2);
    let copied = c
        .execute(
            "return document.getElementById('copy-link').dataset.url;",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(copied, format!("{base}/studies/{id}"));
    screenshot(c, shots, "study-annotated.png").await;

    // Bob's study: readable, not editable by ann.
    c.goto(&format!("{base}/studies/{bobs}")).await.unwrap();
    let ro = wait_for(
        c,
        "another's study is read-only",
        "const o = document.getElementById('study-owner'); const n = document.getElementById('study-note');          return o && n ? { owner: o.textContent, tag_input: !!document.getElementById('tag-input'),            edit: !!document.getElementById('edit-note'),            del: !document.getElementById('delete-study').classList.contains('hidden'),            cancel: !document.getElementById('cancel-study').classList.contains('hidden') } : null;",
    )
    .await;
    assert_eq!(
        ro,
        json!({"owner": "owner bob", "tag_input": false, "edit": false, "del": false, "cancel": false})
    );

    // The list: owners, tag chips that filter, "mine".
    c.goto(&format!("{base}/studies")).await.unwrap();
    let owners = wait_for(
        c,
        "studies list with owners",
        "const o = Array.from(document.querySelectorAll('#studies-body tr[data-id] td.owner')).map(t => t.textContent);          return o.length === 3 ? o : null;",
    )
    .await;
    assert_eq!(owners, json!(["bob", "ann", "ann"]));
    c.find(Locator::Css(&format!(
        "#studies-body tr[data-id=\"{id}\"] .tag[data-tag=qmax] a"
    )))
    .await
    .unwrap()
    .click()
    .await
    .unwrap();
    let rows = wait_for(
        c,
        "studies filtered by tag",
        "const rows = Array.from(document.querySelectorAll('#studies-body tr[data-id]')).map(r => r.dataset.id);          return location.search === '?tag=qmax' && rows.length === 1 ? rows : null;",
    )
    .await;
    assert_eq!(rows, json!([id]));
    let copied = c
        .execute(
            "return document.getElementById('copy-link').dataset.url;",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(copied, format!("{base}/studies?tag=qmax"));
    screenshot(c, shots, "studies-tag-filter.png").await;
    c.goto(&format!("{base}/studies")).await.unwrap();
    wait_for(
        c,
        "studies list",
        "return document.querySelectorAll('#studies-body tr[data-id]').length === 3;",
    )
    .await;
    c.find(Locator::Css("#filter-mine"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let mine = wait_for(
        c,
        "mine: ann's studies only",
        "const o = Array.from(document.querySelectorAll('#studies-body tr[data-id] td.owner')).map(t => t.textContent);          return location.search === '?owner=ann' && o.length === 2 && o.every(x => x === 'ann') ? o : null;",
    )
    .await;
    assert_eq!(mine, json!(["ann", "ann"]));
    screenshot(c, shots, "studies-mine.png").await;
}
