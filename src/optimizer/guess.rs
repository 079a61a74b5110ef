//! The first iterate: a warm start's history, the case's own control, or
//! the built-in guess; then the optimiser's control on the grid.

use super::StartPoint;
use super::problem::{Iterate, Problem, Refusal};
use crate::case::PARACHUTE_DIAMETER_M;
use crate::dynamics::{Phase, flight_path_angle_rad};
use crate::simulator::{
    AlphaSchedule, ControlLaw, Design, SimConfig, SimError, Trajectory, simulate,
};

/// The built-in first guess: alpha linear in time from `alpha_landing` at
/// t = 0 to `alpha_entry` at t = -GUESS_SPAN_S (held beyond), the pair picked
/// from a coarse grid as the one whose trajectory misses the entry state least
/// (counting the bound penalties as a miss too).
const GUESS_SPAN_S: f64 = 200.0;
/// The guess search flies 289 trajectories: at the glide step it is 4x
/// cheaper than at the coupled one, and its pick does not depend on the step.
const GUESS_STEP_S: f64 = 0.1;
const GUESS_ALPHAS_DEG: [f64; 17] = [
    -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0,
    60.0, 70.0,
];
/// Scales of the guess search's miss (m, m, m/s) and of its penalty (kg).
const GUESS_MISS_SCALE: [f64; 3] = [1000.0, 1000.0, 10.0];
const GUESS_PENALTY_SCALE_KG: f64 = 10.0;

fn default_alpha_guess(cfg: &SimConfig, design: &Design) -> AlphaSchedule {
    let mut best = (f64::INFINITY, 20.0, 20.0);
    for &a0 in &GUESS_ALPHAS_DEG {
        for &a1 in &GUESS_ALPHAS_DEG {
            let alpha = linear_guess(a0, a1);
            if let Ok(t) = simulate(cfg, design, ControlLaw::Alpha(&alpha)) {
                // A guess that already respects the Q bound spares the cost
                // phase a long descent.
                let miss = super::problem::scaled_norm(&t.psi(&cfg.entry), &GUESS_MISS_SCALE)
                    + t.penalty() / GUESS_PENALTY_SCALE_KG;
                if miss < best.0 && t.max_abs_alpha_rad(&cfg.wind) < cfg.bounds.alpha_max_rad {
                    best = (miss, a0, a1);
                }
            }
        }
    }
    linear_guess(best.1, best.2)
}

fn linear_guess(alpha_landing_deg: f64, alpha_entry_deg: f64) -> AlphaSchedule {
    AlphaSchedule {
        points: vec![
            (-GUESS_SPAN_S, alpha_entry_deg.to_radians()),
            (0.0, alpha_landing_deg.to_radians()),
        ],
    }
}

/// Alpha at every grid node of a flown trajectory, clamped to the alpha box.
/// Nodes the glide does not reach (the parachute phase, beyond the cutoff)
/// take the nearest glide node's value, so moving the switch or the cutoff
/// flies a continuation of the history.
fn alpha_nodes(traj: &Trajectory, cfg: &SimConfig) -> Vec<f64> {
    let h = cfg.step_s;
    let limit = cfg.bounds.alpha_max_rad;
    let theta = &traj.pitch.theta_rad;
    let mut alpha: Vec<Option<f64>> = vec![None; theta.len()];
    for (k, &s) in traj.s.iter().enumerate() {
        let n = (s / h).round();
        if traj.phase[k] != Phase::Glide || (s - n * h).abs() > 1e-6 * h {
            continue;
        }
        if let Some(slot) = alpha.get_mut(n as usize) {
            let gamma = flight_path_angle_rad(&traj.x[k], &cfg.wind);
            *slot = Some((traj.theta_at_node(k, &cfg.wind) - gamma).clamp(-limit, limit));
        }
    }
    let first = alpha.iter().flatten().next().copied().unwrap_or(0.0);
    let mut last = first;
    alpha
        .into_iter()
        .map(|a| {
            last = a.unwrap_or(last);
            last
        })
        .collect()
}

/// Shrink the first guess' parachute until its phase stays inside the drag
/// fit's Mach range (docs/model.md §6.2). The parachute phase has no control, so
/// only the design can mend it: integrated backward from landing, a large
/// canopy's drag raises the speed fast, and a strong head wind raises the air
/// speed further (the thesis' guess, D0 = 17 m, leaves the fit within 6 s of
/// landing in the most extreme head wind, where the thesis' optimum is 2.5 m).
/// Each try costs one parachute phase; at most 20 tries (a factor 0.8 each).
fn fit_parachute_to_model(cfg: &SimConfig, design: &mut Design) {
    let level = AlphaSchedule {
        points: vec![(0.0, 0.0)],
    };
    for _ in 0..20 {
        match simulate(cfg, design, ControlLaw::Alpha(&level)) {
            Err(SimError::MachOutOfModel { .. }) => design.parachute_diameter_m *= 0.8,
            _ => return,
        }
    }
}

/// The design and trajectory to start from; on failure the design that
/// left the model and why.
pub fn first_iterate(
    prob: &Problem,
    start: Option<&StartPoint>,
) -> Result<Iterate, (Design, SimError)> {
    let (case, cfg) = (prob.case, &prob.cfg);
    let d = &case.design;
    let mut design = Design {
        cone_half_angle_rad: d.cone_half_angle_deg.to_radians(),
        parachute_diameter_m: d.parachute_diameter_m,
        switch_s: -d.switch_time_s,
    };
    // A warm start's history, flown with its design; if that leaves the model
    // (backward from landing the coupled problem amplifies a small change of
    // wind into kilometres of altitude), its design with the built-in guess.
    let warm = start.map(|sp| {
        design.cone_half_angle_rad = sp.cone_half_angle_deg.to_radians();
        if let Some(d0) = sp.parachute_diameter_m {
            design.parachute_diameter_m = d0;
        }
        if let Some(ts) = sp.switch_time_s {
            design.switch_s = -ts;
        }
        let mut points: Vec<(f64, f64)> = sp
            .alpha_deg
            .iter()
            .map(|&(t, a)| (t, a.to_radians()))
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        points.dedup_by(|a, b| a.0 == b.0);
        if points.is_empty() {
            points.push((0.0, 0.0));
        }
        simulate(cfg, &design, ControlLaw::Alpha(&AlphaSchedule { points }))
    });
    let traj = match warm {
        Some(Ok(t)) => Ok(t),
        _ => {
            if start.is_none() && !case.design.is_fixed(PARACHUTE_DIAMETER_M) {
                fit_parachute_to_model(cfg, &mut design);
            }
            let alpha = match &case.control {
                Some(c) if start.is_none() => AlphaSchedule {
                    points: c
                        .alpha_deg
                        .iter()
                        .map(|p| (p[0], p[1].to_radians()))
                        .collect(),
                },
                _ => {
                    let mut coarse = cfg.clone();
                    coarse.step_s = cfg.step_s.max(GUESS_STEP_S);
                    default_alpha_guess(&coarse, &design)
                }
            };
            simulate(cfg, &design, ControlLaw::Alpha(&alpha))
        }
    };
    // The optimiser's control: alpha on the grid, inside its box.
    let alpha = traj
        .map(|t| alpha_nodes(&t, cfg))
        .map_err(|e| (design, e))?;
    prob.fly_alpha(design, &alpha).map_err(|r| match r {
        Refusal::Model(e) => (design, e),
        Refusal::NotBetter => (design, SimError::NonFinite { t_s: 0.0 }),
    })
}
