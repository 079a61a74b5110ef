//! The dashboard in a real browser: Debian's chromium driven by
//! chromedriver through fantoccini, against the real `edlopt serve` binary.
//!
//! Ignored by a plain `cargo test` (it needs chromium and chromedriver);
//! `.ci/browser-test.sh` installs them and runs
//! `cargo test --test integration dashboard_browser:: -- --ignored --nocapture`.
//!
//! One test per page or flow, each with its own server (fresh database,
//! auth on), chromedriver and browser profile ([`Session`]), so a failure
//! names its page and leaves `failure-{test}.png`. Screenshots of every page
//! at 1400 and 800 px go to `screenshots/` (or `$EDLOPT_SCREENSHOTS`).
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

/// The widths every page is shot at (issue 16: usable at 800 px and wide).
const SHOT_WIDTHS: [u32; 2] = [1400, 800];

/// Elements wider than the page (outside the tables that scroll on their
/// own): what makes a page overflow sideways.
const OVERFLOW_JS: &str = r#"
const w = document.documentElement.clientWidth;
if (document.documentElement.scrollWidth <= w + 1) return [];
return Array.from(document.querySelectorAll('body *'))
  .filter(e => !e.closest('.table-scroll') && e.getBoundingClientRect().right > w + 1)
  .slice(0, 5).map(e => e.tagName + '.' + e.className + ' ' + Math.round(e.getBoundingClientRect().right));
"#;

/// The jobs table against its panel (null on pages without one): the table
/// must fit, with no scrolling inside the panel either (issue 16: at 800 px
/// the Tags column used to scroll out of view).
const JOBS_TABLE_FIT_JS: &str = r#"
const t = document.getElementById('jobs-table');
if (!t) return null;
const box = t.parentElement;
const right = box.getBoundingClientRect().right;
const out = Array.from(t.querySelectorAll('th, td'))
  .filter(e => e.getBoundingClientRect().right > right + 1)
  .slice(0, 3).map(e => e.tagName + '.' + e.className + ' ' + Math.round(e.getBoundingClientRect().right));
return { table: t.scrollWidth, box: box.clientWidth, box_scroll: box.scrollWidth, out,
         rows: t.querySelectorAll('tbody tr[data-id]').length };
"#;

/// Screenshot the whole page as `{name}-1400.png` and `{name}-800.png`; at
/// each width the page must not overflow sideways, and a jobs table must
/// fit its panel.
async fn screenshot(c: &Client, dir: &Path, name: &str) {
    for width in SHOT_WIDTHS {
        let _ = c.set_window_size(width, 1000).await;
        // Figures re-lay themselves out on resize.
        tokio::time::sleep(Duration::from_millis(500)).await;
        let wide = c
            .execute(OVERFLOW_JS, vec![])
            .await
            .expect("overflow check");
        assert_eq!(
            wide,
            json!([]),
            "{name} at {width} px overflows sideways: {wide}"
        );
        let fit = c
            .execute(JOBS_TABLE_FIT_JS, vec![])
            .await
            .expect("jobs table check");
        if !fit.is_null() {
            let n = |k: &str| fit[k].as_u64().unwrap_or(u64::MAX);
            assert!(
                n("table") <= n("box") && n("box_scroll") <= n("box") && fit["out"] == json!([]),
                "{name} at {width} px: the jobs table is wider than its panel: {fit}"
            );
            println!("  {name} at {width} px: jobs table {fit}");
        }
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
            .clamp(700, 9000) as u32;
        let _ = c.set_window_size(width, h + 90).await;
        // From the top: an earlier step may have scrolled a figure into view.
        let _ = c
            .execute("window.scrollTo(0, 0); return true;", vec![])
            .await;
        tokio::time::sleep(Duration::from_millis(400)).await;
        let png = c.screenshot().await.expect("screenshot");
        let path = dir.join(format!("{name}-{width}.png"));
        std::fs::write(&path, png).expect("write screenshot");
        println!("  screenshot: {}", path.display());
    }
    let _ = c.set_window_size(1440, 1000).await;
    tokio::time::sleep(Duration::from_millis(300)).await;
}

/// Every interactive figure (`.chart[data-figure]`, uPlot): what it holds
/// (points, series, marks), how many canvas pixels carry each series'
/// colour (drawn data, not an empty frame), legend rows and whether uPlot's
/// CSSOM styles took (a legend marker with its series colour).
const CHARTS_JS: &str = r#"
return Array.from(document.querySelectorAll('.chart[data-figure]')).map(b => {
  const cv = b.querySelector('canvas');
  const colors = JSON.parse(b.dataset.colors || '[]');
  let hits = [];
  if (cv && cv.width) {
    const d = cv.getContext('2d').getImageData(0, 0, cv.width, cv.height).data;
    hits = colors.map(hex => {
      const r = parseInt(hex.slice(1, 3), 16), g = parseInt(hex.slice(3, 5), 16), bl = parseInt(hex.slice(5, 7), 16);
      let n = 0;
      for (let i = 0; i < d.length; i += 4)
        if (d[i + 3] > 200 && Math.abs(d[i] - r) < 40 && Math.abs(d[i + 1] - g) < 40 && Math.abs(d[i + 2] - bl) < 40) n++;
      return n;
    });
  }
  const marker = b.querySelector('.u-legend .u-series:nth-child(2) .u-marker');
  return { figure: b.dataset.figure, state: b.dataset.state, points: +b.dataset.points || 0, series: +b.dataset.series || 0, hits,
           marks: JSON.parse(b.dataset.marks || '{}'),
           legend: b.querySelectorAll('.u-legend .u-series').length,
           note: (b.closest('.fig').querySelector('.fig-note') || {}).textContent || '',
           styled: !!marker && getComputedStyle(marker).borderColor !== 'rgba(0, 0, 0, 0)' && getComputedStyle(marker).borderColor !== '',
           svg: (b.closest('.fig').querySelector('a[data-export=svg]') || {}).href || null };
});
"#;

/// Every figure in `expect` is on the page, holds data, and each of its
/// series (at least `min_series`) is drawn in its colour.
fn check_charts(charts: &Value, expect: &[&str], min_series: usize) {
    let list = charts.as_array().expect("chart list");
    for fig in expect {
        let p = list
            .iter()
            .find(|p| p["figure"] == *fig)
            .unwrap_or_else(|| panic!("figure {fig} missing from the page: {charts}"));
        assert!(
            p["points"].as_u64().unwrap_or(0) > 3,
            "figure {fig} has no data: {p}"
        );
        let series = p["series"].as_u64().unwrap_or(0) as usize;
        assert!(series >= min_series, "figure {fig}: {series} series: {p}");
        let hits = p["hits"].as_array().expect("hits");
        assert_eq!(hits.len(), series, "{fig}: {p}");
        for (k, n) in hits.iter().enumerate() {
            assert!(
                n.as_u64().unwrap_or(0) > 15,
                "figure {fig}: series {k} is not drawn (pixels in its colour: {n}): {p}"
            );
        }
        assert_eq!(
            p["legend"].as_u64(),
            Some(series as u64 + 1),
            "{fig} legend: {p}"
        );
        assert_eq!(
            p["styled"], true,
            "{fig}: uPlot's styles did not apply: {p}"
        );
    }
}

/// The trajectory figures of a job page (glide) and of a comparison.
const TRAJECTORY: [&str; 13] = [
    "altitude",
    "q",
    "heat_rate",
    "load",
    "mass",
    "vx",
    "vy",
    "airspeed",
    "wind",
    "alpha",
    "mach",
    "pitch",
    "gamma",
];
/// The powered phase's figures: not shown for jobs without a powered phase
/// (all of these tests'); their server SVGs say there is none.
const POWERED_ONLY: [&str; 2] = ["throttle", "thrust_direction"];
/// JS: `p` (from [`CHARTS_JS`]) without the powered phase's figures (none expected).
const DRAWN_JS: &str = "p.filter(x => !['throttle', 'thrust_direction'].includes(x.figure))";

/// The powered phase's figures are not on the page: no empty panels.
fn check_no_powered_phase(charts: &Value) {
    // A figure no job on the page can draw is not shown: no empty panels.
    let list = charts.as_array().expect("chart list");
    for fig in POWERED_ONLY {
        assert!(
            !list.iter().any(|p| p["figure"] == fig),
            "{fig}: an empty panel on a page without a powered phase: {charts}"
        );
    }
}

/// The convergence figures of a glide job page.
const CONVERGENCE: [&str; 4] = ["cost", "psi", "cone", "step"];

/// The server-drawn SVG each figure's *SVG* export opens (issue 16: every
/// figure has one), by figure id: vx and vy share the two-panel `velocity`
/// figure, D0 and t_s1 (`chute`, `d0`, `ts`) the `chute` one, and a job's
/// cost, |ψ| and Γ the `convergence` one.
fn svg_slug(figure: &str) -> &str {
    match figure {
        "vx" | "vy" => "velocity",
        "d0" | "ts" => "chute",
        "cost" | "psi" | "gamma-conv" => "convergence",
        other => other,
    }
}

