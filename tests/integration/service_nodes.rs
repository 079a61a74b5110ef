//! Many nodes on one PostgreSQL database (docs/scale.md): real `edlopt
//! serve` and `edlopt worker` processes on a real cluster. Each node's
//! connections carry its name as `application_name`, and a trigger the test
//! installs logs every iteration and transition write with it, in commit
//! order: so the tests can say which node wrote what, and when.
//!
//! PostgreSQL only: skipped without `EDLOPT_TEST_POSTGRES_URL`.

use crate::common;

use std::collections::{BTreeMap, BTreeSet};
use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use common::*;
use futures::StreamExt;
use serde_json::Value;

const T: Duration = Duration::from_secs(240);

/// Short leases, so a dead node's jobs move within seconds.
const LEASE: [&str; 4] = ["--lease-s", "3", "--heartbeat-s", "1"];

/// The write log (see the module doc).
const WRITE_LOG: &str = r#"
CREATE TABLE test_writes (
    seq    BIGSERIAL PRIMARY KEY,
    app    TEXT   NOT NULL,
    tbl    TEXT   NOT NULL,
    job_id TEXT   NOT NULL,
    n      BIGINT NOT NULL,
    status TEXT
);
CREATE FUNCTION test_log_write() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
    INSERT INTO test_writes (app, tbl, job_id, n, status) VALUES (
        current_setting('application_name'), TG_TABLE_NAME, NEW.job_id,
        COALESCE((to_jsonb(NEW) ->> 'iteration')::bigint, (to_jsonb(NEW) ->> 'event_id')::bigint),
        to_jsonb(NEW) ->> 'status');
    RETURN NEW;
END $$;
CREATE TRIGGER log_iterations AFTER INSERT OR UPDATE ON iterations
    FOR EACH ROW EXECUTE FUNCTION test_log_write();
CREATE TRIGGER log_transitions AFTER INSERT OR UPDATE ON transitions
    FOR EACH ROW EXECUTE FUNCTION test_log_write();
"#;

async fn pg_db(dir: &std::path::Path, test: &str) -> Option<Db> {
    Backend::postgres(test)?;
    Some(Backend::Postgres.db(dir, "nodes").await)
}

/// `edlopt serve` as node `name`.
fn node(db: &Db, name: &str, workers: usize) -> Server {
    node_with(db, name, workers, &LEASE)
}

fn node_with(db: &Db, name: &str, workers: usize, lease: &[&str]) -> Server {
    // A node frozen inside a transaction (SIGSTOP) must not hold its row
    // locks for ever: the setting docs/scale.md recommends.
    let d = db.with_param(&format!(
        "application_name={name}&options=-c%20idle_in_transaction_session_timeout%3D2000"
    ));
    let mut args = vec!["--node-id", name];
    args.extend_from_slice(lease);
    Server::start_with(&d, workers, &args)
}

/// A running `edlopt worker` (no HTTP).
struct WorkerNode {
    child: Child,
    log: std::path::PathBuf,
}

impl WorkerNode {
    fn start(db: &Db, name: &str, workers: usize) -> WorkerNode {
        let d = db.with_param(&format!("application_name={name}"));
        let log = d.log_path(std::process::id() as u128 * 1000 + workers as u128);
        let mut child = Command::new(BIN)
            .args([
                "worker",
                "--workers",
                &workers.to_string(),
                "--node-id",
                name,
            ])
            .args(LEASE)
            .env("EDLOPT_DATABASE", &d)
            .env("RUST_LOG", "info,edlopt=debug")
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::from(std::fs::File::create(&log).unwrap()))
            .spawn()
            .expect("spawning edlopt worker");
        let stdout = child.stdout.take().unwrap();
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if line.starts_with("edlopt worker running") {
                    let _ = tx.send(());
                }
            }
        });
        rx.recv_timeout(Duration::from_secs(30))
            .unwrap_or_else(|_| panic!("worker did not start; log:\n{}", read(&log)));
        WorkerNode { child, log }
    }
}

