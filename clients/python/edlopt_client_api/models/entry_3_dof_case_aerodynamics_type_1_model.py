from enum import StrEnum

class Entry3DofCaseAerodynamicsType1Model(StrEnum):
    NEWTONIAN_CONE = "newtonian_cone"

    def __str__(self) -> str:
        return str(self.value)