/// Every figure in `charts` links the server SVG `{prefix}{slug}.svg`
/// (`None` where the page must offer none), and every linked SVG loads: an
/// SVG document with at least one polyline of data (the powered phase's
/// figures of these jobs, none of which flies one: a message saying so).
async fn check_svg_links(http: &reqwest::Client, charts: &Value, prefix: &str, without: &[&str]) {
    let mut fetched: Vec<String> = Vec::new();
    for p in charts.as_array().unwrap() {
        let fig = p["figure"].as_str().unwrap();
        if without.contains(&fig) {
            assert!(p["svg"].is_null(), "{fig} offers an SVG it has not: {p}");
            continue;
        }
        let url = p["svg"]
            .as_str()
            .unwrap_or_else(|| panic!("{fig} has no SVG export: {p}"));
        let want = format!("{prefix}{}.svg", svg_slug(fig));
        assert!(url.contains(&want), "{fig} links {url}, not {want}");
        if fetched.iter().any(|u| u == url) {
            continue;
        }
        let r = http.get(url).send().await.unwrap();
        assert_eq!(r.status().as_u16(), 200, "{url}");
        let ct = r
            .headers()
            .get("content-type")
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_string();
        assert!(ct.starts_with("image/svg+xml"), "{url}: {ct}");
        let body = r.text().await.unwrap();
        assert!(
            body.starts_with("<svg") && body.trim_end().ends_with("</svg>"),
            "{url}"
        );
        let data = body.split("<polyline").skip(1).any(|l| {
            l.split("points=\"")
                .nth(1)
                .map(|s| s[..s.find('"').unwrap_or(0)].split_whitespace().count() >= 3)
                .unwrap_or(false)
        });
        if POWERED_ONLY.contains(&fig) {
            assert!(
                !data && body.contains("no powered phase in"),
                "{url}: {body}"
            );
        } else {
            assert!(data, "{url}: no data drawn");
        }
        fetched.push(url.to_string());
    }
    println!("  {} server SVGs linked and loaded", fetched.len());
}

/// One browser test's world: its own server (fresh database, auth on),
/// chromedriver and chromium profile, tokens for ann and bob (editors), and
/// ann's API client. Each test starts one, so a failure names its page and
/// no test depends on another's jobs.
struct Session {
    c: Client,
    base: String,
    shots: PathBuf,
    http: reqwest::Client,
    ann: String,
    bob: String,
    _driver: Guard,
    _server: Guard,
    _tmp: tempfile::TempDir,
}

impl Session {
    async fn start() -> Session {
        let tmp = tempfile::tempdir().expect("temp dir");
        let shots = std::env::var("EDLOPT_SCREENSHOTS")
            .map(PathBuf::from)
            .unwrap_or_else(|_| root().join("screenshots"));
        std::fs::create_dir_all(&shots).expect("screenshot dir");
        let db = tmp.path().join("edlopt.db");
        let ann = create_token(&db, "ann", "editor");
        let bob = create_token(&db, "bob", "editor");
        let (server, base) = start_server(tmp.path());
        println!("server at {base}");
        let (driver, driver_url) = start_chromedriver().await;
        let c = connect(&driver_url, &tmp.path().join("profile")).await;
        Session {
            c,
            base,
            shots,
            http: client_as(&ann),
            ann,
            bob,
            _driver: driver,
            _server: server,
            _tmp: tmp,
        }
    }

    /// Sign ann in through the sign-in link (the token in the fragment).
    async fn sign_in(&self) {
        self.c
            .goto(&format!("{}/signin#token={}", self.base, self.ann))
            .await
            .expect("open the sign-in link");
        wait_for(&self.c, "signed in as ann",
            "const w = document.getElementById('whoami'); return location.pathname === '/' && w && w.textContent.includes('ann');").await;
    }
}

/// The end of a test: on a failure a screenshot `failure-{name}.png` of
/// where it stopped; the browser session closed either way.
async fn finish(s: Session, name: &str, outcome: std::thread::Result<()>) {
    if outcome.is_err()
        && let Ok(png) = s.c.screenshot().await
    {
        let _ = std::fs::write(s.shots.join(format!("failure-{name}.png")), png);
    }
    let _ = s.c.clone().close().await;
    if let Err(panic) = outcome {
        std::panic::resume_unwind(panic);
    }
    println!("{name} passed; screenshots in {}", s.shots.display());
}

/// A browser test: one flow, named after its page.
macro_rules! browser_test {
    ($name:ident, $signed_in:expr, $flow:ident) => {
        #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
        #[ignore = "needs chromium and chromedriver: run .ci/browser-test.sh"]
        async fn $name() {
            let s = Session::start().await;
            if $signed_in {
                s.sign_in().await;
            }
            let outcome = AssertUnwindSafe($flow(&s)).catch_unwind().await;
            finish(s, stringify!($name), outcome).await;
        }
    };
}

browser_test!(sign_in_page, false, sign_in_flow);
browser_test!(submit_and_jobs_list_live, true, submit_and_list_flow);
browser_test!(job_page, true, job_page_flow);
browser_test!(coupled_job_page, true, coupled_job_flow);
browser_test!(out_of_model_job_page, true, out_of_model_flow);
browser_test!(compare_page, true, compare_flow);
browser_test!(running_job_live_and_cancel, true, long_job_flow);
browser_test!(submit_form, true, submit_form_flow);
browser_test!(studies_pages, true, study_pages_flow);
browser_test!(team_pages, true, team_flow);
browser_test!(sign_in_link_in_a_tab_on_signin, false, sign_in_link_flow);
browser_test!(table_6_3_study_jobs_list_and_compare, true, table_6_3_flow);
browser_test!(presolved_job_convergence, true, presolved_job_flow);
browser_test!(entry_3dof_pages, true, entry_3dof_flow);

/// The trajectory figures of a 3-DOF job page (the Shuttle's exponential
/// atmosphere has no temperature: no Mach).
const ENTRY_TRAJECTORY: [&str; 9] = [
    "ground_track",
    "altitude_speed",
    "bank",
    "alpha",
    "heat_rate",
    "heat_load",
    "q",
    "load",
    "gamma",
];
/// The convergence figures of a 3-DOF job page.
const ENTRY_CONVERGENCE: [&str; 3] = ["cost", "psi", "step"];

/// [`CHARTS_JS`] over the figures inside `#{container}` only.
fn charts_in(container: &str) -> String {
    CHARTS_JS.replace(
        "document.querySelectorAll('.chart[data-figure]')",
        &format!("document.querySelectorAll('#{container} .chart[data-figure]')"),
    )
}

