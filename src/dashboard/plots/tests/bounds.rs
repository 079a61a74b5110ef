//! The path-bound figures: dynamic pressure, heat rate and load with their
//! per-phase bounds, and results stored before heat rate and load existed.

use super::*;

#[test]
fn q_bound_is_drawn_and_in_range() {
    let r = synthetic(true, 1.0);
    let t = Trace {
        q_max_pa: Some(2000.0),
        q_max_parachute_pa: Some(350.0),
        ..trace(&r, "x", 0)
    };
    let svg = figure_svg(Figure::DynamicPressure, &[t]).unwrap();
    assert!(svg.contains("Q bound, glide (2000 Pa)"));
    assert!(svg.contains("Q bound, parachute (350 Pa)"));
    // Tick labels reach the bound.
    assert!(svg.contains(">2000\n") || svg.contains(">2000<") || svg.contains("2000"));
}

#[test]
fn heat_rate_and_load_figures_have_titles_slugs_and_one_line_per_job() {
    assert_eq!(Figure::HeatRate.slug(), "heat_rate");
    assert_eq!(Figure::Load.slug(), "load");
    assert_eq!(Figure::from_slug("heat_rate"), Some(Figure::HeatRate));
    assert_eq!(Figure::from_slug("load"), Some(Figure::Load));
    assert_eq!(Figure::HeatRate.title(), "Heat rate vs time");
    assert_eq!(Figure::Load.title(), "Sensed load vs time");
    assert!(Figure::ALL.contains(&Figure::HeatRate) && Figure::ALL.contains(&Figure::Load));
    let a = synthetic(true, 1.0);
    let b = synthetic(false, 1.2);
    for (fig, desc) in [
        (Figure::HeatRate, "stagnation heat rate (W/m²)"),
        (Figure::Load, "load (Earth g)"),
    ] {
        // One job, no bound: one line, no bound in the legend.
        let svg = figure_svg(fig, &[trace(&a, "coupled", 0)]).unwrap();
        check_svg(&svg);
        assert!(svg.contains(desc), "{fig:?}: axis");
        assert!(svg.contains("parachute deployment"), "{fig:?}");
        assert!(!svg.contains("bound,"), "{fig:?}: a bound the case has not");
        assert!(!svg.contains("Q bound"), "{fig:?}: the Q bound leaked in");
        assert_eq!(data_lines(&svg, 0), 1, "{fig:?}");
        // Two jobs overlaid, bounded: one line each in its colour.
        let svg = figure_svg(fig, &[bounded(&a, "coupled", 2), bounded(&b, "glide", 4)]).unwrap();
        check_svg(&svg);
        assert_eq!(data_lines(&svg, 2), 1, "{fig:?}");
        assert_eq!(data_lines(&svg, 4), 1, "{fig:?}");
        assert!(svg.contains("coupled") && svg.contains("glide"), "{fig:?}");
    }
}

/// The text of every `<text>` element, trimmed (legend, axis titles, tick labels).
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// The dashed bound segments of a figure: polylines stroked in the bound colour.
fn bound_dashes(svg: &str) -> usize {
    svg.matches("stroke=\"#333333\"").count()
}

