//! The study request (docs/studies.md): serde types for its shape, so that
//! unknown fields and wrong types are refused with the path of the field,
//! then the rules types cannot express (paths that name numbers, values
//! that give valid cases, the size of a grid), each naming its field.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::threshold::{MAX_ATTEMPTS, ThresholdSpec};
use super::{GridPoint, MAX_POINTS, StudyError, check_path, grid, patch, values_json};
use crate::case::{CaseError, JobCase, ProblemKind, did_you_mean};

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
#[serde(deny_unknown_fields, expecting = "an object {path, values}")]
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
    /// A planar case or an `entry_3dof` one.
    pub base_case: JobCase,
    pub sweep: Sweep,
}

/// A study as submitted. The base case stays JSON until [`JobCase::from_json`]
/// parses it, so that its refusals keep the case's own wording.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyRequest {
    #[serde(default)]
    name: Option<String>,
    base_case: Value,
    sweep: Value,
}

/// The `sweep` of a study as submitted, by its `kind`.
enum SweepRequest {
    Grid(GridRequest),
    Threshold(ThresholdRequest),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GridRequest {
    parameters: Vec<Parameter>,
    #[serde(default)]
    warm_start: Option<WarmStart>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ThresholdRequest {
    path: String,
    start: f64,
    step: f64,
    /// Defaults to `step`.
    #[serde(default)]
    min_step: Option<f64>,
    max: f64,
}

/// Deserialize `value` into `T`; a refusal names its path below `prefix`
/// (`""` for the root), with serde's rule.
fn at<T: DeserializeOwned>(prefix: &str, value: &Value) -> Result<T, StudyError> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner().to_string();
        let mut field: Vec<String> = [prefix.to_string(), path]
            .into_iter()
            .filter(|p| !p.is_empty() && p != "." && p != "?")
            .collect();
        // serde names a missing field in its parent's path: name the field.
        if let Some(missing) = inner
            .strip_prefix("missing field `")
            .and_then(|r| r.split('`').next())
        {
            field.push(missing.to_string());
        }
        let field = if field.is_empty() {
            "(study)".to_string()
        } else {
            field.join(".")
        };
        CaseError::new(field, did_you_mean(&inner))
    })
}

impl SweepRequest {
    /// The kind picks the shape. serde's internally tagged enums buffer the
    /// content and lose the path of an error inside it, so the tag is read
    /// here and the rest is deserialized with its path.
    fn parse(sweep: &Value) -> Result<SweepRequest, StudyError> {
        let Some(obj) = sweep.as_object() else {
            return Err(CaseError::new("sweep", "missing or not an object"));
        };
        let kind = obj
            .get("kind")
            .and_then(|k| StudyKind::deserialize(k).ok())
            .ok_or_else(|| CaseError::new("sweep.kind", "must be \"grid\" or \"threshold\""))?;
        let mut rest = obj.clone();
        rest.remove("kind");
        let rest = Value::Object(rest);
        Ok(match kind {
            StudyKind::Grid => SweepRequest::Grid(at("sweep", &rest)?),
            StudyKind::Threshold => SweepRequest::Threshold(at("sweep", &rest)?),
        })
    }
}

impl StudySpec {
    /// Parse and validate a study request (JSON text). Nothing about the
    /// study is kept when this fails.
    pub fn from_json(text: &str) -> Result<StudySpec, StudyError> {
        let raw: Value = serde_json::from_str(text)
            .map_err(|e| CaseError::new("(study)", format!("not JSON: {e}")))?;
        Self::from_value(&raw)
    }

    /// As [`StudySpec::from_json`], from a parsed JSON value.
    pub fn from_value(raw: &Value) -> Result<StudySpec, StudyError> {
        if !raw.is_object() {
            return Err(CaseError::new("(study)", "must be a JSON object"));
        }
        let request: StudyRequest = at("", raw)?;
        let name = request.name.unwrap_or_default();
        crate::user_text::check_name(&name).map_err(|rule| CaseError::new("name", rule))?;
        let base_case = JobCase::from_json(&request.base_case.to_string()).map_err(|e| {
            let field = if e.field == "(case)" {
                "base_case".to_string()
            } else {
                format!("base_case.{}", e.field)
            };
            CaseError::new(field, e.rule)
        })?;
        if base_case.warm_start_job_id().is_some() {
            return Err(CaseError::new(
                "base_case.warm_start",
                "a study's points start from the built-in guess or from each other; remove warm_start",
            ));
        }
        let sweep = match SweepRequest::parse(&request.sweep)? {
            SweepRequest::Grid(g) => g.validate(&base_case)?,
            SweepRequest::Threshold(_) if base_case.problem() == ProblemKind::Entry3dof => {
                return Err(CaseError::new(
                    "sweep.kind",
                    "a threshold study takes a planar case: an entry_3dof case is swept with \"kind\": \"grid\" (docs/studies.md)",
                ));
            }
            SweepRequest::Threshold(t) => Sweep::Threshold(t.validate(&base_case)?),
        };
        Ok(StudySpec {
            name,
            base_case,
            sweep,
        })
    }
}

