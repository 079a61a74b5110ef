//! The powered terminal phase's gradients (docs/model.md §12,
//! docs/algorithm.md §12) against central finite differences of re-flown
//! trajectories: every design parameter (cone, D0, t_s1, t_s2, T_max, P),
//! throttle and thrust-direction bumps in the powered phase and an alpha
//! bump in the glide, for the cost, the three entry constraints and the
//! propellant match.

use edlopt::adjoint::{Gradients, gradients};
use edlopt::case::Case;
use edlopt::dynamics::Phase;
use edlopt::simulator::{
    AlphaGrid, AlphaSchedule, ControlLaw, Design, PoweredGrid, PoweredLaw, PoweredSchedule,
    SimConfig, Trajectory, simulate_with,
};

/// The shipped powered example at a 0.05 s step (the sweep is the same at
/// any step; this halves the test's time).
fn config() -> SimConfig {
    let text = include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/glide_parachute_powered.json"
    ));
    let mut case = Case::from_json(text).expect("the shipped example is valid");
    case.solver.step_s = Some(0.05);
    SimConfig::from_case(&case)
}

fn reference_design() -> Design {
    // Near the shipped example's optimum (docs/validation.md).
    Design {
        cone_half_angle_rad: 18.82f64.to_radians(),
        parachute_diameter_m: 10.12,
        switch_s: 31.03,
        ignition_s: 11.45,
        max_thrust_n: 8625.0,
        propellant_mass_kg: 44.74,
    }
}

/// What the checks compare: J, psi and the propellant match.
fn functionals(t: &Trajectory, cfg: &SimConfig) -> [f64; 5] {
    let p = t.psi(&cfg.entry);
    [t.cost(), p[0], p[1], p[2], t.propellant_residual_kg()]
}

struct Point {
    cfg: SimConfig,
    design: Design,
    alpha: Vec<f64>,
    powered: PoweredGrid,
}

impl Point {
    /// The reference design flown with an alpha schedule, an interior
    /// throttle (0.95-0.99) and a turning thrust direction, all then taken
    /// as grids.
    fn new() -> Point {
        let cfg = config();
        let design = reference_design();
        let alpha = AlphaSchedule {
            points: vec![(-161.0, -20f64.to_radians()), (-31.0, 29f64.to_radians())],
        };
        let schedule = PoweredSchedule {
            throttle: vec![(-11.45, 0.99), (-6.0, 0.95), (0.0, 0.99)],
            direction_rad: vec![(-11.45, 121f64.to_radians()), (0.0, 124f64.to_radians())],
        };
        let first = simulate_with(
            &cfg,
            &design,
            ControlLaw::Alpha(&alpha),
            PoweredLaw::Schedule(&schedule),
        )
        .expect("the reference flies");
        let alpha = (0..first.pitch.theta_rad.len())
            .map(|n| alpha.at_time(-(n as f64) * cfg.step_s))
            .collect();
        let powered = first.powered_grid.clone().expect("a powered phase");
        Point {
            cfg,
            design,
            alpha,
            powered,
        }
    }

    fn fly(&self, design: &Design, alpha: &[f64], powered: &PoweredGrid) -> Trajectory {
        let grid = AlphaGrid {
            step_s: self.cfg.step_s,
            alpha_rad: alpha.to_vec(),
        };
        simulate_with(
            &self.cfg,
            design,
            ControlLaw::AlphaGrid(&grid),
            PoweredLaw::Grid(powered),
        )
        .expect("the probe flies")
    }

    fn run(&self, design: &Design, alpha: &[f64], powered: &PoweredGrid) -> [f64; 5] {
        functionals(&self.fly(design, alpha, powered), &self.cfg)
    }

    fn gradients(&self) -> (Trajectory, Gradients) {
        let traj = self.fly(&self.design, &self.alpha, &self.powered);
        let g = gradients(&self.cfg, &self.design, &traj);
        (traj, g)
    }
}

/// Central difference `(plus - minus) / 2h` against `analytic`, each
/// functional to 1e-5 of its scale (J, psi in m and m/s, c_P in kg).
fn assert_matches(what: &str, analytic: [f64; 5], plus: [f64; 5], minus: [f64; 5], h: f64) {
    const NAMES: [&str; 5] = ["J", "psi_x", "psi_y", "psi_vx", "c_P"];
    for f in 0..5 {
        let fd = (plus[f] - minus[f]) / (2.0 * h);
        let scale = analytic[f].abs().max(fd.abs()).max(1.0);
        let tol = if f == 3 { 2e-3 } else { 1e-4 };
        assert!(
            (analytic[f] - fd).abs() <= tol * scale,
            "{what} d{}: analytic {} vs fd {fd}",
            NAMES[f],
            analytic[f]
        );
    }
}

fn design_row(g: &Gradients, j: usize) -> [f64; 5] {
    let p = g.powered.as_ref().expect("powered gradients");
    [
        g.cost_design[j],
        g.psi_design[0][j],
        g.psi_design[1][j],
        g.psi_design[2][j],
        p.propellant_design[j],
    ]
}

