//! Studies (docs/studies.md) on the real server, a real SQLite file and
//! real HTTP: refusals before anything is queued, grid sweeps in parallel and
//! chained, a threshold search, results as JSON and CSV, the SSE stream and
//! its resume, cancel, and child jobs as ordinary jobs.

use crate::common;

use std::time::{Duration, Instant};

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(300);

fn glide(max_iterations: u32) -> Value {
    let mut v: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_baseline.json"
    )))
    .unwrap();
    v["solver"] = json!({"max_iterations": max_iterations, "step_s": 0.1});
    v
}

/// Glide, most extreme tail wind (scale swept), coarse step: a solve takes
/// about a second; 0.05 succeeds (stalled with the constraints met), 0.15 does not.
fn tail_glide() -> Value {
    let mut v = glide(40);
    v["wind"] = json!({"profile": "most_extreme", "scale": 0.0, "direction": "tail"});
    v
}

async fn post_study(c: &reqwest::Client, s: &Server, body: &Value) -> (u16, Value) {
    let r = c
        .post(s.url("/v1/studies"))
        .json(body)
        .send()
        .await
        .unwrap();
    let st = r.status().as_u16();
    (st, r.json().await.unwrap())
}

async fn create(c: &reqwest::Client, s: &Server, body: &Value) -> String {
    let (st, v) = post_study(c, s, body).await;
    assert_eq!(st, 201, "{v}");
    v["id"].as_str().unwrap().to_string()
}

async fn study(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    let (st, v) = get_json(c, &s.url(&format!("/v1/studies/{id}"))).await;
    assert_eq!(st, 200, "{v}");
    v
}

async fn wait_study(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    poll(T, "study to finish", || async {
        let v = study(c, s, id).await;
        matches!(v["status"].as_str(), Some("finished" | "cancelled")).then_some(v)
    })
    .await
}

fn rfc3339_s(t: &str) -> f64 {
    // "2026-12-15T18:58:36.123Z": seconds of the day are enough within one test.
    let time = &t[11..23];
    let h: f64 = time[0..2].parse().unwrap();
    let m: f64 = time[3..5].parse().unwrap();
    let s: f64 = time[6..].parse().unwrap();
    h * 3600.0 + m * 60.0 + s
}

async fn bad_studies_are_refused_naming_the_field_and_nothing_is_queued(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "s.db").await, 1);
    let c = client();
    let grid = |params: Value| {
        json!({"name": "bad", "base_case": glide(3),
               "sweep": {"kind": "grid", "parameters": params}})
    };
    let mut invalid_point = grid(json!([
        {"path": "landing.y_m", "values": [5000, 20000]},
        {"path": "entry.y_m", "values": [33428, 15000]}
    ]));
    invalid_point["name"] = json!("combination");
    let cases = [
        (
            grid(json!([{"path": "constraints.q_max", "values": [400]}])),
            "sweep.parameters[0].path",
        ),
        (
            grid(json!([{"path": "wind.profile", "values": [1]}])),
            "sweep.parameters[0].path",
        ),
        (
            grid(json!([
                {"path": "wind.scale", "values": [0.5]},
                {"path": "constraints.q_max_pa", "values": [500, 450, 400, "300"]}
            ])),
            "sweep.parameters[1].values[3]",
        ),
        (
            grid(json!([{"path": "constraints.q_max_pa",
                         "values": (0..1001).map(|i| 100 + i).collect::<Vec<_>>()}])),
            "sweep.parameters",
        ),
        (
            grid(json!([{"path": "design.cone_half_angle_deg", "values": [20, 95]}])),
            "sweep.parameters[0].values[1]",
        ),
        (
            grid(json!([{"path": "wind.scale", "values": []}])),
            "sweep.parameters[0].values",
        ),
        (invalid_point, "sweep.parameters"),
        (
            json!({"base_case": glide(3), "sweep": {"kind": "threshold", "path": "wind.scale",
                   "start": 0.0, "step": -0.1, "max": 1.0}}),
            "sweep.step",
        ),
        (
            json!({"base_case": {"problem": "glide"}, "sweep": {"kind": "grid", "parameters": []}}),
            "base_case",
        ),
    ];
    for (body, field) in cases {
        let (st, v) = post_study(&c, &s, &body).await;
        assert_eq!(st, 422, "{field}: {v}");
        assert_eq!(v["error"], "invalid_study", "{v}");
        assert_eq!(v["field"], field, "{v}");
    }
    let (_, jobs) = get_json(&c, &s.url("/v1/jobs")).await;
    assert_eq!(jobs["total"], 0, "nothing queued: {jobs}");
    let (_, studies) = get_json(&c, &s.url("/v1/studies")).await;
    assert_eq!(studies["total"], 0, "{studies}");
    let (st, _) = get_json(&c, &s.url("/v1/studies/nope")).await;
    assert_eq!(st, 404);
}

