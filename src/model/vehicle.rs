//! Vehicle geometry and masses (docs/model.md §5, Eq. 3.1–3.13).

use serde::{Deserialize, Serialize};

use crate::dual::Scalar;
use crate::model::propulsion::{engine_mass_kg, exhaust_speed_mps, tank_mass_kg};

/// Disk-gap-band gores (N), canopy areal mass (kg/m^2), line mass per length (kg/m).
pub const GORES: f64 = 72.0;
pub const CANOPY_AREAL_MASS_KG_M2: f64 = 0.0983;
pub const LINE_MASS_KG_M: f64 = 0.00397;
/// 12.5 % geometric porosity: the cloth covers 0.875 of the nominal area (3.10).
pub const CANOPY_CLOTH_FRACTION: f64 = 0.875;
/// Whole system over canopy + lines: 1.435 * 1.32 (3.12–3.13).
pub const PARACHUTE_SYSTEM_FACTOR: f64 = 1.8942;
/// Lander diameter over aeroshell base diameter (3.6); trailing distance over lander diameter (3.7).
pub const LANDER_DIAMETER_RATIO: f64 = 0.8;
pub const TRAILING_DISTANCE_RATIO: f64 = 8.5;
/// Inflated over nominal parachute diameter (3.8–3.9).
pub const INFLATED_DIAMETER_RATIO: f64 = 0.72;

/// The vehicle's constants (docs/model.md §5), as a case gives them (`vehicle`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VehicleSpec {
    pub volume_m3: f64,
    pub lander_mass_kg: f64,
    pub payload_mass_kg: f64,
    pub aeroshell_areal_mass_kg_m2: f64,
    /// Nose radius of the Sutton–Graves heat rate (docs/model.md §10).
    pub nose_radius_m: f64,
    /// When the aeroshell is dropped (not in a glide case; docs/model.md §11).
    pub aeroshell_jettison: AeroshellJettison,
    /// Specific impulse of the terminal engines (s; docs/model.md §12).
    pub engine_isp_s: f64,
    /// Engine thrust over its own Earth weight, `T_max / (m_e g0)` (docs/model.md §12).
    pub engine_thrust_to_weight: f64,
    /// Tank mass per kg of loaded propellant (docs/model.md §12).
    pub tank_mass_fraction: f64,
}

/// When the coupled vehicle drops its aeroshell (docs/model.md §11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum AeroshellJettison {
    /// At parachute deployment `t_s1` (the thesis).
    #[default]
    AtDeployment,
    /// After the landing state: the parachute phase carries the aeroshell's
    /// mass and its zero-alpha drag (the thesis' §7.2.2).
    AtLandingState,
}

impl Default for VehicleSpec {
    fn default() -> Self {
        VehicleSpec {
            volume_m3: 200.0,
            lander_mass_kg: 950.0,
            payload_mass_kg: 1000.0,
            aeroshell_areal_mass_kg_m2: 10.0,
            nose_radius_m: super::loads::DEFAULT_NOSE_RADIUS_M,
            aeroshell_jettison: AeroshellJettison::AtDeployment,
            engine_isp_s: super::propulsion::DEFAULT_ENGINE_ISP_S,
            engine_thrust_to_weight: super::propulsion::DEFAULT_ENGINE_THRUST_TO_WEIGHT,
            tank_mass_fraction: super::propulsion::DEFAULT_TANK_MASS_FRACTION,
        }
    }
}

