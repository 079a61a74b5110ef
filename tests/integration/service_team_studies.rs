//! Team use of studies end to end: the real
//! binary with `--auth on`, a real SQLite file or PostgreSQL database, tokens from the real
//! `edlopt token create`, real HTTP, and the real `edlopt gc` beside it.

use crate::common;

use std::time::Duration;

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(180);

async fn get_as(c: &reqwest::Client, s: &Server, path: &str) -> Value {
    let (st, v) = status_of(c.get(s.url(path))).await;
    assert_eq!(st, 200, "{path}: {v}");
    v
}

/// A grid over `constraints.q_max_pa` of `base`, one point per value.
fn grid(name: &str, base: Value, values: &[f64]) -> Value {
    json!({
        "name": name,
        "base_case": base,
        "sweep": {"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": values}
        ]}
    })
}

/// The glide baseline with a coarse step and few iterations: well under a
/// second a point.
fn quick_glide() -> Value {
    let mut v = case("quick", 3);
    v["solver"]["step_s"] = json!(0.1);
    v
}

async fn submit_study(c: &reqwest::Client, s: &Server, body: &Value) -> Value {
    let (st, v) = status_of(c.post(s.url("/v1/studies")).json(body)).await;
    assert_eq!(st, 201, "{v}");
    v
}

fn id_of(v: &Value) -> String {
    v["id"].as_str().unwrap().to_string()
}

fn ids(list: &Value, key: &str) -> Vec<String> {
    list[key]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["id"].as_str().unwrap().to_string())
        .collect()
}

fn child_ids(study: &Value) -> Vec<String> {
    study["points"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|p| p["job_id"].as_str().map(str::to_string))
        .collect()
}

async fn wait_study(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    poll(T, "study to finish", || async {
        let v = get_as(c, s, &format!("/v1/studies/{id}")).await;
        matches!(v["status"].as_str(), Some("finished" | "cancelled")).then_some(v)
    })
    .await
}

fn sql_list(ids: &[String]) -> String {
    ids.iter()
        .map(|i| format!("'{i}'"))
        .collect::<Vec<_>>()
        .join(",")
}