impl GridRequest {
    fn validate(self, base: &JobCase) -> Result<Sweep, StudyError> {
        if self.parameters.is_empty() {
            return Err(CaseError::new(
                "sweep.parameters",
                "must name at least one parameter",
            ));
        }
        let mut parameters: Vec<Parameter> = Vec::with_capacity(self.parameters.len());
        let mut total: usize = 1;
        for (i, p) in self.parameters.into_iter().enumerate() {
            let p = validate_parameter(base, i, p, &parameters)?;
            total = total.saturating_mul(p.values.len());
            if total > MAX_POINTS {
                return Err(CaseError::new(
                    "sweep.parameters",
                    format!("the grid has more than {MAX_POINTS} points"),
                ));
            }
            parameters.push(p);
        }
        // Combinations may break rules that single values do not.
        for pt in grid(&parameters) {
            check_point(base, &pt)?;
        }
        Ok(Sweep::Grid {
            parameters,
            warm_start: self.warm_start.unwrap_or_default(),
        })
    }
}

/// The `i`th parameter of a grid, after the `earlier` ones: a numeric path
/// swept once, each value valid on the base case alone.
fn validate_parameter(
    base: &JobCase,
    i: usize,
    p: Parameter,
    earlier: &[Parameter],
) -> Result<Parameter, StudyError> {
    let at = format!("sweep.parameters[{i}]");
    let path = p.path.trim().to_string();
    if earlier.iter().any(|q| q.path == path) {
        return Err(CaseError::new(
            format!("{at}.path"),
            format!("{path} is swept twice"),
        ));
    }
    let Some(&first) = p.values.first() else {
        return Err(CaseError::new(
            format!("{at}.values"),
            "must hold at least one value",
        ));
    };
    check_path(base, &path, first).map_err(|e| CaseError::new(format!("{at}.path"), e))?;
    for (k, v) in p.values.iter().enumerate() {
        patch(base, &[(path.clone(), *v)]).map_err(|e| {
            CaseError::new(
                format!("{at}.values[{k}]"),
                format!("{}: {}", e.field, e.rule),
            )
        })?;
    }
    Ok(Parameter {
        path,
        values: p.values,
    })
}

fn check_point(base: &JobCase, pt: &GridPoint) -> Result<(), StudyError> {
    patch(base, &pt.values).map(|_| ()).map_err(|e| {
        CaseError::new(
            "sweep.parameters",
            format!(
                "point {} ({}) is not a valid case: {}: {}",
                pt.index,
                values_json(&pt.values),
                e.field,
                e.rule
            ),
        )
    })
}

