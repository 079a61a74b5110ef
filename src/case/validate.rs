//! Parsing and validation of a [`Case`] at the edge (docs/cases.md): the
//! JSON must be objects with known fields, every rule docs/cases.md states
//! holds, and a refusal names the field and the rule.

use super::*;

/// serde's "unknown field `q_max`, expected one of `q_max_pa`, …" with the
/// nearest expected name suggested ("did you mean `q_max_pa`?"): the one
/// that starts with the unknown name, else the one fewest edits away.
pub fn did_you_mean(message: &str) -> String {
    let Some(rest) = message.strip_prefix("unknown field `") else {
        return message.to_string();
    };
    let Some((unknown, expected)) = rest.split_once('`') else {
        return message.to_string();
    };
    let names: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
    let best = names
        .iter()
        .filter(|n| n.starts_with(unknown) || unknown.starts_with(**n))
        .min_by_key(|n| n.len().abs_diff(unknown.len()))
        .or_else(|| {
            names
                .iter()
                .map(|n| (edits(unknown, n), n))
                .filter(|(d, n)| *d <= n.len().max(unknown.len()) / 3 + 1)
                .min_by_key(|(d, _)| *d)
                .map(|(_, n)| n)
        });
    match best {
        Some(n) => format!("{message}; did you mean `{n}`?"),
        None => message.to_string(),
    }
}

/// Levenshtein distance (names are short: a quadratic table is fine).
fn edits(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// Parse a case's JSON text: an object with known fields only, nothing after
/// it; a refusal names the field (a dotted path) and the rule.
pub(super) fn parse_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, CaseError> {
    if !text.trim_start().starts_with('{') {
        return Err(CaseError::new("(case)", "a case is a JSON object"));
    }
    let de = &mut serde_json::Deserializer::from_str(text);
    let case: T = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        // Text that is not JSON names no field (serde_path_to_error would
        // say `landing.?` for a case cut off inside `landing`): the case
        // is refused as a whole, with where the parser stopped.
        if inner.is_syntax() || inner.is_eof() {
            let inside = path.trim_end_matches('?').trim_end_matches('.');
            let context = if inside.is_empty() || inside == "." {
                String::new()
            } else {
                format!(" (inside {inside})")
            };
            return CaseError::new("(case)", format!("not valid JSON{context}: {inner}"));
        }
        // serde_path_to_error says "." for the root.
        let field = if path == "." || path == "?" || path.is_empty() {
            "(case)".to_string()
        } else {
            path
        };
        CaseError::new(field, did_you_mean(&inner.to_string()))
    })?;
    // Only whitespace may follow the case: `{..} garbage` is not a case.
    de.end()
        .map_err(|e| CaseError::new("(case)", format!("data after the case: {e}")))?;
    Ok(case)
}

impl Case {
    /// Parse JSON text and validate it; the error names the field and the rule.
    pub fn from_json(text: &str) -> Result<Case, CaseError> {
        let case: Case = parse_json(text)?;
        check_objects(text)?;
        case.validate()?;
        Ok(case)
    }

    /// Every rule of docs/cases.md that types alone cannot express, section by section.
    pub fn validate(&self) -> Result<(), CaseError> {
        crate::user_text::check_name(&self.name).map_err(|rule| CaseError::new("name", rule))?;
        self.validate_states()?;
        self.validate_vehicle()?;
        self.validate_design()?;
        self.validate_control()?;
        self.validate_wind()?;
        self.validate_constraints()?;
        self.validate_solver()?;
        self.validate_warm_start()?;
        Ok(())
    }

