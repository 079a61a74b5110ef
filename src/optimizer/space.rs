//! The optimiser's variable space: control nodes and free design parameters,
//! in the metric of docs/algorithm.md §4, transformed so the metric is Euclidean.
//!
//! A variable vector `v` holds the free design parameters first and then the
//! grid control (the angle of attack at every grid node, rad; the pitch for a
//! trajectory flown by a pitch law). Design first: the number of nodes
//! changes as the cutoff time moves, and L-BFGS pairs of different lengths
//! must still line up component by component. The metric
//! `(dP)^2 = sum_n (w_n / T) du_n^2 + sum_j (dp_j / sigma_j)^2 * design_weight`
//! (w_n the node's quadrature weight, T the glide duration) is applied by
//! scaling: `v~ = sqrt(W) v`. In those coordinates the least-norm constraint
//! step and the projected gradient of docs/algorithm.md §4 are plain linear algebra.

use nalgebra::{DMatrix, DVector};

use crate::adjoint::{Gradients, NP};
use crate::dynamics::layout::DesignParam;
use crate::simulator::{Design, PoweredGrid, Trajectory};

/// Which design parameters are free: indices into `design_array`'s
/// `[cone, diameter, t_s1, t_s2, T_max, P]`.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeDesign {
    pub index: Vec<usize>,
    /// Scale of each design parameter: rad, m, s, s, N, kg.
    pub sigma: [f64; NP],
    /// Relative metric weight of design changes against pitch changes.
    pub design_weight: f64,
}

/// One linearisation: metric, gradient and constraint Jacobian in scaled coordinates.
///
/// The variables are the free design parameters, the glide's control
/// nodes, and in the powered problem the throttle nodes then the thrust
/// direction nodes of the powered grid. The constraints are the entry
/// state's three psi and, powered, the propellant match (docs/algorithm.md §12).
#[derive(Debug, Clone)]
pub struct Linearisation {
    /// sqrt of the metric weight of each variable.
    pub sqrt_w: Vec<f64>,
    /// Number of free design variables (the first ones).
    pub n_design: usize,
    /// Number of control-node variables (after the design ones).
    pub n_nodes: usize,
    /// Nodes of each powered-phase control (0 without one): throttle
    /// then direction, after the glide's.
    pub n_powered: usize,
    /// Cost gradient, scaled: g~ = W^-1/2 g.
    pub g: Vec<f64>,
    /// Constraint Jacobian rows, scaled by the tolerances and W^-1/2.
    pub a: Vec<Vec<f64>>,
    /// The constraints over their tolerances.
    pub psi: Vec<f64>,
    /// A~ A~^T and its inverse.
    pub m: DMatrix<f64>,
    pub b: DMatrix<f64>,
    /// Least-squares multipliers of the scaled constraints: g~ + A~^T nu = P g~.
    pub nu: DVector<f64>,
    /// Variables held fixed (control nodes on their bound): no step moves them.
    pub held: Vec<bool>,
    /// The constraint rows the corrections use, and `(rows rows^T)^-1`: with
    /// every node on the bound dropped, whichever way the cost pulls it, as a
    /// correction pushing one outward would be clipped and fall short.
    correction_rows: Vec<Vec<f64>>,
    correction_b: DMatrix<f64>,
    correction_m: DMatrix<f64>,
}

/// One functional's raw gradient, per block of variables.
#[derive(Debug, Clone, Copy)]
pub struct GradientRow<'a> {
    pub control: &'a [f64],
    pub design: &'a [f64; NP],
    pub throttle: &'a [f64],
    pub direction: &'a [f64],
}

/// The rows of the cost (first) and of every constraint.
pub fn gradient_rows(grads: &Gradients) -> Vec<GradientRow<'_>> {
    let empty: &[f64] = &[];
    let p = grads.powered.as_ref();
    let powered = |f: usize| {
        p.map_or((empty, empty), |p| {
            (p.throttle[f].as_slice(), p.direction[f].as_slice())
        })
    };
    let mut rows = Vec::with_capacity(5);
    let (throttle, direction) = powered(0);
    rows.push(GradientRow {
        control: &grads.cost_control,
        design: &grads.cost_design,
        throttle,
        direction,
    });
    for i in 0..3 {
        let (throttle, direction) = powered(i + 1);
        rows.push(GradientRow {
            control: &grads.psi_control[i],
            design: &grads.psi_design[i],
            throttle,
            direction,
        });
    }
    if let Some(p) = p {
        rows.push(GradientRow {
            // The match does not see the glide: no glide entries (zero).
            control: &[],
            design: &p.propellant_design,
            throttle: &p.throttle[4],
            direction: &p.direction[4],
        });
    }
    rows
}

