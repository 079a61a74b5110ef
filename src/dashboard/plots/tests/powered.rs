//! The powered phase's figures (throttle, thrust direction, mass) and its
//! shade on the others, with a three-phase result built here; results
//! without a powered phase, or stored before the mass existed.

use super::*;

/// Node times (s) of each phase of [`powered_result`], ascending.
const GLIDE_S: [f64; 5] = [-180.0, -150.0, -120.0, -90.0, -60.0];
const CHUTE_S: [f64; 5] = [-40.0, -34.0, -28.0, -22.0, -16.0];
const POWERED_S: [f64; 5] = [-12.0, -9.0, -6.0, -3.0, 0.0];
const THROTTLE: [f64; 5] = [0.3, 0.5, 1.0, 1.0, 0.8];
const DIRECTION_DEG: [f64; 5] = [70.0, 75.0, 80.0, 85.0, 90.0];

/// One node of the three-phase flight: `k` its index within `phase`.
fn push_node(tr: &mut TrajectoryOut, t: f64, phase: &str, k: usize) {
    let powered = phase == "powered";
    tr.t_s.push(t);
    tr.x_m.push(100_000.0 + 400.0 * t);
    tr.y_m.push(-150.0 * t);
    tr.vx_mps.push(20.0 - 3.0 * t);
    tr.vy_mps.push(-2.0 + 0.5 * t);
    tr.theta_deg.push(-20.0 + 0.1 * t);
    tr.alpha_deg.push(if phase == "glide" { 10.0 } else { 0.0 });
    tr.gamma_deg.push(-40.0);
    tr.q_pa.push(300.0 - t);
    tr.mach.push(0.1 - 0.02 * t);
    tr.wind_mps.push(-0.05 * t);
    tr.heat_rate_w_m2.push(-20.0 * t);
    tr.load_g.push(1.0 - 0.01 * t);
    tr.mass_kg.push(match phase {
        "glide" => 3000.0,
        "parachute" => 1300.0,
        // The mass state, falling as the propellant burns.
        _ => 1100.0 - 12.0 * (t + 12.0),
    });
    tr.throttle.push(if powered { THROTTLE[k] } else { 0.0 });
    tr.thrust_direction_deg
        .push(if powered { DIRECTION_DEG[k] } else { f64::NAN });
    tr.phase.push(phase.into());
}

/// A `glide_parachute_powered` result: five nodes per phase, landing first.
fn powered_result() -> SolveResult {
    let mut r = synthetic(true, 1.0);
    let mut nodes: Vec<(f64, &str, usize)> = Vec::new();
    for (times, phase) in [
        (GLIDE_S, "glide"),
        (CHUTE_S, "parachute"),
        (POWERED_S, "powered"),
    ] {
        nodes.extend(times.iter().enumerate().map(|(k, &t)| (t, phase, k)));
    }
    let mut tr = TrajectoryOut::default();
    for &(t, phase, k) in nodes.iter().rev() {
        push_node(&mut tr, t, phase, k);
    }
    r.trajectory = tr;
    r.design.switch_time_s = Some(-40.0);
    r.design.ignition_time_s = Some(-12.0);
    r.design.max_thrust_n = Some(15_000.0);
    r.design.propellant_mass_kg = Some(150.0);
    r.mass_kg.engines = Some(60.0);
    r.mass_kg.tanks = Some(15.0);
    r.mass_kg.propellant = Some(150.0);
    r.constraint_violation.propellant_kg = Some(1e-4);
    r
}

/// The point counts of the polylines stroked in palette colour `i` with
/// more than `min` points (data lines, not legend samples or dashes).
fn lines_of(svg: &str, i: usize, min: usize) -> Vec<usize> {
    let stroke = format!("stroke=\"{}\"", PALETTE[i]);
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| {
            let tag = &p[..p.find("/>").unwrap_or(p.len())];
            let pts = tag.split("points=\"").nth(1)?;
            let n = pts[..pts.find('"')?].split_whitespace().count();
            (tag.contains(&stroke) && n > min).then_some(n)
        })
        .collect()
}

/// The `(x, y)` pixel points of the first polyline in colour `i` with more than `min` points.
fn line_pixels(svg: &str, i: usize, min: usize) -> Vec<(f64, f64)> {
    let stroke = format!("stroke=\"{}\"", PALETTE[i]);
    svg.split("<polyline")
        .skip(1)
        .map(|p| &p[..p.find("/>").unwrap_or(p.len())])
        .filter(|tag| tag.contains(&stroke))
        .filter_map(|tag| {
            let pts = tag.split("points=\"").nth(1)?;
            let pts: Vec<(f64, f64)> = pts[..pts.find('"')?]
                .split_whitespace()
                .filter_map(|xy| {
                    let (x, y) = xy.split_once(',')?;
                    Some((x.parse().ok()?, y.parse().ok()?))
                })
                .collect();
            (pts.len() > min).then_some(pts)
        })
        .next()
        .unwrap_or_default()
}