    /// The boundary states: finite, inside the models' ranges, the landing below and less energetic than the entry.
    fn validate_states(&self) -> Result<(), CaseError> {
        for (prefix, s) in [("landing", &self.landing), ("entry", &self.entry)] {
            for (name, v) in [
                ("x_m", s.x_m),
                ("y_m", s.y_m),
                ("vx_mps", s.vx_mps),
                ("vy_mps", s.vy_mps),
            ] {
                finite(&format!("{prefix}.{name}"), v)?;
            }
            within(
                &format!("{prefix}.x_m"),
                s.x_m,
                -MAX_RANGE_M,
                MAX_RANGE_M,
                "m",
            )?;
            within(
                &format!("{prefix}.vx_mps"),
                s.vx_mps,
                -MAX_SPEED_MPS,
                MAX_SPEED_MPS,
                "m/s",
            )?;
            within(
                &format!("{prefix}.vy_mps"),
                s.vy_mps,
                -MAX_SPEED_MPS,
                MAX_SPEED_MPS,
                "m/s",
            )?;
            if !(0.0..=100_000.0).contains(&s.y_m) {
                return Err(CaseError::new(
                    format!("{prefix}.y_m"),
                    "must lie in the atmosphere model's range 0..=100000 m",
                ));
            }
        }
        if self.landing.y_m >= self.entry.y_m {
            return Err(CaseError::new(
                "landing.y_m",
                "the landing state must lie below the entry state",
            ));
        }
        let g0 = crate::model::G0_MPS2;
        let energy = |s: &StateSpec| s.vx_mps.powi(2) + s.vy_mps.powi(2) + 2.0 * g0 * s.y_m;
        if energy(&self.landing) >= energy(&self.entry) {
            return Err(CaseError::new(
                "entry",
                "the entry energy (v^2 + 2 g0 y) must exceed the landing energy: the energy cutoff is never reached",
            ));
        }
        Ok(())
    }

    /// The vehicle's masses and volume: positive and below their limits.
    fn validate_vehicle(&self) -> Result<(), CaseError> {
        let v = &self.vehicle;
        if v.aeroshell_jettison != AeroshellJettison::AtDeployment && self.problem == Problem::Glide
        {
            return Err(CaseError::new(
                "vehicle.aeroshell_jettison",
                "only a glide_parachute case has a parachute phase to carry the aeroshell through",
            ));
        }
        positive_at_most(
            "vehicle.engine_isp_s",
            v.engine_isp_s,
            MAX_ENGINE_ISP_S,
            "s",
        )?;
        positive_at_most(
            "vehicle.engine_thrust_to_weight",
            v.engine_thrust_to_weight,
            MAX_ENGINE_THRUST_TO_WEIGHT,
            "",
        )?;
        finite("vehicle.tank_mass_fraction", v.tank_mass_fraction)?;
        within(
            "vehicle.tank_mass_fraction",
            v.tank_mass_fraction,
            0.0,
            MAX_TANK_MASS_FRACTION,
            "",
        )?;
        for (name, val, max, unit) in [
            ("vehicle.volume_m3", v.volume_m3, MAX_VOLUME_M3, "m^3"),
            (
                "vehicle.lander_mass_kg",
                v.lander_mass_kg,
                MAX_MASS_KG,
                "kg",
            ),
            (
                "vehicle.payload_mass_kg",
                v.payload_mass_kg,
                MAX_MASS_KG,
                "kg",
            ),
            (
                "vehicle.aeroshell_areal_mass_kg_m2",
                v.aeroshell_areal_mass_kg_m2,
                MAX_AREAL_MASS_KG_M2,
                "kg/m^2",
            ),
            (
                "vehicle.nose_radius_m",
                v.nose_radius_m,
                MAX_NOSE_RADIUS_M,
                "m",
            ),
        ] {
            positive_at_most(name, val, max, unit)?;
        }
        Ok(())
    }

