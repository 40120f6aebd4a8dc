from enum import StrEnum


class LossName(StrEnum):
    HUBER = "huber"
    SQUARED = "squared"

    def __str__(self) -> str:
        return str(self.value)
