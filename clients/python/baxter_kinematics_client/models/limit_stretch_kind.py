from enum import StrEnum


class LimitStretchKind(StrEnum):
    ACCELERATION = "acceleration"
    EFFORT = "effort"

    def __str__(self) -> str:
        return str(self.value)
