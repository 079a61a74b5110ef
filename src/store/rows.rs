//! Rows as the database returns them (`FromRow`, by column name), and their
//! conversion to the records the rest of the service uses. Integers are
//! `i64` and reals `f64` on both backends (INTEGER/REAL in SQLite,
//! BIGINT/DOUBLE PRECISION in PostgreSQL).

use serde_json::Value;

use super::{JobRecord, Progress, StoreError, Transition};
use crate::case::{JobCase, ProblemKind};
use crate::result::{DesignOut, EntryIterationOut, ProgressEvent, SolvePhase, SolveStage};
use crate::status::JobStatus;

fn to_u32(v: i64) -> u32 {
    u32::try_from(v).unwrap_or(0)
}

/// The columns every job read selects.
pub(crate) const JOB_COLUMNS: &str = "id, name, problem, status, created_at, started_at, finished_at, case_json,
     progress_iteration, progress_cost, progress_psi_norm, progress_gamma, mass_kg, max_q_pa, error, attempts,
     owner, note, annotation_version, source_json, study_id, study_index,
     progress_phase, progress_mass_kg, progress_max_q_pa, objective_value";

#[derive(sqlx::FromRow)]
pub(crate) struct JobRow {
    id: String,
    name: String,
    problem: ProblemKind,
    status: JobStatus,
    created_at: String,
    started_at: Option<String>,
    finished_at: Option<String>,
    case_json: String,
    progress_iteration: Option<i64>,
    progress_cost: Option<f64>,
    progress_psi_norm: Option<f64>,
    progress_gamma: Option<f64>,
    mass_kg: Option<f64>,
    max_q_pa: Option<f64>,
    error: Option<String>,
    attempts: i64,
    owner: String,
    note: String,
    annotation_version: i64,
    source_json: Option<String>,
    study_id: Option<String>,
    study_index: Option<i64>,
    progress_phase: Option<SolvePhase>,
    progress_mass_kg: Option<f64>,
    progress_max_q_pa: Option<f64>,
    objective_value: Option<f64>,
}

impl TryFrom<JobRow> for JobRecord {
    type Error = StoreError;

    fn try_from(r: JobRow) -> Result<JobRecord, StoreError> {
        let case = JobCase::from_stored(&r.case_json)
            .map_err(|e| StoreError::Decode(format!("case of job {}: {e}", r.id)))?;
        let progress = r.progress_iteration.map(|it| Progress {
            iteration: to_u32(it),
            cost: r.progress_cost,
            psi_norm: r.progress_psi_norm,
            gamma: r.progress_gamma,
            phase: r.progress_phase,
            mass_kg: r.progress_mass_kg,
            max_q_pa: r.progress_max_q_pa,
        });
        Ok(JobRecord {
            id: r.id,
            name: r.name,
            problem: r.problem,
            status: r.status,
            created_at: r.created_at,
            started_at: r.started_at,
            finished_at: r.finished_at,
            case,
            progress,
            mass_kg: r.mass_kg,
            max_q_pa: r.max_q_pa,
            objective_value: r.objective_value,
            error: r.error,
            attempts: to_u32(r.attempts),
            owner: r.owner,
            note: r.note,
            annotation_version: to_u32(r.annotation_version),
            tags: Vec::new(),
            source: r
                .source_json
                .and_then(|s| serde_json::from_str::<Value>(&s).ok()),
            study_id: r.study_id,
            study_index: r.study_index.and_then(|i| u32::try_from(i).ok()),
        })
    }
}

/// The columns every iteration read selects.
pub(crate) const ITERATION_COLUMNS: &str =
    "iteration, cost, mass_kg, penalty, psi_norm, gamma, step_scale,
     cone_half_angle_deg, parachute_diameter_m, switch_time_s, max_q_pa, phase,
     ignition_time_s, max_thrust_n, propellant_mass_kg, stage, stage_iteration, stage_step_s,
     entry_round, entry_objective_value, entry_max_violation_in_tolerances, entry_step_norm_rad,
     entry_bound_excess";

#[derive(sqlx::FromRow)]
pub(crate) struct IterationRow {
    iteration: i64,
    cost: Option<f64>,
    mass_kg: Option<f64>,
    penalty: Option<f64>,
    psi_norm: Option<f64>,
    gamma: Option<f64>,
    step_scale: Option<f64>,
    cone_half_angle_deg: Option<f64>,
    parachute_diameter_m: Option<f64>,
    switch_time_s: Option<f64>,
    max_q_pa: Option<f64>,
    phase: SolvePhase,
    ignition_time_s: Option<f64>,
    max_thrust_n: Option<f64>,
    propellant_mass_kg: Option<f64>,
    stage: Option<SolveStage>,
    stage_iteration: Option<i64>,
    stage_step_s: Option<f64>,
    entry_round: Option<i64>,
    entry_objective_value: Option<f64>,
    entry_max_violation_in_tolerances: Option<f64>,
    entry_step_norm_rad: Option<f64>,
    entry_bound_excess: Option<f64>,
}

fn nan_if_null(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

impl From<IterationRow> for ProgressEvent {
    fn from(r: IterationRow) -> ProgressEvent {
        ProgressEvent {
            iteration: to_u32(r.iteration),
            // A row from before stages were stored: a main iteration.
            stage: r.stage.unwrap_or_default(),
            stage_iteration: to_u32(r.stage_iteration.unwrap_or(r.iteration)),
            stage_step_s: r.stage_step_s,
            cost: nan_if_null(r.cost),
            mass_kg: nan_if_null(r.mass_kg),
            penalty: nan_if_null(r.penalty),
            psi_norm: nan_if_null(r.psi_norm),
            gamma: nan_if_null(r.gamma),
            step_scale: nan_if_null(r.step_scale),
            design: DesignOut {
                cone_half_angle_deg: nan_if_null(r.cone_half_angle_deg),
                parachute_diameter_m: r.parachute_diameter_m,
                switch_time_s: r.switch_time_s,
                ignition_time_s: r.ignition_time_s,
                max_thrust_n: r.max_thrust_n,
                propellant_mass_kg: r.propellant_mass_kg,
            },
            max_q_pa: nan_if_null(r.max_q_pa),
            phase: r.phase,
            entry: r.entry_round.map(|round| EntryIterationOut {
                round: to_u32(round),
                objective_value: nan_if_null(r.entry_objective_value),
                max_violation_in_tolerances: nan_if_null(r.entry_max_violation_in_tolerances),
                step_norm_rad: nan_if_null(r.entry_step_norm_rad),
                bound_excess: r.entry_bound_excess,
            }),
        }
    }
}

#[derive(sqlx::FromRow)]
pub(crate) struct TransitionRow {
    event_id: i64,
    status: JobStatus,
    at: String,
}

impl From<TransitionRow> for Transition {
    fn from(r: TransitionRow) -> Transition {
        Transition {
            event_id: r.event_id.max(0) as u64,
            status: r.status,
            at: r.at,
        }
    }
}
