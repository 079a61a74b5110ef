//! The case: what a user submits (docs/cases.md), parsed and validated at the edge.
//!
//! Parsing rejects unknown fields and names the offending path; validation
//! checks every rule docs/cases.md states and names the field and the rule.
//! Everything downstream may assume a [`Case`] that passed [`Case::validate`].

use crate::dynamics::{PathQuantity, Phase};
use serde::{Deserialize, Serialize};

// The physics owns its parameters; the case carries them as submitted.
pub use crate::model::vehicle::{AeroshellJettison, VehicleSpec};
pub use crate::model::wind::{WindDirection, WindProfile, WindSpec};

pub mod entry_3dof;
mod job;
mod validate;

pub use job::{JobCase, ProblemKind};

pub use validate::did_you_mean;

// Limits of the edge (docs/cases.md "Limits"). They are wide enough for every
// thesis case and its variations and narrow enough that no finite input can
// overflow the model into non-finite results, and that one job cannot hold a
// worker or the database for long: max_iterations and step_s bound the work
// and the size of the result (flight time / step_s grid points).

/// Most solver iterations a case may ask for.
pub const MAX_ITERATIONS: u32 = 5000;
/// Finest integration step (s): at most ~1/MIN_STEP_S grid points per second of flight.
pub const MIN_STEP_S: f64 = 0.005;
/// |x| of a boundary state (m): 10,000 km, more than a Mars radius.
pub const MAX_RANGE_M: f64 = 1.0e7;
/// |vx|, |vy| of a boundary state (m/s): above any Mars entry speed (~7.5 km/s).
pub const MAX_SPEED_MPS: f64 = 1.0e4;
/// Vehicle volume (m^3).
pub const MAX_VOLUME_M3: f64 = 1.0e4;
/// Lander or payload mass (kg).
pub const MAX_MASS_KG: f64 = 1.0e5;
/// Aeroshell areal mass (kg/m^2).
pub const MAX_AREAL_MASS_KG_M2: f64 = 1.0e3;
/// Heat-rate nose radius (m).
pub const MAX_NOSE_RADIUS_M: f64 = 20.0;
/// Parachute diameter (m).
pub const MAX_PARACHUTE_DIAMETER_M: f64 = 200.0;
/// Earliest time (s before landing) of a control node or of the parachute switch.
pub const MAX_DURATION_S: f64 = 1.0e4;
/// Factor on a wind profile.
pub const MAX_WIND_SCALE: f64 = 10.0;
/// Q bounds (Pa) and penalty weights.
pub const MAX_CONSTRAINT_VALUE: f64 = 1.0e9;
/// Solver tolerances (m, m/s, kg, scaled Gamma).
pub const MAX_TOLERANCE: f64 = 1.0e9;
/// Engine specific impulse (s), thrust-to-weight, tank mass fraction and
/// full thrust (N) of the powered phase.
pub const MAX_ENGINE_ISP_S: f64 = 1.0e4;
pub const MAX_ENGINE_THRUST_TO_WEIGHT: f64 = 1.0e4;
pub const MAX_TANK_MASS_FRACTION: f64 = 10.0;
pub const MAX_THRUST_NEWTONS: f64 = 1.0e7;
/// Alpha-rate regulariser weight (kg s / rad^2).
pub const MAX_ALPHA_RATE_WEIGHT: f64 = 1.0e6;

/// Which thesis problem the case poses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Problem {
    /// Chapter 5: one hypersonic glide phase, fixed payload, design = cone angle.
    Glide,
    /// Chapter 6: glide then parachute; design = cone angle, parachute diameter, switch time.
    GlideParachute,
    /// Glide, parachute, then an all-propulsive terminal phase to touchdown
    /// (docs/model.md §12); design adds the ignition time, the engines' thrust
    /// and the propellant.
    GlideParachutePowered,
}

impl Problem {
    pub const ALL: [Problem; 3] = [
        Problem::Glide,
        Problem::GlideParachute,
        Problem::GlideParachutePowered,
    ];