impl Drop for WorkerNode {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn read(p: &std::path::Path) -> String {
    std::fs::read_to_string(p).unwrap_or_default()
}

fn signal(pid: u32, sig: &str) {
    let ok = Command::new("kill")
        .args([sig, &pid.to_string()])
        .status()
        .unwrap()
        .success();
    assert!(ok, "kill {sig} {pid}");
}

async fn submit_id(c: &reqwest::Client, s: &Server, case: &Value) -> String {
    submit(c, s, case).await["id"].as_str().unwrap().to_string()
}

/// Per job, its transitions' statuses in event-id order.
async fn transitions(db: &Db) -> BTreeMap<String, Vec<String>> {
    db.rows(
        "SELECT job_id, string_agg(status, ',' ORDER BY event_id) FROM transitions GROUP BY job_id",
    )
    .await
    .into_iter()
    .map(|r| (r[0].clone(), r[1].split(',').map(str::to_string).collect()))
    .collect()
}

/// Per job, (node, table, number, status) of every write, in commit order.
async fn writes(db: &Db) -> BTreeMap<String, Vec<(String, String, i64, String)>> {
    let mut out: BTreeMap<String, Vec<_>> = BTreeMap::new();
    for r in db
        .rows(
            "SELECT job_id, app, tbl, n::text, COALESCE(status, '') FROM test_writes ORDER BY seq",
        )
        .await
    {
        out.entry(r[0].clone()).or_default().push((
            r[1].clone(),
            r[2].clone(),
            r[3].parse().unwrap(),
            r[4].clone(),
        ));
    }
    out
}

fn is_final(status: &str) -> bool {
    !matches!(status, "queued" | "running")
}

/// The checks every test makes of every job: one final transition, the
/// last one; `attempts` = the runs (`running` transitions); iteration rows
/// written in strictly increasing order, numbered 0..n without a gap; and
/// between two `running` transitions a `queued` one (never two live runs).
async fn assert_job_histories(db: &Db, c: &reqwest::Client, s: &Server, ids: &[String]) {
    let trans = transitions(db).await;
    let writes = writes(db).await;
    for id in ids {
        let j = job(c, s, id).await;
        let t = &trans[id];
        assert_eq!(
            t.iter().filter(|s| is_final(s)).count(),
            1,
            "{id}: exactly one final transition: {t:?}"
        );
        assert!(is_final(t.last().unwrap()), "{id}: {t:?}");
        assert_eq!(t.last().map(String::as_str), j["status"].as_str(), "{id}");
        let runs = t.iter().filter(|s| *s == "running").count() as u64;
        assert_eq!(j["attempts"].as_u64(), Some(runs), "{id}: {t:?}");
        let mut live = false;
        for st in t {
            match st.as_str() {
                "running" => {
                    assert!(!live, "{id}: a second run while one was live: {t:?}");
                    live = true;
                }
                _ => live = false,
            }
        }
        let its: Vec<i64> = writes
            .get(id)
            .map(|w| {
                w.iter()
                    .filter(|w| w.1 == "iterations")
                    .map(|w| w.2)
                    .collect()
            })
            .unwrap_or_default();
        assert!(
            its.windows(2).all(|w| w[0] < w[1]),
            "{id}: iteration writes not strictly increasing: {its:?}"
        );
        assert_eq!(its, (0..its.len() as i64).collect::<Vec<_>>(), "{id}");
    }
}

/// The node whose connection wrote each `running` transition of the job.
fn runners(w: &[(String, String, i64, String)]) -> Vec<String> {
    w.iter()
        .filter(|w| w.1 == "transitions" && w.3 == "running")
        .map(|w| w.0.clone())
        .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_killed_nodes_jobs_finish_on_the_other_after_its_lease_expires() {
    let dir = tempfile::tempdir().unwrap();
    let Some(db) = pg_db(dir.path(), "killed_node").await else {
        return;
    };
    let c = client();
    let a = node(&db, "node-a", 2);
    db.execute(WRITE_LOG).await;
    let mut ids = Vec::new();
    for k in 0..12 {
        ids.push(submit_id(&c, &a, &long_case(&format!("j{k}"), 30)).await);
    }
    // Node B joins; node A is then killed mid-solve on two jobs. The state
    // is read with A frozen (SIGSTOP), so it cannot change between the read
    // and the kill: a sample where A is not reporting on two jobs lets A go
    // on and is taken again.
    let b = node(&db, "node-b", 2);
    let killed: BTreeSet<String> = poll(T, "node A frozen mid-solve on two jobs", || async {
        signal(a.child.id(), "-STOP");
        let rows = db
            .rows(
                "SELECT id, COALESCE(progress_iteration, 0)::text FROM jobs
                 WHERE status = 'running' AND lease_owner = 'node-a'",
            )
            .await;
        let reporting = rows.len() == 2
            && rows
                .iter()
                .all(|r| r[1].parse::<i64>().is_ok_and(|i| i >= 1));
        if reporting {
            return Some(rows.into_iter().map(|r| r[0].clone()).collect());
        }
        signal(a.child.id(), "-CONT");
        tokio::time::sleep(Duration::from_millis(50)).await;
        None
    })
    .await;
    a.kill();
    let t0 = Instant::now();
    for id in &ids {
        let j = wait_finished(&c, &b, id, T).await;
        assert_ne!(j["status"], "failed", "{j}");
        assert!(j["result"].is_object() || j["mass_kg"].is_number(), "{j}");
    }
    assert_job_histories(&db, &c, &b, &ids).await;
    let writes = writes(&db).await;
    let killed_at_ms = t0.elapsed().as_millis();
    for id in &killed {
        let r = runners(&writes[id]);
        assert_eq!(r, ["node-a", "node-b"], "{id}: killed on A, finished by B");
        // The final transition came from B, once A's lease had expired.
        let last = writes[id]
            .iter()
            .rev()
            .find(|w| w.1 == "transitions")
            .unwrap();
        assert_eq!(last.0, "node-b", "{id}");
        assert_eq!(job(&c, &b, id).await["attempts"], 2, "{id}");
    }
    for id in ids.iter().filter(|id| !killed.contains(*id)) {
        let r = runners(&writes[id]);
        assert_eq!(r.len(), 1, "{id}: one run: {r:?}");
    }
    for id in &ids {
        let (_, res) = get_json(&c, &b.url(&format!("/v1/jobs/{id}/result"))).await;
        assert!(res["mass_kg"].is_object(), "{id}: one stored result: {res}");
    }
    assert!(
        read(&b.log).contains("lease expired"),
        "B re-queued A's jobs; log:\n{} (after {killed_at_ms} ms)",
        read(&b.log)
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn three_nodes_with_two_workers_each_never_run_a_job_twice() {
    let dir = tempfile::tempdir().unwrap();
    let Some(db) = pg_db(dir.path(), "three_nodes").await else {
        return;
    };
    let c = client();
    let a = node(&db, "node-a", 2);
    db.execute(WRITE_LOG).await;
    let b = node(&db, "node-b", 2);
    let w = WorkerNode::start(&db, "node-c", 2);
    let mut ids = Vec::new();
    for k in 0..60 {
        let s = if k % 2 == 0 { &a } else { &b };
        ids.push(submit_id(&c, s, &case(&format!("short{k}"), 2)).await);
    }
    for id in &ids {
        let j = wait_finished(&c, &a, id, T).await;
        assert_ne!(j["status"], "failed", "{j}");
    }
    assert_job_histories(&db, &c, &b, &ids).await;
    let writes = writes(&db).await;
    let mut by_node: BTreeMap<String, usize> = BTreeMap::new();
    for id in &ids {
        let w = &writes[id];
        let r = runners(w);
        assert_eq!(r.len(), 1, "{id}: one run, none re-run: {r:?}");
        // Every write of the run came from the node that claimed it (the
        // `queued` transition is the submitting node's).
        for x in w.iter().filter(|x| x.3 != "queued") {
            assert_eq!(x.0, r[0], "{id}: {w:?}");
        }
        *by_node.entry(r[0].clone()).or_default() += 1;
    }
    assert_eq!(
        by_node.keys().collect::<Vec<_>>(),
        ["node-a", "node-b", "node-c"],
        "every node worked: {by_node:?}"
    );
    assert!(read(&w.log).contains("solve finished"));
}

/// Reads `stream` until its first `progress` event, returning everything read.
async fn until_progress(
    stream: &mut (impl futures::Stream<Item = eventsource_stream::Event> + Unpin),
) -> Vec<eventsource_stream::Event> {
    let mut out = Vec::new();
    tokio::time::timeout(T, async {
        while let Some(ev) = stream.next().await {
            let p = ev.event == "progress";
            out.push(ev);
            if p {
                break;
            }
        }
    })
    .await
    .expect("a progress event");
    out
}

fn status_ids(evs: &[eventsource_stream::Event]) -> Vec<(u64, String)> {
    evs.iter()
        .filter(|e| e.event == "status" || e.event == "done")
        .map(|e| {
            let v: Value = serde_json::from_str(&e.data).unwrap();
            (
                e.id.parse().unwrap(),
                format!("{}:{}", e.event, v["status"].as_str().unwrap()),
            )
        })
        .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_sse_stream_on_one_node_follows_a_job_on_another_and_resumes_on_a_third() {
    let dir = tempfile::tempdir().unwrap();
    let Some(db) = pg_db(dir.path(), "sse_nodes").await else {
        return;
    };
    let c = client();
    let a = node(&db, "node-a", 1);
    db.execute(WRITE_LOG).await;
    let b = node(&db, "node-b", 1);
    let n3 = node(&db, "node-c", 1);
    // Keep every worker busy, so the followed job waits `queued` while the
    // streams open, then runs on A once A's blocker is cancelled.
    let mut blockers = Vec::new();
    for k in 0..3 {
        blockers.push(submit_id(&c, &a, &very_long_case(&format!("blocker{k}"))).await);
    }
    poll(T, "three blockers running", || async {
        let n = db
            .scalar("SELECT COUNT(*) FROM jobs WHERE status = 'running'")
            .await;
        (n == 3).then_some(())
    })
    .await;
    let id = submit_id(&c, &a, &long_case("followed", 10)).await;
    let mut on_a = events(&a, &id, None).await;
    let mut on_b = events(&b, &id, None).await;
    let a_blocker = db
        .rows("SELECT id FROM jobs WHERE status = 'running' AND lease_owner = 'node-a'")
        .await[0][0]
        .clone();
    cancel_through(&c, &a, &a_blocker).await;
    let mut seen_b = until_progress(&mut on_b).await;
    let resume_at: u64 = seen_b.last().unwrap().id.parse().unwrap();
    let mut on_c = events(&n3, &id, Some(resume_at)).await;
    seen_b.extend(collect_until_done(&mut on_b, T).await);
    let seen_a = collect_until_done(&mut on_a, T).await;
    let seen_c = collect_until_done(&mut on_c, T).await;
    let j = job(&c, &a, &id).await;
    assert_eq!(j["attempts"], 1);
    let w = writes_of_runner(&db, &id).await;
    assert_eq!(w, "node-a", "the job ran on A");
    // Same status and done events, under the same ids, on A and on B.
    let expected_tail = format!("done:{}", j["status"].as_str().unwrap());
    assert_eq!(status_ids(&seen_a), status_ids(&seen_b));
    let st: Vec<String> = status_ids(&seen_b).into_iter().map(|x| x.1).collect();
    assert_eq!(st[..2], ["status:queued", "status:running"], "{st:?}");
    assert_eq!(st.last(), Some(&expected_tail));
    for evs in [&seen_a, &seen_b, &seen_c] {
        assert_strictly_increasing(&ids(evs));
    }
    // Every progress id on B is a stored iteration's (4i + 3).
    let stored: BTreeSet<u64> = db
        .rows(&format!(
            "SELECT iteration::text FROM iterations WHERE job_id = '{id}'"
        ))
        .await
        .into_iter()
        .map(|r| 4 * r[0].parse::<u64>().unwrap() + 3)
        .collect();
    for e in seen_b.iter().filter(|e| e.event == "progress") {
        assert!(stored.contains(&e.id.parse().unwrap()), "{}", e.id);
    }
    // C resumed after the id B had reached, and ends exactly like A.
    assert!(ids(&seen_c).iter().all(|&k| k > resume_at));
    assert_eq!(
        status_ids(&seen_c).last(),
        status_ids(&seen_a).last(),
        "same done event on C"
    );
    // Live progress on C is coalesced (latest wins, as on the running
    // node): only stored iterations past the resume point, the last included.
    let progress_ids = |evs: &[eventsource_stream::Event]| -> BTreeSet<u64> {
        evs.iter()
            .filter(|e| e.event == "progress")
            .map(|e| e.id.parse().unwrap())
            .collect()
    };
    let want: BTreeSet<u64> = stored.iter().copied().filter(|&k| k > resume_at).collect();
    let live_c = progress_ids(&seen_c);
    assert!(live_c.is_subset(&want), "{live_c:?} not in {want:?}");
    assert_eq!(live_c.last(), want.last(), "C saw the last iteration");
    // A replay from the store is complete: resume on C again, now the job
    // is over, from the same id: every iteration past it, in order.
    let mut again = events(&n3, &id, Some(resume_at)).await;
    let replayed = collect_until_done(&mut again, T).await;
    assert_strictly_increasing(&ids(&replayed));
    assert_eq!(progress_ids(&replayed), want);
    assert_eq!(status_ids(&replayed).last(), status_ids(&seen_a).last());
}

async fn writes_of_runner(db: &Db, id: &str) -> String {
    let w = writes(db).await;
    let r = runners(&w[id]);
    assert_eq!(r.len(), 1, "{r:?}");
    r[0].clone()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_node_whose_lease_was_taken_over_writes_nothing_more() {
    let dir = tempfile::tempdir().unwrap();
    let Some(db) = pg_db(dir.path(), "lease_takeover").await else {
        return;
    };
    let c = client();
    let a = node(&db, "node-a", 1);
    db.execute(WRITE_LOG).await;
    let id = submit_id(&c, &a, &long_case("taken over", 40)).await;
    wait_iterations(&c, &a, &id, 3, T).await;
    // Freeze A (alive, but silent): its lease expires and B takes the job.
    signal(a.child.id(), "-STOP");
    let b = node(&db, "node-b", 1);
    poll(T, "B to take the job over", || async {
        let j = job(&c, &b, &id).await;
        (j["attempts"] == 2 && j["status"] == "running").then_some(())
    })
    .await;
    let mark = db
        .scalar("SELECT COALESCE(MAX(seq), 0) FROM test_writes")
        .await;
    signal(a.child.id(), "-CONT");
    let j = wait_finished(&c, &b, &id, T).await;
    assert_ne!(j["status"], "failed", "{j}");
    // A's run saw its writes refused and stopped: A writes nothing more,
    // even a while after B finished.
    poll(T, "A to notice", || async {
        read(&a.log).contains("lease lost").then_some(())
    })
    .await;
    tokio::time::sleep(Duration::from_secs(2)).await;
    let late = db
        .scalar(&format!(
            "SELECT COUNT(*) FROM test_writes WHERE app = 'node-a' AND seq > {mark}"
        ))
        .await;
    assert_eq!(
        late,
        0,
        "A wrote after the take-over; log:\n{}",
        read(&a.log)
    );
    assert_job_histories(&db, &c, &b, std::slice::from_ref(&id)).await;
    assert_eq!(runners(&writes(&db).await[&id]), ["node-a", "node-b"]);
    assert!(a.child.id() > 0 && job(&c, &a, &id).await["status"] == j["status"]);
}

/// A TCP proxy to PostgreSQL that can cut every connection, and refuse new
/// ones, for a while: a database outage as the node sees it.
struct Outage {
    port: u16,
    cut: Arc<AtomicBool>,
}

impl Outage {
    async fn start(target: String) -> Outage {
        let l = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let port = l.local_addr().unwrap().port();
        let cut = Arc::new(AtomicBool::new(false));
        let cut2 = cut.clone();
        tokio::spawn(async move {
            loop {
                let Ok((inbound, _)) = l.accept().await else {
                    return;
                };
                if cut2.load(Ordering::SeqCst) {
                    drop(inbound);
                    continue;
                }
                let (target, cut3) = (target.clone(), cut2.clone());
                tokio::spawn(async move {
                    let Ok(outbound) = tokio::net::TcpStream::connect(&target).await else {
                        return;
                    };
                    let (mut ri, mut wi) = inbound.into_split();
                    let (mut ro, mut wo) = outbound.into_split();
                    let pump = async {
                        tokio::select! {
                            _ = tokio::io::copy(&mut ri, &mut wo) => {}
                            _ = tokio::io::copy(&mut ro, &mut wi) => {}
                        }
                    };
                    let watch = async {
                        while !cut3.load(Ordering::SeqCst) {
                            tokio::time::sleep(Duration::from_millis(20)).await;
                        }
                    };
                    tokio::select! {
                        _ = pump => {}
                        _ = watch => {}
                    }
                });
            }
        });
        Outage { port, cut }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_node_recovers_from_a_ten_second_database_outage_without_a_restart() {
    let dir = tempfile::tempdir().unwrap();
    let Some(db) = pg_db(dir.path(), "db_outage").await else {
        return;
    };
    let c = client();
    // postgres://USER@HOST:PORT/DB -> the proxy's port.
    let host_port = db
        .as_str()
        .split('@')
        .nth(1)
        .and_then(|r| r.split('/').next())
        .unwrap()
        .to_string();
    let proxy = Outage::start(host_port.clone()).await;
    let via = db.map_url(|u| u.replace(&host_port, &format!("127.0.0.1:{}", proxy.port)));
    let a = Server::start_with(&via, 1, &["--node-id", "node-a"]);
    let id = submit_id(&c, &a, &long_case("through an outage", 40)).await;
    wait_iterations(&c, &a, &id, 2, T).await;
    proxy.cut.store(true, Ordering::SeqCst);
    let cut_at = Instant::now();
    // `/healthz` trusts a write's outcome for a second, then probes.
    poll(Duration::from_secs(8), "the outage to show", || async {
        let r = c.get(a.url("/healthz")).send().await.ok()?;
        (r.status().as_u16() == 503).then_some(())
    })
    .await;
    tokio::time::sleep(Duration::from_secs(10).saturating_sub(cut_at.elapsed())).await;
    proxy.cut.store(false, Ordering::SeqCst);
    let j = wait_finished(&c, &a, &id, T).await;
    assert_ne!(j["status"], "failed", "{j}");
    // The node still serves and works: a new job runs to its end.
    let r = poll(T, "healthz ok", || async {
        let r = c.get(a.url("/healthz")).send().await.ok()?;
        (r.status().as_u16() == 200).then_some(())
    });
    r.await;
    let id2 = submit_id(&c, &a, &case("after the outage", 2)).await;
    let j2 = wait_finished(&c, &a, &id2, T).await;
    assert_ne!(j2["status"], "failed", "{j2}");
    let log = a.log_text();
    assert!(!log.contains("panicked"), "{log}");
    // One final transition; iterations strictly increasing from 0 (those
    // computed while the database was unreachable are not stored: a gap).
    let nums: Vec<u64> = {
        let (_, v) = get_json(&c, &a.url(&format!("/v1/jobs/{id}/iterations?limit=10000"))).await;
        v["iterations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["iteration"].as_u64().unwrap())
            .collect()
    };
    assert_eq!(nums.first(), Some(&0));
    assert!(nums.windows(2).all(|w| w[0] < w[1]), "{nums:?}");
    assert!(log.contains("storage") || log.contains("database"), "{log}");
    let t = transitions(&db).await;
    assert_eq!(t[&id].iter().filter(|s| is_final(s)).count(), 1, "{t:?}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_cancel_through_another_node_keeps_the_partial_result() {
    let dir = tempfile::tempdir().unwrap();
    let Some(db) = pg_db(dir.path(), "cancel_nodes").await else {
        return;
    };
    let c = client();
    let a = node(&db, "node-a", 1);
    db.execute(WRITE_LOG).await;
    let live = submit_id(&c, &a, &long_case("cancelled through B", 5000)).await;
    wait_main_iterations(&c, &a, &live, 3, T).await;
    let b = node(&db, "node-b", 1);
    cancel_through(&c, &b, &live).await;
    let j = wait_finished(&c, &b, &live, T).await;
    assert_eq!(j["status"], "cancelled", "{j}");
    assert_eq!(j["attempts"], 1, "cancelled, not re-run");
    // A stopped its own solve and stored what it had, as one node does.
    let (st, result) = get_json(&c, &b.url(&format!("/v1/jobs/{live}/result"))).await;
    assert_eq!(st, 200, "{result}");
    assert_eq!(result["status"], "cancelled");
    assert!(
        result["iterations"].as_u64().unwrap() >= 3,
        "{}",
        result["iterations"]
    );
    assert_eq!(runners(&writes(&db).await[&live]), ["node-a"]);
    let last_writer = db
        .rows(&format!(
            "SELECT app FROM test_writes WHERE job_id = '{live}' AND status = 'cancelled'"
        ))
        .await;
    assert_eq!(last_writer, [["node-a".to_string()]]);

    // A node that is frozen cannot stop its run: the request outlives its
    // lease and the job ends `cancelled` (not re-queued, not re-run).
    let frozen = submit_id(
        &c,
        &a,
        &long_case("cancelled while its node is frozen", 5000),
    )
    .await;
    let owner = poll(T, "a node to run the second job", || async {
        let r = db
            .rows(&format!(
                "SELECT lease_owner FROM jobs WHERE id = '{frozen}' AND lease_owner IS NOT NULL"
            ))
            .await;
        r.first().map(|r| r[0].clone())
    })
    .await;
    let (runner, other) = if owner == "node-a" {
        (&a, &b)
    } else {
        (&b, &a)
    };
    signal(runner.child.id(), "-STOP");
    cancel_through(&c, other, &frozen).await;
    let j = wait_finished(&c, other, &frozen, T).await;
    signal(runner.child.id(), "-CONT");
    assert_eq!(j["status"], "cancelled", "{j}");
    assert_eq!(j["attempts"], 1, "not re-run by the other node");
    assert_eq!(runners(&writes(&db).await[&frozen]), [owner]);
    assert_job_histories(&db, &c, &b, &[live, frozen]).await;
}
