//! Studies over an `entry_3dof` base case (docs/studies.md "3-DOF
//! studies") on the real server (SQLite file or PostgreSQL, real HTTP), and
//! in-process by the real `edlopt study`: refusals naming the field with
//! nothing stored, a grid whose rows report each point's objective, a chain
//! whose points start from their predecessor's control grid, a chained
//! point short of converged retried from the case's own guess, and the
//! shipped Mars lifting-capsule downrange study
//! (`examples/study_mars_capsule_downrange.json`: the highest parachute
//! deploy against target latitude) through the service, its deploy
//! altitudes rising then falling, each point equal to the in-process run's.

use crate::common;

use std::process::Command;
use std::time::Duration;

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(300);

/// Betts' unconstrained Shuttle: about two seconds a solve in the test profile.
fn shuttle() -> Value {
    let path = format!(
        "{}/examples/shuttle_max_crossrange.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn grid(base: Value, parameters: Value, warm_start: &str) -> Value {
    json!({"name": "shuttle study", "base_case": base,
           "sweep": {"kind": "grid", "warm_start": warm_start, "parameters": parameters}})
}

async fn create(c: &reqwest::Client, s: &Server, body: &Value) -> String {
    let (st, v) = status_of(c.post(s.url("/v1/studies")).json(body)).await;
    assert_eq!(st, 201, "{v}");
    v["id"].as_str().unwrap().to_string()
}

async fn get_ok(c: &reqwest::Client, s: &Server, path: &str) -> Value {
    let (st, v) = get_json(c, &s.url(path)).await;
    assert_eq!(st, 200, "{path}: {v}");
    v
}

async fn wait_study(c: &reqwest::Client, s: &Server, id: &str) -> Value {
    poll(T, "study to finish", || async {
        let v = get_ok(c, s, &format!("/v1/studies/{id}")).await;
        matches!(v["status"].as_str(), Some("finished" | "cancelled")).then_some(v)
    })
    .await
}

async fn entry_3dof_studies_are_refused_naming_the_field(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "s.db").await, 1);
    let c = client();
    let refused = |body: Value, field: &'static str| {
        let c = c.clone();
        let url = s.url("/v1/studies");
        async move {
            let (st, v) = status_of(c.post(url).json(&body)).await;
            assert_eq!(st, 422, "{field}: {v}");
            assert_eq!(v["field"], field, "{v}");
            v
        }
    };
    // A path that does not exist in a 3-DOF case (a planar one's).
    let v = refused(
        grid(
            shuttle(),
            json!([{"path": "constraints.q_max_pa", "values": [1e4]},
                   {"path": "wind.scale", "values": [0.5]}]),
            "none",
        ),
        "sweep.parameters[1].path",
    )
    .await;
    assert!(v["rule"].as_str().unwrap().contains("unknown"), "{v}");
    refused(
        grid(
            shuttle(),
            json!([{"path": "aerodynamics.cone_half_angle_deg", "values": [20]}]),
            "none",
        ),
        "sweep.parameters[0].path",
    )
    .await;
    // Where a point starts is the chain's, not a swept number.
    refused(
        grid(
            shuttle(),
            json!([{"path": "controls.alpha.guess_deg", "values": [10]}]),
            "chain",
        ),
        "sweep.parameters[0].path",
    )
    .await;
    // A value that makes an invalid case names the value and the case's rule.
    let v = refused(
        grid(
            shuttle(),
            json!([{"path": "aerodynamics.mass_kg", "values": [9e4, -1]}]),
            "none",
        ),
        "sweep.parameters[0].values[1]",
    )
    .await;
    assert!(
        v["rule"].as_str().unwrap().contains("aerodynamics.mass_kg"),
        "{v}"
    );
    // The base case is validated with the 3-DOF rules.
    let mut bad = shuttle();
    bad["controls"]["node_interval_s"] = json!(-1);
    refused(
        grid(
            bad,
            json!([{"path": "aerodynamics.mass_kg", "values": [9e4]}]),
            "none",
        ),
        "base_case.controls.node_interval_s",
    )
    .await;
    // Threshold studies take planar cases.
    let v = refused(
        json!({"base_case": shuttle(), "sweep": {"kind": "threshold",
            "path": "terminal.latitude_deg.value", "start": 20, "step": 5, "max": 40}}),
        "sweep.kind",
    )
    .await;
    assert!(v["rule"].as_str().unwrap().contains("grid"), "{v}");
    assert_eq!(get_ok(&c, &s, "/v1/studies").await["total"], 0);
    assert_eq!(get_ok(&c, &s, "/v1/jobs").await["total"], 0);
}