    /// The problem of a JSON name.
    pub fn parse(name: &str) -> Option<Problem> {
        Problem::ALL.into_iter().find(|p| p.as_str() == name)
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Problem::Glide => "glide",
            Problem::GlideParachute => "glide_parachute",
            Problem::GlideParachutePowered => "glide_parachute_powered",
        }
    }

    /// How many design parameters the problem has (the first ones of [`DESIGN_NAMES`]).
    pub fn design_count(self) -> usize {
        match self {
            Problem::Glide => 1,
            Problem::GlideParachute => 3,
            Problem::GlideParachutePowered => DESIGN_NAMES.len(),
        }
    }

    /// The problem's design names.
    pub fn design_names(self) -> &'static [&'static str] {
        &DESIGN_NAMES[..self.design_count()]
    }

    /// Does the problem fly a parachute phase?
    pub fn has_parachute(self) -> bool {
        self != Problem::Glide
    }

    /// Does the problem end with the powered phase?
    pub fn is_powered(self) -> bool {
        self == Problem::GlideParachutePowered
    }
}

/// A boundary state in the 2-D frame of docs/model.md §1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StateSpec {
    pub x_m: f64,
    pub y_m: f64,
    pub vx_mps: f64,
    pub vy_mps: f64,
}

impl StateSpec {
    pub fn as_array(&self) -> [f64; 4] {
        [self.x_m, self.y_m, self.vx_mps, self.vy_mps]
    }
}

/// Names of the design parameters, as they appear in JSON.
pub const CONE_HALF_ANGLE_DEG: &str = "cone_half_angle_deg";
pub const PARACHUTE_DIAMETER_M: &str = "parachute_diameter_m";
pub const SWITCH_TIME_S: &str = "switch_time_s";
pub const IGNITION_TIME_S: &str = "ignition_time_s";
pub const MAX_THRUST_N: &str = "max_thrust_n";
pub const PROPELLANT_MASS_KG: &str = "propellant_mass_kg";

/// Every design name, in the optimiser's order (`optimizer::space::design_array`);
/// a problem has the first [`Problem::design_count`] of them.
pub const DESIGN_NAMES: [&str; 6] = [
    CONE_HALF_ANGLE_DEG,
    PARACHUTE_DIAMETER_M,
    SWITCH_TIME_S,
    IGNITION_TIME_S,
    MAX_THRUST_N,
    PROPELLANT_MASS_KG,
];

/// First guesses of the powered phase's design when the case gives none
/// (docs/cases.md): ignition 15 s before touchdown, 15 kN of thrust.
pub const DEFAULT_IGNITION_TIME_S: f64 = -15.0;
pub const DEFAULT_MAX_THRUST_N: f64 = 15_000.0;

/// First design guess.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DesignSpec {
    pub cone_half_angle_deg: f64,
    pub parachute_diameter_m: f64,
    pub switch_time_s: f64,
    /// Powered phase only (docs/model.md §12): engine ignition and parachute
    /// cut `t_s2` (s, `switch_time_s < t_s2 < 0`), the engines' full thrust
    /// `T_max` (N) and the loaded propellant `P` (kg). Defaults: -15 s,
    /// 15 kN, and the propellant the first guess burns.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ignition_time_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_thrust_n: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub propellant_mass_kg: Option<f64>,
    /// Design names held constant.
    pub fixed: Vec<String>,
}

impl Default for DesignSpec {
    fn default() -> Self {
        DesignSpec {
            cone_half_angle_deg: 23.0,
            parachute_diameter_m: 17.0,
            switch_time_s: -17.7,
            ignition_time_s: None,
            max_thrust_n: None,
            propellant_mass_kg: None,
            fixed: Vec::new(),
        }
    }
}

impl DesignSpec {
    pub fn is_fixed(&self, name: &str) -> bool {
        self.fixed.iter().any(|f| f == name)
    }
}

/// Optional initial control guess.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ControlSpec {
    /// `[[t_s, alpha_deg], ...]`, `t_s <= 0`, piecewise linear, held beyond its ends.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub alpha_deg: Vec<[f64; 2]>,
    /// Powered phase (docs/model.md §12): `[[t_s, u], ...]`, throttle `u` in
    /// [0, 1], and `[[t_s, phi_deg], ...]`, thrust direction from the local
    /// horizontal (positive up), same reading as `alpha_deg`. Defaults: a
    /// constant 0.6 and the thrust opposite the air-relative velocity.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub throttle: Vec<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub thrust_direction_deg: Vec<[f64; 2]>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ConstraintSpec {
    pub q_max_pa: Option<f64>,
    pub q_weight: Option<f64>,
    pub q_max_parachute_pa: Option<f64>,
    pub q_weight_parachute: Option<f64>,
    /// Sutton–Graves stagnation-point heat-rate bounds (W/m^2) and their
    /// penalty weights (kg / ((W/m^2)^2 s)), per phase (docs/model.md §10).
    pub heat_rate_max_w_m2: Option<f64>,
    pub heat_rate_weight: Option<f64>,
    pub heat_rate_max_parachute_w_m2: Option<f64>,
    pub heat_rate_weight_parachute: Option<f64>,
    /// Sensed-load bounds (Earth g) and their penalty weights (kg / (g^2 s)),
    /// per phase (docs/model.md §10).
    pub load_max_g: Option<f64>,
    pub load_weight: Option<f64>,
    pub load_max_parachute_g: Option<f64>,
    pub load_weight_parachute: Option<f64>,
    /// How the path bounds (dynamic pressure, heat rate, load) are enforced
    /// (default: augmented Lagrangian). Named for the first of them.
    pub q_formulation: Option<QFormulation>,
    pub alpha_max_deg: f64,
}

