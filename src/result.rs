//! The result of a solve (docs/cases.md "Result"): the public contract a job returns.

use crate::case::AlphaBox;
use crate::dynamics::{PathQuantity, Phase, air_data};
use crate::simulator::{SimConfig, Trajectory};
pub use crate::solve_status::SolveStatus;
use std::marker::PhantomData;

use serde::de::{Error as _, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};

/// JSON has no NaN: serde_json writes a non-finite f64 as `null`. Read `null` back as NaN,
/// so that a stored result (say, of a first guess that left the model) round-trips.
fn nan_if_null<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

fn nan() -> f64 {
    f64::NAN
}

/// Most nodes a trajectory can have: the simulator's longest flight at the
/// finest step a case may ask for, and room for the partial steps (switches,
/// the drag fit's joins, the cutoff). A longer series is refused as it is
/// read, before it is held: `[0,0,...]` in a 64 MiB body would otherwise
/// take four times that.
pub const MAX_SERIES_LEN: usize =
    (crate::simulator::MAX_DURATION_S / crate::case::MIN_STEP_S) as usize + 1024;

/// Reads a JSON array of at most `MAX` elements.
struct Bounded<T, const MAX: usize>(PhantomData<T>);

impl<'de, T: Deserialize<'de>, const MAX: usize> Visitor<'de> for Bounded<T, MAX> {
    type Value = Vec<T>;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "an array of at most {MAX} elements")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
        let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(MAX).min(4096));
        while let Some(v) = seq.next_element()? {
            if out.len() == MAX {
                return Err(A::Error::invalid_length(MAX + 1, &self));
            }
            out.push(v);
        }
        Ok(out)
    }
}

/// A JSON array of at most `MAX` elements, refused as soon as it has more.
pub fn bounded_vec<'de, D: Deserializer<'de>, T: Deserialize<'de>, const MAX: usize>(
    d: D,
) -> Result<Vec<T>, D::Error> {
    d.deserialize_seq(Bounded::<T, MAX>(PhantomData))
}

/// As [`nan_if_null`], for every element of a series (at most [`MAX_SERIES_LEN`]).
fn nan_if_null_vec<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    Ok(bounded_vec::<D, Option<f64>, MAX_SERIES_LEN>(d)?
        .into_iter()
        .map(|v| v.unwrap_or(f64::NAN))
        .collect())
}

fn bounded_labels<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<String>, D::Error> {
    bounded_vec::<D, String, MAX_SERIES_LEN>(d)
}

/// Design values; `None` where the problem has no such parameter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct DesignOut {
    #[serde(deserialize_with = "nan_if_null")]
    pub cone_half_angle_deg: f64,
    pub parachute_diameter_m: Option<f64>,
    pub switch_time_s: Option<f64>,
    /// The powered phase's (docs/model.md §12): absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ignition_time_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_thrust_n: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub propellant_mass_kg: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct MassBreakdown {
    #[serde(deserialize_with = "nan_if_null")]
    pub total: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub aeroshell: f64,
    pub parachute: Option<f64>,
    #[serde(deserialize_with = "nan_if_null")]
    pub lander_or_payload: f64,
    /// The powered phase's engines, tanks and loaded propellant (absent otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub engines: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tanks: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub propellant: Option<f64>,
}

/// `psi`: the entry state reached minus the entry state asked for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct ConstraintViolation {
    #[serde(deserialize_with = "nan_if_null")]
    pub x_m: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub y_m: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub vx_mps: f64,
    /// The propellant match `m(s2) - m(0) - P` (kg; powered problem only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub propellant_kg: Option<f64>,
}

