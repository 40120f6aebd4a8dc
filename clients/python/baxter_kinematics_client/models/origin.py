from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="Origin")


@_attrs_define
class Origin:
    """A joint origin, mount or hand placement: URDF `<origin>` numbers.

    Attributes:
        xyz (list[float]): Translation \\[m\\].
        rpy (list[float]): Fixed-axis roll, pitch, yaw \\[rad\\].
    """

    xyz: list[float]
    rpy: list[float]

    def to_dict(self) -> dict[str, Any]:
        xyz = self.xyz

        rpy = self.rpy

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "xyz": xyz,
                "rpy": rpy,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        xyz = cast(list[float], d.pop("xyz"))

        rpy = cast(list[float], d.pop("rpy"))

        origin = cls(
            xyz=xyz,
            rpy=rpy,
        )

        return origin
