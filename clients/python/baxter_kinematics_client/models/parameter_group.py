from enum import StrEnum


class ParameterGroup(StrEnum):
    BASE = "base"
    JOINT_OFFSETS = "joint_offsets"
    KINEMATIC = "kinematic"

    def __str__(self) -> str:
        return str(self.value)
