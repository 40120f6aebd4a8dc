from enum import StrEnum


class CollisionRequestArm(StrEnum):
    BOTH = "both"

    def __str__(self) -> str:
        return str(self.value)
