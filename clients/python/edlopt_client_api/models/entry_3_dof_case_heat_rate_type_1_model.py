from enum import StrEnum

class Entry3DofCaseHeatRateType1Model(StrEnum):
    BETTS_SHUTTLE = "betts_shuttle"

    def __str__(self) -> str:
        return str(self.value)
