//! Does a stated result agree with its re-flight? Every value a re-flight
//! re-derives is one entry of [`checks`]: (field, stated, re-derived,
//! tolerance). [`compare`] first checks what the stated status claims (a
//! converged result meets its case's path bounds; a converged or stalled
//! one its entry state), then every entry's length, then every value, and
//! names the first that disagrees.
//!
//! Not re-derived, so not compared: `gamma`, `stop_reason`, the iteration
//! counts and history, and under the augmented Lagrangian (the default
//! with a path bound) the `penalty`, the multipliers and the penalty
//! parameter, which depend on multipliers a bundle does not carry; there
//! `cost` is held to `mass_kg.total + penalty`, its definition.

use serde::Serialize;

use super::BundleError;
use crate::case::{Case, QFormulation, path_bound_field_names};
use crate::dynamics::{PathQuantity, Phase};
use crate::optimizer::{self, Settings, path_bounds};
use crate::result::{PathBoundReport, QBoundReport, SolveResult, SolveStatus, TrajectoryOut};
use crate::simulator::SimConfig;

/// How far a stated number may be from the re-derived one:
/// `|stated - derived| <= abs + rel * |derived|` (abs in the field's unit).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tolerance {
    pub rel: f64,
    pub abs: f64,
}

impl Tolerance {
    /// Settings echoed from the case, and the labels.
    pub const EXACT: Tolerance = Tolerance { rel: 0.0, abs: 0.0 };
    /// What follows from the design alone (the mass breakdown, the design
    /// itself): only the degree/radian round trip separates them.
    pub const DESIGN: Tolerance = Tolerance {
        rel: 1e-9,
        abs: 1e-9,
    };
    /// What is read off the re-flown trajectory (its columns, peaks, entry
    /// miss, the penalty). An honest round trip reproduces them bit for bit
    /// (docs/service.md "Sharing"); this leaves room for another machine's
    /// floating point, and is 1 cm in 10 km, 0.5 mPa in 500 Pa.
    pub const FLOWN: Tolerance = Tolerance {
        rel: 1e-6,
        abs: 1e-6,
    };

    fn admits(self, stated: f64, derived: f64) -> bool {
        stated == derived
            || (stated.is_nan() && derived.is_nan())
            || (stated - derived).abs() <= self.abs + self.rel * derived.abs()
    }
}

/// The tolerances of a comparison, for the import's answer.
pub fn tolerances() -> serde_json::Value {
    serde_json::json!({"design": Tolerance::DESIGN, "flown": Tolerance::FLOWN})
}

/// One stated value or its re-derivation.
#[derive(Debug, Clone, Copy)]
enum Quantity<'a> {
    Number(f64),
    Optional(Option<f64>),
    Series(&'a [f64]),
    Labels(&'a [String]),
    Text(&'a str),
    /// Whether a report (a path bound's) is there at all.
    Present(bool),
}

impl Quantity<'_> {
    /// Elements of a series; `None` for a single value.
    fn len(&self) -> Option<usize> {
        match self {
            Quantity::Series(v) => Some(v.len()),
            Quantity::Labels(v) => Some(v.len()),
            _ => None,
        }
    }
}

/// One comparison of a stated value with its re-derivation.
struct Check<'a> {
    field: String,
    stated: Quantity<'a>,
    derived: Quantity<'a>,
    tolerance: Tolerance,
}

fn check<'a>(
    field: impl Into<String>,
    stated: Quantity<'a>,
    derived: Quantity<'a>,
    tolerance: Tolerance,
) -> Check<'a> {
    Check {
        field: field.into(),
        stated,
        derived,
        tolerance,
    }
}

