//! Admission control on the real server (docs/service.md, "Admission"):
//! studies count against `--max-queued-jobs` like jobs, a study point due
//! when the queue is full waits for room, `--max-queued-per-owner` bounds one
//! owner without touching another, concurrent submitters never take the
//! queue past a bound, a 1000-point study cancels in one short answer, the
//! SQLite lock follows the file whatever its name, and results stored
//! before the blob had its own table still read.

use crate::common;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(120);

fn glide(max_iterations: u32) -> Value {
    let mut v = case("point", max_iterations);
    v["solver"]["step_s"] = json!(0.1);
    v
}

/// A parallel grid of `n` points (Q max from 400 Pa up).
fn grid(name: &str, n: usize) -> Value {
    json!({"name": name, "base_case": glide(3), "sweep": {"kind": "grid", "warm_start": "none",
           "parameters": [{"path": "constraints.q_max_pa",
                           "values": (0..n).map(|i| 400 + i).collect::<Vec<_>>()}]}})
}

async fn post(c: &reqwest::Client, s: &Server, path: &str, body: Value) -> reqwest::Response {
    c.post(s.url(path)).json(&body).send().await.unwrap()
}

async fn status_and_body(r: reqwest::Response) -> (u16, Value) {
    let st = r.status().as_u16();
    (st, r.json().await.unwrap_or(Value::Null))
}

/// Asserts a 429 with a `Retry-After` of 1..=60 s and the JSON `error`.
async fn assert_refused(r: reqwest::Response, error: &str) -> Value {
    assert_eq!(r.status().as_u16(), 429);
    let retry: u64 = r.headers()["retry-after"]
        .to_str()
        .unwrap()
        .parse()
        .unwrap();
    assert!((1..=60).contains(&retry), "{retry}");
    let e: Value = r.json().await.unwrap();
    assert_eq!(e["error"], error, "{e}");
    assert_eq!(e["retry_after_s"], retry, "{e}");
    e
}

async fn queued(s: &Server) -> i64 {
    s.db.scalar("SELECT COUNT(*) FROM jobs WHERE status = 'queued'")
        .await
}

async fn queued_of(s: &Server, owner: &str) -> i64 {
    s.db.scalar(&format!(
        "SELECT COUNT(*) FROM jobs WHERE status = 'queued' AND owner = '{owner}'"
    ))
    .await
}

/// Submit a job that keeps the one worker busy, and wait until it runs.
async fn busy_worker(c: &reqwest::Client, s: &Server) -> String {
    let id = submit(c, s, &very_long_case("busy")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    poll(T, "the busy job to run", || async {
        (job(c, s, &id).await["status"] == "running").then_some(())
    })
    .await;
    id
}

async fn studies_count_against_the_queue_limit(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "adm.db").await;
    let s = Server::start_with(&db, 1, &["--max-queued-jobs", "10"]);
    let c = client();
    let busy = busy_worker(&c, &s).await;
    let (st, a) = status_and_body(post(&c, &s, "/v1/studies", grid("a", 6)).await).await;
    assert_eq!(st, 201, "{a}");
    assert_eq!(queued(&s).await, 6, "every point queued with the study");
    // 6 + 6 > 10: refused now, nothing stored.
    let e = assert_refused(
        post(&c, &s, "/v1/studies", grid("b", 6)).await,
        "queue_full",
    )
    .await;
    assert_eq!(
        (e["queued"].as_u64(), e["max"].as_u64(), e["asked"].as_u64()),
        (Some(6), Some(10), Some(6))
    );
    // More points than the queue ever holds: no wait helps, 422 naming the sweep.
    let (st, e) = status_and_body(post(&c, &s, "/v1/studies", grid("c", 11)).await).await;
    assert_eq!(
        (st, e["error"].as_str(), e["field"].as_str()),
        (422, Some("invalid_study"), Some("sweep")),
        "{e}"
    );
    let (_, l) = get_json(&c, &s.url("/v1/studies")).await;
    assert_eq!(l["total"], 1, "the refused studies were not stored: {l}");
    assert_eq!(queued(&s).await, 6);
    // Jobs and study points share the bound.
    for k in 0..4 {
        submit(&c, &s, &case(&format!("j{k}"), 1)).await;
    }
    assert_refused(post(&c, &s, "/v1/jobs", case("j4", 1)).await, "queue_full").await;
    assert_eq!(queued(&s).await, 10);
    // Room for 6 again: concurrent submitters take exactly that much.
    let r = c
        .post(s.url(&format!("/v1/studies/{}/cancel", a["id"].as_str().unwrap())))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
    assert_eq!(queued(&s).await, 4);
    let studies = (0..4).map(|k| post(&c, &s, "/v1/studies", grid(&format!("s{k}"), 2)));
    let jobs = (0..6).map(|k| post(&c, &s, "/v1/jobs", case(&format!("c{k}"), 1)));
    let (studies, jobs) = tokio::join!(
        futures::future::join_all(studies),
        futures::future::join_all(jobs)
    );
    let mut admitted = 0;
    for (r, points) in studies
        .iter()
        .map(|r| (r, 2))
        .chain(jobs.iter().map(|r| (r, 1)))
    {
        match r.status().as_u16() {
            201 => admitted += points,
            429 => {}
            other => panic!("unexpected {other}"),
        }
    }
    // Jobs are refused only once the queue is full, so the room is filled
    // exactly, whatever the order.
    assert_eq!(admitted, 6, "admitted into a room of 6");
    assert_eq!(queued(&s).await, 10);
    cancel_through(&c, &s, &busy).await;
}

