//! The alpha-rate regulariser: `w * integral (d alpha / dt)^2 dt` (kg), on
//! the grid `w * sum_n (alpha_{n+1} - alpha_n)^2 / h`.
//!
//! Why: the coupled problem's cost is nearly flat in a few glide nodes (the
//! ones just before the switch and at the entry end), and without a price on
//! the rate the optimiser let alpha jump by up to 97 deg between adjacent
//! 0.025 s nodes. Such a history is no pitch program a vehicle can fly, and
//! RK4 integrates it poorly: the returned theta history, re-flown at half the
//! step, missed the entry state by 80 m. A small weight removes the jumps and
//! leaves the mass within round-off of the unregularised optimum (measured in
//! docs/validation.md). It is quadratic, so its gradient and Hessian are exact
//! and tridiagonal; it sums over every grid node, so it does not depend on
//! where the switch or the cutoff falls (nodes outside the glide only follow
//! their neighbours).

/// The regulariser for grid step `step_s` and weight `weight` (kg s / rad^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateSmoothing {
    pub weight: f64,
    pub step_s: f64,
}

impl RateSmoothing {
    /// The term's value (kg) for alpha (rad) on the grid.
    pub fn value(&self, alpha: &[f64]) -> f64 {
        let c = self.weight / self.step_s;
        alpha.windows(2).map(|w| c * (w[1] - w[0]).powi(2)).sum()
    }

    /// Add the term's gradient (kg / rad, per node) to `grad`.
    pub fn add_gradient(&self, alpha: &[f64], grad: &mut [f64]) {
        let c = 2.0 * self.weight / self.step_s;
        for (n, w) in alpha.windows(2).enumerate() {
            let d = c * (w[1] - w[0]);
            grad[n] -= d;
            grad[n + 1] += d;
        }
    }

    /// Solve `(I + S^-1 R S^-1) x = r` in place, `R` the term's Hessian and
    /// `S = diag(scale)` the optimiser's metric on the nodes: the CG
    /// preconditioner that takes the term's stiffness (it grows as
    /// `T / h^2`) out of the Newton step's conditioning. Held nodes are
    /// decoupled from their neighbours and keep their entry. Tridiagonal:
    /// one Thomas sweep, O(n).
    pub fn precondition(&self, scale: &[f64], held: &[bool], r: &mut [f64]) {
        let n = r.len();
        if n == 0 || self.weight == 0.0 {
            return;
        }
        let c = 2.0 * self.weight / self.step_s;
        // Multiply through by S: (S^2 + R) y = S r, x = S y.
        let link = |i: usize| linked(held, i);
        let mut diag: Vec<f64> = (0..n)
            .map(|i| {
                let mut d = scale[i] * scale[i];
                if i > 0 && link(i - 1) {
                    d += c;
                }
                if i + 1 < n && link(i) {
                    d += c;
                }
                d
            })
            .collect();
        let off = |i: usize| if link(i) { -c } else { 0.0 };
        let mut y: Vec<f64> = r.iter().zip(scale).map(|(ri, si)| ri * si).collect();
        for i in 1..n {
            let m = off(i - 1) / diag[i - 1];
            diag[i] -= m * off(i - 1);
            y[i] -= m * y[i - 1];
        }
        y[n - 1] /= diag[n - 1];
        for i in (0..n - 1).rev() {
            y[i] = (y[i] - off(i) * y[i + 1]) / diag[i];
        }
        for ((ri, yi), si) in r.iter_mut().zip(&y).zip(scale) {
            *ri = yi * si;
        }
    }

    /// `x + S^-1 R S^-1 x` in place: the metric [`Self::precondition`] inverts
    /// (the same cut links at held nodes).
    pub fn apply_metric(&self, scale: &[f64], held: &[bool], x: &mut [f64]) {
        let n = x.len();
        if n < 2 || self.weight == 0.0 {
            return;
        }
        let c = 2.0 * self.weight / self.step_s;
        let u: Vec<f64> = x.iter().zip(scale).map(|(xi, si)| xi / si).collect();
        for i in (0..n - 1).filter(|&i| linked(held, i)) {
            let f = c * (u[i] - u[i + 1]);
            x[i] += f / scale[i];
            x[i + 1] -= f / scale[i + 1];
        }
    }
}

/// Nodes `i` and `i + 1` are coupled by the term unless either is held.
fn linked(held: &[bool], i: usize) -> bool {
    !held[i] && !held[i + 1]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_is_the_rate_integral() {
        // alpha = 0.5 rad/s * t on a 0.1 s grid over 2 s: w * 0.25 * 2.
        let s = RateSmoothing {
            weight: 3.0,
            step_s: 0.1,
        };
        let alpha: Vec<f64> = (0..21).map(|n| 0.05 * n as f64).collect();
        assert!((s.value(&alpha) - 3.0 * 0.25 * 2.0).abs() < 1e-12);
    }

    #[test]
    fn gradient_matches_central_differences() {
        let s = RateSmoothing {
            weight: 1e-3,
            step_s: 0.025,
        };
        let alpha: Vec<f64> = (0..9).map(|n| (n as f64 * 0.7).sin()).collect();
        let mut grad = vec![0.0; alpha.len()];
        s.add_gradient(&alpha, &mut grad);
        let h = 1e-6;
        for n in 0..alpha.len() {
            let mut up = alpha.clone();
            let mut down = alpha.clone();
            up[n] += h;
            down[n] -= h;
            let fd = (s.value(&up) - s.value(&down)) / (2.0 * h);
            // The term is quadratic: central differences are exact up to round-off.
            assert!(
                (fd - grad[n]).abs() <= 1e-7 * grad[n].abs().max(1e-3),
                "{n}"
            );
        }
    }

    /// A term, a metric scale and a right-hand side for the linear-algebra tests.
    fn fixture() -> (RateSmoothing, [f64; 5], [f64; 5]) {
        let s = RateSmoothing {
            weight: 2e-3,
            step_s: 0.05,
        };
        (s, [0.3, 0.5, 0.2, 0.4, 0.6], [1.0, -2.0, 0.5, 3.0, 0.25])
    }

    #[test]
    fn preconditioner_inverts_identity_plus_scaled_hessian() {
        let (s, scale, r) = fixture();
        let held = [false, false, true, false, false];
        let mut x = r;
        s.precondition(&scale, &held, &mut x);
        // Apply (I + S^-1 R S^-1) by hand, the held node's links cut: back to r.
        let c = 2.0 * s.weight / s.step_s;
        for i in 0..5usize {
            let mut rv = 0.0;
            for j in [i.wrapping_sub(1), i + 1] {
                if j < 5 && !held[i] && !held[j] {
                    rv += c * (x[i] / scale[i] - x[j] / scale[j]);
                }
            }
            let back = x[i] + rv / scale[i];
            assert!((back - r[i]).abs() < 1e-12, "{i}: {back} vs {}", r[i]);
        }
    }

    #[test]
    fn metric_is_the_preconditioners_inverse() {
        let (s, scale, r) = fixture();
        let held = [false, true, false, false, false];
        let mut x = r;
        s.precondition(&scale, &held, &mut x);
        s.apply_metric(&scale, &held, &mut x);
        for (a, b) in x.iter().zip(r) {
            assert!((a - b).abs() < 1e-12, "{x:?}");
        }
    }
}
