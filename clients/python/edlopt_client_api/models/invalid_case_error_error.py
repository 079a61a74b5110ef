from enum import StrEnum

class InvalidCaseErrorError(StrEnum):
    IDEMPOTENCY_KEY_REUSED = "idempotency_key_reused"
    INVALID_CASE = "invalid_case"

    def __str__(self) -> str:
        return str(self.value)
