from enum import StrEnum

class StudySummaryKind(StrEnum):
    GRID = "grid"
    THRESHOLD = "threshold"

    def __str__(self) -> str:
        return str(self.value)
