from enum import StrEnum


class PathKind(StrEnum):
    CARTESIAN = "cartesian"
    JOINT = "joint"

    def __str__(self) -> str:
        return str(self.value)
