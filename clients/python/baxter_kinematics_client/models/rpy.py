from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Rpy")


@_attrs_define
class Rpy:
    """Fixed-axis XYZ angles (roll about x, then pitch about y, then yaw about z), as ROS tf uses.

    Attributes:
        roll (float): Roll about x (rad, or deg with `angle_unit: "deg"`).
        pitch (float): Pitch about y.
        yaw (float): Yaw about z.
    """

    roll: float
    pitch: float
    yaw: float

    def to_dict(self) -> dict[str, Any]:
        roll = self.roll

        pitch = self.pitch

        yaw = self.yaw

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "roll": roll,
                "pitch": pitch,
                "yaw": yaw,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        roll = d.pop("roll")

        pitch = d.pop("pitch")

        yaw = d.pop("yaw")

        rpy = cls(
            roll=roll,
            pitch=pitch,
            yaw=yaw,
        )

        return rpy
