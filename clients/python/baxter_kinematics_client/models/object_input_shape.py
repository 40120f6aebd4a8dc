from enum import StrEnum


class ObjectInputShape(StrEnum):
    BOX = "box"
    CAPSULE = "capsule"
    CYLINDER = "cylinder"
    PLANE = "plane"
    SPHERE = "sphere"

    def __str__(self) -> str:
        return str(self.value)
