from enum import StrEnum

class SolvePhase(StrEnum):
    CONSTRAINT = "constraint"
    COST = "cost"
    FIRST_GUESS = "first_guess"

    def __str__(self) -> str:
        return str(self.value)
