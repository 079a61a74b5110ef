from enum import StrEnum

class CaseConstraintsQFormulationType2Type1(StrEnum):
    AUGMENTED_LAGRANGIAN = "augmented_lagrangian"
    PENALTY = "penalty"

    def __str__(self) -> str:
        return str(self.value)
