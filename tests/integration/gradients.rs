//! Every analytic partial derivative against central finite differences
//! (docs/algorithm.md §3).

use edlopt::adjoint::{constraint_partials, cutoff_partials, gradients, point_partials};
use edlopt::case::{Case, WindDirection, WindProfile, WindSpec};
use edlopt::dynamics::{PathQuantity, Phase};
use edlopt::model::wind::Wind;
use edlopt::model::{aero, atmosphere};
use edlopt::simulator::{
    AlphaGrid, AlphaSchedule, ControlLaw, Design, PathMultipliers, PitchHistory, SimConfig,
    Trajectory, simulate,
};

/// A small deterministic generator (xorshift64*), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

fn case(name: &str) -> Case {
    let path = format!("{}/examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Case::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Too close to a kink of a fit for a difference step to straddle it?
fn near_kink(y: f64, mach: Option<f64>) -> bool {
    let joins = [
        atmosphere::DENSITY_JOIN_LOW_M,
        atmosphere::DENSITY_JOIN_HIGH_M,
        4_000.0,
        70_000.0,
        35_000.0,
    ];
    joins.iter().any(|j| (y - j).abs() < 1.0)
        || mach.is_some_and(|m| [0.80563, 1.01123].iter().any(|j| (m - j).abs() < 1e-4))
}

fn assert_close(what: &str, analytic: f64, fd: f64, scale: f64) {
    let tol = 1e-6 * scale.max(analytic.abs()) + 1e-9;
    assert!(
        (analytic - fd).abs() <= tol,
        "{what}: analytic {analytic:e} vs fd {fd:e} (scale {scale:e})"
    );
}

#[test]
fn point_partials_match_central_differences_across_the_envelope() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let profiles = [
        WindProfile::None,
        WindProfile::LeastExtreme,
        WindProfile::MedianOscillatory,
        WindProfile::MostExtreme,
    ];
    let mut base = case("glide_parachute_qmax600");
    base.constraints.q_max_parachute_pa = Some(300.0);
    let mut checked = [0usize; 2];
    let mut mach_branches = [0usize; 3];
    for i in 0..4000 {
        let mut c = base.clone();
        c.wind = WindSpec {
            profile: profiles[i % 4],
            scale: rng.uniform(0.0, 1.0),
            direction: if i % 8 < 4 {
                WindDirection::Head
            } else {
                WindDirection::Tail
            },
        };
        c.constraints.alpha_max_deg = rng.uniform(20.0, 90.0);
        let cfg = SimConfig::from_case(&c);
        let phase = if i % 2 == 0 {
            Phase::Glide
        } else {
            Phase::Parachute
        };
        let y = rng.uniform(500.0, 99_000.0);
        let speed = match phase {
            Phase::Glide => rng.uniform(100.0, 900.0),
            Phase::Parachute | Phase::Powered => rng.uniform(25.0, 600.0),
        };
        let gamma = rng.uniform(-1.4, 0.3);
        let x = [
            rng.uniform(0.0, 1e5),
            y,
            speed * gamma.cos(),
            speed * gamma.sin(),
        ];
        let air = edlopt::dynamics::air_data(&x, &cfg.wind);
        let alpha = rng.uniform(-90f64.to_radians(), 90f64.to_radians());
        let theta = alpha + air.flight_path_angle_rad;
        let cone = rng.uniform(10f64, 40.0).to_radians();
        let diameter = rng.uniform(2.0, 25.0);
        if phase == Phase::Parachute {
            if !aero::parachute_mach_in_range(air.mach) || air.mach > 2.5 {
                continue;
            }
            mach_branches[if air.mach <= 0.80563 {
                0
            } else if air.mach <= 1.01123 {
                1
            } else {
                2
            }] += 1;
        }
        if near_kink(y, (phase == Phase::Parachute).then_some(air.mach)) {
            continue;
        }
        checked[i % 2] += 1;
        let p = point_partials(&cfg, phase, &x, theta, cone, diameter);
        let eval =
            |x: &[f64; 4], th: f64, d: f64, d0: f64| point_partials(&cfg, phase, x, th, d, d0);
        let f_scale = p.f.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        // f_x and L_x
        for j in 0..4 {
            let h = 1e-6 * x[j].abs().max(1.0);
            let (mut xp, mut xm) = (x, x);
            xp[j] += h;
            xm[j] -= h;
            let (a, b) = (
                eval(&xp, theta, cone, diameter),
                eval(&xm, theta, cone, diameter),
            );
            for r in 0..4 {
                let fd = (a.f[r] - b.f[r]) / (2.0 * h);
                assert_close(
                    &format!("f_x[{r}][{j}] {phase:?} case {i}"),
                    p.f_x[r][j],
                    fd,
                    f_scale / x[j].abs().max(1.0),
                );
            }
            // Richardson on the running cost: the cubic rounding of a bound's
            // penalty (dynamics::Q_BOUND_ROUNDING_PA) has a third derivative
            // K / delta that a plain central difference at this step resolves
            // only to ~1e-8; (4 D(h/2) - D(h)) / 3 removes the h^2 term.
            let (mut xp2, mut xm2) = (x, x);
            xp2[j] += h / 2.0;
            xm2[j] -= h / 2.0;
            let half =
                (eval(&xp2, theta, cone, diameter).l - eval(&xm2, theta, cone, diameter).l) / h;
            let fd = (4.0 * half - (a.l - b.l) / (2.0 * h)) / 3.0;
            assert_close(
                &format!("L_x[{j}] {phase:?} case {i}"),
                p.l_x[j],
                fd,
                p.l.abs().max(1.0) / x[j].abs().max(1.0),
            );
        }
        // f_u, L_u
        let h = 1e-7;
        let (a, b) = (
            eval(&x, theta + h, cone, diameter),
            eval(&x, theta - h, cone, diameter),
        );
        for r in 0..4 {
            assert_close(
                &format!("f_u[{r}] case {i}"),
                p.f_u[r],
                (a.f[r] - b.f[r]) / (2.0 * h),
                f_scale,
            );
        }
        assert_close(
            &format!("L_u case {i}"),
            p.l_u,
            (a.l - b.l) / (2.0 * h),
            p.l.abs().max(1.0),
        );
        // f_p, mass_p (the derivatives of masses, areas and lander diameter ride along)
        for (j, h) in [(0usize, 1e-7), (1, 1e-6)] {
            let (a, b) = if j == 0 {
                (
                    eval(&x, theta, cone + h, diameter),
                    eval(&x, theta, cone - h, diameter),
                )
            } else {
                (
                    eval(&x, theta, cone, diameter + h),
                    eval(&x, theta, cone, diameter - h),
                )
            };
            for r in 0..4 {
                assert_close(
                    &format!("f_p[{r}][{j}] case {i}"),
                    p.f_p[r][j],
                    (a.f[r] - b.f[r]) / (2.0 * h),
                    f_scale,
                );
            }
            assert_close(
                &format!("mass_p[{j}]"),
                p.mass_p[j],
                (a.mass_kg - b.mass_kg) / (2.0 * h),
                p.mass_kg,
            );
        }
    }
    assert!(checked[0] > 1000 && checked[1] > 300, "{checked:?}");
    assert!(
        mach_branches.iter().all(|&n| n > 50),
        "Mach branches {mach_branches:?}"
    );
}

#[test]
fn cutoff_and_constraint_partials() {
    let entry = [22_622.0, 33_428.0, 777.84, -181.95];
    let x = [50_000.0, 20_000.0, 500.0, -150.0];
    let o = cutoff_partials(&x, &entry);
    let omega = |x: &[f64; 4]| edlopt::dynamics::energy_cutoff(x, &entry);
    for j in 0..4 {
        let (mut a, mut b) = (x, x);
        a[j] += 1e-3;
        b[j] -= 1e-3;
        assert_close("Omega_x", o[j], (omega(&a) - omega(&b)) / 2e-3, 10.0);
    }
    let p = constraint_partials(&x, &entry);
    assert_eq!(
        p,
        [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0]
        ]
    );
}

