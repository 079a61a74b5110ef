//! Unit tests of the server-drawn figures (`EDLOPT_PLOT_DUMP=dir cargo test --lib
//! dump_figures` writes every figure to `dir` for a look).

use super::*;
use crate::result::*;

mod bounds;
mod entry;
mod history;
mod powered;

/// A synthetic two-phase result: parachute for t in [ts, 0], glide before.
pub(crate) fn synthetic(parachute: bool, scale: f64) -> SolveResult {
    let n = 200;
    let t_end = -180.0;
    let ts = -20.0;
    let mut tr = TrajectoryOut::default();
    for i in 0..n {
        let t = t_end * i as f64 / (n - 1) as f64;
        tr.t_s.push(t);
        tr.x_m.push(100_000.0 + 430.0 * t * scale);
        tr.y_m.push(5_000.0 - 160.0 * t);
        tr.vx_mps.push(160.0 - 3.4 * t);
        tr.vy_mps.push(-140.0 - 0.2 * t);
        tr.theta_deg.push(-20.0 + 0.1 * t);
        tr.alpha_deg.push(10.0 + 0.05 * t * scale);
        tr.gamma_deg.push(-40.0);
        tr.q_pa.push(300.0 + 200.0 * (t / 40.0).sin().abs() * scale);
        tr.mach.push(0.7 - 0.02 * t);
        tr.wind_mps.push(-(5.0 - 0.05 * t) * scale);
        // Heating peaks early in the glide, the load at deployment.
        tr.heat_rate_w_m2
            .push(7000.0 * scale * (-((t + 150.0) / 30.0).powi(2)).exp());
        tr.load_g.push(if parachute && t > ts {
            1.0 + 7.0 * (-(t - ts) / 3.0).exp() * scale
        } else {
            0.3 + 1.0 * scale * (-((t + 100.0) / 40.0).powi(2)).exp()
        });
        let on_chute = parachute && t > ts;
        // Each phase's mass; no powered phase: no throttle, no thrust direction.
        tr.mass_kg.push(if on_chute { 1000.0 } else { 3000.0 });
        tr.throttle.push(0.0);
        tr.thrust_direction_deg.push(f64::NAN);
        tr.phase
            .push(if on_chute { "parachute" } else { "glide" }.into());
    }
    SolveResult {
        q_bound: None,
        heat_rate_bound: None,
        load_bound: None,
        control_grid: None,
        max_heat_rate_w_m2: 2.0e5,
        heat_load_j_m2: 1.0e7,
        max_load_g: 2.5,
        status: SolveStatus::Converged,
        stop_reason: "test".into(),
        iterations: 10,
        presolve_iterations: 0,
        design: DesignOut {
            cone_half_angle_deg: 19.5,
            parachute_diameter_m: parachute.then_some(17.0),
            switch_time_s: parachute.then_some(ts),
            ..Default::default()
        },
        mass_kg: MassBreakdown {
            total: 3000.0,
            aeroshell: 2000.0,
            parachute: None,
            lander_or_payload: 1000.0,
            ..Default::default()
        },
        cost: 3000.0,
        penalty: 0.0,
        gamma: 1e-9,
        constraint_violation: ConstraintViolation {
            x_m: 0.0,
            y_m: 0.0,
            vx_mps: 0.0,
            ..Default::default()
        },
        max_q_pa: 500.0,
        flight_time_s: 180.0,
        solver: SolverEcho {
            step_s: 0.9,
            direction: "lbfgs".into(),
            max_iterations: 100,
            alpha_rate_weight: 0.0,
            alpha_box: crate::case::AlphaBox::Substitution,
        },
        active_bounds: ActiveBounds::default(),
        trajectory: tr,
    }
}

