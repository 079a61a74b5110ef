//! The optimiser end to end: thesis baselines (glide and coupled), honest
//! results, statuses.

use std::sync::atomic::AtomicBool;

use edlopt::case::{Case, QFormulation};
use edlopt::optimizer::{DEFAULT_ALPHA_RATE_WEIGHT, Interrupt, NoObserver, solve};
use edlopt::result::{ProgressEvent, SolvePhase, SolveResult, SolveStatus};
use edlopt::simulator::{ControlLaw, Design, PitchHistory, SimConfig, interpolate, simulate};

fn case(name: &str) -> Case {
    let path = format!("{}/examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Case::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn run(c: &Case) -> SolveResult {
    solve(
        c,
        None,
        &mut NoObserver,
        Interrupt::new(&AtomicBool::new(false)),
    )
}

/// Re-simulate a result's design and pitch history at step `h`; psi.
fn resimulate(c: &Case, r: &SolveResult, h: f64) -> [f64; 3] {
    let mut c = c.clone();
    c.solver.step_s = Some(h);
    let cfg = SimConfig::from_case(&c);
    // The glide's pitch: the parachute phase has none (its theta column is gamma_f).
    let tr = &r.trajectory;
    let mut pts: Vec<(f64, f64)> = (0..tr.t_s.len())
        .filter(|&k| tr.phase[k] == "glide")
        .map(|k| (tr.t_s[k], tr.theta_deg[k].to_radians()))
        .collect();
    pts.reverse(); // increasing time: entry first
    let nodes = (r.flight_time_s / h).ceil() as usize + 2;
    let pitch = PitchHistory {
        step_s: h,
        theta_rad: (0..nodes)
            .map(|n| interpolate(&pts, -(n as f64) * h))
            .collect(),
    };
    let design = Design {
        cone_half_angle_rad: r.design.cone_half_angle_deg.to_radians(),
        parachute_diameter_m: r.design.parachute_diameter_m.unwrap_or(17.0),
        switch_s: -r.design.switch_time_s.unwrap_or(-17.7),
        ..Default::default()
    };
    simulate(&cfg, &design, ControlLaw::Pitch(&pitch))
        .unwrap()
        .psi(&cfg.entry)
}

#[test]
fn glide_baseline_reaches_the_aeroshell_minimum() {
    let c = case("glide_baseline");
    let mut events: Vec<ProgressEvent> = Vec::new();
    let mut observe = |e: &ProgressEvent| events.push(e.clone());
    let r = solve(
        &c,
        None,
        &mut observe,
        Interrupt::new(&AtomicBool::new(false)),
    );
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    // Thesis Table 5-1: 19.5 deg; the aeroshell-mass minimum is 19.47 deg, 2083.76 kg.
    assert!(
        (r.design.cone_half_angle_deg - 19.47).abs() < 0.05,
        "{}",
        r.design.cone_half_angle_deg
    );
    assert!(
        (r.mass_kg.total - 3083.76).abs() < 0.01,
        "{}",
        r.mass_kg.total
    );
    assert!(r.constraint_violation.x_m.abs() <= 5.0 && r.constraint_violation.vx_mps.abs() <= 0.05);
    // One progress event per iteration, iteration 0 being the first guess.
    assert_eq!(events.len() as u32, r.iterations + 1);
    assert!(
        events
            .iter()
            .enumerate()
            .all(|(i, e)| e.iteration == i as u32)
    );
    assert_eq!(events[0].phase, SolvePhase::Constraint);
    assert_eq!(events.last().unwrap().phase, SolvePhase::Cost);
    assert_eq!(r.solver.step_s, 0.1);
    assert_eq!(r.solver.alpha_rate_weight, DEFAULT_ALPHA_RATE_WEIGHT);
    assert_eq!(r.trajectory.t_s.len(), r.trajectory.phase.len());
}

#[test]
fn every_shipped_glide_case_converges_and_re_simulates_at_a_finer_step() {
    for name in ["glide_baseline", "glide_head_least_100", "glide_qmax400"] {
        let c = case(name);
        let r = run(&c);
        assert_eq!(
            r.status,
            SolveStatus::Converged,
            "{name}: {}",
            r.stop_reason
        );
        assert!(r.gamma <= 1e-6, "{name}: gamma {}", r.gamma);
        let psi = resimulate(&c, &r, 0.02);
        assert!(
            psi[0].abs() <= 50.0 && psi[1].abs() <= 50.0 && psi[2].abs() <= 1.0,
            "{name}: psi at h = 0.02 s {psi:?}"
        );
    }
}

#[test]
fn a_q_bound_of_400_pa_reproduces_table_5_1() {
    let r = run(&case("glide_qmax400"));
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    // Thesis Table 5-1: 21.3 deg at Qmax 400 Pa.
    assert!(
        (r.design.cone_half_angle_deg - 21.3).abs() < 0.3,
        "{}",
        r.design.cone_half_angle_deg
    );
    // The rounded penalty (1 Pa) holds the bound: the peak sits at, not over, it.
    assert!(r.max_q_pa <= 400.5 && r.max_q_pa > 395.0, "{}", r.max_q_pa);
    // Dearer than the unbounded aeroshell minimum.
    assert!(r.mass_kg.total > 3083.8, "{}", r.mass_kg.total);
}

/// A glide case with another Q bound.
fn glide_with_q_max(q_max_pa: f64) -> Case {
    let mut c = case("glide_qmax400");
    c.constraints.q_max_pa = Some(q_max_pa);
    c
}

#[test]
fn the_augmented_lagrangian_holds_the_bound_and_reports_it() {
    let c = glide_with_q_max(400.0);
    let r = run(&c);
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    let q = r.q_bound.as_ref().expect("a Q-bound report");
    assert_eq!(q.formulation, QFormulation::AugmentedLagrangian);
    // Active bound: a positive multiplier, the peak on the bound within 0.1 %.
    assert!(q.multiplier_max_glide.unwrap() > 0.0, "{q:?}");
    assert!(q.multiplier_max_parachute.is_none());
    assert!(q.max_excess_pa <= 0.4 && q.max_excess_pa > -2.0, "{q:?}");
    assert!((r.max_q_pa - 400.0).abs() <= 2.0, "{}", r.max_q_pa);
    // The exact bound is lighter than the thesis' penalty answer (21.3 deg).
    assert!(
        r.design.cone_half_angle_deg < 21.3,
        "{}",
        r.design.cone_half_angle_deg
    );
    assert!(r.mass_kg.total < 3086.65, "{}", r.mass_kg.total);
    // Re-flown at half the step, the answer still meets the entry tolerances.
    let psi = resimulate(&c, &r, 0.05);
    assert!(
        psi[0].abs() <= 5.0 && psi[1].abs() <= 5.0 && psi[2].abs() <= 0.05,
        "{psi:?}"
    );
    assert!(r.iterations < 100, "{}", r.iterations);
}

#[test]
fn the_thesis_penalty_stays_selectable() {
    let mut c = glide_with_q_max(400.0);
    c.constraints.q_formulation = Some(QFormulation::Penalty);
    let r = run(&c);
    assert!(
        matches!(r.status, SolveStatus::Converged | SolveStatus::Stalled),
        "{:?} {}",
        r.status,
        r.stop_reason
    );
    let q = r.q_bound.as_ref().expect("a Q-bound report");
    assert_eq!(q.formulation, QFormulation::Penalty);
    assert!(q.multiplier_max_glide.is_none() && q.penalty_parameter.is_none());
    // The penalty's answer: Table 5-1's 21.3 deg.
    assert!(
        (r.design.cone_half_angle_deg - 21.3).abs() < 0.1,
        "{}",
        r.design.cone_half_angle_deg
    );
}

#[test]
fn an_unreachable_q_bound_ends_infeasible_with_its_floor() {
    // Thesis Table 5-1: the peak floors at 377 Pa (Qmax 350) and 382 Pa (300).
    // The true floor is lower: minimising the peak itself with IPOPT gives
    // 371.4 Pa at |alpha| <= 60 deg (tools/ipopt/README.md); the verdict
    // reports the lowest peak its iterates reached, never below that.
    // With the thesis' |alpha| <= 60 deg box too: there the step search
    // once failed inside an augmented-Lagrangian round and the solve ended
    // `stalled` at 377.3 Pa instead of reaching the verdict.
    let cases = [(350.0, 376.8), (300.0, 382.1)]
        .into_iter()
        .flat_map(|(q, floor)| [(q, floor, 90.0), (q, floor, 60.0)]);
    for (q_max, floor, alpha_max_deg) in cases {
        let mut c = glide_with_q_max(q_max);
        c.constraints.alpha_max_deg = alpha_max_deg;
        let r = run(&c);
        assert_eq!(
            r.status,
            SolveStatus::Infeasible,
            "{q_max} Pa, alpha_max {alpha_max_deg} deg: {}",
            r.stop_reason
        );
        assert!(r.stop_reason.contains("cannot be met"), "{}", r.stop_reason);
        let lowest = r.q_bound.as_ref().and_then(|q| q.lowest_peak_q_pa).unwrap();
        assert!(
            lowest > 371.0 && lowest < floor + 1.0,
            "{q_max}: lowest peak {lowest}"
        );
        // The entry constraints still hold at the best iterate.
        assert!(
            r.constraint_violation.x_m.abs() <= 5.0,
            "{}",
            r.constraint_violation.x_m
        );
        assert!(r.iterations < 200, "{q_max}: {} iterations", r.iterations);
    }
}

#[test]
fn head_wind_keeps_the_aeroshell_minimum() {
    // Thesis Table 5-2: 19.5 deg with the least-extreme head wind at 100 %.
    let r = run(&case("glide_head_least_100"));
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    assert!((r.design.cone_half_angle_deg - 19.5).abs() < 0.3);
}

#[test]
fn cancel_is_a_status() {
    let r = solve(
        &case("glide_baseline"),
        None,
        &mut NoObserver,
        Interrupt::new(&AtomicBool::new(true)),
    );
    assert_eq!(r.status, SolveStatus::Cancelled);
    assert_eq!(r.iterations, 0);
}

#[test]
fn a_time_limit_ends_with_the_status_the_constraints_earn() {
    let flag = AtomicBool::new(false);
    let r = solve(
        &case("glide_baseline"),
        None,
        &mut NoObserver,
        Interrupt::new(&flag).with_time_limit(std::time::Duration::ZERO),
    );
    // The first guess misses the entry state: the best iterate is infeasible.
    assert_eq!(r.status, SolveStatus::Infeasible, "{}", r.stop_reason);
    assert!(
        r.stop_reason.contains("wall-clock limit"),
        "{}",
        r.stop_reason
    );
    assert_eq!(r.iterations, 0);
    assert!(r.mass_kg.total.is_finite());
}

#[test]
fn a_first_guess_into_the_ground_is_out_of_model() {
    let mut c = case("glide_baseline");
    c.control = Some(edlopt::case::ControlSpec {
        alpha_deg: vec![[0.0, -20.0]],
        ..Default::default()
    });
    // Held, the cone is not retried at other angles (where this control
    // flies: the solve then converges).
    c.design.fixed = vec!["cone_half_angle_deg".into()];
    let r = run(&c);
    assert_eq!(r.status, SolveStatus::OutOfModel, "{}", r.stop_reason);
    assert!(r.stop_reason.contains("altitude"), "{}", r.stop_reason);
    // The result still serialises (NaN fields become null) and reads back.
    let json = serde_json::to_string(&r).unwrap();
    assert!(json.contains("\"out_of_model\""));
}

#[test]
fn a_glide_design_guess_that_flies_nothing_is_retried_at_other_cones() {
    // At 3 deg every built-in glide guess dives below the ground (a slender
    // cone has too little drag); the retry at the thesis' 23 deg flies.
    let mut c = case("glide_baseline");
    c.design.cone_half_angle_deg = 3.0;
    let r = run(&c);
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    assert!(
        (r.mass_kg.total - 3083.76).abs() < 0.01,
        "{}",
        r.mass_kg.total
    );
    // Held at 3 deg, nothing is retried: the first guess's failure is the answer.
    c.design.fixed = vec!["cone_half_angle_deg".into()];
    let r = run(&c);
    assert_eq!(r.status, SolveStatus::OutOfModel, "{}", r.stop_reason);
}

#[test]
fn an_unreachable_entry_ends_infeasible_with_its_best_iterate() {
    let mut c = case("glide_baseline");
    c.entry.x_m = -400_000.0; // 500 km of glide range: far beyond the vehicle's
    c.solver.max_iterations = Some(60);
    let r = run(&c);
    assert!(
        matches!(r.status, SolveStatus::Infeasible),
        "{:?}: {}",
        r.status,
        r.stop_reason
    );
    assert!(r.constraint_violation.x_m.abs() > 5.0);
    assert!(!r.trajectory.t_s.is_empty());
}

#[test]
fn warm_start_from_a_result_converges_at_once() {
    let c = case("glide_baseline");
    let first = run(&c);
    let start = edlopt::optimizer::StartPoint::from_result(&first);
    let again = solve(
        &c,
        Some(&start),
        &mut NoObserver,
        Interrupt::new(&AtomicBool::new(false)),
    );
    assert!(
        matches!(again.status, SolveStatus::Converged | SolveStatus::Stalled),
        "{}",
        again.stop_reason
    );
    assert!(
        again.iterations < first.iterations / 2,
        "{} vs {}",
        again.iterations,
        first.iterations
    );
    assert!((again.mass_kg.total - first.mass_kg.total).abs() < 0.01);
    // A warm start is its own start: no pre-solve.
    assert_eq!(again.presolve_iterations, 0);
}

#[test]
fn the_alpha_bound_is_honoured() {
    let mut c = case("glide_baseline");
    c.constraints.alpha_max_deg = 45.0;
    let r = run(&c);
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    // A box tighter than the thesis' is first solved in the glide's thesis
    // box, 90 deg (docs/algorithm.md §8): fewer than 60 iterations,
    // pre-solve included, where a direct solve took hundreds.
    assert!(r.presolve_iterations > 0);
    assert!(
        r.iterations + r.presolve_iterations < 60,
        "{} + {} iterations",
        r.iterations,
        r.presolve_iterations
    );
    let max_alpha = r
        .trajectory
        .alpha_deg
        .iter()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    // The sine substitution (docs/algorithm.md §10) flies every control inside the box.
    assert!(max_alpha <= 45.0 + 1e-9, "max |alpha| {max_alpha}");
    // IPOPT's optimum on the same case is 3083.775 kg (docs/validation.md).
    assert!(r.mass_kg.total < 3083.78, "{}", r.mass_kg.total);
}

#[test]
fn hostile_cases_end_in_a_status_not_a_panic() {
    use edlopt::case::{WindDirection, WindProfile};
    let profiles = [
        WindProfile::LeastExtreme,
        WindProfile::MedianOscillatory,
        WindProfile::MostExtreme,
    ];
    for name in ["glide_baseline", "glide_parachute_baseline"] {
        for (i, profile) in profiles.into_iter().enumerate() {
            for direction in [WindDirection::Head, WindDirection::Tail] {
                let mut c = case(name);
                c.wind.profile = profile;
                c.wind.direction = direction;
                c.wind.scale = [0.5, 1.0, 2.0][i];
                c.solver.max_iterations = Some(8);
                let r = std::panic::catch_unwind(|| run(&c))
                    .unwrap_or_else(|_| panic!("{name} {profile:?} {direction:?} panicked"));
                assert!(r.iterations <= 8);
                // Serialises, NaN and all, for the service to store.
                serde_json::to_string(&r).unwrap();
            }
        }
    }
}

#[test]
fn results_round_trip_through_json() {
    // An out-of-model result (NaN fields) among them: the cone held, so
    // that no other cone is tried.
    let mut c = case("glide_baseline");
    c.control = Some(edlopt::case::ControlSpec {
        alpha_deg: vec![[0.0, -20.0]],
        ..Default::default()
    });
    c.design.fixed = vec!["cone_half_angle_deg".into()];
    for r in [run(&case("glide_head_least_100")), run(&c)] {
        let back: SolveResult = serde_json::from_str(&serde_json::to_string(&r).unwrap()).unwrap();
        assert_eq!(back.status, r.status);
        assert_eq!(back.trajectory.t_s.len(), r.trajectory.t_s.len());
        assert_eq!(back.gamma.is_nan(), r.gamma.is_nan());
    }
}

/// The coupled baseline from the defaults, solved once for the tests that read it.
fn coupled_baseline() -> &'static SolveResult {
    static RESULT: std::sync::OnceLock<SolveResult> = std::sync::OnceLock::new();
    RESULT.get_or_init(|| run(&case("glide_parachute_baseline")))
}

