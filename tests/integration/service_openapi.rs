//! `openapi.yaml` and the server agree: every documented path and method
//! answers with a documented status and content type; undocumented paths and
//! methods do not answer (404 / 405). The dashboard's routes (`/`,
//! `/dashboard/...` and its page paths) are its own and are left out.

use crate::common;

use std::time::Duration;

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(120);

/// Paths served by the dashboard router, not described by openapi.yaml.
const DASHBOARD_PREFIXES: [&str; 6] = [
    "/dashboard",
    "/jobs/",
    "/compare",
    "/submit",
    "/favicon",
    "/studies",
];

/// A one-point study of the glide baseline (3 iterations).
fn study_body(name: &str) -> Value {
    json!({"name": name, "base_case": case(name, 3), "sweep": {"kind": "grid",
           "parameters": [{"path": "constraints.q_max_pa", "values": [500]}]}})
}

fn spec() -> Value {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml")).unwrap();
    serde_norway::from_str(&text).expect("openapi.yaml parses as YAML")
}

fn resolve<'a>(spec: &'a Value, v: &'a Value) -> &'a Value {
    match v.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let ptr = r.trim_start_matches('#');
            spec.pointer(ptr)
                .unwrap_or_else(|| panic!("dangling $ref {r}"))
        }
        None => v,
    }
}

