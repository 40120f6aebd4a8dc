from enum import StrEnum


class IkMethod(StrEnum):
    GEOMETRIC = "geometric"
    NUMERIC = "numeric"

    def __str__(self) -> str:
        return str(self.value)
