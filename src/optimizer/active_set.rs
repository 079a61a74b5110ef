//! The boxes' active set: control nodes on the alpha bound, throttle nodes
//! on 0 or 1, and design parameters on a physical limit whose Lagrangian
//! gradient presses outward are held (Bertsekas' projected Newton with an
//! epsilon-active set).

use super::problem::{Iterate, Problem, physical_limits};
use super::space::{
    Linearisation, axpy, design_array, glide_interval, hat_weight, powered_interval,
};

/// How close to the alpha bound a node counts as on it (rad): Bertsekas'
/// epsilon-active set. Without it, nodes a hair inside the bound take a full
/// Newton step, are clipped, and the clipped step's poor model shrinks the
/// trust region to nothing.
const ALPHA_ACTIVE_BAND_RAD: f64 = 0.25 * std::f64::consts::PI / 180.0;
/// How close to 0 or 1 a throttle node counts as on its bound.
const THROTTLE_ACTIVE_BAND: f64 = 1e-3;
/// How close to a physical limit a design parameter counts as on it (a share of its range).
const DESIGN_ACTIVE_BAND: f64 = 1e-9;
/// Passes of the release test (releasing one variable moves the multipliers
/// the others see), and times a Newton step is recomputed with the nodes it
/// pushed through the bound held.
pub const ACTIVE_SET_PASSES: usize = 2;

/// Control nodes within the active band of their box: the alpha bound
/// (when the box is kept by an active set) and the throttle's 0 and 1.
///
/// Only nodes that shape their phase count: one in the parachute phase or
/// beyond the cutoff flies nowhere, so no bound is active on it. (With the
/// alpha-rate regulariser such nodes follow their neighbours; held, a block
/// of them on the bound was released one node per iteration from its edge.)
pub fn near_bound(prob: &Problem, lin: &Linearisation, cur: &Iterate) -> Vec<bool> {
    let traj = &cur.traj;
    let h = traj.pitch.step_s;
    let mut near = vec![false; lin.len()];
    if prob.alpha_map.holds_nodes() {
        let limit = prob.cfg.bounds.alpha_max_rad;
        let alpha = traj.control_nodes();
        let (start, end) = glide_interval(traj);
        for n in 0..lin.n_nodes {
            let a = alpha.get(n).copied().unwrap_or(0.0);
            let flown = hat_weight(n as f64 * h, h, start, end) > 0.0;
            near[lin.glide_index(n)] = flown && a.abs() >= limit - ALPHA_ACTIVE_BAND_RAD;
        }
    }
    if let Some(g) = &traj.powered_grid {
        let (start, end) = powered_interval(traj);
        for n in 0..lin.n_powered {
            let u = g.throttle.get(n).copied().unwrap_or(0.0);
            let flown = hat_weight(n as f64 * h, h, start, end) > 0.0;
            let on = u <= THROTTLE_ACTIVE_BAND || u >= 1.0 - THROTTLE_ACTIVE_BAND;
            near[lin.throttle_index(n)] = flown && on;
        }
    }
    near
}

/// A throttle's outward direction at its nearer bound.
fn throttle_outward(u: f64) -> f64 {
    if u >= 0.5 { 1.0 } else { -1.0 }
}

/// The value a held throttle node sits on.
fn throttle_bound(u: f64) -> f64 {
    if u >= 0.5 { 1.0 } else { 0.0 }
}

/// The variables on a bound, each with its outward direction (+1 or -1):
/// the nodes in `near` and the free design parameters on a physical limit.
fn on_bound(
    prob: &Problem,
    cur: &Iterate,
    lin: &Linearisation,
    near: &[bool],
) -> Vec<(usize, f64)> {
    let p = design_array(&cur.design);
    let limits = physical_limits(&prob.cfg);
    let design = prob.free.index.iter().enumerate().filter_map(|(k, &j)| {
        let (lo, hi) = limits[j];
        let band = DESIGN_ACTIVE_BAND * (hi - lo);
        if p[j] <= lo + band {
            Some((k, -1.0))
        } else if p[j] >= hi - band {
            Some((k, 1.0))
        } else {
            None
        }
    });
    let nodes = (0..lin.n_nodes)
        .filter(|&n| near[lin.glide_index(n)])
        .map(|n| {
            (
                lin.glide_index(n),
                cur.control.get(n).copied().unwrap_or(0.0).signum(),
            )
        });
    let throttle = cur.traj.powered_grid.iter().flat_map(|g| {
        (0..lin.n_powered)
            .filter(|&n| near[lin.throttle_index(n)])
            .map(|n| {
                let u = g.throttle.get(n).copied().unwrap_or(0.0);
                (lin.throttle_index(n), throttle_outward(u))
            })
    });
    design.chain(nodes).chain(throttle).collect()
}