/// 3-DOF jobs: one submitted through the form (the Shuttle example loaded
/// into it), its job page (the figures drawn with data and bounds, the
/// final state against its targets, the re-flight's verdict), the jobs
/// list's problem kind, and a comparison of two 3-DOF jobs with a planar
/// one (overlaid by kind, the others named as not overlaid).
async fn entry_3dof_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    let mut hot = example_case("shuttle_max_crossrange_heating");
    hot["name"] = json!("shuttle, heating-limited");
    let id_hot = submit(http, base, &hot).await;
    let mut glide = example_case("glide_baseline");
    glide["name"] = json!("a glide");
    glide["solver"] = json!({"max_iterations": 20});
    let id_glide = submit(http, base, &glide).await;

    // The submit form takes a 3-DOF case: the example loaded, its own
    // fields shown (objective, stop), submitted, its job page opened.
    c.goto(&format!("{base}/submit")).await.unwrap();
    wait_for(
        c,
        "the 3-DOF example in the form",
        "const sel = document.getElementById('example');          if (!sel || !Array.from(sel.options).some(o => o.value === 'shuttle_max_crossrange')) return null;          sel.value = 'shuttle_max_crossrange'; sel.dispatchEvent(new Event('change'));          const p = document.getElementById('case-fields'); return p && p.dataset.kind === 'entry_3dof';",
    )
    .await;
    let fields = c
        .execute(
            "const v = (f) => { const e = document.querySelector(`#case-fields [data-field=\"${f}\"]:not(:disabled)`);                return e && !e.closest('label').classList.contains('hidden') ? e.value : null; };              return { objective: v('objective'), stop: v('stop'), node: v('controls.node_interval_s'), wind: v('wind.profile') };",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(fields["objective"], "max_final_latitude", "{fields}");
    assert_eq!(fields["stop"], "speed_mps", "{fields}");
    let node = example_case("shuttle_max_crossrange")["controls"]["node_interval_s"].clone();
    assert_eq!(
        fields["node"].as_str().and_then(|v| v.parse::<f64>().ok()),
        node.as_f64(),
        "{fields}"
    );
    assert!(
        fields["wind"].is_null(),
        "a planar field shown for a 3-DOF case: {fields}"
    );
    c.find(Locator::Css("#submit-case"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let at = wait_for(
        c,
        "the submitted 3-DOF job's page",
        "return location.pathname.startsWith('/jobs/') ? location.pathname.slice(6) : null;",
    )
    .await;
    let id_plain = at.as_str().unwrap().to_string();
    assert_eq!(wait_terminal(http, base, &id_plain).await, "converged");
    assert_eq!(wait_terminal(http, base, &id_hot).await, "converged");
    wait_terminal(http, base, &id_glide).await;

    // The jobs list names the problem (and marks 3-DOF jobs by their name).
    c.goto(&format!("{base}/")).await.unwrap();
    let row = wait_for(
        c,
        "3-DOF job listed with its kind",
        &format!(
            "const r = document.querySelector(\"#jobs-body tr[data-id='{id_hot}']\");              return r ? {{ problem: r.cells[2].textContent, mark: !!r.querySelector('.kind-3dof') }} : null;"
        ),
    )
    .await;
    assert_eq!(row, json!({"problem": "entry_3dof", "mark": true}));

    // The job page of the heating-limited case.
    c.goto(&format!("{base}/jobs/{id_hot}")).await.unwrap();
    let mut expect: Vec<&str> = ENTRY_CONVERGENCE.to_vec();
    expect.extend(ENTRY_TRAJECTORY);
    let charts = wait_for(
        c,
        "every 3-DOF figure drawn",
        &format!(
            "if (document.getElementById('app').dataset.final !== '1') return null;              const p = (function() {{ {CHARTS_JS} }})();              return p.length === {} && p.every(x => x.hits.length && x.hits.every(n => n > 15)) ? p : null;",
            expect.len()
        ),
    )
    .await;
    check_charts(&charts, &expect, 1);
    let by_id = |id: &str| {
        charts
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["figure"] == id)
            .cloned()
            .unwrap()
    };
    let result = fetch_json(http, &format!("{base}/v1/jobs/{id_hot}/result")).await;
    let n = result["trajectory"]["t_s"].as_array().unwrap().len() as u64;
    for f in ["bank", "alpha", "heat_rate", "q"] {
        assert_eq!(by_id(f)["points"], n, "{f}: every node of the trajectory");
    }
    assert_eq!(by_id("bank")["marks"]["hlines"], 2, "bank bounds");
    assert_eq!(by_id("heat_rate")["marks"]["hlines"], 1, "heat-rate bound");
    assert_eq!(
        by_id("altitude_speed")["marks"]["boxes"],
        1,
        "terminal target"
    );
    check_svg_links(http, &charts, &format!("/dashboard/plots/{id_hot}/"), &[]).await;
    let panel = c
        .execute(
            "const t = document.getElementById('final-state'); const r = document.getElementById('reflight');              return { rows: t.querySelectorAll('tbody tr').length,                met: Array.from(t.querySelectorAll('tbody tr')).map(tr => [tr.dataset.field, tr.dataset.met]),                meets: r.dataset.meets, reflight: r.textContent, objective: document.getElementById('objective-value').textContent,                reason: document.getElementById('stop-reason').textContent,                warm: document.getElementById('warm-start').classList.contains('hidden'),                csv: Array.from(document.querySelectorAll('#downloads a:not(.hidden)')).map(a => a.getAttribute('href')) };",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(panel["rows"], 6, "{panel}");
    let met = |f: &str| {
        panel["met"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m[0] == f)
            .map(|m| m[1].clone())
    };
    assert_eq!(met("altitude_m"), Some(json!("true")), "{panel}");
    assert_eq!(met("flight_path_deg"), Some(json!("true")), "{panel}");
    assert_eq!(
        panel["meets"],
        json!(
            result["reflight"]["meets_constraints"]
                .as_bool()
                .unwrap()
                .to_string()
        ),
        "{panel}"
    );
    let half_step = result["reflight"]["step_s"].as_f64().unwrap();
    assert!(
        panel["reflight"]
            .as_str()
            .unwrap()
            .contains(&format!("Re-flown at {half_step} s")),
        "{panel}"
    );
    let lat = result["objective_value"].as_f64().unwrap();
    assert_eq!(panel["objective"], json!(format!("{lat:.4}")), "{panel}");
    assert!(
        lat > 30.0 && lat < 31.0,
        "heating-limited crossrange {lat}°"
    );
    assert_eq!(panel["reason"], result["stop_reason"], "{panel}");
    assert_eq!(panel["warm"], true, "no warm start from a 3-DOF job");
    assert!(
        !panel["csv"]
            .as_array()
            .unwrap()
            .iter()
            .any(|h| h.as_str().unwrap_or("").ends_with("/trajectory")),
        "the planar trajectory CSV offered: {panel}"
    );
    screenshot(c, shots, "job-3dof").await;

    // Compare the two 3-DOF jobs with the glide: each kind on its own figures.
    c.goto(&format!(
        "{base}/compare?jobs={id_hot},{id_plain},{id_glide}"
    ))
    .await
    .unwrap();
    let entry = wait_for(
        c,
        "3-DOF compare figures drawn",
        &format!(
            "if (document.getElementById('app').dataset.final !== '1') return null;              const p = (function() {{ {} }})();              return p.length >= {} && p.every(x => x.points > 0 && x.hits.length && x.hits.every(n => n > 15)) ? p : null;",
            charts_in("figures-3dof"),
            ENTRY_TRAJECTORY.len()
        ),
    )
    .await;
    check_charts(&entry, &ENTRY_TRAJECTORY, 2);
    for p in entry.as_array().unwrap() {
        assert_eq!(p["series"], 2, "the glide is on a 3-DOF figure: {p}");
        assert!(
            p["svg"].as_str().unwrap_or("").contains("kind=entry_3dof"),
            "{p}"
        );
    }
    check_svg_links(http, &entry, "/dashboard/compare/", &[]).await;
    let planar = c
        .execute(
            &format!("return (function() {{ {} }})();", charts_in("figures")),
            vec![],
        )
        .await
        .unwrap();
    // One quantity per figure: one series each, the glide's (the 3-DOF
    // jobs would add theirs).
    let one_quantity = ["altitude", "q", "alpha", "mach", "gamma"];
    check_charts(&planar, &one_quantity, 1);
    for p in planar.as_array().unwrap() {
        if one_quantity.contains(&p["figure"].as_str().unwrap_or("")) {
            assert_eq!(p["series"], 1, "a 3-DOF job is on a planar figure: {p}");
        }
    }
    let notice = c
        .execute(
            "const n = document.getElementById('kinds-notice'); return n ? n.textContent : null;",
            vec![],
        )
        .await
        .unwrap();
    let notice = notice.as_str().unwrap_or("");
    assert!(
        notice.contains("not overlaid there: a glide")
            && notice.contains("not overlaid there: shuttle, heating-limited"),
        "{notice}"
    );
    let rows = c
        .execute(
            "const t = document.getElementById('compare-table');              const row = (l) => Array.from(t.querySelectorAll(`tr[data-row=\"${l}\"] td`)).map(td => td.textContent);              return { reflight: row('re-flight at half step'), latitude: row('final latitude (deg)'), mass: row('total mass (kg)') };",
            vec![],
        )
        .await
        .unwrap();
    assert!(
        rows["reflight"][0]
            .as_str()
            .unwrap()
            .contains("meets constraints")
            || rows["reflight"][0]
                .as_str()
                .unwrap()
                .contains("does not meet"),
        "{rows}"
    );
    assert!(
        rows["latitude"][0].as_str().unwrap().starts_with("30."),
        "{rows}"
    );
    assert_eq!(rows["mass"].as_array().unwrap().len(), 3, "{rows}");
    screenshot(c, shots, "compare-3dof").await;
}

/// A pre-solved job (the coupled baseline at its own 0.025 s): its
/// convergence figures show the pre-solve iterations, not one dot, with
/// each pre-solve stage a labelled band.
async fn presolved_job_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    let mut case: Value = example_case("glide_parachute_baseline");
    case["name"] = json!("coupled baseline, pre-solved");
    let id = submit(http, base, &case).await;
    wait_terminal(http, base, &id).await;
    let job = fetch_json(http, &format!("{base}/v1/jobs/{id}")).await;
    let presolve = job["result_summary"]["presolve_iterations"]
        .as_u64()
        .unwrap_or(0);
    assert!(presolve > 50, "a pre-solved job: {job}");
    c.goto(&format!("{base}/jobs/{id}")).await.unwrap();
    let charts = wait_for(
        c,
        "convergence figures with the pre-solve iterations",
        &format!(
            "if (document.getElementById('app').dataset.final !== '1') return null; \
             const p = (function() {{ {CHARTS_JS} }})(); \
             const cost = p.find(x => x.figure === 'cost'); \
             return cost && cost.points > 1 && cost.hits.every(n => n > 15) ? p : null;"
        ),
    )
    .await;
    let cost = charts
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["figure"] == "cost")
        .unwrap();
    let points = cost["points"].as_u64().unwrap();
    assert!(points > presolve, "every pre-solve iteration drawn: {cost}");
    assert!(
        cost["marks"]["bands"].as_u64().unwrap_or(0) >= 2,
        "the pre-solve stages banded (0.1 s and 0.05 s): {cost}"
    );
    let note = cost["note"].as_str().unwrap_or("");
    assert!(
        note.contains("pre-solve stages (pre-solve 0.1 s, pre-solve 0.05 s)"),
        "the bands named: {note}"
    );
    screenshot(c, shots, "job-presolved").await;
}

/// The sign-in link opened in a tab already on `/signin`: only the fragment
/// changes (no page load), and it still signs in and leaves the address.
async fn sign_in_link_flow(s: &Session) {
    let c = &s.c;
    c.goto(&format!("{}/signin", s.base))
        .await
        .expect("open /signin");
    wait_for(
        c,
        "the sign-in page",
        "return !!document.getElementById('signin-token');",
    )
    .await;
    c.execute(
        "location.hash = '#token=' + arguments[0]; return true;",
        vec![json!(s.ann)],
    )
    .await
    .unwrap();
    wait_for(
        c,
        "signed in from the link in the same tab",
        "const w = document.getElementById('whoami'); \
         return location.pathname === '/' && w && w.textContent.includes('ann');",
    )
    .await;
    let url = c.current_url().await.unwrap();
    assert!(
        !url.as_str().contains("token"),
        "the token stays in the address: {url}"
    );
    screenshot(c, &s.shots, "signin-link").await;
}

