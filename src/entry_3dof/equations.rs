//! Vinh's planet-relative equations of motion over a round planet turning
//! at `Omega` (docs/entry_3dof.md §1), and the singular states they exclude.

use thiserror::Error;

use super::state::EntryState;
use crate::dual::Scalar;
use crate::model::planet::Planet;

/// Drag and lift per unit mass (m/s^2), from the aerodynamic model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accelerations<S> {
    pub drag_mps2: S,
    pub lift_mps2: S,
}

/// The time derivative of the state, flown at bank angle `bank_rad`
/// (positive turns the velocity toward increasing heading).
#[inline]
pub fn vinh_rates<S: Scalar>(
    x: &EntryState<S>,
    a: Accelerations<S>,
    bank_rad: S,
    planet: &Planet,
) -> EntryState<S> {
    let r = x.radius_m;
    let v = x.speed_mps;
    let (sg, cg) = x.flight_path_rad.sin_cos();
    let (sp, cp) = x.latitude_rad.sin_cos();
    let (sh, ch) = x.heading_rad.sin_cos();
    let (sb, cb) = bank_rad.sin_cos();
    let g = planet.gravity_mps2(r);
    let w = planet.rotation_rad_s;
    let v_over_r = v / r;
    // Centripetal acceleration of the turning frame, Omega^2 r cos(phi).
    let centripetal = r * cp * (w * w);
    EntryState {
        radius_m: v * sg,
        longitude_rad: v_over_r * cg * sh / cp,
        latitude_rad: v_over_r * cg * ch,
        speed_mps: -a.drag_mps2 - g * sg + centripetal * (sg * cp - cg * sp * ch),
        flight_path_rad: (a.lift_mps2 * cb
            + (v * v_over_r - g) * cg
            + v * cp * sh * (2.0 * w)
            + centripetal * (cg * cp + sg * ch * sp))
            / v,
        heading_rad: (a.lift_mps2 * sb / cg + v * v_over_r * cg * sh * (sp / cp)
            - v * (sg / cg * ch * cp - sp) * (2.0 * w)
            + centripetal * sh * sp / cg)
            / v,
    }
}

/// How close (in `cos`, or m/s) a state may come to a singularity of the
/// equations before it is refused.
pub const SINGULARITY_MARGIN: f64 = 1e-6;

/// A state the equations cannot fly: an `out_of_model` end, never a NaN.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum Singularity {
    #[error("the flight path is vertical (flight-path angle {flight_path_deg:.6} deg)")]
    VerticalFlightPath { flight_path_deg: f64 },
    #[error("the trajectory reaches a pole (latitude {latitude_deg:.6} deg)")]
    Pole { latitude_deg: f64 },
    #[error("the planet-relative speed vanishes ({speed_mps:.3e} m/s)")]
    ZeroSpeed { speed_mps: f64 },
    #[error("the state is not finite")]
    NotFinite,
}