/// Hold the active set and return the Lagrangian gradient `g~ + A~^T nu` on
/// every variable (the sign on a held one says whether its bound is really
/// active). Start from every variable on a bound; with the multipliers of
/// that set, release those the Lagrangian pulls inward, and repeat until the
/// set settles: then the held ones all press outward (a KKT point of the
/// boxes when the free part of the projected gradient vanishes).
pub fn hold_active_set(
    prob: &Problem,
    cur: &Iterate,
    lin: &mut Linearisation,
    near: &[bool],
) -> Vec<f64> {
    let candidates = on_bound(prob, cur, lin, near);
    let unheld = lin.clone();
    let mut held = vec![false; lin.len()];
    for &(k, _) in &candidates {
        held[k] = true;
    }
    let mut pull = unheld.projected_gradient();
    for _ in 0..ACTIVE_SET_PASSES + 2 {
        let mut trial = unheld.clone();
        if !held.iter().any(|&h| h) || !trial.hold(&held) {
            break;
        }
        pull = unheld.g.clone();
        for (i, row) in unheld.a.iter().enumerate() {
            axpy(&mut pull, trial.nu[i], row);
        }
        let mut changed = false;
        for &(k, outward) in &candidates {
            // Descent moves a variable along -pull: release it if that is inward.
            if held[k] && outward * pull[k] > 0.0 {
                held[k] = false;
                changed = true;
            }
        }
        *lin = trial;
        if !changed {
            break;
        }
    }
    pull
}

/// The scaled step that puts every held node on its bound (alpha on
/// `limit`, throttle on 0 or 1).
pub fn onto_bound(lin: &Linearisation, cur: &Iterate, limit: f64) -> Vec<f64> {
    let mut out = vec![0.0; lin.len()];
    for n in 0..lin.n_nodes {
        let j = lin.glide_index(n);
        if lin.held[j] {
            let a = cur.control.get(n).copied().unwrap_or(0.0);
            out[j] = (limit.copysign(a) - a) * lin.sqrt_w[j];
        }
    }
    if let Some(g) = &cur.traj.powered_grid {
        for n in 0..lin.n_powered {
            let j = lin.throttle_index(n);
            if lin.held[j] {
                let u = g.throttle.get(n).copied().unwrap_or(0.0);
                out[j] = (throttle_bound(u) - u) * lin.sqrt_w[j];
            }
        }
    }
    out
}

/// The held set grown by the nodes `step` would carry past their bound
/// (alpha, when `alpha_box`; the throttle always), or `None` if it carries
/// none past.
pub fn held_after(
    lin: &Linearisation,
    cur: &Iterate,
    step: &[f64],
    limit: f64,
    alpha_box: bool,
) -> Option<Vec<bool>> {
    let mut held = lin.held.clone();
    let mut grown = false;
    if alpha_box {
        for n in 0..lin.n_nodes {
            let j = lin.glide_index(n);
            let moved = cur.control.get(n).copied().unwrap_or(0.0) + step[j] / lin.sqrt_w[j];
            if !held[j] && moved.abs() > limit {
                held[j] = true;
                grown = true;
            }
        }
    }
    if let Some(g) = &cur.traj.powered_grid {
        for n in 0..lin.n_powered {
            let j = lin.throttle_index(n);
            let moved = g.throttle.get(n).copied().unwrap_or(0.0) + step[j] / lin.sqrt_w[j];
            if !held[j] && !(0.0..=1.0).contains(&moved) {
                held[j] = true;
                grown = true;
            }
        }
    }
    grown.then_some(held)
}
