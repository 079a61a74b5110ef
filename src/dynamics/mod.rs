//! Equations of motion of both flight phases (docs/model.md §2, §7) and the running
//! cost of the path bounds (dynamic pressure, heat rate, load) and the
//! angle-of-attack bound (docs/model.md §8, §10, docs/algorithm.md §6), in
//! physical (forward) time.

use crate::dual::Scalar;
use crate::model::G0_MPS2;
use crate::model::aero::{
    DragFitPiece, LANDER_DRAG_COEFFICIENT, cone_coefficients_cs, cone_zero_alpha_drag,
    line_length_correction, parachute_drag_on_piece, parachute_drag_vs_mach,
};
use crate::model::atmosphere::{density_kg_m3, speed_of_sound_mps};
use crate::model::loads::{heat_rate_w_m2, sensed_load_g};
use crate::model::vehicle::Vehicle;
use crate::model::wind::Wind;

pub mod layout;
mod path;
pub mod planar;
pub use path::{PathBound, PathBounds, PathQuantity, PathTerm, PathTerms, Q_BOUND_ROUNDING_PA};

/// Flight phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Hypersonic glide of the aeroshell; pitch is the control.
    Glide,
    /// Parachute-aided descent of lander + parachute; no control (alpha = 0).
    Parachute,
    /// All-propulsive descent of the lander to touchdown; throttle and
    /// thrust direction are the controls, mass is a state (docs/model.md §12).
    Powered,
}

impl Phase {
    /// How many phases there are (the width of per-phase tables).
    pub const COUNT: usize = 3;
    pub const ALL: [Phase; 3] = [Phase::Glide, Phase::Parachute, Phase::Powered];

    /// The phase's place in per-phase tables.
    pub const fn index(self) -> usize {
        match self {
            Phase::Glide => 0,
            Phase::Parachute => 1,
            Phase::Powered => 2,
        }
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Phase::Glide => "glide",
            Phase::Parachute => "parachute",
            Phase::Powered => "powered",
        }
    }
}

/// A switch between phases (docs/model.md §7, §12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Switch {
    /// Parachute deployment at `t_s1`: glide before, parachute after.
    Deployment,
    /// Parachute cut and engine ignition at `t_s2`: parachute before,
    /// powered after.
    Ignition,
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
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Dynamic pressure, heat rate and load, per phase.
    pub path: PathBounds,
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
    /// C_D(alpha = 0, delta_c) * A_po of an aeroshell carried through the
    /// parachute phase (docs/model.md §11), else zero.
    pub carried_aeroshell_drag_area_m2: S,
    pub wind: &'a Wind,
    pub bounds: &'a Bounds,
    /// cos(alpha_max), for the inner loop's test of the alpha bound.
    pub alpha_max_cos: f64,
    /// 1 / mass of each phase: the inner loop multiplies.
    pub inv_entry_mass: S,
    pub inv_descent_mass: S,
    /// 1 / touchdown mass: the powered phase's mass where it starts.
    pub inv_touchdown_mass: S,
    /// The powered phase's engines: full thrust (N) and 1 / (Isp g0) (s/m).
    pub max_thrust_n: S,
    pub inv_exhaust_speed: f64,
    /// The path bounds' running costs of each phase on the step being
    /// flown (per grid interval under an augmented Lagrangian).
    pub terms: PathTerms,
    /// Nose radius r_n (m) of the Sutton–Graves heat rate.
    pub nose_radius_m: f64,
    /// The piece of the parachute's drag fit the step being flown stays
    /// on (`None`: the piece of each evaluation's Mach number; see
    /// `DragFitPiece`).
    pub drag_fit_piece: Option<DragFitPiece>,
}

