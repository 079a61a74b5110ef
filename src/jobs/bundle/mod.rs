//! Result bundles (`edlopt-bundle/1`): a finished job as exported, and the
//! checks an import makes before anything is stored (docs/service.md
//! "Sharing"). [`check_import`] reads a bundle's bytes and either names the
//! first field that is malformed or that its own case does not reproduce,
//! or hands back what to store. Blocking (it re-flies the result): run it
//! off the async runtime.

mod check;
mod entry;
mod fields;

use std::sync::atomic::AtomicBool;

use serde::Deserialize;
use serde::de::IgnoredAny;
use serde_json::value::RawValue;
use serde_json::{Value, json};

use crate::case::{Case, JobCase, MAX_ITERATIONS, is_entry_3dof};
use crate::optimizer::{self, Interrupt, NoObserver, StartPoint};
use crate::result::{ProgressEvent, SolveResult, bounded_vec};
use crate::status::JobStatus;
use crate::store::{EncodedResult, blob};
use crate::team;

pub use check::{Tolerance, compare, tolerances};

/// Format name of an exported bundle.
pub const BUNDLE_FORMAT: &str = "edlopt-bundle/1";
/// Most iteration events a bundle may carry: one per iteration a solve may
/// run (0 to [`MAX_ITERATIONS`]); a case's own `solver.max_iterations`
/// bounds it further.
pub const MAX_BUNDLE_ITERATIONS: usize = MAX_ITERATIONS as usize + 1;

/// A bundle field that is malformed or does not reproduce: the 422 of an import.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct BundleError {
    /// Dotted path of the field (`result.mass_kg.total`, `source.server`).
    pub field: String,
    pub message: String,
}

