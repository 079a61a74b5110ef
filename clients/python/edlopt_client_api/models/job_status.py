from enum import StrEnum

class JobStatus(StrEnum):
    CANCELLED = "cancelled"
    CONVERGED = "converged"
    DIVERGED = "diverged"
    FAILED = "failed"
    INFEASIBLE = "infeasible"
    OUT_OF_MODEL = "out_of_model"
    QUEUED = "queued"
    RUNNING = "running"
    STALLED = "stalled"

    def __str__(self) -> str:
        return str(self.value)