/// The masses and areas that a design `(delta_c, D0)` implies.
///
/// Generic over the scalar so that a dual number carries the derivatives of
/// every quantity with respect to the design parameters.
#[derive(Debug, Clone, Copy)]
pub struct Vehicle<S> {
    /// Aeroshell cone base diameter d_a (3.5).
    pub base_diameter_m: S,
    /// Aeroshell reference (base) area A_po.
    pub aeroshell_area_m2: S,
    /// Aeroshell mass m_a, base plus lateral area (3.4).
    pub aeroshell_mass_kg: S,
    /// Lander diameter d_l (3.6) and area A_l.
    pub lander_diameter_m: S,
    pub lander_area_m2: S,
    /// Suspension line length l_e (3.8–3.9).
    pub line_length_m: S,
    /// Parachute nominal diameter D0 and area A_p.
    pub parachute_diameter_m: S,
    pub parachute_area_m2: S,
    /// Whole parachute system mass m_o (3.12–3.13).
    pub parachute_mass_kg: S,
    /// Lander (glide_parachute) or fixed payload (glide) mass.
    pub lander_or_payload_kg: f64,
    /// Nose radius r_n of the heat rate (docs/model.md §10).
    pub nose_radius_m: f64,
    /// Whether the parachute phase still carries the aeroshell (jettisoned
    /// after the landing state, docs/model.md §11).
    pub aeroshell_in_parachute_phase: bool,
    /// Mass in the glide phase m_v (3.1) and in the parachute phase m_p (3.3).
    pub entry_mass_kg: S,
    pub descent_mass_kg: S,
    /// The powered phase's engines and propellant (docs/model.md §12), zero
    /// without one.
    pub powered: Propulsion<S>,
}

/// The terminal engines of a powered landing and what they carry
/// (docs/model.md §12).
#[derive(Debug, Clone, Copy)]
pub struct Propulsion<S> {
    /// Full thrust T_max (N).
    pub max_thrust_n: S,
    /// Loaded propellant P (kg).
    pub propellant_mass_kg: S,
    /// Engines `T_max / (T/W g0)` and tanks `f P` (kg).
    pub engine_mass_kg: S,
    pub tank_mass_kg: S,
    /// Mass at touchdown, lander + engines + tanks (kg): where the powered
    /// phase's mass state starts, integrating backward.
    pub touchdown_mass_kg: S,
    /// `Isp g0` (m/s).
    pub exhaust_speed_mps: f64,
}

impl<S: Scalar> Propulsion<S> {
    fn none() -> Self {
        let zero = S::cst(0.0);
        Propulsion {
            max_thrust_n: zero,
            propellant_mass_kg: zero,
            engine_mass_kg: zero,
            tank_mass_kg: zero,
            touchdown_mass_kg: zero,
            exhaust_speed_mps: 1.0,
        }
    }
}

impl<S: Scalar> Vehicle<S> {
    /// The coupled vehicle of Chapter 6: m_v = m_l + m_o + m_a. The
    /// parachute phase flies m_p = m_l + m_o, or all of m_v when the
    /// aeroshell is jettisoned after the landing state (docs/model.md §11).
    pub fn glide_parachute(
        spec: &VehicleSpec,
        cone_half_angle_rad: S,
        parachute_diameter_m: S,
    ) -> Self {
        let mut v = Self::geometry(spec, cone_half_angle_rad, parachute_diameter_m);
        v.lander_or_payload_kg = spec.lander_mass_kg;
        let lander_and_parachute = v.parachute_mass_kg + spec.lander_mass_kg;
        v.entry_mass_kg = lander_and_parachute + v.aeroshell_mass_kg;
        v.aeroshell_in_parachute_phase =
            spec.aeroshell_jettison == AeroshellJettison::AtLandingState;
        v.descent_mass_kg = if v.aeroshell_in_parachute_phase {
            v.entry_mass_kg
        } else {
            lander_and_parachute
        };
        v
    }

    /// The coupled vehicle with a powered terminal phase (docs/model.md §12):
    /// the lander carries engines of full thrust `max_thrust_n` and tanks
    /// loaded with `propellant_mass_kg`, m_p = m_l + m_e + m_t + P + m_o and
    /// m_v = m_p + m_a (the aeroshell, unless carried through the parachute
    /// phase, is dropped at deployment; the parachute is cut at ignition).
    pub fn glide_parachute_powered(
        spec: &VehicleSpec,
        cone_half_angle_rad: S,
        parachute_diameter_m: S,
        max_thrust_n: S,
        propellant_mass_kg: S,
    ) -> Self {
        let mut v = Self::glide_parachute(spec, cone_half_angle_rad, parachute_diameter_m);
        let engine = engine_mass_kg(max_thrust_n, spec.engine_thrust_to_weight);
        let tank = tank_mass_kg(propellant_mass_kg, spec.tank_mass_fraction);
        let carried = engine + tank + propellant_mass_kg;
        v.entry_mass_kg = v.entry_mass_kg + carried;
        v.descent_mass_kg = v.descent_mass_kg + carried;
        v.powered = Propulsion {
            max_thrust_n,
            propellant_mass_kg,
            engine_mass_kg: engine,
            tank_mass_kg: tank,
            touchdown_mass_kg: engine + tank + spec.lander_mass_kg,
            exhaust_speed_mps: exhaust_speed_mps(spec.engine_isp_s),
        };
        v
    }