/// Time histories on every integration grid point, landing (t = 0) first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct TrajectoryOut {
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub t_s: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub x_m: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub y_m: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub vx_mps: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub vy_mps: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub theta_deg: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub alpha_deg: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub gamma_deg: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub q_pa: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub mach: Vec<f64>,
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub wind_mps: Vec<f64>,
    /// Sutton–Graves stagnation-point heat rate (docs/model.md §10); absent
    /// (empty) in results stored before it existed.
    #[serde(default, deserialize_with = "nan_if_null_vec")]
    pub heat_rate_w_m2: Vec<f64>,
    /// Sensed aerodynamic load in Earth g (docs/model.md §10); as above.
    #[serde(default, deserialize_with = "nan_if_null_vec")]
    pub load_g: Vec<f64>,
    /// Mass (kg): each phase's, the state in the powered phase
    /// (docs/model.md §12); absent in results stored before it existed.
    #[serde(default, deserialize_with = "nan_if_null_vec")]
    pub mass_kg: Vec<f64>,
    /// The powered phase's throttle in [0, 1] (0 in the other phases) and
    /// thrust direction from the local horizontal (null outside it).
    #[serde(default, deserialize_with = "nan_if_null_vec")]
    pub throttle: Vec<f64>,
    #[serde(default, deserialize_with = "nan_if_null_vec")]
    pub thrust_direction_deg: Vec<f64>,
    #[serde(deserialize_with = "bounded_labels")]
    pub phase: Vec<String>,
}

impl TrajectoryOut {
    /// The docs/cases.md trajectory columns of `traj`, landing (t = 0) first.
    pub fn of(traj: &Trajectory, cfg: &SimConfig) -> TrajectoryOut {
        let wind = &cfg.wind;
        let n = traj.s.len();
        let mut out = TrajectoryOut {
            heat_rate_w_m2: traj.path_values(cfg, PathQuantity::HeatRate),
            load_g: traj.path_values(cfg, PathQuantity::Load),
            mass_kg: traj.mass_kg.clone(),
            ..Default::default()
        };
        for k in 0..n {
            let x = &traj.x[k];
            let air = air_data(x, wind);
            let theta = traj.theta_at_node(k, wind);
            out.t_s.push(0.0 - traj.s[k]);
            out.x_m.push(x[0]);
            out.y_m.push(x[1]);
            out.vx_mps.push(x[2]);
            out.vy_mps.push(x[3]);
            out.theta_deg.push(theta.to_degrees());
            out.alpha_deg
                .push((theta - air.flight_path_angle_rad).to_degrees());
            out.gamma_deg.push(air.flight_path_angle_rad.to_degrees());
            out.q_pa.push(air.dynamic_pressure_pa);
            out.mach.push(air.mach);
            out.wind_mps.push(air.wind_mps);
            let thrust = match (&traj.powered_grid, traj.phase[k]) {
                (Some(g), Phase::Powered) => Some(g.at(traj.s[k])),
                _ => None,
            };
            out.throttle.push(thrust.map_or(0.0, |t| t.throttle));
            out.thrust_direction_deg
                .push(thrust.map_or(f64::NAN, |t| t.direction_rad.to_degrees()));
            out.phase.push(traj.phase[k].as_str().to_string());
        }
        out
    }
}