/// The JSON names of one path bound's fields: (maximum, weight), per
/// quantity and phase (the powered phase has none).
pub fn path_bound_field_names(
    quantity: PathQuantity,
    phase: Phase,
) -> Option<(&'static str, &'static str)> {
    use PathQuantity::*;
    Some(match (quantity, phase) {
        (DynamicPressure, Phase::Glide) => ("q_max_pa", "q_weight"),
        (DynamicPressure, Phase::Parachute) => ("q_max_parachute_pa", "q_weight_parachute"),
        (HeatRate, Phase::Glide) => ("heat_rate_max_w_m2", "heat_rate_weight"),
        (HeatRate, Phase::Parachute) => {
            ("heat_rate_max_parachute_w_m2", "heat_rate_weight_parachute")
        }
        (Load, Phase::Glide) => ("load_max_g", "load_weight"),
        (Load, Phase::Parachute) => ("load_max_parachute_g", "load_weight_parachute"),
        (_, Phase::Powered) => return None,
    })
}

impl ConstraintSpec {
    /// One path bound's (maximum, weight) fields.
    pub fn path_bound(&self, quantity: PathQuantity, phase: Phase) -> (Option<f64>, Option<f64>) {
        use PathQuantity::*;
        match (quantity, phase) {
            (DynamicPressure, Phase::Glide) => (self.q_max_pa, self.q_weight),
            (DynamicPressure, Phase::Parachute) => {
                (self.q_max_parachute_pa, self.q_weight_parachute)
            }
            (HeatRate, Phase::Glide) => (self.heat_rate_max_w_m2, self.heat_rate_weight),
            (HeatRate, Phase::Parachute) => (
                self.heat_rate_max_parachute_w_m2,
                self.heat_rate_weight_parachute,
            ),
            (Load, Phase::Glide) => (self.load_max_g, self.load_weight),
            (Load, Phase::Parachute) => (self.load_max_parachute_g, self.load_weight_parachute),
            // No case field bounds the powered phase (docs/model.md §12).
            (_, Phase::Powered) => (None, None),
        }
    }

    /// Does the case bound any path quantity?
    pub fn has_path_bounds(&self) -> bool {
        PathQuantity::ALL.iter().any(|&q| {
            [Phase::Glide, Phase::Parachute]
                .iter()
                .any(|&p| self.path_bound(q, p).0.is_some())
        })
    }

    /// The case without its path bounds (and their weights).
    pub fn without_path_bounds(&self) -> ConstraintSpec {
        ConstraintSpec {
            q_formulation: self.q_formulation,
            alpha_max_deg: self.alpha_max_deg,
            ..ConstraintSpec::default()
        }
    }
}

/// How the optimiser enforces the dynamic-pressure bounds (docs/algorithm.md §9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum QFormulation {
    /// The bound held exactly (to a tolerance) by an augmented Lagrangian with
    /// one multiplier per grid interval.
    #[default]
    AugmentedLagrangian,
    /// The thesis' penalty `KQ (Q - Qmax)^2` for `Q > Qmax` (Eq. 7.1), weights
    /// `q_weight` / `q_weight_parachute`: results comparable with the thesis.
    Penalty,
}

impl QFormulation {
    pub fn as_str(self) -> &'static str {
        match self {
            QFormulation::AugmentedLagrangian => "augmented_lagrangian",
            QFormulation::Penalty => "penalty",
        }
    }
}

