//! The backward sweep (docs/algorithm.md §2–3): influence functions and the
//! gradients of the cost J and the terminal constraints psi with respect to
//! the grid control (pitch or angle-of-attack nodes, whichever law the
//! trajectory flew) and to the design parameters.
//!
//! This is the discrete adjoint of the RK4 simulation: each step's Jacobian
//! comes from one dual-number RK4 step, so the gradients are those of the
//! simulated J and psi themselves (up to round-off), the cutoff's free final
//! time and the switch time included. It is the same recursion as the
//! thesis' lambda / Lambda equations, with the same terminal conditions,
//! applied step by step.

use std::sync::atomic::{AtomicUsize, Ordering};

use crate::case::Problem;
use crate::dual::{Dual, Scalar};
use crate::dynamics::{
    Attitude, Environment, Phase, State, energy_cutoff, rates, terminal_constraints,
};
use crate::model::vehicle::Vehicle;
use crate::simulator::drag_fit_joins::{DragFit, crossing_step, join_distance};
use crate::simulator::{
    Design, Segment, SimConfig, Switch, Trajectory, VehicleDesign, linear_control, linear_thrust,
    rk4_powered_step, rk4_step,
};

/// Dual slots: state 0..4, control at the interval's ends 4 and 5 (the
/// glide's angle of attack, or the powered phase's thrust direction), cone
/// angle 6; then, in the coupled problems, parachute diameter, the powered
/// phase's mass state, throttle ends, thrust and propellant; then the switch
/// times (as s1, s2); last, the step length of the final step. The glide
/// problem carries 8 derivatives, the coupled one 10, the powered one 16:
/// the backward sweep is the hot loop.
const SLOT_CONTROL_LO: usize = 4;
const SLOT_CONTROL_HI: usize = 5;
const SLOT_CONE: usize = 6;

#[derive(Debug, Clone, Copy)]
struct Slots {
    diameter: Option<usize>,
    powered: Option<PoweredSlots>,
    switch: Option<usize>,
    step: usize,
}

/// The powered problem's extra slots.
#[derive(Debug, Clone, Copy)]
struct PoweredSlots {
    mass: usize,
    throttle_lo: usize,
    throttle_hi: usize,
    thrust: usize,
    propellant: usize,
    ignition: usize,
}

const GLIDE_SLOTS: Slots = Slots {
    diameter: None,
    powered: None,
    switch: None,
    step: 7,
};
const COUPLED_SLOTS: Slots = Slots {
    diameter: Some(7),
    powered: None,
    switch: Some(8),
    step: 9,
};
const POWERED_SLOTS: Slots = Slots {
    diameter: Some(7),
    powered: Some(PoweredSlots {
        mass: 8,
        throttle_lo: 9,
        throttle_hi: 10,
        thrust: 11,
        propellant: 12,
        ignition: 14,
    }),
    switch: Some(13),
    step: 15,
};

impl Slots {
    fn of_switch(&self, switch: Switch) -> Option<usize> {
        match switch {
            Switch::Deployment => self.switch,
            Switch::Ignition => self.powered.map(|p| p.ignition),
        }
    }
}

/// Number of design parameters: cone half-angle (rad), parachute diameter
/// (m), switch time t_s1 (s), ignition time t_s2 (s), full thrust (N),
/// propellant (kg) (`optimizer::space::design_array`).
pub const NP: usize = 6;
const P_CONE: usize = 0;
const P_DIAMETER: usize = 1;
const P_SWITCH: usize = 2;
const P_IGNITION: usize = 3;
const P_THRUST: usize = 4;
const P_PROPELLANT: usize = 5;

