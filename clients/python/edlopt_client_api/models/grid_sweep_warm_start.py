from enum import StrEnum

class GridSweepWarmStart(StrEnum):
    CHAIN = "chain"
    NONE = "none"

    def __str__(self) -> str:
        return str(self.value)
