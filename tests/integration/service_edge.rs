//! The edge against a hostile client, on the real binary: cross-site
//! requests in every auth mode, bounds on user text, NUL, the identity of
//! every route (walked from the router's own table), the sign-in redirect,
//! slow bodies, `Secure` cookies behind a trusted proxy and a doubled
//! `Host`. Each attack is refused with its status, and nothing is stored.

use crate::common;

use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::{Duration, Instant};

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(120);

async fn send(r: reqwest::RequestBuilder) -> (u16, Value) {
    let r = r.send().await.unwrap();
    let st = r.status().as_u16();
    let text = r.text().await.unwrap();
    (
        st,
        serde_json::from_str(&text).unwrap_or(Value::String(text)),
    )
}

/// Jobs and studies the server lists (deleted ones are not listed).
async fn stored(c: &reqwest::Client, s: &Server) -> (u64, u64) {
    let (st, jobs) = get_json(c, &s.url("/v1/jobs")).await;
    assert_eq!(st, 200, "{jobs}");
    let (st, studies) = get_json(c, &s.url("/v1/studies")).await;
    assert_eq!(st, 200, "{studies}");
    (
        jobs["total"].as_u64().unwrap(),
        studies["total"].as_u64().unwrap(),
    )
}

fn glide_study(name: &str) -> Value {
    json!({
        "name": name,
        "base_case": long_case("point", 5000),
        "sweep": {"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": [500, 450, 400]}
        ]}
    })
}

/// The server's `host:port`.
fn addr(s: &Server) -> String {
    s.base.trim_start_matches("http://").to_string()
}

/// Send `request` on a fresh connection; read until the server closes it
/// or `limit` passes. Returns what came back, how long it took and whether
/// the server closed the connection.
fn raw(s: &Server, request: &[u8], limit: Duration) -> (String, Duration, bool) {
    let mut t = TcpStream::connect(addr(s)).unwrap();
    t.set_read_timeout(Some(limit)).unwrap();
    let t0 = Instant::now();
    t.write_all(request).unwrap();
    let mut out = Vec::new();
    let mut buf = [0u8; 4096];
    let closed = loop {
        match t.read(&mut buf) {
            Ok(0) => break true,
            Ok(n) => out.extend_from_slice(&buf[..n]),
            Err(_) => break false,
        }
    };
    (
        String::from_utf8_lossy(&out).into_owned(),
        t0.elapsed(),
        closed,
    )
}

