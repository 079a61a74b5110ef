//! The path bounds (dynamic pressure, heat rate, load; docs/model.md §8,
//! §10) held exactly by an augmented Lagrangian (docs/algorithm.md §9): one
//! multiplier per grid interval, quantity and phase, a moderate penalty
//! parameter per quantity, the first-order multiplier update after each
//! approximate inner minimisation, and a verdict when a bound cannot be met.
//!
//! The thesis' penalty `KQ (Q - Qmax)^2` holds a bound only as tightly as a
//! large `KQ` makes the cost a stiff valley along it; here `rho` stays small
//! (the valley is shallow) and the multipliers carry the bound. The running
//! cost keeps its shape (`dynamics::PathTerm`), so the gradient is still one
//! backward sweep.
//!
//! The quantities have their own units; the loop judges them together by
//! their excess over their own tolerance, and grows every rho by the same
//! factor. With only a Q bound it is the Q-bound loop it replaced, step for
//! step.

use crate::dynamics::{PathQuantity, Phase};
use crate::simulator::{PathMultipliers, SimConfig, Trajectory};

/// Initial penalty parameter rho of a Q bound (kg / (Pa^2 s)); the thesis'
/// KQ = 4 is rho = 8. Multipliers of the bounded thesis cases are
/// ~1e-3–1e-2 kg / (Pa s), so the first inner minimisation overshoots the
/// bound by ~lambda / rho, a few Pa.
pub const RHO_INITIAL: f64 = 2e-3;
/// The heat-rate and load bounds' initial rho is this over the square of the
/// bound (kg/s): what a 700 Pa Q bound starts with, relative to its bound.
const RHO_INITIAL_RELATIVE_KG_S: f64 = RHO_INITIAL * 700.0 * 700.0;
/// Growth of rho when an update did not cut the excess by this factor.
const RHO_GROWTH: f64 = 4.0;
/// The largest rho of a Q bound, and of the others as a multiple of their first.
const RHO_MAX: f64 = 8.0;
const RHO_MAX_FACTOR: f64 = RHO_MAX / RHO_INITIAL;
/// Rounding of a Q bound's AL hinge (Pa): C2 for the Newton steps, small
/// against the bound tolerance. The others round over the same share of a
/// 400 Pa bound.
pub const AL_ROUNDING_PA: f64 = 0.25;
const AL_ROUNDING_SHARE: f64 = AL_ROUNDING_PA / 400.0;
/// A bound counts as met when no node exceeds it by more than this share of
/// the bound (1e-3: 0.4 Pa at 400 Pa), or, for Q, by `EXCESS_FLOOR_PA`.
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

/// The budget rule (a round its budget ended raises rho and keeps the
/// multipliers) fires only beyond this excess, in tolerances. A cold start
/// ends its first round hundreds of tolerances over, where raising rho is
/// right; a warm start ends it barely over, where the multiplier update is
/// right and raising rho would only stiffen the next round
/// (docs/validation.md).
const BUDGET_RULE_MIN_EXCESS: f64 = 3.0;

/// A round resolves its minimum to this share of the AL term it carries.
const PENALTY_RESOLUTION: f64 = 1e-6;

/// How near its minimum (kg) a round's Newton step must see before the round
/// ends: the solver's `stall_cost_kg`, a millionth of the AL term, or a
/// hundredth of what the coming update moves, whichever is largest. Under a
/// bound far from met the term is thousands of kg and the next update moves
/// the objective by far more than `stall_cost_kg`: resolving the round finer
/// than that only spends CG products on gains the update will swamp. Near a
/// met bound the term is small and `stall_cost_kg` rules.
pub fn round_resolution_kg(stall_cost_kg: f64, penalty_kg: f64, update_change_kg: f64) -> f64 {
    stall_cost_kg
        .max(PENALTY_RESOLUTION * penalty_kg)
        .max(UPDATE_RESOLUTION * update_change_kg)
}

/// A round resolves its minimum to this share of what the coming update
/// moves (docs/algorithm.md §9): finer wastes iterations on a minimum the
/// update moves anyway, ten times coarser stalled the bounded cases.
const UPDATE_RESOLUTION: f64 = 1e-2;