/// A chained grid's next point comes due while the queue has no room (the
/// bound was lowered across a restart): it keeps its job id and waits, and
/// is queued once room frees.
async fn a_study_point_due_when_the_queue_is_full_waits_for_room(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "adm.db").await;
    let c = client();
    let s = Server::start_with(&db, 1, &["--max-queued-jobs", "10"]);
    busy_worker(&c, &s).await;
    let mut chain = grid("chain", 2);
    chain["sweep"]["warm_start"] = json!("chain");
    let (st, v) = status_and_body(post(&c, &s, "/v1/studies", chain).await).await;
    assert_eq!(st, 201, "{v}");
    let sid = v["id"].as_str().unwrap().to_string();
    let first = v["points"][0]["job_id"].as_str().unwrap().to_string();
    assert!(v["points"][1]["job_id"].is_null(), "not due yet: {v}");
    let y = submit(&c, &s, &case("y", 1)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    submit(&c, &s, &case("z", 1)).await;
    assert_eq!(s.terminate(Duration::from_secs(30)), Some(0));
    // Restarted with room for 2: the busy job runs again, 3 wait.
    let s = Server::start_with(&db, 1, &["--max-queued-jobs", "2"]);
    poll(T, "the busy job to run again", || async {
        (queued(&s).await == 3).then_some(())
    })
    .await;
    cancel_through(&c, &s, &first).await;
    let second = poll(T, "the next point to come due", || async {
        let (_, v) = get_json(&c, &s.url(&format!("/v1/studies/{sid}"))).await;
        v["points"][1]["job_id"].as_str().map(str::to_string)
    })
    .await;
    // Two queued (y, z): no room for it. It waits, across reconciles.
    tokio::time::sleep(Duration::from_secs(3)).await;
    let (st, _) = get_json(&c, &s.url(&format!("/v1/jobs/{second}"))).await;
    assert_eq!(st, 404, "a point was queued past the bound");
    assert_eq!(queued(&s).await, 2);
    assert!(
        s.log_text()
            .contains("study point waits for room in the queue")
    );
    cancel_through(&c, &s, &y).await;
    poll(T, "the waiting point to be queued", || async {
        let (st, _) = get_json(&c, &s.url(&format!("/v1/jobs/{second}"))).await;
        (st == 200).then_some(())
    })
    .await;
    assert_eq!(queued(&s).await, 2);
    let r = c
        .post(s.url(&format!("/v1/studies/{sid}/cancel")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
}

async fn an_owner_over_its_quota_is_refused_while_another_still_submits(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "adm.db").await;
    let ann = client_as(&create_token(&db, "ann", "editor"));
    let bob = client_as(&create_token(&db, "bob", "editor"));
    let s = Server::start_with(
        &db,
        1,
        &[
            "--auth",
            "on",
            "--max-queued-per-owner",
            "3",
            "--max-queued-jobs",
            "100",
        ],
    );
    busy_worker(&bob, &s).await;
    let (st, v) = status_and_body(post(&ann, &s, "/v1/studies", grid("a", 2)).await).await;
    assert_eq!(st, 201, "{v}");
    let mine = submit(&ann, &s, &case("a1", 1)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    assert_eq!(queued_of(&s, "ann").await, 3);
    let e = assert_refused(
        post(&ann, &s, "/v1/jobs", case("a2", 1)).await,
        "owner_queue_full",
    )
    .await;
    assert_eq!(
        (e["owner"].as_str(), e["queued"].as_u64(), e["max"].as_u64()),
        (Some("ann"), Some(3), Some(3))
    );
    assert_refused(
        post(&ann, &s, "/v1/studies", grid("a", 1)).await,
        "owner_queue_full",
    )
    .await;
    let (st, e) = status_and_body(post(&ann, &s, "/v1/studies", grid("a", 4)).await).await;
    assert_eq!((st, e["field"].as_str()), (422, Some("sweep")), "{e}");
    // Bob's share is his own.
    submit(&bob, &s, &case("b1", 1)).await;
    assert_refused(
        post(&bob, &s, "/v1/studies", grid("b", 3)).await,
        "owner_queue_full",
    )
    .await;
    let (st, v) = status_and_body(post(&bob, &s, "/v1/studies", grid("b", 2)).await).await;
    assert_eq!(st, 201, "{v}");
    assert_eq!(
        (queued_of(&s, "ann").await, queued_of(&s, "bob").await),
        (3, 3)
    );
    // One slot free: of ten concurrent submissions, one gets it.
    cancel_through(&ann, &s, &mine).await;
    let rs = futures::future::join_all(
        (0..10).map(|k| post(&ann, &s, "/v1/jobs", case(&format!("r{k}"), 1))),
    )
    .await;
    let created = rs.iter().filter(|r| r.status().as_u16() == 201).count();
    let refused = rs.iter().filter(|r| r.status().as_u16() == 429).count();
    assert_eq!((created, refused), (1, 9));
    assert_eq!(queued_of(&s, "ann").await, 3);
}

async fn cancelling_a_1000_point_study_answers_in_under_a_second(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "adm.db").await;
    let s = Server::start_with(&db, 1, &["--max-queued-jobs", "1000"]);
    let c = client();
    let busy = busy_worker(&c, &s).await;
    // 10 x 100: the most points a study may have; none can start.
    let mut body = grid("big", 100);
    body["sweep"]["parameters"]
        .as_array_mut()
        .unwrap()
        .push(json!({"path": "wind.scale", "values": (0..10).map(|i| f64::from(i) / 10.0).collect::<Vec<_>>()}));
    let r = post(&c, &s, "/v1/studies", body).await;
    // 1000 + the busy job's 0: fits exactly.
    let (st, v) = status_and_body(r).await;
    assert_eq!(st, 201, "{v}");
    let sid = v["id"].as_str().unwrap().to_string();
    assert_eq!(queued(&s).await, 1000);
    let t0 = Instant::now();
    let r = c
        .post(s.url(&format!("/v1/studies/{sid}/cancel")))
        .send()
        .await
        .unwrap();
    let took = t0.elapsed();
    let (st, v) = status_and_body(r).await;
    assert_eq!(st, 202, "{v}");
    assert!(took < Duration::from_secs(1), "the cancel took {took:?}");
    // Complete in that answer: every point and job closed, each with its events.
    assert_eq!(v["status"], "cancelled");
    assert_eq!(v["counts"], json!({"cancelled": 1000}), "{}", v["counts"]);
    assert_eq!(queued(&s).await, 0);
    let of_study = format!("(SELECT id FROM jobs WHERE study_id = '{sid}')");
    let count = |sql: String| {
        let db = db.clone();
        async move { db.scalar(&sql).await }
    };
    assert_eq!(
        count(format!("SELECT COUNT(*) FROM transitions WHERE status = 'cancelled' AND event_id = 2 AND job_id IN {of_study}")).await,
        1000
    );
    assert_eq!(
        count(format!("SELECT COUNT(*) FROM history WHERE kind = 'job' AND action = 'cancel' AND resource_id IN {of_study}")).await,
        1000
    );
    assert_eq!(
        count(format!(
            "SELECT COUNT(*) FROM study_events WHERE study_id = '{sid}' AND event = 'point'"
        ))
        .await,
        1000
    );
    // A point's job stream replays as any cancelled job's does, under the
    // documented ids (queued 0, final 2, done 3).
    let one = v["points"][999]["job_id"].as_str().unwrap();
    let evs = collect_until_done(&mut events(&s, one, Some(0)).await, T).await;
    assert_eq!(statuses(&evs), ["cancelled"]);
    assert_eq!(ids(&evs), [2, 3]);
    // The study's own stream closes after its 1000 point events.
    let evs = study_events(&s, &sid, None).await;
    assert_eq!(evs.iter().filter(|e| e.event == "point").count(), 1000);
    cancel_through(&c, &s, &busy).await;
}

/// A second `serve` through any other name of a live SQLite database (a
/// symlink, a path through `..`, a hard link) is refused, naming the file,
/// and the first server's running job is left alone.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_alias_of_a_live_database_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("live.db");
    let first = Server::start(&db, 1);
    let c = client();
    let id = busy_worker(&c, &first).await;
    let alias = dir.path().join("alias.db");
    std::os::unix::fs::symlink(&db, &alias).unwrap();
    std::fs::create_dir(dir.path().join("x")).unwrap();
    let hard = dir.path().join("hard.db");
    std::fs::hard_link(&db, &hard).unwrap();
    let real = std::fs::canonicalize(&db).unwrap();
    // A hard link is the file under a path of its own: named by that path.
    let names = [
        (alias.clone(), real.clone()),
        (dir.path().join("x/../live.db"), real.clone()),
        (hard.clone(), std::fs::canonicalize(&hard).unwrap()),
    ];
    for (name, real) in names {
        let out = Command::new(BIN)
            .args([
                "serve",
                "--bind",
                "127.0.0.1:0",
                "--workers",
                "1",
                "--auth",
                "off",
            ])
            .arg("--database")
            .arg(&name)
            .stdin(Stdio::null())
            .output()
            .unwrap();
        assert!(!out.status.success(), "a second server on {name:?} started");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("is in use by another edlopt serve"), "{err}");
        assert!(
            err.contains(&format!("database {}", real.display())),
            "{err}"
        );
    }
    let out = Command::new(BIN)
        .args([
            "serve",
            "--bind",
            "127.0.0.1:0",
            "--workers",
            "1",
            "--auth",
            "off",
        ])
        .arg("--database")
        .arg(&alias)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&format!("pid {}", first.child.id())), "{err}");
    assert!(err.contains("given as"), "{err}");
    // Nothing was re-queued: the first server's run goes on.
    let j = job(&c, &first, &id).await;
    assert_eq!(
        (j["status"].as_str(), j["attempts"].as_u64()),
        (Some("running"), Some(1))
    );
    let log = first.log_text();
    assert!(!log.contains("re-queued"), "{log}");
    cancel_through(&c, &first, &id).await;
}

