from enum import StrEnum

class ListJobsProblem(StrEnum):
    GLIDE = "glide"
    GLIDE_PARACHUTE = "glide_parachute"
    GLIDE_PARACHUTE_POWERED = "glide_parachute_powered"
    VALUE_3 = ""

    def __str__(self) -> str:
        return str(self.value)
