from enum import StrEnum

class SubmitStudyResponse429Error(StrEnum):
    OWNER_QUEUE_FULL = "owner_queue_full"
    QUEUE_FULL = "queue_full"

    def __str__(self) -> str:
        return str(self.value)
