//! Gaps a new team member meets, end to end on the real binary (auth on):
//! a warm start from a job whose result is no answer is refused naming
//! `warm_start.job_id`, with nothing stored; a deleted job's and study's
//! history stays readable to an admin; the token tip `serve` prints works
//! as printed from another folder.

use crate::common;

use std::process::{Command, Stdio};
use std::time::Duration;

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(120);

/// A glide case whose first guess flies into the ground: `out_of_model`,
/// a result with a finite design and no iteration.
fn into_the_ground() -> Value {
    let mut c = case("into the ground", 20);
    c["control"] = json!({"alpha_deg": [[0.0, -20.0]]});
    c["design"]["fixed"] = json!(["cone_half_angle_deg"]);
    c
}

async fn total_jobs(c: &reqwest::Client, s: &Server) -> u64 {
    let (st, v) = status_of(c.get(s.url("/v1/jobs?study_points=include"))).await;
    assert_eq!(st, 200, "{v}");
    v["total"].as_u64().unwrap()
}

async fn warm_start_refused(c: &reqwest::Client, s: &Server, from: &str, why: &str) {
    let before = total_jobs(c, s).await;
    let mut warm = case("warm", 20);
    warm["warm_start"] = json!({"job_id": from});
    let (st, v) = status_of(c.post(s.url("/v1/jobs")).json(&warm)).await;
    assert_eq!(st, 422, "{why}: {v}");
    assert_eq!(v["field"], "warm_start.job_id", "{why}: {v}");
    assert_eq!(
        total_jobs(c, s).await,
        before,
        "{why}: a refused warm start stored a job"
    );
}