async fn a_2d_grid_runs_its_points_on_both_workers_and_reports_every_one(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "s.db").await, 2);
    let c = client();
    let mut base = glide(30);
    base["wind"] = json!({"profile": "least_extreme", "scale": 1.0, "direction": "head"});
    let body = json!({
        "name": "Qmax x wind",
        "base_case": base,
        "sweep": {"kind": "grid", "warm_start": "none", "parameters": [
            {"path": "constraints.q_max_pa", "values": [600, 500, 450]},
            {"path": "wind.scale", "values": [0, 0.25, 0.5, 0.75]}
        ]}
    });
    let t0 = Instant::now();
    let (st, created) = post_study(&c, &s, &body).await;
    assert_eq!(st, 201, "{created}");
    let id = created["id"].as_str().unwrap().to_string();
    assert_eq!(created["points"].as_array().unwrap().len(), 12);
    let v = wait_study(&c, &s, &id).await;
    let wall = t0.elapsed().as_secs_f64();
    assert_eq!(v["status"], "finished", "{v}");
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 12);
    // First parameter outermost.
    assert_eq!(
        points[5]["values"],
        json!({"constraints.q_max_pa": 500, "wind.scale": 0.25})
    );
    let total: u64 = v["counts"]
        .as_object()
        .unwrap()
        .values()
        .map(|n| n.as_u64().unwrap())
        .sum();
    assert_eq!(total, 12);
    for p in points {
        assert!(is_terminal(p["status"].as_str().unwrap()), "{p}");
        assert!(p["mass_kg"].as_f64().is_some(), "{p}");
        assert!(p["design"]["cone_half_angle_deg"].as_f64().is_some(), "{p}");
    }

    // Child jobs are ordinary jobs that know their study.
    let (_, jobs) = get_json(&c, &s.url(&format!("/v1/jobs?study_id={id}&limit=100"))).await;
    assert_eq!(jobs["total"], 12, "{jobs}");
    let mut intervals = Vec::new();
    let mut solve_sum = 0.0;
    for j in jobs["jobs"].as_array().unwrap() {
        assert_eq!(j["study_id"], id.as_str());
        let k = j["study_index"].as_u64().unwrap() as usize;
        assert_eq!(points[k]["job_id"], j["id"]);
        let (Some(a), Some(b)) = (j["started_at"].as_str(), j["finished_at"].as_str()) else {
            panic!("a point's job without start or end: {j}\n{}", s.log_text());
        };
        let (a, b) = (rfc3339_s(a), rfc3339_s(b));
        solve_sum += b - a;
        intervals.push((a, b));
    }
    // Both workers: some two points overlap in time, and the wall time is
    // well below the sum of the points' solve times.
    let overlap = intervals
        .iter()
        .enumerate()
        .any(|(i, x)| intervals[i + 1..].iter().any(|y| x.0 < y.1 && y.0 < x.1));
    assert!(overlap, "no two points ran at once: {intervals:?}");
    println!(
        "2-D grid: wall {wall:.1} s, sum of solve times {solve_sum:.1} s, ratio {:.2}",
        wall / solve_sum
    );
    assert!(
        wall <= 0.6 * solve_sum + 1.0,
        "wall {wall:.1} s vs solves {solve_sum:.1} s"
    );

    // Results: JSON and CSV, one row per point, one column per path.
    let (_, res) = get_json(&c, &s.url(&format!("/v1/studies/{id}/results"))).await;
    assert_eq!(res["points"].as_array().unwrap().len(), 12);
    let csv = c
        .get(s.url(&format!("/v1/studies/{id}/results?format=csv")))
        .send()
        .await
        .unwrap();
    assert!(
        csv.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/csv")
    );
    let csv = csv.text().await.unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "index,constraints.q_max_pa,wind.scale,status,mass_kg,cone_half_angle_deg,parachute_diameter_m,switch_time_s,max_q_pa,iterations,wall_s,job_id,start,retry_job_id,attempt_job_ids"
    );
    assert_eq!(lines.len(), 13);
    assert!(lines[6].starts_with("5,500,0.25,"), "{}", lines[6]);

    // The stream from the start: queued, running, 12 points, finished, done;
    // resumed after the 5th event it gives the rest, nothing twice.
    let evs = study_events(&s, &id, None).await;
    let names: Vec<&str> = evs.iter().map(|e| e.event.as_str()).collect();
    assert_eq!(
        names.iter().filter(|n| **n == "point").count(),
        12,
        "{names:?}"
    );
    assert_eq!(names.last(), Some(&"done"));
    assert_eq!(names[0], "status");
    let ids = ids(&evs);
    assert_strictly_increasing(&ids);
    let rest = study_events(&s, &id, Some(ids[4])).await;
    assert_eq!(common::ids(&rest), ids[5..].to_vec());
    let point: Value =
        serde_json::from_str(&evs.iter().find(|e| e.event == "point").unwrap().data).unwrap();
    assert!(
        point["job_id"].is_string() && point["values"].is_object(),
        "{point}"
    );

    // Listing.
    let (_, list) = get_json(&c, &s.url("/v1/studies?limit=5")).await;
    assert_eq!(list["total"], 1);
    assert_eq!(list["studies"][0]["id"], id.as_str());
    assert_eq!(list["studies"][0]["owner"], "local");
    let (_, none) = get_json(&c, &s.url("/v1/studies?owner=someone-else")).await;
    assert_eq!(none["total"], 0);
}

