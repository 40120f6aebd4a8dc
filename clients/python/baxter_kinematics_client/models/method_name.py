from enum import StrEnum


class MethodName(StrEnum):
    DAMPED = "damped"
    PSEUDOINVERSE = "pseudoinverse"

    def __str__(self) -> str:
        return str(self.value)
