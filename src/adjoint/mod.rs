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
use crate::dynamics::Environment;
use crate::dynamics::Phase;
use crate::dynamics::layout::DesignParam;
use crate::dynamics::planar::{Duals, Glide, GlideParachute, GlideParachutePowered, PlanarSlots};
use crate::simulator::{Design, Segment, SimConfig, Switch, Trajectory};

/// Number of design parameters: cone half-angle (rad), parachute diameter
/// (m), switch time t_s1 (s), ignition time t_s2 (s), full thrust (N),
/// propellant (kg) (`optimizer::space::design_array`, [`DesignParam`]).
pub const NP: usize = DesignParam::COUNT;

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

/// The functionals the sweep differentiates, in the order of its adjoint
/// rows: J, the three psi, and (powered) the propellant match
/// `c_P = m(s2) - m(0) - P` (docs/model.md §12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Functional {
    Cost,
    /// psi_x, psi_y, psi_vx.
    Psi(usize),
    PropellantMatch,
}

impl Functional {
    const ALL: [Functional; 5] = [
        Functional::Cost,
        Functional::Psi(0),
        Functional::Psi(1),
        Functional::Psi(2),
        Functional::PropellantMatch,
    ];
    const COST: usize = 0;
    const PROPELLANT_MATCH: usize = 4;
}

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
    let jacobians = &mut ws.jacobians;
    match cfg.problem {
        Problem::Glide => sweep(Glide, cfg, design, traj, g, jacobians),
        Problem::GlideParachute => sweep(GlideParachute, cfg, design, traj, g, jacobians),
        Problem::GlideParachutePowered => {
            sweep(GlideParachutePowered, cfg, design, traj, g, jacobians)
        }
    }
    g
}

/// The backward recursion of model `M`, its duals `N` slots wide on
/// ordinary steps and `W` on the few at a switch or the cutoff, whose start
/// or length moves (the switch and step slots are last).
fn sweep<M: Duals<N, W>, const N: usize, const W: usize>(
    _model: M,
    cfg: &SimConfig,
    design: &Design,
    traj: &Trajectory,
    g: &mut Gradients,
    jacobians: &mut Vec<[[f64; W_MAX]; ROWS]>,
) {
    let slots = M::SLOTS;
    step_jacobians::<M, N, W>(cfg, design, traj, sweep_threads(), jacobians);
    let functionals = &Functional::ALL[..if slots.powered.is_some() { 5 } else { 4 }];

    // Adjoints of the functionals w.r.t. the state [x, y, vx, vy, m] at the
    // current node; each functional's sensitivity to z is constant (1 for
    // J, 0 for the others). c_P's starts at the ignition node.
    let mut lam = [[0.0f64; 5]; 5];
    for (i, l) in lam.iter_mut().enumerate().take(4).skip(1) {
        l[i - 1] = 1.0;
    }
    let lam_z = [1.0, 0.0, 0.0, 0.0, 0.0];
    let mut design_grad = [[0.0f64; NP]; 5];
    // Each functional's derivatives summed over the steps, slot by slot.
    let mut slot_sums = [[0.0f64; W]; 5];

    for (seg, cols) in traj.segments.iter().zip(jacobians.iter()).rev() {
        if seg.ends_at == Some(Switch::Ignition) {
            lam[Functional::PROPELLANT_MATCH] = [0.0, 0.0, 0.0, 0.0, 1.0];
        }
        for (f, &functional) in functionals.iter().enumerate() {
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
            let [x, y, vx, vy] = slots.states.map(|i| grad[i]);
            lam[f] = [x, y, vx, vy, slots.powered.map_or(0.0, |p| grad[p.mass])];
            // c_P is a functional of the powered phase alone: nothing of it
            // reaches the glide.
            if functional == Functional::PropellantMatch && seg.phase == Phase::Glide {
                continue;
            }
            add_control_gradient(g, seg, functional, f, &grad, &slots);
            for (sum, g) in slot_sums[f].iter_mut().zip(&grad) {
                *sum += g;
            }
        }
    }
    // Each design parameter is one slot (a switch time with the sign of
    // t_s = -s; negating a sum is exact, so this is the per-step sum's value).
    for (d, sums) in design_grad.iter_mut().zip(&slot_sums) {
        for (dj, entry) in d.iter_mut().zip(slots.design) {
            if let Some((slot, sign)) = entry {
                *dj = sign * sums[slot];
            }
        }
    }
    let (_, vehicle) = dual_vehicle::<N>(cfg, design, &slots);
    let vehicle_params = [
        DesignParam::ConeHalfAngle,
        DesignParam::ParachuteDiameter,
        DesignParam::MaxThrust,
        DesignParam::PropellantMass,
    ];
    // The powered phase starts from the touchdown mass, a design function.
    if slots.powered.is_some() {
        let m0 = vehicle.powered.touchdown_mass_kg;
        let engine = [DesignParam::MaxThrust, DesignParam::PropellantMass];
        for p in engine {
            let Some(slot) = slots.of_design(p) else {
                continue;
            };
            for (d, l) in design_grad.iter_mut().zip(&lam) {
                d[p.index()] += l[4] * m0.eps[slot];
            }
            // c_P = m(s2) - m(0) - P: the explicit terms.
            design_grad[Functional::PROPELLANT_MATCH][p.index()] -= m0.eps[slot];
        }
        design_grad[Functional::PROPELLANT_MATCH][DesignParam::PropellantMass.index()] -= 1.0;
    }
    g.cost_design = design_grad[Functional::COST];
    let entry = vehicle.entry_mass_kg;
    for p in vehicle_params {
        if let Some(slot) = slots.of_design(p) {
            g.cost_design[p.index()] += entry.eps[slot];
        }
    }
    g.psi_design.copy_from_slice(&design_grad[1..4]);
    if let Some(p) = g.powered.as_mut() {
        p.propellant_design = design_grad[Functional::PROPELLANT_MATCH];
    }
}