async fn an_entry_3dof_grid_reports_each_points_objective(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "s.db").await, 2);
    let c = client();
    let body = grid(
        shuttle(),
        json!([{"path": "terminal.flight_path_deg.value", "values": [-5.0, -4.5]}]),
        "none",
    );
    let id = create(&c, &s, &body).await;
    let v = wait_study(&c, &s, &id).await;
    assert_eq!(v["status"], "finished", "{v}");
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 2);
    for p in points {
        assert_eq!(p["status"], "converged", "{p}");
        assert!(p["mass_kg"].is_null() && p["design"].is_null(), "{p}");
        let job_id = p["job_id"].as_str().unwrap();
        let r = get_ok(&c, &s, &format!("/v1/jobs/{job_id}/result")).await;
        assert_eq!(p["objective_value"], r["objective_value"], "{p}");
        assert_eq!(p["iterations"], r["iterations"], "{p}");
        // The point's job is the base case with the swept value.
        let j = job(&c, &s, job_id).await;
        assert_eq!(j["problem"], "entry_3dof");
        let target = p["values"]["terminal.flight_path_deg.value"].as_f64();
        assert_eq!(
            j["case"]["terminal"]["flight_path_deg"]["value"].as_f64(),
            target
        );
        let reached = r["final_state"]["flight_path_deg"].as_f64().unwrap();
        assert!(
            (reached - target.unwrap()).abs() <= 1e-3,
            "{reached} for {target:?}"
        );
    }
    // Betts' -5 deg crossrange is larger than that of a shallower end.
    let crossrange: Vec<f64> = points
        .iter()
        .map(|p| p["objective_value"].as_f64().unwrap())
        .collect();
    assert!(
        (crossrange[0] - 34.1412).abs() / 34.1412 < 1e-4,
        "{crossrange:?}"
    );
    assert_ne!(crossrange[0], crossrange[1]);

    let csv = c
        .get(s.url(&format!("/v1/studies/{id}/results?format=csv")))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "index,terminal.flight_path_deg.value,status,objective_value,max_q_pa,iterations,wall_s,job_id,start,retry_job_id,attempt_job_ids"
    );
    assert!(
        lines[1].starts_with(&format!("0,-5,converged,{},", crossrange[0])),
        "{csv}"
    );
}

/// The bank history of a case's `guess_deg` as `[t_s, deg]` pairs.
fn guess(case: &Value, control: &str) -> Vec<(f64, f64)> {
    case["controls"][control]["guess_deg"]
        .as_array()
        .unwrap_or_else(|| panic!("{control} guess is no history: {case}"))
        .iter()
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect()
}

async fn a_chained_entry_3dof_point_starts_from_its_predecessors_controls(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "s.db").await, 2);
    let c = client();
    let body = grid(
        shuttle(),
        json!([{"path": "terminal.flight_path_deg.value", "values": [-5.0, -4.8]}]),
        "chain",
    );
    let id = create(&c, &s, &body).await;
    let v = wait_study(&c, &s, &id).await;
    let points = v["points"].as_array().unwrap();
    assert_eq!(points[0]["status"], "converged", "{v}");
    let first = points[0]["job_id"].as_str().unwrap();
    let prev = get_ok(&c, &s, &format!("/v1/jobs/{first}/result")).await;
    let grid = &prev["control_grid"];
    let step = grid["node_interval_s"].as_f64().unwrap();
    // The warm attempt is the point's first job (a retry would be its second).
    let warm_id = points[1]["attempt_job_ids"][0].as_str().unwrap();
    let warm = job(&c, &s, warm_id).await;
    for control in ["bank", "alpha"] {
        let history = guess(&warm["case"], control);
        let values = grid[format!("{control}_deg")].as_array().unwrap();
        assert_eq!(history.len(), values.len(), "{control}");
        for (k, (t, deg)) in history.iter().enumerate() {
            assert_eq!(*t, k as f64 * step, "{control} node {k}");
            assert_eq!(Some(*deg), values[k].as_f64(), "{control} node {k}");
        }
    }
    assert!(
        matches!(points[1]["status"].as_str(), Some("converged" | "stalled")),
        "{v}"
    );
    let warm_result = get_ok(&c, &s, &format!("/v1/jobs/{warm_id}/result")).await;
    println!(
        "3-DOF chain: first point {} iterations from its guess, second {} from the first's controls",
        prev["iterations"], warm_result["iterations"]
    );
}