async fn a_chained_grid_warm_starts_each_point_from_its_predecessor(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "s.db").await, 2);
    let c = client();
    let body = json!({
        "name": "glide Qmax chain",
        "base_case": glide(30),
        "sweep": {"kind": "grid", "warm_start": "chain", "parameters": [
            {"path": "constraints.q_max_pa", "values": [500, 450, 400]}
        ]}
    });
    let id = create(&c, &s, &body).await;
    let v = wait_study(&c, &s, &id).await;
    assert_eq!(v["status"], "finished", "{v}");
    let points = v["points"].as_array().unwrap();
    for k in 1..points.len() {
        let j = job(&c, &s, points[k]["job_id"].as_str().unwrap()).await;
        let prev = points[k - 1]["status"].as_str().unwrap();
        let warm = &j["case"]["warm_start"]["job_id"];
        if points[k]["start"] == "guess" {
            // A retry from the guess was kept (the next test looks closer).
            assert!(warm.is_null(), "point {k}: {j}");
            assert_eq!(points[k]["retry_job_id"], points[k]["job_id"]);
        } else if matches!(prev, "converged" | "stalled") {
            assert_eq!(warm, &points[k - 1]["job_id"], "point {k}: {j}");
        } else {
            assert!(
                warm.is_null(),
                "point {k} after a failure starts from the guess: {j}"
            );
        }
        assert_eq!(
            j["case"]["constraints"]["q_max_pa"].as_f64(),
            points[k]["values"]["constraints.q_max_pa"].as_f64()
        );
        assert_eq!(j["study_index"], k as u64);
        // With `--auth off` (the harness default) the study and its points are `local`'s.
        assert_eq!(j["owner"], "local");
    }
    assert_eq!(v["owner"], "local");
    // Starts were strictly one after the other.
    let mut last_end = 0.0;
    for p in points {
        let j = job(&c, &s, p["job_id"].as_str().unwrap()).await;
        let a = rfc3339_s(j["started_at"].as_str().unwrap());
        assert!(
            a >= last_end,
            "a chained point started before its predecessor ended"
        );
        last_end = rfc3339_s(j["finished_at"].as_str().unwrap());
    }
}

