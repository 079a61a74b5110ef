from enum import StrEnum

class PathBoundReportUnit(StrEnum):
    G = "g"
    WM2 = "W/m^2"

    def __str__(self) -> str:
        return str(self.value)