/// Is `x` far enough from every singularity of [`vinh_rates`]?
pub fn check_state(x: &EntryState<f64>) -> Result<(), Singularity> {
    if !x.to_array().iter().all(|v| v.is_finite()) {
        return Err(Singularity::NotFinite);
    }
    if x.flight_path_rad.cos().abs() < SINGULARITY_MARGIN {
        return Err(Singularity::VerticalFlightPath {
            flight_path_deg: x.flight_path_rad.to_degrees(),
        });
    }
    if x.latitude_rad.cos().abs() < SINGULARITY_MARGIN {
        return Err(Singularity::Pole {
            latitude_deg: x.latitude_rad.to_degrees(),
        });
    }
    if x.speed_mps.abs() < SINGULARITY_MARGIN {
        return Err(Singularity::ZeroSpeed {
            speed_mps: x.speed_mps,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dual::Dual;
    use nalgebra::{Matrix6, Vector3, Vector6};

    fn state() -> EntryState<f64> {
        EntryState {
            radius_m: Planet::MARS.radius_m + 61_000.0,
            longitude_rad: 0.3,
            latitude_rad: -0.4,
            speed_mps: 5_400.0,
            flight_path_rad: -0.21,
            heading_rad: 1.1,
        }
    }

    fn aero() -> Accelerations<f64> {
        Accelerations {
            drag_mps2: 21.0,
            lift_mps2: 5.2,
        }
    }

    /// Betts' Shuttle equations (Practical Methods for Optimal Control, the
    /// maximum-crossrange problem) in his own variables: latitude theta,
    /// longitude phi, bank beta; no rotation.
    fn betts(x: &EntryState<f64>, a: Accelerations<f64>, beta: f64, mu: f64) -> [f64; 6] {
        // His longitude phi does not enter the rates.
        let (r, theta, v, gamma, psi) = (
            x.radius_m,
            x.latitude_rad,
            x.speed_mps,
            x.flight_path_rad,
            x.heading_rad,
        );
        let g = mu / (r * r);
        [
            v * gamma.sin(),
            v * gamma.cos() * psi.sin() / (r * theta.cos()),
            v * gamma.cos() * psi.cos() / r,
            -a.drag_mps2 - g * gamma.sin(),
            a.lift_mps2 * beta.cos() / v + gamma.cos() * (v / r - g / v),
            a.lift_mps2 * beta.sin() / (v * gamma.cos())
                + v * gamma.cos() * psi.sin() * theta.sin() / (r * theta.cos()),
        ]
    }

    #[test]
    fn without_rotation_they_are_betts_shuttle_equations() {
        let planet = Planet::EARTH.without_rotation();
        for bank in [-1.2, -0.3, 0.0, 0.02] {
            let ours = vinh_rates(&state(), aero(), bank, &planet).to_array();
            let his = betts(&state(), aero(), bank, planet.mu_m3_s2);
            for (i, (a, b)) in ours.iter().zip(his).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-13 * b.abs().max(1e-9),
                    "{i}: {a} vs {b}"
                );
            }
        }
    }

    /// Position and planet-relative velocity in planet-fixed Cartesian axes.
    fn cartesian<S: Scalar>(x: &EntryState<S>) -> ([S; 3], [S; 3]) {
        let (st, ct) = x.longitude_rad.sin_cos();
        let (sp, cp) = x.latitude_rad.sin_cos();
        let (sg, cg) = x.flight_path_rad.sin_cos();
        let (sh, ch) = x.heading_rad.sin_cos();
        let up = [cp * ct, cp * st, sp];
        let east = [-st, ct, S::cst(0.0)];
        let north = [-(sp * ct), -(sp * st), cp];
        let pos = up.map(|u| u * x.radius_m);
        let mut vel = [S::cst(0.0); 3];
        for (k, v) in vel.iter_mut().enumerate() {
            *v = (east[k] * (cg * sh) + north[k] * (cg * ch) + up[k] * sg) * x.speed_mps;
        }
        (pos, vel)
    }

    /// The state rates from Newton's law written in the planet-fixed frame
    /// (gravity, drag against the relative velocity, lift normal to it and
    /// banked about it, Coriolis and centripetal terms), mapped back through
    /// the inverse Jacobian of the state-to-Cartesian map: an independent
    /// derivation of every rotation term.
    fn cartesian_rates(
        x: &EntryState<f64>,
        a: Accelerations<f64>,
        bank: f64,
        planet: &Planet,
    ) -> [f64; 6] {
        let (pos, vel) = cartesian(x);
        let (r, v) = (Vector3::from(pos), Vector3::from(vel));
        let omega = Vector3::new(0.0, 0.0, planet.rotation_rad_s);
        let up = r / r.norm();
        let along = v / v.norm();
        let lift_plane = (up - along * up.dot(&along)).normalize();
        let right = along.cross(&up).normalize();
        let lift_dir = lift_plane * bank.cos() + right * bank.sin();
        let accel = -up * planet.gravity_mps2(r.norm()) - along * a.drag_mps2
            + lift_dir * a.lift_mps2
            - omega.cross(&v) * 2.0
            - omega.cross(&omega.cross(&r));
        let rates = Vector6::new(v[0], v[1], v[2], accel[0], accel[1], accel[2]);
        let xd = x.to_array();
        let mut j = Matrix6::zeros();
        let dual =
            EntryState::from_array(std::array::from_fn::<_, 6, _>(|i| Dual::<6>::var(xd[i], i)));
        let (dp, dv) = cartesian(&dual);
        for (row, d) in dp.iter().chain(dv.iter()).enumerate() {
            for col in 0..6 {
                j[(row, col)] = d.eps[col];
            }
        }
        let solved = j
            .lu()
            .solve(&rates)
            .expect("regular away from the singularities");
        std::array::from_fn(|i| solved[i])
    }

    #[test]
    fn the_rotation_terms_match_a_cartesian_derivation() {
        for planet in [Planet::MARS, Planet::EARTH] {
            // Exaggerate the rotation so its terms are far above round-off.
            let fast = Planet {
                rotation_rad_s: 3e-3,
                ..planet
            };
            for bank in [-0.9, 0.0, 0.6] {
                for heading in [0.2, 1.1, 2.9, -1.9] {
                    let x = EntryState {
                        heading_rad: heading,
                        ..state()
                    };
                    let ours = vinh_rates(&x, aero(), bank, &fast).to_array();
                    let theirs = cartesian_rates(&x, aero(), bank, &fast);
                    for (i, (a, b)) in ours.iter().zip(theirs).enumerate() {
                        assert!(
                            (a - b).abs() <= 1e-9 * b.abs().max(1e-6),
                            "component {i}, bank {bank}, heading {heading}: {a} vs {b}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn partial_derivatives_match_central_differences() {
        // Duals over the six states, the bank angle and the lift.
        let x0 = state().to_array();
        let (bank0, lift0) = (0.4, aero().lift_mps2);
        let rates = |x: [f64; 6], bank: f64, lift: f64| {
            let a = Accelerations {
                lift_mps2: lift,
                ..aero()
            };
            vinh_rates(&EntryState::from_array(x), a, bank, &Planet::MARS).to_array()
        };
        let xd = EntryState::from_array(std::array::from_fn(|i| Dual::<8>::var(x0[i], i)));
        let a = Accelerations {
            drag_mps2: Dual::cst(aero().drag_mps2),
            lift_mps2: Dual::var(lift0, 7),
        };
        let exact = vinh_rates(&xd, a, Dual::var(bank0, 6), &Planet::MARS).to_array();
        for slot in 0..8 {
            let mut up = (x0, bank0, lift0);
            let mut down = (x0, bank0, lift0);
            let value = match slot {
                0..6 => x0[slot],
                6 => bank0,
                _ => lift0,
            };
            let h = 1e-6 * value.abs().max(1e-2);
            match slot {
                0..6 => {
                    up.0[slot] += h;
                    down.0[slot] -= h;
                }
                6 => {
                    up.1 += h;
                    down.1 -= h;
                }
                _ => {
                    up.2 += h;
                    down.2 -= h;
                }
            }
            let (fu, fd) = (rates(up.0, up.1, up.2), rates(down.0, down.1, down.2));
            for (k, d) in exact.iter().enumerate() {
                let diff = (fu[k] - fd[k]) / (2.0 * h);
                // Truncation, plus the round-off of a difference of rates of size |f|.
                let roundoff = 1e-15 * fu[k].abs().max(fd[k].abs()) / h;
                let tol = 1e-6 * diff.abs().max(d.eps[slot].abs()) + 10.0 * roundoff;
                assert!(
                    (d.eps[slot] - diff).abs() <= tol,
                    "d rate {k} / d slot {slot}: {} vs {diff}",
                    d.eps[slot]
                );
            }
        }
    }

    #[test]
    fn singular_states_are_refused_by_name() {
        let vertical = EntryState {
            flight_path_rad: -std::f64::consts::FRAC_PI_2,
            ..state()
        };
        assert!(matches!(
            check_state(&vertical),
            Err(Singularity::VerticalFlightPath { .. })
        ));
        let pole = EntryState {
            latitude_rad: std::f64::consts::FRAC_PI_2 - 1e-7,
            ..state()
        };
        assert!(matches!(check_state(&pole), Err(Singularity::Pole { .. })));
        let stopped = EntryState {
            speed_mps: 0.0,
            ..state()
        };
        assert!(matches!(
            check_state(&stopped),
            Err(Singularity::ZeroSpeed { .. })
        ));
        let nan = EntryState {
            radius_m: f64::NAN,
            ..state()
        };
        assert_eq!(check_state(&nan), Err(Singularity::NotFinite));
        assert_eq!(check_state(&state()), Ok(()));
        // Just outside the margin is still flown.
        let near_pole = EntryState {
            latitude_rad: std::f64::consts::FRAC_PI_2 - 1e-5,
            ..state()
        };
        assert_eq!(check_state(&near_pole), Ok(()));
        assert!(
            Singularity::Pole { latitude_deg: 90.0 }
                .to_string()
                .contains("pole")
        );
    }
}
