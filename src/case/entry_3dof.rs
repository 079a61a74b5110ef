//! The `entry_3dof` case (docs/cases.md "3-DOF entry", docs/entry_3dof.md
//! §3): a planet, an atmosphere, a vehicle's aerodynamics and heating, a
//! fixed initial state, terminal targets with a stopping condition, an
//! objective, the controls' boxes and rate limits, and path bounds. Parsed
//! with the planar case's rules (unknown fields refused, the path named)
//! and validated into an [`EntryProblem`].

use serde::{Deserialize, Serialize};

use super::CaseError;
use crate::dynamics::PathQuantity;
use crate::entry_3dof::flight::{StopCondition, TerminalField};
use crate::entry_3dof::model::{Atmosphere, EntryModel, LiftDrag};
use crate::entry_3dof::path::HeatRate;
use crate::entry_3dof::problem::{ControlBounds, EntryProblem, Objective, TerminalTarget};
use crate::entry_3dof::report::{self, EntryResult};
use crate::entry_3dof::solve::{EntryProgress, EntrySettings, solve_entry};
use crate::entry_3dof::state::EntryState;
use crate::model::exponential_atmosphere::ExponentialAtmosphere;
use crate::model::lift_drag::{NewtonianCone, PolynomialAero, TrimAero};
use crate::model::loads::{SUTTON_GRAVES_K_AIR, SUTTON_GRAVES_K_CO2};
use crate::model::planet::Planet;

/// The problem's name in a case.
pub use crate::entry_3dof::PROBLEM;

/// Limits of the edge: wide enough for any planet a user flies, narrow
/// enough that no finite input overflows the model or holds a worker long.
const MAX_RADIUS_M: f64 = 1.0e8;
const MAX_MU_M3_S2: f64 = 1.0e18;
const MAX_ROTATION_RAD_S: f64 = 1.0e-2;
const MAX_ALTITUDE_M: f64 = 1.0e7;
const MAX_SPEED_MPS: f64 = 5.0e4;
const MAX_COEFFICIENTS: usize = 8;
const MAX_TIME_S: f64 = 2.0e4;
/// At most this many grid nodes (max_time_s / node_interval_s).
const MAX_NODES: f64 = 4000.0;
const MAX_ITERATIONS: u32 = 20_000;
/// Most `[t_s, deg]` pairs a control's `guess_deg` history may have.
pub const MAX_GUESS_PAIRS: usize = MAX_NODES as usize;
/// A control's box (deg) where the case gives none.
pub const ALPHA_BOX_DEG: (f64, f64) = (-90.0, 90.0);
pub const BANK_BOX_DEG: (f64, f64) = (-180.0, 180.0);
/// RK4 steps per node interval without `solver.step_s`.
const DEFAULT_SUBSTEPS: usize = 4;

/// A 3-DOF entry case as submitted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry3dofCase {
    #[serde(default)]
    pub name: String,
    /// Always `entry_3dof`.
    pub problem: String,
    pub planet: PlanetSpec,
    pub atmosphere: AtmosphereSpec,
    pub aerodynamics: AeroSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heat_rate: Option<HeatRateSpec>,
    pub initial: InitialSpec,
    pub terminal: TerminalSpec,
    /// The terminal field whose first crossing ends the flight.
    pub stop: FieldName,
    pub objective: ObjectiveName,
    pub controls: ControlsSpec,
    #[serde(default)]
    pub constraints: PathBoundsSpec,
    #[serde(default)]
    pub solver: Entry3dofSolverSpec,
}

