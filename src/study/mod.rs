//! Studies (`docs/studies.md`): a base case, what varies, and the
//! points that vary it: a grid sweep (cartesian product over dotted case
//! paths) or a feasibility threshold found by continuation.
//!
//! This module is pure: dotted-path patching of a case and grid expansion;
//! in `spec`, parsing and validation of a study request at the edge (every
//! refusal names its field, e.g. `sweep.parameters[1].values[3]`); in `rows`,
//! the results table (JSON rows and CSV); in [`threshold`], the continuation
//! state machine. The
//! service (`jobs::studies`, `api::studies`, `store::studies`) and the
//! command line (`edlopt study`, [`local`]) both drive it.

pub mod entry;
pub mod local;
pub mod local_entry;
mod rows;
mod spec;
pub mod threshold;

use serde_json::{Map, Number, Value};

use crate::case::{CaseError, JobCase, ProblemKind};
use crate::result::SolveStatus;
use crate::status::JobStatus;
use crate::user_text::MAX_NAME_CHARS;

pub use rows::{DesignRow, PointRow, counts, results_csv, results_table};
pub use spec::{Parameter, StudyKind, StudySpec, Sweep, WarmStart};
pub use threshold::{Attempt, Start, ThresholdOutcome, ThresholdSearch, ThresholdSpec};

/// Most points a grid study may have.
pub const MAX_POINTS: usize = 1000;

/// A study that was refused: the field (a dotted path into the request) and the rule.
pub type StudyError = CaseError;

/// One point of a grid: its index and the value of each swept path.
#[derive(Debug, Clone, PartialEq)]
pub struct GridPoint {
    pub index: usize,
    pub values: Vec<(String, f64)>,
}

/// A JSON number for `v`: an integer when `v` is integral (so that integer
/// fields such as `solver.max_iterations` accept it), else a float.
pub fn number(v: f64) -> Value {
    if v.fract() == 0.0 && v.abs() < 9.0e15 {
        Value::Number(Number::from(v as i64))
    } else {
        Number::from_f64(v).map_or(Value::Null, Value::Number)
    }
}

/// Values of swept paths as a JSON object, in the sweep's order.
pub fn values_json(values: &[(String, f64)]) -> Value {
    let mut m = Map::new();
    for (p, v) in values {
        m.insert(p.clone(), number(*v));
    }
    Value::Object(m)
}

/// Set the dotted `path` of a case (as JSON) to `value`. Missing
/// intermediate objects are created; `Err` if an intermediate is not an object.
fn set_path(root: &mut Value, path: &str, value: Value) -> Result<(), String> {
    let mut cur = root;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        if part.is_empty() {
            return Err("empty path segment".into());
        }
        if cur.is_null() {
            *cur = Value::Object(Map::new());
        }
        let Some(obj) = cur.as_object_mut() else {
            return Err(format!("{} is not an object", parts[..i].join(".")));
        };
        if i + 1 == parts.len() {
            obj.insert((*part).to_string(), value);
            return Ok(());
        }
        cur = obj.entry((*part).to_string()).or_insert(Value::Null);
    }
    Err("empty path".into())
}

/// Paths a study may not vary: where a point starts from, which a chain
/// sets itself (planar: the warm start and the control schedules; 3-DOF:
/// the controls' first guesses).
fn forbidden_prefixes(kind: ProblemKind) -> &'static [&'static str] {
    match kind {
        ProblemKind::Entry3dof => &["controls.alpha.guess_deg", "controls.bank.guess_deg"],
        _ => &["warm_start", "control"],
    }
}

/// Check that `path` names a numeric field of a case; `probe` is a value the
/// field would take.
pub fn check_path(base: &JobCase, path: &str, probe: f64) -> Result<(), String> {
    if path.trim().is_empty() {
        return Err("must be a dotted path to a numeric field of the case".into());
    }
    let kind = base.problem();
    if forbidden_prefixes(kind)
        .iter()
        .any(|p| path == *p || path.starts_with(&format!("{p}.")))
    {
        return Err(format!("{path} cannot be swept"));
    }
    let mut v = serde_json::to_value(base).map_err(|e| e.to_string())?;
    // A section (`wind`) or a text field (`problem`) is no number: say so in
    // the case's words, with the numbers a section holds.
    if let Some(held) = path.split('.').try_fold(&v, |cur, k| cur.get(k)) {
        if let Some(section) = held.as_object() {
            let mut numbers: Vec<String> = section
                .iter()
                .filter(|(_, x)| x.is_number())
                .map(|(k, _)| format!("{path}.{k}"))
                .collect();
            numbers.sort();
            return Err(format!(
                "{path} is a section of the case, not a number; sweep one of its numeric fields: {}",
                numbers.join(", ")
            ));
        }
        if held.is_string() || held.is_boolean() || held.is_array() {
            return Err(format!("{path} is not a numeric field of the case"));
        }
    }
    set_path(&mut v, path, number(probe)).map_err(|e| format!("unknown path {path:?}: {e}"))?;
    // The probe value is a number: a type error means the field is not numeric.
    if let Err(e) = JobCase::from_value_unchecked(kind, v) {
        let msg = e.to_string();
        return Err(if msg.contains("unknown field") {
            format!("unknown path {path:?}: {msg}")
        } else {
            format!("{path} is not a numeric field of the case: {msg}")
        });
    }
    Ok(())
}