fn events(n: u32) -> Vec<ProgressEvent> {
    (0..n)
        .map(|i| ProgressEvent {
            iteration: i,
            stage: SolveStage::Main,
            stage_iteration: i,
            stage_step_s: Some(0.1),
            cost: 3500.0 - 4.0 * i as f64,
            mass_kg: 3400.0 - 4.0 * i as f64,
            penalty: 100.0,
            psi_norm: 100.0 * 0.8f64.powi(i as i32),
            gamma: if i == 3 {
                0.0
            } else {
                0.5 * 0.9f64.powi(i as i32)
            },
            step_scale: 1.0,
            design: DesignOut {
                cone_half_angle_deg: 23.0,
                parachute_diameter_m: None,
                switch_time_s: None,
                ..Default::default()
            },
            max_q_pa: 500.0,
            phase: crate::result::SolvePhase::Cost,
            entry: None,
        })
        .collect()
}

/// Structural checks every figure must pass: well-formed SVG root, a
/// polyline with data, text labels.
fn check_svg(svg: &str) {
    assert!(svg.starts_with("<svg"), "not an SVG document");
    assert!(svg.trim_end().ends_with("</svg>"), "unterminated SVG");
    assert!(svg.contains("viewBox=\"0 0 "), "no viewBox");
    let polylines: Vec<&str> = svg
        .split("<polyline")
        .skip(1)
        .filter(|p| {
            let pts = p.split("points=\"").nth(1).unwrap_or("");
            let pts = &pts[..pts.find('"').unwrap_or(0)];
            pts.split_whitespace().count() >= 2
        })
        .collect();
    assert!(!polylines.is_empty(), "no polyline with data");
    assert!(svg.contains("<text"), "no text");
    // Balanced tags of the kinds plotters emits.
    for tag in ["svg", "text"] {
        let open = svg.matches(&format!("<{tag}")).count();
        let close = svg.matches(&format!("</{tag}>")).count();
        assert_eq!(open, close, "unbalanced <{tag}>");
    }
}

/// Polylines stroked with palette colour `i` that carry many points (data lines).
fn data_lines(svg: &str, i: usize) -> usize {
    let stroke = format!("stroke=\"{}\"", PALETTE[i]);
    svg.split("<polyline")
        .skip(1)
        .filter(|p| {
            let tag = &p[..p.find("/>").unwrap_or(p.len())];
            tag.contains(&stroke)
                && tag
                    .split("points=\"")
                    .nth(1)
                    .map(|s| s[..s.find('"').unwrap_or(0)].split_whitespace().count() > 20)
                    .unwrap_or(false)
        })
        .count()
}

fn trace<'a>(r: &'a SolveResult, label: &str, color: usize) -> Trace<'a> {
    Trace {
        label: label.into(),
        color,
        result: r,
        q_max_pa: Some(450.0),
        q_max_parachute_pa: None,
        heat_rate_max_w_m2: None,
        heat_rate_max_parachute_w_m2: None,
        load_max_g: None,
        load_max_parachute_g: None,
    }
}

/// `trace` with heat-rate and load bounds on both phases.
fn bounded<'a>(r: &'a SolveResult, label: &str, color: usize) -> Trace<'a> {
    Trace {
        heat_rate_max_w_m2: Some(6500.0),
        heat_rate_max_parachute_w_m2: Some(200.0),
        load_max_g: Some(2.5),
        load_max_parachute_g: Some(9.0),
        ..trace(r, label, color)
    }
}

/// `r` as stored before the heat rate, load and mass existed: empty series, NaN peaks.
fn old(mut r: SolveResult) -> SolveResult {
    r.trajectory.heat_rate_w_m2.clear();
    r.trajectory.load_g.clear();
    r.trajectory.mass_kg.clear();
    r.trajectory.throttle.clear();
    r.trajectory.thrust_direction_deg.clear();
    r.max_heat_rate_w_m2 = f64::NAN;
    r.heat_load_j_m2 = f64::NAN;
    r.max_load_g = f64::NAN;
    r
}

#[test]
fn slugs_round_trip() {
    for f in Figure::ALL {
        assert_eq!(Figure::from_slug(f.slug()), Some(f));
    }
    assert_eq!(Figure::from_slug("nope"), None);
}

