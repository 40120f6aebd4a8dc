from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.pose_in import PoseIn


T = TypeVar("T", bound="WaypointSchemaType1")


@_attrs_define
class WaypointSchemaType1:
    """An end-effector pose in `frame`, solved by IK nearest the previous waypoint

    Attributes:
        pose (PoseIn): A pose given as input: `position` and exactly one of `orientation`, `rotation`, `rpy`.
    """

    pose: PoseIn
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "pose": pose,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose_in import PoseIn  # noqa: PLC0415

        d = dict(src_dict)
        pose = PoseIn.from_dict(d.pop("pose"))

        waypoint_schema_type_1 = cls(
            pose=pose,
        )

        waypoint_schema_type_1.additional_properties = d
        return waypoint_schema_type_1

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
