from enum import StrEnum


class FrameName(StrEnum):
    ARM_MOUNT = "arm_mount"
    BASE = "base"
    SHOULDER = "shoulder"

    def __str__(self) -> str:
        return str(self.value)
