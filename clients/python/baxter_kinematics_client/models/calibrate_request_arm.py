from enum import StrEnum


class CalibrateRequestArm(StrEnum):
    LEFT = "left"
    RIGHT = "right"

    def __str__(self) -> str:
        return str(self.value)