impl TrajectoryOut {
    /// The numeric columns, by name, in CSV order (`phase` is the last column).
    pub fn columns(&self) -> [(&'static str, &[f64]); 16] {
        [
            ("t_s", &self.t_s),
            ("x_m", &self.x_m),
            ("y_m", &self.y_m),
            ("vx_mps", &self.vx_mps),
            ("vy_mps", &self.vy_mps),
            ("theta_deg", &self.theta_deg),
            ("alpha_deg", &self.alpha_deg),
            ("gamma_deg", &self.gamma_deg),
            ("q_pa", &self.q_pa),
            ("mach", &self.mach),
            ("wind_mps", &self.wind_mps),
            ("heat_rate_w_m2", &self.heat_rate_w_m2),
            ("load_g", &self.load_g),
            ("mass_kg", &self.mass_kg),
            ("throttle", &self.throttle),
            ("thrust_direction_deg", &self.thrust_direction_deg),
        ]
    }

    /// The CSV column names, in order.
    pub const CSV_HEADER: &'static str = "t_s,x_m,y_m,vx_mps,vy_mps,theta_deg,alpha_deg,gamma_deg,q_pa,mach,wind_mps,heat_rate_w_m2,load_g,mass_kg,throttle,thrust_direction_deg,phase";

    /// The histories as CSV (header line first).
    pub fn to_csv(&self) -> String {
        use std::fmt::Write;
        let mut out = String::with_capacity(self.t_s.len() * 120);
        out.push_str(Self::CSV_HEADER);
        out.push('\n');
        for i in 0..self.t_s.len() {
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                self.t_s[i],
                self.x_m[i],
                self.y_m[i],
                self.vx_mps[i],
                self.vy_mps[i],
                self.theta_deg[i],
                self.alpha_deg[i],
                self.gamma_deg[i],
                self.q_pa[i],
                self.mach[i],
                self.wind_mps[i],
                self.heat_rate_w_m2.get(i).copied().unwrap_or(f64::NAN),
                self.load_g.get(i).copied().unwrap_or(f64::NAN),
                self.mass_kg.get(i).copied().unwrap_or(f64::NAN),
                self.throttle.get(i).copied().unwrap_or(f64::NAN),
                self.thrust_direction_deg
                    .get(i)
                    .copied()
                    .unwrap_or(f64::NAN),
                self.phase[i]
            );
        }
        out
    }
}

/// The control a result flew, on the integration grid `s_n = n * step_s`
/// before landing: with `design`, all a re-flight needs (docs/cases.md
/// "Result"). The trajectory's columns show the control at the nodes
/// flown; a partial step at a switch also reads the grid node beyond it,
/// which only this holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlGrid {
    #[serde(deserialize_with = "nan_if_null")]
    pub step_s: f64,
    /// Angle of attack at each grid node (rad), read in the glide; nodes
    /// the glide does not reach hold the nearest glide node's value.
    #[serde(deserialize_with = "nan_if_null_vec")]
    pub alpha_rad: Vec<f64>,
    /// The powered phase's throttle in [0, 1] and thrust direction from
    /// the local horizontal (rad) at each grid node; empty without one.
    #[serde(
        default,
        skip_serializing_if = "Vec::is_empty",
        deserialize_with = "nan_if_null_vec"
    )]
    pub throttle: Vec<f64>,
    #[serde(
        default,
        skip_serializing_if = "Vec::is_empty",
        deserialize_with = "nan_if_null_vec"
    )]
    pub thrust_direction_rad: Vec<f64>,
}

/// The solver settings a result was computed with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolverEcho {
    #[serde(deserialize_with = "nan_if_null")]
    pub step_s: f64,
    pub direction: String,
    pub max_iterations: u32,
    /// The alpha-rate regulariser's weight (kg s / rad^2); absent in results
    /// stored before it existed, which had none.
    #[serde(default, deserialize_with = "nan_if_null")]
    pub alpha_rate_weight: f64,
    /// How the alpha box was kept; results stored before the substitution
    /// existed used the active set.
    #[serde(default = "active_set")]
    pub alpha_box: AlphaBox,
}

fn active_set() -> AlphaBox {
    AlphaBox::ActiveSet
}

/// How the dynamic-pressure bounds were enforced, and what that found
/// (absent in results stored before it existed, or without a Q bound).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QBoundReport {
    pub formulation: crate::case::QFormulation,
    /// Largest augmented-Lagrangian multiplier of each phase's bound (kg / (Pa s));
    /// `None` for the penalty formulation or a phase without a bound.
    pub multiplier_max_glide: Option<f64>,
    pub multiplier_max_parachute: Option<f64>,
    /// The penalty parameter rho (kg / (Pa^2 s)) the solve ended with.
    pub penalty_parameter: Option<f64>,
    /// Largest excess of Q over its bound over both phases (Pa; <= 0 when met).
    #[serde(deserialize_with = "nan_if_null")]
    pub max_excess_pa: f64,
    /// For a bound found unreachable: the lowest peak Q any iterate reached (Pa).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lowest_peak_q_pa: Option<f64>,
}