/// Which grid control the trajectory flies: the gradients are with respect to its nodes.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Law {
    Pitch,
    /// The optimiser's: alpha nodes, theta = alpha + gamma_f(x).
    AlphaGrid,
}

fn fly(cfg: &SimConfig, design: &Design, law: Law, nodes: &[f64]) -> Trajectory {
    let pitch = PitchHistory {
        step_s: cfg.step_s,
        theta_rad: nodes.to_vec(),
    };
    let grid = AlphaGrid {
        step_s: cfg.step_s,
        alpha_rad: nodes.to_vec(),
    };
    let control = match law {
        Law::Pitch => ControlLaw::Pitch(&pitch),
        Law::AlphaGrid => ControlLaw::AlphaGrid(&grid),
    };
    simulate(cfg, design, control).unwrap()
}

/// Simulate `design` with the control nodes; (J, psi).
fn run(cfg: &SimConfig, design: &Design, law: Law, nodes: &[f64]) -> (f64, [f64; 3]) {
    let t = fly(cfg, design, law, nodes);
    (t.cost(), t.psi(&cfg.entry))
}

/// Trajectory gradients (the backward sweep) against central differences of
/// re-simulated J and psi, for parameters and pitch bumps. The adjoint is that
/// of the discrete RK4 map, so agreement is limited by round-off in the
/// differences only: with steps of 1e-6 relative it is ~1e-5 of each row's
/// scale (psi values reach 1e5 m; their round-off is ~1e-10 m).
fn check_trajectory_gradients(
    case_name: &str,
    q_bound: Option<f64>,
    wind: Option<WindSpec>,
    law: Law,
) {
    check_trajectory_gradients_at(case_name, q_bound, wind, law, (15.0, None), None);
}