impl<'a, S: Scalar> Environment<'a, S> {
    pub fn new(
        vehicle: &'a Vehicle<S>,
        cone_half_angle_rad: S,
        wind: &'a Wind,
        bounds: &'a Bounds,
    ) -> Self {
        let kcd = line_length_correction(vehicle.line_length_m / vehicle.parachute_diameter_m);
        let cone_cdo = cone_zero_alpha_drag(cone_half_angle_rad);
        Environment {
            vehicle,
            cone_cdo,
            parachute_drag_area_per_cd_m2: kcd * vehicle.parachute_area_m2,
            lander_drag_area_m2: vehicle.lander_area_m2 * LANDER_DRAG_COEFFICIENT,
            carried_aeroshell_drag_area_m2: if vehicle.aeroshell_in_parachute_phase {
                cone_cdo * vehicle.aeroshell_area_m2
            } else {
                S::cst(0.0)
            },
            wind,
            bounds,
            alpha_max_cos: bounds.alpha_max_rad.cos(),
            inv_entry_mass: S::cst(1.0) / vehicle.entry_mass_kg,
            inv_descent_mass: S::cst(1.0) / vehicle.descent_mass_kg,
            inv_touchdown_mass: if vehicle.powered.touchdown_mass_kg.re() > 0.0 {
                S::cst(1.0) / vehicle.powered.touchdown_mass_kg
            } else {
                S::cst(0.0)
            },
            max_thrust_n: vehicle.powered.max_thrust_n,
            inv_exhaust_speed: 1.0 / vehicle.powered.exhaust_speed_mps,
            terms: PathTerms::penalties(&bounds.path),
            nose_radius_m: vehicle.nose_radius_m,
            drag_fit_piece: None,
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
        Phase::Parachute | Phase::Powered => AttitudeTrig::level(),
    };
    rates_trig(phase, x, trig, env)
}

/// What the right-hand side and the path bounds need at one state and
/// attitude: the aerodynamic forces and the air data they come from.
#[derive(Debug, Clone, Copy)]
pub struct Forces<S> {
    pub drag_n: S,
    pub lift_n: S,
    pub inv_mass_per_kg: S,
    pub cos_gamma: S,
    pub sin_gamma: S,
    /// Angle of attack's sine and cosine (0 deg in the parachute phase).
    pub sin_alpha: S,
    pub cos_alpha: S,
    pub density_kg_m3: S,
    pub speed_mps: S,
    pub dynamic_pressure_pa: S,
}

/// The forces of `phase` at `x` flown at `attitude` (docs/model.md §6-7).
#[inline(always)]
pub fn forces<S: Scalar>(
    phase: Phase,
    x: &State<S>,
    attitude: AttitudeTrig<S>,
    env: &Environment<S>,
) -> Forces<S> {
    // Only what each phase needs: the glide needs no Mach number, the
    // parachute no flight-path angle (this is the integration's inner loop).
    let w = env.wind.speed_mps(x[1]);
    let vxl = x[2] - w;
    let v = (vxl * vxl + x[3] * x[3]).sqrt();
    let rho = density_kg_m3(x[1]);
    let q = rho * v * v * 0.5;
    let cos_g = vxl / v;
    let sin_g = x[3] / v;
    let (drag, lift, inv_mass, sin_a, cos_a) = match phase {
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
            (qa * cd, qa * cl, env.inv_entry_mass, sin_a, cos_a)
        }
        Phase::Parachute => {
            let mach = v / speed_of_sound_mps(x[1]);
            let cdp = match env.drag_fit_piece {
                Some(piece) => parachute_drag_on_piece(mach, piece),
                None => parachute_drag_vs_mach(mach),
            };
            let drag = q
                * (env.lander_drag_area_m2
                    + env.parachute_drag_area_per_cd_m2 * cdp
                    + env.carried_aeroshell_drag_area_m2);
            let zero = S::cst(0.0);
            (drag, zero, env.inv_descent_mass, zero, S::cst(1.0))
        }
        Phase::Powered => {
            // The lander alone: the parachute is cut and the aeroshell gone
            // (docs/model.md §12). Its mass is the state's: the caller sets
            // it (`Forces::with_mass`); this is the touchdown mass's.
            let zero = S::cst(0.0);
            let drag = q * env.lander_drag_area_m2;
            (drag, zero, env.inv_touchdown_mass, zero, S::cst(1.0))
        }
    };
    Forces {
        drag_n: drag,
        lift_n: lift,
        inv_mass_per_kg: inv_mass,
        cos_gamma: cos_g,
        sin_gamma: sin_g,
        sin_alpha: sin_a,
        cos_alpha: cos_a,
        density_kg_m3: rho,
        speed_mps: v,
        dynamic_pressure_pa: q,
    }
}

impl<S: Scalar> Forces<S> {
    /// The same forces on a body of mass `mass_kg` (the powered phase's state).
    #[inline(always)]
    pub fn with_mass(mut self, mass_kg: S) -> Self {
        self.inv_mass_per_kg = S::cst(1.0) / mass_kg;
        self
    }

