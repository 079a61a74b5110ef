from enum import StrEnum

class CaseConstraintsQFormulationType3Type1(StrEnum):
    AUGMENTED_LAGRANGIAN = "augmented_lagrangian"
    PENALTY = "penalty"

    def __str__(self) -> str:
        return str(self.value)
