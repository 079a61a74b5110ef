//! `edlopt study`: the real binary runs a study in-process and
//! prints or writes the results table.

use std::process::Command;

use serde_json::{Value, json};

const BIN: &str = env!("CARGO_BIN_EXE_edlopt");

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn glide_study(dir: &std::path::Path, sweep: Value) -> std::path::PathBuf {
    let mut base: Value = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_baseline.json"
    )))
    .unwrap();
    base["solver"] = json!({"max_iterations": 30, "step_s": 0.1});
    let p = dir.join("study.json");
    let body = json!({"name": "cli", "base_case": base, "sweep": sweep});
    std::fs::write(&p, body.to_string()).unwrap();
    p
}

#[test]
fn a_grid_study_runs_in_process_and_writes_csv_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let study = glide_study(
        dir.path(),
        json!({"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": [500, 450]},
            {"path": "wind.scale", "values": [0, 0.5]}
        ]}),
    );
    let out = dir.path().join("out.csv");
    let o = Command::new(BIN)
        .args(["study"])
        .arg(&study)
        .args(["--format", "csv", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let printed = String::from_utf8(o.stdout).unwrap();
    let written = std::fs::read_to_string(&out).unwrap();
    assert_eq!(printed, written);
    let lines: Vec<&str> = written.lines().collect();
    assert_eq!(lines.len(), 5, "{written}");
    assert!(lines[0].starts_with("index,constraints.q_max_pa,wind.scale,status,mass_kg,"));
    assert!(lines[3].starts_with("2,450,0,"), "{}", lines[3]);

    let results = dir.path().join("points");
    let o = Command::new(BIN)
        .args(["study"])
        .arg(&study)
        .args(["--format", "json", "--threads", "2", "--results-dir"])
        .arg(&results)
        .output()
        .unwrap();
    assert!(o.status.success());
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "finished");
    assert_eq!(v["points"].as_array().unwrap().len(), 4);
    // Each point's whole result, the row's numbers and the trajectory with them.
    for p in v["points"].as_array().unwrap() {
        let path = results.join(format!("point-{}.json", p["index"]));
        let r: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(r["status"], p["status"]);
        assert_eq!(r["mass_kg"]["total"], p["mass_kg"]);
        assert!(!r["trajectory"]["t_s"].as_array().unwrap().is_empty());
    }
    let o = Command::new(BIN)
        .args(["study"])
        .arg(&study)
        .output()
        .unwrap();
    let table = String::from_utf8(o.stdout).unwrap();
    assert!(
        table.contains("constraints.q_max_pa") && table.lines().count() == 5,
        "{table}"
    );
}

#[test]
fn an_invalid_study_names_its_field() {
    let dir = tempfile::tempdir().unwrap();
    let study = glide_study(
        dir.path(),
        json!({"kind": "grid", "parameters": [{"path": "wind.nope", "values": [1]}]}),
    );
    let o = Command::new(BIN)
        .args(["study"])
        .arg(&study)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("sweep.parameters[0].path"), "{err}");
}

#[test]
fn the_shipped_study_files_are_valid() {
    for f in [
        "study_table_6_3.json",
        "study_tail_least.json",
        "study_tail_median.json",
        "study_tail_most.json",
        "study_glide_qmax_wind.json",
        "study_glide_tail_least.json",
        "study_glide_tail_median.json",
        "study_glide_tail_most.json",
    ] {
        let text = std::fs::read_to_string(root().join("examples").join(f)).unwrap();
        edlopt::study::StudySpec::from_json(&text).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
}

/// The thesis' Table 6-3 as one chained study from the coupled baseline
/// (`examples/study_table_6_3.json`: the unbounded optimum first, then
/// Qmax 1000 / 800 / 600 / 400 Pa): each `converged` within 0.5 kg of the
/// thesis' mass.
/// Minutes of solving: `cargo test --test integration study_cli:: -- --ignored`.
#[test]
#[ignore = "minutes of coupled solves"]
fn table_6_3_as_one_chained_study() {
    let o = Command::new(BIN)
        .args(["study"])
        .arg(root().join("examples/study_table_6_3.json"))
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 5);
    for (p, (q, thesis)) in
        pts[1..]
            .iter()
            .zip([(1000, 3088.2), (800, 3088.8), (600, 3089.7), (400, 3091.9)])
    {
        assert_eq!(p["values"]["constraints.q_max_pa"], q);
        let m = p["mass_kg"].as_f64().unwrap();
        println!("Qmax {q}: {} {m:.2} kg (thesis {thesis})", p["status"]);
        // The 400 Pa point stalls from the 600 Pa answer; its retry from the
        // guess converges and is kept (docs/studies.md).
        assert_eq!(p["status"], "converged", "{p}");
        assert!(
            (m - thesis).abs() <= 0.5,
            "Qmax {q}: {m:.2} kg vs thesis {thesis}"
        );
    }
}
