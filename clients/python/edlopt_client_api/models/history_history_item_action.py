from enum import StrEnum

class HistoryHistoryItemAction(StrEnum):
    ANNOTATE = "annotate"
    CANCEL = "cancel"
    DELETE = "delete"
    IMPORT = "import"
    STATUS = "status"
    SUBMIT = "submit"

    def __str__(self) -> str:
        return str(self.value)
