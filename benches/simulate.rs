//! One simulation, one forward+backward sweep (pitch law and the optimiser's
//! alpha grid), the backward sweep against its floor (RK4's four right-hand
//! sides with their partials, per step), and whole solves: glide baseline,
//! glide Qmax 400, coupled baseline.

use std::hint::black_box;
use std::sync::atomic::AtomicBool;

use criterion::{Criterion, criterion_group, criterion_main};
use edlopt::adjoint::{Workspace, gradients_into, set_sweep_threads};
use edlopt::case::Case;
use edlopt::dual::{Dual, Scalar};
use edlopt::dynamics::{Attitude, Environment, Phase, rates};
use edlopt::optimizer::{Interrupt, NoObserver, first_guess, solve};
use edlopt::simulator::{
    AlphaGrid, ControlLaw, Design, PitchHistory, SimConfig, Trajectory, VehicleDesign, simulate,
};

/// The glide sweep's dual width: state 0..4, the control's two ends, the cone.
const GLIDE_SLOTS: usize = 7;

/// The floor of a backward sweep's step: the four RK4 right-hand sides in
/// the sweep's duals, at every step's start state (no RK4 combination, no
/// recursion), summed so nothing is optimised away.
fn four_rhs_per_step(cfg: &SimConfig, design: &Design, traj: &Trajectory) -> f64 {
    let cone = Dual::<GLIDE_SLOTS>::var(design.cone_half_angle_rad, 6);
    let p = VehicleDesign::of(design);
    let vehicle = cfg.vehicle(VehicleDesign {
        cone_half_angle_rad: cone,
        parachute_diameter_m: Dual::cst(p.parachute_diameter_m),
        max_thrust_n: Dual::cst(p.max_thrust_n),
        propellant_mass_kg: Dual::cst(p.propellant_mass_kg),
    });
    let env = Environment::new(&vehicle, cone, &cfg.wind, &cfg.bounds);
    let alpha = traj.control_nodes();
    let mut acc = 0.0;
    for (k, x) in traj.x.iter().take(traj.segments.len()).enumerate() {
        let x = [0, 1, 2, 3].map(|i| Dual::<GLIDE_SLOTS>::var(x[i], i));
        let a = Dual::var(alpha[k.min(alpha.len() - 1)], 4);
        for _ in 0..4 {
            let attitude = Attitude::AlphaRad(black_box(a));
            let (dx, dz) = rates(Phase::Glide, black_box(&x), attitude, black_box(&env));
            acc += dx[2].eps[0] + dz.re();
        }
    }
    acc
}

fn baseline() -> Case {
    Case::from_json(include_str!("../examples/glide_baseline.json")).expect("shipped case")
}

fn solve_case(c: &Case) -> u32 {
    solve(
        black_box(c),
        None,
        &mut NoObserver,
        Interrupt::new(&AtomicBool::new(false)),
    )
    .iterations
}

fn benches(c: &mut Criterion) {
    let case = baseline();
    let cfg = SimConfig::from_case(&case);
    let guess = first_guess(&case).expect("first guess");
    let pitch = PitchHistory {
        step_s: cfg.step_s,
        theta_rad: (0..guess.trajectory.t_s.len() + 2)
            .map(|n| {
                let k = n.min(guess.trajectory.theta_deg.len() - 1);
                guess.trajectory.theta_deg[k].to_radians()
            })
            .collect(),
    };
    let design = Design {
        cone_half_angle_rad: 23f64.to_radians(),
        parachute_diameter_m: 17.0,
        switch_s: 17.7,
        ..Default::default()
    };
    let traj = simulate(&cfg, &design, ControlLaw::Pitch(&pitch)).expect("simulates");
    eprintln!(
        "glide baseline at h = {} s: {} RK4 steps",
        cfg.step_s,
        traj.segments.len()
    );
    c.bench_function("simulate glide baseline h=0.1", |b| {
        b.iter(|| simulate(black_box(&cfg), &design, ControlLaw::Pitch(&pitch)).expect("simulates"))
    });
    let mut ws = Workspace::default();
    c.bench_function("forward+backward sweep glide baseline h=0.1", |b| {
        b.iter(|| {
            let t =
                simulate(black_box(&cfg), &design, ControlLaw::Pitch(&pitch)).expect("simulates");
            gradients_into(&cfg, &design, &t, &mut ws).cost_design[0]
        })
    });
    let grid = AlphaGrid {
        step_s: cfg.step_s,
        alpha_rad: (0..pitch.theta_rad.len())
            .map(|k| {
                let k = k.min(guess.trajectory.alpha_deg.len() - 1);
                guess.trajectory.alpha_deg[k].to_radians()
            })
            .collect(),
    };
    c.bench_function(
        "forward+backward sweep glide baseline h=0.1, alpha grid",
        |b| {
            b.iter(|| {
                let t = simulate(black_box(&cfg), &design, ControlLaw::AlphaGrid(&grid))
                    .expect("simulates");
                gradients_into(&cfg, &design, &t, &mut ws).cost_design[0]
            })
        },
    );
    // Per step, one thread: the backward sweep alone against its floor.
    let t = simulate(&cfg, &design, ControlLaw::AlphaGrid(&grid)).expect("simulates");
    set_sweep_threads(1);
    c.bench_function(
        "backward sweep glide baseline h=0.1, alpha grid, 1 thread",
        |b| b.iter(|| gradients_into(black_box(&cfg), &design, &t, &mut ws).cost_design[0]),
    );
    c.bench_function(
        "floor: 4 dual right-hand sides per step, glide baseline h=0.1",
        |b| b.iter(|| four_rhs_per_step(black_box(&cfg), &design, &t)),
    );
    set_sweep_threads(0);
    let qmax400 =
        Case::from_json(include_str!("../examples/glide_qmax400.json")).expect("shipped case");
    let coupled = Case::from_json(include_str!("../examples/glide_parachute_baseline.json"))
        .expect("shipped case");
    let mut group = c.benchmark_group("solve");
    group.sample_size(10);
    group.bench_function("solve glide baseline (defaults)", |b| {
        b.iter(|| solve_case(&case))
    });
    group.bench_function("solve glide Qmax 400 (defaults)", |b| {
        b.iter(|| solve_case(&qmax400))
    });
    group.bench_function("solve coupled baseline (defaults, h=0.025)", |b| {
        b.iter(|| solve_case(&coupled))
    });
    group.finish();
}

criterion_group!(all, benches);
criterion_main!(all);
