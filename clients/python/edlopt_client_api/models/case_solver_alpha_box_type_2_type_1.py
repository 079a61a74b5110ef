from enum import StrEnum

class CaseSolverAlphaBoxType2Type1(StrEnum):
    ACTIVE_SET = "active_set"
    SUBSTITUTION = "substitution"

    def __str__(self) -> str:
        return str(self.value)
