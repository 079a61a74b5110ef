from enum import StrEnum

class CaseSolverDirectionType2Type1(StrEnum):
    LBFGS = "lbfgs"
    NEWTON_CG = "newton_cg"
    STEEPEST_DESCENT = "steepest_descent"

    def __str__(self) -> str:
        return str(self.value)