/// A study, through the API, finished (it may take minutes).
async fn wait_study(http: &reqwest::Client, base: &str, id: &str, limit: Duration) -> Value {
    let t0 = Instant::now();
    loop {
        let v = fetch_json(http, &format!("{base}/v1/studies/{id}")).await;
        if matches!(v["status"].as_str(), Some("finished" | "cancelled")) {
            return v;
        }
        assert!(
            t0.elapsed() < limit,
            "study {id} not finished after {limit:?}: {v}"
        );
        tokio::time::sleep(Duration::from_millis(500)).await;
    }
}

/// The thesis' Table 6-3 study (coupled, Qmax 100 kPa (no bound), 1000 to
/// 400 Pa, chained) and the coupled baseline: the study's mass figure reads
/// 400-1000 Pa across most of its width with the no-bound point drawn
/// apart, its results scroll in their own box and link every attempt; the
/// jobs list hides the study's points until asked and then names them
/// short; Compare of the baseline (0 main iterations after its pre-solve)
/// and the Qmax 600 point draws every figure with both.
async fn table_6_3_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    let study: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("examples/study_table_6_3.json")).unwrap(),
    )
    .unwrap();
    let r = http
        .post(format!("{base}/v1/studies"))
        .json(&study)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 201);
    let sid = r.json::<Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    let baseline = submit(http, base, &example_case("glide_parachute_baseline")).await;
    let st = wait_study(http, base, &sid, Duration::from_secs(900)).await;
    assert_eq!(wait_terminal(http, base, &baseline).await, "converged");
    let point = |q: u64| {
        st["points"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["values"]["constraints.q_max_pa"] == q)
            .unwrap_or_else(|| panic!("no {q} Pa point: {st}"))
            .clone()
    };
    let p600 = point(600)["job_id"].as_str().unwrap().to_string();

    println!("study page");
    c.goto(&format!("{base}/studies/{sid}")).await.unwrap();
    let mass = wait_for(
        c,
        "the study's mass figure",
        "const b = document.querySelector('.chart[data-figure=\"study-mass\"]'); \
         if (!b || !b.querySelector('canvas') || !b.dataset.xMin) return null; \
         return { min: +b.dataset.xMin, max: +b.dataset.xMax, points: +b.dataset.points, \
                  marks: JSON.parse(b.dataset.marks), \
                  note: b.closest('.fig').querySelector('.fig-note').textContent };",
    )
    .await;
    let (lo, hi) = (mass["min"].as_f64().unwrap(), mass["max"].as_f64().unwrap());
    assert!(
        lo <= 400.0 && hi >= 1000.0,
        "the 400-1000 Pa points are in view: {mass}"
    );
    assert!(
        (1000.0 - 400.0) / (hi - lo) >= 0.5,
        "400-1000 Pa across at least half the width: {mass}"
    );
    assert_eq!(mass["points"], 4, "{mass}");
    assert_eq!(
        mass["marks"]["hlines"], 1,
        "the no-bound point drawn apart: {mass}"
    );
    assert!(
        mass["note"].as_str().unwrap().contains("no bound"),
        "{mass}"
    );
    let table = c
        .execute(
            "const box = document.getElementById('study-results-box'); \
             return { overflow: getComputedStyle(box).overflowX, \
                      attempts: Array.from(document.querySelectorAll('#study-results td.attempts')).map(td => td.querySelectorAll('a').length) };",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(table["overflow"], "auto", "{table}");
    for (k, p) in st["points"].as_array().unwrap().iter().enumerate() {
        let n = p["attempt_job_ids"].as_array().map_or(0, Vec::len);
        assert!(n >= 1, "{p}");
        assert_eq!(
            table["attempts"][k], n,
            "point {k}: every attempt linked: {table}"
        );
    }
    screenshot(c, shots, "study-table-6-3").await;

    println!("jobs list, study points");
    c.goto(&format!("{base}/")).await.unwrap();
    wait_for(
        c,
        "jobs table loaded",
        "return document.getElementById('app').dataset.loaded === '1';",
    )
    .await;
    let listed =
        |id: &str| format!("return !!document.querySelector(\"#jobs-body tr[data-id='{id}']\");");
    assert_eq!(c.execute(&listed(&baseline), vec![]).await.unwrap(), true);
    assert_eq!(
        c.execute(&listed(&p600), vec![]).await.unwrap(),
        false,
        "study points are hidden by default"
    );
    c.find(Locator::Css("#filter-hide-points"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let name = wait_for(
        c,
        "the study point listed with its short name",
        &format!(
            "const a = document.querySelector(\"#jobs-body tr[data-id='{p600}'] td.name a\"); \
             return a && a.textContent.startsWith('Qmax 600 Pa · ') ? a.textContent : null;"
        ),
    )
    .await;
    assert!(name.as_str().unwrap().contains("Table 6-3"), "{name}");
    screenshot(c, shots, "jobs-study-points").await;

    println!("compare the baseline and the Qmax 600 point");
    c.goto(&format!("{base}/compare?jobs={baseline},{p600}"))
        .await
        .unwrap();
    let charts = wait_for(
        c,
        "compare figures drawn with both jobs",
        &format!(
            "if (document.getElementById('app').dataset.final !== '1') return null; \
             const p = (function() {{ {CHARTS_JS} }})(); \
             return p.length >= {} && p.every(x => x.points > 0 && x.hits.length === 2 && x.hits.every(n => n > 15)) ? p : null;",
            TRAJECTORY.len()
        ),
    )
    .await;
    check_charts(&charts, &TRAJECTORY, 2);
    check_no_powered_phase(&charts);
    let page = c
        .execute(
            "return { off: document.querySelectorAll('#compare-chips .chip-off').length, \
                      chips: document.getElementById('compare-chips').textContent };",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(page["off"], 0, "a job left out: {page}");
    assert!(
        page["chips"]
            .as_str()
            .unwrap()
            .contains("Qmax 600 Pa · Table 6-3"),
        "{page}"
    );
    screenshot(c, shots, "compare-coupled").await;
}

/// The glide baseline (job A), through the API, finished.
async fn job_a(s: &Session) -> String {
    let id = submit(&s.http, &s.base, &example_case("glide_baseline")).await;
    assert_eq!(wait_terminal(&s.http, &s.base, &id).await, "converged");
    id
}

/// The 100 % head-wind glide (job B), through the API, finished with a result.
async fn job_b(s: &Session) -> String {
    let id = submit(&s.http, &s.base, &example_case("glide_head_least_100")).await;
    wait_terminal(&s.http, &s.base, &id).await;
    id
}

/// Signed out, the dashboard sends you to sign in; a wrong token is refused; a pasted one signs you in with an HttpOnly session.
async fn sign_in_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    let ann = s.ann.as_str();
    let _ = (http, shots);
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
}

/// The jobs view open in one tab while a job is submitted from a file in another: it appears and converges without a reload; so does a second job by someone else.
async fn submit_and_list_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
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
    screenshot(c, shots, "submit-invalid").await;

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
    screenshot(c, shots, "jobs").await;
    // The list's sort checks read at least three finished masses (A, B, C:
    // this session's three jobs).
    let job_c = submit(http, base, &example_case("glide_qmax400")).await;
    wait_terminal(http, base, &job_c).await;
    check_jobs_list(c, &job_a, &job_b).await;
}

/// A converged job opened from the list: every figure drawn in the browser, hover, zoom, reset, exports, downloads, warm start.
async fn job_page_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    let job_a = job_a(s).await;
    c.goto(&format!("{base}/")).await.expect("open /");
    let row = format!("#jobs-body tr[data-id='{job_a}']");
    wait_for(
        c,
        "job A listed",
        &format!("return !!document.querySelector(\"{row}\");"),
    )
    .await;
    // 4. Open job A from the list: every figure drawn in the browser, with
    //    hover read-out, zoom, reset and exports; downloads offered.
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
    let mut expect: Vec<&str> = CONVERGENCE.to_vec();
    expect.extend(TRAJECTORY);
    let charts = wait_for(
        c,
        "every figure drawn",
        &format!(
            "const p = (function() {{ {CHARTS_JS} }})(); \
             return p.length === {} && {DRAWN_JS}.every(x => x.hits.length && x.hits.every(n => n > 15)) ? p : null;",
            expect.len()
        ),
    )
    .await;
    check_charts(&charts, &expect, 1);
    check_no_powered_phase(&charts);
    let by_id = |id: &str| {
        charts
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["figure"] == id)
            .cloned()
            .unwrap()
    };
    // The entry target's box on altitude vs range; the airspeed figure has
    // airspeed and ground speed; wind is drawn with the altitude beside it.
    assert_eq!(
        by_id("altitude")["marks"]["boxes"],
        1,
        "no entry target box"
    );
    assert_eq!(by_id("airspeed")["series"], 2);
    assert_eq!(by_id("wind")["series"], 2);
    // Every figure links its server-drawn SVG, which loads.
    check_svg_links(http, &charts, &format!("/dashboard/plots/{job_a}/"), &[]).await;
    interact_with_a_figure(c).await;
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
    let warm = c
        .execute(
            "const a = document.getElementById('warm-start'); return a && !a.classList.contains('hidden') ? a.getAttribute('href') : null;",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(
        warm,
        json!(format!("/submit?from={job_a}&warm=1")),
        "a converged job offers a warm start"
    );
    screenshot(c, shots, "job").await;
}

