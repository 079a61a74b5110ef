//! Team use end to end: the real binary with `--auth on`, a real
//! SQLite file or PostgreSQL database, tokens made by the real `edlopt token create`, real HTTP.

use crate::common;

use std::path::Path;
use std::time::Duration;

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(120);

fn start_auth(db: impl Into<Db>, workers: usize) -> Server {
    Server::start_with(db, workers, &["--auth", "on"])
}

async fn submit_as(c: &reqwest::Client, s: &Server, case: &Value) -> Value {
    let (st, v) = status_of(c.post(s.url("/v1/jobs")).json(case)).await;
    assert_eq!(st, 201, "{v}");
    v
}

async fn get_as(c: &reqwest::Client, s: &Server, path: &str) -> Value {
    let (st, v) = status_of(c.get(s.url(path))).await;
    assert_eq!(st, 200, "{path}: {v}");
    v
}

fn list_ids(v: &Value) -> Vec<String> {
    v["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["id"].as_str().unwrap().to_string())
        .collect()
}

async fn tokens_roles_and_ownership(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "team.db").await;
    // The token commands work on a database no server has opened yet.
    let viewer = create_token(&db, "vera", "viewer");
    let ann = create_token(&db, "ann", "editor");
    let bob = create_token(&db, "bob", "editor");
    let admin = create_token(&db, "root", "admin");
    let s = start_auth(&db, 1);
    // Tokens existed: no admin token was made at start.
    assert!(!s.log_text().contains("Dashboard sign-in"));

    // No token: 401 with WWW-Authenticate: Bearer and the JSON error.
    let r = client().get(s.url("/v1/jobs")).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 401);
    let www = r.headers()["www-authenticate"]
        .to_str()
        .unwrap()
        .to_string();
    assert!(www.starts_with("Bearer"), "{www}");
    let body: Value = r.json().await.unwrap();
    assert_eq!(body["error"], "unauthorized");
    // A wrong token, a malformed header: 401 too.
    let (st, _) = status_of(client_as("edl_0000").get(s.url("/v1/jobs"))).await;
    assert_eq!(st, 401);
    let (st, _) = status_of(
        client()
            .get(s.url("/v1/jobs"))
            .header("Authorization", "Basic YTpi"),
    )
    .await;
    assert_eq!(st, 401);
    // Open routes need none.
    for p in [
        "/healthz",
        "/openapi.yaml",
        "/dashboard/assets/main.js",
        "/",
    ] {
        let r = client().get(s.url(p)).send().await.unwrap();
        assert_eq!(r.status().as_u16(), 200, "{p}");
    }
    // Data routes of the dashboard do.
    let r = client()
        .get(s.url("/dashboard/compare/q.svg?jobs=x"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 401);

    let (cv, ca, cb, cr) = (
        client_as(&viewer),
        client_as(&ann),
        client_as(&bob),
        client_as(&admin),
    );
    let who = get_as(&ca, &s, "/v1/whoami").await;
    assert_eq!(who, json!({"name": "ann", "role": "editor", "auth": "on"}));

    // Viewer submit: 403. Editor submit: 201 with owner.
    let (st, v) = status_of(cv.post(s.url("/v1/jobs")).json(&very_long_case("v"))).await;
    assert_eq!((st, v["error"].as_str()), (403, Some("forbidden")), "{v}");
    let a1 = submit_as(&ca, &s, &very_long_case("ann long")).await;
    assert_eq!(a1["owner"], "ann");
    let a1 = a1["id"].as_str().unwrap().to_string();
    let a2 = submit_as(&ca, &s, &case("ann short", 3)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let b1 = submit_as(&cb, &s, &case("bob short", 3)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    // Everyone reads everything; the owner is in the summaries and the detail.
    let j = get_as(&cv, &s, &format!("/v1/jobs/{a1}")).await;
    assert_eq!(
        (j["owner"].as_str(), j["annotation_version"].as_u64()),
        (Some("ann"), Some(0))
    );
    assert_eq!(j["tags"], json!([]));
    assert_eq!(j["note"], "");

    // Another editor's cancel / PATCH / DELETE: 403; a viewer's too.
    for c in [&cb, &cv] {
        let (st, v) = status_of(c.post(s.url(&format!("/v1/jobs/{a1}/cancel")))).await;
        assert_eq!(st, 403, "{v}");
        let (st, v) = status_of(
            c.patch(s.url(&format!("/v1/jobs/{a1}")))
                .json(&json!({"tags": ["x"], "version": 0})),
        )
        .await;
        assert_eq!(st, 403, "{v}");
        let (st, v) = status_of(c.delete(s.url(&format!("/v1/jobs/{a1}")))).await;
        assert_eq!(st, 403, "{v}");
    }
    // The owner's: 2xx. Cancel the long one.
    let (st, v) = status_of(ca.post(s.url(&format!("/v1/jobs/{a1}/cancel")))).await;
    assert_eq!(st, 202, "{v}");
    let (st, v) = status_of(
        ca.patch(s.url(&format!("/v1/jobs/{a2}")))
            .json(&json!({"tags": ["baseline", "team/a"], "note": "# ann", "version": 0})),
    )
    .await;
    assert_eq!(st, 200, "{v}");
    assert_eq!(v["annotation_version"], 1);
    // An admin's on anyone's: 2xx.
    let (st, v) = status_of(
        cr.patch(s.url(&format!("/v1/jobs/{b1}")))
            .json(&json!({"tags": ["baseline"], "version": 0})),
    )
    .await;
    assert_eq!(st, 200, "{v}");

    // ?owner= and repeated ?tag= filters.
    let mine = get_as(&cv, &s, "/v1/jobs?owner=ann").await;
    let mut ids = list_ids(&mine);
    ids.sort();
    let mut want = vec![a1.clone(), a2.clone()];
    want.sort();
    assert_eq!(ids, want);
    assert!(
        mine["jobs"]
            .as_array()
            .unwrap()
            .iter()
            .all(|j| j["owner"] == "ann")
    );
    let both = get_as(&cv, &s, "/v1/jobs?tag=baseline&tag=team/a").await;
    assert_eq!(list_ids(&both), vec![a2.clone()]);
    assert_eq!(both["total"], 1);
    assert_eq!(both["jobs"][0]["tags"], json!(["baseline", "team/a"]));
    let one = get_as(&cv, &s, "/v1/jobs?tag=baseline").await;
    assert_eq!(list_ids(&one), vec![b1.clone(), a2.clone()]);
    let (st, v) = status_of(cv.get(s.url("/v1/jobs?tag=bad%20tag"))).await;
    assert_eq!((st, v["field"].as_str()), (400, Some("tag")), "{v}");

    // History names the actors.
    wait_finished_as(&ca, &s, &a1).await;
    let h = get_as(&cv, &s, &format!("/v1/jobs/{a1}/history")).await;
    let entries = h["history"].as_array().unwrap();
    let find = |action: &str, status: Option<&str>| {
        entries
            .iter()
            .find(|e| e["action"] == action && status.is_none_or(|s| e["status"] == s))
            .unwrap_or_else(|| panic!("{action} {status:?} in {h}"))
            .clone()
    };
    assert_eq!(find("submit", None)["actor"], "ann");
    assert_eq!(find("status", Some("queued"))["actor"], "ann");
    assert_eq!(find("cancel", None)["actor"], "ann");
    assert_eq!(find("status", Some("cancelled"))["actor"], "ann");
    let h = get_as(&cv, &s, &format!("/v1/jobs/{b1}/history")).await;
    let ann_entry = h["history"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["action"] == "annotate")
        .cloned()
        .unwrap();
    assert_eq!(ann_entry["actor"], "root");
    assert_eq!(ann_entry["detail"]["tags"], json!(["baseline"]));

    // Admin deletes bob's job: 204; the owner deletes his own too.
    let (st, _) = status_of(cr.delete(s.url(&format!("/v1/jobs/{b1}")))).await;
    assert_eq!(st, 204);
    let (st, _) = status_of(cb.get(s.url(&format!("/v1/jobs/{b1}")))).await;
    assert_eq!(st, 404);
}

async fn wait_finished_as(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    poll(T, "job to finish", || async {
        let (_, j) = status_of(c.get(s.url(&format!("/v1/jobs/{id}")))).await;
        is_terminal(j["status"].as_str().unwrap_or("")).then_some(j)
    })
    .await
}

async fn annotations_versions_delete_and_gc(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "team.db").await;
    let ann = create_token(&db, "ann", "editor");
    let s = start_auth(&db, 1);
    let ca = client_as(&ann);
    let keep = submit_as(&ca, &s, &case("keep", 2)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let gone = submit_as(&ca, &s, &very_long_case("to delete")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_finished_as(&ca, &s, &keep).await;

    // Validation names the field.
    for (body, field) in [
        (json!({"tags": ["ok"]}), "version"),
        (json!({"tags": ["no space"], "version": 0}), "tags[0]"),
        (json!({"tags": vec!["t"; 33], "version": 0}), "tags"),
        (
            json!({"note": "x".repeat(64 * 1024 + 1), "version": 0}),
            "note",
        ),
        (json!({"tags": "notalist", "version": 0}), "tags"),
        (json!({"colour": "red", "version": 0}), "colour"),
    ] {
        let (st, v) = status_of(ca.patch(s.url(&format!("/v1/jobs/{keep}"))).json(&body)).await;
        assert_eq!((st, v["field"].as_str()), (422, Some(field)), "{v}");
    }
    // Two people edit from version 0: the second is refused with the first's annotations.
    let (st, v) = status_of(
        ca.patch(s.url(&format!("/v1/jobs/{keep}")))
            .json(&json!({"note": "first **edit**", "tags": ["a"], "version": 0})),
    )
    .await;
    assert_eq!(
        (st, v["annotation_version"].as_u64()),
        (200, Some(1)),
        "{v}"
    );
    let (st, v) = status_of(
        ca.patch(s.url(&format!("/v1/jobs/{keep}")))
            .json(&json!({"note": "second edit", "version": 0})),
    )
    .await;
    assert_eq!(st, 409, "{v}");
    assert_eq!(v["error"], "version_conflict");
    assert_eq!(v["version"], 1);
    assert_eq!(v["current"]["note"], "first **edit**");
    assert_eq!(v["current"]["tags"], json!(["a"]));
    // Two concurrent edits from the same version: exactly one wins.
    let (r1, r2) = tokio::join!(
        status_of(
            ca.patch(s.url(&format!("/v1/jobs/{keep}")))
                .json(&json!({"tags": ["x"], "version": 1})),
        ),
        status_of(
            ca.patch(s.url(&format!("/v1/jobs/{keep}")))
                .json(&json!({"tags": ["y"], "version": 1})),
        ),
    );
    let mut codes = [r1.0, r2.0];
    codes.sort();
    assert_eq!(codes, [200, 409], "{r1:?} {r2:?}");
    let winner = if r1.0 == 200 { &r1.1 } else { &r2.1 };
    let loser = if r1.0 == 409 { &r1.1 } else { &r2.1 };
    assert_eq!(
        loser["current"]["tags"], winner["tags"],
        "the loser sees the winner's"
    );
    let (st, _) = status_of(
        ca.patch(s.url(&format!("/v1/jobs/{keep}")))
            .json(&json!({"tags": ["a"], "version": 2})),
    )
    .await;
    assert_eq!(st, 200);
    // Note only: tags stay.
    let (st, v) = status_of(
        ca.patch(s.url(&format!("/v1/jobs/{keep}")))
            .json(&json!({"note": "second edit", "version": 3})),
    )
    .await;
    assert_eq!((st, v["tags"].clone()), (200, json!(["a"])), "{v}");
    let j = get_as(&ca, &s, &format!("/v1/jobs/{keep}")).await;
    assert_eq!(
        (j["note"].as_str(), j["annotation_version"].as_u64()),
        (Some("second edit"), Some(4))
    );

    // Deleting a running job cancels it first; then it is gone.
    wait_iterations_as(&ca, &s, &gone).await;
    let (st, _) = status_of(ca.delete(s.url(&format!("/v1/jobs/{gone}")))).await;
    assert_eq!(st, 204);
    for p in [
        "",
        "/result",
        "/iterations",
        "/history",
        "/export",
        "/events",
    ] {
        let (st, _) = status_of(ca.get(s.url(&format!("/v1/jobs/{gone}{p}")))).await;
        assert_eq!(st, 404, "{p}");
    }
    let (st, _) = status_of(ca.delete(s.url(&format!("/v1/jobs/{gone}")))).await;
    assert_eq!(st, 404);
    let list = get_as(&ca, &s, "/v1/jobs").await;
    assert_eq!(list_ids(&list), vec![keep.clone()]);
    assert_eq!(list["total"], 1);

    // The solver was stopped: the row says cancelled (read the file directly later).
    // `edlopt gc` beside the running server purges the deleted job and nothing else.
    let dbs = db.as_str();
    let (ok, out, err) = run_cli(&["gc", "--database", dbs, "--deleted-older-than", "30d"]);
    assert!(ok, "{err}");
    assert!(out.contains("purged 0 deleted"), "{out}");
    assert_eq!(db.scalar("SELECT COUNT(*) FROM jobs").await, 2);
    // gc leaves a deleted job that is still stopping for its next run
    // (`store::studies` tests that); here it has stopped first.
    poll(T, "the deleted job to stop", || async {
        let q = format!("SELECT COUNT(*) FROM jobs WHERE id = '{gone}' AND status = 'cancelled'");
        (db.scalar(&q).await == 1).then_some(())
    })
    .await;
    let (ok, out, err) = run_cli(&["gc", "--database", dbs, "--deleted-older-than", "0s"]);
    assert!(ok, "{err}");
    assert!(
        out.contains("purged 1 deleted job(s) and 0 finished"),
        "{out}"
    );
    assert_eq!(db.scalar("SELECT COUNT(*) FROM jobs").await, 1);
    for table in ["iterations", "transitions", "results", "history", "tags"] {
        let col = if matches!(table, "history" | "tags") {
            "resource_id"
        } else {
            "job_id"
        };
        let q = format!("SELECT COUNT(*) FROM {table} WHERE {col} = '{gone}'");
        assert_eq!(db.scalar(&q).await, 0, "{table}");
        let q = format!("SELECT COUNT(*) FROM {table} WHERE {col} = '{keep}'");
        assert!(db.scalar(&q).await > 0, "{table} of the kept job");
    }
    let j = get_as(&ca, &s, &format!("/v1/jobs/{keep}")).await;
    assert_eq!(j["note"], "second edit");
    // Bad gc arguments are refused.
    let (ok, _, err) = run_cli(&["gc", "--database", dbs, "--deleted-older-than", "3y"]);
    assert!(!ok && err.contains("unit"), "{err}");
}

async fn wait_iterations_as(c: &reqwest::Client, s: &Server, id: &str) {
    poll(T, "an iteration", || async {
        let (_, v) = status_of(c.get(s.url(&format!("/v1/jobs/{id}/iterations")))).await;
        (!v["iterations"].as_array().is_none_or(Vec::is_empty)).then_some(())
    })
    .await
}

async fn first_start_admin_token_http_management_and_revocation(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "team.db").await;
    let s = start_auth(&db, 1);
    // No token in the database: `serve` made `admin` and printed it once on stderr.
    let log = poll(Duration::from_secs(10), "the admin token", || async {
        let l = s.log_text();
        l.contains("Dashboard sign-in").then_some(l)
    })
    .await;
    let admin = log
        .split_whitespace()
        .find(|w| w.starts_with("edl_"))
        .unwrap()
        .to_string();
    assert!(
        log.contains(&format!("{}/signin#token={admin}", s.base)),
        "{log}"
    );
    let cr = client_as(&admin);
    assert_eq!(get_as(&cr, &s, "/v1/whoami").await["role"], "admin");

    // Tokens over HTTP (admin only).
    let (st, v) = status_of(
        cr.post(s.url("/v1/tokens"))
            .json(&json!({"name": "eve", "role": "editor"})),
    )
    .await;
    assert_eq!(st, 201, "{v}");
    assert_eq!(
        (v["name"].as_str(), v["role"].as_str()),
        (Some("eve"), Some("editor"))
    );
    let eve = v["token"].as_str().unwrap().to_string();
    assert!(eve.starts_with("edl_") && eve.len() >= 4 + 32);
    let (st, _) = status_of(
        cr.post(s.url("/v1/tokens"))
            .json(&json!({"name": "eve", "role": "viewer"})),
    )
    .await;
    assert_eq!(st, 409);
    let (st, v) = status_of(
        cr.post(s.url("/v1/tokens"))
            .json(&json!({"name": "x", "role": "root"})),
    )
    .await;
    assert_eq!((st, v["field"].as_str()), (422, Some("role")), "{v}");
    let (st, v) = status_of(
        cr.post(s.url("/v1/tokens"))
            .json(&json!({"name": "has space", "role": "viewer"})),
    )
    .await;
    assert_eq!((st, v["field"].as_str()), (422, Some("name")), "{v}");
    // The body must be declared JSON (a form post is what a cross-site page
    // can send): 415, and no token.
    let (st, v) = status_of(
        cr.post(s.url("/v1/tokens"))
            .header("Content-Type", "application/x-www-form-urlencoded")
            .body(r#"{"name":"gil","role":"viewer"}"#),
    )
    .await;
    assert_eq!(
        (st, v["error"].as_str()),
        (415, Some("unsupported_media_type")),
        "{v}"
    );
    let listed = get_as(&cr, &s, "/v1/tokens").await;
    assert!(!listed.to_string().contains("\"gil\""), "{listed}");
    let (st, v) = status_of(
        cr.post(s.url("/v1/tokens"))
            .json(&json!({"name": "gil", "role": "viewer"})),
    )
    .await;
    assert_eq!(st, 201, "{v}");
    let (st, _) = status_of(cr.delete(s.url("/v1/tokens/gil"))).await;
    assert_eq!(st, 204);
    let ce = client_as(&eve);
    let (st, _) = status_of(ce.get(s.url("/v1/tokens"))).await;
    assert_eq!(st, 403);
    let listed = get_as(&cr, &s, "/v1/tokens").await;
    let text = listed.to_string();
    assert!(
        !text.contains(&eve) && !text.contains(&admin),
        "never the tokens"
    );
    let names: Vec<&str> = listed["tokens"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["admin", "eve"]);
    // Used tokens get a last_used_at (written off the request path), at
    // most once a minute: more requests do not write it again.
    let used = listed["tokens"][0]["last_used_at"].clone();
    assert!(used.is_string(), "{listed}");
    tokio::time::sleep(Duration::from_millis(20)).await;
    for _ in 0..5 {
        get_as(&cr, &s, "/v1/whoami").await;
    }
    tokio::time::sleep(Duration::from_millis(200)).await;
    let again = get_as(&cr, &s, "/v1/tokens").await;
    assert_eq!(
        again["tokens"][0]["last_used_at"], used,
        "a write per request"
    );

    // The database keeps the SHA-256, never the token.
    assert!(!db.stores_secret(&eve).await, "token stored in clear");

    // A revoked token: 401 at once, over HTTP ...
    assert_eq!(get_as(&ce, &s, "/v1/jobs").await["total"], 0);
    let (st, _) = status_of(cr.delete(s.url("/v1/tokens/eve"))).await;
    assert_eq!(st, 204);
    let (st, _) = status_of(ce.get(s.url("/v1/jobs"))).await;
    assert_eq!(st, 401);
    let (st, _) = status_of(cr.delete(s.url("/v1/tokens/eve"))).await;
    assert_eq!(st, 404);
    // ... and by the CLI beside the running server.
    let dbs = db.as_str();
    let fred = create_token(&db, "fred", "viewer");
    let cf = client_as(&fred);
    assert_eq!(get_as(&cf, &s, "/v1/jobs").await["total"], 0);
    let (ok, out, err) = run_cli(&["token", "list", "--database", dbs]);
    assert!(ok, "{err}");
    assert!(
        out.contains("fred") && out.contains("viewer") && !out.contains(&fred),
        "{out}"
    );
    let (ok, _, err) = run_cli(&["token", "revoke", "--database", dbs, "fred"]);
    assert!(ok, "{err}");
    let (st, _) = status_of(cf.get(s.url("/v1/jobs"))).await;
    assert_eq!(st, 401);
    let (ok, _, _) = run_cli(&["token", "revoke", "--database", dbs, "fred"]);
    assert!(!ok);
    let (ok, _, err) = run_cli(&[
        "token",
        "create",
        "--database",
        dbs,
        "--name",
        "admin",
        "--role",
        "viewer",
    ]);
    assert!(!ok && err.contains("exists"), "{err}");
}

async fn export_and_checked_import(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "a.db").await;
    let ann = create_token(&db, "ann", "editor");
    let s = start_auth(&db, 1);
    let ca = client_as(&ann);
    // A coupled (glide + parachute) job, a few iterations.
    let mut coupled: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_baseline.json"
    )))
    .unwrap();
    coupled["name"] = json!("to share");
    coupled["solver"] = json!({"max_iterations": 6});
    let id = submit_as(&ca, &s, &coupled).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let done = wait_finished_as(&ca, &s, &id).await;
    assert!(done["result_summary"].is_object(), "{done}");
    assert_eq!(done["problem"], "glide_parachute");
    let (st, _) = status_of(
        ca.patch(s.url(&format!("/v1/jobs/{id}")))
            .json(&json!({"tags": ["shared"], "note": "see *this*", "version": 0})),
    )
    .await;
    assert_eq!(st, 200);
    let bundle = get_as(&ca, &s, &format!("/v1/jobs/{id}/export")).await;
    assert_eq!(bundle["format"], "edlopt-bundle/1");
    assert_eq!(bundle["owner"], "ann");
    assert_eq!(bundle["tags"], json!(["shared"]));
    assert_eq!(bundle["note"], "see *this*");
    assert_eq!(bundle["source"]["job_id"], id.as_str());
    assert_eq!(bundle["source"]["server"], s.base.as_str());
    assert!(bundle["iterations"].as_array().unwrap().len() > 1);
    assert!(bundle["result"]["trajectory"]["t_s"].is_array());
    for k in ["case", "created_at", "finished_at"] {
        assert!(!bundle[k].is_null(), "{k}");
    }

    // Another server, another team: a viewer may not import, an editor may.
    let db2 = backend.db(dir.path(), "b.db").await;
    let viewer = create_token(&db2, "vic", "viewer");
    let bea = create_token(&db2, "bea", "editor");
    let s2 = start_auth(&db2, 1);
    let (st, _) = status_of(
        client_as(&viewer)
            .post(s2.url("/v1/jobs/import"))
            .json(&bundle),
    )
    .await;
    assert_eq!(st, 403);
    let cb = client_as(&bea);
    let (st, v) = status_of(cb.post(s2.url("/v1/jobs/import")).json(&bundle)).await;
    assert_eq!(st, 201, "{v}");
    assert_eq!(v["owner"], "bea");
    let new_id = v["id"].as_str().unwrap().to_string();
    let j = get_as(&cb, &s2, &format!("/v1/jobs/{new_id}")).await;
    assert_eq!(j["status"], done["status"]);
    assert_eq!(j["owner"], "bea");
    assert_eq!(j["tags"], json!(["shared"]));
    assert_eq!(j["note"], "see *this*");
    assert_eq!(j["source"], json!({"server": s.base, "job_id": id}));
    assert_eq!(j["mass_kg"], done["mass_kg"]);
    let r1 = get_as(&ca, &s, &format!("/v1/jobs/{id}/result")).await;
    let r2 = get_as(&cb, &s2, &format!("/v1/jobs/{new_id}/result")).await;
    assert_eq!(r1, r2, "the result is carried as is");
    let it = get_as(&cb, &s2, &format!("/v1/jobs/{new_id}/iterations")).await;
    assert_eq!(it["iterations"], bundle["iterations"]);
    let h = get_as(&cb, &s2, &format!("/v1/jobs/{new_id}/history")).await;
    assert!(
        h["history"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| e["action"] == "import" && e["actor"] == "bea"),
        "{h}"
    );
    // Its export keeps the original source.
    let again = get_as(&cb, &s2, &format!("/v1/jobs/{new_id}/export")).await;
    assert_eq!(again["source"], bundle["source"]);

    // Tampered bundles are refused, naming what does not reproduce.
    let mut lie = bundle.clone();
    let x = lie["result"]["constraint_violation"]["x_m"]
        .as_f64()
        .unwrap();
    lie["result"]["constraint_violation"]["x_m"] = json!(x + 500.0);
    let (st, v) = status_of(cb.post(s2.url("/v1/jobs/import")).json(&lie)).await;
    assert_eq!(st, 422, "{v}");
    assert_eq!(v["field"], "result.constraint_violation.x_m");
    // (Each forgery and its field: tests/integration/service_import.rs.)
    let mut lie = bundle.clone();
    let d = lie["result"]["design"]["cone_half_angle_deg"]
        .as_f64()
        .unwrap();
    lie["result"]["design"]["cone_half_angle_deg"] = json!(d + 1.0);
    let (st, v) = status_of(cb.post(s2.url("/v1/jobs/import")).json(&lie)).await;
    assert_eq!(
        (st, v["field"].as_str()),
        (422, Some("result.trajectory.t_s")),
        "{v}"
    );
    let mut lie = bundle.clone();
    let dp = lie["result"]["design"]["parachute_diameter_m"]
        .as_f64()
        .unwrap();
    lie["result"]["design"]["parachute_diameter_m"] = json!(dp * 1.1);
    let (st, v) = status_of(cb.post(s2.url("/v1/jobs/import")).json(&lie)).await;
    assert_eq!(
        (st, v["field"].as_str()),
        (422, Some("result.trajectory.t_s")),
        "{v}"
    );
    let mut lie = bundle.clone();
    lie["format"] = json!("edlopt-bundle/9");
    let (st, v) = status_of(cb.post(s2.url("/v1/jobs/import")).json(&lie)).await;
    assert_eq!((st, v["field"].as_str()), (422, Some("format")), "{v}");
    let mut lie = bundle.clone();
    lie["case"]["vehicle"] = json!("nope");
    let (st, v) = status_of(cb.post(s2.url("/v1/jobs/import")).json(&lie)).await;
    assert_eq!(st, 422, "{v}");
    assert!(v["field"].as_str().unwrap().starts_with("case."), "{v}");
    let list = get_as(&cb, &s2, "/v1/jobs").await;
    assert_eq!(list["total"], 1, "nothing refused was stored");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_single_user_database_is_upgraded_in_place() {
    use sqlx::Connection;
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("old.db");
    // The previous binary's schema: migration 0001 only, applied by sqlx.
    let old = dir.path().join("old-migrations");
    std::fs::create_dir(&old).unwrap();
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("migrations/sqlite/0001_jobs.sql"),
        old.join("0001_jobs.sql"),
    )
    .unwrap();
    {
        let opts = sqlx::sqlite::SqliteConnectOptions::new()
            .filename(&db)
            .create_if_missing(true);
        let mut conn = sqlx::SqliteConnection::connect_with(&opts).await.unwrap();
        let m = sqlx::migrate::Migrator::new(old.as_path()).await.unwrap();
        m.run(&mut conn).await.unwrap();
        let case_json = case("from before", 5).to_string();
        sqlx::query(
            "INSERT INTO jobs (id, name, problem, status, case_json, created_at, finished_at)
             VALUES ('old-1', 'from before', 'glide', 'cancelled', ?, '2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z')",
        )
        .bind(case_json)
        .execute(&mut conn)
        .await
        .unwrap();
        sqlx::query("INSERT INTO transitions VALUES ('old-1', 0, 'queued', '2026-01-01T00:00:00.000Z'), ('old-1', 2, 'cancelled', '2026-01-01T00:01:00.000Z')")
            .execute(&mut conn)
            .await
            .unwrap();
        conn.close().await.unwrap();
    }
    let admin = create_token(&db, "root", "admin");
    let s = start_auth(&db, 1);
    let cr = client_as(&admin);
    let list = get_as(&cr, &s, "/v1/jobs?owner=local").await;
    assert_eq!(list_ids(&list), ["old-1"]);
    let j = get_as(&cr, &s, "/v1/jobs/old-1").await;
    assert_eq!(
        (j["owner"].as_str(), j["annotation_version"].as_u64()),
        (Some("local"), Some(0))
    );
    let h = get_as(&cr, &s, "/v1/jobs/old-1/history").await;
    assert_eq!(h["history"][0]["action"], "submit");
    assert_eq!(h["history"][0]["actor"], "local");
    // An admin may annotate and delete what `local` owned.
    let (st, _) = status_of(
        cr.patch(s.url("/v1/jobs/old-1"))
            .json(&json!({"tags": ["legacy"], "version": 0})),
    )
    .await;
    assert_eq!(st, 200);
    assert_eq!(
        list_ids(&get_as(&cr, &s, "/v1/jobs?tag=legacy").await),
        ["old-1"]
    );
}