/// Gradients of J and psi. Parameters are `[delta_c (rad), D0 (m), t_s1 (s),
/// t_s2 (s), T_max (N), P (kg)]`, zero for those a problem lacks.
#[derive(Debug, Clone, PartialEq)]
pub struct Gradients {
    /// dJ / du_n for the grid control u (theta or alpha nodes, as flown; per
    /// node, not per second).
    pub cost_control: Vec<f64>,
    /// dJ / dp.
    pub cost_design: [f64; NP],
    /// d psi_i / du_n.
    pub psi_control: [Vec<f64>; 3],
    /// d psi_i / dp.
    pub psi_design: [[f64; NP]; 3],
    /// The powered problem's: the gradients in its grid controls and those
    /// of the propellant match.
    pub powered: Option<PoweredGradients>,
}

/// Functionals of the sweep, in order: J, the three psi, and the
/// propellant match `c_P = m(s2) - m(0) - P` (docs/model.md §12).
const F_COST: usize = 0;
const F_PROPELLANT: usize = 4;

/// The powered problem's gradients (docs/algorithm.md §12).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PoweredGradients {
    /// d f / d throttle_n and d f / d direction_n for `f` in [J, psi_x,
    /// psi_y, psi_vx, c_P], per node of the powered grid.
    pub throttle: [Vec<f64>; 5],
    pub direction: [Vec<f64>; 5],
    /// d c_P / dp.
    pub propellant_design: [f64; NP],
}

/// Reusable buffers of the backward sweep.
#[derive(Debug, Default)]
pub struct Workspace {
    grads: Option<Gradients>,
    jacobians: Vec<[[f64; W_MAX]; ROWS]>,
}

/// Rows of a step Jacobian: the four states, z, and the powered phase's mass.
const ROWS: usize = 6;
const ROW_Z: usize = 4;
const ROW_MASS: usize = 5;

/// The backward sweep along `traj` (simulated from `design` with its own pitch).
pub fn gradients(cfg: &SimConfig, design: &Design, traj: &Trajectory) -> Gradients {
    let mut ws = Workspace::default();
    gradients_into(cfg, design, traj, &mut ws);
    ws.grads.take().expect("filled")
}

/// [`gradients`] reusing buffers.
pub fn gradients_into<'w>(
    cfg: &SimConfig,
    design: &Design,
    traj: &Trajectory,
    ws: &'w mut Workspace,
) -> &'w mut Gradients {
    let nodes = traj.control_nodes().len();
    let g = ws.grads.get_or_insert_with(|| Gradients {
        cost_control: Vec::new(),
        cost_design: [0.0; NP],
        psi_control: [Vec::new(), Vec::new(), Vec::new()],
        psi_design: [[0.0; NP]; 3],
        powered: None,
    });
    for v in std::iter::once(&mut g.cost_control).chain(g.psi_control.iter_mut()) {
        v.clear();
        v.resize(nodes, 0.0);
    }
    g.cost_design = [0.0; NP];
    g.psi_design = [[0.0; NP]; 3];
    g.powered = traj.powered_grid.as_ref().map(|grid| {
        let n = grid.throttle.len();
        let mut p = g.powered.take().unwrap_or_default();
        for v in p.throttle.iter_mut().chain(p.direction.iter_mut()) {
            v.clear();
            v.resize(n, 0.0);
        }
        p.propellant_design = [0.0; NP];
        p
    });
    match cfg.problem {
        Problem::Glide => sweep::<7, 8>(cfg, design, traj, g, &mut ws.jacobians, GLIDE_SLOTS),
        Problem::GlideParachute => {
            sweep::<8, 10>(cfg, design, traj, g, &mut ws.jacobians, COUPLED_SLOTS)
        }
        Problem::GlideParachutePowered => {
            sweep::<13, 16>(cfg, design, traj, g, &mut ws.jacobians, POWERED_SLOTS)
        }
    }
    g
}