/// A coupled job (coarse step, 30 iterations): the parachute phase shaded, D0 and t_s1 per iteration, bound lines.
async fn coupled_job_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    // 4b. A coupled job (coarse step, 30 iterations): the parachute phase
    //     shaded, D0 and t_s1 per iteration.
    let mut coupled: Value = example_case("glide_parachute_baseline");
    coupled["name"] = json!("coupled, coarse step");
    coupled["solver"] = json!({"max_iterations": 30, "step_s": 0.1});
    // Never-active heat-rate and load bounds (the baseline peaks near
    // 7100 W/m^2 and 8.3 g), one per figure, drawn as bound lines.
    coupled["constraints"]["heat_rate_max_w_m2"] = json!(20000.0);
    coupled["constraints"]["load_max_parachute_g"] = json!(20.0);
    let job_d = submit(http, base, &coupled).await;
    wait_terminal(http, base, &job_d).await;
    c.goto(&format!("{base}/jobs/{job_d}")).await.unwrap();
    let charts = wait_for(
        c,
        "coupled job figures drawn",
        &format!(
            "if (document.getElementById('app').dataset.final !== '1') return null; \
             const p = (function() {{ {CHARTS_JS} }})(); \
             return p.some(x => x.figure === 'chute') && p.some(x => x.figure === 'q') \
               && {DRAWN_JS}.every(x => x.points > 0 && x.hits.length && x.hits.every(n => n > 15)) ? p : null;"
        ),
    )
    .await;
    check_charts(
        &charts,
        &[
            "chute",
            "q",
            "heat_rate",
            "load",
            "mass",
            "alpha",
            "altitude",
        ],
        1,
    );
    check_no_powered_phase(&charts);
    check_svg_links(http, &charts, &format!("/dashboard/plots/{job_d}/"), &[]).await;
    let q = charts
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["figure"] == "q")
        .unwrap();
    assert_eq!(q["marks"]["bands"], 1, "parachute phase not shaded: {q}");
    for f in ["heat_rate", "load"] {
        let p = charts
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["figure"] == f)
            .unwrap();
        assert_eq!(p["marks"]["hlines"], 1, "{f}: its one bound: {p}");
        assert_eq!(
            p["marks"]["bands"], 1,
            "{f}: parachute phase not shaded: {p}"
        );
    }
    assert_eq!(
        charts
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["figure"] == "chute")
            .unwrap()["series"],
        2,
        "D0 and t_s1 per iteration"
    );
    screenshot(c, shots, "job-coupled").await;
}

/// An out-of-model job: the reason as a notice, the design called the initial guess, no empty figure panels.
async fn out_of_model_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    // 4c. An out-of-model job (its first guess flies into the ground): the
    //     reason as a notice, the design called the initial guess, no empty
    //     figure panels.
    let mut oom: Value = example_case("glide_baseline");
    oom["name"] = json!("into the ground (out of model)");
    oom["control"] = json!({"alpha_deg": [[0.0, -20.0]]});
    // Held: at other cone angles the guess retry finds one this control flies.
    oom["design"]["fixed"] = json!(["cone_half_angle_deg"]);
    let job_oom = submit(http, base, &oom).await;
    let st = wait_terminal(http, base, &job_oom).await;
    assert_eq!(st, "out_of_model");
    c.goto(&format!("{base}/jobs/{job_oom}")).await.unwrap();
    let page = wait_for(
        c,
        "out-of-model page",
        "if (document.getElementById('app').dataset.final !== '1') return null; \
         const n = document.getElementById('end-notice'); const d = document.getElementById('design-heading'); \
         return n && d ? { notice: n.textContent, design: d.textContent, charts: document.querySelectorAll('.chart').length, \
           figs: document.querySelectorAll('#figures .fig').length, \
           conv: document.getElementById('convergence-panel').classList.contains('hidden'), \
           warm: document.getElementById('warm-start').classList.contains('hidden') } : null;",
    )
    .await;
    assert!(
        page["notice"]
            .as_str()
            .unwrap()
            .contains("Out of the model")
            && page["notice"].as_str().unwrap().contains("altitude"),
        "{page}"
    );
    assert_eq!(page["design"], "Initial guess (no iteration ran)", "{page}");
    assert_eq!(
        page["charts"], 0,
        "empty panels on an out-of-model page: {page}"
    );
    assert_eq!(page["figs"], 0, "{page}");
    assert_eq!(page["conv"], true, "{page}");
    assert_eq!(
        page["warm"], true,
        "no warm start from an out-of-model job: {page}"
    );
    screenshot(c, shots, "job-out-of-model").await;
}

/// Compare two jobs picked in the jobs view, then with an out-of-model job added: flagged, left out, never lightest.
async fn compare_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    let (job_a, job_b) = (job_a(s).await, job_b(s).await);
    let mut oom: Value = example_case("glide_baseline");
    oom["name"] = json!("into the ground (out of model)");
    oom["control"] = json!({"alpha_deg": [[0.0, -20.0]]});
    oom["design"]["fixed"] = json!(["cone_half_angle_deg"]);
    let job_oom = submit(http, base, &oom).await;
    assert_eq!(wait_terminal(http, base, &job_oom).await, "out_of_model");
    // 5. Compare A and B, picked in the jobs view, then with the
    //    out-of-model job added: it is flagged and left out, never lightest.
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
    wait_for(
        c,
        "compare page",
        "return location.pathname === '/compare' && document.getElementById('app').dataset.final === '1';",
    )
    .await;
    c.goto(&format!("{base}/compare?jobs={job_a},{job_b},{job_oom}"))
        .await
        .unwrap();
    let charts = wait_for(
        c,
        "compare figures drawn",
        &format!(
            "if (document.getElementById('app').dataset.final !== '1') return null; \
             const p = (function() {{ {CHARTS_JS} }})(); \
             return p.length >= {} && {DRAWN_JS}.every(x => x.points > 0 && x.hits.length && x.hits.every(n => n > 15)) ? p : null;",
            TRAJECTORY.len() + 5
        ),
    )
    .await;
    check_charts(&charts, &TRAJECTORY, 2);
    check_no_powered_phase(&charts);
    check_charts(&charts, &["cost", "psi", "gamma-conv", "cone", "step"], 2);
    // The overlaid SVGs, but none for cost, |ψ| and Γ: the server's
    // convergence figure is one job's.
    check_svg_links(
        http,
        &charts,
        "/dashboard/compare/",
        &["cost", "psi", "gamma-conv"],
    )
    .await;
    for p in charts.as_array().unwrap() {
        assert_eq!(p["series"], 2, "the out-of-model job is in a figure: {p}");
    }
    let table = c
        .execute(
            "const t = document.getElementById('compare-table'); \
             const row = (l) => Array.from(t.querySelectorAll(`tr[data-row=\"${l}\"] td`)); \
             return { cols: t.querySelectorAll('thead th').length, \
               excluded: t.querySelector(`thead th[data-id=\"${arguments[0]}\"]`).classList.contains('excluded'), \
               stars: row('total mass (kg)').map(td => !!td.querySelector('.best')), \
               delta: row('total mass (kg)')[1].querySelector('.delta') ? row('total mass (kg)')[1].querySelector('.delta').textContent : null, \
               entry: row('entry error ψx (m)').length, solver: row('integration step (s)').map(td => td.textContent), \
               picker: Array.from(document.querySelectorAll('#compare-picker tr[data-id]')).map(tr => tr.dataset.id) };",
            vec![json!(job_oom)],
        )
        .await
        .unwrap();
    assert_eq!(table["cols"], 4, "{table}");
    assert_eq!(table["excluded"], true, "{table}");
    assert_eq!(
        table["stars"][2], false,
        "an out-of-model job is never lightest: {table}"
    );
    assert!(
        table["delta"].is_string(),
        "no difference from the reference: {table}"
    );
    assert_eq!(table["entry"], 3, "{table}");
    assert_eq!(table["solver"][0], "0.100", "{table}");
    assert!(
        !table["picker"]
            .as_array()
            .unwrap()
            .iter()
            .any(|v| v == &json!(job_oom)),
        "the picker offers a job without a trajectory: {table}"
    );
    screenshot(c, shots, "compare").await;
}

