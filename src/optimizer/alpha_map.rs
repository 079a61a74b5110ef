//! The optimiser's control variable at a grid node and the angle of attack
//! it flies (docs/algorithm.md §10).
//!
//! Under [`AlphaBox::ActiveSet`] the control is alpha itself and the box is
//! kept by projection and a held set (`active_set`). Under
//! [`AlphaBox::Substitution`] it is `u` with `alpha = L sin(u / L)`,
//! `L = alpha_max`: every `u` flies inside the box, so there is no held set
//! to grow and shrink node by node. Near `alpha = 0` the map is the identity
//! to second order, so the metric and the trust radius keep their meaning.
//! A node pressed onto the bound (`u / L -> pi/2`) sees its gradient fall
//! with `cos(u / L)` and a curvature `|dJ/dalpha| / L` in `u`: Newton's
//! method converges to it like to any interior minimum.

use crate::case::AlphaBox;

/// `|alpha| / L` at most for the control a flown alpha maps back to: a node
/// exactly on the bound would sit on the map's fold (`cos = 0`), where its
/// gradient vanishes whichever way the cost pulls it, and never leave.
const INTERIOR: f64 = 0.999;

/// The map from control to alpha (rad) for one solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlphaMap {
    pub kind: AlphaBox,
    /// alpha_max (rad).
    pub limit: f64,
}

impl AlphaMap {
    pub fn new(kind: AlphaBox, limit: f64) -> Self {
        AlphaMap { kind, limit }
    }

    /// Whether nodes on the bound are held by the active set.
    pub fn holds_nodes(&self) -> bool {
        self.kind == AlphaBox::ActiveSet
    }

    /// The alpha (rad) a control flies. The identity is not clamped here: a
    /// Hessian probe may cross the bound by its tiny step, and clamped its
    /// difference would be one-sided (trial points are clamped by the caller).
    pub fn alpha(&self, u: f64) -> f64 {
        match self.kind {
            AlphaBox::ActiveSet => u,
            AlphaBox::Substitution => self.limit * (u / self.limit).sin(),
        }
    }

    /// The control that flies `alpha` (its principal branch, a hair inside
    /// the bound: see [`INTERIOR`]).
    pub fn control(&self, alpha: f64) -> f64 {
        match self.kind {
            AlphaBox::ActiveSet => alpha,
            AlphaBox::Substitution => {
                self.limit * (alpha / self.limit).clamp(-INTERIOR, INTERIOR).asin()
            }
        }
    }

    /// `d alpha / d u`.
    pub fn slope(&self, u: f64) -> f64 {
        match self.kind {
            AlphaBox::ActiveSet => 1.0,
            AlphaBox::Substitution => (u / self.limit).cos(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine() -> AlphaMap {
        AlphaMap::new(AlphaBox::Substitution, 60f64.to_radians())
    }

    #[test]
    fn every_control_flies_inside_the_box() {
        let m = sine();
        for k in -400..=400 {
            let u = k as f64 * 0.01;
            assert!(m.alpha(u).abs() <= m.limit * (1.0 + 1e-15), "{u}");
        }
    }

    #[test]
    fn control_inverts_alpha_inside_the_box() {
        let m = sine();
        for k in -50..=50 {
            let a = k as f64 * 0.02;
            assert!((m.alpha(m.control(a)) - a).abs() < 1e-14, "{a}");
        }
        // On the bound the control stays off the fold.
        let u = m.control(m.limit);
        assert!(m.slope(u) > 0.04, "{}", m.slope(u));
        assert!((m.alpha(u) - INTERIOR * m.limit).abs() < 1e-14);
    }

    #[test]
    fn slope_matches_central_differences() {
        let m = sine();
        for &u in &[-1.5, -0.3, 0.0, 0.7, 1.0, 1.6] {
            let h = 1e-6;
            let fd = (m.alpha(u + h) - m.alpha(u - h)) / (2.0 * h);
            assert!(
                (fd - m.slope(u)).abs() < 1e-9,
                "{u}: {fd} vs {}",
                m.slope(u)
            );
        }
    }

    #[test]
    fn the_map_is_the_identity_near_zero() {
        let m = sine();
        // alpha = u - u^3 / (6 L^2) + ...
        let u = 0.05;
        assert!((m.alpha(u) - u).abs() < u.powi(3) / (6.0 * m.limit.powi(2)) * 1.01);
        assert_eq!(m.slope(0.0), 1.0);
    }

    #[test]
    fn the_active_set_map_is_the_identity() {
        let m = AlphaMap::new(AlphaBox::ActiveSet, 1.0);
        assert_eq!(m.alpha(1.3), 1.3);
        assert_eq!(m.control(-0.4), -0.4);
        assert_eq!(m.slope(7.0), 1.0);
        assert!(m.holds_nodes() && !sine().holds_nodes());
    }
}