/// The same with parachute diameter (m) and integration step (s; the case's default if `None`).
fn check_trajectory_gradients_at(
    case_name: &str,
    q_bound: Option<f64>,
    wind: Option<WindSpec>,
    law: Law,
    (d0, step_s): (f64, Option<f64>),
    multipliers: Option<PathMultipliers>,
) {
    let mut c = case(case_name);
    if step_s.is_some() {
        c.solver.step_s = step_s;
    }
    if q_bound.is_some() {
        c.constraints.q_max_pa = q_bound;
    }
    if let Some(w) = wind {
        c.wind = w;
    }
    check_case_gradients(c, case_name, law, (d0, REFERENCE_SWITCH_S), multipliers);
}

/// [`check_trajectory_gradients_at`] on a given case, labelled `case_name`.
fn check_case_gradients(
    c: Case,
    case_name: &str,
    law: Law,
    (d0, switch_s): (f64, f64),
    multipliers: Option<PathMultipliers>,
) {
    let mut cfg = SimConfig::from_case(&c);
    cfg.path_multipliers = multipliers;
    let design = Design {
        switch_s,
        ..reference_design(d0)
    };
    let alpha = reference_alpha();
    let first = simulate(&cfg, &design, ControlLaw::Alpha(&alpha)).unwrap();
    let control: Vec<f64> = match law {
        Law::Pitch => first.pitch.theta_rad.clone(),
        Law::AlphaGrid => (0..first.pitch.theta_rad.len())
            .map(|n| alpha.at_time(-(n as f64) * cfg.step_s))
            .collect(),
    };
    let traj = fly(&cfg, &design, law, &control);
    // The parachute drag fit's slope jumps at M = 1.01123 (docs/model.md §6.2).
    // The step across it is split on the join (tests/integration/drag_fit_joins.rs), so
    // the map is smooth there; a node on the join itself, where the split
    // moves from one step to the next, is kept out of these checks.
    let kink = (0..traj.s.len())
        .filter(|&k| traj.phase[k] == edlopt::dynamics::Phase::Parachute)
        .map(|k| (edlopt::dynamics::air_data(&traj.x[k], &cfg.wind).mach - 1.01123).abs())
        .fold(f64::INFINITY, f64::min);
    assert!(
        kink > 1e-3,
        "{case_name}: a parachute node {kink:.1e} from the Mach kink"
    );
    // The check means something only if both sides of every hinge are flown.
    for quantity in PathQuantity::ALL {
        let values = traj.path_values(&cfg, quantity);
        for phase in [Phase::Glide, Phase::Parachute] {
            let Some(bound) = cfg.bounds.path.get(quantity, phase) else {
                continue;
            };
            let shift = cfg.path_multipliers.as_ref().map_or(0.0, |m| {
                m.lambdas(quantity, phase)
                    .iter()
                    .fold(0.0f64, |a, l| a.max(*l))
                    / m.rho_of(quantity)
            });
            let ks = (0..traj.s.len()).filter(|&k| traj.phase[k] == phase);
            let above = ks
                .clone()
                .filter(|&k| values[k] > bound.max - shift)
                .count();
            let below = ks.filter(|&k| values[k] < bound.max - shift).count();
            assert!(
                above > 0 && below > 0,
                "{case_name} {quantity:?} {phase:?}: {above} above, {below} below"
            );
        }
    }
    let g = gradients(&cfg, &design, &traj);
    let coupled = c.problem == edlopt::case::Problem::GlideParachute;
    let params: &[(usize, f64)] = if coupled {
        &[(0, 1e-7), (1, 1e-6), (2, 1e-6)]
    } else {
        &[(0, 1e-7)]
    };
    for &(j, h) in params {
        let shift = |d: &Design, s: f64| {
            let mut d = *d;
            match j {
                0 => d.cone_half_angle_rad += s,
                1 => d.parachute_diameter_m += s,
                _ => d.switch_s -= s, // t_s1 = -s1
            }
            d
        };
        let (jp, pp) = run(&cfg, &shift(&design, h), law, &control);
        let (jm, pm) = run(&cfg, &shift(&design, -h), law, &control);
        let fd_j = (jp - jm) / (2.0 * h);
        assert!(
            (g.cost_design[j] - fd_j).abs() <= 1e-5 * fd_j.abs().max(1.0),
            "{case_name} dJ/dp{j}: {} vs {fd_j}",
            g.cost_design[j]
        );
        for i in 0..3 {
            let fd = (pp[i] - pm[i]) / (2.0 * h);
            let scale = g.psi_design[i][j].abs().max(fd.abs()).max(1.0);
            let tol = if i == 2 { 2e-3 } else { 1e-4 };
            assert!(
                (g.psi_design[i][j] - fd).abs() <= tol * scale,
                "{case_name} dpsi{i}/dp{j}: {} vs {fd}",
                g.psi_design[i][j]
            );
        }
    }
    // Smooth control bumps (a raised cosine over ~10 s) at several places in the glide.
    let nodes = control.len();
    let (start, end) = (
        traj.switch_node.map_or(0.0, |k| traj.s[k]),
        traj.duration_s(),
    );
    for frac in [0.05, 0.3, 0.6, 0.9] {
        let centre = start + frac * (end - start);
        let bump: Vec<f64> = (0..nodes)
            .map(|n| {
                let u = (n as f64 * cfg.step_s - centre) / 5.0;
                if u.abs() < 1.0 {
                    0.5 * (1.0 + (std::f64::consts::PI * u).cos())
                } else {
                    0.0
                }
            })
            .collect();
        let e = 1e-6;
        let moved =
            |s: f64| -> Vec<f64> { control.iter().zip(&bump).map(|(t, b)| t + s * b).collect() };
        let (jp, pp) = run(&cfg, &design, law, &moved(e));
        let (jm, pm) = run(&cfg, &design, law, &moved(-e));
        let pred_j: f64 = g.cost_control.iter().zip(&bump).map(|(a, b)| a * b).sum();
        let fd_j = (jp - jm) / (2.0 * e);
        assert!(
            (pred_j - fd_j).abs() <= 1e-5 * fd_j.abs().max(1.0),
            "{case_name} bump {frac}: dJ {pred_j} vs {fd_j}"
        );
        for i in 0..3 {
            let pred: f64 = g.psi_control[i].iter().zip(&bump).map(|(a, b)| a * b).sum();
            let fd = (pp[i] - pm[i]) / (2.0 * e);
            let tol = if i == 2 { 2e-3 } else { 1e-4 };
            assert!(
                (pred - fd).abs() <= tol * pred.abs().max(fd.abs()).max(1.0),
                "{case_name} bump {frac}: dpsi{i} {pred} vs {fd}"
            );
        }
    }
}