/// A long job: live mass and max Q in the list, phase, elapsed time and growing convergence figures on its page, then cancelled from it.
async fn long_job_flow(s: &Session) {
    let (c, base, shots, http) = (&s.c, s.base.as_str(), s.shots.as_path(), &s.http);
    // 6. A long job: the jobs list shows its live mass and max Q, its page
    //    its phase and elapsed time and the convergence figures growing as
    //    iterations arrive; then the cancel button stops it.
    println!("running job, live convergence, cancel");
    let mut long: Value = example_case("glide_baseline");
    long["name"] = json!("long run (cancelled by the browser test)");
    // A fine integration step makes every iteration slow: the job runs for
    // many seconds, iteration by iteration (after a coarse first-guess solve).
    long["solver"] = json!({
        "step_s": 0.005, "max_iterations": 5000, "gamma_tolerance": 1e-300,
        "stall_cost_kg": 1e-300, "stall_iterations": 1_000_000
    });
    let job_c = submit(http, base, &long).await;
    c.goto(&format!("{base}/jobs/{job_c}")).await.unwrap();
    c.execute("window.__edloptMarker = 'job-page'; return true;", vec![])
        .await
        .unwrap();
    // Every phase shown is one of the three; watch until the cost phase.
    let mut phases: Vec<String> = Vec::new();
    let t0 = Instant::now();
    while t0.elapsed() < timeout() {
        let p = c
            .execute(
                "const e = document.querySelector('[data-stat=phase]'); return e ? e.textContent : '';",
                vec![],
            )
            .await
            .unwrap();
        let p = p.as_str().unwrap_or("").to_string();
        if !p.is_empty() && p != "–" && phases.last() != Some(&p) {
            phases.push(p.clone());
        }
        if p == "cost phase" {
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    println!("  phases shown: {phases:?}");
    assert!(
        phases
            .iter()
            .all(|p| ["first guess", "constraint phase", "cost phase"].contains(&p.as_str())),
        "{phases:?}"
    );
    assert_eq!(
        phases.last().map(String::as_str),
        Some("cost phase"),
        "{phases:?}"
    );
    let conv = "const b = document.getElementById('convergence'); \
        return b && b.querySelector('.chart') ? +b.dataset.iterations : null;";
    let n0 = wait_for(c, "live convergence figures drawn", conv).await;
    let n0 = n0.as_u64().unwrap_or(0);
    wait_for(
        c,
        "convergence figures redrawn with more iterations",
        &format!("const n = (function() {{ {conv} }})(); return n !== null && n > {n0} + 2;"),
    )
    .await;
    let points = c
        .execute(
            "return +document.querySelector('.chart[data-figure=cost]').dataset.points;",
            vec![],
        )
        .await
        .unwrap();
    assert!(
        points.as_u64().unwrap_or(0) > n0,
        "the cost figure did not grow: {points}"
    );
    // ... and its axes followed: the x range ends at the last iteration.
    let range = c
        .execute(
            "const b = document.querySelector('.chart[data-figure=cost]'); \
             return { max: +b.dataset.xMax, n: +b.dataset.points };",
            vec![],
        )
        .await
        .unwrap();
    let (xmax, n) = (range["max"].as_f64().unwrap(), range["n"].as_f64().unwrap());
    assert!(
        xmax >= n - 1.0 && xmax <= n + 1.0,
        "the live figure's x range did not follow the data: {range}"
    );
    let e1 = c
        .execute(
            "return document.querySelector('[data-stat=elapsed]').textContent;",
            vec![],
        )
        .await
        .unwrap();
    tokio::time::sleep(Duration::from_millis(1300)).await;
    let e2 = c
        .execute(
            "return document.querySelector('[data-stat=elapsed]').textContent;",
            vec![],
        )
        .await
        .unwrap();
    assert_ne!(e1, e2, "elapsed time does not tick");
    assert!(e2.as_str().unwrap_or("").ends_with(" s"), "{e2}");
    let it = wait_for(
        c,
        "iteration counter running",
        "const v = document.querySelector('[data-stat=iteration]').textContent; \
         return /^[0-9]+$/.test(v) && +v > 3 ? +v : null;",
    )
    .await;
    println!("  iteration shown: {it}, elapsed {e2}");
    screenshot(c, shots, "job-running").await;
    // The jobs list meanwhile: live mass and max Q of the running job, and
    // its phase under the status.
    c.goto(&format!("{base}/")).await.unwrap();
    let live = wait_for(
        c,
        "live mass and max Q in the jobs list",
        &format!(
            "const r = document.querySelector(\"#jobs-body tr[data-id='{job_c}']\"); \
             return r && r.dataset.status === 'running' && r.cells[8].classList.contains('live-val') \
               && r.cells[8].textContent !== '–' && r.cells[9].textContent !== '–' \
               ? {{ mass: r.cells[8].textContent, q: r.cells[9].textContent, phase: r.querySelector('.phase').textContent }} : null;"
        ),
    )
    .await;
    assert_eq!(live["phase"], "cost phase", "{live}");
    screenshot(c, shots, "jobs-live").await;
    c.goto(&format!("{base}/jobs/{job_c}")).await.unwrap();
    wait_for(
        c,
        "the running job's page again",
        "const b = document.getElementById('cancel-job'); return b && !b.classList.contains('hidden');",
    )
    .await;
    c.execute("window.__edloptMarker = 'job-page'; return true;", vec![])
        .await
        .unwrap();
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
    let cancelled = wait_for(
        c,
        "the cancelled job says so",
        "const n = document.getElementById('end-notice'); return n ? n.textContent : null;",
    )
    .await;
    assert!(
        cancelled.as_str().unwrap().contains("Cancelled"),
        "{cancelled}"
    );
    screenshot(c, shots, "job-cancelled").await;
}

/// The submit form: fields and JSON in step, invalid JSON blocked, a 422 at its field, edit-as-new and warm start.
async fn submit_form_flow(s: &Session) {
    let job_a = job_a(s).await;
    submit_form_story(&s.c, &s.base, &s.shots, &s.http, &job_a).await;
}

/// Study pages, and another editor's study: readable, not editable.
async fn study_pages_flow(s: &Session) {
    let study_id = study_pages(&s.c, &s.base, &s.shots, &s.http).await;
    study_team(&s.c, &s.base, &s.shots, &s.http, &study_id, &s.bob).await;
}

/// The team in the browser: names, tags, notes, permalinks, "mine", sign-out.
async fn team_flow(s: &Session) {
    let job_a = job_a(s).await;
    team_story(&s.c, &s.base, &s.shots, &s.http, &job_a, &s.ann, &s.bob).await;
}

/// A tag longer than the jobs table's Tags column at 800 px: shown cut, whole on hover.
const LONG_TAG: &str = "flight-readiness-review-candidate";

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
    let mut case: Value = example_case("glide_baseline");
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
            "tags": ["hostile", LONG_TAG], "version": 0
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
    screenshot(c, shots, "job-hostile-name").await;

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
    let detail: Value = fetch_json(http, &format!("{base}/v1/jobs/{job_a}")).await;
    assert_eq!(detail["tags"], json!(["baseline"]));
    assert_eq!(detail["annotation_version"], 2);
    screenshot(c, shots, "job-annotated").await;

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
    screenshot(c, shots, "jobs-tag-filter").await;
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
    // Everyone's jobs with their tags, the long one too: at 800 px the table
    // still fits its panel (checked by `screenshot`), the long tag cut with
    // its whole text in the chip's title.
    let chip = c
        .execute(
            "const a = document.querySelector(`#jobs-body .tag[data-tag=\"${arguments[0]}\"] a`); \
             return a ? { text: a.textContent, title: a.title } : null;",
            vec![json!(LONG_TAG)],
        )
        .await
        .unwrap();
    assert_eq!(chip["text"], LONG_TAG, "{chip}");
    assert!(
        chip["title"].as_str().unwrap_or("").contains(LONG_TAG),
        "{chip}"
    );
    screenshot(c, shots, "jobs-team").await;
    c.set_window_size(800, 1000).await.unwrap();
    tokio::time::sleep(Duration::from_millis(400)).await;
    let cut = c
        .execute(
            "const a = document.querySelector(`#jobs-body .tag[data-tag=\"${arguments[0]}\"] a`); \
             return { scroll: a.scrollWidth, client: a.clientWidth, ellipsis: getComputedStyle(a).textOverflow };",
            vec![json!(LONG_TAG)],
        )
        .await
        .unwrap();
    assert!(
        cut["scroll"].as_u64() > cut["client"].as_u64() && cut["ellipsis"] == "ellipsis",
        "the long tag is not cut at 800 px: {cut}"
    );
    c.set_window_size(1440, 1000).await.unwrap();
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
    screenshot(c, shots, "jobs-mine").await;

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
    screenshot(c, shots, "signin").await;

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
    screenshot(c, shots, "permalink-after-signin").await;
}

/// Study figures on the page (the interactive figures, [`CHARTS_JS`]):
/// figure, state, x values, the number of series drawn in their colour
/// (one line per value of the second parameter), and whether a threshold is
/// marked (a vertical line).
const STUDY_PLOTS_JS: &str = r#"
const figs = (function() { CHARTS_JS })();
return figs.map(f => ({ figure: f.figure, state: f.state, points: f.points,
  lines: f.hits.filter(n => n > 0).length, threshold: (f.marks.vlines || 0) > 0 }));
"#;

fn study_plots_js() -> String {
    STUDY_PLOTS_JS.replace("CHARTS_JS", CHARTS_JS)
}

/// Issue 14: a grid study's page fills in live (table and figures, one line
/// per value of the second parameter); a threshold study's figures mark the
/// threshold; a point's job page links back to its study.
async fn study_pages(c: &Client, base: &str, shots: &Path, http: &reqwest::Client) -> String {
    println!("study page");
    let mut case: Value = example_case("glide_baseline");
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
        &format!("const p = (function() {{ {} }})(); \
                  return p.length === 3 && p.every(f => f.state === 'ok' && f.points >= 4 && f.lines >= 2) ? p : null;",
            study_plots_js()),
    )
    .await;
    println!("  figures: {plots}");
    screenshot(c, shots, "study").await;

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
        &format!(
            "const p = (function() {{ {} }})(); \
                  const t = document.getElementById('study-threshold'); \
                  return p.length === 3 && p.every(f => f.state === 'ok' && f.threshold) \
                    && t && /largest succeeded 0\\.[0-9]/.test(t.textContent);",
            study_plots_js()
        ),
    )
    .await;
    screenshot(c, shots, "study-threshold").await;

    // The list shows both; a point's job page links back to its study.
    c.goto(&format!("{base}/studies")).await.unwrap();
    wait_for(
        c,
        "studies list",
        "return document.querySelectorAll('#studies-body tr[data-id]').length === 2;",
    )
    .await;
    screenshot(c, shots, "studies").await;
    c.goto(&format!("{base}/studies/{id}")).await.unwrap();
    wait_for(
        c,
        "study page again",
        "return Array.from(document.querySelectorAll('#study-results tbody tr')) \
           .filter(tr => tr.querySelector('td:not(.attempts) > a')).length === 8;",
    )
    .await;
    // The point's job link (its attempts' links follow in their own cell).
    c.find(Locator::Css(
        "#study-results tbody tr td:not(.attempts) > a",
    ))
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
    let mut case: Value = example_case("glide_baseline");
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
    let detail: Value = fetch_json(http, &format!("{base}/v1/studies/{id}")).await;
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
    screenshot(c, shots, "study-annotated").await;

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
    screenshot(c, shots, "studies-tag-filter").await;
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
    screenshot(c, shots, "studies-mine").await;
}