#[test]
fn every_figure_renders_with_labels_and_units() {
    let r = synthetic(true, 1.0);
    let traces = [trace(&r, "baseline", 0)];
    let expect = [
        (Figure::Altitude, vec!["range x (km)", "altitude y (km)"]),
        (
            Figure::Velocity,
            vec![
                "horizontal velocity vx (m/s)",
                "vertical velocity vy (m/s)",
                "time t (s)",
            ],
        ),
        (Figure::Alpha, vec!["angle of attack α (deg)", "time t (s)"]),
        (
            Figure::DynamicPressure,
            vec!["dynamic pressure Q (Pa)", "Q bound, glide (450 Pa)"],
        ),
        (Figure::Mach, vec!["Mach number"]),
        (Figure::Pitch, vec!["pitch angle θ (deg)"]),
        (Figure::FlightPath, vec!["flight-path angle γ (deg)"]),
        (
            Figure::HeatRate,
            vec!["stagnation heat rate (W/m²)", "time t (s)"],
        ),
        (Figure::Load, vec!["load (Earth g)", "time t (s)"]),
        (Figure::Mass, vec!["mass m (kg)", "time t (s)"]),
    ];
    for (fig, labels) in expect {
        let svg = figure_svg(fig, &traces).unwrap();
        check_svg(&svg);
        for l in labels {
            assert!(svg.contains(l), "{fig:?}: label {l:?} missing");
        }
        assert!(
            svg.contains("parachute deployment"),
            "{fig:?}: deployment not marked"
        );
        let lines = data_lines(&svg, 0);
        let want = if fig == Figure::Velocity { 2 } else { 1 };
        assert_eq!(lines, want, "{fig:?}: {lines} data lines");
    }
}

#[test]
fn overlay_draws_one_series_per_job_in_its_colour() {
    let a = synthetic(false, 1.0);
    let b = synthetic(false, 1.3);
    let c = synthetic(true, 0.8);
    let traces = [
        trace(&a, "no wind", 0),
        trace(&b, "100 % wind", 3),
        trace(&c, "chute", 5),
    ];
    // The powered phase's figures: none of these flies one (tests/powered.rs).
    for fig in Figure::ALL.into_iter().filter(|f| !f.powered_only()) {
        let svg = figure_svg(fig, &traces).unwrap();
        check_svg(&svg);
        let per_panel = if fig == Figure::Velocity { 2 } else { 1 };
        for i in [0, 3, 5] {
            assert_eq!(data_lines(&svg, i), per_panel, "{fig:?} colour {i}");
        }
        for l in ["no wind", "100 % wind", "chute"] {
            assert!(svg.contains(l), "{fig:?}: legend {l:?} missing");
        }
    }
}

#[test]
fn glide_only_result_has_no_deployment_mark() {
    let r = synthetic(false, 1.0);
    let svg = figure_svg(Figure::Alpha, &[trace(&r, "g", 0)]).unwrap();
    check_svg(&svg);
    assert!(!svg.contains("parachute deployment"));
    assert_eq!(deployment_time(&r), None);
    let c = synthetic(true, 1.0);
    assert_eq!(deployment_time(&c), Some(-20.0));
    assert_eq!(deployment_indices(&c.trajectory).len(), 1);
}

#[test]
fn convergence_figure_uses_log_scale_and_labels() {
    let svg = convergence_svg(&events(60)).unwrap();
    check_svg(&svg);
    for l in [
        "cost J (kg)",
        "iteration",
        "|ψ| constraint error",
        "Γ projected gradient",
        "1e",
    ] {
        assert!(svg.contains(l), "label {l:?} missing");
    }
    assert_eq!(data_lines(&svg, 0), 1, "cost line");
    assert_eq!(data_lines(&svg, 1), 1, "psi line");
    assert_eq!(data_lines(&svg, 2), 1, "gamma line");
}

