//! Aerodynamic coefficients (docs/model.md §6).

use crate::dual::Scalar;

/// Ratio of specific heats in Pike's cone formula, and the Newtonian constant k.
pub const PIKE_GAMMA: f64 = 1.3;
pub const NEWTONIAN_K: f64 = 2.0;
/// Flat-disk drag of the lander (3.18), all Mach numbers.
pub const LANDER_DRAG_COEFFICIENT: f64 = 1.18;
/// Mach range of the Viking parachute fit (3.19).
pub const PARACHUTE_MACH_MIN: f64 = 0.1;
pub const PARACHUTE_MACH_MAX: f64 = 2.6;
const MACH_JOIN_1: f64 = 0.80563;
const MACH_JOIN_2: f64 = 1.01123;
/// Line-length ratio beyond which K_CD is constant (3.21).
pub const KCD_FLAT_FROM: f64 = 4.95;

/// Zero-alpha drag of the cone, `2 (g+1)(g+7)/(g+3)^2 sin^2(delta_c)` (§6.1).
#[inline]
pub fn cone_zero_alpha_drag<S: Scalar>(cone_half_angle_rad: S) -> S {
    let g = PIKE_GAMMA;
    let factor = 2.0 * (g + 1.0) * (g + 7.0) / ((g + 3.0) * (g + 3.0));
    let s = cone_half_angle_rad.sin();
    s * s * factor
}

/// Newtonian cone `(C_D, C_L)` at angle of attack `alpha_rad`, given `C_Do` (§6.1, 3.15–3.16).
#[inline]
pub fn cone_coefficients<S: Scalar>(cdo: S, alpha_rad: S) -> (S, S) {
    cone_coefficients_cs(cdo, alpha_rad.cos(), alpha_rad.sin())
}

/// [`cone_coefficients`] from `cos(alpha)` and `sin(alpha)`.
#[inline]
pub fn cone_coefficients_cs<S: Scalar>(cdo: S, c: S, s: S) -> (S, S) {
    let k = NEWTONIAN_K;
    let c2 = c * c;
    let s2 = s * s;
    let cd = cdo * (c * (c2 * 2.5 - 1.5)) + c * s2 * (1.5 * k);
    let cl = cdo * (s * (S::cst(0.5) - c2 * 2.5)) + s * (c2 * 2.0 - s2) * (0.5 * k);
    (cd, cl)
}

/// Is the Mach number inside the parachute fit?
pub fn parachute_mach_in_range(mach: f64) -> bool {
    mach > PARACHUTE_MACH_MIN && mach <= PARACHUTE_MACH_MAX
}

/// The three pieces of the Viking disk-gap-band fit (3.19), in Mach order.
/// Its second join is a kink (the slope falls from 4.15 to 0.92); a step of
/// the integrator that straddles it is split there (docs/algorithm.md §2),
/// and each part flies one piece.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DragFitPiece {
    /// `M <= 0.80563`: constant.
    Subsonic,
    /// `0.80563 < M <= 1.01123`: the transonic quintic.
    Transonic,
    /// `M > 1.01123`: the supersonic quintic.
    Supersonic,
}

impl DragFitPiece {
    /// The piece that holds Mach number `mach`.
    pub fn of_mach(mach: f64) -> DragFitPiece {
        if mach <= MACH_JOIN_1 {
            DragFitPiece::Subsonic
        } else if mach <= MACH_JOIN_2 {
            DragFitPiece::Transonic
        } else {
            DragFitPiece::Supersonic
        }
    }

    /// The Mach number of the join between this piece and an adjacent one.
    pub fn join_with(self, other: DragFitPiece) -> Option<f64> {
        use DragFitPiece::*;
        match (self, other) {
            (Subsonic, Transonic) | (Transonic, Subsonic) => Some(MACH_JOIN_1),
            (Transonic, Supersonic) | (Supersonic, Transonic) => Some(MACH_JOIN_2),
            _ => None,
        }
    }
}