/// Scale a raw gradient row into the optimiser's coordinates:
/// `W^-1/2 grad / divisor`. Nodes the gradient does not reach (a shorter
/// trajectory) count as zero.
fn pack(
    lin_shape: Shape,
    sqrt_w: &[f64],
    free: &FreeDesign,
    row: &GradientRow,
    divisor: f64,
) -> Vec<f64> {
    let at = |v: &[f64], n: usize| v.get(n).copied().unwrap_or(0.0);
    let mut out = Vec::with_capacity(sqrt_w.len());
    out.extend(free.index.iter().map(|&j| row.design[j]));
    out.extend((0..lin_shape.n_nodes).map(|n| at(row.control, n)));
    out.extend((0..lin_shape.n_powered).map(|n| at(row.throttle, n)));
    out.extend((0..lin_shape.n_powered).map(|n| at(row.direction, n)));
    for (o, s) in out.iter_mut().zip(sqrt_w) {
        *o /= s * divisor;
    }
    out
}

/// The sizes of a linearisation's blocks.
#[derive(Debug, Clone, Copy)]
struct Shape {
    n_nodes: usize,
    n_powered: usize,
}

/// Quadrature weight of the hat function of node `s_n` over `[a, b]`.
pub fn hat_weight(s_n: f64, h: f64, a: f64, b: f64) -> f64 {
    // integral of (1 - |s - s_n| / h) over [max(a, s_n - h), min(b, s_n + h)]
    let prim = |s: f64| {
        // antiderivative of the hat relative to s_n, valid on [s_n - h, s_n + h]
        let u = s - s_n;
        if u <= 0.0 {
            u + u * u / (2.0 * h)
        } else {
            u - u * u / (2.0 * h)
        }
    };
    let lo = a.max(s_n - h);
    let hi = b.min(s_n + h);
    if hi <= lo { 0.0 } else { prim(hi) - prim(lo) }
}

/// The glide interval `[start, end]` of a trajectory (time before landing).
pub fn glide_interval(traj: &Trajectory) -> (f64, f64) {
    let start = traj.switch_node.map_or(0.0, |k| traj.s[k]);
    (start, traj.duration_s())
}

/// The powered interval `[0, s2]` of a trajectory (empty without one).
pub fn powered_interval(traj: &Trajectory) -> (f64, f64) {
    (0.0, traj.ignition_node.map_or(0.0, |k| traj.s[k]))
}

/// The metric weights `sqrt(w_n / T)` of nodes `0..nodes` over `[a, b]`,
/// floored at half a step: a node that barely touches the interval (the one
/// past the cutoff, the one before a switch) must not be cheap to move, or
/// the step piles onto it and the problem turns non-smooth as the end moves.
fn node_weights(nodes: usize, h: f64, (a, b): (f64, f64)) -> impl Iterator<Item = f64> {
    let total = (b - a).max(h);
    (0..nodes).map(move |n| {
        let w = hat_weight(n as f64 * h, h, a, b);
        (w.max(0.5 * h) / total).sqrt()
    })
}

