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

use nalgebra::{Matrix3, Vector3};

use crate::adjoint::Gradients;
use crate::simulator::{Design, Trajectory};

/// Which design parameters are free: indices into `[cone, diameter, switch]`.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeDesign {
    pub index: Vec<usize>,
    /// Scale of each design parameter: rad, m, s.
    pub sigma: [f64; 3],
    /// Relative metric weight of design changes against pitch changes.
    pub design_weight: f64,
}

/// One linearisation: metric, gradient and constraint Jacobian in scaled coordinates.
#[derive(Debug, Clone)]
pub struct Linearisation {
    /// sqrt of the metric weight of each variable.
    pub sqrt_w: Vec<f64>,
    /// Number of free design variables (the first ones).
    pub n_design: usize,
    /// Number of control-node variables (after the design ones).
    pub n_nodes: usize,
    /// Cost gradient, scaled: g~ = W^-1/2 g.
    pub g: Vec<f64>,
    /// Constraint Jacobian rows, scaled by the tolerances and W^-1/2.
    pub a: [Vec<f64>; 3],
    /// psi over its tolerances.
    pub psi: [f64; 3],
    /// A~ A~^T and its inverse.
    pub m: Matrix3<f64>,
    pub b: Matrix3<f64>,
    /// Least-squares multipliers of the scaled constraints: g~ + A~^T nu = P g~.
    pub nu: Vector3<f64>,
    /// Variables held fixed (control nodes on their bound): no step moves them.
    pub held: Vec<bool>,
    /// The constraint rows the corrections use, and `(rows rows^T)^-1`: with
    /// every node on the bound dropped, whichever way the cost pulls it, as a
    /// correction pushing one outward would be clipped and fall short.
    correction_rows: [Vec<f64>; 3],
    correction_b: Matrix3<f64>,
    correction_m: Matrix3<f64>,
}

