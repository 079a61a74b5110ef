//! Generated cases for property tests and the fuzz run: a shipped example
//! with a few fields set to hostile values (huge, tiny, negative, wrong type,
//! missing, unknown), or arbitrary JSON, or bytes that are not JSON at all.

use proptest::prelude::*;
use serde_json::{Map, Value, json};

/// The shipped examples: the starting points of the mutations.
pub const EXAMPLES: [&str; 6] = [
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_baseline.json"
    )),
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_qmax400.json"
    )),
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_head_least_100.json"
    )),
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_baseline.json"
    )),
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_qmax600.json"
    )),
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_head_most_100.json"
    )),
];

/// Every field path of a case (and a few that do not exist).
pub const PATHS: [&str; 44] = [
    "name",
    "problem",
    "landing",
    "landing.x_m",
    "landing.y_m",
    "landing.vx_mps",
    "landing.vy_mps",
    "entry",
    "entry.x_m",
    "entry.y_m",
    "entry.vx_mps",
    "entry.vy_mps",
    "vehicle",
    "vehicle.volume_m3",
    "vehicle.lander_mass_kg",
    "vehicle.payload_mass_kg",
    "vehicle.aeroshell_areal_mass_kg_m2",
    "design.cone_half_angle_deg",
    "design.parachute_diameter_m",
    "design.switch_time_s",
    "design.fixed",
    "control",
    "control.alpha_deg",
    "wind.profile",
    "wind.scale",
    "wind.direction",
    "constraints.q_max_pa",
    "constraints.q_weight",
    "constraints.q_max_parachute_pa",
    "constraints.q_weight_parachute",
    "constraints.alpha_max_deg",
    "solver.step_s",
    "solver.max_iterations",
    "solver.tolerance_x_m",
    "solver.tolerance_y_m",
    "solver.tolerance_vx_mps",
    "solver.gamma_tolerance",
    "solver.constraint_gain",
    "solver.direction",
    "solver.stall_cost_kg",
    "solver.stall_iterations",
    "solver.alpha_rate_weight",
    "warm_start.job_id",
    "wind.gust",
];

/// Values a hostile (or careless) client sends.
fn hostile_value() -> impl Strategy<Value = Option<Value>> {
    prop_oneof![
        // Numbers across every scale, both signs.
        (-308i32..=308, any::<bool>(), 1.0f64..10.0).prop_map(|(e, neg, m)| {
            let v = m * 10f64.powi(e);
            Some(json!(if neg { -v } else { v }))
        }),
        (-1.0e5f64..1.0e5).prop_map(|v| Some(json!(v))),
        (-100.0f64..100.0).prop_map(|v| Some(json!(v))),
        prop_oneof![
            Just(0i64),
            Just(-1),
            Just(1),
            Just(i64::MAX),
            Just(i64::MIN)
        ]
        .prop_map(|v| Some(json!(v))),
        Just(Some(json!(u64::MAX))),
        Just(Some(json!(1e308))),
        Just(Some(json!(-1e308))),
        Just(Some(json!(5e-324))),
        Just(Some(Value::Null)),
        any::<bool>().prop_map(|b| Some(json!(b))),
        "[ -~]{0,12}".prop_map(|s| Some(json!(s))),
        Just(Some(json!("NaN"))),
        Just(Some(json!("head"))),
        Just(Some(json!("glide_parachute"))),
        Just(Some(json!([]))),
        Just(Some(json!([[-10.0, 5.0], [-5.0, 1.0]]))),
        Just(Some(json!([[1.0, 2.0, 3.0]]))),
        Just(Some(json!(["cone_half_angle_deg"]))),
        Just(Some(json!(["switch_time_s", "nope"]))),
        Just(Some(json!({}))),
        Just(Some(json!({"x_m": 0, "y_m": 0, "vx_mps": 0, "vy_mps": 0}))),
        // Remove the field.
        Just(None),
    ]
}

fn set_path(root: &mut Value, path: &str, v: Option<Value>) {
    let mut cur = root;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, p) in parts.iter().enumerate() {
        if !cur.is_object() {
            *cur = Value::Object(Map::new());
        }
        let Some(obj) = cur.as_object_mut() else {
            return;
        };
        if i + 1 == parts.len() {
            match &v {
                Some(v) => {
                    obj.insert(p.to_string(), v.clone());
                }
                None => {
                    obj.remove(*p);
                }
            }
            return;
        }
        cur = obj
            .entry(p.to_string())
            .or_insert_with(|| Value::Object(Map::new()));
    }
}

fn arbitrary_json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<i64>().prop_map(|v| json!(v)),
        (-1.0e10f64..1.0e10).prop_map(|v| json!(v)),
        "[ -~]{0,8}".prop_map(Value::String),
    ];
    leaf.prop_recursive(3, 24, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::btree_map(
                prop_oneof![
                    Just("problem".to_string()),
                    Just("landing".to_string()),
                    Just("entry".to_string()),
                    Just("solver".to_string()),
                    "[a-z_]{1,8}"
                ],
                inner,
                0..6
            )
            .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

/// A request body: `(content type, bytes)`. Mostly JSON; sometimes not.
/// `solver` replaces the examples' solver settings (keeps accepted jobs
/// short; a mutation may still change it).
pub fn body(solver: Value) -> impl Strategy<Value = (Option<&'static str>, Vec<u8>)> {
    let mutated = (
        0..EXAMPLES.len(),
        prop::collection::vec((0..PATHS.len(), hostile_value()), 0..4),
    )
        .prop_map(move |(k, edits)| {
            let mut v: Value = serde_json::from_str(EXAMPLES[k]).expect("example JSON");
            v["solver"] = solver.clone();
            for (p, val) in edits {
                set_path(&mut v, PATHS[p], val);
            }
            (Some("application/json"), v.to_string().into_bytes())
        });
    let raw = prop_oneof![
        arbitrary_json().prop_map(|v| (Some("application/json"), v.to_string().into_bytes())),
        prop::collection::vec(any::<u8>(), 0..64).prop_map(|b| (Some("application/json"), b)),
        (0..EXAMPLES.len(), 1usize..200).prop_map(|(k, cut)| {
            let t = EXAMPLES[k].as_bytes();
            (
                Some("application/json"),
                t[..t.len().saturating_sub(cut)].to_vec(),
            )
        }),
        (0..EXAMPLES.len(), "[ -~]{1,8}").prop_map(|(k, junk)| {
            (
                Some("application/json"),
                format!("{}{junk}", EXAMPLES[k]).into_bytes(),
            )
        }),
        (
            0..EXAMPLES.len(),
            prop_oneof![
                Just(Some("text/plain")),
                Just(Some("application/x-www-form-urlencoded")),
                Just(None)
            ]
        )
            .prop_map(|(k, ct)| (ct, EXAMPLES[k].as_bytes().to_vec())),
    ];
    prop_oneof![8 => mutated, 2 => raw]
}