/// Three SQP iterations: no point converges. The second starts from the
/// first's (stalled) controls, does not converge, and is solved again from
/// the case's own guess; its row reports one of the two attempts.
async fn a_chained_entry_3dof_point_short_of_converged_is_retried_from_its_guess(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "s.db").await, 2);
    let c = client();
    let mut base = shuttle();
    base["solver"]["max_iterations"] = json!(3);
    let own_guess = base["controls"]["bank"]["guess_deg"].clone();
    let body = grid(
        base,
        json!([{"path": "terminal.flight_path_deg.value", "values": [-5.0, -4.0]}]),
        "chain",
    );
    let id = create(&c, &s, &body).await;
    let v = wait_study(&c, &s, &id).await;
    let points = v["points"].as_array().unwrap();
    assert_eq!(points[0]["status"], "stalled", "{v}");
    let p = &points[1];
    let attempts = p["attempt_job_ids"].as_array().unwrap();
    assert_eq!(attempts.len(), 2, "{p}");
    assert_eq!(p["retry_job_id"], attempts[1], "{p}");
    assert!(matches!(p["start"].as_str(), Some("warm" | "guess")), "{p}");
    let kept = if p["start"] == "guess" {
        &attempts[1]
    } else {
        &attempts[0]
    };
    assert_eq!(&p["job_id"], kept, "{p}");
    let warm = job(&c, &s, attempts[0].as_str().unwrap()).await;
    let retry = job(&c, &s, attempts[1].as_str().unwrap()).await;
    assert_ne!(warm["case"]["controls"]["bank"]["guess_deg"], own_guess);
    assert_eq!(retry["case"]["controls"]["bank"]["guess_deg"], own_guess);
    assert_eq!(retry["study_index"], 1);
    // The row reports the better objective of two stalled attempts.
    let objective = |id: &Value| {
        let c = c.clone();
        let url = s.url(&format!("/v1/jobs/{}", id.as_str().unwrap()));
        async move {
            get_json(&c, &url).await.1["objective_value"]
                .as_f64()
                .unwrap()
        }
    };
    let (w, r) = (objective(&attempts[0]).await, objective(&attempts[1]).await);
    let statuses = (warm["status"].clone(), retry["status"].clone());
    if statuses.0 == statuses.1 {
        let best = if p["start"] == "guess" { r } else { w };
        assert_eq!(
            best,
            w.max(r),
            "max_final_latitude keeps the larger: {w} {r}"
        );
    }
    assert_eq!(
        p["objective_value"].as_f64(),
        Some(if p["start"] == "guess" { r } else { w })
    );
}

/// The shipped Mars lifting capsule (L/D 0.24, 115 kg/m^2) from 100 km at
/// 5800 m/s, -15 deg: the highest altitude at which it slows to 450 m/s,
/// against the target latitude downrange of the entry point.
const CAPSULE_STUDY: &str = "examples/study_mars_capsule_downrange.json";

/// Its targets (deg) and deploy altitudes (km), measured in release: the
/// highest deploy is at an interior target.
const CAPSULE_DEPLOY_KM: [(f64, f64); 8] = [
    (7.0, 11.149),
    (7.5, 14.282),
    (8.0, 14.993),
    (8.5, 14.589),
    (9.0, 13.725),
    (9.5, 12.491),
    (10.0, 11.183),
    (10.25, 10.556),
];

