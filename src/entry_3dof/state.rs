//! The 3-DOF state, named field by field (docs/entry_3dof.md §1), with the
//! array form the integrator and the dual-number Jacobians use.

/// Radius, longitude, latitude, planet-relative speed, flight-path angle
/// (positive up) and heading (clockwise from north; 90 deg is east). The
/// time derivatives of a state have the same layout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EntryState<S> {
    pub radius_m: S,
    pub longitude_rad: S,
    pub latitude_rad: S,
    pub speed_mps: S,
    pub flight_path_rad: S,
    pub heading_rad: S,
}

impl<S: Copy> EntryState<S> {
    /// How many components a state has.
    pub const LEN: usize = 6;

    /// The components in the order of the fields.
    pub fn to_array(self) -> [S; 6] {
        [
            self.radius_m,
            self.longitude_rad,
            self.latitude_rad,
            self.speed_mps,
            self.flight_path_rad,
            self.heading_rad,
        ]
    }

    pub fn from_array(a: [S; 6]) -> Self {
        let [
            radius_m,
            longitude_rad,
            latitude_rad,
            speed_mps,
            flight_path_rad,
            heading_rad,
        ] = a;
        EntryState {
            radius_m,
            longitude_rad,
            latitude_rad,
            speed_mps,
            flight_path_rad,
            heading_rad,
        }
    }

    /// Each component through `f`, in field order.
    pub fn map<T: Copy>(self, f: impl FnMut(S) -> T) -> EntryState<T> {
        EntryState::from_array(self.to_array().map(f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_array_form_keeps_the_field_order() {
        let x = EntryState::from_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(x.radius_m, 1.0);
        assert_eq!(x.heading_rad, 6.0);
        assert_eq!(x.speed_mps, 4.0);
        assert_eq!(x.to_array(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(x.map(|v| v * 2.0).flight_path_rad, 10.0);
    }
}