async fn auth_off_serves_one_person_as_local(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    // The harness default is `EDLOPT_AUTH=off`.
    let s = Server::start(&backend.db(dir.path(), "solo.db").await, 1);
    let c = client();
    let created = submit(&c, &s, &case("solo", 2)).await;
    assert_eq!(created["owner"], "local");
    let who = get_as(&c, &s, "/v1/whoami").await;
    assert_eq!(
        who,
        json!({"name": "local", "role": "admin", "auth": "off"})
    );
    assert!(
        !s.log_text().contains("edl_"),
        "no token is made with auth off"
    );
}

async fn dashboard_session_cookie_csrf_and_security_headers(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "team.db").await;
    let ann = create_token(&db, "ann", "editor");
    let s = start_auth(&db, 1);
    let c = client();
    let origin = s.base.clone();

    // The HTML shell: CSP without inline scripts, nosniff, Referrer-Policy.
    for p in ["/", "/jobs/x", "/compare?jobs=a,b", "/signin"] {
        let r = c.get(s.url(p)).send().await.unwrap();
        assert_eq!(r.status().as_u16(), 200, "{p}");
        let hd = r.headers();
        let csp = hd["content-security-policy"].to_str().unwrap();
        let script_src = csp
            .split(';')
            .map(str::trim)
            .find(|d| d.starts_with("script-src"))
            .unwrap_or_else(|| panic!("no script-src in {csp}"));
        assert_eq!(script_src, "script-src 'self'", "{csp}");
        assert!(!csp.contains("unsafe-eval"));
        assert_eq!(hd["x-content-type-options"], "nosniff");
        assert!(hd.contains_key("referrer-policy"));
        let body = r.text().await.unwrap();
        assert!(!body.contains("<script>"), "an inline script in {p}");
    }

    // Sign-in needs a same-origin request and a live token.
    let signin = |origin: Option<&str>, token: &str| {
        let mut r = c
            .post(s.url("/dashboard/session"))
            .json(&json!({ "token": token }));
        if let Some(o) = origin {
            r = r.header("Origin", o);
        }
        r
    };
    let (st, _) = status_of(signin(None, &ann)).await;
    assert_eq!(st, 403, "sign-in without Origin");
    let (st, _) = status_of(signin(Some("http://evil.example"), &ann)).await;
    assert_eq!(st, 403);
    let (st, _) = status_of(signin(Some(&origin), "edl_wrong")).await;
    assert_eq!(st, 401);
    let r = signin(Some(&origin), &ann).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 200);
    let set = r.headers()["set-cookie"].to_str().unwrap().to_string();
    assert!(set.starts_with("edlopt_session="), "{set}");
    for attr in ["HttpOnly", "SameSite=Strict", "Path=/"] {
        assert!(set.contains(attr), "{attr} missing: {set}");
    }
    assert!(!set.contains(&ann), "the cookie is not the token");
    let cookie = set.split(';').next().unwrap().to_string();

    // Reads with the cookie; the SSE stream too.
    let (st, v) = status_of(c.get(s.url("/v1/whoami")).header("Cookie", &cookie)).await;
    assert_eq!((st, v["name"].as_str()), (200, Some("ann")));
    let r = c
        .get(s.url("/dashboard/events"))
        .header("Cookie", &cookie)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    drop(r);
    // A state change with the cookie: refused cross-site or without an
    // origin check, accepted same-origin.
    let post = |origin: Option<&str>| {
        let mut r = c
            .post(s.url("/v1/jobs"))
            .header("Cookie", &cookie)
            .json(&case("via cookie", 2));
        if let Some(o) = origin {
            r = r.header("Origin", o);
        }
        r
    };
    let (st, v) = status_of(post(None)).await;
    assert_eq!((st, v["error"].as_str()), (403, Some("cross_site")), "{v}");
    let (st, _) = status_of(post(Some("http://evil.example"))).await;
    assert_eq!(st, 403);
    let (st, _) = status_of(
        c.post(s.url("/v1/jobs"))
            .header("Cookie", &cookie)
            .header("Sec-Fetch-Site", "cross-site")
            .json(&case("x", 2)),
    )
    .await;
    assert_eq!(st, 403);
    let (st, v) = status_of(post(Some(&origin))).await;
    assert_eq!((st, v["owner"].as_str()), (201, Some("ann")), "{v}");

    // Sign-out ends the session server-side.
    let r = c
        .delete(s.url("/dashboard/session"))
        .header("Cookie", &cookie)
        .header("Origin", &origin)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 204);
    assert!(
        r.headers()["set-cookie"]
            .to_str()
            .unwrap()
            .contains("Max-Age=0")
    );
    let (st, _) = status_of(c.get(s.url("/v1/whoami")).header("Cookie", &cookie)).await;
    assert_eq!(st, 401);

    // Revoking the token ends its sessions at once.
    let r = signin(Some(&origin), &ann).send().await.unwrap();
    let cookie = r.headers()["set-cookie"]
        .to_str()
        .unwrap()
        .split(';')
        .next()
        .unwrap()
        .to_string();
    let (st, _) = status_of(c.get(s.url("/v1/jobs")).header("Cookie", &cookie)).await;
    assert_eq!(st, 200);
    let (ok, _, err) = run_cli(&["token", "revoke", "--database", db.as_str(), "ann"]);
    assert!(ok, "{err}");
    let (st, _) = status_of(c.get(s.url("/v1/jobs")).header("Cookie", &cookie)).await;
    assert_eq!(st, 401);
}

both_backends!(
    tokens_roles_and_ownership,
    annotations_versions_delete_and_gc,
    first_start_admin_token_http_management_and_revocation,
    export_and_checked_import,
    auth_off_serves_one_person_as_local,
    dashboard_session_cookie_csrf_and_security_headers,
);