/// The backward recursion with `N` dual slots laid out as `slots`.
///
/// Ordinary steps carry `N` slots; the few steps at a switch and the cutoff,
/// whose start or length moves, carry all `W` (the switch and step slots are last).
fn sweep<const N: usize, const W: usize>(
    cfg: &SimConfig,
    design: &Design,
    traj: &Trajectory,
    g: &mut Gradients,
    jacobians: &mut Vec<[[f64; W_MAX]; ROWS]>,
    slots: Slots,
) {
    let nodes = traj.control_nodes().len();
    step_jacobians::<N, W>(cfg, design, traj, slots, sweep_threads(), jacobians);
    // Functionals [J, psi_x, psi_y, psi_vx] and, powered, c_P.
    let functionals = if slots.powered.is_some() { 5 } else { 4 };
    let powered_nodes = g.powered.as_ref().map_or(0, |p| p.throttle[0].len());

    // Adjoints of the functionals w.r.t. the state [x, y, vx, vy, m] at the
    // current node; each functional's sensitivity to z is constant (1 for
    // J, 0 for the others). c_P's starts at the ignition node.
    let mut lam = [[0.0f64; 5]; 5];
    for (i, l) in lam.iter_mut().enumerate().take(4).skip(1) {
        l[i - 1] = 1.0;
    }
    let lam_z = [1.0, 0.0, 0.0, 0.0, 0.0];
    let mut design_grad = [[0.0f64; NP]; 5];

    for (seg, cols) in traj.segments.iter().zip(jacobians.iter()).rev() {
        let n = seg.grid_index;
        if seg.ends_at == Some(Switch::Ignition) {
            lam[F_PROPELLANT] = [0.0, 0.0, 0.0, 0.0, 1.0];
        }
        for f in 0..functionals {
            let mut grad = [0.0f64; W];
            for (slot, gs) in grad.iter_mut().enumerate() {
                let mut acc = lam_z[f] * cols[ROW_Z][slot];
                for row in 0..4 {
                    acc += lam[f][row] * cols[row][slot];
                }
                if slots.powered.is_some() {
                    acc += lam[f][4] * cols[ROW_MASS][slot];
                }
                *gs = acc;
            }
            let mass = slots.powered.map_or(0.0, |p| grad[p.mass]);
            lam[f] = [grad[0], grad[1], grad[2], grad[3], mass];
            match seg.phase {
                Phase::Glide => {
                    let control = match f {
                        F_COST => &mut g.cost_control,
                        F_PROPELLANT => continue,
                        _ => &mut g.psi_control[f - 1],
                    };
                    control[n.min(nodes - 1)] += grad[SLOT_CONTROL_LO];
                    control[(n + 1).min(nodes - 1)] += grad[SLOT_CONTROL_HI];
                }
                Phase::Powered => {
                    if let (Some(p), Some(ps)) = (g.powered.as_mut(), slots.powered) {
                        let (lo, hi) = (n.min(powered_nodes - 1), (n + 1).min(powered_nodes - 1));
                        p.direction[f][lo] += grad[SLOT_CONTROL_LO];
                        p.direction[f][hi] += grad[SLOT_CONTROL_HI];
                        p.throttle[f][lo] += grad[ps.throttle_lo];
                        p.throttle[f][hi] += grad[ps.throttle_hi];
                    }
                }
                Phase::Parachute => {}
            }
            let d = &mut design_grad[f];
            d[P_CONE] += grad[SLOT_CONE];
            if let Some(i) = slots.diameter {
                d[P_DIAMETER] += grad[i];
            }
            // d/dt_s = -d/ds.
            if let Some(i) = slots.switch {
                d[P_SWITCH] -= grad[i];
            }
            if let Some(ps) = slots.powered {
                d[P_IGNITION] -= grad[ps.ignition];
                d[P_THRUST] += grad[ps.thrust];
                d[P_PROPELLANT] += grad[ps.propellant];
            }
        }
    }
    let (_, vehicle) = dual_vehicle::<N>(cfg, design, slots);
    // The powered phase starts from the touchdown mass, a design function.
    if let Some(ps) = slots.powered {
        let m0 = vehicle.powered.touchdown_mass_kg;
        for (d, l) in design_grad.iter_mut().zip(&lam) {
            d[P_THRUST] += l[4] * m0.eps[ps.thrust];
            d[P_PROPELLANT] += l[4] * m0.eps[ps.propellant];
        }
        // c_P = m(s2) - m(0) - P: the explicit terms.
        let c = &mut design_grad[F_PROPELLANT];
        c[P_THRUST] -= m0.eps[ps.thrust];
        c[P_PROPELLANT] -= m0.eps[ps.propellant] + 1.0;
    }
    g.cost_design = design_grad[F_COST];
    let entry = vehicle.entry_mass_kg;
    g.cost_design[P_CONE] += entry.eps[SLOT_CONE];
    if let Some(i) = slots.diameter {
        g.cost_design[P_DIAMETER] += entry.eps[i];
    }
    if let Some(ps) = slots.powered {
        g.cost_design[P_THRUST] += entry.eps[ps.thrust];
        g.cost_design[P_PROPELLANT] += entry.eps[ps.propellant];
    }
    g.psi_design.copy_from_slice(&design_grad[1..4]);
    if let Some(p) = g.powered.as_mut() {
        p.propellant_design = design_grad[F_PROPELLANT];
    }
}