impl Check<'_> {
    fn refuse(&self, message: String) -> BundleError {
        BundleError::new(self.field.clone(), message)
    }

    fn tolerance_text(&self) -> String {
        let t = self.tolerance;
        if t == Tolerance::EXACT {
            "must be equal".into()
        } else {
            format!("tolerance {:e} + {:e} x |re-derived|", t.abs, t.rel)
        }
    }

    /// A series of another length than its re-derivation.
    fn length_mismatch(&self) -> Option<BundleError> {
        match (self.stated.len(), self.derived.len()) {
            (Some(a), Some(b)) if a != b => Some(self.refuse(format!(
                "{a} values stated; the re-flight has {b} (one per node it flies)"
            ))),
            _ => None,
        }
    }

    /// A value (or a series' first element) off its re-derivation.
    fn value_mismatch(&self) -> Option<BundleError> {
        let t = self.tolerance;
        let off = |stated: String, derived: String| {
            Some(self.refuse(format!(
                "stated {stated}, re-derived {derived} ({})",
                self.tolerance_text()
            )))
        };
        match (self.stated, self.derived) {
            (Quantity::Number(a), Quantity::Number(b)) if !t.admits(a, b) => {
                off(a.to_string(), b.to_string())
            }
            (Quantity::Optional(a), Quantity::Optional(b)) => match (a, b) {
                (Some(x), Some(y)) if !t.admits(x, y) => off(x.to_string(), y.to_string()),
                (Some(_), None) | (None, Some(_)) => off(shown(a), shown(b)),
                _ => None,
            },
            (Quantity::Series(a), Quantity::Series(b)) => {
                let k = (0..a.len().min(b.len())).find(|&k| !t.admits(a[k], b[k]))?;
                Some(self.refuse(format!(
                    "[{k}] (t_s index) stated {}, re-flown {} ({})",
                    a[k],
                    b[k],
                    self.tolerance_text()
                )))
            }
            (Quantity::Labels(a), Quantity::Labels(b)) => {
                let k = (0..a.len().min(b.len())).find(|&k| a[k] != b[k])?;
                Some(self.refuse(format!(
                    "[{k}] stated {:?}, re-derived {:?}",
                    super::fields::excerpt(&a[k]),
                    b[k]
                )))
            }
            (Quantity::Text(a), Quantity::Text(b)) if a != b => {
                off(format!("{:?}", super::fields::excerpt(a)), format!("{b:?}"))
            }
            (Quantity::Present(a), Quantity::Present(b)) if a != b => {
                let p = |x: bool| if x { "present" } else { "absent" };
                off(p(a).into(), p(b).into())
            }
            _ => None,
        }
    }
}

fn shown(v: Option<f64>) -> String {
    v.map_or_else(|| "absent".into(), |x| x.to_string())
}

/// Is the result's stated penalty one a re-flight reproduces? Not under
/// the augmented Lagrangian with a path bound (its multipliers are not in
/// the bundle).
fn penalty_rederived(case: &Case) -> bool {
    !case.constraints.has_path_bounds()
        || case.constraints.q_formulation.unwrap_or_default() == QFormulation::Penalty
}