#[test]
fn glide_gradients_match_differences() {
    check_trajectory_gradients("glide_baseline", None, None, Law::Pitch);
}

#[test]
fn glide_gradients_for_the_alpha_grid_match_differences() {
    check_trajectory_gradients("glide_baseline", None, None, Law::AlphaGrid);
}

#[test]
fn glide_gradients_with_active_q_bound_and_wind() {
    let wind = WindSpec {
        profile: WindProfile::LeastExtreme,
        scale: 1.0,
        direction: WindDirection::Head,
    };
    check_trajectory_gradients("glide_baseline", Some(300.0), Some(wind), Law::Pitch);
    check_trajectory_gradients("glide_baseline", Some(300.0), Some(wind), Law::AlphaGrid);
}

#[test]
fn coupled_gradients_match_differences_including_switch_time() {
    check_trajectory_gradients("glide_parachute_baseline", None, None, Law::Pitch);
    check_trajectory_gradients("glide_parachute_baseline", None, None, Law::AlphaGrid);
}

#[test]
fn coupled_gradients_with_bound_and_head_wind() {
    let wind = WindSpec {
        profile: WindProfile::LeastExtreme,
        scale: 0.2,
        direction: WindDirection::Head,
    };
    // D0 15 m would put a parachute node 5e-4 from the drag fit's kink at M
    // 1.01123 (at h = 0.025 s, D0 14.7 m one 9e-4 from it): D0 14.7 m at 0.05 s keeps clear.
    check_trajectory_gradients_at(
        "glide_parachute_qmax600",
        None,
        Some(wind),
        Law::Pitch,
        (14.7, Some(0.05)),
        None,
    );
    check_trajectory_gradients_at(
        "glide_parachute_qmax600",
        None,
        Some(wind),
        Law::AlphaGrid,
        (14.7, Some(0.05)),
        None,
    );
}