/// A named planet, a custom one, or a named one with fields overridden.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct PlanetSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<PlanetName>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu_m3_s2: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation_rad_s: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlanetName {
    Mars,
    Earth,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum AtmosphereSpec {
    Exponential {
        rho0_kg_m3: f64,
        scale_height_m: f64,
    },
    /// The thesis' Mars fits (docs/model.md §3).
    MarsThesis,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum AeroSpec {
    /// `C_L`, `C_D` polynomials in alpha in degrees, lowest order first.
    Polynomial {
        lift_coefficients: Vec<f64>,
        drag_coefficients: Vec<f64>,
        reference_area_m2: f64,
        mass_kg: f64,
    },
    /// The thesis' Newtonian cone (docs/model.md §6.1) at a fixed half-angle.
    NewtonianCone {
        cone_half_angle_deg: f64,
        reference_area_m2: f64,
        mass_kg: f64,
    },
    /// A fixed lift-to-drag ratio and ballistic coefficient `m / (C_D S)`:
    /// a capsule at trim, steered by bank alone.
    Trim {
        lift_to_drag: f64,
        ballistic_coefficient_kg_m2: f64,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum HeatRateSpec {
    /// `k sqrt(rho / r_n) V^3`; `k` defaults to the CO2 value on Mars and
    /// the air value elsewhere.
    SuttonGraves {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        k: Option<f64>,
        nose_radius_m: f64,
    },
    BettsShuttle,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSpec {
    pub altitude_m: f64,
    pub longitude_deg: f64,
    pub latitude_deg: f64,
    pub speed_mps: f64,
    pub flight_path_deg: f64,
    pub heading_deg: f64,
}

/// A terminal target: its value and the tolerance it is met within.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Target {
    pub value: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
}

/// Targets for any subset of the state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct TerminalSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude_m: Option<Target>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub longitude_deg: Option<Target>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latitude_deg: Option<Target>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_mps: Option<Target>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flight_path_deg: Option<Target>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<Target>,
}

/// A state field, by its JSON name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FieldName {
    AltitudeM,
    LongitudeDeg,
    LatitudeDeg,
    SpeedMps,
    FlightPathDeg,
    HeadingDeg,
}

impl FieldName {
    pub const ALL: [FieldName; 6] = [
        FieldName::AltitudeM,
        FieldName::LongitudeDeg,
        FieldName::LatitudeDeg,
        FieldName::SpeedMps,
        FieldName::FlightPathDeg,
        FieldName::HeadingDeg,
    ];

    pub fn as_str(self) -> &'static str {
        self.field().name()
    }

    pub fn field(self) -> TerminalField {
        match self {
            FieldName::AltitudeM => TerminalField::Altitude,
            FieldName::LongitudeDeg => TerminalField::Longitude,
            FieldName::LatitudeDeg => TerminalField::Latitude,
            FieldName::SpeedMps => TerminalField::Speed,
            FieldName::FlightPathDeg => TerminalField::FlightPath,
            FieldName::HeadingDeg => TerminalField::Heading,
        }
    }

    /// The factor from the JSON unit to the code's (deg to rad, else 1).
    fn to_si(self) -> f64 {
        match self {
            FieldName::AltitudeM | FieldName::SpeedMps => 1.0,
            _ => std::f64::consts::PI / 180.0,
        }
    }

    /// The tolerance a target has when the case gives none (JSON unit):
    /// 1 m, 0.1 m/s, 1e-4 deg of latitude or longitude (about 10 m),
    /// 1e-3 deg of flight path or heading.
    fn default_tolerance(self) -> f64 {
        match self {
            FieldName::AltitudeM => 1.0,
            FieldName::SpeedMps => 0.1,
            FieldName::LongitudeDeg | FieldName::LatitudeDeg => 1e-4,
            FieldName::FlightPathDeg | FieldName::HeadingDeg => 1e-3,
        }
    }
}