async fn the_mars_capsule_downrange_study_runs_through_the_service(backend: Backend) {
    let started = std::time::Instant::now();
    let path = format!("{}/{CAPSULE_STUDY}", env!("CARGO_MANIFEST_DIR"));
    let body: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(backend.db(dir.path(), "s.db").await, 2);
    let c = client();
    let id = create(&c, &s, &body).await;
    let v = wait_study(&c, &s, &id).await;
    let served_s = started.elapsed().as_secs_f64();
    assert_eq!(v["status"], "finished", "{v}");
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), CAPSULE_DEPLOY_KM.len(), "{v}");
    let mut deploy_km = Vec::new();
    for (p, (target, km)) in points.iter().zip(CAPSULE_DEPLOY_KM) {
        assert_eq!(p["status"], "converged", "{p}");
        assert_eq!(
            p["values"]["terminal.latitude_deg.value"].as_f64(),
            Some(target),
            "{p}"
        );
        let job_id = p["job_id"].as_str().unwrap();
        let r = get_ok(&c, &s, &format!("/v1/jobs/{job_id}/result")).await;
        assert_eq!(p["objective_value"], r["objective_value"], "{p}");
        let reached = r["final_state"]["latitude_deg"].as_f64().unwrap();
        assert!(
            (reached - target).abs() <= 1e-3,
            "{target} deg: reached {reached}"
        );
        // The controls flown again at half the step meet the terminal targets.
        let reflight = &r["reflight"];
        assert!(reflight["error"].is_null(), "{target} deg: {reflight}");
        assert_eq!(
            reflight["meets_constraints"], true,
            "{target} deg: {reflight}"
        );
        let altitude_km = p["objective_value"].as_f64().unwrap() / 1e3;
        deploy_km.push(altitude_km);
        assert!(
            (altitude_km - km).abs() <= 0.05,
            "{target} deg: deploy at {altitude_km:.3} km, measured {km} km"
        );
    }
    println!(
        "Mars capsule on {backend:?}: {} points in {served_s:.1} s, deploy km {:?}",
        points.len(),
        CAPSULE_DEPLOY_KM
            .iter()
            .zip(&deploy_km)
            .map(|((t, _), km)| format!("{t}: {km:.3}"))
            .collect::<Vec<_>>()
    );
    // Rising, then falling, the highest at an interior target.
    let top = deploy_km
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap()
        .0;
    assert!(0 < top && top < deploy_km.len() - 1, "{deploy_km:?}");
    assert!(
        deploy_km[..=top].windows(2).all(|w| w[0] < w[1])
            && deploy_km[top..].windows(2).all(|w| w[0] > w[1]),
        "{deploy_km:?}"
    );

    // The same study in-process: the same arithmetic, the same numbers.
    let o = Command::new(env!("CARGO_BIN_EXE_edlopt"))
        .args(["study", &path, "--format", "json", "--threads", "2"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let local: Value = serde_json::from_slice(&o.stdout).unwrap();
    let local_points = local["points"].as_array().unwrap();
    assert_eq!(local_points.len(), points.len(), "{local}");
    for (served, local) in points.iter().zip(local_points) {
        assert_eq!(served["values"], local["values"], "{local}");
        assert_eq!(served["status"], local["status"], "{local}");
        let (a, b) = (
            served["objective_value"].as_f64().unwrap(),
            local["objective_value"].as_f64().unwrap(),
        );
        assert!(
            (a - b).abs() <= 1e-9 * a.abs().max(b.abs()),
            "{}: served {a}, in-process {b}",
            served["values"]
        );
    }
    println!(
        "Mars capsule on {backend:?}: served and in-process in {:.1} s",
        started.elapsed().as_secs_f64()
    );
}

both_backends!(
    entry_3dof_studies_are_refused_naming_the_field,
    an_entry_3dof_grid_reports_each_points_objective,
    a_chained_entry_3dof_point_starts_from_its_predecessors_controls,
    a_chained_entry_3dof_point_short_of_converged_is_retried_from_its_guess,
    the_mars_capsule_downrange_study_runs_through_the_service,
);

#[test]
fn an_entry_3dof_study_runs_in_process() {
    let dir = tempfile::tempdir().unwrap();
    let study = dir.path().join("study.json");
    let body = grid(
        shuttle(),
        json!([{"path": "terminal.flight_path_deg.value", "values": [-5.0, -4.8]}]),
        "chain",
    );
    std::fs::write(&study, body.to_string()).unwrap();
    let results = dir.path().join("points");
    let o = Command::new(env!("CARGO_BIN_EXE_edlopt"))
        .args(["study"])
        .arg(&study)
        .args(["--format", "csv", "--results-dir"])
        .arg(&results)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 3, "{csv}");
    assert!(
        lines[0].starts_with("index,terminal.flight_path_deg.value,status,objective_value,"),
        "{csv}"
    );
    assert!(lines[1].starts_with("0,-5,converged,"), "{csv}");
    let objective: f64 = lines[1].split(',').nth(3).unwrap().parse().unwrap();
    assert!((objective - 34.1412).abs() / 34.1412 < 1e-4, "{csv}");
    // Each point's whole 3-DOF result.
    let point: Value =
        serde_json::from_str(&std::fs::read_to_string(results.join("point-1.json")).unwrap())
            .unwrap();
    assert_eq!(point["problem"], "entry_3dof");
    assert!(point["control_grid"]["bank_deg"].as_array().unwrap().len() > 10);
}
