from enum import StrEnum


class ProfileName(StrEnum):
    CUBIC = "cubic"
    QUINTIC = "quintic"
    TIME_OPTIMAL = "time_optimal"
    TRAPEZOIDAL = "trapezoidal"

    def __str__(self) -> str:
        return str(self.value)