    /// The glide-only vehicle of Chapter 5: m_v = m_a + fixed payload.
    /// The parachute quantities are those of a nominal 17 m canopy, unused.
    pub fn glide(spec: &VehicleSpec, cone_half_angle_rad: S) -> Self {
        let mut v = Self::geometry(spec, cone_half_angle_rad, S::cst(17.0));
        v.lander_or_payload_kg = spec.payload_mass_kg;
        v.entry_mass_kg = v.aeroshell_mass_kg + spec.payload_mass_kg;
        v.descent_mass_kg = v.entry_mass_kg;
        v
    }

    fn geometry(spec: &VehicleSpec, delta_c: S, d0: S) -> Self {
        let pi = std::f64::consts::PI;
        let d_a = (delta_c.tan() * (24.0 * spec.volume_m3 / pi)).cbrt();
        let a_po = d_a * d_a * (pi / 4.0);
        let m_a = a_po * (S::cst(1.0) / delta_c.sin() + 1.0) * spec.aeroshell_areal_mass_kg_m2;
        let d_l = d_a * LANDER_DIAMETER_RATIO;
        let a_l = d_l * d_l * (pi / 4.0);
        let l_t = d_l * TRAILING_DISTANCE_RATIO;
        let half_inflated = d0 * (INFLATED_DIAMETER_RATIO / 2.0);
        let l_e = (half_inflated * half_inflated + l_t * l_t).sqrt();
        let a_p = d0 * d0 * (pi / 4.0);
        let m_c = a_p * (CANOPY_CLOTH_FRACTION * CANOPY_AREAL_MASS_KG_M2);
        let m_le = l_e * (GORES * LINE_MASS_KG_M);
        let m_o = (m_c + m_le) * PARACHUTE_SYSTEM_FACTOR;
        Vehicle {
            base_diameter_m: d_a,
            aeroshell_area_m2: a_po,
            aeroshell_mass_kg: m_a,
            lander_diameter_m: d_l,
            lander_area_m2: a_l,
            line_length_m: l_e,
            parachute_diameter_m: d0,
            parachute_area_m2: a_p,
            parachute_mass_kg: m_o,
            lander_or_payload_kg: 0.0,
            nose_radius_m: spec.nose_radius_m,
            aeroshell_in_parachute_phase: false,
            entry_mass_kg: S::cst(0.0),
            descent_mass_kg: S::cst(0.0),
            powered: Propulsion::none(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    #[test]
    fn aeroshell_mass_minimum() {
        let spec = VehicleSpec::default();
        let (mut best_d, mut best_m) = (0.0, f64::MAX);
        for i in 0..=20_000 {
            let d = 10.0 + 20.0 * i as f64 / 20_000.0;
            let m = Vehicle::glide(&spec, deg(d)).aeroshell_mass_kg;
            if m < best_m {
                (best_d, best_m) = (d, m);
            }
        }
        assert!((best_m - 2083.76).abs() < 0.01, "{best_m}");
        assert!((best_d - 19.47).abs() < 0.01, "{best_d}");
        let v = Vehicle::glide(&spec, deg(best_d));
        assert!(
            (v.base_diameter_m - 8.15).abs() < 0.01,
            "{}",
            v.base_diameter_m
        );
        // Cone length from base radius and half angle.
        let length = v.base_diameter_m / 2.0 / deg(best_d).tan();
        assert!((length - 11.5).abs() < 0.05, "{length}");
        // The cone holds the fixed volume.
        let vol = std::f64::consts::PI / 3.0 * (v.base_diameter_m / 2.0).powi(2) * length;
        assert!((vol - 200.0).abs() < 1e-9);
    }

    #[test]
    fn coupled_masses_match_thesis_tables() {
        let spec = VehicleSpec::default();
        for (d, d0, expect) in [
            (19.4, 13.7, 3087.8),
            (19.4, 2.5, 3064.5),
            (19.4, 16.5, 3098.7),
            (19.5, 14.8, 3091.9),
            (19.4, 8.8, 3073.7),
        ] {
            let m = Vehicle::glide_parachute(&spec, deg(d), d0).entry_mass_kg;
            assert!((m - expect).abs() < 0.05, "{d} deg {d0} m: {m} vs {expect}");
        }
    }

    /// docs/model.md §11: carried to the landing state, the aeroshell's mass
    /// is in the parachute phase; the entry mass does not change.
    #[test]
    fn a_late_jettison_flies_the_parachute_phase_at_the_entry_mass() {
        let early = VehicleSpec::default();
        let late = VehicleSpec {
            aeroshell_jettison: AeroshellJettison::AtLandingState,
            ..early
        };
        let (a, b) = (
            Vehicle::glide_parachute(&early, deg(19.4), 13.7),
            Vehicle::glide_parachute(&late, deg(19.4), 13.7),
        );
        assert_eq!(a.entry_mass_kg, b.entry_mass_kg);
        assert!(!a.aeroshell_in_parachute_phase && b.aeroshell_in_parachute_phase);
        assert!((b.descent_mass_kg - a.descent_mass_kg - a.aeroshell_mass_kg).abs() < 1e-9);
        assert_eq!(b.descent_mass_kg, b.entry_mass_kg);
    }

    /// docs/model.md §12: engines, tanks and propellant ride in both the
    /// parachute and the glide phase; touchdown weighs lander + engines + tanks.
    #[test]
    fn a_powered_lander_carries_engines_tanks_and_propellant() {
        let spec = VehicleSpec::default();
        let coupled = Vehicle::glide_parachute(&spec, deg(19.4), 13.7);
        let powered = Vehicle::glide_parachute_powered(&spec, deg(19.4), 13.7, 15_000.0, 300.0);
        let p = powered.powered;
        assert!((p.engine_mass_kg - 38.2394).abs() < 1e-4);
        assert!((p.tank_mass_kg - 30.0).abs() < 1e-12);
        assert!((p.touchdown_mass_kg - (950.0 + 38.2394 + 30.0)).abs() < 1e-4);
        let carried = p.engine_mass_kg + p.tank_mass_kg + 300.0;
        assert!((powered.entry_mass_kg - coupled.entry_mass_kg - carried).abs() < 1e-9);
        assert!((powered.descent_mass_kg - coupled.descent_mass_kg - carried).abs() < 1e-9);
        assert!((p.exhaust_speed_mps - 225.0 * 9.80665).abs() < 1e-9);
        assert_eq!(coupled.powered.max_thrust_n, 0.0);
    }

    #[test]
    fn line_lengths_match_table_7_3() {
        let spec = VehicleSpec::default();
        // delta_c giving d_a = 8.15 m: tan(delta) = pi d^3 / (24 Vol).
        let delta = (std::f64::consts::PI * 8.15f64.powi(3) / (24.0 * 200.0)).atan();
        for (d0, expect) in [(2.0, 55.4), (10.0, 55.5), (18.0, 55.8)] {
            let v = Vehicle::glide_parachute(&spec, delta, d0);
            assert!((v.base_diameter_m - 8.15).abs() < 1e-9);
            assert!(
                (v.line_length_m - expect).abs() < 0.05,
                "{d0}: {}",
                v.line_length_m
            );
        }
    }

    #[test]
    fn phase_masses() {
        let spec = VehicleSpec::default();
        let v = Vehicle::glide_parachute(&spec, deg(20.0), 14.0);
        assert!((v.descent_mass_kg - (950.0 + v.parachute_mass_kg)).abs() < 1e-9);
        assert!((v.entry_mass_kg - v.descent_mass_kg - v.aeroshell_mass_kg).abs() < 1e-9);
        let g = Vehicle::glide(&spec, deg(20.0));
        assert!((g.entry_mass_kg - g.aeroshell_mass_kg - 1000.0).abs() < 1e-9);
    }
}