async fn warm_start_needs_an_answer(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "w.db").await;
    let ann = create_token(&db, "ann", "editor");
    let s = Server::start_with(&db, 1, &["--auth", "on"]);
    let c = client_as(&ann);
    // Out of the model: a result, no flown answer.
    let oom = submit(&c, &s, &into_the_ground()).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let j = wait_finished(&c, &s, &oom, T).await;
    assert_eq!(j["status"], "out_of_model", "{j}");
    assert!(
        j["result_summary"]["design"]["cone_half_angle_deg"].is_number(),
        "{j}"
    );
    warm_start_refused(&c, &s, &oom, "out of model").await;
    // Still running (one worker, busy), then cancelled while queued: no result.
    let busy = submit(&c, &s, &very_long_case("busy")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let queued = submit(&c, &s, &case("queued", 20)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    warm_start_refused(&c, &s, &queued, "queued").await;
    cancel_through(&c, &s, &queued).await;
    let q = wait_finished(&c, &s, &queued, T).await;
    assert_eq!(q["status"], "cancelled", "{q}");
    warm_start_refused(&c, &s, &queued, "cancelled before it ran").await;
    cancel_through(&c, &s, &busy).await;
    wait_finished(&c, &s, &busy, T).await;
    // A converged job is a start.
    let ok = submit(&c, &s, &case("answer", 200)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    assert_eq!(wait_finished(&c, &s, &ok, T).await["status"], "converged");
    let mut warm = case("warm from an answer", 20);
    warm["warm_start"] = json!({"job_id": ok});
    let (st, v) = status_of(c.post(s.url("/v1/jobs")).json(&warm)).await;
    assert_eq!(st, 201, "{v}");
}

async fn deleted_history_stays_with_the_admin(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let db = backend.db(dir.path(), "h.db").await;
    let ann = create_token(&db, "ann", "editor");
    let root = create_token(&db, "root", "admin");
    let s = Server::start_with(&db, 1, &["--auth", "on"]);
    let (c, admin) = (client_as(&ann), client_as(&root));
    let id = submit(&c, &s, &case("short-lived", 5)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_finished(&c, &s, &id, T).await;
    let (st, _) = status_of(c.delete(s.url(&format!("/v1/jobs/{id}")))).await;
    assert_eq!(st, 204);
    let history = format!("/v1/jobs/{id}/history");
    let (st, v) = status_of(c.get(s.url(&history))).await;
    assert_eq!(st, 404, "an editor no longer sees a deleted job: {v}");
    let (st, v) = status_of(admin.get(s.url(&history))).await;
    assert_eq!(st, 200, "{v}");
    assert_eq!(v["deleted"], true, "{v}");
    let acts: Vec<&Value> = v["history"].as_array().unwrap().iter().collect();
    assert!(
        acts.iter()
            .any(|a| a["action"] == "delete" && a["actor"] == "ann"),
        "who deleted it: {v}"
    );
    assert!(
        acts.iter()
            .any(|a| a["action"] == "status" && is_terminal(a["status"].as_str().unwrap_or(""))),
        "its status changes stay too: {v}"
    );
    // The job itself stays gone, to the admin too.
    let (st, _) = status_of(admin.get(s.url(&format!("/v1/jobs/{id}")))).await;
    assert_eq!(st, 404);
    // A study likewise.
    let study = json!({"name": "gone", "base_case": case("p", 3), "sweep": {"kind": "grid", "parameters": [
        {"path": "constraints.q_max_pa", "values": [800]}]}});
    let (st, v) = status_of(c.post(s.url("/v1/studies")).json(&study)).await;
    assert_eq!(st, 201, "{v}");
    let sid = v["id"].as_str().unwrap().to_string();
    let (st, _) = status_of(c.delete(s.url(&format!("/v1/studies/{sid}")))).await;
    assert_eq!(st, 204);
    let (st, _) = status_of(c.get(s.url(&format!("/v1/studies/{sid}/history")))).await;
    assert_eq!(st, 404);
    let (st, v) = status_of(admin.get(s.url(&format!("/v1/studies/{sid}/history")))).await;
    assert_eq!(st, 200, "{v}");
    assert_eq!(v["deleted"], true, "{v}");
    assert_eq!(v["owner"], "ann", "{v}");
    assert!(
        v["history"]
            .as_array()
            .unwrap()
            .iter()
            .any(|a| a["action"] == "delete" && a["actor"] == "ann"),
        "{v}"
    );
}

both_backends!(
    warm_start_needs_an_answer,
    deleted_history_stays_with_the_admin
);

/// `serve` started with a relative `--database` from one folder prints a
/// token tip that, run as printed from another folder, creates a token the
/// server accepts (no stray `./edlopt.db` there).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_token_tip_works_as_printed_from_another_folder() {
    let dir = tempfile::tempdir().unwrap();
    let (here, elsewhere) = (dir.path().join("here"), dir.path().join("elsewhere"));
    std::fs::create_dir_all(&here).unwrap();
    std::fs::create_dir_all(&elsewhere).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_edlopt"))
        .args([
            "serve",
            "--bind",
            "127.0.0.1:0",
            "--workers",
            "1",
            "--database",
            "tip.db",
        ])
        .env_remove("EDLOPT_DATABASE")
        .env("EDLOPT_AUTH", "on")
        .current_dir(&here)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start edlopt serve");
    let stderr = child.stderr.take().unwrap();
    let stdout = child.stdout.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel::<(bool, String)>();
    for (is_err, pipe) in [
        (true, Box::new(stderr) as Box<dyn std::io::Read + Send>),
        (false, Box::new(stdout)),
    ] {
        let tx = tx.clone();
        std::thread::spawn(move || {
            use std::io::BufRead;
            for line in std::io::BufReader::new(pipe).lines().map_while(Result::ok) {
                let _ = tx.send((is_err, line));
            }
        });
    }
    let (mut tip, mut base) = (None, None);
    let t0 = std::time::Instant::now();
    while (tip.is_none() || base.is_none()) && t0.elapsed() < Duration::from_secs(60) {
        let Ok((is_err, line)) = rx.recv_timeout(Duration::from_secs(60)) else {
            break;
        };
        if let Some(rest) = line.trim().strip_prefix("More tokens: ").filter(|_| is_err) {
            tip = Some(rest.to_string());
        }
        if let Some(url) = line.trim().strip_prefix("edlopt listening on ") {
            base = Some(url.to_string());
        }
    }
    let (tip, base) = (tip.expect("the token tip"), base.expect("the address"));
    assert!(
        tip.contains("--database /"),
        "an absolute database path: {tip}"
    );
    // As printed, NAME and the role list filled in, run by a shell elsewhere.
    let cmd = tip
        .replacen("edlopt ", &format!("{} ", env!("CARGO_BIN_EXE_edlopt")), 1)
        .replace("NAME", "carol")
        .replace("viewer|editor|admin", "viewer");
    let out = Command::new("sh")
        .arg("-c")
        .arg(&cmd)
        .current_dir(&elsewhere)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{cmd}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let token = String::from_utf8_lossy(&out.stdout)
        .lines()
        .last()
        .unwrap_or("")
        .trim()
        .to_string();
    assert!(
        !elsewhere.join("edlopt.db").exists() && !elsewhere.join("tip.db").exists(),
        "the tip made a database in the folder it ran in"
    );
    let (st, v) = status_of(client_as(&token).get(format!("{base}/v1/whoami"))).await;
    let _ = child.kill();
    let _ = child.wait();
    assert_eq!(st, 200, "{v}");
    assert_eq!(v["name"], "carol", "{v}");
}
