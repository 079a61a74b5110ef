from enum import StrEnum

class Entry3DofCasePlanetNameType3Type1(StrEnum):
    EARTH = "earth"
    MARS = "mars"

    def __str__(self) -> str:
        return str(self.value)
