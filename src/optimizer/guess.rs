//! The first iterate: a warm start's history, the case's own control, or
//! the built-in guess; then the optimiser's control on the grid.

use super::StartPoint;
use super::problem::{Iterate, Problem, Refusal};
use crate::case::{PARACHUTE_DIAMETER_M, Problem as Kind, SWITCH_TIME_S};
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

/// Multiples of the guessed switch time tried, in order, when the case's
/// design guess flies no trajectory: a parachute phase that carries the
/// aeroshell (docs/model.md §11) is three times heavier, and from the
/// thesis' 17 m, -17.7 s every glide guess dived into the ground; with the
/// canopy scaled to 28.9 m, from -26.6 s (1.5x) the late-jettison baseline
/// converges.
/// (1 first: with a scaled canopy, the guessed switch time is tried too.)
const SWITCH_RETRY_FACTORS: [f64; 4] = [1.0, 1.5, 2.0, 1.25];

/// The parachute a carried aeroshell needs, as a multiple of the guessed
/// diameter: the same drag per unit weight at the landing state, so the
/// area grows with the phase's mass (thesis 17 m: 28.9 m).
fn carried_aeroshell_scale(cfg: &SimConfig, design: &Design) -> f64 {
    let v = cfg.vehicle(design.cone_half_angle_rad, design.parachute_diameter_m);
    if !v.aeroshell_in_parachute_phase {
        return 1.0;
    }
    (v.descent_mass_kg / (v.descent_mass_kg - v.aeroshell_mass_kg)).sqrt()
}

/// The designs tried, in order, when the case's own design guess flies no
/// trajectory (coupled problem only, free parameters only): its switch time
/// times [`SWITCH_RETRY_FACTORS`], then, for a carried aeroshell, its
/// parachute scaled by [`carried_aeroshell_scale`] at each of those switch
/// times. A guess that flies is flown as given.
fn retry_designs(prob: &Problem, guessed: &Design) -> Vec<Design> {
    let (case, cfg) = (prob.case, &prob.cfg);
    if cfg.problem != Kind::GlideParachute {
        return Vec::new();
    }
    let switch_factors: &[f64] = if case.design.is_fixed(SWITCH_TIME_S) {
        &[1.0]
    } else {
        &SWITCH_RETRY_FACTORS
    };
    let scale = if case.design.is_fixed(PARACHUTE_DIAMETER_M) {
        1.0
    } else {
        carried_aeroshell_scale(cfg, guessed)
    };
    let at = |d0_scale: f64, f: f64| Design {
        parachute_diameter_m: guessed.parachute_diameter_m * d0_scale,
        switch_s: guessed.switch_s * f,
        ..*guessed
    };
    // The guess itself (1, 1) was flown already.
    let mut out: Vec<Design> = switch_factors
        .iter()
        .filter(|&&f| f != 1.0)
        .map(|&f| at(1.0, f))
        .collect();
    if scale != 1.0 {
        out.extend(switch_factors.iter().map(|&f| at(scale, f)));
    }
    out
}

/// A trajectory of the built-in (or the case's own) control guess for
/// `design`, its parachute first fitted to the model.
fn guess_trajectory(
    prob: &Problem,
    design: &mut Design,
    fit_parachute: bool,
) -> Result<Trajectory, SimError> {
    let (case, cfg) = (prob.case, &prob.cfg);
    if fit_parachute {
        fit_parachute_to_model(cfg, design);
    }
    let alpha = match &case.control {
        Some(c) => AlphaSchedule {
            points: c
                .alpha_deg
                .iter()
                .map(|p| (p[0], p[1].to_radians()))
                .collect(),
        },
        None => {
            let mut coarse = cfg.clone();
            coarse.step_s = cfg.step_s.max(GUESS_STEP_S);
            default_alpha_guess(&coarse, design)
        }
    };
    simulate(cfg, design, ControlLaw::Alpha(&alpha))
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
        Some(Err(_)) => {
            // The warm start's design with the built-in control guess.
            let mut coarse = cfg.clone();
            coarse.step_s = cfg.step_s.max(GUESS_STEP_S);
            let alpha = default_alpha_guess(&coarse, &design);
            simulate(cfg, &design, ControlLaw::Alpha(&alpha))
        }
        None => {
            let free_d0 = !case.design.is_fixed(PARACHUTE_DIAMETER_M);
            let guessed = design;
            let mut traj = guess_trajectory(prob, &mut design, free_d0);
            for retry in retry_designs(prob, &guessed) {
                if traj.is_ok() {
                    break;
                }
                let mut retry = retry;
                if let Ok(t) = guess_trajectory(prob, &mut retry, free_d0) {
                    design = retry;
                    traj = Ok(t);
                }
            }
            traj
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
