from enum import StrEnum


class ModelName(StrEnum):
    DH = "dh"
    URDF = "urdf"

    def __str__(self) -> str:
        return str(self.value)
