from enum import StrEnum

class Entry3DofCaseHeatRateType0Model(StrEnum):
    SUTTON_GRAVES = "sutton_graves"

    def __str__(self) -> str:
        return str(self.value)
