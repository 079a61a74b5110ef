//! One step's Jacobian in dual numbers (docs/algorithm.md §2): the state,
//! controls and design of a model's layout in, the rows of the state, z and
//! the powered phase's mass out; one function per phase, and the step
//! length an event fixes eliminated through that event.

use super::ROWS;
use crate::dual::{Dual, Scalar};
use crate::dynamics::layout::DesignParam;
use crate::dynamics::planar::{PlanarSlots, PoweredSlots};
use crate::dynamics::{Attitude, Environment, Phase, State, energy_cutoff};
use crate::model::vehicle::Vehicle;
use crate::simulator::drag_fit_joins::{DragFit, crossing_step, join_distance};
use crate::simulator::{
    Design, PoweredGrid, Segment, SimConfig, Trajectory, VehicleDesign, linear_control,
    linear_thrust, rk4_powered_step, rk4_step,
};

/// A state whose four components are independent variables in their slots.
pub(super) fn dual_state<const M: usize>(x: &State<f64>, slots: [usize; 4]) -> State<Dual<M>> {
    [0, 1, 2, 3].map(|i| Dual::var(x[i], slots[i]))
}

/// The cone angle and the vehicle it implies, carrying design derivatives in `slots`.
pub(super) fn dual_vehicle<const M: usize>(
    cfg: &SimConfig,
    design: &Design,
    slots: &PlanarSlots,
) -> (Dual<M>, Vehicle<Dual<M>>) {
    let var = |value: f64, p: DesignParam| {
        slots
            .of_design(p)
            .map_or(Dual::<M>::cst(value), |i| Dual::var(value, i))
    };
    let cone = var(design.cone_half_angle_rad, DesignParam::ConeHalfAngle);
    let p = VehicleDesign {
        cone_half_angle_rad: cone,
        parachute_diameter_m: var(design.parachute_diameter_m, DesignParam::ParachuteDiameter),
        max_thrust_n: var(design.max_thrust_n, DesignParam::MaxThrust),
        propellant_mass_kg: var(design.propellant_mass_kg, DesignParam::PropellantMass),
    };
    (cone, cfg.vehicle(p))
}

/// One step flown in duals: the state, the powered phase's mass and z out,
/// and, for a step split at a state event, the event whose zero fixes the
/// split's length.
struct StepOut<const N: usize> {
    x: State<Dual<N>>,
    mass: Dual<N>,
    z: Dual<N>,
    event: Option<[f64; N]>,
}

/// Jacobian of one RK4 step: `[row][slot]`, rows = the four states, z,
/// then the powered phase's mass (zero in the other phases, which fly
/// their design mass).
///
/// For the final step, whose length is fixed by Omega(x_out) = 0, the length
/// is eliminated: `dh = -(Omega_x Phi_in) / (Omega_x Phi_h)` (docs/algorithm.md §2's
/// cutoff terminal conditions, in discrete form).
pub(super) fn step_jacobian<const N: usize>(
    traj: &Trajectory,
    k: usize,
    seg: &Segment,
    h: f64,
    env: &mut Environment<Dual<N>>,
    entry: &[f64; 4],
    slots: &PlanarSlots,
) -> [[f64; N]; ROWS] {
    let x: State<Dual<N>> = dual_state(&traj.x[k], slots.states);
    let times = step_times::<N>(seg, slots);
    let out = match (seg.phase, &traj.powered_grid, slots.powered) {
        (Phase::Powered, Some(grid), Some(ps)) => {
            let m = Dual::var(traj.mass_kg[k], ps.mass);
            powered_step_duals(grid, seg, &x, m, times, h, env, slots, ps)
        }
        (Phase::Parachute, ..) => parachute_step_duals(seg, &x, times, env, slots),
        _ => glide_step_duals(traj, seg, &x, times, h, env, slots),
    };
    let mut rows = [
        out.x[0].eps,
        out.x[1].eps,
        out.x[2].eps,
        out.x[3].eps,
        out.z.eps,
        out.mass.eps,
    ];
    // A step whose length an event fixes (the cutoff's Omega = 0, a drag-fit
    // join's Mach): the length is eliminated.
    let event = if seg.is_final {
        Some(energy_cutoff(&out.x, entry).eps)
    } else {
        out.event
    };
    if let Some(g) = event {
        eliminate_step_length(&mut rows, &g, slots.step);
    }
    rows
}

/// `dh = -(g_x Phi_in) / (g_x Phi_h)`: the step length's slot folded into
/// the others through the event `g` that fixes it.
fn eliminate_step_length<const N: usize>(rows: &mut [[f64; N]; ROWS], g: &[f64; N], step: usize) {
    let g_h = g[step];
    for row in rows.iter_mut() {
        let r_h = row[step];
        for slot in 0..step {
            row[slot] -= r_h * g[slot] / g_h;
        }
        row[step] = 0.0;
    }
}