/// The base case with every `(path, value)` applied, parsed and validated.
/// The error's field is the case field that broke a rule.
pub fn patch(base: &JobCase, values: &[(String, f64)]) -> Result<JobCase, CaseError> {
    let mut v = serde_json::to_value(base).map_err(|e| CaseError::new("(case)", e.to_string()))?;
    for (path, x) in values {
        if !x.is_finite() {
            return Err(CaseError::new(path.clone(), "must be a finite number"));
        }
        set_path(&mut v, path, number(*x)).map_err(|e| CaseError::new(path.clone(), e))?;
    }
    let case = JobCase::from_value_unchecked(base.problem(), v)
        .map_err(|e| CaseError::new("(case)", e.to_string()))?;
    case.validate()?;
    Ok(case)
}

/// The case of a point, named after the study and the point's values.
pub fn point_case(spec: &StudySpec, values: &[(String, f64)]) -> Result<JobCase, CaseError> {
    let mut c = patch(&spec.base_case, values)?;
    let label: Vec<String> = values
        .iter()
        .map(|(p, v)| format!("{p}={}", number(*v)))
        .collect();
    let base = if spec.name.is_empty() {
        spec.base_case.name()
    } else {
        spec.name.as_str()
    };
    // Within the name limit like every submitted name: the study's name is
    // shortened, never the values that tell the points apart.
    let label = format!(" [{}]", label.join(", "));
    let room = MAX_NAME_CHARS.saturating_sub(label.chars().count());
    let base: String = base.chars().take(room).collect();
    c.set_name(
        format!("{base}{label}")
            .chars()
            .take(MAX_NAME_CHARS)
            .collect(),
    );
    Ok(c)
}

impl StudySpec {
    pub fn kind(&self) -> StudyKind {
        match self.sweep {
            Sweep::Grid { .. } => StudyKind::Grid,
            Sweep::Threshold(_) => StudyKind::Threshold,
        }
    }

    /// The swept paths, in order.
    pub fn paths(&self) -> Vec<String> {
        match &self.sweep {
            Sweep::Grid { parameters, .. } => parameters.iter().map(|p| p.path.clone()).collect(),
            Sweep::Threshold(t) => vec![t.path.clone()],
        }
    }

    /// Whether a grid chains its points.
    pub fn chained(&self) -> bool {
        matches!(
            self.sweep,
            Sweep::Grid {
                warm_start: WarmStart::Chain,
                ..
            }
        )
    }

    /// The points of a grid (empty for a threshold): the cartesian product,
    /// first parameter outermost.
    pub fn grid_points(&self) -> Vec<GridPoint> {
        let Sweep::Grid { parameters, .. } = &self.sweep else {
            return Vec::new();
        };
        grid(parameters)
    }
}

fn grid(parameters: &[Parameter]) -> Vec<GridPoint> {
    let mut out: Vec<Vec<(String, f64)>> = vec![Vec::new()];
    for p in parameters {
        let mut next = Vec::with_capacity(out.len() * p.values.len());
        for prefix in &out {
            for v in &p.values {
                let mut row = prefix.clone();
                row.push((p.path.clone(), *v));
                next.push(row);
            }
        }
        out = next;
    }
    out.into_iter()
        .enumerate()
        .map(|(index, values)| GridPoint { index, values })
        .collect()
}

/// Whether a point in this status met the entry constraints (a study's success).
pub fn succeeded(status: SolveStatus) -> bool {
    matches!(status, SolveStatus::Converged | SolveStatus::Stalled)
}

/// Whether a chained point that did not converge from its predecessor's
/// answer is retried from the case's own guess (docs/studies.md, "Grid"):
/// every status but `converged` and `cancelled`.
pub fn needs_retry(status: JobStatus) -> bool {
    !matches!(status, JobStatus::Converged | JobStatus::Cancelled)
}