impl Linearisation {
    pub fn new(
        traj: &Trajectory,
        grads: &Gradients,
        free: &FreeDesign,
        tol: &[f64],
        psi: &[f64],
    ) -> Option<Linearisation> {
        let h = traj.pitch.step_s;
        let nodes = traj.control_nodes().len();
        let n_powered = traj.powered_grid.as_ref().map_or(0, |g| g.throttle.len());
        let mut sqrt_w = Vec::with_capacity(nodes + 2 * n_powered + NP);
        for &j in &free.index {
            sqrt_w.push(free.design_weight.sqrt() / free.sigma[j]);
        }
        sqrt_w.extend(node_weights(nodes, h, glide_interval(traj)));
        for _ in 0..2 {
            sqrt_w.extend(node_weights(n_powered, h, powered_interval(traj)));
        }
        let shape = Shape {
            n_nodes: nodes,
            n_powered,
        };
        let n_design = free.index.len();
        let rows = gradient_rows(grads);
        let g = pack(shape, &sqrt_w, free, &rows[0], 1.0);
        let a: Vec<Vec<f64>> = (0..psi.len())
            .map(|i| pack(shape, &sqrt_w, free, &rows[i + 1], tol[i]))
            .collect();
        let psi: Vec<f64> = psi.iter().zip(tol).map(|(p, t)| p / t).collect();
        let nc = psi.len();
        let held = vec![false; sqrt_w.len()];
        let mut lin = Linearisation {
            sqrt_w,
            n_design,
            n_nodes: nodes,
            n_powered,
            g,
            a,
            psi,
            m: DMatrix::zeros(nc, nc),
            b: DMatrix::zeros(nc, nc),
            nu: DVector::zeros(nc),
            held,
            correction_rows: Vec::new(),
            correction_b: DMatrix::zeros(nc, nc),
            correction_m: DMatrix::zeros(nc, nc),
        };
        if !lin.factor() {
            return None;
        }
        lin.correction_rows = lin.a.clone();
        (lin.correction_m, lin.correction_b) = (lin.m.clone(), lin.b.clone());
        Some(lin)
    }

    /// How many constraints there are.
    pub fn constraints(&self) -> usize {
        self.psi.len()
    }

    /// The index of the glide's node `n`, of the powered grid's throttle
    /// and direction node `n`.
    pub fn glide_index(&self, n: usize) -> usize {
        self.n_design + n
    }
    pub fn throttle_index(&self, n: usize) -> usize {
        self.n_design + self.n_nodes + n
    }
    pub fn direction_index(&self, n: usize) -> usize {
        self.n_design + self.n_nodes + self.n_powered + n
    }

    /// The powered phase's variables that shape the descent under the
    /// parachute (throttle and direction nodes, ignition time, full thrust),
    /// marked on top of `held`: what the corrections toward the constraints
    /// leave alone (see `driver`).
    pub fn with_powered_held(&self, held: &[bool], free: &FreeDesign) -> Vec<bool> {
        let mut out = held.to_vec();
        for (k, &j) in free.index.iter().enumerate() {
            if j == DesignParam::IgnitionTime.index() || j == DesignParam::MaxThrust.index() {
                out[k] = true;
            }
        }
        let start = self.throttle_index(0);
        out[start..start + 2 * self.n_powered].fill(true);
        out
    }

    /// The glide's node block and the powered direction block.
    pub fn glide_block(&self) -> std::ops::Range<usize> {
        self.n_design..self.n_design + self.n_nodes
    }
    pub fn direction_block(&self) -> std::ops::Range<usize> {
        let start = self.direction_index(0);
        start..start + self.n_powered
    }

    /// Keep the corrections off the marked variables (every node on or near
    /// the bound). False, and nothing changed, if the rest cannot move the
    /// constraints.
    pub fn hold_for_corrections(&mut self, held: &[bool]) -> bool {
        let mut rows = self.correction_rows.clone();
        for (k, _) in held.iter().enumerate().filter(|(_, h)| **h) {
            for row in rows.iter_mut() {
                row[k] = 0.0;
            }
        }
        let m = gram(&rows);
        let Some(b) = m.clone().try_inverse() else {
            return false;
        };
        (self.correction_rows, self.correction_m, self.correction_b) = (rows, m, b);
        true
    }

    /// `M = A~ A~^T`, its inverse and the multipliers; false if M is singular.
    fn factor(&mut self) -> bool {
        self.m = gram(&self.a);
        let Some(b) = self.m.clone().try_inverse() else {
            return false;
        };
        self.b = b;
        let ag = DVector::from_iterator(self.a.len(), self.a.iter().map(|r| dot(r, &self.g)));
        self.nu = -(&self.b * ag);
        true
    }