    /// The first design guess and the names it may fix.
    fn validate_design(&self) -> Result<(), CaseError> {
        let d = &self.design;
        finite("design.cone_half_angle_deg", d.cone_half_angle_deg)?;
        if !(d.cone_half_angle_deg > 0.0 && d.cone_half_angle_deg < 90.0) {
            return Err(CaseError::new(
                "design.cone_half_angle_deg",
                "must lie in (0, 90) degrees",
            ));
        }
        let allowed = self.problem.design_names();
        for (i, f) in d.fixed.iter().enumerate() {
            if !allowed.contains(&f.as_str()) {
                return Err(CaseError::new(
                    format!("design.fixed[{i}]"),
                    format!(
                        "unknown design name {f:?} for problem {}; expected one of {allowed:?}",
                        self.problem.as_str()
                    ),
                ));
            }
        }
        // Checked for a glide case too (where they are unused): the defaults
        // pass, and an out-of-range value is a mistake either way.
        {
            positive_at_most(
                "design.parachute_diameter_m",
                d.parachute_diameter_m,
                MAX_PARACHUTE_DIAMETER_M,
                "m",
            )?;
            finite("design.switch_time_s", d.switch_time_s)?;
            if d.switch_time_s < -MAX_DURATION_S {
                return Err(CaseError::new(
                    "design.switch_time_s",
                    format!("must be >= -{MAX_DURATION_S} s"),
                ));
            }
            if d.switch_time_s >= 0.0 {
                return Err(CaseError::new(
                    "design.switch_time_s",
                    "must be negative (deployment happens before landing at t = 0)",
                ));
            }
        }
        self.validate_powered_design()
    }

    /// The powered phase's design guesses: only on a powered case; ignition
    /// between deployment and touchdown, thrust and propellant in range.
    fn validate_powered_design(&self) -> Result<(), CaseError> {
        let d = &self.design;
        let given = [
            ("design.ignition_time_s", d.ignition_time_s),
            ("design.max_thrust_n", d.max_thrust_n),
            ("design.propellant_mass_kg", d.propellant_mass_kg),
        ];
        if !self.problem.is_powered() {
            if let Some((field, _)) = given.iter().find(|(_, v)| v.is_some()) {
                return Err(CaseError::new(
                    *field,
                    "only a glide_parachute_powered case has a powered phase",
                ));
            }
            return Ok(());
        }
        let ignition = d.ignition_time_s.unwrap_or(DEFAULT_IGNITION_TIME_S);
        finite("design.ignition_time_s", ignition)?;
        if !(ignition < 0.0 && ignition > d.switch_time_s) {
            return Err(CaseError::new(
                "design.ignition_time_s",
                format!(
                    "must lie between design.switch_time_s ({} s) and touchdown (0 s)",
                    d.switch_time_s
                ),
            ));
        }
        if let Some(t) = d.max_thrust_n {
            positive_at_most("design.max_thrust_n", t, MAX_THRUST_NEWTONS, "N")?;
        }
        if let Some(p) = d.propellant_mass_kg {
            finite("design.propellant_mass_kg", p)?;
            within("design.propellant_mass_kg", p, 0.0, MAX_MASS_KG, "kg")?;
        }
        Ok(())
    }

    /// The first control guesses: `[t_s, value]` pairs, strictly increasing
    /// in time; the powered phase's only on a powered case.
    fn validate_control(&self) -> Result<(), CaseError> {
        let Some(c) = &self.control else {
            return Ok(());
        };
        if c.alpha_deg.is_empty() && c.throttle.is_empty() && c.thrust_direction_deg.is_empty() {
            return Err(CaseError::new(
                "control.alpha_deg",
                "must hold at least one [t_s, alpha_deg] pair",
            ));
        }
        schedule("control.alpha_deg", &c.alpha_deg, -90.0, 90.0)?;
        for (name, points) in [
            ("control.throttle", &c.throttle),
            ("control.thrust_direction_deg", &c.thrust_direction_deg),
        ] {
            if !points.is_empty() && !self.problem.is_powered() {
                return Err(CaseError::new(
                    name,
                    "only a glide_parachute_powered case has a powered phase",
                ));
            }
        }
        schedule("control.throttle", &c.throttle, 0.0, 1.0)?;
        schedule(
            "control.thrust_direction_deg",
            &c.thrust_direction_deg,
            -180.0,
            180.0,
        )
    }

    /// The wind scale.
    fn validate_wind(&self) -> Result<(), CaseError> {
        finite("wind.scale", self.wind.scale)?;
        if !(0.0..=MAX_WIND_SCALE).contains(&self.wind.scale) {
            return Err(CaseError::new(
                "wind.scale",
                format!("must lie in [0, {MAX_WIND_SCALE}]"),
            ));
        }
        Ok(())
    }

