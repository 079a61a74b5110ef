//! Studies (`docs/studies.md`): a base case, what varies, and the
//! points that vary it: a grid sweep (cartesian product over dotted case
//! paths) or a feasibility threshold found by continuation.
//!
//! This module is pure: parsing and validation of a study request at the
//! edge (every refusal names its field, e.g. `sweep.parameters[1].values[3]`),
//! dotted-path patching of a case, grid expansion, the results table (JSON
//! rows and CSV) and, in [`threshold`], the continuation state machine. The
//! service (`jobs::studies`, `api::studies`, `store::studies`) and the
//! command line (`edlopt study`, [`local`]) both drive it.

pub mod local;
pub mod threshold;

use serde::{Deserialize, Serialize};
use serde_json::{Map, Number, Value};

use crate::case::{Case, CaseError};
use crate::result::{SolveResult, SolveStatus};
use crate::status::JobStatus;
use crate::user_text::MAX_NAME_CHARS;

pub use threshold::{Attempt, Start, ThresholdOutcome, ThresholdSearch, ThresholdSpec};

/// Most points a grid study may have.
pub const MAX_POINTS: usize = 1000;

/// A study that was refused: the field (a dotted path into the request) and the rule.
pub type StudyError = CaseError;

/// How the points of a grid start.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum WarmStart {
    /// Independent points, run in parallel.
    #[default]
    None,
    /// Each point starts from the previous point's result.
    Chain,
}

/// One swept parameter of a grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    pub path: String,
    pub values: Vec<f64>,
}

/// What a study varies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Sweep {
    Grid {
        parameters: Vec<Parameter>,
        #[serde(default)]
        warm_start: WarmStart,
    },
    Threshold(ThresholdSpec),
}

/// Which kind of study (as stored).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StudyKind {
    Grid,
    Threshold,
}

impl StudyKind {
    pub fn as_str(self) -> &'static str {
        match self {
            StudyKind::Grid => "grid",
            StudyKind::Threshold => "threshold",
        }
    }
}

/// A validated study: every point's case is known to be valid (grids), or
/// the start and the end of the search are (thresholds).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudySpec {
    pub name: String,
    pub base_case: Case,
    pub sweep: Sweep,
}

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

/// Paths a study may not vary (they are not numbers of the physics).
const FORBIDDEN_PREFIXES: [&str; 2] = ["warm_start", "control"];

