//! Truncated Newton on the constraint tangent space: Steihaug's conjugate
//! gradient for `min g.d + d.Hd/2` subject to `|d| <= radius`, given only
//! Hessian-vector products (docs/algorithm.md §7: the stiff penalty valley needs
//! curvature that a first-order or limited-memory direction cannot hold).
//!
//! Pure linear algebra: the caller supplies the projected gradient and a
//! product `v -> P H P v`; keeping every iterate in the tangent space is the
//! caller's business (start from a projected gradient, project every product).

use super::space::{axpy, dot};

/// A Steihaug step and what it cost.
#[derive(Debug, Clone)]
pub struct NewtonStep {
    pub step: Vec<f64>,
    /// `H step`, so the model can be evaluated along scaled copies of the step.
    pub h_step: Vec<f64>,
    /// The step's length in the trust region's norm (the preconditioner's).
    pub length: f64,
    /// The step reached the trust-region boundary (or met negative curvature).
    pub on_boundary: bool,
    /// Hessian-vector products used.
    pub products: usize,
}

impl NewtonStep {
    /// Quadratic-model change `a g.d + a^2 d.Hd / 2` for the step scaled by `a`.
    pub fn model_change(&self, g: &[f64], a: f64) -> f64 {
        a * dot(g, &self.step) + 0.5 * a * a * dot(&self.step, &self.h_step)
    }
}

