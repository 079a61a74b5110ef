//! Annotations of a job or a study (`PATCH` with tags, a note and the
//! version the change is based on): the checks and the store update both
//! resources share.

use axum::Json;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use serde::Deserialize;
use serde_json::{Value, json};
use tracing::info;

use super::AppState;
use super::error::{ApiError, TeamError};
use super::extract::{body_or, parse_body};
use crate::store::team::{AnnotateOutcome, AnnotationPatch, Annotations};
use crate::team::{self, Identity, ResourceKind, Role};

fn body_bytes(body: Result<Bytes, BytesRejection>) -> Result<Bytes, ApiError> {
    body_or(body, ApiError::PayloadTooLarge, |why| {
        TeamError::invalid("(body)", why).into()
    })
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PatchBody {
    tags: Option<Vec<String>>,
    note: Option<String>,
    /// A JSON number: `3` and `3.0` are the same integer to JSON Schema.
    version: Option<f64>,
}

pub fn annotations_json(a: &Annotations) -> Value {
    json!({"owner": a.owner, "tags": a.tags, "note": a.note, "annotation_version": a.version})
}

/// Check a patch body: tags, note size, a version.
fn check_patch(bytes: &[u8]) -> Result<AnnotationPatch, TeamError> {
    let body: PatchBody = parse_body(bytes)?;
    let Some(version) = body.version else {
        return Err(TeamError::invalid(
            "version",
            "required: the annotation_version the change is based on (GET the job or study first)",
        ));
    };
    if !(version >= 0.0 && version.fract() == 0.0 && version <= f64::from(u32::MAX)) {
        return Err(TeamError::invalid(
            "version",
            "must be a whole number from 0 to 4294967295",
        ));
    }
    let version = version as u32;
    let tags = body
        .tags
        .map(|t| team::normalise_tags(&t))
        .transpose()
        .map_err(|(f, m)| TeamError::invalid(f, m))?;
    if let Some(n) = &body.note {
        team::check_note(n).map_err(|m| TeamError::invalid("note", m))?;
    }
    Ok(AnnotationPatch {
        tags,
        note: body.note,
        expected_version: version,
    })
}

/// The 404 of a missing resource of `kind`.
fn not_found(kind: ResourceKind, id: &str) -> ApiError {
    match kind {
        ResourceKind::Job => ApiError::JobNotFound(id.to_string()),
        ResourceKind::Study => ApiError::StudyNotFound(id.to_string()),
    }
}

/// Apply a checked patch to a resource of any kind (a job or a study).
async fn annotate(
    state: &AppState,
    kind: ResourceKind,
    id: &str,
    who: &Identity,
    patch: &AnnotationPatch,
) -> Result<Annotations, ApiError> {
    let Some(cur) = state.store.annotations(kind, id).await? else {
        return Err(not_found(kind, id));
    };
    who.require_modify(&cur.owner, "this resource")?;
    match state.store.annotate(kind, id, patch, &who.name).await? {
        AnnotateOutcome::Updated(a) => Ok(a),
        AnnotateOutcome::Conflict(a) => Err(TeamError::VersionConflict {
            sent: patch.expected_version,
            current: a.version,
            annotations: annotations_json(&a),
        }
        .into()),
        AnnotateOutcome::NotFound => Err(not_found(kind, id)),
    }
}

/// `PATCH` of a job or a study: `{"tags", "note", "version"}`.
pub async fn patch_resource(
    state: &AppState,
    kind: ResourceKind,
    id: &str,
    who: &Identity,
    body: Result<Bytes, BytesRejection>,
) -> Result<Json<Value>, ApiError> {
    who.require(Role::Editor)?;
    let bytes = body_bytes(body)?;
    // 404 before 422: a missing resource is the first thing wrong.
    if state.store.annotations(kind, id).await?.is_none() {
        return Err(not_found(kind, id));
    }
    let patch = check_patch(&bytes)?;
    let a = annotate(state, kind, id, who, &patch).await?;
    info!(?kind, id, by = %who.name, version = a.version, "annotated");
    let mut v = annotations_json(&a);
    v["id"] = json!(id);
    Ok(Json(v))
}
