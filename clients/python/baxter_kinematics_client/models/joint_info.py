from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="JointInfo")


@_attrs_define
class JointInfo:
    """One joint of an arm.

    Attributes:
        name (str): Short name (`s0` …).
        full_name (str): Full ROS name (`left_s0` …).
        lower (float): Lowest position \\[rad\\].
        upper (float): Highest position \\[rad\\].
        velocity (float): Speed limit \\[rad/s\\].
        effort (float): Torque limit \\[N·m\\].
    """

    name: str
    full_name: str
    lower: float
    upper: float
    velocity: float
    effort: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        full_name = self.full_name

        lower = self.lower

        upper = self.upper

        velocity = self.velocity

        effort = self.effort

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "full_name": full_name,
                "lower": lower,
                "upper": upper,
                "velocity": velocity,
                "effort": effort,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        full_name = d.pop("full_name")

        lower = d.pop("lower")

        upper = d.pop("upper")

        velocity = d.pop("velocity")

        effort = d.pop("effort")

        joint_info = cls(
            name=name,
            full_name=full_name,
            lower=lower,
            upper=upper,
            velocity=velocity,
            effort=effort,
        )

        joint_info.additional_properties = d
        return joint_info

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
