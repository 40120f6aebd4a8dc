from enum import StrEnum


class DynamicsModelName(StrEnum):
    POINT_MASS = "point_mass"
    RIGID_BODY = "rigid_body"

    def __str__(self) -> str:
        return str(self.value)