/// A moving step's start and length as duals (`None`: fixed, flown in plain
/// `f64` time, half the multiplications of a dual-by-dual product).
type StepTimes<const N: usize> = Option<(Dual<N>, Dual<N>)>;

/// A glide step on its grid interval's control nodes.
fn glide_step_duals<const N: usize>(
    traj: &Trajectory,
    seg: &Segment,
    x: &State<Dual<N>>,
    times: StepTimes<N>,
    h: f64,
    env: &Environment<Dual<N>>,
    slots: &PlanarSlots,
) -> StepOut<N> {
    let n = seg.grid_index;
    let grid_lo = n as f64 * h;
    let nodes = traj.control_nodes();
    let last = nodes.len() - 1;
    let lo = Dual::var(nodes[n.min(last)], slots.steering[0]);
    let hi = Dual::var(nodes[(n + 1).min(last)], slots.steering[1]);
    let as_alpha = traj.alpha_grid.is_some();
    let zero = Dual::cst(0.0);
    let (x, z) = match times {
        None => {
            let control = linear_control(lo, hi, grid_lo, h, as_alpha);
            rk4_step(seg.phase, x, zero, seg.s_start, seg.h, control, env)
        }
        Some((s_a, step)) => {
            let control = linear_control(lo, hi, grid_lo, h, as_alpha);
            rk4_step(seg.phase, x, zero, s_a, step, control, env)
        }
    };
    StepOut {
        x,
        mass: zero,
        z,
        event: None,
    }
}

/// A powered step on its grid interval's throttle and direction nodes, the
/// mass a state.
#[allow(clippy::too_many_arguments)]
fn powered_step_duals<const N: usize>(
    grid: &PoweredGrid,
    seg: &Segment,
    x: &State<Dual<N>>,
    m: Dual<N>,
    times: StepTimes<N>,
    h: f64,
    env: &Environment<Dual<N>>,
    slots: &PlanarSlots,
    ps: PoweredSlots,
) -> StepOut<N> {
    let n = seg.grid_index;
    let grid_lo = n as f64 * h;
    let ((u0, u1), (p0, p1)) = grid.interval(n);
    let throttle = (Dual::var(u0, ps.throttle[0]), Dual::var(u1, ps.throttle[1]));
    let direction = (
        Dual::var(p0, slots.steering[0]),
        Dual::var(p1, slots.steering[1]),
    );
    let zero = Dual::cst(0.0);
    let (x, mass, z) = match times {
        None => {
            let control = linear_thrust(throttle, direction, grid_lo, h);
            rk4_powered_step(x, m, zero, seg.s_start, seg.h, control, env)
        }
        Some((s_a, step)) => {
            let control = linear_thrust(throttle, direction, grid_lo, h);
            rk4_powered_step(x, m, zero, s_a, step, control, env)
        }
    };
    StepOut {
        x,
        mass,
        z,
        event: None,
    }
}

/// A parachute step in duals on its pieces of the drag fit. A step split at
/// a join (its sub-step length in the step slot) also returns the event
/// whose zero fixes that length: the Mach number's distance from the join
/// at the split.
fn parachute_step_duals<const N: usize>(
    seg: &Segment,
    x: &State<Dual<N>>,
    times: StepTimes<N>,
    env: &mut Environment<Dual<N>>,
    slots: &PlanarSlots,
) -> StepOut<N> {
    let zero = Dual::<N>::cst(0.0);
    let (x, z, event) = match seg.drag_fit {
        Some(DragFit::Crossing {
            before,
            after,
            split_h,
        }) => {
            let (s_a, step) = times.unwrap_or((Dual::cst(seg.s_start), Dual::cst(seg.h)));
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
            let (xo, zo) = match times {
                None => {
                    let level = |_: f64| Attitude::AlphaRad(zero);
                    rk4_step(Phase::Parachute, x, zero, seg.s_start, seg.h, level, env)
                }
                Some((s_a, step)) => {
                    let level = |_: Dual<N>| Attitude::AlphaRad(zero);
                    rk4_step(Phase::Parachute, x, zero, s_a, step, level, env)
                }
            };
            (xo, zo, None)
        }
    };
    env.drag_fit_piece = None;
    StepOut {
        x,
        mass: zero,
        z,
        event,
    }
}

/// A moving step's start and length as duals (`None`: both are fixed): a
/// step that starts at a switch starts at, and is shortened by, its time;
/// one that ends at a switch is lengthened by it; the final step's length
/// has its own slot.
fn step_times<const N: usize>(seg: &Segment, slots: &PlanarSlots) -> StepTimes<N> {
    if !seg.moves() {
        return None;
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
    Some((s_a, step))
}
