//! The first iterate: a warm start's history, the case's own control, or
//! the built-in guess; then the optimiser's control on the grid.

use super::StartPoint;
use super::problem::{Iterate, Problem, Refusal};
use crate::case::{
    CONE_HALF_ANGLE_DEG, Case, DEFAULT_IGNITION_TIME_S, DEFAULT_MAX_THRUST_N, PARACHUTE_DIAMETER_M,
    SWITCH_TIME_S,
};
use crate::dynamics::{Phase, air_data, flight_path_angle_rad};
use crate::simulator::{
    AlphaSchedule, ControlLaw, Design, PoweredLaw, PoweredSchedule, SimConfig, SimError,
    Trajectory, fly_descent, interpolate, simulate_with,
};

/// Fly a guess: the glide's law, the powered phase's schedule.
fn simulate(
    cfg: &SimConfig,
    design: &Design,
    law: ControlLaw,
    powered: &PoweredSchedule,
) -> Result<Trajectory, SimError> {
    simulate_with(cfg, design, law, PoweredLaw::Schedule(powered))
}

/// The powered phase's first-guess law: the case's `control.throttle` and
/// `control.thrust_direction_deg`, each defaulting to the built-in guess's
/// (0.6, against the air-relative velocity).
fn powered_schedule(case: &Case, cfg: &SimConfig) -> PoweredSchedule {
    let mut s = PoweredSchedule::first_guess(cfg);
    if let Some(c) = &case.control {
        if !c.throttle.is_empty() {
            s.throttle = c.throttle.iter().map(|p| (p[0], p[1])).collect();
        }
        if !c.thrust_direction_deg.is_empty() {
            let points = c.thrust_direction_deg.iter();
            s.direction_rad = points.map(|p| (p[0], p[1].to_radians())).collect();
        }
    }
    s
}

/// The built-in throttle guess's range and bisection steps.
const THROTTLE_GUESS_RANGE: (f64, f64) = (0.05, 1.0);
const THROTTLE_GUESS_BISECTIONS: usize = 20;

/// The Mach number at parachute deployment the built-in powered guess aims
/// for: a fast deployment, which the glide can fly backward from (the IPOPT
/// optimum of the shipped example deploys at Mach 1.13; from a settled,
/// terminal-speed deployment at Mach 0.2-0.3 every glide guess flew,
/// backward, into the ground).
const DEPLOYMENT_MACH_GUESS: f64 = 1.4;