/// Widest Jacobian row (the powered problem's `W`).
const W_MAX: usize = 16;

/// Steps below which the Jacobians are not worth a second thread (the glide
/// baseline flies ~1900, the coupled one ~7500 at its 0.025 s step).
const PARALLEL_MIN_STEPS: usize = 1000;

/// Threads that share the step Jacobians, about 60 % of a Hessian-vector
/// product's time: each step's Jacobian depends only on the trajectory, so
/// the steps split into contiguous chunks with the same arithmetic and the
/// gradients are bit-identical whatever the count. 0 (the default): every
/// core, at most [`MAX_SWEEP_THREADS`]; see [`set_sweep_threads`].
static SWEEP_THREADS: AtomicUsize = AtomicUsize::new(0);
pub const MAX_SWEEP_THREADS: usize = 4;

/// Threads each backward sweep may use from now on (0: every core, at most
/// [`MAX_SWEEP_THREADS`]). For a process that runs several solves at once:
/// the split costs about a quarter more CPU in all, which only a lone solve
/// gets back in wall time.
pub fn set_sweep_threads(threads: usize) {
    SWEEP_THREADS.store(threads, Ordering::Relaxed);
}

fn sweep_threads() -> usize {
    match SWEEP_THREADS.load(Ordering::Relaxed) {
        0 => std::thread::available_parallelism()
            .map_or(1, |n| n.get())
            .min(MAX_SWEEP_THREADS),
        n => n,
    }
}

/// Every step's Jacobian into `out` (rows padded to `W_MAX`).
fn step_jacobians<const N: usize, const W: usize>(
    cfg: &SimConfig,
    design: &Design,
    traj: &Trajectory,
    slots: Slots,
    threads: usize,
    out: &mut Vec<[[f64; W_MAX]; ROWS]>,
) {
    // Every entry a step uses is written below: no clearing pass.
    out.resize(traj.segments.len(), [[0.0; W_MAX]; ROWS]);
    if threads < 2 || out.len() < PARALLEL_MIN_STEPS {
        jacobian_chunk::<N, W>(cfg, design, traj, slots, 0, out);
        return;
    }
    let chunk = out.len().div_ceil(threads);
    std::thread::scope(|scope| {
        let mut chunks = out.chunks_mut(chunk).enumerate();
        let first = chunks.next();
        for (i, part) in chunks {
            scope.spawn(move || jacobian_chunk::<N, W>(cfg, design, traj, slots, i * chunk, part));
        }
        if let Some((_, part)) = first {
            jacobian_chunk::<N, W>(cfg, design, traj, slots, 0, part);
        }
    });
}

