from enum import StrEnum

class Entry3DofCaseProblem(StrEnum):
    ENTRY_3DOF = "entry_3dof"

    def __str__(self) -> str:
        return str(self.value)
