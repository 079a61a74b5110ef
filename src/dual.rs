//! Forward-mode automatic differentiation: a [`Scalar`] trait the models are
//! written over, implemented by `f64` (plain evaluation) and by [`Dual`]
//! (value plus `N` partial derivatives, for the Jacobians of docs/algorithm.md §2–3).
//!
//! Hand-rolled rather than a crate: the models need a dozen operations, and a
//! fixed-size `[f64; N]` lets the compiler vectorise the derivative lanes.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The arithmetic the models use.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant (all derivatives zero).
    fn cst(v: f64) -> Self;
    /// The value, for branch decisions and validity checks.
    fn re(&self) -> f64;
    fn exp(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn tan(self) -> Self;
    /// `(sin, cos)` in one evaluation.
    fn sin_cos(self) -> (Self, Self);
    fn sqrt(self) -> Self;
    fn cbrt(self) -> Self;
    fn powi(self, n: i32) -> Self;
    /// Natural logarithm (of a positive value).
    fn ln(self) -> Self;
    /// `self^p` for a real exponent (of a positive value).
    fn powf(self, p: f64) -> Self;
    /// `atan2(self, x)`, self being the ordinate.
    fn atan2(self, x: Self) -> Self;
    /// `max(self, 0)`, with derivative zero on the flat side.
    fn pos(self) -> Self {
        if self.re() > 0.0 {
            self
        } else {
            Self::cst(0.0)
        }
    }
    /// A C2 version of `max(self, 0)^2`: zero below `-delta`, the cubic
    /// `(u + delta)^3 / (6 delta)` across `(-delta, delta)`, `u^2 + delta^2 / 3`
    /// above (value, slope and curvature continuous at both joins).
    fn smooth_hinge_sq(self, delta: f64) -> Self {
        let u = self.re();
        if u <= -delta {
            Self::cst(0.0)
        } else if u < delta {
            let a = self + delta;
            a * a * a * (1.0 / (6.0 * delta))
        } else {
            self * self + delta * delta / 3.0
        }
    }
    fn abs(self) -> Self {
        if self.re() < 0.0 { -self } else { self }
    }
}

impl Scalar for f64 {
    #[inline(always)]
    fn cst(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn re(&self) -> f64 {
        *self
    }
    #[inline(always)]
    fn exp(self) -> Self {
        f64::exp(self)
    }
    #[inline(always)]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline(always)]
    fn tan(self) -> Self {
        f64::tan(self)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn cbrt(self) -> Self {
        f64::cbrt(self)
    }
    #[inline(always)]
    fn powi(self, n: i32) -> Self {
        f64::powi(self, n)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        f64::ln(self)
    }
    #[inline(always)]
    fn powf(self, p: f64) -> Self {
        f64::powf(self, p)
    }
    #[inline(always)]
    fn atan2(self, x: Self) -> Self {
        f64::atan2(self, x)
    }
}

/// A value with `N` first partial derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual<const N: usize> {
    pub re: f64,
    pub eps: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// The `i`-th independent variable with value `v`.
    pub fn var(v: f64, i: usize) -> Self {
        let mut eps = [0.0; N];
        eps[i] = 1.0;
        Dual { re: v, eps }
    }

    /// A value with given derivatives.
    pub fn new(re: f64, eps: [f64; N]) -> Self {
        Dual { re, eps }
    }

    /// `f(self)` given `f(re)` and `f'(re)`.
    #[inline(always)]
    fn chain(self, f: f64, df: f64) -> Self {
        let mut eps = self.eps;
        for e in eps.iter_mut() {
            *e *= df;
        }
        Dual { re: f, eps }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(o.eps) {
            *e += b;
        }
        Dual {
            re: self.re + o.re,
            eps,
        }
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(o.eps) {
            *e -= b;
        }
        Dual {
            re: self.re - o.re,
            eps,
        }
    }
}

impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        let mut eps = [0.0; N];
        for ((e, a), b) in eps.iter_mut().zip(self.eps).zip(o.eps) {
            *e = a * o.re + b * self.re;
        }
        Dual {
            re: self.re * o.re,
            eps,
        }
    }
}

impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        let q = self.re * inv;
        let mut eps = [0.0; N];
        for ((e, a), b) in eps.iter_mut().zip(self.eps).zip(o.eps) {
            *e = (a - q * b) * inv;
        }
        Dual { re: q, eps }
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.chain(-self.re, -1.0)
    }
}

impl<const N: usize> Add<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: f64) -> Self {
        Dual {
            re: self.re + o,
            eps: self.eps,
        }
    }
}

impl<const N: usize> Sub<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: f64) -> Self {
        Dual {
            re: self.re - o,
            eps: self.eps,
        }
    }
}

impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: f64) -> Self {
        self.chain(self.re * o, o)
    }
}

impl<const N: usize> Div<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: f64) -> Self {
        self * (1.0 / o)
    }
}