#[test]
fn spec_is_openapi_31_and_every_ref_resolves() {
    let s = spec();
    assert_eq!(s["openapi"], "3.1.0");
    fn walk(spec: &Value, v: &Value) {
        match v {
            Value::Object(o) => {
                if let Some(r) = o.get("$ref").and_then(Value::as_str) {
                    assert!(
                        spec.pointer(r.trim_start_matches('#')).is_some(),
                        "dangling $ref {r}"
                    );
                }
                o.values().for_each(|x| walk(spec, x));
            }
            Value::Array(a) => a.iter().for_each(|x| walk(spec, x)),
            _ => {}
        }
    }
    walk(&s, &s);
    // The served file is the top-level one.
    assert_eq!(
        edlopt::api::OPENAPI_YAML,
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml")).unwrap()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_documented_operation_answers_as_documented_and_nothing_else_does() {
    let spec = spec();
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&dir.path().join("jobs.db"), 1);
    let c = client();

    // A finished job to aim the per-job routes at.
    let id = submit(&c, &s, &case("openapi", 3)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_finished(&c, &s, &id, T).await;
    // DELETE is aimed at another job, so the other routes still find theirs.
    let doomed = submit(&c, &s, &case("openapi delete", 1)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    // A finished study for the per-study routes.
    let r = c
        .post(s.url("/v1/studies"))
        .json(&study_body("openapi study"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 201);
    let study_id = r.json::<Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    poll(T, "study to finish", || async {
        let (_, v) = get_json(&c, &s.url(&format!("/v1/studies/{study_id}"))).await;
        (v["status"] == "finished").then_some(())
    })
    .await;

    let paths = spec["paths"].as_object().unwrap();
    let mut checked = 0;
    for (path, item) in paths {
        assert!(
            path.starts_with("/v1/") || path == "/healthz" || path == "/openapi.yaml",
            "unexpected documented path {path}"
        );
        let target = if path.starts_with("/v1/studies/") {
            &study_id
        } else {
            &id
        };
        let url = s.url(&path.replace("{id}", target).replace("{name}", "nobody"));
        for (method, op) in item.as_object().unwrap() {
            if method == "parameters" {
                continue;
            }
            let req = match method.as_str() {
                "get" => c.get(&url),
                "post" => c.post(&url),
                "patch" => c.patch(&url),
                "delete" => {
                    c.delete(s.url(&path.replace("{id}", &doomed).replace("{name}", "nobody")))
                }
                m => panic!("unexpected method {m}"),
            };
            let req = if path == "/v1/jobs" && method == "post" {
                req.json(&case("openapi submit", 1))
            } else if path == "/v1/studies" && method == "post" {
                req.json(&study_body("openapi submit study"))
            } else {
                req
            };
            let resp = req.send().await.unwrap();
            let status = resp.status().as_u16().to_string();
            let ct = resp
                .headers()
                .get("content-type")
                .and_then(|v| v.to_str().ok())
                .unwrap_or("")
                .to_string();
            let responses = &op["responses"];
            let documented = responses
                .get(&status)
                .unwrap_or_else(|| panic!("{method} {path} answered undocumented {status}"));
            let documented = resolve(&spec, documented);
            let types: Vec<&String> = documented["content"]
                .as_object()
                .map(|o| o.keys().collect())
                .unwrap_or_default();
            // A response documented without content (204) has none.
            assert!(
                (types.is_empty() && ct.is_empty())
                    || types.iter().any(|t| ct.starts_with(t.as_str())),
                "{method} {path} -> {status} with content-type {ct:?}, documented {types:?}"
            );
            if ct.starts_with("application/json") {
                let body: Value = resp.json().await.unwrap();
                if let Some(Value::Array(req)) =
                    resolve(&spec, &documented["content"]["application/json"]["schema"])
                        .get("required")
                {
                    for k in req {
                        assert!(
                            body.get(k.as_str().unwrap()).is_some(),
                            "{method} {path}: body lacks {k}: {body}"
                        );
                    }
                }
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 28, "documented operations");

    // Documented error responses that need a particular state.
    let unknown = "00000000-0000-4000-8000-000000000000";
    for (method, path, status) in [
        ("get", format!("/v1/jobs/{unknown}"), "404"),
        ("get", format!("/v1/jobs/{unknown}/result"), "404"),
        ("post", format!("/v1/jobs/{id}/cancel"), "409"),
        ("get", "/v1/jobs?status=nope".to_string(), "400"),
        ("get", format!("/v1/studies/{unknown}"), "404"),
        ("get", format!("/v1/studies/{unknown}/history"), "404"),
        ("delete", format!("/v1/studies/{unknown}"), "404"),
        ("get", "/v1/studies?status=nope".to_string(), "400"),
        ("get", "/v1/studies?tag=no%20space".to_string(), "400"),
    ] {
        let templ = path
            .split('?')
            .next()
            .unwrap()
            .replace(unknown, "{id}")
            .replace(id.as_str(), "{id}");
        let op = &spec["paths"][&templ][method];
        assert!(
            op["responses"].get(status).is_some(),
            "{method} {templ} does not document {status}"
        );
        let r = match method {
            "get" => c.get(s.url(&path)),
            "delete" => c.delete(s.url(&path)),
            _ => c.post(s.url(&path)),
        }
        .send()
        .await
        .unwrap();
        assert_eq!(r.status().as_u16().to_string(), status, "{method} {path}");
    }
    let r = c
        .post(s.url("/v1/jobs"))
        .json(&json!({"problem": "glide"}))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 422);
    assert!(
        spec["paths"]["/v1/jobs"]["post"]["responses"]
            .get("422")
            .is_some()
    );
    let r = c
        .post(s.url("/v1/studies"))
        .json(&json!({"base_case": case("x", 1), "sweep": {"kind": "grid", "parameters": []}}))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 422);

    // Undocumented paths do not exist; documented paths refuse other methods.
    for p in [
        "/v1".to_string(),
        "/v1/".to_string(),
        "/v1/job".to_string(),
        "/v2/jobs".to_string(),
        format!("/v1/jobs/{id}/nope"),
        format!("/v1/jobs/{id}/result/extra"),
        "/health".to_string(),
        "/openapi.json".to_string(),
        "/metrics".to_string(),
        "/v1/study".to_string(),
        format!("/v1/studies/{study_id}/nope"),
    ] {
        assert!(!DASHBOARD_PREFIXES.iter().any(|d| p.starts_with(d)));
        let r = c.get(s.url(&p)).send().await.unwrap();
        assert_eq!(r.status().as_u16(), 404, "GET {p}");
        let e: Value = r.json().await.unwrap();
        assert_eq!(e["error"], "not_found");
    }
    for (path, item) in paths {
        let target = if path.starts_with("/v1/studies/") {
            &study_id
        } else {
            &id
        };
        let url = s.url(&path.replace("{id}", target).replace("{name}", "nobody"));
        for m in ["get", "post", "put", "delete", "patch"] {
            if item.get(m).is_some() {
                continue;
            }
            let method = reqwest::Method::from_bytes(m.to_uppercase().as_bytes()).unwrap();
            let r = c.request(method, &url).send().await.unwrap();
            assert!(
                [404, 405].contains(&r.status().as_u16()),
                "{m} {path} answered {}",
                r.status()
            );
        }
    }

    // The served document is the file.
    let r = c.get(s.url("/openapi.yaml")).send().await.unwrap();
    assert_eq!(r.text().await.unwrap(), edlopt::api::OPENAPI_YAML);
}

/// With auth on, every `/v1` operation documents and answers 401 without a
/// token (with `WWW-Authenticate: Bearer`); the open routes need none.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn without_a_token_every_v1_operation_answers_the_documented_401() {
    let spec = spec();
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start_with(&dir.path().join("jobs.db"), 1, &["--auth", "on"]);
    let c = client();
    let global = &spec["security"][0]["bearerAuth"];
    assert!(global.is_array(), "bearerAuth is the default security");
    assert_eq!(
        spec["components"]["securitySchemes"]["bearerAuth"]["scheme"],
        "bearer"
    );
    let id = "00000000-0000-4000-8000-000000000000";
    let mut n = 0;
    for (path, item) in spec["paths"].as_object().unwrap() {
        for (method, op) in item.as_object().unwrap() {
            if method == "parameters" {
                continue;
            }
            let open = op.get("security").is_some_and(|s| s == &json!([]));
            let url = s.url(&path.replace("{id}", id).replace("{name}", "nobody"));
            let m = reqwest::Method::from_bytes(method.to_uppercase().as_bytes()).unwrap();
            let r = c.request(m, &url).send().await.unwrap();
            if open {
                assert_eq!(r.status().as_u16(), 200, "{method} {path} is open");
                continue;
            }
            assert_eq!(r.status().as_u16(), 401, "{method} {path}");
            assert!(
                op["responses"].get("401").is_some(),
                "{method} {path} does not document 401"
            );
            let www = r.headers()["www-authenticate"]
                .to_str()
                .unwrap()
                .to_string();
            assert!(www.starts_with("Bearer"), "{www}");
            n += 1;
        }
    }
    assert_eq!(n, 26, "protected operations");
}