#[test]
fn coupled_baseline_reproduces_table_6_1() {
    let r = coupled_baseline();
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    // Thesis Table 6-1: 3087.7 kg, delta_c 19.4 deg, D0 13.7 m, t_s1 -34.2 s.
    assert!(r.mass_kg.total < 3087.7 + 2.0, "{}", r.mass_kg.total);
    let d0 = r.design.parachute_diameter_m.unwrap();
    let ts = r.design.switch_time_s.unwrap();
    assert!((d0 - 13.7).abs() < 1.0, "D0 {d0}");
    assert!((ts + 34.2).abs() < 3.0, "t_s1 {ts}");
    // The alpha box holds exactly in the glide.
    let tr = &r.trajectory;
    let max_alpha = (0..tr.t_s.len())
        .filter(|&k| tr.phase[k] == "glide")
        .map(|k| tr.alpha_deg[k].abs())
        .fold(0.0, f64::max);
    assert!(max_alpha <= 60.0 + 1e-9, "max |alpha| {max_alpha}");
    // The default coupled step (0.025 s) and regulariser weight are reported.
    assert_eq!(r.solver.step_s, 0.025);
    assert_eq!(r.solver.alpha_rate_weight, DEFAULT_ALPHA_RATE_WEIGHT);
}

/// Issue 4 item 4: the returned theta history, re-flown at half the step,
/// meets the entry state within 50 m / 1 m/s. Without the alpha-rate
/// regulariser it missed by 80 m in y and 0.69 m/s (alpha jumped 97 deg
/// between adjacent nodes before the switch); with it, by about 2 m.
#[test]
fn coupled_results_are_step_independent() {
    let c = case("glide_parachute_baseline");
    let r = coupled_baseline();
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    for h in [0.0125, 0.00625] {
        let psi = resimulate(&c, r, h);
        assert!(
            psi[0].abs() <= 50.0 && psi[1].abs() <= 50.0 && psi[2].abs() <= 1.0,
            "psi at h = {h} s {psi:?}"
        );
    }
}

