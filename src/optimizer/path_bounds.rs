//! The dynamic-pressure bounds held exactly by an augmented Lagrangian
//! (docs/algorithm.md §9): one multiplier per grid interval and phase, a
//! moderate penalty parameter, the first-order multiplier update after each
//! approximate inner minimisation, and a verdict when the bound cannot be met.
//!
//! The thesis' penalty `KQ (Q - Qmax)^2` holds a bound only as tightly as a
//! large `KQ` makes the cost a stiff valley along it; here `rho` stays small
//! (the valley is shallow) and the multipliers carry the bound. The running
//! cost keeps its shape (`dynamics::QTerm`), so the gradient is still one
//! backward sweep.

use crate::dynamics::{Phase, QTerm, air_data};
use crate::simulator::{QMultipliers, SimConfig, Trajectory};

/// Initial penalty parameter rho (kg / (Pa^2 s)); the thesis' KQ = 4 is rho = 8.
/// Multipliers of the bounded thesis cases are ~1e-3–1e-2 kg / (Pa s), so the
/// first inner minimisation overshoots the bound by ~lambda / rho, a few Pa.
pub const RHO_INITIAL: f64 = 2e-3;
/// Growth of rho when an update did not cut the excess by this factor.
const RHO_GROWTH: f64 = 4.0;
const RHO_MAX: f64 = 8.0;
/// Rounding of the AL term's hinge (Pa): C2 for the Newton steps, small
/// against the bound tolerance.
pub const AL_ROUNDING_PA: f64 = 0.25;
/// The bound counts as met when no node exceeds it by more than this share of
/// the bound (1e-3: 0.4 Pa at 400 Pa), or by `EXCESS_FLOOR_PA`.
const EXCESS_TOLERANCE: f64 = 1e-3;
const EXCESS_FLOOR_PA: f64 = 0.05;
/// First stationarity tolerance (on Gamma) of an inner minimisation, and its
/// tightening at each update (Conn, Gould & Toint's omega_k).
const INNER_GAMMA_START: f64 = 1e-2;
const INNER_GAMMA_FACTOR: f64 = 0.1;
/// Most iterations of one inner minimisation: under a bound that cannot be
/// met the growing multipliers make it stiff, and it would crawl.
pub const INNER_ITERATIONS: u32 = 25;
/// Updates in a row that cut the excess by less than `STALL_FRACTION` (with
/// rho growing at each) before the bound is declared unreachable.
const STALL_UPDATES: u32 = 3;
const STALL_FRACTION: f64 = 0.02;

/// A round resolves its minimum to this share of the AL term it carries.
const PENALTY_RESOLUTION: f64 = 1e-6;

/// How near its minimum (kg) a round's Newton step must see before the round
/// ends: the solver's `stall_cost_kg`, a millionth of the AL term, or a
/// hundredth of what the coming update moves, whichever is largest. Under a bound far from met the term is thousands of kg
/// and the next update moves the objective by far more than 1e-5 kg: chasing
/// that cost the unreachable glide Qmax 300 six CG solves at the 60-product
/// cap, each predicting gains of 1e-5 kg or less. Near a met bound the term
/// is small and `stall_cost_kg` rules.
pub fn round_resolution_kg(stall_cost_kg: f64, penalty_kg: f64, update_change_kg: f64) -> f64 {
    stall_cost_kg
        .max(PENALTY_RESOLUTION * penalty_kg)
        .max(UPDATE_RESOLUTION * update_change_kg)
}

/// A round resolves its minimum to this share of what the coming update
/// moves (docs/algorithm.md §9): coupled Qmax 400 in 110 iterations, 21 s,
/// instead of 147, 47 s (release build), the same mass; 1e-1 stalled it.
const UPDATE_RESOLUTION: f64 = 1e-2;

/// How much the coming multiplier update moves the objective (kg), to first
/// order: the AL term's slope in `lambda` is `(lambda_new - lambda) / rho`
/// per second, so the update moves it by the integral of `dlambda^2 / rho`.
pub fn update_change_kg(cfg: &SimConfig, traj: &Trajectory) -> f64 {
    let Some(m) = &cfg.q_multipliers else {
        return 0.0;
    };
    let (glide, parachute) = updated_multipliers(&cfg.bounds, m, traj, &cfg.wind);
    let at = |v: &[f64], n: usize| v.get(n).copied().unwrap_or(0.0);
    traj.segments
        .iter()
        .map(|seg| {
            let n = seg.grid_index;
            let d = match seg.phase {
                Phase::Glide => at(&glide, n) - at(&m.glide, n),
                Phase::Parachute => at(&parachute, n) - at(&m.parachute, n),
            };
            d * d / m.rho * seg.h
        })
        .sum()
}

