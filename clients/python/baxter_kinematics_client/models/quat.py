from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Quat")


@_attrs_define
class Quat:
    """A unit quaternion, scalar last.

    Attributes:
        x (float): x.
        y (float): y.
        z (float): z.
        w (float): w (the scalar).
    """

    x: float
    y: float
    z: float
    w: float

    def to_dict(self) -> dict[str, Any]:
        x = self.x

        y = self.y

        z = self.z

        w = self.w

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "x": x,
                "y": y,
                "z": z,
                "w": w,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        x = d.pop("x")

        y = d.pop("y")

        z = d.pop("z")

        w = d.pop("w")

        quat = cls(
            x=x,
            y=y,
            z=z,
            w=w,
        )

        return quat