async fn studies_have_owners_tags_notes_deletion_and_gc(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "team-studies.db").await;
    let vera = client_as(&create_token(&db, "vera", "viewer"));
    let ann = client_as(&create_token(&db, "ann", "editor"));
    let bob = client_as(&create_token(&db, "bob", "editor"));
    let root = client_as(&create_token(&db, "root", "admin"));
    let s = Server::start_with(&db, 1, &["--auth", "on"]);

    // No token: 401; a viewer's submit: 403, nothing stored.
    let quick = grid("ann quick", quick_glide(), &[1000.0, 900.0]);
    let (st, v) = status_of(client().post(s.url("/v1/studies")).json(&quick)).await;
    assert_eq!(
        (st, v["error"].as_str()),
        (401, Some("unauthorized")),
        "{v}"
    );
    let (st, v) = status_of(vera.post(s.url("/v1/studies")).json(&quick)).await;
    assert_eq!((st, v["error"].as_str()), (403, Some("forbidden")), "{v}");
    assert_eq!(get_as(&vera, &s, "/v1/studies").await["total"], 0);

    // An editor's study: 201, owned by them, children too.
    let a1 = submit_study(&ann, &s, &quick).await;
    assert_eq!(
        (a1["owner"].as_str(), a1["annotation_version"].as_u64()),
        (Some("ann"), Some(0))
    );
    assert_eq!(
        (a1["tags"].clone(), a1["note"].clone()),
        (json!([]), json!(""))
    );
    let a1 = id_of(&a1);
    let done = wait_study(&ann, &s, &a1).await;
    assert_eq!(done["status"], "finished", "{done}");
    let a1_children = child_ids(&done);
    assert_eq!(a1_children.len(), 2);
    let kids = get_as(&vera, &s, &format!("/v1/jobs?study_id={a1}")).await;
    for j in kids["jobs"].as_array().unwrap() {
        assert_eq!(j["owner"], "ann", "{j}");
    }
    let keep_job = id_of(&submit(&ann, &s, &quick_glide()).await);
    wait_finished(&ann, &s, &keep_job, T).await;

    // Long studies for cancel and delete: with one worker, a2's first point
    // runs and everything else waits.
    let slow = |name: &str, n: usize| grid(name, very_long_case(name), &[1000.0, 900.0][..n]);
    let a2 = id_of(&submit_study(&ann, &s, &slow("ann slow", 2)).await);
    let a3 = id_of(&submit_study(&ann, &s, &slow("ann to cancel", 1)).await);
    let b1 = id_of(&submit_study(&bob, &s, &slow("bob slow", 1)).await);
    let a2_children = poll(T, "a2's first point to run", || async {
        let v = get_as(&ann, &s, &format!("/v1/studies/{a2}")).await;
        (v["status"] == "running").then(|| child_ids(&v))
    })
    .await;
    assert_eq!(a2_children.len(), 2, "both grid points have their job");

    // Another editor, or a viewer: 403 on PATCH, cancel and DELETE; no token: 401.
    for (c, code) in [(&bob, 403), (&vera, 403), (&client(), 401)] {
        let (st, v) = status_of(
            c.patch(s.url(&format!("/v1/studies/{a2}")))
                .json(&json!({"tags": ["x"], "version": 0})),
        )
        .await;
        assert_eq!(st, code, "{v}");
        let (st, v) = status_of(c.post(s.url(&format!("/v1/studies/{a2}/cancel")))).await;
        assert_eq!(st, code, "{v}");
        let (st, v) = status_of(c.delete(s.url(&format!("/v1/studies/{a2}")))).await;
        assert_eq!(st, code, "{v}");
    }
    assert_eq!(
        get_as(&ann, &s, &format!("/v1/studies/{a2}")).await["status"],
        "running"
    );

    // PATCH: validation names the field, versions guard against lost edits.
    for (body, field) in [
        (json!({"tags": ["ok"]}), "version"),
        (json!({"tags": ["no space"], "version": 0}), "tags[0]"),
        (
            json!({"note": "x".repeat(64 * 1024 + 1), "version": 0}),
            "note",
        ),
    ] {
        let (st, v) = status_of(ann.patch(s.url(&format!("/v1/studies/{a1}"))).json(&body)).await;
        assert_eq!((st, v["field"].as_str()), (422, Some(field)), "{v}");
    }
    let (st, v) = status_of(
        ann.patch(s.url(&format!("/v1/studies/{a1}")))
            .json(&json!({"tags": ["qmax", "sweep"], "note": "Table 6-3 *again*", "version": 0})),
    )
    .await;
    assert_eq!(
        (st, v["annotation_version"].as_u64()),
        (200, Some(1)),
        "{v}"
    );
    let (st, v) = status_of(
        ann.patch(s.url(&format!("/v1/studies/{a1}")))
            .json(&json!({"note": "stale", "version": 0})),
    )
    .await;
    assert_eq!(
        (st, v["error"].as_str()),
        (409, Some("version_conflict")),
        "{v}"
    );
    assert_eq!(v["version"], 1);
    assert_eq!(v["current"]["note"], "Table 6-3 *again*");
    assert_eq!(v["current"]["tags"], json!(["qmax", "sweep"]));
    let d = get_as(&vera, &s, &format!("/v1/studies/{a1}")).await;
    assert_eq!(
        (d["note"].as_str(), d["annotation_version"].as_u64()),
        (Some("Table 6-3 *again*"), Some(1))
    );
    // An admin may annotate anyone's.
    let (st, v) = status_of(
        root.patch(s.url(&format!("/v1/studies/{b1}")))
            .json(&json!({"tags": ["sweep"], "version": 0})),
    )
    .await;
    assert_eq!(st, 200, "{v}");

    // Filters: owner, and every repeated tag.
    let l = |q: &'static str| {
        let (vera, s) = (&vera, &s);
        async move {
            ids(
                &get_as(vera, s, &format!("/v1/studies{q}")).await,
                "studies",
            )
        }
    };
    assert_eq!(l("?owner=ann").await, [a3.clone(), a2.clone(), a1.clone()]);
    assert_eq!(l("?owner=bob").await, vec![b1.clone()]);
    assert_eq!(l("?tag=sweep").await, [b1.clone(), a1.clone()]);
    assert_eq!(l("?tag=sweep&tag=qmax").await, vec![a1.clone()]);
    assert_eq!(l("?tag=sweep&owner=bob").await, vec![b1.clone()]);
    assert!(l("?tag=nope").await.is_empty());
    let listed = get_as(&vera, &s, "/v1/studies?tag=qmax").await;
    assert_eq!(listed["total"], 1);
    assert_eq!(listed["studies"][0]["owner"], "ann");
    assert_eq!(listed["studies"][0]["tags"], json!(["qmax", "sweep"]));
    let (st, v) = status_of(vera.get(s.url("/v1/studies?tag=no%20space"))).await;
    assert_eq!((st, v["field"].as_str()), (400, Some("tag")), "{v}");

    // The owner cancels a3, an admin cancels bob's b1: 202.
    let (st, v) = status_of(ann.post(s.url(&format!("/v1/studies/{a3}/cancel")))).await;
    assert_eq!((st, v["status"].as_str()), (202, Some("cancelled")), "{v}");
    let (st, v) = status_of(root.post(s.url(&format!("/v1/studies/{b1}/cancel")))).await;
    assert_eq!((st, v["status"].as_str()), (202, Some("cancelled")), "{v}");
    let b1_children = child_ids(&v);
    // ... and deletes it: 204.
    let (st, v) = status_of(root.delete(s.url(&format!("/v1/studies/{b1}")))).await;
    assert_eq!(st, 204, "{v}");
    // The owner deletes the running a2: cancelled first, then gone with its children.
    let (st, v) = status_of(ann.delete(s.url(&format!("/v1/studies/{a2}")))).await;
    assert_eq!(st, 204, "{v}");
    for id in [&a2, &b1] {
        for p in ["", "/results", "/events", "/history"] {
            let (st, v) = status_of(vera.get(s.url(&format!("/v1/studies/{id}{p}")))).await;
            assert_eq!(
                (st, v["error"].as_str()),
                (404, Some("not_found")),
                "{p}: {v}"
            );
        }
        let (st, _) = status_of(ann.delete(s.url(&format!("/v1/studies/{id}")))).await;
        assert_eq!(st, 404);
        let (st, _) = status_of(root.post(s.url(&format!("/v1/studies/{id}/cancel")))).await;
        assert_eq!(st, 404);
        let (st, _) = status_of(
            root.patch(s.url(&format!("/v1/studies/{id}")))
                .json(&json!({"tags": ["x"], "version": 1})),
        )
        .await;
        assert_eq!(st, 404);
    }
    let all = get_as(&vera, &s, "/v1/studies").await;
    assert_eq!(ids(&all, "studies"), [a3.clone(), a1.clone()]);
    assert_eq!(all["total"], 2);
    let gone: Vec<String> = a2_children.iter().chain(&b1_children).cloned().collect();
    let jobs = get_as(&vera, &s, "/v1/jobs?limit=500").await;
    let listed = ids(&jobs, "jobs");
    for j in &gone {
        assert!(!listed.contains(j), "deleted child {j} still listed");
        let (st, _) = status_of(vera.get(s.url(&format!("/v1/jobs/{j}")))).await;
        assert_eq!(st, 404, "child {j}");
    }
    assert_eq!(listed.len(), 2 + 1 + 1, "a1's two, a3's one, the plain job");
    assert!(
        get_as(&vera, &s, &format!("/v1/jobs?study_id={a2}")).await["jobs"]
            .as_array()
            .unwrap()
            .is_empty()
    );

    // Who did what.
    let h = get_as(&vera, &s, &format!("/v1/studies/{a1}/history")).await;
    let acts: Vec<(String, String)> = h["history"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["actor"].as_str().unwrap().into(),
                e["action"].as_str().unwrap().into(),
            )
        })
        .collect();
    assert_eq!(
        acts,
        [
            ("ann".into(), "submit".into()),
            ("ann".into(), "annotate".into())
        ]
    );
    let a3h = get_as(&vera, &s, &format!("/v1/studies/{a3}/history")).await;
    assert_eq!(a3h["history"][1]["action"], "cancel");
    assert_eq!(a3h["history"][1]["actor"], "ann");
    let dbs = db.as_str();
    let list = sql_list(&a2_children);
    assert_eq!(
        db.scalar(&format!("SELECT COUNT(*) FROM history WHERE kind = 'study' AND resource_id = '{a2}' AND actor = 'ann' AND action IN ('cancel', 'delete')")).await,
        2
    );
    assert_eq!(
        db.scalar(&format!("SELECT COUNT(*) FROM history WHERE kind = 'job' AND resource_id IN ({list}) AND actor = 'ann' AND action = 'delete'")).await,
        2
    );
    // The running child was stopped, the queued one cancelled.
    poll(T, "a2's children to stop", || async {
        let n = db
            .scalar(&format!(
                "SELECT COUNT(*) FROM jobs WHERE id IN ({list}) AND status = 'cancelled'"
            ))
            .await;
        (n == 2).then_some(())
    })
    .await;

    // `edlopt gc` beside the running server: nothing young enough is old enough...
    let (ok, out, err) = run_cli(&["gc", "--database", dbs, "--deleted-older-than", "30d"]);
    assert!(ok, "{err}");
    assert!(out.contains("purged 0 deleted job(s)"), "{out}");
    assert_eq!(db.scalar("SELECT COUNT(*) FROM studies").await, 4);
    // ... then the two deleted studies and their three children go, and nothing else.
    let counts_before = counts(&db, &[&a1, &a3], &a1_children, &keep_job).await;
    let (ok, out, err) = run_cli(&["gc", "--database", dbs, "--deleted-older-than", "0s"]);
    assert!(ok, "{err}");
    assert!(
        out.contains("purged 3 deleted job(s) and 0 finished job(s); 2 deleted study(ies)"),
        "{out}"
    );
    assert_eq!(db.scalar("SELECT COUNT(*) FROM studies").await, 2);
    assert_eq!(db.scalar("SELECT COUNT(*) FROM jobs").await, 4);
    let purged = sql_list(&[gone.clone(), vec![a2.clone(), b1.clone()]].concat());
    for (table, col) in [
        ("studies", "id"),
        ("study_points", "study_id"),
        ("study_events", "study_id"),
        ("jobs", "id"),
        ("iterations", "job_id"),
        ("transitions", "job_id"),
        ("results", "job_id"),
        ("history", "resource_id"),
        ("tags", "resource_id"),
    ] {
        let q = format!("SELECT COUNT(*) FROM {table} WHERE {col} IN ({purged})");
        assert_eq!(db.scalar(&q).await, 0, "{table}");
    }
    assert_eq!(
        counts(&db, &[&a1, &a3], &a1_children, &keep_job).await,
        counts_before,
        "what was kept is untouched"
    );
    // The server still reads what was kept.
    let d = get_as(&vera, &s, &format!("/v1/studies/{a1}")).await;
    assert_eq!(d["points"].as_array().unwrap().len(), 2);
    assert_eq!(d["tags"], json!(["qmax", "sweep"]));
    get_as(&vera, &s, &format!("/v1/jobs/{}/result", a1_children[0])).await;
}