impl TerminalSpec {
    pub fn get(&self, f: FieldName) -> Option<Target> {
        match f {
            FieldName::AltitudeM => self.altitude_m,
            FieldName::LongitudeDeg => self.longitude_deg,
            FieldName::LatitudeDeg => self.latitude_deg,
            FieldName::SpeedMps => self.speed_mps,
            FieldName::FlightPathDeg => self.flight_path_deg,
            FieldName::HeadingDeg => self.heading_deg,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObjectiveName {
    MaxFinalLatitude,
    MaxFinalAltitude,
    MinFinalTime,
    MinHeatLoad,
}

impl ObjectiveName {
    fn objective(self) -> Objective {
        match self {
            ObjectiveName::MaxFinalLatitude => Objective::MaxFinalLatitude,
            ObjectiveName::MaxFinalAltitude => Objective::MaxFinalAltitude,
            ObjectiveName::MinFinalTime => Objective::MinFinalTime,
            ObjectiveName::MinHeatLoad => Objective::MinHeatLoad,
        }
    }
}

/// A first guess: one value, or `[t_s, value]` pairs linear between them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum GuessSpec {
    Constant(f64),
    History(Vec<[f64; 2]>),
}

/// One control: its box, or a fixed value; its rate limit and first guess.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct EntryControlSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fixed_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_max_deg_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guess_deg: Option<GuessSpec>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlsSpec {
    #[serde(default)]
    pub alpha: EntryControlSpec,
    #[serde(default)]
    pub bank: EntryControlSpec,
    /// The control grid's node spacing, which is also the integration step.
    pub node_interval_s: f64,
    /// The grid's span: a flight that has not stopped by then is refused.
    pub max_time_s: f64,
    /// Weight of `integral (alpha'^2 + sigma'^2) dt` in the objective (its
    /// own unit s / rad^2; 0 or absent: off).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_weight: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct PathBoundsSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q_max_pa: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heat_rate_max_w_m2: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_max_g: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Entry3dofSolverSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_iterations: Option<u32>,
    /// The RK4 step (s); `controls.node_interval_s` must be a whole
    /// number of them. Default: a quarter of the node interval.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_s: Option<f64>,
    /// Seconds of wall time before the solve stops (service only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_limit_s: Option<f64>,
}

fn err(field: impl Into<String>, rule: impl Into<String>) -> CaseError {
    CaseError::new(field, rule)
}

fn finite_in(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), CaseError> {
    if !v.is_finite() {
        return Err(err(field, "must be a finite number"));
    }
    if !(lo..=hi).contains(&v) {
        return Err(err(field, format!("must be in [{lo}, {hi}]")));
    }
    Ok(())
}

fn positive_below(field: &str, v: f64, hi: f64) -> Result<(), CaseError> {
    if !v.is_finite() || v <= 0.0 || v > hi {
        return Err(err(field, format!("must be positive and at most {hi}")));
    }
    Ok(())
}

impl Entry3dofCase {
    /// Parse JSON text and validate it; the error names the field and the rule.
    pub fn from_json(text: &str) -> Result<Entry3dofCase, CaseError> {
        let case: Entry3dofCase = super::validate::parse_json(text)?;
        case.problem()?;
        Ok(case)
    }

    pub fn planet(&self) -> Result<Planet, CaseError> {
        let p = &self.planet;
        let base = match p.name {
            Some(PlanetName::Mars) => Some(Planet::MARS),
            Some(PlanetName::Earth) => Some(Planet::EARTH),
            None => None,
        };
        let pick = |field: &str, given: Option<f64>, named: Option<f64>| {
            given.or(named).ok_or_else(|| {
                err(
                    format!("planet.{field}"),
                    "is required without a planet name (mars, earth)",
                )
            })
        };
        let planet = Planet {
            mu_m3_s2: pick("mu_m3_s2", p.mu_m3_s2, base.map(|b| b.mu_m3_s2))?,
            radius_m: pick("radius_m", p.radius_m, base.map(|b| b.radius_m))?,
            rotation_rad_s: pick(
                "rotation_rad_s",
                p.rotation_rad_s,
                base.map(|b| b.rotation_rad_s),
            )?,
        };
        positive_below("planet.mu_m3_s2", planet.mu_m3_s2, MAX_MU_M3_S2)?;
        positive_below("planet.radius_m", planet.radius_m, MAX_RADIUS_M)?;
        finite_in(
            "planet.rotation_rad_s",
            planet.rotation_rad_s,
            -MAX_ROTATION_RAD_S,
            MAX_ROTATION_RAD_S,
        )?;
        Ok(planet)
    }

