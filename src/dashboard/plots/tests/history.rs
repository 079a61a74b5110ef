//! The per-iteration history figures (design variables, step scale).

use super::*;

/// `n` iterations of a coupled job: δc, D0 and t_s1 moving, the step scale
/// halving, one rejected (zero) step.
fn coupled_events(n: u32) -> Vec<ProgressEvent> {
    let mut ev = events(n);
    for (i, e) in ev.iter_mut().enumerate() {
        let k = i as f64;
        e.design = DesignOut {
            cone_half_angle_deg: 23.0 - 0.05 * k,
            parachute_diameter_m: Some(15.0 + 0.1 * k),
            switch_time_s: Some(-20.0 - 0.2 * k),
            ..Default::default()
        };
        e.step_scale = if i == 5 {
            0.0
        } else {
            0.5f64.powi(i as i32 % 12)
        };
    }
    ev
}

fn run<'a>(events: &'a [ProgressEvent], label: &str, color: usize) -> Run<'a> {
    Run {
        label: label.into(),
        color,
        events,
    }
}

#[test]
fn history_slugs_round_trip_and_do_not_shadow_other_figures() {
    for h in History::ALL {
        assert_eq!(History::from_slug(h.slug()), Some(h));
        // One URL namespace: a history figure never hides a trajectory one.
        assert_eq!(Figure::from_slug(h.slug()), None, "{h:?}");
        assert_ne!(h.slug(), "convergence");
    }
    assert_eq!(History::from_slug("altitude"), None);
}

#[test]
fn design_and_step_histories_render_with_units() {
    let ev = coupled_events(40);
    let runs = [run(&ev, "coupled", 0)];
    let expect = [
        (
            History::Cone,
            vec!["cone half-angle δc (deg)", "iteration"],
            1,
        ),
        (
            History::Chute,
            vec!["parachute diameter D0 (m)", "deployment time t_s1 (s)"],
            2,
        ),
        (History::Step, vec!["step scale (–)   [log scale]", "1e"], 1),
    ];
    for (h, labels, lines) in expect {
        let svg = history_svg(h, &runs).unwrap();
        check_svg(&svg);
        assert!(svg.contains("coupled"), "{h:?}: legend");
        for l in labels {
            assert!(svg.contains(l), "{h:?}: label {l:?} missing");
        }
        assert_eq!(data_lines(&svg, 0), lines, "{h:?}: data lines");
    }
    assert_eq!(History::Chute.size(), (2 * WIDTH, HEIGHT));
}

#[test]
fn history_overlay_draws_each_job_in_its_colour() {
    let a = coupled_events(30);
    let b = coupled_events(45);
    let runs = [run(&a, "first", 1), run(&b, "second", 6)];
    for h in History::ALL {
        let svg = history_svg(h, &runs).unwrap();
        check_svg(&svg);
        let per_job = if h == History::Chute { 2 } else { 1 };
        for i in [1, 6] {
            assert_eq!(data_lines(&svg, i), per_job, "{h:?} colour {i}");
        }
        assert!(svg.contains("first") && svg.contains("second"), "{h:?}");
    }
}

#[test]
fn history_without_data_says_why() {
    let glide = events(20);
    let svg = history_svg(History::Chute, &[run(&glide, "glide", 0)]).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("no parachute"),
        "{svg}"
    );
    let svg = history_svg(History::Cone, &[run(&[], "none", 0)]).unwrap();
    assert!(svg.contains("waiting for the first iteration"));
    // Every step rejected: still a figure, on the fallback decades.
    let mut flat = events(10);
    flat.iter_mut().for_each(|e| e.step_scale = 0.0);
    let svg = history_svg(History::Step, &[run(&flat, "flat", 0)]).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    let svg = history_svg(History::Cone, &[run(&glide, "<b>x</b>", 0)]).unwrap();
    assert!(!svg.contains("<b>") && svg.contains("&lt;b&gt;"));
}