/// Every value a re-flight re-derives, in the order they are compared.
fn checks<'a>(case: &Case, s: &'a SolveResult, r: &'a SolveResult) -> Vec<Check<'a>> {
    use Quantity::{Labels, Number, Optional, Present, Text};
    let (d, flown) = (Tolerance::DESIGN, Tolerance::FLOWN);
    let settings = Settings::from_case(case);
    let mut list = vec![
        check(
            "result.design.cone_half_angle_deg",
            Number(s.design.cone_half_angle_deg),
            Number(r.design.cone_half_angle_deg),
            d,
        ),
        check(
            "result.design.parachute_diameter_m",
            Optional(s.design.parachute_diameter_m),
            Optional(r.design.parachute_diameter_m),
            d,
        ),
        check(
            "result.design.switch_time_s",
            Optional(s.design.switch_time_s),
            Optional(r.design.switch_time_s),
            d,
        ),
        check(
            "result.design.ignition_time_s",
            Optional(s.design.ignition_time_s),
            Optional(r.design.ignition_time_s),
            d,
        ),
        check(
            "result.design.max_thrust_n",
            Optional(s.design.max_thrust_n),
            Optional(r.design.max_thrust_n),
            d,
        ),
        check(
            "result.design.propellant_mass_kg",
            Optional(s.design.propellant_mass_kg),
            Optional(r.design.propellant_mass_kg),
            d,
        ),
    ];
    let (sm, rm) = (&s.mass_kg, &r.mass_kg);
    list.extend([
        check(
            "result.mass_kg.total",
            Number(sm.total),
            Number(rm.total),
            d,
        ),
        check(
            "result.mass_kg.aeroshell",
            Number(sm.aeroshell),
            Number(rm.aeroshell),
            d,
        ),
        check(
            "result.mass_kg.parachute",
            Optional(sm.parachute),
            Optional(rm.parachute),
            d,
        ),
        check(
            "result.mass_kg.lander_or_payload",
            Number(sm.lander_or_payload),
            Number(rm.lander_or_payload),
            d,
        ),
        check(
            "result.mass_kg.engines",
            Optional(sm.engines),
            Optional(rm.engines),
            d,
        ),
        check(
            "result.mass_kg.tanks",
            Optional(sm.tanks),
            Optional(rm.tanks),
            d,
        ),
        check(
            "result.mass_kg.propellant",
            Optional(sm.propellant),
            Optional(rm.propellant),
            d,
        ),
    ]);
    let (sc, rc) = (&s.constraint_violation, &r.constraint_violation);
    list.extend([
        check(
            "result.constraint_violation.x_m",
            Number(sc.x_m),
            Number(rc.x_m),
            flown,
        ),
        check(
            "result.constraint_violation.y_m",
            Number(sc.y_m),
            Number(rc.y_m),
            flown,
        ),
        check(
            "result.constraint_violation.vx_mps",
            Number(sc.vx_mps),
            Number(rc.vx_mps),
            flown,
        ),
        check(
            "result.constraint_violation.propellant_kg",
            Optional(sc.propellant_kg),
            Optional(rc.propellant_kg),
            flown,
        ),
        check(
            "result.max_q_pa",
            Number(s.max_q_pa),
            Number(r.max_q_pa),
            flown,
        ),
        check(
            "result.max_heat_rate_w_m2",
            Number(s.max_heat_rate_w_m2),
            Number(r.max_heat_rate_w_m2),
            flown,
        ),
        check(
            "result.heat_load_j_m2",
            Number(s.heat_load_j_m2),
            Number(r.heat_load_j_m2),
            flown,
        ),
        check(
            "result.max_load_g",
            Number(s.max_load_g),
            Number(r.max_load_g),
            flown,
        ),
        check(
            "result.flight_time_s",
            Number(s.flight_time_s),
            Number(r.flight_time_s),
            flown,
        ),
    ]);
    if penalty_rederived(case) {
        list.push(check(
            "result.penalty",
            Number(s.penalty),
            Number(r.penalty),
            flown,
        ));
        list.push(check("result.cost", Number(s.cost), Number(r.cost), flown));
    } else {
        list.push(check(
            "result.cost",
            Number(s.cost),
            Number(s.mass_kg.total + s.penalty),
            flown,
        ));
    }
    let (se, re) = (&s.solver, &r.solver);
    list.extend([
        check(
            "result.solver.step_s",
            Number(se.step_s),
            Number(re.step_s),
            Tolerance::EXACT,
        ),
        check(
            "result.solver.direction",
            Text(&se.direction),
            Text(&re.direction),
            Tolerance::EXACT,
        ),
        check(
            "result.solver.max_iterations",
            Number(f64::from(se.max_iterations)),
            Number(f64::from(settings.max_iterations)),
            Tolerance::EXACT,
        ),
        check(
            "result.solver.alpha_rate_weight",
            Number(se.alpha_rate_weight),
            Number(re.alpha_rate_weight),
            Tolerance::EXACT,
        ),
        check(
            "result.solver.alpha_box",
            Text(se.alpha_box.as_str()),
            Text(re.alpha_box.as_str()),
            Tolerance::EXACT,
        ),
        check(
            "result.active_bounds.design",
            Labels(&s.active_bounds.design),
            Labels(&r.active_bounds.design),
            Tolerance::EXACT,
        ),
    ]);
    // What a bound's report re-derives: formulation, excess and (the
    // penalty's absent) multipliers.
    let q = |b: &QBoundReport| {
        (
            b.formulation,
            b.max_excess_pa,
            b.multiplier_max_glide,
            b.multiplier_max_parachute,
            b.penalty_parameter,
        )
    };
    let p = |b: &PathBoundReport| {
        (
            b.formulation,
            b.max_excess,
            b.multiplier_max_glide,
            b.multiplier_max_parachute,
            b.penalty_parameter,
        )
    };
    for (name, stated, derived) in [
        (
            "q_bound",
            s.q_bound.as_ref().map(q),
            r.q_bound.as_ref().map(q),
        ),
        (
            "heat_rate_bound",
            s.heat_rate_bound.as_ref().map(p),
            r.heat_rate_bound.as_ref().map(p),
        ),
        (
            "load_bound",
            s.load_bound.as_ref().map(p),
            r.load_bound.as_ref().map(p),
        ),
    ] {
        list.push(check(
            format!("result.{name}"),
            Present(stated.is_some()),
            Present(derived.is_some()),
            Tolerance::EXACT,
        ));
        let (Some(a), Some(b)) = (stated, derived) else {
            continue;
        };
        let excess = if name == "q_bound" {
            "max_excess_pa"
        } else {
            "max_excess"
        };
        list.push(check(
            format!("result.{name}.formulation"),
            Text(a.0.as_str()),
            Text(b.0.as_str()),
            Tolerance::EXACT,
        ));
        list.push(check(
            format!("result.{name}.{excess}"),
            Number(a.1),
            Number(b.1),
            flown,
        ));
        if b.0 == QFormulation::Penalty {
            // The penalty has no multipliers: both absent.
            for (field, x, y) in [
                ("multiplier_max_glide", a.2, b.2),
                ("multiplier_max_parachute", a.3, b.3),
                ("penalty_parameter", a.4, b.4),
            ] {
                list.push(check(
                    format!("result.{name}.{field}"),
                    Optional(x),
                    Optional(y),
                    Tolerance::EXACT,
                ));
            }
        }
    }
    list.extend(trajectory_checks(&s.trajectory, &r.trajectory));
    list
}