/// The Jacobians of steps `start..start + out.len()`.
fn jacobian_chunk<const N: usize, const W: usize>(
    cfg: &SimConfig,
    design: &Design,
    traj: &Trajectory,
    slots: Slots,
    start: usize,
    out: &mut [[[f64; W_MAX]; ROWS]],
) {
    let (cone, vehicle) = dual_vehicle::<N>(cfg, design, slots);
    let mut env = Environment::new(&vehicle, cone, &cfg.wind, &cfg.bounds);
    let (cone_w, vehicle_w) = dual_vehicle::<W>(cfg, design, slots);
    let mut env_w = Environment::new(&vehicle_w, cone_w, &cfg.wind, &cfg.bounds);
    let h = cfg.step_s;
    for (i, cols) in out.iter_mut().enumerate() {
        let k = start + i;
        let seg = &traj.segments[k];
        if seg.moves() {
            cfg.set_path_terms(&mut env_w, seg.grid_index);
            let wide = step_jacobian(traj, k, seg, h, &mut env_w, &cfg.entry, slots);
            for (row, src) in cols.iter_mut().zip(wide) {
                row[..W].copy_from_slice(&src);
            }
        } else {
            cfg.set_path_terms(&mut env, seg.grid_index);
            let narrow = step_jacobian(traj, k, seg, h, &mut env, &cfg.entry, slots);
            for (row, src) in cols.iter_mut().zip(narrow) {
                row[..N].copy_from_slice(&src);
                row[N..W].fill(0.0);
            }
        }
    }
}

/// A state whose four components are the first four independent variables.
fn dual_state<const M: usize>(x: &State<f64>) -> State<Dual<M>> {
    [0, 1, 2, 3].map(|i| Dual::var(x[i], i))
}

/// The cone angle and the vehicle it implies, carrying design derivatives in `slots`.
fn dual_vehicle<const M: usize>(
    cfg: &SimConfig,
    design: &Design,
    slots: Slots,
) -> (Dual<M>, Vehicle<Dual<M>>) {
    let var = |value: f64, slot: Option<usize>| {
        slot.map_or(Dual::<M>::cst(value), |i| Dual::var(value, i))
    };
    let cone = Dual::<M>::var(design.cone_half_angle_rad, SLOT_CONE);
    let p = VehicleDesign {
        cone_half_angle_rad: cone,
        parachute_diameter_m: var(design.parachute_diameter_m, slots.diameter),
        max_thrust_n: var(design.max_thrust_n, slots.powered.map(|p| p.thrust)),
        propellant_mass_kg: var(
            design.propellant_mass_kg,
            slots.powered.map(|p| p.propellant),
        ),
    };
    (cone, cfg.vehicle(p))
}