/// `POST /v1/jobs` as the test's editor; the new job's id.
/// A shipped example case as JSON, to edit before submitting.
fn example_case(name: &str) -> Value {
    let path = root().join(format!("examples/{name}.json"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// GET `url` and parse its JSON body.
async fn fetch_json(http: &reqwest::Client, url: &str) -> Value {
    http.get(url).send().await.unwrap().json().await.unwrap()
}

async fn submit(http: &reqwest::Client, base: &str, case: &Value) -> String {
    let r = http
        .post(format!("{base}/v1/jobs"))
        .json(case)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 201);
    r.json::<Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string()
}

/// Wait (over the API) for a job to end; its status.
async fn wait_terminal(http: &reqwest::Client, base: &str, id: &str) -> String {
    let t0 = Instant::now();
    while t0.elapsed() < timeout() {
        let j: Value = fetch_json(http, &format!("{base}/v1/jobs/{id}")).await;
        let st = j["status"].as_str().unwrap_or("").to_string();
        if st != "queued" && st != "running" {
            return st;
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    panic!("job {id} did not finish");
}

/// Hover, drag-zoom, wheel-zoom, reset and the PNG and CSV exports of the
/// dynamic-pressure figure, as a mouse would do them.
async fn interact_with_a_figure(c: &Client) {
    // uPlot ignores a mousemove without movement while dragging: the events carry some.
    const FIG: &str = "const b = document.querySelector('.chart[data-figure=q]'); \
        const over = b.querySelector('.u-over'); const r = over.getBoundingClientRect(); \
        const ev = (type, fx, fy, tgt, extra) => (tgt || over).dispatchEvent(new MouseEvent(type, \
          Object.assign({ clientX: r.left + fx * r.width, clientY: r.top + fy * r.height, movementX: 5, bubbles: true, cancelable: true, view: window, button: 0 }, extra || {}))); \
        const span = () => +b.dataset.xMax - +b.dataset.xMin;";
    c.execute(
        "document.querySelector('.chart[data-figure=q]').scrollIntoView({block: 'center'}); return true;",
        vec![],
    )
    .await
    .unwrap();
    tokio::time::sleep(Duration::from_millis(300)).await;
    c.execute(
        &format!("{FIG} ev('mouseenter', .5, .5); ev('mousemove', .5, .5); return true;"),
        vec![],
    )
    .await
    .unwrap();
    let hover = wait_for(
        c,
        "hover shows the values under the cursor",
        &format!(
            "{FIG} const v = Array.from(b.querySelectorAll('.u-legend .u-value')).map(e => e.textContent); \
             return v.length === 2 && v.every(t => /[0-9]/.test(t)) ? v : null;"
        ),
    )
    .await;
    println!("  hover read-out: {hover}");
    // A frame between the events: uPlot updates its cursor on animation frames.
    let zoom = c
        .execute_async(
            &format!(
                "{FIG} const done = arguments[arguments.length - 1]; const before = span(); \
                 const steps = [() => ev('mousedown', .3, .5), () => ev('mousemove', .45, .5), () => ev('mousemove', .6, .5), \
                   () => ev('mouseup', .6, .5, document), () => done({{ before, after: span() }})]; \
                 const next = () => {{ steps.shift()(); if (steps.length) setTimeout(next, 60); }}; next();"
            ),
            vec![],
        )
        .await
        .unwrap();
    let (before, after) = (
        zoom["before"].as_f64().unwrap(),
        zoom["after"].as_f64().unwrap(),
    );
    assert!(
        after < 0.5 * before && after > 0.0,
        "a drag did not zoom: {zoom}"
    );
    let wheel = c
        .execute_async(
            &format!(
                "{FIG} const done = arguments[arguments.length - 1]; const s0 = span(); ev('mousemove', .5, .5); \
                 setTimeout(() => {{ over.dispatchEvent(new WheelEvent('wheel', {{ deltaY: -100, clientX: r.left + r.width / 2, clientY: r.top + r.height / 2, bubbles: true, cancelable: true }})); \
                 setTimeout(() => done({{ s0, s1: span() }}), 60); }}, 60);"
            ),
            vec![],
        )
        .await
        .unwrap();
    assert!(
        wheel["s1"].as_f64().unwrap() < wheel["s0"].as_f64().unwrap(),
        "the wheel did not zoom: {wheel}"
    );
    // The rebuilt plot sets its scales a moment later (uPlot commits in a microtask).
    let reset = c
        .execute_async(
            &format!("{FIG} const done = arguments[arguments.length - 1]; \
                      b.closest('.fig').querySelector('.fig-btn').click(); setTimeout(() => done(span()), 100);"),
            vec![],
        )
        .await
        .unwrap();
    assert!(
        (reset.as_f64().unwrap() - before).abs() < 1e-6 * before.abs().max(1.0),
        "Reset did not restore the full range: {reset} vs {before}"
    );
    // Exports: catch the download link the button makes and read its blob
    // (the blob itself: the page's CSP rightly allows no fetch of blob: URLs).
    let exports = c
        .execute_async(
            "const done = arguments[arguments.length - 1]; \
             const got = []; const blobs = new Map(); const click = HTMLAnchorElement.prototype.click; const mk = URL.createObjectURL; \
             URL.createObjectURL = (b) => { const u = mk(b); blobs.set(u, b); return u; }; \
             HTMLAnchorElement.prototype.click = function () { if (this.download) got.push({ name: this.download, blob: blobs.get(this.href) }); else click.call(this); }; \
             const card = document.querySelector('.chart[data-figure=q]').closest('.fig'); \
             card.querySelector('[data-export=csv]').click(); \
             card.querySelector('[data-export=png]').click(); \
             setTimeout(async () => { try { \
               HTMLAnchorElement.prototype.click = click; URL.createObjectURL = mk; \
               const out = []; \
               for (const g of got) { const b = await g.blob.arrayBuffer(); \
                 const u8 = new Uint8Array(b); \
                 out.push({ name: g.name, bytes: u8.length, png: u8[1] === 0x50 && u8[2] === 0x4e && u8[3] === 0x47, \
                   head: new TextDecoder().decode(u8.slice(0, 60)), lines: new TextDecoder().decode(u8).split('\\n').length }); } \
               done(out); } catch (e) { done({ error: String(e), got }); } }, 400);",
            vec![],
        )
        .await
        .unwrap();
    let list = exports
        .as_array()
        .unwrap_or_else(|| panic!("exports: {exports}"));
    let csv = list
        .iter()
        .find(|e| e["name"].as_str().unwrap_or("").ends_with("-q.csv"))
        .unwrap_or_else(|| panic!("no CSV export: {exports}"));
    assert!(
        csv["head"]
            .as_str()
            .unwrap()
            .starts_with("\"time t (s), landing at 0\",\"Q (Pa)\""),
        "{csv}"
    );
    assert!(csv["lines"].as_u64().unwrap() > 100, "{csv}");
    let png = list
        .iter()
        .find(|e| e["name"].as_str().unwrap_or("").ends_with("-q.png"))
        .unwrap_or_else(|| panic!("no PNG export: {exports}"));
    assert_eq!(png["png"], true, "{png}");
    assert!(png["bytes"].as_u64().unwrap() > 5000, "{png}");
}

/// The jobs list: sortable columns (server-side), search by id prefix and
/// by case parameters, times with their zone.
async fn check_jobs_list(c: &Client, job_a: &str, job_b: &str) {
    wait_for(
        c,
        "jobs table loaded",
        "return document.getElementById('app').dataset.loaded === '1';",
    )
    .await;
    // Running jobs' live masses move while this reads: finished ones only.
    let masses = "return Array.from(document.querySelectorAll('#jobs-body tr[data-id]')) \
        .filter(r => r.dataset.status !== 'running').map(r => r.cells[8].textContent).filter(t => t !== '–').map(t => +t.replace(/,/g, ''));";
    for (click, want) in [("ascending", true), ("descending", false)] {
        c.find(Locator::Css("th[data-sort-key=mass_kg] button"))
            .await
            .unwrap()
            .click()
            .await
            .unwrap();
        let m = wait_for(
            c,
            &format!("sorted by mass, {click}"),
            &format!(
                "if (!location.search.includes('sort={}mass_kg')) return null; \
                 const th = document.querySelector('th[data-sort-key=mass_kg]'); \
                 if (th.getAttribute('aria-sort') !== '{click}') return null; \
                 const m = (function() {{ {masses} }})(); return m.length >= 3 ? m : null;",
                if want { "" } else { "-" }
            ),
        )
        .await;
        let m: Vec<f64> = m
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let sorted = m
            .windows(2)
            .all(|w| if want { w[0] <= w[1] } else { w[0] >= w[1] });
        assert!(sorted, "not sorted {click}: {m:?}");
    }
    let rows = "return Array.from(document.querySelectorAll('#jobs-body tr[data-id]')).map(r => r.dataset.id);";
    let search = |text: &str| {
        format!(
            "const s = document.getElementById('filter-name'); s.value = {}; s.dispatchEvent(new Event('input')); return true;",
            json!(text)
        )
    };
    c.execute(&search(&job_b[..8]), vec![]).await.unwrap();
    let by_id = wait_for(
        c,
        "search by id prefix",
        &format!(
            "const r = (function() {{ {rows} }})(); return location.search.includes('q=') && r.length === 1 ? r : null;"
        ),
    )
    .await;
    assert_eq!(by_id, json!([job_b]));
    // Job B is the 100 % head-wind case (least extreme profile).
    c.execute(&search("least_extreme head"), vec![])
        .await
        .unwrap();
    let by_wind = wait_for(
        c,
        "search by wind profile and direction",
        &format!(
            "const r = (function() {{ {rows} }})(); return location.search.includes('least_extreme') && r.length >= 1 ? r : null;"
        ),
    )
    .await;
    assert!(
        by_wind.as_array().unwrap().contains(&json!(job_b)),
        "{by_wind}"
    );
    assert!(
        !by_wind.as_array().unwrap().contains(&json!(job_a)),
        "{by_wind}"
    );
    c.execute(&search(""), vec![]).await.unwrap();
    wait_for(
        c,
        "search cleared: every job back",
        &format!(
            "const r = (function() {{ {rows} }})(); \
             return r.length === 3 && r.includes({a}) && r.includes({b});",
            a = json!(job_a),
            b = json!(job_b)
        ),
    )
    .await;
    let when = c
        .execute(
            "return document.querySelector('#jobs-body tr[data-id] td.when').textContent;",
            vec![],
        )
        .await
        .unwrap();
    let when = when.as_str().unwrap_or("");
    assert!(
        when.contains("UTC")
            || when.contains("GMT")
            || when.chars().filter(|c| c.is_ascii_uppercase()).count() >= 2,
        "the time has no zone: {when}"
    );
}

/// The submit form: fields beside the JSON, invalid JSON blocked, a warm
/// start from a finished job, the case format linked.
async fn submit_form_story(
    c: &Client,
    base: &str,
    shots: &Path,
    http: &reqwest::Client,
    job_a: &str,
) {
    println!("submit form: fields, invalid JSON, warm start");
    let count = |v: Value| v["total"].as_u64().unwrap();
    let before = count(fetch_json(http, &format!("{base}/v1/jobs?limit=1")).await);
    c.goto(&format!("{base}/jobs/{job_a}")).await.unwrap();
    wait_for(
        c,
        "the job offers a warm start",
        "const a = document.getElementById('warm-start'); return !!a && !a.classList.contains('hidden');",
    )
    .await;
    c.find(Locator::Css("#warm-start:not(.hidden)"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let warm = wait_for(
        c,
        "the form holds the case with a warm start",
        "const t = document.getElementById('case-json'); \
         const f = document.querySelector('[data-field=\"warm_start.job_id\"]'); \
         if (!t || !f || !t.value) return null; \
         const c = JSON.parse(t.value); return c.warm_start ? { ws: c.warm_start.job_id, field: f.value } : null;",
    )
    .await;
    assert_eq!(warm, json!({"ws": job_a, "field": job_a}));
    // Fields write into the JSON.
    let set_field = |path: &str, value: &str| {
        format!(
            "const f = document.querySelector('[data-field=\"{path}\"]'); f.value = {}; f.dispatchEvent(new Event('change')); \
             return JSON.parse(document.getElementById('case-json').value);",
            json!(value)
        )
    };
    c.execute(&set_field("wind.profile", "least_extreme"), vec![])
        .await
        .unwrap();
    c.execute(&set_field("solver.max_iterations", "5"), vec![])
        .await
        .unwrap();
    let case = c
        .execute(&set_field("constraints.q_max_pa", "900"), vec![])
        .await
        .unwrap();
    assert_eq!(case["wind"]["profile"], "least_extreme", "{case}");
    assert_eq!(case["solver"]["max_iterations"], 5, "{case}");
    assert_eq!(case["constraints"]["q_max_pa"], 900, "{case}");
    // The JSON writes into the fields.
    c.execute(
        "const t = document.getElementById('case-json'); const c = JSON.parse(t.value); c.name = 'typed in the editor'; \
         t.value = JSON.stringify(c, null, 2); t.dispatchEvent(new Event('input')); return true;",
        vec![],
    )
    .await
    .unwrap();
    wait_for(
        c,
        "the name field follows the JSON",
        "return document.querySelector('[data-field=name]').value === 'typed in the editor';",
    )
    .await;
    // Invalid JSON: blocked in the browser, nothing sent.
    let good = c
        .execute("return document.getElementById('case-json').value;", vec![])
        .await
        .unwrap();
    c.execute(
        "const t = document.getElementById('case-json'); t.value = t.value.replace(/}\\s*$/, ''); \
         t.dispatchEvent(new Event('input')); return true;",
        vec![],
    )
    .await
    .unwrap();
    let blocked = wait_for(
        c,
        "invalid JSON blocks the submit button",
        "const b = document.getElementById('submit-case'); const s = document.getElementById('json-state'); \
         return b.disabled && s.textContent.includes('Not valid JSON') ? s.textContent : null;",
    )
    .await;
    println!("  {blocked}");
    c.execute(
        "document.getElementById('submit-form').requestSubmit(); return true;",
        vec![],
    )
    .await
    .unwrap();
    tokio::time::sleep(Duration::from_millis(600)).await;
    let after = count(fetch_json(http, &format!("{base}/v1/jobs?limit=1")).await);
    assert_eq!(after, before, "invalid JSON was sent");
    let fields_off = c
        .execute(
            "return document.querySelector('[data-field=name]').disabled;",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(fields_off, true, "fields stay editable over invalid JSON");
    screenshot(c, shots, "submit-blocked").await;
    c.execute(
        "const t = document.getElementById('case-json'); t.value = arguments[0]; t.dispatchEvent(new Event('input')); return true;",
        vec![good],
    )
    .await
    .unwrap();
    wait_for(
        c,
        "valid again",
        "return !document.getElementById('submit-case').disabled;",
    )
    .await;
    screenshot(c, shots, "submit-warm-start").await;
    c.find(Locator::Css("#submit-case"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let url = wait_for(
        c,
        "the warm-started job opens",
        "return /\\/jobs\\/[^/]+$/.test(location.pathname) ? location.pathname : null;",
    )
    .await;
    let id = url
        .as_str()
        .unwrap()
        .rsplit('/')
        .next()
        .unwrap()
        .to_string();
    let j: Value = fetch_json(http, &format!("{base}/v1/jobs/{id}")).await;
    assert_eq!(j["case"]["warm_start"]["job_id"], job_a, "{j}");
    assert_eq!(j["name"], "typed in the editor");
    // A case its pre-solve already solves (coupled, alpha_max 45: the 60 deg
    // answer meets the box) converges with 0 iterations of its own: an
    // answer, not the initial guess (the page said "Initial guess" for every
    // 0-iteration result before).
    let mut presolved: Value = example_case("glide_parachute_baseline");
    presolved["name"] = json!("coupled, alpha_max 45 (solved in its pre-solve)");
    presolved["constraints"]["alpha_max_deg"] = json!(45);
    let job_p = submit(http, base, &presolved).await;
    assert_eq!(wait_terminal(http, base, &job_p).await, "converged");
    let r: Value = fetch_json(http, &format!("{base}/v1/jobs/{job_p}/result")).await;
    assert_eq!(
        (
            r["iterations"].as_u64(),
            r["presolve_iterations"].as_u64().map(|n| n > 0)
        ),
        (Some(0), Some(true)),
        "the case no longer converges inside its pre-solve; pick another: {}",
        r["stop_reason"]
    );
    c.goto(&format!("{base}/jobs/{job_p}")).await.unwrap();
    let heading = wait_for(
        c,
        "the pre-solved result",
        "if (document.getElementById('app').dataset.final !== '1') return null; \
         const d = document.getElementById('design-heading'); \
         const rows = Array.from(document.querySelectorAll('#result-panel th')).map(t => t.textContent); \
         return d ? { heading: d.textContent, presolve: rows.includes('pre-solve iterations') } : null;",
    )
    .await;
    assert_eq!(
        heading,
        json!({"heading": "Final design", "presolve": true})
    );
    // The case format, linked from the form, renders with its tables.
    c.goto(&format!("{base}/submit")).await.unwrap();
    let href = wait_for(
        c,
        "the form links the case format",
        "const a = document.getElementById('cases-doc-link'); return a ? a.getAttribute('href') : null;",
    )
    .await;
    c.goto(&format!("{base}{}", href.as_str().unwrap()))
        .await
        .unwrap();
    wait_for(
        c,
        "the case format page",
        "const d = document.getElementById('cases-doc'); \
         return d && d.textContent.includes('Case and result formats') && d.querySelectorAll('table.md-table tr').length > 10;",
    )
    .await;
    screenshot(c, shots, "cases-doc").await;
    wait_terminal(http, base, &id).await;
}
