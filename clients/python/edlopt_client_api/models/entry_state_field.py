from enum import StrEnum

class EntryStateField(StrEnum):
    ALTITUDE_M = "altitude_m"
    FLIGHT_PATH_DEG = "flight_path_deg"
    HEADING_DEG = "heading_deg"
    LATITUDE_DEG = "latitude_deg"
    LONGITUDE_DEG = "longitude_deg"
    SPEED_MPS = "speed_mps"

    def __str__(self) -> str:
        return str(self.value)
