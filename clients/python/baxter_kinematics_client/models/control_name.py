from enum import StrEnum


class ControlName(StrEnum):
    COMPUTED_TORQUE = "computed_torque"
    GRAVITY_COMPENSATION = "gravity_compensation"
    NONE = "none"
    PD = "pd"
    TORQUES = "torques"

    def __str__(self) -> str:
        return str(self.value)