/// How a heat-rate or load bound was held, and what that found (absent
/// without such a bound). As [`QBoundReport`], in the quantity's unit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathBoundReport {
    pub formulation: crate::case::QFormulation,
    /// `W/m^2` or `g`.
    pub unit: String,
    /// Largest augmented-Lagrangian multiplier of each phase's bound
    /// (kg / (unit s)); `None` for the penalty formulation or a phase
    /// without a bound.
    pub multiplier_max_glide: Option<f64>,
    pub multiplier_max_parachute: Option<f64>,
    /// The penalty parameter rho (kg / (unit^2 s)) the solve ended with.
    pub penalty_parameter: Option<f64>,
    /// Largest excess over its bound over both phases (<= 0 when met).
    #[serde(deserialize_with = "nan_if_null")]
    pub max_excess: f64,
    /// For a bound found unreachable: the lowest peak any iterate reached.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lowest_peak: Option<f64>,
}

/// Which bounds of the physical design were active when the solve stopped.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct ActiveBounds {
    pub design: Vec<String>,
}

/// The result of a solve (docs/cases.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolveResult {
    pub status: SolveStatus,
    pub stop_reason: String,
    pub iterations: u32,
    /// Iterations of the quiet pre-solves before `iterations` began
    /// (docs/algorithm.md §8); 0 from a warm start.
    #[serde(default)]
    pub presolve_iterations: u32,
    pub design: DesignOut,
    pub mass_kg: MassBreakdown,
    #[serde(deserialize_with = "nan_if_null")]
    pub cost: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub penalty: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub gamma: f64,
    pub constraint_violation: ConstraintViolation,
    #[serde(deserialize_with = "nan_if_null")]
    pub max_q_pa: f64,
    /// Peak Sutton–Graves heat rate, its integral over the flight, and the
    /// peak sensed load (docs/model.md §10); NaN in results stored before
    /// they existed.
    #[serde(default = "nan", deserialize_with = "nan_if_null")]
    pub max_heat_rate_w_m2: f64,
    #[serde(default = "nan", deserialize_with = "nan_if_null")]
    pub heat_load_j_m2: f64,
    #[serde(default = "nan", deserialize_with = "nan_if_null")]
    pub max_load_g: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub flight_time_s: f64,
    pub solver: SolverEcho,
    #[serde(default)]
    pub active_bounds: ActiveBounds,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q_bound: Option<QBoundReport>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heat_rate_bound: Option<PathBoundReport>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_bound: Option<PathBoundReport>,
    /// The control flown on its grid; absent in results stored before it
    /// existed and when the first guess already left the model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control_grid: Option<ControlGrid>,
    pub trajectory: TrajectoryOut,
}

/// Where a solve is: the first-guess search before the first iteration, then
/// constraint-only steps, then cost descent along the constraints. Progress
/// events carry `Constraint` or `Cost`; `FirstGuess` is what the service
/// reports for a running job with no iteration yet (docs/service.md).
/// Stored as text (its snake_case name), as [`crate::status::JobStatus`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, sqlx::Type)]
#[serde(rename_all = "snake_case")]
#[sqlx(type_name = "TEXT", rename_all = "snake_case")]
pub enum SolvePhase {
    FirstGuess,
    Constraint,
    Cost,
}

impl SolvePhase {
    pub fn as_str(self) -> &'static str {
        match self {
            SolvePhase::FirstGuess => "first_guess",
            SolvePhase::Constraint => "constraint",
            SolvePhase::Cost => "cost",
        }
    }
}

impl std::fmt::Display for SolvePhase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Which solve of a case an iteration belongs to (docs/algorithm.md §8):
/// one of its pre-solves, or the case itself. Stored as text (its
/// snake_case name), as [`SolvePhase`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, sqlx::Type)]
#[serde(rename_all = "snake_case")]
#[sqlx(type_name = "TEXT", rename_all = "snake_case")]
pub enum SolveStage {
    /// The relaxed case: without its path bounds, a tight alpha box widened.
    Presolve,
    /// The case under its own bounds, at a coarser step.
    PresolveBounded,
    /// The case itself (its iterations are the result's `iterations`).
    #[default]
    Main,
}