/// What an update found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    /// The bound is met to tolerance: the multipliers stand.
    Met,
    /// New multipliers installed: minimise again.
    Updated,
    /// The excess does not fall however the multipliers grow: the bound
    /// cannot be met. The lowest peak Q any update saw (Pa).
    Unreachable { lowest_peak_q_pa: f64 },
}

/// The augmented-Lagrangian loop's state.
#[derive(Debug, Clone)]
pub struct QBoundLoop {
    /// Gamma below which the inner minimisation counts as done.
    pub inner_gamma: f64,
    final_gamma: f64,
    last_excess_pa: f64,
    stalled_updates: u32,
    lowest_peak_q_pa: f64,
    pub updates: u32,
    /// Iterations since the last update.
    pub inner_iterations: u32,
    /// Whether the round being judged ended on its iteration budget.
    budget_spent: bool,
}

impl QBoundLoop {
    /// The loop for a case whose config has a Q bound; installs zero
    /// multipliers (or keeps given ones) and returns `None` without a bound.
    pub fn start(cfg: &mut SimConfig, gamma_tolerance: f64) -> Option<QBoundLoop> {
        if cfg.bounds.q_max_pa.is_none() && cfg.bounds.q_max_parachute_pa.is_none() {
            cfg.q_multipliers = None;
            return None;
        }
        cfg.q_multipliers.get_or_insert_with(|| QMultipliers {
            rho: RHO_INITIAL,
            rounding_pa: AL_ROUNDING_PA,
            glide: Vec::new(),
            parachute: Vec::new(),
        });
        Some(QBoundLoop {
            inner_gamma: INNER_GAMMA_START.max(gamma_tolerance),
            final_gamma: gamma_tolerance,
            last_excess_pa: f64::INFINITY,
            stalled_updates: 0,
            lowest_peak_q_pa: f64::INFINITY,
            updates: 0,
            inner_iterations: 0,
            budget_spent: false,
        })
    }

    /// Are the bound and its multipliers consistent along `traj` (a KKT
    /// point of the bound)? The update would move no interval's shifted
    /// threshold `Qmax - lambda/rho` by more than the tolerance: the
    /// excess is within it on active intervals, and no multiplier is left
    /// on an interval where the bound is inactive.
    pub fn met(cfg: &SimConfig, traj: &Trajectory) -> bool {
        let Some(m) = &cfg.q_multipliers else {
            return true;
        };
        let (glide, parachute) = updated_multipliers(&cfg.bounds, m, traj, &cfg.wind);
        let change = |new: &[f64], old: &[f64]| {
            new.iter()
                .enumerate()
                .map(|(n, l)| (l - old.get(n).copied().unwrap_or(0.0)).abs())
                .fold(0.0, f64::max)
        };
        let shift_change_pa =
            change(&glide, &m.glide).max(change(&parachute, &m.parachute)) / m.rho;
        shift_change_pa <= tolerance_pa(cfg) && excess_pa(cfg, traj) <= tolerance_pa(cfg)
    }

    /// Is the inner minimisation done enough for an update: Gamma below
    /// its tolerance, its iteration budget spent, its objective stalled, or
    /// a Newton step that says the minimum is nearer than `resolution_kg`?
    /// The last matters under a growing rho: Gamma then measures stiff
    /// directions that hold a thousandth of a kg, and chasing it cost 60
    /// Hessian products a step.
    pub fn inner_done(
        &self,
        gamma: f64,
        stalled: bool,
        distance_to_minimum_kg: Option<f64>,
        resolution_kg: f64,
    ) -> bool {
        gamma <= self.inner_gamma
            || stalled
            || self.inner_iterations >= INNER_ITERATIONS
            || distance_to_minimum_kg.is_some_and(|d| d < resolution_kg)
    }

