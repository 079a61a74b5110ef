//! `entry_3dof` cases as service jobs, end to end on the real server (SQLite
//! file or PostgreSQL database, real HTTP and SSE): a submitted Shuttle
//! case solves to Betts' optimum with every iteration stored and streamed;
//! bad cases are refused naming the field with nothing stored; a running
//! job cancels, and one past its time limit stops as a planar one does; a
//! finished job exports and imports, its case re-validated by the importer.

use crate::common;

use std::time::{Duration, Instant};

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(180);

/// Betts' maximum crossrange (deg), the shipped example's optimum.
const BETTS_CROSSRANGE_DEG: f64 = 34.1412;

fn example(name: &str) -> Value {
    let path = format!("{}/examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

async fn get_ok(c: &reqwest::Client, s: &Server, path: &str) -> Value {
    let (st, v) = get_json(c, &s.url(path)).await;
    assert_eq!(st, 200, "{path}: {v}");
    v
}

async fn total_jobs(c: &reqwest::Client, s: &Server) -> u64 {
    get_ok(c, s, "/v1/jobs").await["total"].as_u64().unwrap()
}

/// Submit the unconstrained Shuttle and wait for its end through its SSE
/// stream; returns the job id and the stream's events.
async fn solved_shuttle(
    c: &reqwest::Client,
    s: &Server,
) -> (String, Vec<eventsource_stream::Event>) {
    let created = submit(c, s, &example("shuttle_max_crossrange")).await;
    let id = created["id"].as_str().unwrap().to_string();
    let mut stream = events(s, &id, None).await;
    let evs = collect_until_done(&mut stream, T).await;
    (id, evs)
}

async fn an_entry_3dof_case_solves_as_a_job(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "e3.db").await, 1);
    let c = client();
    let t0 = Instant::now();
    let (id, evs) = solved_shuttle(&c, &s).await;
    let elapsed = t0.elapsed();

    let j = job(&c, &s, &id).await;
    assert_eq!(j["status"], "converged", "{j}");
    assert_eq!(j["problem"], "entry_3dof");
    assert_eq!(j["case"]["problem"], "entry_3dof");
    assert_eq!(
        j["case"]["stop"], "speed_mps",
        "the case is served as submitted"
    );

    let r = get_ok(&c, &s, &format!("/v1/jobs/{id}/result")).await;
    assert_eq!(r["status"], "converged");
    let lat = r["final_state"]["latitude_deg"].as_f64().unwrap();
    assert!(
        ((lat - BETTS_CROSSRANGE_DEG) / BETTS_CROSSRANGE_DEG).abs() < 1e-4,
        "final latitude {lat} deg"
    );
    assert_eq!(
        r["reflight"]["meets_constraints"], true,
        "{}",
        r["reflight"]
    );
    let n = r["iterations"].as_u64().unwrap();
    assert!(n > 10, "{n} iterations");

    // One row per SQP iteration, numbered from 0, in the documented mapping.
    let it = get_ok(&c, &s, &format!("/v1/jobs/{id}/iterations?limit=10000")).await;
    let rows = it["iterations"].as_array().unwrap();
    assert_eq!(rows.len() as u64, n, "one stored row per iteration");
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row["iteration"], k as u64);
        assert_eq!(row["phase"], "cost");
        assert_eq!(row["stage"], "main");
        assert!(
            row["cost"].is_number() && row["psi_norm"].is_number(),
            "{row}"
        );
        assert!(
            row["step_scale"]
                .as_f64()
                .is_some_and(|s| s > 0.0 && s <= 1.0),
            "{row}"
        );
        // The planar fields that do not apply are null, not zeros.
        for planar in ["mass_kg", "penalty", "gamma", "max_q_pa", "design"] {
            assert!(row[planar].is_null(), "{planar}: {row}");
        }
        let e = &row["entry"];
        assert_eq!(e["round"], 0, "the unbounded Shuttle has one round: {row}");
        assert!(e["objective_value"].is_number(), "{row}");
        assert_eq!(e["max_violation_in_tolerances"], row["psi_norm"], "{row}");
        assert!(
            e["step_norm_rad"].as_f64().is_some_and(|s| s >= 0.0),
            "{row}"
        );
        assert!(e["bound_excess"].is_null(), "no path bound: {row}");
    }
    // Converged: the last row's terminal miss is inside the tolerances, and
    // its objective is the result's.
    let last = rows.last().unwrap();
    let last_miss = last["entry"]["max_violation_in_tolerances"]
        .as_f64()
        .unwrap();
    assert!(last_miss <= 1.0, "last miss {last_miss}");
    let last_objective = last["entry"]["objective_value"].as_f64().unwrap();
    let objective = r["objective_value"].as_f64().unwrap();
    assert!(
        (last_objective - objective).abs() <= 1e-9 * objective.abs(),
        "last iteration's objective {last_objective}, the result's {objective}"
    );
    let first_objective = rows[0]["entry"]["objective_value"].as_f64().unwrap();
    assert!(
        first_objective < objective,
        "the crossrange grew: {first_objective} -> {objective}"
    );

    // The CSV has the 3-DOF columns only, a row per iteration.
    let csv = c
        .get(s.url(&format!("/v1/jobs/{id}/iterations?format=csv&limit=10000")))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some(
            "iteration,round,objective_value,max_violation_in_tolerances,step_norm_rad,step_scale,bound_excess,cost,phase,stage,stage_iteration"
        )
    );
    assert_eq!(lines.count() as u64, n, "{csv}");
    // The trajectory CSV has the 3-DOF columns, ending at the result's final state.
    let traj = c
        .get(s.url(&format!("/v1/jobs/{id}/trajectory")))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    let header: Vec<&str> = traj.lines().next().unwrap().split(',').collect();
    assert_eq!(
        &header[..4],
        ["t_s", "altitude_m", "longitude_deg", "latitude_deg"]
    );
    let last_row: Vec<&str> = traj.lines().last().unwrap().split(',').collect();
    let csv_lat: f64 = last_row[3].parse().unwrap();
    assert_eq!(csv_lat, lat, "the CSV ends at the final state");

    // The stream: progress while running, then the end.
    let kinds: Vec<&str> = evs.iter().map(|e| e.event.as_str()).collect();
    let first_progress = kinds.iter().position(|k| *k == "progress");
    assert!(first_progress.is_some(), "no progress event: {kinds:?}");
    assert_eq!(kinds.last(), Some(&"done"), "{kinds:?}");
    assert_eq!(statuses(&evs).last().map(String::as_str), Some("converged"));
    let progress: Value = serde_json::from_str(&evs[first_progress.unwrap()].data).unwrap();
    assert!(
        progress["cost"].is_number() && progress["phase"] == "cost",
        "{progress}"
    );
    assert!(
        progress["entry"]["objective_value"].is_number(),
        "{progress}"
    );
    assert!(
        progress["mass_kg"].is_null() && progress["design"].is_null(),
        "{progress}"
    );
    assert_strictly_increasing(&ids(&evs));

    // The listing: status, problem, the objective's value.
    let list = get_ok(&c, &s, "/v1/jobs?problem=entry_3dof").await;
    assert_eq!(list["total"], 1, "{list}");
    let row = &list["jobs"][0];
    assert_eq!(row["status"], "converged");
    assert_eq!(row["problem"], "entry_3dof");
    let listed = row["objective_value"].as_f64().unwrap();
    assert_eq!(listed, r["objective_value"].as_f64().unwrap());
    assert!(row["mass_kg"].is_null(), "{row}");
    assert_eq!(get_ok(&c, &s, "/v1/jobs?problem=glide").await["total"], 0);
    // A planar case cannot start from a 3-DOF job.
    let mut planar = case("warm from 3-DOF", 3);
    planar["warm_start"] = json!({"job_id": id});
    let (st, v) = status_of(c.post(s.url("/v1/jobs")).json(&planar)).await;
    assert_eq!(st, 422, "{v}");
    assert_eq!(v["field"], "warm_start.job_id", "{v}");
    assert!(v["rule"].as_str().unwrap().contains("entry_3dof"), "{v}");
    println!(
        "entry_3dof job: {n} iterations, {} SSE events, {:.2} s submit-to-done",
        evs.len(),
        elapsed.as_secs_f64()
    );
}

