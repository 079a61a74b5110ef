//! The dashboard's HTTP surface against the real `edlopt serve` binary:
//! pages and embedded assets (nothing loaded from the network), the figure
//! endpoints, and the job list's live feed. No browser needed.

use crate::common;

use std::time::Duration;

use common::backend::Backend;
use common::{Server, client, get_json, submit, wait_finished};
use eventsource_stream::Eventsource;
use futures::StreamExt;
use serde_json::{Value, json};

const FIGURES: [&str; 12] = [
    "altitude",
    "q",
    "velocity",
    "alpha",
    "mach",
    "pitch",
    "gamma",
    "wind",
    "airspeed",
    "heat_rate",
    "load",
    "mass",
];
/// The powered phase's figures: a glide or coupled job has none to draw.
const POWERED_FIGURES: [&str; 2] = ["throttle", "thrust_direction"];
/// The iteration-history figures beside `convergence` (issue 16).
const HISTORIES: [&str; 3] = ["cone", "chute", "step"];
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

/// A well-formed SVG document: an `<svg>` root with the SVG namespace and a
/// viewBox, every element closed in order, text with no raw `<` or stray `&`
/// (user text must arrive escaped). No XML crate is a dependency, so this
/// walks the tags itself.
fn assert_well_formed_svg(svg: &str, what: &str) {
    let doc = svg.trim();
    assert!(doc.starts_with("<svg"), "{what}: not an SVG document");
    assert!(
        doc.contains("xmlns=\"http://www.w3.org/2000/svg\""),
        "{what}: no SVG namespace"
    );
    assert!(doc.contains("viewBox=\"0 0 "), "{what}: no viewBox");
    let mut open: Vec<&str> = Vec::new();
    let mut rest = doc;
    while let Some(lt) = rest.find('<') {
        let text = &rest[..lt];
        for (i, _) in text.match_indices('&') {
            let ent = &text[i..text[i..].find(';').map_or(text.len(), |e| i + e + 1)];
            assert!(
                ["&amp;", "&lt;", "&gt;", "&quot;", "&apos;"].contains(&ent)
                    || ent.starts_with("&#"),
                "{what}: stray & in text: {ent:?}"
            );
        }
        let gt = rest[lt..]
            .find('>')
            .unwrap_or_else(|| panic!("{what}: unterminated tag"))
            + lt;
        let tag = &rest[lt + 1..gt];
        assert!(!tag.contains('<'), "{what}: '<' inside a tag: {tag:?}");
        if let Some(name) = tag.strip_prefix('/') {
            let top = open.pop();
            assert_eq!(top, Some(name.trim()), "{what}: </{name}> closes {top:?}");
        } else if !tag.starts_with('?') && !tag.starts_with('!') && !tag.ends_with('/') {
            let name = tag.split_whitespace().next().unwrap_or("");
            assert!(!name.is_empty(), "{what}: empty tag");
            open.push(name);
        }
        rest = &rest[gt + 1..];
    }
    assert!(open.is_empty(), "{what}: unclosed {open:?}");
    assert!(rest.trim().is_empty(), "{what}: text after the root");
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
        assert!(
            body.contains(r#"<script type="module" src="/dashboard/assets/main.js">"#),
            "{page}"
        );
        assert!(body.contains("#1F77B4"), "{page}: palette not injected");
        assert!(!body.contains("__PALETTE__"), "{page}");
    }
    for (asset, mime) in [
        ("main.js", "text/javascript"),
        ("api.js", "text/javascript"),
        ("live.js", "text/javascript"),
        ("enums.js", "text/javascript"),
        ("format.js", "text/javascript"),
        ("dom.js", "text/javascript"),
        ("markdown.js", "text/javascript"),
        ("jobs.js", "text/javascript"),
        ("job.js", "text/javascript"),
        ("compare.js", "text/javascript"),
        ("studies.js", "text/javascript"),
        ("team.js", "text/javascript"),
        ("submit.js", "text/javascript"),
        ("app.css", "text/css"),
        ("favicon.svg", "image/svg+xml"),
        ("charts.js", "text/javascript"),
        ("figures.js", "text/javascript"),
        ("entry3dof.js", "text/javascript"),
        ("uPlot.iife.min.js", "text/javascript"),
        ("uPlot.min.css", "text/css"),
        ("uPlot.LICENSE.txt", "text/plain"),
        ("cases.md", "text/markdown"),
    ] {
        let (st, ct, body) = get(&c, &s.url(&format!("/dashboard/assets/{asset}"))).await;
        assert_eq!(st, 200, "{asset}");
        assert!(ct.starts_with(mime), "{asset}: {ct}");
        assert!(body.len() > 100, "{asset} is empty");
        // Nothing is fetched from elsewhere: no absolute URLs to other hosts
        // (uPlot's banner comment names its home page; the case format's
        // text cites the thesis and crates).
        let body = body.replace("/*! https://github.com/leeoniya/uPlot (v1.6.32) */", "");
        for scheme in ["http://", "https://", "//cdn"] {
            assert!(
                !body.contains(scheme)
                    || ["favicon.svg", "cases.md", "uPlot.LICENSE.txt"].contains(&asset),
                "{asset} refers to {scheme}"
            );
        }
    }
    let (_, _, index) = get(&c, &s.url("/")).await;
    assert!(!index.contains("https://") && !index.contains("http://"));
    // The figures are drawn by the vendored uPlot, loaded before the app.
    let at = |s: &str| {
        index
            .find(s)
            .unwrap_or_else(|| panic!("{s} not in the page"))
    };
    assert!(at("uPlot.iife.min.js") < at("main.js"));
    // Every module the entry imports, and what they import, is served.
    let mut todo = vec!["main.js".to_string()];
    let mut seen = std::collections::BTreeSet::new();
    while let Some(m) = todo.pop() {
        if !seen.insert(m.clone()) {
            continue;
        }
        let (st, ct, js) = get(&c, &s.url(&format!("/dashboard/assets/{m}"))).await;
        assert_eq!(st, 200, "{m}");
        assert!(ct.starts_with("text/javascript"), "{m}: {ct}");
        for line in js.lines().filter(|l| l.starts_with("import ")) {
            let from = line
                .rsplit("from './")
                .next()
                .and_then(|r| r.split('\'').next())
                .unwrap_or_else(|| panic!("{m}: an import not relative to ./: {line}"));
            todo.push(from.to_string());
        }
    }
    assert!(seen.len() >= 13, "{seen:?}");
    // The enums the page loads are the server's.
    let (st, enums) = get_json(&c, &s.url("/dashboard/enums.json")).await;
    assert_eq!(st, 200);
    assert_eq!(
        enums["problems"],
        serde_json::json!([
            "glide",
            "glide_parachute",
            "glide_parachute_powered",
            "entry_3dof"
        ])
    );
    assert!(
        enums["entry_3dof_objectives"]
            .as_array()
            .is_some_and(|o| o.contains(&json!("max_final_latitude"))),
        "{enums}"
    );
    assert_eq!(enums["entry_3dof_fields"].as_array().map(Vec::len), Some(6));
    assert_eq!(enums["job_statuses"].as_array().map(Vec::len), Some(9));
    let (st, _, _) = get(&c, &s.url("/docs/cases")).await;
    assert_eq!(st, 200);
    let (st, _, _) = get(&c, &s.url("/dashboard/assets/nope.js")).await;
    assert_eq!(st, 404);
    let (st, ex) = get_json(&c, &s.url("/dashboard/examples.json")).await;
    assert_eq!(st, 200);
    let ex = ex.as_array().expect("examples list");
    assert!(ex.len() >= 2);
    for e in ex {
        let text = e["case"].as_str().unwrap();
        edlopt::case::JobCase::from_json(text)
            .unwrap_or_else(|err| panic!("example {} is not a valid case: {err}", e["name"]));
    }
    // The 3-DOF examples are offered too.
    assert!(
        ex.iter()
            .any(|e| e["name"] == "shuttle_max_crossrange_heating"),
        "no 3-DOF example: {ex:?}"
    );
}