/// Jacobian of one RK4 step: `[row][slot]`, rows = the four states, z,
/// then the powered phase's mass (zero in the other phases, which fly
/// their design mass).
///
/// For the final step, whose length is fixed by Omega(x_out) = 0, the length
/// is eliminated: `dh = -(Omega_x Phi_in) / (Omega_x Phi_h)` (docs/algorithm.md §2's
/// cutoff terminal conditions, in discrete form).
fn step_jacobian<const N: usize>(
    traj: &Trajectory,
    k: usize,
    seg: &Segment,
    h: f64,
    env: &mut Environment<Dual<N>>,
    entry: &[f64; 4],
    slots: Slots,
) -> [[f64; N]; ROWS] {
    type D<const M: usize> = Dual<M>;
    let x: State<D<N>> = dual_state(&traj.x[k]);
    let n = seg.grid_index;
    let grid_lo = seg.grid_index as f64 * h;
    let (s_a, step) = step_times::<N>(seg, slots);
    let (xo, mo, zo, event) = match (seg.phase, &traj.powered_grid, slots.powered) {
        (Phase::Powered, Some(grid), Some(ps)) => {
            let ((u0, u1), (p0, p1)) = grid.interval(n);
            let throttle = (D::var(u0, ps.throttle_lo), D::var(u1, ps.throttle_hi));
            let direction = (D::var(p0, SLOT_CONTROL_LO), D::var(p1, SLOT_CONTROL_HI));
            let m = D::var(traj.mass_kg[k], ps.mass);
            let z = D::cst(0.0);
            let (xo, mo, zo) = match (s_a, step) {
                (None, None) => {
                    let control = linear_thrust(throttle, direction, grid_lo, h);
                    rk4_powered_step(&x, m, z, seg.s_start, seg.h, control, env)
                }
                (s_a, step) => {
                    let s_a = s_a.unwrap_or(D::cst(seg.s_start));
                    let step = step.unwrap_or(D::cst(seg.h));
                    let control = linear_thrust(throttle, direction, grid_lo, h);
                    rk4_powered_step(&x, m, z, s_a, step, control, env)
                }
            };
            (xo, mo, zo, None)
        }
        (Phase::Parachute, ..) => {
            let (xo, zo, event) = parachute_step_duals(seg, &x, s_a, step, env, slots);
            (xo, D::cst(0.0), zo, event)
        }
        _ => {
            let nodes = traj.control_nodes();
            let last = nodes.len() - 1;
            let lo = D::var(nodes[n.min(last)], SLOT_CONTROL_LO);
            let hi = D::var(nodes[(n + 1).min(last)], SLOT_CONTROL_HI);
            let as_alpha = traj.alpha_grid.is_some();
            let (xo, zo) = match (s_a, step) {
                // The step's start and length are fixed: plain f64 time.
                (None, None) => {
                    let control = linear_control(lo, hi, grid_lo, h, as_alpha);
                    rk4_step(seg.phase, &x, D::cst(0.0), seg.s_start, seg.h, control, env)
                }
                (s_a, step) => {
                    let s_a = s_a.unwrap_or(D::cst(seg.s_start));
                    let step = step.unwrap_or(D::cst(seg.h));
                    let control = linear_control(lo, hi, grid_lo, h, as_alpha);
                    rk4_step(seg.phase, &x, D::cst(0.0), s_a, step, control, env)
                }
            };
            (xo, D::cst(0.0), zo, None)
        }
    };
    let step_slot = slots.step;
    let mut rows = [xo[0].eps, xo[1].eps, xo[2].eps, xo[3].eps, zo.eps, mo.eps];
    // A step whose length an event fixes (the cutoff's Omega = 0, a drag-fit
    // join's Mach): the length is eliminated, `dh = -(g_x Phi_in) / (g_x Phi_h)`.
    let event = if seg.is_final {
        Some(energy_cutoff(&xo, entry).eps)
    } else {
        event
    };
    if let Some(g) = event {
        let g_h = g[step_slot];
        for row in rows.iter_mut() {
            let r_h = row[step_slot];
            for slot in 0..step_slot {
                row[slot] -= r_h * g[slot] / g_h;
            }
            row[step_slot] = 0.0;
        }
    }
    rows
}

/// A parachute step in duals on its pieces of the drag fit. A step split at
/// a join (its sub-step length in the step slot) also returns the event
/// whose zero fixes that length: the Mach number's distance from the join
/// at the split.
fn parachute_step_duals<const N: usize>(
    seg: &Segment,
    x: &State<Dual<N>>,
    s_a: Option<Dual<N>>,
    step: Option<Dual<N>>,
    env: &mut Environment<Dual<N>>,
    slots: Slots,
) -> (State<Dual<N>>, Dual<N>, Option<[f64; N]>) {
    let zero = Dual::<N>::cst(0.0);
    let out = match seg.drag_fit {
        Some(DragFit::Crossing {
            before,
            after,
            split_h,
        }) => {
            let s_a = s_a.unwrap_or(Dual::cst(seg.s_start));
            let step = step.unwrap_or(Dual::cst(seg.h));
            let mut split = Dual::<N>::cst(split_h);
            split.eps[slots.step] = 1.0;
            let (xo, zo, x_mid) = crossing_step(x, zero, s_a, step, split, before, after, env);
            let event = before
                .join_with(after)
                .map(|join| join_distance(&x_mid, env.wind, join).eps);
            (xo, zo, event)
        }
        fit => {
            env.drag_fit_piece = match fit {
                Some(DragFit::On(piece)) => Some(piece),
                _ => None,
            };
            let (xo, zo) = match (s_a, step) {
                (None, None) => {
                    let level = |_: f64| Attitude::AlphaRad(zero);
                    rk4_step(Phase::Parachute, x, zero, seg.s_start, seg.h, level, env)
                }
                (s_a, step) => {
                    let s_a = s_a.unwrap_or(Dual::cst(seg.s_start));
                    let step = step.unwrap_or(Dual::cst(seg.h));
                    let level = |_: Dual<N>| Attitude::AlphaRad(zero);
                    rk4_step(Phase::Parachute, x, zero, s_a, step, level, env)
                }
            };
            (xo, zo, None)
        }
    };
    env.drag_fit_piece = None;
    out
}

