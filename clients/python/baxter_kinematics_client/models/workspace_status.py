from enum import StrEnum


class WorkspaceStatus(StrEnum):
    COMPLETE = "complete"
    TIMEOUT = "timeout"

    def __str__(self) -> str:
        return str(self.value)
