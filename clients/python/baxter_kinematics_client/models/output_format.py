from enum import StrEnum


class OutputFormat(StrEnum):
    CSV = "csv"
    JSON = "json"
    PNG = "png"
    SVG = "svg"

    def __str__(self) -> str:
        return str(self.value)