impl BundleError {
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> BundleError {
        BundleError {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// A bundle as read, before any check but its types and sizes.
#[derive(Debug, Deserialize)]
struct Bundle {
    format: String,
    /// Kept as text: the case parser reads it (and names its fields) itself.
    case: Box<RawValue>,
    /// Kept as text: read as the case's problem's result.
    result: Box<RawValue>,
    #[serde(default, deserialize_with = "bounded_iterations")]
    iterations: Vec<ProgressEvent>,
    #[serde(default, deserialize_with = "bounded_tags")]
    tags: Vec<String>,
    #[serde(default)]
    note: String,
    created_at: Option<String>,
    finished_at: Option<String>,
    source: Option<BundleSource>,
    // Informational; the importer becomes the owner.
    #[serde(default, rename = "owner")]
    _owner: IgnoredAny,
}

fn bounded_iterations<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Vec<ProgressEvent>, D::Error> {
    bounded_vec::<D, ProgressEvent, MAX_BUNDLE_ITERATIONS>(d)
}

fn bounded_tags<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<String>, D::Error> {
    bounded_vec::<D, String, { team::MAX_TAGS }>(d)
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BundleSource {
    server: String,
    job_id: Option<String>,
}

/// An import that passed every check: what to store.
#[derive(Debug)]
pub struct CheckedImport {
    pub case: JobCase,
    /// The stated result, as given and encoded for the store (a planar
    /// result: every re-derivable value of it agreed with the re-flight).
    pub result: EncodedResult,
    pub status: JobStatus,
    /// What was compared, for the answer's `check`: the stated and re-flown
    /// entry miss and the tolerances (planar); the stated terminal misses
    /// and `reflown` null (`entry_3dof`, not re-flown).
    pub check: Value,
    pub iterations: Vec<ProgressEvent>,
    pub tags: Vec<String>,
    pub note: String,
    /// `{"server", "job_id"}`, normalised.
    pub source: Value,
    /// In the stored form (UTC, milliseconds); `None` if the bundle had none.
    pub created_at: Option<String>,
}

/// A bundle's case and result, checked, ready to store.
struct Checked {
    case: JobCase,
    result: EncodedResult,
    status: JobStatus,
    check: Value,
}

fn encoded(
    r: Result<EncodedResult, crate::store::StoreError>,
) -> Result<EncodedResult, BundleError> {
    r.map_err(|e| BundleError::new("result", e.to_string()))
}

/// The planar case and result: the case validated, the result's fields
/// held to it, then compared with its re-flight.
fn check_planar(bundle: &Bundle) -> Result<Checked, BundleError> {
    let case = Case::from_json(bundle.case.get())
        .map_err(|e| BundleError::new(format!("case.{}", e.field), e.rule))?;
    let result: SolveResult = parse_result(&bundle.result)?;
    fields::check_result(&case, &result)?;
    fields::check_iterations(&case, &bundle.iterations)?;
    let reflown = reflight(&case, &result);
    compare(&case, &result, &reflown)?;
    Ok(Checked {
        check: json!({
            "stated": result.constraint_violation,
            "reflown": reflown.constraint_violation,
            "tolerances": tolerances(),
        }),
        status: JobStatus::from(result.status),
        result: encoded(blob::encode(&result))?,
        case: JobCase::Planar(case),
    })
}

fn check_entry(bundle: &Bundle) -> Result<Checked, BundleError> {
    let (case, result) = entry::check(&bundle.case, &bundle.result, &bundle.iterations)?;
    Ok(Checked {
        check: json!({"stated": result.terminal, "reflown": Value::Null}),
        status: JobStatus::from(result.status),
        result: encoded(blob::encode_entry(&result))?,
        case: JobCase::Entry3dof(case),
    })
}

/// A bundle's result as `T`, the failing field named under `result`.
pub(super) fn parse_result<T: serde::de::DeserializeOwned>(
    raw: &RawValue,
) -> Result<T, BundleError> {
    let mut de = serde_json::Deserializer::from_str(raw.get());
    serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." || path.is_empty() {
            "result".to_string()
        } else {
            format!("result.{path}")
        };
        BundleError::new(field, e.inner().to_string())
    })
}

/// Check a bundle's bytes: its types and sizes, every field's form, then
/// its result against a re-flight on its case ([`compare`]). `server` is
/// the `source.server` of a bundle that has no source.
pub fn check_import(bytes: Vec<u8>, server: &str) -> Result<CheckedImport, BundleError> {
    let bundle: Bundle = parse(&bytes)?;
    // The typed bundle is all that is needed from here on.
    drop(bytes);
    if bundle.format != BUNDLE_FORMAT {
        return Err(BundleError::new(
            "format",
            format!(
                "{:?} is not {BUNDLE_FORMAT:?}",
                fields::excerpt(&bundle.format)
            ),
        ));
    }
    let tags = team::normalise_tags(&bundle.tags).map_err(|(f, m)| BundleError::new(f, m))?;
    fields::check_note(&bundle.note)?;
    let source = match &bundle.source {
        Some(s) => fields::source(&s.server, s.job_id.as_deref())?,
        None => json!({"server": server, "job_id": Value::Null}),
    };
    let created_at = bundle
        .created_at
        .as_deref()
        .map(|t| fields::time("created_at", t))
        .transpose()?;
    if let Some(t) = &bundle.finished_at {
        fields::time("finished_at", t)?;
    }
    let checked = if is_entry_3dof(bundle.case.get()) {
        check_entry(&bundle)?
    } else {
        check_planar(&bundle)?
    };
    Ok(CheckedImport {
        case: checked.case,
        result: checked.result,
        status: checked.status,
        check: checked.check,
        iterations: bundle.iterations,
        tags,
        note: bundle.note,
        source,
        created_at,
    })
}

/// Read the bundle's JSON, naming the failing field.
fn parse(bytes: &[u8]) -> Result<Bundle, BundleError> {
    let mut de = serde_json::Deserializer::from_slice(bytes);
    let bundle: Bundle = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." || path.is_empty() {
            "(body)".to_string()
        } else {
            path
        };
        BundleError::new(field, e.inner().to_string())
    })?;
    de.end()
        .map_err(|e| BundleError::new("(body)", format!("data after the bundle: {e}")))?;
    Ok(bundle)
}

/// Re-fly a result on its case: its design and control grid as recorded
/// ([`optimizer::reflight`]); for a result stored before the grid was
/// recorded, a solve with no iterations from the start point its
/// trajectory's columns give (the warm-start path), which reproduces a
/// glide result but not the partial steps at a coupled result's switches.
pub fn reflight(case: &Case, result: &SolveResult) -> SolveResult {
    if let Some(r) = optimizer::reflight(case, result) {
        return r;
    }
    let mut c = case.clone();
    c.solver.max_iterations = Some(0);
    c.warm_start = None;
    let start = StartPoint::from_result(result);
    optimizer::solve(
        &c,
        Some(&start),
        &mut NoObserver,
        Interrupt::new(&AtomicBool::new(false)),
    )
}
