from enum import StrEnum

class Entry3DofCaseAtmosphereType0Model(StrEnum):
    EXPONENTIAL = "exponential"

    def __str__(self) -> str:
        return str(self.value)
