//! The powered terminal phase end to end (docs/model.md §12): the shipped
//! example solved from its own guess and from the powered design's
//! defaults, against the independent IPOPT optimum of the same model,
//! re-flown at half the step.

use std::sync::atomic::AtomicBool;

use edlopt::case::Case;
use edlopt::optimizer::{Interrupt, NoObserver, solve};
use edlopt::result::{SolveResult, SolveStatus};
use edlopt::simulator::{
    ControlLaw, Design, PitchHistory, PoweredLaw, PoweredSchedule, SimConfig, interpolate,
    simulate_with,
};

/// The IPOPT optimum of `examples/glide_parachute_powered.json` (kg):
/// `tools/ipopt/answers/ipopt_coupled_powered_3148.172kg.json`, Hermite–
/// Simpson on 150 / 30 / 40 intervals, mesh error under 1e-6 kg.
const IPOPT_MASS_KG: f64 = 3148.172105;

fn example() -> Case {
    let text = include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_powered.json"
    ));
    Case::from_json(text).expect("the shipped example is valid")
}

/// The case solved from its own guess, with the default settings.
fn solved(c: &Case) -> SolveResult {
    solve(
        c,
        None,
        &mut NoObserver,
        Interrupt::new(&AtomicBool::new(false)),
    )
}

/// `(t_s, value)` pairs of a trajectory column over one phase, time increasing.
fn column(r: &SolveResult, values: &[f64], phase: &str) -> Vec<(f64, f64)> {
    let t = &r.trajectory;
    let mut points: Vec<(f64, f64)> = (0..t.t_s.len())
        .filter(|&k| t.phase[k] == phase)
        .map(|k| (t.t_s[k], values[k]))
        .collect();
    points.reverse();
    points.dedup_by(|a, b| a.0 == b.0);
    points
}

/// The result's design, glide pitch and powered controls re-flown at step
/// `h`: psi and the propellant match.
fn reflown(c: &Case, r: &SolveResult, h: f64) -> ([f64; 3], f64) {
    let mut c = c.clone();
    c.solver.step_s = Some(h);
    let cfg = SimConfig::from_case(&c);
    let t = &r.trajectory;
    let theta: Vec<f64> = t.theta_deg.iter().map(|d| d.to_radians()).collect();
    let pitch_points = column(r, &theta, "glide");
    let nodes = (r.flight_time_s / h).ceil() as usize + 2;
    let pitch = PitchHistory {
        step_s: h,
        theta_rad: (0..nodes)
            .map(|n| interpolate(&pitch_points, -(n as f64) * h))
            .collect(),
    };
    let direction: Vec<f64> = t
        .thrust_direction_deg
        .iter()
        .map(|d| d.to_radians())
        .collect();
    let powered = PoweredSchedule {
        throttle: column(r, &t.throttle, "powered"),
        direction_rad: column(r, &direction, "powered"),
    };
    let d = &r.design;
    let design = Design {
        cone_half_angle_rad: d.cone_half_angle_deg.to_radians(),
        parachute_diameter_m: d.parachute_diameter_m.expect("a parachute"),
        switch_s: -d.switch_time_s.expect("a deployment"),
        ignition_s: -d.ignition_time_s.expect("an ignition"),
        max_thrust_n: d.max_thrust_n.expect("engines"),
        propellant_mass_kg: d.propellant_mass_kg.expect("propellant"),
    };
    let traj = simulate_with(
        &cfg,
        &design,
        ControlLaw::Pitch(&pitch),
        PoweredLaw::Schedule(&powered),
    )
    .expect("the answer re-flies");
    (traj.psi(&cfg.entry), traj.propellant_residual_kg())
}

#[test]
fn the_powered_example_reaches_the_ipopt_optimum_and_reflies() {
    let c = example();
    let r = solved(&c);
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    let v = &r.constraint_violation;
    assert!(v.x_m.abs() <= 5.0 && v.y_m.abs() <= 5.0 && v.vx_mps.abs() <= 0.05);
    let residual = v.propellant_kg.expect("a propellant match");
    assert!(residual.abs() <= 0.1, "propellant residual {residual} kg");
    let mass = r.mass_kg.total;
    assert!(
        (mass - IPOPT_MASS_KG).abs() <= 1e-3,
        "mass {mass} kg against IPOPT's {IPOPT_MASS_KG}"
    );
    // The burn of the optimum: full throttle from ignition to touchdown.
    let t = &r.trajectory;
    let powered: Vec<usize> = (0..t.t_s.len())
        .filter(|&k| t.phase[k] == "powered")
        .collect();
    assert!(powered.iter().all(|&k| t.throttle[k] > 0.999));
    // Mass falls along the burn (forward in time) by what was loaded.
    let (first, last) = (powered[powered.len() - 1], powered[0]);
    let burned = t.mass_kg[first] - t.mass_kg[last];
    let loaded = r.design.propellant_mass_kg.expect("propellant");
    assert!(
        (burned - loaded).abs() <= 0.1,
        "burned {burned} kg of {loaded}"
    );
    // Step independence as the coupled results' (tests/integration/solver.rs): within
    // 50 m / 1 m/s at half and a quarter of the step (measured: 0.17 m,
    // -0.10 m, 0.0004 m/s at half; 16.9 m, -9.5 m, 0.043 m/s before the
    // parachute steps were split at the drag fit's joins).
    for h in [0.0125, 0.00625] {
        let (psi, residual) = reflown(&c, &r, h);
        eprintln!("re-flown at {h} s: psi {psi:?}, residual {residual} kg");
        assert!(
            psi[0].abs() <= 50.0 && psi[1].abs() <= 50.0 && psi[2].abs() <= 1.0,
            "re-flown at {h} s: psi {psi:?}"
        );
        assert!(
            residual.abs() <= 0.1,
            "re-flown at {h} s: residual {residual} kg"
        );
    }
}

/// The shipped example with the powered design left to its defaults
/// (ignition at t = -15 s, 15 kN, the propellant matched; docs/cases.md).
#[test]
fn the_powered_example_from_the_design_defaults_converges_to_the_same_optimum() {
    let mut c = example();
    c.design.ignition_time_s = None;
    c.design.max_thrust_n = None;
    c.design.propellant_mass_kg = None;
    let r = solved(&c);
    assert_eq!(r.status, SolveStatus::Converged, "{}", r.stop_reason);
    let residual = r
        .constraint_violation
        .propellant_kg
        .expect("a propellant match");
    assert!(residual.abs() <= 0.1, "propellant residual {residual} kg");
    let mass = r.mass_kg.total;
    assert!(
        (mass - IPOPT_MASS_KG).abs() <= 1e-3,
        "mass {mass} kg against IPOPT's {IPOPT_MASS_KG}"
    );
}
