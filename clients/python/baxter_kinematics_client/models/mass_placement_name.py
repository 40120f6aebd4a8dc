from enum import StrEnum


class MassPlacementName(StrEnum):
    COM = "com"
    LINK_END = "link_end"

    def __str__(self) -> str:
        return str(self.value)
