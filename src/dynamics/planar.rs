//! The thesis' planar problems as models of the entry engine (docs/model.md
//! §1–12): what each flies (its phases, backward from the landing state),
//! the vehicle its design builds, and the slots of its step Jacobians. The
//! simulator, the backward sweep and the optimiser take these from here;
//! adding a planar model is one more implementation, with the compiler
//! checking its layout against its dual widths.

use super::layout::{DesignParam, End, Layout, Var};
use super::{Phase, Switch};
use crate::dual::Scalar;
use crate::model::vehicle::{Vehicle, VehicleSpec};

/// Control 0 of a planar model: the phase's steering angle (the glide's
/// attitude, the powered phase's thrust direction; they fly in different
/// phases and share the slots).
pub const STEERING: usize = 0;
/// Control 1: the powered phase's throttle.
pub const THROTTLE: usize = 1;
/// State 4: the powered phase's mass (the other phases fly their design mass).
pub const MASS: usize = 4;

/// The design parameters a vehicle depends on (not the switch times), in
/// any scalar: a dual carries their derivatives.
#[derive(Debug, Clone, Copy)]
pub struct VehicleDesign<S> {
    pub cone_half_angle_rad: S,
    pub parachute_diameter_m: S,
    pub max_thrust_n: S,
    pub propellant_mass_kg: S,
}

/// A planar problem: what it flies and the vehicle it builds.
pub trait Model: Copy + Send + Sync + 'static {
    /// The phases, in backward order from the landing state, each with the
    /// switch that ends it (the last ends at the energy cutoff).
    const PHASES: &'static [(Phase, Option<Switch>)];

    /// The vehicle a design implies.
    fn vehicle<S: Scalar>(spec: &VehicleSpec, p: VehicleDesign<S>) -> Vehicle<S>;
}

/// A model's step Jacobians: `N` slots on ordinary steps, `W` on moving ones.
pub trait Duals<const N: usize, const W: usize>: Model {
    const LAYOUT: Layout<W>;
    /// The slots the sweep reads, resolved once; a layout whose fixed
    /// variables are not `N` fails to compile where this is used.
    const SLOTS: PlanarSlots = PlanarSlots::of(&Self::LAYOUT, N);
}

/// The powered phase's slots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PoweredSlots {
    pub mass: usize,
    pub throttle: [usize; 2],
}

/// A planar layout's slots by role, resolved from its [`Layout`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarSlots {
    pub states: [usize; 4],
    /// The steering control at the interval's ends.
    pub steering: [usize; 2],
    pub powered: Option<PoweredSlots>,
    /// Each design parameter's slot and the sign that turns its slot's
    /// derivative into the design gradient's (a switch time `t_s = -s`: -1).
    pub design: [Option<(usize, f64)>; DesignParam::COUNT],
    /// Each switch's slot (`Switch as usize`).
    pub switch: [Option<usize>; 2],
    pub step: usize,
}

impl PlanarSlots {
    pub const fn of<const W: usize>(layout: &Layout<W>, narrow: usize) -> PlanarSlots {
        assert!(layout.narrow() == narrow, "the fixed variables are not N");
        let powered = match layout.slot(Var::State(MASS)) {
            Some(mass) => Some(PoweredSlots {
                mass,
                throttle: [
                    layout.required(Var::Control(THROTTLE, End::Lo)),
                    layout.required(Var::Control(THROTTLE, End::Hi)),
                ],
            }),
            None => None,
        };
        let mut design = [None; DesignParam::COUNT];
        let mut i = 0;
        while i < DesignParam::COUNT {
            let p = DesignParam::ALL[i];
            design[i] = match p {
                DesignParam::SwitchTime | DesignParam::IgnitionTime => {
                    let switch = match p {
                        DesignParam::SwitchTime => Switch::Deployment,
                        _ => Switch::Ignition,
                    };
                    match layout.slot(Var::Switch(switch)) {
                        Some(s) => Some((s, -1.0)),
                        None => None,
                    }
                }
                _ => match layout.slot(Var::Design(p)) {
                    Some(s) => Some((s, 1.0)),
                    None => None,
                },
            };
            i += 1;
        }
        PlanarSlots {
            states: layout.states::<4>(),
            steering: [
                layout.required(Var::Control(STEERING, End::Lo)),
                layout.required(Var::Control(STEERING, End::Hi)),
            ],
            powered,
            design,
            switch: [
                layout.slot(Var::Switch(Switch::Deployment)),
                layout.slot(Var::Switch(Switch::Ignition)),
            ],
            step: layout.required(Var::StepLength),
        }
    }

    /// The slot of a switch time, if the model has it.
    pub fn of_switch(&self, switch: Switch) -> Option<usize> {
        self.switch[switch as usize]
    }

    /// The slot of a design parameter, if the model has it.
    pub fn of_design(&self, p: DesignParam) -> Option<usize> {
        self.design[p.index()].map(|(slot, _)| slot)
    }
}