impl SolveStage {
    pub fn as_str(self) -> &'static str {
        match self {
            SolveStage::Presolve => "presolve",
            SolveStage::PresolveBounded => "presolve_bounded",
            SolveStage::Main => "main",
        }
    }
}

impl std::fmt::Display for SolveStage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One iteration's progress, sent to an observer (and stored by the service).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProgressEvent {
    /// The solve's row number: monotone over its pre-solves and the case
    /// itself (a warm-started solve has no pre-solve: its iterations).
    pub iteration: u32,
    /// The stage the iteration belongs to (`main` where not recorded).
    #[serde(default)]
    pub stage: SolveStage,
    /// The iteration's number within its stage, from 0 (a restarted stage
    /// counts again from 0).
    #[serde(default)]
    pub stage_iteration: u32,
    /// The stage's integration step (s); null where not recorded.
    #[serde(default)]
    pub stage_step_s: Option<f64>,
    #[serde(deserialize_with = "nan_if_null")]
    pub cost: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub mass_kg: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub penalty: f64,
    /// Weighted root-sum-square of psi (each component over its tolerance).
    #[serde(deserialize_with = "nan_if_null")]
    pub psi_norm: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub gamma: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub step_scale: f64,
    /// The iterate's design; null where the problem has none (`entry_3dof`).
    #[serde(serialize_with = "design_or_null", deserialize_with = "design_if_null")]
    pub design: DesignOut,
    #[serde(deserialize_with = "nan_if_null")]
    pub max_q_pa: f64,
    /// `constraint` (constraint-only steps) or `cost` (cost descent along the constraints).
    pub phase: SolvePhase,
    /// An `entry_3dof` solve's own account of the iteration; absent for
    /// the planar problems.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub entry: Option<EntryIterationOut>,
}

/// What an `entry_3dof` iteration reports beyond the shared fields
/// (docs/service.md "3-DOF entry jobs").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EntryIterationOut {
    /// The augmented-Lagrangian round, from 0: one per update of the path
    /// bounds' and rate limits' multipliers.
    pub round: u32,
    /// The objective at the iterate, in the result's `objective_unit`,
    /// without the penalty and regulariser terms of `cost`.
    #[serde(deserialize_with = "nan_if_null")]
    pub objective_value: f64,
    /// The largest terminal miss, in tolerances (at most 1: every target met).
    #[serde(deserialize_with = "nan_if_null")]
    pub max_violation_in_tolerances: f64,
    /// The QP step's largest component (rad): the solve is stationary when
    /// it falls below the step tolerance.
    #[serde(deserialize_with = "nan_if_null")]
    pub step_norm_rad: f64,
    /// The largest excess of a path bound or rate limit as a share of it,
    /// measured at the end of the previous round; null in the first round
    /// and for a case without path bounds or rate limits.
    pub bound_excess: Option<f64>,
}

impl DesignOut {
    /// The design of an iteration whose problem has none.
    pub const NONE: DesignOut = DesignOut {
        cone_half_angle_deg: f64::NAN,
        parachute_diameter_m: None,
        switch_time_s: None,
        ignition_time_s: None,
        max_thrust_n: None,
        propellant_mass_kg: None,
    };

    fn is_none(&self) -> bool {
        self.cone_half_angle_deg.is_nan()
            && [
                self.parachute_diameter_m,
                self.switch_time_s,
                self.ignition_time_s,
                self.max_thrust_n,
                self.propellant_mass_kg,
            ]
            .iter()
            .all(Option::is_none)
    }
}

fn design_or_null<S: serde::Serializer>(d: &DesignOut, s: S) -> Result<S::Ok, S::Error> {
    if d.is_none() {
        s.serialize_none()
    } else {
        s.serialize_some(d)
    }
}

fn design_if_null<'de, D: Deserializer<'de>>(d: D) -> Result<DesignOut, D::Error> {
    Ok(Option::<DesignOut>::deserialize(d)?.unwrap_or(DesignOut::NONE))
}