#[tokio::test]
async fn figures_of_finished_jobs_single_and_compared() {
    let dir = tempfile::tempdir().unwrap();
    let s = server(&dir, 2);
    let c = client();
    let mut a = common::case("no wind", 300);
    a["name"] = json!("no wind");
    let mut b: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_head_least_100.json"
    )))
    .unwrap();
    b["name"] = json!("100 % head wind");
    b["constraints"]["q_max_pa"] = json!(500.0);
    let id_a = submit(&c, &s, &a).await["id"].as_str().unwrap().to_string();
    let id_b = submit(&c, &s, &b).await["id"].as_str().unwrap().to_string();
    // A coupled job (D0 and t_s1 are design variables), a few iterations on
    // a coarse step; and one whose first guess flies into the ground, so it
    // ends out of the model with no trajectory and no iteration.
    let mut coupled: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_baseline.json"
    )))
    .unwrap();
    coupled["name"] = json!("coupled");
    coupled["solver"] = json!({"max_iterations": 8, "step_s": 0.1});
    // Heat-rate and load bounds far above the baseline's peaks (about
    // 7100 W/m^2 and 8.3 g): never active, drawn on their figures.
    coupled["constraints"]["heat_rate_max_w_m2"] = json!(20000.0);
    coupled["constraints"]["load_max_parachute_g"] = json!(20.0);
    let id_c = submit(&c, &s, &coupled).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let mut oom = common::case("into the ground", 50);
    oom["control"] = json!({"alpha_deg": [[0.0, -20.0]]});
    // Held: at other cone angles the guess retry finds one this control flies.
    oom["design"]["fixed"] = json!(["cone_half_angle_deg"]);
    let id_d = submit(&c, &s, &oom).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    for id in [&id_a, &id_b, &id_c] {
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
    heat_rate_and_load_figures(&c, &s, &id_a, &id_c).await;
    mass_and_powered_figures(&c, &s, &id_a, &id_c).await;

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

    let d = wait_finished(&c, &s, &id_d, Duration::from_secs(60)).await;
    assert_eq!(d["status"], "out_of_model", "{d}");
    wind_and_airspeed_figures(&c, &s, &id_a, &id_b).await;
    history_figures(&c, &s, &id_a, &id_c).await;
    figures_of_a_job_without_a_trajectory(&c, &s, &id_d).await;
}

