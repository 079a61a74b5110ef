from enum import StrEnum

class CaseWindDirection(StrEnum):
    HEAD = "head"
    TAIL = "tail"

    def __str__(self) -> str:
        return str(self.value)