    /// The value of a path quantity (docs/model.md §2, §10).
    #[inline(always)]
    pub fn path_value(&self, quantity: PathQuantity, nose_radius_m: f64) -> S {
        match quantity {
            PathQuantity::DynamicPressure => self.dynamic_pressure_pa,
            PathQuantity::HeatRate => {
                heat_rate_w_m2(self.density_kg_m3, self.speed_mps, nose_radius_m)
            }
            PathQuantity::Load => sensed_load_g(self.drag_n, self.lift_n, self.inv_mass_per_kg),
        }
    }
}

/// [`rates`] given the attitude's sine and cosine.
#[inline(always)]
pub fn rates_trig<S: Scalar>(
    phase: Phase,
    x: &State<S>,
    attitude: AttitudeTrig<S>,
    env: &Environment<S>,
) -> (State<S>, S) {
    let a = forces(phase, x, attitude, env);
    let mut penalty = path_penalty(phase, &a, env);
    // |alpha| > alpha_max (<= 90 deg) exactly when cos(alpha) < cos(alpha_max)
    // (never in the parachute phase, flown at zero alpha). The optimiser
    // keeps alpha inside the box, so this penalty only prices a pitch
    // history flown as given (a re-simulation).
    if a.cos_alpha.re() < env.alpha_max_cos {
        let b = env.bounds;
        let over = (a.sin_alpha.atan2(a.cos_alpha).abs() - b.alpha_max_rad).pos();
        penalty = penalty + over * over * b.alpha_weight;
    }
    let (drag, lift, inv_mass) = (a.drag_n, a.lift_n, a.inv_mass_per_kg);
    let (cos_g, sin_g) = (a.cos_gamma, a.sin_gamma);
    let f = [
        x[2],
        x[3],
        (-(drag * cos_g) - lift * sin_g) * inv_mass,
        (lift * cos_g - drag * sin_g) * inv_mass - G0_MPS2,
    ];
    (f, penalty)
}

/// The path bounds' running cost of `phase` at forces `a`.
#[inline(always)]
fn path_penalty<S: Scalar>(phase: Phase, a: &Forces<S>, env: &Environment<S>) -> S {
    let mut penalty = S::cst(0.0);
    for quantity in PathQuantity::ALL {
        if let Some(term) = env.terms.get(phase, quantity) {
            penalty = penalty + term.cost(a.path_value(quantity, env.nose_radius_m));
        }
    }
    penalty
}

/// The powered phase's control at one instant: throttle `u` in [0, 1] and
/// thrust direction `phi` from the local horizontal, positive up (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thrust<S> {
    pub throttle: S,
    pub direction_rad: S,
}

impl<S: Scalar> Thrust<S> {
    /// The thrust vector's components (N) for engines of full thrust `max_thrust_n`.
    #[inline(always)]
    pub fn components(self, max_thrust_n: S) -> ThrustComponents<S> {
        let (sin, cos) = self.direction_rad.sin_cos();
        let t = self.throttle * max_thrust_n;
        ThrustComponents {
            thrust_n: t,
            horizontal_n: t * cos,
            vertical_n: t * sin,
        }
    }
}

/// A thrust by its magnitude and components (N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThrustComponents<S> {
    pub thrust_n: S,
    pub horizontal_n: S,
    pub vertical_n: S,
}