/// `(status, content type, body)` of a figure, checked to be a well-formed
/// SVG served as one, with the figure CSP.
async fn figure(c: &reqwest::Client, url: &str) -> (u16, String) {
    let r = c.get(url).send().await.unwrap();
    let status = r.status().as_u16();
    let header = |h: &str| {
        r.headers()
            .get(h)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_string()
    };
    assert!(header("content-type").starts_with("image/svg+xml"), "{url}");
    assert!(
        header("content-security-policy").starts_with("default-src 'none'"),
        "{url}"
    );
    let body = r.text().await.unwrap();
    assert_well_formed_svg(&body, url);
    (status, body)
}

/// The `points` of every polyline with at least `min` points, as lists of
/// `(x, y)` pixels. A data line has one point per sample; legend samples
/// and ticks have 2, and each dash of a dotted line a few.
fn data_polylines(svg: &str, min: usize) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| {
            let pts = p.split("points=\"").nth(1)?;
            let pts = &pts[..pts.find('"')?];
            let xy: Vec<(f64, f64)> = pts
                .split_whitespace()
                .filter_map(|pair| {
                    let (x, y) = pair.split_once(',')?;
                    Some((x.parse().ok()?, y.parse().ok()?))
                })
                .collect();
            (xy.len() >= min).then_some(xy)
        })
        .collect()
}

/// Polylines much shorter than a line through all `n_grid` samples: the
/// dashes of a dotted or dashed series (and legend samples).
fn dashes(svg: &str, n_grid: usize) -> usize {
    data_polylines(svg, 2)
        .iter()
        .filter(|l| l.len() < n_grid / 4)
        .count()
}

/// The stored trajectory of a finished job.
async fn trajectory(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    let (st, r) = get_json(c, &s.url(&format!("/v1/jobs/{id}/result"))).await;
    assert_eq!(st, 200, "{r}");
    r["trajectory"].clone()
}

/// Wind and airspeed of a calm job (`calm`) and a head-wind job (`windy`).
async fn wind_and_airspeed_figures(c: &reqwest::Client, s: &Server, calm: &str, windy: &str) {
    let plot = |id: &str, f: &str| s.url(&format!("/dashboard/plots/{id}/{f}.svg"));
    // The head-wind case's stored wind is not zero; the calm one's is.
    let w = trajectory(c, s, windy).await;
    let wind: Vec<f64> = w["wind_mps"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_f64)
        .collect();
    assert!(
        wind.iter().any(|v| v.abs() > 1.0),
        "no wind in the head-wind case"
    );
    let n_grid = w["t_s"].as_array().unwrap().len();

    let (st, svg) = figure(c, &plot(windy, "wind")).await;
    assert_eq!(st, 200);
    for l in [
        "wind w (m/s, + along x)",
        "altitude y (km)",
        "time t (s)",
        "100 % head wind",
    ] {
        assert!(svg.contains(l), "wind: {l:?} missing");
    }
    // One wind line through every grid node, and it is not flat; the
    // altitude beside it is dotted (many 2-point dashes).
    let lines: Vec<_> = data_polylines(&svg, n_grid / 4);
    assert_eq!(lines.len(), 1, "wind: {} data lines", lines.len());
    assert_eq!(lines[0].len(), n_grid, "wind: one point per grid node");
    let (lo, hi) = lines[0]
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    assert!(hi - lo > 20.0, "wind line spans {} px only", hi - lo);
    assert!(dashes(&svg, n_grid) > 50, "wind: no dotted altitude");
    let (st, svg) = figure(c, &plot(calm, "wind")).await;
    assert_eq!(st, 200);
    let n_calm = trajectory(c, s, calm).await["t_s"]
        .as_array()
        .unwrap()
        .len();
    let lines = data_polylines(&svg, n_calm / 4);
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0].len(), n_calm);
    assert!(
        lines[0].iter().all(|p| (p.1 - lines[0][0].1).abs() < 0.5),
        "a calm job's wind is a flat line"
    );

    let (st, svg) = figure(c, &plot(windy, "airspeed")).await;
    assert_eq!(st, 200);
    for l in [
        "airspeed |v − w|, ground speed |v| (m/s)",
        "airspeed |v − w|",
        "ground speed |v|",
        "time t (s)",
        "100 % head wind",
    ] {
        assert!(svg.contains(l), "airspeed: {l:?} missing");
    }
    let lines = data_polylines(&svg, n_grid / 4);
    assert_eq!(lines.len(), 1, "airspeed: one solid line");
    assert_eq!(lines[0].len(), n_grid);
    assert!(
        dashes(&svg, n_grid) > 50,
        "airspeed: no dotted ground speed"
    );
}

