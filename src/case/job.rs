//! A job's case: a planar [`Case`] or a 3-DOF [`Entry3dofCase`], told apart
//! by its `problem` ([`super::is_entry_3dof`]). The service stores, lists
//! and runs either; each keeps its own format and result.

use serde::{Deserialize, Deserializer, Serialize};
use serde_json::Value;

use super::entry_3dof::{self, Entry3dofCase};
use super::{Case, CaseError, Problem};

/// The problem a job poses, as its row stores it (the `problem` column)
/// and the API names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, sqlx::Type)]
#[serde(rename_all = "snake_case")]
#[sqlx(type_name = "TEXT", rename_all = "snake_case")]
pub enum ProblemKind {
    Glide,
    GlideParachute,
    GlideParachutePowered,
    /// The 3-DOF entry over a round rotating planet (docs/entry_3dof.md).
    #[serde(rename = "entry_3dof")]
    #[sqlx(rename = "entry_3dof")]
    Entry3dof,
}

impl ProblemKind {
    pub const ALL: [ProblemKind; 4] = [
        ProblemKind::Glide,
        ProblemKind::GlideParachute,
        ProblemKind::GlideParachutePowered,
        ProblemKind::Entry3dof,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            ProblemKind::Glide => Problem::Glide.as_str(),
            ProblemKind::GlideParachute => Problem::GlideParachute.as_str(),
            ProblemKind::GlideParachutePowered => Problem::GlideParachutePowered.as_str(),
            ProblemKind::Entry3dof => entry_3dof::PROBLEM,
        }
    }

    pub fn parse(name: &str) -> Option<ProblemKind> {
        ProblemKind::ALL.into_iter().find(|p| p.as_str() == name)
    }
}

impl From<Problem> for ProblemKind {
    fn from(p: Problem) -> ProblemKind {
        match p {
            Problem::Glide => ProblemKind::Glide,
            Problem::GlideParachute => ProblemKind::GlideParachute,
            Problem::GlideParachutePowered => ProblemKind::GlideParachutePowered,
        }
    }
}

impl std::fmt::Display for ProblemKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A job's case, serialised as the case itself (no wrapper).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum JobCase {
    Planar(Case),
    Entry3dof(Entry3dofCase),
}

impl JobCase {
    /// Parse and validate case text of either format; the error names the
    /// field and the rule.
    pub fn from_json(text: &str) -> Result<JobCase, CaseError> {
        if super::is_entry_3dof(text) {
            Entry3dofCase::from_json(text).map(JobCase::Entry3dof)
        } else {
            Case::from_json(text).map(JobCase::Planar)
        }
    }

    /// Read a case as stored (validated when it was accepted).
    pub fn from_stored(text: &str) -> Result<JobCase, serde_json::Error> {
        if super::is_entry_3dof(text) {
            serde_json::from_str(text).map(JobCase::Entry3dof)
        } else {
            serde_json::from_str(text).map(JobCase::Planar)
        }
    }

    pub fn problem(&self) -> ProblemKind {
        match self {
            JobCase::Planar(c) => c.problem.into(),
            JobCase::Entry3dof(_) => ProblemKind::Entry3dof,
        }
    }

    pub fn name(&self) -> &str {
        match self {
            JobCase::Planar(c) => &c.name,
            JobCase::Entry3dof(c) => &c.name,
        }
    }

    /// The planar case, if it is one.
    pub fn planar(&self) -> Option<&Case> {
        match self {
            JobCase::Planar(c) => Some(c),
            JobCase::Entry3dof(_) => None,
        }
    }

    /// The job this case starts from (planar cases only).
    pub fn warm_start_job_id(&self) -> Option<&str> {
        self.planar()
            .and_then(|c| c.warm_start.as_ref())
            .map(|w| w.job_id.as_str())
    }
}

impl<'de> Deserialize<'de> for JobCase {
    /// A stored case (a study's base case): the format its `problem` names.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<JobCase, D::Error> {
        let v = Value::deserialize(d)?;
        JobCase::from_value_unchecked(ProblemKind::of_value(&v), v)
            .map_err(serde::de::Error::custom)
    }
}

impl ProblemKind {
    /// The kind of a case as JSON: `entry_3dof` by its `problem`, else planar.
    pub fn of_value(v: &Value) -> ProblemKind {
        match v.get("problem").and_then(Value::as_str) {
            Some(entry_3dof::PROBLEM) => ProblemKind::Entry3dof,
            Some(p) => ProblemKind::parse(p).unwrap_or(ProblemKind::Glide),
            None => ProblemKind::Glide,
        }
    }
}

impl JobCase {
    /// Read a case of `kind` from JSON without the rules beyond its types.
    pub fn from_value_unchecked(kind: ProblemKind, v: Value) -> Result<JobCase, serde_json::Error> {
        match kind {
            ProblemKind::Entry3dof => serde_json::from_value(v).map(JobCase::Entry3dof),
            _ => serde_json::from_value(v).map(JobCase::Planar),
        }
    }

    /// Apply every rule of the case's format; the error names the field.
    pub fn validate(&self) -> Result<(), CaseError> {
        match self {
            JobCase::Planar(c) => c.validate(),
            JobCase::Entry3dof(c) => c.problem().map(|_| ()),
        }
    }

    pub fn set_name(&mut self, name: String) {
        match self {
            JobCase::Planar(c) => c.name = name,
            JobCase::Entry3dof(c) => c.name = name,
        }
    }

    /// The 3-DOF case, if it is one.
    pub fn entry_3dof(&self) -> Option<&Entry3dofCase> {
        match self {
            JobCase::Entry3dof(c) => Some(c),
            JobCase::Planar(_) => None,
        }
    }
}

impl From<Case> for JobCase {
    fn from(c: Case) -> JobCase {
        JobCase::Planar(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_formats_parse_and_name_their_problem() {
        let planar =
            JobCase::from_json(include_str!("../../examples/glide_baseline.json")).unwrap();
        assert_eq!(planar.problem(), ProblemKind::Glide);
        let entry =
            JobCase::from_json(include_str!("../../examples/shuttle_max_crossrange.json")).unwrap();
        assert_eq!(entry.problem(), ProblemKind::Entry3dof);
        let text = serde_json::to_string(&entry).unwrap();
        assert_eq!(JobCase::from_stored(&text).unwrap(), entry);
        for p in ProblemKind::ALL {
            assert_eq!(ProblemKind::parse(p.as_str()), Some(p));
            assert_eq!(
                serde_json::to_value(p).unwrap(),
                serde_json::Value::from(p.as_str())
            );
        }
    }
}
