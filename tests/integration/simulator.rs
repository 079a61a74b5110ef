//! The negative-time simulator: order of accuracy, exact stops, typed errors.

use edlopt::case::Case;
use edlopt::dynamics::energy_cutoff;
use edlopt::simulator::{
    AlphaSchedule, ControlLaw, Design, PitchHistory, SimConfig, SimError, simulate,
};

fn case(name: &str) -> Case {
    let path = format!("{}/examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Case::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn design() -> Design {
    Design {
        cone_half_angle_rad: 21f64.to_radians(),
        parachute_diameter_m: 15.0,
        switch_s: 23.3,
        ..Default::default()
    }
}

/// Constant pitch: smooth in time, and the same function of s at every step size.
fn constant_pitch(h: f64, theta_deg: f64) -> PitchHistory {
    PitchHistory {
        step_s: h,
        theta_rad: vec![theta_deg.to_radians(); 4000],
    }
}

/// State at a fixed time before landing, well inside one density fit (no kinks).
fn state_at(cfg: &SimConfig, s_end: f64) -> [f64; 4] {
    let t = simulate(
        cfg,
        &design(),
        ControlLaw::Pitch(&constant_pitch(cfg.step_s, -10.0)),
    )
    .unwrap();
    let k =
        t.s.iter()
            .position(|&s| (s - s_end).abs() < 1e-9)
            .expect("grid node at s_end");
    assert!(
        t.x[..=k].iter().all(|x| x[1] < 22_750.0 && x[1] > 4_000.0),
        "stays in one fit"
    );
    t.x[k]
}

#[test]
fn rk4_is_fourth_order() {
    let mut c = case("glide_baseline");
    let mut errs = Vec::new();
    let reference = {
        c.solver.step_s = Some(0.005);
        state_at(&SimConfig::from_case(&c), 20.0)
    };
    for h in [0.4, 0.2, 0.1] {
        c.solver.step_s = Some(h);
        let x = state_at(&SimConfig::from_case(&c), 20.0);
        let e = ((x[0] - reference[0]).powi(2) + (x[1] - reference[1]).powi(2)).sqrt();
        errs.push(e);
    }
    for w in errs.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (12.0..20.0).contains(&ratio),
            "halving h cut the error {ratio:.1}-fold: {errs:?}"
        );
    }
}

#[test]
fn stops_exactly_on_the_energy_cutoff_and_the_switch() {
    let c = case("glide_parachute_baseline");
    let cfg = SimConfig::from_case(&c);
    let alpha = AlphaSchedule {
        points: vec![(-100.0, 30f64.to_radians()), (0.0, 10f64.to_radians())],
    };
    let t = simulate(&cfg, &design(), ControlLaw::Alpha(&alpha)).unwrap();
    let omega = energy_cutoff(t.final_state(), &cfg.entry);
    let scale = energy_cutoff(&[0.0; 4], &cfg.entry).abs();
    assert!(omega.abs() <= 1e-9 * scale, "Omega at the end {omega}");
    let k = t.switch_node.expect("switch node");
    assert!((t.s[k] - 23.3).abs() < 1e-12, "switch at {}", t.s[k]);
    assert_eq!(t.phase[k], edlopt::dynamics::Phase::Parachute);
    assert_eq!(t.phase[k + 1], edlopt::dynamics::Phase::Glide);
    // The parachute phase flies the lighter vehicle: aeroshell jettisoned at the switch.
    assert!(t.entry_mass_kg > t.parachute_mass_kg + t.lander_or_payload_kg + 1000.0);
    let out = edlopt::result::TrajectoryOut::of(&t, &cfg);
    assert_eq!(out.t_s[0], 0.0);
    assert_eq!(out.t_s.len(), t.s.len());
    assert!(
        out.alpha_deg[..k].iter().all(|a| a.abs() < 1e-9),
        "no alpha under the parachute"
    );
}

#[test]
fn leaving_the_model_is_a_typed_error() {
    let c = case("glide_baseline");
    let cfg = SimConfig::from_case(&c);
    let dive = AlphaSchedule {
        points: vec![(0.0, (-20f64).to_radians())],
    };
    match simulate(&cfg, &design(), ControlLaw::Alpha(&dive)) {
        Err(SimError::AltitudeOutOfModel { y_m, .. }) => assert!(y_m < 0.0),
        other => panic!("expected an altitude error, got {other:?}"),
    }
    // A late deployment under a tail wind: parachute Mach beyond the fit.
    let mut c = case("glide_parachute_baseline");
    c.wind.profile = edlopt::case::WindProfile::MostExtreme;
    c.wind.direction = edlopt::case::WindDirection::Head;
    let cfg = SimConfig::from_case(&c);
    let d = Design {
        switch_s: 60.0,
        ..design()
    };
    let alpha = AlphaSchedule {
        points: vec![(0.0, 10f64.to_radians())],
    };
    match simulate(&cfg, &d, ControlLaw::Alpha(&alpha)) {
        Err(SimError::MachOutOfModel { mach, .. }) => assert!(mach > 2.6),
        other => panic!("expected a Mach error, got {other:?}"),
    }
    // A switch beyond the entry.
    let d = Design {
        switch_s: 1500.0,
        ..design()
    };
    let cfg = SimConfig::from_case(&case("glide_parachute_baseline"));
    assert!(matches!(
        simulate(&cfg, &d, ControlLaw::Alpha(&alpha)),
        Err(SimError::SwitchBeyondEntry { .. }
            | SimError::MachOutOfModel { .. }
            | SimError::NoCutoff { .. })
    ));
}
