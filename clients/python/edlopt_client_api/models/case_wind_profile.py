from enum import StrEnum

class CaseWindProfile(StrEnum):
    LEAST_EXTREME = "least_extreme"
    MEDIAN_OSCILLATORY = "median_oscillatory"
    MOST_EXTREME = "most_extreme"
    NONE = "none"

    def __str__(self) -> str:
        return str(self.value)
