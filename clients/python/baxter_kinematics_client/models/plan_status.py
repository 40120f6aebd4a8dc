from enum import StrEnum


class PlanStatus(StrEnum):
    NO_SOLUTION = "no_solution"
    SOLVED = "solved"
    TIMEOUT = "timeout"

    def __str__(self) -> str:
        return str(self.value)