/// Cross-site requests with `--auth off`: 403 before anything runs; a
/// body not declared JSON 415 on every route; the dashboard's own
/// same-origin requests still work.
async fn cross_site_requests_are_refused_in_every_mode(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "edge.db").await;
    let s = Server::start_with(&db, 1, &["--auth", "off"]);
    let c = client();
    let own = s.base.clone();
    let evil = |r: reqwest::RequestBuilder| {
        r.header("Origin", "http://evil.example")
            .header("Sec-Fetch-Site", "cross-site")
    };

    // The attack of the report: a text/plain study from another site.
    let body = glide_study("csrf").to_string();
    let (st, v) = send(evil(
        c.post(s.url("/v1/studies"))
            .header("Content-Type", "text/plain")
            .body(body.clone()),
    ))
    .await;
    assert_eq!((st, v["error"].as_str()), (403, Some("cross_site")), "{v}");
    // Either sign alone is enough; so is a JSON body from another site.
    for (name, value) in [
        ("Origin", "http://evil.example"),
        ("Origin", "null"),
        ("Sec-Fetch-Site", "cross-site"),
        ("Sec-Fetch-Site", "same-site"),
    ] {
        let (st, v) = send(
            c.post(s.url("/v1/studies"))
                .header(name, value)
                .json(&glide_study("csrf")),
        )
        .await;
        assert_eq!(st, 403, "{name}: {value}: {v}");
    }
    let (st, _) = send(evil(c.post(s.url("/v1/jobs")).json(&case("csrf", 2)))).await;
    assert_eq!(st, 403);

    // The dashboard's own requests: same origin, JSON.
    let job = submit_as(&c, &s, &own, &very_long_case("mine")).await;
    let id = job["id"].as_str().unwrap().to_string();
    let (st, study) = send(
        c.post(s.url("/v1/studies"))
            .header("Origin", &own)
            .header("Sec-Fetch-Site", "same-origin")
            .json(&glide_study("mine")),
    )
    .await;
    assert_eq!(st, 201, "{study}");
    let sid = study["id"].as_str().unwrap().to_string();

    // Cancels and deletes (no body) from another site: 403, nothing changes.
    for path in [
        format!("/v1/jobs/{id}/cancel"),
        format!("/v1/studies/{sid}/cancel"),
    ] {
        let (st, v) = send(evil(c.post(s.url(&path)))).await;
        assert_eq!(
            (st, v["error"].as_str()),
            (403, Some("cross_site")),
            "{path}: {v}"
        );
    }
    for path in [format!("/v1/jobs/{id}"), format!("/v1/studies/{sid}")] {
        let (st, _) = send(evil(c.delete(s.url(&path)))).await;
        assert_eq!(st, 403, "{path}");
    }
    let (st, _) = send(evil(
        c.patch(s.url(&format!("/v1/jobs/{id}")))
            .json(&json!({"note": "pwned", "version": 0})),
    ))
    .await;
    assert_eq!(st, 403);
    let (st, _) = send(evil(
        c.post(s.url("/dashboard/session"))
            .json(&json!({"token": "x"})),
    ))
    .await;
    assert_eq!(st, 403);

    // 415 on every route with a body, not only `POST /v1/jobs`.
    let version = job_detail(&c, &s, &id).await["annotation_version"].clone();
    let patch = json!({"note": "plain", "version": version}).to_string();
    for (method, path, body) in [
        ("POST", "/v1/studies".to_string(), body.clone()),
        ("POST", "/v1/jobs/import".to_string(), "{}".to_string()),
        (
            "POST",
            "/v1/tokens".to_string(),
            r#"{"name":"t","role":"viewer"}"#.to_string(),
        ),
        ("PATCH", format!("/v1/jobs/{id}"), patch.clone()),
        ("PATCH", format!("/v1/studies/{sid}"), patch.clone()),
        ("POST", format!("/v1/jobs/{id}/cancel"), "x".to_string()),
    ] {
        for ct in [
            Some("text/plain"),
            Some("application/x-www-form-urlencoded"),
            Some("multipart/form-data; boundary=x"),
            None,
        ] {
            let m = reqwest::Method::from_bytes(method.as_bytes()).unwrap();
            let mut r = c.request(m, s.url(&path)).body(body.clone());
            if let Some(ct) = ct {
                r = r.header("Content-Type", ct);
            }
            let (st, v) = send(r).await;
            assert_eq!(
                (st, v["error"].as_str()),
                (415, Some("unsupported_media_type")),
                "{method} {path} {ct:?}: {v}"
            );
        }
    }

    // Nothing of the attacks was stored or changed: our job, our study and
    // its three points.
    assert_eq!(stored(&c, &s).await, (4, 1));
    let (_, v) = get_json(&c, &s.url("/v1/jobs?name=csrf")).await;
    assert_eq!(v["total"], 0, "{v}");
    let j = job_detail(&c, &s, &id).await;
    assert_eq!(j["note"], "", "{j}");
    assert!(!is_terminal(j["status"].as_str().unwrap()), "{j}");
    let (_, st_detail) = get_json(&c, &s.url(&format!("/v1/studies/{sid}"))).await;
    assert_ne!(st_detail["status"], "cancelled", "{st_detail}");
    let (_, tokens) = get_json(&c, &s.url("/v1/tokens")).await;
    assert_eq!(tokens["tokens"], json!([]), "{tokens}");

    // Same-origin cancels, a PATCH and clients that are no browser still work.
    let (st, v) = send(
        c.patch(s.url(&format!("/v1/jobs/{id}")))
            .header("Origin", &own)
            .json(&json!({"note": "ok", "version": version})),
    )
    .await;
    assert_eq!(st, 200, "{v}");
    let (st, v) = send(
        c.post(s.url(&format!("/v1/studies/{sid}/cancel")))
            .header("Origin", &own),
    )
    .await;
    assert_eq!(st, 202, "{v}");
    cancel_through(&c, &s, &id).await;
}

async fn submit_as(c: &reqwest::Client, s: &Server, origin: &str, case: &Value) -> Value {
    let (st, v) = send(
        c.post(s.url("/v1/jobs"))
            .header("Origin", origin)
            .json(case),
    )
    .await;
    assert_eq!(st, 201, "{v}");
    v
}

