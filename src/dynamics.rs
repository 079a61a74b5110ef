//! Equations of motion of both flight phases (docs/model.md §2, §7) and the running
//! cost of the dynamic-pressure and angle-of-attack bounds (docs/model.md §8,
//! docs/algorithm.md §6), in physical (forward) time.

use crate::dual::Scalar;
use crate::model::G0_MPS2;
use crate::model::aero::{
    LANDER_DRAG_COEFFICIENT, cone_coefficients_cs, cone_zero_alpha_drag, line_length_correction,
    parachute_drag_vs_mach,
};
use crate::model::atmosphere::{density_kg_m3, speed_of_sound_mps};
use crate::model::vehicle::Vehicle;
use crate::model::wind::Wind;

/// Flight phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Hypersonic glide of the aeroshell; pitch is the control.
    Glide,
    /// Parachute-aided descent of lander + parachute; no control (alpha = 0).
    Parachute,
}

impl Phase {
    pub fn as_str(self) -> &'static str {
        match self {
            Phase::Glide => "glide",
            Phase::Parachute => "parachute",
        }
    }
}

/// State `[x, y, vx, vy]` (m, m, m/s, m/s), inertial velocities (docs/model.md §1).
pub type State<S> = [S; 4];

/// Air-relative quantities at a state (docs/model.md §2, 4.34–4.38).
#[derive(Debug, Clone, Copy)]
pub struct AirData<S> {
    pub wind_mps: S,
    /// Horizontal velocity relative to the air, vx - W(y).
    pub vx_air_mps: S,
    pub speed_mps: S,
    pub flight_path_angle_rad: S,
    pub density_kg_m3: S,
    pub dynamic_pressure_pa: S,
    pub mach: S,
}

/// Flight-path angle relative to the air, atan2(vy, vx - W(y)) (docs/model.md §2).
#[inline]
pub fn flight_path_angle_rad<S: Scalar>(x: &State<S>, wind: &Wind) -> S {
    x[3].atan2(x[2] - wind.speed_mps(x[1]))
}

#[inline]
pub fn air_data<S: Scalar>(x: &State<S>, wind: &Wind) -> AirData<S> {
    let w = wind.speed_mps(x[1]);
    let vxl = x[2] - w;
    let v = (vxl * vxl + x[3] * x[3]).sqrt();
    let rho = density_kg_m3(x[1]);
    AirData {
        wind_mps: w,
        vx_air_mps: vxl,
        speed_mps: v,
        flight_path_angle_rad: x[3].atan2(vxl),
        density_kg_m3: rho,
        dynamic_pressure_pa: rho * v * v * 0.5,
        mach: v / speed_of_sound_mps(x[1]),
    }
}

/// The bounds that enter the running cost, with their weights (SI, docs/cases.md).
/// Half-width of the C2 rounding of a dynamic-pressure bound's penalty (Pa).
/// The thesis' `K (Q - Qmax)^2` for `Q > Qmax` (Eq. 7.1) has a jump in its
/// second derivative at the bound, where the optimum of a bounded case sits; a
/// Newton step cannot see a penalty that is not yet active, overshoots into it
/// and crawls (docs/algorithm.md §7). Rounded over `Qmax +- 1 Pa` (see
/// `Scalar::smooth_hinge_sq`) the curvature builds up before the bound is
/// reached; beyond `Qmax + 1 Pa` the penalty is the thesis' plus a constant
/// `K / 3 Pa^2`.
pub const Q_BOUND_ROUNDING_PA: f64 = 1.0;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Glide-phase dynamic-pressure bound and weight KQ.
    pub q_max_pa: Option<f64>,
    pub q_weight: f64,
    /// Parachute-phase bound and weight KQp.
    pub q_max_parachute_pa: Option<f64>,
    pub q_weight_parachute: f64,
    /// Glide-phase |alpha| bound and the weight of its penalty (thesis Eq. 7.1).
    pub alpha_max_rad: f64,
    pub alpha_weight: f64,
}

/// Everything the right-hand side needs besides state and control.
#[derive(Debug, Clone, Copy)]
pub struct Environment<'a, S> {
    pub vehicle: &'a Vehicle<S>,
    /// Zero-alpha drag of the cone, C_Do(delta_c).
    pub cone_cdo: S,
    /// K_CD(l_e / D0) * parachute area and lander C_D * area: the parachute-phase drag areas.
    pub parachute_drag_area_per_cd_m2: S,
    pub lander_drag_area_m2: S,
    pub wind: &'a Wind,
    pub bounds: &'a Bounds,
    /// cos(alpha_max), for the inner loop's test of the alpha bound.
    pub alpha_max_cos: f64,
    /// 1 / mass of each phase: the inner loop multiplies.
    pub inv_entry_mass: S,
    pub inv_descent_mass: S,
    /// The dynamic-pressure running cost of each phase on the step being
    /// flown (per grid interval under an augmented Lagrangian).
    pub q_glide: Option<QTerm>,
    pub q_parachute: Option<QTerm>,
}