    /// The path bounds, their weights and the alpha box.
    fn validate_constraints(&self) -> Result<(), CaseError> {
        let c = &self.constraints;
        for quantity in PathQuantity::ALL {
            for phase in [Phase::Glide, Phase::Parachute] {
                let Some((max_name, weight_name)) = path_bound_field_names(quantity, phase) else {
                    continue;
                };
                let (max, weight) = c.path_bound(quantity, phase);
                for (name, val) in [(max_name, max), (weight_name, weight)] {
                    let Some(val) = val else { continue };
                    let field = format!("constraints.{name}");
                    positive_at_most(&field, val, MAX_CONSTRAINT_VALUE, "")?;
                    if phase == Phase::Parachute && self.problem == Problem::Glide {
                        return Err(CaseError::new(
                            &field,
                            "only a glide_parachute or glide_parachute_powered case has a parachute phase",
                        ));
                    }
                }
            }
        }
        finite("constraints.alpha_max_deg", c.alpha_max_deg)?;
        if !(c.alpha_max_deg > 0.0 && c.alpha_max_deg <= 90.0) {
            return Err(CaseError::new(
                "constraints.alpha_max_deg",
                "must lie in (0, 90] degrees",
            ));
        }
        Ok(())
    }

    /// The solver settings.
    fn validate_solver(&self) -> Result<(), CaseError> {
        let s = &self.solver;
        if let Some(h) = s.step_s {
            finite("solver.step_s", h)?;
            if !(MIN_STEP_S..=1.0).contains(&h) {
                return Err(CaseError::new(
                    "solver.step_s",
                    format!("must lie in [{MIN_STEP_S}, 1] s"),
                ));
            }
        }
        if let Some(n) = s.max_iterations
            && !(1..=MAX_ITERATIONS).contains(&n)
        {
            return Err(CaseError::new(
                "solver.max_iterations",
                format!("must lie in [1, {MAX_ITERATIONS}]"),
            ));
        }
        for (name, val) in [
            ("solver.tolerance_x_m", s.tolerance_x_m),
            ("solver.tolerance_y_m", s.tolerance_y_m),
            ("solver.tolerance_vx_mps", s.tolerance_vx_mps),
            ("solver.gamma_tolerance", s.gamma_tolerance),
            ("solver.stall_cost_kg", s.stall_cost_kg),
        ] {
            if let Some(val) = val {
                positive_at_most(name, val, MAX_TOLERANCE, "")?;
            }
        }
        if let Some(w) = s.alpha_rate_weight {
            finite("solver.alpha_rate_weight", w)?;
            if !(0.0..=MAX_ALPHA_RATE_WEIGHT).contains(&w) {
                return Err(CaseError::new(
                    "solver.alpha_rate_weight",
                    format!("must lie in [0, {MAX_ALPHA_RATE_WEIGHT}]"),
                ));
            }
        }
        if let Some(g) = s.constraint_gain {
            finite("solver.constraint_gain", g)?;
            if !(g > 0.0 && g <= 1.0) {
                return Err(CaseError::new(
                    "solver.constraint_gain",
                    "must lie in (0, 1]",
                ));
            }
        }
        Ok(())
    }

    /// The warm start's job id.
    fn validate_warm_start(&self) -> Result<(), CaseError> {
        if let Some(w) = &self.warm_start {
            if w.job_id.trim().is_empty() {
                return Err(CaseError::new("warm_start.job_id", "must not be empty"));
            }
            crate::user_text::check_filter(&w.job_id)
                .map_err(|rule| CaseError::new("warm_start.job_id", rule))?;
        }
        Ok(())
    }
}