async fn job_detail(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    let (st, v) = get_json(c, &s.url(&format!("/v1/jobs/{id}"))).await;
    assert_eq!(st, 200, "{v}");
    v
}

/// Every user string has its bound, answered 422 naming the field (400
/// for a query filter); the bound itself is accepted.
async fn user_strings_are_bounded(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "edge.db").await;
    let s = Server::start(&db, 1);
    let c = client();

    let named = |n: String| {
        let mut v = case("x", 1);
        v["name"] = json!(n);
        v
    };
    // The report's 900 kB name, and one character over the bound.
    for name in ["n".repeat(900_000), "n".repeat(201), "é".repeat(201)] {
        let (st, v) = send(c.post(s.url("/v1/jobs")).json(&named(name))).await;
        assert_eq!((st, v["field"].as_str()), (422, Some("name")), "{v}");
    }
    let id = submit(&c, &s, &named("é".repeat(200))).await["id"]
        .as_str()
        .unwrap()
        .to_string();

    // Tags: 64 characters each, 32 per job; notes 64 KiB.
    let patch = |body: Value| c.patch(s.url(&format!("/v1/jobs/{id}"))).json(&body);
    for (body, field) in [
        (json!({"tags": ["t".repeat(65)], "version": 0}), "tags[0]"),
        (
            json!({"tags": (0..33).map(|i| format!("t{i}")).collect::<Vec<_>>(), "version": 0}),
            "tags",
        ),
        (
            json!({"note": "x".repeat(64 * 1024 + 1), "version": 0}),
            "note",
        ),
    ] {
        let (st, v) = send(patch(body)).await;
        assert_eq!((st, v["field"].as_str()), (422, Some(field)), "{v}");
    }
    let (st, v) = send(patch(json!({
        "tags": (0..32).map(|i| format!("{i}{}", "t".repeat(62))).collect::<Vec<_>>(),
        "note": "x".repeat(64 * 1024),
        "version": 0,
    })))
    .await;
    assert_eq!(st, 200, "the bounds themselves are accepted: {v}");

    // Study names and token names.
    let mut study = glide_study(&"s".repeat(201));
    let (st, v) = send(c.post(s.url("/v1/studies")).json(&study)).await;
    assert_eq!((st, v["field"].as_str()), (422, Some("name")), "{v}");
    study["base_case"]["name"] = json!("b".repeat(201));
    study["name"] = json!("ok");
    let (st, v) = send(c.post(s.url("/v1/studies")).json(&study)).await;
    assert_eq!(
        (st, v["field"].as_str()),
        (422, Some("base_case.name")),
        "{v}"
    );
    let (st, v) = send(
        c.post(s.url("/v1/tokens"))
            .json(&json!({"name": "t".repeat(65), "role": "viewer"})),
    )
    .await;
    assert_eq!((st, v["field"].as_str()), (422, Some("name")), "{v}");

    // Query filters of absurd length.
    let long = "q".repeat(201);
    for (path, field) in [
        (format!("/v1/jobs?name={long}"), "name"),
        (format!("/v1/jobs?q={long}"), "q"),
        (format!("/v1/jobs?owner={long}"), "owner"),
        (format!("/v1/jobs?study_id={long}"), "study_id"),
        (format!("/v1/studies?owner={long}"), "owner"),
        (format!("/v1/jobs?tag={}", "t".repeat(65)), "tag"),
    ] {
        let (st, v) = get_json(&c, &s.url(&path)).await;
        assert_eq!((st, v["field"].as_str()), (400, Some(field)), "{path}: {v}");
    }
    let (st, v) = get_json(&c, &s.url(&format!("/v1/jobs?name={}", "é".repeat(200)))).await;
    assert_eq!((st, v["total"].as_u64()), (200, Some(1)), "{v}");

    // Only the job at the bound was stored; one page of the list stays small.
    assert_eq!(stored(&c, &s).await, (1, 0));
    let (_, tokens) = get_json(&c, &s.url("/v1/tokens")).await;
    assert_eq!(tokens["tokens"], json!([]), "{tokens}");
    let page = c
        .get(s.url("/v1/jobs?limit=50"))
        .send()
        .await
        .unwrap()
        .bytes()
        .await
        .unwrap();
    assert!(page.len() < 8 * 1024, "{} bytes", page.len());
    cancel_if_running(&c, &s, &id).await;
}

async fn cancel_if_running(c: &reqwest::Client, s: &Server, id: &str) {
    let _ = c
        .post(s.url(&format!("/v1/jobs/{id}/cancel")))
        .send()
        .await
        .unwrap();
}

