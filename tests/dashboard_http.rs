//! The dashboard's HTTP surface against the real `edlopt serve` binary:
//! pages and embedded assets (nothing loaded from the network), the figure
//! endpoints, and the job list's live feed. No browser needed.

mod common;

use std::time::Duration;

use common::{Server, client, get_json, submit, wait_finished};
use eventsource_stream::Eventsource;
use futures::StreamExt;
use serde_json::{Value, json};

const FIGURES: [&str; 7] = [
    "altitude", "q", "velocity", "alpha", "mach", "pitch", "gamma",
];
const PALETTE: [&str; 2] = ["#1F77B4", "#FF7F0E"];

async fn get(c: &reqwest::Client, url: &str) -> (u16, String, String) {
    let r = c.get(url).send().await.unwrap();
    let status = r.status().as_u16();
    let ct = r
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_string();
    (status, ct, r.text().await.unwrap())
}

/// Polylines with more than 10 points: lines of data, not axes or ticks.
fn data_lines(svg: &str) -> usize {
    svg.split("<polyline")
        .skip(1)
        .filter(|p| {
            p.split("points=\"")
                .nth(1)
                .map(|s| s[..s.find('"').unwrap_or(0)].split_whitespace().count() > 10)
                .unwrap_or(false)
        })
        .count()
}

fn server(dir: &tempfile::TempDir, workers: usize) -> Server {
    Server::start(&dir.path().join("dash.db"), workers)
}

#[tokio::test]
async fn pages_and_assets_are_embedded_and_offline() {
    let dir = tempfile::tempdir().unwrap();
    let s = server(&dir, 1);
    let c = client();
    for page in [
        "/",
        "/jobs/some-id",
        "/compare?jobs=a,b",
        "/submit",
        "/dashboard",
    ] {
        let (st, ct, body) = get(&c, &s.url(page)).await;
        assert_eq!(st, 200, "{page}");
        assert!(ct.starts_with("text/html"), "{page}: {ct}");
        assert!(body.contains("/dashboard/assets/app.js"), "{page}");
        assert!(body.contains("#1F77B4"), "{page}: palette not injected");
        assert!(!body.contains("__PALETTE__"), "{page}");
    }
    for (asset, mime) in [
        ("app.js", "text/javascript"),
        ("app.css", "text/css"),
        ("favicon.svg", "image/svg+xml"),
    ] {
        let (st, ct, body) = get(&c, &s.url(&format!("/dashboard/assets/{asset}"))).await;
        assert_eq!(st, 200, "{asset}");
        assert!(ct.starts_with(mime), "{asset}: {ct}");
        assert!(body.len() > 100, "{asset} is empty");
        // Nothing is fetched from elsewhere: no absolute URLs to other hosts.
        for scheme in ["http://", "https://", "//cdn"] {
            assert!(
                !body.contains(scheme) || asset == "favicon.svg",
                "{asset} refers to {scheme}"
            );
        }
    }
    let (_, _, index) = get(&c, &s.url("/")).await;
    assert!(!index.contains("https://") && !index.contains("http://"));
    let (st, _, _) = get(&c, &s.url("/dashboard/assets/nope.js")).await;
    assert_eq!(st, 404);
    let (st, ex) = get_json(&c, &s.url("/dashboard/examples.json")).await;
    assert_eq!(st, 200);
    let ex = ex.as_array().expect("examples list");
    assert!(ex.len() >= 2);
    for e in ex {
        let text = e["case"].as_str().unwrap();
        edlopt::case::Case::from_json(text)
            .unwrap_or_else(|err| panic!("example {} is not a valid case: {err}", e["name"]));
    }
}