/// One phase's dynamic-pressure running cost on one grid interval,
/// `weight * hinge^2(Q - threshold) - offset`, the hinge's corner rounded
/// (C2) over `+- rounding_pa` (docs/algorithm.md §9).
///
/// The thesis' penalty (Eq. 7.1) is `weight = KQ`, `threshold = Qmax`,
/// `offset = 0`. Rockafellar's augmented-Lagrangian term for `Q <= Qmax` with
/// multiplier `lambda >= 0` and penalty parameter `rho`,
/// `(rho/2) max(0, g + lambda/rho)^2 - lambda^2/(2 rho)` with `g = Q - Qmax`,
/// is `weight = rho/2`, `threshold = Qmax - lambda/rho`,
/// `offset = lambda^2/(2 rho)`: the same shape, so one code path serves both.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QTerm {
    pub threshold_pa: f64,
    /// kg / (Pa^2 s).
    pub weight: f64,
    /// kg / s.
    pub offset: f64,
    pub rounding_pa: f64,
}

impl QTerm {
    /// The thesis' penalty `KQ hinge^2(Q - Qmax)`.
    pub fn penalty(q_max_pa: f64, weight: f64) -> QTerm {
        QTerm {
            threshold_pa: q_max_pa,
            weight,
            offset: 0.0,
            rounding_pa: Q_BOUND_ROUNDING_PA,
        }
    }

    /// The augmented-Lagrangian term of multiplier `lambda` (kg / (Pa s)) and
    /// penalty parameter `rho` (kg / (Pa^2 s)).
    pub fn augmented(q_max_pa: f64, rho: f64, lambda: f64, rounding_pa: f64) -> QTerm {
        QTerm {
            threshold_pa: q_max_pa - lambda / rho,
            weight: 0.5 * rho,
            offset: 0.5 * lambda * lambda / rho,
            rounding_pa,
        }
    }

    /// The running cost at dynamic pressure `q` (kg / s).
    #[inline(always)]
    pub fn cost<S: Scalar>(&self, q: S) -> S {
        (q - self.threshold_pa).smooth_hinge_sq(self.rounding_pa) * self.weight - self.offset
    }

    /// Its derivative in `q`: the first-order multiplier estimate
    /// `max(0, lambda + rho g)` of the augmented Lagrangian (kg / (Pa s)).
    pub fn slope(&self, q: f64) -> f64 {
        let d = crate::dual::Dual::<1>::var(q - self.threshold_pa, 0);
        d.smooth_hinge_sq(self.rounding_pa).eps[0] * self.weight
    }
}

impl<'a, S: Scalar> Environment<'a, S> {
    pub fn new(
        vehicle: &'a Vehicle<S>,
        cone_half_angle_rad: S,
        wind: &'a Wind,
        bounds: &'a Bounds,
    ) -> Self {
        let kcd = line_length_correction(vehicle.line_length_m / vehicle.parachute_diameter_m);
        Environment {
            vehicle,
            cone_cdo: cone_zero_alpha_drag(cone_half_angle_rad),
            parachute_drag_area_per_cd_m2: kcd * vehicle.parachute_area_m2,
            lander_drag_area_m2: vehicle.lander_area_m2 * LANDER_DRAG_COEFFICIENT,
            wind,
            bounds,
            alpha_max_cos: bounds.alpha_max_rad.cos(),
            inv_entry_mass: S::cst(1.0) / vehicle.entry_mass_kg,
            inv_descent_mass: S::cst(1.0) / vehicle.descent_mass_kg,
            q_glide: bounds.q_max_pa.map(|q| QTerm::penalty(q, bounds.q_weight)),
            q_parachute: bounds
                .q_max_parachute_pa
                .map(|q| QTerm::penalty(q, bounds.q_weight_parachute)),
        }
    }
}

/// The glide's control at one instant: the pitch, or the angle of attack
/// itself (`theta = alpha + gamma_f`; given alpha, no round trip through theta).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Attitude<S> {
    PitchRad(S),
    AlphaRad(S),
}

impl<S: Scalar> Attitude<S> {
    /// The sine and cosine of the attitude angle, evaluated once: the two
    /// middle RK4 stages fly the same control.
    #[inline(always)]
    pub fn trig(self) -> AttitudeTrig<S> {
        match self {
            Attitude::PitchRad(theta) => {
                let (sin, cos) = theta.sin_cos();
                AttitudeTrig::Pitch { sin, cos }
            }
            Attitude::AlphaRad(alpha) => {
                let (sin, cos) = alpha.sin_cos();
                AttitudeTrig::Alpha { sin, cos }
            }
        }
    }
}