/// Check that `path` names a numeric field of a case; `probe` is a value the
/// field would take.
pub fn check_path(base: &Case, path: &str, probe: f64) -> Result<(), String> {
    if path.trim().is_empty() {
        return Err("must be a dotted path to a numeric field of the case".into());
    }
    if FORBIDDEN_PREFIXES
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
    if let Err(e) = serde_json::from_value::<Case>(v) {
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
pub fn patch(base: &Case, values: &[(String, f64)]) -> Result<Case, CaseError> {
    let mut v = serde_json::to_value(base).map_err(|e| CaseError::new("(case)", e.to_string()))?;
    for (path, x) in values {
        if !x.is_finite() {
            return Err(CaseError::new(path.clone(), "must be a finite number"));
        }
        set_path(&mut v, path, number(*x)).map_err(|e| CaseError::new(path.clone(), e))?;
    }
    let case: Case =
        serde_json::from_value(v).map_err(|e| CaseError::new("(case)", e.to_string()))?;
    case.validate()?;
    Ok(case)
}

/// The case of a point, named after the study and the point's values.
pub fn point_case(spec: &StudySpec, values: &[(String, f64)]) -> Result<Case, CaseError> {
    let mut c = patch(&spec.base_case, values)?;
    let label: Vec<String> = values
        .iter()
        .map(|(p, v)| format!("{p}={}", number(*v)))
        .collect();
    let base = if spec.name.is_empty() {
        spec.base_case.name.as_str()
    } else {
        spec.name.as_str()
    };
    // Within the name limit like every submitted name: the study's name is
    // shortened, never the values that tell the points apart.
    let label = format!(" [{}]", label.join(", "));
    let room = MAX_NAME_CHARS.saturating_sub(label.chars().count());
    let base: String = base.chars().take(room).collect();
    c.name = format!("{base}{label}")
        .chars()
        .take(MAX_NAME_CHARS)
        .collect();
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

    /// Parse and validate a study request (JSON text). Nothing about the
    /// study is kept when this fails.
    pub fn from_json(text: &str) -> Result<StudySpec, StudyError> {
        let raw: Value = serde_json::from_str(text)
            .map_err(|e| CaseError::new("(study)", format!("not JSON: {e}")))?;
        Self::from_value(&raw)
    }

    /// As [`StudySpec::from_json`], from a parsed JSON value.
    pub fn from_value(raw: &Value) -> Result<StudySpec, StudyError> {
        let Some(obj) = raw.as_object() else {
            return Err(CaseError::new("(study)", "must be a JSON object"));
        };
        for k in obj.keys() {
            if !["name", "base_case", "sweep"].contains(&k.as_str()) {
                return Err(CaseError::new(
                    k.clone(),
                    "unknown field; expected name, base_case, sweep",
                ));
            }
        }
        let name = match obj.get("name") {
            None | Some(Value::Null) => String::new(),
            Some(Value::String(s)) => s.clone(),
            Some(_) => return Err(CaseError::new("name", "must be a string")),
        };
        crate::user_text::check_name(&name).map_err(|rule| CaseError::new("name", rule))?;
        let Some(base) = obj.get("base_case") else {
            return Err(CaseError::new(
                "base_case",
                "missing: the case every point varies",
            ));
        };
        let base_text = base.to_string();
        let base_case = Case::from_json(&base_text).map_err(|e| {
            let field = if e.field == "(case)" {
                "base_case".to_string()
            } else {
                format!("base_case.{}", e.field)
            };
            CaseError::new(field, e.rule)
        })?;
        if base_case.warm_start.is_some() {
            return Err(CaseError::new(
                "base_case.warm_start",
                "a study's points start from the built-in guess or from each other; remove warm_start",
            ));
        }
        let Some(sweep) = obj.get("sweep").and_then(Value::as_object) else {
            return Err(CaseError::new("sweep", "missing or not an object"));
        };
        let sweep = match sweep.get("kind").and_then(Value::as_str) {
            Some("grid") => parse_grid(&base_case, sweep)?,
            Some("threshold") => Sweep::Threshold(threshold::parse(&base_case, sweep)?),
            _ => {
                return Err(CaseError::new(
                    "sweep.kind",
                    "must be \"grid\" or \"threshold\"",
                ));
            }
        };
        Ok(StudySpec {
            name,
            base_case,
            sweep,
        })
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

/// A JSON number as f64, naming `field` if it is not one.
pub(crate) fn num_field(v: Option<&Value>, field: &str) -> Result<f64, StudyError> {
    match v {
        None => Err(CaseError::new(field, "missing")),
        Some(Value::Number(n)) => n
            .as_f64()
            .filter(|x| x.is_finite())
            .ok_or_else(|| CaseError::new(field, "must be a finite number")),
        Some(other) => Err(CaseError::new(
            field,
            format!("must be a number, not {}", json_kind(other)),
        )),
    }
}

pub(crate) fn json_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

pub(crate) fn unknown_keys(
    obj: &Map<String, Value>,
    prefix: &str,
    allowed: &[&str],
) -> Result<(), StudyError> {
    for k in obj.keys() {
        if !allowed.contains(&k.as_str()) {
            return Err(CaseError::new(
                format!("{prefix}.{k}"),
                format!("unknown field; expected one of {allowed:?}"),
            ));
        }
    }
    Ok(())
}

fn parse_grid(base: &Case, sweep: &Map<String, Value>) -> Result<Sweep, StudyError> {
    unknown_keys(sweep, "sweep", &["kind", "parameters", "warm_start"])?;
    let warm_start = match sweep.get("warm_start") {
        None | Some(Value::Null) => WarmStart::None,
        Some(Value::String(s)) if s == "none" => WarmStart::None,
        Some(Value::String(s)) if s == "chain" => WarmStart::Chain,
        Some(_) => {
            return Err(CaseError::new(
                "sweep.warm_start",
                "must be \"none\" or \"chain\"",
            ));
        }
    };
    let Some(params) = sweep.get("parameters").and_then(Value::as_array) else {
        return Err(CaseError::new(
            "sweep.parameters",
            "must be an array of {path, values}",
        ));
    };
    if params.is_empty() {
        return Err(CaseError::new(
            "sweep.parameters",
            "must name at least one parameter",
        ));
    }
    let mut parameters: Vec<Parameter> = Vec::with_capacity(params.len());
    let mut total: usize = 1;
    for (i, p) in params.iter().enumerate() {
        let at = format!("sweep.parameters[{i}]");
        let Some(p) = p.as_object() else {
            return Err(CaseError::new(at, "must be an object {path, values}"));
        };
        unknown_keys(p, &at, &["path", "values"])?;
        let path = match p.get("path") {
            Some(Value::String(s)) => s.trim().to_string(),
            Some(_) => return Err(CaseError::new(format!("{at}.path"), "must be a string")),
            None => return Err(CaseError::new(format!("{at}.path"), "missing")),
        };
        if parameters.iter().any(|q| q.path == path) {
            return Err(CaseError::new(
                format!("{at}.path"),
                format!("{path} is swept twice"),
            ));
        }
        let Some(vals) = p.get("values").and_then(Value::as_array) else {
            return Err(CaseError::new(
                format!("{at}.values"),
                "must be an array of numbers",
            ));
        };
        if vals.is_empty() {
            return Err(CaseError::new(
                format!("{at}.values"),
                "must hold at least one value",
            ));
        }
        let values = vals
            .iter()
            .enumerate()
            .map(|(k, v)| num_field(Some(v), &format!("{at}.values[{k}]")))
            .collect::<Result<Vec<f64>, _>>()?;
        check_path(base, &path, values[0]).map_err(|e| CaseError::new(format!("{at}.path"), e))?;
        // Each value alone on the base case must give a valid case.
        for (k, v) in values.iter().enumerate() {
            patch(base, &[(path.clone(), *v)]).map_err(|e| {
                CaseError::new(
                    format!("{at}.values[{k}]"),
                    format!("{}: {}", e.field, e.rule),
                )
            })?;
        }
        total = total.saturating_mul(values.len());
        if total > MAX_POINTS {
            return Err(CaseError::new(
                "sweep.parameters",
                format!("the grid has more than {MAX_POINTS} points"),
            ));
        }
        parameters.push(Parameter { path, values });
    }
    // Combinations may break rules that single values do not.
    for pt in grid(&parameters) {
        if let Err(e) = patch(base, &pt.values) {
            return Err(CaseError::new(
                "sweep.parameters",
                format!(
                    "point {} ({}) is not a valid case: {}: {}",
                    pt.index,
                    values_json(&pt.values),
                    e.field,
                    e.rule
                ),
            ));
        }
    }
    Ok(Sweep::Grid {
        parameters,
        warm_start,
    })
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

/// Which of a retried point's attempts its row reports: a `converged` one
/// over any other, a success (the entry constraints met) over a failure,
/// then the lighter; the warm one on a tie.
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

/// One row of a study's results table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointRow {
    pub index: u32,
    /// Swept path -> value, in the sweep's order.
    pub values: Value,
    pub job_id: Option<String>,
    pub status: JobStatus,
    pub iterations: Option<u32>,
    pub mass_kg: Option<f64>,
    pub max_q_pa: Option<f64>,
    pub design: Option<DesignRow>,
    pub wall_s: Option<f64>,
    /// Threshold studies: how the point started (`guess` or `warm`). A
    /// retried chained point: which of its two attempts the row reports.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start: Option<Start>,
    /// A chained point that did not converge from its predecessor's answer:
    /// the job of its retry from the guess (the service's runs only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub retry_job_id: Option<String>,
    /// Every job the point ran, in order (a retried chained point: its warm
    /// attempt, then its retry); `wall_s` is the sum of their wall times.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub attempt_job_ids: Vec<String>,
}

/// The design values of a row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DesignRow {
    pub cone_half_angle_deg: Option<f64>,
    pub parachute_diameter_m: Option<f64>,
    pub switch_time_s: Option<f64>,
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

impl PointRow {
    /// A row from a finished solve.
    pub fn from_result(
        index: u32,
        values: &[(String, f64)],
        r: &SolveResult,
        wall_s: f64,
        job_id: Option<String>,
    ) -> PointRow {
        PointRow {
            index,
            values: values_json(values),
            job_id,
            status: r.status.into(),
            iterations: Some(r.iterations),
            mass_kg: finite(r.mass_kg.total),
            max_q_pa: finite(r.max_q_pa),
            design: Some(DesignRow {
                cone_half_angle_deg: finite(r.design.cone_half_angle_deg),
                parachute_diameter_m: r.design.parachute_diameter_m.and_then(finite),
                switch_time_s: r.design.switch_time_s.and_then(finite),
            }),
            wall_s: Some(wall_s),
            start: None,
            retry_job_id: None,
            attempt_job_ids: Vec::new(),
        }
    }

    /// The row of a point that could not be run.
    pub fn failed(index: u32, values: &[(String, f64)]) -> PointRow {
        PointRow {
            index,
            values: values_json(values),
            job_id: None,
            status: JobStatus::Failed,
            iterations: None,
            mass_kg: None,
            max_q_pa: None,
            design: None,
            wall_s: None,
            start: None,
            retry_job_id: None,
            attempt_job_ids: Vec::new(),
        }
    }

    /// The value of a swept path in this row.
    pub fn value(&self, path: &str) -> Option<f64> {
        self.values.get(path).and_then(Value::as_f64)
    }
}

/// The CSV header of a results table with these swept paths.
pub fn csv_header(paths: &[String]) -> String {
    let mut cols = vec!["index".to_string()];
    cols.extend(paths.iter().cloned());
    cols.extend(
        [
            "status",
            "mass_kg",
            "cone_half_angle_deg",
            "parachute_diameter_m",
            "switch_time_s",
            "max_q_pa",
            "iterations",
            "wall_s",
            "job_id",
            "start",
            "retry_job_id",
            "attempt_job_ids",
        ]
        .map(String::from),
    );
    cols.join(",")
}

/// The results table as CSV (header first): `index`, one column per swept
/// path, `status`, `mass_kg`, the design, `max_q_pa`, `iterations`, `wall_s`,
/// `job_id`, `start`, `retry_job_id` and `attempt_job_ids` (`;`-separated;
/// empty where they do not apply).
pub fn results_csv(paths: &[String], rows: &[PointRow]) -> String {
    use std::fmt::Write;
    let opt = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
    let mut out = csv_header(paths);
    out.push('\n');
    for r in rows {
        let _ = write!(out, "{}", r.index);
        for p in paths {
            let _ = write!(out, ",{}", opt(r.value(p)));
        }
        let d = r.design;
        let _ = writeln!(
            out,
            ",{},{},{},{},{},{},{},{},{},{},{},{}",
            r.status,
            opt(r.mass_kg),
            opt(d.and_then(|d| d.cone_half_angle_deg)),
            opt(d.and_then(|d| d.parachute_diameter_m)),
            opt(d.and_then(|d| d.switch_time_s)),
            opt(r.max_q_pa),
            r.iterations.map(|i| i.to_string()).unwrap_or_default(),
            opt(r.wall_s),
            r.job_id.as_deref().unwrap_or(""),
            r.start.map_or("", Start::as_str),
            r.retry_job_id.as_deref().unwrap_or(""),
            r.attempt_job_ids.join(";")
        );
    }
    out
}

/// The results as a fixed-width text table (the CLI's output).
pub fn results_table(paths: &[String], rows: &[PointRow]) -> String {
    use std::fmt::Write;
    let opt = |v: Option<f64>, d: usize| v.map_or("—".to_string(), |x| format!("{x:.d$}"));
    let mut out = String::new();
    let _ = write!(out, "{:>5}", "index");
    for p in paths {
        let _ = write!(out, " {:>24}", p);
    }
    let _ = writeln!(
        out,
        " {:>12} {:>10} {:>8} {:>7} {:>8} {:>9} {:>6} {:>8} {:>6}",
        "status", "mass_kg", "delta_c", "D0_m", "t_s1_s", "max_q_pa", "iters", "wall_s", "start"
    );
    for r in rows {
        let _ = write!(out, "{:>5}", r.index);
        for p in paths {
            let _ = write!(out, " {:>24}", opt(r.value(p), 4));
        }
        let d = r.design;
        let _ = writeln!(
            out,
            " {:>12} {:>10} {:>8} {:>7} {:>8} {:>9} {:>6} {:>8} {:>6}",
            r.status,
            opt(r.mass_kg, 2),
            opt(d.and_then(|d| d.cone_half_angle_deg), 3),
            opt(d.and_then(|d| d.parachute_diameter_m), 2),
            opt(d.and_then(|d| d.switch_time_s), 2),
            opt(r.max_q_pa, 1),
            r.iterations.map_or("—".into(), |i| i.to_string()),
            opt(r.wall_s, 1),
            r.start.map_or("", Start::as_str)
        );
    }
    out
}

/// Point counts by status.
pub fn counts(rows: &[PointRow]) -> Value {
    let mut m = Map::new();
    for r in rows {
        let key = r.status.as_str();
        let n = m.get(key).and_then(Value::as_u64).unwrap_or(0);
        m.insert(key.to_string(), Value::from(n + 1));
    }
    Value::Object(m)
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
        assert_eq!(c.constraints.q_max_pa, Some(400.0));
        assert_eq!(c.wind.scale, 0.5);
        assert!(c.name.contains("constraints.q_max_pa=400"), "{}", c.name);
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
        assert_eq!(c.name.chars().count(), MAX_NAME_CHARS);
        assert!(
            c.name.ends_with(" [constraints.q_max_pa=500]"),
            "{}",
            c.name
        );
    }

    #[test]
    fn paths_reach_nested_optional_and_integer_fields() {
        let base = Case::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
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
        assert_eq!(c.solver.max_iterations, Some(7));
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

    #[test]
    fn results_csv_has_one_column_per_path() {
        let rows = vec![PointRow {
            index: 0,
            values: json!({"constraints.q_max_pa": 1000, "wind.scale": 0.5}),
            job_id: Some("j".into()),
            status: JobStatus::Converged,
            iterations: Some(41),
            mass_kg: Some(3088.2),
            max_q_pa: Some(999.0),
            design: Some(DesignRow {
                cone_half_angle_deg: Some(19.2),
                parachute_diameter_m: Some(13.8),
                switch_time_s: Some(-33.3),
            }),
            wall_s: Some(1.5),
            start: Some(Start::Guess),
            retry_job_id: Some("j".into()),
            attempt_job_ids: vec!["w".into(), "j".into()],
        }];
        let paths = vec!["constraints.q_max_pa".to_string(), "wind.scale".to_string()];
        let csv = results_csv(&paths, &rows);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "index,constraints.q_max_pa,wind.scale,status,mass_kg,cone_half_angle_deg,parachute_diameter_m,switch_time_s,max_q_pa,iterations,wall_s,job_id,start,retry_job_id,attempt_job_ids"
        );
        assert_eq!(
            lines[1],
            "0,1000,0.5,converged,3088.2,19.2,13.8,-33.3,999,41,1.5,j,guess,j,w;j"
        );
        assert_eq!(counts(&rows), json!({"converged": 1}));
    }
}
