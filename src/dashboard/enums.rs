//! `GET /dashboard/enums.json`: the vocabularies the page shows and filters
//! by (job statuses, problems, phases, roles, ...), read off the Rust enums
//! themselves. Each list is the enum's serde variant names, as serde's
//! derive declares them, so a variant added to an enum is in the page's
//! list without anyone keeping a second list.

use axum::Json;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde::de::{self, Deserializer, Visitor};
use serde_json::{Value, json};

use crate::case::entry_3dof::{FieldName, ObjectiveName};
use crate::case::{Direction, Problem, ProblemKind, QFormulation, WindDirection, WindProfile};
use crate::result::SolvePhase;
use crate::status::JobStatus;
use crate::status::StudyStatus;
use crate::study::StudyKind;
use crate::team::Role;

/// The variant names of a unit-variant enum with derived `Deserialize`, in
/// declaration order (serde's `VARIANTS`, renamed as the enum's serde
/// attributes say).
pub fn variants<'de, T: Deserialize<'de>>() -> &'static [&'static str] {
    let mut probe = Probe(&[]);
    // The probe refuses every value after noting the variants: the error is expected.
    let _ = T::deserialize(&mut probe);
    probe.0
}

/// A deserializer that only records the variant list `deserialize_enum` is
/// given.
struct Probe(&'static [&'static str]);

#[derive(Debug)]
struct Probed;

impl std::fmt::Display for Probed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("variants noted")
    }
}

impl std::error::Error for Probed {}

impl de::Error for Probed {
    fn custom<T: std::fmt::Display>(_: T) -> Self {
        Probed
    }
}

impl<'de> Deserializer<'de> for &mut Probe {
    type Error = Probed;

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        variants: &'static [&'static str],
        _visitor: V,
    ) -> Result<V::Value, Probed> {
        self.0 = variants;
        Err(Probed)
    }

    fn deserialize_any<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, Probed> {
        Err(Probed)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map struct identifier ignored_any
    }
}

/// The statuses `pred` holds for, by name.
fn statuses(pred: impl Fn(JobStatus) -> bool) -> Vec<&'static str> {
    variants::<JobStatus>()
        .iter()
        .copied()
        .filter(|s| JobStatus::parse(s).is_some_and(&pred))
        .collect()
}

/// The page's vocabularies, as one JSON object.
pub fn enums() -> Value {
    let parachute: Vec<&str> = variants::<Problem>()
        .iter()
        .copied()
        .filter(|p| Problem::parse(p).is_some_and(|p| p != Problem::Glide))
        .collect();
    json!({
        "job_statuses": variants::<JobStatus>(),
        "terminal_statuses": statuses(JobStatus::is_terminal),
        // A result of these carries no flown trajectory to draw.
        "no_trajectory_statuses": statuses(|s| matches!(s, JobStatus::OutOfModel | JobStatus::Failed)),
        // Every problem a job can pose, the 3-DOF entry's included.
        "problems": variants::<ProblemKind>(),
        "parachute_problems": parachute,
        // An entry_3dof case's objectives and its state fields (terminal targets, the stop).
        "entry_3dof_objectives": variants::<ObjectiveName>(),
        "entry_3dof_fields": variants::<FieldName>(),
        "solve_phases": variants::<SolvePhase>(),
        "roles": variants::<Role>(),
        "study_statuses": variants::<StudyStatus>(),
        "study_kinds": variants::<StudyKind>(),
        "wind_profiles": variants::<WindProfile>(),
        "wind_directions": variants::<WindDirection>(),
        "solver_directions": variants::<Direction>(),
        "q_formulations": variants::<QFormulation>(),
        "max_compare": super::MAX_COMPARE,
    })
}

pub(super) async fn enums_json() -> Response {
    Json(enums()).into_response()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lists_are_the_enums_serde_names() {
        assert_eq!(
            variants::<JobStatus>(),
            JobStatus::ALL.map(JobStatus::as_str).as_slice()
        );
        assert_eq!(
            variants::<Problem>(),
            Problem::ALL.map(Problem::as_str).as_slice()
        );
        assert_eq!(
            variants::<ProblemKind>(),
            ProblemKind::ALL.map(ProblemKind::as_str).as_slice()
        );
        assert_eq!(
            variants::<FieldName>(),
            FieldName::ALL.map(FieldName::as_str).as_slice()
        );
        assert!(variants::<ObjectiveName>().contains(&"max_final_latitude"));
        assert_eq!(variants::<Role>(), Role::ALL.map(Role::as_str).as_slice());
        assert_eq!(
            variants::<StudyStatus>(),
            StudyStatus::ALL.map(StudyStatus::as_str).as_slice()
        );
        assert_eq!(
            variants::<WindProfile>(),
            [
                "none",
                "least_extreme",
                "median_oscillatory",
                "most_extreme"
            ]
        );
        assert_eq!(
            variants::<SolvePhase>(),
            ["first_guess", "constraint", "cost"]
        );
    }

    #[test]
    fn every_list_round_trips_through_serde() {
        fn check<T: for<'de> Deserialize<'de> + serde::Serialize>() {
            for v in variants::<T>() {
                let x: T = serde_json::from_value(json!(v)).expect(v);
                assert_eq!(serde_json::to_value(&x).unwrap(), json!(v));
            }
        }
        check::<JobStatus>();
        check::<Problem>();
        check::<SolvePhase>();
        check::<Role>();
        check::<StudyStatus>();
        check::<StudyKind>();
        check::<WindProfile>();
        check::<WindDirection>();
        check::<Direction>();
        check::<QFormulation>();
        check::<ProblemKind>();
        check::<ObjectiveName>();
        check::<FieldName>();
        let e = enums();
        assert_eq!(e["terminal_statuses"].as_array().unwrap().len(), 7);
        assert_eq!(
            e["no_trajectory_statuses"],
            json!(["out_of_model", "failed"])
        );
        assert_eq!(
            e["parachute_problems"],
            json!(["glide_parachute", "glide_parachute_powered"])
        );
    }
}