/// Each stated column against the re-flown one, node by node.
fn trajectory_checks<'a>(s: &'a TrajectoryOut, r: &'a TrajectoryOut) -> Vec<Check<'a>> {
    let mut list: Vec<Check> = s
        .columns()
        .into_iter()
        .zip(r.columns())
        .map(|((name, a), (_, b))| {
            check(
                format!("result.trajectory.{name}"),
                Quantity::Series(a),
                Quantity::Series(b),
                Tolerance::FLOWN,
            )
        })
        .collect();
    list.push(check(
        "result.trajectory.phase",
        Quantity::Labels(&s.phase),
        Quantity::Labels(&r.phase),
        Tolerance::EXACT,
    ));
    list
}

/// What the stated status claims, against the re-flight: a converged
/// result meets each path bound of its case to the solver's own
/// tolerance (under the augmented Lagrangian; the penalty formulation
/// only prices an excess, and that price is compared as the penalty),
/// and a converged or stalled one (both stop feasible) meets the entry
/// state to the case's tolerances.
fn check_claims(case: &Case, s: &SolveResult, r: &SolveResult) -> Result<(), BundleError> {
    let status = s.status.as_str();
    if s.status == SolveStatus::Converged && !penalty_rederived(case) {
        let cfg = SimConfig::from_case(case);
        for quantity in PathQuantity::ALL {
            for phase in [Phase::Glide, Phase::Parachute] {
                let (Some(max), Some((field, _))) = (
                    case.constraints.path_bound(quantity, phase).0,
                    path_bound_field_names(quantity, phase),
                ) else {
                    continue;
                };
                let peak = phase_peak(&r.trajectory, quantity, phase);
                let allowed = path_bounds::tolerance(&cfg, quantity);
                // NaN (a peak that cannot be read) meets no bound.
                let met = peak - max <= allowed + Tolerance::FLOWN.abs + Tolerance::FLOWN.rel * max;
                if !met {
                    return Err(BundleError::new(
                        format!("case.constraints.{field}"),
                        format!(
                            "the result is stated {status}, but its re-flight's {} peaks at {peak} {unit} \
                             in the {} phase, over this bound of {max} {unit} by more than the solver's \
                             tolerance ({allowed} {unit})",
                            quantity.describe(),
                            phase.as_str(),
                            unit = quantity.unit(),
                        ),
                    ));
                }
            }
        }
    }
    if matches!(s.status, SolveStatus::Converged | SolveStatus::Stalled) {
        let norm = optimizer::scaled_entry_miss(case, &r.constraint_violation);
        let feasible = norm <= 1.0 + Tolerance::FLOWN.rel;
        if !feasible {
            return Err(BundleError::new(
                "result.status",
                format!(
                    "stated {status}, which stops feasible, but the re-flight misses the entry state \
                     by {norm} times the case's tolerances (solver.tolerance_*; at most 1)"
                ),
            ));
        }
    }
    Ok(())
}

/// The largest value of a path quantity over the nodes of one phase.
fn phase_peak(t: &TrajectoryOut, quantity: PathQuantity, phase: Phase) -> f64 {
    let column = match quantity {
        PathQuantity::DynamicPressure => &t.q_pa,
        PathQuantity::HeatRate => &t.heat_rate_w_m2,
        PathQuantity::Load => &t.load_g,
    };
    column
        .iter()
        .zip(&t.phase)
        .filter(|(_, p)| *p == phase.as_str())
        .map(|(v, _)| *v)
        // NaN propagates: a peak that cannot be read meets no bound.
        .fold(f64::NEG_INFINITY, |m, v| {
            if v.is_nan() || m.is_nan() {
                f64::NAN
            } else {
                m.max(v)
            }
        })
}

/// Compare a stated result with its re-flight on `case`: the status'
/// claims, then every series' length, then every value ([`checks`]).
/// `Err` names the first field that disagrees, with both values.
pub fn compare(
    case: &Case,
    stated: &SolveResult,
    reflown: &SolveResult,
) -> Result<(), BundleError> {
    check_claims(case, stated, reflown)?;
    let list = checks(case, stated, reflown);
    if let Some(e) = list.iter().find_map(Check::length_mismatch) {
        return Err(e);
    }
    match list.iter().find_map(Check::value_mismatch) {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