    /// Judge `traj` (the approximate minimiser for the current multipliers)
    /// and, unless the bound is met, install the updated multipliers in `cfg`.
    pub fn update(&mut self, cfg: &mut SimConfig, traj: &Trajectory) -> Verdict {
        let excess = excess_pa(cfg, traj);
        let tol = tolerance_pa(cfg);
        tracing::debug!(
            excess_pa = excess,
            peak_q_pa = peak_q_pa(cfg, traj),
            rho = cfg.q_multipliers.as_ref().map(|m| m.rho),
            inner_iterations = self.inner_iterations,
            inner_gamma = self.inner_gamma,
            updates = self.updates,
            "q bound round ended"
        );
        self.budget_spent = self.inner_iterations >= INNER_ITERATIONS;
        self.inner_iterations = 0;
        self.lowest_peak_q_pa = self.lowest_peak_q_pa.min(peak_q_pa(cfg, traj));
        if Self::met(cfg, traj) {
            self.inner_gamma = self.final_gamma;
            return Verdict::Met;
        }
        let Some(m) = cfg.q_multipliers.as_mut() else {
            return Verdict::Met;
        };
        if excess > tol && excess > (1.0 - STALL_FRACTION) * self.last_excess_pa {
            self.stalled_updates += 1;
            if self.stalled_updates >= STALL_UPDATES {
                return Verdict::Unreachable {
                    lowest_peak_q_pa: self.lowest_peak_q_pa,
                };
            }
        } else {
            self.stalled_updates = 0;
        }
        // A first-order multiplier estimate needs a minimiser: a round its
        // budget stopped short of one, outside the bound, raises rho
        // instead. Any excess over the tolerance counts, which costs warm
        // starts just over the bound iterations (docs/validation.md).
        let cut_short = self.budget_spent && excess > tol && m.rho < RHO_MAX;
        if cut_short {
            m.rho = (m.rho * RHO_GROWTH).min(RHO_MAX);
            self.last_excess_pa = excess;
            self.updates += 1;
            return Verdict::Updated;
        }
        let (glide, parachute) = updated_multipliers(&cfg.bounds, m, traj, &cfg.wind);
        m.glide = glide;
        m.parachute = parachute;
        // Conn, Gould & Toint: a round that cut the excess enough earns a
        // tighter next round; one that did not gets a larger rho and the same
        // tolerance (a tighter minimisation of a penalty that is about to
        // change buys nothing, and under an unreachable bound it is where the
        // time went).
        let rho_grows =
            excess > tol && excess > self.last_excess_pa / RHO_GROWTH && m.rho < RHO_MAX;
        if rho_grows {
            m.rho = (m.rho * RHO_GROWTH).min(RHO_MAX);
        } else {
            self.inner_gamma = (self.inner_gamma * INNER_GAMMA_FACTOR).max(self.final_gamma);
        }
        self.last_excess_pa = excess;
        self.updates += 1;
        Verdict::Updated
    }
}

/// The bound tolerance (Pa): the tighter of the two phases' bounds sets it.
fn tolerance_pa(cfg: &SimConfig) -> f64 {
    let b = &cfg.bounds;
    let q = b
        .q_max_pa
        .into_iter()
        .chain(b.q_max_parachute_pa)
        .fold(f64::INFINITY, f64::min);
    (EXCESS_TOLERANCE * q).max(EXCESS_FLOOR_PA)
}

