from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.joint_trajectory_point_out import JointTrajectoryPointOut


T = TypeVar("T", bound="JointTrajectoryOut")


@_attrs_define
class JointTrajectoryOut:
    """A ROS 1 `trajectory_msgs/JointTrajectory`-shaped object (Baxter runs ROS 1). Its numbers are
    in radians whatever `angle_unit` says, as ROS messages are.

        Attributes:
            joint_names (list[str]): Full joint names (`left_s0`, …).
            points (list[JointTrajectoryPointOut]): One point per sample.
    """

    joint_names: list[str]
    points: list[JointTrajectoryPointOut]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joint_names = self.joint_names

        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joint_names": joint_names,
                "points": points,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_trajectory_point_out import JointTrajectoryPointOut  # noqa: PLC0415

        d = dict(src_dict)
        joint_names = cast(list[str], d.pop("joint_names"))

        points = []
        _points = d.pop("points")
        for points_item_data in _points:
            points_item = JointTrajectoryPointOut.from_dict(points_item_data)

            points.append(points_item)

        joint_trajectory_out = cls(
            joint_names=joint_names,
            points=points,
        )

        joint_trajectory_out.additional_properties = d
        return joint_trajectory_out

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
