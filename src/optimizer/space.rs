//! The optimiser's variable space: pitch nodes and free design parameters,
//! in the metric of ALGORITHM.md §4, transformed so the metric is Euclidean.
//!
//! A variable vector `v` holds the free design parameters first and then the
//! pitch at every grid node (rad). Design first: the number of pitch nodes
//! changes as the cutoff time moves, and L-BFGS pairs of different lengths
//! must still line up component by component. The metric
//! `(dP)^2 = sum_n (w_n / T) dtheta_n^2 + sum_j (dp_j / sigma_j)^2 * design_weight`
//! (w_n the node's quadrature weight, T the glide duration) is applied by
//! scaling: `v~ = sqrt(W) v`. In those coordinates the least-norm constraint
//! step and the projected gradient of ALGORITHM.md §4 are plain linear algebra.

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
    /// Number of pitch variables (after the design ones).
    pub n_theta: usize,
    /// Cost gradient, scaled: g~ = W^-1/2 g.
    pub g: Vec<f64>,
    /// Constraint Jacobian rows, scaled by the tolerances and W^-1/2.
    pub a: [Vec<f64>; 3],
    /// psi over its tolerances.
    pub psi: [f64; 3],
    /// A~ A~^T and its inverse.
    pub m: Matrix3<f64>,
    pub b: Matrix3<f64>,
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
        let nodes = traj.pitch.theta_rad.len();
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
        let nv = sqrt_w.len();
        let pack = |theta: &[f64], design: &[f64; 3]| -> Vec<f64> {
            let mut out = Vec::with_capacity(nv);
            out.extend(free.index.iter().map(|&j| design[j]));
            out.extend_from_slice(&theta[..nodes]);
            for (o, s) in out.iter_mut().zip(&sqrt_w) {
                *o /= s;
            }
            out
        };
        let g = pack(&grads.cost_theta, &grads.cost_design);
        let a = [0, 1, 2].map(|i| {
            let mut row = pack(&grads.psi_theta[i], &grads.psi_design[i]);
            for r in row.iter_mut() {
                *r /= tol[i];
            }
            row
        });
        let mut m = Matrix3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                m[(i, j)] = dot(&a[i], &a[j]);
            }
        }
        let b = m.try_inverse()?;
        let psi = [psi[0] / tol[0], psi[1] / tol[1], psi[2] / tol[2]];
        Some(Linearisation {
            sqrt_w,
            n_design: free.index.len(),
            n_theta: nodes,
            g,
            a,
            psi,
            m,
            b,
        })
    }

    pub fn len(&self) -> usize {
        self.sqrt_w.len()
    }

    pub fn is_empty(&self) -> bool {
        self.sqrt_w.is_empty()
    }

    /// Least-norm step (scaled) that changes psi~ by `-gain * psi~`.
    pub fn constraint_step(&self, gain: f64) -> Vec<f64> {
        let rhs = Vector3::new(-self.psi[0], -self.psi[1], -self.psi[2]) * gain;
        let mu = self.b * rhs;
        let mut out = vec![0.0; self.len()];
        for i in 0..3 {
            axpy(&mut out, mu[i], &self.a[i]);
        }
        out
    }

    /// Least-norm step (scaled) that changes psi~ by `-psi_scaled`.
    pub fn correction_for(&self, psi_scaled: &[f64; 3]) -> Vec<f64> {
        let mu = self.b * Vector3::new(-psi_scaled[0], -psi_scaled[1], -psi_scaled[2]);
        let mut out = vec![0.0; self.len()];
        for i in 0..3 {
            axpy(&mut out, mu[i], &self.a[i]);
        }
        out
    }

    /// Levenberg-Marquardt step: `A~^T (M + mu tr(M)/3 I)^-1 (-gain psi~)`;
    /// for large `mu` it turns into steepest descent of |psi~|^2.
    pub fn damped_constraint_step(&self, gain: f64, mu: f64) -> Vec<f64> {
        let mut m = self.m;
        let shift = mu * self.m.trace() / 3.0;
        for i in 0..3 {
            m[(i, i)] += shift;
        }
        let rhs = Vector3::new(-self.psi[0], -self.psi[1], -self.psi[2]) * gain;
        let coef = m.try_inverse().map_or(Vector3::zeros(), |inv| inv * rhs);
        let mut out = vec![0.0; self.len()];
        for i in 0..3 {
            axpy(&mut out, coef[i], &self.a[i]);
        }
        out
    }

    /// Project a scaled vector onto the tangent space of the constraints.
    pub fn project(&self, v: &mut [f64]) {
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
        let r = Vector3::new(
            dot(&other.a[0], &other.g),
            dot(&other.a[1], &other.g),
            dot(&other.a[2], &other.g),
        );
        let nu = -(other.b * r);
        let mut out = self.g.clone();
        out.resize(self.len().max(other.len()), 0.0);
        for i in 0..3 {
            for (o, a) in out.iter_mut().zip(&self.a[i]) {
                *o += nu[i] * a;
            }
        }
        out
    }

    /// Apply a scaled step: new pitch and design.
    pub fn apply(
        &self,
        step: &[f64],
        theta: &[f64],
        design: &Design,
        free: &FreeDesign,
    ) -> (Vec<f64>, Design) {
        let mut new_theta = theta.to_vec();
        new_theta.resize(self.n_theta.max(theta.len()), *theta.last().unwrap_or(&0.0));
        let off = self.n_design;
        for n in 0..self.n_theta {
            new_theta[n] += step[off + n] / self.sqrt_w[off + n];
        }
        let mut p = design_array(design);
        for (k, &j) in free.index.iter().enumerate() {
            p[j] += step[k] / self.sqrt_w[k];
        }
        (new_theta, design_from_array(&p))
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
