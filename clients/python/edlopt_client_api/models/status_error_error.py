from enum import StrEnum

class StatusErrorError(StrEnum):
    ALREADY_FINISHED = "already_finished"
    NO_RESULT = "no_result"

    def __str__(self) -> str:
        return str(self.value)
