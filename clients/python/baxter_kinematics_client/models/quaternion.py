from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Quaternion")


@_attrs_define
class Quaternion:
    """A unit quaternion, scalar last.

    Attributes:
        x (float): x (i) component.
        y (float): y (j) component.
        z (float): z (k) component.
        w (float): w, the scalar part.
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

        quaternion = cls(
            x=x,
            y=y,
            z=z,
            w=w,
        )

        return quaternion