/// serde also reads a struct from a JSON array of its fields in order
/// (`["name", "glide", ...]`): not what docs/cases.md or the OpenAPI schema
/// describe, so the case and each of its sections must be JSON objects.
fn check_objects(text: &str) -> Result<(), CaseError> {
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| CaseError::new("(case)", e.to_string()))?;
    let Some(root) = v.as_object() else {
        return Err(CaseError::new("(case)", "a case is a JSON object"));
    };
    for key in [
        "landing",
        "entry",
        "vehicle",
        "design",
        "control",
        "wind",
        "constraints",
        "solver",
        "warm_start",
    ] {
        match root.get(key) {
            None | Some(serde_json::Value::Object(_)) => {}
            Some(serde_json::Value::Null) if matches!(key, "control" | "warm_start") => {}
            Some(_) => return Err(CaseError::new(key, "must be a JSON object")),
        }
    }
    Ok(())
}

fn finite(field: &str, v: f64) -> Result<(), CaseError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(CaseError::new(field, "must be a finite number"))
    }
}

/// A control schedule's `[t_s, value]` pairs: finite, `t_s` in
/// `[-MAX_DURATION_S, 0]` and strictly increasing, values in `[lo, hi]`.
fn schedule(name: &str, points: &[[f64; 2]], lo: f64, hi: f64) -> Result<(), CaseError> {
    let mut last_t = f64::NEG_INFINITY;
    let value = name.rsplit('.').next().unwrap_or(name);
    for (i, [t, v]) in points.iter().copied().enumerate() {
        let field = format!("{name}[{i}]");
        if !t.is_finite() || !v.is_finite() {
            return Err(CaseError::new(field, "must be finite numbers"));
        }
        if t > 0.0 {
            return Err(CaseError::new(field, "t_s must be <= 0"));
        }
        if t < -MAX_DURATION_S {
            return Err(CaseError::new(
                field,
                format!("t_s must be >= -{MAX_DURATION_S}"),
            ));
        }
        if !(lo..=hi).contains(&v) {
            return Err(CaseError::new(
                field,
                format!("{value} must lie in [{lo}, {hi}]"),
            ));
        }
        if t <= last_t {
            return Err(CaseError::new(field, "t_s must increase strictly"));
        }
        last_t = t;
    }
    Ok(())
}

/// `v` in `(0, max]`.
fn positive_at_most(field: &str, v: f64, max: f64, unit: &str) -> Result<(), CaseError> {
    finite(field, v)?;
    if v > 0.0 && v <= max {
        Ok(())
    } else {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        Err(CaseError::new(
            field,
            format!("must lie in (0, {max:e}]{unit}"),
        ))
    }
}

