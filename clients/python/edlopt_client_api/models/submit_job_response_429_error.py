from enum import StrEnum

class SubmitJobResponse429Error(StrEnum):
    OWNER_QUEUE_FULL = "owner_queue_full"
    QUEUE_FULL = "queue_full"

    def __str__(self) -> str:
        return str(self.value)
