from enum import StrEnum

class Entry3DofCaseAerodynamicsType0Model(StrEnum):
    POLYNOMIAL = "polynomial"

    def __str__(self) -> str:
        return str(self.value)
