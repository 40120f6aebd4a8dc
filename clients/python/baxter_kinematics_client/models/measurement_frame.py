from enum import StrEnum


class MeasurementFrame(StrEnum):
    BASE = "base"
    TRACKER = "tracker"

    def __str__(self) -> str:
        return str(self.value)