/// Scale raw gradients (per pitch node and per design parameter) into the
/// optimiser's coordinates: `W^-1/2 grad / divisor`. Nodes the gradient does
/// not reach (a shorter trajectory) count as zero.
fn pack(
    sqrt_w: &[f64],
    n_design: usize,
    free: &FreeDesign,
    nodes: &[f64],
    design: &[f64; 3],
    divisor: f64,
) -> Vec<f64> {
    let mut out = Vec::with_capacity(sqrt_w.len());
    out.extend(free.index.iter().map(|&j| design[j]));
    out.extend((0..sqrt_w.len() - n_design).map(|n| nodes.get(n).copied().unwrap_or(0.0)));
    for (o, s) in out.iter_mut().zip(sqrt_w) {
        *o /= s * divisor;
    }
    out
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

impl Linearisation {
    pub fn new(
        traj: &Trajectory,
        grads: &Gradients,
        free: &FreeDesign,
        tol: &[f64; 3],
        psi: &[f64; 3],
    ) -> Option<Linearisation> {
        let h = traj.pitch.step_s;
        let (a0, b0) = glide_interval(traj);
        let total = (b0 - a0).max(h);
        let nodes = traj.control_nodes().len();
        let mut sqrt_w = Vec::with_capacity(nodes + 3);
        for &j in &free.index {
            sqrt_w.push(free.design_weight.sqrt() / free.sigma[j]);
        }
        for n in 0..nodes {
            let w = hat_weight(n as f64 * h, h, a0, b0);
            // Floor at half a step: a node that barely touches the glide (the one
            // past the cutoff, the one before the switch) must not be cheap to move,
            // or the step piles onto it and the problem turns non-smooth as S moves.
            sqrt_w.push((w.max(0.5 * h) / total).sqrt());
        }
        let n_design = free.index.len();
        let g = pack(
            &sqrt_w,
            n_design,
            free,
            &grads.cost_control,
            &grads.cost_design,
            1.0,
        );
        let a = [0, 1, 2].map(|i| {
            pack(
                &sqrt_w,
                n_design,
                free,
                &grads.psi_control[i],
                &grads.psi_design[i],
                tol[i],
            )
        });
        let psi = [psi[0] / tol[0], psi[1] / tol[1], psi[2] / tol[2]];
        let held = vec![false; sqrt_w.len()];
        let mut lin = Linearisation {
            sqrt_w,
            n_design,
            n_nodes: nodes,
            g,
            a,
            psi,
            m: Matrix3::zeros(),
            b: Matrix3::zeros(),
            nu: Vector3::zeros(),
            held,
            correction_rows: [Vec::new(), Vec::new(), Vec::new()],
            correction_b: Matrix3::zeros(),
            correction_m: Matrix3::zeros(),
        };
        if !lin.factor() {
            return None;
        }
        lin.correction_rows = lin.a.clone();
        (lin.correction_m, lin.correction_b) = (lin.m, lin.b);
        Some(lin)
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
        let m = Matrix3::from_fn(|i, j| dot(&rows[i], &rows[j]));
        let Some(b) = m.try_inverse() else {
            return false;
        };
        (self.correction_rows, self.correction_m, self.correction_b) = (rows, m, b);
        true
    }

    /// `M = A~ A~^T`, its inverse and the multipliers; false if M is singular.
    fn factor(&mut self) -> bool {
        let a = &self.a;
        self.m = Matrix3::from_fn(|i, j| dot(&a[i], &a[j]));
        let Some(b) = self.m.try_inverse() else {
            return false;
        };
        self.b = b;
        let ag = Vector3::from_fn(|i, _| dot(&a[i], &self.g));
        self.nu = -(b * ag);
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
        self.correction_for(&self.psi.map(|p| p * gain))
    }

    /// Least-norm step (scaled) that changes psi~ by `-psi_scaled`.
    pub fn correction_for(&self, psi_scaled: &[f64; 3]) -> Vec<f64> {
        let mu = self.correction_b * Vector3::new(-psi_scaled[0], -psi_scaled[1], -psi_scaled[2]);
        let mut out = vec![0.0; self.len()];
        for i in 0..3 {
            axpy(&mut out, mu[i], &self.correction_rows[i]);
        }
        out
    }

    /// Levenberg-Marquardt step: `A~^T (M + mu tr(M)/3 I)^-1 (-gain psi~)`;
    /// for large `mu` it turns into steepest descent of |psi~|^2.
    pub fn damped_constraint_step(&self, gain: f64, mu: f64) -> Vec<f64> {
        let mut m = self.correction_m;
        let shift = mu * m.trace() / 3.0;
        for i in 0..3 {
            m[(i, i)] += shift;
        }
        let rhs = Vector3::new(-self.psi[0], -self.psi[1], -self.psi[2]) * gain;
        let coef = m.try_inverse().map_or(Vector3::zeros(), |inv| inv * rhs);
        let mut out = vec![0.0; self.len()];
        for i in 0..3 {
            axpy(&mut out, coef[i], &self.correction_rows[i]);
        }
        out
    }

    /// Project a scaled vector onto the tangent space of the constraints
    /// (held variables zeroed).
    pub fn project(&self, v: &mut [f64]) {
        for (vi, _) in v.iter_mut().zip(&self.held).filter(|(_, h)| **h) {
            *vi = 0.0;
        }
        let r = Vector3::new(dot(&self.a[0], v), dot(&self.a[1], v), dot(&self.a[2], v));
        let mu = self.b * r;
        for i in 0..3 {
            axpy(v, -mu[i], &self.a[i]);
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
        for i in 0..3 {
            for (o, a) in out.iter_mut().zip(&self.a[i]) {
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
        tol: &[f64; 3],
    ) -> Vec<f64> {
        let sw = &self.sqrt_w;
        let nd = self.n_design;
        let mut out = pack(sw, nd, free, &grads.cost_control, &grads.cost_design, 1.0);
        for i in 0..3 {
            let row = pack(
                sw,
                nd,
                free,
                &grads.psi_control[i],
                &grads.psi_design[i],
                tol[i],
            );
            axpy(&mut out, self.nu[i], &row);
        }
        out
    }

    /// Apply a scaled step: new control nodes and design.
    pub fn apply(
        &self,
        step: &[f64],
        nodes: &[f64],
        design: &Design,
        free: &FreeDesign,
    ) -> (Vec<f64>, Design) {
        let mut new_nodes = nodes.to_vec();
        new_nodes.resize(self.n_nodes.max(nodes.len()), *nodes.last().unwrap_or(&0.0));
        let off = self.n_design;
        for n in 0..self.n_nodes {
            new_nodes[n] += step[off + n] / self.sqrt_w[off + n];
        }
        let mut p = design_array(design);
        for (k, &j) in free.index.iter().enumerate() {
            p[j] += step[k] / self.sqrt_w[k];
        }
        (new_nodes, design_from_array(&p))
    }

    /// The design part of a scaled step, unscaled: `[d cone, d diameter, d t_s1]`.
    pub fn design_change(&self, step: &[f64], free: &FreeDesign) -> [f64; 3] {
        let mut d = [0.0; 3];
        for (k, &j) in free.index.iter().enumerate() {
            d[j] = step[k] / self.sqrt_w[k];
        }
        d
    }
}

/// `[cone (rad), diameter (m), t_s1 (s)]`.
pub fn design_array(d: &Design) -> [f64; 3] {
    [d.cone_half_angle_rad, d.parachute_diameter_m, -d.switch_s]
}

pub fn design_from_array(p: &[f64; 3]) -> Design {
    Design {
        cone_half_angle_rad: p[0],
        parachute_diameter_m: p[1],
        switch_s: -p[2],
    }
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