/// Steihaug-Toint conjugate gradient, preconditioned.
///
/// `precond(r)` applies `M^-1` and `metric(v)` applies `M` (symmetric
/// positive definite; identities give plain CG); the trust region is
/// `|d|_M <= radius` (Conn, Gould & Toint, *Trust-Region Methods*,
/// Alg. 7.5.1). The norms are evaluated, not carried by CG's recurrences:
/// the Hessian products are finite differences, not exactly symmetric, and
/// the recurrences drift. Stops at the boundary, on negative curvature,
/// when the preconditioned residual `sqrt(r.M^-1 r)` falls below `forcing`
/// times its start, after `max_products` products, or when a product fails
/// (`None` from `hess`: the caller could not evaluate it), returning the
/// last complete iterate. `None` only if not even the first product worked.
pub fn steihaug(
    g: &[f64],
    radius: f64,
    forcing: f64,
    max_products: usize,
    mut hess: impl FnMut(&[f64]) -> Option<Vec<f64>>,
    precond: impl Fn(&[f64]) -> Vec<f64>,
    metric: impl Fn(&[f64]) -> Vec<f64>,
) -> Option<NewtonStep> {
    let n = g.len();
    let mut z = vec![0.0; n];
    let mut hz = vec![0.0; n];
    let mut r = g.to_vec();
    let mut y = precond(&r);
    let mut ry = dot(&r, &y);
    let mut d: Vec<f64> = y.iter().map(|v| -v).collect();
    let start = ry.max(0.0).sqrt();
    let mut products = 0;
    let done = |z: Vec<f64>, hz: Vec<f64>, on_boundary, products| {
        let length = dot(&z, &metric(&z)).max(0.0).sqrt();
        Some(NewtonStep {
            step: z,
            h_step: hz,
            length,
            on_boundary,
            products,
        })
    };
    if start == 0.0 {
        return done(z, hz, false, 0);
    }
    while products < max_products {
        let Some(hd) = hess(&d) else {
            return if products == 0 {
                None
            } else {
                done(z, hz, false, products)
            };
        };
        products += 1;
        let dhd = dot(&d, &hd);
        let alpha = ry / dhd;
        let mut z_next = z.clone();
        axpy(&mut z_next, alpha, &d);
        if dhd <= 0.0 || dot(&z_next, &metric(&z_next)) >= radius * radius {
            // The boundary along d: |z + tau d|_M = radius.
            let (mz, md) = (metric(&z), metric(&d));
            let (zz, zd, dd) = (dot(&z, &mz), dot(&z, &md), dot(&d, &md));
            let disc = (zd * zd + dd * (radius * radius - zz)).max(0.0);
            let tau = (-zd + disc.sqrt()) / dd;
            axpy(&mut z, tau, &d);
            axpy(&mut hz, tau, &hd);
            return done(z, hz, true, products);
        }
        z = z_next;
        axpy(&mut hz, alpha, &hd);
        axpy(&mut r, alpha, &hd);
        y = precond(&r);
        let ry_next = dot(&r, &y);
        if ry_next.max(0.0).sqrt() <= forcing * start {
            return done(z, hz, false, products);
        }
        let beta = ry_next / ry;
        ry = ry_next;
        for (di, yi) in d.iter_mut().zip(&y) {
            *di = -yi + beta * *di;
        }
    }
    done(z, hz, false, products)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimizer::space::norm;

    fn plain(r: &[f64]) -> Vec<f64> {
        r.to_vec()
    }

    /// H = diag(1, 10, 100, 1000): an ill-conditioned convex quadratic.
    fn diag_product(v: &[f64]) -> Option<Vec<f64>> {
        Some(
            v.iter()
                .enumerate()
                .map(|(i, x)| 10f64.powi(i as i32) * x)
                .collect(),
        )
    }

    #[test]
    fn interior_solution_is_the_newton_step() {
        let g = [1.0, 1.0, 1.0, 1.0];
        // Residual 1e-9 |g| bounds the step error by 1e-9 |g| / lambda_min = 2e-9.
        let s = steihaug(&g, 100.0, 1e-9, 50, diag_product, plain, plain).unwrap();
        let exact = [-1.0, -0.1, -0.01, -0.001];
        for (a, b) in s.step.iter().zip(exact) {
            assert!((a - b).abs() < 2e-9, "{:?}", s.step);
        }
        // CG on 4 distinct eigenvalues finishes in 4 products.
        assert_eq!(s.products, 4);
        assert!(!s.on_boundary);
        // The model change equals -g.H^-1.g / 2.
        let m = s.model_change(&g, 1.0);
        assert!((m + 0.5 * 1.111).abs() < 1e-8, "{m}");
    }

    #[test]
    fn trust_region_bounds_the_step() {
        let g = [1.0, 1.0, 1.0, 1.0];
        let s = steihaug(&g, 0.5, 1e-12, 50, diag_product, plain, plain).unwrap();
        assert!((norm(&s.step) - 0.5).abs() < 1e-12);
        assert!(s.on_boundary);
        assert!(s.model_change(&g, 1.0) < 0.0);
    }

    #[test]
    fn negative_curvature_goes_to_the_boundary_downhill() {
        let g = [1.0, 0.0];
        let s = steihaug(
            &g,
            2.0,
            1e-12,
            50,
            |v: &[f64]| Some(vec![-v[0], v[1]]),
            plain,
            plain,
        )
        .unwrap();
        assert!(s.on_boundary);
        assert!((s.step[0] + 2.0).abs() < 1e-12, "{:?}", s.step);
        // The model falls by 2 (gradient) + 2 (curvature).
        assert!((s.model_change(&g, 1.0) + 4.0).abs() < 1e-12);
    }

    #[test]
    fn failed_product_keeps_last_iterate() {
        let g = [1.0, 1.0, 1.0, 1.0];
        assert!(steihaug(&g, 10.0, 1e-12, 50, |_: &[f64]| None, plain, plain).is_none());
        let mut calls = 0;
        let s = steihaug(
            &g,
            10.0,
            1e-12,
            50,
            |v: &[f64]| {
                calls += 1;
                if calls > 2 { None } else { diag_product(v) }
            },
            plain,
            plain,
        )
        .unwrap();
        assert_eq!(s.products, 2);
        // Two CG iterations already descend.
        assert!(s.model_change(&g, 1.0) < 0.0);
    }

    /// The exact inverse of H as preconditioner: one product to the Newton step.
    fn inverse_diag(r: &[f64]) -> Vec<f64> {
        r.iter()
            .enumerate()
            .map(|(i, x)| x / 10f64.powi(i as i32))
            .collect()
    }

    fn diag_metric(v: &[f64]) -> Vec<f64> {
        diag_product(v).unwrap()
    }

    #[test]
    fn exact_preconditioner_needs_one_product() {
        let g = [1.0, 1.0, 1.0, 1.0];
        let s = steihaug(
            &g,
            100.0,
            1e-12,
            50,
            diag_product,
            inverse_diag,
            diag_metric,
        )
        .unwrap();
        assert_eq!(s.products, 1);
        for (a, b) in s.step.iter().zip([-1.0, -0.1, -0.01, -0.001]) {
            assert!((a - b).abs() < 1e-14, "{:?}", s.step);
        }
        // |d|_M with M = H: sqrt(g.H^-1.g).
        assert!((s.length - 1.111f64.sqrt()).abs() < 1e-12, "{}", s.length);
    }

    #[test]
    fn preconditioned_trust_region_is_the_m_norm_ball() {
        let g = [1.0, 1.0, 1.0, 1.0];
        let s = steihaug(&g, 0.5, 1e-12, 50, diag_product, inverse_diag, diag_metric).unwrap();
        assert!(s.on_boundary);
        let m_norm = s
            .step
            .iter()
            .enumerate()
            .map(|(i, x)| 10f64.powi(i as i32) * x * x)
            .sum::<f64>()
            .sqrt();
        assert!((m_norm - 0.5).abs() < 1e-12, "{m_norm}");
        assert!((s.length - 0.5).abs() < 1e-12);
    }
}
