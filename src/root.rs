//! The one event finder: where a quantity that changes sign over a step
//! reaches zero (the planar energy cutoff and drag-fit joins, the 3-DOF
//! stopping condition).

/// When [`illinois`] stops: at `|g| <= g_tolerance`, a bracket no wider
/// than `width`, or after `iterations` evaluations.
#[derive(Debug, Clone, Copy)]
pub struct RootTolerance {
    pub g_tolerance: f64,
    pub width: f64,
    pub iterations: usize,
}

/// The root of `g` between `a` and `b`, whose values `ga`, `gb` differ in
/// sign: false position with the Illinois modification (the end that stays
/// twice in a row has its value halved), superlinear on a smooth `g` and
/// never leaving the bracket. Returns the last estimate when the iterations
/// run out.
pub fn illinois(
    mut g: impl FnMut(f64) -> f64,
    (mut a, mut ga): (f64, f64),
    (mut b, mut gb): (f64, f64),
    tol: RootTolerance,
) -> f64 {
    let mut side = 0i8;
    let mut c = b;
    for _ in 0..tol.iterations {
        c = (a * gb - b * ga) / (gb - ga);
        let gc = g(c);
        if gc.abs() <= tol.g_tolerance || (b - a).abs() <= tol.width {
            return c;
        }
        if (gc > 0.0) == (gb > 0.0) {
            (b, gb) = (c, gc);
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        } else {
            (a, ga) = (c, gc);
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    const TIGHT: RootTolerance = RootTolerance {
        g_tolerance: 1e-14,
        width: 1e-15,
        iterations: 100,
    };

    #[test]
    fn finds_a_smooth_root_to_the_tolerance_and_few_evaluations() {
        let mut n = 0;
        let g = |x: f64| {
            n += 1;
            x.exp() - 2.0
        };
        let r = illinois(g, (0.0, -1.0), (1.0, std::f64::consts::E - 2.0), TIGHT);
        assert!((r - 2f64.ln()).abs() < 1e-14, "{r}");
        assert!(n <= 12, "{n} evaluations");
    }

    #[test]
    fn a_one_sided_function_does_not_stall_at_one_end() {
        // Plain false position keeps the convex end and creeps: Illinois halves it.
        let mut n = 0;
        let g = |x: f64| {
            n += 1;
            x.powi(8) - 0.5
        };
        let r = illinois(g, (0.0, -0.5), (1.0, 0.5), TIGHT);
        assert!((r - 0.5f64.powf(0.125)).abs() < 1e-13, "{r}");
        assert!(n < 40, "{n} evaluations");
    }

    #[test]
    fn works_with_the_bracket_either_way_round() {
        let r = illinois(|x| 1.0 - x * x, (0.0, 1.0), (3.0, -8.0), TIGHT);
        assert!((r - 1.0).abs() < 1e-13, "{r}");
    }
}