/// The numbers among the `<text>` elements (tick labels).
fn tick_values(svg: &str) -> Vec<f64> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            body[..body.find("</text>")?].trim().parse().ok()
        })
        .collect()
}

/// The powered phase's shade: a filled rectangle in its colour.
const SHADE: &str = "fill=\"#2CA02C\"";

#[test]
fn powered_figures_have_slugs_and_titles() {
    for (fig, slug, title) in [
        (Figure::Mass, "mass", "Mass vs time"),
        (
            Figure::Throttle,
            "throttle",
            "Throttle vs time (powered phase)",
        ),
        (
            Figure::ThrustDirection,
            "thrust_direction",
            "Thrust direction vs time (powered phase)",
        ),
    ] {
        assert_eq!(fig.slug(), slug);
        assert_eq!(Figure::from_slug(slug), Some(fig));
        assert_eq!(fig.title(), title);
        assert!(Figure::ALL.contains(&fig));
        assert_eq!(figure_size(fig), (WIDTH, HEIGHT));
    }
    assert!(Figure::Throttle.powered_only() && Figure::ThrustDirection.powered_only());
    assert!(!Figure::Mass.powered_only() && !Figure::Altitude.powered_only());
}

#[test]
fn throttle_and_thrust_direction_are_drawn_over_the_powered_phase() {
    let r = powered_result();
    assert_eq!(deployment_time(&r), Some(-40.0));
    for (fig, desc) in [
        (Figure::Throttle, "throttle u (0 to 1 of full thrust)"),
        (
            Figure::ThrustDirection,
            "thrust direction φ (deg from horizontal, + up)",
        ),
    ] {
        let svg = figure_svg(fig, &[trace(&r, "powered", 0)]).unwrap();
        check_svg(&svg);
        assert!(svg.contains(desc) && svg.contains("time t (s)"), "{fig:?}");
        // One line through the powered nodes only.
        assert_eq!(lines_of(&svg, 0, 2), vec![POWERED_S.len()], "{fig:?}");
        // The x axis spans the powered phase (from -12 s), not the flight.
        let ticks = tick_values(&svg);
        assert!(ticks.iter().all(|&v| v >= -13.0), "{fig:?}: {ticks:?}");
        // The deployment is before it; the whole panel is the powered phase.
        assert!(!svg.contains("parachute deployment"), "{fig:?}");
        assert!(
            !svg.contains("powered phase") && !svg.contains(SHADE),
            "{fig:?}"
        );
    }
    // The throttle's axis holds 0 and 1 (full thrust).
    let svg = figure_svg(Figure::Throttle, &[trace(&r, "powered", 0)]).unwrap();
    let ticks = tick_values(&svg);
    assert!(ticks.contains(&0.0) && ticks.contains(&1.0), "{ticks:?}");
}

#[test]
fn mass_is_drawn_over_every_phase_with_a_step_at_each_change() {
    let r = powered_result();
    let svg = figure_svg(Figure::Mass, &[trace(&r, "powered", 0)]).unwrap();
    check_svg(&svg);
    for l in [
        "mass m (kg)",
        "time t (s)",
        "parachute deployment",
        "powered phase",
    ] {
        assert!(svg.contains(l), "{l:?} missing");
    }
    // Every node and a corner at each of the two phase changes.
    let n = r.trajectory.t_s.len();
    assert_eq!(lines_of(&svg, 0, 5), vec![n + 2]);
    let px = line_pixels(&svg, 0, 5);
    let vertical = px.windows(2).filter(|w| w[0].0 == w[1].0).count();
    assert_eq!(vertical, 2, "steps at deployment and ignition: {px:?}");
    assert!(svg.contains(SHADE), "powered phase not shaded");
    // A coupled result: its two phase masses, one step, no powered phase.
    let c = synthetic(true, 1.0);
    let svg = figure_svg(Figure::Mass, &[trace(&c, "coupled", 0)]).unwrap();
    check_svg(&svg);
    assert_eq!(lines_of(&svg, 0, 5), vec![c.trajectory.t_s.len() + 1]);
    assert!(!svg.contains("powered phase") && !svg.contains(SHADE));
    // Overlaid: one line per job in its colour.
    let svg = figure_svg(
        Figure::Mass,
        &[trace(&c, "coupled", 0), trace(&r, "powered", 3)],
    )
    .unwrap();
    check_svg(&svg);
    assert_eq!(lines_of(&svg, 0, 5).len(), 1);
    assert_eq!(lines_of(&svg, 3, 5).len(), 1);
}