    /// Hold the marked variables where they are (control nodes on their
    /// bound whose descent direction points outward): their gradient and
    /// constraint entries are dropped, so every step, correction and
    /// projected gradient leaves them alone. False if the remaining variables
    /// cannot move the constraints (then nothing is held).
    pub fn hold(&mut self, held: &[bool]) -> bool {
        let saved = (self.g.clone(), self.a.clone(), self.held.clone());
        for (k, _) in held.iter().enumerate().filter(|(_, h)| **h) {
            self.g[k] = 0.0;
            for row in self.a.iter_mut() {
                row[k] = 0.0;
            }
        }
        self.held = held.to_vec();
        if self.factor() {
            return true;
        }
        (self.g, self.a, self.held) = saved;
        self.factor();
        false
    }

    pub fn len(&self) -> usize {
        self.sqrt_w.len()
    }

    pub fn is_empty(&self) -> bool {
        self.sqrt_w.is_empty()
    }

    /// Least-norm step (scaled) that changes psi~ by `-gain * psi~`.
    pub fn constraint_step(&self, gain: f64) -> Vec<f64> {
        let scaled: Vec<f64> = self.psi.iter().map(|p| p * gain).collect();
        self.correction_for(&scaled)
    }

    /// Least-norm step (scaled) that changes psi~ by `-psi_scaled`.
    pub fn correction_for(&self, psi_scaled: &[f64]) -> Vec<f64> {
        let rhs = DVector::from_iterator(psi_scaled.len(), psi_scaled.iter().map(|p| -p));
        let mu = &self.correction_b * rhs;
        let mut out = vec![0.0; self.len()];
        for (i, row) in self.correction_rows.iter().enumerate() {
            axpy(&mut out, mu[i], row);
        }
        out
    }

    /// Levenberg-Marquardt step: `A~^T (M + mu tr(M)/k I)^-1 (-gain psi~)`
    /// (k constraints); for large `mu` it turns into steepest descent of |psi~|^2.
    pub fn damped_constraint_step(&self, gain: f64, mu: f64) -> Vec<f64> {
        let nc = self.constraints();
        let mut m = self.correction_m.clone();
        let shift = mu * m.trace() / nc as f64;
        for i in 0..nc {
            m[(i, i)] += shift;
        }
        let rhs = DVector::from_iterator(nc, self.psi.iter().map(|p| -p * gain));
        let coef = m.try_inverse().map_or(DVector::zeros(nc), |inv| inv * rhs);
        let mut out = vec![0.0; self.len()];
        for (i, row) in self.correction_rows.iter().enumerate() {
            axpy(&mut out, coef[i], row);
        }
        out
    }

    /// Project a scaled vector onto the tangent space of the constraints
    /// (held variables zeroed).
    pub fn project(&self, v: &mut [f64]) {
        for (vi, _) in v.iter_mut().zip(&self.held).filter(|(_, h)| **h) {
            *vi = 0.0;
        }
        let r = DVector::from_iterator(self.a.len(), self.a.iter().map(|row| dot(row, v)));
        let mu = &self.b * r;
        for (i, row) in self.a.iter().enumerate() {
            axpy(v, -mu[i], row);
        }
    }

    /// Projected gradient P g~ (the Lagrangian gradient).
    pub fn projected_gradient(&self) -> Vec<f64> {
        let mut p = self.g.clone();
        self.project(&mut p);
        p
    }

    /// The Lagrangian gradient with given multipliers' constraint rows: g~ + A~^T nu,
    /// where nu are the multipliers of `other` (for L-BFGS pairs).
    pub fn lagrangian_gradient_with(&self, other: &Linearisation) -> Vec<f64> {
        let mut out = self.g.clone();
        out.resize(self.len().max(other.len()), 0.0);
        for (i, row) in self.a.iter().enumerate() {
            for (o, a) in out.iter_mut().zip(row) {
                *o += other.nu[i] * a;
            }
        }
        out
    }