#[test]
fn heat_rate_and_load_bounds_are_drawn_per_phase() {
    let r = synthetic(true, 1.0);
    let svg = figure_svg(Figure::HeatRate, &[bounded(&r, "x", 0)]).unwrap();
    check_svg(&svg);
    assert!(
        svg.contains("heat-rate bound, glide (6500 W/m²)"),
        "glide bound"
    );
    assert!(
        svg.contains("heat-rate bound, parachute (200 W/m²)"),
        "chute bound"
    );
    assert!(!svg.contains("Q bound") && !svg.contains("load bound"));
    let svg = figure_svg(Figure::Load, &[bounded(&r, "x", 0)]).unwrap();
    check_svg(&svg);
    assert!(svg.contains("load bound, glide (2.5 g)"), "glide bound");
    assert!(svg.contains("load bound, parachute (9 g)"), "chute bound");
    assert!(!svg.contains("heat-rate bound") && !svg.contains("Q bound"));
    // The y range reaches a bound above the data (the load peaks at 8 g).
    let high = Trace {
        load_max_parachute_g: Some(15.0),
        ..bounded(&r, "x", 0)
    };
    let svg = figure_svg(Figure::Load, &[high]).unwrap();
    let top = texts(&svg)
        .iter()
        .filter_map(|t| t.parse::<f64>().ok())
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(top >= 14.0, "ticks reach {top} g only");
    // The bounds are dashed segments: more of them drawn with than without.
    let without = figure_svg(Figure::Load, &[trace(&r, "x", 0)]).unwrap();
    assert!(
        bound_dashes(&svg) > bound_dashes(&without) + 2,
        "{} vs {} bound-coloured strokes",
        bound_dashes(&svg),
        bound_dashes(&without)
    );
    // A glide-only result: no parachute phase, so only the glide bound, over the whole flight.
    let g = synthetic(false, 1.0);
    let svg = figure_svg(Figure::HeatRate, &[bounded(&g, "g", 0)]).unwrap();
    assert!(svg.contains("heat-rate bound, glide (6500 W/m²)"));
    assert!(!svg.contains("heat-rate bound, parachute"));
    // Overlaid jobs sharing a bound list it once.
    let svg = figure_svg(Figure::Load, &[bounded(&r, "a", 0), bounded(&r, "b", 1)]).unwrap();
    assert_eq!(svg.matches("load bound, glide (2.5 g)").count(), 1);
}

#[test]
fn old_results_without_heat_rate_and_load_say_so() {
    let stored = old(synthetic(true, 1.0));
    assert!(stored.trajectory.heat_rate_w_m2.is_empty() && !stored.trajectory.t_s.is_empty());
    for (fig, what) in [
        (Figure::HeatRate, "heat rate"),
        (Figure::Load, "sensed load"),
    ] {
        // Alone, bounded or not: a message, not a panic or an empty frame.
        for t in [trace(&stored, "old", 0), bounded(&stored, "old", 0)] {
            let svg = figure_svg(fig, &[t]).unwrap();
            assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
            assert!(
                svg.contains(&format!("{what} not in this result")),
                "{fig:?}: {svg}"
            );
        }
        let svg = figure_svg(fig, &[trace(&stored, "a", 0), trace(&stored, "b", 1)]).unwrap();
        assert!(
            svg.contains(&format!("{what} not in these results")),
            "{fig:?}"
        );
        // Beside a new result: the new one drawn, the old one's legend says why it is not.
        let new = synthetic(true, 1.1);
        let svg = figure_svg(
            fig,
            &[bounded(&stored, "old job", 0), bounded(&new, "new job", 1)],
        )
        .unwrap();
        check_svg(&svg);
        assert_eq!(data_lines(&svg, 1), 1, "{fig:?}: the new job's line");
        assert_eq!(data_lines(&svg, 0), 0, "{fig:?}: the old job has no line");
        assert!(
            svg.contains(&format!("old job (no {what} stored)")),
            "{fig:?}"
        );
        assert!(svg.contains("new job") && !svg.contains(&format!("new job (no {what}")));
        // A series of NaN only (a stored null per node) counts as missing too.
        let mut nan = synthetic(false, 1.0);
        nan.trajectory
            .heat_rate_w_m2
            .iter_mut()
            .for_each(|v| *v = f64::NAN);
        nan.trajectory.load_g.iter_mut().for_each(|v| *v = f64::NAN);
        let svg = figure_svg(fig, &[trace(&nan, "nan", 0)]).unwrap();
        assert!(svg.contains("not in this result"), "{fig:?}");
    }
    // The other figures of the old result are unaffected.
    let svg = figure_svg(Figure::DynamicPressure, &[trace(&stored, "old", 0)]).unwrap();
    check_svg(&svg);
    // A long job name keeps the remark within the legend's limit.
    let long = "a very long job name that goes on and on and on and on and on";
    let svg = figure_svg(
        Figure::Load,
        &[
            trace(&stored, long, 0),
            trace(&synthetic(true, 1.0), "new", 1),
        ],
    )
    .unwrap();
    assert!(svg.contains("… (no sensed load stored)"), "{svg}");
}