/// A moving step's start and length as duals (`None`: that one is fixed):
/// a step that starts at a switch starts at, and is shortened by, its
/// time; one that ends at a switch is lengthened by it; the final step's
/// length has its own slot.
fn step_times<const N: usize>(seg: &Segment, slots: Slots) -> (Option<Dual<N>>, Option<Dual<N>>) {
    if !seg.moves() {
        return (None, None);
    }
    let mut s_a = Dual::<N>::cst(seg.s_start);
    let mut step = Dual::<N>::cst(seg.h);
    if let Some(sw) = seg.starts_at.and_then(|sw| slots.of_switch(sw)) {
        s_a.eps[sw] = 1.0;
        if !seg.is_final {
            step.eps[sw] = -1.0;
        }
    }
    if let Some(sw) = seg.ends_at.and_then(|sw| slots.of_switch(sw)) {
        step.eps[sw] = 1.0;
    }
    if seg.is_final {
        step.eps[slots.step] = 1.0;
    }
    (Some(s_a), Some(step))
}

/// The partial derivatives of the physical dynamics at one point (docs/algorithm.md §2–3):
/// `f_x`, `f_u`, `f_p` with `p = [delta_c (rad), D0 (m)]`, and those of the running cost L.
#[derive(Debug, Clone, PartialEq)]
pub struct PointPartials {
    pub f: [f64; 4],
    pub f_x: [[f64; 4]; 4],
    pub f_u: [f64; 4],
    pub f_p: [[f64; 2]; 4],
    pub l: f64,
    pub l_x: [f64; 4],
    pub l_u: f64,
    pub l_p: [f64; 2],
    /// Vehicle mass of the phase and its design derivatives.
    pub mass_kg: f64,
    pub mass_p: [f64; 2],
}

/// [`PointPartials`] at state `x`, pitch `theta_rad`, design `(cone, diameter)`.
pub fn point_partials(
    cfg: &SimConfig,
    phase: Phase,
    x: &State<f64>,
    theta_rad: f64,
    cone_half_angle_rad: f64,
    parachute_diameter_m: f64,
) -> PointPartials {
    type P = Dual<7>;
    let xd: State<P> = dual_state(x);
    let cone = P::var(cone_half_angle_rad, 5);
    let vehicle = cfg.vehicle(VehicleDesign {
        cone_half_angle_rad: cone,
        parachute_diameter_m: P::var(parachute_diameter_m, 6),
        max_thrust_n: P::cst(0.0),
        propellant_mass_kg: P::cst(0.0),
    });
    let env = Environment::new(&vehicle, cone, &cfg.wind, &cfg.bounds);
    let (f, l) = rates(phase, &xd, Attitude::PitchRad(P::var(theta_rad, 4)), &env);
    let mass = match phase {
        Phase::Glide => vehicle.entry_mass_kg,
        Phase::Parachute => vehicle.descent_mass_kg,
        Phase::Powered => vehicle.powered.touchdown_mass_kg,
    };
    let mut out = PointPartials {
        f: [0.0; 4],
        f_x: [[0.0; 4]; 4],
        f_u: [0.0; 4],
        f_p: [[0.0; 2]; 4],
        l: l.re,
        l_x: [l.eps[0], l.eps[1], l.eps[2], l.eps[3]],
        l_u: l.eps[4],
        l_p: [l.eps[5], l.eps[6]],
        mass_kg: mass.re,
        mass_p: [mass.eps[5], mass.eps[6]],
    };
    for i in 0..4 {
        out.f[i] = f[i].re;
        out.f_x[i] = [f[i].eps[0], f[i].eps[1], f[i].eps[2], f[i].eps[3]];
        out.f_u[i] = f[i].eps[4];
        out.f_p[i] = [f[i].eps[5], f[i].eps[6]];
    }
    out
}