/// The answer to a bad case: 422 naming `field`.
async fn refused(c: &reqwest::Client, s: &Server, case: &Value, field: &str) {
    let (st, v) = status_of(c.post(s.url("/v1/jobs")).json(case)).await;
    assert_eq!(st, 422, "{v}");
    assert_eq!(v["field"], field, "{v}");
}

async fn bad_entry_3dof_cases_are_refused_naming_the_field(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "e3.db").await, 1);
    let c = client();
    let good = example("shuttle_max_crossrange");

    let mut bad = good.clone();
    bad["controls"]["node_interval_s"] = json!(-1);
    refused(&c, &s, &bad, "controls.node_interval_s").await;

    let mut bad = good.clone();
    bad["controls"]["nodes"] = json!(150);
    refused(&c, &s, &bad, "controls.nodes").await;

    // A stopping condition on a field with no terminal target.
    let mut bad = good.clone();
    bad["stop"] = json!("heading_deg");
    refused(&c, &s, &bad, "stop").await;

    let mut bad = good.clone();
    bad["solver"]["time_limit_s"] = json!(0);
    refused(&c, &s, &bad, "solver.time_limit_s").await;

    assert_eq!(total_jobs(&c, &s).await, 0, "nothing stored on refusal");
}

/// The heating-bounded Shuttle: seconds of solve, long enough to stop.
fn long_shuttle(name: &str) -> Value {
    let mut case = example("shuttle_max_crossrange_heating");
    case["name"] = json!(name);
    case
}

