from enum import StrEnum

class Entry3DofCaseAtmosphereType1Model(StrEnum):
    MARS_THESIS = "mars_thesis"

    def __str__(self) -> str:
        return str(self.value)