/// An [`Attitude`] by the sine and cosine of its angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AttitudeTrig<S> {
    Pitch { sin: S, cos: S },
    Alpha { sin: S, cos: S },
}

impl<S: Scalar> AttitudeTrig<S> {
    /// Zero angle of attack: what the parachute phase, which has no control, is handed.
    pub fn level() -> Self {
        AttitudeTrig::Alpha {
            sin: S::cst(0.0),
            cos: S::cst(1.0),
        }
    }
}

/// Physical time derivative of the state and the running cost L at `x`.
///
/// `attitude` is the control in the glide phase and ignored in the
/// parachute phase. Returns `(f, L)`.
#[inline(always)]
pub fn rates<S: Scalar>(
    phase: Phase,
    x: &State<S>,
    attitude: Attitude<S>,
    env: &Environment<S>,
) -> (State<S>, S) {
    let trig = match phase {
        Phase::Glide => attitude.trig(),
        Phase::Parachute => AttitudeTrig::level(),
    };
    rates_trig(phase, x, trig, env)
}

/// [`rates`] given the attitude's sine and cosine.
#[inline(always)]
pub fn rates_trig<S: Scalar>(
    phase: Phase,
    x: &State<S>,
    attitude: AttitudeTrig<S>,
    env: &Environment<S>,
) -> (State<S>, S) {
    // Only what each phase needs: the glide needs no Mach number, the
    // parachute no flight-path angle (this is the integration's inner loop).
    let w = env.wind.speed_mps(x[1]);
    let vxl = x[2] - w;
    let v = (vxl * vxl + x[3] * x[3]).sqrt();
    let q = density_kg_m3(x[1]) * v * v * 0.5;
    let cos_g = vxl / v;
    let sin_g = x[3] / v;
    let (drag, lift, inv_mass, penalty) = match phase {
        Phase::Glide => {
            let (sin_a, cos_a) = match attitude {
                // alpha = theta - gamma_f, through its sine and cosine.
                AttitudeTrig::Pitch { sin: st, cos: ct } => {
                    (st * cos_g - ct * sin_g, ct * cos_g + st * sin_g)
                }
                AttitudeTrig::Alpha { sin, cos } => (sin, cos),
            };
            let (cd, cl) = cone_coefficients_cs(env.cone_cdo, cos_a, sin_a);
            let qa = q * env.vehicle.aeroshell_area_m2;
            let b = env.bounds;
            let mut penalty = S::cst(0.0);
            if let Some(term) = &env.q_glide {
                penalty = term.cost(q);
            }
            // |alpha| > alpha_max (<= 90 deg) exactly when cos(alpha) < cos(alpha_max).
            // The optimiser keeps alpha inside the box, so this penalty only
            // prices a pitch history flown as given (a re-simulation).
            if cos_a.re() < env.alpha_max_cos {
                let over = (sin_a.atan2(cos_a).abs() - b.alpha_max_rad).pos();
                penalty = penalty + over * over * b.alpha_weight;
            }
            (qa * cd, qa * cl, env.inv_entry_mass, penalty)
        }
        Phase::Parachute => {
            let mach = v / speed_of_sound_mps(x[1]);
            let cdp = parachute_drag_vs_mach(mach);
            let drag = q * (env.lander_drag_area_m2 + env.parachute_drag_area_per_cd_m2 * cdp);
            let mut penalty = S::cst(0.0);
            if let Some(term) = &env.q_parachute {
                penalty = term.cost(q);
            }
            (drag, S::cst(0.0), env.inv_descent_mass, penalty)
        }
    };
    let f = [
        x[2],
        x[3],
        (-(drag * cos_g) - lift * sin_g) * inv_mass,
        (lift * cos_g - drag * sin_g) * inv_mass - G0_MPS2,
    ];
    (f, penalty)
}

/// Energy cutoff Omega = (v^2 + 2 g0 y) - (vf^2 + 2 g0 yf) (docs/model.md §8, 4.29).
#[inline]
pub fn energy_cutoff<S: Scalar>(x: &State<S>, entry: &[f64; 4]) -> S {
    let e_entry = entry[2] * entry[2] + entry[3] * entry[3] + 2.0 * G0_MPS2 * entry[1];
    x[2] * x[2] + x[3] * x[3] + x[1] * (2.0 * G0_MPS2) - e_entry
}

/// Terminal constraints psi = [x - xf, y - yf, vx - vxf] (docs/model.md §8, 4.30).
#[inline]
pub fn terminal_constraints<S: Scalar>(x: &State<S>, entry: &[f64; 4]) -> [S; 3] {
    [x[0] - entry[0], x[1] - entry[1], x[2] - entry[2]]
}