/// `Omega_x` at `x` (docs/model.md §8).
pub fn cutoff_partials(x: &State<f64>, entry: &[f64; 4]) -> [f64; 4] {
    type P = Dual<4>;
    let xd: State<P> = dual_state(x);
    energy_cutoff(&xd, entry).eps
}

/// `psi_x` at `x` (docs/model.md §8): rows x, y, vx.
pub fn constraint_partials(x: &State<f64>, entry: &[f64; 4]) -> [[f64; 4]; 3] {
    type P = Dual<4>;
    let xd: State<P> = dual_state(x);
    terminal_constraints(&xd, entry).map(|p| p.eps)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;
    use crate::dynamics::PathQuantity;
    use crate::simulator::{AlphaSchedule, ControlLaw, PathMultipliers, simulate};

    /// The Jacobians shared between threads are the ones one thread computes,
    /// bit for bit, on a trajectory long enough to be split: the coupled
    /// Qmax 600 case at its own step under an augmented Lagrangian, its
    /// switch and cutoff steps included.
    #[test]
    fn step_jacobians_do_not_depend_on_the_thread_count() {
        let text = include_str!("../examples/glide_parachute_qmax600.json");
        let case = Case::from_json(text).expect("valid example");
        let mut cfg = SimConfig::from_case(&case);
        // A Q multiplier at every interval of the glide, with the optimiser's
        // first rho (2e-3) and hinge rounding (0.25 Pa) for Q.
        let mut m = PathMultipliers {
            rho: [2e-3, 0.0, 0.0],
            rounding: [0.25, 0.0, 0.0],
            lambda: Default::default(),
        };
        m.lambda[PathQuantity::DynamicPressure.index()][0] = vec![1e-3; 10_000];
        cfg.path_multipliers = Some(m);
        let design = Design {
            cone_half_angle_rad: 21f64.to_radians(),
            parachute_diameter_m: 15.0,
            switch_s: 23.3,
            ..Default::default()
        };
        let alpha = AlphaSchedule {
            points: vec![(-150.0, 35f64.to_radians()), (0.0, 15f64.to_radians())],
        };
        let traj = simulate(&cfg, &design, ControlLaw::Alpha(&alpha)).expect("flies");
        assert!(traj.segments.len() > 2 * PARALLEL_MIN_STEPS);
        let jacobians = |threads: usize| {
            let mut out = Vec::new();
            step_jacobians::<8, 10>(&cfg, &design, &traj, COUPLED_SLOTS, threads, &mut out);
            out
        };
        let one = jacobians(1);
        for threads in [2, 3] {
            assert!(
                one == jacobians(threads),
                "{threads} threads differ from one"
            );
        }
        assert!(one.iter().all(|j| j[0][0] != 0.0));
    }

    #[test]
    fn the_sweep_thread_count_is_set_or_every_core() {
        set_sweep_threads(1);
        assert_eq!(sweep_threads(), 1);
        set_sweep_threads(0);
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        assert_eq!(sweep_threads(), cores.min(MAX_SWEEP_THREADS));
    }
}
