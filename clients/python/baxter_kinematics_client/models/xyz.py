from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Xyz")


@_attrs_define
class Xyz:
    """`{"x", "y", "z"}`: a 3-vector in the unit its field names (a position or size \\[m\\], a
    direction, a twist's linear or angular velocity).

        Attributes:
            x (float): x.
            y (float): y.
            z (float): z.
    """

    x: float
    y: float
    z: float

    def to_dict(self) -> dict[str, Any]:
        x = self.x

        y = self.y

        z = self.z

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "x": x,
                "y": y,
                "z": z,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        x = d.pop("x")

        y = d.pop("y")

        z = d.pop("z")

        xyz = cls(
            x=x,
            y=y,
            z=z,
        )

        return xyz