    fn model(&self) -> Result<EntryModel, CaseError> {
        let planet = self.planet()?;
        let atmosphere = match self.atmosphere {
            AtmosphereSpec::Exponential {
                rho0_kg_m3,
                scale_height_m,
            } => {
                positive_below("atmosphere.rho0_kg_m3", rho0_kg_m3, 1.0e3)?;
                positive_below("atmosphere.scale_height_m", scale_height_m, 1.0e6)?;
                Atmosphere::Exponential(ExponentialAtmosphere {
                    rho0_kg_m3,
                    scale_height_m,
                })
            }
            AtmosphereSpec::MarsThesis => Atmosphere::MarsThesis,
        };
        let lift_drag = match &self.aerodynamics {
            AeroSpec::Polynomial {
                lift_coefficients,
                drag_coefficients,
                reference_area_m2,
                mass_kg,
            } => {
                for (name, c) in [
                    ("lift_coefficients", lift_coefficients),
                    ("drag_coefficients", drag_coefficients),
                ] {
                    let field = format!("aerodynamics.{name}");
                    if c.is_empty() || c.len() > MAX_COEFFICIENTS {
                        return Err(err(
                            field,
                            format!("must have 1 to {MAX_COEFFICIENTS} coefficients"),
                        ));
                    }
                    for (i, v) in c.iter().enumerate() {
                        finite_in(&format!("{field}[{i}]"), *v, -1e3, 1e3)?;
                    }
                }
                positive_below("aerodynamics.reference_area_m2", *reference_area_m2, 1e4)?;
                positive_below("aerodynamics.mass_kg", *mass_kg, 1e7)?;
                LiftDrag::Polynomial {
                    coefficients: PolynomialAero {
                        lift: lift_coefficients.clone(),
                        drag: drag_coefficients.clone(),
                    },
                    reference_area_m2: *reference_area_m2,
                    mass_kg: *mass_kg,
                }
            }
            AeroSpec::NewtonianCone {
                cone_half_angle_deg,
                reference_area_m2,
                mass_kg,
            } => {
                if !(cone_half_angle_deg.is_finite()
                    && *cone_half_angle_deg > 0.0
                    && *cone_half_angle_deg < 90.0)
                {
                    return Err(err(
                        "aerodynamics.cone_half_angle_deg",
                        "must be strictly between 0 and 90",
                    ));
                }
                positive_below("aerodynamics.reference_area_m2", *reference_area_m2, 1e4)?;
                positive_below("aerodynamics.mass_kg", *mass_kg, 1e7)?;
                LiftDrag::NewtonianCone(NewtonianCone {
                    cone_half_angle_rad: cone_half_angle_deg.to_radians(),
                    reference_area_m2: *reference_area_m2,
                    mass_kg: *mass_kg,
                })
            }
            AeroSpec::Trim {
                lift_to_drag,
                ballistic_coefficient_kg_m2,
            } => {
                finite_in("aerodynamics.lift_to_drag", *lift_to_drag, -5.0, 5.0)?;
                positive_below(
                    "aerodynamics.ballistic_coefficient_kg_m2",
                    *ballistic_coefficient_kg_m2,
                    1e5,
                )?;
                LiftDrag::Trim(TrimAero {
                    lift_to_drag: *lift_to_drag,
                    ballistic_coefficient_kg_m2: *ballistic_coefficient_kg_m2,
                })
            }
        };
        Ok(EntryModel {
            planet,
            atmosphere,
            lift_drag,
        })
    }

    fn heat_rate(&self) -> Result<Option<HeatRate>, CaseError> {
        Ok(match &self.heat_rate {
            None => None,
            Some(HeatRateSpec::BettsShuttle) => Some(HeatRate::BettsShuttle),
            Some(HeatRateSpec::SuttonGraves { k, nose_radius_m }) => {
                let k = k.unwrap_or(if self.planet.name == Some(PlanetName::Mars) {
                    SUTTON_GRAVES_K_CO2
                } else {
                    SUTTON_GRAVES_K_AIR
                });
                positive_below("heat_rate.k", k, 1.0)?;
                positive_below("heat_rate.nose_radius_m", *nose_radius_m, 100.0)?;
                Some(HeatRate::SuttonGraves {
                    k,
                    nose_radius_m: *nose_radius_m,
                })
            }
        })
    }

