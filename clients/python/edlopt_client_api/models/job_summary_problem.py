from enum import StrEnum

class JobSummaryProblem(StrEnum):
    ENTRY_3DOF = "entry_3dof"
    GLIDE = "glide"
    GLIDE_PARACHUTE = "glide_parachute"
    GLIDE_PARACHUTE_POWERED = "glide_parachute_powered"

    def __str__(self) -> str:
        return str(self.value)