impl ThresholdRequest {
    fn validate(self, base: &JobCase) -> Result<ThresholdSpec, StudyError> {
        let ThresholdRequest {
            path,
            start,
            step,
            min_step,
            max,
        } = self;
        let path = path.trim().to_string();
        check_path(base, &path, start).map_err(|e| CaseError::new("sweep.path", e))?;
        if step <= 0.0 {
            return Err(CaseError::new("sweep.step", "must be > 0"));
        }
        let min_step = min_step.unwrap_or(step);
        if !(min_step > 0.0 && min_step <= step) {
            return Err(CaseError::new("sweep.min_step", "must lie in (0, step]"));
        }
        if max <= start {
            return Err(CaseError::new("sweep.max", "must exceed start"));
        }
        if (max - start) / min_step > MAX_ATTEMPTS as f64 {
            return Err(CaseError::new(
                "sweep.min_step",
                format!("(max - start) / min_step must be at most {MAX_ATTEMPTS}"),
            ));
        }
        for (field, v) in [("sweep.start", start), ("sweep.max", max)] {
            patch(base, &[(path.clone(), v)])
                .map_err(|e| CaseError::new(field, format!("{}: {}", e.field, e.rule)))?;
        }
        Ok(ThresholdSpec {
            path,
            start,
            step,
            min_step,
            max,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn study(sweep: Value) -> Value {
        let glide: Value =
            serde_json::from_str(include_str!("../../examples/glide_baseline.json")).unwrap();
        json!({"name": "t", "base_case": glide, "sweep": sweep})
    }

    fn refused(v: Value) -> CaseError {
        StudySpec::from_value(&v).expect_err("must be refused")
    }

    fn a_grid() -> Value {
        json!({"kind": "grid", "parameters": [{"path": "wind.scale", "values": [0.5]}]})
    }

    #[test]
    fn an_unknown_key_is_named_by_its_path() {
        let mut v = study(a_grid());
        v["sweeps"] = json!({});
        let e = refused(v);
        assert_eq!(e.field, "sweeps");
        assert!(e.rule.contains("did you mean `sweep`"), "{}", e.rule);
        let mut v = study(a_grid());
        v["sweep"]["warm"] = json!("chain");
        let e = refused(v);
        assert_eq!(e.field, "sweep.warm");
        assert!(e.rule.contains("unknown field"), "{}", e.rule);
        let mut v = study(a_grid());
        v["sweep"]["parameters"][0]["value"] = json!([1]);
        assert_eq!(refused(v).field, "sweep.parameters[0].value");
        let e = refused(study(json!({"kind": "threshold", "path": "wind.scale",
            "start": 0, "step": 0.1, "max": 1, "min_stpe": 0.1})));
        assert_eq!(e.field, "sweep.min_stpe");
        assert!(e.rule.contains("did you mean `min_step`"), "{}", e.rule);
    }

    #[test]
    fn a_wrong_type_is_named_by_its_path() {
        let mut v = study(a_grid());
        v["name"] = json!(7);
        assert_eq!(refused(v).field, "name");
        let mut v = study(a_grid());
        v["sweep"]["parameters"][0]["path"] = json!(["wind", "scale"]);
        assert_eq!(refused(v).field, "sweep.parameters[0].path");
        let mut v = study(a_grid());
        v["sweep"]["parameters"] = json!({"path": "wind.scale"});
        assert_eq!(refused(v).field, "sweep.parameters");
        let mut v = study(a_grid());
        v["sweep"]["parameters"][0] = json!("wind.scale");
        let e = refused(v);
        assert_eq!(e.field, "sweep.parameters[0]");
        assert!(e.rule.contains("{path, values}"), "{}", e.rule);
        let e = refused(study(json!({"kind": "threshold", "path": "wind.scale",
            "start": "0", "step": 0.1, "max": 1})));
        assert_eq!(e.field, "sweep.start");
        assert!(e.rule.contains("invalid type"), "{}", e.rule);
        let mut v = study(a_grid());
        v["sweep"] = json!("grid");
        assert_eq!(refused(v).field, "sweep");
        assert_eq!(refused(json!([1])).field, "(study)");
    }

    #[test]
    fn a_missing_field_is_named_by_its_path() {
        let mut v = study(a_grid());
        v.as_object_mut().unwrap().remove("base_case");
        assert_eq!(refused(v).field, "base_case");
        let mut v = study(a_grid());
        v.as_object_mut().unwrap().remove("sweep");
        assert_eq!(refused(v).field, "sweep");
        let e = refused(study(json!({"kind": "grid", "parameters": [
            {"path": "wind.scale", "values": [0.5]}, {"path": "landing.y_m"}
        ]})));
        assert_eq!(e.field, "sweep.parameters[1].values");
        assert!(e.rule.contains("missing field"), "{}", e.rule);
        let e = refused(study(json!({"kind": "threshold", "path": "wind.scale",
            "start": 0, "step": 0.1})));
        assert_eq!(e.field, "sweep.max");
        assert_eq!(
            refused(study(json!({"parameters": []}))).field,
            "sweep.kind"
        );
    }

    #[test]
    fn a_threshold_defaults_min_step_to_step_and_the_stored_form_reads_back() {
        let s = StudySpec::from_value(&study(json!({"kind": "threshold",
            "path": " wind.scale ", "start": 0, "step": 0.1, "max": 1})))
        .unwrap();
        let Sweep::Threshold(t) = &s.sweep else {
            panic!("{s:?}")
        };
        assert_eq!((t.path.as_str(), t.min_step), ("wind.scale", 0.1));
        let stored = serde_json::to_string(&s).unwrap();
        assert_eq!(serde_json::from_str::<StudySpec>(&stored).unwrap(), s);
    }
}