/// Largest `Q - Qmax` over the nodes of each bounded phase (Pa; negative
/// when every node is inside; `-inf` without a bound).
pub fn excess_pa(cfg: &SimConfig, traj: &Trajectory) -> f64 {
    let b = &cfg.bounds;
    (0..traj.s.len())
        .filter_map(|k| {
            let bound = match traj.phase[k] {
                Phase::Glide => b.q_max_pa,
                Phase::Parachute => b.q_max_parachute_pa,
            }?;
            Some(air_data(&traj.x[k], &cfg.wind).dynamic_pressure_pa - bound)
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Peak Q over the nodes of the bounded phases (Pa).
fn peak_q_pa(cfg: &SimConfig, traj: &Trajectory) -> f64 {
    let b = &cfg.bounds;
    (0..traj.s.len())
        .filter(|&k| match traj.phase[k] {
            Phase::Glide => b.q_max_pa.is_some(),
            Phase::Parachute => b.q_max_parachute_pa.is_some(),
        })
        .map(|k| air_data(&traj.x[k], &cfg.wind).dynamic_pressure_pa)
        .fold(0.0, f64::max)
}

/// The first-order update `lambda <- max(0, lambda + rho g)` per grid
/// interval, taken as the slope of the interval's own running cost averaged
/// over the step's two end nodes (with the rounded hinge, the slope is the
/// exact derivative of what was integrated). Intervals a phase did not fly
/// get none.
fn updated_multipliers(
    bounds: &crate::dynamics::Bounds,
    m: &QMultipliers,
    traj: &Trajectory,
    wind: &crate::model::wind::Wind,
) -> (Vec<f64>, Vec<f64>) {
    let intervals = traj.segments.last().map_or(0, |s| s.grid_index + 1);
    let mut glide = vec![0.0; intervals];
    let mut parachute = vec![0.0; intervals];
    let q = |k: usize| air_data(&traj.x[k], wind).dynamic_pressure_pa;
    for (k, seg) in traj.segments.iter().enumerate() {
        let n = seg.grid_index;
        let (bound, old, out) = match seg.phase {
            Phase::Glide => (bounds.q_max_pa, &m.glide, &mut glide),
            Phase::Parachute => (bounds.q_max_parachute_pa, &m.parachute, &mut parachute),
        };
        let Some(bound) = bound else { continue };
        let lambda = old.get(n).copied().unwrap_or(0.0);
        let term = QTerm::augmented(bound, m.rho, lambda, m.rounding_pa);
        out[n] = 0.5 * (term.slope(q(k)) + term.slope(q(k + 1)));
    }
    (glide, parachute)
}

/// Largest multiplier of each phase (kg / (Pa s)).
pub fn multiplier_max(m: &QMultipliers) -> (f64, f64) {
    let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    (max(&m.glide), max(&m.parachute))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;
    use crate::optimizer::problem::Problem;
    use crate::optimizer::settings::Settings;

    /// The shipped glide case under a bound its first guess far exceeds.
    fn glide_under(q_max_pa: f64) -> Case {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/glide_baseline.json");
        let text = std::fs::read_to_string(path).expect("shipped example");
        let mut case = Case::from_json(&text).expect("valid example");
        case.constraints.q_max_pa = Some(q_max_pa);
        case
    }

    /// Conn, Gould & Toint's rule: only an update that cut the excess
    /// tightens the next round; one that did not grows rho and keeps the
    /// tolerance, and three of those in a row are the verdict.
    #[test]
    fn an_update_that_does_not_cut_the_excess_grows_rho_and_keeps_the_tolerance() {
        let case = glide_under(300.0);
        let settings = Settings::from_case(&case);
        let mut prob = Problem::new(&case, &settings);
        let mut q = QBoundLoop::start(&mut prob.cfg, settings.gamma_tolerance).expect("a bound");
        let traj = crate::optimizer::guess::first_iterate(&prob, None)
            .expect("first guess flies")
            .traj;
        let rho = |cfg: &SimConfig| cfg.q_multipliers.as_ref().map(|m| m.rho).unwrap();
        assert!(excess_pa(&prob.cfg, &traj) > 10.0);

        // The first update has nothing to compare with: a success.
        assert_eq!(q.update(&mut prob.cfg, &traj), Verdict::Updated);
        assert_eq!(q.inner_gamma, INNER_GAMMA_START * INNER_GAMMA_FACTOR);
        assert_eq!(rho(&prob.cfg), RHO_INITIAL);
        // The same trajectory again: the excess did not move.
        for k in 1..STALL_UPDATES {
            assert_eq!(q.update(&mut prob.cfg, &traj), Verdict::Updated);
            assert_eq!(q.inner_gamma, INNER_GAMMA_START * INNER_GAMMA_FACTOR);
            assert_eq!(rho(&prob.cfg), RHO_INITIAL * RHO_GROWTH.powi(k as i32));
        }
        let Verdict::Unreachable { lowest_peak_q_pa } = q.update(&mut prob.cfg, &traj) else {
            panic!("three updates without progress are the verdict");
        };
        assert!((lowest_peak_q_pa - (300.0 + excess_pa(&prob.cfg, &traj))).abs() < 1e-9);
    }

    /// A round its budget stopped far outside the bound is no minimiser:
    /// its first-order multipliers would be far too large (coupled Qmax 400
    /// from the unbounded answer: 247 Pa over after 25 iterations, the next
    /// round 9 Pa under, four more updates to walk them back). It raises rho
    /// instead; a round that ended on its tolerance updates them.
    #[test]
    fn a_round_cut_short_by_its_budget_raises_rho_and_keeps_the_multipliers() {
        let case = glide_under(300.0);
        let settings = Settings::from_case(&case);
        let mut prob = Problem::new(&case, &settings);
        let mut q = QBoundLoop::start(&mut prob.cfg, settings.gamma_tolerance).expect("a bound");
        let traj = crate::optimizer::guess::first_iterate(&prob, None)
            .expect("first guess flies")
            .traj;
        assert!(excess_pa(&prob.cfg, &traj) > 10.0);
        let m = |cfg: &SimConfig| cfg.q_multipliers.clone().unwrap();

        q.inner_iterations = INNER_ITERATIONS;
        assert_eq!(q.update(&mut prob.cfg, &traj), Verdict::Updated);
        assert_eq!(m(&prob.cfg).rho, RHO_INITIAL * RHO_GROWTH);
        assert_eq!(multiplier_max(&m(&prob.cfg)), (0.0, 0.0));
        assert_eq!(q.inner_gamma, INNER_GAMMA_START);
        assert_eq!(q.inner_iterations, 0);

        assert_eq!(q.update(&mut prob.cfg, &traj), Verdict::Updated);
        assert!(multiplier_max(&m(&prob.cfg)).0 > 0.0);
    }

    #[test]
    fn the_round_resolution_follows_a_large_al_term_only() {
        // A met or nearly met bound: the solver's own resolution.
        assert_eq!(round_resolution_kg(1e-5, 0.0, 0.0), 1e-5);
        assert_eq!(round_resolution_kg(1e-5, 2.0, 0.0), 1e-5);
        // An unreachable one (glide Qmax 300: an AL term of ~3.5e4 kg).
        let r = round_resolution_kg(1e-5, 3.5e4, 0.0);
        assert!((r - 0.035).abs() < 1e-12, "{r}");
    }

    /// From zero multipliers the update is exact to first order: the AL
    /// term is linear in lambda where the bound is violated, so re-flying the
    /// same controls under the new multipliers moves the objective by
    /// `update_change_kg` (up to the hinge's rounding and the two-node slope).
    #[test]
    fn the_update_change_is_what_the_update_moves() {
        let case = glide_under(300.0);
        let settings = Settings::from_case(&case);
        let mut prob = Problem::new(&case, &settings);
        let mut q = QBoundLoop::start(&mut prob.cfg, settings.gamma_tolerance).expect("a bound");
        let first = crate::optimizer::guess::first_iterate(&prob, None).expect("first guess flies");
        let predicted = update_change_kg(&prob.cfg, &first.traj);
        assert!(predicted > 1.0, "{predicted}");
        assert_eq!(q.update(&mut prob.cfg, &first.traj), Verdict::Updated);
        let again = prob
            .fly(first.design, first.control.clone())
            .expect("the same controls fly");
        let moved = again.traj.penalty() - first.traj.penalty();
        assert!(
            (moved - predicted).abs() < 0.01 * predicted,
            "moved {moved} kg, predicted {predicted} kg"
        );
        // A bound nowhere reached leaves zero multipliers at zero: no move.
        let mut loose = SimConfig::from_case(&glide_under(1e5));
        QBoundLoop::start(&mut loose, settings.gamma_tolerance).expect("a bound");
        assert_eq!(update_change_kg(&loose, &first.traj), 0.0);
    }

    #[test]
    fn the_round_resolution_follows_a_large_update_only() {
        assert_eq!(round_resolution_kg(1e-5, 0.0, 1e-4), 1e-5);
        let r = round_resolution_kg(1e-5, 0.0, 2.0);
        assert!((r - 0.02).abs() < 1e-15, "{r}");
    }

    #[test]
    fn a_round_ends_when_newton_sees_its_minimum_within_the_resolution() {
        let mut cfg = SimConfig::from_case(&glide_under(400.0));
        let q = QBoundLoop::start(&mut cfg, 1e-6).expect("a bound");
        let resolution = 1e-5;
        assert!(!q.inner_done(1.0, false, None, resolution));
        assert!(!q.inner_done(1.0, false, Some(2e-5), resolution));
        assert!(q.inner_done(1.0, false, Some(5e-6), resolution));
        assert!(q.inner_done(1e-3, false, None, resolution));
        assert!(q.inner_done(1.0, true, None, resolution));
    }
}