    fn initial_state(&self, planet: &Planet) -> Result<EntryState<f64>, CaseError> {
        let i = &self.initial;
        finite_in("initial.altitude_m", i.altitude_m, 0.0, MAX_ALTITUDE_M)?;
        finite_in("initial.longitude_deg", i.longitude_deg, -360.0, 360.0)?;
        finite_in("initial.latitude_deg", i.latitude_deg, -89.0, 89.0)?;
        positive_below("initial.speed_mps", i.speed_mps, MAX_SPEED_MPS)?;
        finite_in("initial.flight_path_deg", i.flight_path_deg, -89.0, 89.0)?;
        finite_in("initial.heading_deg", i.heading_deg, -360.0, 360.0)?;
        Ok(EntryState {
            radius_m: planet.radius_m + i.altitude_m,
            longitude_rad: i.longitude_deg.to_radians(),
            latitude_rad: i.latitude_deg.to_radians(),
            speed_mps: i.speed_mps,
            flight_path_rad: i.flight_path_deg.to_radians(),
            heading_rad: i.heading_deg.to_radians(),
        })
    }

    fn control(
        &self,
        name: &str,
        spec: &EntryControlSpec,
        default: (f64, f64),
        guess: f64,
    ) -> Result<(ControlBounds, Vec<(f64, f64)>), CaseError> {
        let f = |field: &str| format!("controls.{name}.{field}");
        let min = spec.min_deg.unwrap_or(default.0);
        let max = spec.max_deg.unwrap_or(default.1);
        finite_in(&f("min_deg"), min, -180.0, 180.0)?;
        finite_in(&f("max_deg"), max, -180.0, 180.0)?;
        if min >= max {
            return Err(err(f("max_deg"), "must be greater than min_deg"));
        }
        if let Some(v) = spec.fixed_deg {
            finite_in(&f("fixed_deg"), v, -180.0, 180.0)?;
            if spec.rate_max_deg_s.is_some() || spec.guess_deg.is_some() {
                return Err(err(
                    f("fixed_deg"),
                    "a fixed control takes no rate_max_deg_s or guess_deg",
                ));
            }
        }
        if let Some(r) = spec.rate_max_deg_s {
            positive_below(&f("rate_max_deg_s"), r, 1e3)?;
        }
        let pairs: Vec<(f64, f64)> = match &spec.guess_deg {
            None => vec![(0.0, guess.clamp(min, max))],
            Some(GuessSpec::Constant(v)) => {
                finite_in(&f("guess_deg"), *v, min, max)?;
                vec![(0.0, *v)]
            }
            Some(GuessSpec::History(h)) => {
                if h.is_empty() || h.len() > MAX_GUESS_PAIRS {
                    return Err(err(f("guess_deg"), "must have 1 to 4000 [t_s, deg] pairs"));
                }
                for (k, [t, v]) in h.iter().enumerate() {
                    finite_in(&format!("{}[{k}][0]", f("guess_deg")), *t, 0.0, MAX_TIME_S)?;
                    finite_in(&format!("{}[{k}][1]", f("guess_deg")), *v, min, max)?;
                    if k > 0 && *t <= h[k - 1][0] {
                        return Err(err(
                            format!("{}[{k}][0]", f("guess_deg")),
                            "times must increase",
                        ));
                    }
                }
                h.iter().map(|[t, v]| (*t, *v)).collect()
            }
        };
        Ok((
            ControlBounds {
                min_rad: min.to_radians(),
                max_rad: max.to_radians(),
                fixed_rad: spec.fixed_deg.map(f64::to_radians),
                rate_max_rad_s: spec.rate_max_deg_s.map(f64::to_radians),
            },
            pairs
                .into_iter()
                .map(|(t, v)| (t, v.to_radians()))
                .collect(),
        ))
    }

