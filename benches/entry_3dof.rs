//! The 3-DOF entry's flight and backward sweep (docs/entry_3dof.md §4) on
//! Betts' Shuttle: a 221-node control grid at 10 s, stopped at 80 000 ft.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use edlopt::entry_3dof::{
    Atmosphere, ControlGrid, EntryModel, EntryState, LiftDrag, StopCondition, TerminalField,
    final_state_gradients, fly_grid,
};
use edlopt::model::exponential_atmosphere::ExponentialAtmosphere;
use edlopt::model::lift_drag::PolynomialAero;
use edlopt::model::loads::{FT_M, SLUG_KG, SLUG_PER_FT3_KG_M3};
use edlopt::model::planet::Planet;

fn shuttle() -> EntryModel {
    EntryModel {
        planet: Planet::EARTH.without_rotation(),
        atmosphere: Atmosphere::Exponential(ExponentialAtmosphere {
            rho0_kg_m3: 0.002378 * SLUG_PER_FT3_KG_M3,
            scale_height_m: 23_800.0 * FT_M,
        }),
        lift_drag: LiftDrag::Polynomial {
            coefficients: PolynomialAero {
                lift: vec![-0.20704, 0.029244],
                drag: vec![0.07854, -0.61592e-2, 0.621408e-3],
            },
            reference_area_m2: 2690.0 * FT_M * FT_M,
            mass_kg: 203_000.0 / 32.174 * SLUG_KG,
        },
    }
}

fn entry() -> EntryState<f64> {
    EntryState {
        radius_m: Planet::EARTH.radius_m + 260_000.0 * FT_M,
        longitude_rad: 0.0,
        latitude_rad: 0.0,
        speed_mps: 25_600.0 * FT_M,
        flight_path_rad: (-1f64).to_radians(),
        heading_rad: std::f64::consts::FRAC_PI_2,
    }
}

fn grid() -> ControlGrid {
    let n = 221;
    let t = |k: usize| k as f64 / (n - 1) as f64;
    ControlGrid {
        step_s: 10.0,
        alpha_rad: (0..n)
            .map(|k| (17.0 + 6.0 * (3.0 * t(k)).sin()).to_radians())
            .collect(),
        bank_rad: (0..n).map(|k| (-70.0 + 25.0 * t(k)).to_radians()).collect(),
    }
}

const STOP: StopCondition = StopCondition {
    field: TerminalField::Altitude,
    value: 80_000.0 * FT_M,
};

fn benches(c: &mut Criterion) {
    let (model, g) = (shuttle(), grid());
    let flight = fly_grid(&model, entry(), &g, STOP).expect("the history reaches 80 000 ft");
    c.bench_function("entry_3dof shuttle: flight (221 nodes, 10 s)", |b| {
        b.iter(|| fly_grid(black_box(&model), entry(), black_box(&g), STOP))
    });
    c.bench_function("entry_3dof shuttle: backward sweep", |b| {
        b.iter(|| final_state_gradients(black_box(&model), black_box(&flight), &g, STOP))
    });
}

criterion_group!(all, benches);
criterion_main!(all);