/// The heat rate and sensed load of a glide job without their bounds
/// (`glide`) and of a coupled job with a glide heat-rate bound and a
/// parachute load bound (`coupled`): one line through every grid node, the
/// bounds in the legend, the axis titles.
async fn heat_rate_and_load_figures(c: &reqwest::Client, s: &Server, glide: &str, coupled: &str) {
    let plot = |id: &str, f: &str| s.url(&format!("/dashboard/plots/{id}/{f}.svg"));
    let t = trajectory(c, s, coupled).await;
    let n_grid = t["t_s"].as_array().unwrap().len();
    for key in ["heat_rate_w_m2", "load_g"] {
        let series = t[key].as_array().unwrap();
        assert_eq!(series.len(), n_grid, "{key}: one value per node");
        assert!(
            series.iter().any(|v| v.as_f64().is_some_and(|v| v > 0.0)),
            "{key}: no positive value"
        );
    }
    for (f, axis, bound, other) in [
        (
            "heat_rate",
            "stagnation heat rate (W/m²)",
            "heat-rate bound, glide (20000 W/m²)",
            "heat-rate bound, parachute",
        ),
        (
            "load",
            "load (Earth g)",
            "load bound, parachute (20 g)",
            "load bound, glide",
        ),
    ] {
        let (st, svg) = figure(c, &plot(coupled, f)).await;
        assert_eq!(st, 200, "{f}");
        for l in [axis, bound, "coupled", "parachute deployment", "time t (s)"] {
            assert!(svg.contains(l), "{f}: {l:?} missing");
        }
        assert!(!svg.contains(other), "{f}: a bound the case has not");
        assert!(!svg.contains("Q bound"), "{f}: the Q bound drawn");
        let lines = data_polylines(&svg, n_grid / 4);
        assert_eq!(lines.len(), 1, "{f}: {} data lines", lines.len());
        assert_eq!(lines[0].len(), n_grid, "{f}: one point per grid node");
        let (st, svg) = figure(c, &plot(glide, f)).await;
        assert_eq!(st, 200, "{f}");
        assert!(svg.contains(axis) && !svg.contains("bound,"), "{f}: {svg}");
        // Compared: both in their colours, the coupled job's bound once.
        let url = s.url(&format!(
            "/dashboard/compare/{f}.svg?jobs={glide},{coupled}"
        ));
        let (st, svg) = figure(c, &url).await;
        assert_eq!(st, 200, "{f}");
        assert_eq!(svg.matches(bound).count(), 1, "{f}");
        for colour in PALETTE {
            assert!(
                svg.contains(&format!("stroke=\"{colour}\"")),
                "{f}: {colour}"
            );
        }
    }
}

