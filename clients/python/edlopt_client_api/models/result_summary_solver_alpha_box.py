from enum import StrEnum

class ResultSummarySolverAlphaBox(StrEnum):
    ACTIVE_SET = "active_set"
    SUBSTITUTION = "substitution"

    def __str__(self) -> str:
        return str(self.value)
