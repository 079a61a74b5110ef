//! Checked imports end to end: real jobs solved and exported by one real
//! server, imported by another (SQLite file or PostgreSQL database, real
//! HTTP, `--auth on`). A faithful bundle imports; every forged number,
//! malformed field or oversized history is refused with 422 naming the
//! field, and nothing is stored; a large import leaves the server
//! responsive and its memory near the body's size.

use crate::common;

use std::time::{Duration, Instant};

use common::*;
use serde_json::{Value, json};

const T: Duration = Duration::from_secs(120);

fn example(name: &str) -> Value {
    let path = format!("{}/examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn start_auth(db: impl Into<Db>) -> Server {
    Server::start_with(db, 1, &["--auth", "on"])
}

async fn get_as(c: &reqwest::Client, s: &Server, path: &str) -> Value {
    let (st, v) = status_of(c.get(s.url(path))).await;
    assert_eq!(st, 200, "{path}: {v}");
    v
}

/// Solve `case` on `s` and return its export.
async fn exported(c: &reqwest::Client, s: &Server, case: &Value) -> Value {
    let (st, v) = status_of(c.post(s.url("/v1/jobs")).json(case)).await;
    assert_eq!(st, 201, "{v}");
    let id = v["id"].as_str().unwrap().to_string();
    poll(T, "job to finish", || async {
        let j = get_as(c, s, &format!("/v1/jobs/{id}")).await;
        is_terminal(j["status"].as_str().unwrap()).then_some(())
    })
    .await;
    get_as(c, s, &format!("/v1/jobs/{id}/export")).await
}

fn with_iterations(name: &str, max_iterations: u32) -> Value {
    let mut c = example(name);
    c["name"] = json!(format!("{name} x{max_iterations}"));
    c["solver"] = json!({"max_iterations": max_iterations});
    c
}

/// Two servers: `a` solves and exports (ann), `b` imports (bea).
struct Pair {
    a: Server,
    b: Server,
    ca: reqwest::Client,
    cb: reqwest::Client,
    _dir: tempfile::TempDir,
}

async fn pair(backend: &Backend) -> Pair {
    let dir = tempfile::tempdir().unwrap();
    let db_a = backend.db(dir.path(), "a.db").await;
    let db_b = backend.db(dir.path(), "b.db").await;
    let ann = create_token(&db_a, "ann", "editor");
    let bea = create_token(&db_b, "bea", "editor");
    Pair {
        a: start_auth(&db_a),
        b: start_auth(&db_b),
        ca: client_as(&ann),
        cb: client_as(&bea),
        _dir: dir,
    }
}

impl Pair {
    async fn import(&self, bundle: &Value) -> (u16, Value) {
        status_of(self.cb.post(self.b.url("/v1/jobs/import")).json(bundle)).await
    }

    async fn imported_jobs(&self) -> u64 {
        get_as(&self.cb, &self.b, "/v1/jobs").await["total"]
            .as_u64()
            .unwrap()
    }
}

/// An honest export of each problem (short solves: not converged, still
/// importable) imports, and the imported result is the exported one.
async fn faithful_exports_import(backend: Backend) {
    let p = pair(&backend).await;
    let cases = [
        with_iterations("glide_baseline", 6),
        with_iterations("glide_parachute_baseline", 4),
        with_iterations("glide_parachute_powered", 3),
    ];
    for (n, case) in cases.iter().enumerate() {
        let bundle = exported(&p.ca, &p.a, case).await;
        assert!(bundle["result"]["control_grid"]["alpha_rad"].is_array());
        let (st, v) = p.import(&bundle).await;
        assert_eq!(st, 201, "{}: {v}", case["name"]);
        assert_eq!(v["check"]["stated"], v["check"]["reflown"], "{v}");
        assert!(v["check"]["tolerances"]["flown"]["rel"].is_number(), "{v}");
        let id = v["id"].as_str().unwrap();
        let stored = get_as(&p.cb, &p.b, &format!("/v1/jobs/{id}/result")).await;
        assert_eq!(stored, bundle["result"], "the result is stored as exported");
        assert_eq!(p.imported_jobs().await, n as u64 + 1);
    }

    // A bundle of a result stored before results recorded their control
    // grid: a glide one still re-flies to what it states (from its
    // trajectory's columns); a coupled one does not (the partial step at
    // the switch reads a grid node no column holds), and is refused.
    let mut old = exported(&p.ca, &p.a, &cases[0]).await;
    old["result"]
        .as_object_mut()
        .unwrap()
        .remove("control_grid");
    let (st, v) = p.import(&old).await;
    assert_eq!(st, 201, "{v}");
    let mut old = exported(&p.ca, &p.a, &cases[1]).await;
    old["result"]
        .as_object_mut()
        .unwrap()
        .remove("control_grid");
    let (st, v) = p.import(&old).await;
    assert_eq!(st, 422, "{v}");
    assert!(v["field"].as_str().unwrap().starts_with("result."), "{v}");
    assert_eq!(p.imported_jobs().await, 4);
}

/// Apply `forge` to a copy of `bundle`: the import must answer 422 naming
/// `field`, with each of `says` in its message.
async fn refused(
    p: &Pair,
    bundle: &Value,
    field: &str,
    says: &[&str],
    forge: impl FnOnce(&mut Value),
) {
    let mut lie = bundle.clone();
    forge(&mut lie);
    let (st, v) = p.import(&lie).await;
    assert_eq!((st, v["field"].as_str()), (422, Some(field)), "{v}");
    let message = v["message"].as_str().unwrap();
    for s in says {
        assert!(message.contains(s), "{field}: {s:?} not in {message:?}");
    }
}

fn column<'a>(bundle: &'a mut Value, name: &str) -> &'a mut Vec<Value> {
    bundle["result"]["trajectory"][name].as_array_mut().unwrap()
}

