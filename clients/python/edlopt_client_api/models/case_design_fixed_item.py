from enum import StrEnum

class CaseDesignFixedItem(StrEnum):
    CONE_HALF_ANGLE_DEG = "cone_half_angle_deg"
    IGNITION_TIME_S = "ignition_time_s"
    MAX_THRUST_N = "max_thrust_n"
    PARACHUTE_DIAMETER_M = "parachute_diameter_m"
    PROPELLANT_MASS_KG = "propellant_mass_kg"
    SWITCH_TIME_S = "switch_time_s"

    def __str__(self) -> str:
        return str(self.value)
