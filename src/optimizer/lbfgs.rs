//! L-BFGS two-loop recursion on the projected (Lagrangian) gradient.
//!
//! docs/algorithm.md §7.7: plain steepest descent crawls along the stiff penalty
//! valley of a bounded case; a quasi-Newton direction on the tangent space
//! of the constraints takes the curvature into account.

use std::collections::VecDeque;

use super::space::dot;

#[derive(Debug, Clone)]
pub struct Lbfgs {
    memory: usize,
    pairs: VecDeque<(Vec<f64>, Vec<f64>, f64)>,
}

impl Lbfgs {
    pub fn new(memory: usize) -> Self {
        Lbfgs {
            memory,
            pairs: VecDeque::with_capacity(memory),
        }
    }

    pub fn clear(&mut self) {
        self.pairs.clear();
    }

    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Store a pair `s` (step), `y` (gradient change); skipped unless `s.y > 0`.
    pub fn push(&mut self, s: Vec<f64>, y: Vec<f64>) -> bool {
        let sy = dot(&s, &y);
        if !sy.is_finite() || sy <= 1e-12 * dot(&s, &s).sqrt() * dot(&y, &y).sqrt() {
            return false;
        }
        if self.pairs.len() == self.memory {
            self.pairs.pop_front();
        }
        self.pairs.push_back((s, y, 1.0 / sy));
        true
    }

    /// `-H g` for the stored pairs (vectors of different lengths are zero-padded).
    pub fn direction(&self, g: &[f64]) -> Vec<f64> {
        let n = g.len();
        let at = |v: &Vec<f64>, i: usize| if i < v.len() { v[i] } else { 0.0 };
        let dotp = |a: &Vec<f64>, b: &[f64]| (0..n).map(|i| at(a, i) * b[i]).sum::<f64>();
        let mut q = g.to_vec();
        let mut alphas = Vec::with_capacity(self.pairs.len());
        for (s, y, rho) in self.pairs.iter().rev() {
            let a = rho * dotp(s, &q);
            for (i, qi) in q.iter_mut().enumerate() {
                *qi -= a * at(y, i);
            }
            alphas.push(a);
        }
        if let Some((s, y, _)) = self.pairs.back() {
            let gamma = dot(s, y) / dot(y, y);
            for qi in q.iter_mut() {
                *qi *= gamma;
            }
        }
        for ((s, y, rho), a) in self.pairs.iter().zip(alphas.into_iter().rev()) {
            let b = rho * dotp(y, &q);
            for (i, qi) in q.iter_mut().enumerate() {
                *qi += (a - b) * at(s, i);
            }
        }
        for qi in q.iter_mut() {
            *qi = -*qi;
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_newton_step_on_a_quadratic() {
        // f = 0.5 x^T diag(1, 10, 100) x: after 3 exact pairs L-BFGS is Newton.
        let d = [1.0, 10.0, 100.0];
        let grad = |x: &[f64]| x.iter().zip(d).map(|(a, b)| a * b).collect::<Vec<_>>();
        let mut l = Lbfgs::new(5);
        for e in 0..3 {
            let mut s = vec![0.0; 3];
            s[e] = 1.0;
            let y = grad(&s);
            assert!(l.push(s, y));
        }
        let x = [1.0, 1.0, 1.0];
        let p = l.direction(&grad(&x));
        for i in 0..3 {
            assert!((p[i] + x[i]).abs() < 1e-12, "{p:?}");
        }
    }
}
