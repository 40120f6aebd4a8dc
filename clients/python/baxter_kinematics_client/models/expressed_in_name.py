from enum import StrEnum


class ExpressedInName(StrEnum):
    END_EFFECTOR = "end_effector"
    FRAME = "frame"

    def __str__(self) -> str:
        return str(self.value)
