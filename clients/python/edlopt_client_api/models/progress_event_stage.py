from enum import StrEnum

class ProgressEventStage(StrEnum):
    MAIN = "main"
    PRESOLVE = "presolve"
    PRESOLVE_BOUNDED = "presolve_bounded"

    def __str__(self) -> str:
        return str(self.value)