/// Viking disk-gap-band drag `C_Dpa(M)` (3.19). Caller checks the range.
#[inline]
pub fn parachute_drag_vs_mach<S: Scalar>(mach: S) -> S {
    parachute_drag_on_piece(mach, DragFitPiece::of_mach(mach.re()))
}

/// One piece of the fit (3.19), whatever the Mach number: a step split at
/// a join evaluates each part on its own piece, so its stages, which may
/// stray a hair across the join, see a smooth function.
#[inline]
pub fn parachute_drag_on_piece<S: Scalar>(mach: S, piece: DragFitPiece) -> S {
    match piece {
        DragFitPiece::Subsonic => S::cst(0.60355),
        DragFitPiece::Transonic => {
            horner(mach, &[-16.599, 174.51, -633.3, 1060.9, -837.26, 252.28])
        }
        DragFitPiece::Supersonic => {
            horner(mach, &[0.79939, -5.7367, 12.214, -9.5059, 3.1789, -0.3893])
        }
    }
}

/// Line-length correction `K_CD(l_e / D0)` (3.21).
#[inline]
pub fn line_length_correction<S: Scalar>(line_over_diameter: S) -> S {
    if line_over_diameter.re() >= KCD_FLAT_FROM {
        S::cst(1.08168)
    } else {
        horner(line_over_diameter, &[0.54707, 0.41093, -0.10055, 0.00795])
    }
}