/// Whether a response body could hold a database's own words.
fn leaks_database_text(body: &str) -> bool {
    let lower = body.to_ascii_lowercase();
    [
        "sqlx",
        "sqlite",
        "postgres",
        "database",
        "invalid byte sequence",
        "0x00",
        "error returned from",
        "sqlstate",
    ]
    .iter()
    .any(|w| lower.contains(w))
}

/// NUL in any user string: 422 naming the field on both backends (404 in
/// a path), never a 500 with the database's words.
async fn nul_is_refused_on_every_backend(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "edge.db").await;
    let s = Server::start(&db, 1);
    let c = client();
    let id = submit(&c, &s, &case("plain", 1)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_finished(&c, &s, &id, T).await;

    let with = |edit: &dyn Fn(&mut Value)| {
        let mut v = case("x", 1);
        edit(&mut v);
        v
    };
    let mut study = glide_study("a\u{0}b");
    let mut attempts: Vec<(reqwest::RequestBuilder, u16, Option<&str>)> = vec![
        (
            c.post(s.url("/v1/jobs"))
                .json(&with(&|v| v["name"] = json!("a\u{0}b"))),
            422,
            Some("name"),
        ),
        (
            c.post(s.url("/v1/jobs"))
                .json(&with(&|v| v["warm_start"] = json!({"job_id": "a\u{0}b"}))),
            422,
            Some("warm_start.job_id"),
        ),
        (
            c.patch(s.url(&format!("/v1/jobs/{id}")))
                .json(&json!({"note": "a\u{0}b", "version": 0})),
            422,
            Some("note"),
        ),
        (c.post(s.url("/v1/studies")).json(&study), 422, Some("name")),
        (
            c.post(s.url("/v1/tokens"))
                .json(&json!({"name": "a\u{0}b", "role": "viewer"})),
            422,
            Some("name"),
        ),
        (c.get(s.url("/v1/jobs?name=a%00b")), 422, Some("name")),
        (c.get(s.url("/v1/jobs?q=a%00b")), 422, Some("q")),
        (c.get(s.url("/v1/jobs?owner=%00")), 422, Some("owner")),
        (c.get(s.url("/v1/jobs?study_id=%00")), 422, Some("study_id")),
        (c.get(s.url("/v1/studies?owner=%00")), 422, Some("owner")),
        (
            c.get(s.url(&format!("/dashboard/compare/mass.svg?jobs={id},%00"))),
            422,
            Some("jobs"),
        ),
        (c.get(s.url("/v1/jobs/a%00b")), 404, None),
        (c.get(s.url("/v1/studies/a%00b/results")), 404, None),
        (c.delete(s.url("/v1/tokens/a%00b")), 404, None),
    ];
    study["name"] = json!("ok");
    study["base_case"]["name"] = json!("a\u{0}b");
    attempts.push((
        c.post(s.url("/v1/studies")).json(&study),
        422,
        Some("base_case.name"),
    ));
    for (r, status, field) in attempts {
        let r = r.build().unwrap();
        let what = format!("{} {}", r.method(), r.url());
        let resp = c.execute(r).await.unwrap();
        let st = resp.status().as_u16();
        let text = resp.text().await.unwrap();
        assert_eq!(st, status, "{what}: {text}");
        assert!(!leaks_database_text(&text), "{what}: {text}");
        if let Some(f) = field {
            let v: Value = serde_json::from_str(&text).unwrap();
            assert_eq!(v["field"].as_str(), Some(f), "{what}: {v}");
        }
    }
    assert_eq!(stored(&c, &s).await, (1, 0));
    assert_eq!(job_detail(&c, &s, &id).await["note"], "");
}

/// Every route that is public, by design: the health check, the spec, the
/// dashboard's page shell (it holds no data and sends a visitor without a
/// session to sign in), its embedded files, examples and enums, and sign-in.
/// docs/service.md ("Security") lists the same.
const PUBLIC_ROUTES: [&str; 16] = [
    "/healthz",
    "/openapi.yaml",
    "/dashboard/session",
    "/",
    "/jobs/{id}",
    "/compare",
    "/submit",
    "/signin",
    "/docs/cases",
    "/dashboard",
    "/dashboard/",
    "/dashboard/assets/{file}",
    "/dashboard/examples.json",
    "/dashboard/enums.json",
    "/studies",
    "/studies/{id}",
];

