from enum import StrEnum


class NoSolutionReason(StrEnum):
    GOAL_IN_COLLISION = "goal_in_collision"
    GOAL_UNREACHABLE = "goal_unreachable"

    def __str__(self) -> str:
        return str(self.value)