/// The tightest bound of `quantity` over the phases, if it has one.
fn tightest_bound(cfg: &SimConfig, quantity: PathQuantity) -> Option<f64> {
    [Phase::Glide, Phase::Parachute]
        .iter()
        .filter_map(|&p| cfg.bounds.path.get(quantity, p).map(|b| b.max))
        .reduce(f64::min)
}

/// The quantities `cfg` bounds.
fn bounded(cfg: &SimConfig) -> impl Iterator<Item = PathQuantity> + '_ {
    PathQuantity::ALL
        .into_iter()
        .filter(|&q| cfg.bounds.path.has(q))
}

/// First rho of a bound whose tightest maximum is `max`.
fn rho_initial(quantity: PathQuantity, max: f64) -> f64 {
    match quantity {
        PathQuantity::DynamicPressure => RHO_INITIAL,
        PathQuantity::HeatRate | PathQuantity::Load => RHO_INITIAL_RELATIVE_KG_S / (max * max),
    }
}

fn rho_max(quantity: PathQuantity, max: f64) -> f64 {
    match quantity {
        PathQuantity::DynamicPressure => RHO_MAX,
        _ => RHO_MAX_FACTOR * rho_initial(quantity, max),
    }
}

/// Multipliers at zero for every bound of `cfg`.
pub fn zero_multipliers(cfg: &SimConfig) -> PathMultipliers {
    let mut rho = [0.0; PathQuantity::COUNT];
    let mut rounding = [0.0; PathQuantity::COUNT];
    for q in bounded(cfg) {
        let max = tightest_bound(cfg, q).unwrap_or(1.0);
        rho[q.index()] = rho_initial(q, max);
        rounding[q.index()] = match q {
            PathQuantity::DynamicPressure => AL_ROUNDING_PA,
            _ => AL_ROUNDING_SHARE * max,
        };
    }
    PathMultipliers {
        rho,
        rounding,
        lambda: Default::default(),
    }
}

/// How much the coming multiplier update moves the objective (kg), to first
/// order: the AL term's slope in `lambda` is `(lambda_new - lambda) / rho`
/// per second, so the update moves it by the integral of `dlambda^2 / rho`.
pub fn update_change_kg(cfg: &SimConfig, traj: &Trajectory) -> f64 {
    let Some(m) = &cfg.path_multipliers else {
        return 0.0;
    };
    let at = |v: &[f64], n: usize| v.get(n).copied().unwrap_or(0.0);
    bounded(cfg)
        .map(|quantity| {
            let new = updated_multipliers(cfg, m, traj, quantity);
            let rho = m.rho_of(quantity);
            traj.segments
                .iter()
                .map(|seg| {
                    let n = seg.grid_index;
                    let p = seg.phase.index();
                    let d = at(&new[p], n) - at(m.lambdas(quantity, seg.phase), n);
                    d * d / rho * seg.h
                })
                .sum::<f64>()
        })
        .sum()
}

/// What an update found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    /// The bounds are met to tolerance: the multipliers stand.
    Met,
    /// New multipliers installed: minimise again.
    Updated,
    /// The excess does not fall however the multipliers grow: a bound
    /// cannot be met. The worst bound and the lowest peak of its quantity
    /// any update saw (its unit).
    Unreachable {
        quantity: PathQuantity,
        bound: f64,
        lowest_peak: f64,
    },
}

/// The augmented-Lagrangian loop's state.
#[derive(Debug, Clone)]
pub struct PathBoundLoop {
    /// Gamma below which the inner minimisation counts as done.
    pub inner_gamma: f64,
    final_gamma: f64,
    /// The last update's excess, in tolerances.
    last_excess: f64,
    stalled_updates: u32,
    lowest_peak: [f64; PathQuantity::COUNT],
    pub updates: u32,
    /// Iterations since the last update.
    pub inner_iterations: u32,
    /// Whether the round being judged ended on its iteration budget.
    budget_spent: bool,
}