async fn forged_bundles_are_refused_naming_the_field(backend: Backend) {
    let p = pair(&backend).await;
    let honest = exported(&p.ca, &p.a, &with_iterations("glide_baseline", 60)).await;
    let r = &honest["result"];
    assert_eq!(r["status"], "converged", "{}", r["stop_reason"]);
    let mass = r["mass_kg"]["total"].as_f64().unwrap();
    let max_q = r["max_q_pa"].as_f64().unwrap();
    assert!(
        (3000.0..3200.0).contains(&mass) && max_q > 500.0,
        "{mass} {max_q}"
    );
    let mass_text = mass.to_string();

    // Stated numbers that the design and controls do not give.
    refused(
        &p,
        &honest,
        "result.mass_kg.total",
        &["stated 1500", &mass_text],
        |b| b["result"]["mass_kg"]["total"] = json!(1500.0),
    )
    .await;
    refused(
        &p,
        &honest,
        "result.mass_kg.aeroshell",
        &["stated 1"],
        |b| b["result"]["mass_kg"]["aeroshell"] = json!(1.0),
    )
    .await;
    refused(
        &p,
        &honest,
        "result.max_q_pa",
        &["stated 100", &max_q.to_string()],
        |b| b["result"]["max_q_pa"] = json!(100.0),
    )
    .await;
    refused(
        &p,
        &honest,
        "result.max_heat_rate_w_m2",
        &["stated 1"],
        |b| b["result"]["max_heat_rate_w_m2"] = json!(1.0),
    )
    .await;
    refused(&p, &honest, "result.cost", &["re-derived"], |b| {
        b["result"]["cost"] = json!(1500.0)
    })
    .await;
    refused(
        &p,
        &honest,
        "result.constraint_violation.x_m",
        &["re-derived"],
        |b| b["result"]["constraint_violation"]["x_m"] = json!(0.0),
    )
    .await;
    refused(&p, &honest, "result.trajectory.y_m", &["re-flown"], |b| {
        for y in column(b, "y_m") {
            *y = json!(y.as_f64().unwrap() * 2.0);
        }
    })
    .await;
    refused(
        &p,
        &honest,
        "result.trajectory.x_m",
        &["[0]", "stated 0", "re-flown 100000"],
        |b| {
            for x in column(b, "x_m") {
                *x = json!(0.0);
            }
        },
    )
    .await;
    // One node fewer in every column: lengths are compared first.
    refused(
        &p,
        &honest,
        "result.trajectory.t_s",
        &["the re-flight has"],
        |b| {
            let t = b["result"]["trajectory"].as_object_mut().unwrap();
            for (_, col) in t.iter_mut() {
                col.as_array_mut().unwrap().pop();
            }
        },
    )
    .await;
    // A bound the result itself breaks, on a result stated converged.
    refused(
        &p,
        &honest,
        "case.constraints.q_max_pa",
        &["stated converged", "100"],
        |b| b["case"]["constraints"] = json!({"q_max_pa": 100.0}),
    )
    .await;
    // A result that stopped without meeting its bound, stated converged.
    let bounded = with_iterations("glide_baseline", 3);
    let mut bounded_case = bounded.clone();
    bounded_case["constraints"] = json!({"q_max_pa": 300.0});
    let unmet = exported(&p.ca, &p.a, &bounded_case).await;
    assert_ne!(unmet["result"]["status"], "converged");
    let unmet_q = unmet["result"]["max_q_pa"].as_f64().unwrap();
    assert!(unmet_q > 310.0, "{unmet_q}");
    refused(
        &p,
        &unmet,
        "case.constraints.q_max_pa",
        &["stated converged", "300"],
        |b| b["result"]["status"] = json!("converged"),
    )
    .await;
    // Stated converged or stalled (both stop feasible) far from entry.
    refused(
        &p,
        &unmet,
        "result.status",
        &["misses the entry state"],
        |b| b["result"]["status"] = json!("stalled"),
    )
    .await;

    // Provenance: typed.
    refused(
        &p,
        &honest,
        "created_at",
        &["not a date", "RFC 3339"],
        |b| b["created_at"] = json!("not a date"),
    )
    .await;
    refused(&p, &honest, "created_at", &["future"], |b| {
        b["created_at"] = json!("2999-01-01T00:00:00Z")
    })
    .await;
    refused(&p, &honest, "finished_at", &["RFC 3339"], |b| {
        b["finished_at"] = json!("yesterday")
    })
    .await;
    refused(&p, &honest, "source.server", &["server name"], |b| {
        b["source"]["server"] = json!("evil.example\r\nX-Injected: 1")
    })
    .await;
    refused(&p, &honest, "source.server", &["bytes"], |b| {
        b["source"]["server"] = json!("a".repeat(300))
    })
    .await;
    refused(&p, &honest, "source.job_id", &["UUID"], |b| {
        b["source"]["job_id"] = json!("../../etc/passwd")
    })
    .await;

    // Malformed data the re-flight would stumble on: refused before it.
    refused(&p, &honest, "result.trajectory.t_s", &["[0]"], |b| {
        for t in column(b, "t_s") {
            *t = Value::Null;
        }
    })
    .await;
    refused(
        &p,
        &honest,
        "result.trajectory.t_s",
        &["[5]", "finite"],
        |b| {
            column(b, "t_s")[5] = Value::Null;
        },
    )
    .await;
    refused(
        &p,
        &honest,
        "result.trajectory.t_s",
        &["[2]", "backward"],
        |b| {
            column(b, "t_s").swap(1, 2);
        },
    )
    .await;
    refused(&p, &honest, "result.trajectory.q_pa", &["t_s has"], |b| {
        column(b, "q_pa").pop();
    })
    .await;
    refused(&p, &honest, "result.trajectory", &["empty"], |b| {
        let t = b["result"]["trajectory"].as_object_mut().unwrap();
        for (_, col) in t.iter_mut() {
            *col = json!([]);
        }
    })
    .await;
    refused(
        &p,
        &honest,
        "result.trajectory.alpha_deg",
        &["finite"],
        |b| {
            column(b, "alpha_deg")[3] = Value::Null;
        },
    )
    .await;
    refused(
        &p,
        &honest,
        "result.trajectory.phase",
        &["not a phase"],
        |b| {
            column(b, "phase")[0] = json!("parachute");
        },
    )
    .await;
    refused(
        &p,
        &honest,
        "result.design.cone_half_angle_deg",
        &["(0, 90)"],
        |b| b["result"]["design"]["cone_half_angle_deg"] = json!(95.0),
    )
    .await;
    refused(
        &p,
        &honest,
        "result.design.parachute_diameter_m",
        &["absent"],
        |b| b["result"]["design"]["parachute_diameter_m"] = json!(12.0),
    )
    .await;
    refused(
        &p,
        &honest,
        "result.control_grid.alpha_rad",
        &["[0]"],
        |b| b["result"]["control_grid"]["alpha_rad"][0] = json!(2.0),
    )
    .await;
    refused(
        &p,
        &honest,
        "result.control_grid.step_s",
        &["the case flies"],
        |b| b["result"]["control_grid"]["step_s"] = json!(0.05),
    )
    .await;
    // Another design flies another trajectory (on a result that claims
    // nothing, the first value off is the first it changes).
    refused(&p, &unmet, "result.mass_kg.total", &["re-derived"], |b| {
        let d = b["result"]["design"]["cone_half_angle_deg"]
            .as_f64()
            .unwrap();
        b["result"]["design"]["cone_half_angle_deg"] = json!(d + 1e-3);
    })
    .await;
    let last = honest["iterations"].as_array().unwrap().len() - 1;
    refused(
        &p,
        &honest,
        &format!("iterations[{last}].iteration"),
        &["max_iterations"],
        |b| {
            b["iterations"][last]["iteration"] = json!(61);
        },
    )
    .await;
    refused(
        &p,
        &honest,
        "iterations[1].iteration",
        &["strictly increasing"],
        |b| {
            b["iterations"][1]["iteration"] = json!(0);
        },
    )
    .await;
    assert_eq!(p.imported_jobs().await, 0, "nothing refused was stored");
    let (st, v) = p.import(&honest).await;
    assert_eq!(st, 201, "{v}");
    assert_eq!(p.imported_jobs().await, 1);
}

