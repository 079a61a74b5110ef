from enum import StrEnum

class GetJobIterationsFormat(StrEnum):
    CSV = "csv"
    JSON = "json"
    VALUE_2 = ""

    def __str__(self) -> str:
        return str(self.value)
