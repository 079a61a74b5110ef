//! The job service end to end: the real binary, real HTTP, real SSE.

use crate::common;

use std::time::{Duration, Instant};

use common::*;
use futures::StreamExt;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(120);

async fn submit_follow_sse_to_done_then_result_and_iterations(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "jobs.db").await, 1);
    let c = client();

    let (st, health) = get_json(&c, &s.url("/healthz")).await;
    assert_eq!((st, health), (200, json!({"status": "ok"})));

    let created = submit(&c, &s, &case("sse flow", 40)).await;
    let id = created["id"].as_str().unwrap().to_string();
    assert_eq!(created["status"], "queued");
    for (k, suffix) in [
        ("self", ""),
        ("events", "/events"),
        ("result", "/result"),
        ("iterations", "/iterations"),
        ("cancel", "/cancel"),
        ("trajectory", "/trajectory"),
    ] {
        assert_eq!(created["links"][k], format!("/v1/jobs/{id}{suffix}"), "{k}");
    }
    // Committed before the 201: readable at once.
    let j = job(&c, &s, &id).await;
    assert!(
        matches!(j["status"].as_str(), Some("queued" | "running")),
        "{j}"
    );
    assert_eq!(j["case"]["solver"]["max_iterations"], 40);
    assert_eq!(
        j["case"]["wind"]["scale"], 1.0,
        "case normalised with defaults"
    );

    let t0 = Instant::now();
    let mut stream = events(&s, &id, None).await;
    let evs = collect_until_done(&mut stream, T).await;
    let elapsed = t0.elapsed().as_secs_f64();
    assert!(stream.next().await.is_none(), "stream must end after done");

    assert_strictly_increasing(&ids(&evs));
    assert_eq!(evs[0].event, "status", "first event is the current status");
    let done = evs.last().unwrap();
    assert_eq!(done.event, "done");
    let done_data: Value = serde_json::from_str(&done.data).unwrap();
    let statuses = statuses(&evs);
    let final_status = done_data["status"].as_str().unwrap().to_string();
    assert_eq!(statuses.last().unwrap(), &final_status);
    assert!(is_terminal(&final_status));
    assert_ne!(final_status, "failed", "log:\n{}", s.log_text());

    // Result: the full docs/cases.md result; the done summary is it without
    // its series (trajectory, control grid).
    let (st, result) = get_json(&c, &s.url(&format!("/v1/jobs/{id}/result"))).await;
    assert_eq!(st, 200);
    assert_eq!(result["status"], final_status.as_str());
    let n_grid = result["trajectory"]["t_s"].as_array().unwrap().len();
    assert!(n_grid > 1);
    let mut summary = result.clone();
    summary.as_object_mut().unwrap().remove("trajectory");
    summary.as_object_mut().unwrap().remove("control_grid");
    assert_eq!(done_data["result_summary"], summary);
    let j = job(&c, &s, &id).await;
    assert_eq!(j["result_summary"], summary);
    assert_eq!(j["status"], final_status.as_str());
    assert_eq!(j["mass_kg"], result["mass_kg"]["total"]);
    assert_eq!(j["max_q_pa"], result["max_q_pa"]);
    assert!(j["finished_at"].as_str().unwrap() >= j["started_at"].as_str().unwrap());
    assert!(j["started_at"].as_str().unwrap() >= j["created_at"].as_str().unwrap());

    // Trajectory CSV: header + one row per grid point.
    let r = c
        .get(s.url(&format!("/v1/jobs/{id}/trajectory")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    assert!(
        r.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/csv")
    );
    let csv = r.text().await.unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,x_m,y_m,vx_mps,vy_mps,theta_deg,alpha_deg,gamma_deg,q_pa,mach,wind_mps,heat_rate_w_m2,load_g,mass_kg,throttle,thrust_direction_deg,phase"
    );
    assert_eq!(lines.count(), n_grid);

    // Iterations, JSON: every iteration, in order, paged.
    let (_, all) = get_json(&c, &s.url(&format!("/v1/jobs/{id}/iterations?limit=10000"))).await;
    let all = all["iterations"].as_array().unwrap().clone();
    assert!(!all.is_empty());
    let nums: Vec<u64> = all
        .iter()
        .map(|e| e["iteration"].as_u64().unwrap())
        .collect();
    assert!(nums.windows(2).all(|w| w[0] + 1 == w[1]), "{nums:?}");
    // One stored row per observed iteration (the solver may also report its start point).
    let reported = result["iterations"].as_u64().unwrap();
    assert!(
        (reported..=reported + 1).contains(&(nums.len() as u64)),
        "{} rows for {reported} iterations",
        nums.len()
    );
    assert_eq!(j["progress"]["iteration"], *nums.last().unwrap());
    // The SSE stream's last progress is the last iteration (latest wins).
    let progress: Vec<&eventsource_stream::Event> =
        evs.iter().filter(|e| e.event == "progress").collect();
    assert!(!progress.is_empty());
    let last_p: Value = serde_json::from_str(&progress.last().unwrap().data).unwrap();
    assert_eq!(last_p, *all.last().unwrap());
    // Coalesced to at most ~10 per second.
    assert!(
        (progress.len() as f64) <= elapsed * 10.0 + 3.0,
        "{} progress events in {elapsed:.2} s",
        progress.len()
    );

    let mut paged = Vec::new();
    let mut after: Option<u64> = None;
    loop {
        let q = match after {
            Some(a) => format!("/v1/jobs/{id}/iterations?limit=7&after={a}"),
            None => format!("/v1/jobs/{id}/iterations?limit=7"),
        };
        let (st, page) = get_json(&c, &s.url(&q)).await;
        assert_eq!(st, 200);
        let items = page["iterations"].as_array().unwrap();
        assert!(items.len() <= 7);
        paged.extend(items.iter().cloned());
        match page["next_after"].as_u64() {
            Some(n) => {
                assert_eq!(items.len(), 7);
                assert_eq!(Some(n), items.last().unwrap()["iteration"].as_u64());
                after = Some(n);
            }
            None => break,
        }
    }
    assert_eq!(paged, all);

    // Iterations, CSV.
    let r = c
        .get(s.url(&format!("/v1/jobs/{id}/iterations?format=csv&limit=10000")))
        .send()
        .await
        .unwrap();
    assert!(
        r.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/csv")
    );
    let csv = r.text().await.unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(
        rows[0],
        "iteration,cost,mass_kg,penalty,psi_norm,gamma,step_scale,cone_half_angle_deg,parachute_diameter_m,switch_time_s,max_q_pa,phase,stage,stage_iteration"
    );
    assert_eq!(rows.len(), all.len() + 1);
    let first: Vec<&str> = rows[1].split(',').collect();
    assert_eq!(first[0], all[0]["iteration"].to_string());
    assert_eq!(
        first[1].parse::<f64>().unwrap(),
        all[0]["cost"].as_f64().unwrap()
    );

    // A client connecting after the end gets done at once.
    let t1 = Instant::now();
    let mut late = events(&s, &id, None).await;
    let late_evs = collect_until_done(&mut late, Duration::from_secs(5)).await;
    assert!(t1.elapsed() < Duration::from_secs(2));
    assert_eq!(late_evs.last().unwrap().event, "done");
    assert_eq!(late_evs.last().unwrap().data, done.data);
    assert_eq!(late_evs.last().unwrap().id, done.id);
}

