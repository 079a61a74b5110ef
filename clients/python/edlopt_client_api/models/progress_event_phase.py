from enum import StrEnum

class ProgressEventPhase(StrEnum):
    CONSTRAINT = "constraint"
    COST = "cost"

    def __str__(self) -> str:
        return str(self.value)