/// The mass of a glide and a coupled job (each phase's: one step at the
/// deployment), and their throttle and thrust direction: no powered phase,
/// said, not an empty frame, alone or compared.
async fn mass_and_powered_figures(c: &reqwest::Client, s: &Server, glide: &str, coupled: &str) {
    let plot = |id: &str, f: &str| s.url(&format!("/dashboard/plots/{id}/{f}.svg"));
    for (id, phases) in [(glide, 1), (coupled, 2)] {
        let t = trajectory(c, s, id).await;
        let n_grid = t["t_s"].as_array().unwrap().len();
        let mass: Vec<f64> = t["mass_kg"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(Value::as_f64)
            .collect();
        assert_eq!(mass.len(), n_grid, "{id}: a mass per node");
        assert!(mass.iter().all(|m| *m > 0.0), "{id}: {mass:?}");
        let (st, svg) = figure(c, &plot(id, "mass")).await;
        assert_eq!(st, 200, "{id}");
        for l in ["mass m (kg)", "time t (s)"] {
            assert!(svg.contains(l), "{id}: {l:?} missing");
        }
        assert!(
            !svg.contains("powered phase"),
            "{id}: a powered phase shaded"
        );
        // Through every node, with a corner at each phase change.
        let lines = data_polylines(&svg, n_grid / 4);
        assert_eq!(lines.len(), 1, "{id}: mass lines");
        assert_eq!(lines[0].len(), n_grid + phases - 1, "{id}: mass points");
    }
    for f in POWERED_FIGURES {
        for id in [glide, coupled] {
            let (st, svg) = figure(c, &plot(id, f)).await;
            assert_eq!(st, 200, "{f}");
            assert!(
                svg.contains("no powered phase in this result"),
                "{f}: {svg}"
            );
            assert_eq!(data_polylines(&svg, 2).len(), 0, "{f}: an empty frame");
        }
        let url = s.url(&format!(
            "/dashboard/compare/{f}.svg?jobs={glide},{coupled}"
        ));
        let (st, svg) = figure(c, &url).await;
        assert_eq!(st, 200, "{f}");
        assert!(svg.contains("no powered phase in these results"), "{f}");
    }
}

/// δc, D0 and t_s1, and the step scale per iteration: one job, compared,
/// and a glide job's (which has no parachute).
async fn history_figures(c: &reqwest::Client, s: &Server, glide: &str, coupled: &str) {
    let (st, it) = get_json(
        c,
        &s.url(&format!("/v1/jobs/{coupled}/iterations?limit=10000")),
    )
    .await;
    assert_eq!(st, 200);
    let it = it["iterations"].as_array().unwrap().clone();
    assert!(it.len() >= 3, "{} iterations", it.len());
    let positive_steps = it
        .iter()
        .filter(|e| e["step_scale"].as_f64().is_some_and(|v| v > 0.0))
        .count();
    for (f, labels, lines, points) in [
        (
            "cone",
            vec!["cone half-angle δc (deg)", "iteration"],
            1,
            it.len(),
        ),
        (
            "chute",
            vec!["parachute diameter D0 (m)", "deployment time t_s1 (s)"],
            2,
            it.len(),
        ),
        (
            "step",
            vec!["step scale (–)   [log scale]", "iteration"],
            1,
            positive_steps,
        ),
    ] {
        let (st, svg) = figure(c, &s.url(&format!("/dashboard/plots/{coupled}/{f}.svg"))).await;
        assert_eq!(st, 200, "{f}");
        assert!(svg.contains("coupled"), "{f}: no legend");
        for l in labels {
            assert!(svg.contains(l), "{f}: {l:?} missing");
        }
        let drawn = data_polylines(&svg, 3);
        assert_eq!(drawn.len(), lines, "{f}: data lines");
        // One point per stored iteration (no thinning below 4000).
        assert!(
            drawn.iter().all(|l| l.len() == points),
            "{f}: {:?} points, {points} stored",
            drawn.iter().map(Vec::len).collect::<Vec<_>>()
        );
    }
    // A glide job has no parachute: said, not an empty frame.
    let (st, svg) = figure(c, &s.url(&format!("/dashboard/plots/{glide}/chute.svg"))).await;
    assert_eq!(st, 200);
    assert!(svg.contains("no parachute"), "{svg}");
    // Compared: each job in its colour (its position in the list).
    for f in HISTORIES {
        let url = s.url(&format!(
            "/dashboard/compare/{f}.svg?jobs={glide},{coupled}"
        ));
        let (st, svg) = figure(c, &url).await;
        assert_eq!(st, 200, "{f}");
        assert!(svg.contains("no wind") && svg.contains("coupled"), "{f}");
        assert!(svg.contains(&format!("stroke=\"{}\"", PALETTE[1])), "{f}");
        if f != "chute" {
            assert!(svg.contains(&format!("stroke=\"{}\"", PALETTE[0])), "{f}");
        }
    }
}

/// An out-of-model job: a result without a trajectory, and no iteration.
async fn figures_of_a_job_without_a_trajectory(c: &reqwest::Client, s: &Server, id: &str) {
    for f in [
        "wind",
        "airspeed",
        "heat_rate",
        "load",
        "mass",
        "throttle",
        "thrust_direction",
    ] {
        let (st, svg) = figure(c, &s.url(&format!("/dashboard/plots/{id}/{f}.svg"))).await;
        assert_eq!(st, 200, "{f}");
        assert!(svg.contains("no trajectory to plot"), "{f}: {svg}");
    }
    for f in HISTORIES {
        let (st, svg) = figure(c, &s.url(&format!("/dashboard/plots/{id}/{f}.svg"))).await;
        assert_eq!(st, 200, "{f}");
        assert!(
            svg.contains("the job ended out of model before its first iteration"),
            "{f}: {svg}"
        );
        let (st, svg) = figure(c, &s.url(&format!("/dashboard/compare/{f}.svg?jobs={id}"))).await;
        assert_eq!(st, 409, "{f}");
        assert!(
            svg.contains("none of the selected jobs has an iteration"),
            "{f}"
        );
    }
    for f in [
        "wind",
        "airspeed",
        "heat_rate",
        "load",
        "mass",
        "throttle",
        "thrust_direction",
        "cone",
        "chute",
        "step",
    ] {
        let (st, svg) = figure(c, &s.url(&format!("/dashboard/plots/no-such-job/{f}.svg"))).await;
        assert_eq!(st, 404, "{f}");
        assert!(svg.contains("no such job"), "{f}");
        let (st, _) = figure(c, &s.url(&format!("/dashboard/compare/{f}.svg?jobs=nope"))).await;
        assert_eq!(st, 409, "{f}");
    }
}

/// The powered phase's shade: a filled rectangle in its colour.
const POWERED_SHADE: &str = "fill=\"#2CA02C\"";

/// A powered job (`glide_parachute_powered`, one iteration: its three-phase
/// trajectory is all the figures need): throttle and thrust direction over
/// the powered phase, the mass over the flight, the powered phase shaded on
/// the others; compared with a glide job, which has no powered phase.
#[tokio::test]
async fn figures_of_a_powered_job() {
    let dir = tempfile::tempdir().unwrap();
    let s = server(&dir, 2);
    let c = client();
    let mut powered: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_powered.json"
    )))
    .unwrap();
    powered["name"] = json!("powered");
    powered["solver"] = json!({"max_iterations": 1, "step_s": 0.1});
    let id = submit(&c, &s, &powered).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let glide = submit(&c, &s, &common::case("glide", 2)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    for j in [&id, &glide] {
        let j = wait_finished(&c, &s, j, Duration::from_secs(120)).await;
        assert!(
            !j["result_summary"].is_null(),
            "ended {} without a result",
            j["status"]
        );
    }
    let t = trajectory(&c, &s, &id).await;
    let n_grid = t["t_s"].as_array().unwrap().len();
    let phases: Vec<&str> = t["phase"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    let n_powered = phases.iter().filter(|p| **p == "powered").count();
    assert!(n_powered > 10, "{n_powered} powered nodes");
    let plot = |f: &str| s.url(&format!("/dashboard/plots/{id}/{f}.svg"));
    for (f, axis) in [
        ("throttle", "throttle u (0 to 1 of full thrust)"),
        (
            "thrust_direction",
            "thrust direction φ (deg from horizontal, + up)",
        ),
    ] {
        let (st, svg) = figure(&c, &plot(f)).await;
        assert_eq!(st, 200, "{f}");
        for l in [axis, "time t (s)", "powered"] {
            assert!(svg.contains(l), "{f}: {l:?} missing");
        }
        assert!(
            !svg.contains("parachute deployment"),
            "{f}: before its x range"
        );
        let lines = data_polylines(&svg, n_powered / 2);
        assert_eq!(lines.len(), 1, "{f}: data lines");
        assert_eq!(lines[0].len(), n_powered, "{f}: one point per powered node");
        // Compared with the glide job: it says why it is not drawn.
        let url = s.url(&format!("/dashboard/compare/{f}.svg?jobs={glide},{id}"));
        let (st, svg) = figure(&c, &url).await;
        assert_eq!(st, 200, "{f}");
        assert!(svg.contains("glide (no powered phase)"), "{f}");
        assert!(svg.contains(&format!("stroke=\"{}\"", PALETTE[1])), "{f}");
    }
    // The mass: every node, a step at deployment and at ignition.
    let (st, svg) = figure(&c, &plot("mass")).await;
    assert_eq!(st, 200);
    for l in ["mass m (kg)", "parachute deployment", "powered phase"] {
        assert!(svg.contains(l), "mass: {l:?} missing");
    }
    let lines = data_polylines(&svg, n_grid / 4);
    assert_eq!(lines.len(), 1, "mass lines");
    assert_eq!(lines[0].len(), n_grid + 2, "mass points");
    // Every other figure shades the powered phase (vx and vy: one panel each).
    for f in FIGURES {
        let (st, svg) = figure(&c, &plot(f)).await;
        assert_eq!(st, 200, "{f}");
        assert!(svg.contains("powered phase"), "{f}: no legend entry");
        let panels = if f == "velocity" { 2 } else { 1 };
        assert_eq!(svg.matches(POWERED_SHADE).count(), panels + 1, "{f}: shade");
    }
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
    for f in HISTORIES {
        let (st, svg) = figure(&c, &s.url(&format!("/dashboard/plots/{id}/{f}.svg"))).await;
        assert_eq!(st, 200, "{f}");
        assert!(svg.contains("waiting for the first iteration"), "{f}");
    }
    for f in [
        "wind",
        "airspeed",
        "heat_rate",
        "load",
        "mass",
        "throttle",
        "thrust_direction",
    ] {
        let (st, svg) = figure(&c, &s.url(&format!("/dashboard/plots/{id}/{f}.svg"))).await;
        assert_eq!(st, 409, "{f}");
        assert!(svg.contains("no result yet"), "{f}");
    }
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
                    // Live mass, max Q and phase for the list (issue 16).
                    assert!(d["mass_kg"].is_number() && d["max_q_pa"].is_number(), "{d}");
                    assert!(d["phase"] == "constraint" || d["phase"] == "cost", "{d}");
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

/// The list's search and sort are SQL of each backend's own (the store's
/// `list.rs`), so this runs on both.
async fn the_job_list_sorts_searches_and_reports_live_values(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "dash.db").await, 2);
    let c = client();
    let mut head = common::case("head wind", 30);
    head["wind"] = json!({"profile": "least_extreme", "scale": 1.0, "direction": "head"});
    head["constraints"] = json!({"q_max_pa": 700});
    let mut calm = common::case("calm", 30);
    calm["wind"] = json!({"profile": "none"});
    let a = submit(&c, &s, &head).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let b = submit(&c, &s, &calm).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    for id in [&a, &b] {
        wait_finished(&c, &s, id, Duration::from_secs(120)).await;
    }
    let ids = |v: &Value| -> Vec<String> {
        v["jobs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| j["id"].as_str().unwrap().to_string())
            .collect()
    };
    let list = |q: &str| {
        let c = c.clone();
        let url = s.url(&format!("/v1/jobs?{q}"));
        async move { get_json(&c, &url).await }
    };
    // Search: id prefix, wind profile and direction, a Q bound; all terms must match.
    let (st, v) = list(&format!("q={}", &a[..6])).await;
    assert_eq!(st, 200);
    assert_eq!(ids(&v), vec![a.clone()]);
    assert_eq!(
        ids(&list("q=least_extreme%20head").await.1),
        vec![a.clone()]
    );
    assert_eq!(ids(&list("q=700").await.1), vec![a.clone()]);
    // Case-insensitive; a Q bound compared as a number, not as text.
    assert_eq!(ids(&list("q=HEAD%20Least").await.1), vec![a.clone()]);
    assert_eq!(ids(&list("q=700.0").await.1), vec![a.clone()]);
    assert_eq!(ids(&list("q=7.0e2").await.1), vec![a.clone()]);
    assert!(ids(&list("q=700.5").await.1).is_empty());
    assert_eq!(ids(&list("q=calm").await.1), vec![b.clone()]);
    assert_eq!(ids(&list("q=CALM").await.1), vec![b.clone()]);
    assert!(ids(&list("q=calm%20700").await.1).is_empty());
    assert_eq!(list("q=calm%20700").await.1["total"], 0);
    // Sort by final mass both ways; the default is newest first.
    let mass = |v: &Value| -> Vec<f64> {
        v["jobs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| j["mass_kg"].as_f64().unwrap())
            .collect()
    };
    let up = mass(&list("sort=mass_kg").await.1);
    let down = mass(&list("sort=-mass_kg").await.1);
    assert!(up.len() == 2 && up[0] <= up[1], "{up:?}");
    assert_eq!(down, up.iter().rev().copied().collect::<Vec<_>>());
    assert_eq!(ids(&list("").await.1), vec![b.clone(), a.clone()]);
    assert_eq!(
        ids(&list("sort=created").await.1),
        vec![a.clone(), b.clone()]
    );
    assert_eq!(ids(&list("sort=name").await.1), vec![b.clone(), a.clone()]);
    assert_eq!(ids(&list("sort=-name").await.1), vec![a.clone(), b.clone()]);
    let (st, e) = list("sort=colour").await;
    assert_eq!(st, 400, "{e}");
    assert_eq!(e["field"], "sort", "{e}");
    let (st, e) = list("q=a%20b%20c%20d%20e%20f%20g%20h%20i").await;
    assert_eq!(st, 400, "{e}");
    assert_eq!(e["field"], "q", "{e}");
    // The latest iterate's phase, mass and max Q ride on the list; a
    // finished job has no current phase.
    let j = &list("").await.1["jobs"][0];
    assert!(
        j["progress"]["phase"] == "cost" || j["progress"]["phase"] == "constraint",
        "{j}"
    );
    assert!(
        j["progress"]["mass_kg"].is_number() && j["progress"]["max_q_pa"].is_number(),
        "{j}"
    );
    assert!(j["phase"].is_null(), "{j}");
}

both_backends!(the_job_list_sorts_searches_and_reports_live_values);

/// The figures of a 3-DOF job (the server's `EntryFigure` set).
const ENTRY_FIGURES: [&str; 10] = [
    "ground_track",
    "altitude_speed",
    "bank",
    "alpha",
    "heat_rate",
    "heat_load",
    "q",
    "load",
    "mach",
    "gamma",
];

fn example(name: &str) -> Value {
    let path = format!("{}/examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The `(x, y)` points of every polyline stroked in `colour` with more than
/// 10 points (the data lines).
fn coloured_lines(svg: &str, colour: &str) -> Vec<Vec<(f64, f64)>> {
    let stroke = format!("stroke=\"{colour}\"");
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| {
            let tag = &p[..p.find("/>").unwrap_or(p.len())];
            if !tag.contains(&stroke) {
                return None;
            }
            let pts = tag.split("points=\"").nth(1)?;
            let v: Vec<(f64, f64)> = pts[..pts.find('"')?]
                .split_whitespace()
                .filter_map(|xy| {
                    let (x, y) = xy.split_once(',')?;
                    Some((x.parse().ok()?, y.parse().ok()?))
                })
                .collect();
            (v.len() > 10).then_some(v)
        })
        .collect()
}

#[tokio::test]
async fn figures_of_3dof_jobs_single_and_compared() {
    let dir = tempfile::tempdir().unwrap();
    let s = server(&dir, 2);
    let c = client();
    let mut plain = example("shuttle_max_crossrange");
    plain["name"] = json!("shuttle");
    let mut hot = example("shuttle_max_crossrange_heating");
    hot["name"] = json!("shuttle, heating");
    let glide = common::case("a glide", 20);
    let id_p = submit(&c, &s, &plain).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let id_h = submit(&c, &s, &hot).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let id_g = submit(&c, &s, &glide).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    for id in [&id_p, &id_h, &id_g] {
        let j = wait_finished(&c, &s, id, Duration::from_secs(600)).await;
        assert!(
            !j["result_summary"].is_null(),
            "job {id} ended {} without a result",
            j["status"]
        );
    }
    let (_, result) = get_json(&c, &s.url(&format!("/v1/jobs/{id_p}/result"))).await;
    let n = result["trajectory"]["t_s"].as_array().unwrap().len();
    assert!(n > 20, "a short flight: {n} nodes");

    // One job: every 3-DOF figure, a well-formed SVG with the job's line.
    for f in ENTRY_FIGURES {
        let url = s.url(&format!("/dashboard/plots/{id_p}/{f}.svg"));
        let (st, svg) = figure(&c, &url).await;
        assert_eq!(st, 200, "{f}: {svg}");
        if f == "mach" {
            // The exponential atmosphere has no temperature.
            assert!(svg.contains("no Mach number"), "{f}: {svg}");
            continue;
        }
        assert!(svg.contains("shuttle"), "{f}: no legend");
        let lines = coloured_lines(&svg, PALETTE[0]);
        assert_eq!(lines.len(), 1, "{f}: one data line");
        // Every node of the stored trajectory is drawn.
        assert_eq!(
            lines[0].len(),
            n,
            "{f}: {} of {n} nodes drawn",
            lines[0].len()
        );
    }
    // The ground track runs east and north (SVG y grows downwards), one
    // degree the same length on both axes: the drawn track's slope is the
    // final latitude over the final longitude.
    let (_, track) = figure(
        &c,
        &s.url(&format!("/dashboard/plots/{id_p}/ground_track.svg")),
    )
    .await;
    let pts = &coloured_lines(&track, PALETTE[0])[0];
    assert!(
        pts.windows(2).all(|w| w[1].0 >= w[0].0),
        "longitude must grow"
    );
    let lat = result["final_state"]["latitude_deg"].as_f64().unwrap();
    let lon = result["final_state"]["longitude_deg"].as_f64().unwrap();
    assert!(lat > 30.0, "the maximum crossrange: {lat}°");
    let (dx, dy) = (pts[n - 1].0 - pts[0].0, pts[0].1 - pts[n - 1].1);
    assert!(
        (dy / dx - lat / lon).abs() < 0.03 * lat / lon,
        "the map is not to scale: {dy} / {dx} against {lat}° / {lon}°"
    );
    // The heating case's bounds and targets are drawn and named.
    let (_, bank) = figure(&c, &s.url(&format!("/dashboard/plots/{id_h}/bank.svg"))).await;
    assert!(
        bank.contains("bank min -89°") && bank.contains("bank max 1°"),
        "{bank}"
    );
    let (_, heat) = figure(
        &c,
        &s.url(&format!("/dashboard/plots/{id_h}/heat_rate.svg")),
    )
    .await;
    assert!(heat.contains("heat-rate bound 794957 W/m²"), "{heat}");
    let (_, heat) = figure(
        &c,
        &s.url(&format!("/dashboard/plots/{id_p}/heat_rate.svg")),
    )
    .await;
    assert!(
        !heat.contains("heat-rate bound"),
        "the plain case has no bound"
    );
    let (_, load) = figure(
        &c,
        &s.url(&format!("/dashboard/plots/{id_h}/heat_load.svg")),
    )
    .await;
    let total = result_heat_load_mj(&c, &s, &id_h).await;
    assert!(
        load.contains(&format!("total {total:.1} MJ/m² (flight integral)")),
        "{load}"
    );
    // The convergence of the SQP is drawn from its iteration rows.
    let (st, conv) = figure(
        &c,
        &s.url(&format!("/dashboard/plots/{id_p}/convergence.svg")),
    )
    .await;
    assert_eq!(st, 200);
    assert!(data_lines(&conv) >= 1, "{conv}");
    // A planar figure of a 3-DOF job, and a 3-DOF one of a planar job, are not.
    for (id, f) in [
        (&id_p, "velocity"),
        (&id_p, "airspeed"),
        (&id_g, "ground_track"),
    ] {
        let (st, _) = figure(&c, &s.url(&format!("/dashboard/plots/{id}/{f}.svg"))).await;
        assert_eq!(st, 404, "{f} of {id}");
    }

    // Compare: both 3-DOF jobs in their colours, the glide named as not overlaid.
    for f in ["ground_track", "altitude_speed"] {
        let url = s.url(&format!(
            "/dashboard/compare/{f}.svg?jobs={id_p},{id_h},{id_g}"
        ));
        let (st, svg) = figure(&c, &url).await;
        assert_eq!(st, 200, "{f}");
        for colour in PALETTE {
            assert_eq!(coloured_lines(&svg, colour).len(), 1, "{f}: {colour}");
        }
        assert!(
            svg.contains("not overlaid: a glide (not a 3-DOF job)"),
            "{f}: {svg}"
        );
    }
    // A name both kinds have means the planar figure unless told otherwise.
    let url = s.url(&format!(
        "/dashboard/compare/alpha.svg?jobs={id_p},{id_h}&kind=entry_3dof"
    ));
    let (st, svg) = figure(&c, &url).await;
    assert_eq!(st, 200);
    assert!(
        svg.contains("shuttle, heating") && svg.contains("α max 90°"),
        "{svg}"
    );
    let url = s.url(&format!("/dashboard/compare/alpha.svg?jobs={id_p},{id_h}"));
    assert_eq!(figure(&c, &url).await.0, 409, "no planar job among them");
    let url = s.url(&format!("/dashboard/compare/alpha.svg?jobs={id_g},{id_p}"));
    let (st, svg) = figure(&c, &url).await;
    assert_eq!(st, 200);
    assert_eq!(
        coloured_lines(&svg, PALETTE[0]).len(),
        1,
        "the glide is drawn"
    );
    let url = s.url(&format!(
        "/dashboard/compare/alpha.svg?jobs={id_p}&kind=sideways"
    ));
    assert_eq!(figure(&c, &url).await.0, 400);
    let url = s.url(&format!("/dashboard/compare/ground_track.svg?jobs={id_g}"));
    assert_eq!(figure(&c, &url).await.0, 409, "no 3-DOF job among them");
}

/// The heat load a job's result states, in MJ/m².
async fn result_heat_load_mj(c: &reqwest::Client, s: &Server, id: &str) -> f64 {
    let (_, r) = get_json(c, &s.url(&format!("/v1/jobs/{id}/result"))).await;
    r["heat_load_j_m2"].as_f64().expect("a heat load") / 1e6
}
