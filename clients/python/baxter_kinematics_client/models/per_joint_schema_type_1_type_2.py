from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="PerJointSchemaType1Type2")


@_attrs_define
class PerJointSchemaType1Type2:
    """A ROS sensor_msgs/JointState: full names in any order; other joints (the other arm, head_pan) are ignored

    Attributes:
        name (list[str]):
        position (list[float] | Unset):
        velocity (list[float] | Unset):
        effort (list[float] | Unset):
    """

    name: list[str]
    position: list[float] | Unset = UNSET
    velocity: list[float] | Unset = UNSET
    effort: list[float] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        position: list[float] | Unset = UNSET
        if not isinstance(self.position, Unset):
            position = self.position

        velocity: list[float] | Unset = UNSET
        if not isinstance(self.velocity, Unset):
            velocity = self.velocity

        effort: list[float] | Unset = UNSET
        if not isinstance(self.effort, Unset):
            effort = self.effort

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
            }
        )
        if position is not UNSET:
            field_dict["position"] = position
        if velocity is not UNSET:
            field_dict["velocity"] = velocity
        if effort is not UNSET:
            field_dict["effort"] = effort

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = cast(list[str], d.pop("name"))

        position = cast(list[float], d.pop("position", UNSET))

        velocity = cast(list[float], d.pop("velocity", UNSET))

        effort = cast(list[float], d.pop("effort", UNSET))

        per_joint_schema_type_1_type_2 = cls(
            name=name,
            position=position,
            velocity=velocity,
            effort=effort,
        )

        per_joint_schema_type_1_type_2.additional_properties = d
        return per_joint_schema_type_1_type_2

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