/// A database at the schema before the result blob had its own table
/// (SQLite migrations up to 0010, PostgreSQL up to 0007), holding `job` and
/// its result as that schema stored it.
async fn old_schema_with(db: &Db, job: &Value, result_json: &str, summary: &Value) {
    let (dir, last) = match db.backend {
        Backend::Sqlite => ("sqlite", "0010"),
        Backend::Postgres => ("postgres", "0007"),
    };
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("migrations")
        .join(dir);
    let only = tempfile::tempdir().unwrap();
    for e in std::fs::read_dir(&src).unwrap() {
        let e = e.unwrap();
        let name = e.file_name().to_string_lossy().into_owned();
        if name.as_str() <= last {
            std::fs::copy(e.path(), only.path().join(&name)).unwrap();
        }
    }
    let migrator = sqlx::migrate::Migrator::new(only.path()).await.unwrap();
    let data = edlopt::store::blob::compress_json(result_json.as_bytes()).unwrap();
    let at = job["finished_at"].as_str().unwrap();
    macro_rules! fill {
        ($conn:expr) => {{
            let conn = &mut $conn;
            migrator.run(&mut *conn).await.unwrap();
            sqlx::query(
                "INSERT INTO jobs (id, name, problem, status, case_json, created_at, started_at,
                   finished_at, mass_kg, max_q_pa)
                 VALUES ($1, $2, $3, $4, $5, $6, $6, $6, $7, $8)",
            )
            .bind(job["id"].as_str())
            .bind(job["name"].as_str())
            .bind(job["problem"].as_str())
            .bind(job["status"].as_str())
            .bind(job["case"].to_string())
            .bind(at)
            .bind(job["mass_kg"].as_f64())
            .bind(job["max_q_pa"].as_f64())
            .execute(&mut *conn)
            .await
            .unwrap();
            sqlx::query(
                "INSERT INTO results (job_id, encoding, data, summary_json) VALUES ($1, 'deflate', $2, $3)",
            )
            .bind(job["id"].as_str())
            .bind(&data)
            .bind(summary.to_string())
            .execute(&mut *conn)
            .await
            .unwrap();
        }};
    }
    use sqlx::Connection;
    match db.backend {
        Backend::Sqlite => {
            let opts = sqlx::sqlite::SqliteConnectOptions::new()
                .filename(db.as_str())
                .create_if_missing(true);
            let mut conn = sqlx::SqliteConnection::connect_with(&opts).await.unwrap();
            fill!(conn);
            conn.close().await.unwrap();
        }
        Backend::Postgres => {
            let mut conn = sqlx::PgConnection::connect(db.as_str()).await.unwrap();
            fill!(conn);
            conn.close().await.unwrap();
        }
    }
}