/// A route's path with its parameters filled in (real ids of this server).
fn concrete(path: &str, job: &str, study: &str) -> String {
    let study_path = path.starts_with("/v1/studies/")
        || path.starts_with("/studies/")
        || path.starts_with("/dashboard/studies/");
    let mut out = path
        .replace("{id}", if study_path { study } else { job })
        .replace(
            "{figure}",
            if study_path {
                "mass.svg"
            } else {
                "convergence.svg"
            },
        )
        .replace("{name}", "admin")
        .replace("{file}", "main.js");
    assert!(
        !out.contains('{'),
        "{path}: a parameter this test has no value for; add one"
    );
    if path.starts_with("/dashboard/compare/") {
        out.push_str(&format!("?jobs={job}"));
    }
    out
}

/// The router's own table, walked: every route but the documented
/// public ones answers 401 without credentials, whatever the method.
async fn every_route_but_the_public_ones_needs_identity(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "edge.db").await;
    let admin = create_token(&db, "admin", "admin");
    let s = Server::start_with(&db, 1, &["--auth", "on"]);
    let c = client_as(&admin);
    let job = submit(&c, &s, &case("walk", 2)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_finished(&c, &s, &job, T).await;
    let mut study = glide_study("walk");
    study["base_case"] = case("point", 2);
    let (st, v) = send(c.post(s.url("/v1/studies")).json(&study)).await;
    assert_eq!(st, 201, "{v}");
    let study = v["id"].as_str().unwrap().to_string();
    poll(T, "the study to finish", || async {
        let (_, v) = get_json(&c, &s.url(&format!("/v1/studies/{study}"))).await;
        (v["status"] == "finished").then_some(())
    })
    .await;
    let before = stored(&c, &s).await;

    // The figure of the report answers with a token, so its 401 below is the check.
    let fig = format!("/dashboard/studies/{study}/mass.svg");
    let r = c.get(s.url(&fig)).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 200, "{fig} with a token");

    let anonymous = client();
    let routes = edlopt::service::routes();
    let mut public: Vec<&str> = routes
        .iter()
        .filter(|r| r.access == edlopt::web::Access::Public)
        .map(|r| r.path)
        .collect();
    public.sort_unstable();
    let mut documented = PUBLIC_ROUTES.to_vec();
    documented.sort_unstable();
    assert_eq!(
        public, documented,
        "a public route changed: update the list and the docs"
    );

    let mut walked = Vec::new();
    for r in routes
        .iter()
        .filter(|r| r.access == edlopt::web::Access::Identity)
    {
        let url = s.url(&concrete(r.path, &job, &study));
        let mut unauthorized = 0;
        for m in ["GET", "POST", "PATCH", "PUT", "DELETE"] {
            let m = reqwest::Method::from_bytes(m.as_bytes()).unwrap();
            let mut req = anonymous.request(m.clone(), &url);
            if m != reqwest::Method::GET {
                req = req.json(&json!({}));
            }
            let resp = req.send().await.unwrap();
            let st = resp.status().as_u16();
            assert!(
                st == 401 || st == 405,
                "{m} {} without credentials: {st}",
                r.path
            );
            if st == 401 {
                assert!(resp.headers().contains_key("www-authenticate"));
                unauthorized += 1;
            }
        }
        assert!(unauthorized > 0, "{}: no method answered 401", r.path);
        walked.push(r.path);
    }
    for p in [
        "/dashboard/studies/{id}/{figure}",
        "/v1/jobs",
        "/v1/tokens/{name}",
    ] {
        assert!(walked.contains(&p), "{p} not walked: {walked:?}");
    }

    // The public ones do answer without credentials (GET; sign-in is a POST).
    for p in PUBLIC_ROUTES.iter().filter(|p| **p != "/dashboard/session") {
        let url = s.url(&concrete(p, &job, &study));
        let st = anonymous.get(&url).send().await.unwrap().status().as_u16();
        assert_eq!(st, 200, "{p}");
    }
    // Nothing the walk sent was stored or removed.
    assert_eq!(stored(&c, &s).await, before);
    let (_, tokens) = get_json(&c, &s.url("/v1/tokens")).await;
    assert_eq!(tokens["tokens"].as_array().unwrap().len(), 1, "{tokens}");
}

