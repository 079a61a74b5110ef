from enum import StrEnum

class EntryPathBoundField(StrEnum):
    HEAT_RATE_MAX_W_M2 = "heat_rate_max_w_m2"
    LOAD_MAX_G = "load_max_g"
    Q_MAX_PA = "q_max_pa"

    def __str__(self) -> str:
        return str(self.value)