/// The design and alpha schedule every gradient check flies.
fn reference_design(d0: f64) -> Design {
    Design {
        cone_half_angle_rad: 21f64.to_radians(),
        parachute_diameter_m: d0,
        switch_s: REFERENCE_SWITCH_S,
        ..Design::default()
    }
}

/// Switch time of the reference design, as s1 = -t_s1 (s).
const REFERENCE_SWITCH_S: f64 = 23.3;

fn reference_alpha() -> AlphaSchedule {
    AlphaSchedule {
        points: vec![
            (-150.0, 35f64.to_radians()),
            (-60.0, 5f64.to_radians()),
            (0.0, 15f64.to_radians()),
        ],
    }
}

/// Multipliers of the Q bounds that vary from interval to interval
/// (kg / (Pa s)), zero on some.
fn varied_multipliers(rho: f64) -> PathMultipliers {
    let mut m = PathMultipliers {
        rho: [0.0; PathQuantity::COUNT],
        rounding: [0.0; PathQuantity::COUNT],
        lambda: Default::default(),
    };
    vary(&mut m, PathQuantity::DynamicPressure, rho, 1.0);
    m
}

/// Give `quantity` varied multipliers: rho, rounding and lambda are the Q
/// test's scaled by `scale` (a bound `scale` times a Q bound's size), so the
/// threshold shifts by the same share of the bound.
fn vary(m: &mut PathMultipliers, quantity: PathQuantity, rho_q: f64, scale: f64) {
    let lambda = |phase: f64| -> Vec<f64> {
        (0..20_000)
            .map(|n| (0.02 / scale * ((n as f64) * 0.37 + phase).sin()).max(0.0))
            .collect()
    };
    let i = quantity.index();
    m.rho[i] = rho_q / (scale * scale);
    m.rounding[i] = 0.5 * scale;
    m.lambda[i] = [lambda(0.0), lambda(1.0), Vec::new()];
}

/// The peak heat rate and load of each phase the reference design and
/// alpha schedule fly on `c`, without bounds.
fn reference_peaks(c: &Case, d0: f64) -> [[f64; 2]; 2] {
    let cfg = SimConfig::from_case(c);
    let traj = simulate(
        &cfg,
        &reference_design(d0),
        ControlLaw::Alpha(&reference_alpha()),
    )
    .unwrap();
    [PathQuantity::HeatRate, PathQuantity::Load].map(|q| {
        let v = traj.path_values(&cfg, q);
        [Phase::Glide, Phase::Parachute].map(|p| {
            (0..v.len())
                .filter(|&k| traj.phase[k] == p)
                .map(|k| v[k])
                .fold(0.0, f64::max)
        })
    })
}