/// Sign-in returns to a path of this origin only: any other `next` is
/// redirected away before the page can use it.
async fn sign_in_never_redirects_off_site(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "edge.db").await;
    let s = Server::start_with(&db, 1, &["--auth", "on"]);
    let c = reqwest::Client::builder()
        .no_proxy()
        .redirect(reqwest::redirect::Policy::none())
        .build()
        .unwrap();
    for next in [
        "%2F%5C127.0.0.1:42891%2Fredirected",
        "%2F%2Fevil.example",
        "https:%2F%2Fevil.example",
        "evil.example",
        "%2F%09%2Fevil.example",
        "%2F%0A%2Fevil.example",
        "javascript:alert(1)",
        "",
    ] {
        let r = c
            .get(s.url(&format!("/signin?next={next}")))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 303, "{next}");
        assert_eq!(r.headers()["location"], "/signin", "{next}");
    }
    for next in ["%2F", "%2Fjobs%2Fabc%3Fx%3D1", "%2Fstudies"] {
        let r = c
            .get(s.url(&format!("/signin?next={next}")))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 200, "{next}");
    }
    let r = c.get(s.url("/signin")).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 200);
    // The page applies the same rule to what it reads.
    let js = c
        .get(s.url("/dashboard/assets/team.js"))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    assert!(js.contains("const safeNext = localPath(params.get('next'), location.origin);"));
}

/// A body that does not arrive within `--body-timeout-s`: 408 and the
/// connection closed, for a short `Content-Length`, a chunked body that
/// never ends and a huge declared length; nothing stored.
async fn slow_bodies_are_cut_with_408(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "edge.db").await;
    let admin = create_token(&db, "admin", "admin");
    let s = Server::start_with(&db, 1, &["--auth", "on", "--body-timeout-s", "2"]);
    let c = client_as(&admin);
    let host = addr(&s);
    let head = |method: &str, path: &str, framing: &str| {
        format!(
            "{method} {path} HTTP/1.1\r\nHost: {host}\r\nAuthorization: Bearer {admin}\r\n\
             Content-Type: application/json\r\n{framing}\r\n"
        )
    };
    for (method, path, framing, sent) in [
        (
            "POST",
            "/v1/jobs",
            "Content-Length: 1000\r\n",
            "{\"name\":\"x",
        ),
        (
            "POST",
            "/v1/jobs",
            "Transfer-Encoding: chunked\r\n",
            "5\r\n{\"nam\r\n",
        ),
        (
            "POST",
            "/v1/studies",
            "Content-Length: 1000\r\n",
            "{\"name\":\"x",
        ),
        (
            "PATCH",
            "/v1/jobs/x",
            "Content-Length: 1000\r\n",
            "{\"note\":\"x",
        ),
        (
            "POST",
            "/v1/tokens",
            "Content-Length: 1000\r\n",
            "{\"name\":\"x",
        ),
    ] {
        let request = format!("{}{sent}", head(method, path, framing));
        let (resp, took, closed) = raw(&s, request.as_bytes(), Duration::from_secs(15));
        assert!(
            resp.starts_with("HTTP/1.1 408"),
            "{method} {path} {framing}: {resp}"
        );
        assert!(
            resp.to_ascii_lowercase().contains("connection: close"),
            "{resp}"
        );
        assert!(resp.contains("request_timeout"), "{resp}");
        assert!(closed, "{method} {path}: connection held open");
        assert!(
            took >= Duration::from_millis(1900) && took < Duration::from_secs(10),
            "{method} {path}: {took:?}"
        );
    }
    // A declared 100 MB, 10 bytes sent: cut at the deadline like the others.
    let request = format!(
        "{}{}",
        head("POST", "/v1/jobs", "Content-Length: 100000000\r\n"),
        "{\"name\":\"x"
    );
    let (resp, took, closed) = raw(&s, request.as_bytes(), Duration::from_secs(15));
    assert!(resp.starts_with("HTTP/1.1 408"), "{resp}");
    assert!(
        closed && took >= Duration::from_millis(1900) && took < Duration::from_secs(10),
        "{took:?}"
    );
    // The server still serves, and stored nothing.
    assert_eq!(stored(&c, &s).await, (0, 0));
    let (_, tokens) = get_json(&c, &s.url("/v1/tokens")).await;
    assert_eq!(tokens["tokens"].as_array().unwrap().len(), 1, "{tokens}");
    // A body that arrives in time, slowly, is served.
    let body = case("slow but whole", 1).to_string();
    let mut t = TcpStream::connect(&host).unwrap();
    t.set_read_timeout(Some(Duration::from_secs(15))).unwrap();
    write!(
        t,
        "{}",
        head(
            "POST",
            "/v1/jobs",
            &format!("Content-Length: {}\r\nConnection: close\r\n", body.len())
        )
    )
    .unwrap();
    let (a, b) = body.split_at(body.len() / 2);
    t.write_all(a.as_bytes()).unwrap();
    std::thread::sleep(Duration::from_millis(800));
    t.write_all(b.as_bytes()).unwrap();
    let mut out = String::new();
    let _ = t.read_to_string(&mut out);
    assert!(out.starts_with("HTTP/1.1 201"), "{out}");
    assert_eq!(stored(&c, &s).await, (1, 0));
}