    /// The validated problem; the error names the field and the rule.
    pub fn problem(&self) -> Result<EntryProblem, CaseError> {
        if self.problem != PROBLEM {
            return Err(err("problem", format!("must be {PROBLEM}")));
        }
        crate::user_text::check_name(&self.name).map_err(|rule| err("name", rule))?;
        let model = self.model()?;
        let heat_rate = self.heat_rate()?;
        let initial = self.initial_state(&model.planet)?;
        if let Some((low_m, high_m)) = model.atmosphere.altitude_range_m()
            && !(low_m..=high_m).contains(&self.initial.altitude_m)
        {
            return Err(err(
                "initial.altitude_m",
                format!("must be inside the atmosphere model's {low_m}–{high_m} m"),
            ));
        }
        let stop_target = self.terminal.get(self.stop).ok_or_else(|| {
            err(
                "stop",
                format!("names {}, which has no terminal target", self.stop.as_str()),
            )
        })?;
        let mut terminal = Vec::new();
        let mut stop = None;
        for name in FieldName::ALL {
            let Some(t) = self.terminal.get(name) else {
                continue;
            };
            let field = format!("terminal.{}", name.as_str());
            let (lo, hi) = match name {
                FieldName::AltitudeM => (0.0, MAX_ALTITUDE_M),
                FieldName::SpeedMps => (0.0, MAX_SPEED_MPS),
                FieldName::LatitudeDeg | FieldName::FlightPathDeg => (-89.0, 89.0),
                _ => (-720.0, 720.0),
            };
            finite_in(&format!("{field}.value"), t.value, lo, hi)?;
            let tolerance = t.tolerance.unwrap_or(name.default_tolerance());
            positive_below(&format!("{field}.tolerance"), tolerance, 1e6)?;
            let value = t.value * name.to_si();
            if name == self.stop {
                stop = Some(StopCondition {
                    field: name.field(),
                    value,
                });
            } else {
                terminal.push(TerminalTarget {
                    field: name.field(),
                    value,
                    tolerance: tolerance * name.to_si(),
                });
            }
        }
        let stop = stop.expect("the stop field has a target");
        let start = stop.field.value(&model, &initial);
        if (start - stop_target.value * self.stop.to_si()).abs() < 1e-9 {
            return Err(err(
                "stop",
                "the initial state already meets the stopping condition",
            ));
        }
        let c = &self.controls;
        positive_below("controls.node_interval_s", c.node_interval_s, 1e3)?;
        positive_below("controls.max_time_s", c.max_time_s, MAX_TIME_S)?;
        if c.max_time_s / c.node_interval_s > MAX_NODES {
            return Err(err(
                "controls.node_interval_s",
                format!("max_time_s / node_interval_s must be at most {MAX_NODES} nodes"),
            ));
        }
        let substeps = match self.solver.step_s {
            None => DEFAULT_SUBSTEPS,
            Some(step) => {
                positive_below("solver.step_s", step, c.node_interval_s)?;
                let n = (c.node_interval_s / step).round();
                if (n * step - c.node_interval_s).abs() > 1e-9 * c.node_interval_s || n > 64.0 {
                    return Err(err(
                        "solver.step_s",
                        "must divide controls.node_interval_s into at most 64 steps",
                    ));
                }
                n as usize
            }
        };
        let rate_weight = c.rate_weight.unwrap_or(0.0);
        finite_in("controls.rate_weight", rate_weight, 0.0, 1e6)?;
        let trim = matches!(self.aerodynamics, AeroSpec::Trim { .. });
        if trim && (c.alpha != EntryControlSpec::default()) {
            return Err(err(
                "controls.alpha",
                "a trim vehicle flies its trim angle: give no alpha control",
            ));
        }
        let (mut alpha, alpha_guess) = self.control("alpha", &c.alpha, ALPHA_BOX_DEG, 0.0)?;
        if trim {
            alpha.fixed_rad = Some(0.0);
        }
        let (bank, bank_guess) = self.control("bank", &c.bank, BANK_BOX_DEG, 0.0)?;
        let mut path_max = [None; 3];
        for (q, v) in [
            (PathQuantity::DynamicPressure, self.constraints.q_max_pa),
            (PathQuantity::HeatRate, self.constraints.heat_rate_max_w_m2),
            (PathQuantity::Load, self.constraints.load_max_g),
        ] {
            if let Some(v) = v {
                positive_below(&format!("constraints.{}", bound_field(q)), v, 1e12)?;
                path_max[q.index()] = Some(v);
            }
        }
        if path_max[PathQuantity::HeatRate.index()].is_some() && heat_rate.is_none() {
            return Err(err(
                "constraints.heat_rate_max_w_m2",
                "needs a heat_rate model",
            ));
        }
        if self.objective == ObjectiveName::MinHeatLoad && heat_rate.is_none() {
            return Err(err("objective", "min_heat_load needs a heat_rate model"));
        }
        if let Some(n) = self.solver.max_iterations
            && (n == 0 || n > MAX_ITERATIONS)
        {
            return Err(err(
                "solver.max_iterations",
                format!("must be in [1, {MAX_ITERATIONS}]"),
            ));
        }
        if let Some(t) = self.solver.time_limit_s {
            positive_below("solver.time_limit_s", t, 1e6)?;
        }
        Ok(EntryProblem {
            model,
            heat_rate,
            initial,
            stop,
            terminal,
            objective: self.objective.objective(),
            alpha,
            bank,
            path_max,
            rate_weight,
            step_s: c.node_interval_s,
            substeps,
            max_time_s: c.max_time_s,
            alpha_guess,
            bank_guess,
        })
    }