impl<const N: usize> Scalar for Dual<N> {
    #[inline(always)]
    fn cst(v: f64) -> Self {
        Dual {
            re: v,
            eps: [0.0; N],
        }
    }
    #[inline(always)]
    fn re(&self) -> f64 {
        self.re
    }
    #[inline(always)]
    fn exp(self) -> Self {
        let e = self.re.exp();
        self.chain(e, e)
    }
    #[inline(always)]
    fn sin(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(s, c)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(c, -s)
    }
    #[inline(always)]
    fn tan(self) -> Self {
        let t = self.re.tan();
        self.chain(t, 1.0 + t * t)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.re.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        self.chain(r, 0.5 / r)
    }
    #[inline(always)]
    fn cbrt(self) -> Self {
        let r = self.re.cbrt();
        self.chain(r, 1.0 / (3.0 * r * r))
    }
    #[inline(always)]
    fn powi(self, n: i32) -> Self {
        let p = self.re.powi(n - 1);
        self.chain(p * self.re, n as f64 * p)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        self.chain(self.re.ln(), 1.0 / self.re)
    }
    #[inline(always)]
    fn powf(self, p: f64) -> Self {
        let q = self.re.powf(p - 1.0);
        self.chain(q * self.re, p * q)
    }
    #[inline(always)]
    fn atan2(self, x: Self) -> Self {
        // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
        let y = self;
        let r2 = x.re * x.re + y.re * y.re;
        let mut eps = [0.0; N];
        for ((e, dy), dx) in eps.iter_mut().zip(y.eps).zip(x.eps) {
            *e = (x.re * dy - y.re * dx) / r2;
        }
        Dual {
            re: y.re.atan2(x.re),
            eps,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type D = Dual<2>;

    fn check(f: impl Fn(D) -> D, g: impl Fn(f64) -> f64, x: f64) {
        let d = f(D::var(x, 0));
        let h = 1e-6 * x.abs().max(1.0);
        let fd = (g(x + h) - g(x - h)) / (2.0 * h);
        assert!((d.re - g(x)).abs() < 1e-12 * g(x).abs().max(1.0));
        assert!(
            (d.eps[0] - fd).abs() < 1e-7 * fd.abs().max(1.0),
            "{} vs {fd}",
            d.eps[0]
        );
        assert_eq!(d.eps[1], 0.0);
    }

    #[test]
    fn elementary_derivatives_match_differences() {
        for &x in &[0.3, 1.7, -0.8] {
            check(|d| d.sin(), f64::sin, x);
            check(|d| d.cos(), f64::cos, x);
            check(|d| d.tan(), f64::tan, x);
            check(|d| d.sin_cos().0, f64::sin, x);
            check(|d| d.sin_cos().1, f64::cos, x);
            check(|d| d.exp(), f64::exp, x);
            check(|d| d.cbrt(), f64::cbrt, x);
            check(|d| d.powi(3), |v| v.powi(3), x);
            check(|d| (d * d + 0.5).ln(), |v| (v * v + 0.5).ln(), x);
            check(
                |d| (d * d + 0.5).powf(3.07),
                |v| (v * v + 0.5).powf(3.07),
                x,
            );
            check(|d| (d * d + 1.0).sqrt(), |v| (v * v + 1.0).sqrt(), x);
            check(
                |d| (d * 2.0 - 1.0) / (d * d + 3.0),
                |v| (2.0 * v - 1.0) / (v * v + 3.0),
                x,
            );
            check(|d| d.atan2(D::cst(0.7) - d), |v| v.atan2(0.7 - v), x);
            check(|d| D::cst(0.4).atan2(d), |v| 0.4f64.atan2(v), x);
        }
    }

    #[test]
    fn smooth_hinge_is_c2_and_matches_the_hinge_away_from_it() {
        let delta = 0.5;
        let f = |u: f64| u.smooth_hinge_sq(delta);
        for &u in &[-0.7, -0.2, 0.1, 0.45, 0.8, 3.0] {
            check(|d| d.smooth_hinge_sq(delta), f, u);
        }
        // Value, slope and curvature continuous across both joins.
        for join in [-delta, delta] {
            let (lo, hi) = (join - 1e-9, join + 1e-9);
            assert!((f(lo) - f(hi)).abs() < 1e-8);
            let slope = |u: f64| D::var(u, 0).smooth_hinge_sq(delta).eps[0];
            assert!((slope(lo) - slope(hi)).abs() < 1e-8);
            let h = 1e-5;
            let curv = |u: f64| (slope(u + h) - slope(u - h)) / (2.0 * h);
            assert!((curv(join - 2.0 * h) - curv(join + 2.0 * h)).abs() < 1e-3);
        }
        assert_eq!(f(-0.6), 0.0);
        // Beyond the rounding: the thesis' square plus delta^2 / 3.
        assert!((f(2.0) - (4.0 + delta * delta / 3.0)).abs() < 1e-15);
        // Never below the hinge it rounds.
        for k in 0..100 {
            let u = -1.0 + 0.02 * k as f64;
            assert!(f(u) >= u.max(0.0).powi(2) - 1e-15, "{u}");
        }
    }

    #[test]
    fn two_variables() {
        let a = D::var(2.0, 0);
        let b = D::var(3.0, 1);
        let p = a * b - a / b;
        assert!((p.eps[0] - (3.0 - 1.0 / 3.0)).abs() < 1e-15);
        assert!((p.eps[1] - (2.0 + 2.0 / 9.0)).abs() < 1e-15);
    }
}