    /// The Lagrangian gradient `g~ + A~^T nu` of another point's raw gradients,
    /// in this linearisation's metric and with its multipliers: differenced
    /// against [`Self::projected_gradient`], it gives a Hessian-vector product.
    pub fn lagrangian_gradient_of(
        &self,
        grads: &Gradients,
        free: &FreeDesign,
        tol: &[f64],
    ) -> Vec<f64> {
        let (sw, shape) = (&self.sqrt_w, self.shape());
        let rows = gradient_rows(grads);
        let mut out = pack(shape, sw, free, &rows[0], 1.0);
        for i in 0..self.constraints() {
            let row = pack(shape, sw, free, &rows[i + 1], tol[i]);
            axpy(&mut out, self.nu[i], &row);
        }
        out
    }

    fn shape(&self) -> Shape {
        Shape {
            n_nodes: self.n_nodes,
            n_powered: self.n_powered,
        }
    }

    /// Apply a scaled step: new control nodes, powered grid and design.
    pub fn apply(&self, step: &[f64], at: &Variables, free: &FreeDesign) -> OwnedVariables {
        let nodes = at.control;
        let mut new_nodes = nodes.to_vec();
        new_nodes.resize(self.n_nodes.max(nodes.len()), *nodes.last().unwrap_or(&0.0));
        for n in 0..self.n_nodes {
            let j = self.glide_index(n);
            new_nodes[n] += step[j] / self.sqrt_w[j];
        }
        let powered = at.powered.map(|g| {
            let mut g = g.extended_to(self.n_powered);
            for n in 0..self.n_powered {
                let (t, d) = (self.throttle_index(n), self.direction_index(n));
                g.throttle[n] += step[t] / self.sqrt_w[t];
                g.direction_rad[n] += step[d] / self.sqrt_w[d];
            }
            g
        });
        let mut p = design_array(at.design);
        for (k, &j) in free.index.iter().enumerate() {
            p[j] += step[k] / self.sqrt_w[k];
        }
        OwnedVariables {
            control: new_nodes,
            powered,
            design: design_from_array(&p),
        }
    }

    /// The design part of a scaled step, unscaled, in `design_array` order.
    pub fn design_change(&self, step: &[f64], free: &FreeDesign) -> [f64; NP] {
        let mut d = [0.0; NP];
        for (k, &j) in free.index.iter().enumerate() {
            d[j] = step[k] / self.sqrt_w[k];
        }
        d
    }
}

/// `rows rows^T`.
fn gram(rows: &[Vec<f64>]) -> DMatrix<f64> {
    let k = rows.len();
    DMatrix::from_fn(k, k, |i, j| dot(&rows[i], &rows[j]))
}

/// The optimiser's variables at a point, borrowed: glide control nodes,
/// the powered grid (powered problem) and the design.
#[derive(Debug, Clone, Copy)]
pub struct Variables<'a> {
    pub control: &'a [f64],
    pub powered: Option<&'a PoweredGrid>,
    pub design: &'a Design,
}

/// [`Variables`], owned: what a step produces.
#[derive(Debug, Clone)]
pub struct OwnedVariables {
    pub control: Vec<f64>,
    pub powered: Option<PoweredGrid>,
    pub design: Design,
}

/// `[cone (rad), diameter (m), t_s1 (s), t_s2 (s), T_max (N), P (kg)]`
/// ([`DesignParam`] order).
pub fn design_array(d: &Design) -> [f64; NP] {
    DesignParam::ALL.map(|p| d.get(p))
}

pub fn design_from_array(p: &[f64; NP]) -> Design {
    let mut d = Design::default();
    for (param, &v) in DesignParam::ALL.iter().zip(p) {
        d.set(*param, v);
    }
    d
}

pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub fn axpy(y: &mut [f64], a: f64, x: &[f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

pub fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hat_weights() {
        let h = 0.1;
        assert!((hat_weight(0.5, h, 0.0, 10.0) - h).abs() < 1e-15);
        assert!((hat_weight(0.0, h, 0.0, 10.0) - h / 2.0).abs() < 1e-15);
        // The partial last interval: node beyond the end gets a sliver.
        let w = hat_weight(1.0, h, 0.0, 0.95);
        assert!((w - 0.0125).abs() < 1e-12, "{w}");
        // Weights of all nodes add up to the interval length.
        let total: f64 = (0..=12)
            .map(|n| hat_weight(n as f64 * h, h, 0.23, 1.07))
            .sum();
        assert!((total - 0.84).abs() < 1e-12, "{total}");
    }
}
