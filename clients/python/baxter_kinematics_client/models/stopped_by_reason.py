from enum import StrEnum


class StoppedByReason(StrEnum):
    COLLISION = "collision"
    JOINT_LIMIT = "joint_limit"
    JUMP = "jump"
    SINGULARITY = "singularity"
    TIMEOUT = "timeout"
    UNREACHABLE = "unreachable"

    def __str__(self) -> str:
        return str(self.value)
