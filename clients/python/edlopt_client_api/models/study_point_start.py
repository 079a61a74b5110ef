from enum import StrEnum

class StudyPointStart(StrEnum):
    GUESS = "guess"
    WARM = "warm"

    def __str__(self) -> str:
        return str(self.value)