/// Add one step's derivatives of functional `f` in its control nodes to
/// the gradients: the glide's grid control, or the powered grid's
/// direction and throttle (the parachute phase has no control).
#[inline(always)]
fn add_control_gradient(
    g: &mut Gradients,
    seg: &Segment,
    functional: Functional,
    f: usize,
    grad: &[f64],
    slots: &PlanarSlots,
) {
    let n = seg.grid_index;
    let [lo, hi] = slots.steering;
    match seg.phase {
        Phase::Glide => {
            let control = match functional {
                Functional::Cost => &mut g.cost_control,
                Functional::Psi(i) => &mut g.psi_control[i],
                Functional::PropellantMatch => unreachable!("skipped by the sweep"),
            };
            let last = control.len() - 1;
            control[n.min(last)] += grad[lo];
            control[(n + 1).min(last)] += grad[hi];
        }
        Phase::Powered => {
            if let (Some(p), Some(ps)) = (g.powered.as_mut(), slots.powered) {
                let last = p.throttle[0].len() - 1;
                let (a, b) = (n.min(last), (n + 1).min(last));
                p.direction[f][a] += grad[lo];
                p.direction[f][b] += grad[hi];
                p.throttle[f][a] += grad[ps.throttle[0]];
                p.throttle[f][b] += grad[ps.throttle[1]];
            }
        }
        Phase::Parachute => {}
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
fn step_jacobians<M: Duals<N, W>, const N: usize, const W: usize>(
    cfg: &SimConfig,
    design: &Design,
    traj: &Trajectory,
    threads: usize,
    out: &mut Vec<[[f64; W_MAX]; ROWS]>,
) {
    const {
        assert!(
            W <= W_MAX,
            "a model's duals are wider than the sweep's rows"
        )
    };
    // Every entry a step uses is written below: no clearing pass.
    out.resize(traj.segments.len(), [[0.0; W_MAX]; ROWS]);
    if threads < 2 || out.len() < PARALLEL_MIN_STEPS {
        jacobian_chunk::<M, N, W>(cfg, design, traj, 0, out);
        return;
    }
    let chunk = out.len().div_ceil(threads);
    std::thread::scope(|scope| {
        let mut chunks = out.chunks_mut(chunk).enumerate();
        let first = chunks.next();
        for (i, part) in chunks {
            scope.spawn(move || jacobian_chunk::<M, N, W>(cfg, design, traj, i * chunk, part));
        }
        if let Some((_, part)) = first {
            jacobian_chunk::<M, N, W>(cfg, design, traj, 0, part);
        }
    });
}

/// The Jacobians of steps `start..start + out.len()`.
fn jacobian_chunk<M: Duals<N, W>, const N: usize, const W: usize>(
    cfg: &SimConfig,
    design: &Design,
    traj: &Trajectory,
    start: usize,
    out: &mut [[[f64; W_MAX]; ROWS]],
) {
    let slots = M::SLOTS;
    let (cone, vehicle) = dual_vehicle::<N>(cfg, design, &slots);
    let mut env = Environment::new(&vehicle, cone, &cfg.wind, &cfg.bounds);
    let (cone_w, vehicle_w) = dual_vehicle::<W>(cfg, design, &slots);
    let mut env_w = Environment::new(&vehicle_w, cone_w, &cfg.wind, &cfg.bounds);
    let h = cfg.step_s;
    for (i, cols) in out.iter_mut().enumerate() {
        let k = start + i;
        let seg = &traj.segments[k];
        if seg.moves() {
            cfg.set_path_terms(&mut env_w, seg.grid_index);
            let wide = step_jacobian(traj, k, seg, h, &mut env_w, &cfg.entry, &slots);
            for (row, src) in cols.iter_mut().zip(wide) {
                row[..W].copy_from_slice(&src);
            }
        } else {
            cfg.set_path_terms(&mut env, seg.grid_index);
            let narrow = step_jacobian(traj, k, seg, h, &mut env, &cfg.entry, &slots);
            for (row, src) in cols.iter_mut().zip(narrow) {
                row[..N].copy_from_slice(&src);
                row[N..W].fill(0.0);
            }
        }
    }
}

mod point;
mod step;
pub use point::{PointPartials, constraint_partials, cutoff_partials, point_partials};
use step::{dual_vehicle, step_jacobian};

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
        let text = include_str!("../../examples/glide_parachute_qmax600.json");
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
            step_jacobians::<GlideParachute, 8, 10>(&cfg, &design, &traj, threads, &mut out);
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