/// Row counts of the kept studies' and jobs' data, table by table.
async fn counts(db: &Db, studies: &[&String], children: &[String], job: &str) -> Vec<i64> {
    let st = sql_list(&studies.iter().map(|s| s.to_string()).collect::<Vec<_>>());
    let jobs = sql_list(&[children.to_vec(), vec![job.to_string()]].concat());
    let mut out = Vec::new();
    for q in [
        format!("SELECT COUNT(*) FROM study_points WHERE study_id IN ({st})"),
        format!("SELECT COUNT(*) FROM study_events WHERE study_id IN ({st})"),
        format!("SELECT COUNT(*) FROM history WHERE resource_id IN ({st})"),
        format!("SELECT COUNT(*) FROM tags WHERE resource_id IN ({st})"),
        format!("SELECT COUNT(*) FROM iterations WHERE job_id IN ({jobs})"),
        format!("SELECT COUNT(*) FROM transitions WHERE job_id IN ({jobs})"),
        format!("SELECT COUNT(*) FROM results WHERE job_id IN ({jobs})"),
        format!("SELECT COUNT(*) FROM history WHERE resource_id IN ({jobs})"),
    ] {
        out.push(db.scalar(&q).await);
    }
    assert!(out.iter().all(|&n| n > 0), "kept data exists: {out:?}");
    out
}

both_backends!(studies_have_owners_tags_notes_deletion_and_gc,);