impl Default for ConstraintSpec {
    fn default() -> Self {
        ConstraintSpec {
            q_max_pa: None,
            q_weight: None,
            q_max_parachute_pa: None,
            q_weight_parachute: None,
            heat_rate_max_w_m2: None,
            heat_rate_weight: None,
            heat_rate_max_parachute_w_m2: None,
            heat_rate_weight_parachute: None,
            load_max_g: None,
            load_weight: None,
            load_max_parachute_g: None,
            load_weight_parachute: None,
            q_formulation: None,
            alpha_max_deg: 90.0,
        }
    }
}

/// Which search direction the optimiser uses on the projected gradient.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// The thesis' plain steepest descent.
    SteepestDescent,
    /// L-BFGS on the projected gradient.
    Lbfgs,
    /// The default. Truncated Newton: trust-region conjugate gradient on the tangent space
    /// with finite-difference Hessian-vector products of the Lagrangian.
    #[default]
    NewtonCg,
}

/// How the optimiser keeps the angle of attack inside `|alpha| <= alpha_max`
/// (docs/algorithm.md §10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum AlphaBox {
    /// The optimiser's control variable is `u` with `alpha = alpha_max sin(u / alpha_max)`:
    /// every `u` flies inside the box, and no node is ever held on it.
    #[default]
    Substitution,
    /// The control is alpha itself, nodes on the bound held by a projected
    /// active set (Bertsekas' epsilon-active set).
    ActiveSet,
}

impl AlphaBox {
    pub fn as_str(self) -> &'static str {
        match self {
            AlphaBox::Substitution => "substitution",
            AlphaBox::ActiveSet => "active_set",
        }
    }
}

/// Solver settings; every one optional with working defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct SolverSpec {
    /// Integration step (s).
    pub step_s: Option<f64>,
    pub max_iterations: Option<u32>,
    /// Constraint tolerances on |x - xf|, |y - yf| (m) and |vx - vxf| (m/s).
    pub tolerance_x_m: Option<f64>,
    pub tolerance_y_m: Option<f64>,
    pub tolerance_vx_mps: Option<f64>,
    /// Stop when the projected-gradient norm Gamma (scaled) falls below this.
    pub gamma_tolerance: Option<f64>,
    /// Equality-constraint emphasis c_psi in (0, 1].
    pub constraint_gain: Option<f64>,
    /// Search direction.
    pub direction: Option<Direction>,
    /// Stop as `stalled` when the cost changes less than this (kg) over `stall_iterations`.
    pub stall_cost_kg: Option<f64>,
    pub stall_iterations: Option<u32>,
    /// Weight of the alpha-rate regulariser `w * integral (d alpha/dt)^2 dt`
    /// (kg s / rad^2, >= 0; 0 switches it off).
    pub alpha_rate_weight: Option<f64>,
    /// How the alpha box is kept (default: the sine substitution).
    pub alpha_box: Option<AlphaBox>,
}

/// Start from a finished job (service only).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WarmStartSpec {
    pub job_id: String,
}

/// A case as submitted (docs/cases.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    #[serde(default)]
    pub name: String,
    pub problem: Problem,
    pub landing: StateSpec,
    pub entry: StateSpec,
    #[serde(default)]
    pub vehicle: VehicleSpec,
    #[serde(default)]
    pub design: DesignSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control: Option<ControlSpec>,
    #[serde(default)]
    pub wind: WindSpec,
    #[serde(default)]
    pub constraints: ConstraintSpec,
    #[serde(default)]
    pub solver: SolverSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub warm_start: Option<WarmStartSpec>,
}

/// Does this case text pose the 3-DOF problem? (Its format is its own:
/// [`entry_3dof::Entry3dofCase`].) Text that is not a JSON object is not.
pub fn is_entry_3dof(text: &str) -> bool {
    #[derive(Deserialize)]
    struct Problem<'a> {
        #[serde(borrow)]
        problem: Option<std::borrow::Cow<'a, str>>,
    }
    serde_json::from_str::<Problem>(text)
        .ok()
        .and_then(|p| p.problem)
        .is_some_and(|p| p == entry_3dof::PROBLEM)
}

/// A case that was refused: the field (a dotted path) and the rule it broke.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error, Serialize)]
#[error("{field}: {rule}")]
pub struct CaseError {
    pub field: String,
    pub rule: String,
}

impl CaseError {
    pub fn new(field: impl Into<String>, rule: impl Into<String>) -> Self {
        CaseError {
            field: field.into(),
            rule: rule.into(),
        }
    }
}