    /// Solve the case; `progress` sees every iteration and stops the solve
    /// by returning false.
    pub fn solve(
        &self,
        progress: impl FnMut(&EntryProgress) -> bool,
    ) -> Result<EntryResult, CaseError> {
        let problem = self.problem()?;
        let settings = self.settings();
        let solution = solve_entry(&problem, &settings, progress);
        Ok(report::result(
            &problem,
            &solution,
            settings.bound_tolerance,
        ))
    }

    pub fn settings(&self) -> EntrySettings {
        let mut s = EntrySettings::default();
        if let Some(n) = self.solver.max_iterations {
            s.max_iterations = n;
        }
        s
    }
}

fn bound_field(q: PathQuantity) -> &'static str {
    match q {
        PathQuantity::DynamicPressure => "q_max_pa",
        PathQuantity::HeatRate => "heat_rate_max_w_m2",
        PathQuantity::Load => "load_max_g",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::entry_3dof::shuttle;
    use crate::solve_status::SolveStatus;

    const SHUTTLE: &str = include_str!("../../examples/shuttle_max_crossrange.json");
    const SHUTTLE_HEATING: &str =
        include_str!("../../examples/shuttle_max_crossrange_heating.json");

    /// A field's name in messages and results is its JSON key, and its unit
    /// the one that name says.
    #[test]
    fn a_field_is_named_as_its_json_key() {
        for f in FieldName::ALL {
            let key = serde_json::to_value(f).unwrap();
            assert_eq!(key.as_str(), Some(f.as_str()));
            assert_eq!(f.field().in_named_unit(1.0), 1.0 / f.to_si());
        }
    }

    #[test]
    fn the_shipped_shuttle_cases_are_betts_problem() {
        let plain = Entry3dofCase::from_json(SHUTTLE)
            .unwrap()
            .problem()
            .unwrap();
        assert_eq!(plain, shuttle::problem(false, 20.0, 4));
        let heating = Entry3dofCase::from_json(SHUTTLE_HEATING)
            .unwrap()
            .problem()
            .unwrap();
        assert_eq!(heating, shuttle::problem(true, 10.0, 2));
    }

    /// Betts' published optima (docs/entry_3dof.md §4): 34.1412 deg in
    /// 2008.59 s, and 30.6255 deg heating-limited (2198.67 s, weakly
    /// determined), each re-flown at half the step within the terminal
    /// tolerances and the heating bound.
    #[test]
    fn the_shuttle_reproduces_the_published_optima() {
        for (text, latitude_deg, final_time_s, time_tolerance) in [
            (SHUTTLE, 34.1412, 2008.59, 1e-4),
            (SHUTTLE_HEATING, 30.6255, 2198.67, 1e-3),
        ] {
            let r = Entry3dofCase::from_json(text)
                .unwrap()
                .solve(|_| true)
                .unwrap();
            assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
            let lat = r.final_state.unwrap().latitude_deg;
            assert!((lat / latitude_deg - 1.0).abs() <= 1e-4, "latitude {lat}");
            let tf = r.final_time_s.unwrap();
            assert!(
                (tf / final_time_s - 1.0).abs() <= time_tolerance,
                "final time {tf}"
            );
            assert!(r.terminal.iter().all(|m| m.miss_in_tolerances.abs() <= 1.0));
            assert!(r.reflight.meets_constraints, "{:?}", r.reflight);
            assert!(
                r.path_bounds.iter().all(|b| b.excess <= 1e-3),
                "{:?}",
                r.path_bounds
            );
        }
    }

    const CAPSULE: &str = include_str!("../../examples/mars_capsule_downrange.json");
    const CAPSULE_HEATING: &str =
        include_str!("../../examples/mars_capsule_downrange_heating.json");

    fn solved(text: &str) -> EntryResult {
        Entry3dofCase::from_json(text)
            .unwrap()
            .solve(|_| true)
            .unwrap()
    }

    /// The Mars capsule must modulate its bank to stop short of its
    /// full-lift-up range: it converges at the target, deploys higher than
    /// flying lift up does, and bounding the heat rate below the free
    /// answer's peak costs deploy altitude while the bound holds at every
    /// integration point, also re-flown at half the step.
    #[test]
    fn the_mars_capsule_modulates_its_bank_to_its_target() {
        let mut lift_up = Entry3dofCase::from_json(CAPSULE).unwrap();
        lift_up.terminal.latitude_deg = None;
        lift_up.controls.bank = EntryControlSpec {
            fixed_deg: Some(0.0),
            ..Default::default()
        };
        let up = lift_up.solve(|_| true).unwrap();
        let up_lat = up.final_state.unwrap().latitude_deg;
        assert!(up_lat > 8.5, "the full-lift-up range {up_lat} deg");

        let free = solved(CAPSULE);
        assert_eq!(free.status, SolveStatus::Converged, "{}", free.stop_reason);
        assert!((free.final_state.unwrap().latitude_deg - 8.0).abs() <= 1e-3);
        assert!(free.reflight.meets_constraints, "{:?}", free.reflight);
        let free_alt = free.objective_value.unwrap();
        let up_alt = up.objective_value.unwrap();
        assert!(
            free_alt > up_alt + 1000.0,
            "{free_alt} m against {up_alt} m"
        );
        let free_peak = free.max_heat_rate_w_m2.unwrap();

        let bounded = solved(CAPSULE_HEATING);
        assert_eq!(
            bounded.status,
            SolveStatus::Converged,
            "{}",
            bounded.stop_reason
        );
        let max = bounded.path_bounds[0].max;
        assert!(free_peak > max, "the bound must bind: {free_peak} W/m^2");
        assert!(
            bounded.path_bounds[0].excess <= 1e-3,
            "{:?}",
            bounded.path_bounds
        );
        // Held at the reported points, which resolve the heat pulse.
        let peak = bounded
            .trajectory
            .heat_rate_w_m2
            .iter()
            .fold(0.0f64, |a, &v| a.max(v));
        assert!(peak <= max * (1.0 + 1e-3) && peak >= max * 0.99, "{peak}");
        assert!(bounded.reflight.meets_constraints, "{:?}", bounded.reflight);
        let bounded_alt = bounded.objective_value.unwrap();
        assert!(
            bounded_alt < free_alt,
            "{bounded_alt} m against {free_alt} m"
        );
    }
}