/// Peak resident memory of a process (kB), from /proc.
fn vm_hwm_kb(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap()
}

/// `/healthz` latencies (s) while `during` runs, probed every 20 ms.
async fn healthz_during<F: std::future::Future>(s: &Server, during: F) -> (F::Output, Vec<f64>) {
    let url = s.url("/healthz");
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let probe = {
        let stop = stop.clone();
        tokio::spawn(async move {
            let c = client();
            let mut out = Vec::new();
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                let t = Instant::now();
                let r = c.get(&url).send().await.unwrap();
                assert_eq!(r.status().as_u16(), 200);
                out.push(t.elapsed().as_secs_f64());
                tokio::time::sleep(Duration::from_millis(20)).await;
            }
            out
        })
    };
    let out = during.await;
    tokio::time::sleep(Duration::from_millis(100)).await;
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    (out, probe.await.unwrap())
}

fn p99(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    v[((v.len() as f64 * 0.99) as usize).min(v.len() - 1)]
}

/// A 60 MiB bundle (210,000 iterations) is refused at its 5,002nd
/// iteration without holding the server: /healthz answers within 500 ms
/// throughout, and the server's peak memory grows by less than 1.5 times
/// the body (it is read into one buffer; chunks and a copy were twice it).
/// The largest history a case allows (5,001 iterations) imports the same way.
async fn large_imports_leave_the_server_responsive(backend: Backend) {
    let p = pair(&backend).await;
    let honest = exported(&p.ca, &p.a, &with_iterations("glide_baseline", 5)).await;
    let event = honest["iterations"][0].clone();
    let padded = |n: usize, budget: u32| {
        let mut b = honest.clone();
        b["case"]["solver"]["max_iterations"] = json!(budget);
        b["result"]["solver"]["max_iterations"] = json!(budget);
        b["iterations"] = (0..n)
            .map(|i| {
                let mut e = event.clone();
                e["iteration"] = json!(i);
                // Rows as older bundles write them (no stage: the case's
                // own iterations), so the sizes measured here stay comparable.
                if let Some(o) = e.as_object_mut() {
                    for k in ["stage", "stage_iteration", "stage_step_s"] {
                        o.remove(k);
                    }
                }
                e
            })
            .collect();
        serde_json::to_vec(&b).unwrap()
    };

    let big = padded(210_000, 5000);
    assert!(
        (56 << 20..64 << 20).contains(&big.len()),
        "{} bytes",
        big.len()
    );
    let pid = p.b.child.id();
    let before_kb = vm_hwm_kb(pid);
    let post = |body: Vec<u8>| {
        p.cb.post(p.b.url("/v1/jobs/import"))
            .header("Content-Type", "application/json")
            .body(body)
    };
    let started = Instant::now();
    let ((st, v), lat) = healthz_during(&p.b, status_of(post(big.clone()))).await;
    let took = started.elapsed();
    assert_eq!((st, v["field"].as_str()), (422, Some("iterations")), "{v}");
    assert!(v["message"].as_str().unwrap().contains("5001"), "{v}");
    let grown_kb = vm_hwm_kb(pid).saturating_sub(before_kb);
    eprintln!(
        "210k iterations ({} MiB): 422 in {took:?}; healthz n={} p99 {:.1} ms; VmHWM +{grown_kb} kB",
        big.len() >> 20,
        lat.len(),
        p99(&lat) * 1e3
    );
    assert!(!lat.is_empty() && p99(&lat) < 0.5, "{lat:?}");
    assert!(
        (grown_kb as f64) < 1.5 * big.len() as f64 / 1024.0,
        "peak memory grew by {grown_kb} kB for a {} byte body",
        big.len()
    );

    let most = padded(5001, 5000);
    let started = Instant::now();
    let ((st, v), lat) = healthz_during(&p.b, status_of(post(most))).await;
    let took = started.elapsed();
    assert_eq!(st, 201, "{v}");
    eprintln!(
        "5001 iterations: 201 in {took:?}; healthz n={} p99 {:.1} ms",
        lat.len(),
        p99(&lat) * 1e3
    );
    assert!(!lat.is_empty() && p99(&lat) < 0.5, "{lat:?}");
    let id = v["id"].as_str().unwrap();
    let it = get_as(
        &p.cb,
        &p.b,
        &format!("/v1/jobs/{id}/iterations?limit=10000"),
    )
    .await;
    assert_eq!(it["iterations"].as_array().unwrap().len(), 5001);
    // One more than the case's budget allows.
    let over = padded(5001, 4999);
    let (st, v) = status_of(post(over)).await;
    assert_eq!(
        (st, v["field"].as_str()),
        (422, Some("iterations[5000].iteration")),
        "{v}"
    );
    assert_eq!(p.imported_jobs().await, 1);
}

both_backends!(
    faithful_exports_import,
    forged_bundles_are_refused_naming_the_field,
    large_imports_leave_the_server_responsive,
);