/// Issue 11: a bounded coupled case converges from the thesis' guess
/// (through the unbounded pre-solve), meets its bound, lands within 0.1 kg
/// of the independent IPOPT optimum (3089.701 kg, tools/ipopt) or lighter,
/// and re-flies at half the step within the entry tolerances. Before the
/// pre-solve it stalled (39-91 iterations, 0.38 kg heavier).
#[test]
fn coupled_qmax_600_converges_to_the_nlp_optimum() {
    let c = case("glide_parachute_qmax600");
    let r = run(&c);
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    assert!(r.presolve_iterations > 0);
    assert!(r.mass_kg.total < 3089.701 + 0.1, "{}", r.mass_kg.total);
    assert!(r.max_q_pa <= 600.0 * 1.005, "peak Q {}", r.max_q_pa);
    let psi = resimulate(&c, &r, 0.0125);
    assert!(
        psi[0].abs() <= 50.0 && psi[1].abs() <= 50.0 && psi[2].abs() <= 1.0,
        "psi at half the step {psi:?}"
    );
}

/// The largest change of alpha (deg) between adjacent glide nodes.
fn largest_glide_jump_deg(tr: &edlopt::result::TrajectoryOut) -> f64 {
    (1..tr.t_s.len())
        .filter(|&k| tr.phase[k] == "glide" && tr.phase[k - 1] == "glide")
        .map(|k| (tr.alpha_deg[k] - tr.alpha_deg[k - 1]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_coupled_pitch_program_is_smooth() {
    // A history a vehicle can fly: no jumps between adjacent glide nodes
    // (measured 0.01 deg at most per 0.025 s node with the regulariser; 97
    // deg without it).
    let max_jump = largest_glide_jump_deg(&coupled_baseline().trajectory);
    assert!(
        max_jump < 1.0,
        "largest alpha change between nodes {max_jump} deg"
    );
}

#[test]
fn the_glide_pitch_program_is_smooth_to_the_entry_end() {
    // Issue 11 item 5: without a price on the rate the low-sensitivity nodes
    // just before entry jump (glide baseline: 17.6 deg at weight 0); with
    // it the largest change is 0.08 deg (baseline) and 0.3 deg (Qmax 400).
    for name in ["glide_baseline", "glide_qmax400"] {
        let r = run(&case(name));
        assert_eq!(
            r.status,
            SolveStatus::Converged,
            "{name}: {}",
            r.stop_reason
        );
        let max_jump = largest_glide_jump_deg(&r.trajectory);
        assert!(
            max_jump < 1.0,
            "{name}: largest alpha change between nodes {max_jump} deg"
        );
    }
}

#[test]
fn a_parachute_guess_beyond_the_drag_fit_is_shrunk_not_refused() {
    // The thesis' guess (D0 17 m) leaves the Mach range within 6 s of landing
    // in the most extreme head wind; the built-in guess shrinks the canopy.
    let r = run(&case("glide_parachute_head_most_100"));
    assert_ne!(r.status, SolveStatus::OutOfModel, "{}", r.stop_reason);
    assert!(r.constraint_violation.x_m.abs() <= 5.0, "{}", r.stop_reason);
    assert!(r.design.parachute_diameter_m.unwrap() < 17.0);
    // Thesis Table 6-6: 3064.5 kg; a lower feasible mass is acceptable (docs/model.md §9).
    assert!(r.mass_kg.total < 3064.5 + 2.0, "{}", r.mass_kg.total);
}

#[test]
fn a_design_driven_to_its_physical_limit_says_so() {
    // Issue 4 item 3. In 130 % of the most extreme head wind the lander's own
    // drag almost suffices: the optimiser shrinks the parachute until the
    // cut-back holds it at its lower limit, and the result names the bound.
    let mut c = case("glide_parachute_head_most_100");
    c.wind.scale = 1.3;
    let r = run(&c);
    assert!(
        matches!(r.status, SolveStatus::Converged | SolveStatus::Stalled),
        "{:?}: {}",
        r.status,
        r.stop_reason
    );
    assert!(r.constraint_violation.x_m.abs() <= 5.0 && r.constraint_violation.y_m.abs() <= 5.0);
    let d0 = r.design.parachute_diameter_m.unwrap();
    assert!(d0 > 0.0 && d0 < 0.2, "D0 {d0}");
    assert_eq!(
        r.active_bounds.design,
        vec!["parachute_diameter_m".to_string()]
    );
}

/// The heat-rate and load bounds of docs/model.md §10 on the coupled
/// baseline: `set` puts a bound at `share` of the unbounded answer's peak.
fn coupled_under(
    set: fn(&mut Case, f64),
    peak: fn(&SolveResult) -> f64,
    share: f64,
) -> (Case, SolveResult) {
    let mut c = case("glide_parachute_baseline");
    set(&mut c, share * peak(coupled_baseline()));
    let r = run(&c);
    (c, r)
}

/// The unbounded coupled answer reports its peaks and heat load; they are
/// the trajectory columns' (docs/model.md §10).
#[test]
fn the_coupled_baseline_reports_heat_rate_and_load() {
    let r = coupled_baseline();
    let tr = &r.trajectory;
    let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    assert_eq!(tr.heat_rate_w_m2.len(), tr.t_s.len());
    assert_eq!(tr.load_g.len(), tr.t_s.len());
    assert_eq!(r.max_heat_rate_w_m2, max(&tr.heat_rate_w_m2));
    assert_eq!(r.max_load_g, max(&tr.load_g));
    // The heat rate is largest near entry (fast, thin air), small at landing.
    let k = tr
        .heat_rate_w_m2
        .iter()
        .position(|&q| q == r.max_heat_rate_w_m2)
        .unwrap();
    assert!(tr.t_s[k] < -60.0, "peak heat rate at t = {} s", tr.t_s[k]);
    assert!(tr.heat_rate_w_m2[0] < 0.05 * r.max_heat_rate_w_m2);
    // Heat load: between peak x flight time and zero, and the trapezoid's value.
    let trapezoid: f64 = (1..tr.t_s.len())
        .map(|k| {
            0.5 * (tr.heat_rate_w_m2[k] + tr.heat_rate_w_m2[k - 1]) * (tr.t_s[k - 1] - tr.t_s[k])
        })
        .sum();
    assert!((r.heat_load_j_m2 - trapezoid).abs() <= 1e-9 * trapezoid);
    assert!(r.heat_load_j_m2 < r.max_heat_rate_w_m2 * r.flight_time_s);
    assert!(r.heat_rate_bound.is_none() && r.load_bound.is_none());
}

/// What a binding bound of value `bound` must show: converged, the peak
/// within 0.1 % over and 1 % under it, the report's excess within the
/// tolerance, heavier than the unbounded optimum, and step-independent like
/// the coupled results.
fn assert_binds_and_holds(c: &Case, r: &SolveResult, bound: f64, peak: f64, excess: f64) {
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    assert!(peak <= bound * 1.001, "{peak} over {bound}");
    assert!(peak >= bound * 0.99, "{peak} well under {bound}");
    assert!(excess <= 1e-3 * bound, "excess {excess}");
    let unbounded = coupled_baseline().mass_kg.total;
    assert!(
        r.mass_kg.total > unbounded,
        "{} against {unbounded}",
        r.mass_kg.total
    );
    let psi = resimulate(c, r, 0.0125);
    assert!(
        psi[0].abs() <= 50.0 && psi[1].abs() <= 50.0 && psi[2].abs() <= 1.0,
        "psi at half the step {psi:?}"
    );
}

/// A heat-rate bound at 90 % of the unbounded peak binds (in the glide).
#[test]
fn a_binding_heat_rate_bound_converges_and_holds() {
    let (c, r) = coupled_under(
        |c, v| c.constraints.heat_rate_max_w_m2 = Some(v),
        |r| r.max_heat_rate_w_m2,
        0.9,
    );
    let report = r.heat_rate_bound.as_ref().expect("a heat-rate report");
    assert_eq!(report.unit, "W/m^2");
    assert!(report.multiplier_max_glide.unwrap() > 0.0, "{report:?}");
    let bound = c.constraints.heat_rate_max_w_m2.unwrap();
    assert_binds_and_holds(&c, &r, bound, r.max_heat_rate_w_m2, report.max_excess);
}

/// The same for a load bound on both phases at 90 % of the unbounded peak
/// (it binds at parachute deployment).
#[test]
fn a_binding_load_bound_converges_and_holds() {
    let (c, r) = coupled_under(
        |c, v| {
            c.constraints.load_max_g = Some(v);
            c.constraints.load_max_parachute_g = Some(v);
        },
        |r| r.max_load_g,
        0.9,
    );
    let report = r.load_bound.as_ref().expect("a load report");
    assert_eq!(report.unit, "g");
    assert!(report.multiplier_max_parachute.unwrap() > 0.0, "{report:?}");
    let bound = c.constraints.load_max_g.unwrap();
    assert_binds_and_holds(&c, &r, bound, r.max_load_g, report.max_excess);
}

/// A heat-rate bound under the lowest peak any glide can fly ends
/// `infeasible`, saying so and with the floor reached, not `stalled`.
#[test]
fn an_unreachable_heat_rate_bound_ends_infeasible_with_its_floor() {
    let mut c = case("glide_baseline");
    c.constraints.heat_rate_max_w_m2 = Some(100.0);
    let r = run(&c);
    assert_eq!(r.status, SolveStatus::Infeasible, "{}", r.stop_reason);
    assert!(
        r.stop_reason
            .contains("heat-rate bound 100 W/m^2 cannot be met"),
        "{}",
        r.stop_reason
    );
    let floor = r
        .heat_rate_bound
        .as_ref()
        .and_then(|b| b.lowest_peak)
        .expect("the floor");
    assert!(floor > 100.0, "{floor}");
}

/// The thesis-style penalty stays selectable for the new bounds: it holds
/// a glide heat-rate bound near, not exactly at, its value.
#[test]
fn the_heat_rate_penalty_formulation_holds_the_bound_approximately() {
    let mut c = case("glide_baseline");
    let unbounded = run(&c);
    let bound = 0.9 * unbounded.max_heat_rate_w_m2;
    c.constraints.heat_rate_max_w_m2 = Some(bound);
    c.constraints.q_formulation = Some(QFormulation::Penalty);
    let r = run(&c);
    assert!(
        matches!(r.status, SolveStatus::Converged | SolveStatus::Stalled),
        "{}",
        r.stop_reason
    );
    assert_eq!(
        r.heat_rate_bound.as_ref().unwrap().formulation,
        QFormulation::Penalty
    );
    assert!(
        r.max_heat_rate_w_m2 <= bound * 1.01,
        "{} over {bound}",
        r.max_heat_rate_w_m2
    );
    assert!(r.mass_kg.total > unbounded.mass_kg.total);
}

/// docs/model.md §11, the thesis' §7.2.2: carried through the parachute
/// phase, the aeroshell needs a larger canopy; from the baseline's own
/// design guess the late-jettison vehicle converges, heavier than the
/// thesis' jettison at deployment, and re-flies at half and a quarter of
/// the step like the coupled results.
#[test]
fn a_late_aeroshell_jettison_converges_with_a_larger_parachute() {
    let c = case("glide_parachute_late_jettison");
    let r = run(&c);
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    let early = coupled_baseline();
    let (d0, d0_early) = (
        r.design.parachute_diameter_m.unwrap(),
        early.design.parachute_diameter_m.unwrap(),
    );
    assert!(d0 > 1.5 * d0_early, "D0 {d0} m against {d0_early} m");
    assert!(
        r.mass_kg.total > early.mass_kg.total + 10.0,
        "{}",
        r.mass_kg.total
    );
    assert_eq!(
        r.mass_kg.aeroshell + r.mass_kg.parachute.unwrap() + 950.0,
        r.mass_kg.total
    );
    for h in [0.0125, 0.00625] {
        let psi = resimulate(&c, &r, h);
        assert!(
            psi[0].abs() <= 50.0 && psi[1].abs() <= 50.0 && psi[2].abs() <= 1.0,
            "psi at h = {h} s {psi:?}"
        );
    }
}
