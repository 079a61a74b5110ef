from enum import StrEnum

class ListJobsSort(StrEnum):
    CREATED = "created"
    ITERATION = "iteration"
    MASS_KG = "mass_kg"
    MAX_Q_PA = "max_q_pa"
    NAME = "name"
    PROBLEM = "problem"
    STATUS = "status"
    VALUE_1 = "-created"
    VALUE_11 = "-mass_kg"
    VALUE_13 = "-max_q_pa"
    VALUE_14 = ""
    VALUE_3 = "-name"
    VALUE_5 = "-problem"
    VALUE_7 = "-status"
    VALUE_9 = "-iteration"

    def __str__(self) -> str:
        return str(self.value)