/// Pick the built-in guess's constant throttle so that the parachute phase,
/// flown backward from ignition to the guessed deployment, deploys at
/// [`DEPLOYMENT_MACH_GUESS`]. Integrated backward from landing a parachute
/// phase is unstable: from a state slower than a settled descent its speed
/// falls to the drag fit's Mach 0.1 within tens of seconds, from a faster
/// one it rises to Mach 2.6 (measured on the shipped example: 0.6 left the
/// fit at both ends). The throttle sets the ignition speed (more thrust,
/// faster before the burn), so the deployment Mach rises with it:
/// bisection, a throttle that leaves the fit or the ground counted as too
/// slow or too fast by where it left.
///
/// With `match_propellant`, each throttle tried loads the propellant it
/// burns (the parachute phase carries it: a guess fitted at another load
/// left the fit).
fn fit_throttle_to_parachute(
    cfg: &SimConfig,
    design: &mut Design,
    schedule: &mut PoweredSchedule,
    match_propellant: bool,
) {
    let loaded = |u: f64| -> (PoweredSchedule, Design) {
        let law = PoweredSchedule {
            throttle: vec![(0.0, u)],
            direction_rad: schedule.direction_rad.clone(),
        };
        let mut d = *design;
        if match_propellant {
            d.propellant_mass_kg = scheduled_burn_kg(cfg, &law, &d);
        }
        (law, d)
    };
    // (too slow, flies through)
    let too_slow = |u: f64| -> (bool, bool) {
        let (law, design) = loaded(u);
        match fly_descent(cfg, &design, &law) {
            Ok(x) => (air_data(&x, &cfg.wind).mach < DEPLOYMENT_MACH_GUESS, true),
            Err(SimError::MachOutOfModel { mach, .. }) => (mach < 1.0, false),
            // Backward into the ground: a throttle too weak to hold the lander up.
            Err(SimError::AltitudeOutOfModel { y_m, .. }) => (y_m < 0.0, false),
            Err(_) => (false, false),
        }
    };
    let (mut lo, mut hi) = THROTTLE_GUESS_RANGE;
    let mut best = None;
    for _ in 0..THROTTLE_GUESS_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        let (slow, flies) = too_slow(mid);
        if flies {
            best = Some(mid);
        }
        if slow {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let Some(best) = best else {
        return;
    };
    tracing::debug!(
        throttle = best,
        "first-guess throttle fitted to the parachute"
    );
    (*schedule, *design) = loaded(best);
}

/// A warm start's powered law, or `fallback` where it has none.
fn started_schedule(sp: &StartPoint, fallback: PoweredSchedule) -> PoweredSchedule {
    let sorted = |points: &[(f64, f64)], scale: f64| {
        let mut p: Vec<(f64, f64)> = points.iter().map(|&(t, v)| (t, v * scale)).collect();
        p.sort_by(|a, b| a.0.total_cmp(&b.0));
        p.dedup_by(|a, b| a.0 == b.0);
        p
    };
    PoweredSchedule {
        throttle: if sp.throttle.is_empty() {
            fallback.throttle
        } else {
            sorted(&sp.throttle, 1.0)
        },
        direction_rad: if sp.thrust_direction_deg.is_empty() {
            fallback.direction_rad
        } else {
            sorted(&sp.thrust_direction_deg, 1f64.to_radians())
        },
    }
}

/// The propellant (kg) a schedule's throttle burns between ignition and
/// touchdown at full thrust `T_max`: `T_max / (Isp g0) integral u dt`
/// (trapezoids on 1000 intervals; the first flight then matches it exactly).
fn scheduled_burn_kg(cfg: &SimConfig, schedule: &PoweredSchedule, design: &Design) -> f64 {
    let n = 1000;
    let dt = design.ignition_s / n as f64;
    let u = |k: usize| interpolate(&schedule.throttle, -(k as f64) * dt).clamp(0.0, 1.0);
    let integral: f64 = (0..n).map(|k| 0.5 * (u(k) + u(k + 1)) * dt).sum();
    let exhaust = crate::model::propulsion::exhaust_speed_mps(cfg.vehicle.engine_isp_s);
    design.max_thrust_n * integral / exhaust
}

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

fn default_alpha_guess(
    cfg: &SimConfig,
    design: &Design,
    powered: &PoweredSchedule,
) -> AlphaSchedule {
    let mut best = (f64::INFINITY, 20.0, 20.0);
    for &a0 in &GUESS_ALPHAS_DEG {
        for &a1 in &GUESS_ALPHAS_DEG {
            let alpha = linear_guess(a0, a1);
            if let Ok(t) = simulate(cfg, design, ControlLaw::Alpha(&alpha), powered) {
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
fn fit_parachute_to_model(cfg: &SimConfig, design: &mut Design, powered: &PoweredSchedule) {
    let level = AlphaSchedule {
        points: vec![(0.0, 0.0)],
    };
    for _ in 0..20 {
        match simulate(cfg, design, ControlLaw::Alpha(&level), powered) {
            // Too fast: a smaller canopy. (Too slow, below Mach 0.1, a
            // smaller canopy would only make it worse.)
            Err(SimError::MachOutOfModel { mach, .. }) if mach > 1.0 => {
                design.parachute_diameter_m *= 0.8
            }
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
    let v = cfg.vehicle_of(design);
    if !v.aeroshell_in_parachute_phase {
        return 1.0;
    }
    (v.descent_mass_kg / (v.descent_mass_kg - v.aeroshell_mass_kg)).sqrt()
}

/// Cone half-angles (deg) tried, in order, when a glide guess flies no
/// trajectory: the thesis' guess, then a spread over the model's range. A
/// slender cone has too little drag to fly any glide guess backward to the
/// entry state (the glide baseline guessed at 3 deg dives below the ground
/// at t = -108 s; from 23 deg it converges to the same optimum).
const CONE_RETRY_DEG: [f64; 5] = [23.0, 15.0, 30.0, 10.0, 45.0];

/// The designs tried, in order, when the case's own design guess flies no
/// trajectory (free parameters only). The glide problem: the cone
/// half-angles of [`CONE_RETRY_DEG`]. The coupled problems: the switch
/// time times [`SWITCH_RETRY_FACTORS`], then, for a carried aeroshell, the
/// parachute scaled by [`carried_aeroshell_scale`] at each of those switch
/// times. A guess that flies is flown as given.
fn retry_designs(prob: &Problem, guessed: &Design) -> Vec<Design> {
    let (case, cfg) = (prob.case, &prob.cfg);
    if !cfg.problem.has_parachute() {
        if case.design.is_fixed(CONE_HALF_ANGLE_DEG) {
            return Vec::new();
        }
        return CONE_RETRY_DEG
            .iter()
            .map(|deg| deg.to_radians())
            .filter(|&rad| (rad - guessed.cone_half_angle_rad).abs() > 1e-9)
            .map(|rad| Design {
                cone_half_angle_rad: rad,
                ..*guessed
            })
            .collect();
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
    fits: Fits,
    schedule: &PoweredSchedule,
) -> Result<Trajectory, SimError> {
    let (case, cfg) = (prob.case, &prob.cfg);
    let mut fitted = schedule.clone();
    let powered = &mut fitted;
    if fits.throttle {
        // The powered problem's descent is fitted by its throttle (the
        // canopy's size matters less to it than the ignition speed).
        fit_throttle_to_parachute(cfg, design, powered, fits.propellant);
    } else {
        if fits.parachute {
            fit_parachute_to_model(cfg, design, powered);
        }
        if fits.propellant {
            design.propellant_mass_kg = scheduled_burn_kg(cfg, powered, design);
        }
    }
    let powered = &*powered;
    let alpha = match &case.control {
        Some(c) if !c.alpha_deg.is_empty() => AlphaSchedule {
            points: c
                .alpha_deg
                .iter()
                .map(|p| (p[0], p[1].to_radians()))
                .collect(),
        },
        _ => {
            let mut coarse = cfg.clone();
            coarse.step_s = cfg.step_s.max(GUESS_STEP_S);
            default_alpha_guess(&coarse, design, powered)
        }
    };
    simulate(cfg, design, ControlLaw::Alpha(&alpha), powered)
}

/// What a built-in first guess fits to the model before flying.
#[derive(Debug, Clone, Copy)]
struct Fits {
    /// The canopy, shrunk until the parachute phase stays under Mach 2.6.
    parachute: bool,
    /// The powered phase's constant throttle, to the parachute phase.
    throttle: bool,
    /// The loaded propellant, to what the throttle burns.
    propellant: bool,
}

/// The design and trajectory to start from; on failure the design that
/// left the model and why.
pub fn first_iterate(
    prob: &Problem,
    start: Option<&StartPoint>,
) -> Result<Iterate, (Design, SimError)> {
    let (case, cfg) = (prob.case, &prob.cfg);
    let d = &case.design;
    let powered = cfg.problem.is_powered();
    let mut design = Design {
        cone_half_angle_rad: d.cone_half_angle_deg.to_radians(),
        parachute_diameter_m: d.parachute_diameter_m,
        switch_s: -d.switch_time_s,
        ..Design::default()
    };
    let mut schedule = powered_schedule(case, cfg);
    let own_throttle = case
        .control
        .as_ref()
        .is_some_and(|c| !c.throttle.is_empty());
    if powered {
        design.ignition_s = -d.ignition_time_s.unwrap_or(DEFAULT_IGNITION_TIME_S);
        design.max_thrust_n = d.max_thrust_n.unwrap_or(DEFAULT_MAX_THRUST_N);
        design.propellant_mass_kg = d
            .propellant_mass_kg
            .unwrap_or_else(|| scheduled_burn_kg(cfg, &schedule, &design));
    }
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
        if powered {
            if let Some(t2) = sp.ignition_time_s {
                design.ignition_s = -t2;
            }
            design.max_thrust_n = sp.max_thrust_n.unwrap_or(design.max_thrust_n);
            design.propellant_mass_kg = sp.propellant_mass_kg.unwrap_or(design.propellant_mass_kg);
            schedule = started_schedule(sp, powered_schedule(case, cfg));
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
        simulate(
            cfg,
            &design,
            ControlLaw::Alpha(&AlphaSchedule { points }),
            &schedule,
        )
    });
    let traj = match warm {
        Some(Ok(t)) => Ok(t),
        Some(Err(_)) => {
            // The warm start's design with the built-in control guess.
            let mut coarse = cfg.clone();
            coarse.step_s = cfg.step_s.max(GUESS_STEP_S);
            let alpha = default_alpha_guess(&coarse, &design, &schedule);
            simulate(cfg, &design, ControlLaw::Alpha(&alpha), &schedule)
        }
        None => {
            let free_d0 = !case.design.is_fixed(PARACHUTE_DIAMETER_M);
            let guessed = design;
            let fits = Fits {
                parachute: free_d0,
                throttle: powered && !own_throttle,
                propellant: powered && d.propellant_mass_kg.is_none(),
            };
            let mut traj = guess_trajectory(prob, &mut design, fits, &schedule);
            for retry in retry_designs(prob, &guessed) {
                if traj.is_ok() {
                    break;
                }
                let mut retry = retry;
                if let Ok(t) = guess_trajectory(prob, &mut retry, fits, &schedule) {
                    design = retry;
                    traj = Ok(t);
                }
            }
            traj
        }
    };
    // The optimiser's control: alpha on the grid, inside its box, and the
    // powered phase's throttle and direction on the grid.
    let traj = traj.map_err(|e| (design, e))?;
    let alpha = alpha_nodes(&traj, cfg);
    prob.fly_alpha(design, &alpha, traj.powered_grid.as_ref())
        .map_err(|r| match r {
            Refusal::Model(e) => (design, e),
            Refusal::NotBetter => (design, SimError::NonFinite { t_s: 0.0 }),
        })
}