impl PathBoundLoop {
    /// The loop for a case whose config has a path bound; installs zero
    /// multipliers (or keeps given ones) and returns `None` without a bound.
    pub fn start(cfg: &mut SimConfig, gamma_tolerance: f64) -> Option<PathBoundLoop> {
        if !cfg.bounds.path.any() {
            cfg.path_multipliers = None;
            return None;
        }
        // Given multipliers (a warm start, a pre-solve) may lack a quantity
        // bounded here: it starts at zero.
        let zero = zero_multipliers(cfg);
        let m = cfg.path_multipliers.get_or_insert_with(|| zero.clone());
        for q in PathQuantity::ALL {
            let i = q.index();
            if zero.rho[i] > 0.0 && m.rho[i] <= 0.0 {
                m.rho[i] = zero.rho[i];
                m.rounding[i] = zero.rounding[i];
            }
        }
        Some(PathBoundLoop {
            inner_gamma: INNER_GAMMA_START.max(gamma_tolerance),
            final_gamma: gamma_tolerance,
            last_excess: f64::INFINITY,
            stalled_updates: 0,
            lowest_peak: [f64::INFINITY; PathQuantity::COUNT],
            updates: 0,
            inner_iterations: 0,
            budget_spent: false,
        })
    }

    /// Are the bounds and their multipliers consistent along `traj` (a KKT
    /// point of the bounds)? The update would move no interval's shifted
    /// threshold `g_max - lambda/rho` by more than the tolerance: the
    /// excess is within it on active intervals, and no multiplier is left
    /// on an interval where the bound is inactive.
    pub fn met(cfg: &SimConfig, traj: &Trajectory) -> bool {
        let Some(m) = &cfg.path_multipliers else {
            return true;
        };
        let change = |new: &[f64], old: &[f64]| {
            new.iter()
                .enumerate()
                .map(|(n, l)| (l - old.get(n).copied().unwrap_or(0.0)).abs())
                .fold(0.0, f64::max)
        };
        bounded(cfg).all(|quantity| {
            let new = updated_multipliers(cfg, m, traj, quantity);
            let shift = [Phase::Glide, Phase::Parachute]
                .iter()
                .map(|&p| change(&new[p.index()], m.lambdas(quantity, p)))
                .fold(0.0, f64::max)
                / m.rho_of(quantity);
            let tol = tolerance(cfg, quantity);
            shift <= tol && excess(cfg, traj, quantity) <= tol
        })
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
    /// and, unless the bounds are met, install the updated multipliers in `cfg`.
    pub fn update(&mut self, cfg: &mut SimConfig, traj: &Trajectory) -> Verdict {
        // Each bounded quantity's nodes, evaluated once.
        let extremes: Vec<(PathQuantity, NodeExtremes)> = bounded(cfg)
            .map(|q| (q, node_extremes(cfg, traj, q)))
            .collect();
        // The worst excess in tolerances: 1 is "just met".
        let (worst, excess, worst_at) = extremes
            .iter()
            .map(|&(q, e)| (q, e.excess / tolerance(cfg, q), e))
            .fold(
                (
                    PathQuantity::DynamicPressure,
                    f64::NEG_INFINITY,
                    NodeExtremes::NONE,
                ),
                |a, b| if b.1 > a.1 { b } else { a },
            );
        tracing::debug!(
            excess_in_tolerances = excess,
            worst = worst.describe(),
            peak = worst_at.peak,
            rho = cfg.path_multipliers.as_ref().map(|m| m.rho_of(worst)),
            inner_iterations = self.inner_iterations,
            inner_gamma = self.inner_gamma,
            updates = self.updates,
            "path bound round ended"
        );
        self.budget_spent = self.inner_iterations >= INNER_ITERATIONS;
        self.inner_iterations = 0;
        for (q, e) in &extremes {
            let i = q.index();
            self.lowest_peak[i] = self.lowest_peak[i].min(e.peak);
        }
        if Self::met(cfg, traj) {
            self.inner_gamma = self.final_gamma;
            return Verdict::Met;
        }
        if excess > 1.0 && excess > (1.0 - STALL_FRACTION) * self.last_excess {
            self.stalled_updates += 1;
            if self.stalled_updates >= STALL_UPDATES {
                return Verdict::Unreachable {
                    quantity: worst,
                    bound: worst_at.worst_bound,
                    lowest_peak: self.lowest_peak[worst.index()],
                };
            }
        } else {
            self.stalled_updates = 0;
        }
        let can_grow = rho_can_grow(cfg);
        // A first-order multiplier estimate needs a minimiser: a round its
        // budget stopped short of one, far outside the bound, raises rho
        // instead (BUDGET_RULE_MIN_EXCESS).
        let cut_short = self.budget_spent && excess > BUDGET_RULE_MIN_EXCESS && can_grow;
        if cut_short {
            grow_rho(cfg);
            self.last_excess = excess;
            self.updates += 1;
            return Verdict::Updated;
        }
        let new: Vec<_> = bounded(cfg)
            .map(|q| {
                let m = cfg
                    .path_multipliers
                    .as_ref()
                    .expect("a bounded loop has multipliers");
                (q, updated_multipliers(cfg, m, traj, q))
            })
            .collect();
        if let Some(m) = cfg.path_multipliers.as_mut() {
            for (q, lambdas) in new {
                m.lambda[q.index()] = lambdas;
            }
        }
        // Conn, Gould & Toint: a round that cut the excess enough earns a
        // tighter next round; one that did not gets a larger rho and the same
        // tolerance (a tighter minimisation of a penalty that is about to
        // change buys nothing, and under an unreachable bound it is where the
        // time went).
        let rho_grows = excess > 1.0 && excess > self.last_excess / RHO_GROWTH && can_grow;
        if rho_grows {
            grow_rho(cfg);
        } else {
            self.inner_gamma = (self.inner_gamma * INNER_GAMMA_FACTOR).max(self.final_gamma);
        }
        self.last_excess = excess;
        self.updates += 1;
        Verdict::Updated
    }
}

/// Is any bounded quantity's rho below its largest?
fn rho_can_grow(cfg: &SimConfig) -> bool {
    let Some(m) = &cfg.path_multipliers else {
        return false;
    };
    bounded(cfg).any(|q| {
        let max = tightest_bound(cfg, q).unwrap_or(1.0);
        m.rho_of(q) < rho_max(q, max)
    })
}

/// Every bounded quantity's rho times `RHO_GROWTH`, up to its largest.
fn grow_rho(cfg: &mut SimConfig) {
    let quantities: Vec<_> = bounded(cfg)
        .map(|q| (q, rho_max(q, tightest_bound(cfg, q).unwrap_or(1.0))))
        .collect();
    if let Some(m) = cfg.path_multipliers.as_mut() {
        for (q, max) in quantities {
            let rho = &mut m.rho[q.index()];
            *rho = (*rho * RHO_GROWTH).min(max);
        }
    }
}

/// A bound's tolerance (its unit): the tighter of the two phases' bounds
/// sets it.
pub fn tolerance(cfg: &SimConfig, quantity: PathQuantity) -> f64 {
    let max = tightest_bound(cfg, quantity).unwrap_or(f64::INFINITY);
    match quantity {
        PathQuantity::DynamicPressure => (EXCESS_TOLERANCE * max).max(EXCESS_FLOOR_PA),
        _ => EXCESS_TOLERANCE * max,
    }
}

/// What the nodes of `quantity`'s bounded phases show, from one evaluation.
#[derive(Debug, Clone, Copy)]
struct NodeExtremes {
    /// Largest `g - g_max` (its unit; negative when every node is inside;
    /// `-inf` without a bound).
    excess: f64,
    /// The bound of the phase where that excess is.
    worst_bound: f64,
    /// Peak of the quantity over those nodes (its unit).
    peak: f64,
}

impl NodeExtremes {
    const NONE: NodeExtremes = NodeExtremes {
        excess: f64::NEG_INFINITY,
        worst_bound: f64::NAN,
        peak: 0.0,
    };
}

fn node_extremes(cfg: &SimConfig, traj: &Trajectory, quantity: PathQuantity) -> NodeExtremes {
    let mut e = NodeExtremes::NONE;
    if !cfg.bounds.path.has(quantity) {
        return e;
    }
    let values = traj.path_values(cfg, quantity);
    for (k, &v) in values.iter().enumerate() {
        let Some(bound) = cfg.bounds.path.get(quantity, traj.phase[k]) else {
            continue;
        };
        if v - bound.max > e.excess {
            e.excess = v - bound.max;
            e.worst_bound = bound.max;
        }
        e.peak = e.peak.max(v);
    }
    e
}

/// Largest `g - g_max` of `quantity` over the nodes of each bounded phase
/// (its unit; negative when every node is inside; `-inf` without a bound).
pub fn excess(cfg: &SimConfig, traj: &Trajectory, quantity: PathQuantity) -> f64 {
    node_extremes(cfg, traj, quantity).excess
}

/// The first-order update `lambda <- max(0, lambda + rho g)` of one
/// quantity's multipliers per grid interval and phase, taken as the slope
/// of the interval's own running cost averaged over the step's two end
/// nodes (with the rounded hinge, the slope is the exact derivative of what
/// was integrated). Intervals a phase did not fly get none.
fn updated_multipliers(
    cfg: &SimConfig,
    m: &PathMultipliers,
    traj: &Trajectory,
    quantity: PathQuantity,
) -> [Vec<f64>; Phase::COUNT] {
    let intervals = traj.segments.last().map_or(0, |s| s.grid_index + 1);
    let mut out: [Vec<f64>; Phase::COUNT] = std::array::from_fn(|_| vec![0.0; intervals]);
    let ends = traj.segment_path_values(cfg, quantity);
    let rho = m.rho_of(quantity);
    let rounding = m.rounding[quantity.index()];
    for (seg, &(a, b)) in traj.segments.iter().zip(&ends) {
        let Some(bound) = cfg.bounds.path.get(quantity, seg.phase) else {
            continue;
        };
        let n = seg.grid_index;
        let lambda = m
            .lambdas(quantity, seg.phase)
            .get(n)
            .copied()
            .unwrap_or(0.0);
        let term = crate::dynamics::PathTerm::augmented(bound.max, rho, lambda, rounding);
        out[seg.phase.index()][n] = 0.5 * (term.slope(a) + term.slope(b));
    }
    out
}

/// Largest multiplier of each phase's bound of `quantity` (kg / (unit s))
/// at `traj`: the first-order estimate the next update would install. At a
/// met bound it is the stored multiplier to within the tolerance, and it is
/// also right where the penalty term alone held the bound and no update was
/// needed (a bound of little cost: the coupled baseline's heat rate at 90 %
/// of its peak met at zero multipliers).
pub fn multiplier_max(
    cfg: &SimConfig,
    traj: &Trajectory,
    quantity: PathQuantity,
) -> Option<(f64, f64)> {
    let m = cfg.path_multipliers.as_ref()?;
    let new = updated_multipliers(cfg, m, traj, quantity);
    let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    Some((max(&new[0]), max(&new[1])))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;
    use crate::optimizer::problem::Problem;
    use crate::optimizer::settings::Settings;

    const Q: PathQuantity = PathQuantity::DynamicPressure;

    /// The largest stored Q multiplier of either phase.
    fn stored_max(m: &PathMultipliers) -> f64 {
        m.lambda[Q.index()]
            .iter()
            .flatten()
            .copied()
            .fold(0.0, f64::max)
    }

    /// The shipped glide case under a bound its first guess far exceeds.
    fn glide_under(q_max_pa: f64) -> Case {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/glide_baseline.json");
        let text = std::fs::read_to_string(path).expect("shipped example");
        let mut case = Case::from_json(&text).expect("valid example");
        case.constraints.q_max_pa = Some(q_max_pa);
        case
    }

    /// Run `f` on the glide case under `q_max_pa`: its problem, a started
    /// loop and the first iterate (the problem borrows the case, so the
    /// setup is a scope, not a fixture).
    fn on_first_guess<T>(
        q_max_pa: f64,
        f: impl FnOnce(&mut Problem, PathBoundLoop, crate::optimizer::problem::Iterate) -> T,
    ) -> T {
        let case = glide_under(q_max_pa);
        let settings = Settings::from_case(&case);
        let mut prob = Problem::new(&case, &settings);
        let q = PathBoundLoop::start(&mut prob.cfg, settings.gamma_tolerance).expect("a bound");
        let first = crate::optimizer::guess::first_iterate(&prob, None).expect("first guess flies");
        f(&mut prob, q, first)
    }

    /// Conn, Gould & Toint's rule: only an update that cut the excess
    /// tightens the next round; one that did not grows rho and keeps the
    /// tolerance, and three of those in a row are the verdict.
    #[test]
    fn an_update_that_does_not_cut_the_excess_grows_rho_and_keeps_the_tolerance() {
        on_first_guess(300.0, |prob, mut q, first| {
            let traj = first.traj;
            let rho = |cfg: &SimConfig| cfg.path_multipliers.as_ref().map(|m| m.rho_of(Q)).unwrap();
            assert!(excess(&prob.cfg, &traj, Q) > 10.0);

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
            let Verdict::Unreachable { lowest_peak, .. } = q.update(&mut prob.cfg, &traj) else {
                panic!("three updates without progress are the verdict");
            };
            assert!((lowest_peak - (300.0 + excess(&prob.cfg, &traj, Q))).abs() < 1e-9);
        });
    }

    /// A round its budget stopped far outside the bound is no minimiser:
    /// its first-order multipliers would be far too large (coupled Qmax 400
    /// from the unbounded answer: 247 Pa over after 25 iterations, the next
    /// round 9 Pa under, four more updates to walk them back). It raises rho
    /// instead; a round that ended on its tolerance updates them.
    #[test]
    fn a_round_cut_short_by_its_budget_raises_rho_and_keeps_the_multipliers() {
        on_first_guess(300.0, |prob, mut q, first| {
            let traj = first.traj;
            assert!(excess(&prob.cfg, &traj, Q) > 10.0);
            let m = |cfg: &SimConfig| cfg.path_multipliers.clone().unwrap();

            q.inner_iterations = INNER_ITERATIONS;
            assert_eq!(q.update(&mut prob.cfg, &traj), Verdict::Updated);
            assert_eq!(m(&prob.cfg).rho_of(Q), RHO_INITIAL * RHO_GROWTH);
            assert_eq!(stored_max(&m(&prob.cfg)), 0.0);
            assert_eq!(q.inner_gamma, INNER_GAMMA_START);
            assert_eq!(q.inner_iterations, 0);

            assert_eq!(q.update(&mut prob.cfg, &traj), Verdict::Updated);
            assert!(stored_max(&m(&prob.cfg)) > 0.0);
        });
    }

    /// Just over the bound (2 tolerances), a round its budget ended updates
    /// the multipliers: the update is right there (the Table 6-3 chain's
    /// warm 600 Pa point), and raising rho cost it 25 iterations.
    #[test]
    fn a_round_cut_short_just_over_the_bound_updates_the_multipliers() {
        let peak = on_first_guess(1e5, |prob, _, first| first.traj.max_q_pa(&prob.cfg.wind));
        on_first_guess(peak / 1.002, |prob, mut q, first| {
            let traj = first.traj;
            let over = excess(&prob.cfg, &traj, Q) / tolerance(&prob.cfg, Q);
            assert!(over > 1.0 && over < BUDGET_RULE_MIN_EXCESS, "{over}");
            q.inner_iterations = INNER_ITERATIONS;
            assert_eq!(q.update(&mut prob.cfg, &traj), Verdict::Updated);
            let m = prob.cfg.path_multipliers.clone().unwrap();
            assert_eq!(m.rho_of(Q), RHO_INITIAL);
            assert!(stored_max(&m) > 0.0);
        });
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
        on_first_guess(300.0, |prob, mut q, first| {
            let predicted = update_change_kg(&prob.cfg, &first.traj);
            assert!(predicted > 1.0, "{predicted}");
            assert_eq!(q.update(&mut prob.cfg, &first.traj), Verdict::Updated);
            let again = prob
                .fly(first.design, first.control.clone(), None)
                .expect("the same controls fly");
            let moved = again.traj.penalty() - first.traj.penalty();
            assert!(
                (moved - predicted).abs() < 0.01 * predicted,
                "moved {moved} kg, predicted {predicted} kg"
            );
            // A bound nowhere reached leaves zero multipliers at zero: no move.
            let mut loose = SimConfig::from_case(&glide_under(1e5));
            PathBoundLoop::start(&mut loose, 1e-6).expect("a bound");
            assert_eq!(update_change_kg(&loose, &first.traj), 0.0);
        });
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
        let q = PathBoundLoop::start(&mut cfg, 1e-6).expect("a bound");
        let resolution = 1e-5;
        assert!(!q.inner_done(1.0, false, None, resolution));
        assert!(!q.inner_done(1.0, false, Some(2e-5), resolution));
        assert!(q.inner_done(1.0, false, Some(5e-6), resolution));
        assert!(q.inner_done(1e-3, false, None, resolution));
        assert!(q.inner_done(1.0, true, None, resolution));
    }
}