/// The heat-rate and load penalties (thesis-style weights) in the glide:
/// their terms' partials in state, control and design (the load's through
/// the mass and the aeroshell area).
#[test]
fn glide_gradients_with_heat_rate_and_load_penalties() {
    let mut c = case("glide_baseline");
    let [heat, load] = reference_peaks(&c, 15.0);
    c.constraints.heat_rate_max_w_m2 = Some(0.8 * heat[0]);
    c.constraints.load_max_g = Some(0.8 * load[0]);
    for law in [Law::Pitch, Law::AlphaGrid] {
        check_case_gradients(
            c.clone(),
            "glide, heat + load penalties",
            law,
            (15.0, REFERENCE_SWITCH_S),
            None,
        );
    }
}

/// All three path bounds in both phases under an augmented Lagrangian with
/// varied multipliers.
#[test]
fn coupled_gradients_with_every_path_bound_under_the_augmented_lagrangian() {
    let mut c = case("glide_parachute_qmax600");
    c.solver.step_s = Some(0.05);
    c.wind = WindSpec {
        profile: WindProfile::LeastExtreme,
        scale: 0.2,
        direction: WindDirection::Head,
    };
    c.constraints.q_max_parachute_pa = Some(150.0);
    let [heat, load] = reference_peaks(&c, 14.7);
    let c2 = &mut c.constraints;
    c2.heat_rate_max_w_m2 = Some(0.8 * heat[0]);
    c2.heat_rate_max_parachute_w_m2 = Some(0.8 * heat[1]);
    c2.load_max_g = Some(0.8 * load[0]);
    c2.load_max_parachute_g = Some(0.8 * load[1]);
    let mut m = varied_multipliers(0.05);
    vary(&mut m, PathQuantity::HeatRate, 0.05, heat[0] / 600.0);
    vary(&mut m, PathQuantity::Load, 0.05, load[0] / 600.0);
    check_case_gradients(
        c,
        "coupled, AL every bound",
        Law::AlphaGrid,
        (14.7, REFERENCE_SWITCH_S),
        Some(m),
    );
}

#[test]
fn glide_gradients_under_the_augmented_lagrangian() {
    // A bound the trajectory crosses, and one a shifted threshold still sees.
    for q in [300.0, 1200.0] {
        check_trajectory_gradients_at(
            "glide_baseline",
            Some(q),
            None,
            Law::AlphaGrid,
            (15.0, None),
            Some(varied_multipliers(0.05)),
        );
    }
}

#[test]
fn coupled_gradients_under_the_augmented_lagrangian_both_phases() {
    let mut c = case("glide_parachute_qmax600");
    c.constraints.q_max_parachute_pa = Some(150.0);
    c.solver.step_s = Some(0.05);
    c.wind = WindSpec {
        profile: WindProfile::LeastExtreme,
        scale: 0.2,
        direction: WindDirection::Head,
    };
    check_case_gradients(
        c,
        "coupled, AL both phases",
        Law::AlphaGrid,
        (14.7, REFERENCE_SWITCH_S),
        Some(varied_multipliers(0.05)),
    );
}

#[test]
fn wind_is_seen_by_the_partials() {
    let w = Wind::from_spec(&WindSpec {
        profile: WindProfile::MostExtreme,
        scale: 1.0,
        direction: WindDirection::Head,
    });
    assert!(w.speed_mps(3_000.0) < -80.0);
}

/// The aeroshell carried through the parachute phase (docs/model.md §11):
/// its mass and zero-alpha drag in that phase, so the switch time's
/// gradient loses the mass jump and gains the drag term. D0 28 m deployed
/// 30 s before landing holds the heavier descent in the model (the
/// reference design's 15 m at 23.3 s dives into the ground).
#[test]
fn coupled_gradients_with_the_aeroshell_carried_to_the_landing_state() {
    let mut c = case("glide_parachute_late_jettison");
    c.solver.step_s = Some(0.05);
    for law in [Law::Pitch, Law::AlphaGrid] {
        check_case_gradients(c.clone(), "coupled, late jettison", law, (28.0, 30.0), None);
    }
    c.constraints.q_max_pa = Some(600.0);
    check_case_gradients(
        c,
        "coupled, late jettison, Q bound",
        Law::AlphaGrid,
        (28.0, 30.0),
        Some(varied_multipliers(0.05)),
    );
}