#[cfg(test)]
impl ProgressEvent {
    /// A plausible event of iteration `i` for tests: glide design
    /// (delta_c 20 deg), cost 1 kg, cost phase. Vary it with `..sample(i)`.
    pub(crate) fn sample(i: u32) -> ProgressEvent {
        ProgressEvent {
            iteration: i,
            stage: SolveStage::Main,
            stage_iteration: i,
            stage_step_s: Some(0.1),
            cost: 1.0,
            mass_kg: 1.0,
            penalty: 0.0,
            psi_norm: 1.0,
            gamma: 1.0,
            step_scale: 1.0,
            design: DesignOut {
                cone_half_angle_deg: 20.0,
                parachute_diameter_m: None,
                switch_time_s: None,
                ..Default::default()
            },
            max_q_pa: 500.0,
            phase: SolvePhase::Cost,
            entry: None,
        }
    }
}

impl ProgressEvent {
    /// Column order of the iteration-history CSV (the service's `?format=csv`, `edlopt solve --history`).
    pub const CSV_HEADER: &'static str = "iteration,cost,mass_kg,penalty,psi_norm,gamma,step_scale,cone_half_angle_deg,parachute_diameter_m,switch_time_s,max_q_pa,phase,stage,stage_iteration";

    /// Iteration history as CSV, header first.
    pub fn csv(rows: &[ProgressEvent]) -> String {
        use std::fmt::Write;
        let opt = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
        let mut out = String::with_capacity(64 + rows.len() * 160);
        out.push_str(Self::CSV_HEADER);
        out.push('\n');
        for e in rows {
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                e.iteration,
                e.cost,
                e.mass_kg,
                e.penalty,
                e.psi_norm,
                e.gamma,
                e.step_scale,
                e.design.cone_half_angle_deg,
                opt(e.design.parachute_diameter_m),
                opt(e.design.switch_time_s),
                e.max_q_pa,
                e.phase,
                e.stage,
                e.stage_iteration
            );
        }
        out
    }
}

impl ProgressEvent {
    /// Column order of an `entry_3dof` job's iteration CSV: only the fields
    /// that apply to it (docs/service.md "3-DOF entry jobs").
    pub const ENTRY_CSV_HEADER: &'static str = "iteration,round,objective_value,max_violation_in_tolerances,step_norm_rad,step_scale,bound_excess,cost,phase,stage,stage_iteration";