/// `v` in `[lo, hi]`.
fn within(field: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), CaseError> {
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(CaseError::new(
            field,
            format!("must lie in [{lo}, {hi}] {unit}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_near_miss_field_name_gets_a_suggestion() {
        let m = "unknown field `q_max`, expected one of `q_max_pa`, `q_max_parachute_pa`, `alpha_max_deg`";
        assert!(
            super::did_you_mean(m).ends_with("; did you mean `q_max_pa`?"),
            "{}",
            super::did_you_mean(m)
        );
        let m = "unknown field `alpha_max_dg`, expected one of `q_max_pa`, `alpha_max_deg`";
        assert!(super::did_you_mean(m).ends_with("did you mean `alpha_max_deg`?"));
        let m = "unknown field `zzz`, expected one of `q_max_pa`, `alpha_max_deg`";
        assert_eq!(super::did_you_mean(m), m);
        assert_eq!(
            super::did_you_mean("invalid type: string"),
            "invalid type: string"
        );
        let e = Case::from_json(
            &include_str!("../../examples/glide_baseline.json").replacen(
                "\"constraints\": {",
                "\"constraints\": {\"q_max\": 400, ",
                1,
            ),
        )
        .unwrap_err();
        assert_eq!(e.field, "constraints.q_max");
        assert!(e.rule.contains("did you mean `q_max_pa`?"), "{e}");
    }

    use super::*;

    const BASE: &str = include_str!("../../examples/glide_baseline.json");

    fn with(edit: impl FnOnce(&mut serde_json::Value)) -> Result<Case, CaseError> {
        let mut v: serde_json::Value = serde_json::from_str(BASE).unwrap();
        edit(&mut v);
        Case::from_json(&v.to_string())
    }

    #[test]
    fn shipped_cases_parse_and_validate() {
        for text in [
            include_str!("../../examples/glide_baseline.json"),
            include_str!("../../examples/glide_qmax400.json"),
            include_str!("../../examples/glide_head_least_100.json"),
            include_str!("../../examples/glide_parachute_baseline.json"),
            include_str!("../../examples/glide_parachute_qmax600.json"),
            include_str!("../../examples/glide_parachute_head_most_100.json"),
        ] {
            Case::from_json(text).unwrap();
        }
    }

    #[test]
    fn defaults_follow_cases_md() {
        let c = Case::from_json(BASE).unwrap();
        assert_eq!(c.wind.scale, 1.0);
        assert_eq!(c.wind.direction, WindDirection::Head);
        assert_eq!(c.constraints.alpha_max_deg, 90.0);
        assert_eq!(c.vehicle.payload_mass_kg, 1000.0);
        assert_eq!(c.design.parachute_diameter_m, 17.0);
        assert_eq!(c.design.switch_time_s, -17.7);
    }

    #[test]
    fn unknown_field_is_named() {
        let e = with(|v| v["wind"]["scael"] = 1.0.into()).unwrap_err();
        assert_eq!(e.field, "wind.scael");
        assert!(e.rule.contains("unknown field"), "{e}");
    }

    #[test]
    fn missing_and_mistyped_fields_are_named() {
        let e = with(|v| {
            v.as_object_mut().unwrap().remove("landing");
        })
        .unwrap_err();
        assert!(e.rule.contains("landing"), "{e}");
        let e = with(|v| v["entry"]["y_m"] = "high".into()).unwrap_err();
        assert_eq!(e.field, "entry.y_m");
        let e = with(|v| v["wind"]["profile"] = "hurricane".into()).unwrap_err();
        assert_eq!(e.field, "wind.profile");
    }

    #[test]
    fn rules_are_enforced() {
        type Edit = fn(&mut serde_json::Value);
        let cases: Vec<(Edit, &str)> = vec![
            (
                |v| v["design"]["cone_half_angle_deg"] = 95.0.into(),
                "design.cone_half_angle_deg",
            ),
            (
                |v| v["design"]["cone_half_angle_deg"] = 0.0.into(),
                "design.cone_half_angle_deg",
            ),
            (|v| v["wind"]["scale"] = (-0.5).into(), "wind.scale"),
            (|v| v["landing"]["y_m"] = 40000.0.into(), "landing.y_m"),
            (|v| v["entry"]["y_m"] = 120000.0.into(), "entry.y_m"),
            (
                |v| v["constraints"]["q_max_pa"] = (-1.0).into(),
                "constraints.q_max_pa",
            ),
            (
                |v| v["constraints"]["alpha_max_deg"] = 120.0.into(),
                "constraints.alpha_max_deg",
            ),
            (
                |v| v["solver"] = serde_json::json!({"step_s": 5.0}),
                "solver.step_s",
            ),
            (
                |v| v["solver"] = serde_json::json!({"alpha_rate_weight": -1e-3}),
                "solver.alpha_rate_weight",
            ),
            (
                |v| v["control"] = serde_json::json!({"alpha_deg": [[1.0, 0.0]]}),
                "control.alpha_deg[0]",
            ),
            (
                |v| v["control"] = serde_json::json!({"alpha_deg": [[-5.0, 0.0], [-10.0, 1.0]]}),
                "control.alpha_deg[1]",
            ),
            (
                |v| v["design"]["fixed"] = serde_json::json!(["switch_time_s"]),
                "design.fixed[0]",
            ),
        ];
        for (edit, field) in cases {
            let e = with(edit).unwrap_err();
            assert_eq!(e.field, field, "{e}");
        }
    }

    #[test]
    fn limits_are_enforced_and_named() {
        type Edit = fn(&mut serde_json::Value);
        let cases: Vec<(Edit, &str)> = vec![
            (
                |v| v["vehicle"] = serde_json::json!({"volume_m3": 1e308}),
                "vehicle.volume_m3",
            ),
            (
                |v| v["vehicle"] = serde_json::json!({"lander_mass_kg": 1e6}),
                "vehicle.lander_mass_kg",
            ),
            (
                |v| v["vehicle"] = serde_json::json!({"payload_mass_kg": 0.0}),
                "vehicle.payload_mass_kg",
            ),
            (
                |v| v["vehicle"] = serde_json::json!({"aeroshell_areal_mass_kg_m2": 1e4}),
                "vehicle.aeroshell_areal_mass_kg_m2",
            ),
            (
                |v| v["vehicle"] = serde_json::json!({"nose_radius_m": 0.0}),
                "vehicle.nose_radius_m",
            ),
            (
                |v| v["vehicle"] = serde_json::json!({"aeroshell_jettison": "at_landing_state"}),
                "vehicle.aeroshell_jettison",
            ),
            (
                |v| v["constraints"]["heat_rate_max_w_m2"] = (-5.0).into(),
                "constraints.heat_rate_max_w_m2",
            ),
            (
                |v| v["constraints"]["load_weight_parachute"] = 1e300.into(),
                "constraints.load_weight_parachute",
            ),
            (
                |v| v["constraints"]["heat_rate_max_parachute_w_m2"] = 1e5.into(),
                "constraints.heat_rate_max_parachute_w_m2",
            ),
            (|v| v["entry"]["vx_mps"] = 2e4.into(), "entry.vx_mps"),
            (|v| v["landing"]["vy_mps"] = (-1e5).into(), "landing.vy_mps"),
            (|v| v["entry"]["x_m"] = 1e300.into(), "entry.x_m"),
            (|v| v["wind"]["scale"] = 11.0.into(), "wind.scale"),
            (
                |v| v["solver"] = serde_json::json!({"max_iterations": 5001}),
                "solver.max_iterations",
            ),
            (
                |v| v["solver"] = serde_json::json!({"max_iterations": 0}),
                "solver.max_iterations",
            ),
            (
                |v| v["solver"] = serde_json::json!({"step_s": 0.001}),
                "solver.step_s",
            ),
            (
                |v| v["constraints"]["q_max_pa"] = 1e300.into(),
                "constraints.q_max_pa",
            ),
            (
                |v| v["control"] = serde_json::json!({"alpha_deg": [[-1e9, 0.0]]}),
                "control.alpha_deg[0]",
            ),
        ];
        for (edit, field) in cases {
            let e = with(edit).unwrap_err();
            assert_eq!(e.field, field, "{e}");
        }
        // The limits themselves are accepted.
        with(|v| v["solver"] = serde_json::json!({"max_iterations": 5000, "step_s": 0.005}))
            .unwrap();
        with(|v| v["vehicle"] = serde_json::json!({"volume_m3": 1e4})).unwrap();
    }

    #[test]
    fn a_case_and_its_sections_are_objects_not_arrays() {
        let e =
            Case::from_json(r#"["x", "glide", {"x_m": 0, "y_m": 0, "vx_mps": 1, "vy_mps": 1}]"#)
                .unwrap_err();
        assert_eq!(e.field, "(case)");
        let e = with(|v| v["landing"] = serde_json::json!([100000, 5000, 160, -140])).unwrap_err();
        assert_eq!(e.field, "landing", "{e}");
        let e = with(|v| v["solver"] = serde_json::json!([])).unwrap_err();
        assert_eq!(e.field, "solver", "{e}");
        with(|v| v["control"] = serde_json::Value::Null).unwrap();
    }

    #[test]
    fn trailing_data_is_refused_whitespace_is_not() {
        let e = Case::from_json(&format!("{BASE} x")).unwrap_err();
        assert_eq!(e.field, "(case)");
        assert!(e.rule.contains("data after the case"), "{e}");
        let e = Case::from_json(&format!("{BASE}{{}}")).unwrap_err();
        assert_eq!(e.field, "(case)");
        Case::from_json(&format!("{BASE} \n\t ")).unwrap();
    }

    #[test]
    fn parachute_rules() {
        let text = include_str!("../../examples/glide_parachute_baseline.json");
        let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
        v["design"]["parachute_diameter_m"] = (-3.0).into();
        let e = Case::from_json(&v.to_string()).unwrap_err();
        assert_eq!(e.field, "design.parachute_diameter_m");
        v["design"]["parachute_diameter_m"] = 17.0.into();
        v["design"]["switch_time_s"] = 3.0.into();
        let e = Case::from_json(&v.to_string()).unwrap_err();
        assert_eq!(e.field, "design.switch_time_s");
    }

    /// The powered phase's fields: only on a powered case, in range, the
    /// ignition between deployment and touchdown; each refusal names its field.
    #[test]
    fn powered_rules() {
        let powered = include_str!("../../examples/glide_parachute_powered.json");
        let coupled = include_str!("../../examples/glide_parachute_baseline.json");
        let refused = |text: &str, edit: &dyn Fn(&mut serde_json::Value)| {
            let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
            edit(&mut v);
            Case::from_json(&v.to_string()).unwrap_err().field
        };
        type Edit<'a> = &'a dyn Fn(&mut serde_json::Value);
        let cases: [(&str, Edit, &str); 9] = [
            (
                powered,
                &|v| v["design"]["ignition_time_s"] = (-40.0).into(),
                "design.ignition_time_s",
            ),
            (
                powered,
                &|v| v["design"]["ignition_time_s"] = 0.0.into(),
                "design.ignition_time_s",
            ),
            (
                powered,
                &|v| v["design"]["max_thrust_n"] = (-1.0).into(),
                "design.max_thrust_n",
            ),
            (
                powered,
                &|v| v["design"]["propellant_mass_kg"] = (-1.0).into(),
                "design.propellant_mass_kg",
            ),
            (
                powered,
                &|v| v["vehicle"] = serde_json::json!({"engine_isp_s": 0.0}),
                "vehicle.engine_isp_s",
            ),
            (
                powered,
                &|v| v["vehicle"] = serde_json::json!({"tank_mass_fraction": -0.1}),
                "vehicle.tank_mass_fraction",
            ),
            (
                powered,
                &|v| v["control"] = serde_json::json!({"throttle": [[0.0, 1.5]]}),
                "control.throttle[0]",
            ),
            (
                coupled,
                &|v| v["design"]["max_thrust_n"] = 1000.0.into(),
                "design.max_thrust_n",
            ),
            (
                coupled,
                &|v| v["control"] = serde_json::json!({"thrust_direction_deg": [[0.0, 90.0]]}),
                "control.thrust_direction_deg",
            ),
        ];
        for (text, edit, field) in cases {
            assert_eq!(refused(text, edit), field);
        }
        let mut v: serde_json::Value = serde_json::from_str(powered).unwrap();
        v["design"]["fixed"] = serde_json::json!(["max_thrust_n", "ignition_time_s"]);
        v["control"] = serde_json::json!({"throttle": [[-10.0, 0.2], [0.0, 1.0]]});
        assert!(Case::from_json(&v.to_string()).is_ok());
    }

    #[test]
    fn malformed_json_names_no_field() {
        let text = r#"{"name": "x", "problem": "glide", "landing": {"x_m": 1"#;
        let e = Case::from_json(text).unwrap_err();
        assert_eq!(e.field, "(case)", "{e:?}");
        assert!(e.rule.contains("not valid JSON (inside landing"), "{e:?}");
        assert!(e.rule.contains("line 1"), "{e:?}");
    }

    #[test]
    fn the_name_and_warm_start_id_are_bounded_text() {
        let max = crate::user_text::MAX_NAME_CHARS;
        with(|v| v["name"] = "n".repeat(max).into()).unwrap();
        for bad in ["n".repeat(max + 1), "a\0b".to_string()] {
            let e = with(|v| v["name"] = bad.into()).unwrap_err();
            assert_eq!(e.field, "name", "{e:?}");
        }
        let e = with(|v| v["warm_start"] = serde_json::json!({"job_id": "a\0b"})).unwrap_err();
        assert_eq!(e.field, "warm_start.job_id", "{e:?}");
    }
}