#[test]
fn results_without_a_powered_phase_say_so() {
    let glide = synthetic(false, 1.0);
    let coupled = synthetic(true, 1.0);
    let stored = old(synthetic(true, 1.0));
    let powered = powered_result();
    for fig in [Figure::Throttle, Figure::ThrustDirection] {
        for r in [&glide, &coupled, &stored] {
            let svg = figure_svg(fig, &[trace(r, "x", 0)]).unwrap();
            assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
            assert!(
                svg.contains("no powered phase in this result"),
                "{fig:?}: {svg}"
            );
        }
        let svg = figure_svg(fig, &[trace(&glide, "a", 0), trace(&coupled, "b", 1)]).unwrap();
        assert!(svg.contains("no powered phase in these results"), "{fig:?}");
        // Beside a powered result: it is drawn, the other's legend says why not.
        let svg = figure_svg(
            fig,
            &[trace(&coupled, "chute", 0), trace(&powered, "engines", 1)],
        )
        .unwrap();
        check_svg(&svg);
        assert_eq!(lines_of(&svg, 1, 2), vec![POWERED_S.len()], "{fig:?}");
        assert!(
            lines_of(&svg, 0, 2).is_empty(),
            "{fig:?}: the chute job's line"
        );
        assert!(svg.contains("chute (no powered phase)"), "{fig:?}");
        assert!(!svg.contains("engines (no"), "{fig:?}");
    }
    // The mass of a result without a powered phase is drawn (its phase masses).
    let svg = figure_svg(Figure::Mass, &[trace(&glide, "g", 0)]).unwrap();
    check_svg(&svg);
    assert_eq!(data_lines(&svg, 0), 1);
}

#[test]
fn old_results_without_the_mass_say_so() {
    let stored = old(synthetic(true, 1.0));
    assert!(stored.trajectory.mass_kg.is_empty());
    let svg = figure_svg(Figure::Mass, &[trace(&stored, "old", 0)]).unwrap();
    assert!(svg.contains("mass not in this result"), "{svg}");
    let svg = figure_svg(
        Figure::Mass,
        &[trace(&stored, "a", 0), trace(&stored, "b", 1)],
    )
    .unwrap();
    assert!(svg.contains("mass not in these results"));
    let new = powered_result();
    let svg = figure_svg(
        Figure::Mass,
        &[trace(&stored, "old job", 0), trace(&new, "new job", 1)],
    )
    .unwrap();
    check_svg(&svg);
    assert!(svg.contains("old job (no mass stored)"));
    assert_eq!(lines_of(&svg, 1, 5).len(), 1, "the new job's line");
    assert!(lines_of(&svg, 0, 5).is_empty(), "the old job has no line");
}

#[test]
fn the_powered_phase_is_shaded_on_the_flight_figures() {
    let r = powered_result();
    let c = synthetic(true, 1.0);
    for fig in Figure::ALL.into_iter().filter(|f| !f.powered_only()) {
        let svg = figure_svg(fig, &[trace(&r, "powered", 0)]).unwrap();
        check_svg(&svg);
        assert!(svg.contains("powered phase"), "{fig:?}: no legend entry");
        let panels = if fig == Figure::Velocity { 2 } else { 1 };
        assert_eq!(svg.matches(SHADE).count(), panels + 1, "{fig:?}: shade");
        assert!(svg.contains("parachute deployment"), "{fig:?}");
        // Overlaid with a coupled job: the powered job's phase only.
        let svg = figure_svg(fig, &[trace(&c, "chute", 1), trace(&r, "powered", 0)]).unwrap();
        assert_eq!(svg.matches(SHADE).count(), panels + 1, "{fig:?}: overlay");
        let svg = figure_svg(fig, &[trace(&c, "chute", 1)]).unwrap();
        assert!(
            !svg.contains("powered phase") && !svg.contains(SHADE),
            "{fig:?}"
        );
    }
    // The altitude rings the deployment only (a ring in the legend, one on the line).
    let svg = figure_svg(Figure::Altitude, &[trace(&r, "powered", 0)]).unwrap();
    assert_eq!(svg.matches("<circle").count(), 2);
}

#[test]
fn dump_figures_powered() {
    //! `EDLOPT_PLOT_DUMP=dir cargo test --lib dump_figures` writes these too.
    let Ok(dir) = std::env::var("EDLOPT_PLOT_DUMP") else {
        return;
    };
    let r = powered_result();
    let c = synthetic(true, 1.0);
    for f in Figure::ALL {
        let svg = figure_svg(f, &[trace(&r, "powered", 0), trace(&c, "coupled", 1)]).unwrap();
        std::fs::write(format!("{dir}/powered-{}.svg", f.slug()), svg).unwrap();
    }
}