    /// An `entry_3dof` iteration history as CSV, header first; a value
    /// that does not apply (a bound excess not measured) is empty.
    pub fn entry_csv(rows: &[ProgressEvent]) -> String {
        use std::fmt::Write;
        let num = |v: f64| {
            if v.is_finite() {
                v.to_string()
            } else {
                String::new()
            }
        };
        let mut out = String::with_capacity(64 + rows.len() * 120);
        out.push_str(Self::ENTRY_CSV_HEADER);
        out.push('\n');
        for e in rows {
            let entry = e.entry.as_ref();
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{}",
                e.iteration,
                entry.map(|x| x.round.to_string()).unwrap_or_default(),
                entry.map_or(String::new(), |x| num(x.objective_value)),
                entry.map_or(String::new(), |x| num(x.max_violation_in_tolerances)),
                entry.map_or(String::new(), |x| num(x.step_norm_rad)),
                num(e.step_scale),
                entry
                    .and_then(|x| x.bound_excess)
                    .map_or(String::new(), num),
                num(e.cost),
                e.phase,
                e.stage,
                e.stage_iteration
            );
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_numbers_round_trip_as_null() {
        let v = ConstraintViolation {
            x_m: f64::NAN,
            y_m: 1.5,
            vx_mps: f64::INFINITY,
            ..Default::default()
        };
        let json = serde_json::to_string(&v).unwrap();
        assert_eq!(json, r#"{"x_m":null,"y_m":1.5,"vx_mps":null}"#);
        let back: ConstraintViolation = serde_json::from_str(&json).unwrap();
        assert!(back.x_m.is_nan() && back.vx_mps.is_nan() && back.y_m == 1.5);
    }

    #[test]
    fn every_float_of_a_result_round_trips_non_finite_as_nan() {
        let t = TrajectoryOut {
            t_s: vec![0.0, -0.1],
            x_m: vec![f64::NAN, 1.0],
            y_m: vec![f64::INFINITY, 2.0],
            vx_mps: vec![1.0, 1.0],
            vy_mps: vec![1.0, 1.0],
            theta_deg: vec![1.0, 1.0],
            alpha_deg: vec![1.0, 1.0],
            gamma_deg: vec![1.0, 1.0],
            q_pa: vec![f64::NEG_INFINITY, 1.0],
            mach: vec![1.0, 1.0],
            wind_mps: vec![1.0, 1.0],
            heat_rate_w_m2: vec![f64::NAN, 1.0],
            load_g: vec![1.0, f64::INFINITY],
            phase: vec!["glide".into(), "glide".into()],
            ..Default::default()
        };
        let r = SolveResult {
            q_bound: None,
            heat_rate_bound: None,
            load_bound: None,
            max_heat_rate_w_m2: f64::NAN,
            heat_load_j_m2: f64::NAN,
            max_load_g: f64::NAN,
            status: SolveStatus::OutOfModel,
            stop_reason: "x".into(),
            iterations: 0,
            presolve_iterations: 0,
            design: DesignOut {
                cone_half_angle_deg: f64::NAN,
                parachute_diameter_m: Some(f64::NAN),
                switch_time_s: None,
                ..Default::default()
            },
            mass_kg: MassBreakdown {
                total: f64::NAN,
                aeroshell: f64::INFINITY,
                parachute: None,
                lander_or_payload: 1.0,
                ..Default::default()
            },
            cost: f64::NAN,
            penalty: f64::NAN,
            gamma: f64::NAN,
            constraint_violation: ConstraintViolation {
                x_m: f64::NAN,
                y_m: f64::NAN,
                vx_mps: f64::NAN,
                ..Default::default()
            },
            max_q_pa: f64::NAN,
            flight_time_s: f64::NAN,
            solver: SolverEcho {
                step_s: 0.1,
                direction: "newton_cg".into(),
                max_iterations: 1,
                alpha_box: AlphaBox::ActiveSet,
                alpha_rate_weight: f64::NAN,
            },
            active_bounds: ActiveBounds::default(),
            control_grid: None,
            trajectory: t,
        };
        let json = serde_json::to_string(&r).unwrap();
        let back: SolveResult = serde_json::from_str(&json).unwrap();
        assert!(back.design.cone_half_angle_deg.is_nan() && back.mass_kg.total.is_nan());
        assert!(back.mass_kg.aeroshell.is_nan() && back.solver.alpha_rate_weight.is_nan());
        assert_eq!(
            back.design.parachute_diameter_m, None,
            "an optional NaN reads as absent"
        );
        assert!(back.trajectory.x_m[0].is_nan() && back.trajectory.y_m[0].is_nan());
        assert!(back.trajectory.q_pa[0].is_nan() && back.trajectory.x_m[1] == 1.0);
        assert!(back.trajectory.heat_rate_w_m2[0].is_nan() && back.trajectory.load_g[1].is_nan());
        assert!(back.max_heat_rate_w_m2.is_nan() && back.max_load_g.is_nan());
        // And once more: what was read writes the same JSON.
        assert_eq!(serde_json::to_string(&back).unwrap(), json);
    }

    #[test]
    fn solve_phases_round_trip_as_snake_case() {
        for p in [
            SolvePhase::FirstGuess,
            SolvePhase::Constraint,
            SolvePhase::Cost,
        ] {
            let json = serde_json::to_string(&p).unwrap();
            assert_eq!(json, format!("\"{}\"", p.as_str()));
            assert_eq!(serde_json::from_str::<SolvePhase>(&json).unwrap(), p);
        }
        assert!(serde_json::from_str::<SolvePhase>("\"descent\"").is_err());
    }
}
