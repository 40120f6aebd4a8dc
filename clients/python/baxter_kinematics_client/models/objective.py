from enum import StrEnum


class Objective(StrEnum):
    JOINT_LIMITS = "joint_limits"
    MANIPULABILITY = "manipulability"

    def __str__(self) -> str:
        return str(self.value)