async fn sign_in_cookie(
    c: &reqwest::Client,
    s: &Server,
    token: &str,
    proto: Option<&str>,
) -> String {
    let mut r = c
        .post(s.url("/dashboard/session"))
        .header("Origin", &s.base)
        .json(&json!({ "token": token }));
    if let Some(p) = proto {
        r = r.header("X-Forwarded-Proto", p);
    }
    let r = r.send().await.unwrap();
    assert_eq!(r.status().as_u16(), 200);
    r.headers()["set-cookie"].to_str().unwrap().to_string()
}

/// `Secure` on the session cookie when a trusted proxy says the browser
/// came over TLS, not when anyone else says so; two `Host` headers are 400.
async fn secure_cookie_behind_a_trusted_proxy_and_one_host(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "edge.db").await;
    let ann = create_token(&db, "ann", "editor");
    let c = client();
    let secure = |cookie: &str| cookie.split(';').any(|a| a.trim() == "Secure");
    {
        let s = Server::start_with(&db, 1, &["--auth", "on", "--trusted-proxy", "127.0.0.1"]);
        assert!(secure(&sign_in_cookie(&c, &s, &ann, Some("https")).await));
        assert!(secure(
            &sign_in_cookie(&c, &s, &ann, Some("http, https")).await
        ));
        assert!(!secure(&sign_in_cookie(&c, &s, &ann, None).await));
        assert!(!secure(&sign_in_cookie(&c, &s, &ann, Some("http")).await));
        // Signing out over TLS clears a Secure cookie.
        let r = c
            .delete(s.url("/dashboard/session"))
            .header("Origin", &s.base)
            .header("X-Forwarded-Proto", "https")
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 204);
        assert!(secure(r.headers()["set-cookie"].to_str().unwrap()));
    }
    // The peer (127.0.0.1) is not the trusted proxy: the header is ignored.
    let s = Server::start_with(&db, 1, &["--auth", "on", "--trusted-proxy", "10.9.9.9"]);
    assert!(!secure(&sign_in_cookie(&c, &s, &ann, Some("https")).await));
    drop(s);
    let s = Server::start_with(&db, 1, &["--auth", "on"]);
    assert!(!secure(&sign_in_cookie(&c, &s, &ann, Some("https")).await));

    // Two Host headers, the first ours: refused, whatever the order.
    let host = addr(&s);
    let body = case("two hosts", 1).to_string();
    for (first, second) in [
        (host.as_str(), "evil.example"),
        ("evil.example", host.as_str()),
        (host.as_str(), host.as_str()),
    ] {
        let request = format!(
            "POST /v1/jobs HTTP/1.1\r\nHost: {first}\r\nHost: {second}\r\n\
             Authorization: Bearer {ann}\r\nContent-Type: application/json\r\n\
             Content-Length: {}\r\nConnection: close\r\n\r\n{body}",
            body.len()
        );
        let (resp, _, _) = raw(&s, request.as_bytes(), Duration::from_secs(15));
        assert!(resp.starts_with("HTTP/1.1 400"), "{first} {second}: {resp}");
        assert!(resp.contains("\"field\":\"Host\""), "{resp}");
    }
    let ca = client_as(&ann);
    assert_eq!(stored(&ca, &s).await, (0, 0));
}

both_backends!(
    cross_site_requests_are_refused_in_every_mode,
    user_strings_are_bounded,
    nul_is_refused_on_every_backend,
    every_route_but_the_public_ones_needs_identity,
    sign_in_never_redirects_off_site,
    slow_bodies_are_cut_with_408,
    secure_cookie_behind_a_trusted_proxy_and_one_host,
);