/// `c[0] + c[1] x + c[2] x^2 + ...`
#[inline]
fn horner<S: Scalar>(x: S, c: &[f64]) -> S {
    let mut acc = S::cst(c[c.len() - 1]);
    for &ci in c[..c.len() - 1].iter().rev() {
        acc = acc * x + ci;
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dual::Dual;

    fn coeffs(delta_deg: f64, alpha_deg: f64) -> (f64, f64) {
        cone_coefficients(
            cone_zero_alpha_drag(delta_deg.to_radians()),
            alpha_deg.to_radians(),
        )
    }

    #[test]
    fn pike_factor() {
        let f = cone_zero_alpha_drag(std::f64::consts::FRAC_PI_2);
        assert!((f - 2.0649).abs() < 1e-4, "{f}");
    }

    #[test]
    fn cone_checks_at_19_5_deg() {
        assert!((coeffs(19.5, 0.0).0 - 0.23).abs() < 0.005);
        assert!(
            (coeffs(19.5, 45.0).0 - 1.02).abs() < 0.005,
            "{}",
            coeffs(19.5, 45.0).0
        );
        let (mut best_a, mut best_cl) = (0.0, f64::MIN);
        for i in 0..=9000 {
            let a = i as f64 / 100.0;
            let cl = coeffs(19.5, a).1;
            if cl > best_cl {
                (best_a, best_cl) = (a, cl);
            }
        }
        assert!((best_cl - 0.47).abs() < 0.005, "{best_cl}");
        assert!((best_a - 27.4).abs() < 0.1, "{best_a}");
        assert!((coeffs(19.5, -90.0).1 - 0.885).abs() < 0.005);
        // The drag-free arc at +-90 deg.
        assert!(coeffs(19.5, 90.0).0.abs() < 1e-12);
        assert!((coeffs(19.5, 90.0).1 + 0.885).abs() < 0.005);
    }

    #[test]
    fn newtonian_identity() {
        // C_D = C_N sin a + C_A cos a, C_L = C_N cos a - C_A sin a, with
        // C_A = k sin^2 d + (k/2) sin^2 a (1 - 3 sin^2 d), C_N = (k/2) cos^2 d sin 2a,
        // and C_Do written for k sin^2 d (so sin^2 d = C_Do / k) throughout.
        for &(d, a) in &[
            (15.0f64, 10.0f64),
            (19.5, -35.0),
            (30.0, 70.0),
            (45.0, -120.0),
        ] {
            let (d, a) = (d.to_radians(), a.to_radians());
            let cdo = cone_zero_alpha_drag(d);
            let k = NEWTONIAN_K;
            let sin2d = cdo / k;
            let ca = cdo + (k / 2.0) * a.sin().powi(2) * (1.0 - 3.0 * sin2d);
            let cn = (k / 2.0) * (1.0 - sin2d) * (2.0 * a).sin();
            let (cd, cl) = cone_coefficients(cdo, a);
            assert!((cd - (cn * a.sin() + ca * a.cos())).abs() < 1e-12);
            assert!((cl - (cn * a.cos() - ca * a.sin())).abs() < 1e-12);
        }
    }

    #[test]
    fn parachute_fit_checks() {
        assert!((parachute_drag_vs_mach(1.3) - 0.733).abs() < 0.0005);
        assert!((parachute_drag_vs_mach(1.5) - 0.730).abs() < 0.0005);
        // Continuous at both joins.
        let j1 = horner(
            MACH_JOIN_1,
            &[-16.599, 174.51, -633.3, 1060.9, -837.26, 252.28],
        );
        assert!(
            (j1 - 0.6035).abs() < 1e-3 && (j1 - 0.60355).abs() < 1e-3,
            "{j1}"
        );
        let lo = parachute_drag_vs_mach(MACH_JOIN_2);
        let hi = parachute_drag_vs_mach(MACH_JOIN_2 + 1e-9);
        assert!(
            (lo - 0.5708).abs() < 1e-3 && (hi - 0.5708).abs() < 1e-3,
            "{lo} {hi}"
        );
        // Slope continuous at the first join, not at the second.
        let slope = |m: f64| parachute_drag_vs_mach(Dual::<1>::var(m, 0)).eps[0];
        assert!(
            slope(MACH_JOIN_1 + 1e-9).abs() < 0.05,
            "{}",
            slope(MACH_JOIN_1 + 1e-9)
        );
        assert!((slope(MACH_JOIN_2) - slope(MACH_JOIN_2 + 1e-9)).abs() > 0.5);
        assert!(parachute_mach_in_range(2.6) && !parachute_mach_in_range(2.61));
        // The pieces are the fit's, and meet at the joins.
        use DragFitPiece::*;
        for m in [0.5, 0.9, 1.2, 2.0] {
            let piece = DragFitPiece::of_mach(m);
            assert_eq!(parachute_drag_on_piece(m, piece), parachute_drag_vs_mach(m));
        }
        assert_eq!(DragFitPiece::of_mach(MACH_JOIN_2), Transonic);
        assert_eq!(DragFitPiece::of_mach(MACH_JOIN_2 + 1e-12), Supersonic);
        assert_eq!(Supersonic.join_with(Transonic), Some(MACH_JOIN_2));
        assert_eq!(Subsonic.join_with(Transonic), Some(MACH_JOIN_1));
        assert_eq!(Subsonic.join_with(Supersonic), None);
        let gap = parachute_drag_on_piece(MACH_JOIN_2, Transonic)
            - parachute_drag_on_piece(MACH_JOIN_2, Supersonic);
        assert!(gap.abs() < 1e-5, "{gap}");
        assert!(!parachute_mach_in_range(0.1) && parachute_mach_in_range(0.11));
    }

    #[test]
    fn line_length_correction_checks() {
        assert!((line_length_correction(1.7) - 0.994).abs() < 0.0005);
        let cubic = horner(KCD_FLAT_FROM, &[0.54707, 0.41093, -0.10055, 0.00795]);
        assert!((cubic - 1.08168).abs() < 1e-4, "{cubic}");
        let slope = horner(KCD_FLAT_FROM, &[0.41093, -0.2011, 0.02385]);
        assert!(slope.abs() < 2e-3, "{slope}");
        assert_eq!(line_length_correction(10.0), 1.08168);
    }
}
