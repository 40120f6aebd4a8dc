from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Quaternion")


@_attrs_define
class Quaternion:
    """A unit quaternion, scalar last, always an object `{"x", "y", "z", "w"}`: an array is refused
    (422 at its pointer), because its order — x, y, z, w (ROS, Eigen's coeffs) or w, x, y, z
    (Eigen's constructor, many papers) — cannot be told from the numbers. Positions (`[x, y, z]`)
    and rpy (`[roll, pitch, yaw]`) may be arrays: their order is not ambiguous.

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
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        x = self.x

        y = self.y

        z = self.z

        w = self.w

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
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

        quaternion.additional_properties = d
        return quaternion

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