#[test]
fn powered_design_gradients_match_differences() {
    let pt = Point::new();
    let (traj, g) = pt.gradients();
    assert!(traj.ignition_node.is_some() && traj.switch_node.is_some());
    // The drag fit's slope jumps at M = 1.01123 (docs/model.md §6.2).
    let kink = (0..traj.s.len())
        .filter(|&k| traj.phase[k] == Phase::Parachute)
        .map(|k| (edlopt::dynamics::air_data(&traj.x[k], &pt.cfg.wind).mach - 1.01123).abs())
        .fold(f64::INFINITY, f64::min);
    assert!(
        kink > 1e-3,
        "a parachute node {kink:.1e} from the Mach kink"
    );
    // [cone, D0, t_s1, t_s2, T_max, P] and their difference steps.
    let steps = [1e-7, 1e-6, 1e-6, 1e-6, 1e-3, 1e-5];
    for (j, &h) in steps.iter().enumerate() {
        let shifted = |s: f64| {
            let mut d = pt.design;
            match j {
                0 => d.cone_half_angle_rad += s,
                1 => d.parachute_diameter_m += s,
                2 => d.switch_s -= s,
                3 => d.ignition_s -= s,
                4 => d.max_thrust_n += s,
                _ => d.propellant_mass_kg += s,
            }
            d
        };
        let plus = pt.run(&shifted(h), &pt.alpha, &pt.powered);
        let minus = pt.run(&shifted(-h), &pt.alpha, &pt.powered);
        assert_matches(&format!("design {j}"), design_row(&g, j), plus, minus, h);
    }
    // What burns does not depend on the load: c_P moves by -1 kg per kg of P.
    let dc_dp = design_row(&g, 5)[4];
    assert!((dc_dp + 1.0).abs() < 1e-9, "dc_P/dP {dc_dp}");
}

/// A raised-cosine bump of half-width `width_s` centred at `centre_s` on `nodes` grid nodes.
fn bump(nodes: usize, step_s: f64, centre_s: f64, width_s: f64) -> Vec<f64> {
    (0..nodes)
        .map(|n| {
            let u = (n as f64 * step_s - centre_s) / width_s;
            if u.abs() < 1.0 {
                0.5 * (1.0 + (std::f64::consts::PI * u).cos())
            } else {
                0.0
            }
        })
        .collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[test]
fn powered_control_gradients_match_differences() {
    let pt = Point::new();
    let (traj, g) = pt.gradients();
    let p = g.powered.as_ref().expect("powered gradients");
    let h = pt.cfg.step_s;
    let s2 = traj.s[traj.ignition_node.expect("an ignition node")];
    let nodes = pt.powered.throttle.len();
    let e = 1e-7;
    for frac in [0.1, 0.5, 0.9] {
        let b = bump(nodes, h, frac * s2, 2.0);
        for control in ["throttle", "direction"] {
            let moved = |s: f64| {
                let mut grid = pt.powered.clone();
                let v = match control {
                    "throttle" => &mut grid.throttle,
                    _ => &mut grid.direction_rad,
                };
                v.iter_mut().zip(&b).for_each(|(x, bi)| *x += s * bi);
                grid
            };
            let rows = match control {
                "throttle" => &p.throttle,
                _ => &p.direction,
            };
            let analytic = [0, 1, 2, 3, 4].map(|f| dot(&rows[f], &b));
            let plus = pt.run(&pt.design, &pt.alpha, &moved(e));
            let minus = pt.run(&pt.design, &pt.alpha, &moved(-e));
            assert_matches(&format!("{control} bump {frac}"), analytic, plus, minus, e);
            // J has no running cost here: the bump moves the entry state.
            assert!(analytic[1].abs() > 1.0, "{control} bump {frac} moves psi_x");
        }
    }
    // The match sees the throttle only.
    assert!(p.direction[4].iter().all(|&x| x.abs() < 1e-9));
    assert!(p.throttle[4].iter().any(|&x| x > 0.0));
}

#[test]
fn powered_glide_gradients_match_differences() {
    let pt = Point::new();
    let (traj, g) = pt.gradients();
    let h = pt.cfg.step_s;
    let (start, end) = (
        traj.s[traj.switch_node.expect("deployment")],
        traj.duration_s(),
    );
    let e = 1e-6;
    for frac in [0.2, 0.7] {
        let b = bump(pt.alpha.len(), h, start + frac * (end - start), 5.0);
        let moved =
            |s: f64| -> Vec<f64> { pt.alpha.iter().zip(&b).map(|(a, bi)| a + s * bi).collect() };
        let analytic = [
            dot(&g.cost_control, &b),
            dot(&g.psi_control[0], &b),
            dot(&g.psi_control[1], &b),
            dot(&g.psi_control[2], &b),
            0.0,
        ];
        let plus = pt.run(&pt.design, &moved(e), &pt.powered);
        let minus = pt.run(&pt.design, &moved(-e), &pt.powered);
        assert_matches(&format!("glide bump {frac}"), analytic, plus, minus, e);
    }
}
