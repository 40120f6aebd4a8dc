from enum import StrEnum


class TrajectoryInclude(StrEnum):
    CARTESIAN = "cartesian"
    TORQUES = "torques"

    def __str__(self) -> str:
        return str(self.value)
