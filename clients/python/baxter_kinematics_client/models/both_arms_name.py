from enum import StrEnum


class BothArmsName(StrEnum):
    BOTH = "both"

    def __str__(self) -> str:
        return str(self.value)