/// A chained point that does not converge from its predecessor's answer is
/// solved once more from the guess, and its row reports the better attempt.
/// Glide, coarse step: `solver.max_iterations` 3 after 200, so the two last
/// points cannot converge in their warm attempt.
async fn a_chained_point_short_of_converged_is_retried_from_the_guess(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "s.db").await, 2);
    let c = client();
    let body = json!({
        "name": "chain with retries",
        "base_case": glide(200),
        "sweep": {"kind": "grid", "warm_start": "chain", "parameters": [
            {"path": "solver.max_iterations", "values": [200, 3]},
            {"path": "constraints.q_max_pa", "values": [100000, 450]}
        ]}
    });
    let id = create(&c, &s, &body).await;
    let v = wait_study(&c, &s, &id).await;
    assert_eq!(v["status"], "finished", "{v}");
    let points = v["points"].as_array().unwrap();
    let (_, jobs) = get_json(&c, &s.url(&format!("/v1/jobs?study_id={id}&limit=100"))).await;
    let jobs = jobs["jobs"].as_array().unwrap();
    let rank = |st: &str| match st {
        "converged" => 2,
        "stalled" => 1,
        _ => 0,
    };
    let mut retried = 0;
    let mut own_jobs = Vec::new();
    let mut attempts_csv = Vec::new();
    for (k, p) in points.iter().enumerate() {
        let of_point: Vec<&Value> = jobs
            .iter()
            .filter(|j| j["study_index"] == k as u64)
            .collect();
        let first = of_point
            .iter()
            .find(|j| Some(j["id"].as_str()) != Some(p["retry_job_id"].as_str()))
            .expect("the point's own job");
        let first = job(&c, &s, first["id"].as_str().unwrap()).await;
        own_jobs.push(first.clone());
        let warm_started = first["case"]["warm_start"]["job_id"].is_string();
        if !warm_started || first["status"] == "converged" {
            assert_eq!(of_point.len(), 1, "point {k} needs no retry: {p}");
            assert!(p["retry_job_id"].is_null() && p["start"].is_null(), "{p}");
            continue;
        }
        retried += 1;
        assert_eq!(of_point.len(), 2, "point {k}: one warm attempt, one retry");
        let retry = job(&c, &s, p["retry_job_id"].as_str().expect("a retry")).await;
        assert!(retry["case"]["warm_start"].is_null(), "{retry}");
        assert_eq!(retry["study_index"], k as u64);
        let (kept, other) = match p["start"].as_str() {
            Some("guess") => (&retry, &first),
            Some("warm") => (&first, &retry),
            s => panic!("a retried point says which attempt it reports: {s:?}"),
        };
        assert_eq!(p["job_id"], kept["id"], "{p}");
        assert_eq!(p["status"], kept["status"], "{p}");
        // The point's cost is honest: both attempts, linked, their wall
        // times summed (not the kept attempt's alone).
        assert_eq!(
            p["attempt_job_ids"],
            json!([first["id"], retry["id"]]),
            "{p}"
        );
        let (w1, w2) = (job_wall_s(&first), job_wall_s(&retry));
        let wall = p["wall_s"].as_f64().expect("wall_s");
        assert!(
            (wall - (w1 + w2)).abs() < 0.01 && wall > job_wall_s(kept) + 1e-3,
            "point {k}: wall_s {wall} against attempts {w1} + {w2}"
        );
        attempts_csv.push(format!(
            "{};{}",
            first["id"].as_str().unwrap(),
            retry["id"].as_str().unwrap()
        ));
        let (ks, os) = (
            kept["status"].as_str().unwrap(),
            other["status"].as_str().unwrap(),
        );
        assert!(rank(ks) >= rank(os), "kept {ks} over {os}");
        if rank(ks) == rank(os) && rank(ks) > 0 {
            let mass = |j: &Value| j["mass_kg"].as_f64().unwrap();
            assert!(mass(kept) <= mass(other) + 1e-9, "the lighter is kept");
        }
    }
    // Points 2 and 3 start warm with 3 iterations: they cannot converge.
    assert_eq!(retried, 2, "{v}");
    // The CSV links the attempts too.
    let csv = c
        .get(s.url(&format!("/v1/studies/{id}/results?format=csv")))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    for a in &attempts_csv {
        assert!(
            csv.lines().any(|l| l.ends_with(&format!(",{a}"))),
            "{a} not in\n{csv}"
        );
    }
    // The chain went on from the retried point 2's kept job.
    assert_eq!(
        own_jobs[3]["case"]["warm_start"]["job_id"],
        points[2]["job_id"]
    );
}

/// A finished job's wall time, from its start to its end.
fn job_wall_s(j: &Value) -> f64 {
    rfc3339_s(j["finished_at"].as_str().expect("finished"))
        - rfc3339_s(j["started_at"].as_str().expect("started"))
}