#[tokio::test]
async fn figures_of_finished_jobs_single_and_compared() {
    let dir = tempfile::tempdir().unwrap();
    let s = server(&dir, 2);
    let c = client();
    let mut a = common::case("no wind", 300);
    a["name"] = json!("no wind");
    let mut b: Value =
        serde_json::from_str(include_str!("../examples/glide_head_least_100.json")).unwrap();
    b["name"] = json!("100 % head wind");
    b["constraints"]["q_max_pa"] = json!(500.0);
    let id_a = submit(&c, &s, &a).await["id"].as_str().unwrap().to_string();
    let id_b = submit(&c, &s, &b).await["id"].as_str().unwrap().to_string();
    for id in [&id_a, &id_b] {
        let j = wait_finished(&c, &s, id, Duration::from_secs(120)).await;
        assert!(
            !j["result_summary"].is_null(),
            "job {id} ended {} without a result",
            j["status"]
        );
    }

    // One job: convergence and every trajectory figure.
    let (st, ct, svg) = get(
        &c,
        &s.url(&format!("/dashboard/plots/{id_a}/convergence.svg")),
    )
    .await;
    assert_eq!(st, 200);
    assert!(ct.starts_with("image/svg+xml"), "{ct}");
    assert!(svg.starts_with("<svg") && svg.contains("iteration"));
    assert!(data_lines(&svg) >= 2, "convergence has no data lines");
    for f in FIGURES {
        let (st, ct, svg) = get(&c, &s.url(&format!("/dashboard/plots/{id_a}/{f}.svg"))).await;
        assert_eq!(st, 200, "{f}");
        assert!(ct.starts_with("image/svg+xml"), "{f}: {ct}");
        assert!(svg.contains("<text"), "{f}: no labels");
        assert!(svg.contains("no wind"), "{f}: no legend");
        let want = if f == "velocity" { 2 } else { 1 };
        assert!(data_lines(&svg) >= want, "{f}: no data line");
    }
    // The Q bound of the case is drawn.
    let (_, _, q) = get(&c, &s.url(&format!("/dashboard/plots/{id_b}/q.svg"))).await;
    assert!(q.contains("Q bound, glide (500 Pa)"), "Q bound not drawn");

    // Compare: both jobs on every figure, in their own colours.
    for f in FIGURES {
        let url = s.url(&format!("/dashboard/compare/{f}.svg?jobs={id_a},{id_b}"));
        let (st, _, svg) = get(&c, &url).await;
        assert_eq!(st, 200, "{f}");
        for (i, colour) in PALETTE.iter().enumerate() {
            assert!(
                svg.contains(&format!("stroke=\"{colour}\"")),
                "{f}: job {i} not drawn in {colour}"
            );
        }
        assert!(
            svg.contains("no wind") && svg.contains("100 % head wind"),
            "{f}"
        );
    }

    // Errors are SVGs too, with the right status.
    let (st, ct, _) = get(&c, &s.url("/dashboard/plots/no-such-job/altitude.svg")).await;
    assert_eq!(st, 404);
    assert!(ct.starts_with("image/svg+xml"));
    let (st, _, _) = get(&c, &s.url(&format!("/dashboard/plots/{id_a}/nope.svg"))).await;
    assert_eq!(st, 404);
    let (st, _, _) = get(&c, &s.url("/dashboard/compare/altitude.svg?jobs=")).await;
    assert_eq!(st, 400);
    let many: Vec<String> = (0..11).map(|i| format!("x{i}")).collect();
    let (st, _, _) = get(
        &c,
        &s.url(&format!(
            "/dashboard/compare/altitude.svg?jobs={}",
            many.join(",")
        )),
    )
    .await;
    assert_eq!(st, 400, "more than 10 jobs");
    let (st, _, _) = get(
        &c,
        &s.url("/dashboard/compare/altitude.svg?jobs=nope1,nope2"),
    )
    .await;
    assert_eq!(st, 409);
}

#[tokio::test]
async fn figures_of_an_unfinished_job_say_so() {
    let dir = tempfile::tempdir().unwrap();
    let s = server(&dir, 1);
    let c = client();
    let busy = submit(&c, &s, &common::long_case("busy", 5000)).await;
    let queued = submit(&c, &s, &common::case("queued", 50)).await;
    let id = queued["id"].as_str().unwrap();
    let (st, _, svg) = get(&c, &s.url(&format!("/dashboard/plots/{id}/altitude.svg"))).await;
    assert_eq!(st, 409);
    assert!(svg.contains("no result yet"));
    let (st, _, svg) = get(
        &c,
        &s.url(&format!("/dashboard/plots/{id}/convergence.svg")),
    )
    .await;
    assert_eq!(st, 200);
    assert!(svg.contains("waiting for the first iteration"));
    for job in [&busy, &queued] {
        let id = job["id"].as_str().unwrap();
        let _ = c
            .post(s.url(&format!("/v1/jobs/{id}/cancel")))
            .send()
            .await
            .unwrap();
    }
}

#[tokio::test]
async fn the_list_feed_reports_new_jobs_progress_and_the_end() {
    let dir = tempfile::tempdir().unwrap();
    let s = server(&dir, 1);
    let c = client();
    let resp = reqwest::Client::new()
        .get(s.url("/dashboard/events"))
        .send()
        .await
        .unwrap();
    assert_eq!(resp.status().as_u16(), 200);
    let mut stream = Box::pin(resp.bytes_stream().eventsource());
    let first = tokio::time::timeout(Duration::from_secs(10), stream.next())
        .await
        .expect("hello in time")
        .unwrap()
        .unwrap();
    assert_eq!(first.event, "hello");

    let id = submit(&c, &s, &common::case("feed", 200)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let mut statuses: Vec<String> = Vec::new();
    let mut progress = 0usize;
    let r = tokio::time::timeout(Duration::from_secs(120), async {
        while let Some(Ok(ev)) = stream.next().await {
            let d: Value = serde_json::from_str(&ev.data).unwrap_or(Value::Null);
            if d["id"] != json!(id) {
                continue;
            }
            match ev.event.as_str() {
                "job" => {
                    let st = d["status"].as_str().unwrap().to_string();
                    let end = common::is_terminal(&st);
                    statuses.push(st);
                    if end {
                        break;
                    }
                }
                "progress" => {
                    assert!(d["iteration"].is_u64() && d["cost"].is_number(), "{d}");
                    progress += 1;
                }
                _ => {}
            }
        }
    })
    .await;
    assert!(r.is_ok(), "feed timed out; statuses {statuses:?}");
    assert_eq!(
        statuses.first().map(String::as_str),
        Some("queued"),
        "{statuses:?}"
    );
    assert!(statuses.iter().any(|s| s == "running"), "{statuses:?}");
    assert!(
        common::is_terminal(statuses.last().unwrap()),
        "{statuses:?}"
    );
    println!("list feed: statuses {statuses:?}, {progress} progress events");
}
