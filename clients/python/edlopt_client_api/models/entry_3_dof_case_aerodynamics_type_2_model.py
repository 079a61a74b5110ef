from enum import StrEnum

class Entry3DofCaseAerodynamicsType2Model(StrEnum):
    TRIM = "trim"

    def __str__(self) -> str:
        return str(self.value)