/// The powered phase's physical time derivatives at `x` of mass `mass_kg`
/// (docs/model.md §12): `m dv/dt = lander drag + T (cos phi, sin phi) - m g`,
/// `dm/dt = -T / (Isp g0)`. Returns `(f, dm/dt, L)`.
#[inline(always)]
pub fn powered_rates<S: Scalar>(
    x: &State<S>,
    mass_kg: S,
    thrust: ThrustComponents<S>,
    env: &Environment<S>,
) -> (State<S>, S, S) {
    let a = forces(Phase::Powered, x, AttitudeTrig::level(), env).with_mass(mass_kg);
    let penalty = path_penalty(Phase::Powered, &a, env);
    let inv_mass = a.inv_mass_per_kg;
    let f = [
        x[2],
        x[3],
        (thrust.horizontal_n - a.drag_n * a.cos_gamma) * inv_mass,
        (thrust.vertical_n - a.drag_n * a.sin_gamma) * inv_mass - G0_MPS2,
    ];
    (f, thrust.thrust_n * (-env.inv_exhaust_speed), penalty)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::vehicle::{AeroshellJettison, VehicleSpec};

    /// docs/model.md §12 model checks: a hovering lander (thrust m g0 up,
    /// still air, at rest but for 1e-9 m/s) does not accelerate, burns
    /// T / (Isp g0), and the powered phase's drag is the lander's alone.
    #[test]
    fn a_powered_lander_hovers_on_its_weight_and_burns_at_isp() {
        let cone = 19.4f64.to_radians();
        let spec = VehicleSpec::default();
        let v = Vehicle::glide_parachute_powered(&spec, cone, 13.7, 15_000.0, 300.0);
        let wind = Wind::from_spec(&crate::model::wind::WindSpec::default());
        let bounds = Bounds {
            path: PathBounds::default(),
            alpha_max_rad: 1.0,
            alpha_weight: 0.0,
        };
        let env = Environment::new(&v, cone, &wind, &bounds);
        let m = 1200.0;
        let hover = Thrust {
            throttle: m * G0_MPS2 / 15_000.0,
            direction_rad: std::f64::consts::FRAC_PI_2,
        };
        let still = [0.0, 2_000.0, 0.0, -1e-9];
        let (f, dm, l) = powered_rates(&still, m, hover.components(15_000.0), &env);
        assert!(f[2].abs() < 1e-9 && f[3].abs() < 1e-9, "{f:?}");
        assert_eq!(l, 0.0);
        let flow = m * G0_MPS2 / (225.0 * crate::model::loads::EARTH_G0_MPS2);
        assert!((dm + flow).abs() < 1e-12, "{dm} vs -{flow}");
        // Horizontal thrust at phi = 0; the drag is the lander's.
        let x = [0.0, 2_000.0, 40.0, -60.0];
        let level = Thrust {
            throttle: 0.5,
            direction_rad: 0.0,
        };
        let (f, _, _) = powered_rates(&x, m, level.components(15_000.0), &env);
        let a = forces(Phase::Parachute, &x, AttitudeTrig::level(), &env);
        let lander_drag = a.dynamic_pressure_pa * env.lander_drag_area_m2;
        let ax = (7_500.0 - lander_drag * a.cos_gamma) / m;
        let ay = -lander_drag * a.sin_gamma / m - G0_MPS2;
        assert!((f[2] - ax).abs() < 1e-9 && (f[3] - ay).abs() < 1e-9);
        assert!(lander_drag < a.drag_n, "the parachute's drag is gone");
    }

    /// docs/model.md §11: the carried aeroshell adds its zero-alpha drag
    /// `C_D(0, delta_c) A_po q` to the parachute phase and its mass to the
    /// phase's; the glide is unchanged.
    #[test]
    fn a_carried_aeroshell_drags_and_weighs_in_the_parachute_phase() {
        let cone = 19.4f64.to_radians();
        let early_spec = VehicleSpec::default();
        let late_spec = VehicleSpec {
            aeroshell_jettison: AeroshellJettison::AtLandingState,
            ..early_spec
        };
        let early = Vehicle::glide_parachute(&early_spec, cone, 13.7);
        let late = Vehicle::glide_parachute(&late_spec, cone, 13.7);
        let wind = Wind::from_spec(&crate::model::wind::WindSpec::default());
        let bounds = Bounds {
            path: PathBounds::default(),
            alpha_max_rad: 1.0,
            alpha_weight: 0.0,
        };
        let x = [50_000.0, 8_000.0, 250.0, -120.0];
        let (e, l) = (
            Environment::new(&early, cone, &wind, &bounds),
            Environment::new(&late, cone, &wind, &bounds),
        );
        let level = AttitudeTrig::level();
        let (fe, fl) = (
            forces(Phase::Parachute, &x, level, &e),
            forces(Phase::Parachute, &x, level, &l),
        );
        let extra = fe.dynamic_pressure_pa * cone_zero_alpha_drag(cone) * early.aeroshell_area_m2;
        assert!(extra > 0.0);
        assert!((fl.drag_n - fe.drag_n - extra).abs() < 1e-9 * fl.drag_n);
        assert_eq!(fl.inv_mass_per_kg, 1.0 / early.entry_mass_kg);
        let pitch = Attitude::AlphaRad(0.3).trig();
        let (ge, gl) = (
            forces(Phase::Glide, &x, pitch, &e),
            forces(Phase::Glide, &x, pitch, &l),
        );
        assert_eq!((ge.drag_n, ge.lift_n), (gl.drag_n, gl.lift_n));
    }
}
