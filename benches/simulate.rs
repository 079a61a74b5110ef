//! One simulation, one forward+backward sweep (pitch law and the optimiser's
//! alpha grid), and whole solves: glide baseline, glide Qmax 400, coupled baseline.

use std::hint::black_box;
use std::sync::atomic::AtomicBool;

use criterion::{Criterion, criterion_group, criterion_main};
use edlopt::adjoint::{Workspace, gradients_into};
use edlopt::case::Case;
use edlopt::optimizer::{Interrupt, NoObserver, first_guess, solve};
use edlopt::simulator::{AlphaGrid, ControlLaw, Design, PitchHistory, SimConfig, simulate};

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
