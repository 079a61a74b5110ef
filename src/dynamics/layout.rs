//! Typed layouts of the dual-number slots a step's Jacobian is taken in
//! (docs/algorithm.md §2): each model lists the independent variables it
//! differentiates by, and every slot index is looked up from that list.
//! Nothing is numbered by hand, and the compiler checks that a layout's
//! length is the width its model's duals carry (`Layout<W>`).
//!
//! A step carries two widths: ordinary steps the `narrow` first slots;
//! steps whose start or length moves (a switch, the cutoff, a split at an
//! event) all `W`, so the moving variables come last.

use super::Switch;

/// An end of a grid interval: a control is linear between its two nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    Lo,
    Hi,
}

/// The design parameters, in the optimiser's design-vector order
/// (`optimizer::space::design_array`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DesignParam {
    /// delta_c (rad).
    ConeHalfAngle,
    /// D0 (m).
    ParachuteDiameter,
    /// t_s1 (s, negative: before landing).
    SwitchTime,
    /// t_s2 (s).
    IgnitionTime,
    /// T_max (N).
    MaxThrust,
    /// P (kg).
    PropellantMass,
}

impl DesignParam {
    pub const COUNT: usize = 6;
    pub const ALL: [DesignParam; DesignParam::COUNT] = [
        DesignParam::ConeHalfAngle,
        DesignParam::ParachuteDiameter,
        DesignParam::SwitchTime,
        DesignParam::IgnitionTime,
        DesignParam::MaxThrust,
        DesignParam::PropellantMass,
    ];

    /// Its place in the design vector.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The switch time a parameter is, if it is one.
    pub const fn of_switch(switch: Switch) -> DesignParam {
        match switch {
            Switch::Deployment => DesignParam::SwitchTime,
            Switch::Ignition => DesignParam::IgnitionTime,
        }
    }
}

/// One independent variable of a step's dual numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Var {
    /// Component `i` of the integrated state (the model's own order).
    State(usize),
    /// Control `k` of the model at one end of the grid interval.
    Control(usize, End),
    /// A design parameter the vehicle is built from.
    Design(DesignParam),
    /// A switch time, through the start and length of the steps at it
    /// (moving).
    Switch(Switch),
    /// The length of a step an event ends (the cutoff, a split at a
    /// table join); eliminated through the event (moving).
    StepLength,
}

impl Var {
    /// Does the variable only move the steps at a switch or an event?
    pub const fn is_moving(self) -> bool {
        matches!(self, Var::Switch(_) | Var::StepLength)
    }

    const fn same(self, other: Var) -> bool {
        match (self, other) {
            (Var::State(a), Var::State(b)) => a == b,
            (Var::Control(a, ea), Var::Control(b, eb)) => {
                a == b && matches!((ea, eb), (End::Lo, End::Lo) | (End::Hi, End::Hi))
            }
            (Var::Design(a), Var::Design(b)) => a as usize == b as usize,
            (Var::Switch(a), Var::Switch(b)) => a as usize == b as usize,
            (Var::StepLength, Var::StepLength) => true,
            _ => false,
        }
    }
}

/// The `W` slots of a model's duals, by variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout<const W: usize> {
    pub vars: [Var; W],
}

impl<const W: usize> Layout<W> {
    /// A layout; refuses (at compile time, in a `const`) a variable listed
    /// twice or a moving one before a fixed one.
    pub const fn new(vars: [Var; W]) -> Self {
        let mut i = 0;
        while i < W {
            let mut j = i + 1;
            while j < W {
                assert!(!vars[i].same(vars[j]), "a variable is listed twice");
                assert!(
                    !vars[i].is_moving() || vars[j].is_moving(),
                    "the moving variables come last"
                );
                j += 1;
            }
            i += 1;
        }
        Layout { vars }
    }

    /// The slot of `var`, if the model has it.
    pub const fn slot(&self, var: Var) -> Option<usize> {
        let mut i = 0;
        while i < W {
            if self.vars[i].same(var) {
                return Some(i);
            }
            i += 1;
        }
        None
    }

    /// The slot of a variable every model of this kind has (a compile-time
    /// error in a `const` if it is missing).
    pub const fn required(&self, var: Var) -> usize {
        match self.slot(var) {
            Some(i) => i,
            None => panic!("the layout lacks a required variable"),
        }
    }

    /// How many slots the ordinary (fixed) steps carry.
    pub const fn narrow(&self) -> usize {
        let mut i = 0;
        while i < W && !self.vars[i].is_moving() {
            i += 1;
        }
        i
    }

    /// The slots of the first `count` state components, in order.
    pub const fn states<const COUNT: usize>(&self) -> [usize; COUNT] {
        let mut out = [0; COUNT];
        let mut i = 0;
        while i < COUNT {
            out[i] = self.required(Var::State(i));
            i += 1;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: Layout<5> = Layout::new([
        Var::State(0),
        Var::Control(0, End::Lo),
        Var::Design(DesignParam::ConeHalfAngle),
        Var::Switch(Switch::Deployment),
        Var::StepLength,
    ]);

    #[test]
    fn slots_are_found_by_variable() {
        assert_eq!(L.slot(Var::Control(0, End::Lo)), Some(1));
        assert_eq!(L.slot(Var::Control(0, End::Hi)), None);
        assert_eq!(L.slot(Var::Design(DesignParam::ConeHalfAngle)), Some(2));
        assert_eq!(L.slot(Var::Switch(Switch::Ignition)), None);
        assert_eq!(L.required(Var::StepLength), 4);
        assert_eq!(L.narrow(), 3);
        assert_eq!(L.states::<1>(), [0]);
    }

    #[test]
    #[should_panic(expected = "moving variables come last")]
    fn a_moving_variable_before_a_fixed_one_is_refused() {
        let _ = Layout::new([Var::StepLength, Var::State(0)]);
    }

    #[test]
    #[should_panic(expected = "listed twice")]
    fn a_variable_listed_twice_is_refused() {
        let _ = Layout::new([Var::State(0), Var::State(0)]);
    }

    #[test]
    fn design_params_index_the_design_vector() {
        for (i, p) in DesignParam::ALL.iter().enumerate() {
            assert_eq!(p.index(), i);
        }
        assert_eq!(
            DesignParam::of_switch(Switch::Ignition),
            DesignParam::IgnitionTime
        );
    }
}
