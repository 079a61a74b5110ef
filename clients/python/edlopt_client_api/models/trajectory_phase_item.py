from enum import StrEnum

class TrajectoryPhaseItem(StrEnum):
    GLIDE = "glide"
    PARACHUTE = "parachute"
    POWERED = "powered"

    def __str__(self) -> str:
        return str(self.value)