async fn results_stored_beside_their_summary_still_read_after_the_migration(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let c = client();
    // A real result, from a real solve.
    let fresh = Server::start(&backend.db(dir.path(), "fresh.db").await, 1);
    let id = submit(&c, &fresh, &glide(3)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let solved = wait_finished(&c, &fresh, &id, T).await;
    let text = |path: String| {
        let c = c.clone();
        async move {
            let r = c.get(path).send().await.unwrap();
            assert_eq!(r.status().as_u16(), 200);
            r.text().await.unwrap()
        }
    };
    let result = text(fresh.url(&format!("/v1/jobs/{id}/result"))).await;
    let csv = text(fresh.url(&format!("/v1/jobs/{id}/trajectory"))).await;
    drop(fresh);
    let old = backend.db(dir.path(), "old.db").await;
    old_schema_with(&old, &solved, &result, &solved["result_summary"]).await;
    let s = Server::start(&old, 1);
    assert_eq!(text(s.url(&format!("/v1/jobs/{id}/result"))).await, result);
    assert_eq!(text(s.url(&format!("/v1/jobs/{id}/trajectory"))).await, csv);
    let moved = job(&c, &s, &id).await;
    assert_eq!(moved["result_summary"], solved["result_summary"]);
    assert_eq!(
        (moved["status"].clone(), moved["mass_kg"].clone()),
        (solved["status"].clone(), solved["mass_kg"].clone())
    );
    assert_eq!(s.db.scalar("SELECT COUNT(*) FROM result_data").await, 1);
    // And it warm-starts a new job, which reads the moved blob.
    let mut warm = glide(3);
    warm["warm_start"] = json!({"job_id": id});
    let w = submit(&c, &s, &warm).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let w = wait_finished(&c, &s, &w, T).await;
    assert_ne!(w["status"], "failed", "{w}");
}

both_backends!(
    results_stored_beside_their_summary_still_read_after_the_migration,
    studies_count_against_the_queue_limit,
    a_study_point_due_when_the_queue_is_full_waits_for_room,
    an_owner_over_its_quota_is_refused_while_another_still_submits,
    cancelling_a_1000_point_study_answers_in_under_a_second,
);