/// A row's score for [`kept_attempt`], lower is better: its mass (planar),
/// or its objective value, negated where the objective is maximised
/// (`entry_3dof`).
pub fn score(spec: &StudySpec, row: &PointRow) -> Option<f64> {
    match spec.base_case.entry_3dof() {
        Some(c) => entry::score(c.objective, row.objective_value),
        None => row.mass_kg,
    }
}

/// Which of a retried point's attempts its row reports: a `converged` one
/// over any other, a success (the terminal or entry constraints met) over
/// a failure, then the lower [`score`] (the lighter, or the better
/// objective); the warm one on a tie.
pub fn kept_attempt(warm: (JobStatus, Option<f64>), retry: (JobStatus, Option<f64>)) -> Start {
    let rank = |s: JobStatus| match s {
        JobStatus::Converged => 2,
        s if s.is_success() => 1,
        _ => 0,
    };
    let (rw, rr) = (rank(warm.0), rank(retry.0));
    if rr != rw {
        return if rr > rw { Start::Guess } else { Start::Warm };
    }
    match (warm.1, retry.1) {
        (Some(w), Some(r)) if rw > 0 && r < w => Start::Guess,
        _ => Start::Warm,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn glide() -> Value {
        serde_json::from_str(include_str!("../../examples/glide_baseline.json")).unwrap()
    }

    fn study(sweep: Value) -> Value {
        json!({"name": "t", "base_case": glide(), "sweep": sweep})
    }

    fn refused(v: Value) -> CaseError {
        StudySpec::from_value(&v).expect_err("must be refused")
    }

    #[test]
    fn a_grid_is_the_cartesian_product_first_parameter_outermost() {
        let s = StudySpec::from_value(&study(json!({
            "kind": "grid",
            "parameters": [
                {"path": "constraints.q_max_pa", "values": [500, 400]},
                {"path": "wind.scale", "values": [0.0, 0.5, 1.0]}
            ]
        })))
        .unwrap();
        let pts = s.grid_points();
        assert_eq!(pts.len(), 6);
        let flat: Vec<(f64, f64)> = pts.iter().map(|p| (p.values[0].1, p.values[1].1)).collect();
        assert_eq!(
            flat,
            [
                (500.0, 0.0),
                (500.0, 0.5),
                (500.0, 1.0),
                (400.0, 0.0),
                (400.0, 0.5),
                (400.0, 1.0)
            ]
        );
        assert!(!s.chained());
        let c = point_case(&s, &pts[4].values).unwrap();
        assert!(
            c.name().contains("constraints.q_max_pa=400"),
            "{}",
            c.name()
        );
        let c = c.planar().unwrap();
        assert_eq!(c.constraints.q_max_pa, Some(400.0));
        assert_eq!(c.wind.scale, 0.5);
    }

    #[test]
    fn names_are_bounded_and_point_names_keep_their_values() {
        let grid = json!({"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": [500]}
        ]});
        let mut v = study(grid.clone());
        v["name"] = json!("n".repeat(MAX_NAME_CHARS + 1));
        assert_eq!(refused(v).field, "name");
        let mut v = study(grid.clone());
        v["name"] = json!("a\u{0}b");
        assert_eq!(refused(v).field, "name");
        let mut v = study(grid);
        v["name"] = json!("n".repeat(MAX_NAME_CHARS));
        let s = StudySpec::from_value(&v).unwrap();
        let c = point_case(&s, &s.grid_points()[0].values).unwrap();
        assert_eq!(c.name().chars().count(), MAX_NAME_CHARS);
        assert!(
            c.name().ends_with(" [constraints.q_max_pa=500]"),
            "{}",
            c.name()
        );
    }

    #[test]
    fn paths_reach_nested_optional_and_integer_fields() {
        let base = JobCase::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
        for p in [
            "constraints.q_max_pa",
            "wind.scale",
            "landing.y_m",
            "vehicle.payload_mass_kg",
            "design.cone_half_angle_deg",
            "solver.max_iterations",
            "solver.step_s",
        ] {
            check_path(&base, p, 3.0).unwrap_or_else(|e| panic!("{p}: {e}"));
        }
        let c = patch(&base, &[("solver.max_iterations".into(), 7.0)]).unwrap();
        assert_eq!(c.planar().unwrap().solver.max_iterations, Some(7));
        assert!(check_path(&base, "solver.max_iterations", 7.5).is_err());
        for p in [
            "problem",
            "wind.profile",
            "landing",
            "nope.x",
            "wind.nope",
            "name",
            "",
            "design.fixed",
        ] {
            assert!(check_path(&base, p, 1.0).is_err(), "{p} must be refused");
        }
        // A section is refused in the case's words, with what to sweep instead.
        let e = check_path(&base, "wind", 1.0).unwrap_err();
        assert!(!e.contains("WindSpec") && !e.contains("struct"), "{e}");
        assert!(
            e.contains("wind is a section") && e.contains("wind.scale"),
            "{e}"
        );
        let e = check_path(&base, "problem", 1.0).unwrap_err();
        assert_eq!(e, "problem is not a numeric field of the case");
    }

    #[test]
    fn refusals_name_the_field() {
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "wind.scale", "values": [0.5]},
            {"path": "constraints.nope", "values": [1]}
        ]})));
        assert_eq!(e.field, "sweep.parameters[1].path");
        assert!(e.rule.contains("unknown"), "{}", e.rule);
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "wind.profile", "values": [1]}
        ]})));
        assert_eq!(e.field, "sweep.parameters[0].path");
        assert!(e.rule.contains("not a numeric field"), "{}", e.rule);
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "wind.scale", "values": [0.5]},
            {"path": "constraints.q_max_pa", "values": [500, 400, 300, "200"]}
        ]})));
        assert_eq!(e.field, "sweep.parameters[1].values[3]");
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": [500, -1]}
        ]})));
        assert_eq!(e.field, "sweep.parameters[0].values[1]");
        assert!(e.rule.contains("constraints.q_max_pa"), "{}", e.rule);
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "wind.scale", "values": []}
        ]})));
        assert_eq!(e.field, "sweep.parameters[0].values");
        let many: Vec<f64> = (0..1001).map(|i| 100.0 + i as f64).collect();
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": many}
        ]})));
        assert_eq!(e.field, "sweep.parameters");
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "constraints.q_max_pa", "values": (0..40).map(|i| 100 + i).collect::<Vec<_>>()},
            {"path": "wind.scale", "values": (0..30).map(|i| i as f64 / 10.0).collect::<Vec<_>>()}
        ]})));
        assert_eq!(e.field, "sweep.parameters");
        let e = refused(study(json!({"kind": "spiral"})));
        assert_eq!(e.field, "sweep.kind");
        let mut bad =
            study(json!({"kind": "grid", "parameters": [{"path": "wind.scale", "values": [1]}]}));
        bad["base_case"]["design"]["cone_half_angle_deg"] = json!(95);
        assert_eq!(refused(bad).field, "base_case.design.cone_half_angle_deg");
        let e = refused(study(json!({"kind": "grid", "warm_start": "sideways",
            "parameters": [{"path": "wind.scale", "values": [1]}]})));
        assert_eq!(e.field, "sweep.warm_start");
    }

    #[test]
    fn combinations_are_validated_too() {
        // Each landing altitude alone is fine, but not above the entry altitude
        // combined with a lowered entry.
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "landing.y_m", "values": [5000, 20000]},
            {"path": "entry.y_m", "values": [33428, 15000]}
        ]})));
        assert_eq!(e.field, "sweep.parameters");
        assert!(e.rule.contains("point 3"), "{}", e.rule);
    }

    #[test]
    fn a_retry_is_kept_when_it_converges_or_is_lighter() {
        use JobStatus::*;
        let kept = |w, r| kept_attempt(w, r);
        assert_eq!(
            kept((Stalled, Some(3092.0)), (Converged, Some(3091.8))),
            Start::Guess
        );
        assert_eq!(
            kept((Stalled, Some(3091.0)), (Converged, Some(3091.8))),
            Start::Guess
        );
        assert_eq!(
            kept((Converged, Some(3091.8)), (Stalled, Some(3091.0))),
            Start::Warm
        );
        assert_eq!(
            kept((Stalled, Some(3092.0)), (Stalled, Some(3091.9))),
            Start::Guess
        );
        assert_eq!(
            kept((Stalled, Some(3091.9)), (Stalled, Some(3092.0))),
            Start::Warm
        );
        assert_eq!(
            kept((Infeasible, None), (Stalled, Some(3099.0))),
            Start::Guess
        );
        assert_eq!(
            kept((Stalled, Some(3099.0)), (Infeasible, None)),
            Start::Warm
        );
        // Two failures: masses say nothing, the warm one stays.
        assert_eq!(
            kept((Infeasible, Some(9.0e6)), (Failed, Some(1.0))),
            Start::Warm
        );
        assert!(needs_retry(Stalled) && needs_retry(Infeasible) && needs_retry(Failed));
        assert!(!needs_retry(Converged) && !needs_retry(Cancelled));
    }
}