async fn a_running_entry_3dof_job_cancels(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "e3.db").await, 1);
    let c = client();
    let id = submit(&c, &s, &long_shuttle("to cancel")).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_iterations(&c, &s, &id, 3, T).await;
    let t0 = Instant::now();
    cancel_through(&c, &s, &id).await;
    let j = wait_finished(&c, &s, &id, T).await;
    let latency = t0.elapsed();
    assert_eq!(j["status"], "cancelled", "{j}");
    let r = get_ok(&c, &s, &format!("/v1/jobs/{id}/result")).await;
    assert_eq!(r["status"], "cancelled");
    let n = r["iterations"].as_u64().unwrap();
    let rows = get_ok(&c, &s, &format!("/v1/jobs/{id}/iterations?limit=10000")).await;
    assert_eq!(rows["iterations"].as_array().unwrap().len() as u64, n);
    assert!(latency < Duration::from_secs(5), "cancel took {latency:?}");
    println!(
        "entry_3dof cancel: stopped after {n} iterations, {:.3} s after the request",
        latency.as_secs_f64()
    );
}

async fn an_entry_3dof_job_stops_at_its_time_limit(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "e3.db").await, 1);
    let c = client();
    let mut case = long_shuttle("time-limited");
    case["solver"]["time_limit_s"] = json!(0.5);
    let id = submit(&c, &s, &case).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let j = wait_finished(&c, &s, &id, T).await;
    let status = j["status"].as_str().unwrap();
    assert!(matches!(status, "stalled" | "infeasible"), "{j}");
    let r = get_ok(&c, &s, &format!("/v1/jobs/{id}/result")).await;
    assert_eq!(r["status"], status);
    assert_eq!(
        r["stop_reason"], "wall-clock limit of 0.5 s reached",
        "{}",
        r["stop_reason"]
    );
}

/// A change made to an exported bundle.
type Forgery = fn(&mut Value);

async fn a_finished_entry_3dof_job_exports_and_imports(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let a = Server::start(backend.db(dir.path(), "a.db").await, 1);
    let b = Server::start(backend.db(dir.path(), "b.db").await, 1);
    let c = client();
    let (id, _) = solved_shuttle(&c, &a).await;
    let bundle = get_ok(&c, &a, &format!("/v1/jobs/{id}/export")).await;
    assert_eq!(bundle["case"]["problem"], "entry_3dof");

    let (st, v) = status_of(c.post(b.url("/v1/jobs/import")).json(&bundle)).await;
    assert_eq!(st, 201, "{v}");
    assert_eq!(v["status"], "converged");
    assert!(v["check"]["reflown"].is_null(), "{v}");
    let new_id = v["id"].as_str().unwrap();
    let stored = get_ok(&c, &b, &format!("/v1/jobs/{new_id}/result")).await;
    assert_eq!(stored, bundle["result"], "the result is stored as exported");
    let j = job(&c, &b, new_id).await;
    assert_eq!(j["problem"], "entry_3dof");
    assert_eq!(j["case"], bundle["case"]);
    assert_eq!(j["objective_value"], bundle["result"]["objective_value"]);
    let rows = get_ok(&c, &b, &format!("/v1/jobs/{new_id}/iterations?limit=10000")).await;
    assert_eq!(
        rows["iterations"].as_array().unwrap().len(),
        bundle["iterations"].as_array().unwrap().len()
    );

    // The importer re-validates the case and holds the result to it.
    let forgeries: [(&str, Forgery); 3] = [
        ("case.controls.node_interval_s", |b| {
            b["case"]["controls"]["node_interval_s"] = json!(-1)
        }),
        ("result.objective", |b| {
            b["result"]["objective"] = json!("min_final_time")
        }),
        ("result.final_state", |b| {
            b["result"]["final_state"] = json!("north")
        }),
    ];
    for (field, forge) in forgeries {
        let mut bad = bundle.clone();
        forge(&mut bad);
        let (st, v) = status_of(c.post(b.url("/v1/jobs/import")).json(&bad)).await;
        assert_eq!(st, 422, "{field}: {v}");
        assert_eq!(v["field"], field, "{v}");
    }
    assert_eq!(total_jobs(&c, &b).await, 1, "nothing stored on refusal");
}

both_backends!(
    an_entry_3dof_case_solves_as_a_job,
    bad_entry_3dof_cases_are_refused_naming_the_field,
    a_running_entry_3dof_job_cancels,
    an_entry_3dof_job_stops_at_its_time_limit,
    a_finished_entry_3dof_job_exports_and_imports,
);