#[test]
fn convergence_cost_goes_log_when_it_spans_decades() {
    let mut ev = events(40);
    ev[0].cost = 90_000.0;
    ev[0].mass_kg = 3_500.0;
    let svg = convergence_svg(&ev).unwrap();
    check_svg(&svg);
    assert!(svg.contains("cost J (kg)   [log]"));
    let svg = convergence_svg(&events(40)).unwrap();
    assert!(!svg.contains("cost J (kg)   [log]"));
}

#[test]
fn empty_and_degenerate_inputs_still_give_svg() {
    let svg = convergence_svg(&[]).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("waiting"));
    let svg = convergence_svg(&events(1)).unwrap();
    assert!(svg.starts_with("<svg"));
    let mut r = synthetic(false, 1.0);
    r.trajectory = TrajectoryOut::default();
    let svg = figure_svg(Figure::Mach, &[trace(&r, "e", 0)]).unwrap();
    assert!(svg.contains("no trajectory"));
    let mut r = synthetic(false, 1.0);
    r.trajectory.q_pa.iter_mut().for_each(|q| *q = f64::NAN);
    let svg = figure_svg(Figure::DynamicPressure, &[trace(&r, "nan", 0)]).unwrap();
    assert!(svg.starts_with("<svg"));
}

#[test]
fn labels_are_escaped() {
    let r = synthetic(false, 1.0);
    let a = trace(&r, "<script>alert(1)</script>", 0);
    let b = trace(&r, "b", 1);
    let svg = figure_svg(Figure::Mach, &[a, b]).unwrap();
    assert!(!svg.contains("<script>"));
    assert!(svg.contains("&lt;script&gt;"));
}
/// Polylines stroked with palette colour `i` that are short dashes (2 to 5
/// points: a dash that spans a vertex of the line has 3): a dotted or dashed series.
fn dashes(svg: &str, i: usize) -> usize {
    let stroke = format!("stroke=\"{}\"", PALETTE[i]);
    svg.split("<polyline")
        .skip(1)
        .filter(|p| {
            let tag = &p[..p.find("/>").unwrap_or(p.len())];
            tag.contains(&stroke)
                && tag
                    .split("points=\"")
                    .nth(1)
                    .map(|s| {
                        let n = s[..s.find('"').unwrap_or(0)].split_whitespace().count();
                        (2..=5).contains(&n)
                    })
                    .unwrap_or(false)
        })
        .count()
}

#[test]
fn wind_of_one_job_has_the_altitude_on_a_right_axis() {
    let r = synthetic(true, 1.0);
    let svg = figure_svg(Figure::Wind, &[trace(&r, "head wind", 0)]).unwrap();
    check_svg(&svg);
    for l in [
        "wind w (m/s, + along x)",
        "altitude y (km)",
        "altitude y (km), right axis",
        "time t (s)",
        "head wind",
        "parachute deployment",
    ] {
        assert!(svg.contains(l), "label {l:?} missing");
    }
    assert_eq!(data_lines(&svg, 0), 1, "one wind line");
    // The altitude, dotted: many 2-point dashes in the job's colour (the
    // deployment mark adds a few more, also in its colour).
    assert!(dashes(&svg, 0) > 50, "{} dashes", dashes(&svg, 0));
    assert_eq!(figure_size(Figure::Wind), (WIDTH, HEIGHT));
}

#[test]
fn wind_overlay_draws_one_line_per_job_and_no_altitude() {
    let a = synthetic(false, 1.0);
    let b = synthetic(false, 2.0);
    let svg = figure_svg(Figure::Wind, &[trace(&a, "half", 0), trace(&b, "full", 4)]).unwrap();
    check_svg(&svg);
    assert!(svg.contains("wind w (m/s, + along x)"));
    assert!(
        !svg.contains("altitude y (km)"),
        "no right axis for two jobs"
    );
    assert_eq!(data_lines(&svg, 0), 1);
    assert_eq!(data_lines(&svg, 4), 1);
}

