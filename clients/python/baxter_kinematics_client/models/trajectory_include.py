from enum import StrEnum


class TrajectoryInclude(StrEnum):
    CARTESIAN = "cartesian"
    JOINT_TRAJECTORY = "joint_trajectory"
    TORQUES = "torques"

    def __str__(self) -> str:
        return str(self.value)
