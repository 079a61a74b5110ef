from enum import StrEnum

class CaseSolverAlphaBoxType1(StrEnum):
    ACTIVE_SET = "active_set"
    SUBSTITUTION = "substitution"

    def __str__(self) -> str:
        return str(self.value)