/// The state, steering control and cone: the start of every planar layout.
const BASE: [Var; 7] = [
    Var::State(0),
    Var::State(1),
    Var::State(2),
    Var::State(3),
    Var::Control(STEERING, End::Lo),
    Var::Control(STEERING, End::Hi),
    Var::Design(DesignParam::ConeHalfAngle),
];

/// A planar layout: [`BASE`], then `tail` (a length that is not `W` fails
/// to compile where the layout is a `const`).
const fn base_then<const W: usize>(tail: &[Var]) -> Layout<W> {
    assert!(BASE.len() + tail.len() == W, "the layout is not W long");
    let mut vars = [Var::StepLength; W];
    let mut i = 0;
    while i < W {
        vars[i] = if i < BASE.len() {
            BASE[i]
        } else {
            tail[i - BASE.len()]
        };
        i += 1;
    }
    Layout::new(vars)
}

/// `glide`: the hypersonic glide alone (docs/model.md §2–6).
#[derive(Debug, Clone, Copy)]
pub struct Glide;

impl Model for Glide {
    const PHASES: &'static [(Phase, Option<Switch>)] = &[(Phase::Glide, None)];

    fn vehicle<S: Scalar>(spec: &VehicleSpec, p: VehicleDesign<S>) -> Vehicle<S> {
        Vehicle::glide(spec, p.cone_half_angle_rad)
    }
}

impl Duals<7, 8> for Glide {
    const LAYOUT: Layout<8> = base_then(&[Var::StepLength]);
}

/// `glide_parachute`: glide, then parachute descent from the deployment
/// time (docs/model.md §7).
#[derive(Debug, Clone, Copy)]
pub struct GlideParachute;

impl Model for GlideParachute {
    const PHASES: &'static [(Phase, Option<Switch>)] = &[
        (Phase::Parachute, Some(Switch::Deployment)),
        (Phase::Glide, None),
    ];

    fn vehicle<S: Scalar>(spec: &VehicleSpec, p: VehicleDesign<S>) -> Vehicle<S> {
        Vehicle::glide_parachute(spec, p.cone_half_angle_rad, p.parachute_diameter_m)
    }
}

impl Duals<8, 10> for GlideParachute {
    const LAYOUT: Layout<10> = base_then(&[
        Var::Design(DesignParam::ParachuteDiameter),
        Var::Switch(Switch::Deployment),
        Var::StepLength,
    ]);
}

/// `glide_parachute_powered`: glide, parachute, then a powered descent to
/// touchdown from the ignition time (docs/model.md §12).
#[derive(Debug, Clone, Copy)]
pub struct GlideParachutePowered;

impl Model for GlideParachutePowered {
    const PHASES: &'static [(Phase, Option<Switch>)] = &[
        (Phase::Powered, Some(Switch::Ignition)),
        (Phase::Parachute, Some(Switch::Deployment)),
        (Phase::Glide, None),
    ];

    fn vehicle<S: Scalar>(spec: &VehicleSpec, p: VehicleDesign<S>) -> Vehicle<S> {
        Vehicle::glide_parachute_powered(
            spec,
            p.cone_half_angle_rad,
            p.parachute_diameter_m,
            p.max_thrust_n,
            p.propellant_mass_kg,
        )
    }
}

impl Duals<13, 16> for GlideParachutePowered {
    const LAYOUT: Layout<16> = base_then(&[
        Var::Design(DesignParam::ParachuteDiameter),
        Var::State(MASS),
        Var::Control(THROTTLE, End::Lo),
        Var::Control(THROTTLE, End::Hi),
        Var::Design(DesignParam::MaxThrust),
        Var::Design(DesignParam::PropellantMass),
        Var::Switch(Switch::Deployment),
        Var::Switch(Switch::Ignition),
        Var::StepLength,
    ]);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The slots the layouts resolve to are the ones the sweep was written
    /// for by hand before the layouts existed (and the widths it carried).
    #[test]
    fn the_planar_layouts_resolve_to_their_slots() {
        let g = <Glide as Duals<7, 8>>::SLOTS;
        assert_eq!((g.steering, g.step, g.powered), ([4, 5], 7, None));
        assert_eq!(g.of_design(DesignParam::ConeHalfAngle), Some(6));
        assert_eq!(g.of_design(DesignParam::ParachuteDiameter), None);
        let c = <GlideParachute as Duals<8, 10>>::SLOTS;
        assert_eq!(c.of_design(DesignParam::ParachuteDiameter), Some(7));
        assert_eq!(c.design[DesignParam::SwitchTime.index()], Some((8, -1.0)));
        assert_eq!(c.step, 9);
        let p = <GlideParachutePowered as Duals<13, 16>>::SLOTS;
        assert_eq!(
            p.powered,
            Some(PoweredSlots {
                mass: 8,
                throttle: [9, 10]
            })
        );
        assert_eq!(p.of_design(DesignParam::MaxThrust), Some(11));
        assert_eq!(p.of_design(DesignParam::PropellantMass), Some(12));
        assert_eq!(p.of_switch(Switch::Deployment), Some(13));
        assert_eq!(p.of_switch(Switch::Ignition), Some(14));
        assert_eq!(p.step, 15);
    }
}
