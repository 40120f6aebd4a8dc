from enum import StrEnum


class BothStoppedByReason(StrEnum):
    COLLISION = "collision"
    DEADLINE = "deadline"
    JOINT_LIMIT = "joint_limit"
    JUMP = "jump"
    SINGULARITY = "singularity"

    def __str__(self) -> str:
        return str(self.value)