#[test]
fn airspeed_and_ground_speed_are_magnitudes_relative_to_air_and_ground() {
    let t = TrajectoryOut {
        t_s: vec![0.0, -1.0],
        vx_mps: vec![10.0, 3.0],
        vy_mps: vec![0.0, -4.0],
        wind_mps: vec![4.0, 0.0],
        ..TrajectoryOut::default()
    };
    assert_eq!(airspeed_mps(&t), vec![6.0, 5.0]);
    assert_eq!(ground_speed_mps(&t), vec![10.0, 5.0]);
}

#[test]
fn airspeed_figure_draws_both_speeds_of_every_job() {
    let a = synthetic(true, 1.0);
    let b = synthetic(false, 1.5);
    let one = figure_svg(Figure::Airspeed, &[trace(&a, "chute", 0)]).unwrap();
    check_svg(&one);
    for l in [
        "airspeed |v − w|, ground speed |v| (m/s)",
        "airspeed |v − w|",
        "ground speed |v|",
        "time t (s)",
        "parachute deployment",
    ] {
        assert!(one.contains(l), "label {l:?} missing");
    }
    assert_eq!(data_lines(&one, 0), 1, "airspeed line");
    assert!(dashes(&one, 0) > 50, "ground speed not dotted");
    let two = figure_svg(
        Figure::Airspeed,
        &[trace(&a, "chute", 0), trace(&b, "glide", 2)],
    )
    .unwrap();
    check_svg(&two);
    assert_eq!(data_lines(&two, 0), 1);
    assert_eq!(data_lines(&two, 2), 1);
    assert!(dashes(&two, 2) > 50);
}

mod dump {
    //! `EDLOPT_PLOT_DUMP=dir cargo test --lib dump_figures` writes every figure for a look.
    use super::*;

    #[test]
    fn dump_figures() {
        let Ok(dir) = std::env::var("EDLOPT_PLOT_DUMP") else {
            return;
        };
        let a = synthetic(true, 1.0);
        let b = synthetic(true, 1.3);
        let traces = [
            Trace {
                label: "no wind".into(),
                color: 0,
                result: &a,
                q_max_pa: Some(450.0),
                q_max_parachute_pa: None,
                heat_rate_max_w_m2: Some(6500.0),
                heat_rate_max_parachute_w_m2: None,
                load_max_g: None,
                load_max_parachute_g: Some(9.0),
            },
            Trace {
                label: "100 % head wind".into(),
                color: 1,
                result: &b,
                q_max_pa: Some(450.0),
                q_max_parachute_pa: None,
                heat_rate_max_w_m2: Some(6500.0),
                heat_rate_max_parachute_w_m2: None,
                load_max_g: None,
                load_max_parachute_g: Some(9.0),
            },
        ];
        for f in Figure::ALL {
            std::fs::write(
                format!("{dir}/{}.svg", f.slug()),
                figure_svg(f, &traces).unwrap(),
            )
            .unwrap();
        }
        let ev: Vec<ProgressEvent> = (0..80)
            .map(|i| ProgressEvent {
                iteration: i,
                stage: SolveStage::Main,
                stage_iteration: i,
                stage_step_s: Some(0.1),
                cost: 3500.0 - 300.0 * (1.0 - (-(i as f64) / 15.0).exp()),
                mass_kg: 3400.0 - 250.0 * (1.0 - (-(i as f64) / 15.0).exp()),
                penalty: 0.0,
                psi_norm: 100.0 * 0.8f64.powi(i as i32),
                gamma: 0.5 * 0.85f64.powi(i as i32),
                step_scale: 1.0,
                design: a.design,
                max_q_pa: 500.0,
                phase: crate::result::SolvePhase::Cost,
                entry: None,
            })
            .collect();
        std::fs::write(
            format!("{dir}/convergence.svg"),
            convergence_svg(&ev).unwrap(),
        )
        .unwrap();
        let runs = [Run {
            label: "no wind".into(),
            color: 0,
            events: &ev,
        }];
        for h in History::ALL {
            std::fs::write(
                format!("{dir}/{}.svg", h.slug()),
                history_svg(h, &runs).unwrap(),
            )
            .unwrap();
        }
    }
}
