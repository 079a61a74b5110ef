//! What handlers share: the [`Identity`] extractor and its checks, query
//! parameters, request bodies, and the job lookups every job route starts with.

use std::collections::HashMap;

use axum::extract::FromRequestParts;
use axum::http::StatusCode;
use axum::http::request::Parts;
use serde::Serialize;

use super::AppState;
use super::error::{ApiError, TeamError};
use crate::store::JobRecord;
use crate::team::{Identity, Role};

impl Identity {
    /// 403 unless this identity has at least `role`.
    pub fn require(&self, role: Role) -> Result<(), TeamError> {
        if self.role >= role {
            Ok(())
        } else {
            Err(TeamError::Forbidden(format!(
                "this needs the {role} role; token {:?} is {}",
                self.name, self.role
            )))
        }
    }

    /// 403 unless this identity may change a resource owned by `owner`.
    pub fn require_modify(&self, owner: &str, what: &str) -> Result<(), TeamError> {
        if self.may_modify(owner) {
            Ok(())
        } else if self.role < Role::Editor {
            self.require(Role::Editor)
        } else {
            Err(TeamError::Forbidden(format!(
                "{what} is owned by {owner:?}: only its owner or an admin may change it"
            )))
        }
    }
}

/// The identity the middleware attached to the request.
impl<S: Send + Sync> FromRequestParts<S> for Identity {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, Self::Rejection> {
        parts
            .extensions
            .get::<Identity>()
            .cloned()
            .ok_or(ApiError::Team(TeamError::Unauthorized(
                "a bearer token is required",
            )))
    }
}

/// A request body, or the error its rejection earns: `too_large` past the
/// route's body limit, `invalid(reason)` for any other (each route names
/// its own field and error kind).
pub fn body_or(
    body: Result<axum::body::Bytes, axum::extract::rejection::BytesRejection>,
    too_large: ApiError,
    invalid: impl FnOnce(String) -> ApiError,
) -> Result<axum::body::Bytes, ApiError> {
    body.map_err(|r| {
        if r.status() == StatusCode::PAYLOAD_TOO_LARGE {
            too_large
        } else {
            invalid(r.body_text())
        }
    })
}

/// Parse a JSON body into `T`, naming the failing field.
pub fn parse_body<T: serde::de::DeserializeOwned>(bytes: &[u8]) -> Result<T, TeamError> {
    let mut de = serde_json::Deserializer::from_slice(bytes);
    serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." || path.is_empty() {
            "(body)".to_string()
        } else {
            path
        };
        TeamError::invalid(field, e.inner().to_string())
    })
}

/// A query parameter; empty counts as absent (an empty filter is no filter).
pub fn param<'a>(q: &'a HashMap<String, String>, name: &str) -> Option<&'a str> {
    q.get(name).map(String::as_str).filter(|s| !s.is_empty())
}

/// A text filter parameter (`name`, `owner`, `q`, `study_id`): as
/// [`param`], at most [`crate::user_text::MAX_FILTER_CHARS`].
pub fn filter_param<'a>(
    q: &'a HashMap<String, String>,
    name: &str,
) -> Result<Option<&'a str>, ApiError> {
    let Some(v) = param(q, name) else {
        return Ok(None);
    };
    crate::user_text::check_filter(v).map_err(|message| ApiError::BadQuery {
        field: name.to_string(),
        message,
    })?;
    Ok(Some(v))
}

/// An integer parameter; empty (`limit=`) is an error, not "absent", as in
/// the spec (an empty filter, by contrast, means no filter).
pub fn int_param<T: std::str::FromStr>(
    q: &HashMap<String, String>,
    name: &str,
) -> Result<Option<T>, ApiError> {
    q.get(name)
        .map(|s| {
            s.parse::<T>().map_err(|_| ApiError::BadQuery {
                field: name.to_string(),
                message: format!("{s:?} is not a non-negative integer"),
            })
        })
        .transpose()
}

/// Split a list's query into its checked `tag`s, which may repeat
/// (resources carrying every one), and the other parameters, which may not.
/// Jobs and studies alike.
pub fn tag_params(
    pairs: Vec<(String, String)>,
) -> Result<(Vec<String>, HashMap<String, String>), ApiError> {
    let tags: Vec<String> = pairs
        .iter()
        .filter(|(k, v)| k == "tag" && !v.is_empty())
        .map(|(_, v)| v.clone())
        .collect();
    for t in &tags {
        crate::team::check_tag(t).map_err(|message| ApiError::BadQuery {
            field: "tag".into(),
            message,
        })?;
    }
    let rest = pairs.into_iter().filter(|(k, _)| k != "tag").collect();
    Ok((tags, rest))
}

/// Links of a job.
#[derive(Debug, Serialize)]
pub struct Links {
    #[serde(rename = "self")]
    pub self_: String,
    pub events: String,
    pub result: String,
    pub iterations: String,
    pub cancel: String,
    pub trajectory: String,
    pub history: String,
    pub export: String,
}

pub fn links(id: &str) -> Links {
    let base = format!("/v1/jobs/{id}");
    Links {
        events: format!("{base}/events"),
        result: format!("{base}/result"),
        iterations: format!("{base}/iterations"),
        cancel: format!("{base}/cancel"),
        trajectory: format!("{base}/trajectory"),
        history: format!("{base}/history"),
        export: format!("{base}/export"),
        self_: base,
    }
}

/// The job, or 404 `not_found`.
pub async fn load(state: &AppState, id: &str) -> Result<JobRecord, ApiError> {
    state
        .store
        .job(id)
        .await?
        .ok_or_else(|| ApiError::JobNotFound(id.to_string()))
}

/// The job, if `who` may change it: an editor who owns it, or an admin.
pub async fn load_modifiable(
    state: &AppState,
    who: &Identity,
    id: &str,
) -> Result<JobRecord, ApiError> {
    who.require(Role::Editor)?;
    let rec = load(state, id).await?;
    who.require_modify(&rec.owner, "this job")?;
    Ok(rec)
}