async fn list_filters_and_pagination(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "jobs.db").await, 1);
    let c = client();
    let mut ids = Vec::new();
    for i in 0..5 {
        let name = if i % 2 == 0 {
            format!("Alpha run {i}")
        } else {
            format!("beta run {i}")
        };
        ids.push(
            submit(&c, &s, &case(&name, 3)).await["id"]
                .as_str()
                .unwrap()
                .to_string(),
        );
    }
    let mut para: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_baseline.json"
    )))
    .unwrap();
    para["name"] = json!("parachute ALPHA");
    para["solver"] = json!({"max_iterations": 2});
    ids.push(
        submit(&c, &s, &para).await["id"]
            .as_str()
            .unwrap()
            .to_string(),
    );
    for id in &ids {
        wait_finished(&c, &s, id, T).await;
    }

    let (st, all) = get_json(&c, &s.url("/v1/jobs")).await;
    assert_eq!(st, 200);
    assert_eq!(all["total"], 6);
    assert_eq!(all["limit"], 50);
    assert_eq!(all["offset"], 0);
    let listed: Vec<&str> = all["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["id"].as_str().unwrap())
        .collect();
    let mut newest_first = ids.clone();
    newest_first.reverse();
    assert_eq!(listed, newest_first);
    let first = &all["jobs"][0];
    for k in [
        "id",
        "name",
        "problem",
        "status",
        "created_at",
        "started_at",
        "finished_at",
        "progress",
        "mass_kg",
        "max_q_pa",
    ] {
        assert!(first.get(k).is_some(), "summary lacks {k}: {first}");
    }
    assert!(first.get("case").is_none(), "summaries carry no case");

    // Pagination.
    let (_, p1) = get_json(&c, &s.url("/v1/jobs?limit=4")).await;
    let (_, p2) = get_json(&c, &s.url("/v1/jobs?limit=4&offset=4")).await;
    assert_eq!(p1["jobs"].as_array().unwrap().len(), 4);
    assert_eq!(p2["jobs"].as_array().unwrap().len(), 2);
    assert_eq!(p2["total"], 6);
    let paged: Vec<&str> = p1["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .chain(p2["jobs"].as_array().unwrap())
        .map(|j| j["id"].as_str().unwrap())
        .collect();
    assert_eq!(paged, newest_first);
    let (_, big) = get_json(&c, &s.url("/v1/jobs?limit=100000")).await;
    assert_eq!(big["limit"], 500, "limit is clamped to 500");

    // Filters.
    let (_, f) = get_json(&c, &s.url("/v1/jobs?problem=glide_parachute")).await;
    assert_eq!(f["total"], 1);
    assert_eq!(f["jobs"][0]["id"], ids[5].as_str());
    let (_, f) = get_json(&c, &s.url("/v1/jobs?name=alpha")).await;
    assert_eq!(f["total"], 4, "case-insensitive substring: {f}");
    let (_, f) = get_json(&c, &s.url("/v1/jobs?name=alpha&problem=glide")).await;
    assert_eq!(f["total"], 3);
    let status0 = all["jobs"][0]["status"].as_str().unwrap().to_string();
    let (_, f) = get_json(&c, &s.url(&format!("/v1/jobs?status={status0}"))).await;
    assert!(f["total"].as_u64().unwrap() >= 1);
    assert!(
        f["jobs"]
            .as_array()
            .unwrap()
            .iter()
            .all(|j| j["status"] == status0.as_str())
    );
    let (_, f) = get_json(&c, &s.url("/v1/jobs?status=queued")).await;
    assert_eq!(f["total"], 0);
    let (_, f) = get_json(&c, &s.url("/v1/jobs?status=&problem=&name=")).await;
    assert_eq!(f["total"], 6, "empty parameters filter nothing");

    let (st, e) = get_json(&c, &s.url("/v1/jobs?status=bogus")).await;
    assert_eq!(
        (st, e["error"].as_str(), e["field"].as_str()),
        (400, Some("invalid_query"), Some("status"))
    );
    let (st, e) = get_json(&c, &s.url("/v1/jobs?limit=-3")).await;
    assert_eq!((st, e["field"].as_str()), (400, Some("limit")));
}

async fn cancel_queued_and_running_jobs(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "jobs.db").await, 1);
    let c = client();
    let running = submit(&c, &s, &very_long_case("long")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let queued = submit(&c, &s, &case("behind", 5)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_iterations(&c, &s, &running, 1, T).await;
    assert_eq!(
        job(&c, &s, &queued).await["status"],
        "queued",
        "one worker: the second job waits"
    );

    // 409 with the status while there is no result.
    let (st, e) = get_json(&c, &s.url(&format!("/v1/jobs/{queued}/result"))).await;
    assert_eq!(
        (st, e["error"].as_str(), e["status"].as_str()),
        (409, Some("no_result"), Some("queued"))
    );
    let (st, e) = get_json(&c, &s.url(&format!("/v1/jobs/{running}/trajectory"))).await;
    assert_eq!((st, e["status"].as_str()), (409, Some("running")));

    // A queued job is cancelled at once.
    let r = c
        .post(s.url(&format!("/v1/jobs/{queued}/cancel")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
    let body: Value = r.json().await.unwrap();
    assert_eq!(body["status"], "cancelled");
    assert_eq!(body["id"], queued.as_str());
    let mut st_events = events(&s, &queued, None).await;
    let evs = collect_until_done(&mut st_events, Duration::from_secs(5)).await;
    assert_eq!(
        serde_json::from_str::<Value>(&evs.last().unwrap().data).unwrap()["status"],
        "cancelled"
    );

    // A running job stops cooperatively, its history kept.
    let mut stream = events(&s, &running, None).await;
    cancel_through(&c, &s, &running).await;
    let evs = collect_until_done(&mut stream, Duration::from_secs(30)).await;
    let done: Value = serde_json::from_str(&evs.last().unwrap().data).unwrap();
    assert_eq!(done["status"], "cancelled", "{done}");
    let j = wait_finished(&c, &s, &running, Duration::from_secs(10)).await;
    assert_eq!(j["status"], "cancelled");
    let (_, it) = get_json(&c, &s.url(&format!("/v1/jobs/{running}/iterations"))).await;
    assert!(
        !it["iterations"].as_array().unwrap().is_empty(),
        "history kept"
    );

    // 409 once finished.
    for id in [&queued, &running] {
        let r = c
            .post(s.url(&format!("/v1/jobs/{id}/cancel")))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 409);
        let e: Value = r.json().await.unwrap();
        assert_eq!(
            (e["error"].as_str(), e["status"].as_str()),
            (Some("already_finished"), Some("cancelled"))
        );
    }
    let (_, q) = get_json(&c, &s.url("/v1/jobs?status=cancelled")).await;
    assert_eq!(q["total"], 2);
}

async fn invalid_inputs_are_refused(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "jobs.db").await, 1);
    let c = client();

    let post_raw = |body: Vec<u8>| {
        let c = c.clone();
        let url = s.url("/v1/jobs");
        async move {
            let r = c
                .post(url)
                .header("content-type", "application/json")
                .body(body)
                .send()
                .await
                .unwrap();
            let st = r.status().as_u16();
            (st, r.json::<Value>().await.unwrap_or(Value::Null))
        }
    };
    let mut bad = case("bad", 5);
    bad["design"]["cone_half_angle_deg"] = json!(95.0);
    let (st, e) = post_raw(bad.to_string().into_bytes()).await;
    assert_eq!(st, 422);
    assert_eq!(e["error"], "invalid_case");
    assert_eq!(e["field"], "design.cone_half_angle_deg");
    assert!(e["rule"].as_str().unwrap().contains("(0, 90)"), "{e}");
    assert!(e["message"].is_string());

    let mut typo = case("typo", 5);
    typo["wind"]["scael"] = json!(1.0);
    let (st, e) = post_raw(typo.to_string().into_bytes()).await;
    assert_eq!((st, e["field"].as_str()), (422, Some("wind.scael")));

    let (st, e) = post_raw(b"{\"problem\": \"glide\",".to_vec()).await;
    assert_eq!((st, e["field"].as_str()), (422, Some("(case)")), "{e}");
    let (st, e) = post_raw(vec![0xff, 0xfe, b'{']).await;
    assert_eq!((st, e["field"].as_str()), (422, Some("(case)")));

    // Warm start from a job that does not exist / has no result.
    let mut ws = case("warm", 5);
    ws["warm_start"] = json!({"job_id": "00000000-0000-4000-8000-000000000000"});
    let (st, e) = post_raw(ws.to_string().into_bytes()).await;
    assert_eq!(
        (st, e["field"].as_str()),
        (422, Some("warm_start.job_id")),
        "{e}"
    );
    let busy = submit(&c, &s, &very_long_case("busy")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    ws["warm_start"] = json!({"job_id": busy});
    let (st, e) = post_raw(ws.to_string().into_bytes()).await;
    assert_eq!(
        (st, e["field"].as_str()),
        (422, Some("warm_start.job_id")),
        "{e}"
    );
    assert!(e["rule"].as_str().unwrap().contains("no result"), "{e}");

    // 413 over 1 MiB (a valid case padded with whitespace).
    let mut big = case("big", 5).to_string().into_bytes();
    big.resize((1 << 20) + 1, b' ');
    let (st, e) = post_raw(big).await;
    assert_eq!((st, e["error"].as_str()), (413, Some("payload_too_large")));
    // Just under the limit is fine.
    let mut fits = case("fits", 1).to_string().into_bytes();
    fits.resize((1 << 20) - 16, b' ');
    let (st, _) = post_raw(fits).await;
    assert_eq!(st, 201);

    // Nothing refused was queued.
    let (_, l) = get_json(&c, &s.url("/v1/jobs")).await;
    assert_eq!(l["total"], 2);

    // 404 on unknown jobs, every per-job route.
    let unknown = "00000000-0000-4000-8000-000000000000";
    for suffix in ["", "/result", "/trajectory", "/iterations", "/events"] {
        let (st, e) = get_json(&c, &s.url(&format!("/v1/jobs/{unknown}{suffix}"))).await;
        assert_eq!(
            (st, e["error"].as_str()),
            (404, Some("not_found")),
            "{suffix}"
        );
    }
    let r = c
        .post(s.url(&format!("/v1/jobs/{unknown}/cancel")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 404);
    let (st, e) = get_json(
        &c,
        &s.url(&format!("/v1/jobs/{busy}/iterations?format=xml")),
    )
    .await;
    assert_eq!((st, e["field"].as_str()), (400, Some("format")));
    let (st, _) = get_json(&c, &s.url(&format!("/v1/jobs/{busy}/iterations?after=x"))).await;
    assert_eq!(st, 400);
    cancel_through(&c, &s, &busy).await;
}

async fn warm_start_from_a_finished_job(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "jobs.db").await, 1);
    let c = client();
    let first = submit(&c, &s, &case("cold", 30)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let cold = wait_finished(&c, &s, &first, T).await;
    assert!(cold["result_summary"].is_object(), "{cold}");

    let mut warm = case("warm", 30);
    warm["warm_start"] = json!({"job_id": first});
    let second = submit(&c, &s, &warm).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let w = wait_finished(&c, &s, &second, T).await;
    assert_eq!(w["case"]["warm_start"]["job_id"], first.as_str());
    assert!(w["result_summary"].is_object(), "{w}");
    assert!(
        s.log_text().contains("warm=true"),
        "the worker started from the stored result"
    );
    // The warm start begins at the cold job's final design, not the case's guess.
    let (_, it) = get_json(&c, &s.url(&format!("/v1/jobs/{second}/iterations?limit=1"))).await;
    let start_cone = it["iterations"][0]["design"]["cone_half_angle_deg"]
        .as_f64()
        .unwrap();
    let cold_cone = cold["result_summary"]["design"]["cone_half_angle_deg"]
        .as_f64()
        .unwrap();
    let guess = warm["design"]["cone_half_angle_deg"].as_f64().unwrap();
    assert!(
        (start_cone - cold_cone).abs() <= (start_cone - guess).abs(),
        "warm start cone {start_cone}, cold result {cold_cone}, case guess {guess}"
    );
}

async fn sse_last_event_id_resumes_without_gaps(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start_with(
        &backend.db(dir.path(), "jobs.db").await,
        1,
        &["--sse-keepalive-secs", "1"],
    );
    let c = client();
    let id = submit(&c, &s, &long_case("resume", 400)).await["id"]
        .as_str()
        .unwrap()
        .to_string();

    // Live: read up to the first progress event, drop the connection, resume.
    let mut first = events(&s, &id, None).await;
    let mut seen = Vec::new();
    let k = tokio::time::timeout(T, async {
        while let Some(ev) = first.next().await {
            seen.push(ev.clone());
            if ev.event == "progress" || ev.event == "done" {
                return ev.id.parse::<u64>().unwrap();
            }
        }
        panic!("stream ended early");
    })
    .await
    .unwrap();
    drop(first);
    let mut resumed = events(&s, &id, Some(k)).await;
    let evs = collect_until_done(&mut resumed, T).await;
    let rid = ids(&evs);
    assert!(rid[0] > k, "resumed after {k}: {rid:?}");
    assert_strictly_increasing(&rid);
    assert_eq!(evs.last().unwrap().event, "done");

    // After the end: replay from any id is every stored event after it, in order.
    let (_, all) = get_json(&c, &s.url(&format!("/v1/jobs/{id}/iterations?limit=10000"))).await;
    let all = all["iterations"].as_array().unwrap().clone();
    assert!(all.len() >= 4, "need a few iterations, got {}", all.len());
    let mid = all[all.len() / 2]["iteration"].as_u64().unwrap();
    let mid_event_id = 4 * mid + 3; // documented id scheme: progress of iteration i is 4i+3
    let mut replay = events(&s, &id, Some(mid_event_id)).await;
    let evs = collect_until_done(&mut replay, Duration::from_secs(10)).await;
    assert_strictly_increasing(&ids(&evs));
    let replayed: Vec<Value> = evs
        .iter()
        .filter(|e| e.event == "progress")
        .map(|e| serde_json::from_str(&e.data).unwrap())
        .collect();
    let expected: Vec<Value> = all
        .iter()
        .filter(|e| e["iteration"].as_u64().unwrap() > mid)
        .cloned()
        .collect();
    assert_eq!(replayed, expected, "no gap, no duplicate");
    let kinds: Vec<&str> = evs.iter().map(|e| e.event.as_str()).collect();
    assert_eq!(&kinds[kinds.len() - 2..], ["status", "done"]);

    // From the very start: every transition is there, in order.
    let mut from0 = events(&s, &id, Some(0)).await;
    let evs = collect_until_done(&mut from0, Duration::from_secs(10)).await;
    let statuses = statuses(&evs);
    assert_eq!(statuses[0], "running");
    assert_eq!(statuses.len(), 2, "{statuses:?}");
    assert_eq!(
        evs.iter().filter(|e| e.event == "progress").count(),
        all.len()
    );
}

async fn sse_sends_keep_alives_while_waiting(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start_with(
        &backend.db(dir.path(), "jobs.db").await,
        1,
        &["--sse-keepalive-secs", "1"],
    );
    let c = client();
    let blocker = submit(&c, &s, &very_long_case("blocker")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let waiting = submit(&c, &s, &case("waiting", 5)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let resp = stream_client()
        .get(s.url(&format!("/v1/jobs/{waiting}/events")))
        .send()
        .await
        .unwrap();
    let mut body = resp.bytes_stream();
    let mut text = String::new();
    let got = tokio::time::timeout(Duration::from_secs(10), async {
        while let Some(Ok(chunk)) = body.next().await {
            text.push_str(&String::from_utf8_lossy(&chunk));
            if text.lines().any(|l| l.starts_with(':')) {
                return true;
            }
        }
        false
    })
    .await;
    assert_eq!(got, Ok(true), "no keep-alive comment in {text:?}");
    assert!(
        text.contains("event: status") && text.contains("\"queued\""),
        "{text}"
    );
    cancel_through(&c, &s, &blocker).await;
}

both_backends!(
    submit_follow_sse_to_done_then_result_and_iterations,
    list_filters_and_pagination,
    cancel_queued_and_running_jobs,
    invalid_inputs_are_refused,
    warm_start_from_a_finished_job,
    sse_last_event_id_resumes_without_gaps,
    sse_sends_keep_alives_while_waiting,
);