async fn a_threshold_study_finds_the_largest_tail_wind_by_continuation(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "s.db").await, 2);
    let c = client();
    let body = json!({
        "name": "glide most extreme tail wind",
        "base_case": tail_glide(),
        "sweep": {"kind": "threshold", "path": "wind.scale",
                  "start": 0.0, "step": 0.05, "min_step": 0.025, "max": 0.5}
    });
    let id = create(&c, &s, &body).await;
    let v = wait_study(&c, &s, &id).await;
    assert_eq!(v["status"], "finished", "{v}");
    let t = &v["threshold"];
    let largest = t["largest_succeeded"].as_f64().expect("a largest success");
    let failed = t["first_failed"]["value"]
        .as_f64()
        .expect("a first failure");
    assert!((0.05..0.15).contains(&largest), "{t}");
    assert!(failed > largest && failed <= largest + 0.05 + 1e-9, "{t}");
    let points = v["points"].as_array().unwrap();
    // The point that reached it is the job named.
    let best = points
        .iter()
        .find(|p| p["job_id"] == t["largest_succeeded_job_id"])
        .expect("largest_succeeded_job_id names a point");
    assert_eq!(best["values"]["wind.scale"].as_f64(), Some(largest));
    assert!(matches!(
        best["status"].as_str(),
        Some("converged" | "stalled")
    ));
    // The first point starts from the guess at `start`; later ones warm, the last from the guess.
    assert_eq!(points[0]["values"]["wind.scale"].as_f64(), Some(0.0));
    assert_eq!(points[0]["start"], "guess");
    assert_eq!(points[1]["start"], "warm");
    assert_eq!(points.last().unwrap()["start"], "guess");
    let j1 = job(&c, &s, points[1]["job_id"].as_str().unwrap()).await;
    assert_eq!(j1["case"]["warm_start"]["job_id"], points[0]["job_id"]);
    let evs = study_events(&s, &id, None).await;
    let done: Value = serde_json::from_str(&evs.last().unwrap().data).unwrap();
    assert_eq!(
        done["threshold"]["largest_succeeded"].as_f64(),
        Some(largest)
    );
}

async fn cancel_stops_queued_and_running_points_and_keeps_finished_ones(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "s.db").await, 1);
    let c = client();
    let mut base = very_long_case("cancel me");
    base["solver"]["step_s"] = json!(0.01);
    let mut first = glide(3);
    first["name"] = json!("quick");
    let body = json!({
        "name": "to cancel",
        "base_case": base,
        "sweep": {"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": [1000, 900, 800]}
        ]}
    });
    let id = create(&c, &s, &body).await;
    let v = study(&c, &s, &id).await;
    let running = v["points"][0]["job_id"].as_str().unwrap().to_string();
    poll(T, "first point to run", || async {
        (job(&c, &s, &running).await["status"] == "running").then_some(())
    })
    .await;
    assert_eq!(study(&c, &s, &id).await["status"], "running");
    let r = c
        .post(s.url(&format!("/v1/studies/{id}/cancel")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
    let v = wait_study(&c, &s, &id).await;
    assert_eq!(v["status"], "cancelled");
    assert!(v["finished_at"].is_string());
    let statuses = poll(T, "points to end", || async {
        let v = study(&c, &s, &id).await;
        let st: Vec<String> = v["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["status"].as_str().unwrap().to_string())
            .collect();
        st.iter().all(|s| is_terminal(s)).then_some(st)
    })
    .await;
    assert_eq!(statuses, ["cancelled", "cancelled", "cancelled"]);
    let r = c
        .post(s.url(&format!("/v1/studies/{id}/cancel")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 409);
    // A job submitted afterwards still runs: the workers are free.
    let j = submit(&c, &s, &first).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let j = wait_finished(&c, &s, &j, T).await;
    assert_ne!(j["status"], "cancelled");
}

both_backends!(
    bad_studies_are_refused_naming_the_field_and_nothing_is_queued,
    a_2d_grid_runs_its_points_on_both_workers_and_reports_every_one,
    a_chained_grid_warm_starts_each_point_from_its_predecessor,
    a_chained_point_short_of_converged_is_retried_from_the_guess,
    a_threshold_study_finds_the_largest_tail_wind_by_continuation,
    cancel_stops_queued_and_running_points_and_keeps_finished_ones,
);
