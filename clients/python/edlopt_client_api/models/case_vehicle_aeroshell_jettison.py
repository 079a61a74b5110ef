from enum import StrEnum

class CaseVehicleAeroshellJettison(StrEnum):
    AT_DEPLOYMENT = "at_deployment"
    AT_LANDING_STATE = "at_landing_state"

    def __str__(self) -> str:
        return str(self.value)
